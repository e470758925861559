//! Plausibility checks of a finished run: rules of thumb that flag a scene whose answer is
//! certified but probably not what the user meant to model (a 1 mm raft, a density in kg/m³
//! with forces in kN, a 1 × 1 mesh). Each warning names the number that triggered it and the
//! rule, so it can be checked by hand; a warning never changes the result and never blocks it
//! (docs/scenes.md, "Plausibility warnings").
//!
//! The rules, with $w$ the deflection, $t$ the plate's thickness, $L$ the shorter side of the
//! plate's bounding box and $h$ an element's side:
//!
//! | rule | why |
//! |---|---|
//! | $\max\|w\| \le t$ and $\max\|w\| \le L/50$ | the plate theories are linear: small deflections, $w \ll t$ |
//! | self-weight $\le 100 \times$ the applied loads | a density in the wrong unit (kg/m³ with kN) weighs 1000× |
//! | unit weight $\rho g \le 100$ kN/m³, self-weight pressure $\le 250$ kPa, contact pressure $\le 10$ MPa | the usual range, checked only when `[units]` names known units |
//! | at least 4 elements across the plate and across the contact zone | fewer cannot represent a bending moment's variation |
//! | Mindlin: $h \le 20\,t$; Kirchhoff: $h \ge t/5$ | outside, the element's theory is out of its range (thin-plate locking; thick-plate shear) |
//! | lifted area $\le 50\,\%$ | a plate mostly off its foundation is worth a second look at the loads and supports |
//!
//! (The point-load rule, a peak moment under a concentrated force, is in [`super::report`].)

use crate::model::Model;
use crate::report::RunResult;
use crate::scene::{Contact, FoundationModel, Scene, Theory};

/// The prefix of every plausibility warning (the other warnings are about the solve).
pub const PREFIX: &str = "plausibility:";

/// Largest deflection as a fraction of the span: L/50.
pub const SPAN_RATIO: f64 = 50.0;
/// Self-weight above this multiple of the applied loads is flagged.
pub const SELF_WEIGHT_RATIO: f64 = 100.0;
/// Fewest elements across the plate and across the contact zone.
pub const MIN_ELEMENTS_ACROSS: f64 = 4.0;
/// Mindlin: largest element side over thickness.
pub const MINDLIN_MAX_H_OVER_T: f64 = 20.0;
/// Kirchhoff: smallest element side over thickness.
pub const KIRCHHOFF_MIN_H_OVER_T: f64 = 0.2;
/// Lifted fraction of the plate above which the answer is flagged.
pub const MAX_LIFTED_FRACTION: f64 = 0.5;
/// Usual upper limit of a unit weight ρ g, kN/m³ (steel: 78.5).
pub const MAX_UNIT_WEIGHT_KN_M3: f64 = 100.0;
/// Usual upper limit of a plate's self-weight pressure, kPa (10 m of concrete).
pub const MAX_SELF_WEIGHT_KPA: f64 = 250.0;
/// Usual upper limit of a contact pressure, kPa (the allowable bearing pressure of sound rock).
pub const MAX_CONTACT_KPA: f64 = 10_000.0;

/// A length unit's size in metres, for the names the usual-range checks know.
fn metres(name: &str) -> Option<f64> {
    Some(match name {
        "m" => 1.0,
        "cm" => 0.01,
        "mm" => 0.001,
        "km" => 1000.0,
        "ft" => 0.3048,
        "in" => 0.0254,
        _ => return None,
    })
}

/// A force unit's size in kN, for the names the usual-range checks know.
fn kilonewtons(name: &str) -> Option<f64> {
    Some(match name {
        "N" => 0.001,
        "kN" => 1.0,
        "MN" => 1000.0,
        "lbf" => 0.004_448_221_615_260_5,
        "kip" => 4.448_221_615_260_5,
        "tf" => 9.806_65,
        _ => return None,
    })
}

/// `v` to 6 significant digits (the reports' format, [`crate::report::svg::format_number`]) in
/// the scene's units, with the unit name when it has one.
fn with_unit(scene: &Scene, v: f64, quantity: &str) -> String {
    format!("{}{}", crate::report::svg::format_number(v, 6), scene.units.suffix(quantity))
}

