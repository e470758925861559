//! The engine's physical certificate (`src/certificate.rs`) on hand-made states whose every
//! reported number is known in closed form.
//!
//! SOURCE: the certificate's definitions, docs/method/verification.md (the table of
//! `solve.certificate` and `solve.balance`) and the module doc of `src/certificate.rs`: with
//! $\hat g_i = g_i/\!\int H_i$, complementarity $\max|r_i\hat g_i|$ relative to
//! $\max r \cdot g_s$, $g_s = \max(\max|\hat g|, \max_i|(A\mathbf u)_i|/\!\int H_i)$; the signs
//! $\min(0,\min r)/\max r$ and $\min(0, \min\hat g)/g_s$; the equilibrium backward error
//! $\lVert K\mathbf v + A^\top\mathbf r - R\rVert_\infty / (\lVert K\rVert_\infty\lVert\mathbf v\rVert_\infty +
//! \max(\lVert A^\top\mathbf 1\rVert_\infty, \lVert A\rVert_\infty)\lVert\mathbf r\rVert_\infty + \lVert R\rVert_\infty)$;
//! and the global balance along each rigid motion φ of the full plate, relative to
//! $S = \max(P_s \text{ or } P_sL,\ \text{the absolute work of the external forces along } \varphi)$
//! plus the support sum's round-off $F = 64\varepsilon\sum(|K_{\rm fixed}\mathbf v| + |A_{\rm fixed}^\top\mathbf r|)$.
//!
//! The states: a free Kirchhoff plate on Winkler springs under a uniform pressure q, whose exact
//! answer is the rigid settlement c = q/k with the pressure q at every node (so
//! $A^\top\mathbf r = R$, $T\mathbf r = A\mathbf u$: no gap), and that answer disturbed one
//! quantity at a time by a known amount — a gap s, a pressure short of the load by δ, a negative
//! pressure −ρ, a residual η R, a large rigid part inflating ‖K‖‖v‖ — so that each check passes
//! or fails alone; a supported plate with a load on the support; symmetric parts (the mirror
//! copies and the moments a symmetry plane balances); and certified answers of small scenes
//! with supports and a tension pile, whose balance is checked against the documented formula
//! evaluated here term by term.
//!
//! GOAL: protect each number the certificate reports and each threshold it applies: a port that
//! measures against the wrong scale, drops a term of the balance or a mirror copy, or accepts a
//! state that fails one check alone, fails here (issue 27: the certificate's mutants).
//!
//! MESH: 4 × 2 Kirchhoff (BFS) elements on a 2 × 1 plate (h = 0.5), k = 0.5, q = 3; all
//! disturbances are powers of two, so the states are exact binary fractions.
//!
//! TOLERANCE: the closed forms are sums of at most a few hundred positive terms of size ≤ P:
//! 1e-12 relative (n ε with n ≈ 10³, margin 4×); the reported relative numbers of states
//! disturbed by 2⁻⁴⁰ carry the round-off of the undisturbed state (≈ 1e-15 of the scale) on a
//! value ≈ 1e-12: compared to 1e-2 relative.

use tensionless::assembly::System;
use tensionless::certificate::{self, CERT_BALANCE, SUPPORT_ROUNDOFF_GAMMA};
use tensionless::formulation::Fields;
use tensionless::model::Model;
use tensionless::scene::Scene;
use tensionless::Error;

use crate::common::scene;

const Q: f64 = 3.0;
const K: f64 = 0.5;
/// the exact settlement q/k
const C: f64 = Q / K;

/// The plate of these tests; `extra` goes into `[mesh]` (and may open `[[support]]`,
/// `[[pile]]` tables); the symmetry is none unless `extra` says otherwise.
fn plate(geometry: &str, extra: &str) -> Scene {
    let extra =
        if extra.contains("symmetry") { extra.to_string() } else { format!("symmetry = \"none\"\n{extra}") };
    scene(&format!(
        r#"schema = 1
title = "certificate"
[plate]
theory = "kirchhoff"
{geometry}
thickness = 0.1
young = 1000.0
poisson = 0.25
[mesh]
nx = 4
ny = 2
{extra}
[foundation]
model = "winkler"
modulus = {K}
[[load]]
kind = "uniform"
pressure = {Q}
"#
    ))
}

