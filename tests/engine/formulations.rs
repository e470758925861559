// Silva, Silveira & Gonçalves (2001), §2.1–2.3: the three LCP formulations of the same
// discrete problem (eqs. 23–24) must give the same plate displacements, reactions and
// contact set (docs/method/formulations.md §7).
//
// TEST GOAL: formulation 1 (eq. 28), 2 (eq. 31, with rigid modes for free plates) and 3
//            (condensed saddle point) agree; the bilateral limit; homogeneity in the loads;
//            independence of the unit system through the LCP.
// SCENES:    free square plate of §3.3 (E = 10, t = 0.018, ν = 0.25, K = 1000) with an
//            eccentric point load (the plate lifts off), Mindlin and Kirchhoff, consistent and
//            lumped foundation; a simply supported strip like §3.1.
// TOLERANCE: round-off of the condensations: 1e-8 relative to each field's maximum (the
//            issue's bound; observed ~1e-12). Bilateral limit: 1e-10.

use crate::common::{ex33, rel_vec, scene};
use tensionless::assembly::System;
use tensionless::formulation::{bilateral, f1, f2, f3, Fields};
use tensionless::lcp::Settings;
use tensionless::model::Model;
use tensionless::scene::Scene;

fn all_three(s: &Scene) -> (Model, System, [Fields; 3]) {
    let model = Model::new(s);
    let sys = System::assemble(&model, s);
    let settings = Settings::default();
    let (bil, factor) = bilateral::solve(&model, &sys).expect("bilateral");
    let a = f1::solve(&sys, &settings).expect("f1").fields;
    let b = f2::solve(&model, &sys, &settings).expect("f2").fields;
    let c = f3::solve(&sys, &factor, &bil, &settings).expect("f3").fields;
    (model, sys, [a, b, c])
}

fn contact_set(f: &Fields, scale: f64) -> Vec<bool> {
    f.r.iter().map(|&r| r > 1e-9 * scale).collect()
}

fn assert_agree(f: &[Fields; 3], tol: f64, what: &str) {
    let rmax = f[1].r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for k in [0, 2] {
        assert!(
            rel_vec(&f[k].u, &f[1].u, 0.0) < tol,
            "{what}: u of F{} vs F2: {:.2e}",
            k + 1,
            rel_vec(&f[k].u, &f[1].u, 0.0)
        );
        assert!(
            rel_vec(&f[k].r, &f[1].r, 0.0) < tol,
            "{what}: r of F{} vs F2: {:.2e}",
            k + 1,
            rel_vec(&f[k].r, &f[1].r, 0.0)
        );
        assert_eq!(contact_set(&f[k], rmax), contact_set(&f[1], rmax), "{what}: contact set of F{}", k + 1);
    }
}

/// The §3.1-like strip: 10 × 1, t = 0.4, E = 1e6, ν = 0, simply supported ends, antisymmetric
/// end moments ±100 (the right part lifts off), with the given mesh and foundation sections.
fn strip(mesh: &str, foundation: &str) -> String {
    format!(
        r#"schema = 1
[plate]
theory = "mindlin"
lx = 10.0
ly = 1.0
thickness = 0.4
young = 1e6
poisson = 0.0
{mesh}
{foundation}
[[support]]
edge = "x-"
kind = "simple"
[[support]]
edge = "x+"
kind = "simple"
[[load]]
kind = "edge-moment"
edge = "x-"
moment = 100.0
[[load]]
kind = "edge-moment"
edge = "x+"
moment = -100.0
"#
    )
}

const ECCENTRIC: &str = "[[load]]\nkind = \"point\"\nx = 0.25\ny = 0.0\nforce = 1.0\n";

#[test]
fn silva2001_formulations_agree_free_plate() {
    for theory in ["mindlin", "kirchhoff"] {
        for interp in ["consistent", "lumped"] {
            let text = ex33(6, theory, "", ECCENTRIC)
                .replace("modulus = 0.082944", &format!("modulus = 0.082944\ninterpolation = \"{interp}\""));
            let s = scene(&text);
            let (model, _, f) = all_three(&s);
            assert_eq!(model.rigid_modes.len(), 2, "half plate (mirror y): w = 1 and w = x");
            let lifted = f[1].r.iter().filter(|&&r| r == 0.0).count();
            assert!(lifted > 0, "{theory}/{interp}: the plate should lift off somewhere");
            assert_agree(&f, 1e-8, &format!("{theory}/{interp}"));
        }
    }
}

