//! A sweep as a table (CSV and Markdown, one row per point) and figures (SVG): each profile's
//! deflection and pressure overlaid across the points, and each scalar output against each
//! swept key (one series per combination of the other keys' values).
//!
//! Columns: the swept keys, `combination` (a scene with `[[case]]`s only: one row per point
//! and combination), `contact_fraction`, `contact_area`, `max_w`
//! (`summary.max_deflection`), `max_reaction`, `max_abs_mx`, `max_abs_my` (the largest |mx|,
//! |my| over the full plate's vertex grid), per probe NAME `lifted:NAME` (1 when the probe is
//! lifted off, 0 in contact), `complementarity` (the certificate's max |rᵢ gᵢ|),
//! `balance_relative` (the global balance, ≤ 1e-9 for every certified answer), `seconds`, and
//! `error` (empty for a certified point; a failed point has only its values and its error).
//!
//! **Units.** When the scene names its `[units]`, the Markdown header cells carry them
//! (`max_w [m]`) and the CSV opens with a `# units: …` comment line before its header
//! ([`crate::report::csv::units_comment`]; the header's names stay as above): the scalar
//! columns, `seconds [s]`, and a swept key when its unit follows from its name (a coordinate,
//! size or thickness is a length, `force` a force, `pressure` and `young` pressures, `moment`
//! a moment per unit length).

use super::{Point, Sweep};
use crate::report::svg::{line_plot, Axis, Series};
use crate::report::RunResult;
use crate::scene::fmt_value;
use std::fmt::Write;

/// The scalar outputs of a point, in column order (name, value).
pub fn scalars(r: &RunResult) -> Vec<(&'static str, f64)> {
    let amax = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    vec![
        ("contact_fraction", r.summary.contact_fraction),
        ("contact_area", r.summary.contact_area),
        ("max_w", r.summary.max_deflection),
        ("max_reaction", r.summary.max_reaction),
        ("max_abs_mx", amax(&r.grid.mx)),
        ("max_abs_my", amax(&r.grid.my)),
    ]
}

/// The numeric columns of a certified point's row, named as in the header ([`Sweep::header`]):
/// [`scalars`], `lifted:NAME` per probe of `probes` (1 lifted, 0 in contact; absent when the
/// result has no such probe), `complementarity` and `balance_relative`. The Python package's
/// sweep rows carry the same columns.
pub fn point_values(r: &RunResult, probes: &[String]) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = scalars(r).into_iter().map(|(n, v)| (n.to_string(), v)).collect();
    for name in probes {
        if let Some(q) = r.probes.get(name) {
            out.push((format!("lifted:{name}"), f64::from(u8::from(!q.in_contact))));
        }
    }
    out.push(("complementarity".into(), r.solve.certificate.complementarity));
    out.push(("balance_relative".into(), r.solve.balance.relative));
    out
}

const SCALARS: [&str; 6] =
    ["contact_fraction", "contact_area", "max_w", "max_reaction", "max_abs_mx", "max_abs_my"];

/// The quantity of a column ([`crate::scene::Units::of`]; "" for none or unknown), `seconds`
/// aside: a scalar column's, or a swept key's from its last name (`load[0].x` → `x`).
fn column_quantity(column: &str) -> &'static str {
    let leaf = column.rsplit('.').next().unwrap_or(column);
    let leaf = leaf.split('[').next().unwrap_or(leaf);
    match (column, leaf) {
        ("contact_area", _) => "area",
        ("max_w", _) => "length",
        ("max_reaction", _) => "pressure",
        ("max_abs_mx" | "max_abs_my", _) => "moment",
        (_, "x" | "y" | "lx" | "ly" | "thickness" | "size") if column.contains('.') => "length",
        (_, "force") => "force",
        (_, "pressure" | "young") => "pressure",
        (_, "moment") => "moment",
        _ => "",
    }
}

impl Sweep {
    /// The scene's `[units]` (those of its first certified point; none without one).
    pub fn units(&self) -> crate::scene::Units {
        self.points.iter().find_map(|p| p.outcome.as_ref().ok()).map(|r| r.units.clone()).unwrap_or_default()
    }

