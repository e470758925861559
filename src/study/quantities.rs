//! The quantities of interest of a study run: their names, values and error floors (module docs
//! of [`super`]).

use super::*;

/// The quantity names of a scene, in report order; `lift_off`: the scene is a beam with one
/// lift-off point (the quantity `lift_off.x`).
pub(super) fn quantity_names(scene: &Scene, lift_off: bool) -> Vec<String> {
    let with_foundation = scene.foundation.model != FoundationModel::None;
    let mut names = Vec::new();
    for p in &scene.probes {
        names.push(format!("{}.w", p.name));
        if with_foundation {
            names.push(format!("{}.reaction", p.name));
        }
        names.push(format!("{}.mx", p.name));
    }
    names.push("max_deflection".into());
    if with_foundation && scene.foundation.contact == Contact::Tensionless {
        names.push("contact_area".into());
    }
    if lift_off {
        names.push("lift_off.x".into());
    }
    names
}

pub(super) fn quantity_values(scene: &Scene, a: &Analysis, r: &RunResult, lift_off: bool) -> Vec<f64> {
    let with_foundation = scene.foundation.model != FoundationModel::None;
    let mut v = Vec::new();
    for p in &scene.probes {
        let o = &r.probes[&p.name];
        v.push(o.w);
        if with_foundation {
            v.push(o.reaction);
        }
        v.push(o.mx);
    }
    v.push(r.summary.max_deflection);
    if with_foundation && scene.foundation.contact == Contact::Tensionless {
        v.push(r.summary.contact_area);
    }
    if lift_off {
        v.push(fem_lift_off(scene, a));
    }
    v
}

/// The lift-off point of a beam-like FEM solution ([`Solved::lift_off_point`]).
pub(super) fn fem_lift_off(scene: &Scene, a: &Analysis) -> f64 {
    Solved::new(&a.model, &a.system, &a.fields, true).lift_off_point(scene.plate.lx, scene.mesh.nx)
}

/// Floors of the relative errors, from the finest run (module docs).
pub(super) fn quantity_scales(scene: &Scene, names: &[String], r: &RunResult) -> Vec<f64> {
    let amax = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let w = amax(&r.grid.w).max(r.summary.max_deflection.abs());
    let reac = r.summary.max_reaction.abs();
    let mx = amax(&r.grid.mx);
    let area = 1e-3 * scene.plate.lx * scene.plate.ly;
    let contact_length = r.summary.contact_area / scene.plate.ly;
    names
        .iter()
        .map(|n| {
            let s = if n.ends_with(".w") || n == "max_deflection" {
                w
            } else if n.ends_with(".reaction") {
                reac
            } else if n.ends_with(".mx") {
                mx
            } else if n == "lift_off.x" {
                if contact_length > 0.0 {
                    contact_length
                } else {
                    scene.plate.lx / 2.0
                }
            } else {
                area
            };
            if s > 0.0 {
                s
            } else {
                f64::MIN_POSITIVE
            }
        })
        .collect()
}
