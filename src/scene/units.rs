//! The optional `[units]` table: names of the scene's length and force units, used only to
//! label outputs (axes, colour bars, tables, summary lines). The engine itself is unit-free:
//! every number of a scene is in one consistent system that the user chooses (docs/scenes.md,
//! "Units"); the names change no number.
//!
//! From the two base names the labels of every reported quantity follow:
//!
//! | quantity | dimension | with `length = "m"`, `force = "kN"` |
//! |---|---|---|
//! | deflection, gap, coordinates | L | `m` |
//! | contact area | L² | `m²` |
//! | force, total load | F | `kN` |
//! | contact pressure | F/L² | `kN/m²` |
//! | bending and twisting moments (per unit width) | F·L/L | `kN·m/m` |
//! | transverse shear (per unit width) | F/L | `kN/m` |
//!
//! Without the table (or with a key left out) the labels carry no unit, as before.

use serde::{Deserialize, Serialize};
use toml::de::{DeTable, DeValue};

use super::SceneError;

/// Allowed keys of `[units]`.
pub const UNITS_KEYS: &[&str] = &["length", "force"];

/// Longest unit name, in characters.
pub const MAX_UNIT_CHARS: usize = 16;

/// Unit names for labels (`[units]`); empty strings when not given.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Units {
    /// length unit, e.g. `m`
    #[serde(skip_serializing_if = "String::is_empty")]
    pub length: String,
    /// force unit, e.g. `kN`
    #[serde(skip_serializing_if = "String::is_empty")]
    pub force: String,
}

impl Units {
    /// Units named `length` and `force`.
    pub fn new(length: &str, force: &str) -> Units {
        Units { length: length.into(), force: force.into() }
    }

    /// True when no unit is named (the labels carry none).
    pub fn is_empty(&self) -> bool {
        self.length.is_empty() && self.force.is_empty()
    }

    /// `F^a · L^b` written from the names, or "" when a needed name is missing.
    fn compose(&self, force: bool, length_power: i32) -> String {
        let l = &self.length;
        let f = &self.force;
        if (force && f.is_empty()) || (length_power != 0 && l.is_empty()) {
            return String::new();
        }
        let lp = |p: i32| match p {
            1 => l.clone(),
            2 => format!("{l}²"),
            3 => format!("{l}³"),
            4 => format!("{l}⁴"),
            _ => format!("{l}^{p}"),
        };
        match (force, length_power) {
            (false, p) => lp(p),
            (true, 0) => f.clone(),
            (true, p) if p > 0 => format!("{f}·{}", lp(p)),
            (true, p) => format!("{f}/{}", lp(-p)),
        }
    }

    /// The unit of a quantity by name: `length`, `area`, `force`, `pressure`, `moment`, `shear`
    /// (force per length), `modulus` (force/length³, a subgrade modulus), `stiffness`
    /// (force/length, a pile's), `force·length` (a column's base moment), `density`
    /// (force·s²/length⁴, mass per volume in the units' own mass) and `acceleration`
    /// (length/s²) (anything else: none). "" when the needed names are not given.
    pub fn of(&self, quantity: &str) -> String {
        match quantity {
            "length" => self.compose(false, 1),
            "area" => self.compose(false, 2),
            "force" => self.compose(true, 0),
            "pressure" => self.compose(true, -2),
            "shear" | "stiffness" => self.compose(true, -1),
            "modulus" => self.compose(true, -3),
            "force·length" => self.compose(true, 1),
            "density" => match self.compose(true, -4) {
                u if u.is_empty() => u,
                u => u.replacen('/', "·s²/", 1),
            },
            "acceleration" => match self.compose(false, 1) {
                u if u.is_empty() => u,
                u => format!("{u}/s²"),
            },
            "moment" => {
                if self.force.is_empty() || self.length.is_empty() {
                    String::new()
                } else {
                    format!("{}·{}/{}", self.force, self.length, self.length)
                }
            }
            _ => String::new(),
        }
    }

    /// `label [unit]`, or `label` alone when the unit is not named.
    pub fn label(&self, label: &str, quantity: &str) -> String {
        match self.of(quantity) {
            u if u.is_empty() => label.to_string(),
            u => format!("{label} [{u}]"),
        }
    }

    /// ` unit` (with a leading space) after a printed value, or "".
    pub fn suffix(&self, quantity: &str) -> String {
        match self.of(quantity) {
            u if u.is_empty() => String::new(),
            u => format!(" {u}"),
        }
    }

    /// The `[units]` table as scene-file text (empty when no unit is named).
    pub fn to_toml(&self) -> String {
        if self.is_empty() {
            return String::new();
        }
        let mut s = String::from("\n[units]\n");
        for (k, v) in [("length", &self.length), ("force", &self.force)] {
            if !v.is_empty() {
                s.push_str(&format!("{k} = {}\n", super::write::fmt_str(v)));
            }
        }
        s
    }

