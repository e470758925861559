//! The report's design sections (report.html): the Wood–Armer maxima, the bearing check and
//! the differential settlement of one run ([`crate::result::DesignOut`]), and, for a scene with
//! combinations, the same quantities by combination group with the governing combination. The
//! values are the result's; this module only formats them.

use super::html::{num, Page};
use super::{DesignOut, RunResult, SettlementPair};
use crate::post::wood_armer::FIELDS;
use crate::scene::Units;

fn at(p: [f64; 2]) -> String {
    format!("({}, {})", p[0], p[1])
}

fn pair(p: &SettlementPair) -> [String; 4] {
    [format!("{}–{}", p.between[0], p.between[1]), num(p.difference), num(p.distance), num(p.distortion)]
}

/// The "Design outputs" section of one run (nothing when the run has none).
pub fn run_section(p: &mut Page, r: &RunResult, prefix: &str) {
    let Some(d) = &r.design else { return };
    let u = &r.units;
    p.section(&format!("{prefix}Design outputs"));
    if !d.wood_armer.is_empty() {
        p.para(
            "Wood–Armer design moments (Wood 1968; Armer 1968): the moments orthogonal reinforcement \
             along x and y must resist on each face so that in every direction the resisting normal \
             moment is at least the applied one. Bottom: the face on the foundation (sagging); top: \
             hogging, as magnitudes (docs/method/post-processing.md §7). The largest over the plate's \
             vertices; a peak under a point load or point column depends on the mesh.",
        );
        let rows: Vec<Vec<String>> = FIELDS
            .iter()
            .filter_map(|k| {
                let e = d.wood_armer.get(*k)?;
                Some(vec![(*k).to_string(), num(e.max), at(e.at)])
            })
            .collect();
        p.table(&["design moment".into(), u.label("max", "moment"), u.label("at", "length")], &rows);
    }
    if let Some(b) = &d.bearing {
        p.pairs(&[
            (u.label("allowable bearing pressure", "pressure"), num(b.allowable)),
            ("max utilisation".into(), format!("{:.4} at {}", b.max_utilisation, at(b.at))),
            (u.label("pressure there", "pressure"), num(b.max_pressure)),
            (
                u.label("area exceeding the allowable", "area"),
                format!("{} ({:.1} % of the plate)", num(b.area_exceeding), 100.0 * b.fraction_exceeding),
            ),
        ]);
    }
    if let Some(t) = &d.settlement {
        p.para(&format!(
            "Differential settlement between the {}: the pair with the largest |Δw| and the pair with \
             the largest angular distortion |Δw|/L (L their distance in plan).",
            t.between
        ));
        settlement_table(p, u, &[("largest |Δw|", &t.max_difference), ("largest Δw/L", &t.max_distortion)]);
    }
}

fn settlement_table(p: &mut Page, u: &Units, rows: &[(&str, &SettlementPair)]) {
    let header =
        ["".into(), "between".into(), u.label("|Δw|", "length"), u.label("L", "length"), "Δw/L".into()];
    let rows: Vec<Vec<String>> = rows
        .iter()
        .map(|(what, q)| {
            let mut row = vec![(*what).to_string()];
            row.extend(pair(q));
            row
        })
        .collect();
    p.table(&header, &rows);
}

/// The design quantities of one run: `(name, value)` in report order.
pub type Quantities = [(&'static str, Option<f64>); 8];

/// The design quantities of one run, in report order: the Wood–Armer maxima of [`FIELDS`],
/// the largest bearing utilisation and the area exceeding the allowable, the largest
/// differential settlement and angular distortion (None: the run has no such value).
pub fn quantities(d: &DesignOut) -> Quantities {
    let wa = |k: &str| d.wood_armer.get(k).map(|e| e.max);
    [
        ("max mx_bottom", wa(FIELDS[0])),
        ("max my_bottom", wa(FIELDS[1])),
        ("max mx_top", wa(FIELDS[2])),
        ("max my_top", wa(FIELDS[3])),
        ("max bearing utilisation", d.bearing.map(|b| b.max_utilisation)),
        ("area exceeding the allowable", d.bearing.map(|b| b.area_exceeding)),
        ("max differential settlement |Δw|", d.settlement.as_ref().map(|t| t.max_difference.difference)),
        ("max angular distortion Δw/L", d.settlement.as_ref().map(|t| t.max_distortion.distortion)),
    ]
}

/// The design quantities ([`quantities`]) of a set of runs `(combination name, design)` with
/// the combination that governs each: the largest over the runs (the first on a tie); a
/// quantity no run has is left out.
pub fn governing<'a>(runs: &[(&'a str, &'a DesignOut)]) -> Vec<(&'static str, f64, &'a str)> {
    let per: Vec<(&str, Quantities)> = runs.iter().map(|(n, d)| (*n, quantities(d))).collect();
    let Some(first) = per.first() else { return Vec::new() };
    (0..first.1.len())
        .filter_map(|q| {
            let mut best: Option<(f64, &str)> = None;
            for (name, values) in &per {
                if let Some(v) = values[q].1.filter(|v| !v.is_nan()) {
                    if best.is_none_or(|b| v > b.0) {
                        best = Some((v, name));
                    }
                }
            }
            best.map(|(v, n)| (first.1[q].0, v, n))
        })
        .collect()
}

/// The table of [`governing`] (nothing when it is empty).
pub fn governing_table(p: &mut Page, rows: &[(&str, f64, &str)]) {
    if rows.is_empty() {
        return;
    }
    let rows: Vec<Vec<String>> =
        rows.iter().map(|(k, v, c)| vec![(*k).to_string(), num(*v), (*c).to_string()]).collect();
    p.table(&["design quantity".into(), "largest".into(), "governing combination".into()], &rows);
}

/// The differential settlement of every combination, one row per combination and pair kind.
pub fn settlement_by_combination(p: &mut Page, u: &Units, runs: &[(&str, &DesignOut)]) {
    let rows: Vec<(String, &SettlementPair)> = runs
        .iter()
        .filter_map(|(n, d)| Some((n, d.settlement.as_ref()?)))
        .flat_map(|(n, t)| {
            [
                (format!("{n}: largest |Δw|"), &t.max_difference),
                (format!("{n}: largest Δw/L"), &t.max_distortion),
            ]
        })
        .collect();
    if rows.is_empty() {
        return;
    }
    p.section("Differential settlement by combination");
    let named: Vec<(&str, &SettlementPair)> = rows.iter().map(|(n, q)| (n.as_str(), *q)).collect();
    settlement_table(p, u, &named);
}
