//! A typed walk over toml's span-carrying [`DeTable`]: a table ([`Tab`]) hands out its keys
//! as leaves ([`Leaf`]) that read themselves as numbers, counts, strings, names or pairs, every
//! read recording the key's line and written value ([`Locations`]) and every refusal naming the
//! dotted key; unknown keys are refused with the closest allowed spelling.

use std::collections::HashMap;
use std::ops::Range;

use toml::de::{DeString, DeTable, DeValue};
use toml::Spanned;

use super::super::{Named, SceneError, MAX_ITEMS};
use super::{Res, MAX_WRITTEN};

/// Where each key read from the file sits: its 1-based line and its value as written.
#[derive(Debug, Default)]
pub(crate) struct Locations {
    map: HashMap<String, (usize, String)>,
}

impl Locations {
    /// Puts the line (and the value as written) on an error of [`Scene::validate`]: the key's own
    /// line when the file has the key, else the line of the nearest enclosing table.
    pub(crate) fn locate(&self, mut e: SceneError) -> SceneError {
        if let Some((line, written)) = self.map.get(&e.key) {
            e.line = Some(*line);
            if !written.is_empty() {
                e.value = written.clone();
            }
            return e;
        }
        let mut key = e.key.as_str();
        while let Some(p) = parent(key) {
            if let Some((line, _)) = self.map.get(p) {
                e.line = Some(*line);
                return e;
            }
            key = p;
        }
        e
    }
}

/// `load[2].x` → `load[2]` → `load`; `plate.lx` → `plate`; `plate` → none.
pub(super) fn parent(key: &str) -> Option<&str> {
    key.rfind(['.', '[']).map(|i| &key[..i])
}

pub(super) struct Cx<'s> {
    pub(super) src: &'s str,
    pub(super) line_starts: Vec<usize>,
    pub(super) locs: Locations,
}

impl<'s> Cx<'s> {
    pub(super) fn new(src: &'s str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(src.match_indices('\n').map(|(i, _)| i + 1));
        Cx { src, line_starts, locs: Locations::default() }
    }

    /// 1-based line of byte offset `offset`.
    pub(super) fn line(&self, offset: usize) -> usize {
        self.line_starts.partition_point(|&s| s <= offset).max(1)
    }

    /// The source text of `span`, shortened for messages.
    pub(super) fn written(&self, span: Range<usize>) -> String {
        shorten(self.src.get(span).unwrap_or(""))
    }

    pub(super) fn record(&mut self, key: String, line: usize, written: String) {
        self.locs.map.entry(key).or_insert((line, written));
    }
}

pub(super) fn shorten(s: &str) -> String {
    crate::truncate::truncate(s.trim(), MAX_WRITTEN)
}

