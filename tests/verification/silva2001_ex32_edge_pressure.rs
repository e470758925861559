// Silva, Silveira & Gonçalves (2001), §3.2 (issue 11, item 1): the contact pressure of a free
// Kirchhoff plate on the elastic half-space near its free edge — the cause of the node-to-node
// oscillation of the bilinear Galerkin pressure, and the post-processed element mean that an
// engineer reads instead.
//
// TEST GOAL: (1) the cause. (a) The pairing A of the bilinear pressure with the plate's
//            deflection space is inf-sup stable: the smallest generalized singular value of A
//            with respect to the L² masses of the two spaces does not decay with h. (b) The
//            oscillation is there without any plate: the rigid square punch (T r = W w, no plate
//            DOF at all) has the same alternation of the nodal pressures at the edge with the
//            bilinear pressure, and none with one constant pressure per element collocated at
//            the centres. So it is the Galerkin (H^{-1/2}) approximation of the d^{-1/2} edge
//            singularity by continuous bilinears, not the plate coupling: the edge node must
//            carry the singular last element, and Galerkin orthogonality compensates with an
//            undershoot at the next node.
//            (2) the fix that is reported: the element mean ∫_e r_b/|e| of the certified field
//            (`reaction_mean`, docs/method/foundations.md §6.3) along the x axis is non-decreasing
//            from x = a/2 to the edge on ex32-uniform-g3 and -g0.03, meshes 12 … 64, and it
//            converges at fixed x (the table printed).
// MESH:      n × n BFS elements on the full plate (a quarter modelled), n = 8 … 64.
// PARAMETERS: the built-in scenes ex32-uniform-g{0.03,3} (a = 1, D = 1, ν = ν_b = 0.15, q = 1).
// TOLERANCE: monotonicity beyond round-off: a decrease larger than 1e-9 of the largest value
//            fails (the values come from one certified solve; 1e-9 is the certificate's
//            relative threshold). Convergence (mesh-dependent): at x = 0.5a and 0.75a the
//            element means of successive meshes (32 → 48 → 64) change by less than 0.5 %
//            (observed at 3a/4 for γ = 3: 0.7164, 0.7155, 0.7141, i.e. 0.13 % and 0.19 %: the
//            point value converges, but not monotonically in h — the element mean at a fixed
//            point is a staircase of the mesh; on coarser meshes x = 0.75a is still inside the
//            few elements next to the edge where the singular part dominates: 24 → 32 changes
//            it by 3 %). inf-sup: σ_min stays above 0.5 and within 10 % of its value
//            on the coarsest mesh (observed: 0.988 at n = 8, 16 and 32, a stable pairing).

use nalgebra::DMatrix;
use tensionless::assembly::System;
use tensionless::element::quadrature::gauss_square;
use tensionless::foundation::{element_pressure, half_space};
use tensionless::model::Model;
use tensionless::scene::{examples, Foundation, Pressure, Scene};

fn ex32(tag: &str, n: usize) -> Scene {
    let mut s = Scene::from_toml_str(examples::get(&format!("ex32-uniform-g{tag}")).unwrap()).unwrap();
    s.mesh.nx = n;
    s.mesh.ny = n;
    s
}

fn dense(t: &tensionless::sparse::Triplets) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(t.nrows, t.ncols);
    for &(i, j, v) in &t.entries {
        m[(i, j)] += v;
    }
    m
}

/// Smallest generalized singular value of A (contact × free DOFs) with respect to the L² mass
/// M_r of the pressure space and the L² mass M_w of the plate deflection over the free DOFs:
/// σ² = λ_min(A M_w⁻¹ Aᵀ, M_r).
fn inf_sup(n: usize, pressure: Pressure) -> f64 {
    // a Winkler foundation of modulus 1 makes T the pressure mass matrix (consistent for the
    // bilinear space, |e| on the diagonal for the constant one), with the same A
    let mut s = ex32("3", n);
    s.foundation = Foundation::winkler(1.0).with_pressure(pressure);
    let model = Model::new(&s);
    let sys = System::assemble(&model, &s);
    let (a, mr) = (dense(&sys.A), dense(&sys.T));
    let nf = model.n_free;
    let mut mw = DMatrix::<f64>::zeros(nf, nf);
    for e in &model.elements {
        let dofs = model.element_dofs(e);
        let jac = 0.25 * e.rect.hx * e.rect.hy;
        for (xi, eta, wq) in gauss_square(4) {
            let nw = model.element.w_shape(&e.rect, xi, eta);
            for (li, &gi) in dofs.iter().enumerate() {
                let Some(i) = model.free_index[gi] else { continue };
                for (lj, &gj) in dofs.iter().enumerate() {
                    if let Some(j) = model.free_index[gj] {
                        mw[(i, j)] += nw[li] * nw[lj] * wq * jac;
                    }
                }
            }
        }
    }
    let x = mw.cholesky().expect("M_w SPD").solve(&a.transpose());
    let b = &a * x;
    let l = mr.cholesky().expect("M_r SPD").l();
    let li = l.clone().try_inverse().unwrap();
    let c = &li * b * li.transpose();
    let c = (&c + c.transpose()) * 0.5;
    c.symmetric_eigenvalues().iter().copied().fold(f64::INFINITY, f64::min).sqrt()
}

