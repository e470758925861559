// Columns, walls and piles (issue 24), checked against references that need no FE code of
// their own, and against the engine's other paths.
//
// TEST GOAL: (1) a very stiff pile cap on piles alone distributes the load as a rigid plane,
//            N_i = k_i (a + b x_i + c y_i), with (a, b, c) from the three balance equations —
//            and, when piles would pull, the compression-only ones drop out and the rest follow
//            the same formula on the remaining set (a 3-unknown active set solved here in closed
//            form); piles that pull too (tension = true) never drop out; (2) a column's base
//            moment M_x is the force moved by e = M_x/F toward +x, to O(e²): the load vectors
//            differ by the second-order Taylor term, so halving e quarters the difference (point
//            and footprint columns); (3) a line load is the limit of point loads along it: the
//            midpoint sums converge at O(1/N²), its resultant and first moments are exact; (4) a
//            pile of enormous stiffness holds its head at w = F/k → 0 with a force that converges
//            as 1/k, and a pile of vanishing stiffness is no pile; (5) every formulation and
//            solver gives the same pile forces; a symmetric piled raft modelled by a quarter is
//            the full one; other units give the same answer scaled; the global balance (a
//            check of its own, `fuzz::balance`) holds with the piles; (6) under a stiff raft on
//            uniform soil the pressure is uniform, so the punching load of a central column is
//            F (1 − A_crit/A) with A_crit = b² + 4ab + πa²; (7) moments averaged over a
//            footprint converge under refinement while the moment under a point force grows
//            like ln(1/h).
// MESH:      4 × 4 to 24 × 24 equal elements and mesh.size grids; Kirchhoff BFS and Mindlin Q8.
// PARAMETERS: N, m. Caps 4 × 4 m, t = 1 m; E = 3e16 Pa for the "rigid" caps (D/(k L²) ≈ 2e6:
//            the cap's bending is 1e-7 of its settlement) or 3e10; piles k = 1e8–3e8 N/m.
// TOLERANCES: (1) the flexibility of the cap: 1e-6 relative (measured ≤ 3e-8); the lifted set
//            exactly; (2) the Taylor remainder: the ratio of the differences at e and e/2 is
//            4 ± 0.4 (Kirchhoff point couple; 2 ± 0.2 for Mindlin's, whose couple works on θ, not
//            w_,x; a footprint's linear pressure is equivalent in resultant and first moments,
//            to round-off, and differs near the column only); (3) midpoint rule O(1/N²): ratio ≥ 3; resultant and first moments to
//            round-off, 1e-13 relative; (4) the force converges as 1/k: 100× stiffer leaves 100×
//            less of the difference, ratio in [50, 200]; k = 1e-12 of the soil's element
//            stiffness changes w by less than 1e-9 relative; (5) solver tolerance 1e-8 relative
//            (the certificates pass at 1e-9); symmetry and units to round-off, 1e-9; balance
//            1e-9 (the certificate's threshold); (6) the plate's bending: 1e-5 relative with
//            E = 3e16 (measured 1e-8); (7) footprint moments: successive differences shrink by
//            ≥ 2 per halving of h; point moment: grows by ≥ ½ of (1 + ν) F ln 2 / (4π) per
//            halving (its asymptotic increment).

use crate::common::scene;
use tensionless::run::{analyse, run};
use tensionless::scene::Scene;

/// A square cap 4 × 4 m on piles alone (no soil), `theory`, Young's modulus `young`, nx × nx.
fn cap(theory: &str, young: f64, nx: usize, piles: &[([f64; 2], f64, bool)], loads: &str) -> String {
    let mut s = format!(
        r#"schema = 1
title = "cap"
[plate]
theory = "{theory}"
lx = 4.0
ly = 4.0
thickness = 1.0
young = {young:e}
poisson = 0.2
[mesh]
nx = {nx}
ny = {nx}
symmetry = "none"
[foundation]
model = "none"
"#
    );
    for (i, (at, k, tension)) in piles.iter().enumerate() {
        s += &format!(
            "[[pile]]\nname = \"P{i}\"\nat = [{}, {}]\nstiffness = {k:e}\ntension = {tension}\n",
            at[0], at[1]
        );
    }
    s + loads
}

