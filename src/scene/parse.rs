//! Scene file → [`Scene`]: toml's span-carrying [`DeTable`] is walked key by key, so that every
//! refusal (unknown key, missing key, wrong type, key that does not apply) names the dotted key,
//! the value as written and its line. Range checks are left to [`Scene::validate`]; the
//! [`Locations`] recorded here put the line and the written value back on its errors.

use toml::de::{DeTable, DeValue};

use super::{
    Case, Combination, Edge, FormulationChoice, Foundation, FoundationModel, LcpChoice, Load, Mesh, Plate,
    Probe, Profile, Scene, SceneError, Solver, Support, SupportKind, Symmetry, Theory, DEFAULT_SHEAR_FACTOR,
    SCHEMA,
};

type Res<T> = Result<T, SceneError>;

/// Longest value quoted back in an error message.
const MAX_WRITTEN: usize = 80;

const ROOT_KEYS: &[&str] = &[
    "schema",
    "title",
    "gravity",
    "plate",
    "mesh",
    "foundation",
    "support",
    "load",
    "case",
    "combination",
    "probe",
    "profile",
    "solver",
    "units",
];
const PLATE_KEYS: &[&str] =
    &["theory", "lx", "ly", "thickness", "young", "poisson", "shear_factor", "density"];
const CASE_KEYS: &[&str] = &["name", "load"];
const COMBINATION_KEYS: &[&str] = &["name", "factors"];
const MESH_KEYS: &[&str] = &["nx", "ny", "symmetry"];
const FOUNDATION_KEYS: &[&str] =
    &["model", "modulus", "interpolation", "young", "poisson", "contact", "pressure"];
const SUPPORT_KEYS: &[&str] = &["edge", "kind"];
const LOAD_KEYS: &[&str] = &["kind", "x", "y", "force", "pressure", "edge", "moment"];
const PROBE_KEYS: &[&str] = &["name", "x", "y"];
const PROFILE_KEYS: &[&str] = &["name", "from", "to", "points"];
const SOLVER_KEYS: &[&str] = &["formulation", "lcp"];

mod syntax;
mod walk;

use syntax::{count_headers, syntax_error};
pub(crate) use walk::Locations;
use walk::{each_table, req_table, table, type_name, Cx, Tab};

/// Parses a scene file into a [`Scene`] (defaults filled, not yet validated) and the locations
/// of its keys.
pub(crate) fn parse(text: &str) -> Res<(Scene, Locations)> {
    count_headers(text)?;
    let doc = DeTable::parse(text).map_err(|e| syntax_error(text, &e))?;
    let mut cx = Cx::new(text);
    let root = Tab { path: String::new(), line: None, t: doc.get_ref() };
    root.check_unknown(&cx, ROOT_KEYS)?;

    // The schema first: other keys mean nothing under another schema.
    let schema_leaf = match root.get(&mut cx, "schema") {
        Some(l) => l,
        None => {
            return Err(SceneError {
                key: "schema".into(),
                value: String::new(),
                line: None,
                message: format!("missing required key `schema` (write schema = {SCHEMA})"),
            })
        }
    };
    let schema = schema_leaf.int()?;
    if schema != i64::from(SCHEMA) {
        return Err(schema_leaf.err(format!("unsupported schema; this engine reads schema = {SCHEMA}")));
    }
    let title = match root.get(&mut cx, "title") {
        Some(l) => l.string()?.to_string(),
        None => String::new(),
    };

    let t_plate = req_table(&mut cx, &root, "plate")?;
    let plate = parse_plate(&mut cx, &t_plate)?;
    let t = req_table(&mut cx, &root, "mesh")?;
    let mesh = parse_mesh(&mut cx, &t)?;
    let t = req_table(&mut cx, &root, "foundation")?;
    let foundation = parse_foundation(&mut cx, &t)?;
    let supports = each_table(&mut cx, &root, "support", parse_support)?;
    let loads = each_table(&mut cx, &root, "load", parse_load)?;
    let probes = each_table(&mut cx, &root, "probe", parse_probe)?;
    let profiles = each_table(&mut cx, &root, "profile", parse_profile)?;
    let solver = match table(&mut cx, &root, "solver")? {
        Some(t) => parse_solver(&mut cx, &t)?,
        None => Solver::default(),
    };
    let gravity = match root.get(&mut cx, "gravity") {
        Some(l) if !plate_has_density(&t_plate) => {
            return Err(
                l.err("gravity applies only to a plate with a density: set plate.density or remove gravity")
            )
        }
        Some(l) => l.num()?,
        None if plate.density != 0.0 => {
            return Err(SceneError {
                key: "gravity".into(),
                value: String::new(),
                line: None,
                message: "plate.density needs the top-level `gravity` (the acceleration of gravity in \
                          the scene's units, e.g. gravity = 9.81 for kg/m³, m and N)"
                    .into(),
            })
        }
        None => 0.0,
    };
    let cases = each_table(&mut cx, &root, "case", parse_case)?;
    let combinations = each_table(&mut cx, &root, "combination", parse_combination)?;

    let scene = Scene {
        schema: SCHEMA,
        title,
        plate,
        mesh,
        foundation,
        supports,
        loads,
        probes,
        profiles,
        solver,
        gravity,
        cases,
        combinations,
        units: super::units::parse_units(text)?,
    };
    Ok((scene, cx.locs))
}