#[test]
fn silva2001_formulations_agree_supported_strip() {
    // §3.1-like: simply supported ends, antisymmetric end moments, coarse 10 × 1 mesh.
    let text = strip("[mesh]\nnx = 10\nny = 1", "[foundation]\nmodel = \"winkler\"\nmodulus = 716.8");
    let s = scene(&text);
    let (model, _, f) = all_three(&s);
    assert!(model.rigid_modes.is_empty());
    assert!(f[1].r.contains(&0.0), "lift-off expected");
    assert_agree(&f, 1e-8, "strip");
}

#[test]
fn silva2001_bilateral_limit_and_homogeneity() {
    // A uniform load on a free plate: the bilateral solution is in compression everywhere.
    let text = ex33(6, "mindlin", "", "[[load]]\nkind = \"uniform\"\npressure = 1.0\n");
    let s = scene(&text);
    let model = Model::new(&s);
    let sys = System::assemble(&model, &s);
    let (bil, factor) = bilateral::solve(&model, &sys).expect("bilateral");
    assert!(bil.r.iter().all(|&r| r > 0.0));
    let settings = Settings::default();
    for (k, f) in [
        f1::solve(&sys, &settings).unwrap().fields,
        f2::solve(&model, &sys, &settings).unwrap().fields,
        f3::solve(&sys, &factor, &bil, &settings).unwrap().fields,
    ]
    .into_iter()
    .enumerate()
    {
        let (eu, er) = (rel_vec(&f.u, &bil.u, 0.0), rel_vec(&f.r, &bil.r, 0.0));
        println!("F{}: u {eu:.2e}, r {er:.2e}", k + 1);
        // F2 on a free plate solves the bordered LCP [P̃ −G G; Gᵀ 0 0; −Gᵀ 0 0] and recovers
        // u = X(R − Aᵀr) + Φα, where the pinned deflection X(…) and the rigid motion Φα nearly
        // cancel for this very flexible plate: its raw fields carry κ(M)·ε ≈ 1e-9 (the round-off
        // rung of the ladder with the bordered matrix's condition), not 1e-10.
        let tol = if k == 1 { 1e-8 } else { 1e-10 };
        assert!(eu < tol, "F{}: u: {eu:.2e}", k + 1);
        assert!(er < tol, "F{}: r: {er:.2e}", k + 1);
        // What the engine reports: the fields recomputed on the LCP's contact set by one sparse
        // solve (run.rs, `polish`): the bilateral solution to round-off, for every formulation.
        let active: Vec<bool> = f.r.iter().map(|&r| r > 0.0).collect();
        let (p, _) = tensionless::formulation::active_set_solve(&model, &sys, &active).unwrap();
        assert!(rel_vec(&p.u, &bil.u, 0.0) < 1e-10, "F{}: polished u", k + 1);
        assert!(rel_vec(&p.r, &bil.r, 0.0) < 1e-10, "F{}: polished r", k + 1);
    }
    // Homogeneity: loads × λ ⇒ u, r × λ with the same contact set.
    let lam = 3.7;
    let s1 = scene(&ex33(6, "mindlin", "", ECCENTRIC));
    let s2 = scene(&ex33(6, "mindlin", "", &ECCENTRIC.replace("force = 1.0", &format!("force = {lam}"))));
    let (_, _, a) = all_three(&s1);
    let (_, _, b) = all_three(&s2);
    for k in 0..3 {
        let ua: Vec<f64> = a[k].u.iter().map(|v| v * lam).collect();
        let ra: Vec<f64> = a[k].r.iter().map(|v| v * lam).collect();
        assert!(rel_vec(&b[k].u, &ua, 0.0) < 1e-8);
        assert!(rel_vec(&b[k].r, &ra, 0.0) < 1e-8);
        let rmax = ra.iter().fold(0.0f64, |m, v| m.max(*v));
        assert_eq!(contact_set(&b[k], rmax), contact_set(&Fields { r: ra.clone(), ..a[k].clone() }, rmax));
    }
}