/// The rigid cap's pile forces: N_i = k_i (a + b x_i + c y_i) on the active set, with
/// Σ N_i (1, x_i, y_i) = (P, Sx, Sy) (resultant and first moments of the loads); compression-only
/// piles whose N_i < 0 leave the set, and a left pile whose head would press (w_i > 0) returns —
/// the active set of this 3-unknown problem, iterated to its fixed point.
fn rigid_cap(piles: &[([f64; 2], f64, bool)], p: f64, sx: f64, sy: f64) -> (Vec<f64>, Vec<bool>) {
    let n = piles.len();
    let mut active = vec![true; n];
    for _ in 0..50 {
        let mut m = nalgebra::Matrix3::<f64>::zeros();
        for (i, (at, k, _)) in piles.iter().enumerate() {
            if active[i] {
                let v = nalgebra::Vector3::new(1.0, at[0], at[1]);
                m += v * v.transpose() * *k;
            }
        }
        let abc = m.lu().solve(&nalgebra::Vector3::new(p, sx, sy)).expect("the active piles hold the cap");
        let w: Vec<f64> = piles.iter().map(|(at, _, _)| abc[0] + abc[1] * at[0] + abc[2] * at[1]).collect();
        let next: Vec<bool> = piles.iter().zip(&w).map(|((_, _, tension), w)| *tension || *w > 0.0).collect();
        if next == active {
            let forces = piles
                .iter()
                .zip(&w)
                .zip(&active)
                .map(|(((_, k, _), w), a)| if *a { k * w } else { 0.0 })
                .collect();
            return (forces, active);
        }
        active = next;
    }
    panic!("the rigid cap's active set did not settle");
}

/// Resultant and first moments about the origin, ∫ f (1, x, y) ds, of a line load from `a` to `b`
/// with the force per length `f[0]` at `a`, `f[1]` at `b`: ∫₀¹ (f₀ + t Δf)(p₀ + t Δp) L dt in
/// closed form, for p = 1, x, y.
fn line_moments(a: [f64; 2], b: [f64; 2], f: [f64; 2]) -> [f64; 3] {
    let len = f64::hypot(b[0] - a[0], b[1] - a[1]);
    let (f0, df) = (f[0], f[1] - f[0]);
    [0, 1, 2].map(|k| {
        let p0 = [1.0, a[0], a[1]][k];
        let dp = [0.0, b[0] - a[0], b[1] - a[1]][k];
        len * (f0 * p0 + 0.5 * (f0 * dp + df * p0) + df * dp / 3.0)
    })
}

fn forces(r: &tensionless::report::RunResult) -> Vec<f64> {
    // piles are named P0, P1, … in scene order; the map is sorted by name, fine below 10
    r.piles.values().map(|p| p.force).collect()
}

const SIX: [([f64; 2], f64, bool); 6] = [
    ([-1.5, -1.5], 1.0e8, false),
    ([1.2, -1.6], 2.0e8, false),
    ([1.7, 0.3], 1.5e8, false),
    ([1.0, 1.6], 1.0e8, false),
    ([-1.3, 1.4], 3.0e8, false),
    ([-1.8, 0.1], 1.2e8, false),
];

#[test]
fn rigid_cap_on_compression_piles_follows_the_closed_form() {
    // a column (point force + base moments) and a diagonal wall; the first moments about the
    // origin: F x_c + M_x, F y_c + M_y and the wall's ∫ f (x, y) ds
    let wall = (([-1.0, -0.5], [0.8, 1.2]), [3e4, 6e4]);
    let wall_loads = |k: usize| line_moments(wall.0 .0, wall.0 .1, wall.1)[k];
    for (theory, moment) in [
        ("kirchhoff", [2e5, -1e5]),
        ("mindlin", [2e5, -1e5]),
        ("kirchhoff", [1.1e6, 1.0e6]),
        ("mindlin", [1.1e6, 1.0e6]),
    ] {
        let (f, at) = (1e6, [0.2, -0.1]);
        let loads = format!(
            "[[column]]\nname = \"C\"\nat = [{}, {}]\nforce = {f:e}\nmoment = [{:e}, {:e}]\n\
             [[load]]\nkind = \"line\"\nfrom = [{}, {}]\nto = [{}, {}]\nforce = [{:e}, {:e}]\n",
            at[0],
            at[1],
            moment[0],
            moment[1],
            wall.0 .0[0],
            wall.0 .0[1],
            wall.0 .1[0],
            wall.0 .1[1],
            wall.1[0],
            wall.1[1]
        );
        let s = scene(&cap(theory, 3e16, 8, &SIX, &loads));
        let r = run(&s).expect("the cap is certified");
        let (expect, active) = rigid_cap(
            &SIX,
            f + wall_loads(0),
            f * at[0] + moment[0] + wall_loads(1),
            f * at[1] + moment[1] + wall_loads(2),
        );
        let got = forces(&r);
        let scale = expect.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let dev = got.iter().zip(&expect).fold(0.0f64, |m, (g, e)| m.max((g - e).abs())) / scale;
        eprintln!(
            "rigid cap {theory} {moment:?}: max |N − N_rigid| / max N = {dev:.1e}, lifted {:?}",
            active.iter().map(|a| !a).collect::<Vec<_>>()
        );
        for (i, (g, e)) in got.iter().zip(&expect).enumerate() {
            assert!(
                (g - e).abs() <= 1e-6 * scale,
                "{theory} {moment:?} pile {i}: {g} vs the rigid cap's {e}"
            );
            assert_eq!(
                r.piles[&format!("P{i}")].active,
                active[i],
                "{theory} {moment:?} pile {i}: active set"
            );
        }
        let lifted = active.iter().filter(|a| !**a).count();
        assert_eq!(lifted > 0, moment[0] > 1e6, "{theory} {moment:?}: the large moment lifts piles off");
        // the balance: piles carry everything, soil nothing
        let s_ = &r.summary;
        assert!((s_.pile_load.unwrap() - s_.total_load).abs() <= 1e-9 * s_.total_load);
        assert!(s_.soil_load.unwrap().abs() <= 1e-9 * s_.total_load);
    }
}