/// The free 2 × 1 plate off the origin (centre (2, 0.5)), or an lx/ly plate with a symmetry.
fn free_plate(symmetry: Option<&str>) -> (Model, System) {
    let s = match symmetry {
        None => plate("outline = [[1.0, 0.0], [3.0, 0.0], [3.0, 1.0], [1.0, 1.0]]", ""),
        Some(sym) => plate("lx = 2.0\nly = 1.0", &format!("symmetry = \"{sym}\"")),
    };
    let m = Model::new(&s);
    let sys = System::assemble(&m, &s);
    (m, sys)
}

fn translation(m: &Model, c: f64) -> Vec<f64> {
    m.rigid_motion_split([c, 0.0, 0.0]).0
}

fn inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |a, x| a.max(x.abs()))
}

/// The exact answer u = c (rigid), v = 0, r = q, g = 0, disturbed: u = c + du, r = q (1 − dr),
/// g = −du ∫H (the gap of that settlement).
fn state(m: &Model, sys: &System, du: f64, dr: f64) -> Fields {
    let nc = sys.weights.len();
    Fields {
        u: translation(m, C + du),
        r: vec![Q * (1.0 - dr); nc],
        g: sys.weights.iter().map(|w| -du * w).collect(),
        elastic: vec![0.0; m.n_free],
    }
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol * b.abs(), "{what}: {a:e} vs {b:e} (rel {:.2e})", (a - b).abs() / b.abs());
}

fn refused(m: &Model, sys: &System, f: &Fields, unilateral: bool, what: &str) {
    match certificate::certify(m, sys, f, unilateral) {
        Err(Error::Certificate(_)) => {}
        other => panic!("{what}: expected a refused certificate, got {other:?}"),
    }
}

/// The exact answer is certified, with every number at its closed form: P_s = q lx ly,
/// L = the longer side (of a plate centred at (2, 0.5): measured from its centre), no imbalance,
/// no support reaction, no gap, no negative value.
#[test]
fn certificate_of_the_exact_rigid_settlement_has_its_closed_form_scales() {
    let (m, sys) = free_plate(None);
    let f = state(&m, &sys, 0.0, 0.0);
    let c = certificate::certify(&m, &sys, &f, true).expect("the exact answer is certified");
    let p = Q * 2.0 * 1.0;
    close(c.balance.total_load_scale, p, 1e-12, "P_s");
    assert_eq!(c.balance.length_scale, 2.0, "L = 2 max(|x − xc|, |y − yc|) over the nodes");
    assert!(c.balance.force.abs() <= 1e-12 * p, "{:?}", c.balance);
    assert!(c.balance.moment_y.expect("no symmetry: the moment about y is checked").abs() <= 1e-12 * p * 2.0);
    assert!(c.balance.moment_x.expect("no symmetry: the moment about x is checked").abs() <= 1e-12 * p * 2.0);
    assert!(c.balance.relative <= 1e-12, "{:?}", c.balance);
    assert_eq!(c.balance.roundoff_floor, 0.0, "no supports: no support sum");
    assert_eq!(c.support_reaction, 0.0);
    assert_eq!(c.absolute.complementarity, 0.0, "g = 0 exactly");
    assert_eq!((c.absolute.min_w, c.absolute.min_z), (0.0, 0.0));
    assert!(c.absolute.equilibrium <= 1e-12 * inf(&sys.R), "A^T q 1 = R: {:e}", c.absolute.equilibrium);
    assert!(c.relative.equilibrium <= 1e-12);
}

/// A gap s = 2⁻⁴⁰ c where the pressure is q (the plate lifted by s): complementarity q s,
/// relative s / (c − s) (the displacement scale is the settlement c − s), the gaps positive;
/// bilaterally the constraint residual s relative to max |u| = c − s. Below the thresholds,
/// so certified and reported; 2⁻¹⁰ c is refused by complementarity alone.
#[test]
fn certificate_reports_a_positive_gap_under_pressure_as_complementarity() {
    let (m, sys) = free_plate(None);
    let s = C * 2f64.powi(-40);
    let f = state(&m, &sys, -s, 0.0);
    let c = certificate::certify(&m, &sys, &f, true).expect("below the thresholds");
    close(c.absolute.complementarity, Q * s, 1e-12, "max |r ĝ|");
    close(c.relative.complementarity, s / (C - s), 1e-12, "max |r ĝ| / (max r · g_s)");
    assert_eq!((c.absolute.min_w, c.absolute.min_gap, c.relative.min_w), (0.0, 0.0, 0.0));
    let b = certificate::certify(&m, &sys, &f, false).expect("below the thresholds");
    close(b.absolute.complementarity, s, 1e-12, "bilateral: max |ĝ|");
    close(b.relative.complementarity, s / (C - s), 1e-12, "bilateral: max |ĝ| / max |u|");
    assert_eq!((b.absolute.min_w, b.absolute.min_z), (0.0, 0.0), "no signs on a bilateral foundation");
    let big = state(&m, &sys, -C * 2f64.powi(-10), 0.0);
    refused(&m, &sys, &big, true, "a gap of 2⁻¹⁰ c under pressure");
    refused(&m, &sys, &big, false, "a bilateral constraint residual of 2⁻¹⁰ c");
}

