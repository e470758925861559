//! The Galerkin half-space flexibility $T$ of eq. (22) on **arbitrary rectangular cells**: a
//! tensor-product grid with non-uniform spacing and an active-cell mask (an L-shaped outline,
//! openings), with mirror planes at any $x = c_x$, $y = c_y$.
//!
//! **The sum.** The pressure is $r_b = \sum_j H_j r_j$ with $H_j$ the bilinear hat of vertex $j$
//! restricted to the active cells around it: on cell $e$, $r_b = \sum_a N^e_a\, r_{j(e,a)}$
//! ($N^e_a$ the corner functions of $e$, corner order 0..3 = (−,−), (+,−), (+,+), (−,+); a
//! corner without an unknown — a supported vertex — carries no pressure). Eq. (22) is then the
//! element-pair sum over the active cells
//!
//! $$ T_{ij} = \kappa \sum_{r}\sum_{s}\sum_{S}\ \sum_{a:\,j(r,a)=i}\ \sum_{b:\,j(s,b)=j}
//!    M^{r,Ss}_{a\,\sigma_S(b)},\qquad
//!    M^{r,s'}_{ab} = \int_{r}\!\int_{s'} \frac{N^r_a(\mathbf x)\,N^{s'}_b(\boldsymbol\xi)}
//!    {|\mathbf x-\boldsymbol\xi|}\,d\boldsymbol\xi\,d\mathbf x , $$
//!
//! $S$ running over the reflections in use (identity; $x \to 2c_x - x$; $y \to 2c_y - y$; both),
//! $Ss$ the image rectangle of the source cell and $\sigma_S$ the corner permutation of the
//! reflection (corner $b$ of $s$ is corner $\sigma_S(b)$ of $Ss$: the `SIGMA` of
//! [`super::half_space`]). $T$ is symmetric ($M^{s,Sr}_{ba} = M^{r,Ss}_{ab}$ since
//! $|\mathbf x - S\boldsymbol\xi| = |S\mathbf x - \boldsymbol\xi|$): each unordered cell pair is
//! integrated once and scattered to both halves, and the coincident blocks are symmetrised.
//! It is positive definite by the Fourier argument of [`super::half_space`], provided every
//! unknown belongs to at least one active cell (checked).
//!
//! **Element-pair integrals for rectangles of any two sizes.** Let $h$ be the longest side of
//! the two rectangles and $d$ their separation (the distance between the closed rectangles).
//!
//! * **Near field**, $d < \eta h$ ($\eta$ = `far_separation`): the larger cell is the source,
//!   its potential $g_b(\mathbf x) = \int_{s'} N_b/\rho$ in closed form
//!   ([`super::half_space::bilinear_potentials`], any rectangle); the smaller is the receiver
//!   (the closed form of a small source evaluated many of its sizes away loses digits to
//!   cancellation: 6e-12 for a 0.25 source over a 4 × 4 receiver). Touching pairs use the
//!   module's graded $n\times n$ receiver rule (sigmoidal map $t^3/(t^3+(1-t)^3)$): on a tensor
//!   grid the source's edge lines never cross the receiver's interior, so $g_b$'s $d\ln d$
//!   behaviour sits on the receiver's boundary, where the rule clusters its points. (Cells that
//!   do not come from one tensor grid are integrated by the same rule, less accurately where an
//!   edge line of one crosses the other.) Separated pairs (gap $g > 0$) have $g_b$ analytic in
//!   the Bernstein ellipse $\varrho(\tau) = 2\tau + \sqrt{4\tau^2+1}$, $\tau = g/L_r$ ($L_r$
//!   the receiver's longest side), and use plain Gauss of the order
//!   $\lceil 14\ln 10 / (2\ln\varrho(\tau))\rceil + 2$ when that is below $n$
//!   (test `near_rule_unequal_cells_converged`: ≤ 1.3e-14 against 96 graded points).
//! * **Far field**, $d \ge \eta h$: tensor Gauss, $m\times m$ points on each rectangle, with the
//!   order adapted to the relative separation $\sigma = d/h$. Along any side of either cell
//!   (length $\le h$, mapped to $[-1,1]$) the kernel's nearest complex singularity lies at
//!   distance $\ge 2\sigma$ from the side, so it is analytic inside the Bernstein ellipse of
//!   parameter $\varrho(\sigma) = 2\sigma + \sqrt{4\sigma^2+1}$ (the module's "≈ 8" at
//!   $\sigma = 2$). The linear corner factor $N_a$ costs one power against the analytic-kernel
//!   bound (it grows like $\varrho$ on the ellipse): the error is $\approx\varrho^{-(2m-1)}$
//!   relative (measured: $m = 2$, $\sigma = 140$ gives $4\cdot10^{-9} \approx \varrho^{-3}$). The
//!   rule is
//!   $$ m(\sigma) = \min\big(m_0,\ \min\{m \ge 2:\ \varrho(\sigma)^{-(2m-1)} \le \varepsilon\}\big),
//!   \qquad \varepsilon = \min\big(10^{-12}, \varrho(\eta)^{-(2m_0-1)}\big), $$
//!   with the default $m_0 = 6$, $\eta = 2$: 6 points to $\sigma = 5.4$, 5 to 12.9, 4 to 63, 3 to
//!   2500, then 2 — never fewer than the module's fixed $m_0$ needs at the threshold (measured
//!   ≤ 7.6e-12 there), and an error $\lesssim 10^{-12}$ beyond (test `far_rule_unequal_cells`:
//!   ≤ 7.6e-12 against 20-point Gauss for size ratios up to 8, σ up to 2600). With $\eta < 1$
//!   the order is not adapted.
//!
//! **Speed.** On a uniform lattice (every cell $h_x\times h_y$, corners on $x_0 + i h_x$, the
//! mirror planes lattice lines — masked or not) the pairs are looked up in the element-offset
//! table of [`super::half_space`] ($O(1)$ per pair, the same numbers as
//! [`super::half_space::flexibility`]). Otherwise pair matrices are cached by (receiver size,
//! source size, offset), quantised to $10^{-12}$ of the smallest cell side, each pair in one
//! orientation (smaller cell as receiver; the other is the transpose): every near pair (a few
//! dozen per cell, the expensive ones; a tensor grid has few distinct spacings, so most repeat)
//! and far pairs up to $2^{18}$ entries. 2025 graded cells: ≈ 2 s, ≈ 6 s with two mirrors
//! (docs/method/half-space.md).

