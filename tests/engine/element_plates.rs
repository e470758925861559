//! Whole-plate verification of the elements against classical solutions: the simply supported
//! square under uniform load (Navier series), the Mindlin thin limit against Kirchhoff, the
//! thick-plate Marcus relation, and the locking of the fully integrated Q8.
use crate::element_support;

use element_support::{material_with_d, navier_ss_square, navier_ss_square_compliance, Mesh};
use nalgebra::{DMatrix, DVector};
use std::collections::BTreeMap;
use std::time::Instant;
use tensionless::element::kirchhoff_bfs::KirchhoffBfs;
use tensionless::element::mindlin_q8::MindlinQ8;
use tensionless::element::{Material, PlateElement, PointFields, Rect};

/// Timoshenko & Woinowsky-Krieger (1959), Table 8 (SS square, uniform load, ν = 0.3):
/// centre deflection α q a⁴/D and centre moment β q a².
const TWK_ALPHA: f64 = 0.00406;
const TWK_BETA: f64 = 0.0479;

/// Solution of the simply supported (hard support for Mindlin: w = 0 and tangential slope = 0)
/// unit square [−1/2, 1/2]² under unit uniform load, `n` × `n` elements over the full plate.
/// `quarter`: model x, y ≥ 0 only, with the symmetry conditions (odd x-derivative DOFs vanish on
/// x = 0, odd y-derivative DOFs on y = 0) — the same discrete solution as the full mesh.
/// An element stiffness override (to compare shear treatments).
type ElementStiffness<'s> = &'s dyn Fn(&Rect) -> DMatrix<f64>;

struct Solved<'a> {
    mesh: Mesh<'a>,
    u: DVector<f64>,
    mat: Material,
}

fn ss_square<'a>(
    el: &'a dyn PlateElement,
    mat: Material,
    n: usize,
    quarter: bool,
    stiffness: Option<ElementStiffness>,
) -> Solved<'a> {
    let e = 1e-12;
    let mesh = if quarter {
        Mesh::uniform(el, (0.0, 0.5), (0.0, 0.5), n / 2, n / 2)
    } else {
        Mesh::uniform(el, (-0.5, 0.5), (-0.5, 0.5), n, n)
    };
    let k = match stiffness {
        Some(f) => mesh.assemble_with(f),
        None => mesh.assemble(&mat),
    };
    let f = mesh.uniform_load(1.0);
    let mut fixed = BTreeMap::new();
    let zero = |_: f64, _: f64, _: (u8, u8)| 0.0;
    mesh.prescribe(&mut fixed, |x, _| (x.abs() - 0.5).abs() < e, |(px, _)| px == 0, zero);
    mesh.prescribe(&mut fixed, |_, y| (y.abs() - 0.5).abs() < e, |(_, py)| py == 0, zero);
    if quarter {
        mesh.prescribe(&mut fixed, |x, _| x.abs() < e, |(px, _)| px % 2 == 1, zero);
        mesh.prescribe(&mut fixed, |_, y| y.abs() < e, |(_, py)| py % 2 == 1, zero);
    }
    let u = mesh.solve(&k, &f, &fixed);
    Solved { mesh, u, mat }
}

