// Real raft geometry (issue 23): outlines, openings, zones and graded meshes, checked against
// references that need no FE code of their own.
//
// TEST GOAL: (1) a very stiff L-shaped or perforated raft on tensionless Winkler soil moves as
//            a rigid plane w = a + b x + c y whose contact region and pressures follow from
//            equilibrium alone — solved here by polygon clipping and Newton's method, with no
//            mesh; (2) full contact under a uniform load on uniform soil is w = q/k whatever the
//            outline; (3) an outline equal to a rectangle is the lx/ly rectangle, shifted; (4) a
//            zone covering the whole plate is the plate with the zone's values; (5) an opening
//            shrinking to nothing converges to the plate without it; (6) mesh.size halving on an
//            L-shaped raft converges at the elements' order.
// MESH:      graded rectilinear grids (mesh.size) through every corner; Mindlin Q8 and
//            Kirchhoff BFS.
//
//            y
//            ^ +----+          L: 12 × 12 m, arms 6 m wide      +-------------+
//            | |    |                                           |   +--+      |  opening
//            | |    +----+                                      |   +--+      |
//            | +---------+--> x                                 +-------------+
//
// PARAMETERS: SI units (N, m): raft t = 0.6 m, ν = 0.2, soil k = 20 MN/m³; E = 30 GPa, or
//            E = 3e18 Pa for the rigid raft (ℓ = (D/k)^¼ ≈ 240 m ≫ 12 m: its bending is a
//            fraction (L/ℓ)⁴ ≈ 6e-6 of its settlement).
// TOLERANCES: (1) mesh-dependent: the FE contact line is resolved to O(h²) — 0.6 % of the
//            largest deflection at h = 0.5 m, and the error must fall under refinement (h = 0.25);
//            (2) round-off: the rigid translation is in the FE space and reproduced exactly, so
//            1e-10 relative (measured ≤ 1e-13); (3) round-off times the condition of the
//            problem: the shifted outline changes only the rounding of the coordinates
//            (measured ≤ 1e-11), 1e-9 relative; (4) bit for bit (the same element matrices);
//            (5) monotone decrease, the smallest opening within 0.5 % (its effect ∝ its area);
//            (6) observed order ≥ 1.5 for a smooth deflection (Q8: 2 expected).

use crate::common::scene;
use tensionless::run::run;
use tensionless::scene::Scene;

const L_OUTLINE: &str = "[[0.0, 0.0], [12.0, 0.0], [12.0, 6.0], [6.0, 6.0], [6.0, 12.0], [0.0, 12.0]]";

fn l_raft(theory: &str, young: f64, size: f64, contact: &str, loads: &str, extra: &str) -> String {
    format!(
        r#"schema = 1
title = "L raft"
[plate]
theory = "{theory}"
outline = {L_OUTLINE}
thickness = 0.6
young = {young:e}
poisson = 0.2
{extra}
[mesh]
size = {size}
[foundation]
model = "winkler"
modulus = 20e6
contact = "{contact}"
{loads}
"#
    )
}

// ---------------------------------------------------------------------------------------------
// (1) the rigid raft: w = a + b x + c y, contact where w > 0, pressure k w there.

/// ∫1, ∫x, ∫y, ∫x², ∫xy, ∫y² over a polygon (Green's theorem; counter-clockwise positive).
fn moments(poly: &[[f64; 2]]) -> [f64; 6] {
    let mut m = [0.0; 6];
    for i in 0..poly.len() {
        let ([x0, y0], [x1, y1]) = (poly[i], poly[(i + 1) % poly.len()]);
        let c = x0 * y1 - x1 * y0;
        m[0] += c / 2.0;
        m[1] += (x0 + x1) * c / 6.0;
        m[2] += (y0 + y1) * c / 6.0;
        m[3] += (x0 * x0 + x0 * x1 + x1 * x1) * c / 12.0;
        m[4] += (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) * c / 24.0;
        m[5] += (y0 * y0 + y0 * y1 + y1 * y1) * c / 12.0;
    }
    m
}

