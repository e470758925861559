//! One constant contact pressure per element (`foundation.pressure = "constant"` and
//! `"constant-collocation"`): the coupling rows of $A$ and the flexibility $T$ for that space
//! (docs/method/foundations.md §6).
//!
//! The pressure is $r_b = \sum_e \chi_e\,r_e$, $\chi_e$ the indicator of element $e$ (instead of
//! the vertex hats $H_i$ of eq. 19). The sign condition (8) holds pointwise exactly
//! ($r_e \ge 0 \iff r_b \ge 0$ on $e$), and the weight of unknown $e$ is its area,
//! $\int\chi_e = |e|$.
//!
//! * **Galerkin** (`"constant"`): eqs. (21)–(22) with $H \to \chi$,
//!   $$ A_{e,\cdot} = \int_e N_w\,dS ,\qquad
//!   T_{ef} = \kappa\int_e\!\int_f \frac{d\boldsymbol\xi\,d\mathbf x}{|\mathbf x-\boldsymbol\xi|}
//!   \ \text{(half-space)},\qquad T_{ef} = \delta_{ef}\,|e|/k\ \text{(Winkler)} ; $$
//!   $A^\top\mathbf r$ is the consistent nodal force of the piecewise constant pressure, and
//!   $g_e = \int_e (u_b - w)$. $T$ is symmetric positive definite by the argument of §5.3 (the
//!   $\chi_e$ are independent).
//! * **Collocation** (`"constant-collocation"`): the element's pressure acts through its
//!   resultant at the element centre $\mathbf c_e$, and the gap is taken there,
//!   $$ A_{e,\cdot} = |e|\,N_w(\mathbf c_e) ,\qquad
//!   T_{ef} = |e|\,\kappa\int_f \frac{d\boldsymbol\xi}{|\mathbf c_e-\boldsymbol\xi|}
//!   \ \text{(half-space)},\qquad T_{ef} = \delta_{ef}\,|e|/k\ \text{(Winkler)} , $$
//!   so $g_e = |e|\,(u_b(\mathbf c_e) - w(\mathbf c_e))$ with the settlement of the piecewise
//!   constant pressure. The same $A$ on both sides of the saddle point keeps the LCP symmetric.
//!   On the structured grid $T^{\rm coll}$ is symmetric as well: all elements are equal and
//!   centrally symmetric, so the centre potential of element $f$ at $\mathbf c_e$ depends only on
//!   $|\mathbf c_e - \mathbf c_f|$ componentwise (and the mirror images are isometries). Positive
//!   definiteness is not guaranteed by a variational argument; the LCP layer's factorizations
//!   check it (a failure is a typed error, never a silent answer).
//!
//! The inner integral $\int_f 1/\rho$ is the sum of the four closed-form corner potentials
//! ([`super::half_space::bilinear_potentials`]: the corner functions add up to 1), exact to
//! round-off. The Galerkin pair integral is the sum of the 16 entries of the bilinear
//! element-pair matrix of [`super::half_space::element_pair`] (graded Gauss near field, tensor
//! Gauss far field: about $10^{-11}$ relative per pair).
//!
//! Elements are numbered as in `Model::elements`: $e = j\,n_x + i$.

use super::half_space::{bilinear_potentials, compliance, element_pair, Quadrature, VertexGridSpec};
use crate::element::{PlateElement, Rect};
use faer::Mat;
use nalgebra::DVector;

/// The coupling row $A_e$ (element DOFs) of one element: $\int_e N_w$ (Galerkin) or
/// $|e|\,N_w(\mathbf c_e)$ (collocation).
pub fn coupling(element: &dyn PlateElement, rect: &Rect, collocation: bool) -> DVector<f64> {
    if collocation {
        element.w_shape(rect, 0.0, 0.0) * (rect.hx * rect.hy)
    } else {
        element.pressure_load(rect, 1.0, (-1.0, 1.0), (-1.0, 1.0))
    }
}

