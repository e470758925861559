//! Sparse symmetric factorizations that fit the plate matrices: $LDL^\top$ of a symmetric
//! quasi-definite matrix (and $LL^\top$, its special case), with a fill-reducing symmetric
//! ordering, the symbolic analysis computed once per sparsity pattern and reused by every
//! numeric refactorization.
//!
//! **Why $LDL^\top$ without pivoting is safe here.** The saddle-point matrix of eqs. (23)–(24)
//! on a contact set, with the rigid modes split off ([`crate::formulation::rigid_split`]),
//!
//! $$ S_0 = \begin{bmatrix} K_{\rm pin} & A_C^\top\\ A_C & -T_{CC}\end{bmatrix},\qquad
//!    K_{\rm pin}\succ 0,\ T_{CC}\succ 0, $$
//!
//! is *quasi-definite*. Vanderbei (1995, "Symmetric quasidefinite matrices", SIAM J. Optim.
//! 5(1), 100–113) shows that every symmetric permutation $\Pi S_0\Pi^\top$ of such a matrix has
//! an $LDL^\top$ factorization with $D$ diagonal ($n_u$ positive and $n_c$ negative entries), so
//! the ordering can be chosen for fill alone (AMD) and no pivoting is needed. (faer's
//! general sparse LU with COLAMD, used before, ignored the symmetry: twice the factor, an
//! unsymmetric ordering, and partial pivoting that a quasi-definite matrix does not need.)
//!
//! The matrix is equilibrated first, $\hat S = D S D$ with $D_{ii} = |S_{ii}|^{-1/2}$, so that
//! the factorization does not depend on the user's units.
//!
//! **Ordering.** The engine's saddle matrices are ordered by nested dissection of the plate mesh
//! ([`nested_dissection`], George 1973), each contact row right after its node's DOFs
//! ([`Ldlt::with_anchors`]); AMD remains for matrices without a mesh. The dissection needs only
//! the mesh — its node graph, the quotient of K's graph by the nodes —, so the assembly computes
//! it once per system on a thread of its own that starts before K is assembled ([`plate_order`],
//! [`crate::assembly::System::plate_order`]), and every factorization of that system reads it
//! ([`LeadOrder::Given`]). At ex33 100² it takes 25–35 ms on the node graph (75–100 ms on K's
//! DOF graph, which the factorization waited for) and gives the same factor: 20.2 M entries,
//! 6.44 Gflop.
//!
//! **Two cores.** A matrix of at least [`halves::MIN_ROWS`] rows whose ordering carries its
//! first cut ([`LeadOrdering::halves`]) is factorized as the cut's two halves, one per core,
//! and the dense Schur complement of the separator ([`halves`]): at ex33 100² the bilateral
//! numeric factorization 0.34 → 0.17–0.20 s wall, the same answer to round-off.
//!
//! **Parts, not copies.** A matrix can be given in parts ([`Stacked`]: the saddle matrix reads K,
//! stored by its lower triangle in compressed columns ([`SymLower`]), in place, never copied),
//! compressed once into its lower triangle by merging K's sorted columns with the other parts'
//! entries. [`Pattern`] is the
//! symbolic analysis (ordering, elimination tree, supernodes), with the factor's size and
//! operation count. The sparse active-set solver ([`crate::formulation::active_set`]) does not
//! refactorize per contact set: it borders one factorization with the nodes that changed
//! ([`crate::formulation::rigid_split`]).
//!
//! A zero pivot is a typed error ([`crate::Error::Numerical`]) naming the matrix; a wrong-signed
//! pivot cannot be detected cheaply here, which is why every solve is followed by iterative
//! refinement and the certificate ([`crate::certificate`]) checks the result.

use crate::sparse::{SymLower, Triplets};
use crate::Error;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, SymbolicCholesky, SymmetricOrdering,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat, SymbolicSparseColMatRef};
use faer::{Conj, Mat, Par, Side};
use std::sync::Arc;

pub mod halves;
pub mod nested_dissection;

/// How the leading (plate) rows of a saddle matrix are ordered and where its trailing
/// (contact) rows go: [`Ldlt::with_anchors`].
#[derive(Debug, Clone, Copy)]
pub struct Anchors<'a> {
    /// number of leading rows (the plate's DOFs)
    pub n_lead: usize,
    /// for each trailing row, the leading rows of its node
    pub rows: &'a [Vec<usize>],
    /// the ordering of the leading rows
    pub order: LeadOrder<'a>,
}