#[test]
fn piles_that_pull_follow_the_rigid_cap_without_dropping_out() {
    // three bilateral piles hold the cap alone (no rigid mode left): K (with the springs) is
    // positive definite, one linear solve; the large moment makes one of them pull. A pile that
    // pulls is a spring inside K, so K's condition grows like D/(k h²): E = 3e13 here (the cap's
    // flexibility k L²/D ≈ 6e-4 then leaves ~1e-5 of the rigid distribution: tolerance 1e-4); at
    // E = 3e16 the round-off of the rigid part is 2e-7 of the load, which the certificate refuses
    // as a typed error (below) — compression-only piles, rows of the LCP beside the rigid split,
    // have no such limit (the test above runs at E = 3e16).
    let three = [([-1.5, -1.5], 2e8, true), ([1.5, -1.0], 1e8, true), ([0.0, 1.5], 1.5e8, true)];
    let (f, m) = (1e6, [-1.5e6, 0.0]);
    let loads = format!(
        "[[column]]\nname = \"C\"\nat = [0.0, 0.0]\nforce = {f:e}\nmoment = [{:e}, {:e}]\n",
        m[0], m[1]
    );
    match analyse(&scene(&cap("mindlin", 3e16, 8, &three, &loads))) {
        Err(tensionless::Error::Certificate(_)) => {}
        other => panic!(
            "a stiff cap on pulling piles alone: the typed certificate error, got {:?}",
            other.map(|_| ())
        ),
    }
    let s = scene(&cap("mindlin", 3e13, 8, &three, &loads));
    let a = analyse(&s).expect("certified");
    assert!(a.model.rigid_modes.is_empty(), "three piles not on a line restrain every rigid motion");
    let r = run(&s).unwrap();
    let (expect, active) = rigid_cap(&three, f, m[0], m[1]);
    assert!(active.iter().all(|a| *a));
    assert!(expect.iter().any(|n| *n < 0.0), "the moment makes a pile pull");
    for (i, (g, e)) in forces(&r).iter().zip(&expect).enumerate() {
        assert!((g - e).abs() <= 1e-4 * f, "pile {i}: {g} vs {e} ({:.1e} of F)", (g - e).abs() / f);
    }
    // two bilateral piles leave one rigid mode (rotation about their line), which a third,
    // compression-only pile restrains (the moment toward +x presses it)
    let mixed = [([-1.5, -1.5], 2e8, true), ([1.5, 1.5], 1e8, true), ([1.5, -1.5], 1.5e8, false)];
    let m = [1.5e6, 0.0];
    let loads = format!(
        "[[column]]\nname = \"C\"\nat = [0.0, 0.0]\nforce = {f:e}\nmoment = [{:e}, {:e}]\n",
        m[0], m[1]
    );
    // (E = 3e12: with one rigid mode split off, the two the springs restrain keep the condition
    // D/(k h²) of the springs in K; the cap's flexibility is then ~1e-4 of the rigid distribution)
    let s = scene(&cap("kirchhoff", 3e12, 8, &mixed, &loads));
    let a = analyse(&s).expect("certified");
    assert_eq!(a.model.rigid_modes.len(), 1, "two pulling piles leave the rotation about their line");
    let r = run(&s).unwrap();
    let (expect, _) = rigid_cap(&mixed, f, m[0], m[1]);
    for (i, (g, e)) in forces(&r).iter().zip(&expect).enumerate() {
        assert!((g - e).abs() <= 1e-3 * f, "mixed pile {i}: {g} vs {e} ({:.1e} of F)", (g - e).abs() / f);
    }
}