    /// Checks the names of a scene built in code (the same rules as the file).
    pub fn validate(&self) -> Result<(), SceneError> {
        for (k, v) in [("length", &self.length), ("force", &self.force)] {
            if let Err(m) = check_name(v, true) {
                return Err(SceneError::new(format!("units.{k}"), v.as_str(), m));
            }
        }
        Ok(())
    }
}

fn check_name(v: &str, allow_empty: bool) -> Result<(), String> {
    if v.is_empty() && !allow_empty {
        return Err("a unit name must not be empty (leave the key out for no unit)".into());
    }
    if v.chars().count() > MAX_UNIT_CHARS {
        return Err(format!("a unit name has at most {MAX_UNIT_CHARS} characters"));
    }
    if v.chars().any(|c| c.is_control()) {
        return Err("a unit name must not contain control characters".into());
    }
    if v.trim() != v {
        return Err("a unit name must not start or end with spaces".into());
    }
    Ok(())
}

/// 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    text.get(..offset.min(text.len())).map_or(1, |t| t.matches('\n').count() + 1)
}

/// Reads the `[units]` table of a scene file's text (already known to be valid TOML): absent →
/// no units; each key must be one of [`UNITS_KEYS`] with a string value (non-empty, at most
/// [`MAX_UNIT_CHARS`] characters, no control characters). Errors name `units.KEY`, the value as
/// written and its line.
pub(crate) fn parse_units(text: &str) -> Result<Units, SceneError> {
    let Ok(doc) = DeTable::parse(text) else {
        return Ok(Units::default());
    };
    let Some((k, v)) = doc.get_ref().get_key_value("units") else {
        return Ok(Units::default());
    };
    let written =
        |span: std::ops::Range<usize>| text.get(span).unwrap_or("").chars().take(80).collect::<String>();
    let DeValue::Table(t) = v.get_ref() else {
        return Err(SceneError::new(
            "units",
            written(v.span()),
            "expected a table ([units] with length = \"…\", force = \"…\")",
        )
        .at_line(line_of(text, k.span().start)));
    };
    let mut entries: Vec<_> = t.iter().collect();
    entries.sort_by_key(|(k, _)| k.span().start);
    let mut units = Units::default();
    for (key, value) in entries {
        let name: &str = key.get_ref().as_ref();
        let line = line_of(text, key.span().start);
        let err =
            |m: String| SceneError::new(format!("units.{name}"), written(value.span()), m).at_line(line);
        let slot = match name {
            "length" => &mut units.length,
            "force" => &mut units.force,
            _ => {
                return Err(err(format!(
                    "unknown key `{name}` in [units]; allowed keys: {}",
                    UNITS_KEYS.join(", ")
                )))
            }
        };
        let DeValue::String(s) = value.get_ref() else {
            return Err(err("expected a string, e.g. length = \"m\" or force = \"kN\"".into()));
        };
        check_name(s.as_ref(), false).map_err(err)?;
        *slot = s.to_string();
    }
    Ok(units)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_compose_from_the_base_names() {
        let u = Units::new("m", "kN");
        assert_eq!(u.label("w", "length"), "w [m]");
        assert_eq!(u.of("pressure"), "kN/m²");
        assert_eq!(u.of("moment"), "kN·m/m");
        assert_eq!(u.of("shear"), "kN/m");
        assert_eq!(u.of("area"), "m²");
        assert_eq!(u.suffix("force"), " kN");
        let none = Units::default();
        assert_eq!(none.label("w", "length"), "w");
        assert_eq!(none.suffix("pressure"), "");
        // a missing base name leaves the derived units out
        assert_eq!(Units::new("m", "").of("pressure"), "");
        assert_eq!(Units::new("m", "").of("length"), "m");
    }

    #[test]
    fn parsing_and_refusals() {
        let ok = "schema = 1\n[units]\nlength = \"m\"\nforce = \"kN\"\n";
        assert_eq!(parse_units(ok).unwrap(), Units::new("m", "kN"));
        assert_eq!(parse_units("schema = 1\n").unwrap(), Units::default());
        let e = parse_units("schema = 1\n[units]\nlength = 1\n").unwrap_err();
        assert_eq!((e.key.as_str(), e.value.as_str(), e.line), ("units.length", "1", Some(3)));
        let e = parse_units("schema = 1\n[units]\ntime = \"s\"\n").unwrap_err();
        assert_eq!(e.key, "units.time");
        assert!(e.message.contains("allowed keys: length, force"), "{}", e.message);
        let e = parse_units("schema = 1\n[units]\nforce = \"\"\n").unwrap_err();
        assert_eq!(e.key, "units.force");
        let e = parse_units("schema = 1\nunits = \"m\"\n").unwrap_err();
        assert_eq!((e.key.as_str(), e.line), ("units", Some(2)));
        let long = format!("schema = 1\n[units]\nforce = \"{}\"\n", "k".repeat(17));
        assert!(parse_units(&long).is_err());
    }
}