/// Rigid punch on the quarter of a square of half side 1 with n × n elements per quarter:
/// the pressures T r = W w (W = 1) along the edge row y = 0 from x = 0.5 to the edge
/// (bilinear: vertex values; constant: element values).
fn punch_row(n: usize, pressure: Pressure) -> Vec<f64> {
    let h = 1.0 / n as f64;
    let grid = half_space::VertexGridSpec { x0: 0.0, y0: 0.0, hx: h, hy: h, nx: n, ny: n };
    let (t, w, row): (faer::Mat<f64>, Vec<f64>, Vec<usize>) = match pressure {
        Pressure::Bilinear => {
            let v = grid.all_vertices();
            let t = half_space::flexibility(&half_space::Surface::new(&grid, 1.0, 0.0, (true, true), &v));
            (t, half_space::tributary_weights(&grid, &v), (n / 2..=n).collect())
        }
        _ => {
            let t = element_pressure::half_space_flexibility(
                &grid,
                1.0,
                0.0,
                true,
                true,
                pressure == Pressure::ConstantCollocation,
            );
            (t, vec![h * h; n * n], (n / 2..n).collect())
        }
    };
    let nt = w.len();
    let tm = DMatrix::from_fn(nt, nt, |i, j| t[(i, j)]);
    let r = tm.cholesky().expect("T SPD").solve(&nalgebra::DVector::from_vec(w));
    row.iter().map(|&i| r[i]).collect()
}

/// Sign changes of the successive differences (local extrema) beyond `tol`.
fn extrema(v: &[f64], tol: f64) -> usize {
    let d: Vec<f64> = v.windows(2).map(|p| p[1] - p[0]).filter(|d| d.abs() > tol).collect();
    d.windows(2).filter(|p| p[0] * p[1] < 0.0).count()
}

#[test]
fn silva2001_ex32_edge_pressure_cause() {
    println!("\n| n (full) | σ_min bilinear | σ_min constant |");
    println!("|---|---|---|");
    let mut first = None;
    for n in [8, 16, 32] {
        let (sb, sc) = (inf_sup(n, Pressure::Bilinear), inf_sup(n, Pressure::Constant));
        println!("| {n} | {sb:.4} | {sc:.4} |");
        let f = *first.get_or_insert(sb);
        assert!(
            sb > 0.5 && (sb - f).abs() < 0.1 * f,
            "bilinear inf-sup σ_min = {sb} at n = {n} (n = 8: {f})"
        );
    }
    println!("\nrigid punch, pressures along y = 0 from x = a/2 to the edge (quarter n × n):");
    for n in [12, 24] {
        let b = punch_row(n, Pressure::Bilinear);
        let c = punch_row(n, Pressure::ConstantCollocation);
        let g = punch_row(n, Pressure::Constant);
        let fmt = |v: &[f64]| v.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(" ");
        println!("  n = {n} bilinear (vertices):     {}", fmt(&b));
        println!("  n = {n} constant Galerkin:       {}", fmt(&g));
        println!("  n = {n} constant collocation:    {}", fmt(&c));
        let tol = 1e-9 * b.iter().fold(0.0f64, |a, &x| a.max(x));
        assert!(extrema(&b, tol) >= 2, "the bilinear punch pressure alternates at the edge: {b:?}");
        assert_eq!(extrema(&c, tol), 0, "the collocated constant punch pressure is monotone: {c:?}");
        assert!(c.windows(2).all(|p| p[1] > p[0]), "{c:?}");
    }
}

/// The patch means along y = 0 at the vertices from x = a/2 to the edge, and at x = a/2, 3a/4.
fn edge_means(tag: &str, n: usize) -> (Vec<f64>, f64, f64) {
    let mut s = ex32(tag, n);
    s.profiles.clear();
    s = s.with_profile("edge", [0.5, 0.0], [1.0, 0.0], n / 4 + 1);
    s.probes.clear();
    s = s.with_probe("half", 0.5, 0.0).with_probe("three-quarter", 0.75, 0.0);
    let r = tensionless::run::run(&s).expect("ex32 runs and is certified");
    (
        r.profiles["edge"].reaction_mean.clone(),
        r.probes["half"].reaction_mean,
        r.probes["three-quarter"].reaction_mean,
    )
}

