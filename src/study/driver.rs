//! The study loop: meshes × formulations × solvers, each run timed and its refusals noted
//! ([`run()`]), with the progress indicator.

use super::*;

/// One sentence describing the scene.
pub(super) fn describe(scene: &Scene) -> String {
    let p = &scene.plate;
    let f = &scene.foundation;
    let found = match f.model {
        FoundationModel::None => "no foundation".to_string(),
        FoundationModel::Winkler => {
            let kbar = f.modulus * (p.lx.max(p.ly) / 2.0).powi(4) / p.flexural_rigidity();
            format!(
                "{} Winkler foundation k = {} (k a⁴/D = {:.4} with a = half the longer side), {} interpolation",
                f.contact,
                crate::report::svg::format_number(f.modulus, 6),
                kbar,
                f.interpolation
            )
        }
        FoundationModel::HalfSpace => format!("{} half-space", f.contact),
    };
    let supports = if scene.supports.is_empty() {
        "free edges".to_string()
    } else {
        scene.supports.iter().map(|s| format!("{} {}", s.edge, s.kind)).collect::<Vec<_>>().join(", ")
    };
    let loads: Vec<String> = scene
        .loads
        .iter()
        .map(|l| match l {
            Load::Point { x, y, force } => format!("point {force} at ({x}, {y})"),
            Load::Uniform { pressure } => format!("uniform {pressure}"),
            Load::Patch { x, y, pressure } => format!("patch {pressure} on {x:?} × {y:?}"),
            Load::EdgeMoment { edge, moment } => format!("edge moment {moment} on {edge}"),
        })
        .collect();
    format!(
        "{} plate {} × {}, t = {}, E = {}, ν = {}; {}; {}; loads: {}",
        p.theory,
        p.lx,
        p.ly,
        p.thickness,
        crate::report::svg::format_number(p.young, 6),
        p.poisson,
        supports,
        found,
        loads.join(", ")
    )
}

pub(super) fn formulation_label(f: FormulationChoice) -> String {
    match f.number() {
        Some(n) => format!("F{n}"),
        None => "auto".into(),
    }
}

/// One timed run: analysis and report.
pub(super) fn timed(scene: &Scene, options: &run::Options) -> Result<(Analysis, RunResult, f64), Error> {
    let a = run::analyse_with(scene, options)?;
    let t1 = Instant::now();
    let r = run::report(scene, &a);
    let post = t1.elapsed().as_secs_f64();
    Ok((a, r, post))
}

/// The LCP order a formulation choice would build on a model (auto: the one it picks).
pub(super) fn predicted_order(model: &Model, f: FormulationChoice) -> usize {
    Formulation::from_choice(f)
        .unwrap_or_else(|| Formulation::auto(model))
        .order(model, model.contact_nodes.len())
}

/// The progress indicator on stderr: an in-place bar on a terminal, one line per run otherwise.
pub(super) struct Progress {
    pub(super) on: bool,
    pub(super) tty: bool,
    pub(super) total: usize,
}

impl Progress {
    pub(super) fn new(on: bool, total: usize) -> Self {
        use std::io::IsTerminal;
        Progress { on, tty: on && std::io::stderr().is_terminal(), total }
    }

    pub(super) fn bar(&self, k: usize) -> String {
        let width = 20;
        let full = (k * width).checked_div(self.total).unwrap_or(width);
        format!("[{}{}] {k}/{}", "#".repeat(full), ".".repeat(width - full), self.total)
    }

    /// Run `k` (1-based) starts.
    pub(super) fn start(&self, k: usize, what: &str) {
        if self.tty {
            use std::io::Write;
            eprint!("\r\x1b[2K{} {what} …", self.bar(k - 1));
            let _ = std::io::stderr().flush();
        }
    }

    /// Run `k` ended with `result`.
    pub(super) fn done(&self, k: usize, what: &str, result: &str) {
        if self.tty {
            use std::io::Write;
            let mut line = format!("{} {what}: {result}", self.bar(k));
            if line.chars().count() > 150 {
                line = line.chars().take(149).collect::<String>() + "…";
            }
            eprint!("\r\x1b[2K{line}");
            let _ = std::io::stderr().flush();
        } else if self.on {
            eprintln!("[{k}/{}] {what}: {result}", self.total);
        }
    }

    pub(super) fn finish(&self) {
        if self.tty {
            eprintln!();
        }
    }
}

