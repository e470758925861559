//! Elastic half-space flexibility matrix $T$ (src/foundation/half_space.rs) against closed forms
//! (Love 1929 / Steinbrenner 1934, src/analytical/love.rs), its own full model (mirror images)
//! and the rigid square punch of Silva et al. (2001) eq. (37).
//!
//! Tables are printed with `cargo test --release --test engine half_space -- --nocapture`.

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};
use tensionless::analytical::love;
use tensionless::foundation::half_space::{
    self, compliance, element_pair, flexibility, flexibility_with, tributary_weights, Quadrature, Surface,
    VertexGridSpec,
};

/// Grid over [x0, x0 + lx] × [y0, y0 + ly] with nx × ny elements.
fn grid(x0: f64, y0: f64, lx: f64, ly: f64, nx: usize, ny: usize) -> VertexGridSpec {
    VertexGridSpec { x0, y0, hx: lx / nx as f64, hy: ly / ny as f64, nx, ny }
}

/// Modelled part of the plate [−lx/2, lx/2] × [−ly/2, ly/2] with `n` elements per full side.
fn plate_part(lx: f64, ly: f64, nx: usize, ny: usize, mx: bool, my: bool) -> VertexGridSpec {
    let (x0, ex) = if mx { (0.0, nx / 2) } else { (-lx / 2.0, nx) };
    let (y0, ey) = if my { (0.0, ny / 2) } else { (-ly / 2.0, ny) };
    grid(x0, y0, lx / 2.0 - x0, ly / 2.0 - y0, ex, ey)
}

fn ones(n: usize) -> Mat<f64> {
    Mat::from_fn(n, 1, |_, _| 1.0)
}

fn col(v: &[f64]) -> Mat<f64> {
    Mat::from_fn(v.len(), 1, |i, _| v[i])
}

/// Consistent bilinear "mass" matrix M_ij = ∫ H_i H_j over the grid (all vertices).
fn mass(g: &VertexGridSpec) -> Mat<f64> {
    let n = g.n_vertices();
    let mut m = Mat::<f64>::zeros(n, n);
    let pat = [[4.0, 2.0, 1.0, 2.0], [2.0, 4.0, 2.0, 1.0], [1.0, 2.0, 4.0, 2.0], [2.0, 1.0, 2.0, 4.0]];
    for ey in 0..g.ny {
        for ex in 0..g.nx {
            let v = [g.index(ex, ey), g.index(ex + 1, ey), g.index(ex + 1, ey + 1), g.index(ex, ey + 1)];
            for a in 0..4 {
                for b in 0..4 {
                    m[(v[a], v[b])] += pat[a][b] * g.hx * g.hy / 36.0;
                }
            }
        }
    }
    m
}

/// Gauss rule on [0,1] graded by x = t³/(t³ + (1−t)³) (independent copy of the idea, for the
/// reference integrals of the tests).
fn graded(n: usize) -> Vec<(f64, f64)> {
    tensionless::element::quadrature::gauss_legendre(n)
        .into_iter()
        .map(|(z, w)| {
            let t = 0.5 * (z + 1.0);
            let (a, c) = (t.powi(3), (1.0 - t).powi(3));
            (a / (a + c), 1.5 * w * t * t * (1.0 - t) * (1.0 - t) / ((a + c) * (a + c)))
        })
        .collect()
}

/// Eigenvalues of a symmetric matrix, ascending.
fn eigenvalues(t: &Mat<f64>) -> Vec<f64> {
    let mut ev: Vec<f64> = t.self_adjoint_eigenvalues(Side::Lower).unwrap().into_iter().collect();
    ev.sort_by(|a, b| a.partial_cmp(b).unwrap());
    ev
}

// ---------------------------------------------------------------------------------------------
// Structure: symmetry, definiteness, vertex subsets.

/// Goal: T is exactly symmetric (each pair is computed once and mirrored) and positive definite
/// (the kernel's Fourier transform 2π/|k| is positive); the quadrature itself is symmetric to
/// round-off: M(d)_ab (graded rule on the receiver, closed form on the source) equals
/// M(−d)_ba (roles exchanged) to 1e-13.
#[test]
fn t_is_symmetric_and_positive_definite() {
    let cases = [
        ("full 2x1, aspect-2 elements", plate_part(2.0, 1.0, 8, 8, false, false), false, false),
        ("half x", plate_part(2.0, 2.0, 12, 10, true, false), true, false),
        ("half y", plate_part(1.0, 3.0, 6, 12, false, true), false, true),
        ("quarter", plate_part(2.0, 2.0, 16, 16, true, true), true, true),
    ];
    println!("\n{:<30} {:>5} {:>12} {:>12} {:>10}", "case", "n_c", "λ_min", "λ_max", "cond");
    for (name, g, mx, my) in cases {
        let v = g.all_vertices();
        let t = flexibility(&Surface::new(&g, 30e6, 0.15, (mx, my), &v));
        for i in 0..t.nrows() {
            for j in 0..i {
                assert_eq!(t[(i, j)], t[(j, i)], "{name}: T not symmetric at ({i},{j})");
            }
        }
        assert!(t.llt(Side::Lower).is_ok(), "{name}: Cholesky failed");
        let ev = eigenvalues(&t);
        let (lo, hi) = (ev[0], *ev.last().unwrap());
        println!("{name:<30} {:>5} {lo:>12.4e} {hi:>12.4e} {:>10.1}", v.len(), hi / lo);
        assert!(lo > 0.0, "{name}: smallest eigenvalue {lo}");
    }
    // Quadrature symmetry of the pair matrices, including elongated elements.
    let q = Quadrature::default();
    for (hx, hy) in [(1.0, 1.0), (2.0, 1.0), (1.0, 4.0)] {
        for (di, dj) in [(0i64, 0i64), (1, 0), (0, 1), (1, 1), (-1, 1), (2, 1), (2, 2)] {
            let m = element_pair(hx, hy, di, dj, &q, false);
            let mt = element_pair(hx, hy, -di, -dj, &q, false);
            for a in 0..4 {
                for b in 0..4 {
                    let e = (m[a][b] - mt[b][a]).abs() / m[a][b].abs();
                    assert!(e < 1e-13, "h = ({hx},{hy}) d = ({di},{dj}) ab = {a}{b}: {e:e}");
                }
            }
        }
    }
}

/// Goal: leaving vertices out (supported ones) gives exactly the sub-matrix, in the listed order.
#[test]
fn vertex_subsets_and_order() {
    let g = plate_part(2.0, 2.0, 8, 8, true, true);
    let all = g.all_vertices();
    let t = flexibility(&Surface::new(&g, 1.0, 0.3, (true, true), &all));
    // drop the outer edge x = lx/2 (as if simply supported), and reverse the order
    let sub: Vec<usize> = all.iter().copied().filter(|&v| g.lattice(v).0 != g.nx).rev().collect();
    let ts = flexibility(&Surface::new(&g, 1.0, 0.3, (true, true), &sub));
    for (k, &vk) in sub.iter().enumerate() {
        for (l, &vl) in sub.iter().enumerate() {
            assert_eq!(ts[(k, l)], t[(vk, vl)]);
        }
    }
    // the mask helper maps Model::vertex_contact-style masks to this list
    let mut mask = vec![None; g.n_vertices()];
    for (k, &v) in sub.iter().enumerate() {
        mask[v] = Some(k);
    }
    assert_eq!(half_space::contact_vertices(&mask), sub);
}

