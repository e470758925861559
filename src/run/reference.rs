//! The reference route's LCP: the formulation the plan chose, by the scene's LCP solver, and
//! when that fails — a solver status other than solved, a Lemke ray (not a proof here: the
//! existence test passed), or a refused certificate — the other pivoting solver, then the other
//! formulations, each attempt logged. The dense LCP is admitted by the memory guard when it is
//! built (the plan admitted the assembly and factorizations only).

use super::{lcp_settings, short, Options};
use crate::assembly::System;
use crate::formulation::condensed::Linear;
use crate::formulation::{self, Fields, Formulation, Outcome};
use crate::lcp::{Settings, SolverKind};
use crate::model::Model;
use crate::report::Seconds;
use crate::scene::Scene;
use crate::Error;
use std::time::Instant;

/// What the fallback chain produced.
pub(super) struct LcpSolved {
    pub(super) fields: Fields,
    pub(super) formulation: Formulation,
    pub(super) outcome: Outcome,
    pub(super) rigid_rank: Option<usize>,
    /// the certificate that accepted `fields`
    pub(super) certificate: crate::certificate::Certified,
    /// the attempts, in order ("formulation 2 + lemke: numerical_breakdown → formulation 3 + lemke: solved")
    pub(super) log: String,
}

/// Solve the LCP with the chosen formulation and the scene's LCP solver; when that fails — a
/// solver status other than solved, a Lemke ray (not a proof here: the existence test passed),
/// or a refused certificate — hand over to the other pivoting solver, then to the other
/// formulations, and say so. Returns the first certified answer, or an error that lists every
/// attempt.
#[allow(clippy::too_many_arguments)]
pub(super) fn solve_with_fallback(
    scene: &Scene,
    options: &Options,
    model: &Model,
    system: &System,
    bil: &Fields,
    factor: &Linear,
    first: Formulation,
    est: &crate::resources::Estimate,
    seconds: &mut Seconds,
) -> Result<LcpSolved, Error> {
    let nc = system.weights.len();
    let base = lcp_settings(scene);
    let mut formulations = vec![first];
    formulations
        .extend([Formulation::F3, Formulation::F2, Formulation::F1].into_iter().filter(|&f| f != first));
    let mut log: Vec<String> = Vec::new();
    let mut certificate_failed = false;
    for (k, &f) in formulations.iter().enumerate() {
        let order = f.order(model, nc);
        // Lemke's holding: every solver chain below can end in Lemke
        let need = est.factorization + crate::resources::lemke_bytes(order, f.build_workspace(model, nc));
        if k == 0 {
            crate::resources::check(
                &format!("the dense LCP of {f} (order {order})"),
                need,
                options.memory_budget,
            )?;
        } else if crate::resources::check("", need, options.memory_budget).is_err()
            || (f == Formulation::F1 && order > F1_FALLBACK_MAX_ORDER)
        {
            log.push(format!("{f} skipped (order {order})"));
            continue;
        }
        // `auto` tries BPP on large LCPs; BPP is guaranteed only for P-matrices, and the LCPs of
        // formulation 1 (the split u⁺, u⁻ with zero blocks) and of formulation 2 on a free plate
        // (bordered by the rigid modes) are not: there use Lemke directly.
        let not_p = !f.matrix_class(model).block_pivoting_applies();
        let mut solvers = vec![base.solver];
        let mut note = "";
        match base.solver {
            SolverKind::Auto if not_p && order > base.auto_lemke_max_n => {
                solvers = vec![SolverKind::Lemke];
                note = "LCP solver auto: Lemke (this M is not a P-matrix, which block principal pivoting needs); ";
            }
            SolverKind::Auto => {}
            SolverKind::Lemke if !not_p => solvers.push(SolverKind::Bpp),
            SolverKind::Lemke => {}
            _ => solvers.push(SolverKind::Lemke),
        }
        for solver in solvers {
            let settings = Settings { solver, ..base.clone() };
            let tag = format!("{f} + {solver}");
            let ts = Instant::now();
            let out = f.solve(model, system, factor, bil, &settings);
            // a formulation that failed inside its build or solve: its whole time is attributed
            // to the build (the LCP time is known only for a returned outcome)
            match &out {
                Ok(o) => {
                    seconds.condense += (ts.elapsed().as_secs_f64() - o.lcp_seconds).max(0.0);
                    seconds.lcp += o.lcp_seconds;
                }
                Err(_) => seconds.condense += ts.elapsed().as_secs_f64(),
            }
            let out = match out {
                Ok(o) => o,
                // a formulation refused before any work (size limit, unsupported case): that is
                // the answer to an explicit request; a fallback just skips it
                Err(e @ (Error::Resource(_) | Error::Unsupported(_) | Error::Scene(_))) if k == 0 => {
                    return Err(e)
                }
                Err(e) => {
                    log.push(format!("{tag}: {}", short(&e)));
                    continue;
                }
            };
            let tp = Instant::now();
            let (fields, rank) = formulation::polish(model, system, factor, &out.fields);
            let tc = Instant::now();
            seconds.polish += (tc - tp).as_secs_f64();
            let certified = crate::certificate::certify(model, system, &fields, true);
            seconds.certificate += tc.elapsed().as_secs_f64();
            match certified {
                Ok(certificate) => {
                    let used = out.solution.as_ref().map_or(solver.as_str(), |s| s.solver.as_str());
                    log.push(format!("{tag}: solved by {used}"));
                    let log = if log.len() == 1 {
                        note.trim_end_matches("; ").to_string()
                    } else {
                        format!("fallback: {}", log.join(" → "))
                    };
                    return Ok(LcpSolved {
                        fields,
                        formulation: f,
                        outcome: out,
                        rigid_rank: rank,
                        certificate,
                        log,
                    });
                }
                Err(e) => {
                    certificate_failed = true;
                    log.push(format!("{tag}: {}", short(&e)));
                }
            }
        }
    }
    let msg = format!("no formulation and LCP solver gave a certified answer: {}", log.join(" → "));
    Err(if certificate_failed { Error::Certificate(msg) } else { Error::Unsolved(msg) })
}

/// Formulation 1 is a fallback only up to this LCP order (its dense Lemke costs ≈ 1e-9 n³ s).
const F1_FALLBACK_MAX_ORDER: usize = 2000;
