//! Load combinations end to end: each combination of a scene with `[[case]]`s is solved as its
//! own tensionless problem ([`crate::run::run_with`] on [`Scene::combination_scene`]), and the
//! results are enveloped.
//!
//! The contact problem is nonlinear — the contact set is part of the answer (eq. 24) — so a
//! combination $\sum_k f_k L_k$ is never obtained by superposing the case results; each one is
//! a complete run with its own LCP and certificate.
//!
//! **Envelope.** Over the combinations c = 1…m, per vertex of the full plate's grid and per
//! probe: $\max_c w_c$, $\min_c w_c$, $\max_c r_c$ (the largest contact pressure), $\max_c$ and
//! $\min_c$ of $m_x$, $m_y$, $m_{xy}$, each with the combination that governs it (the first in
//! file order on a tie). The values are exactly those of the runs (no interpolation or
//! rounding), so the envelope of one combination is that combination. A vertex of no plate cell
//! (outside a raft's outline, inside an opening) has no value (NaN, `null` in the JSON).

use crate::report::csv::column_quantity;
use crate::report::json::{to_json, to_pretty_string};
use crate::report::vtk::{num, write_rows};
use crate::report::RunResult;
use crate::run::Options;
use crate::scene::{Combination, Scene, SceneError};
use crate::Error;
use serde::Serialize;
use serde_json::{json, Map, Value};
use std::collections::BTreeMap;
use std::fmt::Write;

/// One solved combination.
#[derive(Debug, Clone)]
pub struct CombinationRun {
    /// the combination (name and factors)
    pub combination: Combination,
    /// its result, as a plain scene's
    pub result: RunResult,
}

/// An extreme per point: the value and the index of the combination that governs it.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Extremes {
    /// the extreme value at each point
    pub value: Vec<f64>,
    /// the index (into the result's `combinations`) of the governing combination at each point
    pub combination: Vec<usize>,
}

/// The quantities enveloped, in the order they are reported: (key, field, is a maximum).
pub const QUANTITIES: [(&str, &str, bool); 9] = [
    ("max_w", "w", true),
    ("min_w", "w", false),
    ("max_reaction", "reaction", true),
    ("max_mx", "mx", true),
    ("min_mx", "mx", false),
    ("max_my", "my", true),
    ("min_my", "my", false),
    ("max_mxy", "mxy", true),
    ("min_mxy", "mxy", false),
];

/// The envelope over the combinations.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Envelope {
    /// vertex x coordinates of the full plate's grid
    pub xs: Vec<f64>,
    /// vertex y coordinates
    pub ys: Vec<f64>,
    /// per quantity of [`QUANTITIES`] (same order): the extremes at every vertex (x fastest)
    pub vertices: Vec<Extremes>,
    /// probe name → per quantity of [`QUANTITIES`]: (value, governing combination index)
    pub probes: BTreeMap<String, Vec<(f64, usize)>>,
}

/// Every combination's result and their envelope.
#[derive(Debug, Clone)]
pub struct CombinedResult {
    /// the scene title
    pub title: String,
    /// the combinations in file order (only the one asked for with `--combination`)
    pub runs: Vec<CombinationRun>,
    /// the envelope over `runs`
    pub envelope: Envelope,
}

/// Solve every combination of `scene` (or only the one named `only`) and envelope them.
pub fn run_all(scene: &Scene, options: &Options, only: Option<&str>) -> Result<CombinedResult, Error> {
    scene.validate()?;
    let mut combos = scene.effective_combinations();
    if let Some(name) = only {
        let names: Vec<String> = combos.iter().map(|c| c.name.clone()).collect();
        combos.retain(|c| c.name == name);
        if combos.is_empty() {
            return Err(Error::Scene(SceneError::new(
                "--combination",
                name,
                format!("no such combination; combinations: {}", names.join(", ")),
            )));
        }
    }
    let mut runs = Vec::with_capacity(combos.len());
    for c in combos {
        let plain = scene.combination_scene(&c);
        let result = crate::run::run_with(&plain, options).map_err(|e| in_combination(e, &c.name))?;
        runs.push(CombinationRun { combination: c, result });
    }
    let envelope = envelope(&runs);
    Ok(CombinedResult { title: scene.title.clone(), runs, envelope })
}

