//! The contact flag at exactly zero gap: the convention of docs/method/post-processing.md §3.
//!
//! SOURCE: docs/method/post-processing.md §3–4 and `src/post/contact.rs`: every output reads one
//! signed indicator per vertex, $s_i = w_i$ on a tensionless Winkler foundation and
//! $s_i = |r_i|/\hat k - \hat g_i$ otherwise; "a vertex is in contact when $s_i > 0$;
//! supported vertices (w = 0 imposed, no pressure unknown) have $s = 0$: on the boundary, not in
//! contact"; at any other point the flag is the bilinear interpolant of the cell's four vertex
//! values, "$> 0$"; the contact area is the marching-squares region $s > 0$ (§4), so a plate
//! that does not move has none.
//!
//! GOAL: the flag at exactly zero — `s = 0` at a vertex (no pressure and no gap: a supported
//! vertex, or w = 0 exactly on Winkler springs), an interpolant exactly zero between a contact
//! and a lifted vertex, and a grid whose indicator is zero everywhere — is "not in contact",
//! in the vertex flags, at a point, and in the contact area and boundary. A `>= 0` in place of
//! `> 0` anywhere flips one of these (issue 27: before, only one purpose-built test and two
//! snapshots noticed).
//!
//! DATA: hand-made vertex grids (1 × 1 and 2 × 1 cells) whose values are exact binary
//! fractions, so every indicator and interpolant below is computed without rounding.
//!
//! TOLERANCE: none: flags are booleans, and the areas compared are exact sums of exact binary
//! fractions (0, ½, 1 of a cell whose sides are powers of two).

use tensionless::post::contact::{contact_indicator, in_contact, in_contact_at, indicator_at};
use tensionless::post::contour::{contact_area, contact_boundary};
use tensionless::result::VertexGrid;

/// A grid on `xs × ys` with deflections `w`, reactions `r` and gaps `g` (x fastest).
fn grid(xs: &[f64], ys: &[f64], w: &[f64], r: &[f64], g: &[f64], tensionless_winkler: bool) -> VertexGrid {
    let n = w.len();
    VertexGrid {
        xs: xs.to_vec(),
        ys: ys.to_vec(),
        w: w.to_vec(),
        reaction: r.to_vec(),
        gap: g.to_vec(),
        in_contact: vec![false; n],
        mx: vec![0.0; n],
        my: vec![0.0; n],
        mxy: vec![0.0; n],
        tensionless_winkler,
        winkler: tensionless_winkler,
        ..Default::default()
    }
}

#[test]
fn contact_flag_is_false_at_exactly_zero_indicator() {
    assert_eq!(in_contact(&[0.0, -0.0, f64::MIN_POSITIVE, -f64::MIN_POSITIVE]), [false, false, true, false]);
}

// Winkler springs: s = w. Vertices 1 and 4 have w = 0 exactly (the plate touches the springs
// without pressing them): on the boundary, not in contact.
#[test]
fn winkler_vertex_with_zero_deflection_is_not_in_contact() {
    let w = [0.5, 0.0, -0.25, 0.5, 0.0, -0.25];
    let r = [0.5, 0.0, 0.0, 0.5, 0.0, 0.0];
    let g = [0.0, 0.0, 0.25, 0.0, 0.0, 0.25];
    let gr = grid(&[0.0, 1.0, 2.0], &[0.0, 1.0], &w, &r, &g, true);
    let s = contact_indicator(&gr);
    assert_eq!(s, w, "tensionless Winkler: s = w");
    assert_eq!(in_contact(&s), [true, false, false, true, false, false]);
    // at the zero vertex itself, and on the lifted side of the cell it bounds
    assert!(!in_contact_at(&gr, &s, 1.0, 0.0) && !in_contact_at(&gr, &s, 1.0, 1.0));
    assert!(!in_contact_at(&gr, &s, 1.5, 0.5));
    assert!(in_contact_at(&gr, &s, 0.5, 0.5));
}

