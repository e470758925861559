"""The package against the CLI, bit for bit.

Goal: ``Result.to_json()`` is the CLI's ``result.json`` byte for byte (the same writer), and
every numpy array equals the CLI's numbers to the last bit: nodal fields against ``nodes.csv``
(written in shortest round-trip form, so parsing gives the exact doubles back), profiles and
probes against the JSON, connectivity against the VTK file, the VTK file itself.

Scenes: three built-in examples of different kinds — ex33-center (the paper's §3.3, Mindlin Q8
on tensionless Winkler, symmetry xy), ex32-point-g30 (§3.2, Kirchhoff on a tensionless
half-space, dense condensed path), raft-l (an L-shaped outline: masked grid, unstructured VTK).

Tolerance: none — identity. The only bytes allowed to differ are the wall times and the peak
memory of the process (``solve.seconds.*``, ``solve.peak_memory_mb``), which differ between any
two runs; they are masked in both texts before comparing.
"""

from __future__ import annotations

import csv
import json
import re
import subprocess

import numpy as np
import pytest

import tensionless as tl

SCENES = ["ex33-center", "ex32-point-g30", "raft-l"]

_PEAK = re.compile(r'("peak_memory_mb": )[-0-9.e+]+')
_SECONDS = re.compile(r'("[a-z_]*seconds": )[-0-9.e+]+')


def _mask(text: str) -> str:
    """The text with every wall time (the ``seconds`` objects, keys ending in ``seconds``) and
    the peak memory replaced by a letter; every other byte kept."""
    out = []
    in_seconds = False
    for line in text.splitlines(keepends=True):
        if '"seconds": {' in line:
            in_seconds = True
        if in_seconds:
            line = re.sub(r'(": )[-0-9.e+]+', r"\1T", line)
            if line.strip().startswith("}"):
                in_seconds = False
        out.append(_PEAK.sub(r"\1M", _SECONDS.sub(r"\1T", line)))
    return "".join(out)


def _bits(a) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


def _same_bits(a, b) -> bool:
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and bool(np.all((_bits(a) == _bits(b)) | (np.isnan(a) & np.isnan(b))))


@pytest.fixture(scope="module", params=SCENES)
def pair(request, cli, tmp_path_factory):
    name = request.param
    out = tmp_path_factory.mktemp(name)
    subprocess.run([cli, "run", name, "--out", str(out)], check=True, capture_output=True)
    return name, out, tl.run(tl.example(name))


def test_to_json_is_the_cli_result_json_byte_for_byte(pair):
    name, out, result = pair
    cli_text = (out / "result.json").read_text(encoding="utf-8")
    ours = result.to_json()
    assert _mask(ours) == _mask(cli_text), name
    # and the masking hid nothing but numbers of the timing lines
    assert len(ours.splitlines()) == len(cli_text.splitlines())


def test_run_json_on_stdout_is_the_result_json_text(cli):
    # `run --json` prints what result.json holds, one trailing newline included (it used to
    # print a second one)
    printed = subprocess.run([cli, "run", "ex31", "--json"], check=True, capture_output=True, text=True).stdout
    assert _mask(printed) == _mask(tl.run("ex31").to_json())
    assert printed.endswith("}\n") and not printed.endswith("\n\n")


def test_nodal_arrays_are_nodes_csv_bit_for_bit(pair):
    name, out, result = pair
    with open(out / "nodes.csv", encoding="utf-8") as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
    header, body = rows[0], rows[1:]
    assert list(result.fields) == header
    for j, column in enumerate(header):
        cli_values = [float(r[j]) for r in body]
        assert _same_bits(result.fields[column], cli_values), (name, column)
    assert np.array_equal(result.contact, np.array([float(r[header.index("contact")]) for r in body]) == 1.0)
    for attr in ("x", "y", "w", "reaction", "gap", "mx", "my", "mxy"):
        assert getattr(result, attr) is result.fields[attr]


def test_profiles_and_probes_are_the_json_values(pair):
    name, out, result = pair
    doc = json.loads((out / "result.json").read_text(encoding="utf-8"))
    assert doc.keys() == result.json.keys()
    for pname, profile in doc["profiles"].items():
        for key, values in profile.items():
            if isinstance(values, list) and values and not isinstance(values[0], bool):
                cli = [np.nan if v is None else v for v in values]
                assert _same_bits(result.profiles[pname][key], cli), (name, pname, key)
    for probe, fields in doc["probes"].items():
        for key, v in fields.items():
            assert result.probes[probe][key] == v, (name, probe, key)
    assert result.summary == doc["summary"] and result.model == doc["model"]


def test_vtk_is_the_cli_file_and_elements_cover_the_plate(pair, tmp_path):
    name, out, result = pair
    cli_vtk = (out / "result.vtk").read_text(encoding="utf-8")
    path = tmp_path / "ours.vtk"
    assert result.to_vtk(path) == cli_vtk
    assert path.read_text(encoding="utf-8") == cli_vtk
    # the elements are the plate cells of the nodal arrays (the vertex grid of nodes.csv; the
    # VTK file of a Mindlin scene has the finer node grid): axis-aligned rectangles,
    # counter-clockwise, covering exactly the plate (summary.plate_area, exact for a
    # rectilinear outline up to the round-off of the sum: ≤ 7000 terms, n·ε < 1e-12)
    e = result.elements
    x, y = result.x[e], result.y[e]
    assert np.all(x[:, 1] > x[:, 0]) and np.all(y[:, 1] == y[:, 0])
    assert np.all(x[:, 2] == x[:, 1]) and np.all(y[:, 2] > y[:, 1])
    assert np.all(x[:, 3] == x[:, 0]) and np.all(y[:, 3] == y[:, 2])
    area = float(np.sum((x[:, 1] - x[:, 0]) * (y[:, 2] - y[:, 1])))
    assert area == pytest.approx(result.summary["plate_area"], rel=1e-12)
    assert len(np.unique(e)) == len(result.x)  # every node is a corner of some element


def test_write_is_the_cli_file_set(pair, tmp_path):
    name, out, result = pair
    written = sorted(p.rsplit("/", 1)[-1] for p in result.write(tmp_path))
    cli_files = sorted(p.name for p in out.iterdir() if not p.name.startswith("."))
    assert written == cli_files


def test_combined_result_is_the_cli_combined_output(cli, tmp_path):
    # a scene with [[case]]s: the combined document and the --out file set of `run`
    out = tmp_path / "cli"
    subprocess.run([cli, "run", "piled-raft", "--out", str(out)], check=True, capture_output=True)
    ours = tl.run(tl.example("piled-raft"))
    assert _mask(ours.to_json()) == _mask((out / "result.json").read_text(encoding="utf-8"))
    assert ours.to_vtk() == (out / "result.vtk").read_text(encoding="utf-8")
    written = sorted(p.rsplit("/", 1)[-1] for p in ours.write(tmp_path / "py"))
    assert written == sorted(p.name for p in out.iterdir() if not p.name.startswith("."))
