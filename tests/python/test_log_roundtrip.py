"""Reads a run log written by the C++ logger with h5py, the way analysis tools will.

The file comes from the GoogleTest fixture LogFixture.WritesPythonRoundTripFile, which this
test runs itself, so it depends only on a built app_tests.
"""
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import CONTROLS, binary_dir  # noqa: E402

PLANT_SAMPLES = 1234
STATES = ["h_m", "V_tas_mps", "alpha_deg", "beta_deg", "phi_deg", "theta_deg", "psi_deg",
          "p_degps", "q_degps", "r_degps", "x_north_m", "y_east_m"]
REFERENCES = ["h_ref_m", "psi_ref_deg", "phi_ref_deg", "theta_ref_deg", "V_tas_ref_mps",
              "beta_ref_deg"]
MODELS = ["nominal", "elevator_jam", "rudder_loss"]


def value_of(sample, channel):
    return sample * 0.25 + channel * 1.0e4 - 3.5


class LogRoundTrip(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        tests = binary_dir() / "tests" / "app_tests"
        if not tests.exists():
            raise AssertionError(f"{tests} is missing: build the app_tests target first")
        cls.scratch = tempfile.TemporaryDirectory(prefix="b747sim-log-")
        cls.path = pathlib.Path(cls.scratch.name) / "python_roundtrip.h5"
        run = subprocess.run([str(tests), "--gtest_filter=LogFixture.WritesPythonRoundTripFile"],
                             env={**os.environ, "B747SIM_LOG_FIXTURE_PATH": str(cls.path)},
                             capture_output=True, text=True, timeout=60)
        if run.returncode != 0 or "[  PASSED  ] 1 test" not in run.stdout:
            raise AssertionError(f"fixture failed:\n{run.stdout}\n{run.stderr}")
        cls.file = h5py.File(cls.path, "r")

    @classmethod
    def tearDownClass(cls):
        cls.file.close()
        cls.scratch.cleanup()

    def test_root_attributes_are_str_and_status_is_last(self):
        attrs = self.file.attrs
        for key in ["status", "message", "scenario", "version", "git_commit"]:
            self.assertIsInstance(attrs[key], str, key)
        self.assertEqual(attrs["status"], "completed")
        self.assertEqual(attrs["message"], "fixture complete")
        self.assertEqual(attrs["scenario"], "name: python_roundtrip\nseed: 42\n")
        self.assertEqual(int(attrs["seed"]), 42)
        self.assertEqual(int(attrs["log_format_version"]), 1)
        self.assertEqual(list(attrs.keys())[-1], "status")  # creation order is tracked

    def test_plant_signals_round_trip(self):
        plant = self.file["plant"]
        k = np.arange(PLANT_SAMPLES)
        np.testing.assert_array_equal(plant["time_s"][:], k * 0.01)
        self.assertEqual(plant["time_s"].attrs["units"], "s")
        self.assertEqual(plant.attrs["rate_hz"], 100.0)
        names = STATES + [f"surfaces/{c}" for c in CONTROLS] + [f"commands/{c}" for c in CONTROLS]
        self.assertEqual(len(names), 72)
        for c, name in enumerate(names):
            dataset = plant[name]
            self.assertEqual(dataset.dtype, np.float64, name)
            self.assertEqual(dataset.shape, (PLANT_SAMPLES,), name)
            self.assertEqual(dataset.maxshape, (None,), name)
            self.assertEqual(dataset.compression, "gzip", name)
            self.assertTrue(dataset.shuffle, name)
            np.testing.assert_array_equal(dataset[:], value_of(k, c), err_msg=name)
            self.assertIsInstance(dataset.attrs["units"], str, name)
            self.assertEqual(dataset.attrs["time_axis"], "/plant/time_s", name)
        self.assertEqual(plant["h_m"].attrs["units"], "m")
        self.assertEqual(plant["surfaces/engine_1"].attrs["units"], "1")
        self.assertEqual(plant["commands/stabilizer"].attrs["units"], "deg")

    def test_control_and_fdi_use_their_own_time(self):
        n = (PLANT_SAMPLES + 9) // 10
        j = np.arange(n)
        for group in ["control", "fdi"]:
            np.testing.assert_array_equal(self.file[group]["time_s"][:], j * 10 * 0.01)
            self.assertEqual(self.file[group].attrs["rate_hz"], 10.0)
        for c, name in enumerate(REFERENCES):
            dataset = self.file[f"control/reference/{name}"]
            np.testing.assert_array_equal(dataset[:], value_of(j, c), err_msg=name)
            self.assertEqual(dataset.attrs["time_axis"], "/control/time_s")
        mode = self.file["fdi/mode"]
        self.assertEqual(mode.dtype, np.int32)
        np.testing.assert_array_equal(mode[:], (j % 4) - 1)
        labels = mode.attrs["labels"]
        self.assertEqual([str(s) for s in labels], MODELS)
        self.assertTrue(all(isinstance(s, str) for s in labels))
        for c, model in enumerate(MODELS):
            np.testing.assert_array_equal(self.file[f"fdi/weights/{model}"][:],
                                          value_of(j, 100 + c), err_msg=model)

    def test_events_table(self):
        events = self.file["events"]
        np.testing.assert_array_equal(events["time_s"][:], [2.0, 4.5])
        self.assertEqual(list(events["kind"].asstr()[:]), ["fault_injected", "mode_switch"])
        self.assertEqual(list(events["text"].asstr()[:]),
                         ["elevator jam at −3°", "classified elevator_jam"])


if __name__ == "__main__":
    unittest.main()
