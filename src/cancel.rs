//! Cooperative cancellation of a run: a caller that wants to stop a solve from another thread
//! (the Python binding on Ctrl-C) runs it inside [`cancellable`] with a flag, and sets the flag.
//!
//! The engine polls [`check`] where it already marks progress — every stage of a run
//! ([`crate::progress::Progress::stage`], which the active-set solver also calls once per
//! iteration) — and in the loops that can run for seconds between stages: Lemke's pivots
//! ([`crate::lcp::lemke`]), block principal pivoting's exchanges ([`crate::lcp::bpp`]), the
//! blocks of a dense condensation ([`crate::formulation::condense`]) and the matrix-free
//! half-space path's outer and conjugate-gradient iterations
//! ([`crate::formulation::matrix_free`]). The longest stretch without a poll is one call into
//! faer that does not return in between: a sparse factorization, or formulation 2's Schur
//! complement onto the contact nodes (2.5 s for ex33 at n = 80 with `lcp = "lemke"` forced,
//! docs/python.md; the default path of that scene polls every active-set iteration).
//!
//! A set flag makes [`check`] unwind with the payload [`Interrupted`]
//! ([`std::panic::resume_unwind`]: no panic hook runs, nothing is printed), which drops every
//! matrix of the run on the way up; [`cancellable`] catches exactly that payload and returns
//! `Err(Interrupted)`, and lets any other panic continue. (The same device as salsa's
//! `Cancelled::throw`/`Cancelled::catch` in rust-analyzer: no `Result` has to be threaded
//! through every solver for a request that only an interactive caller makes, and the run's
//! code — in particular `src/run.rs` — is untouched.) Without a flag (every caller but the
//! binding: the CLI, the tests) [`check`] is one thread-local read and never unwinds.
//!
//! The flag is per thread: a run that [`cancellable`] starts on one thread is not stopped by a
//! flag of another, so independent solves on several threads cancel independently.

use std::cell::RefCell;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

thread_local! {
    static FLAG: RefCell<Option<Arc<AtomicBool>>> = const { RefCell::new(None) };
}

/// The run was interrupted: its [`cancellable`] flag was set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("interrupted")]
pub struct Interrupted;

/// Unwinds with [`Interrupted`] when the flag of the [`cancellable`] call this thread is in
/// has been set; returns at once otherwise (and always outside [`cancellable`]).
pub fn check() {
    let set = FLAG.with(|f| f.borrow().as_ref().is_some_and(|flag| flag.load(Ordering::Relaxed)));
    if set {
        std::panic::resume_unwind(Box::new(Interrupted));
    }
}

/// Restores the thread's previous flag when [`cancellable`] returns or unwinds.
struct Restore(Option<Arc<AtomicBool>>);

impl Drop for Restore {
    fn drop(&mut self) {
        let previous = self.0.take();
        FLAG.with(|f| *f.borrow_mut() = previous);
    }
}

/// Runs `f` on this thread with `flag` as its cancel flag: `Err(Interrupted)` when `f` stopped
/// at a [`check`] after the flag was set, `Ok` with its value otherwise. A panic of `f` other
/// than [`Interrupted`] continues to unwind. Nested calls take the inner flag and restore the
/// outer one.
pub fn cancellable<T>(flag: Arc<AtomicBool>, f: impl FnOnce() -> T) -> Result<T, Interrupted> {
    let previous = FLAG.with(|cell| cell.borrow_mut().replace(flag));
    let _restore = Restore(previous);
    // (the closure's state is dropped on the way up; nothing of it is used after an unwind)
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(v) => Ok(v),
        Err(payload) if payload.is::<Interrupted>() => Err(Interrupted),
        Err(payload) => std::panic::resume_unwind(payload),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Goal: a set flag stops the closure at its next check and nothing after it runs; an unset
    /// flag changes nothing; the flag is restored after the call (no check outside unwinds).
    #[test]
    fn interrupts_at_the_next_check_only_when_set() {
        let flag = Arc::new(AtomicBool::new(false));
        assert_eq!(
            cancellable(flag.clone(), || {
                check();
                7
            }),
            Ok(7)
        );
        let mut reached = false;
        let out = cancellable(flag.clone(), || {
            flag.store(true, Ordering::Relaxed);
            check();
            reached = true;
        });
        assert_eq!(out, Err(Interrupted));
        assert!(!reached, "the code after a check with the flag set must not run");
        check(); // outside: the flag is gone
    }

    /// Goal: a panic that is not an interruption keeps unwinding out of `cancellable` (the
    /// binding turns it into an exception), and the flag is restored even then.
    #[test]
    fn other_panics_pass_through() {
        let flag = Arc::new(AtomicBool::new(true));
        let caught = std::panic::catch_unwind(|| {
            let _ = cancellable(flag.clone(), || std::panic::resume_unwind(Box::new("boom")));
        });
        assert!(caught.is_err_and(|p| p.downcast_ref::<&str>() == Some(&"boom")));
        check(); // the set flag of the call above is gone
    }
}
