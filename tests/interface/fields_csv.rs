//! Fields as tables (src/report/csv.rs): `nodes.csv` and `profile-NAME.csv` written by
//! `run --out`.
//!
//! Scene: ex33-center (Mindlin, 20 × 20, a quarter modelled) and ex33-xp25 (a half modelled).
//! Tolerance: exact for values copied from the result (the CSV numbers are written in
//! shortest round-trip form); 1e-12 relative where the grid's vertex average and the probe's
//! point evaluation average the same element fields in a different order.

use tensionless::report::csv::{nodes_csv, profile_csv};
use tensionless::run::run;
use tensionless::scene::{examples, Scene};

fn parse(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines.map(|l| l.split(',').map(|c| c.parse::<f64>().unwrap()).collect()).collect();
    (header, rows)
}

// Goal: nodes.csv has the documented columns (qx, qy for Mindlin), one row per vertex, and its
// values at a vertex are those of a probe there (w, moments, shear forces, contact flag).
#[test]
fn nodes_csv_rows_are_the_vertex_fields_and_match_the_probes() {
    for name in ["ex33-center", "ex33-xp25"] {
        let scene = Scene::from_toml_str(examples::get(name).unwrap()).unwrap();
        let r = run(&scene).unwrap();
        let (header, rows) = parse(&nodes_csv(&r.grid));
        // then the design fields: the Wood–Armer moments (no allowable in these scenes)
        assert_eq!(
            header,
            [
                "x",
                "y",
                "w",
                "reaction",
                "gap",
                "contact",
                "mx",
                "my",
                "mxy",
                "qx",
                "qy",
                "mx_bottom",
                "my_bottom",
                "mx_top",
                "my_top"
            ]
        );
        assert_eq!(rows.len(), r.grid.len());
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(row[2], r.grid.w[k]);
            assert_eq!(row[3], r.grid.reaction[k]);
            assert_eq!(row[5], f64::from(u8::from(r.grid.in_contact[k])));
        }
        let mut matched = 0;
        for p in scene.probes.iter() {
            // the probes that sit on a vertex (the load probe of ex33-xp25 lies mid-element)
            let Some(row) = rows.iter().find(|row| row[0] == p.x && row[1] == p.y) else {
                continue;
            };
            matched += 1;
            let q = &r.probes[&p.name];
            let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-12 * scale.max(f64::MIN_POSITIVE);
            let mscale = r.grid.mx.iter().chain(&r.grid.my).fold(0.0f64, |m, v| m.max(v.abs()));
            let qscale = r.grid.qx.iter().chain(&r.grid.qy).fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(close(row[2], q.w, r.summary.max_deflection.abs()), "{name} {}: w", p.name);
            assert!(close(row[6], q.mx, mscale) && close(row[7], q.my, mscale), "{name} {}: moments", p.name);
            assert!(close(row[8], q.mxy, mscale), "{name} {}: mxy {} vs {}", p.name, row[8], q.mxy);
            assert!(close(row[9], q.qx.unwrap(), qscale), "{name} {}: qx {} vs {:?}", p.name, row[9], q.qx);
            assert!(close(row[10], q.qy.unwrap(), qscale), "{name} {}: qy {} vs {:?}", p.name, row[10], q.qy);
        }
        assert!(matched >= 1, "{name}: no probe on a vertex");
    }
}

// Goal: a profile's CSV is its JSON values plus the arc length and the contact flag of a probe
// at each point; the shear columns are there when the element gives shear forces (Mindlin, and
// the Kirchhoff BFS element's third derivatives), as for the probes' qx, qy.
#[test]
fn profile_csv_has_arc_length_contact_flag_and_the_json_values() {
    let scene = Scene::from_toml_str(examples::get("ex33-center").unwrap()).unwrap();
    let r = run(&scene).unwrap();
    let p = &r.profiles["x-axis"];
    let (header, rows) = parse(&profile_csv(p));
    assert_eq!(header, ["s", "x", "y", "w", "reaction", "gap", "contact", "mx", "my", "mxy", "qx", "qy"]);
    assert_eq!(rows.len(), p.x.len());
    let length = (p.x[p.x.len() - 1] - p.x[0]).hypot(p.y[p.y.len() - 1] - p.y[0]);
    assert!((rows.last().unwrap()[0] - length).abs() <= 1e-14 * length);
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row[3], p.w[i]);
        assert_eq!(row[5], p.gap[i]);
        assert_eq!(row[9], p.mxy[i]);
    }
    // the centre (in contact) and the ends (lifted) of the x axis
    let mid = rows.len() / 2;
    assert_eq!((rows[mid][6], rows[0][6]), (1.0, 0.0));
    let k = Scene::from_toml_str(examples::get("ex32-point-g300").unwrap()).unwrap();
    let rk = run(&k).unwrap();
    let has_shear = rk.probes.values().all(|q| q.qx.is_some());
    let (header, _) = parse(&profile_csv(rk.profiles.values().next().unwrap()));
    assert_eq!(header.len(), if has_shear { 12 } else { 10 }, "{header:?}");
    // (and the four Wood–Armer columns)
    assert_eq!(parse(&nodes_csv(&rk.grid)).0.len(), if has_shear { 15 } else { 13 });
}
