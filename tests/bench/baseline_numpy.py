#!/usr/bin/python3
"""What a user might write instead of ngf-bin: a LAMMPS text dump read with numpy, binned into
horizontal slabs by the grain centre (np.bincount): grain count, mass, momentum and the six
per-atom stresses per layer and frame. Reference for tests/bench/bench-ngf-bin.sh.
Usage: baseline_numpy.py DUMP N_LAYERS"""
import sys

import numpy as np

path, n_layers = sys.argv[1], int(sys.argv[2])
data = open(path, "rb").read()
pos, frames, total = 0, 0, 0.0
while True:
    i = data.find(b"ITEM: NUMBER OF ATOMS\n", pos)
    if i < 0:
        break
    j = data.index(b"\n", i + 22)
    n = int(data[i + 22:j])
    k = data.index(b"ITEM: ATOMS", j)
    head_end = data.index(b"\n", k)
    cols = data[k + 12:head_end].split()
    end = data.find(b"ITEM:", head_end)
    end = len(data) if end < 0 else end
    a = np.fromstring(data[head_end + 1:end], sep=" ").reshape(n, len(cols))
    c = {name.decode(): q for q, name in enumerate(cols)}
    z = a[:, c["z"]]
    lo, hi = z.min(), z.max()
    layer = np.minimum(((z - lo) / (hi - lo) * n_layers).astype(np.int64), n_layers - 1)
    sums = [np.bincount(layer)]
    m = a[:, c["mass"]]
    sums.append(np.bincount(layer, weights=m))
    for v in ("vx", "vy", "vz"):
        sums.append(np.bincount(layer, weights=m * a[:, c[v]]))
    for s in range(1, 7):
        sums.append(np.bincount(layer, weights=a[:, c["c_stress[%d]" % s]]))
    total += sum(float(x.sum()) for x in sums)
    frames += 1
    pos = end
print(frames, "frames", total)
