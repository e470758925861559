//! Unit tests of the scene module: built-in examples, defaults, round trips, error locations,
//! and property tests (round trip of random valid scenes; no panic on any input).

use super::*;
use proptest::prelude::*;

fn example(name: &str) -> Scene {
    Scene::from_toml_str(examples::get(name).unwrap()).unwrap_or_else(|e| panic!("example {name}: {e}"))
}

#[test]
fn scene_examples_parse_validate_and_round_trip() {
    let names: Vec<&str> = examples::list().iter().map(|(n, _)| *n).collect();
    assert!(names.contains(&examples::DEFAULT));
    for required in [
        "ex33-center",
        "ex33-xp25",
        "ex33-xp50",
        "ex33-xp75",
        "ex33-xp90",
        "ex31",
        "ex32-uniform-g30",
        "ex32-point-g30",
    ] {
        assert!(names.contains(&required), "missing example {required}");
    }
    let mut sorted = names.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), names.len(), "duplicate example names");
    for (name, description) in examples::list() {
        assert!(!description.is_empty());
        let s = example(name);
        s.validate().unwrap();
        assert_eq!(s.normalized(), s);
        let back = Scene::from_toml_str(&s.to_toml_string()).unwrap();
        assert_eq!(back, s, "round trip of {name}");
    }
    assert!(examples::get("no-such-scene").is_none());
}

#[test]
fn scene_example_ex33_data() {
    let s = example("ex33-center");
    assert_eq!(s.plate.theory, Theory::Mindlin);
    assert_eq!((s.plate.lx, s.plate.ly), (1.0, 1.0));
    assert_eq!(s.plate.thickness, 0.018);
    assert_eq!(s.plate.young, 10.0);
    assert_eq!(s.plate.poisson, 0.25);
    assert_eq!(s.plate.shear_factor, DEFAULT_SHEAR_FACTOR);
    assert_eq!(s.mesh, Mesh::new(20, 20));
    // the paper's k = K a⁴/D = 1000 with a = 0.5 and D = 10·0.018³/(12·(1 − 0.25²)) = 5.184e-6
    let d = s.plate.flexural_rigidity();
    assert!((d - 5.184e-6).abs() < 1e-18);
    assert_eq!(s.foundation, Foundation::winkler(0.082944));
    assert!((s.foundation.modulus * 0.5f64.powi(4) / d - 1000.0).abs() < 1e-9);
    assert!(s.supports.is_empty());
    assert_eq!(s.loads, vec![Load::point(0.0, 0.0, 1.0)]);
    assert!(s.probes.iter().any(|p| p.name == "centre"));
    assert!(s.profiles.iter().any(|p| p.from == [-0.5, 0.0] && p.to == [0.5, 0.0]));
    assert!(s.profiles.iter().any(|p| p.from == [0.0, -0.5] && p.to == [0.0, 0.5]));
    for (name, xp) in [("ex33-xp25", 0.25), ("ex33-xp50", 0.5), ("ex33-xp75", 0.75), ("ex33-xp90", 0.9)] {
        let t = example(name);
        let Load::Point { x, y, force } = t.loads[0] else { panic!("{name}: not a point load") };
        assert!((x - xp * 0.5).abs() < 1e-15, "{name}: x = {x}");
        assert_eq!((y, force), (0.0, 1.0));
        assert_eq!(t.plate, s.plate);
        assert_eq!(t.foundation, s.foundation);
    }
}

#[test]
fn scene_example_ex31_data() {
    let s = example("ex31");
    assert_eq!((s.plate.lx, s.plate.ly, s.plate.thickness), (10.0, 1.0, 0.4));
    assert_eq!((s.plate.young, s.plate.poisson), (1e6, 0.0));
    assert_eq!((s.mesh.nx, s.mesh.ny, s.mesh.symmetry), (20, 1, Symmetry::None));
    assert_eq!(s.foundation.modulus, 71.68);
    assert_eq!(s.supports.len(), 2);
    assert!(s.supports.iter().all(|x| x.kind == SupportKind::Simple));
    assert_eq!(s.loads, vec![Load::edge_moment(Edge::XMinus, 100.0), Load::edge_moment(Edge::XPlus, -100.0)]);
    let axis = s.profiles.iter().find(|p| p.name == "axis").unwrap();
    assert_eq!((axis.from, axis.to, axis.points), ([-5.0, 0.0], [5.0, 0.0], 81));
    // The antisymmetric pair is not mirror-symmetric: an explicit x symmetry is refused.
    let e = s.clone().with_symmetry(Symmetry::X).validate().unwrap_err();
    assert_eq!(e.key, "mesh.symmetry");
}

