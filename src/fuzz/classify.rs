//! One scene under every configuration: the runs ([`run_one`]), their comparison and the
//! class of the scene ([`classify`], [`evaluate`]).

use super::*;

pub(super) fn error_kind(e: &Error) -> &'static str {
    match e {
        Error::IllPosed(_) => "ill-posed",
        Error::Certificate(_) => "certificate",
        Error::Unsolved(_) => "unsolved",
        Error::Numerical(_) => "numerical",
        Error::Scene(_) => "scene",
        Error::Resource(_) => "resource",
        _ => "other",
    }
}

pub(super) fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".into()
    }
}

/// Run one configuration of a scene (already in its units), converting the fields back by
/// `units` (w / λ_L, r / (λ_F/λ_L²)).
pub fn run_one(scene: &Scene, config: Config, units: Units) -> RunRecord {
    let s = config.apply(scene);
    let t0 = Instant::now();
    let res = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let a = run::analyse(&s)?;
        let result = run::report(&s, &a);
        let balance = balance::check(&s, &a);
        let full = a.model.expand(&a.fields.u);
        let (dpn, wd) = (a.model.dofs_per_node, a.model.element.w_dof());
        let w: Vec<f64> = (0..a.model.nodes.len()).map(|n| full[n * dpn + wd] / units.length).collect();
        let r: Vec<f64> = a.fields.r.iter().map(|r| r / units.pressure()).collect();
        Ok::<_, Error>(Certified {
            w,
            r,
            nonunique: !result.solve.warnings.is_empty(),
            balance,
            formulation: result.solve.formulation,
            lcp: result.solve.lcp.clone(),
        })
    }));
    let seconds = t0.elapsed().as_secs_f64();
    if std::env::var_os("TENSIONLESS_FUZZ_TRACE").is_some() {
        eprintln!(
            "  {} {:.3} s ({} elements, {})",
            config.label(),
            seconds,
            scene.mesh.nx * scene.mesh.ny,
            scene.title
        );
    }
    let outcome = match res {
        Ok(Ok(c)) => Outcome::Certified(Box::new(c)),
        Ok(Err(e)) => Outcome::Failed {
            ill_posed: matches!(e, Error::IllPosed(_)),
            kind: error_kind(&e),
            message: e.to_string(),
        },
        Err(p) => Outcome::Panic(panic_message(&*p)),
    };
    RunRecord { config, seconds, outcome }
}

/// Round-off floors of the field comparison, in the scene's units: 1e-8 of the mean load
/// pressure P/A (for r) and of the plate's bending deflection scale P L²/D (for w). A field that
/// is round-off everywhere (a load carried by a support alone: r ~ 1e-16 P/A) is compared
/// against these, not against its own noise. With the field tolerance 1e-6 the floor admits
/// differences of 1e-14 P/A — ~50 ε, the round-off of a nodal pressure that is zero in exact
/// arithmetic (1e-10 admitted only 1e-16 and flagged 1e-13 P/A noise under corner supports).
pub fn field_floors(scene: &Scene) -> (f64, f64) {
    let p: f64 = scene
        .loads
        .iter()
        .map(|l| match l {
            crate::scene::Load::Point { force, .. } => force.abs(),
            crate::scene::Load::Uniform { pressure } => pressure.abs() * scene.plate.lx * scene.plate.ly,
            crate::scene::Load::Patch { x, y, pressure } => pressure.abs() * (x[1] - x[0]) * (y[1] - y[0]),
            crate::scene::Load::EdgeMoment { moment, .. } => {
                moment.abs() * scene.plate.lx.max(scene.plate.ly)
            }
            crate::scene::Load::Line { from, to, force } => {
                force[0].abs().max(force[1].abs()) * (to[0] - from[0]).hypot(to[1] - from[1])
            }
        })
        .sum::<f64>()
        + scene.columns.iter().map(|c| c.force.abs()).sum::<f64>();
    let (a, l) = (scene.plate.lx * scene.plate.ly, scene.plate.lx.max(scene.plate.ly));
    (1e-8 * p * l * l / scene.plate.flexural_rigidity(), 1e-8 * p / a)
}

