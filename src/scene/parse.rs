//! Scene file → [`Scene`]: toml's span-carrying [`DeTable`] is walked key by key, so that every
//! refusal (unknown key, missing key, wrong type, key that does not apply) names the dotted key,
//! the value as written and its line. Range checks are left to [`Scene::validate`]; the
//! [`Locations`] recorded here put the line and the written value back on its errors.

use std::collections::HashMap;
use std::ops::Range;

use toml::de::{DeString, DeTable, DeValue};
use toml::Spanned;

use super::{
    Case, Combination, Edge, FormulationChoice, Foundation, FoundationModel, LcpChoice, Load, Mesh, Named,
    Plate, Probe, Profile, Scene, SceneError, Solver, Support, SupportKind, Symmetry, Theory,
    DEFAULT_SHEAR_FACTOR, MAX_ITEMS, SCHEMA,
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

/// Where each key read from the file sits: its 1-based line and its value as written.
#[derive(Debug, Default)]
pub(crate) struct Locations {
    map: HashMap<String, (usize, String)>,
}

impl Locations {
    /// Puts the line (and the value as written) on an error of [`Scene::validate`]: the key's own
    /// line when the file has the key, else the line of the nearest enclosing table.
    pub(crate) fn locate(&self, mut e: SceneError) -> SceneError {
        if let Some((line, written)) = self.map.get(&e.key) {
            e.line = Some(*line);
            if !written.is_empty() {
                e.value = written.clone();
            }
            return e;
        }
        let mut key = e.key.as_str();
        while let Some(p) = parent(key) {
            if let Some((line, _)) = self.map.get(p) {
                e.line = Some(*line);
                return e;
            }
            key = p;
        }
        e
    }
}

/// `load[2].x` → `load[2]` → `load`; `plate.lx` → `plate`; `plate` → none.
fn parent(key: &str) -> Option<&str> {
    key.rfind(['.', '[']).map(|i| &key[..i])
}

struct Cx<'s> {
    src: &'s str,
    line_starts: Vec<usize>,
    locs: Locations,
}

impl<'s> Cx<'s> {
    fn new(src: &'s str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(src.match_indices('\n').map(|(i, _)| i + 1));
        Cx { src, line_starts, locs: Locations::default() }
    }

    /// 1-based line of byte offset `offset`.
    fn line(&self, offset: usize) -> usize {
        self.line_starts.partition_point(|&s| s <= offset).max(1)
    }

    /// The source text of `span`, shortened for messages.
    fn written(&self, span: Range<usize>) -> String {
        shorten(self.src.get(span).unwrap_or(""))
    }

    fn record(&mut self, key: String, line: usize, written: String) {
        self.locs.map.entry(key).or_insert((line, written));
    }
}

fn shorten(s: &str) -> String {
    crate::truncate::truncate(s.trim(), MAX_WRITTEN)
}

