//! Plane geometry of a raft: rectilinear polygons (outline, openings, zones: [`polygon`]) and
//! the graded grid lines through their corners ([`grid`]). The scene checks its polygons here;
//! the model builds its mesh from them ([`crate::model`]); nothing downstream of the model reads
//! a polygon again except the reports that draw the outline.

pub mod grid;
pub mod polygon;

pub use polygon::{Location, Point, Polygon, PolygonError};