#[test]
fn scene_example_ex32_gamma() {
    for name in ["ex32-uniform-g30", "ex32-point-g30"] {
        let s = example(name);
        assert_eq!(s.plate.theory, Theory::Kirchhoff);
        assert_eq!(s.foundation.model, FoundationModel::HalfSpace);
        assert_eq!((s.plate.poisson, s.foundation.poisson), (0.15, 0.15));
        assert_eq!((s.mesh.nx, s.mesh.ny, s.mesh.symmetry), (12, 12, Symmetry::Xy));
        let a = s.plate.lx / 2.0;
        let d = s.plate.flexural_rigidity();
        assert!((d - 1.0).abs() < 1e-12, "D = {d}");
        let nb = s.foundation.poisson;
        let gamma = std::f64::consts::PI * s.foundation.young * a.powi(3) / (d * (1.0 - nb * nb));
        assert!((gamma - 30.16).abs() < 1e-9, "{name}: gamma = {gamma}");
    }
}

const MINIMAL: &str = r#"schema = 1
[plate]
theory = "kirchhoff"
lx = 2
ly = 1
thickness = 0.1
young = 1000
poisson = 0.3
[mesh]
nx = 4
ny = 3
[foundation]
model = "winkler"
modulus = 5
[[load]]
kind = "uniform"
pressure = 1
"#;

#[test]
fn scene_defaults_are_filled() {
    let s = Scene::from_toml_str(MINIMAL).unwrap();
    assert_eq!(s.title, "");
    assert_eq!(s.plate.lx, 2.0, "integers are accepted where numbers are expected");
    assert_eq!(s.plate.shear_factor, DEFAULT_SHEAR_FACTOR);
    assert_eq!(s.mesh.symmetry, Symmetry::Auto);
    assert_eq!(s.foundation.interpolation, Interpolation::Consistent);
    assert_eq!(s.foundation.contact, Contact::Tensionless);
    assert_eq!(s.solver, Solver::default());
    assert_eq!(s.solver.formulation, FormulationChoice::Auto);
    assert_eq!(s.solver.lcp, LcpChoice::Auto);
    assert!(s.supports.is_empty() && s.probes.is_empty() && s.profiles.is_empty());
}

#[test]
fn scene_solver_keys() {
    for (text, f, l) in [
        ("formulation = 1", FormulationChoice::F1, LcpChoice::Auto),
        ("formulation = 2\nlcp = \"lemke\"", FormulationChoice::F2, LcpChoice::Lemke),
        ("formulation = 3\nlcp = \"bpp\"", FormulationChoice::F3, LcpChoice::Bpp),
        ("formulation = \"auto\"", FormulationChoice::Auto, LcpChoice::Auto),
    ] {
        let s = Scene::from_toml_str(&format!("{MINIMAL}[solver]\n{text}\n")).unwrap();
        assert_eq!((s.solver.formulation, s.solver.lcp), (f, l), "{text}");
        assert_eq!(Scene::from_toml_str(&s.to_toml_string()).unwrap(), s);
    }
    let e = Scene::from_toml_str(&format!("{MINIMAL}[solver]\nformulation = \"2\"\n")).unwrap_err();
    assert_eq!(e.key, "solver.formulation");
    assert!(e.message.contains("without quotes"), "{e}");
}

