//! The minimum-ratio test: rows with $c_i > \text{tol\_pivot}\cdot\lVert c\rVert_\infty$ are
//! eligible; the candidates are those within a Harris window of the minimum ratio; $z_0$'s row
//! leaves when it is a candidate, otherwise the lexicographic rule picks among them (the module
//! docs of [`super`] give the rule and why).

use super::tableau::{Tableau, NONE};
use crate::lcp::Settings;
use crate::sparse::norm_inf;

/// Two entries of the lexicographic ratio rows tie when they differ by at most `LEX_TIE_REL`
/// of the larger plus `LEX_TIE_FLOOR` times the rows' ∞-norm. Both are relative to the rows' own
/// magnitudes (unit-free) and compare single entries, not sums over n terms, so they are not
/// scaled with the order: the round-off of one entry of B⁻¹ is set by the basis' conditioning,
/// which the refactorization on [`super::DRIFT`] bounds, not by n. A tie decided the other way only
/// changes which of two (near-)degenerate rows leaves; the result is certified either way.
const LEX_TIE_REL: f64 = 1e-9;
/// See [`LEX_TIE_REL`].
const LEX_TIE_FLOOR: f64 = 1e-14;

impl Tableau<'_> {
    /// The ratio test; `None` if no row is eligible (a ray). Returns the row and
    /// `|pivot| / ‖c‖∞`.
    pub(super) fn choose_row(&mut self, first: bool, settings: &Settings) -> Option<(usize, f64)> {
        let n = self.n;
        // denominators: first step (z0 entering, c = −d̃ < 0) uses −c
        let sgn = if first { -1.0 } else { 1.0 };
        let cmax = norm_inf(&self.c);
        if cmax.is_nan() || cmax <= 0.0 {
            return None;
        }
        let ptol = settings.tol_pivot * cmax;
        let delta = settings.tol_zero * norm_inf(&self.b).max(1.0);
        let mut theta = f64::INFINITY;
        for i in 0..n {
            let s = sgn * self.c[i];
            if s > ptol {
                theta = theta.min((self.b[i] + delta) / s);
            }
        }
        if theta == f64::INFINITY {
            return None;
        }
        let ratio = |c: &[f64], i: usize| c[i].abs() / cmax;
        if !first && self.row_z0 != NONE {
            let r = self.row_z0;
            let s = self.c[r];
            if s > ptol && self.b[r] / s <= theta {
                return Some((r, ratio(&self.c, r)));
            }
        }
        let mut best = NONE;
        for i in 0..n {
            let s = sgn * self.c[i];
            if !(s > ptol && self.b[i] / s <= theta) {
                continue;
            }
            if best == NONE || (settings.lexicographic && self.lex_less(i, best, s, sgn * self.c[best])) {
                best = i;
            }
        }
        Some((best, ratio(&self.c, best)))
    }

    /// Is row `i` of `B⁻¹ / si` lexicographically smaller than row `k` of `B⁻¹ / sk`? Entries
    /// equal to a relative [`LEX_TIE_REL`] (with a floor of [`LEX_TIE_FLOOR`] times the rows' size) tie; a
    /// complete tie (impossible for nonsingular `B` in exact arithmetic) prefers the larger pivot.
    ///
    /// After a start block ([`Self::start_block`]) the rows compared are those of the
    /// transformed tableau $B^{-1}B_0$ (`ut`), as Lemke's rule on the transformed problem
    /// prescribes.
    pub(super) fn lex_less(&mut self, i: usize, k: usize, si: f64, sk: f64) -> bool {
        let n = self.n;
        let (ri, rk): (&[f64], &[f64]) = match &mut self.ut {
            Some(w) => {
                w.bring(i);
                w.bring(k);
                (w.row(i), w.row(k))
            }
            None => {
                let (mut a, mut b) = (std::mem::take(&mut self.lex_a), std::mem::take(&mut self.lex_b));
                self.row_into(i, &mut a);
                self.row_into(k, &mut b);
                self.lex_a = a;
                self.lex_b = b;
                (&self.lex_a, &self.lex_b)
            }
        };
        let floor = LEX_TIE_FLOOR * (norm_inf(ri) / si).max(norm_inf(rk) / sk);
        for j in 0..n {
            let a = ri[j] / si;
            let b = rk[j] / sk;
            if (a - b).abs() > LEX_TIE_REL * a.abs().max(b.abs()) + floor {
                return a < b;
            }
        }
        si > sk
    }
}
