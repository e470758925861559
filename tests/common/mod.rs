//! Helpers shared by the integration tests.
#![allow(dead_code)]

use tensionless::scene::Scene;

#[path = "proptest_config.rs"]
mod proptest_config_def;
#[allow(unused_imports)] // used by the interface binary's reader fuzz only
pub use proptest_config_def::proptest_config;

/// Parse a scene from TOML, panicking with the error (tests only).
pub fn scene(text: &str) -> Scene {
    Scene::from_toml_str(text).unwrap_or_else(|e| panic!("test scene does not parse: {e}\n{text}"))
}

/// Relative difference |a − b| / max(|b|, floor).
pub fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

/// max_i |a_i − b_i| / max(‖b‖∞, floor)
pub fn rel_vec(a: &[f64], b: &[f64], floor: f64) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(floor);
    a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
}

/// A free square plate on a tensionless Winkler foundation (the paper's §3.3 plate), with the
/// given loads block, mesh and options — used by several tests.
pub fn ex33(nx: usize, theory: &str, extra: &str, loads: &str) -> String {
    format!(
        r#"
schema = 1
title = "test plate"
[plate]
theory = "{theory}"
lx = 1.0
ly = 1.0
thickness = 0.018
young = 10.0
poisson = 0.25
[mesh]
nx = {nx}
ny = {nx}
{extra}
[foundation]
model = "winkler"
modulus = 0.082944
{loads}
[[probe]]
name = "centre"
x = 0.0
y = 0.0
[[probe]]
name = "off"
x = 0.3
y = -0.2
[[profile]]
name = "x-axis"
from = [-0.5, 0.0]
to = [0.5, 0.0]
points = 21
[[profile]]
name = "diagonal"
from = [-0.5, -0.5]
to = [0.5, 0.5]
points = 21
"#
    )
}

/// A simply supported square plate (side 1, D = 1, ν = 0.3) under a uniform load q = 1 on a
/// bilateral Winkler foundation k̄ = K L⁴/D (none when k̄ = 0), n × n elements, a probe at the
/// centre: the Navier series is exact (`analytical::navier`).
pub fn navier_scene(theory: &str, n: usize, kbar: f64, t: f64) -> String {
    // D = E t³ / (12 (1 − ν²)) = 1  →  E = 12 (1 − ν²) / t³
    let nu: f64 = 0.3;
    let e = 12.0 * (1.0 - nu * nu) / t.powi(3);
    let foundation = if kbar > 0.0 {
        format!("model = \"winkler\"\nmodulus = {kbar:e}\ncontact = \"bilateral\"")
    } else {
        "model = \"none\"".to_string()
    };
    let supports: String = ["x-", "x+", "y-", "y+"]
        .iter()
        .map(|e| format!("[[support]]\nedge = \"{e}\"\nkind = \"simple\"\n"))
        .collect();
    format!(
        r#"schema = 1
title = "Navier check"
[plate]
theory = "{theory}"
lx = 1.0
ly = 1.0
thickness = {t:e}
young = {e:e}
poisson = {nu}
[mesh]
nx = {n}
ny = {n}
[foundation]
{foundation}
{supports}
[[load]]
kind = "uniform"
pressure = 1.0
[[probe]]
name = "centre"
x = 0.0
y = 0.0
"#
    )
}
