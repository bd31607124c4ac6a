"""The SPC health signals per input and the relaxed-limits count in the log (docs/log-format.md,
app/src/spc_flight.cpp): a rudder runaway flies the nominal set (4 inputs) and then the
unanticipated one (7), so the per-input channels are read on both sizes."""
import pathlib
import sys
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import ROOT, TempDirTest, fly, text  # noqa: E402

SET_SIZE = [4, 4, 7]  # inputs of /control/spc/input_set labels: nominal, elevator_lock, unanticipated
LOGGED_INPUTS = 7


class SpcHealthLog(TempDirTest):
    def test_per_input_effect_limit_fraction_and_relaxed_limits(self):
        log = self.dir / "rr.h5"
        fly(ROOT / "scenarios" / "rudder_runaway.yaml", log, "--set", "duration_s=30", "--set", "references=[]",
            timeout=300)
        with h5py.File(log, "r") as f:
            spc = f["control/spc"]
            input_set = spc["input_set"][:]
            effect = np.array([spc[f"input_effect_{k}"][:] for k in range(LOGGED_INPUTS)])
            fraction = np.array([spc[f"limit_fraction_{k}"][:] for k in range(LOGGED_INPUTS)])
            relaxed = spc["relaxed_limits"][:]
            for name in [f"input_effect_{k}" for k in range(LOGGED_INPUTS)] + \
                        [f"limit_fraction_{k}" for k in range(LOGGED_INPUTS)] + ["relaxed_limits"]:
                self.assertEqual(text(spc[name].attrs["units"]), "1", name)
                self.assertTrue(text(spc[name].attrs["description"]), name)
            self.assertEqual(spc["relaxed_limits"].dtype, np.int32)
        self.assertEqual(effect.shape[1], len(input_set))
        self.assertIn(0, input_set, "never flew the nominal set")
        self.assertIn(2, input_set, "never reconfigured to the unanticipated set")
        for row, kind in enumerate(input_set):
            size = SET_SIZE[kind]
            # the inputs of the flying set: a live predictor has a positive, finite effect per input
            self.assertTrue(np.all(np.isfinite(effect[:size, row])), row)
            self.assertTrue(np.all(effect[:size, row] > 0.0), row)
            self.assertTrue(np.all((fraction[:size, row] >= 0.0) & (fraction[:size, row] <= 1.0)), row)
            # the slots beyond the set are not written
            self.assertTrue(np.all(np.isnan(effect[size:, row])), row)
            self.assertTrue(np.all(np.isnan(fraction[size:, row])), row)
        # a count: never negative, and it only grows while one mode flies
        self.assertTrue(np.all(relaxed >= 0))
        for kind in np.unique(input_set):
            rows = np.nonzero(input_set == kind)[0]
            self.assertTrue(np.all(np.diff(relaxed[rows]) >= 0), kind)


if __name__ == "__main__":
    unittest.main()
