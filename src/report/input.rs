//! The input echo: the scene as the engine read it, every default made explicit, so that a
//! result file (`input` in the result JSON) and its report (the "Input" tables of report.html)
//! say on their own what they answer (docs/scenes.md, "Input echo").
//!
//! The echo is built once, as [`Section`]s of [`Field`]s in the scene file's own key names
//! and order; the JSON object and the HTML tables are two renderings of it. Each field names
//! its quantity (`length`, `pressure`, …), from which the scene's `[units]` give its unit
//! ([`crate::scene::Units::of`]). What a default resolves to is written out: a zone's thickness
//! that the plate's applies, a combination's factor 0 for a case it leaves out and 1 for the
//! self-weight, the punching distance of 2 d.

use crate::scene::{FoundationModel, Load, Scene, SupportAt, Theory, Units};
use serde_json::{json, Map, Value};

/// One key of the echo: its scene-file name, its value and its quantity (for the unit; ""
/// for a number without one, a name or a flag).
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    /// the scene-file key (`thickness`, `force`, …)
    pub key: &'static str,
    /// its value as parsed, defaults resolved
    pub value: Value,
    /// `length`, `area`, `force`, `pressure`, `moment`, `shear`, `modulus`, `stiffness`,
    /// `density`, `acceleration`, or "" (no unit)
    pub quantity: &'static str,
}

/// A table of the scene file (`[plate]`: one item) or an array of tables (`[[load]]`: one item
/// per entry).
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// the scene-file name (`plate`, `load`, …), the key of the echo's JSON
    pub key: &'static str,
    /// the heading of the report's table
    pub title: &'static str,
    /// whether the file holds an array of tables (`[[load]]`)
    pub list: bool,
    /// the entries (exactly one for a plain table)
    pub items: Vec<Vec<Field>>,
}

fn f(key: &'static str, value: impl Into<Value>, quantity: &'static str) -> Field {
    Field { key, value: value.into(), quantity }
}

/// An enum keyword as the scene file spells it (its `Display`).
fn word<T: std::fmt::Display>(v: T) -> Value {
    Value::from(v.to_string())
}

fn pair(p: [f64; 2]) -> Value {
    json!(p)
}

/// The fields of one load (`[[load]]` or `[[case.load]]`).
fn load_fields(l: &Load) -> Vec<Field> {
    let mut v = vec![f("kind", l.kind_name(), "")];
    match *l {
        Load::Point { x, y, force } => {
            v.extend([f("x", x, "length"), f("y", y, "length"), f("force", force, "force")]);
        }
        Load::Uniform { pressure } => v.push(f("pressure", pressure, "pressure")),
        Load::Patch { x, y, pressure } => v.extend([
            f("x", pair(x), "length"),
            f("y", pair(y), "length"),
            f("pressure", pressure, "pressure"),
        ]),
        Load::EdgeMoment { edge, moment } => {
            v.extend([f("edge", word(edge), ""), f("moment", moment, "moment")]);
        }
        Load::Line { from, to, force } => v.extend([
            f("from", pair(from), "length"),
            f("to", pair(to), "length"),
            f("force", pair(force), "shear"),
        ]),
    }
    v
}

fn column_fields(c: &crate::scene::Column) -> Vec<Field> {
    vec![
        f("name", c.name.as_str(), ""),
        f("at", pair(c.at), "length"),
        f("size", c.size.map_or(Value::from("point"), pair), "length"),
        f("force", c.force, "force"),
        f("moment", pair(c.moment), "force·length"),
    ]
}

/// The sections of the echo in the scene file's order, and their headings in the report
/// (the top-level keys, `scene`, come first and have none).
pub const SECTIONS: &[(&str, &str)] = &[
    ("plate", "Plate"),
    ("opening", "Openings"),
    ("zone", "Plate zones (a key a zone leaves out is the plate's)"),
    ("mesh", "Mesh"),
    ("mesh.refine", "Mesh refinement"),
    ("foundation", "Foundation"),
    ("foundation.zone", "Soil zones"),
    ("pile", "Piles"),
    ("support", "Supports"),
    ("load", "Loads"),
    ("column", "Columns"),
    ("case", "Load cases"),
    ("combination", "Combinations (every factor written out)"),
    ("design", "Design"),
    ("probe", "Probes"),
    ("profile", "Profiles"),
    ("solver", "Solver choices"),
];

