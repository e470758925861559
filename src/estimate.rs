//! `run --estimate-error`: is the mesh fine enough? The scene is solved again on the mesh with
//! half the elements per side (and a quarter, for three levels), and each reported quantity is
//! extrapolated to its mesh limit.
//!
//! # The estimate
//!
//! With mesh sizes $h_1 < h_2 (< h_3)$, $h = 1/n_x$, values $f_1, f_2 (, f_3)$ and the ratio
//! $r = h_2/h_1$ (2 here):
//!
//! * **three levels**, differences of one sign: the observed order $p$ solves
//!   $(f_3 - f_2)/(f_2 - f_1) = (h_3^p - h_2^p)/(h_2^p - h_1^p)$
//!   ([`crate::study::richardson`], which refuses $p < 0.5$ and a sign change: "not asymptotic"),
//!   capped at the element's order on smooth problems ([`element_order`]: a higher observed
//!   order comes from pre-asymptotic data);
//! * **two levels**, or three that do not give an order: the **documented order** $p_d$ of the
//!   problem ([`documented_order`]), labelled as such.
//!
//! The mesh limit is Richardson's $f_\infty = f_1 + (f_1 - f_2)/(r^p - 1)$, and the **estimated
//! error** of the run's value $f_1$ is Roache's grid convergence index
//! $\mathrm{GCI} = F_s\,|f_1 - f_2|/(r^p - 1)$ with the safety factor $F_s = 1.25$ for an
//! observed order and $F_s = 3$ otherwise (P. J. Roache, *Verification and Validation in
//! Computational Science and Engineering*, Hermosa 1998, §5.6; Celik et al., ASME J. Fluids
//! Eng. 130 (2008) 078001). The bare Richardson correction $|f_\infty - f_1|$ is the GCI with
//! $F_s = 1$: it assumes the coarse mesh is already asymptotic, which a tensionless problem on a
//! coarse mesh often is not (ex33 at 10 → 20 → 64: the contact area goes 0.1928, 0.1908, 0.1931),
//! hence the factor.
//!
//! # Documented orders
//!
//! | problem | order $p_d$ | why |
//! |---|---|---|
//! | tensionless contact on a foundation | 1 | the contact boundary is located by nodal contact flags, to within one element: an $O(h)$ error in the region that every field depends on (observed orders 1.5–2 once asymptotic, docs/accuracy-cost.md) |
//! | otherwise, Mindlin Q8 | 2 | nodal moments $O(h^2)$ (docs/method/elements.md §2.7); deflections converge at least as fast |
//! | otherwise, Kirchhoff BFS | 4 for w, reaction, gap; 2 for moments and the rest | docs/method/elements.md (BFS table) |
//!
//! # Quantities without a mesh limit
//!
//! Flagged, not estimated: the Mindlin deflection (and a Winkler reaction, $k w$) at a point
//! load (the shear deflection is logarithmically singular), the moments at a point load (both
//! theories), the summary's maximum deflection and reaction of a Mindlin plate with a point load,
//! and the maximum contact pressure on a half-space (singular at the edge of a contact region).
//! Values that agree on every mesh to $10^{-10}$ of their scale are **mesh-independent**
//! (error 0).

use crate::report::{ErrorEstimate, QuantityError, RunResult};
use crate::run::Options;
use crate::scene::{FoundationModel, Load, Scene, SceneError, Theory};
use crate::Error;

/// Safety factor of the GCI with an observed order.
pub const FS_OBSERVED: f64 = 1.25;
/// Safety factor of the GCI with the documented order.
pub const FS_DOCUMENTED: f64 = 3.0;

/// The documented order of a quantity (`w`, `reaction`, `gap`, `mx`, `contact_area`, …) for the
/// scene's problem (module docs, "Documented orders").
pub fn documented_order(scene: &Scene, field: &str) -> f64 {
    let tensionless = scene.is_unilateral();
    if tensionless {
        1.0
    } else {
        element_order(scene, field)
    }
}