/// A negative gap −s (the plate pressed s into the springs beyond the pressure's settlement):
/// min gap −s, relative −s / (c + s), reported under both names; a negative gap where the
/// pressure is zero (complementarity satisfied) is refused by the sign check alone.
#[test]
fn certificate_reports_a_negative_gap_and_refuses_it_alone() {
    let (m, sys) = free_plate(None);
    let s = C * 2f64.powi(-40);
    let f = state(&m, &sys, s, 0.0);
    let c = certificate::certify(&m, &sys, &f, true).expect("below the thresholds");
    close(c.absolute.min_w, -s, 1e-12, "min(0, min ĝ)");
    assert_eq!(c.absolute.min_gap, c.absolute.min_w);
    close(c.relative.min_w, -s / (C + s), 1e-12, "min ĝ / g_s");
    assert_eq!(c.relative.min_gap, c.relative.min_w);
    close(c.absolute.complementarity, Q * s, 1e-12, "max |r ĝ|");
    // r = 0, no load (R = 0): equilibrium and balance are exact, complementarity is zero; only
    // the gap −2⁻²⁰ c is wrong
    let mut unloaded = sys;
    unloaded.R.fill(0.0);
    let g = Fields { r: vec![0.0; unloaded.weights.len()], ..state(&m, &unloaded, C * 2f64.powi(-20), 0.0) };
    refused(&m, &unloaded, &g, true, "a negative gap without pressure");
}

/// A negative pressure −ρ at one node, ρ = 2⁻⁴⁰ q, with g = 0 and the load R = Aᵀ r (so that
/// equilibrium and balance hold exactly): min reaction −ρ, relative −ρ / q; 2⁻²⁰ q is refused
/// by the sign check alone.
#[test]
fn certificate_reports_a_negative_pressure_and_refuses_it_alone() {
    for (rho, ok) in [(Q * 2f64.powi(-40), true), (Q * 2f64.powi(-20), false)] {
        let (m, mut sys) = free_plate(None);
        let mut f = state(&m, &sys, 0.0, 0.0);
        f.r[3] = -rho;
        sys.R = sys.A.tmul_vec(&f.r);
        if !ok {
            refused(&m, &sys, &f, true, "a negative pressure");
            continue;
        }
        let c = certificate::certify(&m, &sys, &f, true).expect("below the thresholds");
        assert_eq!(c.absolute.min_z, -rho, "min(0, min r)");
        assert_eq!(c.absolute.min_reaction, c.absolute.min_z);
        close(c.relative.min_z, -rho / Q, 1e-12, "min r / max r");
        assert_eq!(c.relative.min_reaction, c.relative.min_z);
        assert_eq!(c.absolute.complementarity, 0.0);
    }
}

