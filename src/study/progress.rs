//! The progress indicator of a study on stderr: an in-place bar on a terminal, one line per
//! run otherwise.

/// The progress indicator on stderr: an in-place bar on a terminal, one line per run otherwise.
pub(super) struct Progress {
    pub(super) on: bool,
    pub(super) tty: bool,
    pub(super) total: usize,
}

impl Progress {
    pub(super) fn new(on: bool, total: usize) -> Self {
        use std::io::IsTerminal;
        Progress { on, tty: on && std::io::stderr().is_terminal(), total }
    }

    pub(super) fn bar(&self, k: usize) -> String {
        let width = 20;
        let full = (k * width).checked_div(self.total).unwrap_or(width);
        format!("[{}{}] {k}/{}", "#".repeat(full), ".".repeat(width - full), self.total)
    }

    /// Run `k` (1-based) starts.
    pub(super) fn start(&self, k: usize, what: &str) {
        if self.tty {
            use std::io::Write;
            eprint!("\r\x1b[2K{} {what} …", self.bar(k - 1));
            let _ = std::io::stderr().flush();
        }
    }

    /// Run `k` ended with `result`.
    pub(super) fn done(&self, k: usize, what: &str, result: &str) {
        if self.tty {
            use std::io::Write;
            let line = crate::truncate::fit(&format!("{} {what}: {result}", self.bar(k)), 150);
            eprint!("\r\x1b[2K{line}");
            let _ = std::io::stderr().flush();
        } else if self.on {
            eprintln!("[{k}/{}] {what}: {result}", self.total);
        }
    }

    pub(super) fn finish(&self) {
        if self.tty {
            eprintln!();
        }
    }
}
