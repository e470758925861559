// Tiny contact zones, degenerate and tied LCPs, eccentric loads near the edge, fine meshes.

use crate::support::*;
use tensionless::assembly::System;
use tensionless::formulation::bilateral;
use tensionless::lcp::{Settings, SolverKind};
use tensionless::model::Model;
use tensionless::scene::{examples, FormulationChoice, LcpChoice, Load, Scene, Symmetry, Theory};

// SOURCE/GOAL: issue 6 — point loads at an edge midpoint and at a corner of a free plate
//              (tiny contact zones). ON the edge or corner the problem has NO solution, in the
//              continuum as well as discretely: moment balance about the edge line x = 0.5 asks
//              ∫ p (0.5 − x) dA = P (0.5 − x_P) = 0 with p ≥ 0, so p = 0 a.e., which cannot carry
//              P. Discretely the pressure is bilinear on the vertices, and the resultant of
//              rᵢ ≥ 0 can only reach the convex hull of the centroids of the vertex hat
//              functions: 0.5 − h/3 from the centre on each axis. So the exact edge and corner
//              loads must be refused by the existence test (Error::IllPosed), and the feasible cases
//              with the tiniest contact zones are the loads half an element inside: at
//              (0.5 − h/2, 0) and (0.5 − h/2, 0.5 − h/2).
// MESH:        Q8 12 × 12 (h = 1/12); edge: symmetry auto (half plate); corner: full plate.
// PARAMETERS:  §3.3 plate (E = 10, t = 0.018, ν = 0.25), k = K a⁴/D = 1000, P = 1.
// REFERENCE:   formulations 2 and 3 solved directly, and a re-solve of the engine's LCP by BPP;
//              round-off ladder, n_c·ε·κ(K) ≥ 1e-8.
#[test]
fn point_loads_at_edge_and_corner() {
    let h = 1.0 / 12.0;
    let inside = 0.5 - h / 2.0;
    for (name, x, y) in [("edge midpoint", 0.5, 0.0), ("corner", 0.5, 0.5)] {
        let s = free_plate(Theory::Mindlin, 12, 0.018, 1e3, Symmetry::Auto, &[Load::point(x, y, 1.0)]);
        match tensionless::run::analyse(&s) {
            Err(tensionless::Error::IllPosed(msg)) => {
                assert!(msg.contains("outside the cone of the nodal pressure resultants"), "{name}: {msg}");
                println!("| point load ON the {name} | ill-posed: the existence test proves no p ≥ 0 balances it | {msg} |");
            }
            Err(e) => panic!("{name}: wrong error {e:?}"),
            Ok(_) => panic!("{name}: a load on the boundary of a free plate has no equilibrium"),
        }
    }
    for (name, x, y) in [("edge midpoint − h/2", inside, 0.0), ("corner − h/2 (diagonal)", inside, inside)]
    {
        let s = free_plate(Theory::Mindlin, 12, 0.018, 1e3, Symmetry::Auto, &[Load::point(x, y, 1.0)]);
        let a = analyse_f(&s, FormulationChoice::Auto, name);
        let mut m = certified(&a, name);
        let tol = ladder(&mut m, &s, &a);
        let in_contact = contact_set(&a.fields).iter().filter(|&&c| c).count();
        assert!(in_contact < a.fields.r.len() / 4, "{name}: the contact zone should be small ({in_contact})");
        let (mut err, mut refs) = against_formulations(&s, &a, &[2, 3], name);
        let o = a.outcome.as_ref().expect("an LCP");
        let sol = resolve(o.lcp.as_ref().unwrap(), SolverKind::Bpp, name);
        err = err.max(rel_inf(&sol.z, &o.solution.as_ref().unwrap().z));
        refs += "+BPP";
        finish(&format!("point load at {name} ({in_contact} nodes in contact)"), &m, &refs, err, tol);
    }
}

