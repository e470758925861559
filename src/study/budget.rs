//! The refusal policy of a study: which (mesh, formulation, solver) runs are not attempted.
//!
//! * Formulation 1 builds a dense LCP of order n_dof + n_c; above
//!   [`crate::formulation::f1::MAX_ORDER`] it is refused outright.
//! * Otherwise a combination is skipped on a mesh where its predicted time exceeds
//!   [`StudyOptions::time_limit_seconds`]: with ρ the ratio of LCP orders (this mesh's over
//!   the previous solved mesh's), t_lcp and t the previous run's LCP and total seconds,
//!   t̂ = t_lcp · ρ⁴ + (t − t_lcp) · ρ² (module docs of [`super`], `time_limit_seconds`).

use super::*;

/// The LCP order a formulation choice would build on a model (auto: the one it picks).
pub(super) fn predicted_order(model: &Model, f: FormulationChoice) -> usize {
    Formulation::from_choice(f)
        .unwrap_or_else(|| Formulation::auto(model))
        .order(model, model.contact_nodes.len())
}

/// What the previous solved mesh of one combination cost: its LCP order, total and LCP seconds.
#[derive(Debug, Clone, Copy)]
pub(super) struct LastRun {
    pub(super) order: usize,
    pub(super) total: f64,
    pub(super) lcp: f64,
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
    let LastRun { order: o, total: t, lcp } = last?;
    let ratio = want as f64 / o.max(1) as f64;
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
