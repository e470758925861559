"""Parametric sweeps and load combinations as independent tasks: a local process pool, or a
Dask cluster.

A sweep is the cartesian product of value lists over dotted scene keys (the keys of the CLI's
``sweep --set``: ``foundation.modulus``, ``load[0].x``, ``mesh.nx``, ``case[1].load[0].force``);
a scene with ``[[case]]``s is solved once per variant *and combination*, as the CLI's sweep
does. Each task is one variant (and combination): the scene travels as TOML text, the worker
sets the values (``Scene.with_values``, validated like a file), solves it, and sends back a row
— the values, the summary and the columns of the CLI's sweep table, and the fields asked for —
never the whole result. A variant that fails is a row with its error class and message; the
sweep goes on. Keys the scene cannot hold refuse the whole sweep before anything is solved.
"""

from __future__ import annotations

import itertools
import math
import os
import time
from typing import Any, Iterable, Mapping, Sequence

# (the package's public names; this module is imported at the end of __init__)
from . import CombinedResult, Result, Scene, _native, _number, _scene, run
from .errors import TensionlessError

#: Columns every row has after the parameters (and ``combination``), in order, from the JSON:
#: the ``summary`` numbers, then the solve's record.
SUMMARY_KEYS = (
    "max_deflection",
    "min_deflection",
    "max_reaction",
    "total_load",
    "total_reaction",
    "support_reaction",
    "contact_area",
    "contact_fraction",
)


def _values_of(key: str, values: Any) -> list[float]:
    if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
        raise TypeError(f"{key}: expected a list of numbers, got {type(values).__name__} {values!r}")
    out = [_number(f"{key}[{i}]", v) for i, v in enumerate(values)]
    if not out:
        raise ValueError(f"{key}: no values")
    return out


def _path(doc: Any, path: str) -> Any:
    """The value at a dotted path of the result JSON (``probes.centre.w``); KeyError if none."""
    for part in path.split("."):
        doc = doc[int(part)] if isinstance(doc, list) else doc[part]
    return doc


def solve_variant(
    text: str,
    pairs: Sequence[tuple[str, float]],
    combination: str | None,
    fields: Sequence[str],
    memory_mb: float | None = None,
) -> dict[str, Any]:
    """One task of a sweep (runs on a worker): the scene ``text`` with ``pairs`` set, solved
    (only ``combination`` of a scene with cases), as one row. Never raises for the scene's
    sake: a failure is the row's ``error_class`` and ``error``."""
    t0 = time.perf_counter()
    row: dict[str, Any] = {key: value for key, value in pairs}
    if combination is not None:
        row["combination"] = combination
    try:
        scene = Scene(_native.with_values(text, list(pairs), text)) if pairs else Scene(text)
        solved = run(scene, combination=combination, memory_mb=memory_mb)
        result = solved[combination] if isinstance(solved, CombinedResult) and combination else solved
        if not isinstance(result, Result):
            raise TypeError("a scene with [[case]]s is swept per combination")
        summary = result.summary
        for k in SUMMARY_KEYS:
            v = summary.get(k)
            row[k] = math.nan if v is None else v
        row.update(result.sweep_values())
        solve = result.solve
        row["formulation"] = solve.get("formulation")
        row["lcp"] = solve.get("lcp")
        row["pivots"] = solve.get("pivots")
        for f in fields:
            row[f] = result.fields[f] if f in result.fields else _path(result.json, f)
        row["error_class"] = ""
        row["error"] = ""
    except TensionlessError as e:
        row["error_class"] = type(e).__name__
        row["error"] = str(e)
    except (KeyError, IndexError, ValueError) as e:  # a field path the result does not have
        row["error_class"] = type(e).__name__
        row["error"] = f"field: {e}"
    row["seconds"] = time.perf_counter() - t0
    return row


def _solve_task(args: tuple[Any, ...]) -> dict[str, Any]:
    return solve_variant(*args)