/// The state with the pressure short of the load by η = 2⁻⁴⁰ and a rigid part V of v (K V = 0
/// to round-off) chosen so that ‖K‖‖V‖ = 2‖R‖: the residual is η R, relative
/// η ‖R‖ / (‖K‖ V + max(‖Aᵀ1‖, ‖A‖) (1 − η) q + ‖R‖), the documented scale.
#[test]
fn certificate_equilibrium_is_the_normwise_backward_error() {
    let (m, sys) = free_plate(None);
    let eta = 2f64.powi(-40);
    let r_norm = inf(&sys.R);
    let v = 2.0 * r_norm / sys.K_norm;
    let mut f = state(&m, &sys, 0.0, eta);
    f.elastic = translation(&m, v);
    // ‖Aᵀ 1‖∞ (column sums of A) and ‖A‖∞ (absolute row sums)
    let at1 = inf(&sys.A.tmul_vec(&vec![1.0; sys.A.nrows]));
    let mut rows = vec![0.0; sys.A.nrows];
    for &(i, _, x) in &sys.A.entries {
        rows[i] += x.abs();
    }
    let a_norm = at1.max(inf(&rows));
    let expected = eta * r_norm / (sys.K_norm * v + a_norm * (1.0 - eta) * Q + r_norm);
    for unilateral in [true, false] {
        let c = certificate::certify(&m, &sys, &f, unilateral).expect("below the thresholds");
        close(c.absolute.equilibrium, eta * r_norm, 1e-2, "‖K v + Aᵀ r − R‖∞ = η ‖R‖∞");
        close(c.relative.equilibrium, expected, 1e-2, "the normwise backward error");
    }
}

/// Each check refuses alone: a residual K e (v a single non-rigid DOF) with everything else
/// exact; a pressure short of the load by δ = 2⁻¹⁰ behind a rigid part of v so large that the
/// normwise residual stays below 1e-10 (the stiff plate on soft springs the balance was made
/// for): only the balance sees it.
#[test]
fn certificate_refuses_equilibrium_alone_and_balance_alone() {
    let (m, sys) = free_plate(None);
    let mut f = state(&m, &sys, 0.0, 0.0);
    f.elastic[0] = C * 2f64.powi(-10);
    refused(&m, &sys, &f, true, "a residual K e");
    let delta = 2f64.powi(-10);
    let mut f = state(&m, &sys, 0.0, delta);
    f.elastic = translation(&m, 1e12 * inf(&sys.R) / sys.K_norm);
    let (b, _) = certificate::balance(&m, &sys, &f);
    close(b.relative, delta / (2.0 - delta), 1e-9, "balance δP / (P + (1 − δ) P)");
    refused(&m, &sys, &f, true, "the balance alone");
}

/// The pressure short of the load by δ = 2⁻¹⁰: the force imbalance is δ P (full plate, also
/// from a half or a quarter: the mirror copies), the moments of a uniform pressure about the
/// centroid vanish (also when the centroid is not the origin), and the relative imbalance is
/// δ P over the absolute work P + (1 − δ) P. A symmetry plane removes the moment it balances.
#[test]
fn balance_of_a_pressure_short_of_the_load_counts_every_mirror_copy() {
    let delta = 2f64.powi(-10);
    let p = Q * 2.0;
    for (sym, has_my, has_mx) in
        [(None, true, true), (Some("x"), false, true), (Some("y"), true, false), (Some("xy"), false, false)]
    {
        let (m, sys) = free_plate(sym);
        let (b, support) = certificate::balance(&m, &sys, &state(&m, &sys, 0.0, delta));
        let what = format!("symmetry {sym:?}");
        close(b.total_load_scale, p, 1e-12, &format!("{what}: P_s of the full plate"));
        assert_eq!(b.length_scale, 2.0, "{what}");
        close(b.force, delta * p, 1e-9, &format!("{what}: force δ P"));
        close(b.relative, delta / (2.0 - delta), 1e-9, &format!("{what}: δ/(2 − δ)"));
        assert_eq!((b.moment_y.is_some(), b.moment_x.is_some()), (has_my, has_mx), "{what}: {b:?}");
        for mo in [b.moment_y, b.moment_x].into_iter().flatten() {
            assert!(mo.abs() <= 1e-12 * p * 2.0, "{what}: moment {mo:e}");
        }
        assert_eq!(support, 0.0);
        let refusal = certificate::certify(&m, &sys, &state(&m, &sys, 0.0, delta), true);
        assert!(matches!(refusal, Err(Error::Certificate(_))), "{what}");
    }
}

