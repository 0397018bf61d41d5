"""granheat in Python (man/granheat.3).

In process, over libgranheat.so (the tools' C code, the same numbers):

    import granheat as gh
    for f in gh.read("post/dump*.liggghts.gz", every=10):
        net = gh.resist(gh.neighbors(f), scene={"gas": "air"})
        k = gh.solve(net, axes="xyz")      # dict of arrays: gh-solve's columns
        R = gh.directed(net, axes="z")

The binary stream of the tools (granheat.stream, lib/granheat.py), which
needs numpy only and works without the shared library:

    for frame in gh.read(sys.stdin.buffer): ...     # a pipeline stage
    gh.write(frames, sys.stdout.buffer)

read(source) reads a stream when source is a file object, "-", None or a
file that starts with the stream's magic bytes; dumps otherwise.  The
stages take the frames of either.
"""
import os as _os

from . import stream
from .stream import Frame as StreamFrame, FormatError, Table, read_all, write

__version__ = "0.2.0"

try:
    from . import _core
    from ._core import (Frame, GranheatError, GranheatWarning, Result, Warm, boundary, directed, domain,
                        library, neighbors, periodic, resist, scene, solve, stats, to_frame,
                        transient)
    have_library = True
    library_error = None
except ImportError as _e:       # the stream alone
    _core = None
    have_library = False
    library_error = str(_e)

    class GranheatError(RuntimeError):
        """A failure of libgranheat (here: the library is missing)."""

    class GranheatWarning(UserWarning):
        """A warning of libgranheat."""

    def _missing(*args, **kw):
        raise GranheatError(library_error)

    Frame = StreamFrame
    neighbors = resist = solve = directed = stats = transient = to_frame = library = _missing


def _is_stream(source):
    if source is None or source == "-" or hasattr(source, "read"):
        return True
    if isinstance(source, (str, _os.PathLike)) and _os.path.isfile(source):
        with open(source, "rb") as fp:
            return fp.read(len(stream.MAGIC)) == stream.MAGIC
    return False


def read(source=None, **options):
    """frames: of a granheat stream (granheat.stream.read) when source is a
    file object, "-", None or a stream file; else of dumps, in process
    (gh-read's formats and options: every, format, radius, periodic,
    from_, to, first, last; a glob pattern or a list of paths)"""
    if _is_stream(source):
        if options:
            raise TypeError("read: options %s are for dumps, not a stream"
                            % ", ".join(sorted(options)))
        return stream.read(source)
    if _core is None:
        raise GranheatError(library_error)
    return _core.read(source, **options)


__all__ = ["read", "read_all", "write", "neighbors", "resist", "solve", "directed", "stats", "transient",
           "Frame", "StreamFrame", "Table", "FormatError", "GranheatError",
           "to_frame", "library", "have_library", "stream"]
