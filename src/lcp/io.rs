//! LCP files and result output.
//!
//! [`read_file`] reads either format, told apart by the first non-blank character (`{` = JSON):
//!
//! * **Siconos `.dat`** (`linearComplementarity_newFromFile`): whitespace-separated tokens `n`,
//!   then `storage rows cols` (storage `0` = dense; the only one accepted), `rows cols` again,
//!   then `rows·cols` numbers in **column-major** order (the k-th group of `rows` numbers is
//!   column k), then the `n` entries of `q`. Anything after that is provenance text and ignored.
//! * **JSON** `{"M": [[row], ...], "q": [...]}` (row-major). Besides `M` and `q` only the keys
//!   that [`write_json`], [`solution_json`] and the golden LCP files write are allowed (and
//!   ignored): [`JSON_EXTRA_KEYS`]. Any other key is an error naming the key and its line, as
//!   for scenes.
//!
//! [`solution_json`] is the `tensionless lcp FILE --json` output, [`summary`] its text form, and
//! [`write_json`] writes golden LCP files (problem plus solution).

use super::{Basic, Lcp, LcpError, Solution, Status};
use serde_json::{json, Value};
use std::path::Path;

/// Reads an LCP from a Siconos `.dat` or a JSON file. A file that cannot be read is
/// `LcpError::Io`; any problem with its content (syntax, unknown key, dimensions, non-finite
/// numbers) is `LcpError::Read` naming the file and, where known, the line.
pub fn read_file(path: impl AsRef<Path>) -> Result<Lcp, LcpError> {
    let path = path.as_ref();
    let err = |message: String| LcpError::Read { path: path.display().to_string(), message };
    let bytes = std::fs::read(path)
        .map_err(|e| LcpError::Io { path: path.display().to_string(), message: e.to_string() })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        err(format!("not UTF-8 text (invalid byte at offset {})", e.utf8_error().valid_up_to()))
    })?;
    read_str(&text, &path.display().to_string())
}

/// Parses an LCP from the text of a Siconos `.dat` or JSON file (`name` is used in errors, as the
/// path is by [`read_file`]).
pub fn read_str(text: &str, name: &str) -> Result<Lcp, LcpError> {
    let err = |message: String| LcpError::Read { path: name.to_string(), message };
    let parsed = if text.trim_start().starts_with('{') { parse_json(text) } else { parse_dat(text) };
    let (rows, q) = parsed.map_err(err)?;
    Lcp::from_rows(&rows, q).map_err(|e| err(e.to_string()))
}

/// Siconos `.dat`: returns M by rows and q.
fn parse_dat(text: &str) -> Result<(Vec<Vec<f64>>, Vec<f64>), String> {
    let mut tokens =
        text.lines().enumerate().flat_map(|(l, line)| line.split_whitespace().map(move |t| (l + 1, t)));
    let mut next =
        |what: &str| tokens.next().ok_or_else(|| format!("unexpected end of file: expected {what}"));
    fn int(tok: (usize, &str), what: &str) -> Result<usize, String> {
        tok.1.parse::<usize>().map_err(|_| format!("line {}: expected {what}, found {:?}", tok.0, tok.1))
    }
    fn num(tok: (usize, &str), what: &str) -> Result<f64, String> {
        tok.1.parse::<f64>().map_err(|_| format!("line {}: expected {what}, found {:?}", tok.0, tok.1))
    }
    let n = int(next("the order n")?, "the order n")?;
    let storage = next("the storage type")?;
    if int(storage, "the storage type")? != 0 {
        return Err(format!(
            "line {}: storage type {} is not supported (only 0 = dense)",
            storage.0, storage.1
        ));
    }
    let rows = int(next("the number of rows")?, "the number of rows")?;
    let cols = int(next("the number of columns")?, "the number of columns")?;
    let rows2 = int(next("the number of rows")?, "the number of rows")?;
    let cols2 = int(next("the number of columns")?, "the number of columns")?;
    if (rows, cols) != (rows2, cols2) {
        return Err(format!("matrix size given as {rows}×{cols} and then {rows2}×{cols2}"));
    }
    if rows != n || cols != n {
        return Err(format!("n = {n} but the matrix is {rows}×{cols}"));
    }
    let mut m = vec![vec![0.0; n]; n];
    for j in 0..n {
        for row in m.iter_mut() {
            row[j] = num(next("an entry of M")?, "an entry of M")?;
        }
    }
    let mut q = Vec::with_capacity(n);
    for _ in 0..n {
        q.push(num(next("an entry of q")?, "an entry of q")?);
    }
    Ok((m, q))
}

