//! A solve on a worker thread, the GIL released, interruptible by Ctrl-C.
//!
//! Python runs signal handlers on the main thread only, between bytecodes, so a solve that
//! held the calling thread would not see Ctrl-C until it ended. Instead the solve runs on a
//! scoped worker thread inside `tensionless::cancel::cancellable`, and the calling thread waits
//! for it with the GIL released, waking every [`POLL`] to take the GIL for a moment and call
//! `PyErr_CheckSignals` (`Python::check_signals`). When that raises (Ctrl-C:
//! `KeyboardInterrupt`), the calling thread sets the solve's cancel flag, waits for the worker
//! to stop at its next cancellation point (stage boundaries, Lemke pivots, BPP exchanges,
//! matrix-free iterations) and re-raises the signal's exception. On another thread than the
//! main one `check_signals` does nothing, so a solve there runs to its end.
//!
//! Other Python threads run while the solve does (the GIL is released for all but the
//! microseconds of each poll), so several threads solve in parallel on several cores.
//!
//! A panic of the worker (an engine bug) is caught by the thread's join and becomes
//! `tensionless.InternalError` with the panic's message: never an abort of the interpreter.

use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{mpsc, Arc};
use std::time::Duration;
use tensionless::cancel::{cancellable, Interrupted};

/// How often the waiting thread checks for signals: Ctrl-C stops a solve within this plus the
/// engine's longest stretch between cancellation points.
const POLL: Duration = Duration::from_millis(50);

/// Stack of the worker thread: the size of a main thread's (where the CLI runs the engine).
const STACK: usize = 8 << 20;

/// Runs `job` on a worker thread with the GIL released; maps its error to the Python
/// exception classes, an interruption to the signal's exception, a panic to `InternalError`.
pub fn solve<T, F>(py: Python<'_>, job: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce() -> Result<T, tensionless::Error> + Send,
{
    let flag = Arc::new(AtomicBool::new(false));
    let (tx, rx) = mpsc::channel::<()>();
    let worker_flag = flag.clone();
    std::thread::scope(|s| {
        let handle = std::thread::Builder::new()
            .name("tensionless-solve".into())
            .stack_size(STACK)
            .spawn_scoped(s, move || {
                let out = cancellable(worker_flag, job);
                // (a send to a waiter that has gone is fine: it joins anyway)
                let _ = tx.send(());
                out
            })
            .map_err(|e| crate::errors::internal(py, &format!("cannot start the solver thread: {e}")))?;
        let mut signal: Option<PyErr> = None;
        let mut rx = rx;
        loop {
            // (the receiver is not Sync: it moves into the released section and back)
            let (got, back) = py.detach(move || (rx.recv_timeout(POLL), rx));
            rx = back;
            match got {
                Ok(()) | Err(mpsc::RecvTimeoutError::Disconnected) => break,
                Err(mpsc::RecvTimeoutError::Timeout) => {}
            }
            if let Err(e) = py.check_signals() {
                flag.store(true, Ordering::Relaxed);
                signal = Some(e);
                break;
            }
        }
        let joined = py.detach(|| handle.join());
        match (joined, signal) {
            (Ok(Err(Interrupted)), Some(e)) => Err(e),
            // the solve ended before it saw the flag: the signal still wins (the user asked)
            (Ok(_), Some(e)) => Err(e),
            (Ok(Ok(Ok(v))), None) => Ok(v),
            (Ok(Ok(Err(e))), None) => Err(crate::errors::to_py(py, e)),
            (Ok(Err(Interrupted)), None) => {
                Err(pyo3::exceptions::PyKeyboardInterrupt::new_err("the solve was interrupted"))
            }
            (Err(panic), _) => Err(crate::errors::internal(py, &crate::errors::panic_message(&panic))),
        }
    })
}