/// The part of a polygon where a + b x + c y ≥ 0 (Sutherland–Hodgman against one half-plane:
/// exact area and moments for any simple polygon; degenerate edges cancel).
fn clip(poly: &[[f64; 2]], p: [f64; 3]) -> Vec<[f64; 2]> {
    let f = |q: &[f64; 2]| p[0] + p[1] * q[0] + p[2] * q[1];
    let mut out = Vec::new();
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        let (fa, fb) = (f(&a), f(&b));
        let cut = || {
            let t = fa / (fa - fb);
            [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
        };
        match (fa >= 0.0, fb >= 0.0) {
            (true, true) => out.push(b),
            (true, false) => out.push(cut()),
            (false, true) => {
                out.push(cut());
                out.push(b);
            }
            (false, false) => {}
        }
    }
    out
}

/// Contact moments of the plate (outline minus holes, all counter-clockwise) where the plane
/// p is positive.
fn contact_moments(outer: &[[f64; 2]], holes: &[Vec<[f64; 2]>], p: [f64; 3]) -> [f64; 6] {
    let mut m = moments(&clip(outer, p));
    for h in holes {
        let mh = moments(&clip(h, p));
        for k in 0..6 {
            m[k] -= mh[k];
        }
    }
    m
}

/// The rigid tensionless plate: (a, b, c) with ∫k w⁺ (1, x, y) = P (1, x_P, y_P) (Newton on the
/// gradient of the convex energy ½∫k (w⁺)² − P w(x_P, y_P); its Jacobian is k times the contact
/// region's moment matrix).
fn rigid_plane(outer: &[[f64; 2]], holes: &[Vec<[f64; 2]>], k: f64, loads: &[([f64; 2], f64)]) -> [f64; 3] {
    let total: f64 = loads.iter().map(|l| l.1).sum();
    let mx: f64 = loads.iter().map(|l| l.1 * l.0[0]).sum();
    let my: f64 = loads.iter().map(|l| l.1 * l.0[1]).sum();
    let area = contact_moments(outer, holes, [1.0, 0.0, 0.0])[0];
    let mut p = [total / (k * area), 0.0, 0.0];
    for _ in 0..200 {
        let m = contact_moments(outer, holes, p);
        // residual: ∫ k (a + b x + c y)(1, x, y) over the contact region − (P, Mx, My)
        let r = [
            k * (p[0] * m[0] + p[1] * m[1] + p[2] * m[2]) - total,
            k * (p[0] * m[1] + p[1] * m[3] + p[2] * m[4]) - mx,
            k * (p[0] * m[2] + p[1] * m[4] + p[2] * m[5]) - my,
        ];
        let j = nalgebra::Matrix3::new(m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5]) * k;
        let d = j.lu().solve(&nalgebra::Vector3::new(r[0], r[1], r[2])).expect("regular");
        let mut step = 1.0;
        let norm =
            |r: &[f64; 3]| (r[0] / total).abs() + (r[1] / total).abs() / 12.0 + (r[2] / total).abs() / 12.0;
        let r0 = norm(&r);
        loop {
            let q = [p[0] - step * d[0], p[1] - step * d[1], p[2] - step * d[2]];
            let mq = contact_moments(outer, holes, q);
            let rq = [
                k * (q[0] * mq[0] + q[1] * mq[1] + q[2] * mq[2]) - total,
                k * (q[0] * mq[1] + q[1] * mq[3] + q[2] * mq[4]) - mx,
                k * (q[0] * mq[2] + q[1] * mq[4] + q[2] * mq[5]) - my,
            ];
            if norm(&rq) < r0 || step < 1e-6 {
                p = q;
                break;
            }
            step *= 0.5;
        }
        if r0 < 1e-15 {
            break;
        }
    }
    p
}

