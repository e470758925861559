//! Comparison of regenerated golden data with the files, rule by rule ([`super::Rule`],
//! tolerances in [`super::tol`]), and the report of [`check`].

use super::*;

// ---------------------------------------------------------------------------------------------
// Report

/// The worst deviation found in a file, or one beyond tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct Deviation {
    /// JSON path (`profiles.x-axis.w[3]`, `M[4][7]`), or a description for structure
    pub path: String,
    /// golden value as text
    pub golden: String,
    /// regenerated value as text
    pub fresh: String,
    /// `|fresh − golden| / scale` (∞ for a structural or exact-rule difference)
    pub deviation: f64,
    /// the tolerance at that path (0 for exact rules)
    pub tolerance: f64,
}

/// Outcome of one file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileStatus {
    /// every value within tolerance
    Pass,
    /// some value beyond tolerance, or a structural difference
    Fail,
    /// expected but absent
    Missing,
    /// present but no case produces it
    Extra,
    /// the file could not be read or parsed, or the case could not be regenerated
    Error,
}

/// One row of the report.
#[derive(Debug, Clone)]
pub struct FileReport {
    /// path relative to the golden directory
    pub file: String,
    /// outcome
    pub status: FileStatus,
    /// number of values compared
    pub compared: usize,
    /// largest `deviation / tolerance` among the toleranced values, with its deviation
    pub worst: Option<Deviation>,
    /// differences beyond tolerance (at most [`MAX_LISTED`] kept; `failures_total` counts all)
    pub failures: Vec<Deviation>,
    /// number of differences beyond tolerance
    pub failures_total: usize,
    /// free text (an error message, what was skipped)
    pub note: String,
}

/// Differences kept per file in [`FileReport::failures`].
pub const MAX_LISTED: usize = 8;

/// Largest deviation per scale class across all files.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassMax {
    /// the class, prefixed by the file kind (`result.deflection`, `lcp.z.g`, …)
    pub class: String,
    /// largest relative deviation
    pub deviation: f64,
    /// its tolerance
    pub tolerance: f64,
    /// values compared
    pub compared: usize,
}

/// The report of [`check`].
#[derive(Debug, Clone, Default)]
pub struct Report {
    /// one row per expected or extra file
    pub files: Vec<FileReport>,
    /// largest deviation per class
    pub classes: Vec<ClassMax>,
    /// problems that are not about one file (a pending scene that now runs)
    pub problems: Vec<String>,
    /// notes (pending scenes still refused as expected)
    pub notes: Vec<String>,
}

impl Report {
    /// `true` when every file passed and there is no problem.
    pub fn passed(&self) -> bool {
        self.problems.is_empty() && self.files.iter().all(|f| f.status == FileStatus::Pass)
    }

    /// The files that did not pass.
    pub fn failed(&self) -> Vec<&FileReport> {
        self.files.iter().filter(|f| f.status != FileStatus::Pass).collect()
    }