/// Run the study (module docs). Fails only for an invalid scene or options, or when no run
/// solved.
pub fn run(scene: &Scene, options: &StudyOptions) -> Result<StudyReport, Error> {
    scene.validate()?;
    // the analytic references read the loads: the self-weight is one of them
    let scene = &scene.self_weight_as_load();
    let bad = |what: &str| {
        Err(Error::Scene(crate::scene::SceneError::new("study", "", format!("study options: {what}"))))
    };
    if options.meshes.is_empty() || options.meshes.contains(&0) {
        return bad("--meshes needs at least one positive element count");
    }
    if options.formulations.is_empty() || options.solvers.is_empty() {
        return bad("at least one formulation and one solver are needed");
    }
    let mut meshes = options.meshes.clone();
    meshes.sort_unstable();
    meshes.dedup();
    let beam = beam_reference(scene);
    let lift_off = beam.as_ref().is_some_and(|b| b.lift_off_points().len() == 1);
    let names = quantity_names(scene, lift_off);
    let run_options = run::Options { memory_budget: options.memory_budget };
    let combos: Vec<(FormulationChoice, LcpChoice)> =
        options.formulations.iter().flat_map(|&f| options.solvers.iter().map(move |&s| (f, s))).collect();
    let total = meshes.len() * combos.len();
    let progress = Progress::new(options.progress, total);
    let mut rows = Vec::new();
    let mut notes = Vec::new();
    let mut first_error: Option<Error> = None;
    // per mesh: the values of the first solved run, and its result (for scales)
    let mut per_mesh: Vec<(usize, Vec<f64>, RunResult)> = Vec::new();
    let mut k = 0;
    // per combination: (LCP order, total seconds) of its last solved run
    let mut last: Vec<Option<(usize, f64, f64)>> = vec![None; combos.len()];
    for &n in &meshes {
        let (nx, ny) = mesh_for(scene, n);
        let mut s = scene.clone();
        s.mesh.nx = nx;
        s.mesh.ny = ny;
        let mut no_lcp = false;
        let model = Model::new(&s);
        for (ci, &(f, solver)) in combos.iter().enumerate() {
            k += 1;
            let mut row = StudyRow { n, nx, ny, formulation: f, solver, solved: None, note: String::new() };
            let what = format!("n = {n} ({nx}×{ny}), {}, {solver}", formulation_label(f));
            if no_lcp {
                // the first run at this mesh needed no LCP: every combination is that same run
                progress.done(k, &what, "no LCP: the same run as the first at this mesh");
                continue;
            }
            let mut sc = s.clone();
            sc.solver.formulation = f;
            sc.solver.lcp = solver;
            let want = predicted_order(&model, f);
            let refusal = if f == FormulationChoice::F1 && want > f1::MAX_ORDER {
                Some(format!(
                    "refused: formulation 1 would be a dense LCP of order {want} (limit {}, f1::MAX_ORDER)",
                    f1::MAX_ORDER
                ))
            } else {
                last[ci].and_then(|(o, t, lcp): (usize, f64, f64)| {
                    let ratio = want as f64 / o.max(1) as f64;
                    let predicted = lcp * ratio.powi(4) + (t - lcp).max(0.0) * ratio.powi(2);
                    (predicted > options.time_limit_seconds).then(|| {
                        format!(
                            "skipped: predicted {predicted:.0} s (the previous mesh's LCP {lcp:.2} s × (order {want} / {o})⁴ \
                             + the rest {:.2} s × (order ratio)²) > the {} s limit",
                            (t - lcp).max(0.0),
                            options.time_limit_seconds
                        )
                    })
                })
            };
            if let Some(why) = refusal {
                progress.done(k, &what, &why);
                row.note = why;
                rows.push(row);
                continue;
            }
            progress.start(k, &what);
            let mut times: Vec<StageTimes> = Vec::new();
            let mut outcome = None;
            for rep in 0..options.repeats.max(1) {
                match timed(&sc, &run_options) {
                    Ok((a, r, post)) => {
                        let out = a.outcome.as_ref();
                        let build = out.map_or(0.0, |o| o.build_seconds);
                        let lcp = out.map_or(0.0, |o| o.lcp_seconds);
                        let t = StageTimes {
                            assemble: a.seconds.assemble,
                            build,
                            lcp,
                            other: (a.seconds.total - a.seconds.assemble - build - lcp).max(0.0),
                            post,
                            total: a.seconds.total + post,
                        };
                        times.push(t);
                        let slow = t.total > options.repeat_limit_seconds;
                        if rep == 0 {
                            outcome = Some((a, r));
                        }
                        if slow {
                            break;
                        }
                    }
                    Err(e) => {
                        row.note = format!("{}: {e}", error_kind(&e));
                        if solver == LcpChoice::Bpp
                            && Formulation::from_choice(f) == Some(Formulation::F2)
                            && !Formulation::F2.matrix_class(&model).block_pivoting_applies()
                        {
                            row.note.push_str(&format!(
                                " (expected: formulation 2 of a plate with {} rigid-body mode(s) borders P with \
                                 their columns, a zero diagonal block, so its M is not a P-matrix, which block \
                                 principal pivoting needs; Lemke processes it)",
                                model.rigid_modes.len()
                            ));
                        }
                        if first_error.is_none() {
                            first_error = Some(e);
                        }
                        break;
                    }
                }
            }
            let Some((a, r)) = outcome else {
                progress.done(k, &what, &row.note);
                rows.push(row);
                continue;
            };
            let med = |g: fn(&StageTimes) -> f64| median(&mut times.iter().map(g).collect::<Vec<_>>());
            let t = StageTimes {
                assemble: med(|t| t.assemble),
                build: med(|t| t.build),
                lcp: med(|t| t.lcp),
                other: med(|t| t.other),
                post: med(|t| t.post),
                total: med(|t| t.total),
            };
            let values = quantity_values(&sc, &a, &r, lift_off);
            // what run::report already extracted from the analysis
            let (solver_used, order, pivots) = (r.solve.lcp.clone(), r.solve.lcp_order, r.solve.pivots);
            if let Some(fb) =
                a.outcome.as_ref().and_then(|o| o.solution.as_ref()).and_then(|s| s.info.fallback.as_ref())
            {
                row.note =
                    format!("{} ended {} after {} iterations; fell back", fb.solver, fb.status, fb.pivots);
            }
            if a.formulation.is_none() {
                no_lcp = true;
                row.note =
                    "no LCP needed (one linear solve); the same run for every formulation and solver".into();
            }
            progress.done(k, &what, &format!("LCP order {order}, {pivots} pivots, {:.3} s", t.total));
            last[ci] = Some((want.max(1), t.total, t.lcp));
            if !per_mesh.iter().any(|(m, _, _)| *m == n) {
                per_mesh.push((n, values.clone(), r.clone()));
            }
            row.solved = Some(SolvedRun {
                symmetry: a.model.mirror.name().to_string(),
                dofs: a.model.n_free,
                contact_nodes: a.model.contact_nodes.len(),
                formulation: a.formulation.map(Formulation::number),
                solver: solver_used,
                lcp_order: order,
                pivots,
                times: t,
                repeats: times.len(),
                values,
                errors: Vec::new(),
                certificate: a.relative,
            });
            rows.push(row);
        }
    }
    progress.finish();
    if per_mesh.is_empty() {
        return Err(first_error.unwrap_or_else(|| Error::Unsolved("no run of the study solved".into())));
    }
    // references
    let finest = &per_mesh.last().expect("non-empty").2;
    let scales = quantity_scales(scene, &names, finest);
    let navier = navier_reference(scene);
    let exact = match (&navier, &beam) {
        (Some(v), _) => Some((v.clone(), Reference::Navier)),
        (None, Some(b)) => Some((beam_values(scene, b, lift_off), Reference::Beam)),
        (None, None) => None,
    };
    let mut quantities = Vec::new();
    for (qi, name) in names.iter().enumerate() {
        let scale = scales[qi];
        let (reference, source) = match &exact {
            Some((v, src)) => (Some(v[qi]), src.clone()),
            None => {
                let h: Vec<f64> = per_mesh.iter().map(|(n, _, _)| 1.0 / *n as f64).collect();
                let f: Vec<f64> = per_mesh.iter().map(|(_, v, _)| v[qi]).collect();
                if f.iter().any(|v| !v.is_finite()) {
                    quantities.push(Quantity {
                        name: name.clone(),
                        reference: None,
                        source: Reference::None("not defined on every mesh".into()),
                        scale,
                        observed_order: None,
                    });
                    continue;
                }
                let used: Vec<usize> =
                    per_mesh.iter().rev().take(3.min(per_mesh.len())).rev().map(|(n, _, _)| *n).collect();
                match richardson(&h, &f, 1e-10 * scale) {
                    Ok((fi, p, _)) if p.is_infinite() => (Some(fi), Reference::MeshIndependent),
                    Ok((fi, p, observed)) => {
                        (Some(fi), Reference::Richardson { meshes: used, order: p, observed })
                    }
                    Err(why) => (None, Reference::None(why)),
                }
            }
        };
        quantities.push(Quantity { name: name.clone(), reference, source, scale, observed_order: None });
    }
    for row in rows.iter_mut() {
        if let Some(s) = row.solved.as_mut() {
            s.errors = quantities
                .iter()
                .zip(&s.values)
                .map(|(q, v)| {
                    q.reference.filter(|_| v.is_finite()).map(|r| (v - r).abs() / r.abs().max(q.scale))
                })
                .collect();
        }
    }
    // observed order from the errors against an exact reference (two finest meshes)
    for (qi, q) in quantities.iter_mut().enumerate() {
        if !q.source.is_exact() || per_mesh.len() < 2 {
            continue;
        }
        let r = q.reference.expect("an exact reference has values");
        let m = per_mesh.len();
        let (n1, v1) = (per_mesh[m - 2].0 as f64, per_mesh[m - 2].1[qi]);
        let (n2, v2) = (per_mesh[m - 1].0 as f64, per_mesh[m - 1].1[qi]);
        let (e1, e2) = ((v1 - r).abs(), (v2 - r).abs());
        if e1 > 0.0 && e2 > 0.0 && e2 > 1e-13 * r.abs().max(q.scale) && e1.is_finite() && e2.is_finite() {
            q.observed_order = Some((e1 / e2).ln() / (n2 / n1).ln());
        }
    }
    let (nx0, ny0) = (scene.mesh.nx, scene.mesh.ny);
    let mesh_rule = format!(
        "nx = n, ny = max(1, round(n · {ny0}/{nx0})) (the scene's own {nx0} × {ny0} mesh ratio){}",
        if scene.mesh.symmetry.mirrors_x() || scene.mesh.symmetry.mirrors_y() {
            ", rounded up to even along a mirrored axis"
        } else {
            ""
        }
    );
    if rows.iter().any(|r| r.solved.as_ref().is_some_and(|s| s.formulation.is_none())) {
        notes.push(
            "Some meshes needed no LCP (bilateral contact, no foundation, or a bilateral solution in \
             compression everywhere): one row per mesh stands for every formulation and solver."
                .into(),
        );
    }
    match exact.as_ref().map(|e| &e.1) {
        Some(Reference::Navier) => notes.push(
            "Reference: the Navier double series (simply supported rectangle, uniform load; src/analytical/navier.rs)."
                .into(),
        ),
        Some(_) => {
            let b = beam.as_ref().expect("the beam reference");
            notes.push(format!(
                "Reference: the exact {} beam (ν = 0: the plate bends cylindrically; EI = D b, k = K b; \
                 src/analytical/beam_winkler.rs){}. `lift_off.x` is the first sign change of the FEM \
                 deflection w_h(x, 0) along the axis; its error is relative to the length of the contact stretch.",
                if b.beam.shear.is_finite() { "Timoshenko (S = κ G t b)" } else { "Euler–Bernoulli" },
                match b.lift_off_points().as_slice() {
                    [x] => format!(", lift-off point x_c = {x:.6}"),
                    _ => String::new(),
                }
            ));
        }
        None => {}
    }
    Ok(StudyReport {
        title: scene.title.clone(),
        scene: describe(scene),
        mesh_rule,
        repeats: options.repeats.max(1),
        quantities,
        rows,
        notes,
    })
}

pub(super) fn error_kind(e: &Error) -> &'static str {
    match e {
        Error::Scene(_) => "invalid scene",
        Error::Lcp(_) => "LCP data",
        Error::IllPosed(_) => "ill-posed",
        Error::Certificate(_) => "certificate failed",
        Error::Unsolved(_) => "not solved",
        Error::Unsupported(_) => "unsupported",
        Error::Resource(_) => "refused",
        Error::Numerical(_) => "numerical failure",
        Error::Io { .. } => "I/O",
    }
}
