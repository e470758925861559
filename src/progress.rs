//! Progress on stderr for long runs: the stage and, in iterative solvers, the iteration, on one
//! line rewritten in place — only for a run predicted to take more than
//! [`MIN_PREDICTED_SECONDS`], and only when stderr is a terminal (never in pipes, logs, CI or
//! tests). `TENSIONLESS_PROGRESS=0` silences it, `=1` forces it on a terminal whatever the
//! prediction.

use std::io::{IsTerminal, Write};
use std::time::Instant;

/// Runs predicted shorter than this stay quiet.
pub const MIN_PREDICTED_SECONDS: f64 = 2.0;

/// A progress line (a no-op when disabled).
#[derive(Debug)]
pub struct Progress {
    enabled: bool,
    t0: Instant,
}

impl Progress {
    /// Disabled.
    pub fn quiet() -> Self {
        Progress { enabled: false, t0: Instant::now() }
    }

    /// Enabled when stderr is a terminal and the run is predicted to take more than
    /// [`MIN_PREDICTED_SECONDS`] (or `TENSIONLESS_PROGRESS=1`), unless `TENSIONLESS_PROGRESS=0`.
    pub fn for_prediction(predicted_seconds: f64) -> Self {
        let forced = std::env::var("TENSIONLESS_PROGRESS").ok();
        let wanted = match forced.as_deref() {
            Some("0") => false,
            Some("1") => true,
            _ => predicted_seconds > MIN_PREDICTED_SECONDS,
        };
        Progress { enabled: wanted && std::io::stderr().is_terminal(), t0: Instant::now() }
    }

    /// Whether anything is printed.
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Show the current stage (replaces the previous line).
    pub fn stage(&self, what: &str) {
        // a stage boundary is where a cancelled run stops ([`crate::cancel`])
        crate::cancel::check();
        if self.enabled {
            let mut e = std::io::stderr().lock();
            let _ = write!(e, "\r\x1b[K[{:7.1} s] {what}", self.t0.elapsed().as_secs_f64());
            let _ = e.flush();
        }
    }

    /// Clear the line (the run is over).
    pub fn finish(&self) {
        if self.enabled {
            let mut e = std::io::stderr().lock();
            let _ = write!(e, "\r\x1b[K");
            let _ = e.flush();
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}
