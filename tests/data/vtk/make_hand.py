#!/usr/bin/python3
"""Hand-built VTK files of every flavour, all mirroring one text dump.

  /usr/bin/python3 tests/data/vtk/make_hand.py    (needs numpy and vtk)

ref.dump: 30 spheres of the 6000-sphere sample (id type x y z radius vx vy
vz).  Every FLAVOUR_208911.EXT below holds the same particles with double
points (exact), the arrays id (Int32), type (Int32), radius (Float64) and v
(3 components, Float64 -> vx vy vz), and a companion
FLAVOUR_boundingBox_208911.vtk/.vtr with the dump's box, so that
gh-read FLAVOUR_208911.EXT and gh-read ref.dump give the same frame (but
for source and history).  float_* files have Float32 points (not exact).
Written by VTK itself (vtkPolyDataWriter, vtkXMLPolyDataWriter,
vtkXMLUnstructuredGridWriter), except bigendian_*, written by hand below.
"""
import base64
import gzip
import os
import struct
import zlib

import numpy as np
import vtk
from vtk.util import numpy_support as ns

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "hand")
SRC = os.path.join(HERE, "..", "iso_N6000_s3_iso1500kPa.dump.gz")
STEP = 208911
N = 30

lines = gzip.open(SRC, "rt").read().split("\n")
box = [tuple(map(float, lines[k].split())) for k in (5, 6, 7)]
rows = [l.split() for l in lines[9:9 + N]]
os.makedirs(OUT, exist_ok=True)
with open(os.path.join(OUT, "ref.dump"), "w") as f:
    f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (STEP, N))
    f.write("ITEM: BOX BOUNDS ff ff ff\n")
    for lo, hi in box:
        f.write("%s %s\n" % (repr(lo), repr(hi)))
    f.write("ITEM: ATOMS id type x y z radius vx vy vz\n")
    for r in rows:
        f.write(" ".join(r[:9]) + "\n")
ids = np.array([int(r[0]) for r in rows], dtype=np.int32)
types = np.array([int(r[1]) for r in rows], dtype=np.int32)
xyz = np.array([[float(r[2]), float(r[3]), float(r[4])] for r in rows])
rad = np.array([float(r[5]) for r in rows])
vel = np.array([[float(r[6]), float(r[7]), float(r[8])] for r in rows])


def polydata(single=False, meta=False):
    pd = vtk.vtkPolyData()
    pts = vtk.vtkPoints()
    pts.SetDataType(vtk.VTK_FLOAT if single else vtk.VTK_DOUBLE)
    for p in xyz:
        pts.InsertNextPoint(*p)
    pd.SetPoints(pts)
    verts = vtk.vtkCellArray()
    for i in range(N):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    pd.SetVerts(verts)
    for name, a in (("id", ids), ("type", types), ("radius", rad), ("v", vel)):
        arr = ns.numpy_to_vtk(a, deep=1)
        arr.SetName(name)
        if meta and name == "v":
            for k, c in enumerate("xyz"):
                arr.SetComponentName(k, c)
        pd.GetPointData().AddArray(arr)
    if meta:    # L2_NORM_RANGE information: legacy METADATA blocks
        pd.GetPoints().GetData().GetRange(-1)
        pd.GetPointData().GetArray("radius").GetRange(-1)
    return pd


def ugrid(single=False):
    f = vtk.vtkAppendFilter()
    f.AddInputData(polydata(single))
    f.Update()
    return f.GetOutput()


def box_legacy(name, binary=False):
    g = vtk.vtkRectilinearGrid()
    g.SetDimensions(2, 2, 2)
    for k, setter in enumerate((g.SetXCoordinates, g.SetYCoordinates, g.SetZCoordinates)):
        c = ns.numpy_to_vtk(np.array(box[k]), deep=1)
        setter(c)
    w = vtk.vtkRectilinearGridWriter()
    w.SetInputData(g)
    w.SetFileName(os.path.join(OUT, name))
    w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
    w.Write()
    return g


def box_xml(name, mode="ascii"):
    g = vtk.vtkRectilinearGrid()
    g.SetDimensions(2, 2, 2)
    for k, setter in enumerate((g.SetXCoordinates, g.SetYCoordinates, g.SetZCoordinates)):
        setter(ns.numpy_to_vtk(np.array(box[k]), deep=1))
    w = vtk.vtkXMLRectilinearGridWriter()
    w.SetInputData(g)
    w.SetFileName(os.path.join(OUT, name))
    getattr(w, "SetDataModeTo" + mode.capitalize())()
    w.Write()


def legacy(flavour, binary, version=None, single=False, meta=False):
    w = vtk.vtkPolyDataWriter()
    w.SetInputData(polydata(single, meta))
    w.SetFileName(os.path.join(OUT, "%s_%d.vtk" % (flavour, STEP)))
    w.SetFileTypeToBinary() if binary else w.SetFileTypeToASCII()
    if version:
        w.SetFileVersion(version)
    w.Write()
    box_legacy("%s_boundingBox_%d.vtk" % (flavour, STEP), binary)


