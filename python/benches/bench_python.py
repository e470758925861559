"""Benchmarks of the Python package (numbers in docs/python.md), same-run ratios only.

    python python/benches/bench_python.py overhead   # Python call over the engine's own solve time
    python python/benches/bench_python.py threads    # two solves on two threads vs one
    python python/benches/bench_python.py cancel     # Ctrl-C latency during a long solve
    python python/benches/bench_python.py dask --variants 1000   # 2-worker vs 1-worker LocalCluster

overhead: ``tl.run(scene)`` wall time against ``result.solve["seconds"]["total"]``, the engine's
own clock around ``run_with`` in the same call (so the difference is everything the Python layer
adds: parsing the text, the worker thread, the JSON writer and parser, the numpy arrays); medians
of ``--repeats`` runs, for ex33-center at n = 80 and at n = 4 (a tiny scene).

threads: wall time of two ``tl.run`` on two threads started together, over the wall time of one
(medians); 1.0 is perfect overlap, 2.0 is no overlap (the GIL held).

cancel: SIGINT after a delay during ex33 at n = 80 with Lemke forced (formulation 2's Schur
complement, then a dense LCP of order 1681); the time from the signal to KeyboardInterrupt.

dask: ``tl.sweep`` of ``--variants`` values of foundation.modulus on ex33-center at n = 40, on a
LocalCluster of 1 and of 2 single-threaded worker processes (cluster start-up excluded);
throughput ratio.
"""

from __future__ import annotations

import argparse
import os
import signal
import statistics
import threading
import time

import numpy as np

import tensionless as tl

def ex33(n: int, lcp: str = "auto") -> tl.Scene:
    d = tl.example("ex33-center").to_dict()
    d["mesh"].update(nx=n, ny=n)
    d.setdefault("solver", {})["lcp"] = lcp
    return tl.Scene.from_dict(d)


def overhead(repeats: int) -> None:
    print("| scene | Python wall (median) | engine total (median) | overhead | relative |")
    print("|---|---|---|---|---|")
    for label, scene in (("ex33-center n = 80", ex33(80)), ("ex33-center n = 4", ex33(4))):
        tl.run(scene)  # warm-up
        walls, engine, extra = [], [], []
        for _ in range(repeats):
            t0 = time.perf_counter()
            r = tl.run(scene)
            wall = time.perf_counter() - t0
            total = r.solve["seconds"]["total"]
            walls.append(wall)
            engine.append(total)
            extra.append(wall - total)
        w, e, x = statistics.median(walls), statistics.median(engine), statistics.median(extra)
        print(f"| {label} | {w * 1e3:.3f} ms | {e * 1e3:.3f} ms | {x * 1e3:.3f} ms | {100 * x / e:.1f} % |")


def threads(repeats: int) -> None:
    scene = ex33(60, "lemke")
    one, two, cpu_one, cpu_two = [], [], [], []
    for _ in range(repeats):
        c0, t0 = time.process_time(), time.perf_counter()
        tl.run(scene)
        one.append(time.perf_counter() - t0)
        cpu_one.append(time.process_time() - c0)
        ts = [threading.Thread(target=tl.run, args=(scene,)) for _ in range(2)]
        c0, t0 = time.process_time(), time.perf_counter()
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        two.append(time.perf_counter() - t0)
        cpu_two.append(time.process_time() - c0)
    a, b = statistics.median(one), statistics.median(two)
    # cores the process got: its CPU time over the wall time (2.0 would be both cores)
    ca, cb = statistics.median(cpu_one) / a, statistics.median(cpu_two) / b
    print(
        f"ex33 n = 60, Lemke: one solve {a:.3f} s ({ca:.2f} cores used), two on two threads {b:.3f} s "
        f"({cb:.2f} cores used): ratio {b / a:.2f} (cpus: {os.cpu_count()}, load average {os.getloadavg()[0]:.1f})"
    )


def cancel(delays: list[float]) -> None:
    scene = ex33(80, "lemke")
    print("| SIGINT after | interrupted after the signal |")
    print("|---|---|")
    for delay in delays:
        sent: list[float] = []

        def fire() -> None:
            sent.append(time.perf_counter())
            os.kill(os.getpid(), signal.SIGINT)

        timer = threading.Timer(delay, fire)
        timer.start()
        try:
            tl.run(scene)
            print(f"| {delay:.2f} s | (finished first) |")
        except KeyboardInterrupt:
            print(f"| {delay:.2f} s | {(time.perf_counter() - sent[0]) * 1e3:.0f} ms |")
        timer.join()


def _timed_sweep(client, scene: tl.Scene, moduli: list[float], workers: int) -> float:
    tl.sweep(scene, {"foundation.modulus": moduli[: workers * 2]}, client=client)  # warm the workers
    t0 = time.perf_counter()
    frame = tl.sweep(scene, {"foundation.modulus": moduli}, client=client)
    wall = time.perf_counter() - t0
    failed = int((frame["error_class"] != "").sum())
    print(
        f"{workers} worker(s): {len(moduli)} variants in {wall:.1f} s = {len(moduli) / wall:.2f} variants/s, "
        f"{failed} failed (load average {os.getloadavg()[0]:.1f})"
    )
    return wall


def dask(variants: int, sessions: bool) -> None:
    """With ``sessions``, the scheduler and each worker are started as their own processes in
    their own sessions (``dask scheduler``, ``dask worker``), as on a cluster; otherwise a
    ``LocalCluster``, whose workers share this process's session. (On a Linux kernel with
    autogroup scheduling, a session's processes share one fair share of the CPU: on a machine
    busy with other sessions a LocalCluster's second worker then adds no CPU.)"""
    import subprocess

    import distributed

    scene = ex33(40)
    moduli = np.linspace(0.02, 0.3, variants).tolist()
    out = {}
    for workers in (1, 2):
        if not sessions:
            with distributed.LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
            ) as cluster, distributed.Client(cluster) as client:
                out[workers] = _timed_sweep(client, scene, moduli, workers)
            continue
        port = 18786 + workers  # (8787 is Dask's default dashboard port)
        procs = [
            subprocess.Popen(
                ["dask", "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            )
        ]
        try:
            for _ in range(workers):
                procs.append(
                    subprocess.Popen(
                        ["dask", "worker", f"tcp://127.0.0.1:{port}", "--nworkers", "1", "--nthreads", "1",
                         "--no-dashboard"],
                        start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                    )
                )
            with distributed.Client(f"tcp://127.0.0.1:{port}", timeout=60) as client:
                client.wait_for_workers(workers, timeout=120)
                out[workers] = _timed_sweep(client, scene, moduli, workers)
        finally:
            for p in reversed(procs):
                p.terminate()
                p.wait(timeout=30)
    print(f"throughput ratio 2 workers / 1 worker: {out[1] / out[2]:.2f}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["overhead", "threads", "cancel", "dask", "all"])
    p.add_argument("--repeats", type=int, default=11)
    p.add_argument("--variants", type=int, default=1000)
    p.add_argument("--sessions", action="store_true", help="dask: scheduler and workers in their own sessions")
    a = p.parse_args()
    if a.what in ("overhead", "all"):
        overhead(a.repeats)
    if a.what in ("threads", "all"):
        threads(max(3, a.repeats // 2))
    if a.what in ("cancel", "all"):
        cancel([0.1, 0.5, 1.0, 2.0, 3.0, 4.0])
    if a.what in ("dask", "all"):
        dask(a.variants, a.sessions)


if __name__ == "__main__":
    main()
