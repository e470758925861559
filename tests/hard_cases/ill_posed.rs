// Ill-posed scenes: each a typed error with a plain message, a non-zero exit from the CLI, and
// no output directory.
//
// SOURCE/GOAL: issue 6 item 4 — net uplift on a free plate; couple-only loads (no net force);
//              a downward load plus a couple whose resultant lies outside the plate (no
//              compressive reaction inside the plate balances it); a free plate with no
//              foundation; a foundation of zero stiffness (Winkler and half-space) under an
//              unsupported plate.
// MESH:        Q8 8 × 8 (§3.3 plate, k = 1000).
// EXPECTED:    Error::IllPosed for the first three (the engine: run.rs net-uplift check, or
//              the existence test of formulation::existence, before any LCP);
//              Error::Scene naming the key for the last three (refused at validation).

use crate::support::*;
use std::process::Command;
use tensionless::scene::{Edge, Foundation, Load, Scene, Symmetry, Theory};
use tensionless::Error;

fn plate(loads: &[Load]) -> Scene {
    free_plate(Theory::Mindlin, 8, 0.018, 1e3, Symmetry::Auto, loads)
}

enum Expect {
    IllPosed(&'static str),
    Scene(&'static str, &'static str),
}

fn cases() -> Vec<(&'static str, Scene, Expect)> {
    let mut no_foundation = plate(&[Load::point(0.0, 0.0, 1.0)]);
    no_foundation.foundation = Foundation::none();
    let mut zero_k = plate(&[Load::point(0.0, 0.0, 1.0)]);
    zero_k.foundation.modulus = 0.0;
    let mut zero_e = plate(&[Load::point(0.0, 0.0, 1.0)]);
    zero_e.foundation = Foundation::half_space(0.0, 0.2);
    vec![
        ("net uplift", plate(&[Load::point(0.1, 0.0, -1.0)]), Expect::IllPosed("net uplift")),
        (
            "uplift outweighs a downward load",
            plate(&[Load::uniform(1.0), Load::point(0.0, 0.0, -1.5)]),
            Expect::IllPosed("net uplift"),
        ),
        (
            "couple only (edge moments, no net force)",
            plate(&[Load::edge_moment(Edge::XMinus, 1.0), Load::edge_moment(Edge::XPlus, -1.0)]),
            Expect::IllPosed("no net vertical force"),
        ),
        (
            "resultant outside the plate (P + couple)",
            plate(&[
                Load::point(0.4, 0.0, 1.0),
                Load::edge_moment(Edge::XMinus, 2.0),
                Load::edge_moment(Edge::XPlus, -2.0),
            ]),
            Expect::IllPosed("no compressive contact pressure of this mesh can balance the loads"),
        ),
        ("free plate, no foundation", no_foundation, Expect::Scene("foundation.model", "no equilibrium")),
        ("zero Winkler modulus", zero_k, Expect::Scene("foundation.modulus", "> 0")),
        ("zero half-space modulus", zero_e, Expect::Scene("foundation.young", "> 0")),
    ]
}

#[test]
fn ill_posed_scenes_are_typed_errors() {
    for (name, s, expect) in cases() {
        let e = match tensionless::run::analyse(&s) {
            Ok(a) => panic!(
                "{name}: expected an error, got a solution (total load {:.3e}, relative certificate {:?})",
                a.system.total_load, a.relative
            ),
            Err(e) => e,
        };
        let text = e.to_string();
        match (&e, &expect) {
            (Error::IllPosed(_), Expect::IllPosed(words)) => {
                assert!(text.contains(words), "{name}: {text}")
            }
            (Error::Scene(se), Expect::Scene(key, words)) => {
                assert_eq!(se.key, *key, "{name}: {text}");
                assert!(text.contains(words), "{name}: {text}");
            }
            _ => panic!("{name}: wrong error variant: {e:?}"),
        }
        println!("| ill-posed: {name} | {} |", text.replace('|', "/"));
    }
}

#[test]
fn ill_posed_scenes_exit_non_zero_without_output() {
    let dir = std::env::temp_dir().join(format!("tensionless-hard-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (i, (name, s, expect)) in cases().into_iter().enumerate() {
        let scene = dir.join(format!("s{i}.toml"));
        std::fs::write(&scene, s.to_toml_string()).unwrap();
        let out_dir = dir.join(format!("out{i}"));
        let out = Command::new(env!("CARGO_BIN_EXE_tensionless"))
            .arg("run")
            .arg(&scene)
            .arg("--out")
            .arg(&out_dir)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{name}: exit status {:?}", out.status);
        let words = match expect {
            Expect::IllPosed(w) => w,
            Expect::Scene(key, _) => key,
        };
        assert!(err.contains(words), "{name}: stderr lacks {words:?}: {err}");
        assert!(
            !out_dir.exists() || std::fs::read_dir(&out_dir).unwrap().next().is_none(),
            "{name}: output files written on failure"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