    /// The report as text: a table of files with their largest deviation, a table of the
    /// largest deviation per field class, then the differences and problems.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let w = self.files.iter().map(|f| f.file.len()).max().unwrap_or(4).max(4);
        let _ = writeln!(
            s,
            "{:<w$}  {:<7}  {:>8}  {:>10}  {:>8}  worst at",
            "file", "status", "values", "max dev", "tol"
        );
        for f in &self.files {
            let status = match f.status {
                FileStatus::Pass => "ok",
                FileStatus::Fail => "FAIL",
                FileStatus::Missing => "MISSING",
                FileStatus::Extra => "EXTRA",
                FileStatus::Error => "ERROR",
            };
            let (dev, tolerance, at) = match &f.worst {
                Some(d) => (fmt_dev(d.deviation), fmt_dev(d.tolerance), d.path.clone()),
                None => ("-".into(), "-".into(), String::new()),
            };
            let _ = writeln!(
                s,
                "{:<w$}  {status:<7}  {:>8}  {dev:>10}  {tolerance:>8}  {at}",
                f.file, f.compared
            );
        }
        if !self.classes.is_empty() {
            let cw = self.classes.iter().map(|c| c.class.len()).max().unwrap_or(5).max(5);
            let _ = writeln!(s, "\n{:<cw$}  {:>8}  {:>10}  {:>8}", "class", "values", "max dev", "tol");
            for c in &self.classes {
                let _ = writeln!(
                    s,
                    "{:<cw$}  {:>8}  {:>10}  {:>8}",
                    c.class,
                    c.compared,
                    fmt_dev(c.deviation),
                    fmt_dev(c.tolerance)
                );
            }
        }
        for f in self.failed() {
            let _ = writeln!(
                s,
                "\n{}: {:?}{}",
                f.file,
                f.status,
                if f.note.is_empty() { String::new() } else { format!(" ({})", f.note) }
            );
            for d in &f.failures {
                let _ = writeln!(
                    s,
                    "  {}: golden {} fresh {} (deviation {} > tolerance {})",
                    d.path,
                    d.golden,
                    d.fresh,
                    fmt_dev(d.deviation),
                    fmt_dev(d.tolerance)
                );
            }
            if f.failures_total > f.failures.len() {
                let _ = writeln!(s, "  … {} more", f.failures_total - f.failures.len());
            }
        }
        for n in &self.notes {
            let _ = writeln!(s, "\nnote: {n}");
        }
        for p in &self.problems {
            let _ = writeln!(s, "\nproblem: {p}");
        }
        let bad = self.failed().len();
        let _ = writeln!(
            s,
            "\n{}: {} files, {} not passing, {} other problems",
            if self.passed() { "golden check passed" } else { "golden check FAILED" },
            self.files.len(),
            bad,
            self.problems.len()
        );
        s
    }
}

pub(super) fn fmt_dev(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.is_infinite() {
        "inf".into()
    } else {
        format!("{v:.2e}")
    }
}

/// Accumulates the comparison of one file.
pub(super) struct Cmp<'a> {
    pub(super) file: FileReport,
    pub(super) rule: &'a dyn Fn(&[Seg]) -> Rule,
    pub(super) scales: BTreeMap<String, f64>,
    /// degenerate problem: `ExactUnlessDegenerate` leaves are skipped unless indexed …
    pub(super) degenerate_problem: bool,
    /// … and indexed ones (`basis[i]`) are skipped for these indices
    pub(super) degenerate_index: BTreeSet<usize>,
    pub(super) prefix: &'static str,
    pub(super) classes: BTreeMap<String, ClassMax>,
    pub(super) worst_ratio: f64,
}

impl<'a> Cmp<'a> {
    pub(super) fn new(file: &str, prefix: &'static str, rule: &'a dyn Fn(&[Seg]) -> Rule) -> Self {
        Cmp {
            file: FileReport {
                file: file.into(),
                status: FileStatus::Pass,
                compared: 0,
                worst: None,
                failures: vec![],
                failures_total: 0,
                note: String::new(),
            },
            rule,
            scales: BTreeMap::new(),
            degenerate_problem: false,
            degenerate_index: BTreeSet::new(),
            prefix,
            classes: BTreeMap::new(),
            worst_ratio: -1.0,
        }
    }

    pub(super) fn collect_scales(&mut self, v: &Value, path: &mut Vec<Seg>) {
        match v {
            Value::Object(m) => {
                for (k, e) in m {
                    path.push(Seg::Key(k.clone()));
                    self.collect_scales(e, path);
                    path.pop();
                }
            }
            Value::Array(a) => {
                for (i, e) in a.iter().enumerate() {
                    path.push(Seg::Index(i));
                    self.collect_scales(e, path);
                    path.pop();
                }
            }
            Value::Number(n) => {
                if let Rule::Relative { class, .. } = (self.rule)(path) {
                    let e = self.scales.entry(class).or_insert(0.0);
                    *e = e.max(n.as_f64().unwrap_or(0.0).abs());
                }
            }
            _ => {}
        }
    }

    pub(super) fn fail(&mut self, d: Deviation) {
        self.file.status = FileStatus::Fail;
        self.file.failures_total += 1;
        if self.file.failures.len() < MAX_LISTED {
            self.file.failures.push(d);
        }
    }

    pub(super) fn structure(&mut self, path: &[Seg], golden: &Value, fresh: &Value, what: &str) {
        self.fail(Deviation {
            path: format!("{} ({what})", path_string(path)),
            golden: short(golden),
            fresh: short(fresh),
            deviation: f64::INFINITY,
            tolerance: 0.0,
        });
    }