// ---------------------------------------------------------------------------------------------
// Uniform pressure: Love / Steinbrenner.

/// ∫_Ω H_i u dS for the settlement u of the uniform unit pressure on `loaded`, by a graded Gauss
/// rule per element of the grid (independent of the pair tables, reflections and images).
fn weighted_love(g: &VertexGridSpec, loaded: [f64; 4], young: f64, poisson: f64) -> Vec<f64> {
    let rule = graded(40);
    let mut out = vec![0.0; g.n_vertices()];
    for ey in 0..g.ny {
        for ex in 0..g.nx {
            let v = [g.index(ex, ey), g.index(ex + 1, ey), g.index(ex + 1, ey + 1), g.index(ex, ey + 1)];
            let (x0, y0) = (g.x0 + ex as f64 * g.hx, g.y0 + ey as f64 * g.hy);
            for &(t, wt) in &rule {
                for &(s, ws) in &rule {
                    let u = love::settlement(1.0, loaded, x0 + s * g.hx, y0 + t * g.hy, young, poisson);
                    let w = ws * wt * g.hx * g.hy * u;
                    let n = [(1.0 - s) * (1.0 - t), s * (1.0 - t), s * t, (1.0 - s) * t];
                    for a in 0..4 {
                        out[v[a]] += w * n[a];
                    }
                }
            }
        }
    }
    out
}

/// Goal: a uniform pressure is represented exactly by the bilinear interpolation, so
/// T·1 = ∫ H_i u_Love dS with no discretization error: T is checked to quadrature accuracy
/// (1e-11 relative) on a full square, a 2:1 rectangle with aspect-2 elements, and a quarter
/// model whose settlement includes the three mirror images.
#[test]
fn uniform_pressure_galerkin_settlement_is_exact() {
    let (e, nu) = (20e6, 0.3);
    let cases = [
        ("square, full", plate_part(2.0, 2.0, 6, 6, false, false), false, false, [-1.0, 1.0, -1.0, 1.0]),
        ("2:1, full", plate_part(2.0, 1.0, 6, 6, false, false), false, false, [-1.0, 1.0, -0.5, 0.5]),
        ("2:1, quarter", plate_part(2.0, 1.0, 12, 8, true, true), true, true, [-1.0, 1.0, -0.5, 0.5]),
        ("2:1, half y", plate_part(2.0, 1.0, 10, 8, false, true), false, true, [-1.0, 1.0, -0.5, 0.5]),
    ];
    for (name, g, mx, my, loaded) in cases {
        let v = g.all_vertices();
        let tr = &flexibility(&Surface::new(&g, e, nu, (mx, my), &v)) * &ones(v.len());
        let reference = weighted_love(&g, loaded, e, nu);
        let scale = reference.iter().cloned().fold(0.0, f64::max);
        let err = (0..v.len()).map(|i| (tr[(i, 0)] - reference[i]).abs()).fold(0.0, f64::max) / scale;
        println!("{name}: max |T·1 − ∫H u_Love| / max = {err:.1e}");
        assert!(err < 1e-11, "{name}: {err:e}");
    }
}

/// Observed order from three successive errors on meshes refined by 2.
fn order(e: &[f64]) -> f64 {
    let k = e.len();
    (e[k - 2] / e[k - 1]).abs().log2()
}

/// Goal: nodal settlements recovered from the Galerkin settlement T·r converge to Love's point
/// values. Two recoveries: lumped s_i = (T r)_i / w_i, and the L2 projection M s = T r
/// (M = ∫ H_i H_j). At the centre the settlement is smooth: both converge at O(h²), within
/// 0.5 % from mesh 8. At a corner of the loaded area the exact settlement has a log-singular
/// gradient (u ≈ u_c + O(d ln d)), so any nodal average converges at O(h ln h) ~ O(h) only; the
/// L2-projected corner value extrapolates (Richardson with order 1) to 0.05 %. (T itself is
/// exact for this load — previous test — the error is entirely the point-value recovery.)
#[test]
fn uniform_pressure_nodal_settlements_converge() {
    for (lx, ly) in [(1.0, 1.0), (2.0, 1.0)] {
        let b = ly;
        let f = love::influence_factors(lx / ly);
        let (e, nu) = (1.0, 0.0);
        let k = b * (1.0 - nu * nu) / e; // u = I p B (1 − ν²)/E
        println!("\n{lx}x{ly} rectangle: I_centre = {:.6}, I_corner = {:.6}", f.centre, f.corner);
        println!(
            "{:>4} {:>10} {:>9} {:>10} {:>9} {:>10} {:>9} {:>10} {:>9}",
            "n", "lump ctr", "err %", "L2 ctr", "err %", "lump cnr", "err %", "L2 cnr", "err %"
        );
        let mut errs: Vec<[f64; 4]> = Vec::new();
        let mut l2_corner = Vec::new();
        for n in [4usize, 8, 16, 32] {
            let g = plate_part(lx, ly, n, n, false, false);
            let v = g.all_vertices();
            let tr = &flexibility(&Surface::new(&g, e, nu, (false, false), &v)) * &ones(v.len());
            let w = tributary_weights(&g, &v);
            let s = mass(&g).llt(Side::Lower).unwrap().solve(&tr);
            let (c, kc) = (g.index(n / 2, n / 2), g.index(0, 0));
            let vals = [tr[(c, 0)] / w[c] / k, s[(c, 0)] / k, tr[(kc, 0)] / w[kc] / k, s[(kc, 0)] / k];
            let exact = [f.centre, f.centre, f.corner, f.corner];
            let err: [f64; 4] = std::array::from_fn(|i| vals[i] / exact[i] - 1.0);
            println!(
                "{n:>4} {:>10.6} {:>9.4} {:>10.6} {:>9.4} {:>10.6} {:>9.4} {:>10.6} {:>9.4}",
                vals[0],
                100.0 * err[0],
                vals[1],
                100.0 * err[1],
                vals[2],
                100.0 * err[2],
                vals[3],
                100.0 * err[3]
            );
            if n >= 8 {
                assert!(err[0].abs() < 0.005 && err[1].abs() < 0.005, "centre at n = {n}: {err:?}");
            }
            errs.push(err);
            l2_corner.push(vals[3]);
        }
        let col = |i: usize| errs.iter().map(|e| e[i]).collect::<Vec<_>>();
        let (oc, ol2c, ok, ol2k) = (order(&col(0)), order(&col(1)), order(&col(2)), order(&col(3)));
        let rich = 2.0 * l2_corner[3] - l2_corner[2];
        println!(
            "observed order (16→32): centre lumped {oc:.2}, L2 {ol2c:.2}; corner lumped {ok:.2}, L2 \
             {ol2k:.2}; L2 corner Richardson(p=1) {rich:.6} ({:+.3} %)",
            100.0 * (rich / f.corner - 1.0)
        );
        assert!(oc > 1.8 && ol2c > 1.8, "centre order {oc} {ol2c}");
        assert!(ok > 0.6 && (0.8..1.2).contains(&ol2k), "corner order {ok} {ol2k}");
        assert!((rich / f.corner - 1.0).abs() < 5e-4, "Richardson corner {rich}");
    }
}

