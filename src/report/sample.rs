//! A synthetic [`RunResult`] with a known shape, for tests, examples and documentation figures.
//!
//! **Not a plate solution.** The deflection is an analytic bell on a rigid-body sink,
//!
//! $$ w(x, y) = A \exp\!\Big(-\frac{(x-x_0)^2}{\sigma_x^2} - \frac{y^2}{\sigma_y^2}\Big) - c, $$
//!
//! on a tensionless Winkler foundation of modulus `k`: `reaction = k·max(w, 0)`,
//! `gap = max(−w, 0)`, so contact is the ellipse where the bell exceeds `c`. Moments are
//! `−D(w_xx + ν w_yy)` etc. and shear forces `−D ∇(∇²w)` of the same bell with `D = 1`, `ν = 0.3`. Every field of the result
//! (summary, probes, profiles, boundary) is filled consistently from these formulas, so the
//! reports can be exercised without running the engine.

use super::{
    CertificateOut, ModelInfo, ProbeOut, ProfileOut, RunResult, Seconds, SolveInfo, Summary, VertexGrid,
};
use crate::post::contour::{contact_area, contact_boundary};
use std::collections::BTreeMap;

/// Parameters of the synthetic field (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bell {
    /// plate size along x
    pub lx: f64,
    /// plate size along y
    pub ly: f64,
    /// load point x (centre of the bell); the load point is `(x0, 0)`
    pub x0: f64,
    /// bell amplitude A
    pub amplitude: f64,
    /// rigid-body sink c (contact where the bell exceeds c)
    pub sink: f64,
    /// bell widths σx, σy
    pub sigma: (f64, f64),
    /// Winkler modulus k
    pub modulus: f64,
}

impl Default for Bell {
    fn default() -> Self {
        Bell {
            lx: 1.2,
            ly: 1.0,
            x0: 0.12,
            amplitude: 2.4e-3,
            sink: 0.6e-3,
            sigma: (0.32, 0.27),
            modulus: 1000.0,
        }
    }
}

/// Every field at one point, from the analytic formulas.
struct Point {
    w: f64,
    mx: f64,
    my: f64,
    mxy: f64,
    qx: f64,
    qy: f64,
}

impl Bell {
    fn eval(&self, x: f64, y: f64) -> Point {
        let (sx, sy) = self.sigma;
        let dx = x - self.x0;
        let e = self.amplitude * (-(dx * dx) / (sx * sx) - (y * y) / (sy * sy)).exp();
        let ax = -2.0 * dx / (sx * sx);
        let ay = -2.0 * y / (sy * sy);
        let wxx = e * (ax * ax - 2.0 / (sx * sx));
        let wyy = e * (ay * ay - 2.0 / (sy * sy));
        let wxy = e * ax * ay;
        let lap = wxx + wyy;
        let nu = 0.3;
        let mx = -(wxx + nu * wyy);
        let my = -(wyy + nu * wxx);
        Point {
            w: e - self.sink,
            mx,
            my,
            mxy: -(1.0 - nu) * wxy,
            // Kirchhoff shear forces q = −D ∇(∇²w)
            qx: -ax * (lap - 4.0 * e / (sx * sx)),
            qy: -ay * (lap - 4.0 * e / (sy * sy)),
        }
    }

    fn probe(&self, x: f64, y: f64) -> ProbeOut {
        let p = self.eval(x, y);
        ProbeOut {
            x,
            y,
            w: p.w,
            reaction: self.modulus * p.w.max(0.0),
            reaction_mean: self.modulus * p.w.max(0.0),
            gap: (-p.w).max(0.0),
            in_contact: p.w > 0.0,
            mx: p.mx,
            my: p.my,
            mxy: p.mxy,
            qx: Some(p.qx),
            qy: Some(p.qy),
        }
    }

