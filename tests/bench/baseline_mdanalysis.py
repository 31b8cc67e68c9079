#!/usr/bin/python3
"""MDAnalysis (Debian's python3-mdanalysis) reading a LAMMPS text dump frame by frame: positions and
velocities only (its reader keeps no other columns), binned into slabs by z with np.bincount.
Reference for tests/bench/bench-ngf-bin.sh. Usage: baseline_mdanalysis.py DUMP N_LAYERS"""
import sys
import warnings

warnings.simplefilter("ignore")
import MDAnalysis as mda  # noqa: E402
import numpy as np  # noqa: E402

path, n_layers = sys.argv[1], int(sys.argv[2])
u = mda.Universe(path, topology_format="LAMMPSDUMP", format="LAMMPSDUMP")
frames, total = 0, 0.0
for ts in u.trajectory:
    z = ts.positions[:, 2].astype(np.float64)
    lo, hi = z.min(), z.max()
    layer = np.minimum(((z - lo) / (hi - lo) * n_layers).astype(np.int64), n_layers - 1)
    total += float(np.bincount(layer).sum())
    for d in range(3):
        total += float(np.bincount(layer, weights=ts.velocities[:, d]).sum())
    frames += 1
print(frames, "frames", total)
