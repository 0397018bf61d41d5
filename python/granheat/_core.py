"""The in-process stages over libgranheat.so (ctypes): granheat(3).

Every stage runs the C code of its tool on a copy of its input frame, so
the numbers are the tools' bit for bit.  Frames come back as Frame
objects (a granheat.stream.Frame: .meta, .tables) whose columns are
read-only numpy arrays over the library's memory, without copies.
Failures raise GranheatError with the library's message; the call runs
in a worker thread with the GIL released, and Ctrl-C stops a CG solve
(granheat_interrupt) and raises KeyboardInterrupt.
"""
import ctypes
import glob as _glob
import os
import re
import threading
import warnings as _warnings

import numpy as np

from . import stream as _stream

__all__ = ["Frame", "GranheatError", "GranheatWarning", "Warm", "read", "neighbors", "resist", "solve",
           "directed", "stats", "transient", "library", "to_frame"]


class GranheatError(RuntimeError):
    """A failure of libgranheat: bad input, a bad option or scene key."""


class GranheatWarning(UserWarning):
    """What a tool prints as a warning (an axis without a path, CG not
    converged, a scene key that matches no particle), said by the library
    and passed on with warnings.warn."""


_DTYPES = {1: np.dtype("<f8"), 2: np.dtype("<f4"), 3: np.dtype("<i8"),
           4: np.dtype("<i4"), 5: np.dtype("u1")}
_CODES = {v: k for k, v in _DTYPES.items()}
_CODES[np.dtype("bool")] = 5


def _candidates():
    env = os.environ.get("GRANHEAT_LIB")
    if env:
        return [env]
    here = os.path.dirname(os.path.abspath(__file__))
    out = [os.path.join(here, "libgranheat.so")]          # pip install, make install-python
    top = os.path.dirname(os.path.dirname(here))           # the source tree
    out.append(os.path.join(top, "build", "libgranheat.so"))
    out.append("libgranheat.so.0")                          # make install: PREFIX/lib
    return out


def _load():
    errors = []
    for path in _candidates():
        if os.sep in path and not os.path.exists(path):
            errors.append(path + ": no such file")
            continue
        try:
            return ctypes.CDLL(path), path
        except OSError as e:
            errors.append(str(e))
    raise ImportError("libgranheat.so not found (%s); build it with `make lib`, "
                      "or set GRANHEAT_LIB" % "; ".join(errors))


_lib, _libpath = _load()
_P = ctypes.c_void_p
_S = ctypes.c_char_p
_PP = ctypes.POINTER(ctypes.c_void_p)
_ARGV = ctypes.POINTER(ctypes.c_char_p)


def _sig(name, res, *args):
    f = getattr(_lib, name)
    f.restype = res
    f.argtypes = list(args)
    return f


_version = _sig("granheat_version", _S)
_abi = _sig("granheat_abi", ctypes.c_int)
_error = _sig("granheat_error", _S)
_warnings_of = _sig("granheat_warnings", _S)
_interrupt = _sig("granheat_interrupt", None)
_clear = _sig("granheat_clear_interrupt", None)
_open = _sig("granheat_open", _P, _ARGV, _ARGV)
_next = _sig("granheat_next", ctypes.c_int, _P, _PP)
_close = _sig("granheat_close", None, _P)
_fnew = _sig("granheat_frame_new", _P)
_ffree = _sig("granheat_frame_free", None, _P)
_nmeta = _sig("granheat_meta_count", ctypes.c_int, _P)
_mkey = _sig("granheat_meta_key", _S, _P, ctypes.c_int)
_mval = _sig("granheat_meta_value", _S, _P, ctypes.c_int)
_mset = _sig("granheat_meta_set", ctypes.c_int, _P, _S, _S)
_ntab = _sig("granheat_table_count", ctypes.c_int, _P)
_tname = _sig("granheat_table_name", _S, _P, ctypes.c_int)
_trows = _sig("granheat_table_rows", ctypes.c_size_t, _P, ctypes.c_int)
_ncol = _sig("granheat_col_count", ctypes.c_int, _P, ctypes.c_int)
_cname = _sig("granheat_col_name", _S, _P, ctypes.c_int, ctypes.c_int)
_ctype = _sig("granheat_col_type", ctypes.c_int, _P, ctypes.c_int, ctypes.c_int)
_cdata = _sig("granheat_col_data", _P, _P, ctypes.c_int, ctypes.c_int)
_tadd = _sig("granheat_table_add", ctypes.c_int, _P, _S, ctypes.c_size_t)
_cadd = _sig("granheat_col_add", _P, _P, ctypes.c_int, _S, ctypes.c_int)
_neighbors = _sig("granheat_neighbors", ctypes.c_int, _P, _ARGV, _ARGV, _PP)
_resist = _sig("granheat_resist", ctypes.c_int, _P, _ARGV, _ARGV, _PP)
_solve = _sig("granheat_solve", ctypes.c_int, _P, _ARGV, _PP)
_directed = _sig("granheat_directed", ctypes.c_int, _P, _ARGV, _PP)
_warm_new = _sig("granheat_warm_new", _P)
_warm_free = _sig("granheat_warm_free", None, _P)
_solve_warm = _sig("granheat_solve_warm", ctypes.c_int, _P, _ARGV, _P, _PP)