/// The error of one combination, saying which.
fn in_combination(e: Error, name: &str) -> Error {
    let tag = |m: String| format!("combination \"{name}\": {m}");
    match e {
        Error::IllPosed(m) => Error::IllPosed(tag(m)),
        Error::Unsolved(m) => Error::Unsolved(tag(m)),
        Error::Certificate(m) => Error::Certificate(tag(m)),
        Error::Numerical(m) => Error::Numerical(tag(m)),
        Error::Resource(m) => Error::Resource(tag(m)),
        Error::Unsupported(m) => Error::Unsupported(tag(m)),
        other => other,
    }
}

fn vertex_field<'a>(r: &'a RunResult, field: &str) -> &'a [f64] {
    match field {
        "w" => &r.grid.w,
        "reaction" => &r.grid.reaction,
        "mx" => &r.grid.mx,
        "my" => &r.grid.my,
        _ => &r.grid.mxy,
    }
}

fn probe_field(p: &crate::report::ProbeOut, field: &str) -> f64 {
    match field {
        "w" => p.w,
        "reaction" => p.reaction,
        "mx" => p.mx,
        "my" => p.my,
        _ => p.mxy,
    }
}

/// The governing value of `values` (one per combination): the largest (`max`) or smallest,
/// the first on a tie; NaN never governs unless every value is NaN.
fn govern(values: impl Iterator<Item = f64>, max: bool) -> (f64, usize) {
    let mut best = (f64::NAN, 0);
    for (c, v) in values.enumerate() {
        let better = if max { v > best.0 } else { v < best.0 };
        if (best.0.is_nan() && !v.is_nan()) || better {
            best = (v, c);
        }
    }
    best
}

/// The envelope of `runs` (see the module docs).
pub fn envelope(runs: &[CombinationRun]) -> Envelope {
    let Some(first) = runs.first() else {
        return Envelope::default();
    };
    let g = &first.result.grid;
    let n = g.len();
    let vertices = QUANTITIES
        .iter()
        .map(|&(_, field, max)| {
            let mut e = Extremes { value: Vec::with_capacity(n), combination: Vec::with_capacity(n) };
            for i in 0..n {
                // a vertex of no plate cell (outside an outline, inside an opening) carries no
                // value: NaN (null in the JSON), never governing the plate's extremes
                if !g.vertex_on_plate(i % g.nx(), i / g.nx()) {
                    e.value.push(f64::NAN);
                    e.combination.push(0);
                    continue;
                }
                let (v, c) = govern(runs.iter().map(|r| vertex_field(&r.result, field)[i]), max);
                e.value.push(v);
                e.combination.push(c);
            }
            e
        })
        .collect();
    let probes = first
        .result
        .probes
        .keys()
        .map(|name| {
            let per = QUANTITIES
                .iter()
                .map(|&(_, field, max)| {
                    govern(runs.iter().map(|r| probe_field(&r.result.probes[name], field)), max)
                })
                .collect();
            (name.clone(), per)
        })
        .collect();
    Envelope { xs: g.xs.clone(), ys: g.ys.clone(), vertices, probes }
}

impl CombinedResult {
    /// The combination names, in the order of [`CombinedResult::runs`].
    pub fn names(&self) -> Vec<&str> {
        self.runs.iter().map(|r| r.combination.name.as_str()).collect()
    }

    /// The result document of a scene with cases (docs/scenes.md, "Load combinations"):
    /// `{ schema, title, combinations: [{ name, factors, result }], envelope }`, each `result`
    /// a complete schema-1 result of SCENES.md.
    pub fn to_json(&self) -> Value {
        let combinations: Vec<Value> = self
            .runs
            .iter()
            .map(|r| {
                let factors: Map<String, Value> =
                    r.combination.factors.iter().map(|(n, f)| (n.clone(), json!(f))).collect();
                json!({ "name": r.combination.name, "factors": factors, "result": to_json(&r.result) })
            })
            .collect();
        let names = self.names();
        let mut vertices = Map::new();
        vertices.insert("x".into(), json!(self.envelope.xs));
        vertices.insert("y".into(), json!(self.envelope.ys));
        for ((key, _, _), e) in QUANTITIES.iter().zip(&self.envelope.vertices) {
            vertices.insert((*key).into(), json!({ "value": e.value, "combination": e.combination }));
        }
        let probes: Map<String, Value> = self
            .envelope
            .probes
            .iter()
            .map(|(name, per)| {
                let q: Map<String, Value> = QUANTITIES
                    .iter()
                    .zip(per)
                    .map(|((key, _, _), (v, c))| {
                        ((*key).into(), json!({ "value": v, "combination": names[*c] }))
                    })
                    .collect();
                (name.clone(), Value::Object(q))
            })
            .collect();
        json!({
            "schema": 1,
            "title": self.title,
            "combinations": combinations,
            "envelope": { "combinations": names, "vertices": vertices, "probes": probes },
        })
    }