/// The fill-reducing ordering of a saddle matrix's leading (plate) block.
#[derive(Debug, Clone, Copy)]
pub enum LeadOrder<'a> {
    /// an ordering computed before: [`plate_order`], which the assembly runs on the mesh in
    /// the background ([`crate::assembly::System::plate_order`])
    Given(&'a LeadOrdering),
    /// AMD on the compressed leading block
    Amd,
}

/// The nested-dissection ordering of a plate mesh's free DOFs ([`nested_dissection::mesh_order`]),
/// (forward, inverse): the ordering of every saddle matrix whose leading block is the mesh's K,
/// computed once per system from the mesh alone ([`crate::assembly::System::plate_order`]; the
/// pins of a free plate, left out of the saddle matrix, keep their place here: a permutation
/// either way, and any symmetric permutation of a quasi-definite matrix factorizes).
pub fn plate_order(mesh: &nested_dissection::Mesh) -> LeadOrdering {
    let (fwd, halves) = nested_dissection::mesh_order(mesh);
    let inv = inverse(&fwd);
    LeadOrdering { fwd, inv, halves }
}

/// A fill-reducing ordering of a saddle matrix's leading (plate) block.
#[derive(Debug, Clone)]
pub struct LeadOrdering {
    /// position → row
    pub fwd: Vec<usize>,
    /// row → position
    pub inv: Vec<usize>,
    /// the rows of the two halves of the dissection's first cut, in this order: positions
    /// `[0, h₀)`, `[h₀, h₀ + h₁)`, then the separator's ([`halves`])
    pub halves: Option<[usize; 2]>,
}

/// The symbolic analysis of one sparsity pattern (lower triangle): ordering, elimination tree,
/// supernodes.
#[derive(Debug, Clone)]
pub struct Pattern {
    symbolic: Arc<SymbolicCholesky<usize>>,
}

impl Pattern {
    /// Order of the matrix.
    pub fn n(&self) -> usize {
        self.symbolic.nrows()
    }
    /// Entries of the factor L (its fill), a measure of the factorization's memory.
    pub fn factor_entries(&self) -> usize {
        self.symbolic.len_val()
    }
    /// Floating-point operations of one numeric factorization, $\sum_j c_j^2$ over the factor's
    /// column counts $c_j$ (diagonal included; the supernodal structure's, relaxed zeros
    /// counted), a machine-independent measure of its cost.
    pub fn factor_flops(&self) -> f64 {
        flops_of(&self.symbolic)
    }
}

/// [`Pattern::factor_flops`] of a symbolic analysis.
fn flops_of(symbolic: &SymbolicCholesky<usize>) -> f64 {
    use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
    match symbolic.raw() {
        SymbolicCholeskyRaw::Supernodal(s) => {
            let (begin, end, rp) = (s.supernode_begin(), s.supernode_end(), s.col_ptr_for_row_idx());
            (0..s.n_supernodes())
                .map(|k| {
                    let width = end[k] - begin[k];
                    let below = (rp[k + 1] - rp[k]) as f64;
                    (0..width).map(|c| ((width - c) as f64 + below).powi(2)).sum::<f64>()
                })
                .sum()
        }
        SymbolicCholeskyRaw::Simplicial(s) => {
            let cp = s.col_ptr();
            (0..s.nrows()).map(|j| ((cp[j + 1] - cp[j]) as f64 + 1.0).powi(2)).sum()
        }
    }
}

/// A numeric $LDL^\top$ factorization of an equilibrated symmetric quasi-definite matrix.
pub struct Ldlt {
    body: Body,
    /// the equilibration D
    d: Vec<f64>,
}

/// One factor of the whole matrix, or its two halves on two cores ([`halves`]).
enum Body {
    Whole { pattern: Pattern, values: Vec<f64> },
    Halves(Box<halves::Halves>),
}

/// A square matrix given in parts, read as one sequence of entries (duplicates summed): a
/// leading symmetric block by its lower triangle (the system's K, [`SymLower`]) without the
/// rows and columns flagged in `skip`, then triplet lists — the saddle matrix as K without its
/// pins, the pins' unit diagonal and the contact rows, without a copy of K.
#[derive(Debug, Clone, Copy)]
pub struct Stacked<'a> {
    /// order
    pub n: usize,
    /// the leading block (its lower triangle), or none
    pub lead: Option<&'a SymLower>,
    /// rows (and columns) of `lead` left out (indices beyond its length are kept)
    pub skip: &'a [bool],
    /// further entries, in order (both triangles or the lower one: only `i ≥ j` is read)
    pub parts: &'a [&'a [(usize, usize, f64)]],
}

