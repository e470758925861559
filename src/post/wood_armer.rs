//! Wood–Armer design moments (Wood 1968; Armer 1968, "The reinforcement of slabs in accordance
//! with a pre-determined field of moments", Concrete 2(2)): the moments
//! $m^*_x, m^*_y$ that orthogonal reinforcement along x and y must resist on each face so that,
//! in **every** direction θ, the resisting normal moment is at least the applied one,
//!
//! $$ m^*_x \cos^2\theta + m^*_y \sin^2\theta \;\ge\; m_n(\theta) =
//!    m_x \cos^2\theta + m_y \sin^2\theta + 2 m_{xy} \sin\theta\cos\theta. $$
//!
//! The engine's moments are sagging positive (docs/method/post-processing.md §7): a positive
//! $m_x$ puts the **bottom** face — the face on the foundation, toward which w is positive —
//! in tension. Bottom reinforcement ($m^* \ge 0$):
//!
//! * $m^*_x = m_x + |m_{xy}|$, $m^*_y = m_y + |m_{xy}|$;
//! * if $m^*_x < 0$: $m^*_x = 0$, $m^*_y = m_y + |m_{xy}^2 / m_x|$;
//! * if $m^*_y < 0$: $m^*_y = 0$, $m^*_x = m_x + |m_{xy}^2 / m_y|$;
//! * a value still negative is 0 (the face needs no reinforcement for that direction).
//!
//! Top reinforcement: the same rules for the hogging moments $(-m_x, -m_y, -m_{xy})$, so that
//! $m^{*}_{x,\rm top}\cos^2\theta + m^{*}_{y,\rm top}\sin^2\theta \ge -m_n(\theta)$; the top
//! design moments are reported as magnitudes (≥ 0, hogging).
//!
//! Why it holds: in the general case the margin is
//! $|m_{xy}| - 2 m_{xy}\sin\theta\cos\theta \ge |m_{xy}|(1 - |\sin 2\theta|) \ge 0$; in the
//! second case ($m_x < -|m_{xy}| < 0$) it is
//! $(\sqrt{|m_x|}\cos\theta - m_{xy}\sin\theta/\sqrt{|m_x|})^2 \ge 0$ (the third likewise), and
//! clipping a negative value to 0 only raises the capacity. Both branches divide by a moment
//! strictly below $-|m_{xy}| \le 0$, never by zero.

use crate::result::VertexGrid;

/// The design moments of one face, `[m*x, m*y]`, both ≥ 0, for moments that are positive when
/// they put that face in tension.
fn face(mx: f64, my: f64, mxy: f64) -> [f64; 2] {
    let t = mxy.abs();
    let (mut ax, mut ay) = (mx + t, my + t);
    if ax < 0.0 {
        ax = 0.0;
        ay = my + (mxy * mxy / mx).abs();
    } else if ay < 0.0 {
        ay = 0.0;
        ax = mx + (mxy * mxy / my).abs();
    }
    [ax.max(0.0), ay.max(0.0)]
}

/// The Wood–Armer design moments at one point: `(bottom [m*x, m*y], top [m*x, m*y])`, every
/// value ≥ 0 (top as a hogging magnitude). A non-finite input gives non-finite (or clipped)
/// values.
pub fn design_moments(mx: f64, my: f64, mxy: f64) -> ([f64; 2], [f64; 2]) {
    (face(mx, my, mxy), face(-mx, -my, -mxy))
}

/// The four design fields on the grid's vertices, in the order `[bottom x, bottom y, top x,
/// top y]` ([`FIELDS`]); empty vectors when the grid's moment fields are.
pub fn fields(g: &VertexGrid) -> [Vec<f64>; 4] {
    let mut out: [Vec<f64>; 4] = Default::default();
    for ((&mx, &my), &mxy) in g.mx.iter().zip(&g.my).zip(&g.mxy) {
        let (b, t) = design_moments(mx, my, mxy);
        for (o, v) in out.iter_mut().zip([b[0], b[1], t[0], t[1]]) {
            o.push(v);
        }
    }
    out
}

