"""The build backend of `pip install .` (PEP 517, in the tree: pyproject.toml's
backend-path), so that pip needs nothing from an index: it runs `make lib`
for libgranheat.so and packs python/granheat, lib/granheat.py (as
granheat/stream.py) and the library into a wheel.  Standard library only.
"""
import base64
import hashlib
import io
import os
import re
import subprocess
import sysconfig
import tarfile
import zipfile

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NAME = "granheat"


def _version():
    with open(os.path.join(TOP, "lib", "gh.h")) as fp:
        return re.search(r'#define GH_VERSION "([^"]+)"', fp.read()).group(1)


def _metadata():
    return ("Metadata-Version: 2.1\nName: %s\nVersion: %s\n"
            "Summary: heat conduction through sphere packings: the granheat tools' "
            "stages in process (libgranheat.so)\nLicense: see LICENSE\n"
            "Requires-Python: >=3.7\nRequires-Dist: numpy\n" % (NAME, _version()))


def _tag():
    plat = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return "py3-none-" + plat


def _wheel_file():
    return ("Wheel-Version: 1.0\nGenerator: granheat_build\nRoot-Is-Purelib: false\n"
            "Tag: %s\n" % _tag())


def _distinfo():
    return "%s-%s.dist-info" % (NAME, _version())


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []


get_requires_for_build_editable = get_requires_for_build_wheel


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    d = os.path.join(metadata_directory, _distinfo())
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "METADATA"), "w") as fp:
        fp.write(_metadata())
    with open(os.path.join(d, "WHEEL"), "w") as fp:
        fp.write(_wheel_file())
    return _distinfo()


prepare_metadata_for_build_editable = prepare_metadata_for_build_wheel


def _make_lib():
    """build/libgranheat.so by the Makefile (the tools' flags, SuiteSparse)"""
    make = os.environ.get("MAKE", "make")
    subprocess.run([make, "-s", "-C", TOP, "lib"], check=True,
                   stdout=subprocess.DEVNULL)
    return os.path.join(TOP, "build", "libgranheat.so")


def _write_wheel(wheel_directory, files):
    """files: (name in the wheel, bytes, mode); the RECORD added"""
    name = "%s-%s-%s.whl" % (NAME, _version(), _tag())
    di = _distinfo()
    files = list(files) + [(di + "/METADATA", _metadata().encode(), 0o644),
                           (di + "/WHEEL", _wheel_file().encode(), 0o644)]
    record = []
    for arc, data, _ in files:
        h = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=")
        record.append("%s,sha256=%s,%d" % (arc, h.decode(), len(data)))
    record.append(di + "/RECORD,,")
    files.append((di + "/RECORD", ("\n".join(record) + "\n").encode(), 0o644))
    with zipfile.ZipFile(os.path.join(wheel_directory, name), "w",
                         zipfile.ZIP_DEFLATED) as z:
        for arc, data, mode in files:
            info = zipfile.ZipInfo(arc, date_time=(2026, 1, 1, 0, 0, 0))
            info.external_attr = (0o100000 | mode) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, data)
    return name


def _read(path):
    with open(path, "rb") as fp:
        return fp.read()


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    so = _make_lib()
    pkg = os.path.join(TOP, "python", NAME)
    files = []
    for f in sorted(os.listdir(pkg)):
        if f.endswith(".py"):      # stream.py: lib/granheat.py through the link
            files.append((NAME + "/" + f, _read(os.path.join(pkg, f)), 0o644))
    files.append((NAME + "/libgranheat.so", _read(so), 0o755))
    return _write_wheel(wheel_directory, files)


def build_editable(wheel_directory, config_settings=None, metadata_directory=None):
    """a .pth to python/ of this tree; the library is build/libgranheat.so"""
    _make_lib()
    pth = (os.path.join(TOP, "python") + "\n").encode()
    return _write_wheel(wheel_directory, [(NAME + ".pth", pth, 0o644)])


def build_sdist(sdist_directory, config_settings=None):
    """the tree as git has it (or, outside git, the directories of the build)"""
    base = "%s-%s" % (NAME, _version())
    try:
        names = subprocess.run(["git", "-C", TOP, "ls-files"], check=True,
                               stdout=subprocess.PIPE).stdout.decode().split("\n")
        names = [n for n in names if n]
    except (OSError, subprocess.CalledProcessError):
        names = []
        for d in ("lib", "tools", "python", "man", "tests"):
            for root, _, fs in os.walk(os.path.join(TOP, d)):
                names += [os.path.relpath(os.path.join(root, f), TOP) for f in fs]
        names += ["Makefile", "pyproject.toml", "README.md", "LICENSE"]
    meta = ("Metadata-Version: 2.1\nName: %s\nVersion: %s\n" % (NAME, _version())).encode()
    out = os.path.join(sdist_directory, base + ".tar.gz")
    with tarfile.open(out, "w:gz", format=tarfile.PAX_FORMAT) as tar:
        for n in names:
            p = os.path.join(TOP, n)
            if os.path.isfile(p) or os.path.islink(p):
                tar.add(p, arcname=base + "/" + n, recursive=False)
        info = tarfile.TarInfo(base + "/PKG-INFO")
        info.size = len(meta)
        tar.addfile(info, io.BytesIO(meta))
    return base + ".tar.gz"