#[test]
fn scene_error_lines_and_values() {
    let text = MINIMAL.replace("poisson = 0.3", "poisson = 0.5");
    let e = Scene::from_toml_str(&text).unwrap_err();
    assert_eq!((e.key.as_str(), e.value.as_str(), e.line), ("plate.poisson", "0.5", Some(8)));
    assert_eq!(e.to_string(), format!("line 8: plate.poisson = 0.5: {}", e.message));
    // Missing key: the line of the table header, no value.
    let e = Scene::from_toml_str(&MINIMAL.replace("lx = 2\n", "")).unwrap_err();
    assert_eq!((e.key.as_str(), e.value.as_str(), e.line), ("plate.lx", "", Some(2)));
    assert!(e.to_string().starts_with("line 2: plate.lx: missing"), "{e}");
    // Syntax error: line, best-effort key.
    let e = Scene::from_toml_str(&MINIMAL.replace("ly = 1", "ly = 1.0.0")).unwrap_err();
    assert_eq!((e.key.as_str(), e.line), ("plate.ly", Some(5)));
    assert!(e.message.contains("TOML syntax"), "{e}");
    // Duplicate key.
    let e = Scene::from_toml_str(&MINIMAL.replace("ly = 1", "ly = 1\nly = 2")).unwrap_err();
    assert_eq!(e.line, Some(6));
    // Validation error inside an array of tables: the key's line.
    let e = Scene::from_toml_str(&format!("{MINIMAL}[[load]]\nkind = \"point\"\nx = 7\ny = 0\nforce = 1\n"))
        .unwrap_err();
    assert_eq!((e.key.as_str(), e.value.as_str(), e.line), ("load[1].x", "7", Some(20)));
    // Scenes built in code: no line, value as written by to_toml_string.
    let s = example(examples::DEFAULT).with_load(Load::patch([0.3, 0.1], [0.0, 0.1], 1.0));
    let e = s.validate().unwrap_err();
    assert_eq!((e.key.as_str(), e.value.as_str(), e.line), ("load[1].x", "[0.3, 0.1]", None));
    assert!(e.to_string().starts_with("load[1].x = [0.3, 0.1]: "), "{e}");
}

#[test]
fn scene_explicit_symmetry_accepts_symmetric_scenes() {
    let base =
        Scene::new(Plate::mindlin(2.0, 1.0, 0.1, 1000.0, 0.3), Mesh::new(8, 4), Foundation::winkler(10.0));
    let pair = base.clone().with_load(Load::point(0.5, 0.2, 1.0)).with_load(Load::point(-0.5, 0.2, 1.0));
    pair.clone().with_symmetry(Symmetry::X).validate().unwrap();
    assert_eq!(pair.clone().with_symmetry(Symmetry::Y).validate().unwrap_err().key, "mesh.symmetry");
    let quad = base
        .clone()
        .with_load(Load::patch([-0.5, 0.5], [-0.25, 0.25], 2.0))
        .with_load(Load::edge_moment(Edge::YMinus, 1.0))
        .with_load(Load::edge_moment(Edge::YPlus, 1.0))
        .with_support(Edge::XMinus, SupportKind::Simple)
        .with_support(Edge::XPlus, SupportKind::Simple);
    quad.clone().with_symmetry(Symmetry::Xy).validate().unwrap();
    let lopsided = quad.clone().with_support(Edge::YMinus, SupportKind::Simple).with_symmetry(Symmetry::Xy);
    let e = lopsided.validate().unwrap_err();
    assert_eq!(e.key, "mesh.symmetry");
    assert!(e.message.contains("support[2]"), "{e}");
    // Odd counts are refused for an explicit halving, left to the model for auto.
    let mut odd = quad.clone().with_symmetry(Symmetry::Xy);
    odd.mesh.ny = 5;
    assert_eq!(odd.validate().unwrap_err().key, "mesh.ny");
    odd.mesh.symmetry = Symmetry::Auto;
    odd.validate().unwrap();
}

#[test]
fn scene_no_foundation_needs_supports_that_hold() {
    let base = Scene::new(Plate::kirchhoff(1.0, 1.0, 0.01, 1e6, 0.3), Mesh::new(4, 4), Foundation::none())
        .with_load(Load::uniform(1.0));
    assert_eq!(base.validate().unwrap_err().key, "foundation.model");
    let one = base.clone().with_support(Edge::XMinus, SupportKind::Simple);
    assert_eq!(one.validate().unwrap_err().key, "support[0].edge");
    one.clone().with_support(Edge::YPlus, SupportKind::Simple).validate().unwrap();
    base.with_support(Edge::XMinus, SupportKind::Clamped).validate().unwrap();
}

