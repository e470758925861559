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

/// The envelope of one combination group (`group = NAME` on its combinations).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GroupEnvelope {
    /// the group's name
    pub name: String,
    /// its combinations: indices into [`CombinedResult::runs`], in file order
    pub members: Vec<usize>,
    /// the envelope over them (its combination indices index `members`)
    pub envelope: Envelope,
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
    /// the input echo of the whole scene, its cases and every factor
    /// ([`crate::report::input`]; the runs' own results carry none)
    pub input: crate::report::input::Echo,
    /// the envelope of each combination group, in order of first appearance (empty when no
    /// combination has a group)
    pub groups: Vec<GroupEnvelope>,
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
        let mut result = crate::run::run_with(&plain, options).map_err(|e| in_combination(e, &c.name))?;
        result.input = None;
        runs.push(CombinationRun { combination: scene.explicit_factors(&c), result });
    }
    let envelope = envelope(&runs);
    let groups = group_envelopes(&runs);
    let input = crate::report::input::Echo::of(scene);
    Ok(CombinedResult { title: scene.title.clone(), runs, envelope, groups, input })
}

/// The envelope of each group of `runs` ([`GroupEnvelope`]), groups in order of first
/// appearance; combinations without a group are in none.
pub fn group_envelopes(runs: &[CombinationRun]) -> Vec<GroupEnvelope> {
    let mut groups: Vec<GroupEnvelope> = Vec::new();
    for (i, r) in runs.iter().enumerate() {
        let Some(g) = &r.combination.group else { continue };
        match groups.iter_mut().find(|e| &e.name == g) {
            Some(e) => e.members.push(i),
            None => groups.push(GroupEnvelope { name: g.clone(), members: vec![i], ..Default::default() }),
        }
    }
    for g in &mut groups {
        let members: Vec<&CombinationRun> = g.members.iter().map(|&i| &runs[i]).collect();
        g.envelope = envelope_of(&members);
    }
    groups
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
    envelope_of(&runs.iter().collect::<Vec<_>>())
}

