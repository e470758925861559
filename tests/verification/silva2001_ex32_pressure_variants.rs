// Silva, Silveira & Gonçalves (2001), §3.2, Tables 2 and 3 with the three pressure
// discretizations of docs/method/foundations.md §6 (issue 11, item 3).
//
// TEST GOAL: run Tables 2 (Mx/P at the centre, uniform load) and 3 (My/P at the edge on the x
//            axis, central point load) with `foundation.pressure` = "bilinear" (the default,
//            eq. 19), "constant" (one pressure per element, Galerkin) and "constant-collocation"
//            (one per element, collocated at the centres), on the paper's mesh and converged, and
//            say which variant reproduces the paper: on the paper's mesh the collocated constant
//            pressure is within 3 % of Table 2 for γ = 3.016 and 30.16 (asserted), the two
//            Galerkin variants are not (4–10 % high).
// MESH:      the paper's: 36 elements on the quarter (12 × 12 full, BFS Kirchhoff); converged:
//            48 × 48 (the `#[ignore]`d table).
// PARAMETERS: the built-in scenes ex32-{uniform,point}-g{3,30,3016} (VALIDATION.md §4).
// TOLERANCE: 3 % against the paper's printed Table 2 values (the criterion; the paper
//            prints 3 digits and agrees with Hu & Hartley to 2.4–2.8 %). Measured: −2.5 % and
//            −1.6 %. Table 3 is printed, not asserted: at γ = 30.16 no variant comes within 6 %
//            (all give 0.0444–0.0447 on the paper's mesh against 0.042).

use tensionless::scene::{examples, Pressure, Scene};

fn ex32(kind: &str, tag: &str, n: usize, pressure: Pressure) -> Scene {
    let mut s = Scene::from_toml_str(examples::get(&format!("ex32-{kind}-g{tag}")).unwrap()).unwrap();
    s.mesh.nx = n;
    s.mesh.ny = n;
    s.foundation = s.foundation.clone().with_pressure(pressure);
    s
}

fn value(kind: &str, tag: &str, n: usize, pressure: Pressure) -> f64 {
    let r = tensionless::run::run(&ex32(kind, tag, n, pressure)).expect("ex32 runs and is certified");
    let p = r.summary.total_load;
    if kind == "uniform" {
        r.probes["centre"].mx / p
    } else {
        r.probes["edge-x-axis"].my / p
    }
}

/// (kind, γ tag, paper's value)
const ROWS: [(&str, &str, f64); 6] = [
    ("uniform", "3", 0.0221),
    ("uniform", "30", 0.0147),
    ("uniform", "3016", 0.0002),
    ("point", "3", 0.073),
    ("point", "30", 0.042),
    ("point", "3016", 0.012),
];
const VARIANTS: [Pressure; 3] = [Pressure::Bilinear, Pressure::Constant, Pressure::ConstantCollocation];

fn table(meshes: &[usize]) -> Vec<Vec<Vec<f64>>> {
    print!("\n| table | γ | paper |");
    for p in VARIANTS {
        for n in meshes {
            print!(" {p} {n} |");
        }
    }
    println!();
    let mut out = Vec::new();
    for (kind, tag, paper) in ROWS {
        print!("| {} | {tag} | {paper} |", if kind == "uniform" { "2" } else { "3" });
        let mut row = Vec::new();
        for p in VARIANTS {
            let v: Vec<f64> = meshes.iter().map(|&n| value(kind, tag, n, p)).collect();
            for x in &v {
                print!(" {x:.5} ({:+.1} %) |", 100.0 * (x / paper - 1.0));
            }
            row.push(v);
        }
        println!();
        out.push(row);
    }
    out
}

#[test]
fn silva2001_ex32_tables_2_and_3_pressure_variants_paper_mesh() {
    let t = table(&[12]);
    for (row, (kind, tag, paper)) in t.iter().zip(ROWS) {
        if kind == "uniform" && tag != "3016" {
            let coll = row[2][0];
            assert!(
                (coll / paper - 1.0).abs() < 0.03,
                "Table 2 γ {tag}: collocation {coll} vs the paper's {paper}"
            );
            for (v, name) in [(row[0][0], "bilinear"), (row[1][0], "constant")] {
                assert!(
                    v / paper - 1.0 > 0.03,
                    "Table 2 γ {tag}: {name} {v} is not 3 % above the paper's {paper}"
                );
            }
        }
    }
}

/// The same on the converged mesh too (about a minute in release):
/// `cargo test --release --test verification -- --ignored pressure_variants_converged --nocapture`.
#[test]
#[ignore]
fn silva2001_ex32_tables_2_and_3_pressure_variants_converged() {
    let t = table(&[12, 48]);
    // converged, the three variants agree to 3 % (Table 2: 2.8 % at γ = 3.016 on 48, all three
    // still O(h) from their common limit 0.0252) and 1 % (Table 3: 0.8 % at γ = 3.016)
    for (row, (kind, tag, _)) in t.iter().zip(ROWS) {
        let vals: Vec<f64> = row.iter().map(|v| v[1]).collect();
        let (lo, hi) = vals.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        let tol = if kind == "uniform" { 0.03 } else { 0.01 };
        assert!(hi / lo - 1.0 < tol, "{kind} γ {tag}: the variants disagree on 48: {vals:?}");
    }
}
