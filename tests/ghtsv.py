"""Read and write the granheat tsv view (gh-cat output) for the tests.

Independent of the C library: the tests build inputs and check outputs
with it."""
import math
import sys


def write_frame(out, tables, meta=None, frame=0):
    """tables: list of (name, [(col, type, values)])"""
    out.write("# frame %d\n" % frame)
    for k, v in (meta or {}).items():
        out.write("# %s = %s\n" % (k, v))
    for name, cols in tables:
        out.write("# table %s\n" % name)
        out.write("# types " + " ".join(t for _, t, _ in cols) + "\n")
        out.write("\t".join(c for c, _, _ in cols) + "\n")
        n = len(cols[0][2]) if cols else 0
        for i in range(n):
            out.write("\t".join(fmt(t, vals[i]) for _, t, vals in cols) + "\n")


def fmt(t, v):
    if t in ("f64", "f32"):
        return repr(float(v))
    return str(int(v))


def particles(xyz, r, ids=None):
    n = len(xyz)
    return ("particles", [
        ("id", "i64", ids or list(range(1, n + 1))),
        ("type", "i32", [1] * n),
        ("x", "f64", [p[0] for p in xyz]),
        ("y", "f64", [p[1] for p in xyz]),
        ("z", "f64", [p[2] for p in xyz]),
        ("r", "f64", list(r) if hasattr(r, "__len__") else [r] * n)])


def edges(pairs, xyz, R):
    """pairs (i, j) with i < j; geometry from xyz; R per edge"""
    import math
    cols = {k: [] for k in ("i", "j", "d", "h", "rc", "nx", "ny", "nz", "kind", "R")}
    for (i, j), res in zip(pairs, R):
        dx = [xyz[j][a] - xyz[i][a] for a in range(3)]
        d = math.sqrt(sum(c * c for c in dx))
        cols["i"].append(i); cols["j"].append(j); cols["d"].append(d)
        cols["h"].append(-1e-9); cols["rc"].append(0.0)
        for a, k in enumerate(("nx", "ny", "nz")):
            cols[k].append(dx[a] / d)
        cols["kind"].append(1); cols["R"].append(res)
    types = {"i": "i32", "j": "i32", "kind": "u8"}
    return ("edges", [(k, types.get(k, "f64"), v) for k, v in cols.items()])


def read(stream):
    """-> list of frames: {'meta': {}, 'tables': {name: {col: [values]}}}"""
    frames, cur, tab, cols, types = [], None, None, None, None
    for line in stream:
        line = line.rstrip("\n")
        if line.startswith("# frame"):
            cur = {"meta": {}, "tables": {}}
            frames.append(cur)
            tab = None
        elif line.startswith("# table "):
            tab = line[8:]
            cols = None
            types = None
        elif line.startswith("# types "):
            types = line[8:].split()
        elif line.startswith("# ") and " = " in line:
            k, v = line[2:].split(" = ", 1)
            cur["meta"][k] = v
        elif tab is not None and cols is None:
            cols = line.split("\t")
            cur["tables"][tab] = {c: [] for c in cols}
        elif tab is not None and line:
            for c, t, v in zip(cols, types, line.split("\t")):
                cur["tables"][tab][c].append(float(v) if t.startswith("f") else int(v))
    return frames


def read_tsv(stream):
    """a plain TSV with a header line -> list of dicts"""
    lines = [l.rstrip("\n") for l in stream if l.strip()]
    head = lines[0].split("\t")
    rows = []
    for l in lines[1:]:
        row = {}
        for k, v in zip(head, l.split("\t")):
            try:
                row[k] = float(v)
            except ValueError:
                row[k] = v
        rows.append(row)
    return rows


if __name__ == "__main__":
    json_like = read(sys.stdin)
    print(len(json_like))


def bonds(pts, a, R, period=None):
    """nearest-neighbour bonds of a point set (minimum image along the axes
    of period, a 3-list of periods or None)"""
    cols = {c: [] for c in ("i", "j", "d", "h", "rc", "nx", "ny", "nz", "kind", "R")}
    for i in range(len(pts)):
        for j in range(i + 1, len(pts)):
            dx = [pts[j][c] - pts[i][c] for c in range(3)]
            if period:
                for c in range(3):
                    if period[c]:
                        dx[c] -= period[c] * round(dx[c] / period[c])
            d = math.sqrt(sum(v * v for v in dx))
            if abs(d - a) < 1e-6 * a:
                cols["i"].append(i); cols["j"].append(j); cols["d"].append(d)
                cols["h"].append(-1e-9 * a); cols["rc"].append(0.0)
                for c, k in enumerate(("nx", "ny", "nz")):
                    cols[k].append(dx[c] / d)
                cols["kind"].append(1); cols["R"].append(R)
    types = {"i": "i32", "j": "i32", "kind": "u8"}
    return ("edges", [(c, types.get(c, "f64"), v) for c, v in cols.items()])
