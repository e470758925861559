"""Bad input and failures become typed Python exceptions, never a crash.

Goal: the classes mirror the CLI's exit codes (README "Exit codes"; python/src/errors.rs):
SceneError (2) with ``.key``, ``.value``, ``.line``; NoEquilibriumError (3); CertificateError (4);
ResourceError (5); a Rust panic becomes InternalError and the interpreter goes on. Wrong types
from Python are TypeError / ValueError naming the key. Expected messages and lines come from
the scene texts below (the line of the offending key, counted by hand) and from the engine's
refusals (docs/scenes.md: a refusal names key, value and line).
"""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import tensionless as tl
from tensionless import _tensionless as native

from test_api import SMALL


def test_scene_error_names_key_value_and_line():
    text = SMALL.replace("thickness = 0.1", "thickness = -0.1")
    line = text.splitlines().index("thickness = -0.1") + 1
    with pytest.raises(tl.SceneError) as e:
        tl.Scene.from_toml(text)
    err = e.value
    assert (err.key, err.value, err.line) == ("plate.thickness", "-0.1", line)
    assert str(err).startswith(f"line {line}: plate.thickness = -0.1: ") and err.exit_code == 2
    assert isinstance(err, ValueError)


def test_string_where_a_number_is_needed():
    text = SMALL.replace("modulus = 10.0", 'modulus = "soft"')
    with pytest.raises(tl.SceneError) as e:
        tl.Scene.from_toml(text)
    assert e.value.key == "foundation.modulus" and e.value.line == text.splitlines().index('modulus = "soft"') + 1
    d = tl.Scene.from_toml(SMALL).to_dict()
    d["foundation"]["modulus"] = "soft"
    with pytest.raises(tl.SceneError) as e:
        tl.Scene.from_dict(d)
    assert e.value.key == "foundation.modulus" and e.value.line is None  # a dict has no lines


def test_from_dict_refuses_none_and_non_values():
    d = tl.Scene.from_toml(SMALL).to_dict()
    d["plate"]["poisson"] = None
    with pytest.raises(tl.SceneError) as e:
        tl.Scene.from_dict(d)
    assert e.value.key == "plate.poisson"
    d["plate"]["poisson"] = object()
    with pytest.raises(TypeError):
        tl.Scene.from_dict(d)
    with pytest.raises(TypeError):
        tl.Scene.from_dict([1, 2])


def test_with_values_refuses_wrong_types_naming_the_key():
    s = tl.Scene.from_toml(SMALL)
    with pytest.raises(TypeError, match="foundation.modulus"):
        s.with_values({"foundation.modulus": "soft"})
    with pytest.raises(ValueError, match="foundation.modulus"):
        s.with_values({"foundation.modulus": float("nan")})
    with pytest.raises(tl.SceneError) as e:
        s.with_values({"foundation.nosuch": 1.0})
    assert "foundation.nosuch" in str(e.value)
    with pytest.raises(tl.SceneError) as e:
        s.with_values({"mesh.nx": 4.5})  # an integer key
    assert e.value.key == "mesh.nx"


def test_lcp_bad_input():
    with pytest.raises(ValueError, match="^M"):
        tl.lcp(np.ones((2, 3)), [1.0, 1.0])
    with pytest.raises(ValueError, match="^q"):
        tl.lcp(np.eye(2), [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match=r"^q\[1\]"):
        tl.lcp(np.eye(2), [1.0, np.nan])
    with pytest.raises(ValueError, match=r"^M\[0, 1\]|^M\[0,"):
        tl.lcp([[1.0, np.inf], [0.0, 1.0]], [1.0, 1.0])
    with pytest.raises(TypeError, match="^M"):
        tl.lcp([["a", "b"], ["c", "d"]], [1.0, 1.0])
    with pytest.raises(ValueError, match="^M"):
        tl.lcp([[1.0, 2.0], [1.0]], [1.0, 1.0])
    with pytest.raises(tl.LcpInputError):
        tl.lcp(np.eye(2), [1.0, 1.0], solver="simplex")
    with pytest.raises(TypeError):
        tl.lcp(np.eye(2), [1.0, 1.0], solver=3)


def test_net_uplift_is_no_equilibrium():
    # a free plate on tensionless soil under a net upward load cannot be in equilibrium
    with pytest.raises(tl.NoEquilibriumError) as e:
        tl.run(SMALL.replace("force = 1.0", "force = -1.0"))
    assert e.value.exit_code == 3


def test_memory_budget_is_a_resource_error():
    with pytest.raises(tl.ResourceError) as e:
        tl.run(SMALL, memory_mb=1e-6)
    assert e.value.exit_code == 5 and isinstance(e.value, MemoryError)
    with pytest.raises(TypeError, match="memory_mb"):
        tl.run(SMALL, memory_mb="lots")


def test_combination_of_a_plain_scene_is_refused():
    with pytest.raises(tl.SceneError) as e:
        tl.run(SMALL, combination="ULS")
    assert e.value.key == "combination"


@pytest.mark.parametrize(
    "kind, cls, code",
    [
        ("certificate", tl.CertificateError, 4),
        ("unsolved", tl.CertificateError, 4),
        ("numerical", tl.CertificateError, 4),
        ("ill-posed", tl.NoEquilibriumError, 3),
        ("resource", tl.ResourceError, 5),
        ("unsupported", tl.UnsupportedError, 2),
        ("io", tl.FileError, 1),
    ],
)
def test_every_engine_error_maps_to_its_class(kind, cls, code):
    with pytest.raises(cls) as e:
        native._raise_engine_error(kind, "why")
    assert e.value.exit_code == code and "why" in str(e.value)
    if cls is tl.CertificateError:
        assert e.value.kind == kind
    back = pickle.loads(pickle.dumps(e.value))  # Dask ships exceptions between processes
    assert type(back) is cls and str(back) == str(e.value)


def test_scene_error_pickles_with_its_fields():
    with pytest.raises(tl.SceneError) as e:
        tl.Scene.from_toml(SMALL.replace("nx = 4", "nx = 0"))
    back = pickle.loads(pickle.dumps(e.value))
    assert (back.key, back.value, back.line, str(back)) == (e.value.key, e.value.value, e.value.line, str(e.value))


def test_a_panic_becomes_internal_error_and_the_interpreter_survives():
    with pytest.raises(tl.InternalError, match="forced internal error"):
        native._force_panic()
    assert tl.run(SMALL).summary["total_load"] == 1.0  # the engine still works afterwards


def test_missing_file_is_a_file_error(tmp_path):
    with pytest.raises(tl.FileError):
        tl.Scene.from_toml(tmp_path / "none.toml")
    with pytest.raises(tl.FileError, match="no scene file"):
        tl.run(str(tmp_path / "none.toml"))  # not a file, not a built-in name, not TOML