#[test]
fn scene_normalized_and_round_trip_of_irrelevant_fields() {
    let mut s = example("ex32-point-g30");
    s.plate.shear_factor = 0.5; // Kirchhoff: ignored
    s.foundation.modulus = 3.0; // half-space: ignored
    s.validate().unwrap();
    let back = Scene::from_toml_str(&s.to_toml_string()).unwrap();
    assert_eq!(back, s.normalized());
    assert_eq!(back, example("ex32-point-g30"));
}

#[test]
fn scene_strings_are_escaped() {
    let s = example("ex31").with_title("quote \" backslash \\ tab \t newline \n bell \u{7} ünï");
    let back = Scene::from_toml_str(&s.to_toml_string()).unwrap();
    assert_eq!(back.title, s.title);
}

#[test]
fn scene_enum_spellings() {
    for t in Theory::ALL {
        assert_eq!(Theory::from_name(t.as_str()), Some(*t));
    }
    for e in Edge::ALL {
        assert_eq!(Edge::from_name(&e.to_string()), Some(*e));
        assert_eq!(e.mirror_x().mirror_x(), *e);
        assert_eq!(e.mirror_y().mirror_y(), *e);
    }
    assert_eq!(FoundationModel::HalfSpace.as_str(), "half-space");
    assert_eq!(Symmetry::Xy.to_string(), "xy");
    assert_eq!(FormulationChoice::F2.to_string(), "2");
    assert_eq!(FormulationChoice::Auto.to_string(), "auto");
    for f in FormulationChoice::ALL {
        if let Some(n) = f.number() {
            assert_eq!(FormulationChoice::from_number(i64::from(n)), Some(*f));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Property tests.

fn coord(half: f64) -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), Just(half), Just(-half), (-1.0f64..=1.0).prop_map(move |t| t * half),]
}

/// `[a, b]` with -half ≤ a < b ≤ half.
fn span(half: f64) -> impl Strategy<Value = [f64; 2]> {
    prop_oneof![
        Just([-half, half]),
        (-1.0f64..0.9, 0.01f64..=1.0).prop_map(move |(a, w)| [a * half, (a + w * (1.0 - a)).min(1.0) * half]),
    ]
    .prop_filter("empty span", |s| s[0] < s[1])
}

fn nonzero() -> impl Strategy<Value = f64> {
    prop_oneof![(1e-6f64..1e6), (-1e6f64..-1e-6), Just(1.0), Just(-100.0), Just(1e-300), Just(6.02e23)]
}

fn edge() -> impl Strategy<Value = Edge> {
    prop::sample::select(Edge::ALL)
}