// SOURCE/GOAL: issue 6 — free plates (rigid-body modes) under loads close to the edge: the
//              contact zone shrinks to a strip along the loaded edge. The discrete limit of a
//              feasible resultant is e* = 0.5 − h/3 (see the edge/corner case above): e = 0.45,
//              0.5 − h/2 and 0.5 − 0.34 h (1 % of h inside the limit: nearly all the pressure on
//              the edge nodes, the most nearly infeasible LCP) must be solved; e = 0.5 − 0.32 h
//              (just outside) must be refused as ill-posed by Lemke's ray.
// MESH:        Q8 and BFS 12 × 12, symmetry auto (half plate); F1 also on Q8 8 × 8.
// PARAMETERS:  §3.3 plate, k = 1000, P = 1 at (e, 0).
// REFERENCE:   formulations 2 and 3 (and 1 on 8 × 8) solved directly; round-off ladder, n_c·ε·κ(K) ≥ 1e-8.
#[test]
fn eccentric_loads_near_the_edge() {
    for (theory, nx, refs) in [
        (Theory::Mindlin, 12usize, &[2u8, 3][..]),
        (Theory::Kirchhoff, 12, &[2, 3][..]),
        (Theory::Mindlin, 8, &[1, 2, 3][..]),
    ] {
        let h = 1.0 / nx as f64;
        for (label, e) in [("0.45", 0.45), ("0.5−h/2", 0.5 - h / 2.0), ("0.5−0.34h", 0.5 - 0.34 * h)] {
            let what = format!("{theory:?} {nx}x{nx} e={label}");
            let s = free_plate(theory, nx, 0.018, 1e3, Symmetry::Auto, &[Load::point(e, 0.0, 1.0)]);
            let a = analyse_f(&s, FormulationChoice::Auto, &what);
            let mut m = certified(&a, &what);
            let tol = ladder(&mut m, &s, &a);
            let (err, r) = against_formulations(&s, &a, refs, &what);
            finish(&format!("eccentric P at x={label}, {theory:?} {nx}×{nx}"), &m, &r, err, tol);
        }
        let s = free_plate(theory, nx, 0.018, 1e3, Symmetry::Auto, &[Load::point(0.5 - 0.32 * h, 0.0, 1.0)]);
        match tensionless::run::analyse(&s) {
            Err(tensionless::Error::IllPosed(msg)) => {
                assert!(msg.contains("outside the cone of the nodal pressure resultants"), "{msg}")
            }
            Err(e) => panic!("e = 0.5 − 0.32 h: wrong error {e:?}"),
            Ok(_) => panic!("{theory:?} {nx}: e = 0.5 − 0.32 h is beyond the discrete limit 0.5 − h/3"),
        }
    }
}

// SOURCE/GOAL: issue 6 — a load exactly at the lift-off threshold: uniform pressure 1 plus a
//              point load λ at (0.45, 0), λ chosen from the two bilateral solutions (linear in
//              the loads) so that the smallest bilateral reaction is exactly zero. The
//              tensionless solution is the bilateral one, and at the threshold nodes w = z = 0:
//              a degenerate LCP (the complementary basis is not unique).
// MESH:        Q8 8 × 8, symmetry auto (half plate).
// PARAMETERS:  §3.3 plate, k = 1000.
// REFERENCE:   the engine's answer (bilateral, LCP skipped) against formulations 1, 2 and 3
//              solved directly: each LCP must find the same fields although its basis at the
//              threshold node is arbitrary; round-off ladder, 1e-8.
#[test]
fn load_exactly_at_the_lift_off_threshold() {
    let plate = |loads: &[Load]| free_plate(Theory::Mindlin, 8, 0.018, 1e3, Symmetry::Auto, loads);
    let bil = |s: &Scene| {
        let model = Model::new(s);
        let sys = System::assemble(&model, s);
        bilateral::solve(&model, &sys).expect("bilateral").0.r
    };
    let ru = bil(&plate(&[Load::uniform(1.0)]));
    let rp = bil(&plate(&[Load::point(0.45, 0.0, 1.0)]));
    let lambda =
        ru.iter().zip(&rp).filter(|(_, p)| **p < 0.0).map(|(u, p)| u / -p).fold(f64::INFINITY, f64::min);
    assert!(lambda.is_finite() && lambda > 0.0);
    let s = plate(&[Load::uniform(1.0), Load::point(0.45, 0.0, lambda)]);
    let a = analyse_f(&s, FormulationChoice::Auto, "threshold");
    let mut m = certified(&a, "threshold");
    let rmax = inf(&a.fields.r);
    let degenerate = a.fields.r.iter().filter(|&&r| r <= 1e-12 * rmax).count();
    assert!(degenerate >= 1, "at the threshold some node has r = 0 with g = 0");
    let d = direct(&s, &[1, 2, 3]);
    let mut err = 0.0f64;
    for x in &d {
        // the contact set is ambiguous at the threshold nodes: compare the fields only
        err = err.max(rel_inf(&x.fields.u, &a.fields.u)).max(rel_inf(&x.fields.r, &a.fields.r));
    }
    // the pivots of the (degenerate) F3 LCP
    let f3 = d.iter().find(|x| x.f == 3).unwrap();
    m.pivots = f3.solution.pivots;
    m.solver = format!("{} (F3 direct)", f3.solution.solver);
    m.order = f3.lcp.n();
    m.lcp_error = f3.solution.certificate.relative_error;
    finish(
        &format!("lift-off threshold, λ={lambda:.4} ({degenerate} node(s) w=z=0)"),
        &m,
        "F1+F2+F3 direct",
        err,
        1e-8,
    );
}

