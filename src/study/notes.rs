//! The prose of a study report: the one-line description of the scene, the rule that gives
//! ny from n, and the remarks on the whole study (runs without LCP, where the reference comes
//! from).

use super::*;

/// One sentence describing the scene.
pub(super) fn describe(scene: &Scene) -> String {
    let p = &scene.plate;
    let f = &scene.foundation;
    let found = match f.model {
        FoundationModel::None => "no foundation".to_string(),
        FoundationModel::Winkler => {
            let kbar = f.modulus * (p.lx.max(p.ly) / 2.0).powi(4) / p.flexural_rigidity();
            format!(
                "{} Winkler foundation k = {} (k a⁴/D = {:.4} with a = half the longer side), {} interpolation",
                f.contact,
                crate::report::svg::format_number(f.modulus, 6),
                kbar,
                f.interpolation
            )
        }
        FoundationModel::HalfSpace => format!("{} half-space", f.contact),
    };
    let supports = if scene.supports.is_empty() {
        "free edges".to_string()
    } else {
        scene.supports.iter().map(|s| format!("{:?} {}", s.at, s.kind)).collect::<Vec<_>>().join(", ")
    };
    let loads: Vec<String> = scene
        .loads
        .iter()
        .map(|l| match l {
            Load::Point { x, y, force } => format!("point {force} at ({x}, {y})"),
            Load::Uniform { pressure } => format!("uniform {pressure}"),
            Load::Patch { x, y, pressure } => format!("patch {pressure} on {x:?} × {y:?}"),
            Load::EdgeMoment { edge, moment } => format!("edge moment {moment} on {edge}"),
            Load::Line { from, to, force } => format!("line {force:?} from {from:?} to {to:?}"),
        })
        .chain(scene.columns.iter().map(|c| format!("column {} {} at {:?}", c.name, c.force, c.at)))
        .collect();
    format!(
        "{} plate {} × {}, t = {}, E = {}, ν = {}; {}; {}; loads: {}",
        p.theory,
        p.lx,
        p.ly,
        p.thickness,
        crate::report::svg::format_number(p.young, 6),
        p.poisson,
        supports,
        found,
        loads.join(", ")
    )
}

/// How ny follows n (module docs of [`super`], "Meshes").
pub(super) fn mesh_rule(scene: &Scene) -> String {
    let (nx0, ny0) = (scene.mesh.nx, scene.mesh.ny);
    format!(
        "nx = n, ny = max(1, round(n · {ny0}/{nx0})) (the scene's own {nx0} × {ny0} mesh ratio){}",
        if scene.mesh.symmetry.mirrors_x() || scene.mesh.symmetry.mirrors_y() {
            ", rounded up to even along a mirrored axis"
        } else {
            ""
        }
    )
}

/// The remarks on the whole study: rows that stand for every formulation (no LCP), and the
/// exact reference `exact` (with the beam solution `beam` when it is the beam).
pub(super) fn notes(
    rows: &[StudyRow],
    exact: Option<&Reference>,
    beam: Option<&BeamSolution>,
) -> Vec<String> {
    let mut notes = Vec::new();
    if rows.iter().any(|r| r.solved.as_ref().is_some_and(|s| s.formulation.is_none())) {
        notes.push(
            "Some meshes needed no LCP (bilateral contact, no foundation, or a bilateral solution in \
             compression everywhere): one row per mesh stands for every formulation and solver."
                .into(),
        );
    }
    match exact {
        Some(Reference::Navier) => notes.push(
            "Reference: the Navier double series (simply supported rectangle, uniform load; src/analytical/navier.rs)."
                .into(),
        ),
        Some(_) => {
            let b = beam.expect("the beam reference");
            notes.push(format!(
                "Reference: the exact {} beam (ν = 0: the plate bends cylindrically; EI = D b, k = K b; \
                 src/analytical/beam_winkler.rs){}. `lift_off.x` is the first sign change of the FEM \
                 deflection w_h(x, 0) along the axis; its error is relative to the length of the contact stretch.",
                if b.beam.shear.is_finite() { "Timoshenko (S = κ G t b)" } else { "Euler–Bernoulli" },
                match b.lift_off_points().as_slice() {
                    [x] => format!(", lift-off point x_c = {x:.6}"),
                    _ => String::new(),
                }
            ));
        }
        None => {}
    }
    notes
}
