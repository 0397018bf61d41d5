"""gh-vtk: the files are VTK XML PolyData that a strict reader accepts: the
counts, array lengths and offsets agree with the stream."""
import os
import xml.etree.ElementTree as ET

from common import ok, run, frames, REAL, TMP, finish

prefix = os.path.join(TMP, "vtk", "run")
os.makedirs(os.path.dirname(prefix), exist_ok=True)
out, _ = run("gh-read %s %s | gh-neighbors | gh-resist | gh-solve -z --temps -o /dev/null | gh-vtk -o %s"
             % (REAL, REAL, prefix))
names = out.decode().split()
ok("gh-vtk writes one .vtp per frame and a .pvd", names == [prefix + "_0000.vtp", prefix + "_0001.vtp",
                                                          prefix + ".pvd"], names)
fr = frames("gh-read %s | gh-neighbors | gh-resist | gh-solve -z --temps -o /dev/null" % REAL)[0]
np_, ne = len(fr["tables"]["particles"]["x"]), len(fr["tables"]["edges"]["i"])


def check_vtp(path):
    root = ET.parse(path).getroot()
    assert root.tag == "VTKFile" and root.get("type") == "PolyData"
    piece = root.find("PolyData/Piece")
    n_p, n_v, n_l = (int(piece.get(k)) for k in ("NumberOfPoints", "NumberOfVerts", "NumberOfLines"))
    assert (n_p, n_v, n_l) == (np_, np_, ne), (n_p, n_v, n_l)
    for arr in piece.find("PointData"):
        assert len(arr.text.split()) == n_p, arr.get("Name")
    for arr in piece.find("CellData"):
        assert len(arr.text.split()) == n_v + n_l, arr.get("Name")
    pts = piece.find("Points/DataArray")
    assert pts.get("NumberOfComponents") == "3" and len(pts.text.split()) == 3 * n_p
    con = [int(v) for v in piece.find("Lines/DataArray[@Name='connectivity']").text.split()]
    offs = [int(v) for v in piece.find("Lines/DataArray[@Name='offsets']").text.split()]
    assert len(con) == 2 * n_l and offs == list(range(2, 2 * n_l + 1, 2))
    assert all(0 <= c < n_p for c in con)
    names = {a.get("Name") for a in piece.find("PointData")} | {a.get("Name") for a in piece.find("CellData")}
    assert {"r", "T_z", "R", "q_z", "kind"} <= names, names
    x = [float(v) for v in pts.text.split()[:3]]
    assert x == [fr["tables"]["particles"][c][0] for c in "xyz"]
    return True


for name in names[:2]:
    try:
        good = check_vtp(name)
        why = ""
    except (AssertionError, ET.ParseError, AttributeError) as e:
        good, why = False, repr(e)
    ok("%s: a strict VTK PolyData reader accepts it" % os.path.basename(name), good, why)
col = ET.parse(prefix + ".pvd").getroot()
sets = col.findall("Collection/DataSet")
ok(".pvd series lists both frames with their timesteps",
   [d.get("file") for d in sets] == ["run_0000.vtp", "run_0001.vtp"] and
   [d.get("timestep") for d in sets] == ["208911", "208911"], [d.attrib for d in sets])
finish()