/// A 2 × 2 m Kirchhoff plate on bilateral Winkler soil (a linear problem), 12 × 12, with a
/// column or a point force.
fn soil_plate(theory: &str, loads: &str) -> Scene {
    scene(&format!(
        r#"schema = 1
title = "plate"
[plate]
theory = "{theory}"
lx = 2.0
ly = 2.0
thickness = 0.2
young = 3e10
poisson = 0.2
[mesh]
nx = 12
ny = 12
symmetry = "none"
[foundation]
model = "winkler"
modulus = 5e7
contact = "bilateral"
{loads}
"#
    ))
}

/// max |w_a − w_b| over the vertex grid, relative to max |w_b|.
fn field_difference(a: &Scene, b: &Scene) -> f64 {
    let (ra, rb) = (run(a).unwrap(), run(b).unwrap());
    let scale = rb.grid.w.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    ra.grid.w.iter().zip(&rb.grid.w).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
}

#[test]
fn a_base_moment_is_the_force_moved_by_m_over_f() {
    use tensionless::assembly::System;
    use tensionless::model::Model;
    let f = 1e6;
    // resultant and first moments of the assembled loads, exactly those of the force moved by
    // e = M_x/F (the work of R along the rigid motions 1, x, y; round-off)
    for (theory, size) in [
        ("kirchhoff", ""),
        ("mindlin", ""),
        ("kirchhoff", "size = [0.3, 0.2]\n"),
        ("mindlin", "size = [0.3, 0.2]\n"),
    ] {
        let (e, ey) = (0.05, -0.03);
        let s = soil_plate(
            theory,
            &format!(
                "[[column]]\nname = \"C\"\nat = [0.07, 0.03]\n{size}force = {f:e}\nmoment = [{:e}, {:e}]\n",
                f * e,
                f * ey
            ),
        );
        let model = Model::new(&s);
        let r = System::assemble(&model, &s).R;
        for (k, c) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].iter().enumerate() {
            let (phi, _) = model.rigid_motion_split(*c);
            let work: f64 = phi.iter().zip(&r).map(|(p, r)| p * r).sum();
            let exact = f * [1.0, 0.07 + e, 0.03 + ey][k];
            assert!((work - exact).abs() <= 1e-12 * f, "{theory} {size}: moment {k}: {work} vs {exact}");
        }
    }
    for (theory, size) in
        [("kirchhoff", None), ("mindlin", None), ("kirchhoff", Some(0.3)), ("mindlin", Some(0.3))]
    {
        let diffs: Vec<f64> = [0.02, 0.01]
            .iter()
            .map(|&e| {
                let sz = size.map_or(String::new(), |b| format!("size = [{b}, {b}]\n"));
                let with_moment = soil_plate(
                    theory,
                    &format!("[[column]]\nname = \"C\"\nat = [0.07, 0.03]\n{sz}force = {f:e}\nmoment = [{:e}, 0.0]\n", f * e),
                );
                let moved = soil_plate(
                    theory,
                    &format!("[[column]]\nname = \"C\"\nat = [{}, 0.03]\n{sz}force = {f:e}\n", 0.07 + e),
                );
                field_difference(&with_moment, &moved)
            })
            .collect();
        let ratio = diffs[0] / diffs[1];
        eprintln!(
            "moment vs moved force {theory} {size:?}: {:.2e}, {:.2e}, ratio {ratio:.3}",
            diffs[0], diffs[1]
        );
        assert!(diffs[0] < 1e-2, "{theory} {size:?}: the fields differ by {:.2e}", diffs[0]);
        if size.is_some() {
            // a footprint: the linear pressure and the moved uniform one have the same resultant
            // and first moments (exactly, below) but not the same higher moments: they differ at
            // O(e b²) (ratio between 2 and 4) — Saint-Venant: equivalent loads, fields that differ
            // near the column only; the fields differ by < 1e-3 here
            assert!(diffs[0] < 1e-3 && (1.8..=4.4).contains(&ratio), "{theory} {size:?}: {diffs:?}");
        } else if theory == "mindlin" {
            // the Mindlin couple works on the rotation θ, the moved force on w_,x: they differ by
            // the shear strain θ − ∇w at the point, an O(e) term (ratio 2) that vanishes in the
            // Kirchhoff limit; small here (t/L = 0.1)
            assert!(
                (ratio - 2.0).abs() <= 0.2,
                "{theory}: O(e) shear remainder, ratio {ratio:.3} ({diffs:?})"
            );
        } else {
            assert!(
                (ratio - 4.0).abs() <= 0.4,
                "{theory} {size:?}: O(e²) remainder, ratio {ratio:.3} ({diffs:?})"
            );
        }
    }
}