fn title(key: &str) -> &'static str {
    SECTIONS.iter().find(|(k, _)| *k == key).map_or("Scene", |(_, t)| t)
}

/// The echo of `scene`: its sections in the scene file's order (empty ones left out).
pub fn sections(scene: &Scene) -> Vec<Section> {
    let one = |key, fields| Section { key, title: title(key), list: false, items: vec![fields] };
    let many = |key, items: Vec<Vec<Field>>| Section { key, title: title(key), list: true, items };
    let p = &scene.plate;
    let mut out = Vec::new();
    let mut top = vec![f("schema", scene.schema, ""), f("title", scene.title.as_str(), "")];
    top.push(f("gravity", scene.gravity, "acceleration"));
    out.push(one("scene", top));

    let mut plate = vec![f("theory", word(p.theory), "")];
    if p.outline.is_empty() {
        plate.extend([f("lx", p.lx, "length"), f("ly", p.ly, "length")]);
    } else {
        plate.push(f("outline", json!(p.outline), "length"));
    }
    plate.extend([
        f("thickness", p.thickness, "length"),
        f("young", p.young, "pressure"),
        f("poisson", p.poisson, ""),
    ]);
    if p.theory == Theory::Mindlin {
        plate.push(f("shear_factor", p.shear_factor, ""));
    }
    plate.push(f("density", p.density, "density"));
    out.push(one("plate", plate));
    if !scene.openings.is_empty() {
        let items = scene.openings.iter().map(|o| vec![f("outline", json!(o.outline), "length")]).collect();
        out.push(many("opening", items));
    }
    if !scene.zones.is_empty() {
        // a key left out of a zone is the plate's
        let items = scene
            .zones
            .iter()
            .map(|z| {
                vec![
                    f("outline", json!(z.outline), "length"),
                    f("thickness", z.thickness.unwrap_or(p.thickness), "length"),
                    f("young", z.young.unwrap_or(p.young), "pressure"),
                    f("poisson", z.poisson.unwrap_or(p.poisson), ""),
                    f("density", z.density.unwrap_or(p.density), "density"),
                ]
            })
            .collect();
        out.push(many("zone", items));
    }

    let m = &scene.mesh;
    let mut mesh = Vec::new();
    match m.size {
        Some(size) => mesh.push(f("size", size, "length")),
        None => mesh.extend([f("nx", m.nx, ""), f("ny", m.ny, "")]),
    }
    mesh.push(f("symmetry", word(m.symmetry), ""));
    out.push(one("mesh", mesh));
    if !m.refine.is_empty() {
        let items = m
            .refine
            .iter()
            .map(|r| vec![f("outline", json!(r.outline), "length"), f("size", r.size, "length")])
            .collect();
        out.push(many("mesh.refine", items));
    }

    let fd = &scene.foundation;
    let mut foundation = vec![f("model", word(fd.model), "")];
    match fd.model {
        FoundationModel::Winkler => foundation.extend([
            f("modulus", fd.modulus, "modulus"),
            f("interpolation", word(fd.interpolation), ""),
            f("contact", word(fd.contact), ""),
            f("pressure", word(fd.pressure), ""),
        ]),
        FoundationModel::HalfSpace => foundation.extend([
            f("young", fd.young, "pressure"),
            f("poisson", fd.poisson, ""),
            f("contact", word(fd.contact), ""),
            f("pressure", word(fd.pressure), ""),
        ]),
        FoundationModel::None => {}
    }
    if let Some(q) = fd.allowable {
        foundation.push(f("allowable", q, "pressure"));
        // (without a group it applies to every combination)
        foundation.push(f(
            "allowable_group",
            fd.allowable_group.as_deref().map_or(Value::from("every combination"), Value::from),
            "",
        ));
    }
    out.push(one("foundation", foundation));
    if !fd.zones.is_empty() {
        let items = fd
            .zones
            .iter()
            .map(|z| {
                vec![
                    f("outline", json!(z.outline), "length"),
                    f("modulus", z.modulus.unwrap_or(fd.modulus), "modulus"),
                ]
            })
            .collect();
        out.push(many("foundation.zone", items));
    }
    if !scene.piles.is_empty() {
        let opt = |v: Option<f64>| v.map_or(Value::Null, Value::from);
        let items = scene
            .piles
            .iter()
            .map(|q| {
                vec![
                    f("name", q.name.as_str(), ""),
                    f("at", pair(q.at), "length"),
                    f("stiffness", q.stiffness, "stiffness"),
                    f("tension", q.tension, ""),
                    f("capacity", opt(q.capacity), "force"),
                    f("tension_capacity", opt(q.tension_capacity), "force"),
                ]
            })
            .collect();
        out.push(many("pile", items));
    }
    if !scene.supports.is_empty() {
        let items = scene
            .supports
            .iter()
            .map(|s| {
                let mut v = match s.at {
                    SupportAt::Edge(e) => vec![f("edge", word(e), "")],
                    SupportAt::Stretch { from, to } => {
                        vec![f("from", pair(from), "length"), f("to", pair(to), "length")]
                    }
                };
                v.push(f("kind", word(s.kind), ""));
                v
            })
            .collect();
        out.push(many("support", items));
    }
    if !scene.loads.is_empty() {
        out.push(many("load", scene.loads.iter().map(load_fields).collect()));
    }
    if !scene.columns.is_empty() {
        out.push(many("column", scene.columns.iter().map(column_fields).collect()));
    }
    if !scene.cases.is_empty() {
        // one row per load or column share, under its case's name
        let mut items = Vec::new();
        for c in &scene.cases {
            for l in &c.loads {
                let mut v = vec![f("case", c.name.as_str(), ""), f("table", "load", "")];
                v.extend(load_fields(l));
                items.push(v);
            }
            for col in &c.columns {
                let mut v = vec![f("case", c.name.as_str(), ""), f("table", "column", "")];
                v.extend(column_fields(col));
                items.push(v);
            }
        }
        out.push(many("case", items));
        // every factor written: 0 for a case left out, 1 for the self-weight unless given
        let items = scene
            .effective_combinations()
            .iter()
            .map(|c| {
                // (as `[case, factor]` pairs in the cases' order, the self-weight last)
                let c = scene.explicit_factors(c);
                vec![
                    f("name", c.name.as_str(), ""),
                    f("group", c.group.as_deref().map_or(Value::Null, Value::from), ""),
                    f("factors", json!(c.factors), ""),
                ]
            })
            .collect();
        out.push(many("combination", items));
    }
    let punching = match scene.design.punching_distance {
        Some(a) => f("punching_distance", a, "length"),
        None => f("punching_distance", "2 d, d = 0.9 t (EN 1992-1-1 §6.4.2)", ""),
    };
    if !scene.columns.is_empty() || scene.cases.iter().any(|c| !c.columns.is_empty()) {
        out.push(one("design", vec![punching]));
    }
    if !scene.probes.is_empty() {
        let items = scene
            .probes
            .iter()
            .map(|q| vec![f("name", q.name.as_str(), ""), f("x", q.x, "length"), f("y", q.y, "length")])
            .collect();
        out.push(many("probe", items));
    }
    if !scene.profiles.is_empty() {
        let items = scene
            .profiles
            .iter()
            .map(|q| {
                vec![
                    f("name", q.name.as_str(), ""),
                    f("from", pair(q.from), "length"),
                    f("to", pair(q.to), "length"),
                    f("points", q.points, ""),
                ]
            })
            .collect();
        out.push(many("profile", items));
    }
    out.push(one(
        "solver",
        vec![f("formulation", word(scene.solver.formulation), ""), f("lcp", word(scene.solver.lcp), "")],
    ));
    out
}

