//! [`Solved`]: the engine's result of one scene held on the Rust side, and what the Python
//! `Result` reads from it — the CLI's own writers (JSON, VTK, the `--out` file set) and the
//! nodal columns of `nodes.csv` as raw f64 buffers.

use pyo3::prelude::*;
use pyo3::types::PyBytes;
use tensionless::combinations::CombinedResult;
use tensionless::report::vtk::VtkOptions;
use tensionless::report::RunResult;
use tensionless::run::Options;
use tensionless::scene::{Scene, SceneError};
use tensionless::Error;

enum Inner {
    /// a scene without `[[case]]`s
    Plain(Box<RunResult>),
    /// every combination of a scene with `[[case]]`s, and their envelope
    Combined(Box<CombinedResult>),
}

/// The result of `tensionless.run`, as the engine holds it.
#[pyclass(frozen, module = "tensionless._tensionless")]
pub struct Solved {
    inner: Inner,
}

/// `tensionless run` on a parsed scene: `source` (the CLI's file name) and `text` go into the
/// input echo; `combination` solves only that one (a scene without cases refuses it, naming
/// the key `combination`, as the CLI refuses `--combination`).
pub fn run(
    scene: &Scene,
    text: &str,
    source: Option<&str>,
    combination: Option<&str>,
    options: &Options,
) -> Result<Solved, Error> {
    if scene.has_cases() || combination.is_some() {
        if !scene.has_cases() {
            return Err(SceneError::new(
                "combination",
                combination.unwrap_or(""),
                "the scene has no [[case]]s, so it has no combinations",
            )
            .into());
        }
        let mut r = tensionless::combinations::run_all(scene, options, combination)?;
        if let Some(file) = source {
            r.input = r.input.with_source(file, text);
        }
        return Ok(Solved { inner: Inner::Combined(Box::new(r)) });
    }
    let mut r = tensionless::run::run_with(scene, options)?;
    if let Some(file) = source {
        r.input = r.input.map(|i| i.with_source(file, text));
    }
    Ok(Solved { inner: Inner::Plain(Box::new(r)) })
}

impl Solved {
    fn plain(&self, what: &str) -> PyResult<&RunResult> {
        match &self.inner {
            Inner::Plain(r) => Ok(r),
            Inner::Combined(_) => Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "{what}: a result with combinations has them per combination (result[NAME])"
            ))),
        }
    }
}

#[pymethods]
impl Solved {
    /// Whether this is the result of a scene with `[[case]]`s.
    fn is_combined(&self) -> bool {
        matches!(self.inner, Inner::Combined(_))
    }

    /// The result JSON, byte for byte the CLI's `result.json` (`tensionless run --out`; `run
    /// --json` prints the same text and one more newline).
    fn to_json(&self) -> String {
        match &self.inner {
            Inner::Plain(r) => tensionless::report::json::to_json_string(r),
            Inner::Combined(r) => r.to_json_string(),
        }
    }

    /// The CLI's `result.vtk` (`z_up`: `--vtk-z-up`, plain results only).
    fn to_vtk(&self, py: Python<'_>, z_up: bool) -> PyResult<String> {
        let made = match &self.inner {
            Inner::Plain(r) => {
                let grid = if r.node_grid.is_empty() { &r.grid } else { &r.node_grid };
                tensionless::report::vtk::to_vtk(grid, &r.title, VtkOptions { z_up, ..Default::default() })
            }
            Inner::Combined(_) if z_up => Err("z_up is not available for a result with combinations".into()),
            Inner::Combined(r) => r.to_vtk().ok_or_else(|| "the result has no vertex grid".to_string()),
        };
        made.map_err(|m| crate::errors::internal(py, &m))
    }

    /// Writes the CLI's `--out` file set into `dir` (`result.json`, `result.vtk`, the SVG
    /// figures, `nodes.csv`, the profiles' CSV, `report.html`); returns the paths written.
    fn write(&self, py: Python<'_>, dir: std::path::PathBuf, z_up: bool) -> PyResult<Vec<String>> {
        let written = match &self.inner {
            Inner::Plain(r) => tensionless::report::write::write_outputs_with(
                r,
                &dir,
                VtkOptions { z_up, ..Default::default() },
            ),
            Inner::Combined(r) => {
                r.output_files().and_then(|files| tensionless::report::write::write_file_set(&files, &dir))
            }
        };
        written.map(|paths| paths.iter().map(|p| p.display().to_string()).collect()).map_err(|e| {
            crate::errors::to_py(
                py,
                Error::Io { context: format!("writing outputs into {}", dir.display()), source: e },
            )
        })
    }

    /// The columns of `nodes.csv` (name, little-endian f64 values) on the vertices of plate
    /// cells, x fastest.
    fn nodes<'py>(&self, py: Python<'py>) -> PyResult<Vec<(&'static str, Bound<'py, PyBytes>)>> {
        let r = self.plain("nodes")?;
        let (names, columns) = tensionless::report::csv::nodes_columns(&r.grid);
        Ok(names.into_iter().zip(columns).map(|(n, c)| (n, PyBytes::new(py, &crate::bytes_of(&c)))).collect())
    }

    /// The plate cells as four node numbers each (positions in `nodes`), counter-clockwise,
    /// as little-endian u64.
    fn quads<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let r = self.plain("elements")?;
        let flat: Vec<u8> =
            r.grid.plate_quads().iter().flatten().flat_map(|&k| (k as u64).to_le_bytes()).collect();
        Ok(PyBytes::new(py, &flat))
    }

    /// The numeric columns of the CLI's sweep table for this result
    /// (`tensionless::sweep::table::point_values`, every probe of the result).
    fn sweep_values(&self) -> PyResult<Vec<(String, f64)>> {
        let r = self.plain("sweep_values")?;
        let probes: Vec<String> = r.probes.keys().cloned().collect();
        Ok(tensionless::sweep::table::point_values(r, &probes))
    }

    /// The combinations' names, in order (empty for a plain result).
    fn combinations(&self) -> Vec<String> {
        match &self.inner {
            Inner::Plain(_) => Vec::new(),
            Inner::Combined(r) => r.runs.iter().map(|c| c.combination.name.clone()).collect(),
        }
    }

    /// The result of combination `index` (as a plain result).
    fn combination(&self, index: usize) -> PyResult<Solved> {
        match &self.inner {
            Inner::Combined(r) => r
                .runs
                .get(index)
                .map(|c| Solved { inner: Inner::Plain(Box::new(c.result.clone())) })
                .ok_or_else(|| pyo3::exceptions::PyIndexError::new_err(format!("no combination {index}"))),
            Inner::Plain(_) => {
                Err(pyo3::exceptions::PyTypeError::new_err("a plain result has no combinations"))
            }
        }
    }
}