/// The moments' length scale L is the longer side, measured from the centre: 3 for a 3 × 1
/// plate centred at (2.5, 0.5) and for a 1 × 3 one centred at (0.5, 2.5) (half-sides 1.5: not
/// the 2 × 1 plate's 1, where 2·1 = 2/1 would hide a division), both with P_s = 3 q.
#[test]
fn balance_length_scale_is_the_longer_side_from_the_centre() {
    for outline in [
        "[[1.0, 0.0], [4.0, 0.0], [4.0, 1.0], [1.0, 1.0]]",
        "[[0.0, 1.0], [1.0, 1.0], [1.0, 4.0], [0.0, 4.0]]",
    ] {
        let s = plate(&format!("outline = {outline}"), "");
        let m = Model::new(&s);
        let sys = System::assemble(&m, &s);
        let (b, _) = certificate::balance(&m, &sys, &state(&m, &sys, 0.0, 0.0));
        assert_eq!(b.length_scale, 3.0, "{outline}");
        close(b.total_load_scale, 3.0 * Q, 1e-12, outline);
    }
}

/// A pressure tilted about the centroid, r = q (1 + t (x − xc)) with t = 2⁻¹⁰, on the plate
/// centred at (2, 0.5): no force imbalance (the tilt integrates to zero), and the moment about
/// y is −∫ q t (x − xc)² dA = −q t ly lx³/12 (the bilinear interpolant of a linear pressure is
/// exact); about x nothing.
#[test]
fn balance_moment_of_a_tilted_pressure_is_its_second_moment() {
    let (m, sys) = free_plate(None);
    let t = 2f64.powi(-10);
    let mut f = state(&m, &sys, 0.0, 0.0);
    for (c, &n) in m.contact_nodes.iter().enumerate() {
        f.r[c] = Q * (1.0 + t * (m.nodes[n][0] - 2.0));
    }
    let (b, _) = certificate::balance(&m, &sys, &f);
    let my = -Q * t * 1.0 * 8.0 / 12.0;
    close(b.moment_y.unwrap(), my, 1e-9, "moment about y");
    assert!(b.force.abs() <= 1e-12 * Q * 2.0, "force {:e}", b.force);
    assert!(b.moment_x.unwrap().abs() <= 1e-12 * Q * 2.0, "moment about x {:e}", b.moment_x.unwrap());
}

/// The 2 × 1 plate of these tests simply supported along its edge x = −1, and its system.
fn supported_plate() -> (Model, System) {
    let s = plate("lx = 2.0\nly = 1.0", "[[support]]\nedge = \"x-\"\nkind = \"simple\"");
    let m = Model::new(&s);
    let sys = System::assemble(&m, &s);
    (m, sys)
}

/// A supported plate at rest: the load F on a supported node (R_fixed), an extra ε on the
/// central free node, no displacement, no pressure. The support carries F; the imbalance is ε,
/// relative to the absolute work ε + F (load) + F (support); P_s = F + ε.
#[test]
fn balance_counts_loads_and_reactions_at_the_supports() {
    let (m, mut sys) = supported_plate();
    let (dpn, wd) = (m.dofs_per_node, m.element.w_dof());
    let node = |x: f64, y: f64| m.nodes.iter().position(|p| p[0] == x && p[1] == y).unwrap();
    let (fx, eps) = (3.5, 2f64.powi(-10));
    sys.R.fill(0.0);
    sys.R_fixed.fill(0.0);
    sys.R_fixed[m.fixed_index[node(-1.0, 0.0) * dpn + wd].unwrap()] = fx;
    sys.R[m.free_index[node(0.0, 0.0) * dpn + wd].unwrap()] = eps;
    let nc = sys.weights.len();
    let f =
        Fields { u: vec![0.0; m.n_free], r: vec![0.0; nc], g: vec![0.0; nc], elastic: vec![0.0; m.n_free] };
    let (b, support) = certificate::balance(&m, &sys, &f);
    close(b.total_load_scale, fx + eps, 1e-15, "P_s = Σ|R_w| with the support's load");
    close(b.force, eps, 1e-12, "the unbalanced ε");
    close(support, fx, 1e-15, "the support carries its load");
    close(b.relative, eps / (2.0 * fx + eps), 1e-12, "ε / (ε + F + F)");
    assert!(b.moment_y.unwrap().abs() <= 1e-15 * fx && b.moment_x.unwrap().abs() <= 1e-15 * fx, "{b:?}");
    assert_eq!(b.roundoff_floor, 0.0, "v = 0, r = 0: nothing to round");
    // the pressure q on the same plate with the load R = Aᵀ r + ε e_centre and nothing on the
    // support: the support holds −A_fixedᵀ r, the imbalance is ε of the absolute work
    // (Aᵀ r)·φ + ε + q Σ∫H + φ·A_fixedᵀ r = 2 q Σ∫H + ε
    sys.R_fixed.fill(0.0);
    let r = vec![Q; nc];
    sys.R = sys.A.tmul_vec(&r);
    sys.R[m.free_index[node(0.0, 0.0) * dpn + wd].unwrap()] += eps;
    let f = Fields { r, ..f };
    let (b, support) = certificate::balance(&m, &sys, &f);
    let resultant = Q * sys.weights.iter().sum::<f64>();
    let fixed_w: Vec<usize> = (0..m.nodes.len()).filter_map(|n| m.fixed_index[n * dpn + wd]).collect();
    // the support sum's round-off along the translation (φ = 1 on the fixed w DOFs):
    // 64 ε Σ |A_fixed,ci r_c| over the fixed w columns i
    let floor0 = SUPPORT_ROUNDOFF_GAMMA
        * f64::EPSILON
        * sys.A_fixed.entries.iter().filter(|e| fixed_w.contains(&e.1)).map(|e| (e.2 * Q).abs()).sum::<f64>();
    close(b.force, eps, 1e-9, "the unbalanced ε");
    let work = 2.0 * resultant + eps;
    close(b.relative, eps / (work + floor0 / CERT_BALANCE), 1e-12, "ε / (2 q Σ∫H + ε + F/1e-9)");
    let fixed_share: f64 = fixed_w.iter().map(|&i| sys.A_fixed.tmul_vec(&f.r)[i]).sum();
    assert!(fixed_share > 1e-3 * resultant, "the support's share of the pressure: {fixed_share:e}");
    close(support, -fixed_share, 1e-12, "the support holds −A_fixedᵀ r");
    assert!(
        floor0 > 0.0 && b.roundoff_floor >= floor0 / work * (1.0 - 1e-12),
        "{:e} vs {:e}",
        b.roundoff_floor,
        floor0 / work
    );
}

