//! One analysis end to end: scene → model → assembly → bilateral solve → (formulation → LCP →
//! certificate) → post-processing → [`RunResult`].
//!
//! The engine simulates only what the scene calls for: no foundation matrices without a
//! foundation, no LCP when the contact is bilateral or when the bilateral solution is already in
//! compression everywhere (then it *is* the tensionless solution: $\mathbf r \ge 0$,
//! $\mathbf g = 0$ satisfy eq. 24 exactly), and the smallest symmetric part of the plate.

use crate::assembly::System;
use crate::formulation::{self, bilateral, f1, f2, f3, Fields, Outcome};
use crate::lcp::{Settings, SolverKind};
use crate::model::Model;
use crate::post::Solved;
use crate::report::{CertificateOut, ModelInfo, RunResult, Seconds, SolveInfo, Summary};
use crate::scene::{Contact, FormulationChoice, FoundationModel, LcpChoice, Load, Scene, Theory};
use crate::sparse::{matrix_norm_inf, norm_inf};
use crate::Error;
use std::collections::BTreeMap;
use std::time::Instant;

/// Relative thresholds of the run-time certificate; a solution that fails any of them is
/// refused with [`Error::Certificate`] (see docs/method/verification.md).
pub const CERT_COMPLEMENTARITY: f64 = 1e-9;
/// Relative threshold of the signs: min reaction, min gap (relative to their scales).
pub const CERT_SIGN: f64 = 1e-9;
/// Relative threshold of equilibrium (normwise backward error, and the vertical balance).
pub const CERT_EQUILIBRIUM: f64 = 1e-10;

/// Everything a run computed, before reporting.
pub struct Analysis {
    /// the model (mesh, DOFs, symmetry)
    pub model: Model,
    /// the assembled system (K, R, A, T)
    pub system: System,
    /// the fields (recomputed on the contact set by one sparse solve)
    pub fields: Fields,
    /// the formulation used (None: no LCP)
    pub formulation: Option<u8>,
    /// why this formulation (or why no LCP)
    pub reason: String,
    /// the formulation's outcome (the LCP and its solution), when an LCP was solved
    pub outcome: Option<Outcome>,
    /// the engine's certificate, absolute (user units)
    pub certificate: CertificateOut,
    /// the engine's certificate, relative to the problem's scales
    pub relative: CertificateOut,
    /// upward force carried by the supports, full plate
    pub support_reaction: f64,
    /// time per stage
    pub seconds: Seconds,
}

/// Choose the formulation: an explicit choice, or auto.
fn choose(scene: &Scene, model: &Model) -> (u8, String) {
    match scene.solver.formulation {
        FormulationChoice::F1 => (1, "formulation 1 requested".into()),
        FormulationChoice::F2 => (2, "formulation 2 requested".into()),
        FormulationChoice::F3 => (3, "formulation 3 requested".into()),
        FormulationChoice::Auto => {
            if model.rigid_modes.is_empty() {
                (2, "auto: K is positive definite, so formulation 2 (P = A K⁻¹ Aᵀ + T, order n_c; the paper's most robust, §3.1)".into())
            } else {
                (3, format!(
                    "auto: the plate has {} rigid-body mode(s), so formulation 3 (condensation onto the contact nodes with the factor of the bilateral system already computed; order n_c, K never inverted)",
                    model.rigid_modes.len()
                ))
            }
        }
    }
}

/// LCP solver settings of a scene.
pub fn lcp_settings(scene: &Scene) -> Settings {
    Settings {
        solver: match scene.solver.lcp {
            LcpChoice::Auto => SolverKind::Auto,
            LcpChoice::Lemke => SolverKind::Lemke,
            LcpChoice::Bpp => SolverKind::Bpp,
        },
        ..Settings::default()
    }
}