// ---------------------------------------------------------------------------------------------
// Mirror symmetry.

/// Goal: a half or quarter model with images reproduces the full model's nodal settlements
/// s_i = (T r)_i / w_i for a symmetric, non-uniform pressure, to round-off (1e-12). (The
/// Galerkin sums themselves differ by the factor 2 or 4 at vertices on the mirror planes,
/// whose hats the modelled part truncates; s_i does not.)
#[test]
fn mirror_images_reproduce_full_model() {
    let (lx, ly, n) = (2.0, 1.5, 12);
    let pressure = |x: f64, y: f64| 1.0 + x * x + 0.5 * y.powi(4) + (2.0 * x * y).cos();
    let full = plate_part(lx, ly, n, n, false, false);
    let fv = full.all_vertices();
    let fr: Vec<f64> = fv.iter().map(|&v| full.coords(v)).map(|p| pressure(p[0], p[1])).collect();
    let fs = &flexibility(&Surface::new(&full, 1.0, 0.2, (false, false), &fv)) * &col(&fr);
    let fw = tributary_weights(&full, &fv);
    for (mx, my) in [(true, false), (false, true), (true, true)] {
        let part = plate_part(lx, ly, n, n, mx, my);
        let pv = part.all_vertices();
        let pr: Vec<f64> = pv.iter().map(|&v| part.coords(v)).map(|p| pressure(p[0], p[1])).collect();
        let ps = &flexibility(&Surface::new(&part, 1.0, 0.2, (mx, my), &pv)) * &col(&pr);
        let pw = tributary_weights(&part, &pv);
        let mut err: f64 = 0.0;
        for (k, &v) in pv.iter().enumerate() {
            let (i, j) = part.lattice(v);
            let (fi, fj) = (i + if mx { n / 2 } else { 0 }, j + if my { n / 2 } else { 0 });
            let f = full.index(fi, fj);
            let (a, b) = (ps[(k, 0)] / pw[k], fs[(f, 0)] / fw[f]);
            err = err.max((a - b).abs() / b.abs());
        }
        println!("mirror ({mx}, {my}): max relative difference from the full model {err:.1e}");
        assert!(err < 1e-12, "mirror ({mx}, {my}): {err:e}");
    }
}

// ---------------------------------------------------------------------------------------------
// Rigid square punch (Silva et al. 2001, eq. 37).

/// Rigid square punch of side B = 2a: impose the uniform settlement W (Galerkin weights W·w),
/// solve T r = W w, total force P = 4 wᵀr (quarter model). Returns c = W E B / ((1 − ν²) P).
fn punch_coefficient(nq: usize, e: f64, nu: f64) -> (f64, Vec<f64>) {
    let a = 1.0;
    let g = grid(0.0, 0.0, a, a, nq, nq);
    let v = g.all_vertices();
    let t = flexibility(&Surface::new(&g, e, nu, (true, true), &v));
    let w = tributary_weights(&g, &v);
    let r = t.llt(Side::Lower).expect("T is SPD").solve(&col(&w));
    let p = 4.0 * (0..v.len()).map(|i| w[i] * r[(i, 0)]).sum::<f64>();
    let c = e * 2.0 * a / ((1.0 - nu * nu) * p);
    (c, (0..v.len()).map(|i| r[(i, 0)]).collect())
}