fn type_name(v: &DeValue<'_>) -> &'static str {
    match v {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a float",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a date-time",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

/// One value read from the file, with its dotted key, its line and its text.
struct Leaf<'a, 'i> {
    key: String,
    line: usize,
    written: String,
    v: &'a Spanned<DeValue<'i>>,
}

impl<'a, 'i> Leaf<'a, 'i> {
    fn err(&self, message: impl Into<String>) -> SceneError {
        SceneError {
            key: self.key.clone(),
            value: self.written.clone(),
            line: Some(self.line),
            message: message.into(),
        }
    }

    fn type_err(&self, expected: &str) -> SceneError {
        self.err(format!("expected {expected}, found {}", type_name(self.v.get_ref())))
    }

    fn num(&self) -> Res<f64> {
        match self.v.get_ref() {
            DeValue::Float(f) => f.as_str().parse::<f64>().map_err(|_| self.err("not a valid number")),
            DeValue::Integer(i) => match i64::from_str_radix(i.as_str(), i.radix()) {
                Ok(n) => Ok(n as f64),
                Err(_) if i.radix() == 10 => {
                    i.as_str().parse::<f64>().map_err(|_| self.err("not a valid number"))
                }
                Err(_) => Err(self.err("integer out of range")),
            },
            _ => Err(self.type_err("a number")),
        }
    }

    fn int(&self) -> Res<i64> {
        match self.v.get_ref() {
            DeValue::Integer(i) => {
                i64::from_str_radix(i.as_str(), i.radix()).map_err(|_| self.err("integer out of range"))
            }
            DeValue::Float(_) => {
                Err(self
                    .err("expected an integer, found a float (write it without a decimal point or exponent)"))
            }
            _ => Err(self.type_err("an integer")),
        }
    }

    /// A non-negative integer that fits `usize` (`allowed` is said on refusal).
    fn count(&self, allowed: &str) -> Res<usize> {
        let n = self.int()?;
        usize::try_from(n).map_err(|_| self.err(format!("must be {allowed}")))
    }

    fn string(&self) -> Res<&'a str> {
        match self.v.get_ref() {
            DeValue::String(s) => Ok(s.as_ref()),
            _ => Err(self.type_err("a string")),
        }
    }

    fn named<T: Named>(&self) -> Res<T> {
        let s = self.string().map_err(|e| SceneError {
            message: format!("{}; allowed: {}", e.message, allowed::<T>()),
            ..e
        })?;
        T::ALL
            .iter()
            .copied()
            .find(|t| t.name() == s)
            .ok_or_else(|| self.err(format!("unknown value; allowed: {}", allowed::<T>())))
    }

    fn pair(&self, cx: &Cx<'_>, what: &str) -> Res<[f64; 2]> {
        let DeValue::Array(a) = self.v.get_ref() else {
            return Err(self.type_err(&format!("an array of two numbers {what}")));
        };
        if a.len() != 2 {
            return Err(self.err(format!(
                "expected an array of two numbers {what}, found {} element{}",
                a.len(),
                if a.len() == 1 { "" } else { "s" }
            )));
        }
        let mut out = [0.0; 2];
        for (i, e) in a.iter().enumerate() {
            let leaf = Leaf {
                key: format!("{}[{i}]", self.key),
                line: cx.line(e.span().start),
                written: cx.written(e.span()),
                v: e,
            };
            out[i] = leaf.num()?;
        }
        Ok(out)
    }
}

fn allowed<T: Named>() -> String {
    T::ALL.iter().map(|t| format!("\"{}\"", t.name())).collect::<Vec<_>>().join(", ")
}

/// A table of the file: its dotted path (empty for the top level) and header line.
struct Tab<'a, 'i> {
    path: String,
    line: Option<usize>,
    t: &'a DeTable<'i>,
}

impl<'a, 'i> Tab<'a, 'i> {
    fn key(&self, k: &str) -> String {
        if self.path.is_empty() {
            k.to_string()
        } else {
            format!("{}.{k}", self.path)
        }
    }

    fn describe(&self) -> String {
        if self.path.is_empty() {
            "the top level".to_string()
        } else {
            format!("[{}]", self.path)
        }
    }

    /// Entries in file order.
    fn entries(&self) -> Vec<(&'a Spanned<DeString<'i>>, &'a Spanned<DeValue<'i>>)> {
        let mut v: Vec<_> = self.t.iter().collect();
        v.sort_by_key(|(k, _)| k.span().start);
        v
    }

    /// Refuses the first key (in file order) that is not in `allowed`.
    fn check_unknown(&self, cx: &Cx<'_>, allowed: &[&str]) -> Res<()> {
        for (k, v) in self.entries() {
            let name: &str = k.get_ref().as_ref();
            if !allowed.contains(&name) {
                let hint =
                    closest(name, allowed).map(|c| format!(" (did you mean `{c}`?)")).unwrap_or_default();
                return Err(SceneError {
                    key: self.key(name),
                    value: cx.written(v.span()),
                    line: Some(cx.line(k.span().start)),
                    message: format!(
                        "unknown key `{name}` in {}{hint}; allowed keys: {}",
                        self.describe(),
                        allowed.join(", ")
                    ),
                });
            }
        }
        Ok(())
    }

    /// Refuses the first key (in file order) of `keys` that is present, with `message(key)`.
    fn refuse_present(&self, cx: &Cx<'_>, keys: &[&str], message: impl Fn(&str) -> String) -> Res<()> {
        for (k, v) in self.entries() {
            let name: &str = k.get_ref().as_ref();
            if keys.contains(&name) {
                return Err(SceneError {
                    key: self.key(name),
                    value: cx.written(v.span()),
                    line: Some(cx.line(k.span().start)),
                    message: message(name),
                });
            }
        }
        Ok(())
    }

    fn get(&self, cx: &mut Cx<'_>, k: &str) -> Option<Leaf<'a, 'i>> {
        let (ks, v) = self.t.get_key_value(k)?;
        let leaf =
            Leaf { key: self.key(k), line: cx.line(ks.span().start), written: cx.written(v.span()), v };
        cx.record(leaf.key.clone(), leaf.line, leaf.written.clone());
        Some(leaf)
    }

    fn require(&self, cx: &mut Cx<'_>, k: &str, what: &str) -> Res<Leaf<'a, 'i>> {
        self.get(cx, k).ok_or_else(|| SceneError {
            key: self.key(k),
            value: String::new(),
            line: self.line,
            message: format!("missing required key `{k}` in {} ({what})", self.describe()),
        })
    }

    fn num(&self, cx: &mut Cx<'_>, k: &str, what: &str) -> Res<f64> {
        self.require(cx, k, what)?.num()
    }

    fn opt_named<T: Named>(&self, cx: &mut Cx<'_>, k: &str) -> Res<Option<T>> {
        self.get(cx, k).map(|l| l.named::<T>()).transpose()
    }

    fn req_named<T: Named>(&self, cx: &mut Cx<'_>, k: &str) -> Res<T> {
        self.require(cx, k, &format!("one of {}", allowed::<T>()))?.named::<T>()
    }
}

/// The required top-level table `k`.
fn req_table<'a, 'i>(cx: &mut Cx<'_>, root: &Tab<'a, 'i>, k: &str) -> Res<Tab<'a, 'i>> {
    table(cx, root, k)?.ok_or_else(|| SceneError {
        key: k.to_string(),
        value: String::new(),
        line: None,
        message: format!("missing required table [{k}]"),
    })
}

/// The top-level table `k`, if present.
fn table<'a, 'i>(cx: &mut Cx<'_>, root: &Tab<'a, 'i>, k: &str) -> Res<Option<Tab<'a, 'i>>> {
    let Some(leaf) = root.get(cx, k) else {
        return Ok(None);
    };
    match leaf.v.get_ref() {
        DeValue::Table(t) => Ok(Some(Tab { path: leaf.key.clone(), line: Some(leaf.line), t })),
        DeValue::Array(_) => {
            Err(leaf.err(format!("expected a table, found an array: write one [{k}] table, not [[{k}]]")))
        }
        _ => Err(leaf.type_err(&format!("a table ([{k}])"))),
    }
}

/// The tables of the array of tables `k` (`[[k]]`) of `root` (the top level or a `[[case]]`),
/// empty when absent.
fn array_of_tables<'a, 'i>(cx: &mut Cx<'_>, root: &Tab<'a, 'i>, k: &str) -> Res<Vec<Tab<'a, 'i>>> {
    let Some(leaf) = root.get(cx, k) else {
        return Ok(Vec::new());
    };
    let a = match leaf.v.get_ref() {
        DeValue::Array(a) => a,
        DeValue::Table(_) => {
            return Err(
                leaf.err(format!("expected an array of tables, found a table: write [[{k}]], not [{k}]"))
            )
        }
        _ => return Err(leaf.type_err(&format!("an array of tables ([[{k}]])"))),
    };
    if a.len() > MAX_ITEMS {
        return Err(leaf.err(format!("at most {MAX_ITEMS} [[{k}]] tables are allowed")));
    }
    let mut out = Vec::with_capacity(a.len());
    for (i, e) in a.iter().enumerate() {
        let path = format!("{}[{i}]", root.key(k));
        let line = cx.line(e.span().start);
        let DeValue::Table(t) = e.get_ref() else {
            return Err(SceneError {
                key: path,
                value: cx.written(e.span()),
                line: Some(line),
                message: format!(
                    "expected a table, found {}: every element of `{k}` is a [[{k}]] table",
                    type_name(e.get_ref())
                ),
            });
        };
        cx.record(path.clone(), line, String::new());
        out.push(Tab { path, line: Some(line), t });
    }
    Ok(out)
}

/// The allowed key closest to `name` (edit distance ≤ 2, or a plural/singular slip).
fn closest<'k>(name: &str, allowed: &[&'k str]) -> Option<&'k str> {
    allowed
        .iter()
        .map(|a| (levenshtein(name, a), *a))
        .filter(|(d, a)| *d <= 2 && *d < a.len())
        .min_by_key(|(d, _)| *d)
        .map(|(_, a)| a)
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// A TOML syntax error: the line, the toml message, and (best effort) the dotted key of the
/// offending line.
fn syntax_error(src: &str, e: &toml::de::Error) -> SceneError {
    let cx = Cx::new(src);
    let offset = e.span().map(|s| s.start).unwrap_or(0).min(src.len());
    let line = cx.line(offset);
    let text = src.lines().nth(line - 1).unwrap_or("");
    SceneError {
        key: guess_key(src, line),
        value: shorten(text),
        line: Some(line),
        message: format!("TOML syntax error: {} (in `{}`)", e.message(), shorten(text)),
    }
}