/// A plate lifted off the springs by s with no load and no pressure (gaps s, nothing to
/// compare them with: every relative number 0), and a plate resting at u = 0 on a rigid base
/// (pressure q, R = Aᵀ r, no gap and no deflection: the displacement scale is 0, so again 0):
/// both certified — the scales that are zero give zero, not 0/0.
#[test]
fn certificate_of_a_lifted_plate_and_of_a_plate_on_a_rigid_base() {
    let (m, mut sys) = free_plate(None);
    let nc = sys.weights.len();
    let s = C * 2f64.powi(-10);
    let mut lifted = state(&m, &sys, -s, 0.0);
    lifted.r = vec![0.0; nc];
    let (_, mut unloaded) = free_plate(None);
    unloaded.R.fill(0.0);
    let c = certificate::certify(&m, &unloaded, &lifted, true).expect("a lifted, unloaded plate");
    assert_eq!((c.relative.complementarity, c.relative.min_z, c.relative.min_w), (0.0, 0.0, 0.0));
    assert_eq!((c.balance.relative, c.balance.total_load_scale), (0.0, 0.0));
    let resting =
        Fields { u: vec![0.0; m.n_free], r: vec![Q; nc], g: vec![0.0; nc], elastic: vec![0.0; m.n_free] };
    sys.R = sys.A.tmul_vec(&resting.r);
    let c = certificate::certify(&m, &sys, &resting, true).expect("a plate at rest on a rigid base");
    assert_eq!((c.relative.complementarity, c.relative.min_w, c.relative.min_z), (0.0, 0.0, 0.0));
}