    /// The unit of a column in the scene's units ("" when not named or dimensionless).
    fn unit(&self, column: &str) -> String {
        if column == "seconds" {
            return "s".into();
        }
        self.units().of(column_quantity(column))
    }

    /// Column names.
    pub fn header(&self) -> Vec<String> {
        let mut h: Vec<String> = self.keys.iter().map(|k| k.key.clone()).collect();
        if !self.combinations.is_empty() {
            h.push("combination".into());
        }
        h.extend(SCALARS.iter().map(|s| s.to_string()));
        h.extend(self.probes.iter().map(|p| format!("lifted:{p}")));
        h.extend(["complementarity", "balance_relative", "seconds", "error"].map(String::from));
        h
    }

    /// The cells of every row (numbers in shortest round-trip form).
    pub fn rows(&self) -> Vec<Vec<String>> {
        self.points
            .iter()
            .map(|p| {
                let mut row: Vec<String> = p.values.iter().map(|&v| fmt_value(v)).collect();
                if !self.combinations.is_empty() {
                    row.push(p.combination.clone().unwrap_or_default());
                }
                match &p.outcome {
                    Ok(r) => {
                        let values = point_values(r, &self.probes);
                        let value = |name: &str| values.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
                        row.extend(SCALARS.iter().map(|n| value(n).map_or(String::new(), fmt_value)));
                        row.extend(self.probes.iter().map(|n| {
                            value(&format!("lifted:{n}")).map_or(String::new(), |v| (v as u8).to_string())
                        }));
                        row.extend(
                            ["complementarity", "balance_relative"]
                                .map(|n| value(n).map_or(String::new(), fmt_value)),
                        );
                        row.push(format!("{:.3}", p.seconds));
                        row.push(String::new());
                    }
                    Err(e) => {
                        row.extend(std::iter::repeat_n(String::new(), SCALARS.len() + self.probes.len() + 2));
                        row.push(format!("{:.3}", p.seconds));
                        row.push(e.clone());
                    }
                }
                row
            })
            .collect()
    }

    /// The table as CSV (RFC 4180 quoting where needed).
    pub fn csv(&self) -> String {
        let quote = |c: &str| {
            if c.contains([',', '"', '\n']) {
                format!("\"{}\"", c.replace('"', "\"\""))
            } else {
                c.to_string()
            }
        };
        let header = self.header();
        // (the seconds column has a unit whatever the scene names: only with named units)
        let mut s = if self.units().is_empty() {
            String::new()
        } else {
            crate::report::csv::units_comment(header.iter().map(String::as_str), |c| self.unit(c))
        };
        for row in std::iter::once(header).chain(self.rows()) {
            let cells: Vec<String> = row.iter().map(|c| quote(c)).collect();
            let _ = writeln!(s, "{}", cells.join(","));
        }
        s
    }

    /// The table as Markdown.
    pub fn markdown(&self) -> String {
        let mut s = String::new();
        let title = if self.title.is_empty() { "sweep" } else { &self.title };
        let _ = writeln!(s, "# {title}: {} points\n", self.points.len());
        let header: Vec<String> = self
            .header()
            .into_iter()
            .map(|c| match self.unit(&c) {
                u if u.is_empty() || self.units().is_empty() => c,
                u => format!("{c} [{u}]"),
            })
            .collect();
        let _ = writeln!(s, "| {} |", header.join(" | "));
        let _ = writeln!(s, "|{}", "---|".repeat(header.len()));
        for row in self.rows() {
            let cells: Vec<String> = row.iter().map(|c| c.replace('|', "\\|").replace('\n', " ")).collect();
            let _ = writeln!(s, "| {} |", cells.join(" | "));
        }
        s
    }

    /// A point's label in legends: `key=value, …` (and its combination, if any), without the
    /// key `skip`.
    fn label(&self, p: &Point, skip: Option<usize>) -> String {
        let parts: Vec<String> = self
            .keys
            .iter()
            .zip(&p.values)
            .enumerate()
            .filter(|(i, _)| Some(*i) != skip)
            .map(|(_, (k, v))| format!("{}={}", k.key, fmt_value(*v)))
            .chain(p.combination.clone())
            .collect();
        parts.join(", ")
    }

