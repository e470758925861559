//! Patch tests and exact-solution tests of the plate elements on small multi-element meshes
//! (non-uniform element sizes, so that element-to-element coupling is exercised).
//!
//! Source: the patch test of Irons & Razzaque (1972) / Zienkiewicz & Taylor, *The Finite Element
//! Method* vol. 1, ch. 9: with boundary DOFs prescribed from an exact state that the element
//! space contains and the corresponding consistent loads applied, the interior DOFs must come out
//! exact and the recovered stress resultants exact at every point, to round-off.
use crate::element_support;

use element_support::{material_with_d, Mesh};
use nalgebra::DVector;
use std::collections::BTreeMap;
use tensionless::element::kirchhoff_bfs::KirchhoffBfs;
use tensionless::element::mindlin_q8::MindlinQ8;
use tensionless::element::{Material, PlateElement, Side};

const XS: [f64; 4] = [0.0, 0.3, 0.75, 1.2];
const YS: [f64; 4] = [-0.2, 0.3, 0.5, 1.0];

fn on_boundary(x: f64, y: f64) -> bool {
    let e = 1e-12;
    (x - XS[0]).abs() < e || (x - XS[3]).abs() < e || (y - YS[0]).abs() < e || (y - YS[3]).abs() < e
}

/// Prescribe every boundary DOF from `exact(x, y)[dof]`, solve with load `f`, and return the
/// max error of all DOFs (interior ones were solved for).
fn run_patch(
    mesh: &Mesh,
    mat: &Material,
    f: &DVector<f64>,
    exact: &dyn Fn(f64, f64) -> Vec<f64>,
) -> (DVector<f64>, f64) {
    let k = mesh.assemble(mat);
    let mut fixed = BTreeMap::new();
    let ders = mesh.el.dof_derivatives();
    mesh.prescribe(
        &mut fixed,
        on_boundary,
        |_| true,
        |x, y, der| {
            let i = ders.iter().position(|&d| d == der).unwrap();
            exact(x, y)[i]
        },
    );
    assert!(fixed.len() < mesh.ndof(), "the patch must have interior DOFs");
    let u = mesh.solve(&k, f, &fixed);
    let ndn = mesh.ndn();
    let mut err: f64 = 0.0;
    for (n, &(x, y)) in mesh.nodes.iter().enumerate() {
        let ex = exact(x, y);
        for d in 0..ndn {
            err = err.max((u[n * ndn + d] - ex[d]).abs());
        }
    }
    (u, err)
}

/// 3×3 Gauss points of every element, in physical coordinates.
fn sample_points(mesh: &Mesh) -> Vec<(f64, f64)> {
    let g = (0.6f64).sqrt();
    let mut pts = Vec::new();
    for (rect, _) in &mesh.elems {
        for xi in [-g, 0.0, g] {
            for eta in [-g, 0.0, g] {
                pts.push(rect.to_physical(xi, eta));
            }
        }
    }
    pts
}