_stats = _sig("granheat_stats", ctypes.c_int, _P, _ARGV, _ARGV, _PP)
_transient = _sig("granheat_transient", ctypes.c_int, _P, _ARGV, _ARGV, _PP)

if _abi() != 4:
    raise ImportError("%s: ABI %d, this module speaks 4" % (_libpath, _abi()))


def library():
    """(path, version) of the libgranheat.so in use"""
    return _libpath, _version().decode()


def _s(b):
    return b.decode("utf-8", "surrogateescape")


def _b(s):
    return str(s).encode("utf-8", "surrogateescape")


def _argv(items):
    """a NULL-terminated char ** (and the buffers it points into)"""
    items = [_b(x) for x in items]
    arr = (ctypes.c_char_p * (len(items) + 1))(*items, None)
    return arr


def _fail():
    raise GranheatError(_s(_error()))


def _warn(text, level=4):
    """the library's warnings of a call (a line each) as GranheatWarning"""
    for line in text.splitlines():
        _warnings.warn(line, GranheatWarning, stacklevel=level)


def _call(fn, *args):
    """fn(*args, &out) in a worker thread (the GIL released, the library's
    error read in that thread); Ctrl-C in the main thread sets the
    library's interrupt flag, waits for the call and raises."""
    out = ctypes.c_void_p()
    box = {}

    def run():
        rc = fn(*args, ctypes.byref(out))
        box["rc"] = rc
        box["warn"] = _s(_warnings_of())
        if rc < 0:
            box["err"] = _s(_error())

    if threading.current_thread() is not threading.main_thread():
        run()
    else:
        t = threading.Thread(target=run, name="granheat", daemon=True)
        t.start()
        # joined in steps: SIGINT may reach any thread (the worker, a BLAS
        # thread), and then a plain join() is not woken; Python runs the
        # handler in this thread at the next step, within 50 ms
        try:
            while t.is_alive():
                t.join(0.05)
        except KeyboardInterrupt:
            _interrupt()
            while t.is_alive():
                try:
                    t.join()
                except KeyboardInterrupt:
                    pass
            _clear()
            if out.value:
                _ffree(out)
            raise
    _warn(box["warn"])
    if box["rc"] < 0:
        raise GranheatError(box["err"])
    return _Handle(out.value)


class _Handle:
    """owns one C frame; freed when the Frame and all its arrays are gone"""
    __slots__ = ("p",)

    def __init__(self, p):
        self.p = p

    def __del__(self):
        if self.p:
            _ffree(self.p)
            self.p = None


class _View:
    """an array interface over a column of a C frame, keeping it alive"""

    def __init__(self, ptr, dtype, n, owner):
        self.__array_interface__ = {"data": (ptr, True), "shape": (n,),
                                    "typestr": dtype.str, "version": 3}
        self.owner = owner


