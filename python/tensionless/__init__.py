"""Plates on tensionless elastic foundations, from Python.

A thin layer over the Rust engine ``tensionless`` (Silva, Silveira & Gonçalves 2001, Int. J.
Solids Struct. 38: Kirchhoff or Mindlin plates on Winkler springs or an elastic half-space that
reacts in compression only; the unilateral contact is a linear complementarity problem solved by
Lemke's algorithm, and every answer is certified)::

    import tensionless as tl

    scene = tl.example("ex33-center")            # or tl.Scene.from_toml("raft.toml")
    result = tl.run(scene)                        # GIL released; Ctrl-C interrupts
    result.summary["max_deflection"], result.w    # dict; numpy arrays per node
    result.to_json()                              # the CLI's result.json, byte for byte

    frame = tl.sweep(scene, {"foundation.modulus": [0.02, 0.08, 0.3]})   # a pandas DataFrame

Scenes are the TOML files of the CLI (docs/scenes.md); a dict with the same keys works too
(:meth:`Scene.from_dict`). Errors are the classes of :mod:`tensionless.errors`. The full guide
is docs/python.md of the repository.
"""

from __future__ import annotations

import functools as _functools
import json as _json
import math as _math
import os as _os
from typing import Any, Mapping

import numpy as _np

from . import _tensionless as _native
from .errors import (
    CertificateError,
    FileError,
    InternalError,
    LcpInputError,
    NoEquilibriumError,
    ResourceError,
    SceneError,
    TensionlessError,
    UnsupportedError,
)

__version__: str = _native.__version__

__all__ = [
    "Scene",
    "Result",
    "CombinedResult",
    "LcpResult",
    "run",
    "lcp",
    "examples",
    "example",
    "sweep",
    "combinations",
    "TensionlessError",
    "SceneError",
    "UnsupportedError",
    "LcpInputError",
    "NoEquilibriumError",
    "CertificateError",
    "ResourceError",
    "FileError",
    "InternalError",
]


def _jsonable(value: Any) -> Any:
    """numpy scalars and arrays as plain Python numbers and lists (for :meth:`Scene.from_dict`)."""
    if isinstance(value, _np.generic):
        return value.item()
    if isinstance(value, _np.ndarray):
        return value.tolist()
    if isinstance(value, tuple):
        return list(value)
    raise TypeError(f"a scene value must be a number, string, bool, list or dict, not {type(value).__name__}")