impl Stacked<'_> {
    fn kept(&self, k: usize) -> bool {
        k >= self.skip.len() || !self.skip[k]
    }

    /// Calls `f(i, j, v)` for every entry of the parts with $i \ge j$, in their order.
    #[inline(always)]
    fn for_each_part(self, mut f: impl FnMut(usize, usize, f64)) {
        for part in self.parts {
            for &(i, j, v) in *part {
                if i >= j {
                    f(i, j, v);
                }
            }
        }
    }
}

/// $D_{ii} = |S_{ii}|^{-1/2}$ (1 for a zero or non-finite diagonal).
fn equilibration_of(diag: &[f64]) -> Vec<f64> {
    diag.iter().map(|&v| if v.abs() > 0.0 && v.is_finite() { 1.0 / v.abs().sqrt() } else { 1.0 }).collect()
}

/// The lower triangle of $DAD$ in compressed columns, with $D$ the equilibration: (structure,
/// values, D). The lead's columns are sorted and unique already and are read in place; the
/// parts' entries are counting-sorted by column into (row, value) pairs, each column's few sorted
/// by row (faer's own unstable sort, as `try_new_from_triplets` does) and merged into the lead's
/// column, duplicates summed in that order and explicit zeros kept. The only transient is the
/// parts' pairs, 16 bytes per entry (the contact rows: at ex33 100² 0.5 M against K's 2.3 M).
fn compress_lower(a: Stacked<'_>) -> (SymbolicSparseColMat<usize>, Vec<f64>, Vec<f64>) {
    let n = a.n;
    let lead = a.lead;
    let n_lead = lead.map_or(0, |k| k.nrows);
    let mut diag = vec![0.0; n];
    let mut start = vec![0usize; n + 1];
    if let Some(k) = lead {
        for j in (0..n_lead).filter(|&j| a.kept(j)) {
            // rows ascending from j: the diagonal, if stored, comes first
            let p = k.col_ptr[j];
            if p < k.col_ptr[j + 1] && k.row_idx[p] == j {
                diag[j] += k.values[p];
            }
        }
    }
    a.for_each_part(|i, j, v| {
        if i == j {
            diag[i] += v;
        }
        start[j + 1] += 1;
    });
    for j in 0..n {
        start[j + 1] += start[j];
    }
    let d = equilibration_of(&diag);
    drop(diag);
    let mut pairs = vec![(0usize, 0.0f64); start[n]];
    let mut next = start.clone();
    a.for_each_part(|i, j, v| {
        pairs[next[j]] = (i, v);
        next[j] += 1;
    });
    drop(next);
    let capacity = lead.map_or(0, |k| k.nnz()) + start[n];
    let mut col_ptr = Vec::with_capacity(n + 1);
    // at most one entry per lead entry and pair: reserved (address space only), never regrown
    let mut row_idx = Vec::with_capacity(capacity);
    let mut values: Vec<f64> = Vec::with_capacity(capacity);
    col_ptr.push(0);
    let empty: (&[usize], &[f64]) = (&[], &[]);
    for j in 0..n {
        let (lr, lv) = match lead {
            Some(k) if j < n_lead && a.kept(j) => {
                let (p, q) = (k.col_ptr[j], k.col_ptr[j + 1]);
                (&k.row_idx[p..q], &k.values[p..q])
            }
            _ => empty,
        };
        let col = &mut pairs[start[j]..start[j + 1]];
        col.sort_unstable_by_key(|&(i, _)| i);
        let dj = d[j];
        let mut last = usize::MAX;
        let mut push = |i: usize, v: f64| {
            if i != last {
                row_idx.push(i);
                values.push(0.0);
                last = i;
            }
            *values.last_mut().expect("pushed above") += d[i] * v * dj;
        };
        // merge the lead's sorted column (its left-out rows skipped) with the sorted pairs
        let mut extra = col.iter().peekable();
        for (&i, &v) in lr.iter().zip(lv) {
            if !a.kept(i) {
                continue;
            }
            while let Some(&&(r, w)) = extra.peek() {
                if r >= i {
                    break;
                }
                push(r, w);
                extra.next();
            }
            push(i, v);
        }
        extra.for_each(|&(r, w)| push(r, w));
        col_ptr.push(row_idx.len());
    }
    let lower = SymbolicSparseColMat::new_checked(n, n, col_ptr, None, row_idx);
    (lower, values, d)
}