class Frame(_stream.Frame):
    """A frame held by libgranheat: .meta and .tables as in granheat.stream
    (granheat.write writes it), columns read-only numpy views of the C
    memory.  number: its place in what read() yielded."""

    def __init__(self, handle, number=0):
        h = handle.p
        meta = {}
        for k in range(_nmeta(h)):
            meta[_s(_mkey(h, k))] = _s(_mval(h, k))
        tables = {}
        for t in range(_ntab(h)):
            n = _trows(h, t)
            tb = _stream.Table(nrows=n)
            for c in range(_ncol(h, t)):
                dt = _DTYPES[_ctype(h, t, c)]
                if n:
                    a = np.asarray(_View(_cdata(h, t, c), dt, n, handle))
                else:
                    a = np.empty(0, dt)
                    a.flags.writeable = False
                tb[_s(_cname(h, t, c))] = a
            tables[_s(_tname(h, t))] = tb
        super().__init__(meta, tables)
        self._handle = handle
        self.number = number
        self._ids = self._fingerprint()

    def _fingerprint(self):
        return (tuple(self.meta.items()), tuple(
            (name, t.nrows, tuple((c, id(a)) for c, a in t.items()))
            for name, t in self.tables.items()))

    def _c(self):
        """the C frame, or None when .meta or .tables were changed"""
        return self._handle if self._fingerprint() == self._ids else None

    # ---- the metadata, parsed ---------------------------------------------
    @property
    def particles(self):
        return self.tables.get("particles")

    @property
    def edges(self):
        return self.tables.get("edges")

    @property
    def timestep(self):
        return _int(self.meta.get("timestep"))

    @property
    def index(self):
        """the frame's number in gh-read's input (the tools' frame column)"""
        i = _int(self.meta.get("index"))
        return self.number if i is None else i

    @property
    def domain(self):
        return domain(self.meta)

    @property
    def boundary(self):
        return boundary(self.meta)

    @property
    def periodic(self):
        return periodic(self.meta)

    @property
    def scene(self):
        return scene(self.meta)

    @property
    def effects(self):
        e = self.meta.get("effects")
        return None if e is None else e.split(",") if e not in ("", "none") else []

    def edge_ids(self):
        """(id_i, id_j): the particle ids of the edges' ends (the rows i, j
        of the particles table, mapped through its id column)"""
        ids = self.tables["particles"].get("id")
        e = self.tables["edges"]
        if ids is None:
            return e["i"], e["j"]
        return ids[e["i"]], ids[e["j"]]

    def __repr__(self):
        return "granheat.Frame(number=%d, timestep=%s, tables={%s})" % (
            self.number, self.meta.get("timestep"), ", ".join(
                "%r: %d rows" % (n, t.nrows) for n, t in self.tables.items()))


def _int(s):
    try:
        return int(s)
    except (TypeError, ValueError):
        return None


def _num(s):
    try:
        return int(s)
    except ValueError:
        try:
            return float(s)
        except ValueError:
            return s


def domain(meta):
    """the box xlo xhi ylo yhi zlo zhi as a float array, or None"""
    d = meta.get("domain")
    return None if d is None else np.array([float(x) for x in d.split()])


def boundary(meta):
    """the dump's boundary flags per axis, ("pp", "ff", "fs"), or None"""
    b = meta.get("boundary")
    return None if b is None else tuple(b.split())


def periodic(meta):
    """(x, y, z) periodic: what gh-neighbors searched, else the boundary"""
    nb = meta.get("neighbors")
    if nb:
        for tok in nb.split():
            if tok.startswith("periodic="):
                return tuple(c == "1" for c in tok[9:12])
    b = boundary(meta)
    return tuple(f == "pp" for f in b) if b else (False, False, False)


def scene(meta):
    """the scene the frame carries as a dict (numbers as numbers), or None"""
    s = meta.get("scene")
    if s is None:
        return None
    out = {}
    for tok in s.split():
        k, _, v = tok.partition("=")
        out[k] = _num(v)
    return out


# ---- frames from Python -----------------------------------------------------
def to_frame(frame):
    """a Frame held by the library from any granheat.stream.Frame (its
    tables copied in); a Frame unchanged is returned as it is"""
    if isinstance(frame, Frame) and frame._c() is not None:
        return frame
    h = _Handle(_fnew())
    for k, v in frame.meta.items():
        if _mset(h.p, _b(k), _b(v)) < 0:
            _fail()
    for name, t in frame.tables.items():
        ti = _tadd(h.p, _b(name), t.nrows)
        if ti < 0:
            _fail()
        for cname, a in t.items():
            a = np.asarray(a)
            code = _CODES.get(a.dtype)
            if code is None or a.ndim != 1 or len(a) != t.nrows:
                raise ValueError("table %r column %r: a 1-D array of f64, f32, i64, "
                                 "i32 or u8 with the table's %d rows, not %s %s"
                                 % (name, cname, t.nrows, a.dtype, a.shape))
            p = _cadd(h.p, ti, _b(cname), code)
            if not p:
                _fail()
            src = np.ascontiguousarray(a, dtype=_DTYPES[code])
            ctypes.memmove(p, src.ctypes.data, src.nbytes)
    return Frame(h, getattr(frame, "number", 0))