/// Recompute the fields on the LCP's contact set with a fresh sparse factorization of the
/// physical system ([`formulation::active_set_solve`]); keep the LCP's own fields if the
/// recomputed ones violate a sign condition beyond round-off (a degenerate contact set).
fn polish(sys: &System, raw: &Fields) -> Fields {
    let r_max = norm_inf(&raw.r);
    let active: Vec<bool> = raw.r.iter().map(|&r| r > 0.0 && r > 1e-14 * r_max).collect();
    match formulation::active_set_solve(sys, &active) {
        Ok(p) => {
            let g_scale = norm_inf(&raw.g).max(f64::MIN_POSITIVE);
            let r_ok = p.r.iter().all(|&r| r >= -1e-12 * r_max);
            let g_ok = p.g.iter().all(|&g| g >= -1e-12 * g_scale);
            if r_ok && g_ok {
                Fields { r: p.r.iter().map(|&r| r.max(0.0)).collect(), ..p }
            } else {
                raw.clone()
            }
        }
        Err(_) => raw.clone(),
    }
}

/// Options of a run that are not part of the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// memory budget in bytes ([`crate::resources::default_budget`])
    pub memory_budget: u64,
}

impl Default for Options {
    fn default() -> Self {
        Options { memory_budget: crate::resources::default_budget() }
    }
}

/// Run the analysis of a scene (validated first) with default options.
pub fn analyse(scene: &Scene) -> Result<Analysis, Error> {
    analyse_with(scene, &Options::default())
}

/// Run the analysis of a scene (validated first).
pub fn analyse_with(scene: &Scene, options: &Options) -> Result<Analysis, Error> {
    scene.validate()?;
    let t0 = Instant::now();
    let model = Model::new(scene);
    let est = crate::resources::estimate_model(&model, scene.foundation.model == FoundationModel::HalfSpace);
    crate::resources::check(
        &format!(
            "assembling and factorizing {} DOFs and {} contact nodes",
            model.n_free,
            model.contact_nodes.len()
        ),
        est.assembly + est.factorization,
        options.memory_budget,
    )?;
    let system = System::assemble(&model, scene);
    let tensionless =
        scene.foundation.model != FoundationModel::None && scene.foundation.contact == Contact::Tensionless;
    if tensionless && !model.rigid_modes.is_empty() && system.total_load <= 0.0 {
        // (a zero resultant — couples only, or loads that cancel — is named as such: "net uplift"
        // would be a misleading explanation of it)
        let what = if system.total_load == 0.0 {
            "no net vertical force: the loads' vertical resultant is 0 (couples only, or loads that \
             cancel)"
                .to_string()
        } else {
            format!("net uplift: the loads' vertical resultant is {:.6e}", system.total_load)
        };
        return Err(Error::IllPosed(format!(
            "{what}, but it must push the plate onto the foundation: a tensionless foundation \
             cannot pull a plate that has no supports"
        )));
    }
    let assemble = t0.elapsed().as_secs_f64();
    let (bil, factor) = bilateral::solve(&model, &system)?;
    let r_scale = norm_inf(&bil.r);
    let mut lcp_secs = 0.0;
    let (fields, formulation, reason, outcome) = if !tensionless {
        let why = if scene.foundation.model == FoundationModel::None {
            "no foundation: one linear solve"
        } else {
            "bilateral contact: one linear solve"
        };
        (bil, None, why.to_string(), None)
    } else if bil.r.iter().all(|&r| r >= -1e-12 * r_scale) {
        let fields = Fields { r: bil.r.iter().map(|&r| r.max(0.0)).collect(), ..bil };
        (fields, None, "the bilateral solution is in compression everywhere, so it is the tensionless solution: LCP skipped".into(), None)
    } else {
        let mut settings = lcp_settings(scene);
        let (f, mut why) = choose(scene, &model);
        let nc = model.contact_nodes.len();
        let (order, extra) = match f {
            1 => (2 * model.n_free + nc, 0),
            2 => (nc + 2 * model.rigid_modes.len(), (model.n_free + nc) * nc.min(256)),
            _ => (nc, (model.n_free + nc) * nc.min(256)),
        };
        // `auto` tries BPP on large LCPs; BPP is guaranteed only for P-matrices, and the LCPs of
        // formulation 1 (the split u⁺, u⁻ with zero blocks) and of formulation 2 on a free plate
        // (bordered by the rigid modes) are not: there BPP can run thousands of iterations, each
        // a factorization, before the fallback. Use Lemke directly.
        if settings.solver == SolverKind::Auto
            && order > settings.auto_lemke_max_n
            && (f == 1 || (f == 2 && !model.rigid_modes.is_empty()))
        {
            settings.solver = SolverKind::Lemke;
            why.push_str(
                "; LCP solver auto: Lemke (this M is not a P-matrix, which block principal pivoting needs)",
            );
        }
        crate::resources::check(
            &format!("the dense LCP of formulation {f} (order {order})"),
            est.factorization + crate::resources::lcp_bytes(order, extra),
            options.memory_budget,
        )?;
        let out: Outcome = match f {
            1 => f1::solve(&system, &settings)?,
            2 => f2::solve(&model, &system, &settings)?,
            _ => f3::solve(&system, &factor, &bil, &settings)?,
        };
        lcp_secs = out.lcp_seconds;
        let fields = polish(&system, &out.fields);
        (fields, Some(f), why, Some(out))
    };
    let (certificate, relative, support_reaction) = certify(&model, &system, &fields, tensionless)?;
    let total = t0.elapsed().as_secs_f64();
    Ok(Analysis {
        model,
        system,
        fields,
        formulation,
        reason,
        outcome,
        certificate,
        relative,
        support_reaction,
        seconds: Seconds { assemble, lcp: lcp_secs, total },
    })
}