/// Goal: the settlement coefficient c of the rigid square punch, W = c (1 − ν_b²) P/(E_b B),
/// and its convergence. The pressure has the edge singularity ~ d^(−1/2) (stronger at the
/// corners), so c converges at O(h) from above (the bilinear pressure space grows with the
/// mesh, and W/P is the minimum of a quadratic form over it). Richardson with the observed
/// order gives c = 0.8678, which is the electrostatic capacitance of the square plate,
/// C = 0.36679 · 4πε₀B, through the analogy (1 − ν²)/(πE) ↔ 1/(4πε₀): c = 1/(π · 0.36679)
/// = 0.86783. The paper's eq. (37) (Gorbunov-Possadov & Serebrjanyi 1961) uses 0.913, 5 %
/// higher — a reference constant of that approximate solution, not the converged value.
/// Even the paper's own mesh (6 × 6 quarter) gives c = 0.875 with this T.
#[test]
fn rigid_square_punch() {
    let (e, nu) = (1.0, 0.15);
    println!("\nrigid square punch: W = c (1 − ν²) P / (E B)");
    println!("{:>4} {:>6} {:>10} {:>11} {:>7} {:>11}", "nq", "n_c", "c", "Δc", "order", "Richardson");
    let meshes = [4usize, 8, 16, 32];
    let mut cs = Vec::new();
    for &nq in &meshes {
        let (c, r) = punch_coefficient(nq, e, nu);
        cs.push(c);
        let k = cs.len();
        let d = if k > 1 { cs[k - 2] - c } else { f64::NAN };
        let p = if k > 2 { ((cs[k - 3] - cs[k - 2]) / d).log2() } else { f64::NAN };
        let rich = if k > 2 { c - d / (2f64.powf(p) - 1.0) } else { f64::NAN };
        println!("{nq:>4} {:>6} {c:>10.6} {d:>11.3e} {p:>7.3} {rich:>11.6}", r.len());
        // all pressures positive, largest at the corner (edge singularity)
        assert!(r.iter().all(|&x| x > 0.0));
        let corner = r[(nq + 1) * (nq + 1) - 1];
        assert!(r.iter().all(|&x| x <= corner));
    }
    let (c6, _) = punch_coefficient(6, e, nu);
    println!("paper's mesh (6×6 quarter): c = {c6:.4}; eq. (37): 0.913");
    let k = cs.len();
    assert!(cs.windows(2).all(|w| w[1] < w[0]), "c decreases monotonically");
    let p = ((cs[k - 3] - cs[k - 2]) / (cs[k - 2] - cs[k - 1])).log2();
    assert!((0.85..1.15).contains(&p), "order {p}");
    let rich = cs[k - 1] - (cs[k - 2] - cs[k - 1]) / (2f64.powf(p) - 1.0);
    assert!((rich - 0.86783).abs() < 5e-4, "extrapolated c = {rich}");
    // independent of the elastic constants once scaled
    let (c2, _) = punch_coefficient(8, 7.0, 0.4);
    assert!((c2 - cs[1]).abs() < 1e-12);
    // eq. 37 reference, from the helper
    let wr = half_space::rigid_reference_settlement(1.0, 1.0, 1.0, 0.0);
    assert!((wr - 0.913 / 2.0).abs() < 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Quadrature errors.

/// Goal: document the far-field rule's error. At the threshold separation (2 × the longer
/// element side) and just beyond it, the Gauss–Gauss rule with 6 × 6 points per element agrees
/// with the closed-form/graded near-field rule to < 1e-10 relative (measured ≤ 7e-12), for
/// square and elongated elements; the near-field rule itself is converged to 1e-13 at 48
/// points per direction (compared with 96).
#[test]
fn far_rule_matches_near_rule_at_threshold() {
    let q = Quadrature::default();
    let fine = Quadrature { near_points: 96, ..q };
    let mut worst_far: f64 = 0.0;
    let mut worst_near: f64 = 0.0;
    for (hx, hy) in [(1.0, 1.0), (2.0, 1.0), (1.0, 4.0)] {
        let h = f64::max(hx, hy);
        for di in -7i64..=7 {
            for dj in -7i64..=7 {
                let sx = (di.abs() as f64 - 1.0).max(0.0) * hx;
                let sy = (dj.abs() as f64 - 1.0).max(0.0) * hy;
                let s = sx.hypot(sy) / h;
                let reference = element_pair(hx, hy, di, dj, &fine, false);
                let rel = |m: [[f64; 4]; 4]| {
                    (0..16)
                        .map(|k| (m[k / 4][k % 4] / reference[k / 4][k % 4] - 1.0).abs())
                        .fold(0.0, f64::max)
                };
                if s >= q.far_separation && s < q.far_separation + 1.5 {
                    worst_far = worst_far.max(rel(element_pair(hx, hy, di, dj, &q, true)));
                }
                if s < q.far_separation && di.abs() <= 3 && dj.abs() <= 3 {
                    worst_near = worst_near.max(rel(element_pair(hx, hy, di, dj, &q, false)));
                }
            }
        }
    }
    println!("far rule at the threshold: {worst_far:.1e}; near rule (48 vs 96 points): {worst_near:.1e}");
    assert!(worst_far < 1e-10, "far {worst_far:e}");
    assert!(worst_near < 1e-13, "near {worst_near:e}");
}

/// Goal: the default quadrature is converged at the level of T: halving the far-field threshold
/// error (8 points, threshold 3) changes T by < 1e-11 relative to its largest entry.
#[test]
fn t_converged_in_quadrature() {
    let g = plate_part(2.0, 2.0, 16, 16, true, true);
    let v = g.all_vertices();
    let t = flexibility(&Surface::new(&g, 1.0, 0.0, (true, true), &v));
    let q = Quadrature { near_points: 64, far_points: 8, far_separation: 3.0 };
    let t2 = flexibility_with(&Surface::new(&g, 1.0, 0.0, (true, true), &v), &q);
    let scale = (0..v.len()).map(|i| t[(i, i)]).fold(0.0, f64::max);
    let mut err: f64 = 0.0;
    for i in 0..v.len() {
        for j in 0..v.len() {
            err = err.max((t[(i, j)] - t2[(i, j)]).abs());
        }
    }
    println!("T(default) vs T(finer quadrature): {:.1e} of max diagonal", err / scale);
    assert!(err < 1e-11 * scale);
    // κ scaling
    let t3 = flexibility(&Surface::new(&g, 2.0, 0.45, (true, true), &v));
    let ratio = compliance(2.0, 0.45) / compliance(1.0, 0.0);
    assert!((t3[(3, 7)] - ratio * t[(3, 7)]).abs() < 1e-15 * t[(3, 7)].abs());
}

// ---------------------------------------------------------------------------------------------
// Timing (ignored: `cargo test --release --test engine half_space::timing -- --ignored --nocapture`).

#[test]
#[ignore]
fn timing() {
    for (n, mx, my) in [(21usize, false, false), (22, true, true), (44, false, false), (44, true, true)] {
        let g = if mx { grid(0.0, 0.0, 1.0, 1.0, n, n) } else { grid(-1.0, -1.0, 2.0, 2.0, n, n) };
        let v = g.all_vertices();
        let t0 = std::time::Instant::now();
        let t = flexibility(&Surface::new(&g, 1.0, 0.3, (mx, my), &v));
        let build = t0.elapsed().as_secs_f64();
        let t1 = std::time::Instant::now();
        let ok = t.llt(Side::Lower).is_ok();
        let chol = t1.elapsed().as_secs_f64();
        println!(
            "n_c = {:>5} (mirror {mx},{my}): T in {build:.3} s, {:.1} MB; Cholesky {chol:.3} s ({ok})",
            v.len(),
            (v.len() * v.len() * 8) as f64 / 1e6
        );
    }
}

/// Optional: the punch on a finer mesh (64 × 64 quarter, n_c = 4225), for the extrapolation.
#[test]
#[ignore]
fn rigid_square_punch_fine() {
    let mut cs = Vec::new();
    for nq in [16usize, 32, 64] {
        let (c, _) = punch_coefficient(nq, 1.0, 0.0);
        println!("nq = {nq}: c = {c:.7}");
        cs.push(c);
    }
    let p = ((cs[0] - cs[1]) / (cs[1] - cs[2])).log2();
    println!("order {p:.3}, Richardson {:.6}", cs[2] - (cs[1] - cs[2]) / (2f64.powf(p) - 1.0));
}

/// Issue 4, memory guard: a half-space scene is sized before the dense T is allocated and
/// refused with the estimate when it exceeds the budget; the same mesh on Winkler springs is
/// never sized with a dense n_c × n_c block. Scene: ex32-point-g30 on a 300 × 300 full mesh
/// (no symmetry: 90 601 contact nodes, a dense T of 61 GiB, 48 bytes per entry with its
/// triplets and compressed copy: ~367 GiB), budget 1 GiB.
#[test]
fn memory_guard_refuses_a_dense_t_beyond_the_budget() {
    use tensionless::model::Model;
    use tensionless::resources::estimate_model;
    use tensionless::run::{analyse_with, Options};
    use tensionless::scene::{examples, FoundationModel, Scene, Symmetry};
    let mut s = Scene::from_toml_str(examples::get("ex32-point-g30").unwrap()).unwrap();
    s.mesh.nx = 300;
    s.mesh.ny = 300;
    s.mesh.symmetry = Symmetry::None;
    let opts = Options { memory_budget: 1 << 30, ..Options::default() };
    let t0 = std::time::Instant::now();
    match analyse_with(&s, &opts) {
        Err(tensionless::Error::Resource(m)) => {
            println!("refused in {:.2} s: {m}", t0.elapsed().as_secs_f64());
            assert!(m.contains("GiB") && m.contains("90601 contact nodes"), "{m}");
        }
        Err(e) => panic!("expected a resource refusal, got {e}"),
        Ok(_) => panic!("a 61 GiB dense T was attempted under a 1 GiB budget"),
    }
    let nc = 301u64 * 301;
    let hs = estimate_model(&Model::new(&s), true);
    assert!(hs.assembly >= nc * nc * 8, "the dense T must be in the estimate");
    s.foundation.model = FoundationModel::Winkler;
    s.foundation.modulus = 1.0;
    let wk = estimate_model(&Model::new(&s), false);
    // (the sparse factorization's band estimate is the same for both: compare the assembly)
    assert!(wk.assembly < nc * nc, "Winkler assembly estimate {} B has no dense n_c² term", wk.assembly);
    // the condensation's dense workspace (its Schur complement becomes the LCP's M, which the
    // LCP's estimate counts: src/resources.rs)
    assert_eq!(hs.factorization - wk.factorization, nc * nc * 8, "dense T block of the condensation");
}

/// Goal (issue 4): uniform pressure on the half-space under a plate of negligible stiffness — the
/// engine's own route (assembly, bilateral solve, probes), not T alone. Square 1 × 1, q = 1,
/// E_b = 1, ν_b = 0, Kirchhoff plate with D = 8.3e-11 (γ = 4.7e9: the plate follows the
/// foundation), bilateral contact, n × n full mesh (a quarter modelled). Compared: the plate
/// deflection at the centre and the corner against Love/Steinbrenner (I = 1.122200, 0.561100).
/// Also the pointwise surface settlement of the nodal pressure field, κ Σ r_j ∫H_j/ρ
/// (closed-form bilinear potentials), which for uniform pressure is Love's exactly.
/// Tolerances: centre 0.5 % from n = 8 (the issue's; observed 0.11 % at 8, 4e-5 at 16); the
/// corner deflection converges at O(h) — the Galerkin contact condition ∫Hᵢ(w − u) = 0 pins a
/// tributary average of a settlement whose gradient is log-singular at the corner — so it is
/// within 0.5 % only from n ≈ 80; asserted: order within [0.8, 1.2] and its p = 1 Richardson
/// extrapolation from 16, 32 within 0.1 %. Pointwise settlement: 1e-12 (closed form).
#[test]
fn negligible_stiffness_plate_on_uniform_pressure() {
    use tensionless::scene::Scene;
    let f = love::influence_factors(1.0);
    let mut corner = Vec::new();
    println!("\nflexible plate on the half-space, uniform q: plate deflection / (q B (1 − ν²)/E)");
    println!("{:>4} {:>10} {:>9} {:>10} {:>9}", "n", "centre", "err %", "corner", "err %");
    for n in [8usize, 16, 32] {
        let text = format!(
            "schema = 1\n[plate]\ntheory = \"kirchhoff\"\nlx = 1.0\nly = 1.0\nthickness = 0.01\nyoung = 1e-3\n\
             poisson = 0.0\n[mesh]\nnx = {n}\nny = {n}\n[foundation]\nmodel = \"half-space\"\nyoung = 1.0\n\
             poisson = 0.0\ncontact = \"bilateral\"\n[[load]]\nkind = \"uniform\"\npressure = 1.0\n\
             [[probe]]\nname = \"c\"\nx = 0.0\ny = 0.0\n[[probe]]\nname = \"k\"\nx = 0.5\ny = 0.5\n"
        );
        let s = Scene::from_toml_str(&text).unwrap();
        let r = tensionless::run::run(&s).unwrap();
        let (wc, wk) = (r.probes["c"].w, r.probes["k"].w);
        let (ec, ek) = (wc / f.centre - 1.0, wk / f.corner - 1.0);
        println!("{n:>4} {wc:>10.6} {:>9.4} {wk:>10.6} {:>9.4}", 100.0 * ec, 100.0 * ek);
        assert!(ec.abs() < 0.005, "centre at n = {n}: {ec:.2e}");
        // the pressure of a plate that follows the foundation under a uniform load is uniform
        assert!((r.probes["c"].reaction - 1.0).abs() < 1e-6, "reaction {}", r.probes["c"].reaction);
        corner.push(wk);
    }
    let (e16, e32) = (corner[1] / f.corner - 1.0, corner[2] / f.corner - 1.0);
    let p = (e16 / e32).log2();
    let rich = 2.0 * corner[2] - corner[1];
    println!(
        "corner: order {p:.2}, Richardson (p = 1) {rich:.6} ({:+.3} %)",
        100.0 * (rich / f.corner - 1.0)
    );
    assert!((0.8..1.2).contains(&p), "corner order {p}");
    assert!((rich / f.corner - 1.0).abs() < 1e-3, "corner Richardson {rich}");
    // pointwise settlement of a uniform nodal pressure: Σ_elements Σ_b g_b = ∫ 1/ρ over the square
    let g = plate_part(1.0, 1.0, 8, 8, false, false);
    let point = |x: f64, y: f64| -> f64 {
        let mut u = 0.0;
        for ey in 0..8 {
            for ex in 0..8 {
                let x0 = g.x0 + ex as f64 * g.hx;
                let y0 = g.y0 + ey as f64 * g.hy;
                let pot = half_space::bilinear_potentials(x, y, [x0, x0 + g.hx, y0, y0 + g.hy]);
                u += pot.iter().sum::<f64>();
            }
        }
        u * compliance(1.0, 0.0)
    };
    let (pc, pk) = (point(0.0, 0.0), point(0.5, 0.5));
    println!("pointwise settlement: centre {pc:.12} corner {pk:.12}");
    assert!((pc / f.centre - 1.0).abs() < 1e-12 && (pk / f.corner - 1.0).abs() < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Unequal rectangles and masked grids (src/foundation/half_space_cells.rs).

use super::half_space_fft::rand_vec;
use tensionless::foundation::element_pressure;
use tensionless::foundation::half_space_cells::{flexibility_cells, PressureCell};
use tensionless::foundation::half_space_fft::FftFlexibility;

/// The active cells of the tensor grid `xs` × `ys` (cell (i, j) active if `active(i, j)`),
/// with one unknown per vertex that touches an active cell and is not `supported(x, y)`,
/// numbered in vertex order (row by row, x fastest). Returns the cells and vertex → unknown.
fn tensor_cells(
    xs: &[f64],
    ys: &[f64],
    active: &dyn Fn(usize, usize) -> bool,
    supported: &dyn Fn(f64, f64) -> bool,
) -> (Vec<PressureCell>, Vec<Option<usize>>) {
    let (nx, ny) = (xs.len() - 1, ys.len() - 1);
    let vid = |i: usize, j: usize| j * (nx + 1) + i;
    let mut touched = vec![false; (nx + 1) * (ny + 1)];
    for j in 0..ny {
        for i in 0..nx {
            if active(i, j) {
                for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                    touched[vid(i + di, j + dj)] = true;
                }
            }
        }
    }
    let mut unknown = vec![None; touched.len()];
    let mut n = 0;
    for j in 0..=ny {
        for i in 0..=nx {
            if touched[vid(i, j)] && !supported(xs[i], ys[j]) {
                unknown[vid(i, j)] = Some(n);
                n += 1;
            }
        }
    }
    let mut cells = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            if active(i, j) {
                cells.push(PressureCell {
                    rect: [xs[i], xs[i + 1], ys[j], ys[j + 1]],
                    corners: [
                        unknown[vid(i, j)],
                        unknown[vid(i + 1, j)],
                        unknown[vid(i + 1, j + 1)],
                        unknown[vid(i, j + 1)],
                    ],
                });
            }
        }
    }
    (cells, unknown)
}

fn n_unknowns(cells: &[PressureCell]) -> usize {
    cells.iter().flat_map(|c| c.corners.iter().flatten()).max().map_or(0, |k| k + 1)
}

/// max |a − b| / max |b|
fn mat_rel(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
    assert_eq!((a.nrows(), a.ncols()), (b.nrows(), b.ncols()));
    let mut d: f64 = 0.0;
    let mut s: f64 = 0.0;
    for j in 0..b.ncols() {
        for i in 0..b.nrows() {
            d = d.max((a[(i, j)] - b[(i, j)]).abs());
            s = s.max(b[(i, j)].abs());
        }
    }
    d / s
}

/// Source/idea: on a uniform grid `flexibility_cells` looks its pairs up in the same
/// element-offset table as `flexibility`, so both are the same sums in another order.
/// Goal: the cell assembly reproduces today's T (bilinear and constant pressures, Galerkin and
/// collocation) on full uniform grids, with and without mirrors, a supported edge left out.
/// Mesh: 2 × 1 plate 8 × 6 elements (full), its halves and quarter (aspect-2 elements).
/// Parameters: E_b = 30e6, ν_b = 0.15. Tolerance 1e-13 of max |T|: round-off of the
/// reordered sums (measured printed).
#[test]
fn cells_on_uniform_grid_equal_flexibility() {
    let mut worst: f64 = 0.0;
    for (mx, my) in [(false, false), (true, false), (false, true), (true, true)] {
        let g = plate_part(2.0, 1.0, 8, 12, mx, my);
        // drop the edge x = x_max (supported)
        let v: Vec<usize> = g.all_vertices().into_iter().filter(|&v| g.lattice(v).0 != g.nx).collect();
        let surface = Surface::new(&g, 30e6, 0.15, (mx, my), &v);
        let t = flexibility(&surface);
        let (cells, cx, cy) = surface.cells();
        let tc = flexibility_cells(&cells, v.len(), 30e6, 0.15, cx, cy);
        for i in 0..tc.nrows() {
            for j in 0..i {
                assert_eq!(tc[(i, j)], tc[(j, i)]);
            }
        }
        let e = mat_rel(&tc, &t);
        assert!(e <= 1e-13, "bilinear mirror ({mx},{my}): {e:e}");
        worst = worst.max(e);
        let rects: Vec<[f64; 4]> = cells.iter().map(|c| c.rect).collect();
        for colloc in [false, true] {
            let t0 = element_pressure::half_space_flexibility(&g, 30e6, 0.15, mx, my, colloc);
            let t1 = element_pressure::half_space_flexibility_cells(&rects, 30e6, 0.15, cx, cy, colloc);
            let e = mat_rel(&t1, &t0);
            assert!(e <= 1e-13, "constant (collocation {colloc}) mirror ({mx},{my}): {e:e}");
            worst = worst.max(e);
        }
        assert!(element_pressure::collocation_is_symmetric(&rects));
    }
    println!("cells vs uniform-grid T: {worst:.1e} of max |T|");
}

/// Prolongation P (fine unknowns × coarse unknowns): the coarse hats at the fine vertices,
/// evaluated in an active coarse cell that contains the vertex.
fn prolongation(
    coarse: &[PressureCell],
    nc: usize,
    xs: &[f64],
    ys: &[f64],
    fine_unknown: &[Option<usize>],
    nf: usize,
) -> Mat<f64> {
    let mut p = Mat::<f64>::zeros(nf, nc);
    let nxf = xs.len() - 1;
    for (v, k) in fine_unknown.iter().enumerate() {
        let Some(k) = *k else { continue };
        let (x, y) = (xs[v % (nxf + 1)], ys[v / (nxf + 1)]);
        let cell = coarse
            .iter()
            .find(|c| c.rect[0] <= x && x <= c.rect[1] && c.rect[2] <= y && y <= c.rect[3])
            .expect("fine unknown inside an active coarse cell");
        let s = (x - cell.rect[0]) / (cell.rect[1] - cell.rect[0]);
        let t = (y - cell.rect[2]) / (cell.rect[3] - cell.rect[2]);
        let n = [(1.0 - s) * (1.0 - t), s * (1.0 - t), s * t, (1.0 - s) * t];
        for (corner, value) in cell.corners.iter().zip(n) {
            if let Some(j) = *corner {
                p[(k, j)] = value;
            }
        }
    }
    p
}

/// Source/idea: the hat space of a graded grid is a subspace of the hat space of a finer
/// uniform grid containing all its lines; with P the prolongation (coarse hats interpolated at
/// the fine vertices), the Galerkin T of the graded grid is exactly Pᵀ T_fine P. Likewise a
/// constant pressure on a coarse cell is the sum of the fine cells' indicators: T = Qᵀ T_fine Q.
/// Goal: the unequal-rectangle pair rules (graded near field with unequal touching cells,
/// adapted far field) against the uniform-grid table, with an L-shaped mask, a supported edge
/// and mirror planes at non-zero c.
/// Mesh: coarse lines x = c + {0, 1, 3, 4, 5}, y = d + {0, 0.5, 1.5, 2, 3} (ratios ≤ 2), the
/// coarse cell (3, 3) inactive (L shape), the edge x = c + 5 supported; fine = uniform 1 × 0.5
/// grid on the same rectangle. Mirrors: none, x at c = 0.7, both at (0.7, −0.3).
/// Tolerance 1e-10 of max |T|: the quadrature (≈ 1e-11 per pair), not round-off.
#[test]
fn graded_grid_is_prolongation_of_fine_grid() {
    let mut worst: (f64, f64) = (0.0, 0.0);
    for (mx, my) in [(false, false), (true, false), (true, true)] {
        let (c, d) = (0.7, -0.3);
        let shift = |v: &[f64], o: f64| v.iter().map(|x| x + o).collect::<Vec<_>>();
        let xc = shift(&[0.0, 1.0, 3.0, 4.0, 5.0], c);
        let yc = shift(&[0.0, 0.5, 1.5, 2.0, 3.0], d);
        let xf = shift(&[0.0, 1.0, 2.0, 3.0, 4.0, 5.0], c);
        let yf = shift(&[0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0], d);
        let supported = |x: f64, _y: f64| (x - (c + 5.0)).abs() < 1e-12;
        let coarse_active = |i: usize, j: usize| !(i == 3 && j == 3);
        let (cc, _) = tensor_cells(&xc, &yc, &coarse_active, &supported);
        // a fine cell is active when its centre lies in an active coarse cell
        let fine_active = |i: usize, j: usize| {
            let (x, y) = (0.5 * (xf[i] + xf[i + 1]), 0.5 * (yf[j] + yf[j + 1]));
            cc.iter().any(|e| e.rect[0] < x && x < e.rect[1] && e.rect[2] < y && y < e.rect[3])
        };
        let (cf, fu) = tensor_cells(&xf, &yf, &fine_active, &supported);
        let (nc, nf) = (n_unknowns(&cc), n_unknowns(&cf));
        let mirror = (mx.then_some(c), my.then_some(d));
        let tc = flexibility_cells(&cc, nc, 1.0, 0.3, mirror.0, mirror.1);
        let tf = flexibility_cells(&cf, nf, 1.0, 0.3, mirror.0, mirror.1);
        let p = prolongation(&cc, nc, &xf, &yf, &fu, nf);
        let ptp = p.transpose() * &tf * &p;
        let e = mat_rel(&tc, &ptp);
        assert!(e < 1e-10, "bilinear, mirror ({mx},{my}): {e:e}");
        assert!(tc.llt(Side::Lower).is_ok());
        worst.0 = worst.0.max(e);
        // constant pressures: Q[f, e] = 1 if fine cell f lies in coarse cell e
        let rc: Vec<[f64; 4]> = cc.iter().map(|c| c.rect).collect();
        let rf: Vec<[f64; 4]> = cf.iter().map(|c| c.rect).collect();
        let q = Mat::<f64>::from_fn(rf.len(), rc.len(), |f, e| {
            let (x, y) = (0.5 * (rf[f][0] + rf[f][1]), 0.5 * (rf[f][2] + rf[f][3]));
            let r = rc[e];
            if r[0] < x && x < r[1] && r[2] < y && y < r[3] {
                1.0
            } else {
                0.0
            }
        });
        let kc = element_pressure::half_space_flexibility_cells(&rc, 1.0, 0.3, mirror.0, mirror.1, false);
        let kf = element_pressure::half_space_flexibility_cells(&rf, 1.0, 0.3, mirror.0, mirror.1, false);
        let e = mat_rel(&kc, &(q.transpose() * &kf * &q));
        assert!(e < 1e-10, "constant, mirror ({mx},{my}): {e:e}");
        worst.1 = worst.1.max(e);
        assert!(!element_pressure::collocation_is_symmetric(&rc));
        let kcol = element_pressure::half_space_flexibility_cells(&rc, 1.0, 0.3, mirror.0, mirror.1, true);
        assert!(
            (kcol[(0, 1)] - kcol[(1, 0)]).abs() > 1e-3 * kcol[(0, 1)].abs(),
            "collocation on unequal cells"
        );
    }
    println!("graded vs PᵀT_fine P: bilinear {:.1e}, constant {:.1e} of max |T|", worst.0, worst.1);
}

/// Corner permutations of the reflections (independent copy of the module's SIGMA).
const SIGMA_T: [[usize; 4]; 4] = [[0, 1, 2, 3], [1, 0, 3, 2], [3, 2, 1, 0], [2, 3, 0, 1]];

/// Brute-force masked T: every ordered pair of active elements and every image, the pair
/// matrix by `element_pair` with the module's near/far rule, scattered to the unknowns.
fn brute_force_masked(
    g: &VertexGridSpec,
    active: &[bool],
    unknown: &[Option<usize>],
    n: usize,
    mirror: (bool, bool),
) -> Mat<f64> {
    let q = Quadrature::default();
    let mut t = Mat::<f64>::zeros(n, n);
    let el: Vec<(i64, i64)> =
        (0..g.nx * g.ny).filter(|&e| active[e]).map(|e| ((e % g.nx) as i64, (e / g.nx) as i64)).collect();
    let corner = [(0, 0), (1, 0), (1, 1), (0, 1)];
    let unk =
        |i: i64, j: i64, a: usize| unknown[g.index((i + corner[a].0) as usize, (j + corner[a].1) as usize)];
    for &(ri, rj) in &el {
        for &(si, sj) in &el {
            for s in 0..4usize {
                if (s & 1 == 1 && !mirror.0) || (s & 2 == 2 && !mirror.1) {
                    continue;
                }
                let ii = if s & 1 == 1 { -si - 1 } else { si };
                let jj = if s & 2 == 2 { -sj - 1 } else { sj };
                let (di, dj) = (ii - ri, jj - rj);
                let sx = (di.abs() as f64 - 1.0).max(0.0) * g.hx;
                let sy = (dj.abs() as f64 - 1.0).max(0.0) * g.hy;
                let far = sx.hypot(sy) >= q.far_separation * g.hx.max(g.hy);
                let m = element_pair(g.hx, g.hy, di, dj, &q, far);
                for (a, ma) in m.iter().enumerate() {
                    let Some(i) = unk(ri, rj, a) else { continue };
                    for b in 0..4 {
                        let Some(j) = unk(si, sj, b) else { continue };
                        t[(i, j)] += compliance(2.0, 0.25) * ma[SIGMA_T[s][b]];
                    }
                }
            }
        }
    }
    t
}

/// Source/idea: eq. (22) with hats restricted to the active cells is the element-pair sum over
/// active cells. Goal: the dense masked T (Surface::with_active → flexibility_cells on the
/// lattice) equals an independent brute-force pair sum, is symmetric positive definite, and the
/// FFT operator with the same mask applies the same matrix (random vectors) with the same
/// diagonal. Mesh: 7 × 6 uniform grid (h = 0.5 × 0.4), an L-shaped outline (the 3 × 2 corner
/// x, y high removed) and a one-cell opening, the edge x = x_max supported; the grid starts at
/// (0.5, −0.2), mirrors at those first lines in every combination. Parameters E_b = 2,
/// ν_b = 0.25. Tolerance 1e-12 relative: same pair integrals in another order (brute force:
/// the coincident blocks' quadrature asymmetry, ≤ 1e-13; FFT: ε log N per transform).
#[test]
fn masked_grid_dense_brute_force_and_fft() {
    let g = VertexGridSpec { x0: 0.5, y0: -0.2, hx: 0.5, hy: 0.4, nx: 7, ny: 6 };
    let active: Vec<bool> = (0..g.nx * g.ny)
        .map(|e| {
            let (i, j) = (e % g.nx, e / g.nx);
            !((i >= 4 && j >= 4) || (i == 2 && j == 2))
        })
        .collect();
    let mut touched = vec![false; g.n_vertices()];
    for e in (0..g.nx * g.ny).filter(|&e| active[e]) {
        let (i, j) = (e % g.nx, e / g.nx);
        for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
            touched[g.index(i + di, j + dj)] = true;
        }
    }
    let vertices: Vec<usize> =
        (0..g.n_vertices()).filter(|&v| touched[v] && g.lattice(v).0 != g.nx).collect();
    let mut unknown = vec![None; g.n_vertices()];
    for (k, &v) in vertices.iter().enumerate() {
        unknown[v] = Some(k);
    }
    let n = vertices.len();
    let (mut wd, mut wf, mut wg): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for mirror in [(false, false), (true, false), (false, true), (true, true)] {
        let surface = Surface::new(&g, 2.0, 0.25, mirror, &vertices).with_active(&active);
        let t = flexibility(&surface);
        let bf = brute_force_masked(&g, &active, &unknown, n, mirror);
        let e = mat_rel(&t, &bf);
        assert!(e < 1e-12, "dense vs brute force, mirror {mirror:?}: {e:e}");
        wd = wd.max(e);
        for i in 0..n {
            for j in 0..i {
                assert_eq!(t[(i, j)], t[(j, i)]);
            }
        }
        assert!(t.llt(Side::Lower).is_ok(), "masked T not positive definite");
        let op = FftFlexibility::new(&surface);
        for seed in 1..4 {
            let r = rand_vec(n, seed);
            let tr: Vec<f64> = (0..n).map(|i| (0..n).map(|j| t[(i, j)] * r[j]).sum()).collect();
            let fr = op.apply(&r);
            let scale = tr.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let e = tr.iter().zip(&fr).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / scale;
            assert!(e < 1e-12, "FFT vs dense, mirror {mirror:?}: {e:e}");
            wf = wf.max(e);
        }
        for (k, d) in op.diagonal().iter().enumerate() {
            let e = (d - t[(k, k)]).abs() / t[(k, k)];
            assert!(e < 1e-12, "diagonal {k}, mirror {mirror:?}: {e:e}");
            wg = wg.max(e);
        }
        // the preconditioner (unmasked circulant) stays symmetric positive: zᵀBz > 0
        let z = rand_vec(n, 9);
        let bz = op.precondition(&z);
        assert!(z.iter().zip(&bz).map(|(a, b)| a * b).sum::<f64>() > 0.0);
    }
    // no mask: with_active(all true) is the unmasked matrix
    let all = vec![true; g.nx * g.ny];
    let v = g.all_vertices();
    let t0 = flexibility(&Surface::new(&g, 2.0, 0.25, (true, true), &v));
    let t1 = flexibility(&Surface::new(&g, 2.0, 0.25, (true, true), &v).with_active(&all));
    assert!(mat_rel(&t1, &t0) < 1e-13);
    println!("masked: dense vs brute force {wd:.1e}, FFT vs dense {wf:.1e}, diagonal {wg:.1e}");
}

