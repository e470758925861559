//! A differential fuzzer of the whole engine (`tensionless fuzz`, docs/robustness.md
//! "Differential fuzzer").
//!
//! Each random small scene ([`gen::generate`]) is solved by every LCP formulation (1, 2, 3) ×
//! LCP solver (Lemke, BPP), in its own units and in a second consistent unit system
//! ([`gen::rescale`]): 12 runs through [`run::analyse`] and [`run::report`], each under
//! [`std::panic::catch_unwind`]. A scene is classified as
//!
//! * **agree** — every run returns a certified answer, and the nodal deflections w and nodal
//!   pressures r (converted back to the first units, each relative to its largest magnitude)
//!   agree to [`FIELD_TOL`]; when any run warns that the contact set does not restrain the rigid
//!   motion (non-unique displacements) only r is compared;
//! * **same-error** — every run fails with the same error class (ill-posed, or any other);
//! * **disagree** — anything else: fields beyond the tolerance, some runs certified and others
//!   refused, or different error classes;
//! * **panic** — a run panicked.
//!
//! Orthogonal to these, **off-balance** flags a scene where a certified answer misses the
//! global balance of [`balance::check`] (computed by the fuzzer from the scene's loads and the
//! fields, not from the engine's certificate) by more than [`BALANCE_TOL`], and **slow** one
//! where a run took longer than [`SLOW_SECONDS`]. Every finding can be shrunk (loads, supports
//! and elements removed while the finding persists) and written as a scene file.

pub mod balance;
pub mod gen;

use crate::run;
use crate::scene::{FormulationChoice, LcpChoice, Scene};
use crate::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

pub use balance::Balance;
pub use gen::{generate, rescale, GenOptions, Rng, Units};

mod classify;
pub use classify::*;
mod shrink;
pub use shrink::*;
mod campaign;
pub use campaign::*;

/// Agreement of the fields between runs, relative to each field's largest magnitude. Every run
/// ends with the same polish (one sparse factorization on the contact set), so runs that find
/// the same contact set agree to round-off of that solve, ε·κ; the engine's own differential
/// tests observe up to 3e-6 only where κ(K) reaches 1e10 (docs/robustness.md §1), far above the
/// meshes generated here. 1e-6 leaves that headroom and still catches a different contact set,
/// which moves the fields by O(h) of the contact zone, 1e-2 … 1e-1.
pub const FIELD_TOL: f64 = 1e-6;
/// Global balance, relative to the load scale P (force) and P·L (moments). The engine certifies
/// equilibrium to 1e-10; balance is the same equations summed, so a correct answer meets 1e-8
/// with two decades to spare.
pub const BALANCE_TOL: f64 = 1e-8;
/// A run over this many seconds is a "slow" finding.
pub const SLOW_SECONDS: f64 = 20.0;

/// One configuration of a scene's runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Config {
    /// LCP formulation 1, 2 or 3
    pub formulation: u8,
    /// LCP solver
    pub lcp: LcpChoice,
    /// false: the scene's own units; true: the second unit system
    pub scaled: bool,
}

impl Config {
    /// All 12 configurations.
    pub fn all() -> Vec<Config> {
        let mut v = Vec::new();
        for scaled in [false, true] {
            for formulation in [1, 2, 3] {
                for lcp in [LcpChoice::Lemke, LcpChoice::Bpp] {
                    v.push(Config { formulation, lcp, scaled });
                }
            }
        }
        v
    }
    /// "F2 lemke" (+ " scaled").
    pub fn label(&self) -> String {
        format!("F{} {}{}", self.formulation, self.lcp, if self.scaled { " scaled" } else { "" })
    }
    /// The scene with this configuration's solver choices.
    pub fn apply(&self, scene: &Scene) -> Scene {
        let f = FormulationChoice::from_number(self.formulation as i64).expect("1, 2 or 3");
        scene.clone().with_solver(f, self.lcp)
    }
}

/// A certified answer, in the scene's first units.
#[derive(Debug, Clone)]
pub struct Certified {
    /// nodal deflections (every node of the model, constrained ones 0)
    pub w: Vec<f64>,
    /// nodal contact pressures
    pub r: Vec<f64>,
    /// the result warns that the displacements are not unique
    pub nonunique: bool,
    /// the fuzzer's balance check
    pub balance: Balance,
    /// formulation actually used (None: no LCP)
    pub formulation: Option<u8>,
    /// LCP solver actually used
    pub lcp: String,
}

/// What one run returned.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// a certified result
    Certified(Box<Certified>),
    /// a typed refusal
    Failed {
        /// `Error::IllPosed`
        ill_posed: bool,
        /// the variant, for reports
        kind: &'static str,
        /// its message
        message: String,
    },
    /// a panic, with its message
    Panic(String),
    /// not run: the same configuration took over [`SLOW_SECONDS`] in the first units (the slow
    /// finding is recorded once; the second unit system would only double the time)
    Skipped,
}

/// One run.
#[derive(Debug, Clone)]
pub struct RunRecord {
    /// its configuration
    pub config: Config,
    /// wall time, s
    pub seconds: f64,
    /// its outcome
    pub outcome: Outcome,
}

/// The consistency class of a scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Class {
    /// all certified and the fields agree
    Agree,
    /// all refused with the same error class
    SameError,
    /// anything else
    Disagree,
    /// some run panicked
    Panic,
}

impl Class {
    /// "agree", "same-error", "disagree", "panic".
    pub fn name(self) -> &'static str {
        match self {
            Class::Agree => "agree",
            Class::SameError => "same-error",
            Class::Disagree => "disagree",
            Class::Panic => "panic",
        }
    }
}

/// Everything the fuzzer learnt about one scene.
#[derive(Debug, Clone)]
pub struct SceneReport {
    /// the scene's seed
    pub seed: u64,
    /// the scene (first units)
    pub scene: Scene,
    /// the second unit system
    pub units: Units,
    /// the runs
    pub runs: Vec<RunRecord>,
    /// the consistency class
    pub class: Class,
    /// what kind of disagreement ([`disagreement_kind`]; "" for the other classes)
    pub kind: &'static str,
    /// why (for disagree: what differs)
    pub detail: String,
    /// largest field disagreement (w, r) between certified runs
    pub deviation: (f64, f64),
    /// some certified run misses the balance
    pub off_balance: bool,
    /// some run took more than [`SLOW_SECONDS`]
    pub slow: bool,
}

impl SceneReport {
    /// The finding classes of this scene (disagree, panic, off-balance, slow), in that order.
    pub fn findings(&self) -> Vec<&'static str> {
        let mut f = Vec::new();
        match self.class {
            Class::Disagree => f.push(match self.kind {
                "fields" => "disagree-fields",
                "units" => "disagree-units",
                "bpp-unsolved" => "disagree-bpp-unsolved",
                "outcome" => "disagree-outcome",
                _ => "disagree-error-class",
            }),
            Class::Panic => f.push("panic"),
            _ => {}
        }
        if self.off_balance {
            f.push("off-balance");
        }
        if self.slow {
            f.push("slow");
        }
        f
    }
}