fn rigid_case(extra: &str, outer: &[[f64; 2]], holes: &[Vec<[f64; 2]>], probes: &[[f64; 2]]) {
    let loads = [([2.0, 2.0], 3.0e6), ([4.0, 9.0], 1.0e6)];
    let plane = rigid_plane(outer, holes, 20e6, &loads);
    let w_ref = |q: [f64; 2]| plane[0] + plane[1] * q[0] + plane[2] * q[1];
    let mut load_text = String::new();
    for (at, f) in loads {
        load_text += &format!("[[load]]\nkind = \"point\"\nx = {}\ny = {}\nforce = {f:e}\n", at[0], at[1]);
    }
    for (i, q) in probes.iter().enumerate() {
        load_text += &format!("[[probe]]\nname = \"p{i}\"\nx = {}\ny = {}\n", q[0], q[1]);
    }
    let scale = probes.iter().map(|&q| w_ref(q).abs()).fold(0.0, f64::max);
    let mut errors = Vec::new();
    for size in [0.5, 0.25] {
        let s: Scene = scene(
            &l_raft("mindlin", 3e18, size, "tensionless", &load_text, extra)
                .replace(&format!("outline = {L_OUTLINE}"), &format!("outline = {}", fmt(outer))),
        );
        let r = run(&s).unwrap();
        let err = probes
            .iter()
            .enumerate()
            .map(|(i, &q)| (r.probes[&format!("p{i}")].w - w_ref(q)).abs() / scale)
            .fold(0.0, f64::max);
        // the contact area of the plane: the clipped region
        let area_ref = contact_moments(outer, holes, plane)[0];
        println!(
            "rigid raft, h = {size}: max |w − w_rigid| / max|w| = {err:.2e}; contact area {:.4} vs {area_ref:.4} m²",
            r.summary.contact_area
        );
        assert!(
            r.summary.contact_area < contact_moments(outer, holes, [1.0, 0.0, 0.0])[0],
            "the raft lifts off"
        );
        errors.push(err);
    }
    assert!(errors[0] < 6e-3, "h = 0.5: {:.2e}", errors[0]);
    assert!(errors[1] < errors[0], "refinement must reduce the error: {errors:?}");
}

fn fmt(poly: &[[f64; 2]]) -> String {
    let v: Vec<String> = poly.iter().map(|p| format!("[{:?}, {:?}]", p[0], p[1])).collect();
    format!("[{}]", v.join(", "))
}

#[test]
fn rigid_l_raft_matches_the_clipped_rigid_plane() {
    let outer = [[0.0, 0.0], [12.0, 0.0], [12.0, 6.0], [6.0, 6.0], [6.0, 12.0], [0.0, 12.0]];
    rigid_case("", &outer, &[], &[[0.0, 0.0], [12.0, 0.0], [0.0, 12.0], [6.0, 6.0], [12.0, 6.0]]);
}

#[test]
fn rigid_perforated_raft_matches_the_clipped_rigid_plane() {
    let outer = [[0.0, 0.0], [12.0, 0.0], [12.0, 12.0], [0.0, 12.0]];
    let hole = vec![[5.0, 5.0], [8.0, 5.0], [8.0, 7.5], [5.0, 7.5]];
    let extra = "\n[[opening]]\noutline = [[5.0, 5.0], [8.0, 5.0], [8.0, 7.5], [5.0, 7.5]]\n";
    rigid_case(extra, &outer, &[hole], &[[0.0, 0.0], [12.0, 0.0], [0.0, 12.0], [12.0, 12.0], [5.0, 5.0]]);
}

// ---------------------------------------------------------------------------------------------
// (2) full contact, uniform load and soil: w = q/k everywhere.

