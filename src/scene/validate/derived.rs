//! Derived quantities (D, D/h², shear stiffness, areas, foundation stiffness, load resultants)
//! finite and within 1e±150, the error naming the input key that moves them furthest.

use super::*;

/// The derived quantities of [`derived`], for a scene whose individual values passed.
pub(super) fn check_derived(s: &Scene, hx: f64, hy: f64, layout: &crate::model::Layout) -> Res {
    let p = &s.plate;
    let (lx, ly) = (p.lx, p.ly);
    // every zone's rigidity representable too
    for m in layout.materials.iter().skip(1) {
        let d = crate::scene::flexural_rigidity(m.young, m.thickness, m.poisson);
        let et = [("zone.young", m.young, 1.0), ("zone.thickness", m.thickness, 3.0)];
        derived(d, "the flexural rigidity of a zone", "D = E t³/(12(1 − ν²))", &et)?;
        derived(d / hx.min(hy).powi(2), "the element bending stiffness of a zone", "D/h²", &et)?;
    }
    let (t, e, nu) = (p.thickness, p.young, p.poisson);
    let geo = [("plate.lx", lx, 1.0), ("plate.ly", ly, 1.0)];
    derived(lx * ly, "the plate area", "lx·ly", &geo)?;
    derived(hx * hy, "the element area", "(lx/nx)·(ly/ny)", &geo)?;
    let d = crate::scene::flexural_rigidity(e, t, nu);
    let et = [("plate.young", e, 1.0), ("plate.thickness", t, 3.0)];
    derived(d, "the flexural rigidity", "D = E t³/(12(1 − ν²))", &et)?;
    let h2 = hx.min(hy).powi(2);
    derived(d / h2, "the element bending stiffness", "D/h²", &[et[0], et[1], ("plate.lx", lx, 2.0)])?;
    if p.theory == Theory::Mindlin {
        let shear = p.shear_factor * e / (2.0 * (1.0 + nu)) * t;
        derived(
            shear,
            "the shear stiffness",
            "κ G t = κ E t/(2(1 + ν))",
            &[("plate.young", e, 1.0), ("plate.thickness", t, 1.0)],
        )?;
    }
    let f = &s.foundation;
    match f.model {
        FoundationModel::Winkler => {
            let k = [("foundation.modulus", f.modulus, 1.0), ("plate.lx", lx, 2.0)];
            derived(f.modulus * hx * hy, "the foundation stiffness of an element", "k·hx·hy", &k)?;
            derived(f.modulus * lx * ly, "the foundation stiffness of the plate", "k·lx·ly", &k)?;
        }
        FoundationModel::HalfSpace => {
            let es = f.young / (1.0 - f.poisson * f.poisson);
            let k = [("foundation.young", f.young, 1.0), ("plate.lx", lx, 1.0)];
            derived(es * hx.min(hy), "the half-space stiffness of an element", "E_s h/(1 − ν_s²)", &k)?;
            derived(es * lx.max(ly), "the half-space stiffness of the plate", "E_s L/(1 − ν_s²)", &k)?;
        }
        FoundationModel::None => {}
    }
    if let Some(Load::Uniform { pressure }) = s.self_weight() {
        derived(
            pressure * lx * ly,
            "the self-weight of the plate",
            "ρ g t·lx·ly",
            &[("plate.density", p.density, 1.0), ("gravity", s.gravity, 1.0), ("plate.lx", lx, 2.0)],
        )?;
    }
    for (i, load) in s.loads.iter().enumerate() {
        let k = |f: &str| format!("load[{i}].{f}");
        match *load {
            Load::Point { force, .. } => {
                derived(force, "the point force", "P", &[(&k("force"), force, 1.0)])?;
            }
            Load::Uniform { pressure } => derived(
                pressure * lx * ly,
                "the resultant of the uniform pressure",
                "p·lx·ly",
                &[(&k("pressure"), pressure, 1.0), ("plate.lx", lx, 2.0)],
            )?,
            Load::Patch { x, y, pressure } => derived(
                pressure * (x[1] - x[0]) * (y[1] - y[0]),
                "the resultant of the patch pressure",
                "p·(x1 − x0)·(y1 − y0)",
                &[(&k("pressure"), pressure, 1.0), (&k("x"), x[1] - x[0], 2.0)],
            )?,
            Load::EdgeMoment { edge, moment } => {
                let (len_key, len) = if matches!(edge, Edge::XMinus | Edge::XPlus) {
                    ("plate.ly", ly)
                } else {
                    ("plate.lx", lx)
                };
                derived(
                    moment * len,
                    "the resultant of the edge moment",
                    "m·(edge length)",
                    &[(&k("moment"), moment, 1.0), (len_key, len, 1.0)],
                )?
            }
            Load::Line { from, to, force } => {
                let len = (to[0] - from[0]).hypot(to[1] - from[1]);
                let f = force[0].abs().max(force[1].abs());
                derived(
                    f * len,
                    "the resultant of the line load",
                    "f·(line length)",
                    &[(&k("force"), f, 1.0), (&k("to"), len, 1.0)],
                )?
            }
        }
    }
    for (i, c) in s.columns.iter().enumerate() {
        if c.force != 0.0 {
            derived(c.force, "the column force", "F", &[(&format!("column[{i}].force"), c.force, 1.0)])?;
        }
    }
    for (i, pile) in s.piles.iter().enumerate() {
        derived(
            pile.stiffness,
            "the pile stiffness",
            "k",
            &[(&format!("pile[{i}].stiffness"), pile.stiffness, 1.0)],
        )?;
    }
    Ok(())
}
