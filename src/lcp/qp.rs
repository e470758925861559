//! An independent cross-check: for symmetric positive semidefinite $M$ the LCP is the KKT system
//! of the convex quadratic program
//!
//! $$ \min_z\ \tfrac12 z^\top M z + q^\top z \quad \text{s.t.}\quad z \ge 0 $$
//!
//! (multiplier of $z \ge 0$: $w = M z + q$). It is handed to the interior-point solver clarabel
//! as $\min \tfrac12 x^\top P x + q^\top x$, $A x + s = b$, $s \in \mathbb{R}^n_+$ with $P$ the
//! upper triangle of $M$, $A = -I$, $b = 0$, at tight tolerances (`tol_gap_abs = tol_gap_rel =
//! tol_feas = 1e-12`; at clarabel's defaults complementarity reaches only $10^{-7}\dots10^{-5}$),
//! retried once at `1e-10` when clarabel stalls at `1e-12` (`InsufficientProgress`, about 0.2 % of
//! small random SPD problems).
//! clarabel's tolerances are absolute as well as relative, so the QP is first put in the
//! equilibrated units of [`super::scaling`] (symmetric Ruiz, $\tilde M = D M D$, $\tilde q =
//! \sigma D q$ with $\lVert\tilde q\rVert_\infty \approx 1$; skipped when
//! `Settings::equilibrate` is off): without it a problem with $\lVert q\rVert_\infty = 7\cdot10^{-4}$
//! stopped on the absolute gap $10^{-12}$ with $z$ off by $10^{-6}$ of its scale.
//! The result is `z = D z̃ / σ = x`, `w = q + M z` in the caller's units, certified like every other solver; clarabel's
//! `Solved`/`AlmostSolved`/`InsufficientProgress` (the last iterate is often accurate at these
//! tolerances) is `Solved` if the certificate passes and [`Status::Inaccurate`] if not. A dual-infeasible
//! QP (unbounded below) means, for PSD $M$, that the LCP has no feasible point:
//! [`Status::Infeasible`].
//!
//! Only symmetric `M` is accepted (`Err(Settings)` otherwise): for non-symmetric $M$ the QP's
//! KKT system is a different LCP. Positive semidefiniteness is not checked; clarabel reports
//! trouble on an indefinite $P$ as a status.

use super::scaling::Scaling;
use super::{Info, Lcp, LcpError, Settings, Solution, SolverKind, Status};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus};

/// Solves the LCP as a QP with clarabel.
pub(crate) fn solve(lcp: &Lcp, settings: &Settings) -> Result<Solution, LcpError> {
    let n = lcp.n();
    let mmax = (0..n)
        .flat_map(|j| (0..n).map(move |i| (i, j)))
        .fold(0.0_f64, |a, (i, j)| a.max(lcp.m[(i, j)].abs()));
    for j in 0..n {
        for i in 0..j {
            if (lcp.m[(i, j)] - lcp.m[(j, i)]).abs() > 1e-12 * mmax {
                return Err(LcpError::Settings(format!(
                    "the clarabel (QP) solver needs a symmetric M; M[{i}][{j}] = {} but \
                     M[{j}][{i}] = {}",
                    lcp.m[(i, j)],
                    lcp.m[(j, i)]
                )));
            }
        }
    }
    if n == 0 {
        return Ok(Solution::certified(
            lcp,
            settings,
            Status::Solved,
            Status::Inaccurate,
            vec![],
            vec![],
            SolverKind::Clarabel,
            0,
            Info::default(),
        ));
    }
    // the symmetric part (M is symmetric to 1e-12 relative), in equilibrated units
    let msym = faer::Mat::from_fn(n, n, |i, j| 0.5 * (lcp.m[(i, j)] + lcp.m[(j, i)]));
    let scaling =
        if settings.equilibrate { Scaling::equilibrate(&msym, &lcp.q) } else { Scaling::identity(n) };
    let mt = scaling.scale_matrix(&msym);
    let qt = scaling.scale_q(&lcp.q);
    // P: upper triangle, column by column
    let mut colptr = vec![0usize];
    let mut rowval = Vec::new();
    let mut nzval = Vec::new();
    for j in 0..n {
        for i in 0..=j {
            let v = mt[(i, j)];
            if v != 0.0 {
                rowval.push(i);
                nzval.push(v);
            }
        }
        colptr.push(rowval.len());
    }
    let p = CscMatrix::new(n, n, colptr, rowval, nzval);
    let a = CscMatrix::new(n, n, (0..=n).collect(), (0..n).collect(), vec![-1.0; n]);
    let b = vec![0.0; n];
    let max_iter = settings.max_pivots.map(|c| c.min(u32::MAX as usize) as u32).unwrap_or(500);
    // tight tolerances first; clarabel occasionally stalls there (InsufficientProgress, ~0.2 % of
    // small random SPD problems), and then one retry at 1e-10 (never observed to stall) is made
    let mut iterations = 0usize;
    let mut attempt = |tol: f64| -> Result<(SolverStatus, Vec<f64>), LcpError> {
        let cs = DefaultSettingsBuilder::default()
            .verbose(false)
            .max_iter(max_iter)
            .tol_gap_abs(tol)
            .tol_gap_rel(tol)
            .tol_feas(tol)
            .build()
            .map_err(|e| LcpError::Settings(format!("clarabel settings: {e}")))?;
        let mut solver = DefaultSolver::new(&p, &qt, &a, &b, &[NonnegativeConeT(n)], cs)
            .map_err(|e| LcpError::Settings(format!("clarabel rejected the problem: {e}")))?;
        solver.solve();
        iterations += solver.solution.iterations as usize;
        Ok((solver.solution.status, solver.solution.x.clone()))
    };
    let (mut cstatus, mut zt) = attempt(1e-12)?;
    let mut retried = "";
    if matches!(cstatus, SolverStatus::InsufficientProgress | SolverStatus::NumericalError) {
        (cstatus, zt) = attempt(1e-10)?;
        retried = " (retried at 1e-10 after stalling at 1e-12)";
    }
    let z = scaling.unscale_z(&zt);
    let (claimed, on_fail) = match cstatus {
        SolverStatus::Solved | SolverStatus::AlmostSolved | SolverStatus::InsufficientProgress => {
            (Status::Solved, Status::Inaccurate)
        }
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
            (Status::Infeasible, Status::Infeasible)
        }
        SolverStatus::MaxIterations | SolverStatus::MaxTime => (Status::MaxPivots, Status::MaxPivots),
        _ => (Status::NumericalBreakdown, Status::NumericalBreakdown),
    };
    let w = lcp.w_of(&z);
    let diagnosis = match claimed {
        Status::Infeasible => format!(
            "clarabel: {cstatus:?} after {iterations} iterations{retried} — the QP is unbounded \
             below, so (for PSD M) the LCP has no feasible point"
        ),
        _ => format!("clarabel: {cstatus:?} after {iterations} iterations{retried}; w = q + M z"),
    };
    Ok(Solution::certified(
        lcp,
        settings,
        claimed,
        on_fail,
        z,
        w,
        SolverKind::Clarabel,
        iterations,
        Info { diagnosis, ..Info::default() },
    ))
}