// SOURCE/GOAL: issue 6 — symmetric loads that tie in the ratio test: four equal point loads at
//              (±0.3, ±0.3) on the full plate (no symmetry used), so mirror-image rows of the
//              LCP have equal ratios at every pivot (the lexicographic rule must break the ties
//              without cycling), against the quarter model of the same scene.
// MESH:        Q8 12 × 12, symmetry none (full) vs xy (quarter).
// PARAMETERS:  §3.3 plate, k = 1000, P = 1 each.
// REFERENCE:   the quarter-plate model (a better-conditioned equivalent scene, order ÷ 4):
//              deflection and reaction at probes, 1e-8 relative to their maxima (round-off).
//              Lemke and BPP on the full LCP also.
#[test]
fn symmetric_loads_that_tie() {
    let loads: Vec<Load> = [(0.3, 0.3), (-0.3, 0.3), (0.3, -0.3), (-0.3, -0.3)]
        .iter()
        .map(|&(x, y)| Load::point(x, y, 1.0))
        .collect();
    let with_probes = |s: Scene| {
        s.with_probe("c", 0.0, 0.0)
            .with_probe("load", 0.3, 0.3)
            .with_probe("edge", 0.5, 0.0)
            .with_probe("corner", 0.5, 0.5)
            .with_probe("mid", 0.15, 0.4)
            .with_probe("mid2", 0.4, 0.15)
    };
    let full = with_probes(free_plate(Theory::Mindlin, 12, 0.018, 1e3, Symmetry::None, &loads))
        .with_solver(FormulationChoice::Auto, LcpChoice::Lemke);
    let quarter = with_probes(free_plate(Theory::Mindlin, 12, 0.018, 1e3, Symmetry::Xy, &loads));
    let a = tensionless::run::analyse(&full).expect("full");
    let b = tensionless::run::analyse(&quarter).expect("quarter");
    let m = certified(&a, "ties full");
    certified(&b, "ties quarter");
    let (pa, pb) = (probes(&full, &a), probes(&quarter, &b));
    let (ws, rs) = pb.iter().fold((0.0f64, 0.0f64), |(w, r), p| (w.max(p.1.abs()), r.max(p.2.abs())));
    let mut err = pa
        .iter()
        .zip(&pb)
        .map(|(x, y)| ((x.1 - y.1).abs() / ws).max((x.2 - y.2).abs() / rs))
        .fold(0.0, f64::max);
    let o = a.outcome.as_ref().expect("the LCP is solved");
    let bpp = resolve(o.lcp.as_ref().unwrap(), SolverKind::Bpp, "ties bpp");
    err = err.max(rel_inf(&bpp.z, &o.solution.as_ref().unwrap().z));
    finish("4 symmetric loads (ties), full plate, Lemke", &m, "quarter model + BPP", err, 1e-8);
}