use super::half_space::{
    bilinear_potentials, compliance, corners, graded_unit_rule, PairTable, Quadrature, SIGMA,
};
use crate::element::quadrature::gauss_legendre;
use faer::Mat;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// One active cell: its rectangle `[x0, x1, y0, y1]` and the unknown index of each corner
/// (corner order 0..3 = (−,−), (+,−), (+,+), (−,+)), `None` where the vertex carries no
/// pressure (supported).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureCell {
    /// `[x0, x1, y0, y1]`, x0 < x1, y0 < y1
    pub rect: [f64; 4],
    /// unknown of each corner, `None` for no pressure
    pub corners: [Option<usize>; 4],
}

/// The Galerkin half-space flexibility $T$ ($n\times n$, dense) of the bilinear pressure on the
/// active `cells` (module docs), with the default [`Quadrature`]. `mirror_x = Some(c)`: the
/// modelled part is $x \ge c$ of a plate symmetric about $x = c$ (the part's first grid line)
/// and the pressure's image is included; likewise `mirror_y`. See [`flexibility_cells_with`].
pub fn flexibility_cells(
    cells: &[PressureCell],
    n: usize,
    young: f64,
    poisson: f64,
    mirror_x: Option<f64>,
    mirror_y: Option<f64>,
) -> Mat<f64> {
    flexibility_cells_with(cells, n, young, poisson, (mirror_x, mirror_y), &Quadrature::default())
}

