//! Writing every output of a run into a directory, atomically.
//!
//! [`write_outputs`] writes
//!
//! | file | content |
//! |---|---|
//! | `result.json` | [`super::json::to_json_string`] |
//! | `result.vtk` | [`super::vtk::to_vtk`] of the node grid (Mindlin: vertices, mid-side nodes and element centres) or the vertex grid (Kirchhoff) (omitted when the run has no grid) |
//! | `contact.svg` | [`super::svg::contact_map_svg`] (omitted for a run without a foundation) |
//! | `nodes.csv` | [`super::csv::nodes_csv`]: the vertex fields as a table (omitted without a grid) |
//! | `map-{w,pressure,mx,my,m1,m2}.svg` | [`super::svg::field_map_svg`]: colour maps of deflection, contact pressure (not without a foundation), moments and principal moments (omitted without a grid) |
//! | `profile-NAME.csv` | [`super::csv::profile_csv`]: the profile's values with arc length and contact flag |
//! | `profile-NAME.svg` | [`super::svg::profile_svg`], one per profile |
//! | `report.html` | [`super::html::run_report_html`]: the tables and every figure above on one static page |
//!
//! `NAME` is the profile name with every character outside `A–Z a–z 0–9 . _ -` replaced by `_`
//! and cut to [`MAX_NAME_BYTES`] characters (scene validation refuses longer names already);
//! names that collide after that get `-2`, `-3`, … appended (in the result's profile order).
//!
//! # Atomicity
//!
//! Everything is rendered in memory first, then written (and `fsync`ed) into a fresh hidden
//! temporary directory, and only then moved into place by `rename`:
//!
//! * `dir` does not exist: the temporary directory is created in the nearest existing ancestor
//!   of `dir`; only when every file is staged are the missing parents of `dir` created and the
//!   temporary directory renamed to `dir` in one step — either the complete set of files
//!   appears, or nothing does (not even an empty parent directory).
//! * `dir` exists: the temporary directory is created inside it and each file is renamed over
//!   its final name. Each file is replaced atomically (a reader sees the old or the new
//!   version, never a half-written one); other files in `dir` are left alone.
//!
//! Any failure before the moves removes the temporary directory and leaves `dir` (and its
//! missing parents) untouched.
//!
//! # Stale outputs
//!
//! Each write also leaves the hidden list [`MANIFEST`] of the files it wrote. Writing into a
//! directory of an earlier run then removes the files that run wrote and this one does not
//! (the figure of a profile that was renamed, a combination that is gone), after the new set
//! is in place; files of the user's (not in the list) are never touched.

use super::json::to_json_string;
use super::svg::{contact_map_svg, field_map_svg, map_fields, profile_svg_in};
use super::vtk::{to_vtk, VtkOptions};
use super::RunResult;
use std::collections::BTreeSet;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// The longest profile name (in bytes) that goes into a file name; the scene validation refuses
/// longer names (`crate::scene::MAX_NAME_BYTES`), so this only guards results built in code.
pub const MAX_NAME_BYTES: usize = 100;

/// The file name a profile is written to: `profile-NAME.svg` with NAME sanitized (see the
/// module docs); collisions are resolved by [`output_files`].
pub fn profile_file_name(name: &str) -> String {
    let clean: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-') { c } else { '_' })
        .take(MAX_NAME_BYTES)
        .collect();
    let clean =
        if clean.is_empty() || clean.chars().all(|c| c == '.') { "unnamed".to_string() } else { clean };
    format!("profile-{clean}.svg")
}

/// `base`, or else `base-2`, `base-3`, …: the first that is not in `used`, which it then
/// joins. Names that sanitize alike (profiles, combinations) get distinct files this way.
pub fn unique_name(base: &str, used: &mut BTreeSet<String>) -> String {
    let mut name = base.to_string();
    let mut k = 2;
    while used.contains(&name) {
        name = format!("{base}-{k}");
        k += 1;
    }
    used.insert(name.clone());
    name
}

/// Every output of a run as `(file name, content)`, in the order they are written.
/// Fails (with [`io::ErrorKind::InvalidData`]) only for a vertex grid that is present but
/// malformed ([`super::VertexGrid::check`]).
pub fn output_files(r: &RunResult) -> io::Result<Vec<(String, String)>> {
    output_files_with(r, VtkOptions::default())
}

/// [`output_files`] with the VTK file written with `vtk` options.
pub fn output_files_with(r: &RunResult, vtk: VtkOptions) -> io::Result<Vec<(String, String)>> {
    let mut files = run_files_with(r, vtk)?;
    let html = super::html::run_report_html(r, &files);
    files.push(("report.html".to_string(), html));
    Ok(files)
}