/// The element's order on smooth problems (the documented order without contact, module docs):
/// an observed order above it comes from pre-asymptotic data and is capped to it.
pub fn element_order(scene: &Scene, field: &str) -> f64 {
    match (scene.plate.theory, field) {
        (
            Theory::Kirchhoff,
            "w" | "reaction" | "gap" | "max_deflection" | "min_deflection" | "max_reaction",
        ) => 4.0,
        _ => 2.0,
    }
}

/// Why a quantity has no mesh limit (module docs), or None.
fn singular(scene: &Scene, field: &str, at: Option<[f64; 2]>) -> Option<String> {
    let scale = scene.plate.lx.max(scene.plate.ly);
    let points: Vec<[f64; 2]> = scene
        .loads
        .iter()
        .filter_map(|l| if let Load::Point { x, y, .. } = l { Some([*x, *y]) } else { None })
        .collect();
    let mindlin = scene.plate.theory == Theory::Mindlin;
    let at_load = at.is_some_and(|p| points.iter().any(|q| (p[0] - q[0]).hypot(p[1] - q[1]) <= 1e-9 * scale));
    let winkler = scene.foundation.model == FoundationModel::Winkler;
    match field {
        "w" | "gap" if mindlin && at_load => {
            Some("no mesh limit: the Mindlin deflection under a point load is log-singular".into())
        }
        "reaction" if mindlin && at_load && winkler => {
            Some("no mesh limit: the Winkler reaction k·w under a point load on a Mindlin plate".into())
        }
        "mx" | "my" | "mxy" if at_load => {
            Some("no mesh limit: the moment under a point load is log-singular".into())
        }
        "max_deflection" if mindlin && !points.is_empty() => Some(
            "no mesh limit: the largest Mindlin deflection sits under a point load (log-singular)".into(),
        ),
        "max_reaction" if mindlin && !points.is_empty() && winkler => {
            Some("no mesh limit: the largest reaction k·w sits under a point load on a Mindlin plate".into())
        }
        "max_reaction" if scene.foundation.model == FoundationModel::HalfSpace => Some(
            "no mesh limit: the half-space pressure is singular at the edge of the contact region".into(),
        ),
        _ => None,
    }
}

/// The quantities estimated: (name, field, value of a result, probe position).
fn quantities(r: &RunResult) -> Vec<(String, String, Option<[f64; 2]>)> {
    let mut q: Vec<(String, String, Option<[f64; 2]>)> =
        ["max_deflection", "min_deflection", "max_reaction", "contact_area"]
            .iter()
            .filter(|k| **k != "contact_area" || r.model.foundation != "none")
            .filter(|k| **k != "max_reaction" || r.model.foundation != "none")
            .map(|k| (format!("summary.{k}"), k.to_string(), None))
            .collect();
    for (name, p) in &r.probes {
        for f in ["w", "reaction", "mx", "my"] {
            if f == "reaction" && r.model.foundation == "none" {
                continue;
            }
            q.push((format!("probe.{name}.{f}"), f.to_string(), Some([p.x, p.y])));
        }
    }
    q
}

fn value(r: &RunResult, name: &str, field: &str) -> Option<f64> {
    let s = &r.summary;
    if let Some(rest) = name.strip_prefix("probe.") {
        let probe = rest.strip_suffix(&format!(".{field}"))?;
        let p = r.probes.get(probe)?;
        return Some(match field {
            "w" => p.w,
            "reaction" => p.reaction,
            "mx" => p.mx,
            "my" => p.my,
            _ => return None,
        });
    }
    Some(match field {
        "max_deflection" => s.max_deflection,
        "min_deflection" => s.min_deflection,
        "max_reaction" => s.max_reaction,
        "contact_area" => s.contact_area,
        _ => return None,
    })
}

