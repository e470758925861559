//! Setting one numeric key of a scene: `--set KEY=V1,V2,…` or `--set KEY=START:STOP:COUNT`.
//!
//! A key is the dotted path of docs/scenes.md's error messages (`foundation.modulus`,
//! `load[0].x`, `mesh.nx`, `case[1].load[0].force`). The scene is written as TOML
//! ([`Scene::to_toml_string`]), the value is put at the key (an integer key such as `mesh.nx`
//! takes integral values only), and the text is parsed and validated again, so a swept value is
//! checked exactly as if it had been written in the file. `START:STOP:COUNT` is
//! `START + i (STOP − START)/(COUNT − 1)`, i = 0…COUNT−1 (both ends included, COUNT ≥ 2).

use crate::scene::{Scene, SceneError};
use toml::{Table, Value};

/// One swept key and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepKey {
    /// the dotted key
    pub key: String,
    /// the values, in order
    pub values: Vec<f64>,
}

fn bad(arg: &str, message: impl Into<String>) -> SceneError {
    SceneError::new("--set", arg, message)
}

/// Parses `KEY=V1,V2,…` or `KEY=START:STOP:COUNT`.
pub fn parse_set(arg: &str) -> Result<SweepKey, SceneError> {
    let (key, list) =
        arg.split_once('=').ok_or_else(|| bad(arg, "expected KEY=V1,V2,… or KEY=START:STOP:COUNT"))?;
    let key = key.trim();
    if key.is_empty() {
        return Err(bad(arg, "the key is empty"));
    }
    let num = |s: &str| -> Result<f64, SceneError> {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(arg, format!("`{}` is not a finite number", s.trim())))
    };
    let values = if list.contains(':') {
        let parts: Vec<&str> = list.split(':').collect();
        let [a, b, n] = parts.as_slice() else {
            return Err(bad(arg, "a range is START:STOP:COUNT"));
        };
        let (a, b) = (num(a)?, num(b)?);
        let n: usize = n
            .trim()
            .parse()
            .ok()
            .filter(|&n| (2..=10_000).contains(&n))
            .ok_or_else(|| bad(arg, "COUNT must be an integer between 2 and 10000"))?;
        (0..n).map(|i| if i + 1 == n { b } else { a + (b - a) * i as f64 / (n - 1) as f64 }).collect()
    } else {
        list.split(',').map(num).collect::<Result<Vec<_>, _>>()?
    };
    if values.is_empty() {
        return Err(bad(arg, "no values"));
    }
    Ok(SweepKey { key: key.to_string(), values })
}

/// `name` or `name[i]`.
fn segment(s: &str) -> Option<(&str, Option<usize>)> {
    match s.split_once('[') {
        None => (!s.is_empty()).then_some((s, None)),
        Some((name, rest)) => {
            let i = rest.strip_suffix(']')?.parse().ok()?;
            (!name.is_empty()).then_some((name, Some(i)))
        }
    }
}

/// Puts `value` at the dotted `key` of the TOML table (the leaf may be new in an existing
/// table; every table and array element on the way must exist).
fn set(table: &mut Table, key: &str, value: f64) -> Result<(), String> {
    let parts: Vec<&str> = key.split('.').collect();
    let mut t = table;
    for (n, part) in parts.iter().enumerate() {
        let (name, index) = segment(part).ok_or_else(|| format!("`{part}` is not a key or key[index]"))?;
        let last = n + 1 == parts.len();
        if last && index.is_none() {
            let v = match t.get(name) {
                Some(Value::Integer(_)) => {
                    if value.fract() != 0.0 || value.abs() > 9.0e15 {
                        return Err(format!("`{key}` is an integer key; {value} is not an integer"));
                    }
                    Value::Integer(value as i64)
                }
                Some(Value::Float(_)) | None => Value::Float(value),
                Some(_) => return Err(format!("`{key}` is not a numeric key")),
            };
            t.insert(name.to_string(), v);
            return Ok(());
        }
        let entry = t.get_mut(name).ok_or_else(|| format!("the scene has no `{name}` (in `{key}`)"))?;
        if let (true, Some(i), Value::Array(a)) = (last, index, &mut *entry) {
            return match a.get_mut(i) {
                Some(slot @ (Value::Float(_) | Value::Integer(_))) => {
                    *slot = Value::Float(value);
                    Ok(())
                }
                _ => Err(format!("`{name}[{i}]` is not a number of the scene (in `{key}`)")),
            };
        }
        let next = match (entry, index) {
            (Value::Table(sub), None) => sub,
            (Value::Array(a), Some(i)) => {
                let len = a.len();
                match a.get_mut(i) {
                    Some(Value::Table(sub)) => sub,
                    _ => return Err(format!("`{name}` has {len} element(s); no table [{i}] (in `{key}`)")),
                }
            }
            _ => return Err(format!("`{part}` does not match the scene's structure (in `{key}`)")),
        };
        t = next;
    }
    Err(format!("`{key}` names a table, not a number"))
}

/// Checks, before any point is solved, that `key` names a number the scene can hold: the
/// tables and array elements on the way exist and the leaf is a key the scene file allows (a
/// number at it parses). A key that fails here fails at every point, so the sweep is refused
/// with this error (naming `--set` and the key) instead of solving a table of failed rows.
pub fn check_key(scene: &Scene, key: &str) -> Result<(), SceneError> {
    let not = |m: String| SceneError::new("--set", key, m);
    let mut table: Table =
        scene.to_toml_string().parse().map_err(|e| not(format!("internal: the scene's TOML: {e}")))?;
    // 0 is integral, so only the structure can fail here, never the value
    set(&mut table, key, 0.0).map_err(not)?;
    let text = toml::to_string(&table).map_err(|e| not(format!("internal: writing TOML: {e}")))?;
    match crate::scene::parse::parse(&text) {
        // an unknown or misplaced key at the swept path; any other refusal is about the value
        // 0 (left to each point, with its own value)
        Err(e) if e.key == key && e.message.starts_with("unknown key") => Err(not(e.message)),
        _ => Ok(()),
    }
}

/// The scene with each `(key, value)` set (then parsed and validated again).
///
/// An error names a line of the user's file, never of the regenerated TOML: one about a swept
/// key names its `--set KEY=VALUE` (no line); one about any other key is located in `source`,
/// the text the scene was read from (no line without it).
pub fn with_values(scene: &Scene, values: &[(&str, f64)], source: Option<&str>) -> Result<Scene, SceneError> {
    let text = scene.to_toml_string();
    let mut table: Table = text.parse().map_err(|e| bad("", format!("internal: the scene's TOML: {e}")))?;
    for (key, v) in values {
        set(&mut table, key, *v).map_err(|m| SceneError::new(*key, crate::scene::fmt_value(*v), m))?;
    }
    let text = toml::to_string(&table).map_err(|e| bad("", format!("internal: writing TOML: {e}")))?;
    Scene::from_toml_str(&text).map_err(|mut e| {
        e.line = None;
        let swept = values.iter().find(|(k, _)| e.key == *k || e.key.starts_with(&format!("{k}.")));
        match (swept, source.map(crate::scene::parse::parse)) {
            (Some((k, v)), _) => {
                e.message = format!("{} (the value of --set {k}={})", e.message, crate::scene::fmt_value(*v));
                e
            }
            (None, Some(Ok((_, locations)))) => locations.locate(e),
            _ => e,
        }
    })
}
