"""tools/to_tacview.py: the ACMI 2.2 text it writes parses back to the flight it came from."""
import math
import pathlib
import re
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import PYTHON, ROOT, fly  # noqa: E402

sys.path.insert(0, str(ROOT / "tools"))
import b747log  # noqa: E402

TOOL = str(ROOT / "tools" / "to_tacview.py")


def fly_nominal(path):
    fly("scenarios/nominal.yaml", path, "--set", "duration_s=20", "--set", "references=[]")


def convert(log, *extra):
    return subprocess.run([PYTHON, TOOL, str(log), *extra], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)


def parse_acmi(text):
    """A minimal ACMI 2.2 reader: header, global properties, frames of object properties."""
    lines = text.split("\n")
    assert lines[-1] == "", "the file ends with a newline"
    header, body = lines[:2], lines[2:-1]
    globals_, frames, time = {}, [], None
    for line in body:
        if line.startswith("#"):
            time = float(line[1:])
            frames.append({"time": time, "objects": {}, "events": []})
            continue
        object_id, _, rest = line.partition(",")
        props = dict(p.split("=", 1) for p in re.split(r"(?<!\\),", rest))
        if object_id == "0" and time is None:
            globals_.update(props)
        elif object_id == "0":
            frames[-1]["events"].append(props["Event"])
        else:
            int(object_id, 16)  # ids are hexadecimal
            frames[-1]["objects"][object_id] = props
    return header, globals_, frames


