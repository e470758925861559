"""Every call of the public API once, on small scenes, with what it must return.

Sources of the expected values: the scene files themselves (keys read back), the engine's own
JSON (the contract keys of docs/scenes.md), and for ``lcp`` closed-form LCP solutions:
M = [[2, 1], [1, 2]], q = (−1, −1) has z = M⁻¹(1, 1) = (1/3, 1/3), w = 0 (both components
basic); q = (1, 1) has z = 0, w = q. Tolerance for those: round-off of a 2 × 2 solve,
8 ε ‖M‖ ‖z‖ ≈ 1e-15 → 1e-14.
"""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import tensionless as tl

SMALL = """schema = 1
title = "small"
[plate]
theory = "kirchhoff"
lx = 1.0
ly = 1.0
thickness = 0.1
young = 1000.0
poisson = 0.3
[mesh]
nx = 4
ny = 4
[foundation]
model = "winkler"
modulus = 10.0
contact = "tensionless"
[[load]]
kind = "point"
x = 0.1
y = 0.0
force = 1.0
[[probe]]
name = "c"
x = 0.0
y = 0.0
"""


def test_examples_and_example():
    names = tl.examples()
    assert "ex33-center" in names and all(isinstance(d, str) and d for d in names.values())
    s = tl.example("ex31")
    assert s.source == "built-in:ex31" and s.title
    assert tl.example().source == "built-in:ex33-center"  # the CLI's default scene
    with pytest.raises(tl.SceneError) as e:
        tl.example("nope")
    assert e.value.key == "example" and e.value.value == "nope" and "ex31" in str(e.value)


def test_scene_from_toml_text_path_and_dict(tmp_path):
    a = tl.Scene.from_toml(SMALL)
    path = tmp_path / "s.toml"
    path.write_text(SMALL, encoding="utf-8")
    b = tl.Scene.from_toml(path)
    c = tl.Scene.from_toml(str(path))
    assert a == b == c and b.source == str(path) and a.source is None
    d = a.to_dict()
    assert d["plate"]["thickness"] == 0.1 and d["load"][0]["kind"] == "point"
    assert tl.Scene.from_dict(d) == a
    assert tl.Scene.from_toml(a.to_toml()) == a
    assert pickle.loads(pickle.dumps(b)) == b and pickle.loads(pickle.dumps(b)).source == b.source
    assert a.combinations == []


def test_scene_from_dict_takes_numpy_values():
    d = tl.Scene.from_toml(SMALL).to_dict()
    d["plate"]["thickness"] = np.float64(0.2)
    d["mesh"]["nx"] = np.int64(6)
    s = tl.Scene.from_dict(d)
    assert s.to_dict()["plate"]["thickness"] == 0.2 and s.to_dict()["mesh"]["nx"] == 6


def test_with_values_sets_dotted_keys():
    s = tl.Scene.from_toml(SMALL).with_values({"foundation.modulus": 20.0, "load[0].x": 0.2, "mesh.nx": 6})
    d = s.to_dict()
    assert d["foundation"]["modulus"] == 20.0 and d["load"][0]["x"] == 0.2 and d["mesh"]["nx"] == 6


def test_run_returns_numpy_fields_and_the_json_sections():
    r = tl.run(SMALL)
    assert isinstance(r, tl.Result)
    n = len(r.x)
    assert n == 25  # a 4 × 4 grid of elements has 5 × 5 vertices
    for name in ("x", "y", "w", "reaction", "gap", "mx", "my", "mxy"):
        a = getattr(r, name)
        assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape == (n,)
    assert r.contact.dtype == bool and r.elements.shape == (16, 4)
    assert set(r.summary) >= {"max_deflection", "contact_fraction", "total_load", "total_reaction"}
    assert set(r.certificate) >= {"complementarity", "min_w", "min_z", "equilibrium"}
    assert r.summary["max_deflection"] == float(np.max(r.w))
    assert r.probes["c"]["w"] == r.json["probes"]["c"]["w"]
    assert r.json["schema"] == 1 and r.title == "small"
    values = r.sweep_values()
    assert values["max_w"] == r.summary["max_deflection"] and "lifted:c" in values


def test_run_accepts_a_dict_and_a_name():
    assert tl.run(tl.Scene.from_toml(SMALL).to_dict()).summary == tl.run(SMALL).summary
    assert tl.run("ex31").title == tl.run(tl.example("ex31")).title


def test_combined_result_per_combination():
    r = tl.run("piled-raft")
    assert isinstance(r, tl.CombinedResult)
    assert r.combinations == tl.example("piled-raft").combinations and len(r.combinations) >= 2
    first = r[r.combinations[0]]
    assert isinstance(first, tl.Result) and first.w.shape == first.x.shape
    assert r.json["combinations"]  # the CLI's combined document
    only = tl.run("piled-raft", combination=r.combinations[1])
    assert only.combinations == [r.combinations[1]]
    assert np.array_equal(only[r.combinations[1]].w, r[r.combinations[1]].w)
    assert "POINT_DATA" in r.to_vtk()


def test_lcp_closed_form_solutions():
    m = np.array([[2.0, 1.0], [1.0, 2.0]])
    r = tl.lcp(m, [-1.0, -1.0])
    assert r.status == "solved" and r.solved and r.solver == "lemke" and r.n == 2
    assert np.allclose(r.z, [1 / 3, 1 / 3], rtol=0, atol=1e-14)
    assert np.allclose(r.w, [0.0, 0.0], rtol=0, atol=1e-14)
    assert set(r.certificate) >= {"complementarity", "min_w", "min_z", "residual"}
    r = tl.lcp(m, np.array([1.0, 1.0]), solver="bpp")
    assert r.solver == "bpp" and np.array_equal(r.z, [0.0, 0.0]) and np.array_equal(r.w, [1.0, 1.0])


def test_lcp_without_solution_is_a_status_not_an_exception():
    # w = −z − 1 ≥ 0 has no z ≥ 0: Lemke ends on a ray (docs/scenes.md: a normal result)
    r = tl.lcp([[-1.0]], [-1.0])
    assert r.status != "solved" and r.z is None and r.w is None and r.iterate_z.shape == (1,)


def test_help_is_useful():
    doc = tl.run.__doc__
    assert "GIL" in doc and "Ctrl-C" in doc and "SceneError" in doc
    assert "numpy" in tl.Result.__doc__ and tl.lcp.__doc__ and tl.sweep.__doc__
