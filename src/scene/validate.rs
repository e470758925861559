//! [`Scene::validate`]: ranges, counts, names, and combinations that mean nothing physically.
//! Errors name the dotted key of the scene file (`load[2].x`); their value is written the way
//! [`Scene::to_toml_string`] writes it and their line is `None` (the parser puts the line back).

use std::collections::HashMap;

use super::write::{fmt_num, fmt_pair, fmt_str};
use super::{
    Edge, FoundationModel, Load, Scene, SceneError, SupportKind, Symmetry, Theory, DERIVED_LIMIT,
    MAX_ELEMENTS_PER_AXIS, MAX_ITEMS, MAX_NAME_BYTES, MAX_PROFILE_POINTS, SCHEMA,
};

type Res = Result<(), SceneError>;

fn fail(key: impl Into<String>, value: impl Into<String>, message: impl Into<String>) -> Res {
    Err(SceneError::new(key, value, message))
}

/// [`fail`] for the other validation files of the module.
pub(crate) fn fail_key(key: impl Into<String>, value: impl Into<String>, message: impl Into<String>) -> Res {
    fail(key, value, message)
}

fn positive(key: &str, v: f64, what: &str) -> Res {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        fail(key, fmt_num(v), format!("{what} must be a finite number > 0"))
    }
}

fn nonzero(key: &str, v: f64, what: &str) -> Res {
    if v.is_finite() && v != 0.0 {
        Ok(())
    } else {
        fail(key, fmt_num(v), format!("{what} must be a finite number ≠ 0"))
    }
}

fn poisson(key: &str, v: f64, what: &str) -> Res {
    if v.is_finite() && (0.0..0.5).contains(&v) {
        Ok(())
    } else {
        fail(
            key,
            fmt_num(v),
            format!(
                "{what} must satisfy 0 ≤ ν < 0.5 (ν = 0.5 is incompressible, the stiffness \
                 1/(1 − 2ν) is infinite; negative ν is refused too)"
            ),
        )
    }
}

/// The half-space's Poisson's ratio: 0 ≤ ν ≤ 0.5. Boussinesq's surface settlement needs only
/// (1 − ν²)/(π E), finite at ν = 0.5 (undrained clay).
fn half_space_poisson(key: &str, v: f64) -> Res {
    if v.is_finite() && (0.0..=0.5).contains(&v) {
        Ok(())
    } else {
        fail(
            key,
            fmt_num(v),
            "the half-space's Poisson's ratio must satisfy 0 ≤ ν ≤ 0.5 (its surface settlement \
             depends on 1 − ν² only; ν = 0.5 is the incompressible, undrained limit; negative ν \
             is refused)"
                .to_string(),
        )
    }
}

fn count(key: &str, n: usize, lo: usize, hi: usize, what: &str) -> Res {
    if (lo..=hi).contains(&n) {
        Ok(())
    } else {
        fail(key, n.to_string(), format!("{what} must be an integer between {lo} and {hi}"))
    }
}

/// A probe or profile name: non-empty, at most [`MAX_NAME_BYTES`] bytes, no control characters
/// (profile names become file names; characters outside `A–Z a–z 0–9 . _ -` are replaced there).
pub(crate) fn name(key: &str, v: &str, what: &str) -> Res {
    if v.trim().is_empty() {
        return fail(key, fmt_str(v), format!("a {what} needs a non-empty name"));
    }
    if v.len() > MAX_NAME_BYTES {
        return fail(
            key,
            fmt_str(v),
            format!(
                "the {what} name is {} bytes long; at most {MAX_NAME_BYTES} are allowed (it is \
                 used in output file names)",
                v.len()
            ),
        );
    }
    if let Some(c) = v.chars().find(|c| c.is_control()) {
        return fail(
            key,
            fmt_str(v),
            format!("the {what} name contains the control character {c:?}; use printable characters"),
        );
    }
    Ok(())
}

/// A derived quantity `value` (named `what`, computed as `formula`) must be finite with a
/// magnitude in `[1/DERIVED_LIMIT, DERIVED_LIMIT]`. `inputs` are the keys it is computed from
/// with their values and exponents in the formula; the error names the key that moves the
/// result furthest from 1 (|exponent · log₁₀ value| largest).
fn derived(value: f64, what: &str, formula: &str, inputs: &[(&str, f64, f64)]) -> Res {
    let m = value.abs();
    if m.is_finite() && (1.0 / DERIVED_LIMIT..=DERIVED_LIMIT).contains(&m) {
        return Ok(());
    }
    let weight = |(_, v, e): &(&str, f64, f64)| (e * v.abs().log10()).abs();
    let (key, v, _) = inputs
        .iter()
        .copied()
        .max_by(|a, b| weight(a).total_cmp(&weight(b)))
        .expect("a derived quantity has inputs");
    let listed: Vec<String> = inputs.iter().map(|(k, v, _)| format!("{k} = {}", fmt_num(*v))).collect();
    fail(
        key,
        fmt_num(v),
        format!(
            "{what} {formula} = {value:e} (from {}) is not representable for the solver: it must \
             be finite with a magnitude between {:e} and {:e}; choose units that bring the values \
             closer to 1",
            listed.join(", "),
            1.0 / DERIVED_LIMIT,
            DERIVED_LIMIT
        ),
    )
}

