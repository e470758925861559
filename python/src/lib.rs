//! `tensionless._tensionless`: the extension module under the Python package `tensionless`
//! (python/tensionless/), a thin layer over the engine's library API.
//!
//! Every entry point hands text and raw little-endian `f64` buffers across the boundary; the
//! pure-Python part builds the `Scene`, `Result` and numpy arrays from them (`np.frombuffer`
//! keeps every bit). What each call uses of the engine:
//!
//! | entry point | engine |
//! |---|---|
//! | `check_scene`, `scene_to_toml`, `scene_from_json`, `scene_to_json` | `Scene::from_toml_str` (validation with key, value, line), `Scene::to_toml_string` |
//! | `with_values`, `check_keys` | `sweep::keys::{with_values, check_key}` (the CLI's `sweep --set`) |
//! | `run` | `run::run_with` / `combinations::run_all` (as `tensionless run`), the input echo's `source` |
//! | `Solved` | `report::json::to_json_string`, `report::vtk::to_vtk`, `report::write::write_outputs_with`, `report::csv::nodes_columns` |
//! | `lcp` | `lcp::solve`, `lcp::io::solution_json` (as `tensionless lcp --json`) |
//! | `examples`, `example` | `scene::examples` |
//!
//! Solves run on a worker thread with the GIL released (`worker`); the calling thread polls
//! for Ctrl-C and cancels the solve cooperatively (`tensionless::cancel`). Errors become the
//! exception classes of `tensionless.errors` (`errors`); a panic becomes `InternalError`.

mod errors;
mod solved;
mod worker;

use pyo3::prelude::*;
use pyo3::types::PyBytes;
use tensionless::scene::{examples as builtin, Scene};

pub use solved::Solved;

/// Parses and validates a scene's TOML text; returns the names of its combinations (every
/// one the engine solves, in order; empty for a scene without `[[case]]`s). Raises
/// `SceneError` naming key, value and line.
#[pyfunction]
fn check_scene(py: Python<'_>, text: &str) -> PyResult<Vec<String>> {
    let scene = errors::guarded(py, || Scene::from_toml_str(text).map_err(tensionless::Error::from))?;
    Ok(if scene.has_cases() {
        scene.effective_combinations().into_iter().map(|c| c.name).collect()
    } else {
        Vec::new()
    })
}

/// The scene as the engine writes it (every key it holds, canonical order).
#[pyfunction]
fn scene_to_toml(py: Python<'_>, text: &str) -> PyResult<String> {
    errors::guarded(py, || Ok(Scene::from_toml_str(text)?.to_toml_string()))
}

/// The scene as JSON text of the TOML the engine writes (what `Scene.to_dict` returns).
#[pyfunction]
fn scene_to_json(py: Python<'_>, text: &str) -> PyResult<String> {
    errors::guarded(py, || {
        let canonical = Scene::from_toml_str(text)?.to_toml_string();
        let table: toml::Table = canonical.parse().map_err(|e| {
            tensionless::scene::SceneError::new("", "", format!("internal: the scene's TOML: {e}"))
        })?;
        Ok(serde_json::to_string(&table).expect("a TOML table serializes as JSON"))
    })
}

/// A scene from a JSON object mirroring the TOML keys (a Python dict, as JSON text): converted
/// to TOML as it is (no second schema), then parsed and validated as a file would be. An error
/// names the key; it has no line (the dict has none).
#[pyfunction]
fn scene_from_json(py: Python<'_>, json: &str) -> PyResult<String> {
    errors::guarded(py, || {
        let value: serde_json::Value = serde_json::from_str(json).map_err(|e| {
            tensionless::scene::SceneError::new("", "", format!("the scene is not a JSON object: {e}"))
        })?;
        let table = to_toml(&value, "")?;
        let toml::Value::Table(table) = table else {
            return Err(tensionless::scene::SceneError::new("", "", "a scene is a dict of keys").into());
        };
        let text = toml::to_string(&table).map_err(|e| {
            tensionless::scene::SceneError::new("", "", format!("cannot write the dict as TOML: {e}"))
        })?;
        match Scene::from_toml_str(&text) {
            Ok(_) => Ok(text),
            // (the line would be one of the generated text, not of anything the user wrote)
            Err(e) => Err(tensionless::scene::SceneError { line: None, ..e }.into()),
        }
    })
}

