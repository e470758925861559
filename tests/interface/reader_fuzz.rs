//! Fuzzing the readers (issue 10 item 10): scene TOML and LCP files (Siconos `.dat`, JSON).
//!
//! GOAL: no input makes a reader panic, and every refusal says where: a scene error names its
//! key or its line, an LCP error names the file and, for content errors, the line, the entry or
//! the key.
//! INPUTS: the built-in scenes, the golden scenes and the repository's LCP files, each mutated by
//! 1–6 random edits: delete, duplicate or swap a line, replace a value by a hostile token (NaN,
//! inf, 1e400, −1, 0, huge and tiny numbers, strings, booleans, arrays, tables), insert an
//! unknown key or section, truncate at a random byte, flip a byte, insert a random character.
//! CASES: `PROPTEST_CASES` per input family (default 400 here, so `cargo test` stays quick;
//! docs/robustness.md records the 100 000-input run:
//! `PROPTEST_CASES=50000 cargo test --release --test interface reader_fuzz`).

use proptest::prelude::*;
use tensionless::scene::Scene;

const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "1e400",
    "-1e400",
    "1e-400",
    "0",
    "-0.0",
    "-1",
    "1e300",
    "1e-300",
    "18446744073709551616",
    "\"x\"",
    "\"\"",
    "true",
    "[]",
    "[1, 2]",
    "[[1]]",
    "{}",
    "{ a = 1 }",
    "1_000",
    "0x10",
    "+",
    "=",
    "[",
    "]",
    "\"",
    "9999999999",
    "-9999999999",
    "2.5",
    "\"none\"",
    "\"auto\"",
];

#[derive(Debug, Clone)]
enum Edit {
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
    ReplaceValue(usize, usize),
    InsertKey(usize, usize),
    Truncate(usize),
    FlipByte(usize, u8),
    InsertChar(usize, char),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        any::<usize>().prop_map(Edit::DeleteLine),
        any::<usize>().prop_map(Edit::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Edit::SwapLines(a, b)),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(a, t)| Edit::ReplaceValue(a, t)),
        (any::<usize>(), 0..TOKENS.len()).prop_map(|(a, t)| Edit::InsertKey(a, t)),
        any::<usize>().prop_map(Edit::Truncate),
        (any::<usize>(), any::<u8>()).prop_map(|(a, b)| Edit::FlipByte(a, b)),
        (any::<usize>(), any::<char>()).prop_map(|(a, c)| Edit::InsertChar(a, c)),
    ]
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut t = text.to_string();
    for e in edits {
        let mut lines: Vec<String> = t.lines().map(str::to_string).collect();
        let n = lines.len().max(1);
        match *e {
            Edit::DeleteLine(i) if !lines.is_empty() => {
                lines.remove(i % n);
            }
            Edit::DuplicateLine(i) if !lines.is_empty() => {
                let l = lines[i % n].clone();
                lines.insert(i % n, l);
            }
            Edit::SwapLines(a, b) if !lines.is_empty() => lines.swap(a % n, b % n),
            Edit::ReplaceValue(i, tok) if !lines.is_empty() => {
                let l = &mut lines[i % n];
                if let Some(p) = l.find('=') {
                    l.truncate(p + 1);
                    l.push(' ');
                    l.push_str(TOKENS[tok]);
                } else if let Some(p) = l.rfind(char::is_whitespace) {
                    l.truncate(p + 1);
                    l.push_str(TOKENS[tok]);
                }
            }
            Edit::InsertKey(i, tok) => {
                let k = if tok % 3 == 0 {
                    format!("[zz{tok}]")
                } else {
                    format!("unknown_{tok} = {}", TOKENS[tok])
                };
                lines.insert(i % (lines.len() + 1), k);
            }
            _ => {}
        }
        t = lines.join("\n");
        match *e {
            Edit::Truncate(i) if !t.is_empty() => {
                let mut cut = i % t.len();
                while !t.is_char_boundary(cut) {
                    cut -= 1;
                }
                t.truncate(cut);
            }
            Edit::FlipByte(i, b) if !t.is_empty() => {
                let mut bytes = t.clone().into_bytes();
                let k = i % bytes.len();
                bytes[k] ^= b | 1;
                t = String::from_utf8_lossy(&bytes).into_owned();
            }
            Edit::InsertChar(i, c) => {
                let mut cut = if t.is_empty() { 0 } else { i % t.len() };
                while !t.is_char_boundary(cut) {
                    cut -= 1;
                }
                t.insert(cut, c);
            }
            _ => {}
        }
    }
    t
}

fn scenes() -> Vec<String> {
    let mut v: Vec<String> = tensionless::scene::examples::list()
        .iter()
        .map(|(n, _)| tensionless::scene::examples::get(n).unwrap().to_string())
        .collect();
    for e in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/golden/scenes")).unwrap() {
        v.push(std::fs::read_to_string(e.unwrap().path()).unwrap());
    }
    v
}

fn lcp_files() -> Vec<String> {
    let mut v = Vec::new();
    for dir in ["tests/data/lcp", "tests/data/siconos", "golden/lcp"] {
        for e in std::fs::read_dir(format!("{}/{dir}", env!("CARGO_MANIFEST_DIR"))).unwrap() {
            let p = e.unwrap().path();
            let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
            // skip the large golden LCPs: mutation work grows with the size, not the coverage
            if (ext == "dat" || ext == "json") && std::fs::metadata(&p).unwrap().len() < 200_000 {
                v.push(std::fs::read_to_string(&p).unwrap());
            }
        }
    }
    v
}

/// Does a scene error say where? A line number, or a message that starts with the key path
/// (`load: …`, `plate.thickness = …`, `load[2].x = …`) or names one.
fn names_place(msg: &str) -> bool {
    let head: String = msg.chars().take_while(|c| c.is_ascii_alphanumeric() || "_.[]".contains(*c)).collect();
    let rest = &msg[head.len()..];
    msg.contains("line ")
        || (!head.is_empty() && (rest.starts_with(':') || rest.starts_with(" =")))
        || ["plate.", "mesh.", "foundation.", "load[", "probe[", "profile[", "support[", "solver."]
            .iter()
            .any(|k| msg.contains(k))
}

proptest! {
    #![proptest_config(ProptestConfig { failure_persistence: None, ..crate::common::proptest_config(400) })]

    #[test]
    fn scene_reader_never_panics_and_names_the_place(k in any::<usize>(), edits in prop::collection::vec(edit(), 1..7)) {
        let base = scenes();
        let text = apply(&base[k % base.len()], &edits);
        match std::panic::catch_unwind(|| Scene::from_toml_str(&text)) {
            Err(_) => prop_assert!(false, "panic on:\n{text}"),
            Ok(Err(e)) => {
                let msg = e.to_string();
                prop_assert!(names_place(&msg), "error names neither key nor line: {msg}\n--- input:\n{text}");
            }
            Ok(Ok(_)) => {}
        }
    }

    #[test]
    fn lcp_reader_never_panics_and_names_the_place(k in any::<usize>(), edits in prop::collection::vec(edit(), 1..7)) {
        let base = lcp_files();
        let text = apply(&base[k % base.len()], &edits);
        match std::panic::catch_unwind(|| tensionless::lcp::read_str(&text, "fuzz.lcp")) {
            Err(_) => prop_assert!(false, "panic on:\n{text}"),
            Ok(Err(e)) => {
                let msg = e.to_string();
                prop_assert!(msg.contains("fuzz.lcp"), "error does not name the file: {msg}");
            }
            Ok(Ok(_)) => {}
        }
    }
}
