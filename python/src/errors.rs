//! The engine's errors as the exception classes of `tensionless.errors` (defined in Python, so
//! they carry attributes, docstrings and pickle across processes for Dask), one class per exit
//! code of the CLI (`tensionless::Error::exit_code`, the README's "Exit codes"):
//!
//! | engine | exit | Python |
//! |---|---|---|
//! | `Error::Scene` | 2 | `SceneError(message, key, value, line, reason)` |
//! | `Error::Unsupported` | 2 | `UnsupportedError` (a `SceneError` without a key) |
//! | `Error::Lcp` (not `Io`) | 2 | `LcpInputError` |
//! | `Error::IllPosed` | 3 | `NoEquilibriumError` |
//! | `Error::Certificate`, `Unsolved`, `Numerical` | 4 | `CertificateError(message, kind)` |
//! | `Error::Resource` | 5 | `ResourceError` |
//! | `Error::Io`, `LcpError::Io` | 1 | `FileError` (an `OSError`) |
//! | a panic | — | `InternalError` |

use pyo3::prelude::*;
use tensionless::lcp::LcpError;
use tensionless::Error;

/// An instance of `tensionless.errors.NAME(*args)` as a `PyErr` (a `RuntimeError` naming the
/// problem if the module cannot be imported, which only a broken install does).
fn raise<'py, A: pyo3::call::PyCallArgs<'py>>(py: Python<'py>, name: &str, args: A) -> PyErr {
    let made = py
        .import("tensionless.errors")
        .and_then(|m| m.getattr(name))
        .and_then(|class| class.call1(args))
        .map(|instance| PyErr::from_value(instance));
    made.unwrap_or_else(|e| e)
}

/// The Python exception of an engine error.
pub fn to_py(py: Python<'_>, e: Error) -> PyErr {
    let message = e.to_string();
    match e {
        Error::Scene(s) => raise(py, "SceneError", (message, s.key, s.value, s.line, s.message)),
        Error::Unsupported(_) => raise(py, "UnsupportedError", (message,)),
        Error::Lcp(LcpError::Io { .. }) | Error::Io { .. } => raise(py, "FileError", (message,)),
        Error::Lcp(_) => raise(py, "LcpInputError", (message,)),
        Error::IllPosed(_) => raise(py, "NoEquilibriumError", (message,)),
        Error::Certificate(_) => raise(py, "CertificateError", (message, "certificate")),
        Error::Unsolved(_) => raise(py, "CertificateError", (message, "unsolved")),
        Error::Numerical(_) => raise(py, "CertificateError", (message, "numerical")),
        Error::Resource(_) => raise(py, "ResourceError", (message,)),
    }
}

/// `tensionless.errors.InternalError(message)`: an engine bug (a panic), never the user's fault.
pub fn internal(py: Python<'_>, message: &str) -> PyErr {
    raise(
        py,
        "InternalError",
        (format!("internal error (a bug of the engine, please report it): {message}"),),
    )
}

/// The message of a panic payload (`&str` or `String`, as `panic!` makes them).
pub fn panic_message(payload: &Box<dyn std::any::Any + Send>) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".into())
}

/// Runs a short engine call on this thread (the GIL held): its error as the Python exception,
/// a panic as `InternalError`.
pub fn guarded<T>(py: Python<'_>, f: impl FnOnce() -> Result<T, Error>) -> PyResult<T> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(Ok(v)) => Ok(v),
        Ok(Err(e)) => Err(to_py(py, e)),
        Err(panic) => Err(internal(py, &panic_message(&panic))),
    }
}
