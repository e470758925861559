//! The result JSON of `SCENES.md` ("Result JSON (schema 1)").
//!
//! The document is the serialization of [`RunResult`] (its `grid`, `plate` and `load_points`
//! are plot data and are not written), so the keys are exactly those of the contract:
//!
//! ```text
//! schema, title,
//! model    { theory, foundation, contact, symmetry, elements, nodes, dofs, contact_nodes, effects }
//! solve    { formulation, lcp, lcp_order, pivots,
//!            certificate { complementarity, min_w, min_z, equilibrium },
//!            seconds { assemble, lcp, total } }
//! summary  { max_deflection, min_deflection, max_reaction, total_load, total_reaction,
//!            contact_area, contact_fraction, contact_boundary }
//! probes   { NAME: { x, y, w, reaction, gap, in_contact, mx, my, mxy, qx?, qy? } }
//! profiles { NAME: { x, y, w, reaction, gap, mx, my, mxy } }
//! ```
//!
//! Plus the engine's extension keys (docs/scenes.md, "Result JSON"): `model.half_space`
//! (half-space scenes), `solve.reason`, `solve.certificate_relative`, `solve.warnings` (only
//! when non-empty), `summary.support_reaction` and the post-processed `reaction_mean` of probes
//! and profiles. `solve.formulation` is `null` when no LCP was
//! needed; `qx`/`qy` are absent when the engine has none (Kirchhoff plates).
//!
//! **Non-finite numbers** (NaN, ±∞) are written as `null`, so the document is always valid
//! JSON; a reader must treat `null` in a numeric field as "not a number". [`non_finite_fields`]
//! lists where that happened, for a caller that wants to warn or refuse.
//!
//! [`to_json_string`] pretty-prints with two-space indentation but keeps arrays of plain values
//! (profile columns, `[x, y]` points) on compact lines of at most [`VALUES_PER_LINE`] values,
//! so a result file stays readable. Key order is the contract's order above.

use super::RunResult;
use serde::Serialize;
use serde_json::ser::Formatter;
use serde_json::Value;
use std::io::{self, Write};

/// Scalars per line in compact arrays of [`to_json_string`].
pub const VALUES_PER_LINE: usize = 8;

/// The result document as a JSON value (objects sorted by key, as `serde_json::Value` keeps
/// them). Non-finite numbers become `null`.
pub fn to_json(r: &RunResult) -> Value {
    serde_json::to_value(r).expect("a RunResult always serializes: string keys only")
}

/// The result document, pretty-printed (see the module docs), ending with a newline.
pub fn to_json_string(r: &RunResult) -> String {
    to_pretty_string(r)
}

/// Any document (string keys only) pretty-printed as [`to_json_string`] does, with a newline.
pub fn to_pretty_string<T: Serialize + ?Sized>(r: &T) -> String {
    let mut buf = Vec::new();
    let mut ser = serde_json::Serializer::with_formatter(&mut buf, CompactLeaves::default());
    r.serialize(&mut ser).expect("a result always serializes: string keys, in-memory writer");
    buf.push(b'\n');
    String::from_utf8(buf).expect("serde_json writes UTF-8")
}

/// JSON paths (`summary.max_deflection`, `profiles.x-axis.w[3]`, …) of the numbers of `r` that
/// are not finite and are therefore written as `null`. Empty for a clean result.
pub fn non_finite_fields(r: &RunResult) -> Vec<String> {
    let mut out = Vec::new();
    collect_nulls(&to_json(r), String::new(), &mut out);
    out.retain(|p| p != "solve.formulation");
    out
}

fn collect_nulls(v: &Value, path: String, out: &mut Vec<String>) {
    match v {
        Value::Null => out.push(path),
        Value::Array(a) => {
            for (k, e) in a.iter().enumerate() {
                collect_nulls(e, format!("{path}[{k}]"), out);
            }
        }
        Value::Object(m) => {
            for (k, e) in m {
                let p = if path.is_empty() { k.clone() } else { format!("{path}.{k}") };
                collect_nulls(e, p, out);
            }
        }
        _ => {}
    }
}

