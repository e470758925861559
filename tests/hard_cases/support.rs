//! What every hard case measures and checks: the run-time certificate against the issue's
//! thresholds, the LCP solver's numbers (pivots, its own backward error, the scaling it
//! applied), a condition estimate of the LCP matrix, and one table row printed per case
//! (`cargo test --release --test hard_cases -- --nocapture | grep '^| '` gives the table of
//! docs/robustness.md).

use faer::{Mat, Side};
use tensionless::formulation::{Fields, Formulation};
use tensionless::lcp::{self, Basic, Lcp, Settings, Solution, SolverKind, Status};
use tensionless::run::{analyse, Analysis};
use tensionless::scene::{FormulationChoice, LcpChoice, Scene};

/// The acceptance thresholds (stricter than the engine's own CERT_* limits, which
/// refuse a solution; these are what a hard case must reach): complementarity relative to
/// max r · max ĝ, signs relative to max r and max ĝ, equilibrium as a normwise backward error.
pub const COMPLEMENTARITY: f64 = 1e-10;
pub const SIGN: f64 = 1e-12;
pub const EQUILIBRIUM: f64 = 1e-9;

/// The scene with an explicit formulation and LCP solver.
pub fn with_solver(s: &Scene, f: FormulationChoice, lcp: LcpChoice) -> Scene {
    s.clone().with_solver(f, lcp)
}

/// Analyse with formulation `f` (auto LCP solver); panics with the engine's error.
pub fn analyse_f(s: &Scene, f: FormulationChoice, what: &str) -> Analysis {
    analyse(&with_solver(s, f, LcpChoice::Auto)).unwrap_or_else(|e| panic!("{what}: {e}"))
}

/// The numbers one case records.
#[derive(Debug, Clone)]
pub struct Measured {
    pub formulation: String,
    pub solver: String,
    pub order: usize,
    pub pivots: usize,
    /// engine certificate, relative (what the result JSON reports as certificate_relative)
    pub complementarity: f64,
    pub min_z: f64,
    pub min_w: f64,
    pub equilibrium: f64,
    /// engine certificate, absolute (user units)
    #[allow(dead_code)]
    pub complementarity_abs: f64,
    #[allow(dead_code)]
    pub equilibrium_abs: f64,
    /// the LCP solver's own unit-free backward error (lcp::Certificate::relative_error)
    pub lcp_error: f64,
    /// κ₂ of the terminal principal block M_αα (α: z basic), raw and after the equilibration
    pub kappa_basis: f64,
    pub kappa_basis_eq: f64,
    /// κ₂ of M (for a free plate: of its range; for F2's bordered matrix: of P̃)
    pub kappa_m: f64,
    /// the equilibration Lemke applied: range of the power-of-two factors D and σ
    pub scaling: String,
    /// condition of the stiffness systems ([`kappa_stiffness`])
    pub kappa_b: f64,
}

/// Assert the certificate thresholds on an analysis and collect its numbers.
pub fn certified(a: &Analysis, what: &str) -> Measured {
    let r = &a.relative;
    assert!(
        r.complementarity <= COMPLEMENTARITY,
        "{what}: complementarity {:.3e} > {COMPLEMENTARITY:.0e}",
        r.complementarity
    );
    assert!(r.min_z >= -SIGN, "{what}: min reaction {:.3e} < −{SIGN:.0e}", r.min_z);
    assert!(r.min_w >= -SIGN, "{what}: min gap {:.3e} < −{SIGN:.0e}", r.min_w);
    assert!(r.equilibrium <= EQUILIBRIUM, "{what}: equilibrium {:.3e} > {EQUILIBRIUM:.0e}", r.equilibrium);
    // the same check on the raw fields of the reaction/gap as the engine recomputed them
    // gaps against the displacement scale, as the engine does (src/run.rs `certify`): with the
    // plate in contact everywhere the gaps are round-off, and round-off relative to itself is O(1)
    let (rmax, gmax) = (inf(&a.fields.r), inf(&gaps(a)).max(a.system.nodal_deflection_max(&a.fields.u)));
    assert!(a.fields.r.iter().all(|&v| v >= -SIGN * rmax), "{what}: a negative reaction");
    assert!(gaps(a).iter().all(|&v| v >= -SIGN * gmax), "{what}: a negative gap");
    let mut m = Measured {
        formulation: a.formulation.map_or("–".into(), |f| format!("F{}", f.number())),
        solver: "none".into(),
        order: 0,
        pivots: 0,
        complementarity: r.complementarity,
        min_z: r.min_z,
        min_w: r.min_w,
        equilibrium: r.equilibrium,
        complementarity_abs: a.certificate.complementarity,
        equilibrium_abs: a.certificate.equilibrium,
        lcp_error: f64::NAN,
        kappa_basis: f64::NAN,
        kappa_basis_eq: f64::NAN,
        kappa_m: f64::NAN,
        scaling: "–".into(),
        kappa_b: f64::NAN,
    };
    if let Some(o) = &a.outcome {
        let sol = o.solution.as_ref().expect("an LCP outcome carries its solution");
        let lcp = o.lcp.as_ref().expect("an LCP outcome carries its LCP");
        assert_eq!(sol.status, Status::Solved, "{what}: {}", sol.info.diagnosis);
        m.solver = sol.solver.as_str().into();
        m.order = lcp.n();
        m.pivots = sol.pivots;
        m.lcp_error = sol.certificate.relative_error;
        let c = condition(lcp, sol, a.formulation == Some(Formulation::F3), a.model.rigid_modes.len());
        m.kappa_basis = c.0;
        m.kappa_basis_eq = c.1;
        m.kappa_m = c.2;
        m.scaling = scaling_of(sol);
    }
    m
}