/// The estimate of one quantity from its values `f` (the run's mesh first) on mesh sizes `h`:
/// observed order (capped at `max_order`) from three levels, else `documented`.
pub fn estimate(h: &[f64], f: &[f64], documented: f64, max_order: f64, tiny: f64) -> QuantityError {
    let mut q = QuantityError { values: f.to_vec(), ..Default::default() };
    if f.len() < 2 || h.len() < f.len() || f.iter().any(|v| !v.is_finite()) {
        q.order_source = "not estimated".into();
        q.note = "fewer than two meshes solved".into();
        return q;
    }
    if f.iter().all(|v| (v - f[0]).abs() <= tiny) {
        q.limit = Some(f[0]);
        q.error = Some(0.0);
        q.order = Some(f64::INFINITY);
        q.order_source = "mesh-independent".into();
        return q;
    }
    let r = h[1] / h[0];
    let d = f[0] - f[1];
    if f.len() >= 3 {
        // crate::study::richardson takes coarse → fine
        let hc: Vec<f64> = h[..3].iter().rev().copied().collect();
        let fc: Vec<f64> = f[..3].iter().rev().copied().collect();
        match crate::study::richardson(&hc, &fc, tiny) {
            Ok((limit, p, true)) if p.is_finite() => {
                let used = p.min(max_order);
                q.limit = Some(if used < p { f[0] + d / (r.powf(used) - 1.0) } else { limit });
                q.order = Some(used);
                q.error = Some(FS_OBSERVED * d.abs() / (r.powf(used) - 1.0));
                q.order_source = "observed".into();
                if used < p {
                    q.note = format!("observed order {p:.2} capped at the element's order {max_order}");
                }
                return q;
            }
            Ok(_) => {}
            Err(why) => q.note = format!("three meshes give no order ({why}); "),
        }
    }
    let p = documented;
    q.limit = Some(f[0] + d / (r.powf(p) - 1.0));
    q.order = Some(p);
    q.error = Some(FS_DOCUMENTED * d.abs() / (r.powf(p) - 1.0));
    q.order_source = "documented".into();
    q.note.push_str(&format!("the problem's documented order p = {p}, safety factor {FS_DOCUMENTED}"));
    q
}