pub(super) fn type_name(v: &DeValue<'_>) -> &'static str {
    match v {
        DeValue::String(_) => "a string",
        DeValue::Integer(_) => "an integer",
        DeValue::Float(_) => "a float",
        DeValue::Boolean(_) => "a boolean",
        DeValue::Datetime(_) => "a date-time",
        DeValue::Array(_) => "an array",
        DeValue::Table(_) => "a table",
    }
}

/// One value read from the file, with its dotted key, its line and its text.
pub(super) struct Leaf<'a, 'i> {
    pub(super) key: String,
    pub(super) line: usize,
    pub(super) written: String,
    pub(super) v: &'a Spanned<DeValue<'i>>,
}

impl<'a, 'i> Leaf<'a, 'i> {
    pub(super) fn err(&self, message: impl Into<String>) -> SceneError {
        SceneError {
            key: self.key.clone(),
            value: self.written.clone(),
            line: Some(self.line),
            message: message.into(),
        }
    }

    pub(super) fn type_err(&self, expected: &str) -> SceneError {
        self.err(format!("expected {expected}, found {}", type_name(self.v.get_ref())))
    }

    pub(super) fn num(&self) -> Res<f64> {
        match self.v.get_ref() {
            DeValue::Float(f) => f.as_str().parse::<f64>().map_err(|_| self.err("not a valid number")),
            DeValue::Integer(i) => match i64::from_str_radix(i.as_str(), i.radix()) {
                Ok(n) => Ok(n as f64),
                Err(_) if i.radix() == 10 => {
                    i.as_str().parse::<f64>().map_err(|_| self.err("not a valid number"))
                }
                Err(_) => Err(self.err("integer out of range")),
            },
            _ => Err(self.type_err("a number")),
        }
    }

    pub(super) fn int(&self) -> Res<i64> {
        match self.v.get_ref() {
            DeValue::Integer(i) => {
                i64::from_str_radix(i.as_str(), i.radix()).map_err(|_| self.err("integer out of range"))
            }
            DeValue::Float(_) => {
                Err(self
                    .err("expected an integer, found a float (write it without a decimal point or exponent)"))
            }
            _ => Err(self.type_err("an integer")),
        }
    }

    /// A non-negative integer that fits `usize` (`allowed` is said on refusal).
    pub(super) fn count(&self, allowed: &str) -> Res<usize> {
        let n = self.int()?;
        usize::try_from(n).map_err(|_| self.err(format!("must be {allowed}")))
    }

    pub(super) fn boolean(&self) -> Res<bool> {
        match self.v.get_ref() {
            DeValue::Boolean(b) => Ok(*b),
            _ => Err(self.type_err("a boolean (true or false, without quotes)")),
        }
    }

    /// A number or an array of two numbers `[a, b]`; a number `v` is `[v, v]`.
    pub(super) fn num_or_pair(&self, cx: &Cx<'_>, what: &str) -> Res<[f64; 2]> {
        match self.v.get_ref() {
            DeValue::Array(_) => self.pair(cx, what),
            DeValue::Float(_) | DeValue::Integer(_) => {
                let v = self.num()?;
                Ok([v, v])
            }
            _ => Err(self.type_err(&format!("a number or an array of two numbers {what}"))),
        }
    }

    pub(super) fn string(&self) -> Res<&'a str> {
        match self.v.get_ref() {
            DeValue::String(s) => Ok(s.as_ref()),
            _ => Err(self.type_err("a string")),
        }
    }

    pub(super) fn named<T: Named>(&self) -> Res<T> {
        let s = self.string().map_err(|e| SceneError {
            message: format!("{}; allowed: {}", e.message, allowed::<T>()),
            ..e
        })?;
        T::ALL
            .iter()
            .copied()
            .find(|t| t.name() == s)
            .ok_or_else(|| self.err(format!("unknown value; allowed: {}", allowed::<T>())))
    }

    pub(super) fn pair(&self, cx: &Cx<'_>, what: &str) -> Res<[f64; 2]> {
        let DeValue::Array(a) = self.v.get_ref() else {
            return Err(self.type_err(&format!("an array of two numbers {what}")));
        };
        if a.len() != 2 {
            return Err(self.err(format!(
                "expected an array of two numbers {what}, found {} element{}",
                a.len(),
                if a.len() == 1 { "" } else { "s" }
            )));
        }
        let mut out = [0.0; 2];
        for (i, e) in a.iter().enumerate() {
            let leaf = Leaf {
                key: format!("{}[{i}]", self.key),
                line: cx.line(e.span().start),
                written: cx.written(e.span()),
                v: e,
            };
            out[i] = leaf.num()?;
        }
        Ok(out)
    }
}

impl<'a, 'i> Leaf<'a, 'i> {
    /// An array of points `[[x, y], ...]` (a polygon's vertices), at most [`MAX_ITEMS`].
    pub(super) fn points(&self, cx: &Cx<'_>) -> Res<Vec<[f64; 2]>> {
        let DeValue::Array(a) = self.v.get_ref() else {
            return Err(self.type_err("an array of points [[x, y], ...]"));
        };
        if a.len() > MAX_ITEMS {
            return Err(self.err(format!("at most {MAX_ITEMS} vertices are allowed")));
        }
        a.iter()
            .enumerate()
            .map(|(i, e)| {
                Leaf {
                    key: format!("{}[{i}]", self.key),
                    line: cx.line(e.span().start),
                    written: cx.written(e.span()),
                    v: e,
                }
                .pair(cx, "[x, y]")
            })
            .collect()
    }
}