/// The documented balance along φ, term by term (verification.md, `solve.balance`): returns
/// (imbalance, relative, floor/S) per rigid motion the model represents, the full plate's
/// P_s and the supports' vertical force.
fn documented_balance(m: &Model, sys: &System, f: &Fields) -> (Vec<(f64, f64, f64)>, f64) {
    let copies = m.mirror.copies();
    let (dpn, wd) = (m.dofs_per_node, m.element.w_dof());
    let w_dofs = |g: usize| g % dpn == wd;
    let mut p_s = 0.0;
    for g in (0..m.nodes.len() * dpn).filter(|&g| w_dofs(g)) {
        p_s += m.free_index[g].map_or(0.0, |i| sys.R[i].abs())
            + m.fixed_index[g].map_or(0.0, |i| sys.R_fixed[i].abs());
    }
    p_s *= copies;
    let [xc, yc] = m.centre();
    let l = 2.0 * m.nodes.iter().fold(0.0_f64, |a, p| a.max((p[0] - xc).abs()).max((p[1] - yc).abs()));
    let kv = sys.K_fixed.mul_vec(&f.elastic);
    let ar = sys.A_fixed.tmul_vec(&f.r);
    let sf: Vec<f64> = (0..m.n_fixed).map(|i| sys.R_fixed[i] - kv[i] - ar[i]).collect();
    let mut terms = vec![0.0; m.n_fixed];
    sys.K_fixed.entries.iter().for_each(|&(i, j, v)| terms[i] += (v * f.elastic[j]).abs());
    sys.A_fixed.entries.iter().for_each(|&(c, i, v)| terms[i] += (v * f.r[c]).abs());
    let mut out = vec![];
    for (k, c) in [[1.0, 0.0, 0.0], [-xc, 1.0, 0.0], [-yc, 0.0, 1.0]].into_iter().enumerate() {
        if (k == 1 && m.mirror.x) || (k == 2 && m.mirror.y) {
            continue;
        }
        let (pf, px) = m.rigid_motion_split(c);
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).collect::<Vec<f64>>();
        let sum = |v: Vec<f64>| v.iter().sum::<f64>();
        let abs = |v: Vec<f64>| v.iter().map(|x| x.abs()).sum::<f64>();
        let (apf, apx) = (sys.A.mul_vec(&pf), sys.A_fixed.mul_vec(&px));
        let a_phi: Vec<f64> = apf.iter().zip(&apx).map(|(a, b)| a + b).collect();
        let pile: Vec<f64> = sys
            .piles
            .iter()
            .filter(|p| p.row.is_none())
            .map(|p| {
                let head = sum(p.free.iter().map(|&(j, v)| v * pf[j]).collect())
                    + sum(p.fixed.iter().map(|&(j, v)| v * px[j]).collect());
                p.k * p.deflection(&f.elastic) * head
            })
            .collect();
        let imbalance = (sum(dot(&pf, &sys.R)) + sum(dot(&px, &sys.R_fixed))
            - sum(dot(&f.r, &a_phi))
            - pile.iter().sum::<f64>()
            - sum(dot(&px, &sf)))
            * copies;
        let work = abs(dot(&pf, &sys.R))
            + abs(dot(&px, &sys.R_fixed))
            + abs(dot(&f.r, &a_phi))
            + abs(dot(&px, &sf))
            + pile.iter().map(|x| x.abs()).sum::<f64>();
        let scale = (if k == 0 { p_s } else { p_s * l }).max(work * copies);
        let floor = SUPPORT_ROUNDOFF_GAMMA * f64::EPSILON * abs(dot(&px, &terms)) * copies;
        out.push((imbalance, imbalance.abs() / (scale + floor / CERT_BALANCE), floor / scale));
    }
    let (_, px) = m.rigid_motion_split([1.0, 0.0, 0.0]);
    (out, sum_of(&px, &sf) * copies)
}

