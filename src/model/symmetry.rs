//! Mirror symmetry: which part of the plate is modelled, and how fields map back.
//!
//! A scene is mirror-symmetric about the plane $x = c$ (c the centre of the outline's bounding
//! box; 0 for an `lx`/`ly` plate) when its geometry — outline, openings, zones, soil zones and
//! hence the grid ([`super::layout`]) — its supports and its loads are. Then the half $x \ge c$ is
//! modelled with the symmetry condition that every DOF odd in $x$ vanishes on $x = c$
//! ($\theta_x$ for Mindlin; $w_{,x}$, $w_{,xy}$ for Kirchhoff). Fields of the full plate follow
//! from the mirror: $w, m_x, m_y, q_y, \theta_y$ are even in $x - c$; $\theta_x, m_{xy}, q_x$ are
//! odd. Likewise for $y = c_y$ (with $m_{xy}$, $q_y$, $\theta_y$ odd in $y$). The planes are always
//! axis-parallel: an L-shaped raft symmetric only about its diagonal is modelled whole.

use super::layout::Layout;
use crate::scene::{Scene, Symmetry};

/// The resolved symmetry of a model: which mirror planes are used, and where.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Mirror {
    /// the plane x = cx is a symmetry plane (model x ≥ cx)
    pub x: bool,
    /// the plane y = cy is a symmetry plane (model y ≥ cy)
    pub y: bool,
    /// position of the x mirror plane (the bounding box's centre; 0 for an lx/ly plate)
    pub cx: f64,
    /// position of the y mirror plane
    pub cy: f64,
}

impl Mirror {
    /// "none" | "x" | "y" | "xy"
    pub fn name(&self) -> &'static str {
        match (self.x, self.y) {
            (false, false) => "none",
            (true, false) => "x",
            (false, true) => "y",
            (true, true) => "xy",
        }
    }
    /// The share of the full plate's point item at (x, y) (a point load, a column, a pile) that
    /// the modelled part takes: 1 inside it, ½ on one mirror plane, ¼ on both (within `tol`), and
    /// `None` in the mirrored-away part, whose items are the images of modelled ones.
    pub fn share(&self, x: f64, y: f64, tol: f64) -> Option<f64> {
        let mut f = 1.0;
        for (on, c, v) in [(self.x, self.cx, x), (self.y, self.cy, y)] {
            if !on {
                continue;
            }
            if v < c - tol {
                return None;
            }
            if (v - c).abs() <= tol {
                f *= 0.5;
            }
        }
        Some(f)
    }
    /// Number of copies of the modelled part in the full plate.
    pub fn copies(&self) -> f64 {
        (if self.x { 2.0 } else { 1.0 }) * (if self.y { 2.0 } else { 1.0 })
    }
}

/// The symmetry to model: an explicit choice is taken as it is (the scene validation has
/// checked it); `auto` uses every plane about which the geometry, supports and loads are
/// symmetric (with `nx`/`ny`, an even count along the mirrored axis).
pub fn resolve(scene: &Scene, layout: &Layout) -> Mirror {
    let [cx, cy] = layout.centre;
    let (x, y) = match scene.mesh.symmetry {
        Symmetry::None => (false, false),
        Symmetry::X => (true, false),
        Symmetry::Y => (false, true),
        Symmetry::Xy => (true, true),
        Symmetry::Auto => (
            layout.symmetric.0 && scene.mirror_violation(true, cx).is_none(),
            layout.symmetric.1 && scene.mirror_violation(false, cy).is_none(),
        ),
    };
    Mirror { x, y, cx, cy }
}