/// Source/idea: the images about x = c are a translation of the images about x = 0.
/// Goal: mirror planes at c ≠ 0 give the same T as at c = 0 for the shifted grid — for the
/// uniform-grid paths (dense, constant, FFT: nothing depends on x0, bit for bit) and for
/// graded cells (general pair rules: the same to round-off of the shifted coordinates).
/// Mesh: uniform 6 × 4 quarter (h = 0.25 × 0.5) at (0, 0) and at (1.3, −0.45); graded lines
/// {0, 0.5, 1, 2, 3, 3.5} × {0, 1, 1.5, 2} and the same shifted by (1.3, −0.45).
/// Tolerance: bit for bit (uniform), 1e-12 of max |T| (graded).
#[test]
fn mirror_plane_position_is_a_translation() {
    let (c, d) = (1.3, -0.45);
    let g0 = VertexGridSpec { x0: 0.0, y0: 0.0, hx: 0.25, hy: 0.5, nx: 6, ny: 4 };
    let g1 = VertexGridSpec { x0: c, y0: d, ..g0 };
    let v = g0.all_vertices();
    let a = flexibility(&Surface::new(&g0, 1.0, 0.3, (true, true), &v));
    let b = flexibility(&Surface::new(&g1, 1.0, 0.3, (true, true), &v));
    assert!(mat_rel(&a, &b) == 0.0);
    for colloc in [false, true] {
        let a = element_pressure::half_space_flexibility(&g0, 1.0, 0.3, true, true, colloc);
        let b = element_pressure::half_space_flexibility(&g1, 1.0, 0.3, true, true, colloc);
        assert!(mat_rel(&a, &b) == 0.0);
    }
    let r = rand_vec(v.len(), 5);
    let fa = FftFlexibility::new(&Surface::new(&g0, 1.0, 0.3, (true, true), &v)).apply(&r);
    let fb = FftFlexibility::new(&Surface::new(&g1, 1.0, 0.3, (true, true), &v)).apply(&r);
    assert_eq!(fa, fb);
    let mut worst: f64 = 0.0;
    for (mx, my) in [(true, false), (false, true), (true, true)] {
        let lines = |o: f64, v: &[f64]| v.iter().map(|x| x + o).collect::<Vec<_>>();
        let t = |o: (f64, f64)| {
            let xs = lines(o.0, &[0.0, 0.5, 1.0, 2.0, 3.0, 3.5]);
            let ys = lines(o.1, &[0.0, 1.0, 1.5, 2.0]);
            let (cells, _) = tensor_cells(&xs, &ys, &|_, _| true, &|_, _| false);
            flexibility_cells(&cells, n_unknowns(&cells), 1.0, 0.3, mx.then_some(o.0), my.then_some(o.1))
        };
        let e = mat_rel(&t((c, d)), &t((0.0, 0.0)));
        assert!(e < 1e-12, "graded, mirror ({mx},{my}): {e:e}");
        worst = worst.max(e);
    }
    println!("graded cells, mirrors at (c, d) vs (0, 0): {worst:.1e}");
}

