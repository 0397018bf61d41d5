"""gh-vtk's series read back by VTK itself (Debian's python3-vtk9, under
/usr/bin/python3): the .pvd's time steps are the frames' times (gh-transient)
or timesteps, every step has the points of its frame, ASCII and binary
(appended, zlib) give the same arrays; names with XML's special characters
survive; gh-read reads back what gh-vtk wrote."""
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET


def need_vtk():
    """vtk under /usr/bin/python3; installed (python3-vtk9) when missing"""
    try:
        import vtk  # noqa: F401
        return
    except ImportError:
        pass
    if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3") \
            and not os.environ.get("GH_REEXEC_VTK"):
        probe = subprocess.run(["/usr/bin/python3", "-c", "import vtk"], capture_output=True)
        if probe.returncode != 0 and shutil.which("apt-get") and os.geteuid() == 0:
            print("installing python3-vtk9 for the VTK reader test", file=sys.stderr)
            subprocess.run("apt-get install -y -qq python3-vtk9 >/dev/null 2>&1 || "
                           "(apt-get update -qq && apt-get install -y -qq python3-vtk9) >/dev/null 2>&1",
                           shell=True)
        os.environ["GH_REEXEC_VTK"] = "1"
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    print("FAIL VTK reader: python3-vtk9 is not installed and could not be "
          "(apt-get install python3-vtk9)")
    sys.exit(1)


need_vtk()
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

from common import ok, run, frames, REAL, TMP, finish  # noqa: E402

d = os.path.join(TMP, "vtkseries")
os.makedirs(d, exist_ok=True)
vtk.vtkObject.GlobalWarningDisplayOff()