    pub(super) fn compare(&mut self, golden: &Value, fresh: &Value, path: &mut Vec<Seg>) {
        let rule = (self.rule)(path);
        if let Rule::Ignored(_) = rule {
            return;
        }
        if rule == Rule::ExactUnlessDegenerate && is_scalar(golden) && is_scalar(fresh) {
            let indexed = path.iter().rev().find_map(|s| if let Seg::Index(i) = s { Some(*i) } else { None });
            let skip = match indexed {
                Some(i) => self.degenerate_index.contains(&i),
                None => self.degenerate_problem,
            };
            if skip {
                return;
            }
        }
        match (golden, fresh) {
            (Value::Object(a), Value::Object(b)) => {
                for k in a.keys().chain(b.keys().filter(|k| !a.contains_key(*k))).collect::<BTreeSet<_>>() {
                    path.push(Seg::Key(k.clone()));
                    match (a.get(k), b.get(k)) {
                        (Some(x), Some(y)) => self.compare(x, y, path),
                        (Some(x), None) => {
                            if !matches!((self.rule)(path), Rule::Ignored(_)) {
                                self.structure(
                                    path,
                                    x,
                                    &Value::Null,
                                    "key missing in the regenerated document",
                                )
                            }
                        }
                        (None, Some(y)) => {
                            if !matches!((self.rule)(path), Rule::Ignored(_)) {
                                self.structure(path, &Value::Null, y, "key missing in the golden file")
                            }
                        }
                        (None, None) => {}
                    }
                    path.pop();
                }
            }
            (Value::Array(a), Value::Array(b)) => {
                if a.len() != b.len() {
                    let what =
                        format!("array length {} in the golden file, {} regenerated", a.len(), b.len());
                    self.structure(path, golden, fresh, &what);
                    return;
                }
                for (i, (x, y)) in a.iter().zip(b).enumerate() {
                    path.push(Seg::Index(i));
                    self.compare(x, y, path);
                    path.pop();
                }
            }
            (Value::Number(x), Value::Number(y)) => {
                self.file.compared += 1;
                let (x, y) = (x.as_f64().unwrap_or(f64::NAN), y.as_f64().unwrap_or(f64::NAN));
                match rule {
                    Rule::Relative { tol, class, family } => {
                        let scale = self.scales.get(&class).copied().unwrap_or(0.0);
                        let diff = (x - y).abs();
                        let dev = if diff == 0.0 {
                            0.0
                        } else if scale > 0.0 {
                            diff / scale
                        } else {
                            f64::INFINITY
                        };
                        let key = format!("{}.{family}", self.prefix);
                        let c = self.classes.entry(key.clone()).or_insert(ClassMax {
                            class: key,
                            deviation: 0.0,
                            tolerance: tol,
                            compared: 0,
                        });
                        c.compared += 1;
                        c.deviation = c.deviation.max(dev);
                        let d = Deviation {
                            path: path_string(path),
                            golden: x.to_string(),
                            fresh: y.to_string(),
                            deviation: dev,
                            tolerance: tol,
                        };
                        let ratio = dev / tol;
                        if ratio > self.worst_ratio && dev > 0.0 {
                            self.worst_ratio = ratio;
                            self.file.worst = Some(d.clone());
                        }
                        if dev.is_nan() || tol.is_nan() || dev > tol {
                            self.fail(d);
                        }
                    }
                    _ => {
                        if x != y {
                            self.fail(Deviation {
                                path: path_string(path),
                                golden: x.to_string(),
                                fresh: y.to_string(),
                                deviation: f64::INFINITY,
                                tolerance: 0.0,
                            });
                        }
                    }
                }
            }
            (a, b) => {
                let same_kind = std::mem::discriminant(a) == std::mem::discriminant(b);
                if !is_scalar(a) || !is_scalar(b) || !same_kind {
                    self.structure(path, a, b, "different JSON types");
                } else {
                    self.file.compared += 1;
                    if a != b {
                        self.fail(Deviation {
                            path: path_string(path),
                            golden: short(a),
                            fresh: short(b),
                            deviation: f64::INFINITY,
                            tolerance: 0.0,
                        });
                    }
                }
            }
        }
    }