fn monotone_and_converging(meshes: &[usize]) {
    for tag in ["3", "0.03"] {
        println!("\nex32-uniform-g{tag}: patch mean of the pressure (reaction_mean) along the x axis");
        println!("| n | at x = a/2 | at x = 3a/4 | at the edge | monotone a/2 → a |");
        println!("|---|---|---|---|---|");
        let mut prev: Vec<(f64, f64)> = Vec::new();
        for &n in meshes {
            let (v, half, tq) = edge_means(tag, n);
            let tol = 1e-9 * v.iter().fold(0.0f64, |a, &x| a.max(x));
            let mono = v.windows(2).all(|p| p[1] >= p[0] - tol);
            println!("| {n} | {half:.4} | {tq:.4} | {:.4} | {mono} |", v[v.len() - 1]);
            assert!(mono, "g{tag} n = {n}: not monotone: {v:?}");
            if n >= 32 {
                prev.push((half, tq));
            }
        }
        for w in prev.windows(2) {
            for (a, b) in [(w[0].0, w[1].0), (w[0].1, w[1].1)] {
                assert!((a - b).abs() < 5e-3 * b, "g{tag}: not converged, {a} → {b}");
            }
        }
    }
}

#[test]
fn silva2001_ex32_edge_pressure_patch_mean_is_monotone() {
    monotone_and_converging(&[12, 16, 24, 32, 48]);
}

/// The full must-show range 12 … 64 (about 30 s in release):
/// `cargo test --release --test verification -- --ignored edge_pressure_full --nocapture`.
#[test]
#[ignore]
fn silva2001_ex32_edge_pressure_full() {
    monotone_and_converging(&[12, 16, 24, 32, 48, 64]);
}

/// A raft like the issue's: 6 × 4 m, Mindlin, t = 0.5 m, E = 30 GPa, ν = 0.2, on E_s = 50 MPa,
/// ν_s = 0.3, uniform 100 kPa (our choice of the parameters the issue does not give).
fn raft(nx: usize, ny: usize) -> Scene {
    use tensionless::scene::{Load, Plate};
    let mut s = ex32("3", 12);
    s.title = "raft 6 x 4 m on a half-space".into();
    s.plate = Plate::mindlin(6.0, 4.0, 0.5, 30e9, 0.2);
    s.mesh.nx = nx;
    s.mesh.ny = ny;
    s.foundation = Foundation::half_space(50e6, 0.3);
    s.loads = vec![Load::Uniform { pressure: 100e3 }];
    s.probes.clear();
    s.profiles.clear();
    s.with_profile("x", [1.5, 0.0], [3.0, 0.0], nx / 4 + 1).with_profile(
        "y",
        [0.0, 1.0],
        [0.0, 2.0],
        ny / 4 + 1,
    )
}

// Flexible plates (γ = 300, 3016) and the raft: the patch mean along the axes from the quarter
// points to the edges has at most one local extremum beyond round-off (1e-9 of its largest
// value) — the dip before the edge of a flexible plate — where the certified nodal field of the
// raft alternates (asserted: at least two extrema). Meshes 24 and 48 (the raft 24 × 16, 48 × 32).
#[test]
fn silva2001_ex32_edge_pressure_no_alternation_flexible_and_raft() {
    let max = |v: &[f64]| v.iter().fold(0.0f64, |a, &x| a.max(x));
    for n in [24, 48] {
        for tag in ["300", "3016"] {
            let (v, _, _) = edge_means(tag, n);
            println!("g{tag} n = {n}: {v:.4?}");
            assert!(extrema(&v, 1e-9 * max(&v)) <= 1, "g{tag} n = {n}: {v:?}");
        }
        let r = tensionless::run::run(&raft(n, 2 * n / 3)).expect("the raft runs and is certified");
        for axis in ["x", "y"] {
            let p = &r.profiles[axis];
            println!("raft {n}, {axis}: nodal {:.0?}\n   patch mean {:.0?}", p.reaction, p.reaction_mean);
            assert!(extrema(&p.reaction_mean, 1e-9 * max(&p.reaction_mean)) <= 1, "raft {axis}: {p:?}");
        }
        let x = &r.profiles["x"].reaction;
        assert!(extrema(x, 1e-9 * max(x)) >= 2, "the raft's nodal pressure alternates: {x:?}");
    }
}
