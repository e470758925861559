//! The rows of the transformed tableau $W = B^{-1}B_0$ that the lexicographic rule reads after a
//! start block, updated lazily: a pivot records its row operation and a row replays the ones it
//! missed when it is read (bit for bit the eager values).

/// The rows of the transformed tableau $W = B^{-1}B_0$, updated lazily.
///
/// A pivot on row $r$ with entering column $c$ changes every row of $W$ by the same row
/// operation as $B^{-1}$: $W_r \leftarrow W_r / c_r$, $W_i \leftarrow W_i - c_i W_r'$. Only the
/// lexicographic rule reads $W$, and only the rows of the few candidates of a tied ratio test,
/// so each pivot applies its operation to the pivot row alone and records it ($c$ and the new
/// pivot row $W_r'$); any other row replays the operations it missed, in order, when it is
/// read. A row so replayed has exactly the values (bit for bit) it would have had with every
/// operation applied at once — the same operations on the same numbers in the same order —
/// so the pivot path is unchanged, and a pivot costs one pass over $B^{-1}$ instead of two.
/// The record is bounded by the size of $W$ itself (`n / 2` operations of `2n` numbers); when
/// full, every row is brought up to date and the record emptied. A row never read is not
/// stored (it is still $e_i$): Table 1's 75 pivots read a few dozen of W's 632 rows.
pub(super) struct LexRows {
    n: usize,
    /// the rows of W; row i holds the operations before `version[i]`; an empty row is still
    /// `e_i` with no operation applied (only while `base == 0`)
    pub(super) rows: Vec<Vec<f64>>,
    version: Vec<usize>,
    /// the operations `base..base + ops.len()`
    ops: Vec<RowOp>,
    base: usize,
}

/// One pivot's row operation on W: the pivot row's index, the entering column, the new pivot row.
struct RowOp {
    r: usize,
    c: Vec<f64>,
    prow: Vec<f64>,
}

impl LexRows {
    pub(super) fn identity(n: usize) -> LexRows {
        LexRows { n, rows: vec![Vec::new(); n], version: vec![0; n], ops: Vec::new(), base: 0 }
    }

    pub(super) fn now(&self) -> usize {
        self.base + self.ops.len()
    }

    /// Row i (current after [`Self::bring`]).
    pub(super) fn row(&self, i: usize) -> &[f64] {
        &self.rows[i]
    }

    /// Replays on row `i` the operations it missed.
    pub(super) fn bring(&mut self, i: usize) {
        let n = self.n;
        let now = self.now();
        if self.rows[i].is_empty() {
            debug_assert_eq!(self.base, 0, "rows are stored before the record is first emptied");
            self.rows[i] = vec![0.0; n];
            self.rows[i][i] = 1.0;
        }
        let row = &mut self.rows[i];
        for op in &self.ops[self.version[i] - self.base..] {
            debug_assert_ne!(op.r, i, "a pivot row is current after its pivot");
            let f = op.c[i];
            if f != 0.0 {
                axpy(row, f, &op.prow);
            }
        }
        self.version[i] = now;
    }

    /// The pivot on row `r` with entering column `c` (`inv` = 1 / c_r).
    pub(super) fn pivot(&mut self, r: usize, c: &[f64], inv: f64) {
        let n = self.n;
        if self.ops.len() >= (n / 2).max(1) {
            (0..n).for_each(|i| self.bring(i));
            self.base = self.now();
            self.ops.clear();
        }
        self.bring(r);
        let prow: Vec<f64> = self.rows[r].iter().map(|x| x * inv).collect();
        self.rows[r].copy_from_slice(&prow);
        self.ops.push(RowOp { r, c: c.to_vec(), prow });
        self.version[r] = self.now();
    }

    /// W about to be replaced (a refactorization writes every row): every row stored, the
    /// record emptied.
    pub(super) fn reset(&mut self) {
        let n = self.n;
        self.rows.iter_mut().filter(|r| r.is_empty()).for_each(|r| *r = vec![0.0; n]);
        self.base = self.now();
        self.ops.clear();
        self.version.iter_mut().for_each(|v| *v = self.base);
    }
}

/// `row -= f · src`.
#[inline]
fn axpy(row: &mut [f64], f: f64, src: &[f64]) {
    for (r, s) in row.iter_mut().zip(src) {
        *r -= f * s;
    }
}

#[cfg(test)]
mod tests {
    use super::{axpy, LexRows};

    /// GOAL: the lazily updated rows of W ([`LexRows`]) equal, bit for bit, the rows updated
    /// eagerly by every pivot (the claim that keeps Lemke's pivot path unchanged), through
    /// flushes of the record (n = 7: a flush every 3 pivots) and a reset. The pivots are a fixed
    /// pseudo-random sequence of rows and dense entering columns (with zeros, which both skip).
    #[test]
    fn lazy_rows_equal_eager_rows_bit_for_bit() {
        let n = 7;
        let mut seed = 12345u64;
        let mut next = move || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        };
        let mut lazy = LexRows::identity(n);
        let mut eager = vec![0.0; n * n];
        (0..n).for_each(|i| eager[i * n + i] = 1.0);
        for step in 0..40 {
            let r = ((next() + 1.0) * 0.5 * n as f64) as usize % n;
            let mut c: Vec<f64> = (0..n).map(|_| next()).collect();
            c[(r + 1) % n] = 0.0;
            c[r] = 0.5 + next().abs();
            let inv = 1.0 / c[r];
            let prow: Vec<f64> = eager[r * n..(r + 1) * n].iter().map(|x| x * inv).collect();
            for i in 0..n {
                let row = &mut eager[i * n..(i + 1) * n];
                if i == r {
                    row.copy_from_slice(&prow);
                } else if c[i] != 0.0 {
                    axpy(row, c[i], &prow);
                }
            }
            lazy.pivot(r, &c, inv);
            if step == 25 {
                // a refactorization: W rewritten, every row current
                lazy.reset();
                (0..n).for_each(|i| lazy.rows[i].copy_from_slice(&eager[i * n..(i + 1) * n]));
            }
            // read a few rows now and then, as the ratio test does
            if step % 5 == 4 {
                lazy.bring((step / 5) % n);
            }
        }
        for i in 0..n {
            lazy.bring(i);
            let (a, b) = (lazy.row(i), &eager[i * n..(i + 1) * n]);
            assert!(a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()), "row {i}: {a:?} vs {b:?}");
        }
    }
}