/// [`output_files_with`] without `report.html` (for pages that gather several runs).
pub fn run_files_with(r: &RunResult, vtk: VtkOptions) -> io::Result<Vec<(String, String)>> {
    let mut files = vec![("result.json".to_string(), to_json_string(r))];
    if !r.grid.is_empty() {
        let vtk = to_vtk(if r.node_grid.is_empty() { &r.grid } else { &r.node_grid }, &r.title, vtk)
            .map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))?;
        files.push(("result.vtk".to_string(), vtk));
    }
    if r.model.foundation != "none" {
        files.push(("contact.svg".to_string(), contact_map_svg(r)));
    }
    if !r.grid.is_empty() {
        files.push((
            "nodes.csv".to_string(),
            super::csv::with_units(super::csv::nodes_csv(&r.grid), &r.units),
        ));
        for f in map_fields(r) {
            files.push((f.file_name().to_string(), field_map_svg(r, f)));
        }
    }
    // (by stem: a profile's .svg and .csv share one)
    let mut used: BTreeSet<String> = files
        .iter()
        .map(|f| f.0.rsplit_once('.').map_or(f.0.clone(), |(stem, _)| stem.to_string()))
        .collect();
    for (name, p) in &r.profiles {
        let base = profile_file_name(name);
        let stem = unique_name(base.trim_end_matches(".svg"), &mut used);
        files.push((format!("{stem}.csv"), super::csv::with_units(super::csv::profile_csv(p), &r.units)));
        files.push((format!("{stem}.svg"), profile_svg_in(name, p, &r.grid, &r.units)));
    }
    Ok(files)
}

/// Writes `result.json`, `result.vtk`, `contact.svg` and one `profile-NAME.svg` per profile
/// into `dir`, atomically (see the module docs). Returns the final paths, in writing order.
pub fn write_outputs(r: &RunResult, dir: &Path) -> Result<Vec<PathBuf>, io::Error> {
    write_file_set(&output_files(r)?, dir)
}

/// [`write_outputs`] with the VTK file written with `vtk` options.
pub fn write_outputs_with(r: &RunResult, dir: &Path, vtk: VtkOptions) -> Result<Vec<PathBuf>, io::Error> {
    write_file_set(&output_files_with(r, vtk)?, dir)
}

/// The hidden list of the files the last `--out` wrote into a directory (one name a line).
pub const MANIFEST: &str = ".tensionless-files";

/// Writes `(file name, content)` pairs into `dir`, atomically as [`write_outputs`] does, with
/// the [`MANIFEST`] of their names; then removes the files that the previous manifest of `dir`
/// listed and this set does not have (stale figures of a profile or combination that is gone).
/// Files this command did not write are never touched. Returns the paths written (without the
/// manifest).
pub fn write_file_set(files: &[(String, String)], dir: &Path) -> Result<Vec<PathBuf>, io::Error> {
    let old: Vec<String> = fs::read_to_string(dir.join(MANIFEST))
        .map(|t| t.lines().map(String::from).collect())
        .unwrap_or_default();
    let mut all = files.to_vec();
    all.push((MANIFEST.to_string(), files.iter().map(|(n, _)| format!("{n}\n")).collect()));
    let mut paths = write_atomic(&all, dir)?;
    paths.pop();
    for stale in old {
        let plain = !stale.is_empty()
            && !stale.starts_with('.')
            && !stale.contains(['/', '\\'])
            && !files.iter().any(|(n, _)| *n == stale);
        if plain {
            match fs::remove_file(dir.join(&stale)) {
                Err(e) if e.kind() != io::ErrorKind::NotFound => {
                    return Err(with_path(e, "removing the stale output", &dir.join(&stale)))
                }
                _ => {}
            }
        }
    }
    Ok(paths)
}