fn stacked<'a>(a: &'a Triplets, parts: &'a [&'a [(usize, usize, f64)]; 1]) -> Stacked<'a> {
    debug_assert_eq!(a.nrows, a.ncols);
    Stacked { n: a.nrows, lead: None, skip: &[], parts }
}

impl Ldlt {
    /// Symbolic analysis (AMD ordering) and numeric factorization of a symmetric quasi-definite
    /// (or positive definite) matrix given by its triplets (both triangles or the lower one:
    /// only the lower triangle is read).
    pub fn new(a: &Triplets, what: &str) -> Result<Self, Error> {
        Self::ordered(stacked(a, &[&a.entries]), None, what)
    }

    /// [`Ldlt::new`] for a saddle matrix whose trailing rows $n_\ell + k$ (the contact
    /// pressures) each belong to a group of leading rows `anchors[k]` (the DOFs of the contact
    /// node): AMD orders the leading $n_\ell \times n_\ell$ block (the plate), and each trailing
    /// row is placed right after the last of its anchors. A contact row couples exactly the
    /// DOFs its node couples in K (the elements around the node), so this is an ordering of
    /// the plate's graph with each pressure merged into its node; AMD on the whole saddle
    /// matrix, misled by the denser contact rows, gave 3.3× the fill of K's factor on ex33
    /// (57 × 57: 14.5 M against 4.4 M entries).
    ///
    /// With the mesh's ordering ([`Anchors::order`], [`LeadOrder::Given`]: [`plate_order`]) the
    /// plate block is ordered by nested dissection instead of AMD, as the engine does: on ex33's Q8
    /// saddle matrix the factor has 12.1 M entries against AMD's 12.8 M at 80 × 80, and 20.2 M
    /// against 77.2 M at 100 × 100 (numeric factorization 6× faster there; benches/README.md).
    pub fn with_anchors(a: &Triplets, anchors: Anchors<'_>, what: &str) -> Result<Self, Error> {
        Self::ordered(stacked(a, &[&a.entries]), Some(anchors), what)
    }

    /// [`Ldlt::with_anchors`] of a matrix given in parts.
    pub fn with_anchors_stacked(a: Stacked<'_>, anchors: Anchors<'_>, what: &str) -> Result<Self, Error> {
        Self::ordered(a, Some(anchors), what)
    }