#[test]
fn a_line_load_is_the_limit_of_point_loads_along_it() {
    use tensionless::assembly::System;
    use tensionless::model::Model;
    let (a, b, f) = ([-0.73, -0.41], [0.62, 0.55], [1.0e4, 2.5e4]);
    let len = f64::hypot(b[0] - a[0], b[1] - a[1]);
    for theory in ["kirchhoff", "mindlin"] {
        let line = soil_plate(
            theory,
            &format!(
                "[[load]]\nkind = \"line\"\nfrom = [{}, {}]\nto = [{}, {}]\nforce = [{:e}, {:e}]\n",
                a[0], a[1], b[0], b[1], f[0], f[1]
            ),
        );
        let model = Model::new(&line);
        let r_line = System::assemble(&model, &line).R;
        // resultant and first moments: the work of R along the rigid motions 1, x, y is exact
        for (k, c) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].iter().enumerate() {
            let (phi, _) = model.rigid_motion_split(*c);
            let work: f64 = phi.iter().zip(&r_line).map(|(p, r)| p * r).sum();
            let exact = line_moments(a, b, f)[k];
            let scale = len * f[1] * 1.0;
            assert!((work - exact).abs() <= 1e-13 * scale, "{theory} moment {k}: {work} vs {exact}");
        }
        // midpoint sums of N point loads
        let diff = |n: usize| -> f64 {
            let mut loads = String::new();
            for j in 0..n {
                let t = (j as f64 + 0.5) / n as f64;
                let (x, y) = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
                let q = (f[0] + t * (f[1] - f[0])) * len / n as f64;
                loads += &format!("[[load]]\nkind = \"point\"\nx = {x:e}\ny = {y:e}\nforce = {q:e}\n");
            }
            let pts = soil_plate(theory, &loads);
            let r_pts = System::assemble(&Model::new(&pts), &pts).R;
            let scale = r_line.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            r_pts.iter().zip(&r_line).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
        };
        let (d1, d2) = (diff(64), diff(128));
        let ratio = d1 / d2;
        eprintln!("line vs point loads {theory}: N = 64 {d1:.2e}, N = 128 {d2:.2e}, ratio {ratio:.2}");
        // at least second order (the Q8 sums converge faster still in this range: ratio ≈ 7)
        assert!(ratio >= 3.0, "{theory}: O(1/N²), ratio {ratio:.3} ({d1:.2e}, {d2:.2e})");
    }
}

/// A Mindlin raft 2 × 2 m on tensionless soil with one pile at (0.4, 0.2) of stiffness `k`.
fn raft_with_pile(k: Option<f64>, tension: bool) -> Scene {
    let pile = k.map_or(String::new(), |k| {
        format!("[[pile]]\nname = \"P\"\nat = [0.4, 0.2]\nstiffness = {k:e}\ntension = {tension}\n")
    });
    scene(&format!(
        r#"schema = 1
title = "raft and pile"
[plate]
theory = "mindlin"
lx = 2.0
ly = 2.0
thickness = 0.2
young = 3e10
poisson = 0.2
[mesh]
size = 0.125
[foundation]
model = "winkler"
modulus = 5e7
[[column]]
name = "C"
at = [0.3, 0.1]
size = [0.2, 0.2]
force = 1e6
moment = [2e5, 0.0]
{pile}"#
    ))
}