class Scene:
    """A validated scene: the TOML text of the CLI's scene files (docs/scenes.md).

    Build it with :meth:`from_toml` (a file or TOML text), :meth:`from_dict` (a dict mirroring
    the TOML keys), or :func:`example`. It is immutable: :meth:`with_values` returns a new scene.
    Pickles as its text (that is how it travels to Dask workers).
    """

    __slots__ = ("_text", "_source", "_combinations")

    def __init__(self, text: str, source: str | None = None) -> None:
        """A scene from TOML text; ``source`` names it in the result's input echo (the CLI's file
        name, ``built-in:NAME`` for a built-in scene). Raises :class:`SceneError`."""
        if not isinstance(text, str):
            raise TypeError(f"a scene's text must be str, not {type(text).__name__}")
        self._combinations = _native.check_scene(text)
        self._text = text
        self._source = source

    @classmethod
    def from_toml(cls, path_or_text: str | _os.PathLike[str]) -> "Scene":
        """A scene from a TOML file (a path: ``str`` naming an existing file, or ``os.PathLike``)
        or from TOML text. Errors name the key, the value and the line."""
        if isinstance(path_or_text, _os.PathLike) or (
            isinstance(path_or_text, str) and "\n" not in path_or_text and _os.path.isfile(path_or_text)
        ):
            path = _os.fspath(path_or_text)
            try:
                with open(path, encoding="utf-8") as f:
                    text = f.read()
            except OSError as e:
                raise FileError(f"cannot read the scene file {path}: {e}") from e
            except UnicodeDecodeError as e:
                raise SceneError(f"{path}: the scene file is not UTF-8 text: {e}") from e
            return cls(text, source=str(path))
        if not isinstance(path_or_text, str):
            raise TypeError(f"from_toml takes a path or TOML text, not {type(path_or_text).__name__}")
        if "\n" not in path_or_text and "=" not in path_or_text:
            # one line and no key: a file name that is not there, not TOML text
            raise FileError(f"no scene file {path_or_text!r} (and it is not TOML text)")
        return cls(path_or_text)

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> "Scene":
        """A scene from a dict with the keys of the TOML file (``{"plate": {"lx": 1.0, ...},
        "load": [{"kind": "point", ...}], ...}``): no second schema. Errors name the dotted key
        (no line)."""
        if not isinstance(d, Mapping):
            raise TypeError(f"from_dict takes a dict, not {type(d).__name__}")
        text = _native.scene_from_json(_json.dumps(d, default=_jsonable, allow_nan=True))
        return cls(text)

    def to_toml(self) -> str:
        """The scene as the engine writes it (every key it holds, in canonical order)."""
        return _native.scene_to_toml(self._text)

    def to_dict(self) -> dict[str, Any]:
        """The scene as a dict of TOML keys (of :meth:`to_toml`); ``Scene.from_dict`` takes it back."""
        return _json.loads(_native.scene_to_json(self._text))

    @property
    def text(self) -> str:
        """The TOML text the scene was made from (as written)."""
        return self._text

    @property
    def source(self) -> str | None:
        """The name of the scene's file in the result's input echo (``None``: text or dict)."""
        return self._source

    @property
    def title(self) -> str:
        """The scene's title."""
        return str(self.to_dict().get("title", ""))

    @property
    def combinations(self) -> list[str]:
        """The names of the load combinations the engine solves, in order (empty for a scene
        without ``[[case]]``s)."""
        return list(self._combinations)

    def with_values(self, values: Mapping[str, float]) -> "Scene":
        """A new scene with each dotted key (``foundation.modulus``, ``load[0].x``, ``mesh.nx``)
        set to its number, validated as if written in the file (the CLI's ``sweep --set``)."""
        pairs = _check_values(values)
        return Scene(_native.with_values(self._text, pairs, self._text))

    def __reduce__(self) -> tuple[Any, ...]:
        return (Scene, (self._text, self._source))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Scene) and self.to_toml() == other.to_toml()

    def __hash__(self) -> int:
        return hash(self.to_toml())

    def __repr__(self) -> str:
        where = f" from {self._source}" if self._source else ""
        return f"<tensionless.Scene {self.title!r}{where}>"


def _number(key: str, v: Any) -> float:
    """A finite float for ``key`` (TypeError / ValueError naming the key otherwise)."""
    if isinstance(v, bool) or not isinstance(v, (int, float, _np.integer, _np.floating)):
        raise TypeError(f"{key}: expected a number, got {type(v).__name__} {v!r}")
    f = float(v)
    if not _math.isfinite(f):
        raise ValueError(f"{key}: expected a finite number, got {f!r}")
    return f


def _check_values(values: Mapping[str, Any]) -> list[tuple[str, float]]:
    if not isinstance(values, Mapping):
        raise TypeError(f"values must be a dict of dotted key → number, not {type(values).__name__}")
    pairs = []
    for key, v in values.items():
        if not isinstance(key, str):
            raise TypeError(f"a scene key must be a str such as 'foundation.modulus', not {key!r}")
        pairs.append((key, _number(key, v)))
    return pairs


def _scene(scene: Scene | str | _os.PathLike[str] | Mapping[str, Any]) -> Scene:
    """A :class:`Scene` from a scene, a path, TOML text, a built-in scene's name or a dict."""
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, Mapping):
        return Scene.from_dict(scene)
    if isinstance(scene, str) and "\n" not in scene and not _os.path.isfile(scene):
        if any(scene == name for name in examples()):
            return example(scene)
    if isinstance(scene, (str, _os.PathLike)):
        return Scene.from_toml(scene)
    raise TypeError(f"expected a Scene, a path, TOML text or a dict, not {type(scene).__name__}")


def _column(values: list[Any]) -> Any:
    """A JSON list as a numpy array (``null`` → NaN, as the JSON writes non-finite numbers)."""
    if values and all(isinstance(v, bool) for v in values):
        return _np.array(values, dtype=bool)
    if all(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in values):
        return _np.array([_math.nan if v is None else v for v in values], dtype=_np.float64)
    return values


def _frombytes(b: bytes, dtype: str) -> Any:
    a = _np.frombuffer(b, dtype=dtype)
    return a


