//! Malformed scenes: each case is a valid base scene with one defect. The error must name the
//! expected dotted key, sit on the expected line (the line of the offending key, or of the
//! enclosing table header for a missing key; none when the defect has no place in the file),
//! quote the value as written, and explain itself. Nothing may panic.

use tensionless::scene::Scene;

const BASE: &str = r#"schema = 1
title = "base"

[plate]
theory = "mindlin"
lx = 2.0
ly = 1.0
thickness = 0.05
young = 1000.0
poisson = 0.3

[mesh]
nx = 8
ny = 4
symmetry = "auto"

[foundation]
model = "winkler"
modulus = 100.0

[[support]]
edge = "x-"
kind = "simple"

[[load]]
kind = "point"
x = 0.5
y = 0.25
force = 1.0

[[load]]
kind = "patch"
x = [-0.5, 0.5]
y = [-0.25, 0.25]
pressure = 2.0

[[probe]]
name = "centre"
x = 0.0
y = 0.0

[[profile]]
name = "x-axis"
from = [-1.0, 0.0]
to = [1.0, 0.0]
points = 41

[solver]
formulation = "auto"
lcp = "auto"
"#;

/// Where the error must be reported.
#[derive(Clone, Copy, Debug)]
enum At {
    /// On the first line of the defective text that contains this string.
    Line(&'static str),
    /// On the n-th (0-based) line that contains this string.
    Nth(&'static str, usize),
    /// Nowhere in particular (`line` is `None`).
    Nowhere,
}

struct Case {
    name: &'static str,
    /// (old, new) replacements applied to BASE, each `old` occurring exactly once.
    edits: &'static [(&'static str, &'static str)],
    key: &'static str,
    at: At,
    /// A fragment the message must contain ("" for none).
    says: &'static str,
}

const fn case(
    name: &'static str,
    edits: &'static [(&'static str, &'static str)],
    key: &'static str,
    at: At,
    says: &'static str,
) -> Case {
    Case { name, edits, key, at, says }
}

use At::*;

const LOAD0: &str = "kind = \"point\"\nx = 0.5\ny = 0.25\nforce = 1.0\n";
const SUPPORT: &str = "[[support]]\nedge = \"x-\"\nkind = \"simple\"\n\n";
const LOADS: &str = "[[load]]\nkind = \"point\"\nx = 0.5\ny = 0.25\nforce = 1.0\n\n[[load]]\nkind = \"patch\"\nx = [-0.5, 0.5]\ny = [-0.25, 0.25]\npressure = 2.0\n\n";

#[rustfmt::skip]
const CASES: &[Case] = &[
    // --- unknown keys -------------------------------------------------------------------------
    case("unknown top-level key", &[("title = \"base\"\n", "title = \"base\"\ncolour = \"red\"\n")], "colour", Line("colour"), "unknown key"),
    case("unknown key in [plate]", &[("poisson = 0.3\n", "poisson = 0.3\ncolour = 1\n")], "plate.colour", Line("colour"), "allowed keys"),
    case("unknown key in [mesh], close to a real one", &[("nx = 8", "nxx = 8")], "mesh.nxx", Line("nxx"), "did you mean `nx`"),
    case("unknown key in a [[load]]", &[("pressure = 2.0\n", "pressure = 2.0\nangle = 3\n")], "load[1].angle", Line("angle"), "unknown key"),
    case("unknown key in [solver]", &[("lcp = \"auto\"\n", "lcp = \"auto\"\ntolerance = 1e-9\n")], "solver.tolerance", Line("tolerance"), "unknown key"),
    case("unknown key in a [[probe]]", &[("name = \"centre\"\n", "name = \"centre\"\nz = 0.0\n")], "probe[0].z", Line("z = 0.0"), "unknown key"),
    case("plural table name", &[("[[probe]]", "[[probes]]")], "probes", Line("[[probes]]"), "did you mean `probe`"),
    // --- missing keys and tables --------------------------------------------------------------
    case("missing plate.lx", &[("lx = 2.0\n", "")], "plate.lx", Line("[plate]"), "missing required key"),
    case("missing mesh.nx", &[("nx = 8\n", "")], "mesh.nx", Line("[mesh]"), "missing"),
    case("missing [foundation]", &[("[foundation]\nmodel = \"winkler\"\nmodulus = 100.0\n", "")], "foundation", Nowhere, "missing required table"),
    case("missing schema", &[("schema = 1\n", "")], "schema", Nowhere, "schema = 1"),
    case("point load without force", &[(LOAD0, "kind = \"point\"\nx = 0.5\ny = 0.25\n")], "load[0].force", Nth("[[load]]", 0), "missing"),
    case("half-space without young", &[("model = \"winkler\"\nmodulus = 100.0", "model = \"half-space\"\npoisson = 0.15")], "foundation.young", Line("[foundation]"), "missing"),
    case("load without kind", &[("kind = \"patch\"\n", "")], "load[1].kind", Nth("[[load]]", 1), "missing"),
    // --- wrong types --------------------------------------------------------------------------
    case("string where a number is expected", &[("lx = 2.0", "lx = \"two\"")], "plate.lx", Line("lx = "), "expected a number, found a string"),
    case("float where an integer is expected", &[("nx = 8", "nx = 8.0")], "mesh.nx", Line("nx = "), "expected an integer"),
    case("number where a string is expected", &[("title = \"base\"", "title = 3")], "title", Line("title"), "expected a string"),
    case("boolean force", &[("force = 1.0", "force = true")], "load[0].force", Line("force"), "found a boolean"),
    case("patch with three numbers", &[("x = [-0.5, 0.5]", "x = [-0.5, 0.0, 0.5]")], "load[1].x", Line("x = [-0.5, 0.0"), "two numbers"),
    case("patch bound of the wrong type", &[("y = [-0.25, 0.25]", "y = [-0.25, \"top\"]")], "load[1].y[1]", Line("\"top\""), "expected a number"),
    case("[load] instead of [[load]]", &[(LOADS, "[load]\nkind = \"uniform\"\npressure = 1.0\n\n")], "load", Line("[load]"), "[[load]]"),
    case("[mesh] as a value", &[("[mesh]\nnx = 8\nny = 4\nsymmetry = \"auto\"\n", ""), ("title = \"base\"\n", "title = \"base\"\nmesh = \"fine\"\n")], "mesh", Line("mesh = "), "expected a table"),
    case("integer out of range", &[("nx = 8", "nx = 99999999999999999999")], "mesh.nx", Line("nx = "), "out of range"),
    // --- syntax -------------------------------------------------------------------------------
    case("malformed float", &[("ly = 1.0", "ly = 1.0.0")], "plate.ly", Line("ly = 1.0.0"), "TOML syntax error"),
    case("duplicate key", &[("ly = 1.0\n", "ly = 1.0\nly = 2.0\n")], "plate.ly", Line("ly = 2.0"), "duplicate key"),
    case("unterminated string", &[("theory = \"mindlin\"", "theory = \"mindlin")], "plate.theory", Line("theory"), "TOML syntax error"),
    // --- ranges -------------------------------------------------------------------------------
    case("poisson 0.5", &[("poisson = 0.3", "poisson = 0.5")], "plate.poisson", Line("poisson"), "0 ≤ ν < 0.5"),
    case("negative poisson", &[("poisson = 0.3", "poisson = -0.1")], "plate.poisson", Line("poisson"), "0 ≤ ν < 0.5"),
    case("negative thickness", &[("thickness = 0.05", "thickness = -0.05")], "plate.thickness", Line("thickness"), "> 0"),
    case("zero young", &[("young = 1000.0", "young = 0")], "plate.young", Line("young"), "> 0"),
    case("NaN young", &[("young = 1000.0", "young = nan")], "plate.young", Line("young"), "finite"),
    case("infinite force", &[("force = 1.0", "force = inf")], "load[0].force", Line("force"), "finite"),
    case("-inf lx", &[("lx = 2.0", "lx = -inf")], "plate.lx", Line("lx = "), "finite"),
    case("shear_factor above 1", &[("poisson = 0.3\n", "poisson = 0.3\nshear_factor = 1.5\n")], "plate.shear_factor", Line("shear_factor"), "(0, 1]"),
    case("nx = 0", &[("nx = 8", "nx = 0")], "mesh.nx", Line("nx = "), "between 1 and 2000"),
    case("negative ny", &[("ny = 4", "ny = -4")], "mesh.ny", Line("ny = "), "between 1 and 2000"),
    case("nx above the cap", &[("nx = 8", "nx = 5000")], "mesh.nx", Line("nx = "), "between 1 and 2000"),
    case("odd nx with symmetry x", &[("nx = 8", "nx = 7"), ("symmetry = \"auto\"", "symmetry = \"x\"")], "mesh.nx", Line("nx = 7"), "even"),
    case("odd ny with symmetry xy", &[("ny = 4", "ny = 5"), ("symmetry = \"auto\"", "symmetry = \"xy\"")], "mesh.ny", Line("ny = 5"), "even"),
    case("winkler modulus 0", &[("modulus = 100.0", "modulus = 0.0")], "foundation.modulus", Line("modulus"), "> 0"),
    case("negative winkler modulus", &[("modulus = 100.0", "modulus = -1")], "foundation.modulus", Line("modulus"), "> 0"),
    case("half-space poisson 0.51", &[("model = \"winkler\"\nmodulus = 100.0", "model = \"half-space\"\nyoung = 10.0\npoisson = 0.51")], "foundation.poisson", Line("poisson = 0.51"), "0 ≤ ν ≤ 0.5"),
    case("half-space poisson −0.1", &[("model = \"winkler\"\nmodulus = 100.0", "model = \"half-space\"\nyoung = 10.0\npoisson = -0.1")], "foundation.poisson", Line("poisson = -0.1"), "0 ≤ ν ≤ 0.5"),
    // --- derived quantities (before any work, naming the key) ---------------------------------
    case("thickness 1e-300: D underflows", &[("thickness = 0.05", "thickness = 1e-300")], "plate.thickness", Line("thickness"), "flexural rigidity D = E t³/(12(1 − ν²)) = 0e0"),
    case("thickness 1e-60: D below 1e-150", &[("thickness = 0.05", "thickness = 1e-60")], "plate.thickness", Line("thickness"), "flexural rigidity"),
    case("young 1e300: D overflows", &[("young = 1000.0", "young = 1e300")], "plate.young", Line("young"), "flexural rigidity"),
    case("young 1e-160: shear stiffness", &[("young = 1000.0", "young = 1e-160"), ("thickness = 0.05", "thickness = 1e5")], "plate.young", Line("young"), "shear stiffness"),
    case("lx 1e200: the area overflows", &[("lx = 2.0", "lx = 1e200")], "plate.lx", Line("lx = "), "plate area lx·ly = 1e200"),
    case("winkler modulus 1e-160", &[("modulus = 100.0", "modulus = 1e-160")], "foundation.modulus", Line("modulus"), "foundation stiffness of an element"),
    case("half-space young 1e200", &[("model = \"winkler\"\nmodulus = 100.0", "model = \"half-space\"\nyoung = 1e200\npoisson = 0.15")], "foundation.young", Line("young = 1e200"), "half-space stiffness"),
    case("force 1e-200", &[("force = 1.0", "force = 1e-200")], "load[0].force", Line("force"), "point force"),
    case("pressure 1e300", &[("pressure = 2.0", "pressure = 1e300")], "load[1].pressure", Line("pressure"), "patch pressure"),
    // --- names used in file names ------------------------------------------------------------
    case("profile name with a control character", &[("name = \"x-axis\"", "name = \"x\\taxis\"")], "profile[0].name", Line("x\\taxis"), "control character"),
    case("probe name with a newline", &[("name = \"centre\"", "name = \"cen\\ntre\"")], "probe[0].name", Line("cen\\ntre"), "control character"),
    // --- unknown values -----------------------------------------------------------------------
    case("unknown theory", &[("theory = \"mindlin\"", "theory = \"reissner\"")], "plate.theory", Line("theory"), "\"mindlin\", \"kirchhoff\""),
    case("unknown symmetry", &[("symmetry = \"auto\"", "symmetry = \"z\"")], "mesh.symmetry", Line("symmetry"), "\"xy\""),
    case("unknown foundation model", &[("model = \"winkler\"", "model = \"pasternak\"")], "foundation.model", Line("model"), "\"half-space\""),
    case("unknown interpolation", &[("modulus = 100.0\n", "modulus = 100.0\ninterpolation = \"quadratic\"\n")], "foundation.interpolation", Line("interpolation"), "\"lumped\""),
    case("unknown contact", &[("modulus = 100.0\n", "modulus = 100.0\ncontact = \"glued\"\n")], "foundation.contact", Line("contact"), "\"bilateral\""),
    case("unknown pressure discretization", &[("modulus = 100.0\n", "modulus = 100.0\npressure = \"quadratic\"\n")], "foundation.pressure", Line("pressure = \"quadratic\""), "\"constant-collocation\""),
    case("bad edge name", &[("edge = \"x-\"", "edge = \"left\"")], "support[0].edge", Line("edge"), "\"x-\", \"x+\", \"y-\", \"y+\""),
    case("bad support kind", &[("kind = \"simple\"", "kind = \"pinned\"")], "support[0].kind", Line("pinned"), "\"clamped\""),
    case("unknown load kind", &[("kind = \"point\"", "kind = \"circle\"")], "load[0].kind", Line("\"circle\""), "\"edge-moment\""),
    case("schema 2", &[("schema = 1", "schema = 2")], "schema", Line("schema"), "schema = 1"),
    case("formulation 4", &[("formulation = \"auto\"", "formulation = 4")], "solver.formulation", Line("formulation"), "1, 2, 3"),
    case("formulation as a quoted number", &[("formulation = \"auto\"", "formulation = \"2\"")], "solver.formulation", Line("formulation"), "without quotes"),
    case("lcp simplex", &[("lcp = \"auto\"", "lcp = \"simplex\"")], "solver.lcp", Line("lcp"), "\"lemke\""),
    // --- keys that do not apply ---------------------------------------------------------------
    case("shear_factor on a Kirchhoff plate", &[("theory = \"mindlin\"", "theory = \"kirchhoff\""), ("poisson = 0.3\n", "poisson = 0.3\nshear_factor = 0.8\n")], "plate.shear_factor", Line("shear_factor"), "Mindlin plates only"),
    case("modulus for a half-space", &[("model = \"winkler\"", "model = \"half-space\"\nyoung = 10.0\npoisson = 0.15")], "foundation.modulus", Line("modulus"), "winkler"),
    case("interpolation for a half-space", &[("model = \"winkler\"\nmodulus = 100.0", "model = \"half-space\"\nyoung = 10.0\npoisson = 0.15\ninterpolation = \"lumped\"")], "foundation.interpolation", Line("interpolation"), "winkler"),
    case("half-space young for winkler", &[("modulus = 100.0\n", "modulus = 100.0\nyoung = 5.0\n")], "foundation.young", Line("young = 5.0"), "half-space"),
    case("modulus with no foundation", &[("model = \"winkler\"", "model = \"none\"")], "foundation.modulus", Line("modulus"), "model = \"none\""),
    case("pressure with no foundation", &[("model = \"winkler\"\nmodulus = 100.0", "model = \"none\"\npressure = \"constant\"")], "foundation.pressure", Line("pressure = \"constant\""), "model = \"none\""),
    case("force on a patch load", &[("pressure = 2.0\n", "pressure = 2.0\nforce = 3.0\n")], "load[1].force", Line("force = 3.0"), "does not apply to a patch load"),
    case("pressure on a point load", &[(LOAD0, "kind = \"point\"\nx = 0.5\ny = 0.25\nforce = 1.0\npressure = 1.0\n")], "load[0].pressure", Line("pressure = 1.0"), "does not apply to a point load"),
    // --- loads --------------------------------------------------------------------------------
    case("no loads", &[(LOADS, "")], "load", Nowhere, "at least one [[load]]"),
    case("point load outside the plate", &[("x = 0.5\n", "x = 1.5\n")], "load[0].x", Line("x = 1.5"), "inside the plate"),
    case("point load outside in y", &[("y = 0.25\n", "y = -0.75\n")], "load[0].y", Line("y = -0.75"), "inside the plate"),
    case("zero force", &[("force = 1.0", "force = 0.0")], "load[0].force", Line("force"), "≠ 0"),
    case("patch reversed", &[("x = [-0.5, 0.5]", "x = [0.5, -0.5]")], "load[1].x", Line("x = [0.5, -0.5]"), "x0 < x1"),
    case("patch outside the plate", &[("y = [-0.25, 0.25]", "y = [-0.25, 0.75]")], "load[1].y", Line("y = [-0.25, 0.75]"), "inside the plate"),
    case("zero pressure", &[("pressure = 2.0", "pressure = 0")], "load[1].pressure", Line("pressure"), "≠ 0"),
    case("edge moment on a clamped edge", &[("kind = \"simple\"", "kind = \"clamped\""), ("pressure = 2.0\n", "pressure = 2.0\n\n[[load]]\nkind = \"edge-moment\"\nedge = \"x-\"\nmoment = 5.0\n")], "load[2].edge", Nth("edge = \"x-\"", 1), "clamped"),
    case("edge moment on a bad edge", &[("pressure = 2.0\n", "pressure = 2.0\n\n[[load]]\nkind = \"edge-moment\"\nedge = \"top\"\nmoment = 5.0\n")], "load[2].edge", Line("\"top\""), "\"y+\""),
    // --- supports -----------------------------------------------------------------------------
    case("duplicate support edge", &[(SUPPORT, "[[support]]\nedge = \"x-\"\nkind = \"simple\"\n\n[[support]]\nedge = \"x-\"\nkind = \"clamped\"\n\n")], "support[1].edge", Nth("edge = \"x-\"", 1), "at most once"),
    case("no foundation and no supports", &[("model = \"winkler\"\nmodulus = 100.0", "model = \"none\""), (SUPPORT, "")], "foundation.model", Line("model = \"none\""), "no equilibrium"),
    case("no foundation, one simple edge", &[("model = \"winkler\"\nmodulus = 100.0", "model = \"none\"")], "support[0].edge", Line("edge = \"x-\""), "mechanism"),
    // --- probes and profiles ------------------------------------------------------------------
    case("duplicate probe name", &[("[[profile]]", "[[probe]]\nname = \"centre\"\nx = 0.5\ny = 0.0\n\n[[profile]]")], "probe[1].name", Nth("name = \"centre\"", 1), "duplicate"),
    case("empty probe name", &[("name = \"centre\"", "name = \"\"")], "probe[0].name", Line("name = \"\""), "non-empty"),
    case("probe outside the plate", &[("x = 0.0\ny = 0.0", "x = 3.0\ny = 0.0")], "probe[0].x", Line("x = 3.0"), "inside the plate"),
    case("profile with one point", &[("points = 41", "points = 1")], "profile[0].points", Line("points"), "between 2 and 10000"),
    case("profile with too many points", &[("points = 41", "points = 20000")], "profile[0].points", Line("points"), "between 2 and 10000"),
    case("profile from == to", &[("to = [1.0, 0.0]", "to = [-1.0, 0.0]")], "profile[0].to", Line("to = "), "differ"),
    case("profile endpoint outside", &[("from = [-1.0, 0.0]", "from = [-1.0, 0.6]")], "profile[0].from", Line("from"), "inside the plate"),
    case("profile point of one number", &[("to = [1.0, 0.0]", "to = [1.0]")], "profile[0].to", Line("to = "), "found 1 element"),
    case("duplicate profile name", &[("[solver]", "[[profile]]\nname = \"x-axis\"\nfrom = [0.0, -0.5]\nto = [0.0, 0.5]\npoints = 3\n\n[solver]")], "profile[1].name", Nth("name = \"x-axis\"", 1), "duplicate"),
    // --- symmetry -----------------------------------------------------------------------------
    case("symmetry y with an asymmetric load", &[("symmetry = \"auto\"", "symmetry = \"y\"")], "mesh.symmetry", Line("symmetry"), "load[0]"),
    case("symmetry x with an asymmetric support", &[("symmetry = \"auto\"", "symmetry = \"x\"")], "mesh.symmetry", Line("symmetry"), "support[0]"),
    case("symmetry x with an asymmetric load", &[("symmetry = \"auto\"", "symmetry = \"x\""), (SUPPORT, "")], "mesh.symmetry", Line("symmetry"), "load[0]"),
];

fn apply(case: &Case) -> String {
    let mut text = BASE.to_string();
    for (old, new) in case.edits {
        assert_eq!(text.matches(old).count(), 1, "case {:?}: {old:?} must occur exactly once", case.name);
        text = text.replacen(old, new, 1);
    }
    text
}

fn line_of(text: &str, at: At) -> Option<usize> {
    let (needle, n) = match at {
        Line(s) => (s, 0),
        Nth(s, n) => (s, n),
        Nowhere => return None,
    };
    let found = text.lines().enumerate().filter(|(_, l)| l.contains(needle)).nth(n).map(|(i, _)| i + 1);
    assert!(found.is_some(), "marker {needle:?} #{n} not in the text");
    found
}

#[test]
fn base_scene_is_valid() {
    let s = Scene::from_toml_str(BASE).unwrap();
    assert_eq!(s.loads.len(), 2);
}

#[test]
fn malformed_scenes_are_refused_with_key_line_and_value() {
    assert!(CASES.len() >= 30);
    let mut failures = Vec::new();
    for case in CASES {
        let text = apply(case);
        let want_line = line_of(&text, case.at);
        let got = std::panic::catch_unwind(|| Scene::from_toml_str(&text));
        let err = match got {
            Err(_) => {
                failures.push(format!("{}: PANICKED", case.name));
                continue;
            }
            Ok(Ok(_)) => {
                failures.push(format!("{}: accepted", case.name));
                continue;
            }
            Ok(Err(e)) => e,
        };
        let shown = err.to_string();
        let mut problems = Vec::new();
        if err.key != case.key {
            problems.push(format!("key {:?}, want {:?}", err.key, case.key));
        }
        if err.line != want_line {
            problems.push(format!("line {:?}, want {want_line:?}", err.line));
        }
        if !err.message.contains(case.says) {
            problems.push(format!("message lacks {:?}", case.says));
        }
        if err.message.trim().is_empty() {
            problems.push("empty message".to_string());
        }
        if !shown.contains(&err.key) {
            problems.push("display lacks the key".to_string());
        }
        // The value, when there is one, is quoted as written in the file.
        if !err.value.is_empty() && !text.contains(err.value.trim_end_matches('…')) {
            problems.push(format!("value {:?} is not as written", err.value));
        }
        if let Some(l) = err.line {
            if !shown.starts_with(&format!("line {l}: ")) {
                problems.push("display lacks the line".to_string());
            }
        }
        if !problems.is_empty() {
            failures.push(format!("{}: {} [{shown}]", case.name, problems.join("; ")));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        CASES.len(),
        failures.join("\n")
    );
}

#[test]
fn errors_quote_the_value_as_written() {
    let text = BASE.replace("poisson = 0.3", "poisson = 5e-1");
    let e = Scene::from_toml_str(&text).unwrap_err();
    assert_eq!(e.value, "5e-1");
    let text = BASE.replace("lcp = \"auto\"", "lcp = \"simplex\"");
    let e = Scene::from_toml_str(&text).unwrap_err();
    assert_eq!(e.value, "\"simplex\"");
    assert_eq!(e.to_string(), format!("line 50: solver.lcp = \"simplex\": {}", e.message));
}

#[test]
fn file_errors() {
    let dir = std::env::temp_dir().join(format!("scene_errors_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.toml");
    std::fs::write(&good, BASE).unwrap();
    assert!(Scene::from_file(&good).is_ok());
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, BASE.replace("nx = 8", "nx = 0")).unwrap();
    match Scene::from_file(&bad) {
        Err(tensionless::Error::Scene(e)) => {
            assert_eq!((e.key.as_str(), e.line), ("mesh.nx", Some(13)))
        }
        other => panic!("{other:?}"),
    }
    let binary = dir.join("binary.toml");
    std::fs::write(&binary, [0xff, 0xfe, 0x00]).unwrap();
    assert!(matches!(Scene::from_file(&binary), Err(tensionless::Error::Scene(_))));
    assert!(matches!(Scene::from_file(dir.join("missing.toml")), Err(tensionless::Error::Io { .. })));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Names become file names (`profile-NAME.svg`): a 300-character name passed `check` and failed
/// after the solve with "File name too long", leaving an empty output folder. Now it is refused
/// at validation, naming the key and the line.
#[test]
fn long_names_are_refused_before_the_solve() {
    let long = "p".repeat(300);
    for (old, key) in [("name = \"x-axis\"", "profile[0].name"), ("name = \"centre\"", "probe[0].name")] {
        let text = BASE.replace(old, &format!("name = \"{long}\""));
        let e = Scene::from_toml_str(&text).unwrap_err();
        assert_eq!(e.key, key);
        assert_eq!(e.line, line_of(&text, Line("ppppp")));
        assert!(e.message.contains("300 bytes") && e.message.contains("at most 100"), "{e}");
    }
    let ok = "q".repeat(100);
    assert!(Scene::from_toml_str(&BASE.replace("name = \"x-axis\"", &format!("name = \"{ok}\""))).is_ok());
}
