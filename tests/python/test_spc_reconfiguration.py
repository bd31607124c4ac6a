"""The SPC's reconfiguration on a declaration (app/include/app/spc_flight.h): the Table 1 input
set changes in the control step of the declaration, the switch is bumpless (the new mode's
past window is the flown history, so no command jumps by more than its servo can move in one
0.1 s step), and both are in the log."""
import os
import pathlib
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import ROOT, text  # noqa: E402
# servo rate limits, deg/s (config/b747_100_200.yaml, servos)
RATE_DEG_S = {"right_inner_aileron": 42.5, "left_inner_aileron": 42.5, "right_outer_aileron": 50,
              "left_outer_aileron": 50, "right_inner_elevator": 37, "left_inner_elevator": 37,
              "stabilizer": 0.5, "spoiler_01": 75, "spoiler_12": 75}
UNANTICIPATED = 2  # /control/spc/input_set labels: nominal, elevator_lock, unanticipated


class Reconfiguration(unittest.TestCase):
    def test_rudder_runaway_switches_to_the_unanticipated_set_bumplessly(self):
        with tempfile.TemporaryDirectory() as tmp:
            log = pathlib.Path(tmp) / "rr.h5"
            out = subprocess.run([os.environ["B747SIM"], str(ROOT / "scenarios" / "rudder_runaway.yaml"),
                                  "--set", "duration_s=30", "--set", "references=[]", "-o", str(log), "-q"],
                                 capture_output=True, text=True, cwd=ROOT, timeout=300)
            self.assertIn(out.returncode, (0, 3), out.stderr)
            with h5py.File(log, "r") as f:
                labels = [text(l) for l in f["control/spc/input_set"].attrs["labels"]]
                self.assertEqual(labels, ["nominal", "elevator_lock", "unanticipated"])
                t_ctl = f["control/time_s"][:]
                input_set = f["control/spc/input_set"][:]
                t_fdi = f["fdi/time_s"][:]
                mode = f["fdi/mode"][:]
                nominal_weight = f["fdi/weights/nominal"][:]
                t_plant = f["plant/time_s"][:]
                commands = {c: f["plant/commands/" + c][:] for c in RATE_DEG_S}
                events = [(float(a), text(b), text(c)) for a, b, c in
                          zip(f["events/time_s"][:], f["events/kind"][:], f["events/text"][:])]
        declared = np.nonzero(mode)[0]
        self.assertTrue(len(declared), "nothing declared")
        t_declared = t_fdi[declared[0]]
        switched = np.nonzero(input_set)[0]
        self.assertTrue(len(switched), "no reconfiguration")
        self.assertEqual(t_ctl[switched[0]], t_declared)
        self.assertTrue(np.all(input_set[switched[0]:] == input_set[switched[0]]))
        self.assertTrue(np.all(input_set[:switched[0]] == 0))
        if mode[declared[0]] < 0:
            self.assertEqual(input_set[switched[0]], UNANTICIPATED)
        # the paper's runaway is unanticipated, and that declaration is final: the bank stops
        # after it, its channels read missing
        self.assertTrue(np.all(mode[declared[0]:] == -1))
        self.assertTrue(np.all(np.isfinite(nominal_weight[:declared[0] + 1])))
        self.assertTrue(np.all(np.isnan(nominal_weight[declared[0] + 1:])))
        self.assertIn((t_declared, "reconfiguration", "input set " + labels[input_set[switched[0]]]),
                      events)
        # bumpless: the command held from the switch differs from the one before by at most
        # what the servo moves in one control step
        k = int(np.searchsorted(t_plant, t_declared))
        for control, rate in RATE_DEG_S.items():
            jump = abs(commands[control][k] - commands[control][k - 1])
            self.assertLessEqual(jump, rate * 0.1 + 1e-9, control)


if __name__ == "__main__":
    unittest.main()
