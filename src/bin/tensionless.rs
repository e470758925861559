//! `tensionless` — command-line interface, thin over the library.

use clap::{Parser, Subcommand};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;
use tensionless::scene::{examples, Scene};
use tensionless::Error;

/// Transparent huge pages for the large blocks (src/huge_pages.rs): up to a fifth less wall
/// time on the large plates, the same numbers.
#[global_allocator]
static ALLOCATOR: tensionless::huge_pages::HugePages = tensionless::huge_pages::HugePages;

#[derive(Parser)]
#[command(
    name = "tensionless",
    version,
    about = "Plates on tensionless elastic foundations (Silva, Silveira & Gonçalves 2001): FEM + LCP, certified"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scene (no SCENE: the embedded default, the paper's example 3.3 with a central load)
    Run {
        /// scene file (TOML, schema 1) or the name of a built-in scene (`tensionless example`)
        scene: Option<String>,
        /// solve only this combination of a scene with [[case]]s (default: all)
        #[arg(long)]
        combination: Option<String>,
        /// write result.vtk with z up (away from the foundation): displacement (0, 0, −w), so
        /// ParaView's Warp By Vector shows the plate sagging down
        #[arg(long)]
        vtk_z_up: bool,
        /// write result.json, result.vtk and SVG plots into this directory
        #[arg(long)]
        out: Option<PathBuf>,
        /// print the result JSON on stdout instead of the summary
        #[arg(long)]
        json: bool,
        /// memory budget in MiB (default: TENSIONLESS_MEMORY_MB, else half of the machine's memory)
        #[arg(long)]
        memory_mb: Option<f64>,
        /// also solve on the mesh with half the elements per side (LEVELS = 3: and a quarter)
        /// and report Roache's GCI of every summary and probe value, or why it has none (three
        /// levels test the asymptotic range); with cases, per combination
        #[arg(long, value_name = "LEVELS", num_args = 0..=1, default_missing_value = "2")]
        estimate_error: Option<usize>,
        /// choose the mesh: refine until the estimated error (Roache's GCI on the last three
        /// meshes) of every summary and probe value with a mesh limit is at most this relative
        /// error (`0.5%` or `0.005`); refused, naming the quantity, when the memory budget ends
        /// the sequence first
        #[arg(long, value_name = "ERROR")]
        target_error: Option<String>,
        /// with --target-error: the meshes solved — `uniform` (every size halved per level),
        /// `graded` (two halvings, then only the bands where w, pressure and moments change
        /// most), or `auto` (graded for point loads, columns or piles off the half-space)
        #[arg(long, value_name = "SEQUENCE", requires = "target_error")]
        mesh_sequence: Option<String>,
    },
    /// Validate a scene without solving it
    Check {
        /// scene file
        scene: PathBuf,
    },
    /// Print a built-in scene file (no NAME: list them)
    Example {
        /// name of the built-in scene
        #[arg(conflicts_with = "list")]
        name: Option<String>,
        /// list the built-in scenes (as without NAME)
        #[arg(long)]
        list: bool,
    },
    /// Solve a bare LCP file (Siconos .dat or JSON {"M": [[...]], "q": [...]})
    Lcp {
        /// the LCP file
        file: PathBuf,
        /// print the result as JSON
        #[arg(long)]
        json: bool,
        /// solver: auto | lemke | bpp | clarabel | enumerate
        #[arg(long, default_value = "auto")]
        solver: String,
    },
    /// Parameter sweep: solve a scene at every point of the cartesian product of the --set
    /// value lists, in parallel; CSV and Markdown table on stdout, files and figures with --out
    Sweep {
        /// scene file (TOML, schema 1) or the name of a built-in scene (`tensionless example`)
        scene: String,
        /// KEY=V1,V2,… or KEY=START:STOP:COUNT over a numeric scene key (foundation.modulus,
        /// load[0].x, plate.thickness, mesh.nx, …); repeat for a cartesian product
        #[arg(long = "set", required = true)]
        sets: Vec<String>,
        /// write sweep.csv, sweep.md and the SVG figures into this directory
        #[arg(long)]
        out: Option<PathBuf>,
        /// worker threads (default: the machine's cores)
        #[arg(long, default_value_t = 0)]
        threads: usize,
    },
    /// Check (--check) or regenerate (--write) the golden files for ports (golden/README.md)
    Golden {
        /// regenerate every golden case in memory and compare it with the files; exit 1 on
        /// any difference beyond tolerance, a missing or an extra file
        #[arg(long, required_unless_present = "write", conflicts_with = "write")]
        check: bool,
        /// regenerate the golden files (deterministic: timings zeroed)
        #[arg(long)]
        write: bool,
        /// the golden directory
        #[arg(long, default_value = "golden")]
        dir: PathBuf,
    },
    /// Differential fuzzer: random small scenes solved by every formulation × LCP solver and in
    /// a second unit system; counts per class, findings written as scenes (docs/robustness.md)
    Fuzz {
        /// number of scenes
        #[arg(long, default_value_t = 200)]
        scenes: usize,
        /// campaign seed
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// write each finding's (shrunk) scene into this directory
        #[arg(long)]
        out: Option<PathBuf>,
        /// largest element count per side (the smallest is 2)
        #[arg(long, default_value_t = 12)]
        max_elements: usize,
        /// evaluations spent shrinking each finding (0: write it as generated)
        #[arg(long, default_value_t = 8)]
        shrink: usize,
    },
    /// Accuracy against cost: solve a scene on several meshes by several formulations and LCP
    /// solvers; Markdown table and CSV on stdout, files and SVG figures with --out
    Study {
        /// scene file (TOML, schema 1) or the name of a built-in scene (`tensionless example`)
        scene: String,
        /// elements along x of each mesh (ny keeps the scene's ny/nx ratio)
        #[arg(long, default_value = "4,8,16,32,64", value_delimiter = ',')]
        meshes: Vec<usize>,
        /// formulations: 1, 2, 3 or auto
        #[arg(long, default_value = "1,2,3", value_delimiter = ',')]
        formulations: Vec<String>,
        /// LCP solvers: lemke, bpp, active-set or auto
        #[arg(long, default_value = "lemke,bpp", value_delimiter = ',')]
        solvers: Vec<String>,
        /// runs per combination (times are medians)
        #[arg(long, default_value_t = 3)]
        repeats: usize,
        /// skip a combination on a mesh where its predicted time exceeds this many seconds
        /// (from the previous mesh: for the dense paths the LCP time times the fourth power of
        /// the ratio of LCP orders and the rest times its square; for a run answered by the
        /// sparse active set or the matrix-free half-space path the whole time times the ratio
        /// to the power 1.5)
        #[arg(long, default_value_t = 20.0)]
        time_limit: f64,
        /// write study.md, study.csv, study_frontier.svg and study_convergence.svg into this directory
        #[arg(long)]
        out: Option<PathBuf>,
        /// memory budget in MiB (default: TENSIONLESS_MEMORY_MB, else half of the machine's memory)
        #[arg(long)]
        memory_mb: Option<f64>,
    },
}