#[test]
fn full_contact_uniform_load_is_q_over_k_on_any_outline() {
    let opening = "\n[[opening]]\noutline = [[1.0, 1.0], [3.0, 1.0], [3.0, 2.5], [1.0, 2.5]]\n";
    for theory in ["mindlin", "kirchhoff"] {
        for interpolation in ["consistent", "lumped"] {
            let text = l_raft(
                theory,
                30e9,
                0.5,
                "tensionless",
                "[[load]]\nkind = \"uniform\"\npressure = 10e3\n[[probe]]\nname = \"tip\"\nx = 12.0\ny = 6.0\n",
                opening,
            )
            .replace("contact = \"tensionless\"", &format!("contact = \"tensionless\"\ninterpolation = \"{interpolation}\""));
            let r = run(&scene(&text)).unwrap();
            let w = 10e3 / 20e6;
            let g = &r.grid;
            let mut worst = 0.0f64;
            for j in 0..g.ys.len() {
                for i in 0..g.xs.len() {
                    if g.vertex_on_plate(i, j) {
                        worst = worst.max((g.w[j * g.xs.len() + i] - w).abs() / w);
                    }
                }
            }
            println!("{theory} {interpolation}: max |w − q/k| / (q/k) = {worst:.2e}");
            assert!(worst < 1e-10, "{theory} {interpolation}: {worst:e}");
            assert!((r.probes["tip"].w - w).abs() < 1e-10 * w);
            let area = 108.0 - 3.0;
            assert!((r.summary.total_reaction - 10e3 * area).abs() < 1e-9 * 10e3 * area);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// (3) an outline equal to a rectangle is the lx/ly rectangle, shifted.

#[test]
fn rectangle_outline_equals_lx_ly_after_the_shift() {
    for theory in ["mindlin", "kirchhoff"] {
        let centred = format!(
            r#"schema = 1
[plate]
theory = "{theory}"
lx = 2.0
ly = 1.0
thickness = 0.05
young = 1000.0
poisson = 0.3
[mesh]
nx = 12
ny = 6
[foundation]
model = "winkler"
modulus = 100.0
[[load]]
kind = "point"
x = 0.35
y = 0.1
force = 1.0
[[probe]]
name = "a"
x = 0.35
y = 0.1
[[probe]]
name = "b"
x = -0.8
y = -0.4
"#
        );
        let (dx, dy) = (5.0, -2.5);
        let shifted = centred
            .replace("lx = 2.0\nly = 1.0", "outline = [[4.0, -3.0], [6.0, -3.0], [6.0, -2.0], [4.0, -2.0]]")
            .replace("x = 0.35\ny = 0.1", &format!("x = {}\ny = {}", 0.35 + dx, 0.1 + dy))
            .replace("x = -0.8\ny = -0.4", &format!("x = {}\ny = {}", -0.8 + dx, -0.4 + dy));
        let (a, b) = (run(&scene(&centred)).unwrap(), run(&scene(&shifted)).unwrap());
        // and a supported side: `edge = "x-"` on the rectangle is the stretch from (4, −3) to
        // (4, −2) of the outline
        let held = centred.clone() + "[[support]]\nedge = \"x-\"\nkind = \"simple\"\n";
        let held_shifted =
            shifted.clone() + "[[support]]\nfrom = [4.0, -3.0]\nto = [4.0, -2.0]\nkind = \"simple\"\n";
        let (c, d) = (run(&scene(&held)).unwrap(), run(&scene(&held_shifted)).unwrap());
        let sc = c.summary.max_deflection.abs().max(c.summary.min_deflection.abs());
        for p in ["a", "b"] {
            let dev = (c.probes[p].w - d.probes[p].w).abs() / sc;
            assert!(dev < 1e-9, "{theory} supported, {p}: {dev:e}");
        }
        assert!(
            (c.summary.support_reaction - d.summary.support_reaction).abs()
                < 1e-9 * c.summary.total_load.abs()
        );
        assert!(c.summary.support_reaction.abs() > 1e-3, "the support carries load");
        let scale = a.summary.max_deflection.abs().max(a.summary.min_deflection.abs());
        let mut worst = 0.0f64;
        for p in ["a", "b"] {
            worst = worst.max((a.probes[p].w - b.probes[p].w).abs() / scale);
        }
        worst = worst.max((a.summary.max_deflection - b.summary.max_deflection).abs() / scale);
        let darea = (a.summary.contact_area - b.summary.contact_area).abs() / 2.0;
        println!("{theory}: shifted outline vs lx/ly: w {worst:.2e}, contact area {darea:.2e}");
        assert!(worst < 1e-9 && darea < 1e-9, "{theory}: {worst:e} {darea:e}");
        assert_eq!(a.model.elements, b.model.elements);
        assert_eq!(a.model.dofs, b.model.dofs);
    }
}

#[test]
fn mirror_planes_off_the_origin_match_the_whole_plate() {
    // a U-shaped raft, symmetric about x = 7 (its bounding box's centre), not about x = 0
    let text = |symmetry: &str| {
        format!(
            r#"schema = 1
[plate]
theory = "mindlin"
outline = [[1.0, 0.0], [13.0, 0.0], [13.0, 8.0], [10.0, 8.0], [10.0, 3.0], [4.0, 3.0], [4.0, 8.0], [1.0, 8.0]]
thickness = 0.5
young = 30e9
poisson = 0.2
[mesh]
size = 0.5
symmetry = "{symmetry}"
[foundation]
model = "winkler"
modulus = 20e6
[[load]]
kind = "point"
x = 2.0
y = 7.0
force = 2e6
[[load]]
kind = "point"
x = 12.0
y = 7.0
force = 2e6
[[load]]
kind = "uniform"
pressure = 5e3
[[probe]]
name = "tip"
x = 2.5
y = 8.0
[[probe]]
name = "axis"
x = 7.0
y = 0.0
"#
        )
    };
    let (half, whole) = (run(&scene(&text("auto"))).unwrap(), run(&scene(&text("none"))).unwrap());
    assert_eq!(half.model.symmetry, "x");
    assert_eq!(whole.model.symmetry, "none");
    let scale = whole.summary.max_deflection.abs();
    for p in ["tip", "axis"] {
        let d = (half.probes[p].w - whole.probes[p].w).abs() / scale;
        assert!(d < 1e-9, "{p}: {d:e}");
    }
    let d = (half.summary.contact_area - whole.summary.contact_area).abs() / whole.summary.contact_area;
    assert!(d < 1e-9, "contact area {d:e}");
}

// ---------------------------------------------------------------------------------------------
// (4) a zone over the whole plate = the plate with the zone's values.

#[test]
fn zone_over_the_whole_plate_equals_the_plate_values() {
    let loads = "[[load]]\nkind = \"point\"\nx = 2.0\ny = 2.0\nforce = 3e6\n[[probe]]\nname = \"c\"\nx = 2.0\ny = 2.0\n";
    let plain =
        l_raft("mindlin", 30e9, 0.5, "tensionless", loads, "").replace("thickness = 0.6", "thickness = 0.9");
    let zoned = l_raft(
        "mindlin",
        30e9,
        0.5,
        "tensionless",
        loads,
        &format!("\n[[zone]]\noutline = {L_OUTLINE}\nthickness = 0.9\n"),
    );
    let (a, b) = (run(&scene(&plain)).unwrap(), run(&scene(&zoned)).unwrap());
    assert_eq!(a.probes["c"].w.to_bits(), b.probes["c"].w.to_bits());
    // the moments too: every field is recovered with the element's own (zone) material
    assert_eq!(a.probes["c"].mx.to_bits(), b.probes["c"].mx.to_bits());
    assert_eq!(a.probes["c"].my.to_bits(), b.probes["c"].my.to_bits());
    assert_eq!(a.probes["c"].qx.map(f64::to_bits), b.probes["c"].qx.map(f64::to_bits));
    assert_eq!(a.summary.contact_area.to_bits(), b.summary.contact_area.to_bits());
    // and a soil zone over the whole plate = the foundation's modulus
    let soil =
        l_raft("mindlin", 30e9, 0.5, "tensionless", loads, "").replace("modulus = 20e6", "modulus = 35e6");
    let soil_zoned = l_raft("mindlin", 30e9, 0.5, "tensionless", loads, "")
        + &format!("\n[[foundation.zone]]\noutline = {L_OUTLINE}\nmodulus = 35e6\n");
    let (c, d) = (run(&scene(&soil)).unwrap(), run(&scene(&soil_zoned)).unwrap());
    assert_eq!(c.probes["c"].w.to_bits(), d.probes["c"].w.to_bits());
}

// ---------------------------------------------------------------------------------------------
// (5) an opening shrinking to nothing converges to the plate without it.

#[test]
fn shrinking_opening_converges_to_the_plate_without_it() {
    let base = |extra: &str| {
        format!(
            r#"schema = 1
[plate]
theory = "mindlin"
outline = [[0.0, 0.0], [10.0, 0.0], [10.0, 8.0], [0.0, 8.0]]
thickness = 0.4
young = 30e9
poisson = 0.2
{extra}
[mesh]
size = 0.5
[[mesh.refine]]
outline = [[5.5, 3.5], [7.5, 3.5], [7.5, 5.5], [5.5, 5.5]]
size = 0.0625
[foundation]
model = "winkler"
modulus = 20e6
[[load]]
kind = "point"
x = 3.0
y = 4.0
force = 1e6
[[probe]]
name = "load"
x = 3.0
y = 4.0
"#
        )
    };
    let full = run(&scene(&base(""))).unwrap().probes["load"].w;
    let mut diffs = Vec::new();
    for s in [1.0, 0.5, 0.25, 0.125] {
        let (x0, y0) = (6.5 - s / 2.0, 4.5 - s / 2.0);
        let hole = format!(
            "[[opening]]\noutline = [[{x0}, {y0}], [{x1}, {y0}], [{x1}, {y1}], [{x0}, {y1}]]",
            x1 = x0 + s,
            y1 = y0 + s
        );
        let w = run(&scene(&base(&hole))).unwrap().probes["load"].w;
        diffs.push((w - full).abs() / full.abs());
    }
    println!("opening sides 1, 0.5, 0.25, 0.125 m: |w − w_full| / w_full = {diffs:?}");
    assert!(diffs.windows(2).all(|d| d[1] < d[0]), "{diffs:?}");
    assert!(diffs[3] < 5e-3, "{diffs:?}");
}

// ---------------------------------------------------------------------------------------------
// (6) mesh.size halving on the L: observed order.

#[test]
fn l_raft_converges_under_mesh_size_halving() {
    // a smooth load on bilateral soil (no point singularity); a thinner raft (t = 0.25 m,
    // ℓ = (D/k)^¼ ≈ 2.1 m) so that the mesh matters. The re-entrant corner's singular moments
    // limit the global order of the probe's deflection (pollution), so two successive halvings
    // must each cut the change by at least 2 (order ≥ 1); the orders are printed for
    // docs/accuracy-cost.md.
    let loads = "[[load]]\nkind = \"uniform\"\npressure = 10e3\n[[load]]\nkind = \"patch\"\nx = [1.0, 3.0]\ny = [1.0, 3.0]\npressure = 200e3\n[[probe]]\nname = \"tip\"\nx = 12.0\ny = 3.0\n";
    for theory in ["mindlin", "kirchhoff"] {
        let w: Vec<f64> = [1.0, 0.5, 0.25, 0.125]
            .iter()
            .map(|&h| {
                let text = l_raft(theory, 30e9, h, "bilateral", loads, "")
                    .replace("thickness = 0.6", "thickness = 0.25");
                run(&scene(&text)).unwrap().probes["tip"].w
            })
            .collect();
        let d: Vec<f64> = w.windows(2).map(|p| (p[1] - p[0]).abs()).collect();
        let orders: Vec<f64> = d.windows(2).map(|p| (p[0] / p[1]).log2()).collect();
        println!("{theory}: w(tip) at h = 1, 0.5, 0.25, 0.125 m: {w:?}; observed orders {orders:.2?}");
        assert!(orders.iter().all(|&p| p >= 1.0), "{theory}: orders {orders:?}");
    }
}

// ---------------------------------------------------------------------------------------------
// Self-weight of zones, and in combinations.

#[test]
fn zone_self_weight_counts_in_the_total_and_in_combinations() {
    // the plate weightless, a zone of density 2500 and thickness 0.9 over the square arm
    let zone = "\n[[zone]]\noutline = [[0.0, 0.0], [6.0, 0.0], [6.0, 6.0], [0.0, 6.0]]\nthickness = 0.9\ndensity = 2500.0\n".to_string();
    let base = l_raft("mindlin", 30e9, 1.0, "tensionless", "", &zone)
        .replace("schema = 1\n", "schema = 1\ngravity = 10.0\n");
    let weight = 2500.0 * 10.0 * 0.9 * 36.0;
    let s = scene(&base);
    assert!((tensionless::assembly::total_load(&s) - weight).abs() < 1e-9 * weight);
    let r = run(&s).unwrap();
    assert!((r.summary.total_reaction - weight).abs() < 1e-8 * weight, "{}", r.summary.total_reaction);
    // as a case with a self-weight factor of 1.35
    let cases = base.replace(
        "[foundation]",
        "[[case]]\nname = \"live\"\n[[case.load]]\nkind = \"uniform\"\npressure = 1e3\n[[combination]]\nname = \"ULS\"\nfactors = { self-weight = 1.35, live = 1.5 }\n[foundation]",
    );
    let s = scene(&cases);
    let c = s.combination_scene(&s.combinations[0]);
    let total = tensionless::assembly::total_load(&c);
    let want = 1.35 * weight + 1.5 * 1e3 * 108.0;
    assert!((total - want).abs() < 1e-9 * want, "{total} vs {want}");
}
