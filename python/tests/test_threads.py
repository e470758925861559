"""The GIL is released while the engine solves, and Ctrl-C interrupts a solve.

GIL: proved directly, not by wall time (a timed assertion would be flaky on a shared 2-core
machine). A Python thread appends ``time.perf_counter()`` in a loop while another thread is
inside one native solve; with the GIL held for the solve no Python bytecode of the other thread
could run in that interval, so the ticks recorded strictly inside it would be zero. We require
at least 10 (the ticker sleeps 1 ms per tick; the solve lasts ≥ 0.2 s, so about 200 are
expected even when the machine is busy). The two-thread wall ratio is measured in
python/benches/bench_python.py and reported in docs/python.md.

Ctrl-C: SIGINT is sent to the process while the main thread waits in a solve; the solve must
end with KeyboardInterrupt (the engine polls its cancel flag, src/cancel.rs). The hook
``_busy(30)`` waits at the engine's cancellation point for 30 s unless interrupted, so returning
normally would mean the interrupt was lost. A real solve (ex33 at n = 80 with Lemke forced:
formulation 2 and a dense LCP of order 1681, about 5 s alone here) is interrupted the same way
50 ms after it starts; a solve that ended normally would fail the test.
"""

from __future__ import annotations

import os
import signal
import threading
import time

import pytest

import tensionless as tl
from tensionless import _tensionless as native


def _ex33(n: int, lcp: str = "auto") -> tl.Scene:
    d = tl.example("ex33-center").to_dict()
    d["mesh"].update(nx=n, ny=n)
    d.setdefault("solver", {})["lcp"] = lcp
    return tl.Scene.from_dict(d)


def test_another_thread_runs_python_while_a_solve_is_in_native_code():
    scene = _ex33(60, "lemke")  # a dense Lemke path of ≈ 1 s here, so the window is long
    window: list[float] = []
    ticks: list[float] = []
    stop = threading.Event()

    def ticker() -> None:
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    def solver() -> None:
        t0 = time.perf_counter()
        native.run(scene.text, None, None, None)
        window.extend([t0, time.perf_counter()])

    t = threading.Thread(target=ticker)
    t.start()
    s = threading.Thread(target=solver)
    s.start()
    s.join()
    stop.set()
    t.join()
    t0, t1 = window
    assert t1 - t0 >= 0.2, "the solve must be long enough for the proof"
    inside = [x for x in ticks if t0 < x < t1]
    assert len(inside) >= 10, f"{len(inside)} ticks in {t1 - t0:.3f} s: the GIL was held"


def test_solves_on_two_threads_give_the_results_of_one():
    scene = _ex33(20)
    alone = tl.run(scene)
    results: list[tl.Result] = []
    threads = [threading.Thread(target=lambda: results.append(tl.run(scene))) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert (r.w == alone.w).all() and r.summary == alone.summary


@pytest.fixture
def python_sigint_handler():
    """Python's own Ctrl-C handler for the test. A process started in the background by a
    non-interactive shell (`cmd &`, as CI may run us) inherits SIGINT ignored, and Python then
    leaves it ignored instead of installing ``default_int_handler``; the tests check what the
    package does under Python's standard handler, so they install it and restore what was."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


def _interrupt_after(seconds: float) -> threading.Timer:
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals reach the main thread")
def test_ctrl_c_interrupts_a_waiting_solve(python_sigint_handler):
    timer = _interrupt_after(0.2)
    with pytest.raises(KeyboardInterrupt):
        native._busy(30.0)
    timer.join()
    assert tl.run("ex31").summary  # the engine works afterwards


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals reach the main thread")
def test_ctrl_c_interrupts_a_real_solve(python_sigint_handler):
    scene = _ex33(80, "lemke")  # ≈ 5 s alone: formulation 2 + dense Lemke
    timer = _interrupt_after(0.05)
    with pytest.raises(KeyboardInterrupt):
        tl.run(scene)
    timer.join()