#[test]
fn a_stiff_pile_holds_its_head_and_a_soft_one_is_no_pile() {
    // the soil's stiffness of one element: k_s h² = 5e7 × 0.125² ≈ 8e5 N/m
    let f = |k: f64| {
        let r = run(&raft_with_pile(Some(k), false)).unwrap();
        let p = &r.piles["P"];
        // in contact the weighted gap a (F/k − w) is zero to the certificate's 1e-9 of the
        // raft's deflection
        let w_max = r.grid.w.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!((p.w - p.force / k).abs() <= 1e-9 * w_max, "w = F/k at the head: {} vs {}", p.w, p.force / k);
        p.force
    };
    let (f1, f2, f3) = (f(1e11), f(1e13), f(1e15));
    let ratio = (f1 - f3) / (f2 - f3);
    eprintln!("stiff pile: F(1e11) {f1:.6e}, F(1e13) {f2:.6e}, F(1e15) {f3:.6e}, ratio {ratio:.1}");
    assert!(f3 > 0.0 && f3 < 1e6, "the stiff pile carries part of the column: {f3}");
    assert!(
        (50.0..=200.0).contains(&ratio),
        "the force converges as 1/k: ratio {ratio:.1} ({f1}, {f2}, {f3})"
    );
    // a vanishing pile: the raft without it
    let without = run(&raft_with_pile(None, false)).unwrap();
    for tension in [false, true] {
        let soft = run(&raft_with_pile(Some(1e-6), tension)).unwrap();
        let scale = without.grid.w.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let d = soft.grid.w.iter().zip(&without.grid.w).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        eprintln!("pile of 1e-6 N/m (tension {tension}): max |Δw| / max |w| = {:.1e}", d / scale);
        assert!(
            d <= 1e-9 * scale,
            "tension {tension}: a pile of 1e-6 N/m moves the raft by {:.2e}",
            d / scale
        );
    }
}

/// A symmetric 6 × 6 m Kirchhoff raft on tensionless soil with 9 piles (one at the centre, four
/// on the mirror planes), four columns and a central wall along x, `symmetry`, `extra` solver
/// keys.
fn piled_raft(symmetry: &str, model: &str, extra: &str) -> Scene {
    piled_raft_with(symmetry, model, extra, "")
}

/// [`piled_raft`] with more loads (`loads`, TOML tables).
fn piled_raft_with(symmetry: &str, model: &str, extra: &str, loads: &str) -> Scene {
    let found = match model {
        "half-space" => "model = \"half-space\"\nyoung = 3e7\npoisson = 0.3\n",
        _ => "model = \"winkler\"\nmodulus = 2e7\n",
    };
    let mut s = format!(
        r#"schema = 1
title = "symmetric piled raft"
[plate]
theory = "kirchhoff"
lx = 6.0
ly = 6.0
thickness = 0.5
young = 3e10
poisson = 0.2
[mesh]
nx = 12
ny = 12
symmetry = "{symmetry}"
[foundation]
{found}
{extra}
"#
    );
    for (i, x) in [-2.0, 0.0, 2.0].iter().enumerate() {
        for (j, y) in [-2.0, 0.0, 2.0].iter().enumerate() {
            s += &format!("[[pile]]\nname = \"P{i}{j}\"\nat = [{x}, {y}]\nstiffness = 4e8\n");
        }
    }
    for (x, y) in [(-1.5, -1.5), (1.5, -1.5), (-1.5, 1.5), (1.5, 1.5)] {
        s += &format!("[[column]]\nname = \"C{x}{y}\"\nat = [{x}, {y}]\nsize = [0.5, 0.5]\nforce = 8e5\n");
    }
    s += "[[load]]\nkind = \"line\"\nfrom = [-2.5, 0.0]\nto = [2.5, 0.0]\nforce = 4e4\n";
    scene(&(s + loads))
}

#[test]
fn a_quarter_model_with_piles_on_the_mirror_planes_is_the_full_raft() {
    let quarter = run(&piled_raft("auto", "winkler", "")).unwrap();
    let full = run(&piled_raft("none", "winkler", "")).unwrap();
    assert_eq!(quarter.model.symmetry, "xy");
    assert_eq!(quarter.model.piles, Some(4), "the centre pile, two on the planes and one inside");
    let scale = full.piles.values().fold(0.0f64, |m, p| m.max(p.force.abs()));
    for (name, p) in &full.piles {
        let q = &quarter.piles[name];
        assert!((p.force - q.force).abs() <= 1e-9 * scale, "{name}: {} vs {}", p.force, q.force);
        assert_eq!(p.active, q.active, "{name}");
    }
    for (name, c) in &full.columns {
        let q = &quarter.columns[name];
        assert!((c.punching_load - q.punching_load).abs() <= 1e-9 * 8e5, "{name} punching");
    }
    assert!((quarter.summary.pile_load.unwrap() - full.summary.pile_load.unwrap()).abs() <= 1e-9 * scale);
}