/// The keys of [`fields`], in its order: result keys, CSV columns and VTK arrays.
pub const FIELDS: [&str; 4] = ["mx_bottom", "my_bottom", "mx_top", "my_top"];

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    // Hand-derived cases, one per branch; the values are sums and one quotient of small
    // integers, exact in binary, so they are compared exactly.
    #[test]
    fn each_branch_of_the_rules_matches_the_hand_derivation() {
        // general: both m* ≥ 0 after adding |mxy|: [3 + 1, 2 + 1]
        assert_eq!(face(3.0, 2.0, 1.0), [4.0, 3.0]);
        // its top face, face(-3, -2, -1): m*x = -2 < 0 → 0, m*y = -2 + 1/3 < 0 → 0
        assert_eq!(design_moments(3.0, 2.0, 1.0).1, [0.0, 0.0]);
        // twist of either sign is the same
        assert_eq!(face(3.0, 2.0, -1.0), [4.0, 3.0]);
        // m*x < 0: mx = -4, mxy = 2 → m*x = -2 < 0 → m*x = 0, m*y = my + 4/4 = 1 + 1 = 2
        assert_eq!(face(-4.0, 1.0, 2.0), [0.0, 2.0]);
        // m*y < 0: my = -8, mxy = 2 → m*y = -6 → m*y = 0, m*x = 1 + 4/8 = 1.5
        assert_eq!(face(1.0, -8.0, 2.0), [1.5, 0.0]);
        // both negative: mx = -4, my = -4, mxy = 1 → m*x = -3 → m*y = -4 + 1/4 < 0 → both 0
        assert_eq!(face(-4.0, -4.0, 1.0), [0.0, 0.0]);
        // m*x < 0 and the corrected m*y still negative: mx = -2, my = -1, mxy = 1: m*x = -1 →
        // m*y = -1 + 1/2 = -0.5 → 0
        assert_eq!(face(-2.0, -1.0, 1.0), [0.0, 0.0]);
        // pure twist: both faces need |mxy| each way
        assert_eq!(design_moments(0.0, 0.0, 2.5), ([2.5, 2.5], [2.5, 2.5]));
        // pure sagging: bottom only; top = face(-3, -2, 0) → both zero
        assert_eq!(design_moments(3.0, 2.0, 0.0), ([3.0, 2.0], [0.0, 0.0]));
        // pure hogging: top carries the magnitudes
        assert_eq!(design_moments(-3.0, -2.0, 0.0), ([0.0, 0.0], [3.0, 2.0]));
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(512))]
        /// The defining property: in every direction θ the design capacity of each face is at
        /// least the normal moment that puts it in tension.
        #[test]
        fn capacity_covers_the_normal_moment_in_every_direction(
            mx in -1e3f64..1e3, my in -1e3f64..1e3, mxy in -1e3f64..1e3, theta in 0.0f64..std::f64::consts::PI,
        ) {
            let (b, t) = design_moments(mx, my, mxy);
            prop_assert!(b.iter().chain(&t).all(|&v| v >= 0.0));
            let (s, c) = theta.sin_cos();
            let mn = mx * c * c + my * s * s + 2.0 * mxy * s * c;
            // round-off: a handful of flops on values up to 3·10³ (the quotient mxy²/mx can
            // reach 10⁶ only when mx is small, and then it is added, never subtracted), 64 ε of
            // the largest term
            let tol = 64.0 * f64::EPSILON * (mx.abs() + my.abs() + 2.0 * mxy.abs() + b[0] + b[1] + t[0] + t[1]);
            prop_assert!(b[0] * c * c + b[1] * s * s >= mn - tol, "bottom {b:?} vs {mn}");
            prop_assert!(t[0] * c * c + t[1] * s * s >= -mn - tol, "top {t:?} vs {}", -mn);
        }
    }
}