/// The top-level keys of a JSON LCP file besides `M` and `q` that are allowed and ignored: the
/// solution and provenance of [`write_json`] and [`solution_json`], and the metadata of the
/// golden LCP files (`golden/README.md`).
pub const JSON_EXTRA_KEYS: &[&str] = &[
    "z",
    "w",
    "status",
    "solver",
    "pivots",
    "basis",
    "scaling",
    "certificate",
    "attempts",
    "provenance",
    "schema",
    "case",
    "model",
    "formulation",
    "n",
    "contact",
    "degenerate",
    "variables",
];

/// The first top-level key of a JSON object that is neither `M`, `q` nor in
/// [`JSON_EXTRA_KEYS`], with its 1-based line.
fn unknown_key(text: &str) -> Option<(String, Option<usize>)> {
    use serde::de::{Deserializer, IgnoredAny, MapAccess, Visitor};
    struct Keys;
    impl<'de> Visitor<'de> for Keys {
        type Value = Option<String>;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a JSON object")
        }
        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
            while let Some(key) = map.next_key::<String>()? {
                if key != "M" && key != "q" && !JSON_EXTRA_KEYS.contains(&key.as_str()) {
                    // an error here carries serde_json's position: the line of the key
                    return Err(serde::de::Error::custom(format!("unknown key {key:?}")));
                }
                map.next_value::<IgnoredAny>()?;
            }
            Ok(None)
        }
    }
    let mut de = serde_json::Deserializer::from_str(text);
    match de.deserialize_map(Keys) {
        Err(e) if e.to_string().starts_with("unknown key ") => {
            let msg = e.to_string();
            let key = msg
                .strip_prefix("unknown key ")
                .and_then(|r| r.rfind(" at line ").map(|i| &r[..i]))
                .and_then(|k| serde_json::from_str::<String>(k).ok())
                .unwrap_or_default();
            Some((key, Some(e.line()).filter(|&l| l > 0)))
        }
        _ => None,
    }
}

/// JSON `{"M": [[row]...], "q": [...]}`.
fn parse_json(text: &str) -> Result<(Vec<Vec<f64>>, Vec<f64>), String> {
    let v: Value = serde_json::from_str(text).map_err(|e| format!("invalid JSON: {e}"))?;
    if !v.is_object() {
        return Err("expected a JSON object {\"M\": [[...]], \"q\": [...]}".into());
    }
    if let Some((key, line)) = unknown_key(text) {
        let at = line.map(|l| format!("line {l}: ")).unwrap_or_default();
        return Err(format!(
            "{at}unknown key {key:?}; allowed keys: \"M\", \"q\" and (ignored) {}",
            JSON_EXTRA_KEYS.iter().map(|k| format!("{k:?}")).collect::<Vec<_>>().join(", ")
        ));
    }
    let numbers = |v: &Value, what: &str| -> Result<Vec<f64>, String> {
        let arr = v.as_array().ok_or_else(|| format!("{what} must be an array of numbers"))?;
        arr.iter()
            .enumerate()
            .map(|(i, x)| x.as_f64().ok_or_else(|| format!("{what}[{i}] = {x} is not a number")))
            .collect()
    };
    let m = v
        .get("M")
        .ok_or("key \"M\" is missing")?
        .as_array()
        .ok_or("\"M\" must be an array of rows")?
        .iter()
        .enumerate()
        .map(|(i, row)| numbers(row, &format!("M[{i}]")))
        .collect::<Result<Vec<_>, _>>()?;
    let q = numbers(v.get("q").ok_or("key \"q\" is missing")?, "q")?;
    Ok((m, q))
}

