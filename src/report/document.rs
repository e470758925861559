//! The calculation document around the numbers of report.html: the header line (title, date,
//! engine version, the scene file's SHA-256), the warnings at the top, the input echo as
//! tables ([`super::input`]) and each figure's caption. The page itself (tables, figures, the
//! A4 print rules) is [`super::html::Page`].

use super::html::Page;
use super::input::{Echo, Field};
use serde_json::Value;

/// The header line of a report: the title, the date (UTC), the engine's version and the scene
/// file with its SHA-256 (when the echo knows it).
pub fn header_line(title: &str, input: Option<&Echo>, date: &str) -> String {
    let mut parts = vec![
        if title.trim().is_empty() { "tensionless run".to_string() } else { title.to_string() },
        date.to_string(),
        format!("tensionless {}", env!("CARGO_PKG_VERSION")),
    ];
    if let Some(src) = input.and_then(|i| i.source.as_ref()) {
        parts.push(format!("scene {}, SHA-256 {}", src.file, src.sha256));
    }
    parts.join(" · ")
}

/// The current date and time, UTC, as `YYYY-MM-DD HH:MM UTC`.
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs());
    utc_date(secs)
}

/// `secs` since 1970-01-01 00:00 UTC as `YYYY-MM-DD HH:MM UTC` (the proleptic Gregorian
/// calendar: days to civil date as in H. Hinnant, "chrono-Compatible Low-Level Date
/// Algorithms", `civil_from_days`).
pub fn utc_date(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02} {:02}:{:02} UTC", rem / 3600, (rem % 3600) / 60)
}

/// The opening of a report: the header line, then the warnings (each run's, under its name
/// when there are several) in a framed box. `runs` pairs a name ("" for a single run) with its
/// `solve.warnings`.
pub fn opening(p: &mut Page, header: &str, runs: &[(&str, &[String])]) {
    p.header(header);
    let items: Vec<String> = runs
        .iter()
        .flat_map(|(name, ws)| {
            ws.iter().map(move |w| if name.is_empty() { w.clone() } else { format!("{name}: {w}") })
        })
        .collect();
    if items.is_empty() {
        p.para("No warnings: no plausibility rule fired (docs/scenes.md, \"Plausibility warnings\").");
    } else {
        p.warning_box(
            &format!(
                "{} warning(s) — read them before the results (they never change a result; \
                 docs/scenes.md, \"Plausibility warnings\")",
                items.len()
            ),
            &items,
        );
    }
}

/// A value of the echo as the report shows it: numbers as the scene file writes them (no
/// rounding: the echo says what was read), pairs as `(a, b)`, an outline as its vertices, a
/// combination's factors as `f × case + …`, absent values as `—`.
pub fn show(v: &Value) -> String {
    match v {
        Value::Null => "—".into(),
        Value::Bool(b) => if *b { "yes" } else { "no" }.into(),
        Value::Number(n) => n.as_f64().map_or_else(|| n.to_string(), plain),
        Value::String(s) => s.clone(),
        Value::Array(a) if a.iter().all(Value::is_number) => {
            format!("({})", a.iter().map(show).collect::<Vec<_>>().join(", "))
        }
        // a combination's factors: `[case, factor]` pairs
        Value::Array(a)
            if a.iter().all(|x| x.as_array().is_some_and(|p| p.len() == 2 && p[0].is_string())) =>
        {
            a.iter().map(|p| format!("{} × {}", show(&p[1]), show(&p[0]))).collect::<Vec<_>>().join(" + ")
        }
        Value::Array(a) => a.iter().map(show).collect::<Vec<_>>().join(" "),
        Value::Object(o) => {
            o.iter().map(|(k, x)| format!("{} × {k}", show(x))).collect::<Vec<_>>().join(" + ")
        }
    }
}

/// A number exactly as read: the shortest digits that round-trip, plain between 10⁻⁴ and
/// 10⁹, else as `m×10ᵏ` (superscript exponent, nothing to break across lines).
fn plain(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-4..1e9).contains(&a) || !a.is_finite() {
        format!("{v}")
    } else {
        let e = format!("{v:e}");
        let (m, k) = e.split_once('e').unwrap_or((&e, "0"));
        format!("{m}×10{}", super::svg::superscript(k.parse().unwrap_or(0)))
    }
}