def sweep(
    scene: Any,
    params: Mapping[str, Sequence[float]] | None = None,
    client: Any = None,
    fields: Sequence[str] = (),
    max_workers: int | None = None,
    memory_mb: float | None = None,
) -> Any:
    """Solves ``scene`` at every point of the cartesian product of ``params`` (dotted key →
    list of numbers; the last key fastest) and returns a pandas DataFrame, one row per variant
    (and per combination of a scene with ``[[case]]``s).

    ``client``: ``None`` — a local process pool of ``max_workers`` processes (default: the
    machine's cores); a ``dask.distributed.Client`` — every variant is a Dask task on its
    workers (which need ``tensionless`` installed), so the same call runs on a laptop or a
    cluster. ``fields``: also return these per row — nodal field names (``"w"``, ``"reaction"``,
    any column of ``nodes.csv``: a numpy array) or dotted paths into the result JSON
    (``"probes.centre.w"``, ``"solve.certificate"``).

    Columns: the keys, ``combination`` (scenes with cases), the summary (max_deflection,
    min_deflection, max_reaction, total_load, total_reaction, support_reaction, contact_area,
    contact_fraction), the CLI's sweep columns (max_w, max_abs_mx, max_abs_my, lifted:NAME,
    complementarity, balance_relative), formulation, lcp, pivots, the ``fields``,
    ``error_class`` and ``error`` (empty strings for a certified variant; a failed variant has
    NaN in its numbers) and ``seconds`` (the task's wall time).
    """
    import pandas as pd  # type: ignore[import-untyped,unused-ignore]

    s = _scene(scene)
    params = dict(params or {})
    for key in params:
        if not isinstance(key, str):
            raise TypeError(f"a sweep key must be a str such as 'foundation.modulus', not {key!r}")
    values = {key: _values_of(key, v) for key, v in params.items()}
    if isinstance(fields, str):
        fields = (fields,)
    fields = tuple(fields)
    _native.check_keys(s.text, list(values))
    names = s.combinations
    points = [list(zip(values, p)) for p in itertools.product(*values.values())]
    combos: list[str | None] = list(names) if names else [None]
    tasks = [(s.text, p, c, fields, memory_mb) for p in points for c in combos]
    if client is None:
        rows = _local(tasks, max_workers)
    else:
        rows = _dask(client, tasks)
    frame = pd.DataFrame(rows)
    # certified rows first define the numeric columns; a failed row has NaN there
    return frame


def combinations(scene: Any, client: Any = None, fields: Sequence[str] = (), max_workers: int | None = None) -> Any:
    """Every combination of a scene with ``[[case]]``s solved as its own task (locally or on
    Dask, as :func:`sweep`): one row per combination."""
    s = _scene(scene)
    if not s.combinations:
        from .errors import SceneError

        raise SceneError(
            "combination: the scene has no [[case]]s, so it has no combinations",
            key="combination",
            reason="the scene has no [[case]]s, so it has no combinations",
        )
    return sweep(s, {}, client=client, fields=fields, max_workers=max_workers)


def _local(tasks: list[tuple[Any, ...]], max_workers: int | None) -> list[dict[str, Any]]:
    from concurrent.futures import ProcessPoolExecutor
    import multiprocessing

    workers = max_workers or os.cpu_count() or 1
    workers = max(1, min(workers, len(tasks)))
    if workers == 1:
        return [_solve_task(t) for t in tasks]
    chunk = max(1, len(tasks) // (8 * workers))
    # spawn: no fork of a process that may hold threads (a Dask client, the engine's)
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        return list(pool.map(_solve_task, tasks, chunksize=chunk))


def _dask(client: Any, tasks: list[tuple[Any, ...]]) -> list[dict[str, Any]]:
    # the scene's text once per worker, not once per task; hash=False: a key of this sweep
    # alone (a second sweep of the same text would otherwise share the key, and releasing the
    # first sweep's future could drop the data under the second: "lost dependencies")
    texts = {t[0] for t in tasks}
    shared = {text: client.scatter(text, broadcast=True, hash=False) for text in texts}
    futures = [
        client.submit(solve_variant, shared[text], pairs, comb, fields, memory_mb, pure=False)
        for text, pairs, comb, fields, memory_mb in tasks
    ]
    return client.gather(futures)
