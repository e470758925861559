//! The study loop: meshes × formulations × solvers ([`run()`]). Each combination is refused
//! or attempted ([`budget`](super::budget)), timed ([`timing`](super::timing)) and recorded as a
//! row; then the references are chosen ([`reference`](super::reference)), the errors filled
//! ([`errors`](super::errors)) and the notes written ([`notes`](super::notes)).

use super::*;

pub(super) fn formulation_label(f: FormulationChoice) -> String {
    match f.number() {
        Some(n) => format!("F{n}"),
        None => "auto".into(),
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
    let run_options = run::Options { memory_budget: options.memory_budget, ..run::Options::default() };
    let combos: Vec<(FormulationChoice, LcpChoice)> =
        options.formulations.iter().flat_map(|&f| options.solvers.iter().map(move |&s| (f, s))).collect();
    let progress = Progress::new(options.progress, meshes.len() * combos.len());
    let mut rows = Vec::new();
    let mut first_error: Option<Error> = None;
    let mut per_mesh: Vec<MeshValues> = Vec::new();
    let mut k = 0;
    // per combination: its last solved run
    let mut last: Vec<Option<LastRun>> = vec![None; combos.len()];
    for &n in &meshes {
        let mut s = scene.clone();
        let (nx, ny) = match scene.mesh.size {
            // a graded grid: n is the number of target sizes along the longer side, every
            // refine size scaled alike (the same corners, the same grading)
            Some(h0) => {
                let h = scene.plate.lx.max(scene.plate.ly) / n as f64;
                s.mesh.size = Some(h);
                s.mesh.refine.iter_mut().for_each(|r| r.size *= h / h0);
                if let Err(e) = s.validate() {
                    return Err(e.into());
                }
                crate::model::Layout::count_cells(&s)
            }
            None => {
                let (nx, ny) = mesh_for(scene, n);
                s.mesh.nx = nx;
                s.mesh.ny = ny;
                (nx, ny)
            }
        };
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
            // the sparse active set will answer this run (no dense contact matrix): predict with
            // the scalable exponent even when the previous mesh was dense
            let sparse_next = crate::formulation::active_set::choose(
                &sc,
                model.contact_nodes.len(),
                run_options.sparse_min_contact,
            )
            .is_ok_and(|why| why.is_some());
            let last_run = last[ci].map(|l| LastRun { scalable: l.scalable || sparse_next, ..l });
            if let Some(why) = refusal(f, want, last_run, options.time_limit_seconds) {
                progress.done(k, &what, &why);
                row.note = why;
                rows.push(row);
                continue;
            }
            progress.start(k, &what);
            let mut failed = |e: Error, row: &mut StudyRow| {
                row.note = format!("{}: {e}", error_kind(&e));
                row.note.push_str(&expected_failure(&model, f, solver).unwrap_or_default());
                first_error.get_or_insert(e);
            };
            let m = match measure(&sc, &run_options, options.repeats, options.repeat_limit_seconds) {
                Ok(m) => m,
                Err(e) => {
                    failed(e, &mut row);
                    progress.done(k, &what, &row.note);
                    rows.push(row);
                    continue;
                }
            };
            if let Some(e) = m.later_error {
                failed(e, &mut row);
            }
            let (a, r, t) = (m.analysis, m.result, m.times);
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
            last[ci] =
                Some(LastRun { order: want.max(1), total: t.total, lcp: t.lcp, scalable: scalable(&a) });
            if !per_mesh.iter().any(|m| m.n == n) {
                per_mesh.push(MeshValues { n, values: values.clone(), result: r.clone() });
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
                repeats: m.repeats,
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
    let (mut quantities, exact) = references(scene, &names, &per_mesh, beam.as_ref(), lift_off);
    fill_errors(&mut rows, &quantities);
    observed_orders(&mut quantities, &per_mesh);
    Ok(StudyReport {
        title: scene.title.clone(),
        scene: describe(scene),
        mesh_rule: mesh_rule(scene),
        repeats: options.repeats.max(1),
        quantities,
        notes: notes(&rows, exact.as_ref(), beam.as_ref()),
        rows,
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