/// JSON → TOML, naming the dotted key of a value TOML cannot hold (null, mixed arrays are
/// left to the parser).
fn to_toml(v: &serde_json::Value, key: &str) -> Result<toml::Value, tensionless::Error> {
    use serde_json::Value as J;
    let sub = |k: &str| if key.is_empty() { k.to_string() } else { format!("{key}.{k}") };
    Ok(match v {
        J::Null => {
            return Err(tensionless::scene::SceneError::new(
                key,
                "None",
                "None has no TOML value; leave the key out",
            )
            .into())
        }
        J::Bool(b) => toml::Value::Boolean(*b),
        J::Number(n) => match n.as_i64() {
            Some(i) => toml::Value::Integer(i),
            None => toml::Value::Float(n.as_f64().unwrap_or(f64::NAN)),
        },
        J::String(s) => toml::Value::String(s.clone()),
        J::Array(a) => toml::Value::Array(
            a.iter()
                .enumerate()
                .map(|(i, x)| to_toml(x, &format!("{key}[{i}]")))
                .collect::<Result<_, _>>()?,
        ),
        J::Object(o) => toml::Value::Table(
            o.iter()
                .map(|(k, x)| Ok((k.clone(), to_toml(x, &sub(k))?)))
                .collect::<Result<_, tensionless::Error>>()?,
        ),
    })
}

/// The scene with each `(key, value)` set (the CLI's `sweep --set`): every key is checked
/// against the scene first, then the values are written, re-parsed and validated. `source`:
/// the text the scene was read from, so that errors of other keys name its lines.
#[pyfunction]
#[pyo3(signature = (text, values, source=None))]
fn with_values(
    py: Python<'_>,
    text: &str,
    values: Vec<(String, f64)>,
    source: Option<&str>,
) -> PyResult<String> {
    errors::guarded(py, || {
        let scene = Scene::from_toml_str(text)?;
        for (key, _) in &values {
            tensionless::sweep::keys::check_key(&scene, key)?;
        }
        let pairs: Vec<(&str, f64)> = values.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        Ok(tensionless::sweep::keys::with_values(&scene, &pairs, source)?.to_toml_string())
    })
}

/// Checks that every key names a number the scene can hold (before a sweep solves anything).
#[pyfunction]
fn check_keys(py: Python<'_>, text: &str, keys: Vec<String>) -> PyResult<()> {
    errors::guarded(py, || {
        let scene = Scene::from_toml_str(text)?;
        for key in &keys {
            tensionless::sweep::keys::check_key(&scene, key)?;
        }
        Ok(())
    })
}

/// Solves a scene as `tensionless run` does: a plain scene by `run_with`, a scene with
/// `[[case]]`s every combination (or `combination` only) by `combinations::run_all`. `source`
/// (file name as the CLI names it, e.g. `built-in:ex33-center`) goes into the input echo with
/// the text's SHA-256; `memory_mb` is the CLI's `--memory-mb`. The GIL is released while it
/// runs; Ctrl-C interrupts it (`KeyboardInterrupt`).
#[pyfunction]
#[pyo3(signature = (text, source=None, combination=None, memory_mb=None))]
fn run(
    py: Python<'_>,
    text: &str,
    source: Option<&str>,
    combination: Option<&str>,
    memory_mb: Option<f64>,
) -> PyResult<Solved> {
    let scene = errors::guarded(py, || Scene::from_toml_str(text).map_err(tensionless::Error::from))?;
    let mut options = tensionless::run::Options::default();
    if let Some(mb) = memory_mb {
        options.memory_budget = (mb.max(0.0) * 1024.0 * 1024.0) as u64;
    }
    worker::solve(py, move || solved::run(&scene, text, source, combination, &options))
}

/// Solves the LCP `w = M z + q` (M row-major, `n × n` little-endian f64) as `tensionless lcp
/// --json`: returns `(solution JSON, z bytes, w bytes)`; z and w are the solver's last iterate
/// when the status is not "solved". The GIL is released while it runs.
#[pyfunction]
fn lcp<'py>(
    py: Python<'py>,
    m: &[u8],
    q: &[u8],
    solver: &str,
) -> PyResult<(String, Bound<'py, PyBytes>, Bound<'py, PyBytes>)> {
    let (m, q) = (floats(m), floats(q));
    let solver = solver.to_string();
    let (json, z, w) = worker::solve(py, move || {
        let n = q.len();
        if m.len() != n * n {
            return Err(tensionless::lcp::LcpError::Dimension(format!(
                "M has {} entries, q has {n}: M must be {n} × {n}",
                m.len()
            ))
            .into());
        }
        let rows: Vec<Vec<f64>> = m.chunks(n.max(1)).map(|r| r.to_vec()).collect();
        let lcp = tensionless::lcp::Lcp::from_rows(&rows[..n.min(rows.len())], q)?;
        let kind: tensionless::lcp::SolverKind = solver.parse()?;
        let settings = tensionless::lcp::Settings { solver: kind, ..Default::default() };
        let sol = tensionless::lcp::solve(&lcp, &settings)?;
        let json = serde_json::to_string(&tensionless::lcp::io::solution_json(&sol))
            .expect("a JSON value serializes");
        Ok((json, bytes_of(&sol.z), bytes_of(&sol.w)))
    })?;
    Ok((json, PyBytes::new(py, &z), PyBytes::new(py, &w)))
}