    fn ordered(a: Stacked<'_>, anchors: Option<Anchors<'_>>, what: &str) -> Result<Self, Error> {
        let fail = |e: faer::sparse::FaerError| {
            Error::Numerical(format!("{what}: symbolic factorization failed: {e:?}"))
        };
        let (mut lower, mut values, d, perm, halves) = match anchors {
            Some(anchors) => {
                let (lower, values, d, lead) =
                    compress_and_order_lead(a, anchors.n_lead, anchors.order, what)?;
                let perm = place_trailing(&lead, anchors, a.n);
                (lower, values, d, Some(perm), lead.halves)
            }
            None => {
                let (lower, values, d) = compress_lower(a);
                (lower, values, d, None, None)
            }
        };
        // a large matrix cut in two by its ordering: the halves on two cores ([`halves`])
        if let (Some((fwd, inv)), Some(h), true) =
            (&perm, halves, a.n >= halves::MIN_ROWS && halves::enabled())
        {
            let n_lead = anchors.map_or(0, |an| an.n_lead);
            match halves::Halves::split(lower, values, fwd, inv, n_lead, h, what) {
                halves::Outcome::Split(split) => return Ok(Self { body: Body::Halves(split), d }),
                halves::Outcome::Whole(l, v) => (lower, values) = (l, v),
                // a half that failed (a pivot of its separator block, which the whole
                // elimination meets later and differently) leaves the matrix to the whole
                // factorization, which reports its own error if it fails too
                halves::Outcome::Failed => (lower, values, _) = compress_lower(a),
            }
        }
        let ordering = match &perm {
            Some((fwd, inv)) => SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(fwd, inv, a.n)),
            None => SymmetricOrdering::Amd,
        };
        let symbolic = factorize_symbolic_cholesky(
            lower.as_ref(),
            Side::Lower,
            ordering,
            CholeskySymbolicParams::default(),
        )
        .map_err(fail)?;
        let pattern = Pattern { symbolic: Arc::new(symbolic) };
        let m = SparseColMatRef::new(lower.as_ref(), &values);
        Self::numeric(pattern, m, d, what)
    }

    fn numeric(
        pattern: Pattern,
        m: SparseColMatRef<'_, usize, f64>,
        d: Vec<f64>,
        what: &str,
    ) -> Result<Self, Error> {
        let values = numeric_values(&pattern.symbolic, m, true, what)?;
        Ok(Self { body: Body::Whole { pattern, values }, d })
    }

    /// Order of the matrix.
    pub fn n(&self) -> usize {
        self.d.len()
    }

    /// Entries of the factor (its fill; for the halves, theirs and the separator's dense
    /// factor), a measure of its memory.
    pub fn factor_entries(&self) -> usize {
        match &self.body {
            Body::Whole { pattern, .. } => pattern.factor_entries(),
            Body::Halves(h) => h.factor_entries(),
        }
    }

    /// Floating-point operations of the numeric factorization ([`Pattern::factor_flops`]).
    pub fn factor_flops(&self) -> f64 {
        match &self.body {
            Body::Whole { pattern, .. } => pattern.factor_flops(),
            Body::Halves(h) => h.factor_flops(),
        }
    }

    /// Solve for several right-hand sides (columns of `b`), in place.
    pub fn solve_mat(&self, b: &mut Mat<f64>) {
        for j in 0..b.ncols() {
            for i in 0..b.nrows() {
                b[(i, j)] *= self.d[i];
            }
        }
        match &self.body {
            Body::Whole { pattern, values } => {
                let sym = &pattern.symbolic;
                let par = Par::Seq;
                let req = sym.solve_in_place_scratch::<f64>(b.ncols(), par);
                let mut buf = MemBuffer::new(req);
                faer::sparse::linalg::cholesky::LdltRef::new(sym, values).solve_in_place_with_conj(
                    Conj::No,
                    b.as_mut(),
                    par,
                    MemStack::new(&mut buf),
                );
            }
            Body::Halves(h) => h.solve_in_place(b),
        }
        for j in 0..b.ncols() {
            for i in 0..b.nrows() {
                b[(i, j)] *= self.d[i];
            }
        }
    }
}

/// The numeric $LDL^\top$ factor's values of `m` under its symbolic analysis (the pages faulted
/// in on a second thread meanwhile with `prefault`, [`crate::prefault`]); a zero or non-finite
/// pivot is a typed error naming `what`.
fn numeric_values(
    sym: &SymbolicCholesky<usize>,
    m: SparseColMatRef<'_, usize, f64>,
    prefault: bool,
    what: &str,
) -> Result<Vec<f64>, Error> {
    let mut values = vec![0.0; sym.len_val()];
    let par = Par::Seq;
    let req = sym.factorize_numeric_ldlt_scratch::<f64>(par, Default::default());
    let mut buf = MemBuffer::try_new(req)
        .map_err(|_| Error::Resource(format!("{what}: out of memory for the factorization workspace")))?;
    let mut factor = |values: &mut [f64]| {
        sym.factorize_numeric_ldlt(
            values,
            m,
            Side::Lower,
            LdltRegularization::default(),
            par,
            MemStack::new(&mut buf),
            Default::default(),
        )
        .map(|_| ())
    };
    let done =
        if prefault { crate::prefault::with_prefault(&mut values, factor) } else { factor(&mut values) };
    done.map_err(|e| Error::Numerical(format!("{what} is singular (LDLᵀ met a zero pivot: {e:?})")))?;
    if !pivots_finite(sym, &values) {
        return Err(Error::Numerical(format!("{what}: LDLᵀ produced non-finite values (singular matrix)")));
    }
    Ok(values)
}

