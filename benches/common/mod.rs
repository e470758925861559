//! Scenes and settings shared by the benchmarks.
use tensionless::scene::{examples, Contact, Scene, Symmetry};

/// A comma-separated list of sizes from the environment variable `key`, else `default`.
pub fn env_list(key: &str, default: &str) -> Vec<usize> {
    std::env::var(key)
        .unwrap_or_else(|_| default.into())
        .split(',')
        .filter_map(|s| s.trim().parse().ok())
        .collect()
}

/// The paper's example 3.3 (free plate, central load), full plate meshed n × n, no probes or
/// profiles.
pub fn ex33(n: usize, contact: Contact) -> Scene {
    let mut s = Scene::from_toml_str(examples::get("ex33-center").expect("built-in")).expect("valid");
    s.mesh.nx = n;
    s.mesh.ny = n;
    s.mesh.symmetry = Symmetry::None;
    s.foundation.contact = contact;
    s.probes.clear();
    s.profiles.clear();
    s
}
