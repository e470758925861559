//! Parameter sweeps: one scene solved at every point of the cartesian product of
//! `--set KEY=…` value lists ([`keys`]), the points in parallel over the machine's cores.
//!
//! A point is the scene with each swept key set to its value ([`keys::with_values`]: written,
//! re-parsed and validated like a file), solved by [`crate::run::run_with`] — every point is a
//! complete, certified run, and a point that fails (invalid value, ill-posed problem, refused
//! certificate) is a row with its error, never an abort of the sweep; a key the scene cannot
//! hold (no such table, element or key) refuses the sweep before any point is solved
//! ([`keys::check_key`]). A scene with `[[case]]`s is swept combination by combination: each
//! point's scene is solved once per combination ([`Scene::combination_scene`], as `run` does),
//! one row per point and combination. The table and figures are in [`table`].

pub mod keys;
pub mod table;

use crate::report::RunResult;
use crate::run::Options;
use crate::scene::Scene;
use crate::Error;
use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

pub use keys::{parse_set, SweepKey};

/// One point of a sweep.
#[derive(Debug, Clone)]
pub struct Point {
    /// the value of each swept key (in the order of [`Sweep::keys`])
    pub values: Vec<f64>,
    /// the combination solved (a scene with `[[case]]`s), else `None`
    pub combination: Option<String>,
    /// the result, or the error message of a failed point
    pub outcome: Result<RunResult, String>,
    /// wall-clock seconds of the point (scene set-up and run)
    pub seconds: f64,
}

/// A solved sweep.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// the scene title
    pub title: String,
    /// the swept keys and their values
    pub keys: Vec<SweepKey>,
    /// the probe names of the scene (columns of the table)
    pub probes: Vec<String>,
    /// the combinations of a scene with `[[case]]`s (empty for a plain scene)
    pub combinations: Vec<String>,
    /// every point of the cartesian product, the last key fastest (and, for a scene with
    /// cases, every combination of each point, the combination fastest)
    pub points: Vec<Point>,
}

/// Options of a sweep (default: all cores, no progress, default run options).
#[derive(Debug, Clone, Default)]
pub struct SweepOptions {
    /// worker threads (0: the machine's available parallelism)
    pub threads: usize,
    /// print progress on stderr (only when stderr is a terminal)
    pub progress: bool,
    /// options of each run
    pub run: Options,
    /// the text the scene was read from: errors of a point name its lines (without it, no
    /// line is named for keys that came from the file)
    pub source: Option<String>,
}

/// The cartesian product of the value lists, the last key fastest.
pub fn product(keys: &[SweepKey]) -> Vec<Vec<f64>> {
    let mut out = vec![Vec::new()];
    for k in keys {
        out = out
            .into_iter()
            .flat_map(|p| {
                k.values.iter().map(move |&v| {
                    let mut q = p.clone();
                    q.push(v);
                    q
                })
            })
            .collect();
    }
    out
}

/// Solves `scene` at every point of the product of `keys`.
pub fn run(scene: &Scene, keys: &[SweepKey], options: &SweepOptions) -> Result<Sweep, Error> {
    scene.validate()?;
    if keys.is_empty() {
        return Err(Error::Scene(crate::scene::SceneError::new(
            "--set",
            "",
            "give at least one --set KEY=VALUES",
        )));
    }
    for k in keys {
        keys::check_key(scene, &k.key)?;
    }
    let combinations = scene.effective_combinations();
    let values = product(keys);
    // (point, combination) pairs, the combination fastest; one `None` for a plain scene
    let jobs: Vec<(usize, Option<usize>)> = if combinations.is_empty() {
        (0..values.len()).map(|i| (i, None)).collect()
    } else {
        (0..values.len()).flat_map(|i| (0..combinations.len()).map(move |c| (i, Some(c)))).collect()
    };
    let n = jobs.len();
    let threads = match options.threads {
        0 => std::thread::available_parallelism().map_or(1, |t| t.get()),
        t => t,
    }
    .clamp(1, n.max(1));
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<Point>>> = Mutex::new(vec![None; n]);
    let progress = options.progress && std::io::stderr().is_terminal();
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                if i >= n {
                    break;
                }
                let t0 = Instant::now();
                let (pi, ci) = jobs[i];
                let pairs: Vec<(&str, f64)> =
                    keys.iter().map(|k| k.key.as_str()).zip(values[pi].iter().copied()).collect();
                // the combination of the point's own scene (a swept factor is in it)
                let outcome = keys::with_values(scene, &pairs, options.source.as_deref())
                    .map_err(Error::from)
                    .and_then(|s| match ci.and_then(|c| s.effective_combinations().get(c).cloned()) {
                        Some(c) => crate::run::run_with(&s.combination_scene(&c), &options.run),
                        None => crate::run::run_with(&s, &options.run),
                    })
                    .map_err(|e| e.to_string());
                let point = Point {
                    values: values[pi].clone(),
                    combination: ci.map(|c| combinations[c].name.clone()),
                    outcome,
                    seconds: t0.elapsed().as_secs_f64(),
                };
                if let Ok(mut v) = slots.lock() {
                    v[i] = Some(point);
                }
                let k = done.fetch_add(1, Ordering::Relaxed) + 1;
                if progress {
                    eprint!("\rsweep: {k}/{n} points");
                    if k == n {
                        eprintln!();
                    }
                }
            });
        }
    });
    let slots = slots.into_inner().map_err(|_| Error::Numerical("a sweep worker panicked".into()))?;
    let points = slots
        .into_iter()
        .map(|p| p.ok_or_else(|| Error::Numerical("a sweep point was not computed".into())))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Sweep {
        title: scene.title.clone(),
        keys: keys.to_vec(),
        combinations: combinations.iter().map(|c| c.name.clone()).collect(),
        probes: scene.probes.iter().map(|p| p.name.clone()).collect(),
        points,
    })
}