    pub(super) fn run(mut self, golden: &Value, fresh: &Value) -> (FileReport, Vec<ClassMax>) {
        self.collect_scales(golden, &mut vec![]);
        self.collect_scales(fresh, &mut vec![]);
        self.compare(golden, fresh, &mut vec![]);
        (self.file, self.classes.into_values().collect())
    }
}

pub(super) fn short(v: &Value) -> String {
    crate::truncate::truncate(&v.to_string(), 60)
}

pub(super) fn error_row(file: &str, status: FileStatus, note: String) -> FileReport {
    FileReport {
        file: file.into(),
        status,
        compared: 0,
        worst: None,
        failures: vec![],
        failures_total: 0,
        note,
    }
}

/// Compare a result JSON `candidate` (a regenerated case, or a port's output) with the golden
/// text, by the rules of golden/README.md; `degenerate`: the candidate's LCP is degenerate, so
/// `solve.pivots` is not compared. Returns the file's row and its per-family maxima.
pub fn compare_result_text(
    file: &str,
    golden: &str,
    candidate: &str,
    degenerate: bool,
) -> (FileReport, Vec<ClassMax>) {
    let parse = |t: &str, what: &str| {
        serde_json::from_str::<Value>(t).map_err(|e| format!("{what}: invalid JSON: {e}"))
    };
    let (golden, fresh) = match (parse(golden, "golden file"), parse(candidate, "candidate")) {
        (Ok(g), Ok(f)) => (g, f),
        (Err(e), _) | (_, Err(e)) => return (error_row(file, FileStatus::Error, e), vec![]),
    };
    let u = u_components(&fresh);
    let rule = |p: &[Seg]| result_rule(p, &u);
    let mut cmp = Cmp::new(file, "result", &rule);
    cmp.degenerate_problem = degenerate;
    cmp.run(&golden, &fresh)
}

/// Compare an LCP document `candidate` ([`lcp_document`], or a port's file of the same schema)
/// with the golden text, by the rules of golden/README.md. Returns the file's row and its
/// per-family maxima.
pub fn compare_lcp_text(file: &str, text: &str, candidate: &Value) -> (FileReport, Vec<ClassMax>) {
    let fresh = candidate;
    let mut golden: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => return (error_row(file, FileStatus::Error, format!("invalid JSON: {e}")), vec![]),
    };
    let mut fresh = fresh.clone();
    let layout = Layout::of(&fresh);
    let indices = |v: &Value, k: &str| -> BTreeSet<usize> {
        v[k].as_array()
            .map_or(BTreeSet::new(), |a| a.iter().filter_map(|x| x.as_u64()).map(|x| x as usize).collect())
    };
    let degenerate: BTreeSet<usize> =
        indices(&golden, "degenerate").union(&indices(&fresh, "degenerate")).copied().collect();
    // the contact set: compared as a set, leaving out contact nodes whose pair is degenerate
    let skip = layout.degenerate_contact(&degenerate);
    let (gc, fc) = (indices(&golden, "contact"), indices(&fresh, "contact"));
    let differ: Vec<usize> = gc.symmetric_difference(&fc).filter(|k| !skip.contains(k)).copied().collect();
    for v in [&mut golden, &mut fresh] {
        if let Some(o) = v.as_object_mut() {
            o.remove("contact");
        }
    }
    let rule = |p: &[Seg]| lcp_rule(p, &layout);
    let mut cmp = Cmp::new(file, "lcp", &rule);
    cmp.degenerate_problem = !degenerate.is_empty();
    cmp.degenerate_index = degenerate.clone();
    let (mut row, classes) = cmp.run(&golden, &fresh);
    row.compared += 1;
    if !differ.is_empty() {
        row.status = FileStatus::Fail;
        row.failures_total += 1;
        row.failures.insert(
            0,
            Deviation {
                path: "contact".into(),
                golden: format!("{gc:?}"),
                fresh: format!("{fc:?}"),
                deviation: f64::INFINITY,
                tolerance: 0.0,
            },
        );
        row.failures.truncate(MAX_LISTED);
    }
    if !degenerate.is_empty() {
        row.note = format!(
            "{} degenerate indices: their basis entries and the pivot count not compared",
            degenerate.len()
        );
    }
    (row, classes)
}

/// Check the golden directory `dir` against a fresh regeneration of every case.
pub fn check(dir: &Path) -> Result<Report, Error> {
    let g = generate_all()?;
    check_generation(dir, &g)
}

