//! Brute force: every complementary basis $\alpha \subseteq \{0,\dots,n-1\}$ ($z_\alpha$ basic),
//! $2^n$ of them, for $n \le$ [`MAX_N`].
//!
//! Each basis gives the point $M_{\alpha\alpha} z_\alpha = -q_\alpha$, $z_{\bar\alpha} = 0$,
//! $w = q + M z$, $w_\alpha = 0$ (`principal::point`, with refinement); it is a solution when its
//! [`super::Certificate`] passes the acceptance test. Points reached from several (degenerate)
//! bases are reported once, with the number of bases that give them.
//!
//! Bases whose principal block is numerically singular are skipped (their "point" is not
//! trusted, even when its certificate passes: an inconsistent singular system yields a huge `z`
//! whose residual is small relative to `‖M‖‖z‖`). Every solution at which the principal block of
//! its support can be chosen nonsingular is found.
//! When some principal block is singular (rank-deficient $M$), solutions may exist that no
//! nonsingular basis reaches; "no solution found" is therefore a proof of infeasibility
//! ([`Status::Infeasible`]) only when every block was nonsingular, and
//! [`Status::NumericalBreakdown`] otherwise. This is a test oracle, not a production solver.

use super::certificate::certify_with;
use super::principal;
use super::Status;
use super::{Basic, Certificate, Info, Lcp, LcpError, Scaling, Settings, Solution, SolverKind};
use crate::sparse::norm_inf;

/// Largest order accepted ($2^{12} = 4096$ bases).
pub const MAX_N: usize = 12;

/// One solution found by enumeration.
#[derive(Debug, Clone, PartialEq)]
pub struct Enumerated {
    /// the first complementary basis (in enumeration order) that gives it
    pub basis: Vec<Basic>,
    /// how many complementary bases give this point (more than one when degenerate)
    pub bases: usize,
    /// `z`
    pub z: Vec<f64>,
    /// `w`
    pub w: Vec<f64>,
    /// its certificate
    pub certificate: Certificate,
}

/// All solutions found, and how many principal blocks were singular.
#[derive(Debug, Clone, PartialEq)]
pub struct Enumeration {
    /// distinct solutions, in enumeration order (bit `i` of the basis index set ⇔ `z_i` basic)
    pub solutions: Vec<Enumerated>,
    /// bases whose principal block was numerically singular (skipped: such a point is not
    /// trusted)
    pub singular: usize,
}

/// Enumerates all `2ⁿ` complementary bases; a point is a solution when its certificate's
/// relative error is `≤ tol`.
pub fn enumerate(lcp: &Lcp, tol: f64) -> Result<Enumeration, LcpError> {
    lcp.check()?;
    let n = lcp.n();
    if n > MAX_N {
        return Err(LcpError::Settings(format!("enumeration is limited to n ≤ {MAX_N} (n = {n})")));
    }
    let scaling = Scaling::equilibrate(&lcp.m, &lcp.q);
    let mt = scaling.view(&lcp.m);
    let qt = scaling.scale_q(&lcp.q);
    let symmetric = lcp.is_symmetric();
    let nq = norm_inf(&qt);
    let nm = mt.norm_inf();
    let mut solutions: Vec<Enumerated> = Vec::new();
    let mut singular = 0;
    for mask in 0u32..(1u32 << n) {
        let basis: Vec<Basic> =
            (0..n).map(|i| if mask >> i & 1 == 1 { Basic::Z } else { Basic::W }).collect();
        let p = principal::point(lcp, mt, &qt, &scaling, &basis, symmetric);
        if p.singular() {
            singular += 1;
            continue;
        }
        let c = certify_with(lcp, &p.z, &p.w, Some(&scaling));
        if !c.accepts(tol) {
            continue;
        }
        // the same point: equal to `tol` in equilibrated units, against the certificate's
        // scales s_z = max(‖z̃‖, ‖q̃‖/‖M̃‖), s_w = max(‖q̃‖, ‖M̃‖ ‖z̃‖)
        let tilde = |z: &[f64], w: &[f64]| -> (Vec<f64>, Vec<f64>) {
            let zt = (0..n).map(|i| scaling.q_scale * z[i] / scaling.col[i]);
            let wt = (0..n).map(|i| scaling.q_scale * w[i] * scaling.row[i]);
            (zt.collect(), wt.collect())
        };
        let (zp, wp) = tilde(&p.z, &p.w);
        let same = |s: &Enumerated| {
            let (zs, ws) = tilde(&s.z, &s.w);
            let nz = norm_inf(&zp).max(norm_inf(&zs));
            let sz = nz.max(nq / nm.max(f64::MIN_POSITIVE));
            let sw = nq.max(nm * nz);
            (0..n).all(|i| (zp[i] - zs[i]).abs() <= tol * sz && (wp[i] - ws[i]).abs() <= tol * sw)
        };
        match solutions.iter_mut().find(|s| same(s)) {
            Some(s) => s.bases += 1,
            None => solutions.push(Enumerated { basis, bases: 1, z: p.z, w: p.w, certificate: c }),
        }
    }
    Ok(Enumeration { solutions, singular })
}

/// The `Enumerate` solver: the first solution found, or a status.
pub(crate) fn solve(lcp: &Lcp, settings: &Settings) -> Result<Solution, LcpError> {
    let n = lcp.n();
    let e = enumerate(lcp, settings.tol_accept)?;
    let bases = 1usize << n;
    let count = e.solutions.len();
    match e.solutions.into_iter().next() {
        Some(s) => Ok(Solution::certified(
            lcp,
            settings,
            Status::Solved,
            Status::NumericalBreakdown,
            s.z,
            s.w,
            SolverKind::Enumerate,
            bases,
            Info {
                basis: Some(s.basis),
                diagnosis: format!(
                    "{count} distinct solution(s) among {bases} complementary bases; this is the \
                     first in enumeration order"
                ),
                ..Info::default()
            },
        )),
        None => {
            let (status, diagnosis) = if e.singular == 0 {
                (
                    Status::Infeasible,
                    format!(
                        "none of the {bases} complementary bases gives a solution and every \
                         principal block is nonsingular: the LCP has no solution"
                    ),
                )
            } else {
                (
                    Status::NumericalBreakdown,
                    format!(
                        "none of the {bases} complementary bases gives a solution, but {} \
                         principal blocks are singular, so this does not prove infeasibility",
                        e.singular
                    ),
                )
            };
            Ok(Solution::certified(
                lcp,
                settings,
                status,
                status,
                vec![0.0; n],
                lcp.q.clone(),
                SolverKind::Enumerate,
                bases,
                Info { diagnosis, ..Info::default() },
            ))
        }
    }
}