/// The result JSON of `tensionless lcp FILE --json`:
/// `{status, solver, n, pivots, z, w, certificate: {complementarity, min_w, min_z, residual}}`,
/// with `z` and `w` `null` unless solved, and for the `auto` solver `attempts`: every solver
/// run, in order, as `{solver, status, pivots, seconds, diagnosis}` ([`super::Attempt`]).
pub fn solution_json(sol: &Solution) -> Value {
    let solved = sol.status == Status::Solved;
    let mut v = json!({
        "status": sol.status.as_str(),
        "solver": sol.solver.as_str(),
        "n": sol.z.len(),
        "pivots": sol.pivots,
        "z": if solved { json!(sol.z) } else { Value::Null },
        "w": if solved { json!(sol.w) } else { Value::Null },
        "certificate": {
            "complementarity": sol.certificate.complementarity,
            "min_w": sol.certificate.min_w,
            "min_z": sol.certificate.min_z,
            "residual": sol.certificate.residual,
        },
    });
    if !sol.info.attempts.is_empty() {
        v["attempts"] = json!(sol.info.attempts);
    }
    v
}

/// A short human-readable account of a result.
pub fn summary(sol: &Solution) -> String {
    let c = &sol.certificate;
    let n = sol.z.len();
    let mut s = format!(
        "LCP of order {n}: {} by {} ({} pivots/iterations, {:.3} s)\n",
        sol.status, sol.solver, sol.pivots, sol.info.seconds
    );
    s += &format!(
        "certificate: ‖min(z,w)‖∞ = {:.3e}, min z = {:.3e}, min w = {:.3e}, max|z·w| = {:.3e}, \
         ‖w − (q + Mz)‖∞ = {:.3e}, relative error = {:.3e}\n",
        c.complementarity, c.min_z, c.min_w, c.max_product, c.residual, c.relative_error
    );
    if let Some(b) = &sol.info.basis {
        let k = b.iter().filter(|v| **v == Basic::Z).count();
        s += &format!("basis: {k} of {n} z basic\n");
    }
    if sol.info.attempts.len() > 1 {
        s += &format!("auto: {}\n", sol.info.chain());
        for a in sol.info.attempts.iter().filter(|a| a.solver != sol.solver) {
            s += &format!(
                "fallback: {} ended {} after {} pivots/iterations, {:.3} s ({})\n",
                a.solver, a.status, a.pivots, a.seconds, a.diagnosis
            );
        }
    }
    s += &sol.info.diagnosis;
    s.push('\n');
    s
}

/// A golden LCP file: `{"M", "q"}` and, with a solution, `status`, `solver`, `z`, `w`, `basis`
/// (`"z"`/`"w"` per index), `pivots`, `scaling` (`row`, `col`, `q_scale`) and the full
/// `certificate`. [`read_file`] reads it back (the extra keys are ignored); serde_json writes
/// floats in shortest round-trip form, so `M` and `q` come back bit for bit.
pub fn write_json(lcp: &Lcp, sol: Option<&Solution>) -> Value {
    let n = lcp.n();
    let rows: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| lcp.m[(i, j)]).collect()).collect();
    let mut v = json!({ "M": rows, "q": lcp.q });
    if let Some(sol) = sol {
        let obj = v.as_object_mut().expect("object");
        obj.insert("status".into(), json!(sol.status.as_str()));
        obj.insert("solver".into(), json!(sol.solver.as_str()));
        obj.insert("z".into(), json!(sol.z));
        obj.insert("w".into(), json!(sol.w));
        obj.insert("basis".into(), json!(sol.info.basis));
        obj.insert("pivots".into(), json!(sol.pivots));
        obj.insert("scaling".into(), json!(sol.info.scaling));
        obj.insert("certificate".into(), json!(sol.certificate));
    }
    v
}
