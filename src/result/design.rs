//! Columns, piles and the design outputs of the result JSON (`columns`, `piles`, `design`).

use serde::Serialize;
use std::collections::BTreeMap;

/// What a column applies and what it meets (`columns.<name>`; docs/method/columns-and-piles.md).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct ColumnOut {
    /// the column's axis `[x, y]`
    pub at: [f64; 2],
    /// the footprint `[bx, by]` (absent: a point column)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub size: Option<[f64; 2]>,
    /// the force applied (after the combination's factors), onto the foundation
    pub force: f64,
    /// the base moments applied `[mx, my]` (toward +x, toward +y)
    pub moment: [f64; 2],
    /// the deflection at the axis
    pub w: f64,
    /// the slopes at the axis `[θx, θy]` (w_,x and w_,y; Mindlin: the rotations of the normal)
    pub rotation: [f64; 2],
    /// the mean soil pressure under the footprint (the pressure at the axis for a point column)
    pub mean_pressure: f64,
    /// the plate's moments averaged over the footprint `[mx, my, mxy]` (absent for a point
    /// column, whose peak moment grows without bound as the mesh is refined)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub footprint_moments: Option<[f64; 3]>,
    /// the plate's moments at the footprint's faces, each averaged along its face:
    /// `[mx at x = x0, mx at x = x1, my at y = y0, my at y = y1]` (absent for a point column)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub face_moments: Option<[f64; 4]>,
    /// the punching load V = F − (soil reaction + pile forces inside the control perimeter)
    pub punching_load: f64,
    /// how the punching load was obtained
    pub punching: PunchingOut,
}

/// The control perimeter of a column's punching check (EN 1992-1-1 §6.4.2, §6.4.4).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct PunchingOut {
    /// the perimeter's distance from the footprint (`design.punching_distance`, or 2 d with
    /// d = 0.9 t of the plate at the column)
    pub distance: f64,
    /// where `distance` came from: `design.punching_distance` or `2 d, d = 0.9 t`
    pub distance_source: String,
    /// the perimeter's length u₁ = 2 (bx + by) + 2 π a (the full one: a perimeter that reaches
    /// off the plate is not shortened here)
    pub perimeter: f64,
    /// the area of the control region that is plate
    pub area: f64,
    /// the soil reaction inside the control region
    pub soil_reaction: f64,
    /// the forces of the piles whose heads are inside it
    pub pile_load: f64,
}

/// `design` (the engineer's view, docs/scenes.md "Design outputs"): Wood–Armer design moments,
/// bearing utilisation and differential settlement of one run.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct DesignOut {
    /// the largest Wood–Armer design moment of each face and direction over the plate
    /// ([`crate::post::wood_armer`]), keyed `mx_bottom`, `my_bottom`, `mx_top`, `my_top` (top:
    /// hogging magnitudes); empty without a vertex grid
    pub wood_armer: BTreeMap<String, ExtremeAt>,
    /// the bearing check against `foundation.allowable` (absent when no allowable applies to
    /// this run: none given, or the combination is not in `foundation.allowable_group`)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bearing: Option<BearingOut>,
    /// the differential settlement between the columns, or without columns between the probes
    /// (absent with fewer than two)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub settlement: Option<SettlementOut>,
}

/// A largest value over the plate and the vertex where it occurs (the first in grid order on a
/// tie).
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Default)]
pub struct ExtremeAt {
    /// the value
    pub max: f64,
    /// the vertex `[x, y]`
    pub at: [f64; 2],
}

/// `design.bearing`: the contact pressure against the allowable bearing pressure
/// ([`crate::post::bearing`]).
#[derive(Debug, Clone, Copy, Serialize, PartialEq, Default)]
pub struct BearingOut {
    /// `foundation.allowable`, the scene's pressure units
    pub allowable: f64,
    /// the largest utilisation pressure / allowable over the plate's vertices
    pub max_utilisation: f64,
    /// where it occurs `[x, y]`
    pub at: [f64; 2],
    /// the pressure there
    pub max_pressure: f64,
    /// the area where the utilisation exceeds 1 (marching squares on utilisation − 1)
    pub area_exceeding: f64,
    /// that area / the plate's area
    pub fraction_exceeding: f64,
}

/// `design.settlement`: the differential settlement between named points
/// ([`crate::post::settlement`]).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct SettlementOut {
    /// `"columns"` (their `w`) or `"probes"` (their `w`, when the scene has no columns)
    pub between: String,
    /// the pair with the largest |Δw|
    pub max_difference: SettlementPair,
    /// the pair with the largest angular distortion |Δw| / L
    pub max_distortion: SettlementPair,
}

/// Two points' differential settlement.
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct SettlementPair {
    /// the two names, in scene order
    pub between: [String; 2],
    /// |w_a − w_b|
    pub difference: f64,
    /// their distance L in plan
    pub distance: f64,
    /// the angular distortion |w_a − w_b| / L
    pub distortion: f64,
}

/// A pile's answer (`piles.<name>`).
#[derive(Debug, Clone, Serialize, PartialEq, Default)]
pub struct PileOut {
    /// the head's position `[x, y]`
    pub at: [f64; 2],
    /// the axial force, positive in compression
    pub force: f64,
    /// the head deflection (positive toward the foundation: a compressed pile has w > 0)
    pub w: f64,
    /// carries force: always for a pile with `tension = true`; for a compression-only pile,
    /// force > 0 (false means force exactly 0: it has lifted off)
    pub active: bool,
    /// force / capacity in compression, −force / tension_capacity in tension (absent when that
    /// capacity is not given)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub utilisation: Option<f64>,
    /// the pile's axial stiffness
    pub stiffness: f64,
    /// whether it also pulls
    pub tension: bool,
}