    /// Every figure as `(file name, SVG)`: `overlay-PROFILE-w.svg` and
    /// `overlay-PROFILE-reaction.svg` per profile (one curve per certified point, against the
    /// arc length from the profile's start), and `KEY-vs-SCALAR.svg` per swept key with at
    /// least two values and per scalar column (log x when the values are positive and span more
    /// than a factor 100), and `contact-boundaries.svg`: every point's contact boundary on the
    /// plate outline (with the point loads marked).
    pub fn figures(&self) -> Vec<(String, String)> {
        let mut files = Vec::new();
        let ok: Vec<(&Point, &RunResult)> =
            self.points.iter().filter_map(|p| p.outcome.as_ref().ok().map(|r| (p, r))).collect();
        if let Some((_, first)) = ok.first() {
            for name in first.profiles.keys() {
                let curves: Vec<(String, &crate::report::ProfileOut)> = ok
                    .iter()
                    .filter_map(|(v, r)| Some((self.label(v, None), r.profiles.get(name)?)))
                    .collect();
                let file = crate::report::write::profile_file_name(name);
                let stem = file.trim_start_matches("profile-").trim_end_matches(".svg");
                for field in ["w", "reaction"] {
                    let title = format!("{field} along {name} across the sweep");
                    let svg = crate::report::overlay::profile_overlay(&title, field, &curves, &first.units);
                    files.push((format!("overlay-{stem}-{field}.svg"), svg));
                }
            }
        }
        if let Some((_, first)) = ok.first() {
            let sets: Vec<(String, Vec<Vec<[f64; 2]>>)> =
                ok.iter().map(|(v, r)| (self.label(v, None), r.summary.contact_boundary.clone())).collect();
            let loads: Vec<[f64; 2]> = ok.iter().flat_map(|(_, r)| r.load_points.iter().copied()).collect();
            let svg = crate::report::svg::contact_curves_svg(
                "contact boundaries across the sweep",
                first,
                &sets,
                &loads,
            );
            files.push(("contact-boundaries.svg".into(), svg));
        }
        for (ki, key) in self.keys.iter().enumerate() {
            if key.values.len() < 2 {
                continue;
            }
            let log = key.values.iter().all(|&v| v > 0.0) && {
                let (lo, hi) =
                    key.values.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
                hi / lo > 100.0
            };
            for (si, scalar) in SCALARS.iter().enumerate() {
                // one series per combination of the other keys' values
                let mut groups: Vec<(String, Vec<f64>, Vec<f64>)> = Vec::new();
                for (v, r) in &ok {
                    let label = self.label(v, Some(ki));
                    let y = scalars(r)[si].1;
                    let x = v.values[ki];
                    match groups.iter_mut().find(|g| g.0 == label) {
                        Some(g) => {
                            g.1.push(x);
                            g.2.push(y);
                        }
                        None => groups.push((label, vec![x], vec![y])),
                    }
                }
                let series = groups
                    .into_iter()
                    .map(|(l, x, y)| {
                        let name = if l.is_empty() { scalar.to_string() } else { l };
                        Series::new(&name, &x, &y).marker(crate::report::svg::Mark::Circle)
                    })
                    .collect();
                let units = self.units();
                let xl = units.label(&key.key, column_quantity(&key.key));
                let x = if log { Axis::log(&xl) } else { Axis::linear(&xl) };
                let y = Axis::linear(&units.label(scalar, column_quantity(scalar)));
                let svg = line_plot(&format!("{scalar} against {}", key.key), x, y, series);
                let stem: String = key
                    .key
                    .chars()
                    .map(|c| if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') { c } else { '_' })
                    .collect();
                files.push((format!("{stem}-vs-{scalar}.svg"), svg));
            }
        }
        files
    }

    /// Every output file: `sweep.csv`, `sweep.md` and the [figures](Sweep::figures).
    pub fn output_files(&self) -> Vec<(String, String)> {
        let mut files =
            vec![("sweep.csv".to_string(), self.csv()), ("sweep.md".to_string(), self.markdown())];
        files.extend(self.figures());
        files
    }
}