/// Are the pivots $D_{ii}$ of an $LDL^\top$ factor all finite? Then so is every entry of $L$:
/// each $L_{ij}$ ($i > j$) enters $D_i = S_{ii} - \sum_j L_{ij}^2 D_j - \dots$, and no IEEE
/// operation turns an infinite or NaN term of that sum finite (an infinite $D_j$ makes the
/// entries below it zero, but is itself a pivot). So only the diagonal is read — n entries
/// instead of the factor's (154 MiB at ex33 100², a pass over memory per factorization). A
/// simplicial factor (small matrices) is scanned whole.
fn pivots_finite(sym: &SymbolicCholesky<usize>, values: &[f64]) -> bool {
    use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
    match sym.raw() {
        SymbolicCholeskyRaw::Supernodal(s) => {
            let (begin, end) = (s.supernode_begin(), s.supernode_end());
            let (rp, vp) = (s.col_ptr_for_row_idx(), s.col_ptr_for_val());
            (0..s.n_supernodes()).all(|k| {
                let width = end[k] - begin[k];
                let rows = width + (rp[k + 1] - rp[k]);
                (0..width).all(|c| values[vp[k] + c * rows + c].is_finite())
            })
        }
        SymbolicCholeskyRaw::Simplicial(_) => values.iter().all(|v| v.is_finite()),
    }
}

/// The inverse of a permutation given as position → row.
fn inverse(fwd: &[usize]) -> Vec<usize> {
    let mut inv = vec![0usize; fwd.len()];
    fwd.iter().enumerate().for_each(|(p, &r)| inv[r] = p);
    inv
}

/// `a` compressed ([`compress_lower`]) and its leading $n_\ell\times n_\ell$ block's ordering
/// for fill, (forward, inverse): the one given, or AMD on the compressed block.
#[allow(clippy::type_complexity)]
fn compress_and_order_lead(
    a: Stacked<'_>,
    n_lead: usize,
    order: LeadOrder<'_>,
    what: &str,
) -> Result<(SymbolicSparseColMat<usize>, Vec<f64>, Vec<f64>, LeadOrdering), Error> {
    match order {
        LeadOrder::Given(lead) => {
            if lead.fwd.len() != n_lead || lead.inv.len() != n_lead {
                return Err(Error::Numerical(format!(
                    "{what}: the given ordering has {} rows, the leading block {n_lead}",
                    lead.fwd.len()
                )));
            }
            let (lower, values, d) = compress_lower(a);
            Ok((lower, values, d, lead.clone()))
        }
        LeadOrder::Amd => {
            let (lower, values, d) = compress_lower(a);
            let (fwd, inv) = amd_lead(lower.as_ref(), n_lead)
                .map_err(|e| Error::Numerical(format!("{what}: symbolic factorization failed: {e:?}")))?;
            Ok((lower, values, d, LeadOrdering { fwd, inv, halves: None }))
        }
    }
}

/// The whole permutation from the leading block's (forward, inverse): each trailing row right
/// after the latest of its anchors ([`Ldlt::with_anchors`]).
fn place_trailing(lead: &LeadOrdering, anchors: Anchors<'_>, n: usize) -> (Vec<usize>, Vec<usize>) {
    let n_lead = anchors.n_lead;
    let (fwd, inv) = (&lead.fwd, &lead.inv);
    // trailing row k goes right after the latest position of its anchors (first, if none)
    let mut after: Vec<Vec<usize>> = vec![Vec::new(); n_lead + 1];
    for (k, group) in anchors.rows.iter().enumerate() {
        let slot = group.iter().map(|&r| inv[r] + 1).max().unwrap_or(0);
        after[slot].push(n_lead + k);
    }
    let mut order = Vec::with_capacity(n);
    order.extend(after[0].iter().copied());
    for pos in 0..n_lead {
        order.push(fwd[pos]);
        order.extend(after[pos + 1].iter().copied());
    }
    // rows beyond the anchored ones (none in the engine's matrices) go last
    let mut placed = vec![false; n];
    order.iter().for_each(|&r| placed[r] = true);
    order.extend((0..n).filter(|&r| !placed[r]));
    let inv = inverse(&order);
    (order, inv)
}