/// Layout of an open array.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Layout {
    /// no element seen yet
    Undecided,
    /// elements are plain values: on compact lines
    Inline,
    /// elements are containers: one per line
    Block,
}

#[derive(Debug, Clone, Copy)]
enum Frame {
    Object { has_value: bool },
    Array { layout: Layout, count: usize },
}

/// A pretty formatter that keeps arrays of plain values compact.
#[derive(Debug, Default)]
struct CompactLeaves {
    stack: Vec<Frame>,
    /// set by `begin_array_value`, resolved by the next value written
    pending: Option<bool>,
}

impl CompactLeaves {
    fn newline_indent<W: ?Sized + Write>(w: &mut W, depth: usize) -> io::Result<()> {
        w.write_all(b"\n")?;
        for _ in 0..depth {
            w.write_all(b"  ")?;
        }
        Ok(())
    }

    /// Writes the separator before an array element, now that its kind is known.
    fn before_value<W: ?Sized + Write>(&mut self, w: &mut W, container: bool) -> io::Result<()> {
        let Some(first) = self.pending.take() else {
            return Ok(());
        };
        let depth = self.stack.len();
        if let Some(Frame::Array { layout, count }) = self.stack.last_mut() {
            if *layout == Layout::Undecided {
                *layout = if container { Layout::Block } else { Layout::Inline };
            }
            match *layout {
                Layout::Block => {
                    if !first {
                        w.write_all(b",")?;
                    }
                    Self::newline_indent(w, depth)?;
                }
                _ => {
                    if !first {
                        w.write_all(b",")?;
                        if *count % VALUES_PER_LINE == 0 {
                            Self::newline_indent(w, depth)?;
                        } else {
                            w.write_all(b" ")?;
                        }
                    }
                }
            }
            *count += 1;
        }
        Ok(())
    }
}

/// `write_i8` … `write_u128` of [`Formatter`]: every integer is a leaf written in decimal.
macro_rules! integer_writers {
    ($($name:ident: $t:ty),+) => {
        $(
            fn $name<W: ?Sized + Write>(&mut self, w: &mut W, value: $t) -> io::Result<()> {
                self.before_value(w, false)?;
                write!(w, "{value}")
            }
        )+
    };
}

