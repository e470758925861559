// Issue 11, item 2: sampled pressure and gap are complementary, and the profiles agree with the
// contact map.
//
// TEST GOAL: in every profile and probe of every built-in scene (the paper's §3.1, §3.2 and §3.3
//            examples at their own meshes), the sampled reaction is zero wherever the sampled
//            gap is positive (and the gap zero wherever the reaction is positive): interpolating
//            the nodal pressures across the contact boundary used to smear pressure into the
//            lifted zone (the default run's diagonal at s = 0.442: gap 14.5, reaction 0.10).
//            And the profiles agree with the contact map: a sample strictly inside a cell whose
//            four vertices the map (report::contour::contact_indicator) puts on one side is
//            lifted exactly when the map says lifted; samples in the cells the contact boundary
//            crosses are not compared (there the map draws the straight chord of marching
//            squares, the sampling the bilinear level line: both within the cell).
// MESH:      the scenes' own (ex31 20 × 1, ex32 12 × 12, ex33 20 × 20).
// TOLERANCE: exact: the complementarity of the sampled fields is by construction (a zero is a
//            zero), the map comparison is a sign comparison.

use tensionless::report::contour::contact_indicator;
use tensionless::scene::{examples, Scene};

#[test]
fn sampled_reaction_is_zero_where_the_plate_has_lifted() {
    let mut profiles_seen = 0;
    let mut lifted_samples = 0;
    let mut compared = 0;
    let plain = examples::list().iter().flat_map(|&(name, _)| {
        let scene = Scene::from_toml_str(examples::get(name).unwrap()).unwrap();
        // a scene with load cases: each combination as the plain scene it is solved as
        if scene.has_cases() {
            scene.effective_combinations().iter().map(|c| (name, scene.combination_scene(c))).collect()
        } else {
            vec![(name, scene)]
        }
    });
    for (name, scene) in plain {
        let r = tensionless::run::run(&scene).expect("built-in scenes run and are certified");
        for (pname, p) in &r.profiles {
            profiles_seen += 1;
            for i in 0..p.x.len() {
                let (rc, g) = (p.reaction[i], p.gap[i]);
                assert!(
                    !(rc > 0.0 && g > 0.0),
                    "{name} profile {pname} at ({}, {}): reaction {rc} and gap {g} both positive",
                    p.x[i],
                    p.y[i]
                );
                lifted_samples += (g > 0.0) as usize;
            }
        }
        for (pname, p) in &r.probes {
            assert!(!(p.reaction > 0.0 && p.gap > 0.0), "{name} probe {pname}: {p:?}");
            assert_eq!(p.in_contact, p.gap == 0.0 && (p.in_contact || p.reaction == 0.0), "{name} {pname}");
        }
        // the profiles against the contact map
        let grid = &r.grid;
        let s = contact_indicator(grid);
        for (pname, p) in &r.profiles {
            for i in 0..p.x.len() {
                let (x, y) = (p.x[i], p.y[i]);
                // the cells the sample lies in (two or four when it lies on a grid line)
                let (Some(cxs), Some(cys)) = (cells(&grid.xs, x), cells(&grid.ys, y)) else { continue };
                let mut corners = Vec::new();
                for &cx in &cxs {
                    for &cy in &cys {
                        for (a, b) in [(cx, cy), (cx + 1, cy), (cx, cy + 1), (cx + 1, cy + 1)] {
                            corners.push(s[grid.index(a, b)]);
                        }
                    }
                }
                let map_lifted = if corners.iter().all(|&v| v < 0.0) {
                    true
                } else if corners.iter().all(|&v| v > 0.0) {
                    false
                } else {
                    continue; // a cell the contact boundary crosses or touches (s = 0: a supported vertex)
                };
                compared += 1;
                assert_eq!(
                    p.gap[i] > 0.0,
                    map_lifted,
                    "{name} profile {pname} at ({x}, {y}): gap {} reaction {}, the map says lifted = {map_lifted}",
                    p.gap[i],
                    p.reaction[i]
                );
            }
        }
    }
    println!(
        "{profiles_seen} profiles, {lifted_samples} lifted samples, {compared} samples compared with the map"
    );
    assert!(profiles_seen >= 16 && lifted_samples > 100 && compared > 1500);
}

/// Indices of the grid cells containing the coordinate `v` (two when it is a grid line inside).
fn cells(xs: &[f64], v: f64) -> Option<Vec<usize>> {
    let n = xs.len() - 1;
    let tol = 1e-9 * (xs[n] - xs[0]);
    if let Some(i) = xs.iter().position(|&c| (c - v).abs() <= tol) {
        return Some([i.wrapping_sub(1), i].into_iter().filter(|&c| c < n).collect());
    }
    xs.windows(2).position(|w| v > w[0] && v < w[1]).map(|i| vec![i])
}
