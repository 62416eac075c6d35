#!/usr/bin/python3
"""Largest and median kink angle across element edges, per shape frame of a vekta run file.

The kink at an edge node is the angle between the unit normals that the elements sharing it
give there (each from its own spectral derivatives); a C1 surface has none. Usage:
    /usr/bin/python3 scripts/edge_kinks.py RUN.h5
(Debian's python3-h5py; copy a file that is still being written, or set
HDF5_USE_FILE_LOCKING=FALSE.)
"""
import sys
from collections import defaultdict

import h5py
import numpy as np
from numpy.polynomial import legendre


def gll_derivative_matrix(nb):
    """Nodes and Lagrange derivative matrix of the nb Gauss-Lobatto-Legendre points."""
    c = np.zeros(nb)
    c[nb - 1] = 1
    r = np.concatenate(([-1.0], np.sort(legendre.legroots(legendre.legder(c))), [1.0]))
    w = np.array([1 / np.prod([r[i] - r[j] for j in range(nb) if j != i]) for i in range(nb)])
    D = np.zeros((nb, nb))
    for i in range(nb):
        for j in range(nb):
            if i != j:
                D[i, j] = w[j] / w[i] / (r[i] - r[j])
        D[i, i] = -D[i].sum()
    return D


def main(path):
    f = h5py.File(path, "r")
    nb = int(np.ravel(f["mesh/n_b"][()])[0])
    t, X = f["frames/t"][()], f["frames/x"][()]  # X: [frame, element, j, i, 3]
    D = gll_derivative_matrix(nb)
    print("t, max kink (deg), median kink (deg)")
    for k in range(len(t)):
        x = X[k]
        du = np.einsum("ik,ejkd->ejid", D, x)
        dv = np.einsum("jk,ekid->ejid", D, x)
        n = np.cross(du, dv)
        n /= np.linalg.norm(n, axis=-1, keepdims=True)
        P, N = x.reshape(-1, 3), n.reshape(-1, 3)
        groups = defaultdict(list)
        for c, p in enumerate(P):
            groups[tuple(np.round(p, 7))].append(c)
        angles = [np.degrees(np.arccos(np.clip(N[a] @ N[b], -1, 1)))
                  for g in groups.values() for i, a in enumerate(g) for b in g[i + 1:]]
        print("%.3f, %.2f, %.3f" % (t[k], max(angles), np.median(angles)))


if __name__ == "__main__":
    main(sys.argv[1])
