//! The golden cases: the paper's benchmark scenes (built-in examples) and the small scenes made
//! for ports (`ports/*.toml`, each isolating one feature), and the benchmarks still pending.

use super::*;

/// Kirchhoff free plate 4 × 4 with lift-off (formulation 3 by auto).
pub(super) const KIRCHHOFF_FREE_4X4: &str = include_str!("ports/kirchhoff-free-4x4.toml");

/// The same with formulation 1.
pub(super) const KIRCHHOFF_FREE_4X4_F1: &str = include_str!("ports/kirchhoff-free-4x4-f1.toml");

/// Navier-like bilateral plate (no LCP).
pub(super) const NAVIER_BILATERAL_8X8: &str = include_str!("ports/navier-bilateral-8x8.toml");

/// Mindlin Q8 free plate with the lumped foundation.
pub(super) const MINDLIN_LUMPED_4X4: &str = include_str!("ports/mindlin-lumped-4x4.toml");

/// Kirchhoff L-shaped plate on a graded mesh with a soil zone (issue 23).
pub(super) const KIRCHHOFF_L_GRADED: &str = include_str!("ports/kirchhoff-l-graded.toml");

/// Mindlin plate with an opening and a thickened zone, quarter model about (0.5, 0.5).
pub(super) const MINDLIN_OPENING: &str = include_str!("ports/mindlin-opening.toml");

/// Kirchhoff pile cap on compression-only piles, no soil (issue 24).
pub(super) const KIRCHHOFF_CAP_PILES: &str = include_str!("ports/kirchhoff-cap-piles.toml");

/// The example piled-raft's wind combination on a coarse equally spaced grid (issue 24).
pub(super) const PILED_RAFT_WIND: &str = include_str!("ports/piled-raft-wind.toml");

pub(super) const CASES: &[Case] = &[
    Case {
        name: "ex31",
        benchmark: true,
        purpose: "paper §3.1: simply supported beam-like plate, end moments, formulation 2 (order 38)",
        source: Source::Example("ex31"),
    },
    Case {
        name: "ex33-center",
        benchmark: true,
        purpose: "paper §3.3: free square plate, central load, quarter model, formulation 3",
        source: Source::Example("ex33-center"),
    },
    Case {
        name: "ex33-xp50",
        benchmark: true,
        purpose: "paper §3.3: free square plate, load at x_p = 0.50, half model, formulation 3",
        source: Source::Example("ex33-xp50"),
    },
    Case {
        name: "ex33-xp90",
        benchmark: true,
        purpose: "paper §3.3: free square plate, load at x_p = 0.90, half model, formulation 3",
        source: Source::Example("ex33-xp90"),
    },
    Case {
        name: "ex32-uniform-g30",
        benchmark: true,
        purpose: "paper §3.2: free Kirchhoff plate on the half-space, γ = 30.16, uniform load, full contact (no LCP)",
        source: Source::Example("ex32-uniform-g30"),
    },
    Case {
        name: "ex32-point-g300",
        benchmark: true,
        purpose: "paper §3.2: free Kirchhoff plate on the half-space, γ = 300, central load, the edge lifts off, formulation 3",
        source: Source::Example("ex32-point-g300"),
    },
    Case {
        name: "kirchhoff-free-4x4",
        benchmark: false,
        purpose: "port: Kirchhoff BFS free plate with lift-off, full model, formulation 3 (order 25)",
        source: Source::Toml(KIRCHHOFF_FREE_4X4),
    },
    Case {
        name: "kirchhoff-free-4x4-f1",
        benchmark: false,
        purpose: "port: the same with formulation 1 (order 225); same result as kirchhoff-free-4x4",
        source: Source::Toml(KIRCHHOFF_FREE_4X4_F1),
    },
    Case {
        name: "mindlin-lumped-4x4",
        benchmark: false,
        purpose: "port: Mindlin Q8 free plate, lumped Winkler flexibility, formulation 3 (order 25)",
        source: Source::Toml(MINDLIN_LUMPED_4X4),
    },
    Case {
        name: "navier-bilateral-8x8",
        benchmark: false,
        purpose: "port: simply supported Kirchhoff plate on bilateral Winkler, uniform load, no LCP",
        source: Source::Toml(NAVIER_BILATERAL_8X8),
    },
    Case {
        name: "kirchhoff-l-graded",
        benchmark: false,
        purpose: "port: Kirchhoff BFS L-shaped plate, graded mesh.size grid with a refined corner, soil zone, tensionless Winkler, whole plate",
        source: Source::Toml(KIRCHHOFF_L_GRADED),
    },
    Case {
        name: "mindlin-opening",
        benchmark: false,
        purpose: "port: Mindlin Q8 plate with an opening and a thickened zone, 8 × 8, quarter model about x = y = 0.5",
        source: Source::Toml(MINDLIN_OPENING),
    },
    Case {
        name: "kirchhoff-cap-piles",
        benchmark: false,
        purpose: "port: Kirchhoff pile cap on four compression-only piles between nodes, no soil, point column with base moments, diagonal wall; one pile lifts off (order 4)",
        source: Source::Toml(KIRCHHOFF_CAP_PILES),
    },
    Case {
        name: "piled-raft-wind",
        benchmark: false,
        purpose: "port: Mindlin piled raft (example piled-raft, wind combination, nx = ny = 12): soil and pile rows in one LCP, footprint columns with moments, a wall",
        source: Source::Toml(PILED_RAFT_WIND),
    },
];

/// Benchmark scenes that the engine cannot run yet: listed in the manifest as pending, no
/// files. When the engine starts running one, [`check`] fails and asks for it to become a case.
/// (Empty since the half-space foundation landed.)
pub const PENDING: &[&str] = &[];

/// Every golden case, benchmarks first.
pub fn cases() -> &'static [Case] {
    CASES
}