/// The Schur complement of the leading block of a symmetric quasi-definite matrix,
///
/// $$ S = \begin{bmatrix} S_{\ell\ell} & S_{t\ell}^\top\\ S_{t\ell} & S_{tt}\end{bmatrix},
///    \qquad \Sigma = S_{tt} - S_{t\ell}\,S_{\ell\ell}^{-1}S_{t\ell}^\top
///    \quad (S_{\ell\ell}\succ 0,\ \Sigma\prec 0), $$
///
/// as a dense $n_t\times n_t$ matrix (both triangles), by one sparse $LDL^\top$ of the
/// equilibrated $S$ with the leading rows ordered for fill (the mesh's nested dissection, else
/// AMD) and the trailing rows last. Eliminating the leading rows leaves $\hat\Sigma =
/// D_t\Sigma D_t$ in the trailing front, which the supernodal factorization forms with dense
/// updates (each leading supernode contributes the outer product of its trailing rows) and
/// then factors, $\hat\Sigma = L_{tt}D_{tt}L_{tt}^\top$; $\Sigma$ is read back as
/// $-D_t^{-1}WW^\top D_t^{-1}$, $W = L_{tt}|D_{tt}|^{1/2}$ ($n_t^3/3$ multiply–adds, a lower
/// triangular product). This is the condensation $A K^{-1}A^\top$ of formulation 2 without
/// $n_t$ solves against dense right-hand sides: on ex32-point-g300 at 96 × 96 (quarter, 2401
/// contact nodes) it replaced 2401 forward and back substitutions that took 1.4 s.
///
/// A trailing pivot that is not negative (the trailing block is not negative definite: the
/// matrix is not quasi-definite) is a typed error naming `what`.
pub fn schur_complement(
    a: Stacked<'_>,
    n_lead: usize,
    order: LeadOrder<'_>,
    what: &str,
) -> Result<Mat<f64>, Error> {
    use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
    use faer::sparse::linalg::SupernodalThreshold;
    let n = a.n;
    let nt = n - n_lead;
    let (lower, values, d, LeadOrdering { mut fwd, .. }) = compress_and_order_lead(a, n_lead, order, what)?;
    let fail = |e: faer::sparse::FaerError| {
        Error::Numerical(format!("{what}: symbolic factorization failed: {e:?}"))
    };
    fwd.extend(n_lead..n);
    let inv = inverse(&fwd);
    let params = CholeskySymbolicParams {
        supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
        ..Default::default()
    };
    let symbolic = factorize_symbolic_cholesky(
        lower.as_ref(),
        Side::Lower,
        SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(&fwd, &inv, n)),
        params,
    )
    .map_err(fail)?;
    let f_values = numeric_values(&symbolic, SparseColMatRef::new(lower.as_ref(), &values), true, what)?;
    drop(values);
    // W = L_tt |D_tt|^{1/2}: the trailing columns of every supernode (the trailing rows are the
    // last n_t positions of the ordering, in their own order)
    let SymbolicCholeskyRaw::Supernodal(sym) = symbolic.raw() else {
        return Err(Error::Numerical(format!("{what}: the factorization is not supernodal")));
    };
    let (begin, end) = (sym.supernode_begin(), sym.supernode_end());
    let (rp, vp, ri) = (sym.col_ptr_for_row_idx(), sym.col_ptr_for_val(), sym.row_idx());
    let mut w = Mat::<f64>::zeros(nt, nt);
    for s in 0..sym.n_supernodes() {
        let (b, e) = (begin[s], end[s]);
        if e <= n_lead {
            continue;
        }
        let pattern = &ri[rp[s]..rp[s + 1]];
        let rows = e - b + pattern.len();
        let ls = &f_values[vp[s]..vp[s + 1]];
        for j in b.max(n_lead)..e {
            let col = &ls[(j - b) * rows..(j - b + 1) * rows];
            let dj = col[j - b];
            if dj >= 0.0 || !dj.is_finite() {
                return Err(Error::Numerical(format!(
                    "{what}: the Schur complement of the leading block is not negative definite \
                     (trailing pivot {} of {nt} is {dj:e}): the matrix is not quasi-definite",
                    j - n_lead + 1
                )));
            }
            let sd = (-dj).sqrt();
            let c = j - n_lead;
            w[(c, c)] = sd;
            for i in j + 1..e {
                w[(i - n_lead, c)] = col[i - b] * sd;
            }
            for (k, &i) in pattern.iter().enumerate() {
                w[(i - n_lead, c)] = col[e - b + k] * sd;
            }
        }
    }
    drop(f_values);
    let mut sigma = Mat::<f64>::zeros(nt, nt);
    faer::linalg::matmul::triangular::matmul(
        sigma.as_mut(),
        faer::linalg::matmul::triangular::BlockStructure::TriangularLower,
        faer::Accum::Replace,
        w.as_ref(),
        faer::linalg::matmul::triangular::BlockStructure::TriangularLower,
        w.transpose(),
        faer::linalg::matmul::triangular::BlockStructure::TriangularUpper,
        -1.0,
        Par::Seq,
    );
    drop(w);
    // Σ = D_t⁻¹ Σ̂ D_t⁻¹, both triangles
    let dt = &d[n_lead..];
    for j in 0..nt {
        for i in j..nt {
            let v = sigma[(i, j)] / (dt[i] * dt[j]);
            sigma[(i, j)] = v;
            sigma[(j, i)] = v;
        }
    }
    Ok(sigma)
}

