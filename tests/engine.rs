//! Engine-level tests: invariants, formulation agreement, the CLI.

mod common;

#[path = "engine/formulations.rs"]
mod formulations;
#[path = "engine/invariants.rs"]
mod invariants;
#[path = "engine/sampling.rs"]
mod sampling;
