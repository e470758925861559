//! The full-plate vertex grid the plots and the VTK file read (not part of the result JSON).

use super::ProbeOut;

/// Nodal fields on the full-plate grid of element vertices (for VTK and the contact map).
/// Grid is `xs.len() × ys.len()`, values row-major with x fastest: index = j * xs.len() + i.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VertexGrid {
    /// vertex x coordinates, strictly increasing, over the plate's bounding box
    pub xs: Vec<f64>,
    /// vertex y coordinates, strictly increasing, over the plate's bounding box
    pub ys: Vec<f64>,
    /// which cells (row-major, x fastest, `(nx − 1)(ny − 1)` of them) are plate; empty when
    /// every cell is (a rectangle without openings). Values at vertices of no plate cell are 0
    /// and mean nothing: areas, contours and maps skip the cells that are not plate.
    pub cells: Vec<bool>,
    /// deflection, positive toward the foundation
    pub w: Vec<f64>,
    /// contact pressure, positive in compression
    pub reaction: Vec<f64>,
    /// distance to the foundation surface, positive where lifted
    pub gap: Vec<f64>,
    /// the engine's contact flag per vertex
    pub in_contact: Vec<bool>,
    /// bending moment mx (sagging positive)
    pub mx: Vec<f64>,
    /// bending moment my (sagging positive)
    pub my: Vec<f64>,
    /// twisting moment mxy
    pub mxy: Vec<f64>,
    /// the bearing utilisation pressure / `foundation.allowable` per vertex (empty when no
    /// allowable applies; [`crate::post::bearing`])
    pub utilisation: Vec<f64>,
    /// transverse shear forces qx, qy (empty when the element gives none)
    pub qx: Vec<f64>,
    /// see `qx`
    pub qy: Vec<f64>,
    /// the foundation is tensionless Winkler springs: the contact indicator is the deflection
    /// `w` itself (contact exactly where w > 0; [`crate::post::contour`])
    pub tensionless_winkler: bool,
    /// the foundation is Winkler springs (tensionless or bilateral): the continuum reaction is
    /// `k w`, so a bilateral foundation is in tension exactly where `w < 0` ([`crate::post::contact`])
    pub winkler: bool,
    /// the foundation is bilateral (it reacts in tension too): the tension zone of
    /// [`crate::post::contour::tension_area`] is defined only then
    pub bilateral: bool,
    /// a displacement scale of the problem that does not vanish with the solution (the
    /// foundation's settlement under the load spread uniformly over the plate); with the
    /// grid's own largest |w| and gap it sets the round-off threshold of the contact indicator
    /// ([`crate::post::contact::contact_indicator`]). 0: use the grid's own values only
    pub settlement_scale: f64,
    /// a tensionless half-space's edge compliance κ = 4(1 − ν_s²)/(3E_s)
    /// ([`crate::assembly::System::edge_compliance`], 0 for every other foundation): where it is
    /// positive, the contact boundary crosses a grid edge where a pressure A√d inside
    /// and a gap κ A d^{3/2} outside meet the two vertices' values
    /// ([`crate::post::contour`]); 0: where the contact indicator, linear along the edge,
    /// crosses zero
    pub edge_compliance: f64,
}

impl VertexGrid {
    /// Append one sample point's w, reaction, gap, contact flag and moments (x fastest; the
    /// shear forces, when wanted, are pushed by the caller).
    pub fn push_sample(&mut self, p: &ProbeOut) {
        self.w.push(p.w);
        self.reaction.push(p.reaction);
        self.gap.push(p.gap);
        self.in_contact.push(p.in_contact);
        self.mx.push(p.mx);
        self.my.push(p.my);
        self.mxy.push(p.mxy);
    }

    /// Whether cell (i, j) (between vertices i, i + 1 and j, j + 1) is plate.
    pub fn cell_on_plate(&self, i: usize, j: usize) -> bool {
        self.cells.is_empty() || self.cells.get(j * (self.xs.len() - 1) + i).copied().unwrap_or(false)
    }

