//! Sample report figures from synthetic results, for looking at.
//!
//! Writes into `$TENSIONLESS_REPORT_SAMPLES` when set (e.g.
//! `TENSIONLESS_REPORT_SAMPLES=/tmp/samples cargo test --release --test interface report_samples`), else
//! into a scratch directory that is removed afterwards. Convert with
//! `rsvg-convert -f png -o x.png x.svg` to view.

use std::path::PathBuf;
use tensionless::report::contour::{contact_area, contact_boundary, signed_area};
use tensionless::report::sample::{synthetic_result, Bell};
use tensionless::report::svg::{contact_curves_svg, contact_map_svg, line_plot, Axis, Mark, Series};
use tensionless::report::{write_outputs, VertexGrid};

fn out_dir(name: &str) -> (PathBuf, bool) {
    match std::env::var_os("TENSIONLESS_REPORT_SAMPLES") {
        Some(d) => (PathBuf::from(d).join(name), true),
        None => {
            (std::env::temp_dir().join(format!("tensionless-samples-{}-{name}", std::process::id())), false)
        }
    }
}

#[test]
fn sample_run_outputs() {
    let (dir, keep) = out_dir("run");
    let _ = std::fs::remove_dir_all(&dir);
    let r = synthetic_result();
    let paths = write_outputs(&r, &dir).expect("write outputs");
    // result.json, result.vtk, contact.svg, nodes.csv, six maps and the four Wood–Armer maps
    // (no allowable: no utilisation map), a .svg and a .csv per profile (3), report.html
    assert_eq!(paths.len(), 21);
    for p in &paths {
        let text = std::fs::read_to_string(p).unwrap();
        assert!(!text.is_empty(), "{}", p.display());
    }
    // a load near the edge: the contact zone reaches the outline
    let edge = Bell { x0: 0.45, ..Bell::default() }.run_result(48, 40);
    let (edge_dir, _) = out_dir("edge");
    let _ = std::fs::remove_dir_all(&edge_dir);
    write_outputs(&edge, &edge_dir).expect("write outputs");
    if !keep {
        std::fs::remove_dir_all(&dir).unwrap();
        std::fs::remove_dir_all(&edge_dir).unwrap();
    }
}

#[test]
fn sample_study_figures() {
    let (dir, keep) = out_dir("figures");
    std::fs::create_dir_all(&dir).unwrap();
    let n = [10.0, 20.0, 40.0, 80.0, 160.0];
    let q8: Vec<f64> = n.iter().map(|v| 3.0 / (v * v) * (1.0 + 0.3 / v)).collect();
    let bfs: Vec<f64> = n.iter().map(|v| 0.5 / v).collect();
    let ref2: Vec<f64> = n.iter().map(|v| 3.0 / (v * v)).collect();
    let conv = line_plot(
        "Convergence of the central deflection (synthetic data)",
        Axis::log("elements per side"),
        Axis::log("relative error"),
        vec![
            Series::new("Mindlin Q8", &n, &q8).marker(Mark::Circle),
            Series::new("Kirchhoff BFS", &n, &bfs).marker(Mark::Square),
            Series::new("O(h²)", &n, &ref2).dashed().color("#888"),
        ],
    );
    std::fs::write(dir.join("convergence.svg"), conv).unwrap();
    let sets: Vec<(String, Vec<Vec<[f64; 2]>>)> = [0.0, 0.15, 0.3, 0.45]
        .iter()
        .map(|&x0| {
            let r = Bell { x0, ..Bell::default() }.run_result(60, 50);
            (format!("xp = {x0}"), r.summary.contact_boundary)
        })
        .collect();
    let loads = [[0.0, 0.0], [0.15, 0.0], [0.3, 0.0], [0.45, 0.0]];
    let plate = Bell::default().run_result(60, 50);
    let curves = contact_curves_svg(
        "Contact boundaries for several load positions (synthetic)",
        &plate,
        &sets,
        &loads,
    );
    std::fs::write(dir.join("contact_curves.svg"), curves).unwrap();
    if !keep {
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

/// A hand-made grid: one disc in contact, and a ring in contact around a lifted hole.
fn patches_grid() -> VertexGrid {
    let n = 41;
    let xs: Vec<f64> = (0..n).map(|i| -1.0 + 2.0 * i as f64 / (n - 1) as f64).collect();
    let mut g = VertexGrid { xs: xs.clone(), ys: xs.clone(), ..VertexGrid::default() };
    for &y in &xs {
        for &x in &xs {
            let disc = 0.3 - ((x + 0.5f64).powi(2) + y * y).sqrt();
            let r = ((x - 0.5f64).powi(2) + y * y).sqrt();
            let ring = (r - 0.15).min(0.4 - r);
            let w = disc.max(ring);
            g.w.push(w);
            g.reaction.push(100.0 * w.max(0.0));
            g.gap.push((-w).max(0.0));
            g.in_contact.push(w > 0.0);
            g.mx.push(0.0);
            g.my.push(0.0);
            g.mxy.push(0.0);
        }
    }
    g
}

#[test]
fn sample_maps_and_crowded_plot() {
    let (dir, keep) = out_dir("maps");
    std::fs::create_dir_all(&dir).unwrap();
    let mut r = synthetic_result();
    r.grid = patches_grid();
    r.plate = (2.0, 2.0);
    r.load_points = vec![[-0.5, 0.0], [0.5, 0.0]];
    r.title = "Two patches, one around a lifted hole".into();
    let loops = contact_boundary(&r.grid);
    assert_eq!(loops.len(), 3);
    assert_eq!(loops.iter().filter(|l| signed_area(l) < 0.0).count(), 1);
    let total: f64 = loops.iter().map(|l| signed_area(l)).sum();
    assert!((total - contact_area(&r.grid).0).abs() < 1e-12);
    std::fs::write(dir.join("patches.svg"), contact_map_svg(&r)).unwrap();

    let all = Bell { sink: -1e-3, ..Bell::default() }.run_result(24, 20);
    assert!(all.summary.contact_boundary.is_empty());
    assert!((all.summary.contact_fraction - 1.0).abs() < 1e-12);
    std::fs::write(dir.join("all_contact.svg"), contact_map_svg(&all)).unwrap();

    let x: Vec<f64> = (0..50).map(|i| i as f64 / 49.0 * 10.0).collect();
    let series: Vec<Series> = (0..8)
        .map(|k| {
            let a = k as f64 + 1.0;
            let y: Vec<f64> = x.iter().map(|v| (v * a * 0.2).sin() * a).collect();
            Series::new(&format!("K = {}", 10f64.powi(k)), &x, &y)
        })
        .collect();
    let crowded = line_plot(
        "Eight series: the legend moves outside",
        Axis::linear("x/a"),
        Axis::linear("w/W_r").inverted(),
        series,
    );
    std::fs::write(dir.join("crowded.svg"), crowded).unwrap();
    if !keep {
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