fn arb_scene() -> impl Strategy<Value = Scene> {
    let plate = (
        prop::bool::ANY,
        1e-3f64..1e3,
        1e-3f64..1e3,
        1e-4f64..1.0,
        1e-3f64..1e9,
        0.0f64..0.4999,
        0.01f64..=1.0,
    )
        .prop_map(|(mindlin, lx, ly, t, e, nu, k)| {
            if mindlin {
                Plate::mindlin(lx, ly, t, e, nu).with_shear_factor(k)
            } else {
                Plate::kirchhoff(lx, ly, t, e, nu)
            }
        });
    let foundation = prop_oneof![
        (1e-3f64..1e6, prop::bool::ANY, prop::bool::ANY).prop_map(|(k, lumped, bi)| {
            let mut f = Foundation::winkler(k);
            if lumped {
                f.interpolation = Interpolation::Lumped;
            }
            if bi {
                f.contact = Contact::Bilateral;
            }
            f
        }),
        (1e-3f64..1e6, 0.0f64..0.4999, prop::bool::ANY).prop_map(|(e, nu, bi)| {
            Foundation::half_space(e, nu).with_contact(if bi {
                Contact::Bilateral
            } else {
                Contact::Tensionless
            })
        }),
        Just(Foundation::none()),
    ];
    let solver = (prop::sample::select(FormulationChoice::ALL), prop::sample::select(LcpChoice::ALL))
        .prop_map(|(formulation, lcp)| Solver { formulation, lcp });
    (plate, (1usize..60, 1usize..60, prop::bool::ANY), foundation, solver, "[ -~äö\"\\\\\n]{0,20}")
        .prop_flat_map(|(plate, (nx, ny, none), foundation, solver, title)| {
            let (hx, hy) = (plate.lx / 2.0, plate.ly / 2.0);
            let load = prop_oneof![
                (coord(hx), coord(hy), nonzero()).prop_map(|(x, y, f)| Load::point(x, y, f)),
                nonzero().prop_map(Load::uniform),
                (span(hx), span(hy), nonzero()).prop_map(|(x, y, p)| Load::patch(x, y, p)),
                (edge(), nonzero()).prop_map(|(e, m)| Load::edge_moment(e, m)),
            ];
            let supports = prop::sample::subsequence(Edge::ALL.to_vec(), 0..=4).prop_flat_map(|edges| {
                prop::collection::vec(prop::bool::ANY, edges.len()).prop_map(move |clamped| {
                    edges
                        .iter()
                        .zip(clamped)
                        .map(|(e, c)| {
                            Support::edge(*e, if c { SupportKind::Clamped } else { SupportKind::Simple })
                        })
                        .collect::<Vec<_>>()
                })
            });
            let probes = prop::collection::vec((coord(hx), coord(hy)), 0..4);
            let profiles =
                prop::collection::vec((coord(hx), coord(hy), coord(hx), coord(hy), 2usize..200), 0..3);
            (
                Just((plate, nx, ny, none, foundation, solver, title)),
                supports,
                prop::collection::vec(load, 1..6),
                probes,
                profiles,
            )
        })
        .prop_map(|((plate, nx, ny, none, foundation, solver, title), supports, loads, probes, profiles)| {
            let mut s = Scene::new(
                plate,
                Mesh::new(nx, ny).with_symmetry(if none { Symmetry::None } else { Symmetry::Auto }),
                foundation,
            )
            .with_title(title);
            s.supports = supports;
            s.loads = loads;
            s.solver = solver;
            for (i, (x, y)) in probes.into_iter().enumerate() {
                s = s.with_probe(format!("p{i}"), x, y);
            }
            for (i, (x0, y0, x1, y1, n)) in profiles.into_iter().enumerate() {
                s = s.with_profile(format!("line {i}"), [x0, y0], [x1, y1], n);
            }
            s
        })
}

/// Characters that make interesting TOML mutations.
const MUTATION_CHARS: &[char] = &[
    '=', '[', ']', '{', '}', '.', ',', '-', '+', '0', '1', '9', 'e', 'E', '_', '"', '\'', '\n', ' ', '#',
    'x', 'n', 'a', 'i', 'f', 't', '\\', 'ü', '\u{0}', '\u{7f}',
];

fn mutate(text: &str, ops: &[(u8, usize, usize)]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for &(op, pos, c) in ops {
        if chars.is_empty() {
            chars.push('x');
        }
        let pos = pos % (chars.len() + 1);
        let c = MUTATION_CHARS[c % MUTATION_CHARS.len()];
        match op % 5 {
            0 => {
                if pos < chars.len() {
                    chars.remove(pos);
                }
            }
            1 => chars.insert(pos, c),
            2 => {
                if pos < chars.len() {
                    chars[pos] = c;
                }
            }
            3 => {
                // drop a whole line
                let s: String = chars.iter().collect();
                let mut lines: Vec<&str> = s.lines().collect();
                if !lines.is_empty() {
                    let l = pos % lines.len();
                    lines.remove(l);
                }
                chars = lines.join("\n").chars().collect();
            }
            _ => {
                // duplicate a whole line
                let s: String = chars.iter().collect();
                let mut lines: Vec<&str> = s.lines().collect();
                if !lines.is_empty() {
                    let l = pos % lines.len();
                    lines.insert(l, lines[l]);
                }
                chars = lines.join("\n").chars().collect();
            }
        }
    }
    chars.into_iter().collect()
}

/// Replaces the value of one `key = value` line with `value`.
fn replace_value(text: &str, line: usize, value: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let candidates: Vec<usize> = (0..lines.len())
        .filter(|&i| lines[i].contains('=') && !lines[i].trim_start().starts_with('#'))
        .collect();
    if candidates.is_empty() {
        return text.to_string();
    }
    let i = candidates[line % candidates.len()];
    let key = lines[i].split('=').next().unwrap_or("");
    let mut out: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
    out[i] = format!("{key}= {value}");
    out.join("\n")
}

