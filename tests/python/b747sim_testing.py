"""What the Python tests share: where the repository, Debian's interpreter and the build are,
one quiet flight of b747sim, HDF5 strings as str, the Table A1 control names, a test case with its own temporary
directory, and a look inside a PNG.

Not a test itself (ctest runs tests/python/test_*.py); a test imports it after putting this
folder on sys.path."""
import os
import pathlib
import struct
import subprocess
import tempfile
import unittest
import zlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
PYTHON = "/usr/bin/python3"  # Debian's: it has h5py, numpy and matplotlib
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
CONTROLS = [
    "right_inner_aileron", "left_inner_aileron", "right_outer_aileron", "left_outer_aileron",
    *[f"spoiler_{i:02d}" for i in range(1, 13)],
    "right_inner_elevator", "left_inner_elevator", "right_outer_elevator", "left_outer_elevator",
    "stabilizer", "upper_rudder", "lower_rudder", "outer_flaps", "inner_flaps",
    "engine_1", "engine_2", "engine_3", "engine_4", "landing_gear",
]


def b747sim():
    """The executable under test: ctest sets B747SIM."""
    path = os.environ.get("B747SIM")
    if not path:
        raise AssertionError("B747SIM must name the b747sim executable (ctest sets it)")
    return path


def binary_dir():
    """The build directory: ctest sets B747SIM_BINARY_DIR."""
    path = os.environ.get("B747SIM_BINARY_DIR")
    if not path:
        raise AssertionError("B747SIM_BINARY_DIR must point to the build directory")
    return pathlib.Path(path)


def fly(scenario, log, *extra, timeout=120, exit_codes=(0,)):
    """Flies `scenario` (relative to the repository root) quietly into `log`; an exit code not
    in `exit_codes` (3 is a diverged run, with its log) fails the test with b747sim's stderr."""
    out = subprocess.run([b747sim(), str(scenario), "-o", str(log), "-q", *extra], cwd=ROOT,
                         capture_output=True, text=True, timeout=timeout)
    if out.returncode not in exit_codes:
        raise AssertionError(f"b747sim failed ({out.returncode}):\n{out.stderr}")
    return out


def text(value):
    """An HDF5 string attribute or dataset element as str (h5py gives bytes or str)."""
    return value.decode() if isinstance(value, bytes) else value


class TempDirTest(unittest.TestCase):
    """A fresh temporary directory `self.dir` for every test, removed after it."""
    prefix = "b747sim-"

    def setUp(self):
        tmp = tempfile.TemporaryDirectory(prefix=self.prefix)
        self.addCleanup(tmp.cleanup)
        self.dir = pathlib.Path(tmp.name)


def png_header_and_distinct_rows(path):
    """(width, height, bit depth, distinct scanlines among 50 sampled) read from the PNG itself:
    a blank figure has a handful of distinct rows, a drawn one dozens."""
    data = pathlib.Path(path).read_bytes()
    if data[:8] != PNG_MAGIC:
        raise AssertionError(f"{path} is not a PNG")
    width, height, depth, colour_type = struct.unpack(">IIBB", data[16:26])
    chunks, at = [], 8
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        if kind == b"IDAT":
            chunks.append(data[at + 8:at + 8 + length])
        at += 12 + length
    raw = zlib.decompress(b"".join(chunks))
    channels = {2: 3, 6: 4}[colour_type]
    stride = 1 + width * channels
    rows = {raw[row * stride:(row + 1) * stride] for row in range(0, height, max(1, height // 50))}
    return width, height, depth, len(rows)