/// The derived quantities of [`derived`], for a scene whose individual values passed.
fn check_derived(s: &Scene) -> Res {
    let p = &s.plate;
    let (lx, ly, t, e, nu) = (p.lx, p.ly, p.thickness, p.young, p.poisson);
    let (nx, ny) = (s.mesh.nx as f64, s.mesh.ny as f64);
    let (hx, hy) = (lx / nx, ly / ny);
    let geo = [("plate.lx", lx, 1.0), ("plate.ly", ly, 1.0)];
    derived(lx * ly, "the plate area", "lx·ly", &geo)?;
    derived(hx * hy, "the element area", "(lx/nx)·(ly/ny)", &geo)?;
    let d = super::flexural_rigidity(e, t, nu);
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
        }
    }
    Ok(())
}

/// Geometry of the plate for the inside tests.
struct Bounds {
    hx: f64,
    hy: f64,
    tol: f64,
}

impl Bounds {
    fn x_ok(&self, x: f64) -> bool {
        x.is_finite() && x.abs() <= self.hx + self.tol
    }
    fn y_ok(&self, y: f64) -> bool {
        y.is_finite() && y.abs() <= self.hy + self.tol
    }
    fn x_range(&self) -> String {
        format!("[{}, {}]", fmt_num(-self.hx), fmt_num(self.hx))
    }
    fn y_range(&self) -> String {
        format!("[{}, {}]", fmt_num(-self.hy), fmt_num(self.hy))
    }
    fn point(&self, key: &str, p: [f64; 2], what: &str) -> Res {
        if self.x_ok(p[0]) && self.y_ok(p[1]) {
            Ok(())
        } else {
            fail(
                key,
                fmt_pair(p),
                format!("{what} must lie inside the plate: x in {}, y in {}", self.x_range(), self.y_range()),
            )
        }
    }
}

/// The mirror of a load about x = 0 (`along_x`) or y = 0.
fn mirror(load: &Load, along_x: bool) -> Load {
    match *load {
        Load::Point { x, y, force } if along_x => Load::Point { x: -x, y, force },
        Load::Point { x, y, force } => Load::Point { x, y: -y, force },
        Load::Uniform { pressure } => Load::Uniform { pressure },
        Load::Patch { x, y, pressure } if along_x => Load::Patch { x: [-x[1], -x[0]], y, pressure },
        Load::Patch { x, y, pressure } => Load::Patch { x, y: [-y[1], -y[0]], pressure },
        Load::EdgeMoment { edge, moment } => {
            Load::EdgeMoment { edge: if along_x { edge.mirror_x() } else { edge.mirror_y() }, moment }
        }
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn rel_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs())
}

fn same_load(a: &Load, b: &Load, tol: f64) -> bool {
    match (a, b) {
        (Load::Point { x, y, force }, Load::Point { x: x2, y: y2, force: f2 }) => {
            close(*x, *x2, tol) && close(*y, *y2, tol) && rel_close(*force, *f2)
        }
        (Load::Uniform { pressure }, Load::Uniform { pressure: p2 }) => rel_close(*pressure, *p2),
        (Load::Patch { x, y, pressure }, Load::Patch { x: x2, y: y2, pressure: p2 }) => {
            close(x[0], x2[0], tol)
                && close(x[1], x2[1], tol)
                && close(y[0], y2[0], tol)
                && close(y[1], y2[1], tol)
                && rel_close(*pressure, *p2)
        }
        (Load::EdgeMoment { edge, moment }, Load::EdgeMoment { edge: e2, moment: m2 }) => {
            edge == e2 && rel_close(*moment, *m2)
        }
        _ => false,
    }
}