// A half-space (or any non-Winkler) grid: s = |r|/k̂ − ĝ. Vertex 1 has r = 0 and ĝ = 0 (a
// supported vertex: no pressure unknown), so s = 0 whatever k̂ is: not in contact. Vertex 0 is
// pressed (r > 0, ĝ = 0), vertex 2 lifted (r = 0, ĝ > 0).
#[test]
fn supported_vertex_with_no_pressure_and_no_gap_is_not_in_contact() {
    let w = [0.5, 0.0, -0.25, 0.5, 0.0, -0.25];
    let r = [2.0, 0.0, 0.0, 2.0, 0.0, 0.0];
    let g = [0.0, 0.0, 0.25, 0.0, 0.0, 0.25];
    let gr = grid(&[0.0, 1.0, 2.0], &[0.0, 1.0], &w, &r, &g, false);
    let s = contact_indicator(&gr);
    // k̂ = Σ|r| / Σ|w| over the pressed vertices = 4 / 1: s = (0.5, 0, −0.25, …)
    assert_eq!(s, [0.5, 0.0, -0.25, 0.5, 0.0, -0.25]);
    assert_eq!(in_contact(&s), [true, false, false, true, false, false]);
    assert!(!in_contact_at(&gr, &s, 1.0, 0.5), "on the zero edge between the cells");
}

// One cell with s = ½ on its left side and −½ on its right side: the interpolant on the line
// x = ½ is exactly 0 (the contact boundary crosses there): not in contact; a quarter of the way
// from a contact vertex it is ¼ > 0: in contact.
#[test]
fn point_where_the_interpolated_indicator_is_exactly_zero_is_not_in_contact() {
    // x fastest: (0, 0), (1, 0), (0, 1), (1, 1): the left side pressed, the right side lifted
    let w = [0.5, -0.5, 0.5, -0.5];
    let gr = grid(&[0.0, 1.0], &[0.0, 1.0], &w, &[0.5, 0.0, 0.5, 0.0], &[0.0, 0.5, 0.0, 0.5], true);
    let s = contact_indicator(&gr);
    for y in [0.0, 0.25, 1.0] {
        assert_eq!(indicator_at(&gr, &s, 0.5, y), 0.0);
        assert!(!in_contact_at(&gr, &s, 0.5, y), "x = ½, y = {y}: s = 0 exactly");
    }
    assert_eq!(indicator_at(&gr, &s, 0.25, 0.0), 0.25);
    assert!(in_contact_at(&gr, &s, 0.25, 0.0));
    // the contact region is the left half of the cell: area ½, fraction ½
    assert_eq!(contact_area(&gr), (0.5, 0.5));
}

// A plate that does not move (every indicator exactly 0): no vertex, no point and no area is in
// contact, and there is no contact boundary (post-processing.md §4: "when nothing is [in
// contact], the list is empty").
#[test]
fn plate_with_zero_indicator_everywhere_has_no_contact() {
    let z = [0.0; 6];
    for winkler in [true, false] {
        let gr = grid(&[0.0, 1.0, 2.0], &[0.0, 1.0], &z, &z, &z, winkler);
        let s = contact_indicator(&gr);
        assert_eq!(s, z);
        assert!(in_contact(&s).iter().all(|&f| !f));
        assert!(!in_contact_at(&gr, &s, 0.5, 0.5) && !in_contact_at(&gr, &s, 2.0, 1.0));
        assert_eq!(contact_area(&gr), (0.0, 0.0), "winkler {winkler}");
        assert!(contact_boundary(&gr).is_empty(), "winkler {winkler}");
    }
}

// "Round-off is not contact" (post-processing.md §3): values with |s_i| ≤ ε n S are set to 0,
// n the number of grid vertices, S the displacement scale (here the largest |w| = 4, not 1, so
// that n and S enter differently). On a 3 × 2 grid ε n S = 24 ε ≈ 5.3e-15: a deflection of
// ±4e-16 is round-off, on the boundary, not in contact; one of 4e-14 (≈ 7.5 × the threshold)
// is contact. The threshold is checked on both sides: 20 ε is dropped, 28 ε is kept (all
// values exact: powers of two times small integers and decimal constants stored as given).
#[test]
fn indicator_within_the_roundoff_threshold_is_zero() {
    let eps = f64::EPSILON;
    let w = [4.0, 4e-16, -4e-16, 4e-14, 20.0 * eps, 28.0 * eps];
    let z = [0.0; 6];
    let gr = grid(&[0.0, 1.0, 2.0], &[0.0, 1.0], &w, &z, &z, true);
    let s = contact_indicator(&gr);
    assert_eq!(s, [4.0, 0.0, 0.0, 4e-14, 0.0, 28.0 * eps]);
    assert_eq!(in_contact(&s), [true, false, false, true, false, true]);
}