/// Solves `scene` on the coarser meshes (`levels` − 1 of them: nx/2, nx/4, with
/// [`crate::study::mesh_for`] keeping the aspect ratio) and estimates the error of every
/// quantity of `fine` (the scene's own result). `levels` is 2 or 3. A coarse mesh that fails
/// to solve leaves fewer levels (said in the notes), never an error; a mesh too coarse to halve
/// is a [`SceneError`] on `--estimate-error`.
pub fn estimate_error(
    scene: &Scene,
    fine: &RunResult,
    options: &Options,
    levels: usize,
) -> Result<ErrorEstimate, Error> {
    let bad = |m: String| Error::Scene(SceneError::new("--estimate-error", levels.to_string(), m));
    if !(2..=3).contains(&levels) {
        return Err(bad("the number of mesh levels is 2 or 3".into()));
    }
    let nx = scene.mesh.nx;
    let need = 1usize << (levels - 1);
    if scene.mesh.size.is_none() && (nx < need || nx % need != 0) {
        return Err(bad(format!(
            "{levels} levels halve mesh.nx = {nx} {} time(s): it must be a multiple of {need}",
            levels - 1
        )));
    }
    let mut results = vec![fine.clone()];
    let (fx, fy) = crate::model::Layout::count_cells(scene);
    let mut meshes = vec![[fx, fy]];
    let mut failed = String::new();
    for k in 1..levels {
        let mut s = scene.clone();
        let (cx, cy) = match scene.mesh.size {
            // a graded grid: every target size doubled per level (the same corners)
            Some(h) => {
                let f = (1usize << k) as f64;
                s.mesh.size = Some(h * f);
                s.mesh.refine.iter_mut().for_each(|r| r.size *= f);
                crate::model::Layout::count_cells(&s)
            }
            None => {
                let (cx, cy) = crate::study::mesh_for(scene, nx >> k);
                s.mesh.nx = cx;
                s.mesh.ny = cy;
                (cx, cy)
            }
        };
        match crate::run::run_with(&s, options) {
            Ok(r) => {
                results.push(r);
                meshes.push([cx, cy]);
            }
            Err(e) => {
                failed = format!("the {cx} × {cy} mesh did not solve: {e}");
                break;
            }
        }
    }
    let h: Vec<f64> = meshes.iter().map(|m| 1.0 / m[0] as f64).collect();
    let mut out = ErrorEstimate { meshes, quantities: Vec::new() };
    for (name, field, at) in quantities(fine) {
        let f: Vec<f64> = results.iter().filter_map(|r| value(r, &name, &field)).collect();
        let mut q = match singular(scene, &field, at) {
            Some(why) => QuantityError {
                values: f.clone(),
                order_source: "not estimated".into(),
                note: why,
                ..Default::default()
            },
            None => {
                let scale = f.iter().fold(0.0_f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
                estimate(&h, &f, documented_order(scene, &field), element_order(scene, &field), 1e-10 * scale)
            }
        };
        if !failed.is_empty() {
            q.note = if q.note.is_empty() { failed.clone() } else { format!("{}; {failed}", q.note) };
        }
        q.name = name;
        out.quantities.push(q);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn observed_order_of_an_exact_power_law() {
        // f(h) = 1 + h²: the observed order is 2 and the limit 1, to the bisection's round-off
        let h = [0.05_f64, 0.1, 0.2];
        let f: Vec<f64> = h.iter().map(|h| 1.0 + h * h).collect();
        let q = estimate(&h, &f, 1.0, 2.0, 1e-14);
        assert_eq!(q.order_source, "observed");
        assert!((q.order.unwrap() - 2.0).abs() < 1e-9, "{q:?}");
        assert!((q.limit.unwrap() - 1.0).abs() < 1e-12);
        // GCI = 1.25 |f1 − f2| / 3 and it bounds the true error 0.0025
        assert!((q.error.unwrap() - 1.25 * 0.0075 / 3.0).abs() < 1e-15);
        assert!(q.error.unwrap() >= 0.0025);
    }

    #[test]
    fn two_levels_use_the_documented_order_and_say_so() {
        let q = estimate(&[0.1, 0.2], &[1.01, 1.04], 2.0, 2.0, 1e-14);
        assert_eq!(q.order_source, "documented");
        assert!(q.note.contains("documented order p = 2"));
        assert!((q.limit.unwrap() - 1.0).abs() < 1e-12);
        assert!((q.error.unwrap() - 3.0 * 0.03 / 3.0).abs() < 1e-12);
        // mesh-independent values
        let q = estimate(&[0.1, 0.2], &[2.0, 2.0], 2.0, 2.0, 1e-12);
        assert_eq!((q.order_source.as_str(), q.error), ("mesh-independent", Some(0.0)));
        // a sign change on three levels falls back to the documented order
        let q = estimate(&[0.1, 0.2, 0.4], &[1.0, 1.1, 0.5], 1.0, 2.0, 1e-14);
        assert_eq!(q.order_source, "documented");
        assert!(q.note.contains("three meshes give no order"), "{}", q.note);
        // an observed order above the element's is capped: f = 1 + h⁴ seen by an order-2 element
        let h = [0.05, 0.1, 0.2];
        let f: Vec<f64> = h.iter().map(|h: &f64| 1.0 + h.powi(4)).collect();
        let q = estimate(&h, &f, 1.0, 2.0, 1e-16);
        assert_eq!((q.order_source.as_str(), q.order), ("observed", Some(2.0)));
        assert!(q.note.contains("capped"), "{}", q.note);
    }
}