def _opts(**kw):
    out = []
    for k, v in kw.items():
        if v is None or v is False:
            continue
        k = k.rstrip("_").replace("_", "-")
        if v is True:
            v = 1
        elif isinstance(v, (list, tuple)) and k in ("axes", "periodic"):
            # ("x", "z"), or (True, False, True) per axis
            v = "".join(a if isinstance(a, str) else "xyz"[i] if a else ""
                        for i, a in enumerate(v)) or "none"
        elif isinstance(v, (list, tuple, np.ndarray)):
            v = ",".join(repr(float(x)) for x in v)
        elif isinstance(v, float):
            v = repr(v)
        out.append("%s=%s" % (k, v))
    return _argv(out)


def _scene(scene):
    """a scene: a dict of keys (gh-scene(5)), a scene file's path, or a list
    of "key=value" / "@FILE" entries"""
    if scene is None:
        return None
    if isinstance(scene, (str, os.PathLike)):
        return _argv(["@" + os.fspath(scene)])
    if isinstance(scene, dict):
        items = []
        for k, v in scene.items():
            if isinstance(v, float):
                v = repr(v)
            items.append("%s=%s" % (k, v))
        return _argv(items)
    return _argv(list(scene))


# ---- the stages ---------------------------------------------------------------
def _natural(path):
    """dump_200.vtk before dump_1000.vtk (the numbers by value, as ls -v)"""
    return [(0, int(t), "") if t.isdigit() else (1, 0, t)
            for t in re.split(r"(\d+)", path)]


def _paths(source):
    if isinstance(source, (str, os.PathLike)):
        source = [source]
    out = []
    for s in source:
        s = os.fspath(s)
        hits = sorted(_glob.glob(s), key=_natural) if _glob.has_magic(s) else [s]
        if not hits:
            raise GranheatError("%s: no file matches" % s)
        out.extend(hits)
    return out


def read(source, every=None, format=None, radius=None, periodic=None,
         from_=None, to=None, first=False, last=False):
    """the frames of dumps (LIGGGHTS/LAMMPS text or VTK, CSV, xyzr, tsv):
    gh-read's.  source: a path, a glob pattern (sorted with the numbers in the
    names by value, as ls -v), or a list of them (read in order as one
    sequence); the options are gh-read's.  Yields Frame objects one at a
    time."""
    opts = _opts(format=format, radius=radius, periodic=periodic, every=every,
                 from_=from_, to=to, first=first, last=last)
    paths = _paths(source)
    r = _open(_argv(paths), opts)
    if not r:
        _fail()
    n = 0
    try:
        while True:
            out = ctypes.c_void_p()
            rc = _next(r, ctypes.byref(out))
            _warn(_s(_warnings_of()), 3)
            if rc < 0:
                _fail()
            if rc == 0:
                return
            yield Frame(_Handle(out.value), n)
            n += 1
    finally:
        _close(r)


def _frame_in(frame):
    f = to_frame(frame)
    return f, f._handle.p


def neighbors(frame, cutoff=None, contacts_only=False, periodic=None, scene=None):
    """gh-neighbors: the frame with its edges table (contacts and
    near-contacts); periodic: "xy", "none", or None (the dump's flags)"""
    f, p = _frame_in(frame)
    h = _call(_neighbors, p, _opts(cutoff=cutoff, contacts_only=contacts_only,
                                   periodic=periodic), _scene(scene))
    return Frame(h, f.number)


def resist(frame, scene=None):
    """gh-resist: the frame with every edge's resistance R under the scene"""
    f, p = _frame_in(frame)
    return Frame(_call(_resist, p, None, _scene(scene)), f.number)


_AXIS = np.array(["x", "y", "z"])
_SOLVER = {0: "auto", 1: "cholmod", 2: "cg"}
_STATUS = {0: "ok", 1: "maxit", 2: "no-path"}