def read_vtp(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode():
        raise RuntimeError("%s: VTK error %d" % (path, r.GetErrorCode()))
    return r.GetOutput()


def pvd_series(pvd):
    """the series as ParaView's PVD reader takes it (VTK 9.1 has no .pvd
    reader of its own): the data sets grouped by their timestep attribute,
    sorted, each group the files VTK's PolyData reader reads; returns the
    time steps and the points at each"""
    sets = ET.parse(pvd).getroot().findall("Collection/DataSet")
    by = {}
    for s in sets:
        by.setdefault(float(s.get("timestep")), []).append(
            os.path.join(os.path.dirname(pvd), s.get("file")))
    steps = sorted(by)
    return steps, [sum(read_vtp(f).GetNumberOfPoints() for f in by[t]) for t in steps]


# a transient: three output times on the bundled sample
times = [0.0, 0.05, 0.1]
run("gh-read %s | gh-neighbors | gh-resist | gh-transient --times 0:0.1:3 -z -o /dev/null "
    "> %s/tr.gh" % (REAL, d))
np_ = len(frames("cat %s/tr.gh" % d)[0]["tables"]["particles"]["x"])
for mode, flag in (("ascii", ""), ("binary", "-b")):
    prefix = os.path.join(d, mode)
    out, err = run("gh-vtk %s -o %s %s/tr.gh" % (flag, prefix, d))
    with open(prefix + "_0000.vtp", "rb") as fp:
        head = fp.read(4000)
    ok("%s: the arrays are %s" % (mode, "appended, zlib" if flag else "ASCII"),
       (b'format="appended"' in head and b'compressor="vtkZLibDataCompressor"' in head
        and b'format="ascii"' not in head.split(b"<Piece")[1]) if flag else
       b'format="appended"' not in head, head[:300])
    steps, npts = pvd_series(prefix + ".pvd")
    ok("%s: the series has 3 time steps, the transient's times" % mode,
       len(steps) == 3 and all(abs(a - b) <= 1e-15 for a, b in zip(steps, times)), steps,
       want=times)
    ok("%s: %d points at every step" % (mode, np_), npts == [np_] * 3, npts)
    ok("%s: no warning (distinct times)" % mode, err == "", err)
    pd = read_vtp(prefix + "_0002.vtp")
    tv = pd.GetFieldData().GetArray("TimeValue")
    ok("%s: TimeValue field data is the frame's time" % mode,
       tv is not None and tv.GetValue(0) == 0.1, tv and tv.GetValue(0))

# ASCII and binary: the same arrays, bit for bit (both %.17g and raw bits are exact)
a, b = read_vtp(os.path.join(d, "ascii_0001.vtp")), read_vtp(os.path.join(d, "binary_0001.vtp"))
same = a.GetNumberOfPoints() == b.GetNumberOfPoints() and a.GetNumberOfLines() == b.GetNumberOfLines()
names = []
for get in (lambda x: x.GetPointData(), lambda x: x.GetCellData()):
    pa, pb = get(a), get(b)
    for k in range(pa.GetNumberOfArrays()):
        nm = pa.GetArrayName(k)
        names.append(nm)
        va, vb = vtk_to_numpy(pa.GetArray(nm)), vtk_to_numpy(pb.GetArray(nm))
        same &= va.dtype == vb.dtype and (va == vb).all()
same &= (vtk_to_numpy(a.GetPoints().GetData()) == vtk_to_numpy(b.GetPoints().GetData())).all()
same &= (vtk_to_numpy(a.GetLines().GetConnectivityArray()) ==
         vtk_to_numpy(b.GetLines().GetConnectivityArray())).all()
ok("ASCII and binary files hold the same values (%d arrays, points, lines)" % len(names), same, names)
fr = frames("cat %s/tr.gh" % d)[1]
T = vtk_to_numpy(b.GetPointData().GetArray("T"))
ok("binary: T of the points is the stream's T of frame 1",
   list(T) == list(fr["tables"]["particles"]["T"]), T[:3])
sa, sb = os.path.getsize(os.path.join(d, "ascii_0001.vtp")), os.path.getsize(os.path.join(d, "binary_0001.vtp"))
ok("binary is smaller than ASCII (%d against %d bytes)" % (sb, sa), sb * 2 < sa, (sa, sb))

# gh-read reads back both: particles and their columns as in the stream
for mode in ("ascii", "binary"):
    fr2 = frames("gh-read %s/%s_0001.vtp" % (d, mode))[0]
    p2 = fr2["tables"]["particles"]
    ok("gh-read reads gh-vtk's %s file: x, r, T as in the stream" % mode,
       all(p2[c] == fr["tables"]["particles"][c] for c in ("x", "y", "z", "r", "T")) and
       fr2["meta"].get("timestep") == fr["meta"].get("timestep"),
       (fr2["meta"].get("timestep"), fr["meta"].get("timestep")))

# no time in the stream: the DEM timestep; the same timestep twice warns
out, err = run("gh-read %s %s | gh-vtk -b -o %s/twice" % (REAL, REAL, d))
sets = ET.parse(os.path.join(d, "twice.pvd")).getroot().findall("Collection/DataSet")
ok("no time: the .pvd's timesteps are the dump's", [s.get("timestep") for s in sets] == ["208911"] * 2,
   [s.attrib for s in sets])
ok("the same timestep twice: one warning naming it",
   err.count("\n") == 1 and "same timestep 208911" in err, err)
steps, npts = pvd_series(os.path.join(d, "twice.pvd"))
ok("VTK sees the two frames as one time step (what the warning says)", len(steps) == 1, steps)

# names with XML's special characters (issue 23 item 5): k&T, a<b, "q'
csv = os.path.join(d, "esc_100.csv")
with open(csv, "w") as fp:
    fp.write('x,y,z,radius,k&T,a<b,"q""\'"\n0,0,0,1,3.5,1,2\n2,0,0,1,4.5,3,4\n')
run("gh-read %s | gh-vtk -o %s/esc" % (csv, d))
pd = read_vtp(os.path.join(d, "esc_0000.vtp"))
got = {pd.GetPointData().GetArrayName(k) for k in range(pd.GetPointData().GetNumberOfArrays())}
ok("VTK reads the names k&T, a<b, q\"' as they were", {"k&T", "a<b", "q\"'"} <= got, got)
kt = vtk_to_numpy(pd.GetPointData().GetArray("k&T"))
ok("and their values", list(kt) == [3.5, 4.5], kt)
fr3 = frames("gh-read %s/esc_0000.vtp" % d)[0]
ok("gh-read reads the escaped names back", fr3["tables"]["particles"].get("k&T") == [3.5, 4.5] and
   fr3["tables"]["particles"].get("q\"'") == [2.0, 4.0], list(fr3["tables"]["particles"]))
run("gh-read %s | gh-vtk -b -o '%s/esc&b'" % (csv, d))
steps, npts = pvd_series(os.path.join(d, "esc&b.pvd"))
ok("a prefix with & gives a .pvd that VTK reads", npts == [2], npts)
finish()
