#!/usr/bin/env python3
"""How coherent a sequence's input orders are (issue 18), from its first OBJ frame.

    tests/bench/order_stats.py SEQUENCE_FOLDER...

Per sequence: the share of triangles that share an edge with the previous triangle of the list
(what a triangle-order coder can exploit), the share of vertices with a neighbour labelled one
less (runs of consecutive labels), and, per axis, the mean distance between a vertex's label and
the rank of its coordinate on that axis among all vertices (small when the numbering sweeps the
model along that axis). Pure Python, no dependencies.
"""
import os
import sys


def natural_key(name):
    digits = "".join(c for c in name if c.isdigit())
    return (len(digits), digits, name)


def first_frame(folder):
    objs = sorted((f for f in os.listdir(folder) if f.endswith(".obj")), key=natural_key)
    if not objs:
        sys.exit(f"{folder}: no .obj frame")
    return os.path.join(folder, objs[0])


def load_obj(path):
    vertices, triangles = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                vertices.append(tuple(map(float, line.split()[1:4])))
            elif line.startswith("f "):
                idx = [int(t.split("/")[0]) - 1 for t in line.split()[1:]]
                for k in range(1, len(idx) - 1):
                    triangles.append((idx[0], idx[k], idx[k + 1]))
    return vertices, triangles


def edges(t):
    return {frozenset((t[0], t[1])), frozenset((t[1], t[2])), frozenset((t[2], t[0]))}


def main(folders):
    print(f"{'sequence':18} {'V':>6} {'tri shares edge w/ previous':>28} {'vertex has label-1 nb':>22}"
          f"  mean |label - rank of x|, y, z")
    for folder in folders:
        vertices, triangles = load_obj(first_frame(folder))
        n = len(vertices)
        adjacent = sum(1 for i in range(1, len(triangles))
                       if edges(triangles[i]) & edges(triangles[i - 1]))
        neighbours = [set() for _ in range(n)]
        for a, b, c in triangles:
            neighbours[a] |= {b, c}
            neighbours[b] |= {a, c}
            neighbours[c] |= {a, b}
        runs = sum(1 for v in range(n) if v - 1 in neighbours[v])
        sweeps = []
        for axis in range(3):
            order = sorted(range(n), key=lambda i: (vertices[i][axis], i))
            sweeps.append(sum(abs(rank - i) for rank, i in enumerate(order)) / n)
        name = os.path.basename(os.path.normpath(folder))
        print(f"{name:18} {n:6d} {100.0 * adjacent / max(1, len(triangles) - 1):27.1f}% "
              f"{100.0 * runs / n:21.1f}%  " + " ".join(f"{s:7.0f}" for s in sweeps))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