/// Where a scene came from: its file (`built-in:NAME` for a built-in scene), size and SHA-256.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Source {
    /// the file as given on the command line, or `built-in:NAME`
    pub file: String,
    /// its length in bytes
    pub bytes: usize,
    /// its SHA-256, lower-case hex (what `sha256sum FILE` prints)
    pub sha256: String,
}

impl Source {
    /// The source record of `text` read from `file`.
    pub fn of(file: &str, text: &str) -> Source {
        use sha2::{Digest, Sha256};
        let digest = Sha256::digest(text.as_bytes());
        Source {
            file: file.to_string(),
            bytes: text.len(),
            sha256: digest.iter().map(|b| format!("{b:02x}")).collect(),
        }
    }
}

/// The input echo of a scene: its [`Section`]s, its `[units]` and, when the caller knows it,
/// the file it came from. Serialized (in this order) as the result JSON's `input`:
/// `{ source?, schema, title, gravity, plate: {…}, load: [{…}, …], …, units, quantities }`,
/// where `units` gives each quantity's unit name from `[units]` (empty without one) and
/// `quantities` maps `section.key` (`plate.thickness`; a load's by its kind, `load.line.force`)
/// to its quantity.
#[derive(Debug, Clone, PartialEq)]
pub struct Echo {
    /// the scene's sections, in the file's order
    pub sections: Vec<Section>,
    /// the scene's `[units]`
    pub units: Units,
    /// the scene file ([`Echo::with_source`])
    pub source: Option<Source>,
}