/// The physical certificate, checked against eqs. (23)–(24) directly whatever the formulation:
/// z = nodal pressure r, w = nodal gap ĝᵢ = gᵢ / ∫Hᵢ, and the equilibrium residual of eq. (23),
/// absolute (user units) and relative; plus the upward force carried by the supports.
///
/// * complementarity: max |rᵢ ĝᵢ|, relative to max r · g_s (tensionless), with the displacement
///   scale g_s = max(max |ĝ|, max |(A u)ᵢ| / ∫Hᵢ); or the bilateral constraint residual
///   max |ĝᵢ| relative to max |w| (bilateral);
/// * signs: min r relative to max r, min ĝ relative to g_s (tensionless only);
/// * equilibrium: the normwise backward error ‖K u + Aᵀ r − R‖∞ / (‖K‖∞‖u‖∞ + ‖A‖₁‖r‖∞ + ‖R‖∞),
///   and the vertical balance |load − foundation − supports| relative to |load| plus the
///   absolute values of the terms of the support sum plus its round-off floor
///   ‖K_all Φ‖₁‖u‖∞ (Φ the vertical translation), the larger of the two.
fn certify(
    model: &Model,
    sys: &System,
    f: &Fields,
    unilateral: bool,
) -> Result<(CertificateOut, CertificateOut, f64), Error> {
    let gap: Vec<f64> = f.g.iter().zip(&sys.weights).map(|(g, a)| g / a).collect();
    let r_max = norm_inf(&f.r);
    // Gaps are measured against the displacement scale of the problem — the larger of the
    // largest gap and the largest nodal plate deflection — never against the gaps alone: with
    // the plate in contact everywhere they are round-off, and round-off relative to itself is
    // O(1).
    let g_raw = norm_inf(&gap);
    let g_max = g_raw.max(sys.nodal_deflection_max(&f.u));
    let ku = sys.K.mul_vec(&f.u);
    let atr = sys.A.tmul_vec(&f.r);
    let res: Vec<f64> = (0..ku.len()).map(|i| ku[i] + atr[i] - sys.R[i]).collect();
    let eq = norm_inf(&res);
    let eq_scale = matrix_norm_inf(&sys.K) * norm_inf(&f.u)
        + norm_inf(&sys.A.tmul_vec(&vec![1.0; sys.A.nrows])).max(matrix_norm_inf(&sys.A)) * r_max
        + norm_inf(&sys.R);
    // support reactions from the constrained rows
    let kf = sys.K_fixed.mul_vec(&f.u);
    let afr = sys.A_fixed.tmul_vec(&f.r);
    let dpn = model.dofs_per_node;
    let wd = model.element.w_dof();
    let mut support = 0.0;
    // round-off scale of the support sum: the absolute values of every term summed
    let mut support_scale = 0.0;
    let mut row_abs = vec![0.0; model.n_fixed];
    for &(i, j, v) in &sys.K_fixed.entries {
        row_abs[i] += (v * f.u[j]).abs();
    }
    for &(i, j, v) in &sys.A_fixed.entries {
        row_abs[j] += (v * f.r[i]).abs();
    }
    for n in 0..model.nodes.len() {
        if let Some(i) = model.fixed_index[n * dpn + wd] {
            support -= kf[i] + afr[i] - sys.R_fixed[i];
            support_scale += row_abs[i] + sys.R_fixed[i].abs();
        }
    }
    // Round-off scale of the balance. In exact arithmetic load − foundation − supports = ΦᵀK u,
    // Φ the vertical translation of the whole plate, and K Φ = 0; in floating point ΦᵀK u is
    // the sum of the vertical rows of K u, whose round-off is ε Σ |K_ij u_j| over those rows
    // (componentwise backward error, as for the support sum). A free plate that settles far
    // more than it bends (a stiff plate on a soft half-space) makes this the dominant term.
    let mut phi_free = vec![false; model.n_free];
    for n in 0..model.nodes.len() {
        if let Some(i) = model.free_index[n * dpn + wd] {
            phi_free[i] = true;
        }
    }
    // (the supported rows' terms are in `support_scale` already)
    let ku_abs: f64 =
        sys.K.entries.iter().filter(|e| phi_free[e.0]).map(|&(_, j, v)| (v * f.u[j]).abs()).sum();
    let copies = model.mirror.copies();
    let reaction_total: f64 = f.r.iter().zip(&sys.weights).map(|(r, a)| r * a).sum::<f64>() * copies;
    let balance_scale = (sys.total_load.abs() + (support_scale + ku_abs) * copies).max(f64::MIN_POSITIVE);
    let balance = (sys.total_load - reaction_total - support * copies).abs() / balance_scale;
    let residual = eq / eq_scale.max(f64::MIN_POSITIVE);
    let equilibrium = residual.max(balance);
    let (abs, rel) = if unilateral {
        let compl = f.r.iter().zip(&gap).map(|(r, g)| (r * g).abs()).fold(0.0, f64::max);
        let min_z = f.r.iter().copied().fold(f64::INFINITY, f64::min).min(0.0);
        let min_w = gap.iter().copied().fold(f64::INFINITY, f64::min).min(0.0);
        (
            CertificateOut { complementarity: compl, min_w, min_z, equilibrium: eq },
            CertificateOut {
                complementarity: if r_max > 0.0 && g_max > 0.0 { compl / (r_max * g_max) } else { 0.0 },
                min_w: if g_max > 0.0 { min_w / g_max } else { 0.0 },
                min_z: if r_max > 0.0 { min_z / r_max } else { 0.0 },
                equilibrium,
            },
        )
    } else {
        let w_max = norm_inf(&f.u).max(f64::MIN_POSITIVE);
        (
            CertificateOut { complementarity: g_raw, min_w: 0.0, min_z: 0.0, equilibrium: eq },
            CertificateOut { complementarity: g_raw / w_max, min_w: 0.0, min_z: 0.0, equilibrium },
        )
    };
    if rel.complementarity > CERT_COMPLEMENTARITY
        || rel.min_w < -CERT_SIGN
        || rel.min_z < -CERT_SIGN
        || rel.equilibrium > CERT_EQUILIBRIUM
    {
        return Err(Error::Certificate(format!(
            "relative complementarity {:.2e} (limit {CERT_COMPLEMENTARITY:.0e}), min reaction {:.2e} and \
             min gap {:.2e} (limit −{CERT_SIGN:.0e}), equilibrium {:.2e} (limit {CERT_EQUILIBRIUM:.0e}; \
             residual ‖K u + Aᵀ r − R‖ {residual:.2e}, vertical balance {balance:.2e})",
            rel.complementarity, rel.min_z, rel.min_w, rel.equilibrium
        )));
    }
    Ok((abs, rel, support * copies))
}