#[test]
fn every_formulation_and_solver_gives_the_same_pile_forces() {
    // an uplift at one corner and a base moment lift the corner's pile and soil off
    let uplift = "[[column]]\nname = \"U\"\nat = [2.75, 2.75]\nforce = -8e5\nmoment = [3e5, 0.0]\n";
    for model in ["winkler", "half-space"] {
        let reference = run(&piled_raft_with("none", model, "", uplift)).unwrap();
        assert!(reference.solve.formulation.is_some(), "{model}: the corner lifts off (an LCP)");
        assert!(reference.piles.values().any(|p| !p.active), "{model}: a pile lifts off");
        let scale = reference.piles.values().fold(0.0f64, |m, p| m.max(p.force.abs()));
        let mut choices = vec![(1, "lemke"), (2, "lemke"), (3, "lemke"), (2, "bpp"), (3, "bpp")];
        if model == "winkler" {
            choices.push((2, "active-set"));
        }
        for (formulation, lcp) in choices {
            let extra = format!("[solver]\nformulation = {formulation}\nlcp = \"{lcp}\"\n");
            let r = run(&piled_raft_with("none", model, &extra, uplift))
                .unwrap_or_else(|e| panic!("{model} F{formulation} {lcp}: {e}"));
            for (name, p) in &reference.piles {
                let q = &r.piles[name];
                assert!(
                    (p.force - q.force).abs() <= 1e-8 * scale,
                    "{model} F{formulation} {lcp} {name}: {} vs {}",
                    q.force,
                    p.force
                );
            }
        }
    }
}

#[test]
fn piles_in_other_units_give_the_same_answer_scaled() {
    use tensionless::fuzz::gen::{rescale, Units};
    let s = piled_raft("auto", "winkler", "");
    let u = Units { length: 1e3, force: 1e-3 }; // m, N → mm, kN
    let (a, b) = (run(&s).unwrap(), run(&rescale(&s, u)).unwrap());
    for (name, p) in &a.piles {
        let q = &b.piles[name];
        assert!(
            (q.force - p.force * u.force).abs() <= 1e-9 * p.force.abs().max(1.0) * u.force,
            "{name} force"
        );
        assert!((q.w - p.w * u.length).abs() <= 1e-9 * p.w.abs() * u.length + 1e-15, "{name} w");
    }
    for (name, c) in &a.columns {
        let q = &b.columns[name];
        assert!(
            (q.punching_load - c.punching_load * u.force).abs() <= 1e-9 * 8e5 * u.force,
            "{name} punching"
        );
    }
}

#[test]
fn the_global_balance_holds_with_piles() {
    // an independent balance (fuzz::balance integrates the loads from the scene and the
    // pressures over the elements) on the symmetric raft and on every combination of the
    // piled-raft example
    let s = piled_raft("none", "winkler", "");
    let a = analyse(&s).unwrap();
    let b = tensionless::fuzz::balance::check(&s, &a);
    assert!(b.force <= 1e-9 && b.moment_x.unwrap() <= 1e-9 && b.moment_y.unwrap() <= 1e-9, "{b:?}");
    let ex = Scene::from_toml_str(tensionless::scene::examples::get("piled-raft").unwrap()).unwrap();
    for c in ex.effective_combinations() {
        // (the independent balance reads the loads; the self-weight as the uniform load it is)
        let plain = ex.combination_scene(&c).self_weight_as_load();
        let a = analyse(&plain).unwrap();
        let b = tensionless::fuzz::balance::check(&plain, &a);
        assert!(b.force <= 1e-9, "{}: {b:?}", c.name);
        assert!(
            b.moment_x.is_none_or(|m| m <= 1e-9) && b.moment_y.is_none_or(|m| m <= 1e-9),
            "{}: {b:?}",
            c.name
        );
    }
}

