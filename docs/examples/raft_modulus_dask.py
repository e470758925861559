# %% [markdown]
# # The L-shaped raft's soil modulus, swept on Dask
#
# A parametric study in notebook form (`# %%` cells: VS Code, Jupyter via jupytext, or plain
# `python docs/examples/raft_modulus_dask.py`). The built-in scene `raft-l` is a 0.6 m concrete
# L-shaped raft (12 m arms, 6 m wide) with four columns and a floor load on tensionless Winkler
# soil of modulus k = 20 MN/m³. How do its largest settlement and its contact fraction change
# when the soil is softer or stiffer? Every variant is one certified tensionless solve, and the
# variants are independent: Dask tasks.
#
# Needs `pip install ./python "dask[distributed]" matplotlib` (docs/python.md). The work of each
# cell sits under `if __name__ == "__main__":`, which is true in a notebook and for `python FILE`
# and false in the Dask worker processes: they start by importing this file (multiprocessing's
# "spawn" rule), and without the guard each of them would start a cluster of its own.

# %%
import numpy as np
import tensionless as tl
if __name__ == "__main__":
    scene = tl.example("raft-l")
    print(scene)
    print(tl.examples()["raft-l"])

# %% [markdown]
# ## The cluster
# A `LocalCluster` of two single-threaded worker processes on this machine; for a real cluster
# pass its scheduler's address to `Client(...)` instead — the sweep call stays the same (the
# workers need `tensionless` installed). `TENSIONLESS_EXAMPLE_VARIANTS` sets the number of
# moduli (default 24).

# %%
import os
from distributed import Client, LocalCluster
if __name__ == "__main__":
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(cluster)
    print(client)

# %% [markdown]
# ## The sweep
# `foundation.modulus` is the scene's dotted key (the CLI's `sweep --set` keys). Moduli from
# 2 to 200 MN/m³, log-spaced. The scene travels to the workers as TOML text; each task sends
# back its row (summary values) and, here, the nodal settlements `w` too.

# %%
if __name__ == "__main__":
    count = int(os.environ.get("TENSIONLESS_EXAMPLE_VARIANTS", "24"))
    moduli = np.geomspace(2e6, 200e6, count)
    frame = tl.sweep(scene, {"foundation.modulus": moduli}, client=client, fields=["w"])
    columns = ["foundation.modulus", "max_deflection", "contact_fraction", "max_reaction", "error_class"]
    print(frame[columns].to_string(index=False))
    assert (frame["error_class"] == "").all(), frame[frame["error_class"] != ""][["error_class", "error"]]

# %% [markdown]
# ## Max settlement and contact fraction against k
# On soft soil the raft is stiff relative to it and bears almost everywhere; on stiff soil the
# columns punch in and the lightly loaded parts lift off.

# %%
import matplotlib
matplotlib.use("Agg")  # (a notebook shows the figure inline; a script writes the file)
import matplotlib.pyplot as plt
if __name__ == "__main__":
    k = frame["foundation.modulus"] / 1e6
    fig, ax1 = plt.subplots(figsize=(7, 4))
    ax1.semilogx(k, frame["max_deflection"] * 1e3, "o-", color="tab:blue")
    ax1.set_xlabel("soil modulus k [MN/m³]")
    ax1.set_ylabel("max settlement [mm]", color="tab:blue")
    ax2 = ax1.twinx()
    ax2.semilogx(k, frame["contact_fraction"], "s--", color="tab:red")
    ax2.set_ylabel("contact fraction [–]", color="tab:red")
    ax2.set_ylim(0, 1.05)
    ax1.set_title("raft-l: tensionless Winkler soil, one certified solve per k (Dask)")
    fig.tight_layout()
    out = os.environ.get("TENSIONLESS_EXAMPLE_FIGURE", "raft_modulus_dask.png")
    fig.savefig(out, dpi=120)
    print("wrote", out)

# %% [markdown]
# ## One variant in full
# The row's `w` is the nodal settlement array of that variant; the full result of any variant
# is one `tl.run` away (same numbers, bit for bit).

# %%
if __name__ == "__main__":
    i = int(np.argmin(np.abs(moduli - 20e6)))
    again = tl.run(scene.with_values({"foundation.modulus": float(moduli[i])}))
    assert np.array_equal(again.w, frame["w"][i])
    print(again)

# %%
if __name__ == "__main__":
    client.close()
    cluster.close()
