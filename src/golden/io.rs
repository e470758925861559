//! Golden files on disk: the JSON they are written in ([`pretty`], the report layer's writer),
//! the list of files of a generation and their atomic writing.

use super::*;

/// The golden JSON layout: `report::json::to_pretty_string` (the result files' writer) of a
/// `serde_json::Value`, so objects have sorted keys, one per line, arrays of scalars sit on
/// compact lines of `report::json::VALUES_PER_LINE` values, arrays of containers one element
/// per line. Ends with a newline.
pub fn pretty(v: &Value) -> String {
    report::json::to_pretty_string(v)
}

pub(super) fn is_scalar(v: &Value) -> bool {
    !matches!(v, Value::Array(_) | Value::Object(_))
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
        if let Some(m) = &c.matrices {
            out.push((format!("matrices/{}.json", c.case.name), pretty(m)));
        }
    }
    out.push(("manifest.json".into(), pretty(&manifest(g))));
    out
}

/// Subdirectories of the golden directory that [`write()`] owns: every file in them is expected.
pub const SUBDIRS: &[&str] = &["scenes", "results", "lcp", "matrices"];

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
