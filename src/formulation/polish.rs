//! The active-set solve ("polish"): given the contact set $C$ that an LCP identified, the
//! tensionless problem of eqs. (23)–(24) is the linear system
//!
//! $$ K\mathbf u + A_C^\top\mathbf r_C = R,\qquad A_C\mathbf u - T_{CC}\mathbf r_C = 0,\qquad
//!    \mathbf r_{\bar C} = 0, $$
//!
//! the bilateral saddle-point system restricted to the contact nodes in $C$, solved with the
//! rigid modes split off ([`super::rigid_split`]) and iterative refinement: it recomputes the
//! fields to round-off, independently of the condensation that built the LCP.

use super::condensed::Linear;
use super::{rigid_split, Fields};
use crate::assembly::System;
use crate::model::Model;
use crate::sparse::norm_inf;
use crate::Error;

/// A pressure at most this fraction of the largest counts as zero when the contact set is read
/// off an LCP's reactions (≈ 45 ε: the pivoting solvers leave round-off of that relative size
/// at nodes out of contact). Relative to max r, so unit-free; fixed rather than scaled with the
/// order because the choice is checked twice downstream: the recomputed fields must pass the
/// sign test below, and the certificate ([`crate::certificate`]) judges whatever is kept.
pub const ACTIVE_REL: f64 = 1e-14;

/// A recomputed pressure or gap below −`SIGN_REL` times its field's largest magnitude is a sign
/// violation (a degenerate contact set): then the LCP's own fields are kept. (The engine skips
/// the LCP by the same rule when the bilateral reactions are all ≥ −`SIGN_REL` · max |r|.) Unit-free and
/// fixed for the same reason as [`ACTIVE_REL`]; stricter than the certificate's
/// [`crate::certificate::CERT_SIGN`] (1e-9), so that polishing never trades a certified answer
/// for a worse one.
pub const SIGN_REL: f64 = 1e-12;

/// Solve the tensionless problem on the contact set `active`; also returns how many rigid
/// modes the set restrains ([`rigid_split::SplitFactor::rigid_rank`]).
pub fn active_set_solve(model: &Model, sys: &System, active: &[bool]) -> Result<(Fields, usize), Error> {
    let f = rigid_split::SplitFactor::new(model, sys, active)?;
    Ok((f.fields(sys), f.rigid_rank()))
}

/// Recompute the fields on the LCP's contact set (r > [`ACTIVE_REL`] · max r) with a fresh
/// factorization of the physical system ([`active_set_solve`]); keep the LCP's own fields if
/// the recomputed ones violate a sign condition beyond round-off ([`SIGN_REL`]). Also returns
/// the number of rigid modes the contact set restrains (None: no rigid modes, or the solve
/// failed).
pub fn polish(model: &Model, sys: &System, linear: &Linear, raw: &Fields) -> (Fields, Option<usize>) {
    let r_max = norm_inf(&raw.r);
    let active: Vec<bool> = raw.r.iter().map(|&r| r > 0.0 && r > ACTIVE_REL * r_max).collect();
    match linear.active_set_solve(model, sys, &active) {
        Ok((p, rank)) => {
            let rank = (!model.rigid_modes.is_empty()).then_some(rank);
            let g_scale = norm_inf(&raw.g).max(f64::MIN_POSITIVE);
            let r_ok = p.r.iter().all(|&r| r >= -SIGN_REL * r_max);
            let g_ok = p.g.iter().all(|&g| g >= -SIGN_REL * g_scale);
            if r_ok && g_ok {
                (Fields { r: p.r.iter().map(|&r| r.max(0.0)).collect(), ..p }, rank)
            } else {
                (raw.clone(), rank)
            }
        }
        Err(_) => (raw.clone(), None),
    }
}