/// SI-like against dimensionless: stiffnesses ×1e6 (E and K) and force ×1e6 leave w unchanged
/// and scale the reactions by 1e6; each formulation must find the same contact set without the
/// user choosing units (the paper, §3.1, had to choose them by hand).
#[test]
fn silva2001_unit_scaling_through_the_lcp() {
    let base = ex33(6, "mindlin", "", ECCENTRIC);
    let scaled = base
        .replace("young = 10.0", "young = 10.0e6")
        .replace("modulus = 0.082944", "modulus = 0.082944e6")
        .replace("force = 1.0", "force = 1.0e6");
    let (_, _, a) = all_three(&scene(&base));
    let (_, _, b) = all_three(&scene(&scaled));
    for k in 0..3 {
        assert!(rel_vec(&b[k].u, &a[k].u, 0.0) < 1e-8, "F{}: u", k + 1);
        let ra: Vec<f64> = a[k].r.iter().map(|v| v * 1e6).collect();
        assert!(rel_vec(&b[k].r, &ra, 0.0) < 1e-8, "F{}: r", k + 1);
        let rmax = ra.iter().fold(0.0f64, |m, v| m.max(*v));
        assert_eq!(
            contact_set(&b[k], rmax),
            contact_set(&Fields { r: ra.clone(), ..a[k].clone() }, rmax),
            "F{}: contact set",
            k + 1
        );
    }
}

/// Silva et al. (2001) §2.2 with the half-space of §3.2 (docs/method/foundations.md): T is
/// dense, and the three formulations must still agree. Free plate: the built-in
/// `ex32-point-g300` (γ = 300, the edge lifts off) on a coarse 6 × 6 full mesh (a quarter
/// modelled, 16 contact nodes, F1 of order 2·n_free + 16). Tolerance: round-off of the
/// condensations, 1e-8 as for the Winkler cases.
#[test]
fn silva2001_formulations_agree_half_space() {
    let mut s = Scene::from_toml_str(tensionless::scene::examples::get("ex32-point-g300").unwrap()).unwrap();
    s.mesh.nx = 6;
    s.mesh.ny = 6;
    let (model, _, f) = all_three(&s);
    assert_eq!(model.contact_nodes.len(), 16);
    assert!(f[1].r.contains(&0.0), "γ = 300, point load: the edge should lift off");
    assert_agree(&f, 1e-8, "half-space free plate");
}

/// The same with one constant pressure per element (docs/method/foundations.md §6), Galerkin and
/// collocated, on the half-space and on Winkler springs (ex33 with an eccentric load): 12 × 12
/// full mesh of ex32-point-g300 (36 pressure unknowns on the quarter, the edge lifts off).
/// Tolerance: round-off of the condensations, 1e-8 as above.
#[test]
fn silva2001_formulations_agree_constant_pressure() {
    use tensionless::scene::Pressure;
    for p in [Pressure::Constant, Pressure::ConstantCollocation] {
        let mut s =
            Scene::from_toml_str(tensionless::scene::examples::get("ex32-point-g300").unwrap()).unwrap();
        s.mesh.nx = 12;
        s.mesh.ny = 12;
        s.foundation = s.foundation.clone().with_pressure(p);
        let (model, sys, f) = all_three(&s);
        assert_eq!(sys.weights.len(), model.elements.len());
        assert_eq!(model.elements.len(), 36);
        assert!(f[1].r.contains(&0.0), "{p}: γ = 300, point load: the edge should lift off");
        assert_agree(&f, 1e-8, &format!("half-space, pressure {p}"));
        let w = scene(
            &ex33(6, "mindlin", "", ECCENTRIC)
                .replace("modulus = 0.082944", &format!("modulus = 0.082944\npressure = \"{p}\"")),
        );
        let (_, _, f) = all_three(&w);
        assert!(f[1].r.contains(&0.0), "{p}: the eccentric load lifts the plate");
        assert_agree(&f, 1e-8, &format!("Winkler, pressure {p}"));
    }
}

