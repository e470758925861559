//! The comparison rules of the golden files: for each JSON path of a result or LCP file, how it
//! is compared ([`Rule`]: exactly, relative to its class scale with a tolerance of
//! [`super::tol`], or not at all, and why).

use super::*;

/// How one JSON leaf (or subtree) is compared.
#[derive(Debug, Clone, PartialEq)]
pub enum Rule {
    /// equal values (strings, integers, booleans, structure; floats bit for bit)
    Exact,
    /// `|fresh − golden| ≤ tol · scale`, `scale` the largest magnitude of `class` in either
    /// document
    Relative {
        /// the tolerance
        tol: f64,
        /// the scale class
        class: String,
        /// the field family the report's class table lists it under (`deflection`, `M`,
        /// `z.g`, …)
        family: String,
    },
    /// exact unless the problem (or this index) is degenerate, then not compared
    ExactUnlessDegenerate,
    /// not compared (timings, round-off diagnostics, derived lists); the reason
    Ignored(&'static str),
}

/// A path segment.
#[derive(Debug, Clone, PartialEq)]
pub(super) enum Seg {
    Key(String),
    Index(usize),
}

pub(super) fn path_string(p: &[Seg]) -> String {
    let mut s = String::new();
    for seg in p {
        match seg {
            Seg::Key(k) => {
                if !s.is_empty() {
                    s.push('.');
                }
                s.push_str(k);
            }
            Seg::Index(i) => {
                let _ = write!(s, "[{i}]");
            }
        }
    }
    s
}

pub(super) fn key_at(p: &[Seg], i: usize) -> &str {
    match p.get(i) {
        Some(Seg::Key(k)) => k,
        _ => "",
    }
}

pub(super) fn index_at(p: &[Seg], i: usize) -> Option<usize> {
    match p.get(i) {
        Some(Seg::Index(k)) => Some(*k),
        _ => None,
    }
}

/// The rule for a path of a result JSON; `u` gives the DOFs per node and the component names
/// of the `discrete` block's `u` ([`u_components`]).
pub(super) fn result_rule(p: &[Seg], u: &(usize, Vec<String>)) -> Rule {
    let rel = |class: &str| Rule::Relative { tol: tol::RESULT, class: class.into(), family: class.into() };
    match key_at(p, 0) {
        // the scene is compared as scenes/NAME.toml; a port need not echo it
        "input" => Rule::Ignored("the input echo (the scene file is compared on its own)"),
        "discrete" => match key_at(p, 1) {
            "u" => {
                let (dpn, names) = u;
                let c = index_at(p, 2).map(|i| i % (*dpn).max(1)).unwrap_or(0);
                // one class per unit, as mx, my, mxy share one: the slopes θx, θy (w_x, w_y)
                // together (a beam-like plate's θy is round-off beside its θx)
                match names.get(c).map_or("?", String::as_str) {
                    "theta_x" | "theta_y" | "w_x" | "w_y" => rel("u.slope"),
                    other => rel(&format!("u.{other}")),
                }
            }
            "r" => rel("reaction"),
            // g = T r − A u: measured against A u (with the plate in contact everywhere the
            // gaps themselves are round-off)
            "g" | "au" => rel("weighted deflection"),
            "model" => ordering_rule(&p[2..]),
            _ => Rule::Exact,
        },
        "solve" => match key_at(p, 1) {
            "seconds" => Rule::Ignored("timings (zeroed in golden files)"),
            "certificate" | "certificate_relative" | "balance" => Rule::Ignored("round-off diagnostics"),
            "pivots" => Rule::ExactUnlessDegenerate,
            // messages whose numbers are in the scene's units (their rules are tested in
            // src/run/plausibility.rs and tests/interface/calculation_document.rs)
            "warnings" => Rule::Ignored("messages, with numbers in the scene's units"),
            // the engine's own path planning and its predictions (its route and formulation are
            // compared as `solve.formulation`, `solve.lcp` and `solve.reason`)
            "plan" => Rule::Ignored("the engine's plan and predictions"),
            _ => Rule::Exact,
        },
        "summary" => match key_at(p, 1) {
            "max_deflection" | "min_deflection" => rel("deflection"),
            "max_reaction" | "min_reaction" => rel("reaction"),
            "total_load" | "total_reaction" | "support_reaction" | "pile_load" | "soil_load" => rel("force"),
            "contact_area" | "tension_area" | "plate_area" => rel("area"),
            "contact_fraction" | "tension_fraction" => rel("fraction"),
            "contact_boundary" => rel("coordinate"),
            _ => Rule::Exact,
        },
        "probes" | "profiles" => match key_at(p, 2) {
            "w" | "gap" => rel("deflection"),
            "reaction" | "reaction_mean" => rel("reaction"),
            "mx" | "my" | "mxy" => rel("moment"),
            "qx" | "qy" => {
                Rule::Relative { tol: tol::RESULT_SHEAR, class: "shear".into(), family: "shear".into() }
            }
            "x" | "y" => rel("coordinate"),
            _ => Rule::Exact,
        },
        // columns.NAME.KEY and piles.NAME.KEY (docs/scenes.md, "Columns, walls and piles")
        "columns" => match key_at(p, 2) {
            "at" | "size" => rel("coordinate"),
            "force" | "punching_load" => rel("force"),
            "moment" => rel("column moment"),
            "w" => rel("deflection"),
            "rotation" => rel("slope"),
            "mean_pressure" => rel("reaction"),
            "footprint_moments" | "face_moments" => rel("moment"),
            "punching" => match key_at(p, 3) {
                "distance" | "perimeter" => rel("coordinate"),
                "area" => rel("area"),
                "soil_reaction" | "pile_load" => rel("force"),
                _ => Rule::Exact,
            },
            _ => Rule::Exact,
        },
        "piles" => match key_at(p, 2) {
            "at" => rel("coordinate"),
            "force" => rel("force"),
            "w" => rel("deflection"),
            "utilisation" => rel("fraction"),
            "stiffness" => rel("parameter"),
            _ => Rule::Exact,
        },
        // design.* (docs/scenes.md, "Design outputs"): derived from the fields above; where a
        // maximum sits, and which pair governs, may flip between tied candidates (a symmetric
        // plate) under round-off, so only the values are compared
        "design" => match (key_at(p, 1), key_at(p, 3)) {
            (_, "at") | (_, "between") => Rule::Ignored("the place of a maximum: a tie may pick either"),
            ("wood_armer", _) => rel("moment"),
            ("bearing", _) => match key_at(p, 2) {
                "allowable" | "max_pressure" => rel("reaction"),
                "area_exceeding" => rel("area"),
                "at" => Rule::Ignored("the place of a maximum: a tie may pick either"),
                _ => rel("fraction"),
            },
            ("settlement", _) => match key_at(p, 3) {
                "difference" => rel("deflection"),
                "distance" => rel("coordinate"),
                "distortion" => rel("slope"),
                _ => Rule::Exact,
            },
            _ => Rule::Exact,
        },
        "model" if key_at(p, 1) == "half_space" => match key_at(p, 2) {
            "half_side" => rel("coordinate"),
            "rigid_settlement" | "rigid_punch_settlement" => rel("deflection"),
            "rigid_settlement_definition" => Rule::Exact,
            _ => rel("parameter"), // gamma: computed from the scene's numbers
        },
        _ => Rule::Exact,
    }
}

/// The rule for a path of an LCP document, given its layout.
pub(super) fn lcp_rule(p: &[Seg], layout: &Layout) -> Rule {
    let class_of = |v: &[String], i: Option<usize>| i.and_then(|i| v.get(i)).cloned().unwrap_or_default();
    // the block name of a class (`u_plus.w` → `u_plus`)
    let block = |c: &str| c.split('.').next().unwrap_or("").to_string();
    let rel = |tol: f64, class: String, family: String| Rule::Relative { tol, class, family };
    match key_at(p, 0) {
        "M" => rel(
            tol::LCP_DATA,
            format!("M[{}][{}]", class_of(&layout.w, index_at(p, 1)), class_of(&layout.z, index_at(p, 2))),
            "M".into(),
        ),
        "q" | "w" => {
            let c = class_of(&layout.w, index_at(p, 1));
            let t = if key_at(p, 0) == "q" { tol::LCP_DATA } else { tol::LCP_SOLUTION };
            rel(t, format!("w.{c}"), format!("{}.{}", key_at(p, 0), block(&c)))
        }
        "z" => {
            let c = class_of(&layout.z, index_at(p, 1));
            rel(tol::LCP_SOLUTION, format!("z.{c}"), format!("z.{}", block(&c)))
        }
        "basis" | "pivots" => Rule::ExactUnlessDegenerate,
        "degenerate" => Rule::Ignored("derived from z and w"),
        "model" => ordering_rule(&p[1..]),
        _ => Rule::Exact,
    }
}

/// The rule for a path inside an ordering block ([`ordering`]): geometry relative, the rest
/// exact.
pub(super) fn ordering_rule(p: &[Seg]) -> Rule {
    let rel = |class: &str| Rule::Relative { tol: tol::GEOMETRY, class: class.into(), family: class.into() };
    match key_at(p, 0) {
        "nodes" | "region" | "grid_x" | "grid_y" => rel("model.nodes"),
        "contact_weights" => rel("model.contact_weights"),
        // the zones' values as the scene gives them (relative: a port may read them in other units)
        "materials" | "element_modulus" => rel("model.materials"),
        // a pile's coupling: reference coordinates, share, stiffness and nominal area
        "piles" => match key_at(p, 2) {
            "xi" | "eta" | "share" => rel("model.piles"),
            "stiffness" => rel("model.materials"),
            "area" => rel("model.contact_weights"),
            _ => Rule::Exact,
        },
        _ => Rule::Exact,
    }
}
