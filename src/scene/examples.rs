//! Built-in scenes: the examples of the paper's §3, embedded from `examples/scenes/*.toml`.
//! Each file's comments say where its data come from and which choices were made.
//!
//! ```
//! use tensionless::scene::{examples, Scene};
//!
//! let text = examples::get(examples::DEFAULT).unwrap();
//! let scene = Scene::from_toml_str(text).unwrap();
//! assert_eq!(scene.foundation.modulus, 0.082944); // the paper's k = K a⁴/D = 1000
//! for (name, _description) in examples::list() {
//!     assert!(Scene::from_toml_str(examples::get(name).unwrap()).is_ok());
//! }
//! ```

/// Name of the default built-in scene (paper §3.3, central point load).
pub const DEFAULT: &str = "ex33-center";

/// (name, description, TOML text), in presentation order.
const SCENES: &[(&str, &str, &str)] = &[
    (
        "ex33-center",
        "§3.3: free square plate (side 1, Mindlin) on tensionless Winkler k = K a⁴/D = 1000 (a = half side), central point load",
        include_str!("../../examples/scenes/ex33-center.toml"),
    ),
    (
        "ex33-xp25",
        "§3.3: as ex33-center, point load at x_p = 0.25 (x = 0.125, a = half side)",
        include_str!("../../examples/scenes/ex33-xp25.toml"),
    ),
    (
        "ex33-xp50",
        "§3.3: as ex33-center, point load at x_p = 0.50 (x = 0.25, a = half side)",
        include_str!("../../examples/scenes/ex33-xp50.toml"),
    ),
    (
        "ex33-xp75",
        "§3.3: as ex33-center, point load at x_p = 0.75 (x = 0.375, a = half side)",
        include_str!("../../examples/scenes/ex33-xp75.toml"),
    ),
    (
        "ex33-xp90",
        "§3.3: as ex33-center, point load at x_p = 0.90 (x = 0.45, a = half side)",
        include_str!("../../examples/scenes/ex33-xp90.toml"),
    ),
    (
        "ex31",
        "§3.1: simply supported beam-like plate 10 x 1 on tensionless Winkler K = 71.68, \
         antisymmetric end moments M = 100",
        include_str!("../../examples/scenes/ex31.toml"),
    ),
    (
        "ex32-uniform-g0.03",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 0.03, uniform load",
        include_str!("../../examples/scenes/ex32-uniform-g0.03.toml"),
    ),
    (
        "ex32-uniform-g3",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 3.016, uniform load",
        include_str!("../../examples/scenes/ex32-uniform-g3.toml"),
    ),
    (
        "ex32-uniform-g30",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 30.16, uniform load",
        include_str!("../../examples/scenes/ex32-uniform-g30.toml"),
    ),
    (
        "ex32-uniform-g300",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 300, uniform load",
        include_str!("../../examples/scenes/ex32-uniform-g300.toml"),
    ),
    (
        "ex32-uniform-g3016",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 3016, uniform load",
        include_str!("../../examples/scenes/ex32-uniform-g3016.toml"),
    ),
    (
        "ex32-point-g0.03",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 0.03, central point load",
        include_str!("../../examples/scenes/ex32-point-g0.03.toml"),
    ),
    (
        "ex32-point-g3",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 3.016, central point load",
        include_str!("../../examples/scenes/ex32-point-g3.toml"),
    ),
    (
        "ex32-point-g30",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 30.16, central point load",
        include_str!("../../examples/scenes/ex32-point-g30.toml"),
    ),
    (
        "ex32-point-g300",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 300, central point load",
        include_str!("../../examples/scenes/ex32-point-g300.toml"),
    ),
    (
        "ex32-point-g3016",
        "§3.2: Kirchhoff square plate on a tensionless half-space, gamma = 3016, central point load",
        include_str!("../../examples/scenes/ex32-point-g3016.toml"),
    ),
    (
        "raft-l",
        "real geometry: L-shaped raft (12 m, 6 m arms), four columns and a floor load, free edges, \
         tensionless Winkler, graded mesh.size = 0.25 m",
        include_str!("../../examples/scenes/raft-l.toml"),
    ),
    (
        "raft-opening",
        "real geometry: 20 × 12 m raft with a lift-pit opening in a thickened core zone, two soils, \
         tensionless Winkler, graded mesh refined at the core",
        include_str!("../../examples/scenes/raft-opening.toml"),
    ),
    (
        "piled-raft",
        "piled raft 12 × 12 m on soft clay and 9 compression-only piles, four columns with a wind \
         case and a wall; the wind combination lifts the west piles off",
        include_str!("../../examples/scenes/piled-raft.toml"),
    ),
];

const LIST: &[(&str, &str)] = &{
    let mut out = [("", ""); SCENES.len()];
    let mut i = 0;
    while i < SCENES.len() {
        out[i] = (SCENES[i].0, SCENES[i].1);
        i += 1;
    }
    out
};

/// Every built-in scene as (name, one-line description), in presentation order.
pub fn list() -> &'static [(&'static str, &'static str)] {
    LIST
}

/// The TOML text of the built-in scene `name`, if there is one.
pub fn get(name: &str) -> Option<&'static str> {
    SCENES.iter().find(|s| s.0 == name).map(|s| s.2)
}