/// `x > tol`, or `x` is NaN.
pub(super) fn exceeds(x: f64, tol: f64) -> bool {
    x.is_nan() || x > tol
}

/// Largest |a − b| relative to the largest magnitude of either, or to `floor` if that is
/// larger (0 when both vanish; ∞ for different lengths, NaN when a value is not finite).
pub(super) fn deviation(a: &[f64], b: &[f64], floor: f64) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    let scale = a.iter().chain(b).fold(floor, |m, v| m.max(v.abs()));
    if a.iter().chain(b).any(|v| !v.is_finite()) {
        return f64::NAN;
    }
    if scale == 0.0 {
        return 0.0;
    }
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

/// Classify the runs of one scene.
pub fn classify(seed: u64, scene: Scene, units: Units, all_runs: Vec<RunRecord>) -> SceneReport {
    let runs: Vec<&RunRecord> = all_runs.iter().filter(|r| !matches!(r.outcome, Outcome::Skipped)).collect();
    let off_balance = runs.iter().any(|r| match &r.outcome {
        Outcome::Certified(c) => exceeds(c.balance.worst(), BALANCE_TOL),
        _ => false,
    });
    let slow = runs.iter().any(|r| r.seconds > SLOW_SECONDS);
    let certified: Vec<(&RunRecord, &Certified)> = runs
        .iter()
        .copied()
        .filter_map(|r| if let Outcome::Certified(c) = &r.outcome { Some((r, &**c)) } else { None })
        .collect();
    let mut deviation_wr = (0.0f64, 0.0f64);
    let (class, detail) = if runs.iter().any(|r| matches!(r.outcome, Outcome::Panic(_))) {
        let p = runs
            .iter()
            .find_map(|r| {
                if let Outcome::Panic(m) = &r.outcome {
                    Some((r.config.label(), m.clone()))
                } else {
                    None
                }
            })
            .expect("a panic");
        (Class::Panic, format!("{} panicked: {}", p.0, p.1))
    } else if certified.len() == runs.len() {
        let nonunique = certified.iter().any(|(_, c)| c.nonunique);
        let floors = field_floors(&scene);
        let (_, c0) = certified[0];
        let mut worst = String::new();
        let mut bad = false;
        for (r, c) in &certified[1..] {
            let dw = if nonunique { 0.0 } else { deviation(&c0.w, &c.w, floors.0) };
            let dr = deviation(&c0.r, &c.r, floors.1);
            if !bad && (exceeds(dw, FIELD_TOL) || exceeds(dr, FIELD_TOL)) {
                bad = true;
                worst = format!(
                    "{} vs {}: w differs by {dw:.2e}, r by {dr:.2e} (relative to their maxima; tolerance {FIELD_TOL:.0e})",
                    r.config.label(),
                    certified[0].0.config.label()
                );
            }
            deviation_wr.0 = if dw.is_nan() { f64::NAN } else { deviation_wr.0.max(dw) };
            deviation_wr.1 = if dr.is_nan() { f64::NAN } else { deviation_wr.1.max(dr) };
        }
        if bad {
            (Class::Disagree, worst)
        } else {
            (
                Class::Agree,
                format!(
                    "all certified; w within {:.1e}, r within {:.1e}{}",
                    deviation_wr.0,
                    deviation_wr.1,
                    if nonunique { " (non-unique displacements: r only)" } else { "" }
                ),
            )
        }
    } else if certified.is_empty() {
        let classes: Vec<bool> = runs
            .iter()
            .filter_map(|r| {
                if let Outcome::Failed { ill_posed, .. } = r.outcome {
                    Some(ill_posed)
                } else {
                    None
                }
            })
            .collect();
        let kinds = summarize_kinds(&all_runs);
        if classes.iter().all(|&c| c == classes[0]) {
            (Class::SameError, format!("all refused: {kinds}"))
        } else {
            (Class::Disagree, format!("different error classes: {kinds}"))
        }
    } else {
        (
            Class::Disagree,
            format!(
                "{} of {} runs certified; the others: {}",
                certified.len(),
                runs.len(),
                summarize_kinds(&all_runs)
            ),
        )
    };
    let kind = disagreement_kind(class, &runs, field_floors(&scene));
    SceneReport {
        seed,
        scene,
        units,
        runs: all_runs,
        class,
        kind,
        detail,
        deviation: deviation_wr,
        off_balance,
        slow,
    }
}

