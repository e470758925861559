//! Verification tests named after their sources (pmsim style): each module opens with the
//! citation, the goal, the mesh, the parameters and the tolerance with its reason.
//! VALIDATION.md is the catalogue of these cases.

mod common;

#[path = "verification/columns_and_piles.rs"]
mod columns_and_piles;
#[path = "verification/geometry_rafts.rs"]
mod geometry_rafts;
#[path = "verification/navier_ss_winkler.rs"]
mod navier_ss_winkler;
#[path = "verification/silva2001_ex31_beam.rs"]
mod silva2001_ex31_beam;
#[path = "verification/silva2001_ex31_table1.rs"]
mod silva2001_ex31_table1;
#[path = "verification/silva2001_ex32_edge_pressure.rs"]
mod silva2001_ex32_edge_pressure;
#[path = "verification/silva2001_ex32_half_space.rs"]
mod silva2001_ex32_half_space;
#[path = "verification/silva2001_ex32_pressure_variants.rs"]
mod silva2001_ex32_pressure_variants;
#[path = "verification/silva2001_ex33_contact.rs"]
mod silva2001_ex33_contact;