/// [`flexibility_cells`] with the quadrature `quad`.
///
/// # Panics
/// If a cell is empty, lies on the wrong side of a mirror plane, or has a corner unknown
/// $\ge n$; if an unknown $0..n$ belongs to no cell (its row would vanish); or if the material
/// or the quadrature is invalid.
pub fn flexibility_cells_with(
    cells: &[PressureCell],
    n: usize,
    young: f64,
    poisson: f64,
    mirror: (Option<f64>, Option<f64>),
    quad: &Quadrature,
) -> Mat<f64> {
    assert!(young > 0.0 && poisson > -1.0 && poisson <= 0.5, "invalid half-space material");
    assert!(quad.near_points > 0 && quad.far_points > 0 && quad.far_separation >= 0.0);
    check_cells(cells.iter().map(|c| c.rect), mirror);
    let mut seen = vec![false; n];
    for c in cells {
        for k in c.corners.iter().flatten() {
            assert!(*k < n, "corner unknown {k} out of range 0..{n}");
            seen[*k] = true;
        }
    }
    assert!(seen.iter().all(|&s| s), "every unknown must belong to an active cell");
    let images = images(mirror);
    let rects: Vec<[f64; 4]> = cells.iter().map(|c| c.rect).collect();
    let mut pairs = CellPairs::new(&rects, mirror, quad);
    let mut buf = vec![0.0; n * n];
    for (r, cr) in cells.iter().enumerate() {
        for (s, cs) in cells.iter().enumerate().skip(r) {
            for &img in &images {
                let m = pairs.pair(r, s, img);
                let p = SIGMA[img];
                for a in 0..4 {
                    let Some(i) = cr.corners[a] else { continue };
                    for b in 0..4 {
                        let Some(j) = cs.corners[b] else { continue };
                        let v = m[a][p[b]];
                        buf[i * n + j] += v;
                        if r != s {
                            buf[j * n + i] += v;
                        }
                    }
                }
            }
        }
    }
    let kappa = compliance(young, poisson);
    Mat::from_fn(n, n, |i, j| kappa * 0.5 * (buf[i * n + j] + buf[j * n + i]))
}

/// Galerkin element-pair integrals of unit constant pressures, $\int_e\int_{Sf} 1/\rho$ summed
/// over the images $S$ (no $\kappa$): the constant-pressure $T/\kappa$ of
/// [`super::element_pressure::half_space_flexibility_cells`], by the same pair rules.
pub(crate) fn constant_pair_sums(
    rects: &[[f64; 4]],
    mirror: (Option<f64>, Option<f64>),
    quad: &Quadrature,
) -> Vec<f64> {
    check_cells(rects.iter().copied(), mirror);
    let n = rects.len();
    let images = images(mirror);
    let mut pairs = CellPairs::new(rects, mirror, quad);
    let mut out = vec![0.0; n * n];
    for e in 0..n {
        for f in e..n {
            let mut v = 0.0;
            for &img in &images {
                v += pairs.pair(e, f, img).iter().flatten().sum::<f64>();
            }
            out[e * n + f] = v;
            out[f * n + e] = v;
        }
    }
    out
}

/// Cell sanity: positive sizes, and every cell on the modelled side of each mirror plane.
fn check_cells(rects: impl Iterator<Item = [f64; 4]>, mirror: (Option<f64>, Option<f64>)) {
    for r in rects {
        assert!(r[1] > r[0] && r[3] > r[2], "empty cell {r:?}");
        let tol = 1e-12 * (r[1] - r[0]).max(r[3] - r[2]);
        if let Some(c) = mirror.0 {
            assert!(r[0] >= c - tol, "cell {r:?} on the far side of the mirror plane x = {c}");
        }
        if let Some(c) = mirror.1 {
            assert!(r[2] >= c - tol, "cell {r:?} on the far side of the mirror plane y = {c}");
        }
    }
}

/// The reflections in use, as indices into `SIGMA`: bit 0 = about x = c_x, bit 1 = about y = c_y.
fn images(mirror: (Option<f64>, Option<f64>)) -> Vec<usize> {
    (0..4).filter(|&s| (mirror.0.is_some() || s & 1 == 0) && (mirror.1.is_some() || s & 2 == 0)).collect()
}

/// The image of `rect` under reflection `img` (bit 0: x → 2c_x − x, bit 1: y → 2c_y − y).
fn image(rect: [f64; 4], img: usize, mirror: (Option<f64>, Option<f64>)) -> [f64; 4] {
    let mut r = rect;
    if img & 1 == 1 {
        let c = mirror.0.expect("x image without a mirror plane");
        r[0] = 2.0 * c - rect[1];
        r[1] = 2.0 * c - rect[0];
    }
    if img & 2 == 2 {
        let c = mirror.1.expect("y image without a mirror plane");
        r[2] = 2.0 * c - rect[3];
        r[3] = 2.0 * c - rect[2];
    }
    r
}