def xml(flavour, ext, mode, zlib_=False, header64=False, encode=True, single=False):
    if ext == "vtp":
        w = vtk.vtkXMLPolyDataWriter()
        w.SetInputData(polydata(single))
    else:
        w = vtk.vtkXMLUnstructuredGridWriter()
        w.SetInputData(ugrid(single))
    w.SetFileName(os.path.join(OUT, "%s_%d.%s" % (flavour, STEP, ext)))
    getattr(w, "SetDataModeTo" + mode.capitalize())()
    if zlib_:
        w.SetCompressorTypeToZLib()
        w.SetBlockSize(256)     # several blocks per array
    else:
        w.SetCompressorTypeToNone()
    if header64:
        w.SetHeaderTypeToUInt64()
    else:
        w.SetHeaderTypeToUInt32()
    w.SetEncodeAppendedData(1 if encode else 0)
    w.Write()
    box_xml("%s_boundingBox_%d.vtr" % (flavour, STEP), "binary" if mode != "ascii" else "ascii")


def bigendian():
    """format="binary", byte_order="BigEndian", header_type UInt64, zlib:
    written by hand (VTK writes the machine's order)."""
    def block(a):
        raw = a.astype(a.dtype.newbyteorder(">")).tobytes()
        c = zlib.compress(raw)
        head = struct.pack(">QQQQ", 1, len(raw), len(raw), len(c))
        return (base64.b64encode(head) + base64.b64encode(c)).decode()

    def da(typ, name, a, ncomp=1):
        return ('<DataArray type="%s" Name="%s" NumberOfComponents="%d" '
                'format="binary">\n%s\n</DataArray>\n' % (typ, name, ncomp, block(a)))
    s = ['<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
         'byte_order="BigEndian" header_type="UInt64" compressor="vtkZLibDataCompressor">\n'
         '<PolyData>\n<Piece NumberOfPoints="%d" NumberOfVerts="0">\n<PointData>\n' % N,
         da("Int32", "id", ids), da("Int32", "type", types),
         da("Float64", "radius", rad), da("Float64", "v", vel.ravel(), 3),
         '</PointData>\n<Points>\n', da("Float64", "Points", xyz.ravel(), 3),
         '</Points>\n</Piece>\n</PolyData>\n</VTKFile>\n']
    open(os.path.join(OUT, "bigendian_%d.vtp" % STEP), "w").write("".join(s))
    box_xml("bigendian_boundingBox_%d.vtr" % STEP)


def scalars():
    """legacy ASCII with SCALARS / VECTORS attributes instead of a FIELD
    (as other writers do), the old VERTICES form, written by hand"""
    s = ["# vtk DataFile Version 3.0\nscalars and vectors\nASCII\nDATASET POLYDATA\n",
         "POINTS %d double\n" % N, "\n".join("%r %r %r" % tuple(p) for p in xyz), "\n",
         "VERTICES %d %d\n" % (N, 2 * N), "".join("1 %d\n" % i for i in range(N)),
         "POINT_DATA %d\n" % N,
         "SCALARS id int 1\nLOOKUP_TABLE default\n", " ".join(map(str, ids)), "\n",
         "SCALARS type int\nLOOKUP_TABLE default\n", " ".join(map(str, types)), "\n",
         "SCALARS radius double 1\nLOOKUP_TABLE default\n", " ".join(map(repr, rad)), "\n",
         "VECTORS v double\n", "\n".join("%r %r %r" % tuple(v) for v in vel), "\n"]
    open(os.path.join(OUT, "scalars_%d.vtk" % STEP), "w").write("".join(s))
    box_legacy("scalars_boundingBox_%d.vtk" % STEP)


scalars()
legacy("legacy_ascii", False)
legacy("legacy_binary", True)
legacy("legacy42_ascii", False, 42)
legacy("legacy42_binary", True, 42)
legacy("legacy_meta_ascii", False, meta=True)     # with METADATA blocks
legacy("legacy_meta_binary", True, meta=True)
for ext in ("vtp", "vtu"):
    xml(ext + "_ascii", ext, "ascii")
    xml(ext + "_binary", ext, "binary")
    xml(ext + "_binary_zlib", ext, "binary", zlib_=True)
    xml(ext + "_binary_zlib64", ext, "binary", zlib_=True, header64=True)
    xml(ext + "_appended_raw", ext, "appended", encode=False)
    xml(ext + "_appended_raw_zlib", ext, "appended", zlib_=True, encode=False)
    xml(ext + "_appended_b64", ext, "appended")
    xml(ext + "_appended_b64_zlib64", ext, "appended", zlib_=True, header64=True)
bigendian()
# single precision points (not exact: compared to 1e-7)
legacy("float_legacy_binary", True, single=True)
xml("float_vtp_appended_raw", "vtp", "appended", encode=False, single=True)