    /// [`CombinedResult::to_json`] pretty-printed, ending with a newline.
    pub fn to_json_string(&self) -> String {
        to_pretty_string(&self.to_json())
    }

    /// The scene's `[units]` (every combination's result carries the same).
    pub fn units(&self) -> crate::scene::Units {
        self.runs.first().map(|r| r.result.units.clone()).unwrap_or_default()
    }

    /// The text summary: each combination's summary, then the envelope (extremes over the plate
    /// and per probe, with the governing combination).
    pub fn summary(&self) -> String {
        let names = self.names();
        let units = self.units();
        let mut s = String::new();
        for r in &self.runs {
            let f: Vec<String> = r.combination.factors.iter().map(|(n, f)| format!("{f} × {n}")).collect();
            let _ = writeln!(s, "== combination {}: {}", r.combination.name, f.join(" + "));
            s.push_str(&crate::report::text::summary(&r.result));
            s.push('\n');
        }
        let _ = writeln!(s, "== envelope over {} combination(s): {}", names.len(), names.join(", "));
        for ((key, field, _), e) in QUANTITIES.iter().zip(&self.envelope.vertices) {
            let max = key.starts_with("max");
            let (v, i) = govern(e.value.iter().copied(), max);
            if e.value.is_empty() {
                continue;
            }
            let _ = writeln!(
                s,
                "plate  {key:<13} {v:>14.6e}{}  ({})",
                units.suffix(column_quantity(field)),
                names[e.combination[i]]
            );
        }
        for (name, per) in &self.envelope.probes {
            let cells: Vec<String> = QUANTITIES
                .iter()
                .zip(per)
                .map(|((key, field, _), (v, c))| {
                    format!("{key} {v:.6e}{} ({})", units.suffix(column_quantity(field)), names[*c])
                })
                .collect();
            let _ = writeln!(s, "probe {name}: {}", cells.join(", "));
        }
        s
    }

    /// A legacy VTK structured grid with, per combination NAME, the point fields `w_NAME`,
    /// `reaction_NAME`, `gap_NAME`, `contact_NAME`, `mx_NAME`, `my_NAME`, `mxy_NAME` (NAME with
    /// characters outside `A–Z a–z 0–9 _ -` replaced by `_`), then the envelope fields
    /// (`max_w`, …, `max_w_combination` the governing combination's index). None without a grid.
    pub fn to_vtk(&self) -> Option<String> {
        let first = &self.runs.first()?.result.grid;
        first.check().ok()?;
        let (nx, ny, n) = (first.nx(), first.ny(), first.len());
        let mut s = String::new();
        let title: String =
            self.title.chars().map(|c| if c.is_control() { ' ' } else { c }).take(200).collect();
        let _ = writeln!(s, "# vtk DataFile Version 3.0");
        let _ = writeln!(s, "{} (combinations)", title.trim());
        let _ = writeln!(s, "ASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS {nx} {ny} 1\nPOINTS {n} double");
        for j in 0..ny {
            for i in 0..nx {
                let _ = writeln!(s, "{} {} 0", num(first.xs[i]), num(first.ys[j]));
            }
        }
        let _ = writeln!(s, "POINT_DATA {n}");
        let scalar = |s: &mut String, name: &str, values: &[f64]| {
            let _ = writeln!(s, "SCALARS {name} double 1\nLOOKUP_TABLE default");
            write_rows(s, values);
        };
        for r in &self.runs {
            let tag = vtk_name(&r.combination.name);
            let g = &r.result.grid;
            let contact: Vec<f64> = g.in_contact.iter().map(|&c| f64::from(u8::from(c))).collect();
            for (field, values) in [
                ("w", &g.w),
                ("reaction", &g.reaction),
                ("gap", &g.gap),
                ("contact", &contact),
                ("mx", &g.mx),
                ("my", &g.my),
                ("mxy", &g.mxy),
            ] {
                scalar(&mut s, &format!("{field}_{tag}"), values);
            }
        }
        for ((key, _, _), e) in QUANTITIES.iter().zip(&self.envelope.vertices) {
            // (0 off the plate, as the per-combination fields)
            let value: Vec<f64> = e.value.iter().map(|v| if v.is_nan() { 0.0 } else { *v }).collect();
            scalar(&mut s, key, &value);
            let by: Vec<f64> = e.combination.iter().map(|&c| c as f64).collect();
            scalar(&mut s, &format!("{key}_combination"), &by);
        }
        Some(s)
    }