pub(super) fn allowed<T: Named>() -> String {
    T::ALL.iter().map(|t| format!("\"{}\"", t.name())).collect::<Vec<_>>().join(", ")
}

/// A table of the file: its dotted path (empty for the top level) and header line.
pub(super) struct Tab<'a, 'i> {
    pub(super) path: String,
    pub(super) line: Option<usize>,
    pub(super) t: &'a DeTable<'i>,
}

impl<'a, 'i> Tab<'a, 'i> {
    pub(super) fn key(&self, k: &str) -> String {
        if self.path.is_empty() {
            k.to_string()
        } else {
            format!("{}.{k}", self.path)
        }
    }

    pub(super) fn describe(&self) -> String {
        if self.path.is_empty() {
            "the top level".to_string()
        } else {
            format!("[{}]", self.path)
        }
    }

    /// Entries in file order.
    pub(super) fn entries(&self) -> Vec<(&'a Spanned<DeString<'i>>, &'a Spanned<DeValue<'i>>)> {
        let mut v: Vec<_> = self.t.iter().collect();
        v.sort_by_key(|(k, _)| k.span().start);
        v
    }

    /// Refuses the first key (in file order) that is not in `allowed`.
    pub(super) fn check_unknown(&self, cx: &Cx<'_>, allowed: &[&str]) -> Res<()> {
        for (k, v) in self.entries() {
            let name: &str = k.get_ref().as_ref();
            if !allowed.contains(&name) {
                let hint =
                    closest(name, allowed).map(|c| format!(" (did you mean `{c}`?)")).unwrap_or_default();
                return Err(SceneError {
                    key: self.key(name),
                    value: cx.written(v.span()),
                    line: Some(cx.line(k.span().start)),
                    message: format!(
                        "unknown key `{name}` in {}{hint}; allowed keys: {}",
                        self.describe(),
                        allowed.join(", ")
                    ),
                });
            }
        }
        Ok(())
    }

    /// Refuses the first key (in file order) of `keys` that is present, with `message(key)`.
    pub(super) fn refuse_present(
        &self,
        cx: &Cx<'_>,
        keys: &[&str],
        message: impl Fn(&str) -> String,
    ) -> Res<()> {
        for (k, v) in self.entries() {
            let name: &str = k.get_ref().as_ref();
            if keys.contains(&name) {
                return Err(SceneError {
                    key: self.key(name),
                    value: cx.written(v.span()),
                    line: Some(cx.line(k.span().start)),
                    message: message(name),
                });
            }
        }
        Ok(())
    }

    pub(super) fn get(&self, cx: &mut Cx<'_>, k: &str) -> Option<Leaf<'a, 'i>> {
        let (ks, v) = self.t.get_key_value(k)?;
        let leaf =
            Leaf { key: self.key(k), line: cx.line(ks.span().start), written: cx.written(v.span()), v };
        cx.record(leaf.key.clone(), leaf.line, leaf.written.clone());
        Some(leaf)
    }

    pub(super) fn require(&self, cx: &mut Cx<'_>, k: &str, what: &str) -> Res<Leaf<'a, 'i>> {
        self.get(cx, k).ok_or_else(|| SceneError {
            key: self.key(k),
            value: String::new(),
            line: self.line,
            message: format!("missing required key `{k}` in {} ({what})", self.describe()),
        })
    }

    pub(super) fn num(&self, cx: &mut Cx<'_>, k: &str, what: &str) -> Res<f64> {
        self.require(cx, k, what)?.num()
    }

    pub(super) fn opt_named<T: Named>(&self, cx: &mut Cx<'_>, k: &str) -> Res<Option<T>> {
        self.get(cx, k).map(|l| l.named::<T>()).transpose()
    }