/// The formulation-2 LCP of a supported plate on the half-space is symmetric positive definite
/// (P = A K⁻¹ Aᵀ + T, eq. 31, K and T positive definite), so it is the KKT system of a convex QP:
/// Lemke and clarabel (run at tight tolerances) must agree. Scene: the §3.1 strip (simply
/// supported ends, antisymmetric end moments) on a half-space instead of springs, 10 × 2 Mindlin
/// elements. Tolerance: the solver rung, 1e-6 relative to max |z| and max |w|.
#[test]
fn silva2001_f2_half_space_lemke_vs_clarabel() {
    let text = strip(
        "[mesh]\nnx = 10\nny = 2\nsymmetry = \"none\"",
        "[foundation]\nmodel = \"half-space\"\nyoung = 500.0\npoisson = 0.3",
    );
    let s = scene(&text);
    let model = Model::new(&s);
    let sys = System::assemble(&model, &s);
    let out = f2::solve(&model, &sys, &Settings::default()).expect("f2");
    let lcp = out.lcp.expect("an LCP was built");
    let lemke = out.solution.expect("and solved");
    assert_eq!(lemke.status, tensionless::lcp::Status::Solved);
    let qp = tensionless::lcp::solve(&lcp, &Settings::with_solver(tensionless::lcp::SolverKind::Clarabel))
        .expect("symmetric M");
    assert_eq!(qp.status, tensionless::lcp::Status::Solved, "clarabel: {:?}", qp.certificate);
    let (ez, ew) = (rel_vec(&qp.z, &lemke.z, 0.0), rel_vec(&qp.w, &lemke.w, 0.0));
    println!(
        "F2 half-space strip: n = {}, lifted {}, clarabel vs Lemke: z {ez:.2e}, w {ew:.2e}",
        lcp.n(),
        lemke.z.iter().filter(|&&z| z == 0.0).count()
    );
    assert!(lemke.z.contains(&0.0), "the right end should lift off");
    assert!(ez < 1e-6 && ew < 1e-6, "z {ez:.2e}, w {ew:.2e}");
}

/// `lcp = "auto"` on a large LCP that is not a P-matrix (formulation 1 of a free plate, order
/// above `auto_lemke_max_n` = 800) goes to Lemke directly, not to block principal pivoting
/// first: BPP on such an LCP ran thousands of iterations, each a factorization (an order-1559
/// formulation-1 LCP took more than 5 minutes before the fallback; Lemke solves it in 2010
/// pivots, 3 s). Scene: the §3.3 plate, 10 × 10 Mindlin, eccentric load (half modelled).
#[test]
fn auto_solver_uses_lemke_for_large_non_p_matrix_lcps() {
    let s = scene(&ex33(10, "mindlin", "[solver]\nformulation = 1", ECCENTRIC));
    let a = tensionless::run::analyse(&s).expect("certified");
    let sol = a.outcome.as_ref().and_then(|o| o.solution.as_ref()).expect("an LCP was solved");
    let n = a.outcome.as_ref().unwrap().lcp.as_ref().unwrap().n();
    assert!(n > Settings::default().auto_lemke_max_n, "order {n} must exceed the auto threshold");
    assert_eq!(sol.solver, tensionless::lcp::SolverKind::Lemke);
    assert!(sol.info.fallback.is_none(), "no BPP attempt before Lemke");
    assert!(a.reason.contains("not a P-matrix"), "{}", a.reason);
}