/// The input echo's tables: one per section of the scene, in the file's order, with the unit
/// of each value from `[units]` (none when the scene names none).
pub fn input_tables(p: &mut Page, input: &Echo) {
    p.para(
        "The scene as the engine read it, every default written out (a zone's inherited \
         values, every combination factor including the self-weight's). The same data is the \
         `input` object of result.json.",
    );
    let cell = |x: &Field| {
        let u = input.unit(x.quantity);
        let s = show(&x.value);
        if u.is_empty() || x.value.is_null() || x.value.is_string() {
            s
        } else {
            format!("{s} {u}")
        }
    };
    for s in &input.sections {
        if s.key == "scene" {
            p.section("Scene");
            let mut rows: Vec<(String, String)> =
                s.items.iter().flatten().map(|x| (x.key.to_string(), cell(x))).collect();
            if let Some(src) = &input.source {
                rows.push((
                    "source".into(),
                    format!("{}, {} bytes, SHA-256 {}", src.file, src.bytes, src.sha256),
                ));
            }
            let (l, f) = (&input.units.length, &input.units.force);
            let or_dash = |x: &String| if x.is_empty() { "—".to_string() } else { x.clone() };
            rows.push((
                "units".into(),
                if input.units.is_empty() {
                    "none named ([units] absent): any consistent set".into()
                } else {
                    format!("length {}, force {}", or_dash(l), or_dash(f))
                },
            ));
            p.pairs(&rows);
            continue;
        }
        if s.list {
            p.section(&format!("{} ([[{}]])", s.title, s.key));
            // the union of the items' keys, in first-seen order
            let mut header: Vec<&'static str> = Vec::new();
            for x in s.items.iter().flatten() {
                if !header.contains(&x.key) {
                    header.push(x.key);
                }
            }
            let rows: Vec<Vec<String>> = s
                .items
                .iter()
                .map(|item| {
                    header
                        .iter()
                        .map(|k| item.iter().find(|x| x.key == *k).map_or(String::new(), cell))
                        .collect()
                })
                .collect();
            let header: Vec<String> = header.iter().map(|k| k.to_string()).collect();
            p.table(&header, &rows);
        } else {
            p.section(&format!("{} ([{}])", s.title, s.key));
            let rows: Vec<(String, String)> =
                s.items.iter().flatten().map(|x| (x.key.to_string(), cell(x))).collect();
            p.pairs(&rows);
        }
    }
}

/// A figure's caption from its file name: what it shows (the map's description, the profile's
/// fields, the envelope's overlay), with the combination it belongs to when the name carries
/// one (`SLS-map-w.svg`).
pub fn caption(file: &str) -> String {
    use super::svg::MapField;
    let stem = file.trim_end_matches(".svg");
    if let Some(rest) = stem.strip_prefix("envelope-profile-") {
        if let Some((profile, field)) = rest.rsplit_once('-') {
            return format!(
                "{field} along profile {profile} for every combination, overlaid: the envelope is \
                 their upper and lower hull"
            );
        }
    }
    // a combination's figure: its tag, then the run's own file name
    let (combination, own) = match split_run_file(stem) {
        Some((tag, own)) => (Some(tag), own),
        None => (None, stem),
    };
    let what = if own == "contact" {
        "Contact map: where the plate bears on the foundation (shaded) and where it lifts off, \
         with the loads, supports, columns and piles"
            .to_string()
    } else if let Some(profile) = own.strip_prefix("profile-") {
        format!("Deflection, pressure and moments along profile {profile}")
    } else if let Some(m) = MapField::ALL.iter().find(|m| m.file_name().trim_end_matches(".svg") == own) {
        format!("Map: {}", m.description())
    } else {
        own.replace('-', " ")
    };
    match combination {
        Some(c) => format!("Combination {c}: {what}"),
        None => what,
    }
}

/// `(tag, own)` when `stem` is a combination's figure `TAG-contact`, `TAG-map-…`,
/// `TAG-profile-…`.
fn split_run_file(stem: &str) -> Option<(&str, &str)> {
    for marker in ["-contact", "-map-", "-profile-"] {
        if let Some(i) = stem.find(marker) {
            if i > 0 {
                return Some((&stem[..i], &stem[i + 1..]));
            }
        }
    }
    None
}