    /// Every output file: `result.json` ([`CombinedResult::to_json_string`]), `result.vtk`
    /// ([`CombinedResult::to_vtk`]), and per combination NAME its own figures and tables
    /// prefixed `NAME-` (`NAME-contact.svg`, `NAME-nodes.csv`, `NAME-profile-P.svg`,
    /// `NAME-profile-P.csv`), and per profile P `envelope-profile-P-{w,reaction,mx,my}.svg`:
    /// the field along the profile for every combination, overlaid (the envelope is their
    /// upper and lower hull).
    pub fn output_files(&self) -> std::io::Result<Vec<(String, String)>> {
        let mut files = vec![("result.json".to_string(), self.to_json_string())];
        if let Some(v) = self.to_vtk() {
            files.push(("result.vtk".into(), v));
        }
        if let Some(first) = self.runs.first() {
            for name in first.result.profiles.keys() {
                let curves: Vec<(String, &crate::report::ProfileOut)> = self
                    .runs
                    .iter()
                    .filter_map(|r| Some((r.combination.name.clone(), r.result.profiles.get(name)?)))
                    .collect();
                let stem = crate::report::write::profile_file_name(name);
                let stem = stem.trim_end_matches(".svg");
                for field in ["w", "reaction", "mx", "my"] {
                    let title = format!("{field} along {name}, every combination");
                    let svg =
                        crate::report::overlay::profile_overlay(&title, field, &curves, &first.result.units);
                    files.push((format!("envelope-{stem}-{field}.svg"), svg));
                }
            }
        }
        for r in &self.runs {
            let tag = vtk_name(&r.combination.name);
            let vtk = crate::report::vtk::VtkOptions::default();
            for (name, content) in crate::report::write::run_files_with(&r.result, vtk)? {
                if name != "result.json" && name != "result.vtk" {
                    files.push((format!("{tag}-{name}"), content));
                }
            }
        }
        let html = self.report_html(&files);
        files.push(("report.html".into(), html));
        Ok(files)
    }

    /// `report.html` of a scene with cases: each combination's sections (factors, model,
    /// certificate, summary, probes), the envelope over the plate and per probe with the
    /// governing combination, and every figure among `files`.
    pub fn report_html(&self, files: &[(String, String)]) -> String {
        use crate::report::html::{num, run_sections_titled, Page};
        let names = self.names();
        let units = self.units();
        let mut p = Page::new(&self.title);
        p.para(&format!(
            "{} combination(s), each solved as its own tensionless problem (never by superposing case results): {}.",
            names.len(),
            names.join(", ")
        ));
        for r in &self.runs {
            let f: Vec<String> = r.combination.factors.iter().map(|(n, f)| format!("{f} × {n}")).collect();
            p.section(&format!("Combination {}: {}", r.combination.name, f.join(" + ")));
            run_sections_titled(&mut p, &r.result, &format!("{}: ", r.combination.name));
        }
        p.section("Envelope over the plate");
        let rows: Vec<Vec<String>> = QUANTITIES
            .iter()
            .zip(&self.envelope.vertices)
            .filter(|(_, e)| !e.value.is_empty())
            .map(|((key, field, max), e)| {
                let (v, i) = govern(e.value.iter().copied(), *max);
                vec![units.label(key, column_quantity(field)), num(v), names[e.combination[i]].to_string()]
            })
            .collect();
        p.table(&["quantity".into(), "value".into(), "governing combination".into()], &rows);
        if !self.envelope.probes.is_empty() {
            p.section("Envelope at the probes");
            let mut header = vec!["probe".to_string()];
            header.extend(QUANTITIES.iter().map(|q| units.label(q.0, column_quantity(q.1))));
            let rows: Vec<Vec<String>> = self
                .envelope
                .probes
                .iter()
                .map(|(name, per)| {
                    let mut row = vec![name.clone()];
                    row.extend(per.iter().map(|(v, c)| format!("{} ({})", num(*v), names[*c])));
                    row
                })
                .collect();
            p.table(&header, &rows);
        }
        crate::report::html::figure_sections(&mut p, files);
        p.finish()
    }
}

/// A combination name as it appears in VTK array and file names.
pub fn vtk_name(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() || matches!(c, '_' | '-') { c } else { '_' }).collect()
}