/// GOAL: formulation 2's contact matrix $\tilde P = A K^+ A^\top + T$ (eq. 31), formed as the
/// Schur complement of one sparse $LDL^\top$ with the contact rows last plus a rank-2m
/// correction for the rigid modes (`f2::contact_matrix`, docs/method/formulations.md), equals
/// its definition column by column: $K^+$ (`f2::PinnedInverse::apply`, the pinned Cholesky
/// factor with one step of refinement and the projection) applied to each column of $A^\top$.
///
/// SCENES: the differential fuzzer's generator (2 … 12 elements per side, Mindlin Q8 and
/// Kirchhoff BFS, Winkler consistent and lumped and the elastic half-space, free and supported
/// plates), the first 60 valid ones with contact nodes.
///
/// TOLERANCE: 100 κ(K) ε of max |P̃| (κ on the complement of the rigid modes, from K's dense
/// eigenvalues): two computations of one matrix by backward-stable factorizations of K differ
/// by a modest multiple of κ(K) ε (the round-off ladder's bound for one linear system solved
/// two ways; the fuzzer's plates reach κ = 4.5e8). Observed: at most 22 κ ε, on a free plate
/// where the rigid-mode correction removes terms of the pinned inverse's size.
#[test]
fn contact_matrix_schur_complement_equals_column_solves() {
    use tensionless::fuzz::gen::{generate, scene_seed, GenOptions};
    use tensionless::scene::FoundationModel;
    const WANTED: usize = 60;
    let (mut compared, mut free, mut half_space, mut worst) = (0, 0, 0, 0.0_f64);
    for index in 0..2_000u64 {
        if compared >= WANTED {
            break;
        }
        let scene: Scene = generate(scene_seed(0x5c40_0c0f_0000_0001, index), &GenOptions::default());
        if scene.validate().is_err() || scene.foundation.model == FoundationModel::None {
            continue;
        }
        let model = Model::new(&scene);
        let sys = System::assemble(&model, &scene);
        let nc = sys.T.nrows;
        if nc == 0 || sys.T_op.is_some() {
            continue;
        }
        let x = f2::PinnedInverse::new(&model, &sys).expect("K factorizes");
        let p = f2::contact_matrix(&model, &sys, &x).expect("the Schur complement");
        let t = sys.T.to_dense();
        let mut max_p = 0.0_f64;
        let mut max_d = 0.0_f64;
        for j in 0..nc {
            let mut e = vec![0.0; nc];
            e[j] = 1.0;
            let col = sys.A.mul_vec(&x.apply(&sys.A.tmul_vec(&e)));
            for i in 0..nc {
                let reference = col[i] + t[(i, j)];
                max_p = max_p.max(reference.abs());
                max_d = max_d.max((p[(i, j)] - reference).abs());
            }
        }
        let d = max_d / max_p;
        // κ(K) on the complement of its null space (the rigid modes), by dense eigenvalues
        let ev = sys.K.to_dense().self_adjoint_eigenvalues(faer::Side::Lower).expect("eigenvalues");
        let pos: Vec<f64> = ev.iter().copied().filter(|&v| v > 1e-9 * ev[ev.len() - 1]).collect();
        let kappa = pos[pos.len() - 1] / pos[0];
        let ratio = d / (kappa * f64::EPSILON);
        assert!(
            ratio < 100.0,
            "scene {index}: Schur complement and column solves differ by {d:.2e} of max |P| = {ratio:.1} κ(K) ε"
        );
        worst = worst.max(ratio);
        compared += 1;
        free += usize::from(!model.rigid_modes.is_empty());
        half_space += usize::from(scene.foundation.model == FoundationModel::HalfSpace);
    }
    println!("compared {compared} scenes ({free} free plates, {half_space} on a half-space), worst {worst:.1} κ(K) ε");
    assert_eq!(compared, WANTED);
    assert!(free >= 10 && half_space >= 5, "{free} free plates, {half_space} half-space scenes");
}