/// Writes the files into `dir` atomically (see the module docs).
fn write_atomic(files: &[(String, String)], dir: &Path) -> Result<Vec<PathBuf>, io::Error> {
    let exists = match fs::metadata(dir) {
        Ok(m) if m.is_dir() => true,
        Ok(_) => {
            return Err(io::Error::new(
                io::ErrorKind::AlreadyExists,
                format!("{} exists and is not a directory", dir.display()),
            ))
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => false,
        Err(e) => return Err(e),
    };
    let finals: Vec<PathBuf> = files.iter().map(|(n, _)| dir.join(n)).collect();
    if exists {
        let tmp = make_temp_dir(dir, "tensionless")?;
        let staged = stage(&tmp, files);
        if let Err(e) = staged {
            let _ = fs::remove_dir_all(&tmp);
            return Err(e);
        }
        let result = move_files(&tmp, dir, files);
        let _ = fs::remove_dir_all(&tmp);
        result.map(|_| finals)
    } else {
        let parent = match dir.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        // stage in the nearest existing ancestor (the same file system as `dir`: the missing
        // directories in between cannot be mount points), so that nothing is created on failure
        let mut base = parent.clone();
        while !base.is_dir() {
            match base.parent() {
                Some(p) if !p.as_os_str().is_empty() => base = p.to_path_buf(),
                _ => {
                    base = PathBuf::from(".");
                    break;
                }
            }
        }
        let stem = dir.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "out".into());
        let tmp = make_temp_dir(&base, &stem)?;
        if let Err(e) = stage(&tmp, files) {
            let _ = fs::remove_dir_all(&tmp);
            return Err(e);
        }
        if let Err(e) = fs::create_dir_all(&parent) {
            let _ = fs::remove_dir_all(&tmp);
            return Err(with_path(e, "creating", &parent));
        }
        match fs::rename(&tmp, dir) {
            Ok(()) => Ok(finals),
            Err(_) if dir.is_dir() => {
                // created concurrently: fall back to replacing file by file
                let result = move_files(&tmp, dir, files);
                let _ = fs::remove_dir_all(&tmp);
                result.map(|_| finals)
            }
            Err(e) => {
                let _ = fs::remove_dir_all(&tmp);
                Err(with_path(e, "renaming into place", dir))
            }
        }
    }
}

