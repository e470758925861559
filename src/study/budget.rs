//! The refusal policy of a study: which (mesh, formulation, solver) runs are not attempted.
//!
//! * Formulation 1 builds a dense LCP of order n_dof + n_c; above
//!   [`crate::formulation::f1::MAX_ORDER`] it is refused outright.
//! * Otherwise a combination is skipped on a mesh where its predicted time exceeds
//!   [`StudyOptions::time_limit_seconds`]: with ρ the ratio of LCP orders (this mesh's over
//!   the previous solved mesh's), t_lcp and t the previous run's LCP and total seconds,
//!   t̂ = t_lcp · ρ⁴ + (t − t_lcp) · ρ² for the dense paths (module docs of [`super`],
//!   `time_limit_seconds`), and t̂ = t · ρ^1.5 when the previous run took a scalable path (the
//!   sparse active set answered, or the matrix-free half-space solver) or this one will (the
//!   scene's choices send it to the active set, `formulation::active_set::choose`): a sparse Cholesky of a
//!   2-D mesh with N unknowns costs O(N^1.5) under nested dissection, an FFT-preconditioned CG
//!   less, and n_c grows like N.

use super::*;

/// The LCP order a formulation choice would build on a model (auto: the one it picks).
pub(super) fn predicted_order(model: &Model, f: FormulationChoice) -> usize {
    Formulation::from_choice(f)
        .unwrap_or_else(|| Formulation::auto(model))
        .order(model, model.contact_nodes.len())
}

/// What the previous solved mesh of one combination cost: its LCP order, total and LCP seconds,
/// and whether it took a scalable path ([`scalable`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct LastRun {
    pub(super) order: usize,
    pub(super) total: f64,
    pub(super) lcp: f64,
    pub(super) scalable: bool,
}

/// Whether an analysis was answered without a dense contact matrix: by the sparse active set
/// ([`crate::formulation::active_set`]) or the matrix-free half-space solver
/// ([`crate::formulation::matrix_free`]).
pub(super) fn scalable(a: &Analysis) -> bool {
    a.matrix_free.is_some()
        || a.active_set.as_ref().is_some_and(|i| i.status == crate::formulation::active_set::Status::Solved)
}

/// Why a run of formulation `f` with LCP order `want` is not attempted (`None`: attempt it).
pub(super) fn refusal(
    f: FormulationChoice,
    want: usize,
    last: Option<LastRun>,
    time_limit: f64,
) -> Option<String> {
    if f == FormulationChoice::F1 && want > f1::MAX_ORDER {
        return Some(format!(
            "refused: formulation 1 would be a dense LCP of order {want} (limit {}, f1::MAX_ORDER)",
            f1::MAX_ORDER
        ));
    }
    let LastRun { order: o, total: t, lcp, scalable } = last?;
    let ratio = want as f64 / o.max(1) as f64;
    if scalable {
        let predicted = t * ratio.powf(1.5);
        return (predicted > time_limit).then(|| {
            format!(
                "skipped: predicted {predicted:.0} s (the previous mesh's {t:.2} s on a scalable path × \
                 (order {want} / {o})^1.5) > the {time_limit} s limit"
            )
        });
    }
    let predicted = lcp * ratio.powi(4) + (t - lcp).max(0.0) * ratio.powi(2);
    (predicted > time_limit).then(|| {
        format!(
            "skipped: predicted {predicted:.0} s (the previous mesh's LCP {lcp:.2} s × (order {want} / {o})⁴ \
             + the rest {:.2} s × (order ratio)²) > the {} s limit",
            (t - lcp).max(0.0),
            time_limit
        )
    })
}

/// The explanation added to a failed block-pivoting run of formulation 2 whose matrix is not a
/// P-matrix (`None` for every other failure).
pub(super) fn expected_failure(model: &Model, f: FormulationChoice, solver: LcpChoice) -> Option<String> {
    (solver == LcpChoice::Bpp
        && Formulation::from_choice(f) == Some(Formulation::F2)
        && !Formulation::F2.matrix_class(model).block_pivoting_applies())
    .then(|| {
        format!(
            " (expected: formulation 2 of a plate with {} rigid-body mode(s) borders P with \
             their columns, a zero diagonal block, so its M is not a P-matrix, which block \
             principal pivoting needs; Lemke processes it)",
            model.rigid_modes.len()
        )
    })
}