// SOURCE/GOAL: issue 6 — fine meshes, where the contact matrix is badly conditioned: P's
//              condition grows with the mesh (the plate part A K⁻¹Aᵀ is smoothing, its small
//              eigenvalues ~h⁴; the half-space T ~ h), and Auto switches from Lemke to BPP
//              above order 800.
// MESH:        BFS 32 × 32 (half plate, order 561) and Q8 24 × 24 (half plate, order > 800:
//              BPP) with the ex33-xp90 load; the ex32 point load at γ = 3016 on BFS 32 × 32
//              (quarter plate, dense half-space T of order 289).
// PARAMETERS:  §3.3 plate, k = 1000, P = 1 at (0.45, 0); ex32-point-g3016.
// REFERENCE:   formulation 2 solved directly and the engine's LCP re-solved by the other pivoting
//              solver (Lemke ↔ BPP); round-off ladder, n_c·ε·κ(K) ≥ 1e-8.
#[test]
fn fine_meshes() {
    let mut cases: Vec<(String, Scene)> = vec![
        (
            "fine BFS 32×32, P at x=0.45".into(),
            free_plate(Theory::Kirchhoff, 32, 0.018, 1e3, Symmetry::Auto, &[Load::point(0.45, 0.0, 1.0)]),
        ),
        (
            "fine Q8 24×24, P at x=0.45".into(),
            free_plate(Theory::Mindlin, 24, 0.018, 1e3, Symmetry::Auto, &[Load::point(0.45, 0.0, 1.0)]),
        ),
    ];
    let mut g = Scene::from_toml_str(examples::get("ex32-point-g3016").unwrap()).unwrap();
    g.mesh.nx = 32;
    g.mesh.ny = 32;
    cases.push(("fine half-space ex32-point-g3016 32×32".into(), g));
    for (name, s) in cases {
        let a = analyse_f(&s, FormulationChoice::Auto, &name);
        let mut m = certified(&a, &name);
        let tol = ladder(&mut m, &s, &a);
        let (mut err, mut refs) = against_formulations(&s, &a, &[2], &name);
        if let Some(o) = &a.outcome {
            let sol = o.solution.as_ref().unwrap();
            let other = if sol.solver == SolverKind::Lemke { SolverKind::Bpp } else { SolverKind::Lemke };
            let re = resolve(o.lcp.as_ref().unwrap(), other, &name);
            err = err.max(rel_inf(&re.z, &sol.z));
            refs += &format!("+{other}");
        }
        finish(&name, &m, &refs, err, tol);
    }
}

// SOURCE/GOAL: issue 6 — the solver-tolerance rung of the ladder: the engine's LCP (Lemke,
//              exact up to round-off at its terminal basis) re-solved by the interior-point QP
//              solver clarabel, which stops at a tolerance instead of a basis.
// SCENES:      the built-ins ex33-xp50 (Winkler, F3 of a free half plate, order 231) and
//              ex32-point-g300 (half-space, quarter plate, order 49).
// TOLERANCE:   solver tolerance: clarabel's answer is accepted by the same certificate at a
//              backward error ≤ tol_accept = 1e-9, so the reactions agree to
//              tol_accept · κ(D M D)_αα (the equilibrated terminal block's condition), measured.
#[test]
fn lemke_against_clarabel() {
    for name in ["ex33-xp50", "ex32-point-g300"] {
        let s = Scene::from_toml_str(examples::get(name).unwrap()).unwrap();
        let a = analyse_f(&s, FormulationChoice::Auto, name);
        let m = certified(&a, name);
        let o = a.outcome.as_ref().expect("an LCP");
        let lcp = o.lcp.as_ref().unwrap();
        let sol = o.solution.as_ref().unwrap();
        let qp = resolve(lcp, SolverKind::Clarabel, name);
        let (w_l, w_q) = (lcp.w_of(&sol.z), lcp.w_of(&qp.z));
        // F3: w = r (the reactions), z = the gaps
        let err = rel_inf(&w_q, &w_l).max(rel_inf(&qp.z, &sol.z));
        let tol = Settings::default().tol_accept * m.kappa_basis_eq;
        finish(&format!("{name}: Lemke vs clarabel"), &m, "clarabel (QP)", err, tol);
    }
}