    pub(super) fn req_named<T: Named>(&self, cx: &mut Cx<'_>, k: &str) -> Res<T> {
        self.require(cx, k, &format!("one of {}", allowed::<T>()))?.named::<T>()
    }
}

/// The required top-level table `k`.
pub(super) fn req_table<'a, 'i>(cx: &mut Cx<'_>, root: &Tab<'a, 'i>, k: &str) -> Res<Tab<'a, 'i>> {
    table(cx, root, k)?.ok_or_else(|| SceneError {
        key: k.to_string(),
        value: String::new(),
        line: None,
        message: format!("missing required table [{k}]"),
    })
}

/// The top-level table `k`, if present.
pub(super) fn table<'a, 'i>(cx: &mut Cx<'_>, root: &Tab<'a, 'i>, k: &str) -> Res<Option<Tab<'a, 'i>>> {
    let Some(leaf) = root.get(cx, k) else {
        return Ok(None);
    };
    match leaf.v.get_ref() {
        DeValue::Table(t) => Ok(Some(Tab { path: leaf.key.clone(), line: Some(leaf.line), t })),
        DeValue::Array(_) => {
            Err(leaf.err(format!("expected a table, found an array: write one [{k}] table, not [[{k}]]")))
        }
        _ => Err(leaf.type_err(&format!("a table ([{k}])"))),
    }
}

/// Each table of the array of tables `k` (`[[k]]`) of `root`, read by `parse`, in file order;
/// empty when absent.
pub(super) fn each_table<'a, 'i, T>(
    cx: &mut Cx<'_>,
    root: &Tab<'a, 'i>,
    k: &str,
    parse: impl Fn(&mut Cx<'_>, &Tab<'a, 'i>) -> Res<T>,
) -> Res<Vec<T>> {
    array_of_tables(cx, root, k)?.iter().map(|t| parse(cx, t)).collect()
}

/// The tables of the array of tables `k` (`[[k]]`) of `root` (the top level or a `[[case]]`),
/// empty when absent.
pub(super) fn array_of_tables<'a, 'i>(cx: &mut Cx<'_>, root: &Tab<'a, 'i>, k: &str) -> Res<Vec<Tab<'a, 'i>>> {
    let Some(leaf) = root.get(cx, k) else {
        return Ok(Vec::new());
    };
    let a = match leaf.v.get_ref() {
        DeValue::Array(a) => a,
        DeValue::Table(_) => {
            return Err(
                leaf.err(format!("expected an array of tables, found a table: write [[{k}]], not [{k}]"))
            )
        }
        _ => return Err(leaf.type_err(&format!("an array of tables ([[{k}]])"))),
    };
    if a.len() > MAX_ITEMS {
        return Err(leaf.err(format!("at most {MAX_ITEMS} [[{k}]] tables are allowed")));
    }
    let mut out = Vec::with_capacity(a.len());
    for (i, e) in a.iter().enumerate() {
        let path = format!("{}[{i}]", root.key(k));
        let line = cx.line(e.span().start);
        let DeValue::Table(t) = e.get_ref() else {
            return Err(SceneError {
                key: path,
                value: cx.written(e.span()),
                line: Some(line),
                message: format!(
                    "expected a table, found {}: every element of `{k}` is a [[{k}]] table",
                    type_name(e.get_ref())
                ),
            });
        };
        cx.record(path.clone(), line, String::new());
        out.push(Tab { path, line: Some(line), t });
    }
    Ok(out)
}

/// The allowed key closest to `name` (edit distance ≤ 2, or a plural/singular slip).
pub(super) fn closest<'k>(name: &str, allowed: &[&'k str]) -> Option<&'k str> {
    allowed
        .iter()
        .map(|a| (levenshtein(name, a), *a))
        .filter(|(d, a)| *d <= 2 && *d < a.len())
        .min_by_key(|(d, _)| *d)
        .map(|(_, a)| a)
}

pub(super) fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}