/// [`envelope`] of some of the runs (its combination indices index `runs`).
fn envelope_of(runs: &[&CombinationRun]) -> Envelope {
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
    /// Each combination's tag in file and VTK array names, in the order of
    /// [`CombinedResult::runs`]: [`vtk_name`], with `-2`, `-3`, … added where two names
    /// sanitize alike (`a b` and `a_b`), so that no file or array overwrites another.
    pub fn tags(&self) -> Vec<String> {
        let mut used = std::collections::BTreeSet::from(["envelope".to_string()]);
        self.runs
            .iter()
            .map(|r| crate::report::write::unique_name(&vtk_name(&r.combination.name), &mut used))
            .collect()
    }

    /// The combination names, in the order of [`CombinedResult::runs`].
    pub fn names(&self) -> Vec<&str> {
        self.runs.iter().map(|r| r.combination.name.as_str()).collect()
    }

    /// The result document of a scene with cases (docs/scenes.md, "Load combinations"):
    /// `{ schema, title, combinations: [{ name, factors, group?, result }], envelope, groups? }`,
    /// each `result` a complete schema-1 result of SCENES.md; `envelope.design` the largest
    /// design quantity over the combinations with the one that governs it; `groups` (present
    /// when some combination has a group) one envelope per group, in the format of `envelope`
    /// with its own `combinations`.
    pub fn to_json(&self) -> Value {
        let combinations: Vec<Value> = self
            .runs
            .iter()
            .map(|r| {
                let factors: Map<String, Value> =
                    r.combination.factors.iter().map(|(n, f)| (n.clone(), json!(f))).collect();
                let mut c =
                    json!({ "name": r.combination.name, "factors": factors, "result": to_json(&r.result) });
                if let Some(g) = &r.combination.group {
                    c["group"] = json!(g);
                }
                c
            })
            .collect();
        let all: Vec<usize> = (0..self.runs.len()).collect();
        let mut doc = json!({
            "schema": 1,
            "title": self.title,
            "input": serde_json::to_value(&self.input).unwrap_or(Value::Null),
            "combinations": combinations,
            "envelope": self.envelope_json(&self.envelope, &all),
        });
        if !self.groups.is_empty() {
            let groups: Vec<Value> = self
                .groups
                .iter()
                .map(|g| {
                    let mut v = self.envelope_json(&g.envelope, &g.members);
                    v["name"] = json!(g.name);
                    v
                })
                .collect();
            doc["groups"] = json!(groups);
        }
        doc
    }

    /// The names of the runs `members` (indices into [`CombinedResult::runs`]).
    fn names_of(&self, members: &[usize]) -> Vec<&str> {
        members.iter().map(|&i| self.runs[i].combination.name.as_str()).collect()
    }

    /// The design quantities of the runs `members` with the governing combination
    /// ([`crate::report::design::governing`]).
    fn design_of(&self, members: &[usize]) -> Vec<(&'static str, f64, &str)> {
        let designs: Vec<(&str, &crate::report::DesignOut)> = members
            .iter()
            .filter_map(|&i| {
                let r = &self.runs[i];
                Some((r.combination.name.as_str(), r.result.design.as_ref()?))
            })
            .collect();
        crate::report::design::governing(&designs)
    }

    /// `{ combinations, vertices, probes, design }` of an envelope over the runs `members`.
    fn envelope_json(&self, env: &Envelope, members: &[usize]) -> Value {
        let names = self.names_of(members);
        let mut vertices = Map::new();
        vertices.insert("x".into(), json!(env.xs));
        vertices.insert("y".into(), json!(env.ys));
        for ((key, _, _), e) in QUANTITIES.iter().zip(&env.vertices) {
            vertices.insert((*key).into(), json!({ "value": e.value, "combination": e.combination }));
        }
        let probes: Map<String, Value> = env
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
        let design: Vec<Value> = self
            .design_of(members)
            .iter()
            .map(|(q, v, c)| json!({ "quantity": q, "value": v, "combination": c }))
            .collect();
        json!({ "combinations": names, "vertices": vertices, "probes": probes, "design": design })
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
    /// and per probe, with the governing combination, and the design quantities), then the
    /// envelope of each group.
    pub fn summary(&self) -> String {
        let names = self.names();
        let mut s = String::new();
        for r in &self.runs {
            let f: Vec<String> = r.combination.factors.iter().map(|(n, f)| format!("{f} × {n}")).collect();
            let group = r.combination.group.as_ref().map_or(String::new(), |g| format!(" (group {g})"));
            let _ = writeln!(s, "== combination {}{group}: {}", r.combination.name, f.join(" + "));
            s.push_str(&crate::report::text::summary(&r.result));
            s.push('\n');
        }
        let _ = writeln!(s, "== envelope over {} combination(s): {}", names.len(), names.join(", "));
        let all: Vec<usize> = (0..self.runs.len()).collect();
        self.envelope_lines(&mut s, &self.envelope, &all);
        for g in &self.groups {
            let names = self.names_of(&g.members);
            let _ = writeln!(s, "== envelope of group {}: {}", g.name, names.join(", "));
            self.envelope_lines(&mut s, &g.envelope, &g.members);
        }
        s
    }

    /// The text lines of an envelope over the runs `members`.
    fn envelope_lines(&self, s: &mut String, env: &Envelope, members: &[usize]) {
        let names = self.names_of(members);
        let units = self.units();
        for ((key, field, _), e) in QUANTITIES.iter().zip(&env.vertices) {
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
        for (name, per) in &env.probes {
            let cells: Vec<String> = QUANTITIES
                .iter()
                .zip(per)
                .map(|((key, field, _), (v, c))| {
                    format!("{key} {v:.6e}{} ({})", units.suffix(column_quantity(field)), names[*c])
                })
                .collect();
            let _ = writeln!(s, "probe {name}: {}", cells.join(", "));
        }
        for (q, v, c) in self.design_of(members) {
            let _ = writeln!(s, "design {q}: {v:.6e} ({c})");
        }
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
        for (r, tag) in self.runs.iter().zip(self.tags()) {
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
            // the design fields (docs of crate::report::vtk)
            for (field, values) in
                crate::post::wood_armer::FIELDS.iter().zip(crate::post::wood_armer::fields(g))
            {
                scalar(&mut s, &format!("{field}_{tag}"), &values);
            }
            if g.utilisation.len() == n {
                scalar(&mut s, &format!("utilisation_{tag}"), &g.utilisation);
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
            let mut used = std::collections::BTreeSet::new();
            for name in first.result.profiles.keys() {
                let curves: Vec<(String, &crate::report::ProfileOut)> = self
                    .runs
                    .iter()
                    .filter_map(|r| Some((r.combination.name.clone(), r.result.profiles.get(name)?)))
                    .collect();
                let base = crate::report::write::profile_file_name(name);
                let stem = crate::report::write::unique_name(base.trim_end_matches(".svg"), &mut used);
                for field in ["w", "reaction", "mx", "my"] {
                    let title = format!("{field} along {name}, every combination");
                    let svg =
                        crate::report::overlay::profile_overlay(&title, field, &curves, &first.result.units);
                    files.push((format!("envelope-{stem}-{field}.svg"), svg));
                }
            }
        }
        for (r, tag) in self.runs.iter().zip(self.tags()) {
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

    /// `report.html` of a scene with cases: each combination's sections (factors, group, model,
    /// certificate, summary, probes, design outputs), the envelope over the plate, its design
    /// quantities and per probe with the governing combination, the same for each combination
    /// group, the differential settlement by combination, and every figure among `files`.
    pub fn report_html(&self, files: &[(String, String)]) -> String {
        use crate::report::html::{run_sections_titled, Page};
        let names = self.names();
        let mut p = Page::new(&self.title);
        let header = crate::report::document::header_line(
            &self.title,
            Some(&self.input),
            &crate::report::document::utc_now(),
        );
        let warnings: Vec<(&str, &[String])> = self
            .runs
            .iter()
            .map(|r| (r.combination.name.as_str(), r.result.solve.warnings.as_slice()))
            .collect();
        crate::report::document::opening(&mut p, &header, &warnings);
        p.para(&format!(
            "{} combination(s), each solved as its own tensionless problem (never by superposing case results): {}.",
            names.len(),
            names.join(", ")
        ));
        p.part("Input");
        crate::report::document::input_tables(&mut p, &self.input);
        for r in &self.runs {
            let f: Vec<String> = r.combination.factors.iter().map(|(n, f)| format!("{f} × {n}")).collect();
            let group = r.combination.group.as_ref().map_or(String::new(), |g| format!(" (group {g})"));
            p.part(&format!("Combination {}{group}: {}", r.combination.name, f.join(" + ")));
            run_sections_titled(&mut p, &r.result, &format!("{}: ", r.combination.name));
        }
        let all: Vec<usize> = (0..self.runs.len()).collect();
        p.part("Envelope over every combination");
        self.envelope_sections(&mut p, &self.envelope, &all, "Envelope");
        for g in &self.groups {
            let title = format!("Envelope of group {}", g.name);
            p.part(&title);
            p.para(&format!(
                "The combinations of group {}: {}.",
                g.name,
                self.names_of(&g.members).join(", ")
            ));
            self.envelope_sections(&mut p, &g.envelope, &g.members, &title);
        }
        if let Some(first) = self.runs.first() {
            let designs: Vec<(&str, &crate::report::DesignOut)> = self
                .runs
                .iter()
                .filter_map(|r| Some((r.combination.name.as_str(), r.result.design.as_ref()?)))
                .collect();
            crate::report::design::settlement_by_combination(&mut p, &first.result.units, &designs);
        }
        crate::report::html::figure_sections(&mut p, files);
        p.finish()
    }

    /// The envelope tables of the runs `members`: over the plate, the design quantities, at the
    /// probes (section titles `TITLE over the plate`, …).
    fn envelope_sections(
        &self,
        p: &mut crate::report::html::Page,
        env: &Envelope,
        members: &[usize],
        title: &str,
    ) {
        use crate::report::html::num;
        let names = self.names_of(members);
        let units = self.units();
        p.section(&format!("{title} over the plate"));
        let rows: Vec<Vec<String>> = QUANTITIES
            .iter()
            .zip(&env.vertices)
            .filter(|(_, e)| !e.value.is_empty())
            .map(|((key, field, max), e)| {
                let (v, i) = govern(e.value.iter().copied(), *max);
                vec![units.label(key, column_quantity(field)), num(v), names[e.combination[i]].to_string()]
            })
            .collect();
        p.table(&["quantity".into(), "value".into(), "governing combination".into()], &rows);
        let design = self.design_of(members);
        if !design.is_empty() {
            p.section(&format!("{title}: design quantities"));
            crate::report::design::governing_table(p, &design);
        }
        if !env.probes.is_empty() {
            p.section(&format!("{title} at the probes"));
            let mut header = vec!["probe".to_string()];
            header.extend(QUANTITIES.iter().map(|q| units.label(q.0, column_quantity(q.1))));
            let rows: Vec<Vec<String>> = env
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
    }
}

/// A combination name as it appears in VTK array and file names.
pub fn vtk_name(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() || matches!(c, '_' | '-') { c } else { '_' }).collect()
}
