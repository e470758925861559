//! Refusals before the walk: TOML syntax errors (with the dotted key the offending line most
//! likely defines) and documents with too many array-of-tables headers.

use std::collections::HashMap;

use super::super::{SceneError, MAX_ITEMS};
use super::walk::{shorten, Cx};
use super::Res;

/// A TOML syntax error: the line, the toml message, and (best effort) the dotted key of the
/// offending line.
pub(super) fn syntax_error(src: &str, e: &toml::de::Error) -> SceneError {
    let cx = Cx::new(src);
    let offset = e.span().map(|s| s.start).unwrap_or(0).min(src.len());
    let line = cx.line(offset);
    let text = src.lines().nth(line - 1).unwrap_or("");
    SceneError {
        key: guess_key(src, line),
        value: shorten(text),
        line: Some(line),
        message: format!("TOML syntax error: {} (in `{}`)", e.message(), shorten(text)),
    }
}

/// The dotted key that line `line` (1-based) most likely defines: the bare key before `=`,
/// prefixed by the last table header above it (`[[load]]` counted to give `load[i]`).
pub(super) fn guess_key(src: &str, line: usize) -> String {
    let lines: Vec<&str> = src.lines().collect();
    let Some(here) = lines.get(line.saturating_sub(1)) else {
        return String::new();
    };
    let bare = |s: &str| -> Option<String> {
        let (k, _) = s.split_once('=')?;
        let k = k.trim();
        (!k.is_empty() && k.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.')))
            .then(|| k.to_string())
    };
    let Some(key) = bare(here) else {
        return String::new();
    };
    let mut prefix = String::new();
    let mut counts: HashMap<String, usize> = HashMap::new();
    for l in &lines[..line.saturating_sub(1)] {
        let t = l.trim();
        if let Some(name) = t.strip_prefix("[[").and_then(|r| r.split_once("]]")) {
            let name = name.0.trim().to_string();
            let c = counts.entry(name.clone()).or_insert(0);
            prefix = format!("{name}[{c}]");
            *c += 1;
        } else if let Some(name) = t.strip_prefix('[').and_then(|r| r.split_once(']')) {
            prefix = name.0.trim().to_string();
        }
    }
    if prefix.is_empty() {
        key
    } else {
        format!("{prefix}.{key}")
    }
}

/// Refuse, before the TOML parser builds its tree (for 10⁶ tables that alone costs seconds and
/// gigabytes), a document with more than [`MAX_ITEMS`] `[[load]]`, `[[probe]]` or `[[profile]]`
/// headers, naming the line of the first one too many. (Inline arrays of tables are counted
/// after parsing, by [`array_of_tables`].)
pub(super) fn count_headers(text: &str) -> Res<()> {
    const NAMES: [&str; 3] = ["load", "probe", "profile"];
    let mut counts = [0usize; 3];
    for (i, line) in text.lines().enumerate() {
        let Some(rest) = line.trim_start().strip_prefix("[[") else { continue };
        let name = rest.split("]]").next().unwrap_or("").trim();
        if let Some(k) = NAMES.iter().position(|&n| n == name) {
            counts[k] += 1;
            if counts[k] > MAX_ITEMS {
                return Err(SceneError {
                    key: name.into(),
                    value: String::new(),
                    line: Some(i + 1),
                    message: format!("at most {MAX_ITEMS} [[{name}]] tables are allowed (this is one more)"),
                });
            }
        }
    }
    Ok(())
}