fn sum_of(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Certified answers of small scenes with supports (clamped, simply supported; symmetric
/// parts), a tension pile near a support (a spring inside K whose head couples to supported
/// DOFs) and an off-origin outline: the certificate's balance equals the documented formula
/// evaluated term by term (to round-off of the sums), the answer balances, and the supports'
/// force is the load less the pressure resultant Σ rᵢ∫Hᵢ and the pile's force.
#[test]
fn balance_of_certified_answers_with_supports_and_piles_is_the_documented_sum() {
    let pile = "[[pile]]\nname = \"P\"\nat = [-0.8, 0.1]\nstiffness = 50.0\ntension = true\n";
    let cases = [
        plate("lx = 2.0\nly = 1.0", "symmetry = \"y\"\n[[support]]\nedge = \"x-\"\nkind = \"clamped\""),
        plate(
            "lx = 2.0\nly = 1.0",
            "[[support]]\nedge = \"x-\"\nkind = \"simple\"\n[[support]]\nedge = \"y+\"\nkind = \"simple\"",
        ),
        plate("lx = 2.0\nly = 1.0", &format!("[[support]]\nedge = \"x-\"\nkind = \"simple\"\n{pile}")),
        plate(
            "outline = [[1.0, 0.0], [3.0, 0.0], [3.0, 1.0], [1.0, 1.0]]",
            "[[support]]\nfrom = [1.0, 0.0]\nto = [1.0, 1.0]\nkind = \"simple\"",
        ),
    ];
    for (n, s) in cases.iter().enumerate() {
        let a = tensionless::run::analyse(s).unwrap_or_else(|e| panic!("case {n}: {e}"));
        let (b, support) = certificate::balance(&a.model, &a.system, &a.fields);
        let (doc, doc_support) = documented_balance(&a.model, &a.system, &a.fields);
        let motions = [Some(b.force), b.moment_y, b.moment_x];
        let got: Vec<f64> = motions.iter().flatten().copied().collect();
        assert_eq!(got.len(), doc.len(), "case {n}: the motions checked");
        let scale = b.total_load_scale * b.length_scale;
        for (g, d) in got.iter().zip(&doc) {
            assert!((g - d.0).abs() <= 1e-12 * scale, "case {n}: imbalance {g:e} vs {:e}", d.0);
        }
        let rel = doc.iter().fold(0.0_f64, |x, d| x.max(d.1));
        let floor = doc.iter().fold(0.0_f64, |x, d| x.max(d.2));
        assert!((b.relative - rel).abs() <= 1e-12, "case {n}: relative {:e} vs {rel:e}", b.relative);
        assert!(floor > 0.0, "case {n}: supports with v, r ≠ 0 have a round-off allowance");
        close(b.roundoff_floor, floor, 1e-12, &format!("case {n}: roundoff_floor"));
        assert!(b.relative <= CERT_BALANCE, "case {n}: certified, so balanced");
        close(support, doc_support, 1e-12, &format!("case {n}: support force"));
        let copies = a.model.mirror.copies();
        let pressure: f64 =
            a.fields.r.iter().zip(&a.system.weights).map(|(r, w)| r * w).sum::<f64>() * copies;
        let piles: f64 = a.system.pile_forces(&a.fields.elastic, &a.fields.r).iter().sum::<f64>() * copies;
        close(
            support,
            b.total_load_scale - pressure - piles,
            1e-9,
            &format!("case {n}: supports = load − pressure − piles"),
        );
    }
}

/// No external work at all — no load, no pressure, support forces that are exactly zero — but
/// support terms that are not: the support sum's round-off F > 0 has no scale S to be relative
/// to, and `roundoff_floor` (= F/S where S > 0, verification.md) is 0, not F/0 = ∞ (which a
/// result file could not even hold: JSON has no infinity). The state: the supported plate of
/// the test above with K_fixed cut to two entries a, b of one support row and an elastic state
/// v = (b, −a) on their columns, so the row's force a·b − b·a is exactly 0 (the products are
/// the same two floating-point numbers) while its terms sum to 2|ab|.
#[test]
fn balance_without_external_work_reports_a_zero_roundoff_floor() {
    let (m, mut sys) = supported_plate();
    let (dpn, wd) = (m.dofs_per_node, m.element.w_dof());
    let node = m.nodes.iter().position(|p| p[0] == -1.0 && p[1] == 0.0).unwrap();
    let row = m.fixed_index[node * dpn + wd].unwrap();
    let mut pair = sys.K_fixed.entries.iter().filter(|e| e.0 == row && e.2 != 0.0);
    let (&(_, j1, a), &(_, j2, b)) = (pair.next().unwrap(), pair.next().unwrap());
    assert_ne!(j1, j2, "two columns (the triplets of one row and column were summed)");
    sys.K_fixed.entries = vec![(row, j1, a), (row, j2, b)];
    sys.R.fill(0.0);
    sys.R_fixed.fill(0.0);
    let nc = sys.weights.len();
    let mut elastic = vec![0.0; m.n_free];
    (elastic[j1], elastic[j2]) = (b, -a);
    let f = Fields { u: elastic.clone(), r: vec![0.0; nc], g: vec![0.0; nc], elastic };
    let (out, support) = certificate::balance(&m, &sys, &f);
    assert_eq!((out.force, support, out.total_load_scale), (0.0, 0.0, 0.0), "{out:?}");
    assert_eq!(out.relative, 0.0, "an imbalance of 0 over F/1e-9 > 0");
    assert_eq!(
        out.roundoff_floor,
        0.0,
        "F = 64 ε · 2|ab| = {:e} but no scale S",
        128.0 * f64::EPSILON * (a * b).abs()
    );
}
