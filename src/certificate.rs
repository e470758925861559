//! The engine's physical certificate: every answer is checked against eqs. (23)–(24) directly,
//! whatever formulation and LCP solver produced it, in the user's units.
//!
//! With $\mathbf u$ the free plate DOFs, $\mathbf v$ its elastic part ([`Fields::elastic`]: $K\mathbf u = K\mathbf v$
//! analytically), $\mathbf r$ the nodal pressures, $\hat g_i = g_i/\!\int H_i$ the nodal gaps:
//!
//! * **complementarity** $\max_i |r_i \hat g_i|$, relative to $\max r\cdot g_s$ with the
//!   displacement scale $g_s = \max(\max|\hat g|, \max_i |(A\mathbf u)_i| / \!\int H_i)$
//!   (tensionless); or the bilateral constraint residual $\max|\hat g|$ relative to $\max|\mathbf u|$;
//! * **signs** $\min r / \max r$ and $\min \hat g / g_s$ (tensionless);
//! * **equilibrium** of eq. (23), the normwise backward error
//!   $\lVert K\mathbf v + A^\top\mathbf r - R\rVert_\infty /
//!   (\lVert K\rVert_\infty\lVert\mathbf v\rVert_\infty + \lVert A^\top\rVert_\infty\lVert\mathbf r\rVert_\infty + \lVert R\rVert_\infty)$;
//! * **global balance** of the whole plate: for each rigid motion $\varphi$ of the full plate
//!   that the modelled part can represent — the vertical translation, and the rotations
//!   $w = x$, $w = y$ about the centroid unless a symmetry plane balances them — the work of the
//!   loads equals the work of the foundation pressure (and pile forces) plus that of the support
//!   reactions,
//!
//!   $$ \varphi^\top R_{\rm all} - \varphi^\top A_{\rm all}^\top\mathbf r - \varphi_{\rm fixed}^\top
//!   \big(R_{\rm fixed} - K_{\rm fixed}\mathbf v - A_{\rm fixed}^\top\mathbf r\big) = 0 , $$
//!
//!   measured against the load's own scale: $P_s = \sum|R_w|$ for the force, $P_s L$ for the
//!   moments ($L$ the longer side), or the absolute work of the external forces along
//!   $\varphi$ — loads, nodal foundation forces, support forces — when larger (loads that are
//!   couples balance through the supports): it passes when $|{\rm imbalance}| \le 10^{-9} P_s$ (or
//!   $10^{-9}P_sL$) plus the round-off of the support sum itself,
//!   $64\,\varepsilon\,(\sum|K_{\rm fixed}\mathbf v| + \sum|A_{\rm fixed}^\top \mathbf r|)$ — an
//!   absolute allowance of a few ε on the terms (a clamped slender plate sums support terms
//!   $10^7$ times its load), never a relative scale that could hide a missing load.
//!   This is the check that a stiff plate on a soft foundation used to pass while off balance:
//!   the residual of eq. (23) is relative to $\lVert K\rVert\lVert\mathbf u\rVert$, so it cannot see a
//!   reaction that misses the load by 99 %; the balance can.
//!
//! A solution failing any threshold is refused with [`Error::Certificate`]
//! (docs/method/verification.md, docs/robustness.md).

use crate::assembly::System;
use crate::formulation::Fields;
use crate::model::Model;
use crate::report::{BalanceOut, CertificateOut};
use crate::sparse::{dot, matrix_norm_inf, norm_inf};
use crate::Error;

/// Relative threshold of complementarity.
pub const CERT_COMPLEMENTARITY: f64 = 1e-9;
/// Relative threshold of the signs: min reaction, min gap (relative to their scales).
pub const CERT_SIGN: f64 = 1e-9;
/// Relative threshold of equilibrium (normwise backward error of eq. 23).
pub const CERT_EQUILIBRIUM: f64 = 1e-10;
/// Relative threshold of the global balance (force / P_s, moments / (P_s L)).
pub const CERT_BALANCE: f64 = 1e-9;
/// γ of the support sum's round-off allowance γ ε Σ|K_fixed v| + |A_fixedᵀ r| (see [`balance`]).
pub const SUPPORT_ROUNDOFF_GAMMA: f64 = 64.0;

/// What [`certify`] measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Certified {
    /// absolute (user units)
    pub absolute: CertificateOut,
    /// relative to the problem's scales
    pub relative: CertificateOut,
    /// the global balance
    pub balance: BalanceOut,
    /// upward force carried by the supports, full plate
    pub support_reaction: f64,
}