/// Centre-offset kernel $G(d_x, d_y)$ of two elements whose lattice offset is $(d_x, d_y)$,
/// without $\kappa$: $\int_e\int_f 1/\rho$ (Galerkin) or $|e|\int_f 1/|\mathbf c_e-\boldsymbol\xi|$
/// (collocation). Depends on $|d_x|, |d_y|$ only.
fn kernel(hx: f64, hy: f64, dx: usize, dy: usize, collocation: bool, quad: &Quadrature) -> f64 {
    let (ox, oy) = (dx as f64 * hx, dy as f64 * hy);
    if collocation {
        let g = bilinear_potentials(0.5 * hx, 0.5 * hy, [ox, ox + hx, oy, oy + hy]);
        hx * hy * g.iter().sum::<f64>()
    } else {
        let sx = (dx as f64 - 1.0).max(0.0) * hx;
        let sy = (dy as f64 - 1.0).max(0.0) * hy;
        let far = sx.hypot(sy) >= quad.far_separation * hx.max(hy);
        let m = element_pair(hx, hy, dx as i64, dy as i64, quad, far);
        m.iter().flatten().sum()
    }
}

/// The half-space flexibility of one constant pressure per element over all $n_x n_y$ elements
/// of the grid (dense, element order $j n_x + i$), with the mirror images of a modelled half or
/// quarter (as [`super::half_space::flexibility`]): a mirror plane is the grid's first line
/// $x = x_0$ (resp. $y = y_0$), at any value — the caller guarantees it (the lattice offsets
/// do not depend on $x_0$).
///
/// # Panics
/// If the grid is empty or a parameter is not positive (as
/// [`super::half_space::flexibility_with`]).
pub fn half_space_flexibility(
    grid: &VertexGridSpec,
    young: f64,
    poisson: f64,
    mirror_x: bool,
    mirror_y: bool,
    collocation: bool,
) -> Mat<f64> {
    let (nx, ny) = (grid.nx, grid.ny);
    assert!(nx > 0 && ny > 0 && grid.hx > 0.0 && grid.hy > 0.0, "empty grid");
    assert!(young > 0.0 && poisson > -1.0 && poisson <= 0.5, "invalid half-space material");
    let quad = Quadrature::default();
    // offsets up to 2n − 1 with images, n − 1 without
    let (mx, my) = (if mirror_x { 2 * nx } else { nx }, if mirror_y { 2 * ny } else { ny });
    let mut table = vec![0.0; mx * my];
    for dy in 0..my {
        for dx in 0..mx {
            table[dy * mx + dx] = kernel(grid.hx, grid.hy, dx, dy, collocation, &quad);
        }
    }
    let g = |dx: i64, dy: i64| table[dy.unsigned_abs() as usize * mx + dx.unsigned_abs() as usize];
    let kappa = compliance(young, poisson);
    let n = nx * ny;
    let mut t = Mat::<f64>::zeros(n, n);
    for e in 0..n {
        let (ei, ej) = ((e % nx) as i64, (e / nx) as i64);
        for f in e..n {
            let (fi, fj) = ((f % nx) as i64, (f / nx) as i64);
            // the images of element f: (−fi − 1, fj), (fi, −fj − 1), both
            let mut v = g(fi - ei, fj - ej);
            if mirror_x {
                v += g(-fi - 1 - ei, fj - ej);
            }
            if mirror_y {
                v += g(fi - ei, -fj - 1 - ej);
            }
            if mirror_x && mirror_y {
                v += g(-fi - 1 - ei, -fj - 1 - ej);
            }
            t[(e, f)] = kappa * v;
            t[(f, e)] = kappa * v;
        }
    }
    t
}