/// AMD on the leading block's pattern (lower triangle with its diagonal; AMD orders A + Aᵀ):
/// (forward, inverse).
fn amd_lead(
    lower: SymbolicSparseColMatRef<'_, usize>,
    n_lead: usize,
) -> Result<(Vec<usize>, Vec<usize>), faer::sparse::FaerError> {
    let (cp, ri) = (lower.col_ptr(), lower.row_idx());
    let mut col_ptr = Vec::with_capacity(n_lead + 1);
    let mut row_idx = Vec::new();
    col_ptr.push(0);
    for j in 0..n_lead {
        let col = &ri[cp[j]..cp[j + 1]];
        row_idx.extend_from_slice(&col[..col.partition_point(|&i| i < n_lead)]);
        col_ptr.push(row_idx.len());
    }
    let nnz = row_idx.len();
    let lead = SymbolicSparseColMat::new_checked(n_lead, n_lead, col_ptr, None, row_idx);
    let (mut fwd, mut inv) = (vec![0usize; n_lead], vec![0usize; n_lead]);
    let req = faer::sparse::linalg::amd::order_maybe_unsorted_scratch::<usize>(n_lead, nnz);
    let mut buf = MemBuffer::try_new(req).map_err(|_| faer::sparse::FaerError::OutOfMemory)?;
    faer::sparse::linalg::amd::order_maybe_unsorted(
        &mut fwd,
        &mut inv,
        lead.as_ref(),
        Default::default(),
        MemStack::new(&mut buf),
    )?;
    Ok((fwd, inv))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2 × 2 quasi-definite matrix [[4, 1], [1, −2]] and its inverse applied to e₁, e₂
    /// (exact values: det = −9); tolerance 1e-15, a few ε of entries of order 1.
    #[test]
    fn quasi_definite_solve() {
        let mut a = Triplets::new(2, 2);
        a.entries = vec![(0, 0, 4.0), (1, 0, 1.0), (0, 1, 1.0), (1, 1, -2.0)];
        let f = Ldlt::new(&a, "test").unwrap();
        let mut b = Mat::from_fn(2, 2, |i, j| if i == j { 1.0 } else { 0.0 });
        f.solve_mat(&mut b);
        let inv = [[2.0 / 9.0, 1.0 / 9.0], [1.0 / 9.0, -4.0 / 9.0]];
        for i in 0..2 {
            for j in 0..2 {
                assert!((b[(i, j)] - inv[i][j]).abs() < 1e-15, "{i} {j}: {}", b[(i, j)]);
            }
        }
    }

    /// A singular matrix is a typed error, not a panic or a silent answer.
    #[test]
    fn zero_pivot_is_an_error() {
        let mut a = Triplets::new(2, 2);
        a.entries = vec![(0, 0, 1.0), (1, 0, 1.0), (0, 1, 1.0), (1, 1, 1.0)];
        assert!(Ldlt::new(&a, "singular").is_err());
    }

    /// The Schur complement of [[4, 1, 2], [1, 2, 0], [2, 0, −1]] onto its last row: −1 − bᵀ
    /// S_ℓℓ⁻¹ b with b = (2, 0), S_ℓℓ⁻¹ = [[2, −1], [−1, 4]] / 7, so −1 − 8/7 = −15/7 (exact);
    /// tolerance 4ε of the entries. A trailing block that is not negative definite is an error.
    #[test]
    fn schur_complement_of_a_quasi_definite_matrix() {
        let mut a = Triplets::new(3, 3);
        for &(i, j, v) in &[(0, 0, 4.0), (1, 0, 1.0), (1, 1, 2.0), (2, 0, 2.0), (2, 2, -1.0)] {
            a.push(i, j, v);
        }
        let parts = [&a.entries[..]];
        let s = schur_complement(stacked(&a, &parts), 2, LeadOrder::Amd, "test").unwrap();
        assert!((s[(0, 0)] + 15.0 / 7.0).abs() < 4.0 * f64::EPSILON * 15.0 / 7.0, "{}", s[(0, 0)]);
        a.entries[4].2 = 3.0;
        let parts = [&a.entries[..]];
        assert!(schur_complement(stacked(&a, &parts), 2, LeadOrder::Amd, "test").is_err());
    }
}