    fn profile(&self, from: [f64; 2], to: [f64; 2], n: usize) -> ProfileOut {
        let mut out = ProfileOut::default();
        for k in 0..n {
            let t = k as f64 / (n - 1) as f64;
            out.push(&self.probe(from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1])));
        }
        out
    }

    /// The vertex grid of an `nx × ny`-element mesh of the full plate.
    pub fn grid(&self, nx: usize, ny: usize) -> VertexGrid {
        let nx = nx.max(1);
        let ny = ny.max(1);
        let xs: Vec<f64> = (0..=nx).map(|i| -self.lx / 2.0 + self.lx * i as f64 / nx as f64).collect();
        let ys: Vec<f64> = (0..=ny).map(|j| -self.ly / 2.0 + self.ly * j as f64 / ny as f64).collect();
        let mut g = VertexGrid { xs: xs.clone(), ys: ys.clone(), ..VertexGrid::default() };
        for &y in &ys {
            for &x in &xs {
                g.push_sample(&self.probe(x, y));
            }
        }
        g
    }

    /// A complete [`RunResult`] on an `nx × ny`-element mesh (vertex grid `(nx+1) × (ny+1)`),
    /// with probes `centre` and `corner`, profiles `x-axis`, `y-axis` and `diagonal`.
    pub fn run_result(&self, nx: usize, ny: usize) -> RunResult {
        let grid = self.grid(nx, ny);
        let (hx, hy) = (self.lx / 2.0, self.ly / 2.0);
        let max_w = grid.w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let min_w = grid.w.iter().copied().fold(f64::INFINITY, f64::min);
        let max_r = grid.reaction.iter().copied().fold(0.0, f64::max);
        // trapezoidal integral of the reaction over the grid
        let mut total_reaction = 0.0;
        for j in 0..grid.ny() - 1 {
            for i in 0..grid.nx() - 1 {
                let a = (grid.xs[i + 1] - grid.xs[i]) * (grid.ys[j + 1] - grid.ys[j]);
                let r = [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
                    .iter()
                    .map(|&(a, b)| grid.reaction[grid.index(a, b)])
                    .sum::<f64>();
                total_reaction += a * r / 4.0;
            }
        }
        let (area, fraction) = contact_area(&grid);
        let boundary = contact_boundary(&grid);
        let contact_nodes = grid.in_contact.iter().filter(|&&c| c).count();
        let mut probes = BTreeMap::new();
        probes.insert("centre".to_string(), self.probe(0.0, 0.0));
        probes.insert("corner".to_string(), self.probe(hx, hy));
        let mut profiles = BTreeMap::new();
        profiles.insert("x-axis".to_string(), self.profile([-hx, 0.0], [hx, 0.0], 61));
        profiles.insert("y-axis".to_string(), self.profile([0.0, -hy], [0.0, hy], 51));
        profiles.insert("diagonal".to_string(), self.profile([-hx, -hy], [hx, hy], 61));
        let nodes = grid.len();
        RunResult {
            schema: 1,
            title: "Synthetic bell-shaped deflection on a tensionless Winkler foundation".into(),
            model: ModelInfo {
                theory: "mindlin".into(),
                foundation: "winkler".into(),
                contact: "tensionless".into(),
                symmetry: "y".into(),
                elements: nx * ny,
                nx: None,
                ny: None,
                nodes,
                dofs: 3 * nodes,
                contact_nodes: nodes,
                piles: None,
                effects: vec![
                    "plate bending".into(),
                    "transverse shear".into(),
                    "winkler foundation".into(),
                    "unilateral contact".into(),
                ],
                half_space: None,
            },
            solve: SolveInfo {
                formulation: Some(2),
                lcp: "lemke".into(),
                lcp_order: nodes,
                pivots: contact_nodes,
                certificate: CertificateOut::default(),
                seconds: Seconds { assemble: 0.01, lcp: 0.02, total: 0.035, ..Seconds::default() },
                reason: "synthetic sample".into(),
                certificate_relative: CertificateOut::default(),
                balance: Default::default(),
                warnings: Vec::new(),
                active_set: None,
                matrix_free: None,
                plan: None,
                peak_memory_mb: None,
                memory_estimate_mb: None,
            },
            summary: Summary {
                max_deflection: max_w,
                min_deflection: min_w,
                max_reaction: max_r,
                total_load: total_reaction,
                total_reaction,
                contact_area: area,
                contact_fraction: fraction,
                contact_boundary: boundary,
                support_reaction: 0.0,
                min_reaction: grid.reaction.iter().copied().fold(f64::INFINITY, f64::min).min(max_r),
                tension_area: 0.0,
                tension_fraction: 0.0,
                plate_area: self.lx * self.ly,
                pile_load: None,
                soil_load: None,
            },
            probes,
            profiles,
            columns: BTreeMap::new(),
            piles: BTreeMap::new(),
            design: None,
            grid,
            node_grid: VertexGrid::default(),
            plate: (self.lx, self.ly),
            plate_origin: [-self.lx / 2.0, -self.ly / 2.0],
            load_points: vec![[self.x0, 0.0]],
            applied: crate::result::Applied { points: vec![([self.x0, 0.0], 1.0)], ..Default::default() },
            units: Default::default(),
            error_estimate: None,
            target_error: None,
            input: None,
        }
    }
}

/// The default synthetic result on a 24 × 20 mesh.
pub fn synthetic_result() -> RunResult {
    Bell::default().run_result(24, 20)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn synthetic_result_is_consistent() {
        let r = synthetic_result();
        r.grid.check().unwrap();
        assert_eq!(r.grid.nx(), 25);
        assert_eq!(r.grid.ny(), 21);
        assert_eq!(r.summary.contact_boundary.len(), 1);
        let f = r.summary.contact_fraction;
        assert!(f > 0.2 && f < 0.8, "{f}");
        assert!(r.probes["centre"].in_contact && !r.probes["corner"].in_contact);
    }
}