/// Far-field Gauss order $m(\sigma)$ at the relative separation $\sigma = d/h$ (module docs):
/// the smallest $m \ge 2$ with $\varrho(\sigma)^{-(2m-1)} \le \varepsilon$,
/// $\varepsilon = \min(10^{-12}, \varrho(\eta)^{-(2m_0-1)})$, and at most $m_0$ = `far_points`.
pub(crate) fn far_order(sigma: f64, quad: &Quadrature) -> usize {
    let m0 = quad.far_points;
    if quad.far_separation < 1.0 || sigma <= quad.far_separation {
        return m0;
    }
    let rho = |s: f64| 2.0 * s + (4.0 * s * s + 1.0).sqrt();
    let log_eps = (12.0 * std::f64::consts::LN_10).max((2 * m0 - 1) as f64 * rho(quad.far_separation).ln());
    let m = ((log_eps / rho(sigma).ln() + 1.0) / 2.0).ceil() as usize;
    m.clamp(2.min(m0), m0)
}

/// Element-pair integrals of a set of cells: by the offset table on a uniform lattice, else by
/// the pair rules with a cache of the near-field pairs.
struct CellPairs<'c> {
    rects: &'c [[f64; 4]],
    mirror: (Option<f64>, Option<f64>),
    source: Source,
}

enum Source {
    /// lattice indices of the cells, the mirror planes' lattice lines, the table
    Lattice {
        idx: Vec<(i64, i64)>,
        k: (i64, i64),
        table: PairTable,
    },
    General(Box<PairRules>),
}