/// The plausibility warnings of a finished run.
pub fn warnings(scene: &Scene, model: &Model, r: &RunResult, self_weight: f64, applied: f64) -> Vec<String> {
    let mut out = Vec::new();
    let mut warn = |s: String| out.push(format!("{PREFIX} {s}"));
    let s = &r.summary;
    let t_min = model.materials.iter().map(|m| m.thickness).fold(f64::INFINITY, f64::min);
    let t_max = model.materials.iter().map(|m| m.thickness).fold(0.0, f64::max);
    let span = scene.plate.lx.min(scene.plate.ly);
    let w_max = s.max_deflection.abs().max(s.min_deflection.abs());
    if w_max.is_finite() && w_max > t_min {
        warn(format!(
            "the largest deflection |w| = {} exceeds the plate's thickness t = {} (rule: |w| ≤ t; \
             the plate theories are linear, for deflections small against the thickness): check \
             the thickness, the moduli and the loads, and their units",
            with_unit(scene, w_max, "length"),
            with_unit(scene, t_min, "length")
        ));
    } else if w_max.is_finite() && w_max > span / SPAN_RATIO {
        warn(format!(
            "the largest deflection |w| = {} exceeds span/{SPAN_RATIO} = {} (rule: |w| ≤ L/{SPAN_RATIO}, \
             L = {} the shorter side of the plate's bounding box): check the moduli and the loads, \
             and their units",
            with_unit(scene, w_max, "length"),
            with_unit(scene, span / SPAN_RATIO, "length"),
            with_unit(scene, span, "length")
        ));
    }
    if self_weight > 0.0 && self_weight > SELF_WEIGHT_RATIO * applied.abs() && applied != 0.0 {
        warn(format!(
            "the self-weight {} is {:.0}× the applied loads {} (rule: at most {SELF_WEIGHT_RATIO}×): \
             check plate.density and gravity, and their units (a density in kg/m³ with forces in kN \
             weighs 1000× too much: use t/m³)",
            with_unit(scene, self_weight, "force"),
            self_weight / applied.abs(),
            with_unit(scene, applied, "force")
        ));
    }
    // the usual ranges, in SI, when the scene names units the checks know
    if let (Some(m), Some(kn)) = (metres(&scene.units.length), kilonewtons(&scene.units.force)) {
        let kpa = kn / (m * m);
        let densities = model.densities.iter().copied().fold(0.0, f64::max);
        let unit_weight = densities * scene.gravity * kn / (m * m * m);
        if unit_weight > MAX_UNIT_WEIGHT_KN_M3 {
            warn(format!(
                "the unit weight ρ g = {} {}/{}³ (= {:.4} kN/m³) is above any building material's \
                 (rule: ≤ {MAX_UNIT_WEIGHT_KN_M3} kN/m³; steel 78.5, concrete 25): is plate.density \
                 in kg/m³ while forces are in {}? Use the mass unit of force/acceleration (t/m³ with kN)",
                crate::report::svg::format_number(densities * scene.gravity, 6),
                scene.units.force,
                scene.units.length,
                unit_weight,
                scene.units.force
            ));
        }
        let sw_pressure = model
            .materials
            .iter()
            .zip(&model.densities)
            .map(|(mat, rho)| rho * scene.gravity * mat.thickness)
            .fold(0.0, f64::max);
        if sw_pressure * kpa > MAX_SELF_WEIGHT_KPA {
            warn(format!(
                "the plate's self-weight pressure ρ g t = {} (= {:.4} kPa) is outside the usual range \
                 (rule: ≤ {MAX_SELF_WEIGHT_KPA} kPa, 10 m of concrete): check plate.density, gravity \
                 and the thickness, and their units",
                with_unit(scene, sw_pressure, "pressure"),
                sw_pressure * kpa
            ));
        }
        if s.max_reaction * kpa > MAX_CONTACT_KPA {
            warn(format!(
                "the largest contact pressure {} (= {:.4} kPa) is outside the usual range \
                 (rule: ≤ {MAX_CONTACT_KPA} kPa, the allowable pressure of sound rock): check the \
                 loads and the units",
                with_unit(scene, s.max_reaction, "pressure"),
                s.max_reaction * kpa
            ));
        }
    }
    // elements across the plate: the grid's cells along each axis (over the full plate)
    let copies_x = if model.mirror.x { 2 } else { 1 };
    let copies_y = if model.mirror.y { 2 } else { 1 };
    let across_x = 1 + model.elements.iter().map(|e| e.ix).max().unwrap_or(0);
    let across_y = 1 + model.elements.iter().map(|e| e.iy).max().unwrap_or(0);
    let (nx, ny) = (across_x * copies_x, across_y * copies_y);
    if (nx.min(ny) as f64) < MIN_ELEMENTS_ACROSS {
        warn(format!(
            "the mesh has {nx} × {ny} elements over the plate (rule: at least {MIN_ELEMENTS_ACROSS} \
             across each side; fewer cannot represent how the moments vary): refine the mesh"
        ));
    }
    // elements across the contact zone: the side of a square of the contact area, in elements
    let unilateral = scene.foundation.contact == Contact::Tensionless
        && scene.foundation.model != FoundationModel::None
        && !model.contact_nodes.is_empty();
    if unilateral && s.contact_area > 0.0 && s.contact_fraction < 1.0 {
        let cells = model.elements.len() as f64 * model.mirror.copies();
        let mean_area = s.plate_area / cells;
        let across = (s.contact_area / mean_area).sqrt();
        if across < MIN_ELEMENTS_ACROSS {
            warn(format!(
                "the contact zone ({} of the plate's {}) is about {across:.1} elements across \
                 (rule: at least {MIN_ELEMENTS_ACROSS}; √(contact area / mean element area)): the \
                 contact zone and the pressure in it are not resolved, refine the mesh",
                with_unit(scene, s.contact_area, "area"),
                with_unit(scene, s.plate_area, "area")
            ));
        }
    }
    if unilateral && 1.0 - s.contact_fraction > MAX_LIFTED_FRACTION {
        warn(format!(
            "{:.1} % of the plate lifts off the foundation (rule: at most {:.0} %): the answer is \
             certified, but check the loads, their signs and the supports",
            100.0 * (1.0 - s.contact_fraction),
            100.0 * MAX_LIFTED_FRACTION
        ));
    }
    // the element's theory and its range: h against the element's own thickness
    let thickness = |lo: f64, hi: f64| {
        if lo == hi {
            format!("t = {}", with_unit(scene, lo, "length"))
        } else {
            format!("t from {} to {}", with_unit(scene, lo, "length"), with_unit(scene, hi, "length"))
        }
    };
    let side = |e: &crate::model::Element| e.rect.hx.max(e.rect.hy);
    let ratio = |e: &crate::model::Element| side(e) / model.materials[e.material].thickness;
    match scene.plate.theory {
        Theory::Mindlin => {
            let worst = model.elements.iter().map(ratio).fold(0.0, f64::max);
            if worst > MINDLIN_MAX_H_OVER_T {
                warn(format!(
                    "the largest element side is {worst:.1}× the plate's thickness (rule for \
                     Reissner–Mindlin elements: h ≤ {MINDLIN_MAX_H_OVER_T} t; {}): the plate is thin \
                     for its mesh, refine the mesh or use theory = \"kirchhoff\"",
                    thickness(t_min, t_max)
                ));
            }
        }
        Theory::Kirchhoff => {
            let worst = model.elements.iter().map(ratio).fold(f64::INFINITY, f64::min);
            if worst < KIRCHHOFF_MIN_H_OVER_T {
                warn(format!(
                    "the smallest element side is {worst:.3}× the plate's thickness (rule for \
                     Kirchhoff elements: h ≥ t/5; {}): on that scale the plate is thick and shear \
                     deformation matters, use theory = \"mindlin\"",
                    thickness(t_min, t_max)
                ));
            }
        }
    }
    out
}