/// Real geometry (issue 23): the three formulations agree on an L-shaped plate with an
/// opening, a thickened zone, a soil zone and a graded mesh — Mindlin and Kirchhoff, consistent,
/// lumped and constant pressures, free and with a supported stretch of the outline — and the
/// sparse active-set solver and BPP reach the same contact set. The §3.3 plate's material
/// (E = 10, t = 0.018, ν = 0.25) on an L of side 1 with arms 0.5, k = 0.082944, an eccentric
/// point load (lift-off). Tolerance: round-off of the condensations, 1e-8 as above.
#[test]
fn formulations_agree_on_an_l_with_an_opening_and_zones() {
    use tensionless::run::{analyse_with, Options};
    use tensionless::scene::{FormulationChoice, LcpChoice};
    let base = |theory: &str, foundation: &str, extra: &str| {
        format!(
            r#"schema = 1
[plate]
theory = "{theory}"
outline = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.5], [0.5, 0.5], [0.5, 1.0], [0.0, 1.0]]
thickness = 0.018
young = 10.0
poisson = 0.25
[[opening]]
outline = [[0.125, 0.625], [0.25, 0.625], [0.25, 0.75], [0.125, 0.75]]
[[zone]]
outline = [[0.0, 0.0], [0.5, 0.0], [0.5, 0.5], [0.0, 0.5]]
thickness = 0.024
[mesh]
size = 0.125
[[mesh.refine]]
outline = [[0.0, 0.0], [0.25, 0.0], [0.25, 0.25], [0.0, 0.25]]
size = 0.0625
[foundation]
model = "winkler"
modulus = 0.082944
{foundation}
[[foundation.zone]]
outline = [[0.5, 0.0], [1.0, 0.0], [1.0, 0.5], [0.5, 0.5]]
modulus = 0.3
{extra}
[[load]]
kind = "point"
x = 0.125
y = 0.125
force = 1.0
"#
        )
    };
    let support = "[[support]]\nfrom = [0.0, 1.0]\nto = [0.5, 1.0]\nkind = \"simple\"\n";
    for theory in ["mindlin", "kirchhoff"] {
        for foundation in
            ["interpolation = \"consistent\"", "interpolation = \"lumped\"", "pressure = \"constant\""]
        {
            for extra in ["", support] {
                let what = format!(
                    "{theory}, {foundation}, {}",
                    if extra.is_empty() { "free" } else { "supported stretch" }
                );
                let s = scene(&base(theory, foundation, extra));
                let (model, _, f) = all_three(&s);
                assert!(
                    model.elements.len() < model.nx * model.ny,
                    "{what}: the L and the opening remove cells"
                );
                assert!(f[1].r.contains(&0.0), "{what}: the plate lifts off");
                assert_agree(&f, 1e-8, &what);
                // the sparse active set and BPP: the same contact set as formulation 2 (Lemke's)
                if !foundation.contains("consistent") {
                    continue;
                }
                let rmax = f[1].r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for lcp in [LcpChoice::ActiveSet, LcpChoice::Bpp] {
                    let formulation = if lcp == LcpChoice::ActiveSet {
                        FormulationChoice::Auto
                    } else {
                        FormulationChoice::F2
                    };
                    let t = s.clone().with_solver(formulation, lcp);
                    let a = analyse_with(&t, &Options::default())
                        .unwrap_or_else(|e| panic!("{what}, {lcp}: {e}"));
                    assert_eq!(
                        contact_set(&a.fields, rmax),
                        contact_set(&f[1], rmax),
                        "{what}, {lcp}: contact set"
                    );
                    assert!(rel_vec(&a.fields.u, &f[1].u, 0.0) < 1e-8, "{what}, {lcp}: u");
                }
            }
        }
    }
}

/// Real geometry on the half-space (issue 23): the three formulations agree on a graded L with
/// an opening (the pair sum over plate cells of unequal sizes, eq. 22), Galerkin bilinear and
/// constant pressures. Tolerance: round-off of the condensations, 1e-8 as above.
#[test]
fn formulations_agree_on_a_graded_l_on_the_half_space() {
    for pressure in ["bilinear", "constant"] {
        let s = scene(&format!(
            r#"schema = 1
[plate]
theory = "kirchhoff"
outline = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]]
thickness = 0.02
young = 1466250.0
poisson = 0.15
[[opening]]
outline = [[0.25, 0.25], [0.5, 0.25], [0.5, 0.5], [0.25, 0.5]]
[mesh]
size = 0.25
[[mesh.refine]]
outline = [[1.25, 0.25], [1.75, 0.25], [1.75, 0.75], [1.25, 0.75]]
size = 0.125
[foundation]
model = "half-space"
young = 93.84
poisson = 0.15
pressure = "{pressure}"
[[load]]
kind = "point"
x = 1.5
y = 0.5
force = 1.0
"#
        ));
        let (model, _, f) = all_three(&s);
        assert!(model.xs.uniform.is_none(), "a graded grid");
        assert!(f[1].r.contains(&0.0), "{pressure}: the plate lifts off");
        assert_agree(&f, 1e-8, &format!("graded L on the half-space, {pressure}"));
    }
}
