#!/usr/bin/python3
"""How many cache lines hold the partners of the pairs between two threads' shares?

On the 10^4-disk benchmark bed (tools/bench.py's scene: the settled bed, its floor and walls of
fixed disks), in dssi's spatial order (engine/spatial_order.cpp: tiles of 32 x 32 cells along a
Hilbert curve, inside a tile the rim that borders earlier tiles first, then row by row) and with
other orders inside the tiles: row by row throughout (the engine's before 6fc1b7b), Morton,
Hilbert. The list's pairs (i < j within r_i + r_j + skin, not both fixed) are counted for a
split of the 21 blocks of 512 at each of blocks 7-14: the pairs from the first share into the
second, and the distinct cache lines (8 doubles) of their partners in each particle array.
Offline, replicating the engine's order; Debian's python3 (numpy, scipy).

    /usr/bin/python3 tools/share_boundary_lines.py
"""
import csv
import os

import numpy as np
from scipy.spatial import cKDTree

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
rows = list(csv.DictReader(open(os.path.join(ROOT, 'experiments', 'bench', 'settled_10k.csv'))))
bx = np.array([float(r['x']) for r in rows]); by = np.array([float(r['y']) for r in rows])
br = np.array([float(r['diameter']) for r in rows]) / 2
fx = [0.005 + 0.01 * k for k in range(125)]; fy = [-0.005] * 125
lx = [-0.0105] * 100; ly = [0.005 + 0.01 * k for k in range(100)]
rx = [1.2605] * 100; ry = ly
x = np.concatenate([fx, lx, rx, bx]); y = np.concatenate([fy, ly, ry, by])
r = np.concatenate([[0.005] * 325, br]); fixed = np.concatenate([np.ones(325, bool), np.zeros(len(bx), bool)])
n = len(x); skin = 0.002; cell = 2 * r.max() + skin

def hilbert(side, X, Y):
    d = np.zeros_like(X, dtype=np.int64); X = X.copy(); Y = Y.copy(); s = side // 2
    while s > 0:
        rx_ = (X & s) > 0; ry_ = (Y & s) > 0
        d += s * s * ((3 * rx_.astype(np.int64)) ^ ry_.astype(np.int64))
        flip = (~ry_) & rx_
        X[flip] = side - 1 - X[flip]; Y[flip] = side - 1 - Y[flip]
        sw = ~ry_
        X[sw], Y[sw] = Y[sw].copy(), X[sw].copy()
        s //= 2
    return d

def morton(X, Y, bits):
    d = np.zeros_like(X, dtype=np.int64)
    for b in range(bits):
        d |= ((X >> b) & 1) << (2 * b) | ((Y >> b) & 1) << (2 * b + 1)
    return d

def order(inner):
    t = 32; tb = 5
    ext = max(x.max() - x.min(), y.max() - y.min())
    tiles = 1
    while tiles * t <= ext / cell: tiles *= 2
    cx = np.minimum(tiles * t - 1, np.floor((x - x.min()) / cell)).astype(np.int64)
    cy = np.minimum(tiles * t - 1, np.floor((y - y.min()) / cell)).astype(np.int64)
    ix, iy = cx & (t - 1), cy & (t - 1)
    if inner == 'rows': ins = iy * t + ix
    elif inner == 'rim':
        tx, ty = cx >> tb, cy >> tb; own = hilbert(tiles, tx, ty)
        def earlier(ok, X, Y):
            return ok & (hilbert(tiles, np.clip(X, 0, tiles - 1), np.clip(Y, 0, tiles - 1)) < own)
        rim = (earlier((ix == 0) & (tx > 0), tx - 1, ty) | earlier((ix == t - 1) & (tx + 1 < tiles), tx + 1, ty) |
               earlier((iy == 0) & (ty > 0), tx, ty - 1) | earlier((iy == t - 1) & (ty + 1 < tiles), tx, ty + 1))
        ins = np.where(rim, 0, t * t) + iy * t + ix
    elif inner == 'morton': ins = morton(ix, iy, tb)
    elif inner == 'hilbert': ins = hilbert(t, ix, iy)
    key = (hilbert(tiles, cx >> tb, cy >> tb) << (2 * tb + 1)) | ins
    return np.lexsort((np.arange(n), y, x, key))

tree = cKDTree(np.c_[x, y])
cand = tree.query_pairs(2 * r.max() + skin, output_type='ndarray')
d = np.hypot(x[cand[:, 0]] - x[cand[:, 1]], y[cand[:, 0]] - y[cand[:, 1]])
keep = (d < r[cand[:, 0]] + r[cand[:, 1]] + skin) & ~(fixed[cand[:, 0]] & fixed[cand[:, 1]])
pairs = cand[keep]
print(f"{n} particles, {len(pairs)} listed pairs, cell {cell:.4f} m")
for inner in ('rim', 'rows', 'morton', 'hilbert'):
    o = order(inner); pos = np.empty(n, np.int64); pos[o] = np.arange(n)
    a, b = pos[pairs[:, 0]], pos[pairs[:, 1]]; i, j = np.minimum(a, b), np.maximum(a, b)
    out = []
    for split in range(7, 15):
        first = split * 512
        cross = (i < first) & (j >= first)
        out.append((cross.sum(), len(np.unique(j[cross] // 8))))
    c = np.array(out)
    print(f"inner order {inner:8s}: cross-share pairs {int(np.median(c[:,0]))} (median over splits 7-14 of 21), "
          f"partner lines {int(np.median(c[:,1]))}, range {c[:,1].min()}-{c[:,1].max()}")