/// The global resultants of loads, foundation and supports along each rigid motion of the full
/// plate that the model can represent (see the module doc). Returns the balance and the
/// supports' vertical force (full plate).
pub fn balance(model: &Model, sys: &System, f: &Fields) -> (BalanceOut, f64) {
    let copies = model.mirror.copies();
    let dpn = model.dofs_per_node;
    let wd = model.element.w_dof();
    let kf = sys.K_fixed.mul_vec(&f.elastic);
    let afr = sys.A_fixed.tmul_vec(&f.r);
    let support_force: Vec<f64> = (0..model.n_fixed).map(|i| sys.R_fixed[i] - kf[i] - afr[i]).collect();
    let mut support_abs = vec![0.0; model.n_fixed];
    for &(i, j, v) in &sys.K_fixed.entries {
        support_abs[i] += (v * f.elastic[j]).abs();
    }
    for &(i, j, v) in &sys.A_fixed.entries {
        support_abs[j] += (v * f.r[i]).abs();
    }
    // the load's own scale: Σ |R| over the deflection DOFs, full plate
    let mut p_s = 0.0;
    for n in 0..model.nodes.len() {
        let g = n * dpn + wd;
        if let Some(i) = model.free_index[g] {
            p_s += sys.R[i].abs();
        }
        if let Some(i) = model.fixed_index[g] {
            p_s += sys.R_fixed[i].abs();
        }
    }
    p_s *= copies;
    // moments about the full plate's centre (the origin of an lx/ly plate): a raft written far
    // from the origin keeps the check's sensitivity
    let [xc, yc] = model.centre();
    let half_x = model.nodes.iter().fold(0.0_f64, |a, p| a.max((p[0] - xc).abs()));
    let half_y = model.nodes.iter().fold(0.0_f64, |a, p| a.max((p[1] - yc).abs()));
    let l = 2.0 * half_x.max(half_y);
    let mut out = BalanceOut { total_load_scale: p_s, length_scale: l, ..BalanceOut::default() };
    let mut support_w = 0.0;
    let mut worst: f64 = 0.0;
    for (k, c) in [[1.0, 0.0, 0.0], [-xc, 1.0, 0.0], [-yc, 0.0, 1.0]].iter().enumerate() {
        if (k == 1 && model.mirror.x) || (k == 2 && model.mirror.y) {
            continue; // a symmetry plane balances this moment
        }
        let (phi_free, phi_fixed) = model.rigid_motion_split(*c);
        let load: f64 = dot(&phi_free, &sys.R) + dot(&phi_fixed, &sys.R_fixed);
        let a_phi = sys.A.mul_vec(&phi_free);
        let af_phi = sys.A_fixed.mul_vec(&phi_fixed);
        let found: f64 = f.r.iter().zip(a_phi.iter().zip(&af_phi)).map(|(r, (a, b))| r * (a + b)).sum();
        // the piles that pull as they push are springs inside K: their forces k_p N_w v do work
        // along φ at their heads (the compression-only ones are rows of A, inside `found`)
        let springs: Vec<f64> = sys
            .piles
            .iter()
            .filter(|p| p.row.is_none())
            .map(|p| {
                let at: f64 = p.free.iter().map(|&(j, v)| v * phi_free[j]).sum::<f64>()
                    + p.fixed.iter().map(|&(j, v)| v * phi_fixed[j]).sum::<f64>();
                p.k * p.deflection(&f.elastic) * at
            })
            .collect();
        let found = found + springs.iter().sum::<f64>();
        let supp: f64 = dot(&phi_fixed, &support_force);
        let supp_abs: f64 = phi_fixed.iter().zip(&support_abs).map(|(p, s)| (p * s).abs()).sum();
        let imbalance = (load - found - supp) * copies;
        // the external forces' own scale along φ: the absolute work of every load, every nodal
        // foundation force and every support force (not of the cancelling terms inside them);
        // for loads that are couples (edge moments) the supports' forces carry the balance
        let ext: f64 = phi_free.iter().zip(&sys.R).map(|(p, r)| (p * r).abs()).sum::<f64>()
            + phi_fixed.iter().zip(&sys.R_fixed).map(|(p, r)| (p * r).abs()).sum::<f64>()
            + f.r.iter().zip(a_phi.iter().zip(&af_phi)).map(|(r, (a, b))| (r * (a + b)).abs()).sum::<f64>()
            + phi_fixed.iter().zip(&support_force).map(|(p, s)| (p * s).abs()).sum::<f64>()
            + springs.iter().map(|s| s.abs()).sum::<f64>();
        let scale = (if k == 0 { p_s } else { p_s * l }).max(ext * copies);
        // the round-off of the support sum itself: γ ε Σ|terms| (γ = 64: the terms' count per
        // row and the error already in v); a balance within it is limited by the arithmetic, not
        // by the solution. It enters as an absolute allowance, never as a relative scale.
        let floor = SUPPORT_ROUNDOFF_GAMMA * f64::EPSILON * supp_abs * copies;
        out.roundoff_floor = out.roundoff_floor.max(if scale > 0.0 { floor / scale } else { 0.0 });
        let denom = scale + floor / CERT_BALANCE;
        let rel = if denom > 0.0 { imbalance.abs() / denom } else { 0.0 };
        worst = worst.max(rel);
        match k {
            0 => {
                out.force = imbalance;
                support_w = supp * copies;
            }
            1 => out.moment_y = Some(imbalance),
            _ => out.moment_x = Some(imbalance),
        }
    }
    out.relative = worst;
    (out, support_w)
}