class TacviewFromAFlight(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = pathlib.Path(cls.tmp.name)
        cls.log = cls.dir / "run.h5"
        fly_nominal(cls.log)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_header_frames_and_coordinates_parse_back_to_the_log(self):
        out = convert(self.log, "--rate", "5")
        self.assertEqual(out.returncode, 0, out.stderr)
        acmi = self.log.with_suffix(".acmi")
        self.assertEqual(out.stdout.strip(), str(acmi))
        header, globals_, frames = parse_acmi(acmi.read_text(encoding="utf-8"))
        self.assertEqual(header, ["FileType=text/acmi/tacview", "FileVersion=2.2"])
        self.assertEqual(globals_["ReferenceTime"], "2008-06-21T12:00:00Z")
        self.assertAlmostEqual(float(globals_["ReferenceLatitude"]), 52.308601, places=6)
        self.assertAlmostEqual(float(globals_["ReferenceLongitude"]), 4.763889, places=6)
        self.assertEqual(globals_["Title"], "nominal")

        with h5py.File(self.log, "r") as f:
            p = {k: f["plant"][k][()] for k in ["time_s", "x_north_m", "y_east_m", "h_m", "phi_deg",
                                                "theta_deg", "psi_deg", "V_tas_mps", "alpha_deg"]}
        # 20 s at 5 Hz: frames at 0, 0.2, ... 19.8 and the last sample 19.99
        times = [fr["time"] for fr in frames]
        np.testing.assert_allclose(times[:-1], np.arange(0, 20, 0.2), atol=1e-9)
        self.assertAlmostEqual(times[-1], p["time_s"][-1], places=6)
        first = frames[0]["objects"]["747"]
        self.assertEqual(first["Type"], "Air+FixedWing")
        self.assertIn("Name", first)
        self.assertNotIn("Type", frames[1]["objects"]["747"])  # static properties once

        lat0 = math.radians(52.308601)
        for fr in frames:
            k = int(np.argmin(np.abs(p["time_s"] - fr["time"])))
            obj = fr["objects"]["747"]
            lon, lat, alt, roll, pitch, yaw = map(float, obj["T"].split("|"))
            # independent of the tool's formula: a metre is 1/111273 deg of latitude here
            north_m = lat * (111132.954 - 559.822 * math.cos(2 * lat0) + 1.175 * math.cos(4 * lat0))
            east_m = lon * (111412.84 * math.cos(lat0) - 93.5 * math.cos(3 * lat0))
            self.assertAlmostEqual(north_m, p["x_north_m"][k], delta=0.05)
            self.assertAlmostEqual(east_m, p["y_east_m"][k], delta=0.05)
            self.assertAlmostEqual(alt, p["h_m"][k], delta=0.006)
            self.assertAlmostEqual(roll, p["phi_deg"][k], delta=0.006)
            self.assertAlmostEqual(pitch, p["theta_deg"][k], delta=0.006)
            self.assertTrue(0 <= yaw < 360)
            self.assertAlmostEqual((yaw - p["psi_deg"][k] + 180) % 360 - 180, 0, delta=0.006)
            self.assertAlmostEqual(float(obj["TAS"]), p["V_tas_mps"][k], delta=0.006)
            self.assertAlmostEqual(float(obj["AOA"]), p["alpha_deg"][k], delta=0.006)
        # the nominal flight heads south: latitude decreases
        self.assertLess(float(frames[-1]["objects"]["747"]["T"].split("|")[1]), -0.01)

    def test_origin_and_bad_arguments(self):
        out = convert(self.log, "-o", str(self.dir / "x.acmi"), "--origin=-33.9461,151.1772")  # "=": the value starts with "-"
        self.assertEqual(out.returncode, 0, out.stderr)
        _, globals_, _ = parse_acmi((self.dir / "x.acmi").read_text())
        self.assertEqual(float(globals_["ReferenceLatitude"]), -33.9461)
        self.assertEqual(float(globals_["ReferenceLongitude"]), 151.1772)
        for bad in [["--origin", "52"], ["--origin", "95,0"], ["--rate", "0"]]:
            out = convert(self.log, "-o", str(self.dir / "bad.acmi"), *bad)
            self.assertEqual(out.returncode, 2, bad)
        self.assertEqual(convert(self.dir / "missing.h5").returncode, 2)


class TacviewEvents(unittest.TestCase):
    def test_events_become_bookmarks_on_their_frame(self):
        strings = h5py.string_dtype("utf-8")
        with tempfile.TemporaryDirectory() as tmp:
            log = pathlib.Path(tmp) / "events.h5"
            t = np.arange(0.0, 3.0, 0.01)
            with h5py.File(log, "w") as f:
                f.attrs["scenario_name"] = "events"
                for name, values in {"time_s": t, "x_north_m": 90 * t, "y_east_m": 0 * t, "h_m": 980 + 0 * t,
                                     "phi_deg": 0 * t, "theta_deg": 0 * t, "psi_deg": 0 * t,
                                     "V_tas_mps": 90 + 0 * t, "alpha_deg": 0 * t, "beta_deg": 0 * t}.items():
                    f.create_dataset(f"plant/{name}", data=values)
                f.create_dataset("events/time_s", data=[1.25, 2.0])
                f.create_dataset("events/kind", data=["fault", "declaration"], dtype=strings)
                f.create_dataset("events/text", data=["{kind: lock, controls: [stabilizer]}, at 2 deg",
                                                      "elevator_lock"], dtype=strings)
            out = convert(log, "--rate", "2")
            self.assertEqual(out.returncode, 0, out.stderr)
            _, _, frames = parse_acmi(log.with_suffix(".acmi").read_text())
            by_time = {fr["time"]: fr["events"] for fr in frames}
            self.assertEqual(by_time[1.5], ["Bookmark|fault: {kind: lock\\, controls: [stabilizer]}\\, at 2 deg"])
            self.assertEqual(by_time[2.0], ["Bookmark|declaration: elevator_lock"])
            self.assertEqual(sum(len(e) for e in by_time.values()), 2)

    def test_flat_earth_matches_the_cpp_default_origin(self):
        header = (ROOT / "app" / "include" / "app" / "fgfs_live.h").read_text()
        lat = float(re.search(r"latitude_deg = ([0-9.]+);", header).group(1))
        lon = float(re.search(r"longitude_deg = ([0-9.]+);", header).group(1))
        self.assertEqual((lat, lon), (b747log.DEFAULT_ORIGIN_LAT_DEG, b747log.DEFAULT_ORIGIN_LON_DEG))


if __name__ == "__main__":
    unittest.main()
