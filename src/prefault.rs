//! Fresh memory faulted in on the second core while the first one fills it.
//!
//! **Why.** The first write to each page of a freshly mapped buffer traps into the kernel, which
//! zeroes the page before the write proceeds. The sparse factor of ex33 100 × 100 is a fresh
//! 154 MiB buffer, filled by the numeric factorization on one core while the other is idle.
//! Measured here on a buffer of that size written once with a little arithmetic per entry
//! (2026-12-22): 70 ms with huge pages (the binary's allocator, [`crate::huge_pages`]) and
//! 60 ms with the pages faulted in by a second thread meanwhile; 153 ms and 90 ms with 4 KiB
//! pages (a library user's allocator).
//!
//! **What.** [`with_prefault`] runs the work on the buffer on this thread and, on a second one,
//! asks the kernel to fault the buffer's pages in ahead of it, from its end backwards
//! (`madvise(MADV_POPULATE_WRITE)`, Linux ≥ 5.14): the factorization writes its supernodes
//! from the start, so the two meet in between and every page the second thread reached costs
//! the first nothing. The advice only installs zeroed pages where none are (a page already
//! written is left alone: the kernel serializes the two on the page-table lock), it reads and
//! writes nothing of the buffer, so the numbers are bit for bit those without it. Where the
//! kernel lacks the advice, or no thread can be started, the work runs alone, as before.

/// Buffers smaller than this are not worth a thread.
pub const THRESHOLD: usize = 8 << 20;

/// Pages are faulted in by chunks of this many bytes (one huge page).
const CHUNK: usize = 2 << 20;

/// `work(buf)`, with `buf`'s pages faulted in on a second thread meanwhile (module doc).
pub fn with_prefault<R>(buf: &mut [f64], work: impl FnOnce(&mut [f64]) -> R) -> R {
    let bytes = std::mem::size_of_val(buf);
    if bytes < THRESHOLD || !cfg!(target_os = "linux") {
        return work(buf);
    }
    let addr = buf.as_mut_ptr() as usize;
    std::thread::scope(|s| {
        let helper = std::thread::Builder::new()
            .name("prefault".into())
            .spawn_scoped(s, move || populate(addr, bytes));
        let out = work(buf);
        // the scope joins the helper: by now every page is present, and the advice on present
        // pages only walks the page tables
        drop(helper);
        out
    })
}

/// Fault in the whole pages of `[addr, addr + bytes)` for writing, from the end backwards, by
/// chunks; stops at the first chunk the kernel refuses (an old kernel without the advice).
#[cfg(target_os = "linux")]
fn populate(addr: usize, bytes: usize) {
    const PAGE: usize = 4096;
    let start = addr.div_ceil(PAGE) * PAGE;
    let end = (addr + bytes) / PAGE * PAGE;
    let mut hi = end;
    while hi > start {
        let lo = hi.saturating_sub(CHUNK).max(start);
        // SAFETY: [lo, hi) lies inside the live buffer `with_prefault` borrows for the whole
        // scope of this thread; MADV_POPULATE_WRITE maps zeroed pages where none are and neither
        // reads nor writes the buffer's contents.
        let rc = unsafe { libc::madvise(lo as *mut libc::c_void, hi - lo, libc::MADV_POPULATE_WRITE) };
        if rc != 0 {
            return;
        }
        hi = lo;
    }
}

#[cfg(not(target_os = "linux"))]
fn populate(_addr: usize, _bytes: usize) {}