const ODD_VALUES: &[&str] = &[
    "nan",
    "-nan",
    "inf",
    "-inf",
    "+inf",
    "0",
    "-0.0",
    "-1",
    "1e308",
    "1e309",
    "-1e-320",
    "99999999999999999999",
    "-9223372036854775808",
    "0x7fffffffffffffff",
    "0b101",
    "0o17",
    "\"\"",
    "\"x\"",
    "true",
    "1979-05-27T07:32:00Z",
    "[]",
    "[1]",
    "[1, 2, 3]",
    "[\"a\", 1]",
    "{}",
    "{ a = 1 }",
    "[[1, 2], [3, 4]]",
    "0.5",
    "4",
    "3000",
    "\"auto\"",
    "\"none\"",
    "\"x-\"",
];

proptest! {
    #![proptest_config(ProptestConfig {
        max_global_rejects: 1_000_000,
        ..crate::proptest_config::proptest_config(256)
    })]

    #[test]
    fn scene_prop_round_trip(s in arb_scene()) {
        prop_assume!(s.validate().is_ok());
        let text = s.to_toml_string();
        let back = Scene::from_toml_str(&text);
        prop_assert_eq!(back, Ok(s.normalized()), "text:\n{}", text);
    }

    #[test]
    fn scene_prop_random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let text = String::from_utf8_lossy(&bytes);
        let _ = Scene::from_toml_str(&text);
    }

    #[test]
    fn scene_prop_mutated_examples_never_panic(
        which in 0usize..100,
        ops in prop::collection::vec((any::<u8>(), any::<usize>(), any::<usize>()), 1..6),
    ) {
        let list = examples::list();
        let text = examples::get(list[which % list.len()].0).unwrap();
        let mutated = mutate(text, &ops);
        if let Err(e) = Scene::from_toml_str(&mutated) {
            // Every error renders, and a reported line exists in the text.
            let _ = e.to_string();
            if let Some(l) = e.line {
                prop_assert!(l >= 1 && l <= mutated.lines().count().max(1) + 1, "line {} in:\n{}", l, mutated);
            }
        }
    }

    #[test]
    fn scene_prop_odd_values_never_panic(
        which in 0usize..100,
        line in any::<usize>(),
        value in prop::sample::select(ODD_VALUES),
    ) {
        let list = examples::list();
        let text = examples::get(list[which % list.len()].0).unwrap();
        let changed = replace_value(text, line, value);
        match Scene::from_toml_str(&changed) {
            Ok(s) => s.validate().unwrap(),
            Err(e) => {
                prop_assert!(e.line.is_some(), "no line for {:?} in:\n{}", e, changed);
            }
        }
    }
}

#[test]
fn scene_crlf_bom_and_empty_input() {
    let text = examples::get(examples::DEFAULT).unwrap();
    let crlf = text.replace('\n', "\r\n");
    assert_eq!(Scene::from_toml_str(&crlf).unwrap(), example(examples::DEFAULT));
    let bad = crlf.replace("poisson = 0.25", "poisson = 0.75");
    let e = Scene::from_toml_str(&bad).unwrap_err();
    let want = text.lines().position(|l| l.starts_with("poisson")).unwrap() + 1;
    assert_eq!((e.key.as_str(), e.value.as_str(), e.line), ("plate.poisson", "0.75", Some(want)));
    let bom = format!("\u{feff}{text}");
    assert_eq!(Scene::from_toml_str(&bom).unwrap(), example(examples::DEFAULT));
    let e = Scene::from_toml_str("").unwrap_err();
    assert_eq!(e.key, "schema");
    let e = Scene::from_toml_str("schema = 1\n").unwrap_err();
    assert_eq!(e.key, "plate");
}

#[test]
fn scene_symmetry_predicates() {
    let c = example("ex33-center");
    assert!(c.symmetric_about_x0() && c.symmetric_about_y0());
    let x = example("ex33-xp50");
    assert!(!x.symmetric_about_x0() && x.symmetric_about_y0());
    let b = example("ex31");
    assert!(!b.symmetric_about_x0() && b.symmetric_about_y0());
    let g = example("ex32-point-g30");
    assert!(g.symmetric_about_x0() && g.symmetric_about_y0());
}