/// Every quantity of the echo (the keys of `input.units`).
pub const QUANTITIES: [&str; 11] = [
    "length",
    "area",
    "force",
    "pressure",
    "moment",
    "shear",
    "modulus",
    "stiffness",
    "force·length",
    "density",
    "acceleration",
];

impl Echo {
    /// The echo of `scene` (no source).
    pub fn of(scene: &Scene) -> Echo {
        Echo { sections: sections(scene), units: scene.units.clone(), source: None }
    }

    /// The same echo naming the scene file `file` with text `text` (its SHA-256).
    pub fn with_source(mut self, file: &str, text: &str) -> Echo {
        self.source = Some(Source::of(file, text));
        self
    }

    /// The unit of a field's quantity in the scene's units ("" when none).
    pub fn unit(&self, quantity: &str) -> String {
        self.units.of(quantity)
    }

    /// `section.key` → quantity, for the JSON's `quantities` (a load's keys by its kind).
    pub fn quantities(&self) -> Vec<(String, &'static str)> {
        let mut out: Vec<(String, &'static str)> = Vec::new();
        for s in &self.sections {
            for item in &s.items {
                let prefix = item_prefix(s.key, item);
                for x in item.iter().filter(|x| !x.quantity.is_empty()) {
                    let path =
                        if s.key == "scene" { x.key.to_string() } else { format!("{prefix}.{}", x.key) };
                    if !out.iter().any(|(p, _)| *p == path) {
                        out.push((path, x.quantity));
                    }
                }
            }
        }
        out
    }
}

/// The prefix of an item's keys in `quantities`: `load.KIND` for a load (a line load's force
/// is per unit length), `column` for a case's column share, else the section's key.
fn item_prefix(section: &str, item: &[Field]) -> String {
    let get = |k: &str| item.iter().find(|x| x.key == k).and_then(|x| x.value.as_str());
    match (get("kind"), get("table")) {
        (Some(k), _) => format!("load.{k}"),
        (None, Some(t)) => t.to_string(),
        (None, None) => section.to_string(),
    }
}

struct Item<'a>(&'a [Field]);

impl serde::Serialize for Item<'_> {
    fn serialize<S: serde::Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = ser.serialize_map(Some(self.0.len()))?;
        for x in self.0 {
            m.serialize_entry(x.key, &x.value)?;
        }
        m.end()
    }
}

impl serde::Serialize for Echo {
    fn serialize<S: serde::Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = ser.serialize_map(None)?;
        if let Some(src) = &self.source {
            m.serialize_entry("source", src)?;
        }
        for s in &self.sections {
            if s.key == "scene" {
                for x in s.items.iter().flatten() {
                    m.serialize_entry(x.key, &x.value)?;
                }
            } else if s.list {
                let items: Vec<Item> = s.items.iter().map(|i| Item(i)).collect();
                m.serialize_entry(s.key, &items)?;
            } else if let Some(i) = s.items.first() {
                m.serialize_entry(s.key, &Item(i))?;
            }
        }
        let units: Map<String, Value> =
            QUANTITIES.iter().map(|q| ((*q).to_string(), Value::from(self.unit(q)))).collect();
        m.serialize_entry("units", &units)?;
        let quantities: Map<String, Value> =
            self.quantities().into_iter().map(|(p, q)| (p, Value::from(q))).collect();
        m.serialize_entry("quantities", &quantities)?;
        m.end()
    }
}