fn describe(load: &Load) -> String {
    match load {
        Load::Point { x, y, force } => {
            format!("point load {} at x = {}, y = {}", fmt_num(*force), fmt_num(*x), fmt_num(*y))
        }
        Load::Uniform { pressure } => format!("uniform pressure {}", fmt_num(*pressure)),
        Load::Patch { x, y, pressure } => {
            format!("patch pressure {} on x = {}, y = {}", fmt_num(*pressure), fmt_pair(*x), fmt_pair(*y))
        }
        Load::EdgeMoment { edge, moment } => {
            format!("edge moment {} on edge {edge}", fmt_num(*moment))
        }
    }
}

/// The first support or load that has no mirror image about x = 0 (`along_x`) or y = 0.
fn mirror_violation(s: &Scene, along_x: bool, tol: f64) -> Option<String> {
    for (i, sup) in s.supports.iter().enumerate() {
        let m = if along_x { sup.edge.mirror_x() } else { sup.edge.mirror_y() };
        if !s.supports.iter().any(|o| o.edge == m && o.kind == sup.kind) {
            return Some(format!(
                "support[{i}] ({} {}) has no mirror image ({m} {})",
                sup.edge, sup.kind, sup.kind
            ));
        }
    }
    // The loads, as a multiset, must equal their mirror images.
    let mut used = vec![false; s.loads.len()];
    for (i, load) in s.loads.iter().enumerate() {
        let m = mirror(load, along_x);
        match (0..s.loads.len()).find(|&j| !used[j] && same_load(&s.loads[j], &m, tol)) {
            Some(j) => used[j] = true,
            None => {
                return Some(format!("load[{i}] ({}) has no mirror image ({})", describe(load), describe(&m)))
            }
        }
    }
    None
}

fn mirror_tolerance(s: &Scene) -> f64 {
    1e-12 * s.plate.lx.abs().max(s.plate.ly.abs())
}

/// Refuses an explicit mirror (about x = 0 when `along_x`, else y = 0) that the supports or the
/// loads do not have.
fn check_mirror(s: &Scene, along_x: bool, tol: f64) -> Res {
    match mirror_violation(s, along_x, tol) {
        None => Ok(()),
        Some(why) => {
            let sym = s.mesh.symmetry;
            let plane = if along_x { "x = 0" } else { "y = 0" };
            fail(
                "mesh.symmetry",
                fmt_str(sym.as_str()),
                format!(
                    "symmetry = \"{sym}\" mirrors the plate about {plane}, but {why}; use \
                     symmetry = \"auto\" (which models the smallest part the scene allows) or \
                     \"none\""
                ),
            )
        }
    }
}

impl Scene {
    /// Whether the supports and loads are mirror-symmetric about the plane x = 0 (what an
    /// explicit `symmetry = "x"` requires, and what `"auto"` may exploit when `nx` is even).
    /// Coordinates are compared to 10⁻¹² of the plate size, magnitudes to 10⁻¹² relative.
    pub fn symmetric_about_x0(&self) -> bool {
        mirror_violation(self, true, mirror_tolerance(self)).is_none()
    }

    /// Whether the supports and loads are mirror-symmetric about the plane y = 0 (see
    /// [`Scene::symmetric_about_x0`]).
    pub fn symmetric_about_y0(&self) -> bool {
        mirror_violation(self, false, mirror_tolerance(self)).is_none()
    }
}

