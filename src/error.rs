//! Typed errors of the engine. `Err` means malformed input or an ill-posed problem that the
//! engine refuses; an LCP that a solver could not solve is a *status*, not an error
//! (see [`crate::lcp::Status`]).

/// Everything that can go wrong between a scene file and a result.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A scene (or raw LCP file) that is malformed: names the key, the value and the line.
    #[error("{0}")]
    Scene(#[from] crate::scene::SceneError),
    /// Malformed LCP data (dimensions, non-finite entries) handed to the `lcp` module.
    #[error("{0}")]
    Lcp(#[from] crate::lcp::LcpError),
    /// The problem is well-formed but has no physical solution (e.g. net uplift on a free plate).
    #[error("ill-posed problem: {0}")]
    IllPosed(String),
    /// A solve finished but its certificate failed: never returned as a silent wrong answer.
    #[error("certificate failed: {0}")]
    Certificate(String),
    /// A solver ended without a solution (status other than solved).
    #[error("the LCP solver did not solve the problem: {0}")]
    Unsolved(String),
    /// A valid scene that asks for a capability this version does not have yet.
    #[error("not supported yet: {0}")]
    Unsupported(String),
    /// The scene would need more memory than the budget allows.
    #[error("resource limit: {0}")]
    Resource(String),
    /// A linear-algebra failure (singular stiffness, failed factorization).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// I/O while reading or writing files.
    #[error("{context}: {source}")]
    Io {
        /// what was being read or written (the path)
        context: String,
        #[source]
        /// the underlying I/O error
        source: std::io::Error,
    },
}

impl Error {
    /// The process exit status of the `tensionless` binary for this error (documented in the
    /// README, "Exit codes"):
    ///
    /// | code | meaning | variants |
    /// |---|---|---|
    /// | 1 | I/O: a file that cannot be read or written | [`Error::Io`], [`crate::lcp::LcpError::Io`] |
    /// | 2 | invalid input: scene, LCP file, settings, command line, unsupported request | [`Error::Scene`], [`Error::Lcp`] (other than `Io`), [`Error::Unsupported`] |
    /// | 3 | the problem has no solution (ill-posed, infeasible) | [`Error::IllPosed`] |
    /// | 4 | a solver or a certificate failed | [`Error::Unsolved`], [`Error::Certificate`], [`Error::Numerical`] |
    /// | 5 | refused for resources (memory budget) | [`Error::Resource`] |
    ///
    /// (0 is success; command-line syntax errors found by the argument parser exit 2 as well;
    /// `golden --check` exits 1 on a difference.)
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Io { .. } | Error::Lcp(crate::lcp::LcpError::Io { .. }) => EXIT_IO,
            Error::Scene(_) | Error::Lcp(_) | Error::Unsupported(_) => EXIT_INVALID,
            Error::IllPosed(_) => EXIT_NO_SOLUTION,
            Error::Unsolved(_) | Error::Certificate(_) | Error::Numerical(_) => EXIT_FAILED,
            Error::Resource(_) => EXIT_RESOURCE,
        }
    }
}

/// Exit status: a file could not be read or written (also `golden --check` finding a difference).
pub const EXIT_IO: u8 = 1;
/// Exit status: invalid scene, LCP file, settings or command line.
pub const EXIT_INVALID: u8 = 2;
/// Exit status: the problem has no solution (ill-posed).
pub const EXIT_NO_SOLUTION: u8 = 3;
/// Exit status: a solver or certificate failure.
pub const EXIT_FAILED: u8 = 4;
/// Exit status: refused for resources.
pub const EXIT_RESOURCE: u8 = 5;