/// The nodal gap ĝᵢ = gᵢ / ∫Hᵢ the certificate uses.
pub fn gaps(a: &Analysis) -> Vec<f64> {
    a.fields.g.iter().zip(&a.system.weights).map(|(g, w)| g / w).collect()
}

pub fn inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// The contact set: nodes whose reaction exceeds 1e-12 of the largest (the polish in run.rs
/// keeps nodes above 1e-14; 1e-12 leaves room for round-off between equivalent runs).
pub fn contact_set(f: &Fields) -> Vec<bool> {
    let rmax = inf(&f.r);
    f.r.iter().map(|&r| r > 1e-12 * rmax).collect()
}

fn symmetric(m: &Mat<f64>) -> bool {
    let n = m.nrows();
    (0..n).all(|j| (0..j).all(|i| m[(i, j)] == m[(j, i)]))
}

/// Singular values (or |eigenvalues| for a symmetric matrix), descending.
fn spectrum(m: &Mat<f64>) -> Vec<f64> {
    if m.nrows() == 0 {
        return Vec::new();
    }
    let mut s: Vec<f64> = if symmetric(m) {
        m.self_adjoint_eigenvalues(Side::Lower).expect("eigenvalues").iter().map(|v| v.abs()).collect()
    } else {
        m.singular_values().expect("singular values")
    };
    s.sort_by(|a, b| b.partial_cmp(a).unwrap());
    s
}

/// κ₂ from a descending spectrum, ignoring the `null` smallest values (a known null space).
fn kappa(s: &[f64], null: usize) -> f64 {
    if s.len() <= null {
        return f64::NAN;
    }
    s[0] / s[s.len() - 1 - null]
}

fn principal(m: &Mat<f64>, idx: &[usize]) -> Mat<f64> {
    Mat::from_fn(idx.len(), idx.len(), |i, j| m[(idx[i], idx[j])])
}

/// (κ(M_αα), κ(D M D)_αα, κ(M)) with α the z-basic indices of the terminal basis.
fn condition(lcp: &Lcp, sol: &Solution, f3: bool, rigid: usize) -> (f64, f64, f64) {
    let alpha: Vec<usize> = match &sol.info.basis {
        Some(b) => (0..b.len()).filter(|&i| b[i] == Basic::Z).collect(),
        None => (0..lcp.n()).filter(|&i| sol.z[i] > 0.0).collect(),
    };
    let mab = principal(&lcp.m, &alpha);
    let kb = kappa(&spectrum(&mab), 0);
    let kb_eq = match &sol.info.scaling {
        Some(sc) => {
            let scaled = Mat::from_fn(alpha.len(), alpha.len(), |i, j| {
                sc.row[alpha[i]] * mab[(i, j)] * sc.col[alpha[j]]
            });
            kappa(&spectrum(&scaled), 0)
        }
        None => kb,
    };
    let km = if symmetric(&lcp.m) {
        // formulation 3 of a plate with m rigid modes: M is PSD with null space A Φ
        kappa(&spectrum(&lcp.m), if f3 { rigid } else { 0 })
    } else {
        // formulation 2 of a free plate: the bordered matrix; report its block P̃
        let nc = lcp.n() - 2 * rigid;
        let all: Vec<usize> = (0..nc).collect();
        kappa(&spectrum(&principal(&lcp.m, &all)), 0)
    };
    (kb, kb_eq, km)
}

fn scaling_of(sol: &Solution) -> String {
    match &sol.info.scaling {
        Some(sc) => {
            let e = |v: f64| v.log2().round() as i64;
            let lo = sc.row.iter().chain(&sc.col).map(|&v| e(v)).min().unwrap_or(0);
            let hi = sc.row.iter().chain(&sc.col).map(|&v| e(v)).max().unwrap_or(0);
            format!("D∈2^[{lo},{hi}] σ=2^{}", e(sc.q_scale))
        }
        None => "none".into(),
    }
}