/// The kind of a disagreement: `fields` (all certified, fields differ), `units` (fields or
/// outcome differ only between the two unit systems), `bpp-unsolved` (the only difference is
/// that BPP ends unsolved where Lemke proves the LCP infeasible: BPP is guaranteed for
/// P-matrices only and cannot prove infeasibility), `outcome` (certified against refused) or
/// `error-class` (different refusals).
pub fn disagreement_kind(class: Class, runs: &[&RunRecord], floors: (f64, f64)) -> &'static str {
    if class != Class::Disagree {
        return "";
    }
    let sig = |r: &RunRecord| -> String {
        match &r.outcome {
            Outcome::Certified(_) => "certified".into(),
            Outcome::Failed { kind, .. } => kind.to_string(),
            _ => "other".into(),
        }
    };
    let all_certified = runs.iter().all(|r| matches!(r.outcome, Outcome::Certified(_)));
    // the same outcome per configuration within each unit system, different across them?
    let within_agree = |scaled: bool| {
        let v: Vec<String> = runs.iter().filter(|r| r.config.scaled == scaled).map(|r| sig(r)).collect();
        v.windows(2).all(|w| w[0] == w[1])
    };
    if !all_certified && within_agree(false) && within_agree(true) {
        return "units";
    }
    if all_certified {
        // fields: do the base runs agree among themselves?
        let base: Vec<&Certified> = runs
            .iter()
            .filter(|r| !r.config.scaled)
            .filter_map(|r| if let Outcome::Certified(c) = &r.outcome { Some(&**c) } else { None })
            .collect();
        let nonunique = base.iter().any(|c| c.nonunique);
        let base_agree = base.windows(2).all(|w| {
            deviation(&w[0].r, &w[1].r, floors.1) <= FIELD_TOL
                && (nonunique || deviation(&w[0].w, &w[1].w, floors.0) <= FIELD_TOL)
        });
        return if base_agree { "units" } else { "fields" };
    }
    let any_certified = runs.iter().any(|r| matches!(r.outcome, Outcome::Certified(_)));
    if any_certified {
        return "outcome";
    }
    let bpp_only = runs.iter().all(|r| {
        matches!(
            (&r.outcome, r.config.lcp),
            (Outcome::Failed { ill_posed: true, .. }, _)
                | (Outcome::Failed { kind: "unsolved", .. }, LcpChoice::Bpp)
        )
    });
    if bpp_only {
        "bpp-unsolved"
    } else {
        "error-class"
    }
}

pub(super) fn summarize_kinds(runs: &[RunRecord]) -> String {
    let mut parts: Vec<String> = Vec::new();
    for r in runs {
        if let Outcome::Failed { kind, .. } = &r.outcome {
            parts.push(format!("{} {kind}", r.config.label()));
        }
    }
    parts.join(", ")
}

/// Solve `scene` (first units) in every configuration and classify.
pub fn evaluate(seed: u64, scene: &Scene, units: Units, configs: &[Config]) -> SceneReport {
    let scaled = rescale(scene, units);
    let one = Units { length: 1.0, force: 1.0 };
    let mut runs: Vec<RunRecord> = Vec::with_capacity(configs.len());
    for &c in configs {
        let slow_twin = c.scaled
            && runs.iter().any(|r| r.config == Config { scaled: false, ..c } && r.seconds > SLOW_SECONDS);
        runs.push(if slow_twin {
            RunRecord { config: c, seconds: 0.0, outcome: Outcome::Skipped }
        } else if c.scaled {
            run_one(&scaled, c, units)
        } else {
            run_one(scene, c, one)
        });
    }
    classify(seed, scene.clone(), units, runs)
}
