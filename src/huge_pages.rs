//! A global allocator for the binaries: the system allocator, with transparent huge pages
//! requested (`madvise(MADV_HUGEPAGE)`) for every allocation of at least [`THRESHOLD`] bytes.
//!
//! **Why.** A large analysis spends up to a fifth of its wall time in page faults: each 4 KiB page of
//! the assembled triplets, the compressed matrix and the sparse factor (440 MiB at ex33 100 × 100)
//! is first touched, faulted in and zeroed one at a time, ≈ 110 000 faults. Linux distributions
//! ship transparent huge pages in `madvise` mode (`/sys/kernel/mm/transparent_hugepage/enabled`),
//! where only ranges a program marks get 2 MiB pages: one fault where there were 512. This is
//! what glibc's `GLIBC_TUNABLES=glibc.malloc.hugetlb=1` does, made the binary's default instead of
//! the user's chore.
//!
//! **What.** After the system allocator returns a block of `size ≥ THRESHOLD` bytes (fresh pages
//! for a block that large: glibc maps it, or hands out untouched heap), the 2 MiB-aligned range
//! inside it is marked. The marking is advice: where the kernel has no huge page at hand, or THP
//! is `never`, nothing changes but one system call per large block. Numbers are bit for bit the
//! same; only where the pages come from changes. The peak resident memory grows by at most
//! 2 MiB per live marked block. Measured on ex33 100 × 100 bilateral (benches/README.md, same-run
//! pairs against `TENSIONLESS_HUGE_PAGES=0`): 0.78–0.94× the wall time, system time 0.14 s
//! against 0.37 s on a quiet host; on a busy host the gain shrinks and can invert (one series of
//! alternating runs had the factorization 1.1–1.5× slower with it): huge pages are advice whose
//! price is the host's, which is why the switch exists.
//!
//! The library never installs it (a library must not choose its users' allocator); the
//! `tensionless` binary and the benchmarks do: `#[global_allocator] static A: HugePages = HugePages;`.
//! On systems other than Linux it is the system allocator unchanged, and
//! `TENSIONLESS_HUGE_PAGES=0` in the environment turns the advice off (for a same-run comparison,
//! or a kernel whose compaction stalls make huge pages a loss).

use std::alloc::{GlobalAlloc, Layout, System};

/// Blocks at least this large are marked for huge pages (two huge pages: a block smaller than
/// that has at most one aligned huge page inside it).
pub const THRESHOLD: usize = 4 << 20;

/// The size of a transparent huge page on x86-64 and most aarch64 kernels.
const HUGE_PAGE: usize = 2 << 20;

/// The system allocator with huge pages advised for large blocks (module doc).
#[derive(Debug, Clone, Copy, Default)]
pub struct HugePages;

/// 0: not read yet, 1: on, 2: off (`TENSIONLESS_HUGE_PAGES=0`).
#[cfg(target_os = "linux")]
static STATE: std::sync::atomic::AtomicU8 = std::sync::atomic::AtomicU8::new(0);

/// Is the advice on? Off when the environment sets `TENSIONLESS_HUGE_PAGES=0` (read once, by
/// `getenv`, which does not allocate).
#[cfg(target_os = "linux")]
fn enabled() -> bool {
    use std::sync::atomic::Ordering;
    match STATE.load(Ordering::Relaxed) {
        1 => true,
        2 => false,
        _ => {
            // SAFETY: a NUL-terminated name; the value is read before any other call can
            // change the environment (the binary never sets variables).
            let off = unsafe {
                let v = libc::getenv(c"TENSIONLESS_HUGE_PAGES".as_ptr());
                !v.is_null() && std::ffi::CStr::from_ptr(v).to_bytes() == b"0"
            };
            STATE.store(if off { 2 } else { 1 }, Ordering::Relaxed);
            !off
        }
    }
}

#[cfg(target_os = "linux")]
fn advise(ptr: *mut u8, size: usize) {
    if ptr.is_null() || size < THRESHOLD || !enabled() {
        return;
    }
    let start = (ptr as usize).div_ceil(HUGE_PAGE) * HUGE_PAGE;
    let end = (ptr as usize + size) / HUGE_PAGE * HUGE_PAGE;
    if end > start {
        // SAFETY: [start, end) lies inside the block just allocated; MADV_HUGEPAGE is advice
        // that changes no contents. A failure (EINVAL where THP is not built in) is ignored.
        unsafe {
            libc::madvise(start as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise(_ptr: *mut u8, _size: usize) {}

// SAFETY: every call is forwarded to `System` with the same arguments; `advise` only adds
// advice on memory inside the block returned.
unsafe impl GlobalAlloc for HugePages {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        advise(p, layout.size());
        p
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc_zeroed(layout) };
        advise(p, layout.size());
        p
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        advise(p, new_size);
        p
    }
}

#[cfg(test)]
mod tests {
    use super::{HugePages, THRESHOLD};
    use std::alloc::{GlobalAlloc, Layout};

    /// GOAL: the allocator is the system's with advice only: a block above the threshold keeps
    /// what is written to it through a growing `realloc`, a zeroed block is zero, and small
    /// blocks pass through (the unsafe forwarding is exercised directly, not as the test
    /// binary's global allocator).
    #[test]
    fn large_blocks_behave_as_the_system_allocators() {
        let a = HugePages;
        let n = 2 * THRESHOLD;
        unsafe {
            let layout = Layout::from_size_align(n, 8).unwrap();
            let p = a.alloc(layout);
            assert!(!p.is_null());
            for k in (0..n).step_by(4096) {
                *p.add(k) = (k / 4096 % 251) as u8;
            }
            let q = a.realloc(p, layout, 2 * n);
            assert!(!q.is_null());
            assert!((0..n).step_by(4096).all(|k| *q.add(k) == (k / 4096 % 251) as u8));
            a.dealloc(q, Layout::from_size_align(2 * n, 8).unwrap());

            let z = a.alloc_zeroed(layout);
            assert!(!z.is_null() && (0..n).step_by(997).all(|k| *z.add(k) == 0));
            a.dealloc(z, layout);

            let small = Layout::from_size_align(64, 8).unwrap();
            let s = a.alloc(small);
            assert!(!s.is_null());
            a.dealloc(s, small);
        }
    }
}
