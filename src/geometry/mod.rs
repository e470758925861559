//! Plane geometry of a raft: rectilinear polygons (outline, openings, zones: [`polygon`]) and
//! the graded grid lines through their corners ([`grid`]). The scene checks its polygons here;
//! the model builds its mesh from them ([`crate::model`]); nothing downstream of the model reads
//! a polygon again except the reports that draw the outline. The basic control perimeter of
//! punching under a column (EN 1992-1-1 §6.4.2) and the integral of a contact-pressure field
//! over the region it encloses are in [`perimeter`].

pub mod grid;
pub mod perimeter;
pub mod polygon;

pub use polygon::{Location, Point, Polygon, PolygonError};