/// The half-space flexibility of one constant pressure per cell on arbitrary rectangles
/// `rects` (`[x0, x1, y0, y1]`, cells of a tensor grid, e.g. the active cells of a graded or
/// masked grid; unknown $e$ = `rects[e]`), with the mirror images about $x = c_x$
/// (`mirror_x = Some(c_x)`, the modelled part's first grid line) and/or $y = c_y$.
///
/// * Galerkin (`collocation = false`): $T_{ef} = \kappa\sum_S\int_e\int_{Sf} 1/\rho$ by the
///   element-pair rules of [`super::half_space_cells`] (unequal rectangles, the offset table on a
///   uniform lattice): symmetric positive definite.
/// * Collocation (`collocation = true`): $T_{ef} = |e|\,\kappa\sum_S\int_{Sf}
///   1/|\mathbf c_e-\boldsymbol\xi|$, closed form. **Symmetric only when all cells are equal**
///   (then the centre potential of $f$ at $\mathbf c_e$ depends on $|\mathbf c_e - \mathbf c_f|$
///   componentwise only, and $|e| = |f|$); on a graded grid $T_{ef} \ne T_{fe}$ (already the
///   factor $|e|$ differs), so the caller must refuse collocation there:
///   [`collocation_is_symmetric`] says whether it may be used.
///
/// # Panics
/// If a cell is empty or on the far side of a mirror plane, or the material is invalid.
pub fn half_space_flexibility_cells(
    rects: &[[f64; 4]],
    young: f64,
    poisson: f64,
    mirror_x: Option<f64>,
    mirror_y: Option<f64>,
    collocation: bool,
) -> Mat<f64> {
    assert!(young > 0.0 && poisson > -1.0 && poisson <= 0.5, "invalid half-space material");
    let kappa = compliance(young, poisson);
    let n = rects.len();
    let mirror = (mirror_x, mirror_y);
    if !collocation {
        let g = super::half_space_cells::constant_pair_sums(rects, mirror, &Quadrature::default());
        return Mat::from_fn(n, n, |e, f| kappa * g[e * n + f]);
    }
    for r in rects {
        assert!(r[1] > r[0] && r[3] > r[2], "empty cell {r:?}");
    }
    // images of each source cell, then the centre potentials (cached by centre-to-source offset
    // and source size, exact keys: on a lattice most pairs repeat)
    let reflect = |r: [f64; 4], sx: bool, sy: bool| {
        let mut o = r;
        if sx {
            let c = mirror_x.expect("mirror");
            (o[0], o[1]) = (2.0 * c - r[1], 2.0 * c - r[0]);
        }
        if sy {
            let c = mirror_y.expect("mirror");
            (o[2], o[3]) = (2.0 * c - r[3], 2.0 * c - r[2]);
        }
        o
    };
    let mut sources: Vec<Vec<[f64; 4]>> = Vec::with_capacity(n);
    for &r in rects {
        let mut v = vec![r];
        if mirror_x.is_some() {
            v.push(reflect(r, true, false));
        }
        if mirror_y.is_some() {
            v.push(reflect(r, false, true));
        }
        if mirror_x.is_some() && mirror_y.is_some() {
            v.push(reflect(r, true, true));
        }
        sources.push(v);
    }
    // equal cells: the potentials depend on the centre-to-cell offset only, cached by it
    // (quantised to 1e-12 of the smallest side: float differences of equal offsets coincide)
    let equal = collocation_is_symmetric(rects);
    let hmin = rects.iter().fold(f64::INFINITY, |m, r| m.min(r[1] - r[0]).min(r[3] - r[2]));
    let quantum = 1e-12 * hmin;
    let mut cache: std::collections::HashMap<[i64; 2], f64> = std::collections::HashMap::new();
    Mat::from_fn(n, n, |e, f| {
        let r = rects[e];
        let (cx, cy) = (0.5 * (r[0] + r[1]), 0.5 * (r[2] + r[3]));
        let area = (r[1] - r[0]) * (r[3] - r[2]);
        let mut v = 0.0;
        for s in &sources[f] {
            let rel = [s[0] - cx, s[1] - cx, s[2] - cy, s[3] - cy];
            let potential = || bilinear_potentials(0.0, 0.0, rel).iter().sum::<f64>();
            v += if equal {
                let key = [(rel[0] / quantum).round() as i64, (rel[2] / quantum).round() as i64];
                *cache.entry(key).or_insert_with(potential)
            } else {
                potential()
            };
        }
        kappa * area * v
    })
}

