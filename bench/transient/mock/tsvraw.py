"""The gh-cat text view, kept raw (strings) so that frames pass through bit
for bit; used by the mock tools of bench/transient/mock only."""


def read(text):
    frames, cur, tab = [], None, None
    for line in text.splitlines():
        if line.startswith("# frame"):
            cur = {"meta": [], "tables": []}
            frames.append(cur)
            tab = None
        elif line.startswith("# table "):
            tab = {"name": line[8:], "types": None, "cols": None, "rows": []}
            cur["tables"].append(tab)
        elif line.startswith("# types "):
            tab["types"] = line[8:].split()
        elif line.startswith("# ") and " = " in line and tab is None:
            k, v = line[2:].split(" = ", 1)
            cur["meta"].append([k, v])
        elif tab is not None and tab["cols"] is None:
            tab["cols"] = line.split("\t")
        elif tab is not None and line:
            tab["rows"].append(line.split("\t"))
    return frames


def table(fr, name):
    for t in fr["tables"]:
        if t["name"] == name:
            return t
    return None


def column(t, name, conv=float):
    q = t["cols"].index(name)
    return [conv(r[q]) for r in t["rows"]]


def set_column(t, name, typ, strings):
    if name in t["cols"]:
        q = t["cols"].index(name)
        t["types"][q] = typ
        for r, s in zip(t["rows"], strings):
            r[q] = s
    else:
        t["cols"].append(name)
        t["types"].append(typ)
        for r, s in zip(t["rows"], strings):
            r.append(s)


def write(frames, out):
    for n, fr in enumerate(frames):
        out.write("# frame %d\n" % n)
        for k, v in fr["meta"]:
            out.write("# %s = %s\n" % (k, v))
        for t in fr["tables"]:
            out.write("# table %s\n# types %s\n" % (t["name"], " ".join(t["types"])))
            out.write("\t".join(t["cols"]) + "\n")
            for r in t["rows"]:
                out.write("\t".join(r) + "\n")