impl Solved<'_> {
    fn at(&self, x: f64, y: f64) -> PointFields {
        self.mesh.fields_at(&self.mat, &self.u, x, y)
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

// Source: Navier double series (Timoshenko & Woinowsky-Krieger 1959, §30, Table 8:
// α = 0.00406 q a⁴/D, β = 0.0479 q a² at the centre for ν = 0.3); series computed here with
// m, n ≤ 401 (truncation < 1e-9 relative for w, < 1e-5 for mx).
// Goal: BFS converges to it; the project targets on the 16×16 full-plate mesh are 0.2 % for the
// centre deflection and 1 % for the centre moment. Meshes 4, 8, 16, 32 (quarter-plate models with
// symmetry, identical to the full meshes; the 16×16 full mesh is also solved and compared).
// D = 1, ν = 0.3, q = 1, a = 1. BFS is conforming, so the discrete compliance fᵀu (4× the quarter
// model's) increases monotonically with refinement of nested meshes and stays below the exact
// ∫ q w dA (the FE solution minimizes the potential energy over a growing subspace) — checked.
// (The pointwise centre deflection has no such bound: it is 7e-4 too large on 4×4.)
// Tolerances: the project targets; quarter vs full 1e-10 relative (round-off).
#[test]
fn navier_ss_square_uniform_load_bfs_convergence() {
    let nu = 0.3;
    let mat = material_with_d(1.0, 0.01, nu);
    let ex = navier_ss_square(1.0, 1.0, 1.0, nu, 0.0, 0.0, 401);
    assert!((ex.w - TWK_ALPHA).abs() < 5e-6 && (ex.mx - TWK_BETA).abs() < 5e-5);
    eprintln!("Navier: w = {:.8}, mx = {:.6}", ex.w, ex.mx);
    let compliance = navier_ss_square_compliance(1.0, 1.0, 1.0, 401);
    let mut prev = 0.0;
    for n in [4, 8, 16, 32] {
        let s = ss_square(&KirchhoffBfs, mat, n, true, None);
        let c = s.at(0.0, 0.0);
        let cpl = 4.0 * s.mesh.uniform_load(1.0).dot(&s.u);
        eprintln!(
            "BFS {n:>2}x{n:<2}: w = {:.8} ({:+.3e}), mx = {:.6} ({:+.3e})",
            c.w,
            rel(c.w, ex.w),
            c.mx,
            rel(c.mx, ex.mx)
        );
        eprintln!("          compliance {cpl:.10} (exact {compliance:.10}, {:+.2e})", rel(cpl, compliance));
        assert!(cpl > prev && cpl < compliance, "energy bound");
        prev = cpl;
        if n == 16 {
            assert!(rel(c.w, ex.w).abs() < 2e-3);
            assert!(rel(c.mx, ex.mx).abs() < 1e-2);
            let t0 = Instant::now();
            let full = ss_square(&KirchhoffBfs, mat, n, false, None);
            let cf = full.at(0.0, 0.0);
            eprintln!("BFS 16x16 full plate: w = {:.8} ({:.2?})", cf.w, t0.elapsed());
            assert!(rel(cf.w, c.w).abs() < 1e-10 && rel(cf.mx, c.mx).abs() < 1e-9);
        }
    }
}

// Source: Navier series (T&W-K Table 8) and the BFS results on the same meshes.
// Goal: thin limit of the Mindlin Q8 (assumed shear strain): at a/t = 1e3 and 1e4 (shear
// deflection ℳ/(κGt) ≈ 5e-6 and 5e-8 of w, negligible) the centre deflection and moment
// converge to the Kirchhoff values, agree with BFS on the same mesh, and do not depend on a/t —
// a locking element stiffens as t → 0 (see `selective_reduced_integration_locks`).
// Mesh: n × n over the full plate, n = 4, 8, 16 (quarter models; the 16×16 full mesh too).
// Hard simple support (w = 0, tangential rotation = 0), D = 1, ν = 0.3, q = 1, a = 1.
// Tolerances: project targets on 16×16 (w 0.2 %, mx 1 % vs Navier); Q8 vs BFS on 16×16: w 0.2 %,
// mx 0.5 %; a/t = 1e3 vs 1e4 on the same mesh: 2e-5 relative (the physical shear-flexibility
// difference is 5e-6; the rest is round-off of a system whose condition number grows like
// (h/t)² ≈ 4e5 … 4e7 times the mesh condition).
#[test]
fn mindlin_q8_thin_limit_matches_kirchhoff_and_navier() {
    let nu = 0.3;
    let ex = navier_ss_square(1.0, 1.0, 1.0, nu, 0.0, 0.0, 401);
    for n in [4, 8, 16] {
        let kb = ss_square(&KirchhoffBfs, material_with_d(1.0, 0.01, nu), n, true, None).at(0.0, 0.0);
        let mut ws = Vec::new();
        for ratio in [1e3, 1e4] {
            let mat = material_with_d(1.0, 1.0 / ratio, nu);
            let c = ss_square(&MindlinQ8, mat, n, true, None).at(0.0, 0.0);
            eprintln!(
                "Q8 {n:>2}x{n:<2} a/t={ratio:.0e}: w = {:.8} (Navier {:+.3e}, BFS {:+.3e}), \
                 mx = {:.6} (Navier {:+.3e}, BFS {:+.3e})",
                c.w,
                rel(c.w, ex.w),
                rel(c.w, kb.w),
                c.mx,
                rel(c.mx, ex.mx),
                rel(c.mx, kb.mx)
            );
            if n == 16 {
                assert!(rel(c.w, ex.w).abs() < 2e-3);
                assert!(rel(c.mx, ex.mx).abs() < 1e-2);
                assert!(rel(c.w, kb.w).abs() < 2e-3);
                assert!(rel(c.mx, kb.mx).abs() < 5e-3);
            }
            ws.push(c.w);
        }
        assert!(rel(ws[1], ws[0]).abs() < 2e-5, "a/t dependence {:e}", rel(ws[1], ws[0]));
    }
    let mat = material_with_d(1.0, 1e-3, nu);
    let t0 = Instant::now();
    let full = ss_square(&MindlinQ8, mat, 16, false, None).at(0.0, 0.0);
    let quarter = ss_square(&MindlinQ8, mat, 16, true, None).at(0.0, 0.0);
    eprintln!("Q8 16x16 full plate a/t=1e3: w = {:.8} ({:.2?})", full.w, t0.elapsed());
    assert!(rel(full.w, quarter.w).abs() < 1e-8 && rel(full.mx, quarter.mx).abs() < 1e-7);
}

// Source: same problem; the behaviour being documented is shear locking (Zienkiewicz & Taylor
// vol. 2, ch. 6; Hughes, The FEM, 1987, §5.5 constraint counts).
// Goal: justify the assumed-strain shear of the Q8: with the same bending part, selective reduced
// integration (2×2 shear) and full integration (3×3) of the displacement-based shear lose most
// of the centre deflection as a/t grows on a 4×4 and an 8×8 mesh, while the assumed-strain
// element does not. Thresholds (observed in brackets, 4×4 / 8×8 at a/t = 1e4): SRI < 0.8 of the
// Navier deflection [0.100 / 0.683], full < 0.2 [0.0014 / 0.109], assumed strain within 0.1 %
// [0.9995 / 1.0000].
#[test]
fn selective_reduced_integration_locks() {
    use tensionless::element::mindlin_q8::ShearScheme;
    let nu = 0.3;
    let ex = navier_ss_square(1.0, 1.0, 1.0, nu, 0.0, 0.0, 401);
    let mat = material_with_d(1.0, 1e-4, nu);
    for n in [4, 8] {
        let mut ratios = Vec::new();
        for scheme in [ShearScheme::AssumedStrain, ShearScheme::SelectiveReduced, ShearScheme::Full] {
            let kf = |r: &Rect| MindlinQ8.stiffness_with(r, &mat, scheme);
            let c = ss_square(&MindlinQ8, mat, n, true, Some(&kf)).at(0.0, 0.0);
            eprintln!("{n}x{n} a/t=1e4 {scheme:?}: w/w_Navier = {:.4}", c.w / ex.w);
            ratios.push(c.w / ex.w);
        }
        assert!((ratios[0] - 1.0).abs() < 1e-3);
        assert!(ratios[1] < 0.8, "SRI should lock here");
        assert!(ratios[2] < 0.2, "full integration should lock");
    }
}

// Source: the Mindlin–Kirchhoff relation for hard simply supported polygonal plates (Conway 1960;
// Wang & Alwis 1995; Wang, Reddy & Lee, Shear Deformable Beams and Plates, 2000, ch. 6):
// θ^M = ∇w^K, the moments and shear forces coincide, and w^M = w^K + ℳ^K/(κGt) with the Marcus
// moment ℳ = (mx + my)/(1 + ν) = −D∇²w^K. (Check: γ = ∇ℳ/(κGt) gives q = ∇ℳ = q^K and
// ∇·q = ∇²ℳ = −p, with w = ℳ = 0 on the edges.) Kirchhoff values from the Navier series.
// Goal: the shear part of the Q8 (thick plates a/t = 10 and 5) and the sign convention of its
// shear forces: qx from the assumed strain must equal ∂x mx + ∂y mxy of the Navier solution.
// Mesh 16×16 (quarter model), D = 1, ν = 0.3, κ = 5/6, q = 1, a = 1.
// Tolerances: centre w 0.1 % (FE discretization error ~1e-5 plus the thick-plate shear term);
// centre mx 1 % (nodal value, O(h²)); qx at interior points 1 % of max |qx| = q a/2·0.84
// (≈0.42 at the edge mid-points; the series is summed to m, n ≤ 1999).
#[test]
fn mindlin_q8_thick_plate_marcus_relation_and_shear_force_sign() {
    let nu = 0.3;
    for ratio in [10.0, 5.0] {
        let mat = material_with_d(1.0, 1.0 / ratio, nu);
        let s_rig = mat.shear_rigidity();
        let sol = ss_square(&MindlinQ8, mat, 16, true, None);
        let ex = navier_ss_square(1.0, 1.0, 1.0, nu, 0.0, 0.0, 401);
        let w_m = ex.w + ex.marcus / s_rig;
        let c = sol.at(0.0, 0.0);
        eprintln!(
            "a/t={ratio}: w = {:.8} vs w_K + ℳ/S = {:.8} ({:+.2e}); shear part {:.1}%; mx {:+.2e}",
            c.w,
            w_m,
            rel(c.w, w_m),
            100.0 * ex.marcus / s_rig / w_m,
            rel(c.mx, ex.mx)
        );
        assert!(rel(c.w, w_m).abs() < 1e-3);
        assert!(rel(c.mx, ex.mx).abs() < 1e-2);
        let qmax = navier_ss_square(1.0, 1.0, 1.0, nu, -0.5, 0.0, 1999).qx.abs();
        for (x, y) in [(0.1, 0.05), (0.3, 0.2), (0.45, 0.1), (0.2, 0.4)] {
            let q_fe = sol.at(x, y).qx.unwrap();
            let q_ex = navier_ss_square(1.0, 1.0, 1.0, nu, x, y, 1999).qx;
            eprintln!("   qx({x}, {y}) = {q_fe:.5} vs {q_ex:.5}");
            assert!((q_fe - q_ex).abs() < 1e-2 * qmax);
        }
    }
}

/// Clamped square [−1/2,1/2]² under unit uniform load, quarter model (n × n over the full plate).
fn clamped_square_centre(el: &dyn PlateElement, mat: Material, n: usize) -> PointFields {
    let e = 1e-12;
    let mesh = Mesh::uniform(el, (0.0, 0.5), (0.0, 0.5), n / 2, n / 2);
    let k = mesh.assemble(&mat);
    let f = mesh.uniform_load(1.0);
    let mut fixed = BTreeMap::new();
    let zero = |_: f64, _: f64, _: (u8, u8)| 0.0;
    mesh.prescribe(&mut fixed, |x, y| (x - 0.5).abs() < e || (y - 0.5).abs() < e, |_| true, zero);
    mesh.prescribe(&mut fixed, |x, _| x.abs() < e, |(px, _)| px % 2 == 1, zero);
    mesh.prescribe(&mut fixed, |_, y| y.abs() < e, |(_, py)| py % 2 == 1, zero);
    let u = mesh.solve(&k, &f, &fixed);
    mesh.fields_at(&mat, &u, 0.0, 0.0)
}

// Source: clamped square under uniform load, ν = 0.3: w_c = 0.00126 q a⁴/D, mx_c = 0.0231 q a²
// (Timoshenko & Woinowsky-Krieger 1959, Table 35); to more digits w_c = 0.00126532 q a⁴/D
// (Taylor & Govindjee 2004, Commun. Numer. Meth. Engng 20, 757–765).
// Goal: the thin-limit agreement also with clamped edges (all DOFs of the edge nodes fixed),
// where the Kirchhoff constraint is hardest to satisfy near the boundary.
// Mesh 16×16 (quarter model), a/t = 1e3 and 1e4, D = 1. Tolerances: w 0.2 % vs 0.00126532
// and vs BFS; mx 1 % vs 0.0231 (three-digit table value) and vs BFS.
#[test]
fn clamped_square_thin_limit() {
    let nu = 0.3;
    let w_ref = 0.001_265_32;
    let kb = clamped_square_centre(&KirchhoffBfs, material_with_d(1.0, 0.01, nu), 16);
    eprintln!("BFS 16x16 clamped: w = {:.8} ({:+.2e}), mx = {:.5}", kb.w, rel(kb.w, w_ref), kb.mx);
    assert!(rel(kb.w, w_ref).abs() < 2e-3 && rel(kb.mx, 0.0231).abs() < 1e-2);
    for ratio in [1e3, 1e4] {
        let c = clamped_square_centre(&MindlinQ8, material_with_d(1.0, 1.0 / ratio, nu), 16);
        eprintln!(
            "Q8 16x16 clamped a/t={ratio:.0e}: w = {:.8} ({:+.2e}, BFS {:+.2e}), mx = {:.5} (BFS {:+.2e})",
            c.w,
            rel(c.w, w_ref),
            rel(c.w, kb.w),
            c.mx,
            rel(c.mx, kb.mx)
        );
        assert!(rel(c.w, w_ref).abs() < 2e-3 && rel(c.w, kb.w).abs() < 2e-3);
        assert!(rel(c.mx, 0.0231).abs() < 1e-2 && rel(c.mx, kb.mx).abs() < 1e-2);
    }
}

// Goal: no communicable spurious zero-energy mode: an unsupported 3×3 mesh (non-uniform) has
// exactly the three rigid modes, for both elements and thickness ratios t/h = 0.1 … 1e-3.
// Tolerance: zero when |λ| < 1e-13 λ_max (as for the single element; the smallest genuine
// eigenvalue is a bending one, ≳ (t/h)² λ_max ~ 1e-9 λ_max, asserted via λ_4 > 100 × threshold).
#[test]
fn free_mesh_has_exactly_three_rigid_modes() {
    let xs = [0.0, 0.4, 0.7, 1.5];
    let ys = [0.0, 0.3, 0.9, 1.2];
    let elements: [&dyn PlateElement; 2] = [&MindlinQ8, &KirchhoffBfs];
    for el in elements {
        for tr in [0.1, 1e-2, 1e-3] {
            let mesh = Mesh::new(el, &xs, &ys);
            let k = mesh.assemble(&material_with_d(1.0, tr * 0.8, 0.3));
            let mut ev: Vec<f64> = k.symmetric_eigenvalues().iter().copied().collect();
            ev.sort_by(|a, b| a.partial_cmp(b).unwrap());
            let lmax = *ev.last().unwrap();
            let tol = 1e-13 * lmax;
            let zeros = ev.iter().filter(|l| l.abs() < tol).count();
            eprintln!("{} t/h={tr}: {zeros} zero eigenvalues, λ4/λmax = {:.2e}", el.name(), ev[3] / lmax);
            assert_eq!(zeros, 3, "{}", el.name());
            assert!(ev[0] > -tol && ev[3] > 1e2 * tol);
        }
    }
}

// Source: Navier series, qx = ∂x mx + ∂y mxy = −D ∂x∇²w (T&W-K §30), m, n ≤ 599 (truncation
// < 1e-4 of max|qx| at these interior points).
// Goal: shear forces of both elements in the thin limit, mesh 16×16 (quarter model), D = 1,
// ν = 0.3. BFS: qx from third derivatives of the bicubic, piecewise constant in x, so accurate
// (superconvergent) at element centres — tolerance 0.5 % of max|qx| there [observed 0.15 %],
// 10 % elsewhere [8 %, at element corners where qx jumps between elements].
// Q8 at a/t = 1e3 and 1e4: qx = κGt γ̄ is the product of a huge rigidity and a tiny strain and in
// the thin limit oscillates about the exact shear; its element means (`mean_shear_forces`)
// must match the element means of the exact qx (3×3 Gauss) within 1 % of max|qx|, the point
// values at the 2×2 Gauss points within 10 % (documenting the oscillation amplitude).
#[test]
fn thin_plate_shear_forces_against_navier() {
    let nu = 0.3;
    let qmax = navier_ss_square(1.0, 1.0, 1.0, nu, -0.5, 0.0, 1999).qx.abs();
    let exact = |x: f64, y: f64| navier_ss_square(1.0, 1.0, 1.0, nu, x, y, 599).qx;
    let g3 = (0.6f64).sqrt();
    let rule3 = [(-g3, 5.0 / 9.0), (0.0, 8.0 / 9.0), (g3, 5.0 / 9.0)];

    let bfs = ss_square(&KirchhoffBfs, material_with_d(1.0, 0.01, nu), 16, true, None);
    let (mut centre, mut anywhere): (f64, f64) = (0.0, 0.0);
    for (e, (rect, _)) in bfs.mesh.elems.iter().enumerate() {
        let ue = bfs.mesh.element_vector(&bfs.u, e);
        for (xi, eta) in [(0.0, 0.0), (0.7, -0.2), (-1.0, 1.0)] {
            let (x, y) = rect.to_physical(xi, eta);
            let err = (KirchhoffBfs.fields(rect, &bfs.mat, &ue, xi, eta).qx.unwrap() - exact(x, y)).abs();
            if xi == 0.0 {
                centre = centre.max(err / qmax);
            } else {
                anywhere = anywhere.max(err / qmax);
            }
        }
    }
    eprintln!("BFS: max |qx − Navier|/max|qx|: element centres {centre:.2e}, other points {anywhere:.2e}");
    assert!(centre < 5e-3 && anywhere < 1e-1);

    // exact element means and 2×2-point values, per element of the (common) quarter mesh
    let mut exact_means = Vec::new();
    let mut exact_points = Vec::new();
    for (rect, _) in &bfs.mesh.elems {
        let mut q_mean_ex = 0.0;
        for &(xi, wx) in &rule3 {
            for &(eta, wy) in &rule3 {
                let (x, y) = rect.to_physical(xi, eta);
                q_mean_ex += 0.25 * wx * wy * exact(x, y);
            }
        }
        exact_means.push(q_mean_ex);
        let pts = MindlinQ8::recovery_points().map(|(xi, eta)| {
            let (x, y) = rect.to_physical(xi, eta);
            exact(x, y)
        });
        exact_points.push(pts);
    }
    for ratio in [1e3, 1e4] {
        let sol = ss_square(&MindlinQ8, material_with_d(1.0, 1.0 / ratio, nu), 16, true, None);
        let (mut mean_err, mut point_err): (f64, f64) = (0.0, 0.0);
        for (e, (rect, _)) in sol.mesh.elems.iter().enumerate() {
            assert_eq!(*rect, bfs.mesh.elems[e].0);
            let ue = sol.mesh.element_vector(&sol.u, e);
            let (qm, _) = MindlinQ8.mean_shear_forces(rect, &sol.mat, &ue);
            mean_err = mean_err.max((qm - exact_means[e]).abs() / qmax);
            for (k, (xi, eta)) in MindlinQ8::recovery_points().into_iter().enumerate() {
                let q = MindlinQ8.fields(rect, &sol.mat, &ue, xi, eta).qx.unwrap();
                point_err = point_err.max((q - exact_points[e][k]).abs() / qmax);
            }
        }
        eprintln!(
            "Q8 a/t={ratio:.0e}: max |qx − Navier|/max|qx|: element means {mean_err:.2e}, 2×2 points {point_err:.2e}"
        );
        assert!(mean_err < 1e-2 && point_err < 1e-1);
    }
}

// Source: Navier series for mx, my (m, n ≤ 401).
// Goal: document where moments are accurate. For both elements on the 16×16 mesh (quarter
// model; Q8 at a/t = 1e3) compare mx, my at the 2×2 Gauss points of every element and at the
// element corners (nodes), relative to max mx = 0.0479 q a². Expected: the 2×2 Gauss points
// (Barlow points) are the better recovery points [observed: BFS 0.03 % vs 0.6 %, Q8 0.14 % vs
// 0.8 %]. Tolerances: Gauss points 0.3 % of max mx, corners 2 %, and Gauss < corners.
#[test]
fn moment_recovery_points_accuracy() {
    let nu = 0.3;
    let mmax = navier_ss_square(1.0, 1.0, 1.0, nu, 0.0, 0.0, 401).mx;
    let cases: [(&dyn PlateElement, f64); 2] = [(&KirchhoffBfs, 1e2), (&MindlinQ8, 1e3)];
    for (el, ratio) in cases {
        let sol = ss_square(el, material_with_d(1.0, 1.0 / ratio, nu), 16, true, None);
        let (mut at_gauss, mut at_corner): (f64, f64) = (0.0, 0.0);
        for (e, (rect, _)) in sol.mesh.elems.iter().enumerate() {
            let ue = sol.mesh.element_vector(&sol.u, e);
            for (xi, eta, gauss) in MindlinQ8::recovery_points()
                .into_iter()
                .map(|(a, b)| (a, b, true))
                .chain([(-1.0, -1.0, false), (1.0, 1.0, false)])
            {
                let (x, y) = rect.to_physical(xi, eta);
                let f = el.fields(rect, &sol.mat, &ue, xi, eta);
                let ex = navier_ss_square(1.0, 1.0, 1.0, nu, x, y, 401);
                let err = (f.mx - ex.mx).abs().max((f.my - ex.my).abs()) / mmax;
                if gauss {
                    at_gauss = at_gauss.max(err);
                } else {
                    at_corner = at_corner.max(err);
                }
            }
        }
        eprintln!(
            "{}: max moment error / max mx: 2×2 Gauss points {at_gauss:.2e}, element corners {at_corner:.2e}",
            el.name()
        );
        assert!(at_gauss < 3e-3 && at_corner < 2e-2 && at_gauss < at_corner);
    }
}