class Result(dict):
    """a stage's rows as a dict of column -> numpy array, in the tool's TSV
    order (pandas.DataFrame(result)); .frame: the frame with the stage's
    tables (temps=True, paths=True), else None"""
    frame = None


def _result(h, f, table, order, out=None):
    if out is None:
        out = Frame(h, f.number)
    t = out.tables[table]
    n = t.nrows
    res = Result()
    for col in order:
        if col == "frame":
            res[col] = np.full(n, f.index, dtype=np.int64)
        elif col == "timestep":
            res[col] = np.full(n, f.timestep if f.timestep is not None else 0,
                               dtype=np.int64)
        elif col == "source":
            res[col] = np.array([f.meta.get("source", "-")] * n, dtype=object)
        elif col == "axis":
            res[col] = _AXIS[t["axis"]]
        elif col == "solver":
            res[col] = np.array([_SOLVER.get(int(v), "?") for v in t["solver"]])
        elif col == "status":
            res[col] = np.array([_STATUS.get(int(v), "?") for v in t["status"]])
        elif col == "kind":
            res[col] = np.array(["contact" if v == 1 else "near" for v in t["kind"]])
        elif col == "mode":
            res[col] = np.array(["all" if v else "paired" for v in t["mode"]])
        elif col == "method":
            res[col] = np.array([out.meta.get("tensor.method", "")] * n)
        else:
            res[col] = np.array(t[col])
    if len(out.tables) > 1 and table not in STATS_TABLES and table != "transient":
        # the frame of the tool's stream, without the rows
        del out.tables[table]
        res.frame = out
    return res


_SOLVE_COLS = ["frame", "timestep", "axis", "k_eff", "q_in", "q_out", "n_inlet",
               "n_outlet", "n_removed", "length", "area", "solver", "residual",
               "seconds", "iterations", "status", "k_bulk", "source"]
_TENSOR_COLS = ["frame", "timestep", "method", "k_xx", "k_xy", "k_xz", "k_yy",
                "k_yz", "k_zz", "k_1", "k_2", "k_3", "v1_x", "v1_y", "v1_z",
                "v2_x", "v2_y", "v2_z", "v3_x", "v3_y", "v3_z", "anisotropy",
                "asymmetry", "n_removed", "solver", "residual", "seconds",
                "status", "source"]
_DIRECTED_COLS = ["frame", "timestep", "axis", "R", "n_resistors", "n_inlet",
                  "n_outlet", "n_unreached", "mean_hops", "seconds", "mode",
                  "source"]


class Warm:
    """gh-solve --warm for a frame loop: pass the same Warm to solve(...,
    warm=w) frame after frame; CG starts from the previous frame's
    temperatures (by particle id), CHOLMOD reuses the previous ordering
    while the edges are the same.  One per loop (and thread)."""

    def __init__(self):
        self._p = _warm_new()

    def __del__(self):
        if getattr(self, "_p", None):
            _warm_free(self._p)
            self._p = None


def solve(frame, axes="xyz", tensor=False, boundary=None, box=None, length=None,
          tin=None, tout=None, gradient=None, solver=None, tol=None, maxit=None,
          ordering=None, mem_limit=None, periodic=None, walls=False, temps=False,
          area=None, warm=None):
    """gh-solve: k_eff along axes ("x", "xz", "xyz") between the plates, or
    the tensor (tensor=True); the options are gh-solve's.  Returns a
    Result, gh-solve's TSV columns as arrays (one row an axis);
    temps=True: .frame has T_a, q_a and role_a; warm: a Warm carried
    through a frame loop (gh-solve --warm)."""
    f, p = _frame_in(frame)
    if tensor:
        axes = None
    fn, args = (_solve, ()) if warm is None else (_solve_warm, (warm._p,))
    h = _call(fn, p, _opts(axes=axes, tensor=tensor, boundary=boundary, box=box,
                           length=length, tin=tin, tout=tout, gradient=gradient,
                           solver=solver, tol=tol, maxit=maxit, ordering=ordering,
                           mem_limit=mem_limit, periodic=periodic, walls=walls,
                           temps=temps, area=area), *args)
    if tensor:
        return _result(h, f, "tensor", _TENSOR_COLS)
    return _result(h, f, "solve", _SOLVE_COLS)