impl<'c> CellPairs<'c> {
    fn new(rects: &'c [[f64; 4]], mirror: (Option<f64>, Option<f64>), quad: &Quadrature) -> Self {
        let source = match Lattice::detect(rects, mirror) {
            Some(l) => {
                // offsets between receivers and (images of) sources
                let span = |lo: i64, hi: i64, k: Option<i64>| {
                    let (mut a, mut b) = (lo, hi);
                    if let Some(k) = k {
                        a = a.min(2 * k - hi - 1);
                        b = b.max(2 * k - lo - 1);
                    }
                    (b - a) as usize
                };
                let (ilo, ihi) =
                    l.idx.iter().fold((i64::MAX, i64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
                let (jlo, jhi) =
                    l.idx.iter().fold((i64::MAX, i64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
                let dx = span(ilo, ihi, mirror.0.map(|_| l.k.0));
                let dy = span(jlo, jhi, mirror.1.map(|_| l.k.1));
                Source::Lattice { table: PairTable::new(l.hx, l.hy, dx, dy, quad), idx: l.idx, k: l.k }
            }
            None => Source::General(Box::new(PairRules::new(rects, quad))),
        };
        CellPairs { rects, mirror, source }
    }

    /// $M^{r, S s}$ indexed by the corners of $r$ and of the image rectangle $Ss$.
    fn pair(&mut self, r: usize, s: usize, img: usize) -> [[f64; 4]; 4] {
        match &mut self.source {
            Source::Lattice { idx, k, table } => {
                let (ri, rj) = idx[r];
                let (mut si, mut sj) = idx[s];
                if img & 1 == 1 {
                    si = 2 * k.0 - si - 1;
                }
                if img & 2 == 2 {
                    sj = 2 * k.1 - sj - 1;
                }
                table.get(si - ri, sj - rj)
            }
            Source::General(rules) => rules.pair(self.rects[r], image(self.rects[s], img, self.mirror)),
        }
    }
}

/// A uniform lattice: every cell hx × hy with its lower-left corner at (x0 + i hx, y0 + j hy),
/// the mirror planes at lattice lines k.
struct Lattice {
    hx: f64,
    hy: f64,
    idx: Vec<(i64, i64)>,
    k: (i64, i64),
}

impl Lattice {
    fn detect(rects: &[[f64; 4]], mirror: (Option<f64>, Option<f64>)) -> Option<Lattice> {
        let first = rects.first()?;
        let (hx, hy) = (first[1] - first[0], first[3] - first[2]);
        let (tx, ty) = (1e-11 * hx, 1e-11 * hy);
        let x0 = rects.iter().fold(f64::INFINITY, |m, r| m.min(r[0]));
        let y0 = rects.iter().fold(f64::INFINITY, |m, r| m.min(r[2]));
        let on = |v: f64, o: f64, h: f64, t: f64| {
            let i = ((v - o) / h).round();
            ((v - o - i * h).abs() <= t).then_some(i as i64)
        };
        let mut idx = Vec::with_capacity(rects.len());
        for r in rects {
            if ((r[1] - r[0]) - hx).abs() > tx || ((r[3] - r[2]) - hy).abs() > ty {
                return None;
            }
            idx.push((on(r[0], x0, hx, tx)?, on(r[2], y0, hy, ty)?));
        }
        let kx = match mirror.0 {
            Some(c) => on(c, x0, hx, tx)?,
            None => 0,
        };
        let ky = match mirror.1 {
            Some(c) => on(c, y0, hy, ty)?,
            None => 0,
        };
        Some(Lattice { hx, hy, idx, k: (kx, ky) })
    }
}

/// The pair rules for rectangles of any sizes (module docs), with the pair cache.
struct PairRules {
    quad: Quadrature,
    /// graded rule on [0, 1] (near field, touching pairs)
    graded: Vec<(f64, f64)>,
    /// Gauss rules on [0, 1], index m = points (far field up to `far_points`, separated near
    /// pairs up to `near_points`)
    gauss: Vec<Vec<(f64, f64)>>,
    /// key quantum: 1e-12 of the smallest side (coarser if the extent needs it)
    quantum: f64,
    cache: HashMap<[i64; 6], [[f64; 4]; 4], BuildHasherDefault<KeyHasher>>,
    /// far-field work space
    scratch: Vec<f64>,
}

/// Far-field pairs stop being cached beyond this many entries (≈ 50 MB); near-field pairs are
/// always cached.
const FAR_CACHE_CAP: usize = 1 << 18;

/// Plain Gauss order on the receiver of a separated near pair: the smallest $m$ with
/// $\varrho(\tau)^{-2m} \le 10^{-14}$, plus 2 ($\tau$ = gap / the receiver's longest side,
/// $\varrho(\tau) = 2\tau + \sqrt{4\tau^2+1}$, module docs); 0 when touching.
pub(crate) fn near_plain_order(tau: f64) -> usize {
    if tau <= 0.0 {
        return 0;
    }
    let rho = 2.0 * tau + (4.0 * tau * tau + 1.0).sqrt();
    (14.0 * std::f64::consts::LN_10 / (2.0 * rho.ln())).ceil() as usize + 2
}

impl PairRules {
    fn new(rects: &[[f64; 4]], quad: &Quadrature) -> Self {
        let hmin = rects.iter().fold(f64::INFINITY, |m, r| m.min(r[1] - r[0]).min(r[3] - r[2]));
        let extent = rects
            .iter()
            .fold(0.0_f64, |m, r| m.max(r[0].abs()).max(r[1].abs()).max(r[2].abs()).max(r[3].abs()));
        let quantum = (1e-12 * hmin).max(4.0 * extent * 1e-17);
        let gauss = (0..quad.far_points.max(quad.near_points))
            .map(|m| {
                if m == 0 {
                    Vec::new()
                } else {
                    gauss_legendre(m).into_iter().map(|(x, w)| (0.5 * (x + 1.0), 0.5 * w)).collect()
                }
            })
            .collect();
        PairRules {
            quad: *quad,
            graded: graded_unit_rule(quad.near_points),
            gauss,
            quantum,
            cache: HashMap::default(),
            scratch: Vec::new(),
        }
    }

    /// $M^{r,s}_{ab} = \int_r\int_s N^r_a N^s_b/\rho$, from the cache when a pair of the same
    /// sizes and offset (or the same with the roles exchanged, transposed) was integrated.
    fn pair(&mut self, r: [f64; 4], s: [f64; 4]) -> [[f64; 4]; 4] {
        let (wr, hr, ws, hs) = (r[1] - r[0], r[3] - r[2], s[1] - s[0], s[3] - s[2]);
        let (ox, oy) = (s[0] - r[0], s[2] - r[2]);
        let q = |v: f64| (v / self.quantum).round() as i64;
        let key = [q(wr), q(hr), q(ws), q(hs), q(ox), q(oy)];
        let tkey = [key[2], key[3], key[0], key[1], -key[4], -key[5]];
        // the receiver (points) is the smaller cell, the source (closed form) the larger: the
        // closed-form potential of a small source loses digits to cancellation at distances of
        // many of its sizes (6e-12 for a 0.25 source over a 4 × 4 receiver)
        let order = |k: &[i64; 6]| (k[0].max(k[1]), k[0].saturating_mul(k[1]), *k);
        let transposed = order(&tkey) < order(&key);
        let k = if transposed { tkey } else { key };
        let m = match self.cache.get(&k) {
            Some(m) => *m,
            None => {
                let (recv, src, off) = if transposed {
                    ((ws, hs), (wr, hr), (-ox, -oy))
                } else {
                    ((wr, hr), (ws, hs), (ox, oy))
                };
                let (m, far) = self.integrate(recv, src, off);
                if !far || self.cache.len() < FAR_CACHE_CAP {
                    self.cache.insert(k, m);
                }
                m
            }
        };
        if transposed {
            std::array::from_fn(|a| std::array::from_fn(|b| m[b][a]))
        } else {
            m
        }
    }

    /// The pair of the receiver [0, w_r] × [0, h_r] and the source of size `src` at `off`, and
    /// whether it is a far-field pair.
    fn integrate(
        &mut self,
        (wr, hr): (f64, f64),
        (ws, hs): (f64, f64),
        (ox, oy): (f64, f64),
    ) -> ([[f64; 4]; 4], bool) {
        let h = wr.max(hr).max(ws).max(hs);
        let gx = (ox - wr).max(-ox - ws).max(0.0);
        let gy = (oy - hr).max(-oy - hs).max(0.0);
        let gap = gx.hypot(gy);
        let sigma = gap / h;
        if sigma >= self.quad.far_separation {
            let m = far_order(sigma, &self.quad);
            return (far_pair(&self.gauss[m], (wr, hr), (ws, hs), (ox, oy), &mut self.scratch), true);
        }
        let source = [ox, ox + ws, oy, oy + hs];
        let m = near_plain_order(gap / wr.max(hr));
        let rule = if m > 0 && m < self.quad.near_points { &self.gauss[m] } else { &self.graded };
        (near_pair(rule, (wr, hr), source), false)
    }
}

/// FxHash-style hasher for the integer pair keys (the default SipHash costs more than a
/// far-field pair of order 2).
#[derive(Default)]
struct KeyHasher(u64);

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            self.write_u64(u64::from_le_bytes(c.try_into().expect("8 bytes")));
        }
        for &b in chunks.remainder() {
            self.write_u64(b as u64);
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_i64(&mut self, v: i64) {
        self.write_u64(v as u64);
    }
    fn write_usize(&mut self, v: usize) {
        self.write_u64(v as u64);
    }
}

/// Near-field pair: graded rule on the receiver [0, w] × [0, h], closed-form potentials of the
/// source rectangle `s` (in the receiver's frame).
fn near_pair(g: &[(f64, f64)], (w, h): (f64, f64), s: [f64; 4]) -> [[f64; 4]; 4] {
    let mut m = [[0.0; 4]; 4];
    for &(t, wt) in g {
        for &(u, wu) in g {
            let n = corners(u, t);
            let wq = wu * wt * w * h;
            let p = bilinear_potentials(u * w, t * h, s);
            for a in 0..4 {
                let wa = wq * n[a];
                for b in 0..4 {
                    m[a][b] += wa * p[b];
                }
            }
        }
    }
    m
}

/// Far-field pair: the tensor Gauss rule `g` on both rectangles, receiver [0, wr] × [0, hr],
/// source offset by (ox, oy); `scratch` is reused between calls. (Loop order: the source points
/// outside, the receiver points inside with one accumulator per receiver point and corner —
/// independent lanes, which the compiler vectorises.)
fn far_pair(
    g: &[(f64, f64)],
    (wr, hr): (f64, f64),
    (ws, hs): (f64, f64),
    (ox, oy): (f64, f64),
    scratch: &mut Vec<f64>,
) -> [[f64; 4]; 4] {
    let np = g.len() * g.len();
    scratch.clear();
    scratch.resize(16 * np, 0.0);
    let (r, rest) = scratch.split_at_mut(6 * np);
    let (s, acc) = rest.split_at_mut(6 * np);
    // point sets: x, y, then weight × corner function b, each np long
    let fill = |v: &mut [f64], w: f64, h: f64, ox: f64, oy: f64| {
        let mut k = 0;
        for &(t, wt) in g {
            for &(u, wu) in g {
                let n = corners(u, t);
                let wq = wu * wt * w * h;
                v[k] = ox + u * w;
                v[np + k] = oy + t * h;
                for b in 0..4 {
                    v[(2 + b) * np + k] = wq * n[b];
                }
                k += 1;
            }
        }
    };
    fill(r, wr, hr, 0.0, 0.0);
    fill(s, ws, hs, ox, oy);
    let (rx, ry) = (&r[..np], &r[np..2 * np]);
    let (a0, rest) = acc.split_at_mut(np);
    let (a1, rest) = rest.split_at_mut(np);
    let (a2, a3) = rest.split_at_mut(np);
    for q in 0..np {
        let (qx, qy) = (s[q], s[np + q]);
        let w = [s[2 * np + q], s[3 * np + q], s[4 * np + q], s[5 * np + q]];
        for p in 0..np {
            let (dx, dy) = (qx - rx[p], qy - ry[p]);
            let k = 1.0 / (dx * dx + dy * dy).sqrt();
            a0[p] += w[0] * k;
            a1[p] += w[1] * k;
            a2[p] += w[2] * k;
            a3[p] += w[3] * k;
        }
    }
    let accs = [&*a0, &*a1, &*a2, &*a3];
    let mut m = [[0.0; 4]; 4];
    for a in 0..4 {
        let ra = &r[(2 + a) * np..(3 + a) * np];
        for b in 0..4 {
            m[a][b] = ra.iter().zip(accs[b]).map(|(x, y)| x * y).sum();
        }
    }
    m
}

/// Tributary weights $w_k = \int H_k\,dS$ of the unknowns over the active cells (a quarter of
/// each cell's area per corner): $\mathbf w^\top\mathbf r$ is the force carried by the cells.
pub fn tributary_weights_cells(cells: &[PressureCell], n: usize) -> Vec<f64> {
    let mut w = vec![0.0; n];
    for c in cells {
        let q = 0.25 * (c.rect[1] - c.rect[0]) * (c.rect[3] - c.rect[2]);
        for k in c.corners.iter().flatten() {
            w[*k] += q;
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Source/idea: the Bernstein-ellipse bound of the module docs. Goal: the adapted far rule
    /// $m(\sigma)$ keeps ≈ 1e-11 relative per pair for unequal rectangles (size ratios 1 … 8,
    /// elongated) from the threshold σ = 2 to σ = 3000, in four directions. Reference: 20-point
    /// Gauss on both (error ≈ ϱ(2)^{-39} ≈ 1e-35). Tolerance 2e-11 entrywise relative (the
    /// module's equal-cell rule measures 7e-12 at the threshold; measured value printed).
    #[test]
    fn far_rule_unequal_cells() {
        let quad = Quadrature::default();
        let g20: Vec<(f64, f64)> =
            gauss_legendre(20).into_iter().map(|(x, w)| (0.5 * (x + 1.0), 0.5 * w)).collect();
        let mut rules = PairRules::new(&[[0.0, 1.0, 0.0, 1.0]], &quad);
        let mut worst: f64 = 0.0;
        for (wr, hr, ws, hs) in [
            (1.0, 1.0, 1.0, 1.0),
            (1.0, 1.0, 2.0, 1.0),
            (1.0, 0.5, 4.0, 2.0),
            (8.0, 1.0, 1.0, 1.0),
            (1.0, 2.0, 0.25, 8.0),
        ] {
            let h = f64::max(f64::max(wr, hr), f64::max(ws, hs));
            for sigma in [2.0, 2.5, 3.0, 5.3, 5.5, 12.8, 13.0, 62.0, 63.0, 2400.0, 2600.0] {
                for dir in [(1.0, 0.0), (0.0, 1.0), (0.6, 0.8), (-1.0, 0.3)] {
                    let len = f64::hypot(dir.0, dir.1);
                    let d = sigma * h * 1.000_001;
                    // source placed so that the gap vector is d·dir/|dir|
                    let (gx, gy) = (d * dir.0 / len, d * dir.1 / len);
                    let ox = if gx >= 0.0 { wr + gx } else { gx - ws };
                    let oy = if gy >= 0.0 { hr + gy } else { gy - hs };
                    let s = [ox, ox + ws, oy, oy + hs];
                    let m = rules.pair([0.0, wr, 0.0, hr], s);
                    let reference = far_pair(&g20, (wr, hr), (ws, hs), (ox, oy), &mut Vec::new());
                    for a in 0..4 {
                        for b in 0..4 {
                            worst = worst.max((m[a][b] / reference[a][b] - 1.0).abs());
                        }
                    }
                }
            }
        }
        println!("adapted far rule, worst relative error: {worst:.1e}");
        assert!(worst < 2e-11, "{worst:e}");
    }

    /// Source/idea: the near-field rules (graded 48-point receiver rule for touching pairs,
    /// plain Gauss of order `near_plain_order` for separated ones) against the graded rule with
    /// 96 points. Goal: unequal touching and separated cells of tensor grids keep the module's
    /// near-field accuracy. Pairs: receivers [0,1]², [0,2]², [0,4]²; sources on tensor lines
    /// around them, size ratios 1/4 … 4, gaps 0 … 1.5 h. Tolerance 1e-12 relative per entry
    /// (measured printed), both orientations (the cache integrates each pair once, with the
    /// smaller cell as receiver, and transposes).
    #[test]
    fn near_rule_unequal_cells_converged() {
        let q = Quadrature::default();
        let mut a = PairRules::new(&[[0.0, 0.25, 0.0, 0.25]], &q);
        let g96 = graded_unit_rule(96);
        // reference: 96 graded points on the smaller cell, the larger in closed form
        let b = |r: [f64; 4], s: [f64; 4]| {
            let direct = |r: [f64; 4], s: [f64; 4]| {
                near_pair(
                    &g96,
                    (r[1] - r[0], r[3] - r[2]),
                    [s[0] - r[0], s[1] - r[0], s[2] - r[2], s[3] - r[2]],
                )
            };
            if (s[1] - s[0]).max(s[3] - s[2]) < (r[1] - r[0]).max(r[3] - r[2]) {
                let m = direct(s, r);
                std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
            } else {
                direct(r, s)
            }
        };
        let mut worst: f64 = 0.0;
        let cases: [([f64; 4], [f64; 4]); 14] = [
            ([0.0, 1.0, 0.0, 1.0], [1.0, 3.0, 0.0, 1.0]),
            ([0.0, 1.0, 0.0, 1.0], [1.0, 3.0, 1.0, 2.0]),
            ([0.0, 1.0, 0.0, 1.0], [-2.0, 0.0, 1.0, 2.0]),
            ([0.0, 1.0, 0.0, 1.0], [0.0, 1.0, 2.0, 6.0]),
            ([0.0, 1.0, 0.0, 1.0], [2.5, 3.5, -0.5, 0.0]),
            ([0.0, 1.0, 0.0, 1.0], [1.0, 3.0, 2.0, 6.0]),
            ([0.0, 1.0, 0.0, 1.0], [1.5, 2.0, 0.0, 1.0]),
            ([0.0, 1.0, 0.0, 1.0], [2.0, 3.0, 0.0, 1.0]),
            ([0.0, 2.0, 0.0, 2.0], [3.0, 3.5, 0.0, 2.0]),
            ([0.0, 2.0, 0.0, 2.0], [2.5, 3.0, 2.5, 3.0]),
            ([0.0, 4.0, 0.0, 4.0], [5.0, 6.0, 1.0, 2.0]),
            ([0.0, 4.0, 0.0, 4.0], [-1.25, -1.0, 4.0, 4.25]),
            ([0.0, 1.0, 0.0, 0.5], [0.0, 1.0, 0.75, 1.0]),
            ([0.0, 1.0, 0.0, 0.25], [2.0, 4.0, 0.0, 0.25]),
        ];
        for (r, s) in cases {
            let (ma, mb) = (a.pair(r, s), b(r, s));
            let (mc, md) = (a.pair(s, r), b(s, r));
            for i in 0..4 {
                for j in 0..4 {
                    worst =
                        worst.max((ma[i][j] / mb[i][j] - 1.0).abs()).max((mc[i][j] / md[i][j] - 1.0).abs());
                }
            }
        }
        println!("near rules, unequal cells, vs 96-point graded: {worst:.1e}");
        assert!(worst < 1e-12, "{worst:e}");
    }

    #[test]
    fn far_order_schedule() {
        let q = Quadrature::default();
        let m: Vec<usize> = [2.0, 3.0, 3.1, 5.3, 5.5, 12.8, 13.0, 62.0, 63.0, 2400.0, 2600.0]
            .iter()
            .map(|&s| far_order(s, &q))
            .collect();
        assert_eq!(m, vec![6, 6, 6, 6, 5, 5, 4, 4, 3, 3, 2]);
    }
}
