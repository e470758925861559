//! Issue 9, item 3(b): the matrix-free half-space flexibility (src/foundation/half_space_fft.rs)
//! against the dense Galerkin matrix (src/foundation/half_space.rs).
//!
//! Goal: the FFT convolution of the element-pair kernels applies *the same matrix* as the dense
//! assembly — not an approximation — on the full plate and on every symmetric part (mirror
//! images about x = 0, y = 0, both), with supported vertices left out.
//!
//! Grids: 4 × 4, 8 × 8 (every column: T e_k, the whole matrix), 16 × 16 and 32 × 32 (random
//! pressure vectors), square and rectangular elements, a 2:1 plate.
//!
//! Tolerance 1e-12 relative to ‖T r‖∞ (the issue's): both sides are sums of the same
//! element-pair integrals; the FFT adds a round-off of about ε log₂(N) per transform times the
//! size of the kernel sums (measured: ≤ 4e-15, printed with `--nocapture`).

use tensionless::foundation::half_space::{flexibility, Surface, VertexGridSpec};
use tensionless::foundation::half_space_fft::FftFlexibility;

/// splitmix64 pseudo-random numbers in [−0.5, 1) (a pressure mostly positive, some negative):
/// the fuzzer's generator ([`tensionless::fuzz::Rng`]).
pub(crate) fn rand_vec(n: usize, seed: u64) -> Vec<f64> {
    let mut rng = tensionless::fuzz::Rng::new(seed);
    (0..n).map(|_| rng.unit() * 1.5 - 0.5).collect()
}

fn dense_apply(t: &faer::Mat<f64>, r: &[f64]) -> Vec<f64> {
    (0..t.nrows()).map(|i| (0..t.ncols()).map(|j| t[(i, j)] * r[j]).sum()).collect()
}

fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / scale
}

/// The cases: (nx, ny, hx, hy, mirror_x, mirror_y, drop a supported edge)
fn cases(n: usize) -> Vec<(usize, usize, f64, f64, bool, bool, bool)> {
    let mut v = Vec::new();
    for &(mx, my) in &[(false, false), (true, false), (false, true), (true, true)] {
        v.push((n, n, 1.0 / n as f64, 1.0 / n as f64, mx, my, false));
        v.push((n, n / 2, 2.0 / n as f64, 1.0 / n as f64, mx, my, true));
    }
    v
}

/// The vertex grid of one case and its pressure vertices (a simply supported edge x = x_max,
/// `drop_edge`, carries no pressure unknown).
fn case_grid(
    nx: usize,
    ny: usize,
    hx: f64,
    hy: f64,
    (mx, my): (bool, bool),
    drop_edge: bool,
) -> (VertexGridSpec, Vec<usize>) {
    let grid =
        VertexGridSpec { x0: if mx { 0.0 } else { -0.5 }, y0: if my { 0.0 } else { -0.5 }, hx, hy, nx, ny };
    let vertices: Vec<usize> =
        grid.all_vertices().into_iter().filter(|&v| !(drop_edge && grid.lattice(v).0 == nx)).collect();
    (grid, vertices)
}

fn check(n: usize, every_column: bool) -> f64 {
    let mut worst: f64 = 0.0;
    for (nx, ny, hx, hy, mx, my, drop_edge) in cases(n) {
        let (grid, vertices) = case_grid(nx, ny, hx, hy, (mx, my), drop_edge);
        let (young, poisson) = (3.0, 0.3);
        let t = flexibility(&Surface::new(&grid, young, poisson, (mx, my), &vertices));
        let op = FftFlexibility::new(&Surface::new(&grid, young, poisson, (mx, my), &vertices));
        let nc = vertices.len();
        let cols: Vec<Vec<f64>> = if every_column {
            (0..nc).map(|k| (0..nc).map(|i| if i == k { 1.0 } else { 0.0 }).collect()).collect()
        } else {
            (0..3).map(|s| rand_vec(nc, 17 + s + n as u64)).collect()
        };
        for r in &cols {
            let d = rel_diff(&op.apply(r), &dense_apply(&t, r));
            assert!(d <= 1e-12, "{nx}×{ny} mirror ({mx}, {my}) drop {drop_edge}: relative difference {d:e}");
            worst = worst.max(d);
        }
        let diag: Vec<f64> = (0..nc).map(|k| t[(k, k)]).collect();
        let d = rel_diff(op.diagonal(), &diag);
        assert!(d <= 1e-12, "{nx}×{ny} mirror ({mx}, {my}): diagonal differs by {d:e}");
    }
    println!("grid {n}: FFT T vs dense T, worst relative difference {worst:.2e}");
    worst
}

/// Every column of T (the whole matrix) on 4 × 4 and 8 × 8 grids.
#[test]
fn fft_flexibility_equals_dense_matrix_small_grids() {
    check(4, true);
    check(8, true);
}

/// Random pressures on 16 × 16 and 32 × 32 grids.
#[test]
fn fft_flexibility_equals_dense_matrix_16_and_32() {
    check(16, false);
    check(32, false);
}

/// The rigid-punch quadratic form $\mathbf b^\top T^{-1}\mathbf b$ of the matrix-free operator
/// ([`FftFlexibility::quadratic_form_cg`], stopped by its energy-norm error estimate at
/// [`RIGID_PUNCH_TOLERANCE`]) against a dense Cholesky solve of the dense T, on the 16 × 16 and
/// 32 × 32 cases above, b the positive vector 1 + rand.
///
/// TOLERANCE: 1e-11 relative: the CG value to 1e-12 (its estimate is the sum of a window of
/// increases, a lower bound of the error, hence a factor 10 of margin), the dense solve's
/// round-off κ(T) ε ≈ 1e-13.
#[test]
fn quadratic_form_cg_equals_dense_solve() {
    use tensionless::foundation::half_space_fft::RIGID_PUNCH_TOLERANCE;
    let mut worst: f64 = 0.0;
    for n in [16, 32] {
        for (nx, ny, hx, hy, mx, my, drop_edge) in cases(n) {
            let (grid, vertices) = case_grid(nx, ny, hx, hy, (mx, my), drop_edge);
            let surface = Surface::new(&grid, 3.0, 0.3, (mx, my), &vertices);
            let t = flexibility(&surface);
            let op = FftFlexibility::new(&surface);
            let b: Vec<f64> = rand_vec(vertices.len(), 5 + n as u64).iter().map(|v| 1.0 + v).collect();
            let rhs = faer::Mat::<f64>::from_fn(b.len(), 1, |i, _| b[i]);
            let llt = t.llt(faer::Side::Lower).expect("T is positive definite");
            use faer::linalg::solvers::Solve;
            let x = llt.solve(&rhs);
            let dense: f64 = (0..b.len()).map(|i| b[i] * x[(i, 0)]).sum();
            let cg = op.quadratic_form_cg(&b, RIGID_PUNCH_TOLERANCE, 2000).expect("CG converges");
            let d = (cg - dense).abs() / dense;
            assert!(d <= 1e-11, "{nx}×{ny} mirror ({mx}, {my}): bᵀT⁻¹b {cg} vs dense {dense}: {d:e}");
            worst = worst.max(d);
        }
    }
    println!("bᵀT⁻¹b by CG on the quadratic form vs dense Cholesky: worst relative difference {worst:.2e}");
}