fn parse_plate(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Plate> {
    t.check_unknown(cx, PLATE_KEYS)?;
    let theory: Theory = t.req_named(cx, "theory")?;
    if theory == Theory::Kirchhoff {
        t.refuse_present(cx, &["shear_factor"], |_| {
            "`shear_factor` applies to Mindlin plates only: a Kirchhoff plate has no transverse \
             shear deformation (remove the key or use theory = \"mindlin\")"
                .to_string()
        })?;
    }
    let lx = t.num(cx, "lx", "full size along x, > 0")?;
    let ly = t.num(cx, "ly", "full size along y, > 0")?;
    let thickness = t.num(cx, "thickness", "plate thickness, > 0")?;
    let young = t.num(cx, "young", "Young's modulus of the plate, > 0")?;
    let poisson = t.num(cx, "poisson", "Poisson's ratio of the plate, 0 ≤ ν < 0.5")?;
    let shear_factor = match t.get(cx, "shear_factor") {
        Some(l) => l.num()?,
        None => DEFAULT_SHEAR_FACTOR,
    };
    let density = match t.get(cx, "density") {
        Some(l) => l.num()?,
        None => 0.0,
    };
    Ok(Plate { theory, lx, ly, thickness, young, poisson, shear_factor, density })
}

/// Whether `[plate]` has a `density` key (then `gravity` is required).
fn plate_has_density(t: &Tab<'_, '_>) -> bool {
    t.t.get("density").is_some()
}

fn parse_case(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Case> {
    t.check_unknown(cx, CASE_KEYS)?;
    let name = t.require(cx, "name", "a unique, non-empty name")?.string()?.to_string();
    let loads = each_table(cx, t, "load", parse_load)?;
    Ok(Case { name, loads })
}

fn parse_combination(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Combination> {
    t.check_unknown(cx, COMBINATION_KEYS)?;
    let name = t.require(cx, "name", "a unique, non-empty name")?.string()?.to_string();
    let leaf = t.require(cx, "factors", "a table of factors per case: factors = { CASE = FACTOR }")?;
    let DeValue::Table(ft) = leaf.v.get_ref() else {
        return Err(leaf.type_err("a table of factors per case (factors = { dead = 1.35, live = 1.5 })"));
    };
    let ft = Tab { path: leaf.key.clone(), line: Some(leaf.line), t: ft };
    let mut factors = Vec::new();
    for (k, _) in ft.entries() {
        let case: &str = k.get_ref().as_ref();
        let f = ft.require(cx, case, "a factor")?.num()?;
        factors.push((case.to_string(), f));
    }
    Ok(Combination { name, factors })
}

fn parse_mesh(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Mesh> {
    t.check_unknown(cx, MESH_KEYS)?;
    let range = format!("an integer between 1 and {}", super::MAX_ELEMENTS_PER_AXIS);
    let nx = t.require(cx, "nx", "elements along x over the full plate")?.count(&range)?;
    let ny = t.require(cx, "ny", "elements along y over the full plate")?.count(&range)?;
    let symmetry: Symmetry = t.opt_named(cx, "symmetry")?.unwrap_or_default();
    Ok(Mesh { nx, ny, symmetry })
}

fn parse_foundation(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Foundation> {
    t.check_unknown(cx, FOUNDATION_KEYS)?;
    let model: FoundationModel = t.req_named(cx, "model")?;
    let mut f = Foundation::none();
    f.model = model;
    match model {
        FoundationModel::Winkler => {
            t.refuse_present(cx, &["young", "poisson"], |k| {
                format!(
                    "`{k}` describes an elastic half-space (model = \"half-space\"); a Winkler \
                     foundation is described by `modulus` alone"
                )
            })?;
            f.modulus = t.num(cx, "modulus", "Winkler modulus, pressure per unit deflection, > 0")?;
            f.interpolation = t.opt_named(cx, "interpolation")?.unwrap_or_default();
            f.contact = t.opt_named(cx, "contact")?.unwrap_or_default();
            f.pressure = t.opt_named(cx, "pressure")?.unwrap_or_default();
        }
        FoundationModel::HalfSpace => {
            t.refuse_present(cx, &["modulus", "interpolation"], |k| {
                format!(
                    "`{k}` applies to model = \"winkler\" only; an elastic half-space is \
                     described by `young` and `poisson`"
                )
            })?;
            f.young = t.num(cx, "young", "Young's modulus of the half-space, > 0")?;
            f.poisson = t.num(cx, "poisson", "Poisson's ratio of the half-space, 0 ≤ ν ≤ 0.5")?;
            f.contact = t.opt_named(cx, "contact")?.unwrap_or_default();
            f.pressure = t.opt_named(cx, "pressure")?.unwrap_or_default();
        }
        FoundationModel::None => {
            t.refuse_present(
                cx,
                &["modulus", "interpolation", "young", "poisson", "contact", "pressure"],
                |k| {
                    format!(
                        "`{k}` describes a foundation, but model = \"none\" has none (only \
                         `model` is allowed)"
                    )
                },
            )?;
        }
    }
    Ok(f)
}

fn parse_support(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Support> {
    t.check_unknown(cx, SUPPORT_KEYS)?;
    let edge: Edge = t.req_named(cx, "edge")?;
    let kind: SupportKind = t.req_named(cx, "kind")?;
    Ok(Support { edge, kind })
}

fn parse_load(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Load> {
    t.check_unknown(cx, LOAD_KEYS)?;
    const KINDS: &str = "\"point\", \"uniform\", \"patch\", \"edge-moment\"";
    let kind_leaf = t.require(cx, "kind", &format!("one of {KINDS}"))?;
    let kind = kind_leaf
        .string()
        .map_err(|e| SceneError { message: format!("{}; allowed: {KINDS}", e.message), ..e })?;
    let keys: &[&str] = match kind {
        "point" => &["kind", "x", "y", "force"],
        "uniform" => &["kind", "pressure"],
        "patch" => &["kind", "x", "y", "pressure"],
        "edge-moment" => &["kind", "edge", "moment"],
        _ => return Err(kind_leaf.err(format!("unknown load kind; allowed: {KINDS}"))),
    };
    let others: Vec<&str> = LOAD_KEYS.iter().copied().filter(|k| !keys.contains(k)).collect();
    t.refuse_present(cx, &others, |k| {
        format!("`{k}` does not apply to a {kind} load (its keys: {})", keys.join(", "))
    })?;
    Ok(match kind {
        "point" => Load::Point {
            x: t.num(cx, "x", "x of the point load")?,
            y: t.num(cx, "y", "y of the point load")?,
            force: t.num(cx, "force", "the force, ≠ 0")?,
        },
        "uniform" => Load::Uniform { pressure: t.num(cx, "pressure", "the pressure, ≠ 0")? },
        "patch" => Load::Patch {
            x: t.require(cx, "x", "[x0, x1], x0 < x1")?.pair(cx, "[x0, x1]")?,
            y: t.require(cx, "y", "[y0, y1], y0 < y1")?.pair(cx, "[y0, y1]")?,
            pressure: t.num(cx, "pressure", "the pressure, ≠ 0")?,
        },
        _ => Load::EdgeMoment {
            edge: t.req_named(cx, "edge")?,
            moment: t.num(cx, "moment", "moment per unit length, ≠ 0")?,
        },
    })
}

fn parse_probe(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Probe> {
    t.check_unknown(cx, PROBE_KEYS)?;
    let name = t.require(cx, "name", "a unique, non-empty name")?.string()?.to_string();
    Ok(Probe { name, x: t.num(cx, "x", "x of the probe")?, y: t.num(cx, "y", "y of the probe")? })
}

fn parse_profile(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Profile> {
    t.check_unknown(cx, PROFILE_KEYS)?;
    let name = t.require(cx, "name", "a unique, non-empty name")?.string()?.to_string();
    let from = t.require(cx, "from", "start point [x, y]")?.pair(cx, "[x, y]")?;
    let to = t.require(cx, "to", "end point [x, y]")?.pair(cx, "[x, y]")?;
    let points = t
        .require(cx, "points", "number of sample points, ≥ 2")?
        .count(&format!("an integer between 2 and {}", super::MAX_PROFILE_POINTS))?;
    Ok(Profile { name, from, to, points })
}

fn parse_solver(cx: &mut Cx<'_>, t: &Tab<'_, '_>) -> Res<Solver> {
    t.check_unknown(cx, SOLVER_KEYS)?;
    let formulation = match t.get(cx, "formulation") {
        None => FormulationChoice::Auto,
        Some(l) => {
            const ALLOWED: &str = "allowed: \"auto\", 1, 2, 3 (the paper's three formulations)";
            match l.v.get_ref() {
                DeValue::String(s) if s.as_ref() == "auto" => FormulationChoice::Auto,
                DeValue::String(s) if matches!(s.as_ref(), "1" | "2" | "3") => {
                    return Err(
                        l.err(format!("{ALLOWED}; write the number without quotes: formulation = {s}"))
                    )
                }
                DeValue::String(_) => return Err(l.err(format!("unknown value; {ALLOWED}"))),
                DeValue::Integer(_) => {
                    let n = l.int()?;
                    FormulationChoice::from_number(n)
                        .ok_or_else(|| l.err(format!("unknown formulation; {ALLOWED}")))?
                }
                v => {
                    return Err(
                        l.err(format!("expected \"auto\" or an integer, found {}; {ALLOWED}", type_name(v)))
                    )
                }
            }
        }
    };
    let lcp: LcpChoice = t.opt_named(cx, "lcp")?.unwrap_or_default();
    Ok(Solver { formulation, lcp })
}
