//! The references of a study: the exact beam (analytical::beam_winkler) and Navier series
//! (analytical::navier) where the scene is one of theirs, Richardson extrapolation otherwise
//! (module docs of [`super`], "Quantities of interest and their references").

use super::*;

/// Richardson extrapolation of values `f` on mesh sizes `h` (coarse to fine, the last two or
/// three used): `Some((f_inf, order, observed))`, or `Err(reason)` when the values are not in
/// the asymptotic range (module docs). `tiny` is the absolute size below which two values are
/// taken as equal.
pub fn richardson(h: &[f64], f: &[f64], tiny: f64) -> Result<(f64, f64, bool), String> {
    let k = h.len().min(f.len());
    if k < 2 {
        return Err("fewer than two meshes solved".into());
    }
    if k == 2 {
        let (h1, h2, f1, f2) = (h[0], h[1], f[0], f[1]);
        if (f1 - f2).abs() <= tiny {
            return Ok((f2, f64::INFINITY, false));
        }
        let p = 2.0;
        let c = h2.powf(p) / (h1.powf(p) - h2.powf(p));
        return Ok((f2 + (f2 - f1) * c, p, false));
    }
    let (h1, h2, h3) = (h[k - 3], h[k - 2], h[k - 1]);
    let (f1, f2, f3) = (f[k - 3], f[k - 2], f[k - 1]);
    let (e12, e23) = (f1 - f2, f2 - f3);
    if e12.abs() <= tiny && e23.abs() <= tiny {
        return Ok((f3, f64::INFINITY, true));
    }
    if e12 * e23 <= 0.0 {
        return Err(format!(
            "the differences between the three finest meshes change sign ({e12:.3e}, {e23:.3e}): not asymptotic yet"
        ));
    }
    let rho = e12 / e23;
    let g = |p: f64| (h1.powf(p) - h2.powf(p)) / (h2.powf(p) - h3.powf(p));
    // g increases with p; bracket the root in [-8, 16]
    let (mut lo, mut hi) = (-8.0_f64, 16.0_f64);
    if rho <= g(lo) || rho >= g(hi) {
        return Err(format!("the ratio of successive differences {rho:.3e} gives no order in [−8, 16]"));
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) < rho {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = 0.5 * (lo + hi);
    if p < 0.5 {
        return Err(format!(
            "observed order {p:.2} < 0.5: converges too slowly to extrapolate, or diverges (a singular quantity?)"
        ));
    }
    let c = h3.powf(p) / (h2.powf(p) - h3.powf(p));
    Ok((f3 + (f3 - f2) * c, p, true))
}

/// Whether the scene is the uniform `lx`/`ly` rectangle the closed forms describe: no outline,
/// opening, plate or soil zone.
fn plain_rectangle(scene: &Scene) -> bool {
    !scene.has_outline()
        && scene.openings.is_empty()
        && scene.zones.is_empty()
        && scene.foundation.zones.is_empty()
}

/// The exact beam solution of a scene that is a beam (module docs): a rectangle with ν = 0,
/// simply supported on its x-edges only, free along y, loaded by edge moments on the x-edges
/// only, on no foundation or a Winkler one. With ν = 0 such a plate bends cylindrically and is
/// exactly an Euler–Bernoulli (Kirchhoff) or Timoshenko (Mindlin, S = κ G t b) beam with
/// EI = D b, k = K b, end moments m b.
pub fn beam_reference(scene: &Scene) -> Option<BeamSolution> {
    if !plain_rectangle(scene) {
        return None;
    }
    let p = &scene.plate;
    if p.poisson != 0.0 {
        return None;
    }
    let has =
        |e: Edge| scene.supports.iter().any(|s| s.edge_of() == Some(e) && s.kind == SupportKind::Simple);
    if scene.supports.len() != 2 || !has(Edge::XMinus) || !has(Edge::XPlus) {
        return None;
    }
    let (mut ml, mut mr) = (0.0, 0.0);
    for l in &scene.loads {
        match l {
            Load::EdgeMoment { edge: Edge::XMinus, moment } => ml += moment,
            Load::EdgeMoment { edge: Edge::XPlus, moment } => mr += moment,
            _ => return None,
        }
    }
    let b = p.ly;
    let k = match scene.foundation.model {
        FoundationModel::None => 0.0,
        FoundationModel::Winkler => scene.foundation.modulus * b,
        FoundationModel::HalfSpace => return None,
    };
    let ei = p.flexural_rigidity() * b;
    let mut beam = TensionlessBeam::euler_bernoulli(p.lx, ei, k, ml * b, mr * b);
    if p.theory == Theory::Mindlin {
        let s = p.shear_factor * p.young / (2.0 * (1.0 + p.poisson)) * p.thickness * b;
        // the closed form covers the oscillatory case only (beam_winkler::wavenumbers)
        if k > 0.0 && k / (2.0 * s) >= (k / ei).sqrt() {
            return None;
        }
        beam = beam.with_shear(s);
    }
    match (scene.foundation.model, scene.foundation.contact) {
        (FoundationModel::None, _) => Some(beam.no_foundation()),
        (_, Contact::Bilateral) => Some(beam.bilateral()),
        _ => beam.solve().ok(),
    }
}

/// The beam's reference values of the quantities.
pub(super) fn beam_values(scene: &Scene, sol: &BeamSolution, lift_off: bool) -> Vec<f64> {
    let with_foundation = scene.foundation.model != FoundationModel::None;
    let b = scene.plate.ly;
    let lx = scene.plate.lx;
    let mut v = Vec::new();
    for pr in &scene.probes {
        v.push(sol.w(pr.x));
        if with_foundation {
            v.push(sol.reaction(pr.x) / b);
        }
        v.push(sol.moment(pr.x) / b);
    }
    // the maximum deflection: a fine sample, then a parabola through the best three
    let m = 20_000;
    let xs: Vec<f64> = (0..=m).map(|i| -lx / 2.0 + lx * i as f64 / m as f64).collect();
    let ws: Vec<f64> = xs.iter().map(|&x| sol.w(x)).collect();
    let (i, _) =
        ws.iter().enumerate().fold((0, f64::NEG_INFINITY), |b, (i, &w)| if w > b.1 { (i, w) } else { b });
    let mut wmax = ws[i];
    if i > 0 && i < m {
        let (a, c) = (ws[i - 1], ws[i + 1]);
        let den = a - 2.0 * ws[i] + c;
        if den < 0.0 {
            let t = 0.5 * (a - c) / den;
            wmax = wmax.max(sol.w(xs[i] + t * lx / m as f64));
        }
    }
    v.push(wmax);
    if with_foundation && scene.foundation.contact == Contact::Tensionless {
        v.push(sol.zones.iter().filter(|z| z.contact).map(|z| (z.b - z.a) * b).sum());
    }
    if lift_off {
        v.push(sol.lift_off_points()[0]);
    }
    v
}

/// The Navier reference values of the quantities, when the scene is one the series solves.
pub(super) fn navier_reference(scene: &Scene) -> Option<Vec<f64>> {
    if !plain_rectangle(scene) {
        return None;
    }
    let all_simple = [Edge::XMinus, Edge::XPlus, Edge::YMinus, Edge::YPlus]
        .iter()
        .all(|e| scene.supports.iter().any(|s| s.edge_of() == Some(*e) && s.kind == SupportKind::Simple));
    if !all_simple || scene.supports.len() != 4 {
        return None;
    }
    let mut q = 0.0;
    for l in &scene.loads {
        match l {
            Load::Uniform { pressure } => q += pressure,
            _ => return None,
        }
    }
    let k = match scene.foundation.model {
        FoundationModel::None => 0.0,
        FoundationModel::Winkler => scene.foundation.modulus,
        FoundationModel::HalfSpace => return None,
    };
    let p = &scene.plate;
    let shear = match p.theory {
        Theory::Kirchhoff => f64::INFINITY,
        Theory::Mindlin => p.shear_factor * p.young / (2.0 * (1.0 + p.poisson)) * p.thickness,
    };
    let np = NavierPlate { a: p.lx, b: p.ly, d: p.flexural_rigidity(), poisson: p.poisson, k, q, shear };
    // the maximum of w over a grid through the centre; for a tensionless foundation the series
    // is the tensionless solution only where it is nowhere negative
    let mut wmax = f64::NEG_INFINITY;
    let mut wmin = f64::INFINITY;
    for j in 0..=40 {
        for i in 0..=40 {
            let x = -p.lx / 2.0 + p.lx * i as f64 / 40.0;
            let y = -p.ly / 2.0 + p.ly * j as f64 / 40.0;
            let w = np.at(x, y, 201).w;
            wmax = wmax.max(w);
            wmin = wmin.min(w);
        }
    }
    let tensionless = k > 0.0 && scene.foundation.contact == Contact::Tensionless;
    if tensionless && wmin < -1e-12 * wmax.abs() {
        return None;
    }
    let mut v = Vec::new();
    for pr in &scene.probes {
        let c = np.at(pr.x, pr.y, 2001);
        v.push(c.w);
        if k > 0.0 {
            v.push(k * c.w);
        }
        v.push(c.mx);
    }
    v.push(np.at(0.0, 0.0, 2001).w.max(wmax));
    if tensionless {
        v.push(p.lx * p.ly);
    }
    Some(v)
}

impl Reference {
    /// An analytic reference, independent of the meshes.
    pub fn is_exact(&self) -> bool {
        matches!(self, Reference::Navier | Reference::Beam)
    }

    /// A short description for the tables.
    pub fn describe(&self) -> String {
        match self {
            Reference::Navier => "Navier series (exact)".into(),
            Reference::Beam => "beam on Winkler foundation (exact)".into(),
            Reference::Richardson { meshes, order, observed } => format!(
                "Richardson from n = {}, {} order {:.2}",
                meshes.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(", "),
                if *observed { "observed" } else { "assumed" },
                order
            ),
            Reference::MeshIndependent => "mesh-independent (finest value)".into(),
            Reference::None(why) => format!("none: {why}"),
        }
    }
}

/// The values of the quantities of interest on one mesh of a study: the mesh parameter n, the
/// values ([`StudyReport::quantities`] order) of the first run that solved at that mesh, and
/// its result (for the error floors).
pub(super) struct MeshValues {
    pub(super) n: usize,
    pub(super) values: Vec<f64>,
    pub(super) result: RunResult,
}

/// The reference of one quantity from its values `f` on the meshes `ns` (coarse to fine,
/// h = 1/n): Richardson from the three finest ([`richardson`], values equal to 1e-10 of `scale`
/// count as equal), mesh-independent when they agree, none when a value is not finite or the
/// values are not asymptotic (module docs of [`super`]).
pub fn extrapolated(ns: &[usize], f: &[f64], scale: f64) -> (Option<f64>, Reference) {
    if f.iter().any(|v| !v.is_finite()) {
        return (None, Reference::None("not defined on every mesh".into()));
    }
    let h: Vec<f64> = ns.iter().map(|&n| 1.0 / n as f64).collect();
    let used = ns[ns.len().saturating_sub(3)..].to_vec();
    match richardson(&h, f, 1e-10 * scale) {
        Ok((fi, p, _)) if p.is_infinite() => (Some(fi), Reference::MeshIndependent),
        Ok((fi, p, observed)) => (Some(fi), Reference::Richardson { meshes: used, order: p, observed }),
        Err(why) => (None, Reference::None(why)),
    }
}

/// The quantities of interest with their references: the exact one (Navier, else the beam)
/// when the scene has one, else [`extrapolated`] from the meshes that solved; and the exact
/// reference's kind, if any (for the notes).
pub(super) fn references(
    scene: &Scene,
    names: &[String],
    per_mesh: &[MeshValues],
    beam: Option<&BeamSolution>,
    lift_off: bool,
) -> (Vec<Quantity>, Option<Reference>) {
    let finest = &per_mesh.last().expect("non-empty").result;
    let scales = quantity_scales(scene, names, finest);
    let exact = match (navier_reference(scene), beam) {
        (Some(v), _) => Some((v, Reference::Navier)),
        (None, Some(b)) => Some((beam_values(scene, b, lift_off), Reference::Beam)),
        (None, None) => None,
    };
    let ns: Vec<usize> = per_mesh.iter().map(|m| m.n).collect();
    let quantities = names
        .iter()
        .enumerate()
        .map(|(qi, name)| {
            let scale = scales[qi];
            let (reference, source) = match &exact {
                Some((v, src)) => (Some(v[qi]), src.clone()),
                None => extrapolated(&ns, &per_mesh.iter().map(|m| m.values[qi]).collect::<Vec<_>>(), scale),
            };
            Quantity { name: name.clone(), reference, source, scale, observed_order: None }
        })
        .collect();
    (quantities, exact.map(|(_, src)| src))
}