/// The dotted key that line `line` (1-based) most likely defines: the bare key before `=`,
/// prefixed by the last table header above it (`[[load]]` counted to give `load[i]`).
fn guess_key(src: &str, line: usize) -> String {
    let lines: Vec<&str> = src.lines().collect();
    let Some(here) = lines.get(line.saturating_sub(1)) else {
        return String::new();
    };
    let bare = |s: &str| -> Option<String> {
        let (k, _) = s.split_once('=')?;
        let k = k.trim();
        (!k.is_empty() && k.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.')))
            .then(|| k.to_string())
    };
    let Some(key) = bare(here) else {
        return String::new();
    };
    let mut prefix = String::new();
    let mut counts: HashMap<String, usize> = HashMap::new();
    for l in &lines[..line.saturating_sub(1)] {
        let t = l.trim();
        if let Some(name) = t.strip_prefix("[[").and_then(|r| r.split_once("]]")) {
            let name = name.0.trim().to_string();
            let c = counts.entry(name.clone()).or_insert(0);
            prefix = format!("{name}[{c}]");
            *c += 1;
        } else if let Some(name) = t.strip_prefix('[').and_then(|r| r.split_once(']')) {
            prefix = name.0.trim().to_string();
        }
    }
    if prefix.is_empty() {
        key
    } else {
        format!("{prefix}.{key}")
    }
}

/// Parses a scene file into a [`Scene`] (defaults filled, not yet validated) and the locations
/// of its keys.
/// Refuse, before the TOML parser builds its tree (for 10⁶ tables that alone costs seconds and
/// gigabytes), a document with more than [`MAX_ITEMS`] `[[load]]`, `[[probe]]` or `[[profile]]`
/// headers, naming the line of the first one too many. (Inline arrays of tables are counted
/// after parsing, by [`array_of_tables`].)
fn count_headers(text: &str) -> Res<()> {
    const NAMES: [&str; 3] = ["load", "probe", "profile"];
    let mut counts = [0usize; 3];
    for (i, line) in text.lines().enumerate() {
        let Some(rest) = line.trim_start().strip_prefix("[[") else { continue };
        let name = rest.split("]]").next().unwrap_or("").trim();
        if let Some(k) = NAMES.iter().position(|&n| n == name) {
            counts[k] += 1;
            if counts[k] > MAX_ITEMS {
                return Err(SceneError {
                    key: name.into(),
                    value: String::new(),
                    line: Some(i + 1),
                    message: format!("at most {MAX_ITEMS} [[{name}]] tables are allowed (this is one more)"),
                });
            }
        }
    }
    Ok(())
}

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
    let supports = array_of_tables(&mut cx, &root, "support")?
        .iter()
        .map(|t| parse_support(&mut cx, t))
        .collect::<Res<Vec<_>>>()?;
    let loads = array_of_tables(&mut cx, &root, "load")?
        .iter()
        .map(|t| parse_load(&mut cx, t))
        .collect::<Res<Vec<_>>>()?;
    let probes = array_of_tables(&mut cx, &root, "probe")?
        .iter()
        .map(|t| parse_probe(&mut cx, t))
        .collect::<Res<Vec<_>>>()?;
    let profiles = array_of_tables(&mut cx, &root, "profile")?
        .iter()
        .map(|t| parse_profile(&mut cx, t))
        .collect::<Res<Vec<_>>>()?;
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
    let cases = array_of_tables(&mut cx, &root, "case")?
        .iter()
        .map(|t| parse_case(&mut cx, t))
        .collect::<Res<Vec<_>>>()?;
    let combinations = array_of_tables(&mut cx, &root, "combination")?
        .iter()
        .map(|t| parse_combination(&mut cx, t))
        .collect::<Res<Vec<_>>>()?;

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
    let loads = array_of_tables(cx, t, "load")?.iter().map(|l| parse_load(cx, l)).collect::<Res<Vec<_>>>()?;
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