    /// Whether vertex (i, j) belongs to some plate cell.
    pub fn vertex_on_plate(&self, i: usize, j: usize) -> bool {
        if self.cells.is_empty() {
            return true;
        }
        let (nx, ny) = (self.xs.len() - 1, self.ys.len() - 1);
        [(i.wrapping_sub(1), j.wrapping_sub(1)), (i, j.wrapping_sub(1)), (i.wrapping_sub(1), j), (i, j)]
            .iter()
            .any(|&(a, b)| a < nx && b < ny && self.cell_on_plate(a, b))
    }

    /// Number of vertices along x.
    pub fn nx(&self) -> usize {
        self.xs.len()
    }

    /// Number of vertices along y.
    pub fn ny(&self) -> usize {
        self.ys.len()
    }

    /// Number of vertices, `nx · ny`.
    pub fn len(&self) -> usize {
        self.xs.len() * self.ys.len()
    }

    /// True when the grid has no vertex.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Index of vertex `(i, j)` in the value vectors (x fastest).
    pub fn index(&self, i: usize, j: usize) -> usize {
        j * self.xs.len() + i
    }

    /// The indices of the vertices of plate cells, in grid order (x fastest): every vertex
    /// without a cell mask; the points of `nodes.csv` and of the VTK file.
    pub fn plate_vertices(&self) -> Vec<usize> {
        let n = self.len();
        if self.cells.is_empty() || self.nx() < 2 || self.ny() < 2 {
            return (0..n).collect();
        }
        (0..n).filter(|&k| self.vertex_on_plate(k % self.nx(), k / self.nx())).collect()
    }

    /// Every plate cell as its four corners, counter-clockwise from (i, j), numbered as
    /// positions in [`VertexGrid::plate_vertices`]; cells row by row, x fastest.
    pub fn plate_quads(&self) -> Vec<[usize; 4]> {
        if self.nx() < 2 || self.ny() < 2 {
            return Vec::new();
        }
        let mut id = vec![usize::MAX; self.len()];
        for (p, k) in self.plate_vertices().into_iter().enumerate() {
            id[k] = p;
        }
        (0..self.ny() - 1)
            .flat_map(|j| (0..self.nx() - 1).map(move |i| (i, j)))
            .filter(|&(i, j)| self.cell_on_plate(i, j))
            .map(|(i, j)| {
                [self.index(i, j), self.index(i + 1, j), self.index(i + 1, j + 1), self.index(i, j + 1)]
                    .map(|k| id[k])
            })
            .collect()
    }

    /// Checks the shape: at least 2 × 2 vertices, finite strictly increasing coordinates, and
    /// every value vector of length `nx · ny`. Values themselves may be non-finite.
    pub fn check(&self) -> Result<(), String> {
        for (name, v) in [("xs", &self.xs), ("ys", &self.ys)] {
            if v.len() < 2 {
                return Err(format!("vertex grid: {name} has {} coordinates, need ≥ 2", v.len()));
            }
            if !v.iter().all(|c| c.is_finite()) || !v.windows(2).all(|p| p[0] < p[1]) {
                return Err(format!("vertex grid: {name} must be finite and strictly increasing"));
            }
        }
        let cells = (self.nx() - 1) * (self.ny() - 1);
        if !self.cells.is_empty() && self.cells.len() != cells {
            return Err(format!("vertex grid: cells has {} entries, expected {cells}", self.cells.len()));
        }
        let n = self.len();
        let lens = [
            ("w", self.w.len()),
            ("reaction", self.reaction.len()),
            ("gap", self.gap.len()),
            ("in_contact", self.in_contact.len()),
            ("mx", self.mx.len()),
            ("my", self.my.len()),
            ("mxy", self.mxy.len()),
        ];
        for (name, len) in lens {
            if len != n {
                return Err(format!(
                    "vertex grid: {name} has {len} values, expected {n} = {} × {}",
                    self.nx(),
                    self.ny()
                ));
            }
        }
        Ok(())
    }
}