// Source: patch test (Zienkiewicz & Taylor vol. 1 ch. 9; vol. 2 ch. 5 for Mindlin plates).
// Goal: Mindlin Q8 with selective reduced integration reproduces (a) constant-curvature states
// w = a x² + b xy + c y² (+ rigid), θ = ∇w, γ = 0, under zero load, and (b) constant-shear states
// w += gx x + gy y (θ unchanged, γ = (gx, gy)), which are in equilibrium only with the body couple
// c = −q = −κGt γ (external work ∫ c·δθ dA), applied here as the consistent load c ∫ N_i dA on
// the θ DOFs. Mesh: 3×3 non-uniform elements on [0,1.2]×[−0.2,1], all boundary DOFs prescribed.
// Parameters: D = 1, ν = 0.3, t = 0.1 (shear and bending of comparable stiffness).
// Tolerance: DOFs 1e-12 (values O(1)); resultants 1e-10 relative to max |m| or |q| — round-off
// of a 24-DOF solve amplified by the element condition number (~1e4 here).
#[test]
fn patch_test_mindlin_q8_constant_curvature_and_constant_shear() {
    let mat = material_with_d(1.0, 0.1, 0.3);
    let (d, nu, s) = (mat.flexural_rigidity(), mat.poisson, mat.shear_rigidity());
    let mesh = Mesh::new(&MindlinQ8, &XS, &YS);
    let cases = [
        (0.5, 0.0, 0.0, 0.0, 0.0),
        (0.0, 1.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.5, 0.0, 0.0),
        (0.3, -0.4, 0.2, 0.0, 0.0),
        (0.0, 0.0, 0.0, 0.01, 0.0),
        (0.0, 0.0, 0.0, 0.0, -0.02),
        (0.3, -0.4, 0.2, 0.01, -0.02),
    ];
    for (a, b, c, gx, gy) in cases {
        let exact = move |x: f64, y: f64| {
            vec![
                a * x * x + b * x * y + c * y * y + gx * x + gy * y + 0.1 - 0.2 * x + 0.05 * y,
                2.0 * a * x + b * y - 0.2,
                b * x + 2.0 * c * y + 0.05,
            ]
        };
        // body couple c = −q on the θ DOFs
        let (cx, cy) = (-s * gx, -s * gy);
        let mut f = DVector::zeros(mesh.ndof());
        for (e, (rect, _)) in mesh.elems.iter().enumerate() {
            let p = MindlinQ8.pressure_load(rect, 1.0, (-1.0, 1.0), (-1.0, 1.0));
            let mut fe = DVector::zeros(24);
            for i in 0..8 {
                fe[3 * i + 1] = cx * p[3 * i];
                fe[3 * i + 2] = cy * p[3 * i];
            }
            mesh.add_element_vector(&mut f, e, &fe);
        }
        let (u, err) = run_patch(&mesh, &mat, &f, &exact);
        assert!(err < 1e-12, "case {:?}: DOF error {err:e}", (a, b, c, gx, gy));
        let (mx, my, mxy) =
            (-d * (2.0 * a + 2.0 * nu * c), -d * (2.0 * c + 2.0 * nu * a), -d * (1.0 - nu) * b);
        let (qx, qy) = (s * gx, s * gy);
        let ms = mx.abs().max(my.abs()).max(mxy.abs()).max(d);
        let qs = qx.abs().max(qy.abs()).max(1e-3 * s);
        for (x, y) in sample_points(&mesh) {
            let fl = mesh.fields_at(&mat, &u, x, y);
            assert!((fl.mx - mx).abs() < 1e-10 * ms, "mx {} vs {mx}", fl.mx);
            assert!((fl.my - my).abs() < 1e-10 * ms);
            assert!((fl.mxy - mxy).abs() < 1e-10 * ms);
            assert!((fl.qx.unwrap() - qx).abs() < 1e-10 * qs, "qx {} vs {qx}", fl.qx.unwrap());
            assert!((fl.qy.unwrap() - qy).abs() < 1e-10 * qs);
        }
    }
}