impl Scene {
    /// Checks a scene (also one built in code): schema 1; positive, finite sizes and moduli;
    /// 0 ≤ ν < 0.5; Mindlin shear factor in (0, 1]; 1 ≤ nx, ny ≤ 2000, even along an axis an
    /// explicit symmetry halves; a foundation that can hold the plate or supports that can
    /// (a plate without foundation needs a clamped edge or two simply supported ones); each edge
    /// supported at most once; at least one load, every load inside the plate with a finite,
    /// non-zero magnitude, no edge moment on a clamped edge; probes and profiles inside the
    /// plate with unique, non-empty names of at most 100 bytes without control characters;
    /// profiles with 2 to 10 000 points and distinct endpoints; derived quantities (flexural
    /// rigidity D, D/h², Mindlin shear stiffness, plate and element areas, foundation stiffness of
    /// an element and of the plate, load resultants) finite with magnitudes in 1e±150
    /// ([`super::DERIVED_LIMIT`]), the error naming the input key that moves them furthest; an
    /// explicit symmetry only when supports and loads have it.
    ///
    /// Fields that do not apply (the Kirchhoff `shear_factor`, foundation fields of another
    /// model) are ignored. The error's `line` is `None`; [`Scene::from_toml_str`] fills it in.
    pub fn validate(&self) -> Result<(), SceneError> {
        let s = self;
        s.units.validate()?;
        if s.schema != SCHEMA {
            return fail(
                "schema",
                s.schema.to_string(),
                format!("unsupported schema; this engine reads schema = {SCHEMA}"),
            );
        }

        // [plate]
        let p = &s.plate;
        positive("plate.lx", p.lx, "the plate size along x")?;
        positive("plate.ly", p.ly, "the plate size along y")?;
        positive("plate.thickness", p.thickness, "the plate thickness")?;
        positive("plate.young", p.young, "the plate's Young's modulus")?;
        poisson("plate.poisson", p.poisson, "the plate's Poisson's ratio")?;
        if p.theory == Theory::Mindlin
            && !(p.shear_factor.is_finite() && p.shear_factor > 0.0 && p.shear_factor <= 1.0)
        {
            return fail(
                "plate.shear_factor",
                fmt_num(p.shear_factor),
                "the shear correction factor must be in (0, 1] (default 5/6)",
            );
        }
        if !(p.density.is_finite() && p.density >= 0.0) {
            return fail(
                "plate.density",
                fmt_num(p.density),
                "the plate's density must be a finite number ≥ 0",
            );
        }
        if p.density > 0.0 {
            positive("gravity", s.gravity, "with plate.density, the acceleration of gravity")?;
        } else if s.gravity != 0.0 {
            return fail(
                "gravity",
                fmt_num(s.gravity),
                "gravity applies only to a plate with a density: set plate.density or remove gravity",
            );
        }
        if !s.cases.is_empty() || !s.combinations.is_empty() {
            return s.validate_cases();
        }
        let bounds = Bounds { hx: p.lx / 2.0, hy: p.ly / 2.0, tol: mirror_tolerance(s) };

        // [mesh]
        let m = &s.mesh;
        count("mesh.nx", m.nx, 1, MAX_ELEMENTS_PER_AXIS, "the number of elements along x")?;
        count("mesh.ny", m.ny, 1, MAX_ELEMENTS_PER_AXIS, "the number of elements along y")?;
        for (key, n, mirrors, half) in [
            ("mesh.nx", m.nx, m.symmetry.mirrors_x(), "x ≥ 0"),
            ("mesh.ny", m.ny, m.symmetry.mirrors_y(), "y ≥ 0"),
        ] {
            if mirrors && n % 2 != 0 {
                return fail(
                    key,
                    n.to_string(),
                    format!(
                        "must be even with symmetry = \"{}\", which models the half {half} \
                         (or use symmetry = \"auto\", which halves only even counts)",
                        m.symmetry
                    ),
                );
            }
        }

        // [foundation]
        let f = &s.foundation;
        match f.model {
            FoundationModel::Winkler => {
                positive("foundation.modulus", f.modulus, "the Winkler modulus")?;
            }
            FoundationModel::HalfSpace => {
                positive("foundation.young", f.young, "the half-space's Young's modulus")?;
                half_space_poisson("foundation.poisson", f.poisson)?;
                if f.interpolation != crate::scene::Interpolation::Consistent {
                    return fail(
                        "foundation.interpolation",
                        fmt_str(f.interpolation.as_str()),
                        "applies to model = \"winkler\" only: the half-space flexibility is the \
                         consistent (Galerkin) one",
                    );
                }
            }
            FoundationModel::None => {}
        }

        // [[support]]
        let mut seen: HashMap<Edge, usize> = HashMap::new();
        for (i, sup) in s.supports.iter().enumerate() {
            if let Some(j) = seen.insert(sup.edge, i) {
                return fail(
                    format!("support[{i}].edge"),
                    fmt_str(sup.edge.as_str()),
                    format!(
                        "edge \"{}\" is already supported by support[{j}]; each edge at most once",
                        sup.edge
                    ),
                );
            }
        }
        if f.model == FoundationModel::None {
            if s.supports.is_empty() {
                return fail(
                    "foundation.model",
                    fmt_str("none"),
                    "a free plate without foundation has no equilibrium: add a [[support]] or \
                     a foundation",
                );
            }
            let clamped = s.supports.iter().any(|x| x.kind == SupportKind::Clamped);
            if !clamped && s.supports.len() == 1 {
                return fail(
                    "support[0].edge",
                    fmt_str(s.supports[0].edge.as_str()),
                    "a plate without foundation on a single simply supported edge is a \
                     mechanism (it rotates about that edge): add a support or a foundation",
                );
            }
        }

        // [[load]]
        if s.loads.is_empty() && s.self_weight().is_none() {
            return fail("load", "", "at least one [[load]] (or a plate.density) is required");
        }
        if s.loads.len() > MAX_ITEMS {
            return fail("load", "", format!("at most {MAX_ITEMS} [[load]] tables are allowed"));
        }
        for (i, load) in s.loads.iter().enumerate() {
            let k = |f: &str| format!("load[{i}].{f}");
            match *load {
                Load::Point { x, y, force } => {
                    if !bounds.x_ok(x) {
                        return fail(
                            k("x"),
                            fmt_num(x),
                            format!("the point load must lie inside the plate: x in {}", bounds.x_range()),
                        );
                    }
                    if !bounds.y_ok(y) {
                        return fail(
                            k("y"),
                            fmt_num(y),
                            format!("the point load must lie inside the plate: y in {}", bounds.y_range()),
                        );
                    }
                    nonzero(&k("force"), force, "the force")?;
                }
                Load::Uniform { pressure } => nonzero(&k("pressure"), pressure, "the pressure")?,
                Load::Patch { x, y, pressure } => {
                    for (name, r, ok, range) in [
                        ("x", x, bounds.x_ok(x[0]) && bounds.x_ok(x[1]), bounds.x_range()),
                        ("y", y, bounds.y_ok(y[0]) && bounds.y_ok(y[1]), bounds.y_range()),
                    ] {
                        if r[0].partial_cmp(&r[1]) != Some(std::cmp::Ordering::Less) {
                            return fail(
                                k(name),
                                fmt_pair(r),
                                format!(
                                    "the patch needs {name}0 < {name}1 (write [{name}0, {name}1] \
                                     in increasing order, finite, of non-zero width)"
                                ),
                            );
                        }
                        if !ok {
                            return fail(
                                k(name),
                                fmt_pair(r),
                                format!("the patch must lie inside the plate: {name} in {range}"),
                            );
                        }
                    }
                    nonzero(&k("pressure"), pressure, "the pressure")?;
                }
                Load::EdgeMoment { edge, moment } => {
                    nonzero(&k("moment"), moment, "the edge moment")?;
                    if s.supports.iter().any(|x| x.edge == edge && x.kind == SupportKind::Clamped) {
                        return fail(
                            k("edge"),
                            fmt_str(edge.as_str()),
                            "an edge moment on a clamped edge does nothing (the clamp takes it): \
                             use a simply supported or free edge",
                        );
                    }
                }
            }
        }

        // [[probe]]
        if s.probes.len() > MAX_ITEMS {
            return fail("probe", "", format!("at most {MAX_ITEMS} [[probe]] tables are allowed"));
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, pr) in s.probes.iter().enumerate() {
            name(&format!("probe[{i}].name"), &pr.name, "probe")?;
            if let Some(j) = names.insert(&pr.name, i) {
                return fail(
                    format!("probe[{i}].name"),
                    fmt_str(&pr.name),
                    format!("duplicate probe name, already used by probe[{j}]; names must be unique"),
                );
            }
            if !bounds.x_ok(pr.x) {
                return fail(
                    format!("probe[{i}].x"),
                    fmt_num(pr.x),
                    format!("the probe must lie inside the plate: x in {}", bounds.x_range()),
                );
            }
            if !bounds.y_ok(pr.y) {
                return fail(
                    format!("probe[{i}].y"),
                    fmt_num(pr.y),
                    format!("the probe must lie inside the plate: y in {}", bounds.y_range()),
                );
            }
        }

        // [[profile]]
        if s.profiles.len() > MAX_ITEMS {
            return fail("profile", "", format!("at most {MAX_ITEMS} [[profile]] tables are allowed"));
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, pr) in s.profiles.iter().enumerate() {
            let k = |f: &str| format!("profile[{i}].{f}");
            name(&k("name"), &pr.name, "profile")?;
            if let Some(j) = names.insert(&pr.name, i) {
                return fail(
                    k("name"),
                    fmt_str(&pr.name),
                    format!("duplicate profile name, already used by profile[{j}]; names must be unique"),
                );
            }
            bounds.point(&k("from"), pr.from, "the start point")?;
            bounds.point(&k("to"), pr.to, "the end point")?;
            if pr.from == pr.to {
                return fail(
                    k("to"),
                    fmt_pair(pr.to),
                    "the end point must differ from the start point (`from`)",
                );
            }
            count(&k("points"), pr.points, 2, MAX_PROFILE_POINTS, "the number of profile points")?;
        }

        // Derived quantities (rigidities, element stiffnesses, load resultants) representable.
        check_derived(s)?;

        // An explicit symmetry must be a symmetry of the supports and loads.
        if s.mesh.symmetry != Symmetry::Auto {
            if s.mesh.symmetry.mirrors_x() {
                check_mirror(s, true, bounds.tol)?;
            }
            if s.mesh.symmetry.mirrors_y() {
                check_mirror(s, false, bounds.tol)?;
            }
        }
        Ok(())
    }
}
