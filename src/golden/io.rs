//! Golden files on disk: the deterministic pretty JSON they are written in ([`pretty`]), the
//! list of files of a generation and their atomic writing.

use super::*;

/// Scalars per line in the compact arrays of [`pretty`].
pub(super) const PER_LINE: usize = 8;

/// Deterministic pretty JSON: objects with sorted keys, one per line; arrays of scalars on
/// compact lines of `PER_LINE` values; arrays of containers one element per line (arrays of
/// short scalar arrays, like `[x, y]` points, `PER_LINE` per line). Ends with a newline.
pub fn pretty(v: &Value) -> String {
    let mut s = String::new();
    write_value(&mut s, v, 0);
    s.push('\n');
    s
}

pub(super) fn is_scalar(v: &Value) -> bool {
    !matches!(v, Value::Array(_) | Value::Object(_))
}

pub(super) fn indent(s: &mut String, depth: usize) {
    s.push('\n');
    for _ in 0..depth {
        s.push_str("  ");
    }
}

pub(super) fn write_value(s: &mut String, v: &Value, depth: usize) {
    match v {
        Value::Object(m) => {
            if m.is_empty() {
                s.push_str("{}");
                return;
            }
            s.push('{');
            let keys: BTreeSet<&String> = m.keys().collect();
            for (k, key) in keys.into_iter().enumerate() {
                if k > 0 {
                    s.push(',');
                }
                indent(s, depth + 1);
                s.push_str(&Value::String(key.clone()).to_string());
                s.push_str(": ");
                write_value(s, &m[key], depth + 1);
            }
            indent(s, depth);
            s.push('}');
        }
        Value::Array(a) if a.is_empty() => s.push_str("[]"),
        Value::Array(a) if a.iter().all(is_scalar) => {
            s.push('[');
            for (k, e) in a.iter().enumerate() {
                if k > 0 {
                    s.push(',');
                    if k % PER_LINE == 0 {
                        indent(s, depth + 1);
                    } else {
                        s.push(' ');
                    }
                }
                s.push_str(&e.to_string());
            }
            s.push(']');
        }
        Value::Array(a) => {
            let short =
                a.iter().all(|e| matches!(e, Value::Array(x) if x.len() <= 4 && x.iter().all(is_scalar)));
            s.push('[');
            for (k, e) in a.iter().enumerate() {
                if k > 0 {
                    s.push(',');
                }
                if !short || k % PER_LINE == 0 {
                    indent(s, depth + 1);
                } else {
                    s.push(' ');
                }
                write_value(s, e, depth + 1);
            }
            indent(s, depth);
            s.push(']');
        }
        _ => s.push_str(&v.to_string()),
    }
}

// ---------------------------------------------------------------------------------------------
// Writing

pub(super) fn io_err(context: String) -> impl FnOnce(std::io::Error) -> Error {
    move |source| Error::Io { context, source }
}

/// The files of a generation, as (path relative to the golden directory, contents).
pub fn files(g: &Generation) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for c in &g.cases {
        out.push((format!("scenes/{}.toml", c.case.name), c.case.toml().to_string()));
        out.push((format!("results/{}.json", c.case.name), c.result_text.clone()));
        if let Some(t) = c.lcp_text() {
            out.push((format!("lcp/{}.json", c.case.name), t));
        }
    }
    out.push(("manifest.json".into(), pretty(&manifest(g))));
    out
}

/// Subdirectories of the golden directory that [`write()`] owns: every file in them is expected.
pub const SUBDIRS: &[&str] = &["scenes", "results", "lcp"];

/// Files in the owned subdirectories (relative paths, sorted).
pub(super) fn existing_files(dir: &Path) -> Result<BTreeSet<String>, Error> {
    let mut out = BTreeSet::new();
    for sub in SUBDIRS {
        let d = dir.join(sub);
        if !d.is_dir() {
            continue;
        }
        for e in std::fs::read_dir(&d).map_err(io_err(format!("listing {}", d.display())))? {
            let e = e.map_err(io_err(format!("listing {}", d.display())))?;
            if e.path().is_file() {
                out.insert(format!("{sub}/{}", e.file_name().to_string_lossy()));
            }
        }
    }
    Ok(out)
}

/// Regenerate every golden file into `dir` (creating it and its subdirectories), remove files
/// of the owned subdirectories ([`SUBDIRS`]) that no case produces, and return the paths
/// written. `README.md` and anything else at the top level are left alone.
pub fn write(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    let g = generate_all()?;
    write_generation(dir, &g)
}

/// [`write()`] with an existing generation.
pub fn write_generation(dir: &Path, g: &Generation) -> Result<Vec<PathBuf>, Error> {
    for sub in SUBDIRS {
        let d = dir.join(sub);
        std::fs::create_dir_all(&d).map_err(io_err(format!("creating {}", d.display())))?;
    }
    let files = files(g);
    let expected: BTreeSet<String> = files.iter().map(|(p, _)| p.clone()).collect();
    for stale in existing_files(dir)?.difference(&expected) {
        let p = dir.join(stale);
        std::fs::remove_file(&p).map_err(io_err(format!("removing {}", p.display())))?;
    }
    let mut written = Vec::new();
    for (rel, text) in files {
        let p = dir.join(&rel);
        std::fs::write(&p, text).map_err(io_err(format!("writing {}", p.display())))?;
        written.push(p);
    }
    Ok(written)
}

// ---------------------------------------------------------------------------------------------
// Comparison rules