/// A new, empty, hidden directory `.STEM.tmp-PID-N` inside `parent`.
fn make_temp_dir(parent: &Path, stem: &str) -> io::Result<PathBuf> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let pid = std::process::id();
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.subsec_nanos())
        .unwrap_or(0);
    for _ in 0..100 {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let p = parent.join(format!(".{stem}.tmp-{pid}-{nanos:x}-{n}"));
        match fs::create_dir(&p) {
            Ok(()) => return Ok(p),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
    Err(io::Error::new(io::ErrorKind::AlreadyExists, "could not create a temporary directory"))
}

/// An error that names the file it happened on.
fn with_path(e: io::Error, what: &str, path: &Path) -> io::Error {
    io::Error::new(e.kind(), format!("{what} {}: {e}", path.display()))
}

/// Writes and syncs every file into `tmp`.
fn stage(tmp: &Path, files: &[(String, String)]) -> io::Result<()> {
    for (name, content) in files {
        let path = tmp.join(name);
        let write = || -> io::Result<()> {
            let mut f = fs::File::create(&path)?;
            f.write_all(content.as_bytes())?;
            f.sync_all()
        };
        write().map_err(|e| with_path(e, "writing", &path))?;
    }
    Ok(())
}

/// Moves every staged file from `tmp` over its final name in `dir`.
fn move_files(tmp: &Path, dir: &Path, files: &[(String, String)]) -> io::Result<()> {
    for (name, _) in files {
        let to = dir.join(name);
        fs::rename(tmp.join(name), &to).map_err(|e| with_path(e, "moving into place", &to))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::sample::synthetic_result;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("tensionless-report-{}-{name}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        d
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| n != MANIFEST)
            .collect();
        v.sort();
        v
    }

    /// The sorted file names of a run of the synthetic result with these profiles, plus `extra`.
    fn expected(profiles: &[&str], extra: &[&str]) -> Vec<String> {
        let mut v: Vec<String> = ["contact.svg", "nodes.csv", "report.html", "result.json", "result.vtk"]
            .iter()
            .chain(extra)
            .map(|s| s.to_string())
            .collect();
        // (and the Wood–Armer maps; the synthetic result has no allowable: no utilisation map)
        v.extend(
            ["m1", "m2", "mx", "my", "pressure", "w", "mx-bottom", "my-bottom", "mx-top", "my-top"]
                .iter()
                .map(|m| format!("map-{m}.svg")),
        );
        for p in profiles {
            v.push(format!("profile-{p}.csv"));
            v.push(format!("profile-{p}.svg"));
        }
        v.sort();
        v
    }

    #[test]
    fn writes_everything_into_a_new_directory() {
        let base = scratch("new");
        let dir = base.join("nested").join("run");
        let r = synthetic_result();
        let paths = write_outputs(&r, &dir).unwrap();
        let all = expected(&["diagonal", "x-axis", "y-axis"], &[]);
        assert_eq!(names(&dir), all);
        assert_eq!(paths.len(), all.len());
        assert!(paths.iter().all(|p| p.starts_with(&dir) && p.is_file()));
        let json: serde_json::Value =
            serde_json::from_str(&fs::read_to_string(dir.join("result.json")).unwrap()).unwrap();
        assert_eq!(json["schema"], 1);
        // no temporary directory left beside it
        assert_eq!(names(&base.join("nested")), ["run"]);
        fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn replaces_files_in_an_existing_directory_and_keeps_others() {
        let dir = scratch("existing");
        fs::create_dir_all(&dir).unwrap();
        fs::write(dir.join("result.json"), "old").unwrap();
        fs::write(dir.join("notes.txt"), "mine").unwrap();
        let mut r = synthetic_result();
        r.profiles.retain(|k, _| k == "x-axis");
        write_outputs(&r, &dir).unwrap();
        assert_ne!(fs::read_to_string(dir.join("result.json")).unwrap(), "old");
        assert_eq!(fs::read_to_string(dir.join("notes.txt")).unwrap(), "mine");
        assert_eq!(names(&dir), expected(&["x-axis"], &["notes.txt"]));
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn malformed_grid_writes_nothing() {
        let dir = scratch("malformed");
        let mut r = synthetic_result();
        r.grid.w.pop();
        let e = write_outputs(&r, &dir).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::InvalidData);
        assert!(!dir.exists());
        let parent = dir.parent().unwrap();
        let stem = dir.file_name().unwrap().to_string_lossy().into_owned();
        assert!(!names(parent).iter().any(|n| n.contains(&stem)));
    }

    #[test]
    fn a_failed_write_creates_no_parent_directory() {
        let base = scratch("noparent");
        fs::create_dir_all(&base).unwrap();
        let dir = base.join("missing").join("run");
        let mut r = synthetic_result();
        r.grid.w.pop();
        assert!(write_outputs(&r, &dir).is_err());
        assert!(names(&base).is_empty(), "{:?}", names(&base));
        fs::remove_dir_all(&base).unwrap();
    }

    #[test]
    fn long_profile_names_are_cut() {
        let long = "p".repeat(300);
        let f = profile_file_name(&long);
        assert_eq!(f, format!("profile-{}.svg", "p".repeat(MAX_NAME_BYTES)));
    }

    #[test]
    fn a_file_in_the_way_is_an_error() {
        let path = scratch("file");
        fs::write(&path, "x").unwrap();
        assert!(write_outputs(&synthetic_result(), &path).is_err());
        assert_eq!(fs::read_to_string(&path).unwrap(), "x");
        fs::remove_file(&path).unwrap();
    }

    // Goal: `--out` into the directory of an earlier run removes the files that run wrote and
    // this one does not (a profile that is gone), and keeps the user's own files.
    #[test]
    fn stale_outputs_of_an_earlier_run_are_removed_and_user_files_kept() {
        let dir = scratch("stale");
        let r = synthetic_result();
        write_outputs(&r, &dir).unwrap();
        assert!(dir.join("profile-diagonal.svg").is_file());
        fs::write(dir.join("notes.txt"), "mine").unwrap();
        let mut fewer = r.clone();
        fewer.profiles.retain(|k, _| k == "x-axis");
        write_outputs(&fewer, &dir).unwrap();
        assert_eq!(names(&dir), expected(&["x-axis"], &["notes.txt"]));
        let manifest = fs::read_to_string(dir.join(MANIFEST)).unwrap();
        assert!(manifest.lines().any(|l| l == "profile-x-axis.svg") && !manifest.contains("diagonal"));
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn profile_names_are_sanitized_and_deduplicated() {
        assert_eq!(profile_file_name("x-axis"), "profile-x-axis.svg");
        assert_eq!(profile_file_name("a b/c"), "profile-a_b_c.svg");
        assert_eq!(profile_file_name(".."), "profile-unnamed.svg");
        assert_eq!(profile_file_name("ü"), "profile-_.svg");
        let mut r = synthetic_result();
        let p = r.profiles["x-axis"].clone();
        r.profiles.clear();
        r.profiles.insert("a b".into(), p.clone());
        r.profiles.insert("a/b".into(), p.clone());
        r.profiles.insert("a_b".into(), p);
        let files = output_files(&r).unwrap();
        let mut svg: Vec<&str> = files
            .iter()
            .map(|f| f.0.as_str())
            .filter(|n| n.starts_with("profile-") && n.ends_with(".svg"))
            .collect();
        svg.sort();
        assert_eq!(svg, ["profile-a_b-2.svg", "profile-a_b-3.svg", "profile-a_b.svg"]);
    }

    #[test]
    fn run_without_grid_has_no_vtk() {
        let mut r = synthetic_result();
        r.grid = Default::default();
        let files = output_files(&r).unwrap();
        assert!(files.iter().all(|f| f.0 != "result.vtk"));
    }
}
