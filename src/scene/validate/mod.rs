//! [`Scene::validate`]: ranges, counts, names, and combinations that mean nothing physically.
//! Errors name the dotted key of the scene file (`load[2].x`); their value is written the way
//! [`Scene::to_toml_string`] writes it and their line is `None` (the parser puts the line back).

mod area;
mod columns;
mod derived;
mod mirror;

use std::collections::HashMap;

use super::write::{fmt_num, fmt_pair, fmt_str};
use super::{
    Edge, FoundationModel, Load, Scene, SceneError, Support, SupportAt, SupportKind, Symmetry, Theory,
    DERIVED_LIMIT, MAX_ELEMENTS_PER_AXIS, MAX_ITEMS, MAX_NAME_BYTES, MAX_PROFILE_POINTS, SCHEMA,
};
use crate::geometry::Polygon;
use area::{fmt_points, polygon, zone_polygon, PlateArea};
use derived::check_derived;
use mirror::{check_mirror, mirror_tolerance};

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

/// The note of a duplicate name among cases, probes, profiles, columns and piles.
pub(crate) const UNIQUE: &str = "; names must be unique";

/// Checks the name of the `i`-th `what` (`case`, `combination`, `probe`, `profile`, `column`,
/// `pile`; key `what[i].name`) and
/// registers it in `seen`: an error when it is not a valid name or an earlier one already has it
/// (`note` is appended to the duplicate's message).
pub(crate) fn new_name<'s>(
    seen: &mut HashMap<&'s str, usize>,
    what: &str,
    i: usize,
    name: &'s str,
    note: &str,
) -> Result<(), SceneError> {
    let key = format!("{what}[{i}].name");
    self::name(&key, name, what)?;
    match seen.insert(name, i) {
        Some(j) => {
            fail(key, fmt_str(name), format!("duplicate {what} name, already used by {what}[{j}]{note}"))
        }
        None => Ok(()),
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
        if p.outline.is_empty() {
            positive("plate.lx", p.lx, "the plate size along x")?;
            positive("plate.ly", p.ly, "the plate size along y")?;
        }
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
        } else if s.gravity != 0.0 && !s.has_self_weight() {
            return fail(
                "gravity",
                fmt_num(s.gravity),
                "gravity applies only to a plate with a density: set plate.density or remove gravity",
            );
        }
        if !s.cases.is_empty() || !s.combinations.is_empty() {
            return s.validate_cases();
        }
        // the shape: outline, openings, zones, refine outlines
        let outer = if p.outline.is_empty() {
            Polygon::rectangle(-p.lx / 2.0, p.lx / 2.0, -p.ly / 2.0, p.ly / 2.0)
        } else {
            polygon("plate.outline", &p.outline)?
        };
        let bbox = outer.bbox();
        let extent = (bbox[1] - bbox[0]).max(bbox[3] - bbox[2]);
        let gtol = 1e-9 * extent;
        let mut holes: Vec<Polygon> = Vec::with_capacity(s.openings.len());
        for (i, o) in s.openings.iter().enumerate() {
            let key = format!("opening[{i}].outline");
            let h = polygon(&key, &o.outline)?;
            let touches_outline = h.edges().any(|e| {
                outer.edges().any(|f| {
                    let d = |q: [f64; 2], a: [f64; 2], b: [f64; 2]| {
                        crate::geometry::polygon::distance_to_segment(q, a, b)
                    };
                    d(e.0, f.0, f.1) <= gtol
                        || d(e.1, f.0, f.1) <= gtol
                        || d(f.0, e.0, e.1) <= gtol
                        || d(f.1, e.0, e.1) <= gtol
                })
            });
            if !h.inside(&outer, gtol) || touches_outline {
                return fail(
                    key,
                    fmt_points(&o.outline),
                    "an opening must lie strictly inside the plate's outline, touching it nowhere \
                     (a notch that reaches the edge is part of the outline: draw it there)",
                );
            }
            if let Some(j) = holes.iter().position(|g| g.meets(&h, gtol)) {
                return fail(
                    key,
                    fmt_points(&o.outline),
                    format!("the opening crosses or touches opening[{j}]: openings must be apart (merge them into one outline if they meet)"),
                );
            }
            holes.push(h);
        }
        for (i, z) in s.zones.iter().enumerate() {
            let k = |f: &str| format!("zone[{i}].{f}");
            zone_polygon(&k("outline"), &z.outline, &outer, gtol, "a zone")?;
            if z.thickness.is_none() && z.young.is_none() && z.poisson.is_none() && z.density.is_none() {
                return fail(
                    k("outline"),
                    fmt_points(&z.outline),
                    "the zone sets nothing: give at least one of thickness, young, poisson, density",
                );
            }
            if let Some(t) = z.thickness {
                positive(&k("thickness"), t, "the zone's thickness")?;
            }
            if let Some(e) = z.young {
                positive(&k("young"), e, "the zone's Young's modulus")?;
            }
            if let Some(nu) = z.poisson {
                poisson(&k("poisson"), nu, "the zone's Poisson's ratio")?;
            }
            if let Some(d) = z.density {
                if !(d.is_finite() && d >= 0.0) {
                    return fail(k("density"), fmt_num(d), "the zone's density must be a finite number ≥ 0");
                }
                if d > 0.0 && !(s.gravity.is_finite() && s.gravity > 0.0) {
                    return fail(
                        k("density"),
                        fmt_num(d),
                        "a density needs the top-level `gravity` (e.g. gravity = 9.81 for kg/m³, m and N)",
                    );
                }
            }
        }
        for (i, z) in s.foundation.zones.iter().enumerate() {
            let k = |f: &str| format!("foundation.zone[{i}].{f}");
            if s.foundation.model != FoundationModel::Winkler {
                return fail(
                    k("outline"),
                    fmt_points(&z.outline),
                    "[[foundation.zone]] sets a Winkler modulus: it applies to model = \"winkler\" only",
                );
            }
            zone_polygon(&k("outline"), &z.outline, &outer, gtol, "a foundation zone")?;
            match z.modulus {
                None => {
                    return fail(
                        k("outline"),
                        fmt_points(&z.outline),
                        "the foundation zone sets nothing: give its modulus",
                    )
                }
                Some(m) => positive(&k("modulus"), m, "the zone's Winkler modulus")?,
            }
        }
        let area = PlateArea {
            outer,
            holes,
            tol: mirror_tolerance(s).max(1e-12 * extent),
            centred: p.outline.is_empty(),
            bbox,
        };
        let bounds = &area;

        // [mesh]
        let m = &s.mesh;
        match m.size {
            Some(h) => {
                if m.nx != 0 || m.ny != 0 {
                    return fail(
                        "mesh.size",
                        fmt_num(h),
                        "`size` and nx, ny both set the mesh: give one of them",
                    );
                }
                if !(h.is_finite() && h > 0.0) {
                    return fail(
                        "mesh.size",
                        fmt_num(h),
                        "the target element size must be a finite number > 0",
                    );
                }
                for (i, r) in m.refine.iter().enumerate() {
                    let k = |f: &str| format!("mesh.refine[{i}].{f}");
                    let rp = polygon(&k("outline"), &r.outline)?;
                    if !(r.size.is_finite() && r.size > 0.0) {
                        return fail(
                            k("size"),
                            fmt_num(r.size),
                            "the target element size must be a finite number > 0",
                        );
                    }
                    let b = rp.bbox();
                    if b[1] < bbox[0] || b[0] > bbox[1] || b[3] < bbox[2] || b[2] > bbox[3] {
                        return fail(
                            k("outline"),
                            fmt_points(&r.outline),
                            "the refined region lies outside the plate",
                        );
                    }
                }
                // the grid's size before any work: the lines are counted per axis (1-D, cheap)
                // and refused beyond MAX_ELEMENTS_PER_AXIS before any is built
                crate::model::Layout::axes(s).map_err(|e| SceneError::new(e.key, e.value, e.message))?;
            }
            None => {
                if !m.refine.is_empty() {
                    return fail(
                        "mesh.refine",
                        "",
                        "[[mesh.refine]] grades a mesh given by `size`: set mesh.size instead of nx, ny",
                    );
                }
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
            match sup.at {
                SupportAt::Edge(edge) => {
                    if s.has_outline() {
                        return fail(
                            format!("support[{i}].edge"),
                            fmt_str(edge.as_str()),
                            "`edge` names a side of an lx × ly plate; on a plate.outline give the \
                             supported stretch by `from` and `to` (points on the outline)",
                        );
                    }
                    if let Some(j) = seen.insert(edge, i) {
                        return fail(
                            format!("support[{i}].edge"),
                            fmt_str(edge.as_str()),
                            format!("edge \"{edge}\" is already supported by support[{j}]; each edge at most once"),
                        );
                    }
                }
                SupportAt::Stretch { from, to } => {
                    let k = format!("support[{i}].to");
                    let straight = (from[0] == to[0]) != (from[1] == to[1]);
                    if !straight {
                        return fail(
                            k,
                            fmt_pair(to),
                            format!(
                                "a supported stretch runs along one straight, axis-parallel part of the outline: \
                                 from {} to {} is {} (use one [[support]] per straight stretch)",
                                fmt_pair(from),
                                fmt_pair(to),
                                if from == to { "a single point" } else { "not parallel to x or y" }
                            ),
                        );
                    }
                    if !area.outer.segment_on_boundary(from, to, gtol) {
                        return fail(
                            k,
                            fmt_pair(to),
                            format!(
                                "the stretch from {} to {} is not on the plate's outline (supports hold the \
                                 outer boundary; an opening's edges are free)",
                                fmt_pair(from),
                                fmt_pair(to)
                            ),
                        );
                    }
                }
            }
        }
        if f.model == FoundationModel::None && s.piles.is_empty() {
            if s.supports.is_empty() {
                return fail(
                    "foundation.model",
                    fmt_str("none"),
                    "a free plate without foundation has no equilibrium: add a [[support]], \
                     [[pile]]s or a foundation",
                );
            }
            let clamped = s.supports.iter().any(|x| x.kind == SupportKind::Clamped);
            if !clamped && s.supports.len() == 1 {
                let (key, value) = match s.supports[0].at {
                    SupportAt::Edge(e) => ("support[0].edge", fmt_str(e.as_str())),
                    SupportAt::Stretch { to, .. } => ("support[0].to", fmt_pair(to)),
                };
                return fail(
                    key,
                    value,
                    "a plate without foundation on a single simply supported edge is a \
                     mechanism (it rotates about that edge): add a support or a foundation",
                );
            }
        }

        // [[load]]
        if s.loads.is_empty() && s.columns.is_empty() && !s.has_self_weight() {
            return fail("load", "", "at least one [[load]] or [[column]] (or a plate.density) is required");
        }
        if s.loads.len() > MAX_ITEMS {
            return fail("load", "", format!("at most {MAX_ITEMS} [[load]] tables are allowed"));
        }
        for (i, load) in s.loads.iter().enumerate() {
            let k = |f: &str| format!("load[{i}].{f}");
            match *load {
                Load::Point { x, y, force } => {
                    bounds.xy(&format!("load[{i}]"), x, y, "the point load")?;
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
                    // a patch must cover some of the plate (not only an opening or a notch)
                    let on_plate = area.outer.clipped_area([x[0], x[1], y[0], y[1]])
                        - area.holes.iter().map(|h| h.clipped_area([x[0], x[1], y[0], y[1]])).sum::<f64>();
                    if on_plate.is_nan() || on_plate <= 1e-12 * (x[1] - x[0]) * (y[1] - y[0]) {
                        return fail(
                            k("x"),
                            fmt_pair(x),
                            "the patch covers no part of the plate (it lies in an opening or outside the \
                             outline): it would apply no load",
                        );
                    }
                    nonzero(&k("pressure"), pressure, "the pressure")?;
                }
                Load::Line { from, to, force } => {
                    bounds.point(&k("from"), from, "the line load's start point")?;
                    bounds.point(&k("to"), to, "the line load's end point")?;
                    if from == to {
                        return fail(
                            k("to"),
                            fmt_pair(to),
                            "a line load needs two distinct points: `to` equals `from` (a zero length \
                             line carries no load; use a point load)",
                        );
                    }
                    if !bounds.covers_segment(from, to) {
                        return fail(
                            k("to"),
                            fmt_pair(to),
                            format!(
                                "the line from {} to {} leaves the plate (it crosses an opening or a notch): \
                                 a wall stands on the plate; split it at the opening",
                                fmt_pair(from),
                                fmt_pair(to)
                            ),
                        );
                    }
                    if !(force[0].is_finite() && force[1].is_finite()) || force == [0.0, 0.0] {
                        return fail(
                            k("force"),
                            if force[0] == force[1] { fmt_num(force[0]) } else { fmt_pair(force) },
                            "the force per unit length must be finite and not zero at both ends",
                        );
                    }
                }
                Load::EdgeMoment { edge, moment } => {
                    nonzero(&k("moment"), moment, "the edge moment")?;
                    if s.has_outline() {
                        return fail(
                            k("edge"),
                            fmt_str(edge.as_str()),
                            "an edge moment acts along a side of an lx × ly plate; a plate.outline has no \
                             named sides (not supported on outlines yet)",
                        );
                    }
                    if s.supports.iter().any(|x| x.edge_of() == Some(edge) && x.kind == SupportKind::Clamped)
                    {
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

        s.validate_columns_and_piles(bounds)?;

        // [[probe]]
        if s.probes.len() > MAX_ITEMS {
            return fail("probe", "", format!("at most {MAX_ITEMS} [[probe]] tables are allowed"));
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, pr) in s.probes.iter().enumerate() {
            new_name(&mut names, "probe", i, &pr.name, UNIQUE)?;
            bounds.xy(&format!("probe[{i}]"), pr.x, pr.y, "the probe")?;
        }

        // [[profile]]
        if s.profiles.len() > MAX_ITEMS {
            return fail("profile", "", format!("at most {MAX_ITEMS} [[profile]] tables are allowed"));
        }
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, pr) in s.profiles.iter().enumerate() {
            let k = |f: &str| format!("profile[{i}].{f}");
            new_name(&mut names, "profile", i, &pr.name, UNIQUE)?;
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
            // every sample point on the plate (a profile may not cross an opening or a notch)
            for j in 0..pr.points {
                let t = j as f64 / (pr.points - 1) as f64;
                let q = [pr.from[0] + t * (pr.to[0] - pr.from[0]), pr.from[1] + t * (pr.to[1] - pr.from[1])];
                if !bounds.covers(q) {
                    return fail(
                        k("to"),
                        fmt_pair(pr.to),
                        format!(
                            "the profile's point {j} at {} is off the plate (outside the outline or inside an \
                             opening); a profile must run on the plate: split it, or move its ends",
                            fmt_pair(q)
                        ),
                    );
                }
            }
        }

        // The layout: corners on the nx/ny grid, the grid's cell sizes for the derived checks.
        let layout =
            crate::model::layout::Layout::new(s).map_err(|e| SceneError::new(e.key, e.value, e.message))?;
        if layout.active_cells() == 0 {
            return fail("mesh", "", "the mesh has no element on the plate");
        }
        if f.model == FoundationModel::HalfSpace
            && f.pressure == crate::scene::Pressure::ConstantCollocation
            && (layout.x.uniform.is_none() || layout.y.uniform.is_none())
        {
            return fail(
                "foundation.pressure",
                fmt_str(f.pressure.as_str()),
                "centre collocation of the half-space is symmetric only on equal elements, and this \
                 mesh.size grid is graded: use pressure = \"constant\" (Galerkin) or \"bilinear\", or an \
                 equally spaced grid (nx, ny)",
            );
        }

        // Derived quantities (rigidities, element stiffnesses, load resultants) representable.
        check_derived(s, layout.x.min_width(), layout.y.min_width(), &layout)?;

        // An explicit symmetry must be a symmetry of the geometry, the supports and the loads.
        if s.mesh.symmetry != Symmetry::Auto {
            if s.mesh.symmetry.mirrors_x() {
                check_mirror(s, &layout, true, bounds.tol)?;
            }
            if s.mesh.symmetry.mirrors_y() {
                check_mirror(s, &layout, false, bounds.tol)?;
            }
        }
        Ok(())
    }
}