/// Re-solve an LCP with another solver; it must be solved.
pub fn resolve(lcp: &Lcp, solver: SolverKind, what: &str) -> Solution {
    let s = lcp::solve(lcp, &Settings::with_solver(solver)).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert_eq!(s.status, Status::Solved, "{what}: {solver} ended {}: {}", s.status, s.info.diagnosis);
    s
}

/// max_i |a_i − b_i| / ‖b‖∞
pub fn rel_inf(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let d = a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    let s = inf(b);
    if s == 0.0 {
        d
    } else {
        d / s
    }
}

/// One row of the robustness table (printed with `--nocapture`).
pub fn row(case: &str, m: &Measured, reference: &str, error: f64, tol: f64) {
    let k = |v: f64| if v.is_nan() { "–".to_string() } else { format!("{v:.1e}") };
    println!(
        "| {case} | {} | {} | {} | {} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {} | {} | {} | {} | {} | {} | {} | {error:.1e} | {tol:.1e} |",
        m.formulation,
        m.solver,
        m.order,
        m.pivots,
        m.complementarity,
        m.min_z,
        m.min_w,
        m.equilibrium,
        k(m.lcp_error),
        k(m.kappa_m),
        k(m.kappa_basis),
        k(m.kappa_basis_eq),
        k(m.kappa_b),
        m.scaling,
        reference,
    );
}

// ---------------------------------------------------------------------------------------------
// Scenes and references shared by the cases.

use tensionless::assembly::System;
use tensionless::formulation::{bilateral, f1, f2, f3};
use tensionless::model::Model;
use tensionless::scene::{Foundation, Load, Mesh, Plate, Symmetry, Theory};

/// Flexural rigidity of the paper's §3.3 plate (E = 10, t = 0.018, ν = 0.25).
pub const D33: f64 = 10.0 * 0.018 * 0.018 * 0.018 / (12.0 * (1.0 - 0.0625));

/// The §3.3 free square plate (side 1, a = 0.5, ν = 0.25) with rigidity D33 at thickness `t`
/// (E chosen to keep D), Winkler modulus from the relative stiffness k = K a⁴ / D.
pub fn free_plate(theory: Theory, nx: usize, t: f64, k_rel: f64, sym: Symmetry, loads: &[Load]) -> Scene {
    let young = D33 * 12.0 * (1.0 - 0.0625) / (t * t * t);
    let plate = match theory {
        Theory::Mindlin => Plate::mindlin(1.0, 1.0, t, young, 0.25),
        Theory::Kirchhoff => Plate::kirchhoff(1.0, 1.0, t, young, 0.25),
    };
    let modulus = k_rel * D33 / 0.0625;
    let mut s = Scene::new(plate, Mesh::new(nx, nx).with_symmetry(sym), Foundation::winkler(modulus));
    for l in loads {
        s = s.with_load(l.clone());
    }
    s
}

/// One LCP formulation solved directly (bypassing the engine's "LCP skipped" shortcut).
pub struct Direct {
    pub f: u8,
    pub fields: Fields,
    pub lcp: Lcp,
    pub solution: Solution,
}

/// Solve the scene's LCP by the formulations listed (1, 2, 3) with the default LCP settings.
pub fn direct(s: &Scene, which: &[u8]) -> Vec<Direct> {
    let model = Model::new(s);
    let sys = System::assemble(&model, s);
    let settings = Settings::default();
    let (bil, factor) = bilateral::solve(&model, &sys).expect("bilateral");
    which
        .iter()
        .map(|&f| {
            let o = match f {
                1 => f1::solve(&sys, &settings),
                2 => f2::solve(&model, &sys, &settings),
                _ => f3::solve(&sys, &factor, &bil, &settings),
            }
            .unwrap_or_else(|e| panic!("formulation {f}: {e}"));
            let solution = o.solution.expect("solution");
            assert_eq!(solution.status, Status::Solved, "F{f}: {}", solution.info.diagnosis);
            Direct { f, fields: o.fields, lcp: o.lcp.expect("lcp"), solution }
        })
        .collect()
}