/// Whether the nodes in contact (r > [`CERT_SIGN`] · max r) restrain the plate's rigid-body
/// modes Φ: the rows of A Φ at those nodes have full column rank. When they do not (a very flexible free plate
/// carried by one node, say), the reactions are unique but the plate may rotate about the
/// carrying nodes as long as the others stay lifted: the displacements are one of many
/// solutions, all certified.
pub fn contact_restrains_rigid_modes(model: &Model, sys: &System, r: &[f64]) -> bool {
    let m = model.rigid_modes.len();
    if m == 0 {
        return true;
    }
    let g: Vec<Vec<f64>> = model.rigid_modes.iter().map(|phi| sys.A.mul_vec(phi)).collect();
    // a pressure below the certificate's sign tolerance (relative to the largest) is zero
    let r_max = norm_inf(r);
    let active = |i: usize| r[i] > CERT_SIGN * r_max;
    // Gram matrix of the active rows, Jacobi-scaled; rank test by its smallest eigenvalue
    let mut gram = nalgebra::DMatrix::<f64>::zeros(m, m);
    for a in 0..m {
        for b in 0..m {
            gram[(a, b)] = (0..r.len()).filter(|&i| active(i)).map(|i| g[a][i] * g[b][i]).sum();
        }
    }
    let d: Vec<f64> = (0..m).map(|a| gram[(a, a)].sqrt()).collect();
    if d.contains(&0.0) {
        return false;
    }
    let scaled = nalgebra::DMatrix::<f64>::from_fn(m, m, |a, b| gram[(a, b)] / (d[a] * d[b]));
    let ev = scaled.symmetric_eigenvalues();
    ev.iter().copied().fold(f64::INFINITY, f64::min) > 1e-10 * m as f64
}