impl Formatter for CompactLeaves {
    fn write_null<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.before_value(w, false)?;
        w.write_all(b"null")
    }

    fn write_bool<W: ?Sized + Write>(&mut self, w: &mut W, value: bool) -> io::Result<()> {
        self.before_value(w, false)?;
        w.write_all(if value { b"true" } else { b"false" })
    }

    integer_writers!(
        write_i8: i8, write_i16: i16, write_i32: i32, write_i64: i64, write_i128: i128,
        write_u8: u8, write_u16: u16, write_u32: u32, write_u64: u64, write_u128: u128
    );

    fn write_f32<W: ?Sized + Write>(&mut self, w: &mut W, value: f32) -> io::Result<()> {
        self.before_value(w, false)?;
        serde_json::ser::CompactFormatter.write_f32(w, value)
    }

    fn write_f64<W: ?Sized + Write>(&mut self, w: &mut W, value: f64) -> io::Result<()> {
        self.before_value(w, false)?;
        serde_json::ser::CompactFormatter.write_f64(w, value)
    }

    fn write_number_str<W: ?Sized + Write>(&mut self, w: &mut W, value: &str) -> io::Result<()> {
        self.before_value(w, false)?;
        w.write_all(value.as_bytes())
    }

    fn begin_string<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.before_value(w, false)?;
        w.write_all(b"\"")
    }

    fn begin_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.before_value(w, true)?;
        self.stack.push(Frame::Array { layout: Layout::Undecided, count: 0 });
        w.write_all(b"[")
    }

    fn end_array<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        let frame = self.stack.pop();
        if let Some(Frame::Array { layout: Layout::Block, .. }) = frame {
            Self::newline_indent(w, self.stack.len())?;
        }
        w.write_all(b"]")
    }

    fn begin_array_value<W: ?Sized + Write>(&mut self, _w: &mut W, first: bool) -> io::Result<()> {
        self.pending = Some(first);
        Ok(())
    }

    fn end_array_value<W: ?Sized + Write>(&mut self, _w: &mut W) -> io::Result<()> {
        Ok(())
    }

    fn begin_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        self.before_value(w, true)?;
        self.stack.push(Frame::Object { has_value: false });
        w.write_all(b"{")
    }

    fn end_object<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        let frame = self.stack.pop();
        if let Some(Frame::Object { has_value: true }) = frame {
            Self::newline_indent(w, self.stack.len())?;
        }
        w.write_all(b"}")
    }

    fn begin_object_key<W: ?Sized + Write>(&mut self, w: &mut W, first: bool) -> io::Result<()> {
        if !first {
            w.write_all(b",")?;
        }
        Self::newline_indent(w, self.stack.len())
    }

    fn begin_object_value<W: ?Sized + Write>(&mut self, w: &mut W) -> io::Result<()> {
        w.write_all(b": ")
    }

    fn end_object_value<W: ?Sized + Write>(&mut self, _w: &mut W) -> io::Result<()> {
        if let Some(Frame::Object { has_value }) = self.stack.last_mut() {
            *has_value = true;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::sample::synthetic_result;

    /// The "Result JSON (schema 1)" example of SCENES.md, with its placeholders (`[x, y], ...`
    /// and `[...]`) replaced by values of the right type.
    const SCENES_EXAMPLE: &str = r#"{
      "schema": 1,
      "title": "...",
      "model":   { "theory": "...", "foundation": "...", "contact": "...", "symmetry": "xy",
                   "elements": 100, "nodes": 341, "dofs": 1023, "contact_nodes": 121,
                   "effects": ["plate bending", "transverse shear", "winkler foundation", "unilateral contact"] },
      "solve":   { "formulation": 2, "lcp": "lemke", "lcp_order": 121, "pivots": 57,
                   "certificate": { "complementarity": 0.0, "min_w": 0.0, "min_z": 0.0, "equilibrium": 0.0 },
                   "seconds": { "assemble": 0.0, "lcp": 0.0, "total": 0.0 } },
      "summary": { "max_deflection": 0.0, "min_deflection": 0.0, "max_reaction": 0.0,
                   "total_load": 0.0, "total_reaction": 0.0, "contact_area": 0.0,
                   "contact_fraction": 0.0, "contact_boundary": [[[0.0, 0.0]]] },
      "probes":   { "centre": { "x": 0, "y": 0, "w": 0, "reaction": 0, "gap": 0, "in_contact": true,
                                "mx": 0, "my": 0, "mxy": 0, "qx": 0, "qy": 0 } },
      "profiles": { "x-axis": { "x": [0.0], "y": [0.0], "w": [0.0], "reaction": [0.0], "gap": [0.0],
                                "mx": [0.0], "my": [0.0], "mxy": [0.0] } }
    }"#;

    fn kind(v: &Value) -> &'static str {
        match v {
            Value::Null => "null",
            Value::Bool(_) => "bool",
            Value::Number(_) => "number",
            Value::String(_) => "string",
            Value::Array(_) => "array",
            Value::Object(_) => "object",
        }
    }

    /// Every key of `want` is in `got` with a value of the same JSON type; arrays are compared
    /// through their first elements.
    fn check_shape(want: &Value, got: &Value, path: &str) {
        assert_eq!(kind(want), kind(got), "type of {path}");
        match (want, got) {
            (Value::Object(w), Value::Object(g)) => {
                for (k, wv) in w {
                    let gv = g.get(k).unwrap_or_else(|| panic!("missing key {path}.{k}"));
                    check_shape(wv, gv, &format!("{path}.{k}"));
                }
            }
            (Value::Array(w), Value::Array(g)) => {
                if let (Some(wv), Some(gv)) = (w.first(), g.first()) {
                    check_shape(wv, gv, &format!("{path}[0]"));
                }
            }
            _ => {}
        }
    }

    #[test]
    fn every_scenes_key_is_present_with_its_type() {
        let want: Value = serde_json::from_str(SCENES_EXAMPLE).unwrap();
        let r = synthetic_result();
        let got = to_json(&r);
        check_shape(&want, &got, "$");
        // and the pretty string is the same document
        let parsed: Value = serde_json::from_str(&to_json_string(&r)).unwrap();
        assert_eq!(parsed, got);
    }

    #[test]
    fn no_undocumented_keys() {
        let v = to_json(&synthetic_result());
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        assert_eq!(keys, ["model", "probes", "profiles", "schema", "solve", "summary", "title"]);
        let probe = &v["probes"]["centre"];
        assert_eq!(probe.as_object().unwrap().len(), 12);
        let profile = &v["profiles"]["x-axis"];
        assert_eq!(profile.as_object().unwrap().len(), 9);
    }

    #[test]
    fn pretty_string_keeps_contract_order_and_compact_arrays() {
        let s = to_json_string(&synthetic_result());
        let pos = |k: &str| s.find(&format!("\"{k}\":")).unwrap();
        assert!(pos("schema") < pos("title") && pos("title") < pos("model"));
        assert!(pos("model") < pos("solve") && pos("solve") < pos("summary"));
        assert!(pos("summary") < pos("probes") && pos("probes") < pos("profiles"));
        // a boundary point is one short line, a profile column is not one value per line
        assert!(s.lines().any(|l| l.trim_start().starts_with("[-") || l.contains("], [")));
        let lines = s.lines().count();
        assert!(lines < 800, "{lines} lines");
        assert!(s.ends_with("}\n"));
    }

    #[test]
    fn kirchhoff_probe_has_no_shear_and_no_lcp_gives_null_formulation() {
        let mut r = synthetic_result();
        for p in r.probes.values_mut() {
            p.qx = None;
            p.qy = None;
        }
        r.solve.formulation = None;
        let v = to_json(&r);
        assert!(v["probes"]["centre"].get("qx").is_none());
        assert!(v["solve"]["formulation"].is_null());
        assert!(non_finite_fields(&r).is_empty());
    }

    #[test]
    fn non_finite_numbers_become_null_and_are_listed() {
        let mut r = synthetic_result();
        r.summary.max_deflection = f64::NAN;
        r.solve.certificate.equilibrium = f64::INFINITY;
        r.profiles.get_mut("x-axis").unwrap().w[3] = f64::NEG_INFINITY;
        let s = to_json_string(&r);
        let v: Value = serde_json::from_str(&s).expect("still valid JSON");
        assert!(v["summary"]["max_deflection"].is_null());
        assert!(v["profiles"]["x-axis"]["w"][3].is_null());
        assert_eq!(
            non_finite_fields(&r),
            ["profiles.x-axis.w[3]", "solve.certificate.equilibrium", "summary.max_deflection"]
        );
    }

    #[test]
    fn empty_containers_and_escapes() {
        let mut r = synthetic_result();
        r.title = "quote \" backslash \\ newline \n tab \t".into();
        r.probes.clear();
        r.summary.contact_boundary.clear();
        r.model.effects.clear();
        let s = to_json_string(&r);
        let v: Value = serde_json::from_str(&s).unwrap();
        assert_eq!(v["title"], r.title.as_str());
        assert!(s.contains("\"probes\": {}"));
        assert!(s.contains("\"effects\": []"));
        assert!(s.contains("\"contact_boundary\": []"));
    }
}
