//! Reports: the result JSON of SCENES.md, a VTK file for ParaView, SVG plots.
//!
//! [`RunResult`] ([`crate::result`], re-exported here) is the contract between the engine and
//! every report: the engine fills it, the modules below only read it. They compute no physics:
//! the contact indicator, area and boundary are post-processing ([`crate::post::contact`],
//! [`crate::post::contour`], re-exported here as [`contour`]).
//!
//! | module | what it writes |
//! |---|---|
//! | [`json`] | the result JSON of `SCENES.md` (schema 1) |
//! | [`vtk`] | a legacy ASCII `.vtk` grid of the [`VertexGrid`] for ParaView (structured; unstructured, plate cells only, for a shaped plate) |
//! | [`svg`] | hand-written SVG figures: profiles, the contact map, colour maps of the fields, a generic line plot |
//! | [`write`](mod@write) | all of the above into a directory, atomically |
//! | [`sample`] | a synthetic [`RunResult`] for tests, examples and documentation |
//! | [`text`] | the readable summary printed by `tensionless run` |
//! | [`html`] | `report.html`: one static page with the tables and every figure inlined |
//!
//! Conventions: an lx × ly plate occupies `[-lx/2, lx/2] × [-ly/2, ly/2]`, an outline scene its
//! own coordinates (`RunResult::plate_origin`, `RunResult::plate`: its bounding box; the grid's
//! cell mask, [`VertexGrid::cells`], says which cells are plate), `w` is positive toward the
//! foundation (down), `reaction ≥ 0` is compression, `gap ≥ 0` is lift-off.
#![warn(missing_docs)]

pub mod csv;
pub mod design;
pub mod document;
pub mod html;
pub mod input;
pub mod json;
pub mod overlay;
pub mod sample;
pub mod svg;
pub mod vtk;
pub mod write;

pub use write::write_outputs;

pub mod text;

pub use crate::post::contour;
pub use crate::post::{contact_summary, tension_summary};
pub use crate::result::*;