/// Condition estimate of the systems the formulations solve: the larger of κ₂ of the bilateral
/// stiffness K_b = K + Aᵀ T⁻¹ A (F3 and the polish factor its saddle-point form) and of the
/// plate stiffness K on the complement of the rigid modes (F2 factors the pinned K), both
/// scaled by the same Jacobi equilibration diag(K_b)^(-1/2) as the sparse factorizations;
/// dense, for at most `MAX_DENSE_KAPPA` DOFs (else NaN).
pub const MAX_DENSE_KAPPA: usize = 1500;
pub fn kappa_stiffness(s: &Scene) -> f64 {
    let model = Model::new(s);
    if model.n_free > MAX_DENSE_KAPPA {
        return f64::NAN;
    }
    let sys = System::assemble(&model, s);
    let t = tensionless::sparse::Factor::cholesky(&sys.T, "T").expect("T is SPD");
    let a = sys.A.to_dense();
    let mut tia = a.clone();
    t.solve_mat(&mut tia);
    let kb = sys.K.to_dense() + a.transpose() * &tia;
    let n = kb.nrows();
    let d: Vec<f64> = (0..n).map(|i| 1.0 / kb[(i, i)].sqrt()).collect();
    let sym = Mat::from_fn(n, n, |i, j| 0.5 * d[i] * d[j] * (kb[(i, j)] + kb[(j, i)]));
    let kappa_b = kappa(&spectrum(&sym), 0);
    // formulation 2 solves with the pinned K instead: its condition is that of K on the
    // complement of the rigid modes (the m smallest eigenvalues are round-off zeros)
    let k = sys.K.to_dense();
    let ks = Mat::from_fn(n, n, |i, j| 0.5 * d[i] * d[j] * (k[(i, j)] + k[(j, i)]));
    kappa_b.max(kappa(&spectrum(&ks), model.rigid_modes.len()))
}

/// The round-off rung of the tolerance ladder for two routes through the same discrete
/// problem: n·ε·κ with n the LCP order and κ that of the physical system (kappa_stiffness),
/// never below the 1e-8.
pub fn roundoff_tol(n: usize, kappa_b: f64) -> f64 {
    if kappa_b.is_nan() {
        1e-8
    } else {
        (n.max(1) as f64 * f64::EPSILON * kappa_b).max(1e-8)
    }
}

/// Compare the engine's analysis with the other formulations solved directly; returns the
/// worst disagreement and a label of the reference.
pub fn against_formulations(s: &Scene, a: &Analysis, which: &[u8], what: &str) -> (f64, String) {
    let mut worst = 0.0f64;
    let mut names = Vec::new();
    for d in direct(s, which) {
        // each direct solve also carries the LCP solver's certificate
        assert!(d.solution.certificate.relative_error <= 1e-9, "{what}: F{} LCP certificate", d.f);
        let w = format!("{what} F{}", d.f);
        assert_eq!(contact_set(&d.fields), contact_set(&a.fields), "{w}: contact sets differ");
        worst = worst.max(rel_inf(&d.fields.r, &a.fields.r));
        // u is unique only if the contact set restrains the rigid modes; otherwise (e.g. one
        // node in contact: the plate may tilt about it) two solutions differ by a rigid motion,
        // so compare u modulo span Φ (the reactions are unique either way).
        let (du, note): (Vec<f64>, &str) =
            if tensionless::run::contact_restrains_rigid_modes(&a.model, &a.system, &a.fields.r) {
                (d.fields.u.iter().zip(&a.fields.u).map(|(x, y)| x - y).collect(), "")
            } else {
                (modulo_rigid(&a.model, &d.fields.u, &a.fields.u), " (u mod rigid tilt)")
            };
        worst = worst.max(inf(&du) / inf(&a.fields.u));
        names.push(format!("F{}{note}", d.f));
    }
    (worst, names.join("+"))
}

/// A probe's (w, reaction) from the report of an analysis.
pub fn probes(s: &Scene, a: &Analysis) -> Vec<(String, f64, f64)> {
    let r = tensionless::run::report(s, a);
    r.probes.iter().map(|(k, p)| (k.clone(), p.w, p.reaction)).collect()
}

/// Assert the case's agreement with its reference and print the row.
pub fn finish(case: &str, m: &Measured, reference: &str, error: f64, tol: f64) {
    assert!(tol <= 1e-2, "{case}: no tolerance above the issue's loosest (1 %)");
    row(case, m, reference, error, tol);
    assert!(error <= tol, "{case}: disagreement with {reference} {error:.3e} > {tol:.0e}");
}

/// Record κ(K_b) in the case's numbers and return its round-off tolerance (n_c·ε·κ, ≥ 1e-8).
pub fn ladder(m: &mut Measured, s: &Scene, a: &Analysis) -> f64 {
    m.kappa_b = kappa_stiffness(s);
    roundoff_tol(a.fields.r.len(), m.kappa_b)
}

/// a − b with its component in span Φ removed (Φ orthonormal).
pub fn modulo_rigid(model: &Model, a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    for phi in &model.rigid_modes {
        let c: f64 = phi.iter().zip(&d).map(|(p, x)| p * x).sum();
        for (x, p) in d.iter_mut().zip(phi) {
            *x -= c * p;
        }
    }
    d
}