// Source: patch test (Zienkiewicz & Taylor vol. 1 ch. 9); BFS is conforming, so any exact
// solution inside the bicubic space is reproduced (Galerkin best approximation in energy).
// Goal: (a) constant-curvature states x², xy, y²; (b) cubic states x³, x²y, xy², y³ —
// biharmonic, zero load, linearly varying moments and CONSTANT shear forces
// qx = −D(w_xxx + w_xyy), qy = −D(w_xxy + w_yyy); (c) w = x²y² with the uniform load
// p = D∇⁴w = 8D (consistent load from pressure_load). Mesh: 3×3 non-uniform elements,
// boundary DOFs (w, w_x, w_y, w_xy) prescribed from the exact field. D = 1, ν = 0.3.
// Tolerance: DOFs 1e-12; resultants 1e-10 relative to max(D, |m|, |q|) (round-off, third
// derivatives carry factors (2/h)³ ≈ 300).
#[test]
fn patch_test_bfs_quadratic_cubic_and_loaded_biquadratic() {
    let mat = material_with_d(1.0, 0.01, 0.3);
    let (d, nu) = (mat.flexural_rigidity(), mat.poisson);
    let mesh = Mesh::new(&KirchhoffBfs, &XS, &YS);
    // coefficients of x², xy, y², x³, x²y, xy², y³, x²y²
    let cases: [[f64; 8]; 6] = [
        [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.3, -0.2, 0.7, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
        [0.1, 0.2, 0.3, 0.4, -0.5, 0.6, -0.7, 0.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
    ];
    for c in cases {
        let exact = move |x: f64, y: f64| {
            let w = c[0] * x * x
                + c[1] * x * y
                + c[2] * y * y
                + c[3] * x.powi(3)
                + c[4] * x * x * y
                + c[5] * x * y * y
                + c[6] * y.powi(3)
                + c[7] * x * x * y * y
                + 0.2
                + 0.1 * x
                - 0.3 * y;
            let wx = 2.0 * c[0] * x
                + c[1] * y
                + 3.0 * c[3] * x * x
                + 2.0 * c[4] * x * y
                + c[5] * y * y
                + 2.0 * c[7] * x * y * y
                + 0.1;
            let wy = c[1] * x
                + 2.0 * c[2] * y
                + c[4] * x * x
                + 2.0 * c[5] * x * y
                + 3.0 * c[6] * y * y
                + 2.0 * c[7] * x * x * y
                - 0.3;
            let wxy = c[1] + 2.0 * c[4] * x + 2.0 * c[5] * y + 4.0 * c[7] * x * y;
            vec![w, wx, wy, wxy]
        };
        let second = move |x: f64, y: f64| {
            let wxx = 2.0 * c[0] + 6.0 * c[3] * x + 2.0 * c[4] * y + 2.0 * c[7] * y * y;
            let wyy = 2.0 * c[2] + 2.0 * c[5] * x + 6.0 * c[6] * y + 2.0 * c[7] * x * x;
            let wxy = c[1] + 2.0 * c[4] * x + 2.0 * c[5] * y + 4.0 * c[7] * x * y;
            let wxxx = 6.0 * c[3];
            let wxyy = 2.0 * c[5] + 4.0 * c[7] * x;
            let wxxy = 2.0 * c[4] + 4.0 * c[7] * y;
            let wyyy = 6.0 * c[6];
            (wxx, wyy, wxy, wxxx + wxyy, wxxy + wyyy)
        };
        let f = mesh.uniform_load(8.0 * d * c[7]);
        let (u, err) = run_patch(&mesh, &mat, &f, &exact);
        assert!(err < 1e-12, "case {c:?}: DOF error {err:e}");
        for (x, y) in sample_points(&mesh) {
            let fl = mesh.fields_at(&mat, &u, x, y);
            let (wxx, wyy, wxy, lx, ly) = second(x, y);
            let (mx, my, mxy) = (-d * (wxx + nu * wyy), -d * (wyy + nu * wxx), -d * (1.0 - nu) * wxy);
            let (qx, qy) = (-d * lx, -d * ly);
            let sc = d.max(mx.abs()).max(my.abs()).max(qx.abs()).max(qy.abs());
            assert!((fl.mx - mx).abs() < 1e-10 * sc, "{c:?} mx {} vs {mx}", fl.mx);
            assert!((fl.my - my).abs() < 1e-10 * sc);
            assert!((fl.mxy - mxy).abs() < 1e-10 * sc);
            assert!((fl.qx.unwrap() - qx).abs() < 1e-10 * sc, "qx {} vs {qx}", fl.qx.unwrap());
            assert!((fl.qy.unwrap() - qy).abs() < 1e-10 * sc);
        }
    }
}

/// Apply a uniform edge moment `m` along the mesh boundary sides in `sides`.
fn edge_moment_vector(mesh: &Mesh, sides: &[Side], m: f64) -> DVector<f64> {
    let (x0, x1) = (mesh.xs[0], *mesh.xs.last().unwrap());
    let (y0, y1) = (mesh.ys[0], *mesh.ys.last().unwrap());
    let mut f = DVector::zeros(mesh.ndof());
    for (e, (rect, _)) in mesh.elems.iter().enumerate() {
        for &side in sides {
            let on = match side {
                Side::West => (rect.xc - 0.5 * rect.hx - x0).abs() < 1e-12,
                Side::East => (rect.xc + 0.5 * rect.hx - x1).abs() < 1e-12,
                Side::South => (rect.yc - 0.5 * rect.hy - y0).abs() < 1e-12,
                Side::North => (rect.yc + 0.5 * rect.hy - y1).abs() < 1e-12,
            };
            if on {
                let fe = mesh.el.edge_moment_load(rect, side, m);
                mesh.add_element_vector(&mut f, e, &fe);
            }
        }
    }
    f
}

// Source: beam theory / pure bending of a strip (Timoshenko & Woinowsky-Krieger §1–2): a strip
// 0 ≤ x ≤ L simply supported at both ends (w = 0 there, long sides free), ν = 0, loaded by the
// sagging end moment m at both ends (edge_moment_load on the West side of the first column of
// elements and the East side of the last). Equilibrium gives mx ≡ m, and −D w'' = m with
// w(0) = w(L) = 0 gives w = m x (L − x) / (2D), θx = m (L − 2x)/(2D) (positive m sags the strip,
// w > 0 toward the foundation), my = mxy = 0, q = 0. Both elements contain this quadratic
// state exactly, so it must come out to round-off. Mesh: 5 × 2 elements, L = 2, width 0.4,
// D = 1, m = 0.7; Mindlin t = 0.05. Tolerance 1e-11 relative to max w and to m.
#[test]
fn strip_with_sagging_end_moments_bends_into_parabola() {
    let elements: [&dyn PlateElement; 2] = [&MindlinQ8, &KirchhoffBfs];
    for el in elements {
        let (l, b, m) = (2.0, 0.4, 0.7);
        let mat = material_with_d(1.0, 0.05, 0.0);
        let d = mat.flexural_rigidity();
        let mesh = Mesh::uniform(el, (0.0, l), (0.0, b), 5, 2);
        let k = mesh.assemble(&mat);
        let f = edge_moment_vector(&mesh, &[Side::West, Side::East], m);
        let mut fixed = BTreeMap::new();
        // simple support of the ends: w and the tangential slope (x-order 0) vanish
        let ends = |x: f64, _y: f64| x.abs() < 1e-12 || (x - l).abs() < 1e-12;
        mesh.prescribe(&mut fixed, ends, |(px, _)| px == 0, |_, _, _| 0.0);
        let u = mesh.solve(&k, &f, &fixed);
        let wmax = m * l * l / (8.0 * d);
        for (n, &(x, _)) in mesh.nodes.iter().enumerate() {
            let ndn = mesh.ndn();
            let w = m * x * (l - x) / (2.0 * d);
            let tx = m * (l - 2.0 * x) / (2.0 * d);
            assert!((u[n * ndn] - w).abs() < 1e-11 * wmax, "{}: w {} vs {w}", el.name(), u[n * ndn]);
            assert!((u[n * ndn + 1] - tx).abs() < 1e-11 * wmax, "{}: θx", el.name());
        }
        for (x, y) in [(0.13, 0.05), (1.0, 0.2), (1.9, 0.37)] {
            let fl = mesh.fields_at(&mat, &u, x, y);
            assert!((fl.mx - m).abs() < 1e-11 * m, "{}: mx {}", el.name(), fl.mx);
            assert!(fl.my.abs() < 1e-11 * m && fl.mxy.abs() < 1e-11 * m);
            assert!(fl.qx.unwrap().abs() < 1e-10 * m, "{}: qx {:?}", el.name(), fl.qx);
        }
    }
}

// Source: pure bending of a plate (Timoshenko & Woinowsky-Krieger §10): a free rectangle with the
// moment m (sagging-positive) along all four edges is in the uniform state mx = my = m, mxy = 0,
// i.e. κx = κy = k = m / (D (1 + ν)), w_xx = w_yy = −k, w = −k (x² + y²)/2 + linear. Rigid modes
// are removed by w = 0 at three corners, which fixes the linear part:
// w = k (L x − x² + b y − y²)/2 on [0,L]×[0,b] (for m < 0, hogging, the middle rises: w < 0).
// ν = 0.3 checks the ν coupling with moment loads on both pairs of sides.
// Mesh 4 × 3, L = 1.5, b = 1, D = 1, m = −0.4; Mindlin t = 0.02.
// Tolerance 1e-10 relative (round-off; free plate held at three points only).
#[test]
fn free_plate_with_uniform_edge_moments_on_all_sides() {
    let elements: [&dyn PlateElement; 2] = [&MindlinQ8, &KirchhoffBfs];
    for el in elements {
        let (l, b, m) = (1.5, 1.0, -0.4);
        let mat = material_with_d(1.0, 0.02, 0.3);
        let (d, nu) = (mat.flexural_rigidity(), mat.poisson);
        let kap = m / (d * (1.0 + nu));
        let mesh = Mesh::uniform(el, (0.0, l), (0.0, b), 4, 3);
        let k = mesh.assemble(&mat);
        let f = edge_moment_vector(&mesh, &[Side::West, Side::East, Side::South, Side::North], m);
        let mut fixed = BTreeMap::new();
        for (x, y) in [(0.0, 0.0), (l, 0.0), (0.0, b)] {
            fixed.insert(mesh.node_at(x, y) * mesh.ndn(), 0.0);
        }
        let u = mesh.solve(&k, &f, &fixed);
        let wsc = kap.abs() * (l * l + b * b);
        for (n, &(x, y)) in mesh.nodes.iter().enumerate() {
            let w = 0.5 * kap * (l * x - x * x + b * y - y * y);
            let ndn = mesh.ndn();
            assert!((u[n * ndn] - w).abs() < 1e-10 * wsc, "{}: w {} vs {w}", el.name(), u[n * ndn]);
            assert!((u[n * ndn + 1] - 0.5 * kap * (l - 2.0 * x)).abs() < 1e-10 * wsc);
            assert!((u[n * ndn + 2] - 0.5 * kap * (b - 2.0 * y)).abs() < 1e-10 * wsc);
        }
        for (x, y) in [(0.1, 0.9), (0.75, 0.5), (1.4, 0.05)] {
            let fl = mesh.fields_at(&mat, &u, x, y);
            assert!((fl.mx - m).abs() < 1e-10 * m.abs(), "{}: mx {}", el.name(), fl.mx);
            assert!((fl.my - m).abs() < 1e-10 * m.abs(), "{}: my {}", el.name(), fl.my);
            assert!(fl.mxy.abs() < 1e-10 * m.abs());
        }
    }
}

// Source: the uniform twist of a plate (Timoshenko & Woinowsky-Krieger 1959, §11, "particular
// cases of pure bending"; the sign conventions of docs/method/elements.md and SCENES.md:
// κ = −(w_xx, w_yy, 2 w_xy), m = D_b κ with D_b = D [[1, ν, 0], [ν, 1, 0], [0, 0, (1 − ν)/2]],
// so m_xy = −D(1 − ν) w_xy). The state w = xy has w_xx = w_yy = 0, w_xy = 1 everywhere:
// κ = (0, 0, −2), m = (0, 0, −D(1 − ν)), q = 0 (m constant), and for Mindlin θ = ∇w = (y, x)
// gives the shear strain γ = ∇w − θ = 0 (its assumed-strain interpolant too: Π is a
// projection). The strain energy is therefore, in closed form,
//   U = ½ ∫ κᵀ D_b κ dA = ½ · (−2) · (−D(1 − ν)) · h_x h_y = D (1 − ν) h_x h_y,
// the twisting term alone (no bending, no shear part can contribute).
// Goal: protect the twisting term of the bending matrix (the (1 − ν)/2 of D_b and the factor 2
// of the engineering twist in B): ½ u_eᵀ K_e u_e of the nodal values of w = xy must be the
// closed form, and the recovered m_xy must be −D(1 − ν) with m_x = m_y = q_x = q_y = 0. A
// twisting term off by any factor (D(1 − ν), D(1 − ν)/4, D) changes U by that factor.
// Mesh: one element, non-square and off the origin (x ∈ [0.3, 1.1], y ∈ [−0.45, 0.05]), so the
// nodal values mix the twist with rigid modes x, y, 1 (which carry no energy).
// Parameters: D = 2.5, ν = 0.3 (1 − ν = 0.7 distinguishes the factors above); Mindlin
// t = 0.2 (h/t ≈ 3: a stiff shear part, so any shear leak would show).
// Tolerance: 1e-12 relative to the closed form and to D(1 − ν) — round-off of a 24-term
// quadratic form whose entries are O(D/h²) with nodal values O(1).
#[test]
fn pure_twist_energy_and_moments_are_the_twisting_term_alone() {
    let rect = tensionless::element::Rect { xc: 0.7, yc: -0.2, hx: 0.8, hy: 0.5 };
    let elements: [&dyn PlateElement; 2] = [&MindlinQ8, &KirchhoffBfs];
    for el in elements {
        // D is the value the material is built from (E = 12 D (1 − ν²)/t³), not the element's
        // own `flexural_rigidity()`, so that a wrong rigidity cannot cancel out
        let (d, nu) = (2.5, 0.3);
        let mat = material_with_d(d, 0.2, nu);
        let ndn = el.dofs_per_node();
        let mut u = DVector::zeros(ndn * el.node_ref_coords().len());
        for (i, &(xi, eta)) in el.node_ref_coords().iter().enumerate() {
            let (x, y) = rect.to_physical(xi, eta);
            // (w, w_x, w_y[, w_xy]) of w = xy: the DOF orders of both elements
            let values = [x * y, y, x, 1.0];
            for k in 0..ndn {
                u[ndn * i + k] = values[k];
            }
        }
        let k = el.stiffness(&rect, &mat);
        let energy = 0.5 * (u.transpose() * &k * &u)[(0, 0)];
        let exact = d * (1.0 - nu) * rect.hx * rect.hy;
        assert!(
            (energy - exact).abs() <= 1e-12 * exact,
            "{}: twist energy {energy} vs D(1 − ν) h_x h_y = {exact}",
            el.name()
        );
        let mxy = -d * (1.0 - nu);
        for (xi, eta) in [(0.0, 0.0), (-0.577, 0.577), (0.9, -0.3), (-1.0, 1.0)] {
            let f = el.fields(&rect, &mat, u.as_slice(), xi, eta);
            let what = format!("{} at ({xi}, {eta})", el.name());
            assert!((f.mxy - mxy).abs() <= 1e-12 * mxy.abs(), "{what}: mxy {} vs {mxy}", f.mxy);
            assert!(f.mx.abs() <= 1e-12 * mxy.abs() && f.my.abs() <= 1e-12 * mxy.abs(), "{what}: {f:?}");
            for q in [f.qx, f.qy].into_iter().flatten() {
                assert!(q.abs() <= 1e-12 * mxy.abs() / rect.hy, "{what}: shear {q}");
            }
        }
    }
}

// Source: the transverse shear energy of a Reissner–Mindlin plate (Zienkiewicz & Taylor vol. 2,
// ch. 5; docs/method/elements.md): γ = ∇w − θ, q = κ G t γ with G = E / (2(1 + ν)), and
// U_s = ½ ∫ γᵀ (κ G t) γ dA. The state w = a x + b y with θ = 0 has κ = 0 (no bending) and the
// constant shear strain γ = (a, b), which the assumed-strain interpolant reproduces (Π is a
// projection onto a space holding the constants), so in closed form
//   U = ½ κ G t (a² + b²) h_x h_y,   q = κ G t (a, b),   m = 0.
// Goal: protect the shear term of the Mindlin element — the shear rigidity κ E t / (2(1 + ν))
// (a (1 − ν), a 2/(1 + ν), a missing κ or t change U) — computed here from E, ν, t, κ, not from
// `Material::shear_rigidity`, so a wrong rigidity cannot cancel out.
// Mesh: one Q8 element, x ∈ [0.3, 1.1], y ∈ [−0.45, 0.05] (as the twist test).
// Parameters: E = 1000, ν = 0.3, t = 0.1, κ = 5/6; a = 0.4, b = −0.7.
// Tolerance: 1e-12 relative — round-off of the 24-term quadratic form, entries O(κGt).
#[test]
fn constant_shear_energy_and_forces_are_the_shear_term_alone() {
    let rect = tensionless::element::Rect { xc: 0.7, yc: -0.2, hx: 0.8, hy: 0.5 };
    let (young, nu, t, kappa) = (1000.0, 0.3, 0.1, 5.0 / 6.0);
    let mat = Material { young, poisson: nu, thickness: t, shear_factor: kappa };
    let kgt = kappa * young / (2.0 * (1.0 + nu)) * t;
    let (a, b) = (0.4, -0.7);
    let el = MindlinQ8;
    let mut u = DVector::zeros(24);
    for (i, &(xi, eta)) in el.node_ref_coords().iter().enumerate() {
        let (x, y) = rect.to_physical(xi, eta);
        u[3 * i] = a * x + b * y; // θx = θy = 0
    }
    let energy = 0.5 * (u.transpose() * el.stiffness(&rect, &mat) * &u)[(0, 0)];
    let exact = 0.5 * kgt * (a * a + b * b) * rect.hx * rect.hy;
    assert!((energy - exact).abs() <= 1e-12 * exact, "shear energy {energy} vs ½ κGt |γ|² A = {exact}");
    for (xi, eta) in [(0.0, 0.0), (-0.577, 0.577), (0.9, -0.3), (-1.0, 1.0)] {
        let f = el.fields(&rect, &mat, u.as_slice(), xi, eta);
        let (qx, qy) = (f.qx.unwrap(), f.qy.unwrap());
        let q = kgt * a.hypot(b);
        assert!(
            (qx - kgt * a).abs() <= 1e-12 * q && (qy - kgt * b).abs() <= 1e-12 * q,
            "({xi}, {eta}): {f:?}"
        );
        assert!(f.mx.abs() <= 1e-12 * q && f.my.abs() <= 1e-12 * q && f.mxy.abs() <= 1e-12 * q, "{f:?}");
    }
}

/// The consistent load of a uniform pressure on part of an element (a patch clipped to it,
/// `PlateElement::pressure_load`): its deflection components sum to p times the part's area,
/// because the deflection shape functions of both elements sum to 1 at every point (the
/// serendipity functions, and the products of the cubic Hermite value functions φ₀ + φ₁ = 1)
/// and the 2 × 2 rule mapped onto the part integrates that constant exactly. On the part
/// ξ ∈ [−1, 0.5], η ∈ [−0.25, 1] of an 0.8 × 0.5 element: A = (0.4 · 1.5)(0.25 · 1.25) =
/// 0.1875. The rule's weights there are 0.75 · 0.625 ≠ 1, so a rule that divided by them
/// instead of multiplying (a mutant that survived the element tests, whose patches were whole
/// elements, weights 1) is off by 1/w². Tolerance: round-off of 4 points × 16 terms, 1e-14.
#[test]
fn pressure_on_part_of_an_element_sums_to_p_times_the_part_area() {
    let rect = tensionless::element::Rect { xc: 0.7, yc: -0.2, hx: 0.8, hy: 0.5 };
    let (p, xi, eta) = (3.0, (-1.0, 0.5), (-0.25, 1.0));
    let area = (0.5 * rect.hx * (xi.1 - xi.0)) * (0.5 * rect.hy * (eta.1 - eta.0));
    assert!((area - 0.1875).abs() < 1e-15);
    for el in [&KirchhoffBfs as &dyn PlateElement, &MindlinQ8] {
        let f = el.pressure_load(&rect, p, xi, eta);
        let dpn = el.dofs_per_node();
        let total: f64 = (0..f.len() / dpn).map(|n| f[n * dpn + el.w_dof()]).sum();
        assert!(
            (total - p * area).abs() <= 1e-14 * p * area,
            "{}: {total} vs {}",
            el.layout().name,
            p * area
        );
    }
}