class Result:
    """The certified result of one scene (``tensionless.run``).

    Nodal fields are numpy arrays over the vertices of the plate's element grid (full plate,
    also when a symmetric part was modelled; x fastest; an L-shaped or perforated plate only
    where there is plate): ``x``, ``y``, ``w``, ``reaction``, ``gap``, ``contact`` (bool),
    ``mx``, ``my``, ``mxy``, ``qx``/``qy`` (None when the element has none) and every column of
    the CLI's ``nodes.csv`` in :attr:`fields`; ``elements`` is the cells' connectivity
    (``(n, 4)`` node numbers, counter-clockwise). The JSON document's sections are dicts:
    :attr:`model`, :attr:`solve`, :attr:`summary`, :attr:`certificate`, :attr:`probes`, and
    :attr:`profiles` (each a dict of numpy arrays). Every number is bit for bit the CLI's.
    """

    def __init__(self, native: Any) -> None:
        self._native = native

    # (each built on first use: a caller that reads only the summary pays for nothing else)
    @_functools.cached_property
    def json(self) -> dict[str, Any]:
        """The result JSON as a dict (docs/scenes.md "Result JSON")."""
        return dict(_json.loads(self._native.to_json()))

    @_functools.cached_property
    def fields(self) -> dict[str, Any]:
        """Every column of ``nodes.csv`` by name (numpy float64 arrays, ``contact`` as 1/0)."""
        return {name: _frombytes(b, "<f8") for name, b in self._native.nodes()}

    @_functools.cached_property
    def elements(self) -> Any:
        """Plate cells as ``(n, 4)`` node numbers (rows of the nodal arrays), counter-clockwise."""
        return _frombytes(self._native.quads(), "<u8").astype(_np.int64).reshape(-1, 4)

    @_functools.cached_property
    def profiles(self) -> dict[str, dict[str, Any]]:
        """Profile name → its columns (``x``, ``y``, ``w``, ``reaction``, ``gap``, ``mx``, …) as arrays."""
        return {
            name: {k: _column(v) if isinstance(v, list) else v for k, v in p.items()}
            for name, p in self.json.get("profiles", {}).items()
        }

    def _field(self, name: str) -> Any:
        return self.fields.get(name)

    x = property(lambda self: self._field("x"), doc="node x coordinates")
    y = property(lambda self: self._field("y"), doc="node y coordinates")
    w = property(lambda self: self._field("w"), doc="deflection, positive toward the foundation")
    reaction = property(lambda self: self._field("reaction"), doc="contact pressure, positive in compression")
    gap = property(lambda self: self._field("gap"), doc="distance to the foundation surface, positive where lifted")
    mx = property(lambda self: self._field("mx"), doc="bending moment mx per unit length (sagging positive)")
    my = property(lambda self: self._field("my"), doc="bending moment my per unit length (sagging positive)")
    mxy = property(lambda self: self._field("mxy"), doc="twisting moment mxy per unit length")
    qx = property(lambda self: self._field("qx"), doc="transverse shear force qx per unit length (None: none)")
    qy = property(lambda self: self._field("qy"), doc="transverse shear force qy per unit length (None: none)")

    @property
    def contact(self) -> Any:
        """The engine's contact flag per node (bool array)."""
        return self.fields["contact"] != 0.0

    @property
    def title(self) -> str:
        return str(self.json["title"])

    @property
    def model(self) -> dict[str, Any]:
        """The JSON's ``model`` section (theory, foundation, elements, nodes, dofs, …)."""
        return self.json["model"]

    @property
    def solve(self) -> dict[str, Any]:
        """The JSON's ``solve`` section (formulation, lcp, pivots, certificate, seconds, …)."""
        return self.json["solve"]

    @property
    def summary(self) -> dict[str, Any]:
        """The JSON's ``summary`` (max_deflection, contact_fraction, total_reaction, …)."""
        return self.json["summary"]

    @property
    def certificate(self) -> dict[str, Any]:
        """The solution's certificate in the scene's units (``solve.certificate``:
        complementarity, min_w, min_z, equilibrium, …); ``certificate_relative`` is the same
        against the problem's own scales."""
        return self.json["solve"]["certificate"]

    @property
    def certificate_relative(self) -> dict[str, Any]:
        return self.json["solve"].get("certificate_relative", {})

    @property
    def probes(self) -> dict[str, dict[str, Any]]:
        """Probe name → every field at that point."""
        return self.json.get("probes", {})

    def sweep_values(self) -> dict[str, float]:
        """The numeric columns of the CLI's sweep table for this result (contact_fraction,
        contact_area, max_w, max_reaction, max_abs_mx, max_abs_my, lifted:NAME per probe,
        complementarity, balance_relative)."""
        return dict(self._native.sweep_values())

    def to_json(self) -> str:
        """The result JSON: byte for byte the CLI's ``result.json`` (``tensionless run --out``;
        ``run --json`` prints the same text followed by one more newline)."""
        return self._native.to_json()

    def to_vtk(self, path: str | _os.PathLike[str] | None = None, z_up: bool = False) -> str:
        """The CLI's ``result.vtk`` (legacy ASCII VTK for ParaView); written to ``path`` when
        given. ``z_up``: as ``--vtk-z-up``. Returns the text."""
        text = self._native.to_vtk(bool(z_up))
        if path is not None:
            try:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(text)
            except OSError as e:
                raise FileError(f"cannot write {_os.fspath(path)}: {e}") from e
        return text

    def write(self, directory: str | _os.PathLike[str], z_up: bool = False) -> list[str]:
        """Writes the CLI's ``--out`` files into ``directory`` (result.json, result.vtk, SVG
        plots, nodes.csv, profile CSVs, report.html); returns their paths."""
        return self._native.write(_os.fspath(directory), bool(z_up))

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"<tensionless.Result {self.title!r}: max w {s.get('max_deflection')}, "
            f"contact {s.get('contact_fraction')}>"
        )