def directed(frame, axes="xyz", mode=None, boundary=None, box=None, paths=False):
    """gh-directed: the directed network thermal resistance R along axes;
    returns a Result of gh-directed's columns; paths=True: .frame has the
    tables paths and path_nodes"""
    f, p = _frame_in(frame)
    h = _call(_directed, p, _opts(axes=axes, mode=mode, boundary=boundary, box=box,
                                  paths=paths))
    return _result(h, f, "directed", _DIRECTED_COLS)


STATS_TABLES = ("sample", "coord", "orient", "fabric", "bounds", "heat")


def _ref(ref):
    """ref: (lx, ly, lz), or a stats() result (its sample table's first row)"""
    if ref is None:
        return None
    if isinstance(ref, dict) and "sample" in ref:
        ref = ref["sample"]
    if isinstance(ref, dict):
        ref = [ref[c][0] for c in ("lx", "ly", "lz")]
    return [float(x) for x in ref]


def stats(frame, tables="all", bin=None, box=None, scene=None, ref=None):
    """gh-stats: the frame's tables (sample, coord, orient, fabric, bounds,
    heat; a name, a list, or "all": all but heat, as --all) as a dict of
    table name -> Result (gh-stats' TSV columns as arrays, one row a line;
    axis as letters, kind as "contact"/"near").  bin: degrees (orient,
    heat); box: the sample box; scene: the bounds' k_s, k_f over the
    frame's; ref: the extents the strains are measured from ((lx, ly, lz),
    or the stats() of the first frame: gh-stats' first frame), else this
    frame's own"""
    f, p = _frame_in(frame)
    names = [tables] if isinstance(tables, str) else list(tables)
    h = _call(_stats, p, _opts(tables=",".join(names), bin=bin, box=box, ref=_ref(ref)),
              _scene(scene))
    out = Frame(h, f.number)
    res = {}
    for name in STATS_TABLES:
        if name in out.tables:
            cols = ["frame", "timestep"] + list(out.tables[name].keys()) + ["source"]
            res[name] = _result(h, f, name, cols, out)
    return res


_TRANSIENT_COLS = ["frame", "timestep", "time", "mean_T", "mean_T_free", "heat", "q_held",
                   "steps", "rejected", "factorisations", "seconds", "source"]


def _times(times):
    if times is None or isinstance(times, str):
        return times
    return ",".join(repr(float(t)) for t in times)


def transient(frame, times, hold=None, axis=None, t0=None, scheme=None, dt=None, tol=None,
              solver=None, cg_tol=None, boundary=None, box=None, tin=None, tout=None,
              gradient=None, scene=None, fields=False):
    """gh-transient: the particles' temperatures in time, from the initial
    field t0 (a temperature, or "column:NAME"), the held particles
    (hold: "z>0.009:393" or a list of them) or the plates of axis ("x",
    "y", "z"; boundary, box, tin, tout, gradient), at the output times
    (a list, or gh-transient's "FIRST:LAST:N,..."); scheme, dt, tol,
    solver ("auto": CG from 1000 free particles, as the tool), cg_tol as
    gh-transient's options; scene: the capacities' keys (solid.rho,
    solid.cp, per type).  Returns a Result of gh-transient's TSV columns, a
    row an output time; .frame the frame at the last time (T, held, the
    metadata time and transient: the tool's last frame); with fields=True
    .T, T at every output time (an array, a row a time)"""
    f, p = _frame_in(frame)
    holds = [hold] if isinstance(hold, str) else list(hold or [])
    o = list(_opts(times=_times(times), axis=axis, t0=t0, scheme=scheme, dt=dt, tol=tol,
                   solver=solver, cg_tol=cg_tol, boundary=boundary, box=box, tin=tin,
                   tout=tout, gradient=gradient, fields=fields))[:-1]
    o = [_s(x) for x in o] + ["hold=%s" % h for h in holds]
    h = _call(_transient, p, _argv(o), _scene(scene))
    out = Frame(h, f.number)
    res = _result(h, f, "transient", _TRANSIENT_COLS, out)
    fld = out.tables.pop("fields", None)
    del out.tables["transient"]
    res.frame = out
    if fld is not None:
        res.T = np.array([fld["T_%d" % k] for k in range(len(fld))])
    return res