/// The physical certificate (see the module doc); `Err(Error::Certificate)` when any check
/// fails.
pub fn certify(model: &Model, sys: &System, f: &Fields, unilateral: bool) -> Result<Certified, Error> {
    let gap: Vec<f64> = f.g.iter().zip(&sys.weights).map(|(g, a)| g / a).collect();
    let r_max = norm_inf(&f.r);
    // Gaps are measured against the displacement scale of the problem — the larger of the
    // largest gap and the largest nodal plate deflection — never against the gaps alone: with
    // the plate in contact everywhere they are round-off, and round-off relative to itself is
    // O(1).
    let g_raw = norm_inf(&gap);
    let g_max = g_raw.max(sys.nodal_deflection_max(&f.u));
    let kv = sys.K.mul_vec(&f.elastic);
    let atr = sys.A.tmul_vec(&f.r);
    let res: Vec<f64> = (0..kv.len()).map(|i| kv[i] + atr[i] - sys.R[i]).collect();
    let eq = norm_inf(&res);
    let eq_scale = sys.K_norm * norm_inf(&f.elastic)
        + norm_inf(&sys.A.tmul_vec(&vec![1.0; sys.A.nrows])).max(matrix_norm_inf(&sys.A)) * r_max
        + norm_inf(&sys.R);
    let residual = eq / eq_scale.max(f64::MIN_POSITIVE);
    let (bal, support_reaction) = balance(model, sys, f);
    let (abs, rel) = if unilateral {
        let compl = f.r.iter().zip(&gap).map(|(r, g)| (r * g).abs()).fold(0.0, f64::max);
        let min_z = f.r.iter().copied().fold(f64::INFINITY, f64::min).min(0.0);
        let min_w = gap.iter().copied().fold(f64::INFINITY, f64::min).min(0.0);
        (
            CertificateOut { complementarity: compl, min_w, min_z, equilibrium: eq, ..Default::default() },
            CertificateOut {
                complementarity: if r_max > 0.0 && g_max > 0.0 { compl / (r_max * g_max) } else { 0.0 },
                min_w: if g_max > 0.0 { min_w / g_max } else { 0.0 },
                min_z: if r_max > 0.0 { min_z / r_max } else { 0.0 },
                equilibrium: residual,
                ..Default::default()
            },
        )
    } else {
        let w_max = norm_inf(&f.u).max(f64::MIN_POSITIVE);
        (
            CertificateOut { complementarity: g_raw, equilibrium: eq, ..Default::default() },
            CertificateOut { complementarity: g_raw / w_max, equilibrium: residual, ..Default::default() },
        )
    };
    let named = |c: CertificateOut| CertificateOut { min_reaction: c.min_z, min_gap: c.min_w, ..c };
    let (abs, rel) = (named(abs), named(rel));
    let failed = !(rel.complementarity <= CERT_COMPLEMENTARITY
        && rel.min_w >= -CERT_SIGN
        && rel.min_z >= -CERT_SIGN
        && rel.equilibrium <= CERT_EQUILIBRIUM
        && bal.relative <= CERT_BALANCE);
    if failed {
        return Err(Error::Certificate(format!(
            "relative complementarity {:.2e} (limit {CERT_COMPLEMENTARITY:.0e}), min reaction {:.2e} and \
             min gap {:.2e} (limit −{CERT_SIGN:.0e}), equilibrium residual ‖K u + Aᵀ r − R‖ {:.2e} \
             (limit {CERT_EQUILIBRIUM:.0e}), global balance {:.2e} of the load (limit {CERT_BALANCE:.0e}; \
             force {:.3e} of a load scale {:.3e})",
            rel.complementarity,
            rel.min_z,
            rel.min_w,
            rel.equilibrium,
            bal.relative,
            bal.force,
            bal.total_load_scale
        )));
    }
    Ok(Certified { absolute: abs, relative: rel, balance: bal, support_reaction })
}