/// Timing of the cell assembly (ignored: `cargo test --release --test engine
/// half_space::cells_timing -- --ignored --nocapture`): ≈ 2000 cells, graded (lines refined
/// geometrically towards the free edges, neighbour ratio 1.25, quarter with both mirrors and
/// full) and uniform with an L-shaped mask (lattice table).
#[test]
#[ignore]
fn cells_timing() {
    // graded: 45 intervals per side, refined towards x = 1 (the free edge of the quarter)
    let graded = |n: usize| {
        let h: Vec<f64> = (0..n).map(|i| 1.25f64.powf(-((i + 12).saturating_sub(n) as f64))).collect();
        let s: f64 = h.iter().sum();
        let mut xs = vec![0.0];
        for hi in h {
            xs.push(xs.last().unwrap() + hi / s);
        }
        xs
    };
    let xs = graded(45);
    for (mx, my) in [(false, false), (true, true)] {
        let (cells, _) = tensor_cells(&xs, &xs, &|_, _| true, &|_, _| false);
        let n = n_unknowns(&cells);
        let t0 = std::time::Instant::now();
        let t = flexibility_cells(&cells, n, 1.0, 0.3, mx.then_some(0.0), my.then_some(0.0));
        println!(
            "graded 45², {} cells, n = {n}, mirrors ({mx},{my}): {:.2} s",
            cells.len(),
            t0.elapsed().as_secs_f64()
        );
        assert!(t[(0, 0)] > 0.0);
        let rects: Vec<[f64; 4]> = cells.iter().map(|c| c.rect).collect();
        let t0 = std::time::Instant::now();
        let _ = element_pressure::half_space_flexibility_cells(
            &rects,
            1.0,
            0.3,
            mx.then_some(0.0),
            my.then_some(0.0),
            false,
        );
        println!("  constant Galerkin: {:.2} s", t0.elapsed().as_secs_f64());
    }
    let g = VertexGridSpec { x0: 0.0, y0: 0.0, hx: 1.0 / 52.0, hy: 1.0 / 52.0, nx: 52, ny: 52 };
    let active: Vec<bool> = (0..52 * 52).map(|e| !(e % 52 >= 26 && e / 52 >= 26)).collect();
    let mut touched = vec![false; g.n_vertices()];
    for e in (0..52 * 52).filter(|&e| active[e]) {
        let (i, j) = (e % 52, e / 52);
        for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
            touched[g.index(i + di, j + dj)] = true;
        }
    }
    let v: Vec<usize> = (0..g.n_vertices()).filter(|&v| touched[v]).collect();
    for mirror in [(false, false), (true, true)] {
        let s = Surface::new(&g, 1.0, 0.3, mirror, &v).with_active(&active);
        let t0 = std::time::Instant::now();
        let t = flexibility(&s);
        println!(
            "uniform 52² L-mask, 2028 cells, n = {}, mirrors {mirror:?}: {:.2} s",
            v.len(),
            t0.elapsed().as_secs_f64()
        );
        assert!(t[(0, 0)] > 0.0);
        let full = g.all_vertices();
        let t0 = std::time::Instant::now();
        let _ = flexibility(&Surface::new(&g, 1.0, 0.3, mirror, &full));
        println!("  (unmasked 52² flexibility, n = {}: {:.2} s)", full.len(), t0.elapsed().as_secs_f64());
    }
}