#[test]
fn the_punching_load_of_a_stiff_raft_is_the_column_less_the_uniform_pressure_inside() {
    // a stiff 8 × 8 m raft on uniform Winkler soil under one central column: w and the pressure
    // are uniform (the raft settles as a plane; no moment, no eccentricity), p = F/A, so the soil
    // inside the control region is p (b² + 4ab + πa²) with a = 2·0.9·t
    let (f, b, t) = (2e6, 0.4, 0.5);
    let s = scene(&format!(
        r#"schema = 1
title = "stiff raft, central column"
[plate]
theory = "mindlin"
lx = 8.0
ly = 8.0
thickness = {t}
young = 3e16
poisson = 0.2
[mesh]
size = 0.2
[foundation]
model = "winkler"
modulus = 1e7
[[column]]
name = "C"
at = [0.0, 0.0]
size = [{b}, {b}]
force = {f:e}
"#
    ));
    let r = run(&s).unwrap();
    let c = &r.columns["C"];
    let a = 2.0 * 0.9 * t;
    let area = b * b + 4.0 * a * b + std::f64::consts::PI * a * a;
    let expect = f * (1.0 - area / 64.0);
    assert!((c.punching.distance - a).abs() <= 1e-15, "the default distance 2 d, d = 0.9 t");
    assert!((c.punching.area - area).abs() <= 1e-12 * area, "the control region's area");
    eprintln!(
        "punching: {:.6e} vs F (1 − A_crit/A) = {expect:.6e} ({:.1e} of F)",
        c.punching_load,
        (c.punching_load - expect).abs() / f
    );
    assert!((c.punching_load - expect).abs() <= 1e-5 * f, "{} vs {expect}", c.punching_load);
    assert!((c.mean_pressure - f / 64.0).abs() <= 1e-5 * f / 64.0, "uniform pressure under the footprint");
    // the same with design.punching_distance
    let mut s2 = s.clone();
    s2.design.punching_distance = Some(0.3);
    let c2 = run(&s2).unwrap().columns["C"].clone();
    let area2 = b * b + 4.0 * 0.3 * b + std::f64::consts::PI * 0.09;
    assert_eq!(c2.punching.distance_source, "design.punching_distance");
    assert!((c2.punching_load - f * (1.0 - area2 / 64.0)).abs() <= 1e-5 * f);
}

#[test]
fn footprint_moments_converge_where_the_moment_under_a_point_force_does_not() {
    let plate = |size: f64, column: &str| {
        scene(&format!(
            r#"schema = 1
title = "column on a raft"
[plate]
theory = "kirchhoff"
lx = 4.0
ly = 4.0
thickness = 0.3
young = 3e10
poisson = 0.2
[mesh]
size = {size}
[foundation]
model = "winkler"
modulus = 3e7
contact = "bilateral"
[[probe]]
name = "axis"
x = 0.0
y = 0.0
{column}
"#
        ))
    };
    let f = 1e6;
    let sizes = [0.2, 0.1, 0.05];
    let mut faces = Vec::new();
    let footprint: Vec<f64> = sizes
        .iter()
        .map(|&h| {
            let r = run(&plate(
                h,
                &format!("[[column]]\nname = \"C\"\nat = [0.0, 0.0]\nsize = [0.4, 0.4]\nforce = {f:e}\n"),
            ))
            .unwrap();
            let c = &r.columns["C"];
            let face = c.face_moments.expect("a footprint");
            // a centred column on a square raft: the four faces alike (symmetry)
            assert!((face[0] - face[1]).abs() <= 1e-9 * face[0].abs(), "{face:?}");
            assert!((face[2] - face[0]).abs() <= 1e-6 * face[0].abs(), "{face:?}");
            faces.push(face[0]);
            c.footprint_moments.expect("a footprint")[0]
        })
        .collect();
    let (e1, e2) = ((faces[1] - faces[0]).abs(), (faces[2] - faces[1]).abs());
    eprintln!("face mx at h = {sizes:?}: {faces:?}");
    assert!(e2 * 2.0 <= e1, "face moments converge: {faces:?}");
    let point: Vec<f64> = sizes
        .iter()
        .map(|&h| {
            let r = run(&plate(h, &format!("[[column]]\nname = \"C\"\nat = [0.0, 0.0]\nforce = {f:e}\n")))
                .unwrap();
            assert!(
                r.solve.warnings.iter().any(|w| w.contains("column \"C\"")),
                "the point column is warned of"
            );
            assert!(r.columns["C"].footprint_moments.is_none());
            r.probes["axis"].mx
        })
        .collect();
    eprintln!("footprint mx at h = {sizes:?}: {footprint:?}; point-force mx: {point:?}");
    let (d1, d2) = ((footprint[1] - footprint[0]).abs(), (footprint[2] - footprint[1]).abs());
    assert!(d2 * 2.0 <= d1, "footprint moments converge: {footprint:?}");
    let step = (1.0 + 0.2) * f * std::f64::consts::LN_2 / (4.0 * std::f64::consts::PI);
    for w in point.windows(2) {
        assert!(
            w[1] - w[0] >= 0.5 * step,
            "the point moment keeps growing by ~{step:.3e} per halving: {point:?}"
        );
    }
}