/// The built-in scenes as `(name, description)`, in presentation order.
#[pyfunction]
fn examples() -> Vec<(&'static str, &'static str)> {
    builtin::list().to_vec()
}

/// The TOML text of a built-in scene; `SceneError` (key `example`) listing the names otherwise,
/// as `tensionless example NAME`.
#[pyfunction]
fn example(py: Python<'_>, name: &str) -> PyResult<&'static str> {
    errors::guarded(py, || {
        builtin::get(name).ok_or_else(|| {
            let names: Vec<&str> = builtin::list().iter().map(|(n, _)| *n).collect();
            tensionless::scene::SceneError::new(
                "example",
                name,
                format!("no such built-in scene; available: {}", names.join(", ")),
            )
            .into()
        })
    })
}

/// The name of the default built-in scene (what `tensionless run` solves without a scene).
#[pyfunction]
fn default_example() -> &'static str {
    builtin::DEFAULT
}

/// Test hook: panics inside the worker thread as an engine bug would, to show that a panic
/// becomes `InternalError` and the interpreter survives. Not part of the API.
#[pyfunction]
fn _force_panic(py: Python<'_>) -> PyResult<()> {
    worker::solve(py, || -> Result<(), tensionless::Error> { panic!("forced internal error (test hook)") })
}

/// Test hook: a solve that only waits at the engine's cancellation points until interrupted
/// (or `seconds` pass), to show that Ctrl-C stops a solve at its next check. Not part of the API.
#[pyfunction]
fn _busy(py: Python<'_>, seconds: f64) -> PyResult<f64> {
    worker::solve(py, move || {
        let t0 = std::time::Instant::now();
        while t0.elapsed().as_secs_f64() < seconds {
            tensionless::progress::Progress::quiet().stage("busy");
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        Ok(t0.elapsed().as_secs_f64())
    })
}

/// Test hook: raises the Python exception of an engine error of the given kind ("certificate",
/// "unsolved", "numerical", "ill-posed", "resource", "unsupported", "io"), through the same
/// mapping as every call, for the classes no small scene provokes. Not part of the API.
#[pyfunction]
fn _raise_engine_error(py: Python<'_>, kind: &str, message: String) -> PyResult<()> {
    let e = match kind {
        "certificate" => tensionless::Error::Certificate(message),
        "unsolved" => tensionless::Error::Unsolved(message),
        "numerical" => tensionless::Error::Numerical(message),
        "ill-posed" => tensionless::Error::IllPosed(message),
        "resource" => tensionless::Error::Resource(message),
        "unsupported" => tensionless::Error::Unsupported(message),
        "io" => tensionless::Error::Io {
            context: message,
            source: std::io::Error::from(std::io::ErrorKind::NotFound),
        },
        other => {
            return Err(pyo3::exceptions::PyValueError::new_err(format!("no engine error kind {other:?}")))
        }
    };
    worker::solve(py, move || -> Result<(), tensionless::Error> { Err(e) })
}

/// Little-endian f64 values of a byte buffer (a trailing partial value is dropped).
fn floats(b: &[u8]) -> Vec<f64> {
    b.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect()
}

/// The little-endian bytes of f64 values (what `np.frombuffer(b, "<f8")` reads back).
pub(crate) fn bytes_of(v: &[f64]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

/// The extension module.
#[pymodule]
fn _tensionless(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // as the CLI: sequential faer (faster on these sizes, NOTES.md) and the same round-off
    faer::set_global_parallelism(faer::Par::Seq);
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(check_scene, m)?)?;
    m.add_function(wrap_pyfunction!(scene_to_toml, m)?)?;
    m.add_function(wrap_pyfunction!(scene_from_json, m)?)?;
    m.add_function(wrap_pyfunction!(scene_to_json, m)?)?;
    m.add_function(wrap_pyfunction!(with_values, m)?)?;
    m.add_function(wrap_pyfunction!(check_keys, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(lcp, m)?)?;
    m.add_function(wrap_pyfunction!(examples, m)?)?;
    m.add_function(wrap_pyfunction!(example, m)?)?;
    m.add_function(wrap_pyfunction!(default_example, m)?)?;
    m.add_function(wrap_pyfunction!(_force_panic, m)?)?;
    m.add_function(wrap_pyfunction!(_busy, m)?)?;
    m.add_function(wrap_pyfunction!(_raise_engine_error, m)?)?;
    m.add_class::<Solved>()?;
    Ok(())
}