fn warnings(a: &Analysis) -> Vec<String> {
    let mut w = Vec::new();
    if a.formulation.is_some() && !contact_restrains_rigid_modes(&a.model, &a.system, &a.fields.r) {
        let r_max = norm_inf(&a.fields.r);
        let n = a.fields.r.iter().filter(|&&r| r > CERT_SIGN * r_max).count();
        w.push(format!(
            "the {n} contact node(s) carrying the load do not restrain the plate's rigid-body motion: \
             the reactions are unique, but the plate may tilt about them (the displacements are \
             one of many certified solutions); a finer mesh or a softer foundation resolves the \
             contact zone"
        ));
    }
    w
}

/// Post-process an analysis into the result of SCENES.md.
pub fn report(scene: &Scene, a: &Analysis) -> RunResult {
    let s = Solved::for_scene(scene, &a.model, &a.system, &a.fields);
    let grid = s.vertex_grid(scene.plate.lx, scene.plate.ly, scene.mesh.nx, scene.mesh.ny);
    let probes: BTreeMap<_, _> = scene.probes.iter().map(|p| (p.name.clone(), s.at(p.x, p.y))).collect();
    let profiles: BTreeMap<_, _> =
        scene.profiles.iter().map(|p| (p.name.clone(), s.profile(p.from, p.to, p.points))).collect();
    let copies = a.model.mirror.copies();
    let total_reaction: f64 =
        a.fields.r.iter().zip(&a.system.weights).map(|(r, w)| r * w).sum::<f64>() * copies;
    let max_w = grid.w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min_w = grid.w.iter().copied().fold(f64::INFINITY, f64::min);
    let (contact_area, contact_fraction, contact_boundary) = if a.model.contact_nodes.is_empty() {
        (0.0, 0.0, Vec::new())
    } else {
        crate::report::contact_summary(&grid)
    };
    let (tension_area, tension_fraction) = crate::report::tension_summary(&grid);
    let min_reaction = a.fields.r.iter().copied().fold(f64::INFINITY, f64::min);
    let min_reaction = match (a.fields.r.is_empty(), scene.foundation.contact) {
        (true, _) => 0.0,
        // (within the certificate's tolerance of zero: reported as zero)
        (false, Contact::Tensionless) => min_reaction.max(0.0),
        (false, Contact::Bilateral) => min_reaction,
    };
    let max_reaction = a.fields.r.iter().copied().fold(0.0, f64::max);
    let mut effects = vec!["plate bending".to_string()];
    if scene.plate.theory == Theory::Mindlin {
        effects.push("transverse shear".into());
    }
    match scene.foundation.model {
        FoundationModel::Winkler => effects.push("winkler foundation".into()),
        FoundationModel::HalfSpace => effects.push("elastic half-space foundation".into()),
        FoundationModel::None => {}
    }
    if !scene.supports.is_empty() {
        effects.push("supports".into());
    }
    if a.formulation.is_some() {
        effects.push("unilateral contact".into());
    }
    let (lcp_name, order, pivots) = match &a.outcome {
        Some(o) => (
            o.solution.as_ref().map_or("none".to_string(), |s| s.solver.as_str().to_string()),
            o.lcp.as_ref().map_or(0, |l| l.q.len()),
            o.solution.as_ref().map_or(0, |s| s.pivots),
        ),
        None => ("none".to_string(), 0, 0),
    };
    let load_points = scene
        .loads
        .iter()
        .filter_map(|l| if let Load::Point { x, y, .. } = l { Some([*x, *y]) } else { None })
        .collect();
    RunResult {
        schema: 1,
        title: scene.title.clone(),
        model: ModelInfo {
            theory: format!("{:?}", scene.plate.theory).to_lowercase(),
            foundation: match scene.foundation.model {
                FoundationModel::Winkler => "winkler",
                FoundationModel::HalfSpace => "half-space",
                FoundationModel::None => "none",
            }
            .into(),
            contact: format!("{:?}", scene.foundation.contact).to_lowercase(),
            symmetry: a.model.mirror.name().into(),
            elements: a.model.elements.len(),
            nodes: a.model.nodes.len(),
            dofs: a.model.n_free,
            contact_nodes: a.model.contact_nodes.len(),
            effects,
            half_space: (scene.foundation.model == FoundationModel::HalfSpace).then(|| {
                crate::foundation::half_space::info(
                    scene.foundation.young,
                    scene.foundation.poisson,
                    (scene.plate.lx, scene.plate.ly),
                    a.model.material.flexural_rigidity(),
                    a.system.total_load,
                    &a.system.T,
                    &a.system.weights,
                    a.model.mirror.copies(),
                )
            }),
        },
        solve: SolveInfo {
            formulation: a.formulation,
            lcp: lcp_name,
            lcp_order: order,
            pivots,
            certificate: a.certificate,
            seconds: a.seconds.clone(),
            reason: a.reason.clone(),
            certificate_relative: a.relative,
            warnings: warnings(a),
        },
        summary: Summary {
            max_deflection: max_w,
            min_deflection: min_w,
            max_reaction,
            total_load: a.system.total_load,
            total_reaction,
            contact_area,
            contact_fraction,
            contact_boundary,
            support_reaction: a.support_reaction,
            min_reaction,
            tension_area,
            tension_fraction,
        },
        probes,
        profiles,
        grid,
        plate: (scene.plate.lx, scene.plate.ly),
        load_points,
    }
}

/// Analyse and report, with default options.
pub fn run(scene: &Scene) -> Result<RunResult, Error> {
    run_with(scene, &Options::default())
}

/// Analyse and report.
pub fn run_with(scene: &Scene, options: &Options) -> Result<RunResult, Error> {
    let a = analyse_with(scene, options)?;
    Ok(report(scene, &a))
}