/// [`check`] with an existing generation (tests regenerate once and check several directories).
pub fn check_generation(dir: &Path, g: &Generation) -> Result<Report, Error> {
    let mut report = Report::default();
    let mut classes: BTreeMap<String, ClassMax> = BTreeMap::new();
    let mut merge = |cs: Vec<ClassMax>| {
        for c in cs {
            let e = classes.entry(c.class.clone()).or_insert(ClassMax {
                deviation: 0.0,
                compared: 0,
                ..c.clone()
            });
            e.deviation = e.deviation.max(c.deviation);
            e.compared += c.compared;
        }
    };
    let expected: BTreeSet<String> = files(g).into_iter().map(|(p, _)| p).collect();
    let present = existing_files(dir)?;
    let read = |rel: &str| -> Result<Option<String>, Error> {
        let p = dir.join(rel);
        match std::fs::read_to_string(&p) {
            Ok(t) => Ok(Some(t)),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(Error::Io { context: format!("reading {}", p.display()), source: e }),
        }
    };
    for c in &g.cases {
        let name = c.case.name;
        // scene: parsed and compared as a Scene
        let rel = format!("scenes/{name}.toml");
        report.files.push(match read(&rel)? {
            None => error_row(&rel, FileStatus::Missing, String::new()),
            Some(t) => match Scene::from_toml_str(&t) {
                Err(e) => error_row(&rel, FileStatus::Error, format!("does not parse: {e}")),
                Ok(s) if s == c.scene => {
                    FileReport { compared: 1, ..error_row(&rel, FileStatus::Pass, String::new()) }
                }
                Ok(_) => FileReport {
                    compared: 1,
                    failures_total: 1,
                    failures: vec![Deviation {
                        path: "scene".into(),
                        golden: "the file's scene".into(),
                        fresh: format!("the case's scene ({})", c.case.name),
                        deviation: f64::INFINITY,
                        tolerance: 0.0,
                    }],
                    ..error_row(&rel, FileStatus::Fail, "the scene differs from the case's scene".into())
                },
            },
        });
        // the JSON files of the case, each with its comparison
        type Compare<'c> = Box<dyn Fn(&str, &str) -> (FileReport, Vec<ClassMax>) + 'c>;
        let mut jsons: Vec<(String, Compare)> = vec![(
            format!("results/{name}.json"),
            Box::new(|rel: &str, t: &str| compare_result_text(rel, t, &c.result_text, c.degenerate)),
        )];
        if let Some(doc) = &c.lcp {
            jsons.push((
                format!("lcp/{name}.json"),
                Box::new(move |rel: &str, t: &str| compare_lcp_text(rel, t, doc)),
            ));
        }
        if let Some(doc) = &c.matrices {
            jsons.push((
                format!("matrices/{name}.json"),
                Box::new(move |rel: &str, t: &str| compare_matrices_text(rel, t, doc)),
            ));
        }
        for (rel, compare) in jsons {
            match read(&rel)? {
                None => report.files.push(error_row(&rel, FileStatus::Missing, String::new())),
                Some(t) => {
                    let (row, cs) = compare(&rel, &t);
                    merge(cs);
                    report.files.push(row);
                }
            }
        }
    }
    // manifest: exact
    let rel = "manifest.json";
    let fresh = manifest(g);
    report.files.push(match read(rel)? {
        None => error_row(rel, FileStatus::Missing, String::new()),
        Some(t) => match serde_json::from_str::<Value>(&t) {
            Err(e) => error_row(rel, FileStatus::Error, format!("invalid JSON: {e}")),
            Ok(golden) => {
                let rule = |_: &[Seg]| Rule::Exact;
                Cmp::new(rel, "manifest", &rule).run(&golden, &fresh).0
            }
        },
    });
    for extra in present.difference(&expected) {
        report.files.push(error_row(extra, FileStatus::Extra, "no golden case produces this file".into()));
    }
    for p in &g.pending {
        match &p.state {
            Ok(m) => {
                report.notes.push(format!("pending scene {}: still refused as unsupported ({m})", p.name))
            }
            Err(m) => report.problems.push(format!("pending scene {}: {m}", p.name)),
        }
    }
    report.classes = classes.into_values().collect();
    Ok(report)
}
