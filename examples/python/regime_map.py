# %% [markdown]
# # A regime map on a local Dask cluster
#
# Notebook-style (`# %%` cells: open it in Jupyter with jupytext, in VS Code or Spyder, or run
# it as a script: `.venv/bin/python examples/python/regime_map.py`). It maps the motion type of
# the gear pair over surface roughness Ra (pinion and gear together) and pinion speed on a
# `LocalCluster` of two worker processes, keeps every finished cell in `out/regime-map/.sweep`
# (run it again after an interruption and it resumes), and plots the map with matplotlib.
#
# Short runs with the harmonic mesh stiffness keep it to a minute on two cores; for a
# publication map use the default model (`mesh.stiffness_model=1`), `transient=200`,
# `periods=256` and more cells, and a bigger cluster (`client=Client("tcp://host:8786")`).

# %%
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.colors import ListedColormap
import numpy as np
from distributed import Client, LocalCluster

import beveloid

# %% [markdown]
# ## The cluster and the map

# %%
if __name__ == "__main__":  # worker processes are spawned: guard the script's body
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=":0")
    client = Client(cluster)

    df = beveloid.sweep2d(
        "pinion.Ra,gear.Ra",
        "operating.speed",
        x_start="0.2um", x_stop="3um", x_steps=8,
        y_start="2000rpm", y_stop="16000rpm", y_steps=6,
        # a light load (50 N·m both sides) puts quasi-periodic and chaotic motion on the map
        set={"mesh.stiffness_model": 2, "drive.torque": 50, "load.torque": 50},
        transient=40,
        periods=64,
        client=client,
        out="out/regime-map",
    )
    client.close()
    cluster.close()
    print(df["motion"].value_counts())

# %% [markdown]
# ## The plot: one colour per motion type (the `code` column: n period-n, 0 quasi-periodic, −1 chaotic)

# %%
if __name__ == "__main__":
    # x_display, y_display: the axes in their display units (df.attrs["x_unit"], ["y_unit"]);
    # code: nullable integers, missing (NaN here) where a cell failed
    xs = np.sort(df["x_display"].unique())
    ys = np.sort(df["y_display"].unique())
    code = df.pivot(index="y_display", columns="x_display", values="code").to_numpy(dtype=float, na_value=np.nan)
    # one colour per class: chaotic, quasi-periodic, period-1, period-2, period-3 or longer
    names = ["chaotic", "quasi-periodic", "period-1", "period-2", "period-n ≥ 3"]
    category = np.where(np.isnan(code), np.nan, np.clip(code, -1, 3) + 1)
    cmap = ListedColormap(["#d62728", "#ff7f0e", "#1f77b4", "#2ca02c", "#9467bd"])
    fig, ax = plt.subplots(figsize=(7, 4.5))
    mesh = ax.pcolormesh(xs, ys, category, shading="nearest", cmap=cmap, vmin=-0.5, vmax=4.5)
    cbar = fig.colorbar(mesh, ax=ax, ticks=range(5))
    cbar.ax.set_yticklabels(names)
    ax.set_xlabel("Ra, pinion = gear (µm)")
    ax.set_ylabel("pinion speed (rpm)")
    ax.set_title("Motion of the beveloid gear pair (harmonic mesh stiffness, 50 N·m)")
    fig.tight_layout()
    fig.savefig("out/regime-map/regime_map.png", dpi=120)
    print("wrote out/regime-map/regime_map.png")