class CombinedResult:
    """The result of a scene with ``[[case]]``s: every combination's :class:`Result`
    (``result["SLS-1"]``, :attr:`results`) and the envelope (:attr:`json`: the CLI's combined
    document)."""

    def __init__(self, native: Any) -> None:
        self._native = native
        self.json: dict[str, Any] = _json.loads(native.to_json())
        self.combinations: list[str] = list(native.combinations())
        self.results: dict[str, Result] = {
            name: Result(native.combination(i)) for i, name in enumerate(self.combinations)
        }

    def __getitem__(self, name: str) -> Result:
        return self.results[name]

    @property
    def title(self) -> str:
        return str(self.json.get("title", ""))

    def to_json(self) -> str:
        """The CLI's combined ``result.json``, byte for byte."""
        return self._native.to_json()

    def to_vtk(self, path: str | _os.PathLike[str] | None = None) -> str:
        """The CLI's combined ``result.vtk`` (every combination's fields and the envelope)."""
        text = self._native.to_vtk(False)
        if path is not None:
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        return text

    def write(self, directory: str | _os.PathLike[str]) -> list[str]:
        """Writes the CLI's ``--out`` files of a scene with cases into ``directory``."""
        return self._native.write(_os.fspath(directory), False)

    def __repr__(self) -> str:
        return f"<tensionless.CombinedResult {self.title!r}: {len(self.combinations)} combinations>"


def run(
    scene: Scene | str | _os.PathLike[str] | Mapping[str, Any],
    combination: str | None = None,
    memory_mb: float | None = None,
) -> Result | CombinedResult:
    """Solves a scene as ``tensionless run`` does and returns its certified result.

    ``scene``: a :class:`Scene`, a path, TOML text, a built-in scene's name or a dict of TOML
    keys. A scene with ``[[case]]``s gives a :class:`CombinedResult` (``combination``: only that
    one, as ``--combination``). ``memory_mb``: the memory budget (``--memory-mb``; default
    ``TENSIONLESS_MEMORY_MB``, else half of the machine's memory).

    The GIL is released while the engine works, so solves on several threads run in parallel;
    Ctrl-C interrupts a solve (``KeyboardInterrupt``) at the engine's next stage, pivot or
    iteration. Raises :class:`SceneError`, :class:`NoEquilibriumError`,
    :class:`CertificateError`, :class:`ResourceError` (docs/python.md, "Exceptions").
    """
    s = _scene(scene)
    if combination is not None and not isinstance(combination, str):
        raise TypeError(f"combination must be a str, not {type(combination).__name__}")
    if memory_mb is not None:
        memory_mb = _number("memory_mb", memory_mb)
    native = _native.run(s._text, s._source, combination, memory_mb)
    return CombinedResult(native) if native.is_combined() else Result(native)