/// Whether the collocation $T$ of [`half_space_flexibility_cells`] is symmetric for these
/// cells: all cells equal (to $10^{-12}$ relative). The caller refuses
/// `"constant-collocation"` otherwise (graded grids).
pub fn collocation_is_symmetric(rects: &[[f64; 4]]) -> bool {
    let Some(first) = rects.first() else { return true };
    let (w, h) = (first[1] - first[0], first[3] - first[2]);
    rects.iter().all(|r| ((r[1] - r[0]) - w).abs() <= 1e-12 * w && ((r[3] - r[2]) - h).abs() <= 1e-12 * h)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Galerkin constant-pressure T of a single element equals the sum of the bilinear T
    /// over its four corners (the hats add up to the indicator), and T·1 is the Galerkin
    /// settlement ∫_e u of a uniform pressure on the whole modelled plate: mirror images
    /// included, the quarter's T·1 equals the full plate's on the quarter's elements.
    #[test]
    fn constant_galerkin_matches_bilinear_and_images() {
        let full = VertexGridSpec { x0: -1.0, y0: -1.0, hx: 0.25, hy: 0.25, nx: 8, ny: 8 };
        let quarter = VertexGridSpec { x0: 0.0, y0: 0.0, hx: 0.25, hy: 0.25, nx: 4, ny: 4 };
        let tf = half_space_flexibility(&full, 2.0, 0.3, false, false, false);
        let tq = half_space_flexibility(&quarter, 2.0, 0.3, true, true, false);
        for (qi, qj) in [(0, 0), (3, 0), (1, 2), (3, 3)] {
            let eq = qj * 4 + qi;
            let ef = (qj + 4) * 8 + qi + 4;
            let sq: f64 = (0..16).map(|f| tq[(eq, f)]).sum();
            let sf: f64 = (0..64).map(|f| tf[(ef, f)]).sum();
            assert!((sq - sf).abs() < 1e-12 * sf, "{sq} vs {sf}");
        }
        // sum of all entries = sum of all entries of the bilinear T (both are ∫∫ 1/ρ over the plate)
        let tb = super::super::half_space::flexibility(&super::super::half_space::Surface::new(
            &full,
            2.0,
            0.3,
            (false, false),
            &full.all_vertices(),
        ));
        let s0: f64 = (0..64).flat_map(|e| (0..64).map(move |f| (e, f))).map(|(e, f)| tf[(e, f)]).sum();
        let n = full.n_vertices();
        let s1: f64 = (0..n).flat_map(|e| (0..n).map(move |f| (e, f))).map(|(e, f)| tb[(e, f)]).sum();
        assert!((s0 - s1).abs() < 1e-11 * s1, "{s0} vs {s1}");
    }

    /// Collocation T is symmetric on the structured grid, with images too, and its row sums are
    /// |e| times the settlement at the element centres of a uniform unit pressure (Love).
    #[test]
    fn collocation_is_symmetric_and_matches_love() {
        let quarter = VertexGridSpec { x0: 0.0, y0: 0.0, hx: 0.25, hy: 0.5, nx: 4, ny: 2 };
        let t = half_space_flexibility(&quarter, 3.0, 0.2, true, true, true);
        for e in 0..8 {
            for f in 0..8 {
                assert_eq!(t[(e, f)], t[(f, e)]);
            }
        }
        // centre of element (1, 0) of the quarter [0, 1]² of a 2 × 2 plate: (0.375, 0.25)
        let e = 1;
        let row: f64 = (0..8).map(|f| t[(e, f)]).sum::<f64>() / (0.25 * 0.5);
        let love = crate::analytical::love::settlement(1.0, [-1.0, 1.0, -1.0, 1.0], 0.375, 0.25, 3.0, 0.2);
        assert!((row - love).abs() < 1e-12 * love, "{row} vs {love}");
    }
}