/// A scene file, or a built-in scene by name (a file of that name wins).
fn scene_by_name(name: &str) -> Result<Scene, Error> {
    Ok(scene_source(name)?.0)
}

/// [`scene_by_name`] with where it came from: its file name (`built-in:NAME` for a built-in
/// scene) and its text, for the result's `input.source` (name and SHA-256).
fn scene_source(name: &str) -> Result<(Scene, String, String), Error> {
    match (std::path::Path::new(name).is_file(), examples::get(name)) {
        (false, Some(text)) => {
            Ok((Scene::from_toml_str(text)?, format!("built-in:{name}"), text.to_string()))
        }
        _ => {
            let scene = Scene::from_file(name)?;
            // (read again for the hash: the file parsed, so it is readable UTF-8)
            let text = std::fs::read_to_string(name).unwrap_or_default();
            Ok((scene, name.to_string(), text))
        }
    }
}

fn load_scene(path: &Option<String>) -> Result<(Scene, String, String), Error> {
    scene_source(path.as_deref().unwrap_or(examples::DEFAULT))
}

/// Print to stdout; a closed pipe (`| head`) ends the program quietly instead of panicking.
fn emit(text: &str) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Error::Io { context: "writing to stdout".into(), source: e }),
    }
}

fn main() -> ExitCode {
    faer::set_global_parallelism(faer::Par::Seq);
    let cli = Cli::parse();
    match execute(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

/// An LCP that was not solved is an error (after the result was printed): `IllPosed` when the
/// solver proved that it has no solution (clarabel's unbounded QP, or Lemke's ray with a
/// verified Farkas vector or a positive semidefinite M), `Unsolved` otherwise.
fn lcp_outcome(sol: &tensionless::lcp::Solution) -> Result<(), Error> {
    use tensionless::lcp::Status;
    let chain =
        if sol.info.attempts.len() > 1 { format!(" (auto: {})", sol.info.chain()) } else { String::new() };
    let proved = match sol.status {
        Status::Solved => return Ok(()),
        Status::Infeasible => true,
        Status::RayTermination => {
            sol.info.ray.as_ref().is_some_and(|r| r.farkas.is_some() || r.m_psd == Some(true))
        }
        _ => false,
    };
    if proved {
        Err(Error::IllPosed(format!(
            "the LCP has no solution: {} by {} proves it infeasible{chain}",
            sol.status, sol.solver
        )))
    } else {
        Err(Error::Unsolved(format!("{} by {}{chain}", sol.status, sol.solver)))
    }
}

/// `run` on a scene with load cases: every combination (or one), then the envelope.
fn run_combinations(
    scene: &Scene,
    source: (&str, &str),
    options: &tensionless::run::Options,
    only: Option<&str>,
    out: Option<PathBuf>,
    json: bool,
    estimate_error: Option<usize>,
) -> Result<(), Error> {
    if !scene.has_cases() {
        return Err(Error::Scene(tensionless::scene::SceneError::new(
            "--combination",
            only.unwrap_or(""),
            "the scene has no [[case]]s, so it has no combinations",
        )));
    }
    let mut result = tensionless::combinations::run_all(scene, options, only)?;
    result.input = result.input.with_source(source.0, source.1);
    if let Some(levels) = estimate_error {
        // each combination's own estimate, from its plain scene (docs/scenes.md)
        tensionless::estimate::estimate_combinations(scene, &mut result, options, levels)?;
    }
    if let Some(dir) = out {
        let io = |e| Error::Io { context: format!("writing outputs into {}", dir.display()), source: e };
        let files = result.output_files().map_err(io)?;
        let written = tensionless::report::write::write_file_set(&files, &dir).map_err(io)?;
        if !json {
            for f in written {
                eprintln!("wrote {}", f.display());
            }
        }
    }
    if json {
        emit(&result.to_json_string())
    } else {
        emit(&result.summary())
    }
}

fn execute(cmd: Command) -> Result<(), Error> {
    match cmd {
        Command::Run {
            scene,
            combination,
            vtk_z_up,
            out,
            json,
            memory_mb,
            estimate_error,
            target_error,
            mesh_sequence,
        } => {
            let (scene, file, text) = load_scene(&scene)?;
            let mut options = tensionless::run::Options::default();
            if let Some(mb) = memory_mb {
                options.memory_budget = (mb.max(0.0) * 1024.0 * 1024.0) as u64;
            }
            if let Some(levels) = estimate_error {
                tensionless::estimate::check_levels(&scene, levels)?;
            }
            let target = target_error.as_deref().map(tensionless::target_error::parse_target).transpose()?;
            let sequence = mesh_sequence
                .as_deref()
                .map(tensionless::target_error::Sequence::parse)
                .transpose()?
                .unwrap_or_default();
            if target.is_some() && (estimate_error.is_some() || combination.is_some() || scene.has_cases()) {
                return Err(Error::Scene(tensionless::scene::SceneError::new(
                    "--target-error",
                    target_error.unwrap_or_default(),
                    "chooses the mesh of one scene without cases (its result carries the estimate): \
                     not with --estimate-error, --combination or [[case]]s",
                )));
            }
            if scene.has_cases() || combination.is_some() {
                return run_combinations(
                    &scene,
                    (&file, &text),
                    &options,
                    combination.as_deref(),
                    out,
                    json,
                    estimate_error,
                );
            }
            // (the nodes of a Mindlin mesh are sampled for the VTK file only)
            let run_options = tensionless::run::Options { node_grid: out.is_some(), ..options };
            let mut result = match target {
                Some(t) => {
                    let (mut r, record) =
                        tensionless::target_error::run_to_target_with(&scene, &run_options, t, sequence)?;
                    r.target_error = Some(record);
                    r
                }
                None => tensionless::run::run_with(&scene, &run_options)?,
            };
            result.input = result.input.map(|i| i.with_source(&file, &text));
            if let Some(levels) = estimate_error {
                result.error_estimate =
                    Some(tensionless::estimate::estimate_error(&scene, &result, &options, levels)?);
            }
            if let Some(dir) = out {
                let vtk = tensionless::report::vtk::VtkOptions { z_up: vtk_z_up, ..Default::default() };
                let files =
                    tensionless::report::write::write_outputs_with(&result, &dir, vtk).map_err(|e| {
                        Error::Io { context: format!("writing outputs into {}", dir.display()), source: e }
                    })?;
                if !json {
                    for f in files {
                        eprintln!("wrote {}", f.display());
                    }
                }
            }
            if json {
                emit(&tensionless::report::json::to_json_string(&result))
            } else {
                emit(&tensionless::report::text::summary(&result))
            }
        }
        Command::Check { scene } => {
            let s = Scene::from_file(&scene)?;
            // the loads of every case too, and the columns and piles
            let loads = s.loads.len() + s.cases.iter().map(|c| c.loads.len()).sum::<usize>();
            let columns = s.columns.len() + s.cases.iter().map(|c| c.columns.len()).sum::<usize>();
            let mut parts = vec![format!("{loads} loads")];
            if columns > 0 {
                parts.push(format!("{columns} column loads"));
            }
            if !s.piles.is_empty() {
                parts.push(format!("{} piles", s.piles.len()));
            }
            if s.has_cases() {
                parts.push(format!(
                    "{} cases, {} combinations",
                    s.cases.len(),
                    s.effective_combinations().len()
                ));
            }
            parts.push(format!("{} probes, {} profiles", s.probes.len(), s.profiles.len()));
            println!("{}: valid scene ({})", scene.display(), parts.join(", "));
            // the path each solve would take, decided as `run` decides it (no solve)
            for (name, plan) in tensionless::run::plan(&s, &tensionless::run::Options::default())? {
                match name {
                    Some(n) => println!("plan ({n}): {}", plan.describe()),
                    None => println!("plan: {}", plan.describe()),
                }
            }
            Ok(())
        }
        Command::Example { name, list: _ } => {
            match name {
                None => {
                    for (n, d) in examples::list() {
                        println!("{n:<20} {d}");
                    }
                }
                Some(n) => match examples::get(&n) {
                    Some(t) => emit(t)?,
                    None => {
                        let names: Vec<&str> = examples::list().iter().map(|(n, _)| *n).collect();
                        return Err(Error::Scene(tensionless::scene::SceneError {
                            key: "example".into(),
                            value: n,
                            line: None,
                            message: format!("no such built-in scene; available: {}", names.join(", ")),
                        }));
                    }
                },
            }
            Ok(())
        }
        Command::Study { scene, meshes, formulations, solvers, repeats, time_limit, out, memory_mb } => {
            use tensionless::scene::{FormulationChoice, LcpChoice};
            let s = scene_by_name(&scene)?;
            let bad = |key: &str, value: &str, message: &str| {
                Error::Scene(tensionless::scene::SceneError::new(key, value, message))
            };
            let mut options = tensionless::study::StudyOptions {
                meshes,
                repeats,
                time_limit_seconds: time_limit,
                progress: true,
                formulations: Vec::new(),
                solvers: Vec::new(),
                ..Default::default()
            };
            for f in &formulations {
                let choice = match f.trim() {
                    "auto" => FormulationChoice::Auto,
                    t => t
                        .parse::<i64>()
                        .ok()
                        .and_then(FormulationChoice::from_number)
                        .ok_or_else(|| bad("--formulations", f, "expected 1, 2, 3 or auto"))?,
                };
                options.formulations.push(choice);
            }
            for v in &solvers {
                let choice = LcpChoice::from_name(v.trim())
                    .ok_or_else(|| bad("--solvers", v, "expected lemke, bpp, active-set or auto"))?;
                options.solvers.push(choice);
            }
            if let Some(mb) = memory_mb {
                options.memory_budget = (mb.max(0.0) * 1024.0 * 1024.0) as u64;
            }
            let report = tensionless::study::run(&s, &options)?;
            if let Some(dir) = out {
                let files = tensionless::study::write_files(&report, &dir).map_err(|e| Error::Io {
                    context: format!("writing the study into {}", dir.display()),
                    source: e,
                })?;
                for f in files {
                    eprintln!("wrote {}", f.display());
                }
            }
            emit(&format!("{}\n## CSV\n\n```csv\n{}```\n", report.markdown(), report.csv()))
        }
        Command::Sweep { scene, sets, out, threads } => {
            let s = scene_by_name(&scene)?;
            let keys =
                sets.iter().map(|a| tensionless::sweep::parse_set(a)).collect::<Result<Vec<_>, _>>()?;
            // the scene's own text, so that an error of a point names the user's line
            let source = match examples::get(&scene) {
                Some(text) if !std::path::Path::new(&scene).is_file() => Some(text.to_string()),
                _ => std::fs::read_to_string(&scene).ok(),
            };
            let options =
                tensionless::sweep::SweepOptions { threads, progress: true, source, ..Default::default() };
            let sweep = tensionless::sweep::run(&s, &keys, &options)?;
            if let Some(dir) = out {
                let files =
                    tensionless::report::write::write_file_set(&sweep.output_files(), &dir).map_err(|e| {
                        Error::Io { context: format!("writing the sweep into {}", dir.display()), source: e }
                    })?;
                for f in files {
                    eprintln!("wrote {}", f.display());
                }
            }
            emit(&format!("{}\n## CSV\n\n```csv\n{}```\n", sweep.markdown(), sweep.csv()))
        }
        Command::Fuzz { scenes, seed, out, max_elements, shrink } => {
            let gen = tensionless::fuzz::GenOptions { max_elements };
            let opts = tensionless::fuzz::FuzzOptions {
                scenes,
                seed,
                out,
                gen,
                shrink,
                progress: true,
                ..Default::default()
            };
            let summary = tensionless::fuzz::with_quiet_panics(|| tensionless::fuzz::campaign(&opts))
                .map_err(|e| Error::Io { context: "writing the fuzz findings".into(), source: e })?;
            emit(&summary.text())
        }
        Command::Lcp { file, json, solver } => {
            let lcp = tensionless::lcp::io::read_file(&file)?;
            let kind: tensionless::lcp::SolverKind = solver.parse()?;
            let settings = tensionless::lcp::Settings { solver: kind, ..Default::default() };
            let sol = tensionless::lcp::solve(&lcp, &settings)?;
            if json {
                let v = tensionless::lcp::io::solution_json(&sol);
                emit(&format!("{}\n", serde_json::to_string_pretty(&v).expect("a JSON value serializes")))?;
            } else {
                emit(&tensionless::lcp::io::summary(&sol))?;
            }
            lcp_outcome(&sol)
        }
        Command::Golden { check, write, dir } => {
            if write {
                let files = tensionless::golden::write(&dir)?;
                emit(&format!("wrote {} golden files into {}\n", files.len(), dir.display()))
            } else {
                debug_assert!(check);
                if !dir.is_dir() {
                    return Err(Error::Io {
                        context: format!(
                            "no golden directory {}: run from the repository's root or pass --dir PATH/golden",
                            dir.display()
                        ),
                        source: std::io::Error::from(std::io::ErrorKind::NotFound),
                    });
                }
                let report = tensionless::golden::check(&dir)?;
                emit(&report.table())?;
                if report.passed() {
                    Ok(())
                } else {
                    eprintln!("error: golden check failed in {} (see the table above)", dir.display());
                    if !dir.join("README.md").is_file() {
                        eprintln!(
                            "hint: {} does not look like the repository's golden/ directory; pass --dir",
                            dir.display()
                        );
                    }
                    std::process::exit(1)
                }
            }
        }
    }
}