class LcpResult:
    """A solved LCP ``w = M z + q, z ≥ 0, w ≥ 0, zᵀw = 0`` (``tensionless.lcp``).

    ``status`` is "solved" or why not ("ray_termination", "max_pivots", …): a status other than
    solved is a normal result, and then ``z``/``w`` are ``None`` (the solver's last iterate is in
    ``iterate_z``/``iterate_w``). ``certificate``: complementarity, min_w, min_z, residual, ….
    """

    def __init__(self, text: str, z: bytes, w: bytes) -> None:
        self.json: dict[str, Any] = _json.loads(text)
        self._text = text
        self.status: str = self.json["status"]
        self.solver: str = self.json["solver"]
        self.n: int = self.json["n"]
        self.pivots: int = self.json["pivots"]
        self.certificate: dict[str, Any] = self.json["certificate"]
        self.iterate_z = _frombytes(z, "<f8")
        self.iterate_w = _frombytes(w, "<f8")
        self.z = self.iterate_z if self.solved else None
        self.w = self.iterate_w if self.solved else None

    @property
    def solved(self) -> bool:
        return self.status == "solved"

    def to_json(self) -> str:
        """The document of ``tensionless lcp --json`` (compact)."""
        return self._text

    def __repr__(self) -> str:
        return f"<tensionless.LcpResult n={self.n} {self.status} by {self.solver}, {self.pivots} pivots>"


def lcp(M: Any, q: Any, solver: str = "lemke") -> LcpResult:
    """Solves the LCP ``w = M z + q, z ≥ 0, w ≥ 0, zᵀw = 0`` as ``tensionless lcp`` does.

    ``M``: an ``n × n`` array, ``q``: ``n`` numbers (finite); ``solver``: "lemke" (default),
    "bpp", "clarabel", "enumerate" or "auto". Returns an :class:`LcpResult` (``z``, ``w``,
    ``status``, ``certificate``). Wrong types raise ``TypeError``, wrong shapes and NaN
    ``ValueError``, naming ``M`` or ``q``. The GIL is released while it solves.
    """
    if not isinstance(solver, str):
        raise TypeError(f"solver must be a str such as 'lemke', not {type(solver).__name__}")
    m = _array("M", M)
    v = _array("q", q)
    if m.ndim != 2 or m.shape[0] != m.shape[1]:
        raise ValueError(f"M: must be a square n × n matrix, got shape {m.shape}")
    if v.ndim != 1 or v.shape[0] != m.shape[0]:
        raise ValueError(f"q: must have n = {m.shape[0]} entries (M is {m.shape[0]} × {m.shape[0]}), got shape {v.shape}")
    for name, a in (("M", m), ("q", v)):
        bad = _np.argwhere(~_np.isfinite(a))
        if bad.size:
            where = tuple(int(i) for i in bad[0])
            raise ValueError(f"{name}{list(where)}: {a[where]!r} is not a finite number")
    text, z, w = _native.lcp(
        _np.ascontiguousarray(m, dtype="<f8").tobytes(), _np.ascontiguousarray(v, dtype="<f8").tobytes(), solver
    )
    return LcpResult(text, z, w)


def _array(name: str, a: Any) -> Any:
    try:
        arr = _np.asarray(a)
    except ValueError as e:  # ragged nested lists
        raise ValueError(f"{name}: not a rectangular array of numbers ({e})") from e
    if arr.dtype == object or arr.dtype.kind not in "biuf":
        raise TypeError(f"{name}: expected numbers, got an array of {arr.dtype}")
    return arr.astype(_np.float64)


def examples() -> dict[str, str]:
    """The built-in scenes: name → one-line description (``tensionless example``)."""
    return dict(_native.examples())


def example(name: str | None = None) -> Scene:
    """A built-in scene by name (``tensionless example NAME``; no name: the default scene,
    the paper's §3.3 with a central load). Unknown names raise :class:`SceneError` (key
    ``example``) listing the others."""
    if name is None:
        name = _native.default_example()
    if not isinstance(name, str):
        raise TypeError(f"an example's name is a str, not {type(name).__name__}")
    return Scene(_native.example(name), source=f"built-in:{name}")


from .sweep import combinations, sweep  # noqa: E402  (uses the names above)
