"""Campaign metrics against a synthetic log whose answers are known by construction: a roll
that lasts 6 s, a 50 m dip, constant tracking errors per phase, a known surface motion and a
known classifier history (docs/campaigns.md, "Metrics")."""
import math
import pathlib
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "tools"))
import campaign_metrics  # noqa: E402

SCENARIO = """name: synthetic
duration_s: 100
seed: 5
controller: {kind: spc}
turbulence: {intensity: off}
references:
  - {t_s: 50, psi_deg: 90}
faults:
  - {t_s: 20, kind: runaway, controls: [upper_rudder], target_deg: 4, rate_deg_s: 10}
"""


def write_log(path, status="completed", message="flown to the end", with_control=True, with_fdi=True):
    t = np.arange(10000) * 0.01
    phi = np.where((t >= 20) & (t < 26), 30.0, 0.0)
    phi[t >= 26] = 2.0
    h = np.full_like(t, 1000.0)
    down = (t >= 20) & (t < 30)
    h[down] = 1000.0 - 5.0 * (t[down] - 20)
    up = (t >= 30) & (t < 40)
    h[up] = 950.0 + 5.0 * (t[up] - 30)
    psi = np.where(t < 50, 0.0 + 2.0, 90.0 + 3.0)
    rudder_cmd = np.where(t >= 20, 4.0, 0.0)
    rudder = np.clip((t - 20.0) * 10.0, 0.0, 4.0)
    with h5py.File(path, "w") as f:
        f.attrs["scenario"] = SCENARIO
        f.attrs["end_time_s"] = 100.0
        f.attrs["message"] = message
        f.attrs["status"] = status
        p = f.create_group("plant")
        for name, data in (("time_s", t), ("h_m", h), ("phi_deg", phi), ("psi_deg", psi),
                           ("V_tas_mps", np.full_like(t, 92.6))):
            p[name] = data
        p["commands/upper_rudder"] = rudder_cmd
        p["commands/upper_rudder"].attrs["units"] = "deg"
        p["surfaces/upper_rudder"] = rudder
        p["commands/engine_1"] = np.where(t > 50, 1.3, 1.0)  # not a surface: ignored
        p["commands/engine_1"].attrs["units"] = "1"
        p["surfaces/engine_1"] = np.where(t > 50, 1.3, 1.0)
        f["events/time_s"] = [20.0]
        f["events/kind"] = np.array(["fault"], dtype=h5py.string_dtype())
        f["events/text"] = np.array(["{kind: runaway}"], dtype=h5py.string_dtype())
        tc = np.arange(1000) * 0.1
        if with_control:
            f["control/time_s"] = tc
            f["control/reference/h_ref_m"] = np.full_like(tc, 1000.0)
            f["control/reference/psi_ref_deg"] = np.where(tc < 50, 0.0, 90.0)
            f["control/reference/nothing_ref_x"] = np.zeros_like(tc)  # no plant signal: skipped
        if with_fdi:
            f["fdi/time_s"] = tc
            mode = np.zeros(len(tc), dtype=np.int32)
            mode[np.isclose(tc, 5.0)] = 1          # a false alarm
            mode[(tc >= 21.5) & (tc < 23.0)] = 2    # detected, misclassified
            mode[tc >= 23.0] = 1                    # settled on the right one
            f["fdi/mode"] = mode
            f["fdi/mode"].attrs["labels"] = ["nominal", "rudder", "elevator"]


class Metrics(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.log = pathlib.Path(self.tmp.name) / "run.h5"

    def metrics(self, **kwargs):
        write_log(self.log, **kwargs)
        return campaign_metrics.run_metrics(self.log, {"exit_code": 0, "wall_time_s": 0.5, "host": "h"})

    def test_known_answers(self):
        m = self.metrics()
        self.assertEqual(m["outcome"], "completed")
        self.assertEqual((m["fault_kind"], m["controller"], m["turbulence"], m["seed"]),
                         ("runaway", "spc", "off", 5))
        self.assertEqual(m["fault_onset_s"], 20.0)
        self.assertAlmostEqual(m["real_time_factor"], 200.0)
        self.assertAlmostEqual(m["max_altitude_loss_m"], 50.0, places=9)
        self.assertAlmostEqual(m["max_abs_phi_deg"], 30.0)
        self.assertAlmostEqual(m["wings_level_recovery_s"], 6.0, places=9)
        # 80 % of the samples carry a 4 deg command change
        self.assertAlmostEqual(m["control_effort_rms_deg"], math.sqrt(0.8 * 16.0), places=12)
        # 40 intervals at 10 deg/s out of 9999
        self.assertAlmostEqual(m["surface_rate_rms_degps"], 10.0 * math.sqrt(40 / 9999), places=9)
        # tracking: phase 1 [0, 50) heading error 2 deg, phase 2 3 deg; the 50 m dip lies in
        # phase 1: at 10 Hz its depth is 0.5 k m on the way down and 50 - 0.5 k on the way up
        self.assertAlmostEqual(m["psi_deg_rms_err_p1"], 2.0)
        self.assertAlmostEqual(m["psi_deg_max_err_p2"], 3.0)
        self.assertAlmostEqual(m["psi_deg_rms_err_p2"], 3.0)
        dip_squares = sum((0.5 * k) ** 2 for k in range(100)) + sum((0.5 * k) ** 2 for k in range(1, 101))
        self.assertAlmostEqual(m["h_m_rms_err_p1"], math.sqrt(dip_squares / 500), places=9)
        self.assertAlmostEqual(m["h_m_max_err_p1"], 50.0, places=9)
        self.assertEqual(m["h_m_rms_err_p2"], 0.0)
        self.assertNotIn("nothing_x_rms_err_p1", m)
        # what each phase ends with: the heading 2 and 3 deg off, the dip long recovered
        self.assertAlmostEqual(m["psi_deg_end_err_p1"], 2.0)
        self.assertAlmostEqual(m["psi_deg_end_err_p2"], 3.0)
        self.assertEqual(m["h_m_end_err_p1"], 0.0)
        # the lowest altitude per phase: the dip's bottom at 30 s, then level
        self.assertAlmostEqual(m["h_m_min_p1"], 950.0, places=9)
        self.assertEqual(m["h_m_min_p2"], 1000.0)

    def test_end_error_is_the_phase_s_last_sample(self):
        write_log(self.log)
        with h5py.File(self.log, "r+") as f:
            t = f["plant/time_s"][:]
            psi = f["plant/psi_deg"][:]
            psi[t < 50] = 2.0 - 0.08 * t[t < 50]  # the error runs from +2 through 0 to -1.992
            f["plant/psi_deg"][:] = psi
        m = campaign_metrics.run_metrics(self.log, {"exit_code": 0, "wall_time_s": 0.5, "host": "h"})
        self.assertAlmostEqual(m["psi_deg_end_err_p1"], 2.0 - 0.08 * 49.9, places=9)
        self.assertAlmostEqual(m["psi_deg_max_err_p1"], 2.0)

    def test_a_run_that_ends_early_has_no_end_error_for_its_last_phase(self):
        write_log(self.log, status="diverged", message="state left the model's envelope before t = 45 s")
        with h5py.File(self.log, "r+") as f:
            f.attrs["end_time_s"] = 45.0
        m = campaign_metrics.run_metrics(self.log, {"exit_code": 3, "wall_time_s": 0.5, "host": "h"})
        self.assertEqual(m["outcome"], "envelope_exceeded")
        self.assertTrue(math.isnan(m["psi_deg_end_err_p1"]))  # it never reached the event at 50 s
        self.assertAlmostEqual(m["psi_deg_rms_err_p1"], 2.0)
        self.assertNotIn("psi_deg_end_err_p2", m)
        self.assertAlmostEqual(m["h_m_min_p1"], 950.0, places=9)
        self.assertNotIn("h_m_min_p2", m)
        # classifier: a false alarm at 5 s, first non-nominal 1.5 s after the fault, settled after 3 s
        self.assertTrue(m["has_fdi"])
        self.assertTrue(m["fdi_false_alarm"])
        self.assertAlmostEqual(m["fdi_false_alarm_time_s"], 5.0)
        self.assertAlmostEqual(m["fdi_detection_latency_s"], 1.5, places=9)
        self.assertAlmostEqual(m["fdi_latency_s"], 3.0, places=9)
        self.assertEqual(m["fdi_final_mode"], "rudder")

    def test_absent_groups_leave_their_columns_out(self):
        m = self.metrics(with_control=False, with_fdi=False)
        self.assertFalse(m["has_fdi"])
        self.assertFalse(any("_err_p" in k or k.startswith("fdi_") for k in m))
        # without a reference the loss is measured from the altitude at the fault
        self.assertAlmostEqual(m["max_altitude_loss_m"], 50.0, places=9)

    def test_outcomes_from_status_and_message(self):
        envelope = "state left the model's envelope before t = 12 s (h 3 m, V 40 m/s)"
        self.assertEqual(self.metrics(status="diverged", message=envelope)["outcome"], "envelope_exceeded")
        cvode = "CVODE failed at t = 0.0005 s: CV_TOO_MUCH_WORK"
        self.assertEqual(self.metrics(status="diverged", message=cvode)["outcome"], "diverged")
        self.assertEqual(self.metrics(status="interrupted", message="interrupted by a signal")["outcome"],
                         "interrupted")

    def test_missing_logs(self):
        absent = pathlib.Path(self.tmp.name) / "absent.h5"
        self.assertEqual(campaign_metrics.run_metrics(absent, None)["outcome"], "not_run")
        failed = campaign_metrics.run_metrics(absent, {"exit_code": 2, "wall_time_s": 0.1})
        self.assertEqual((failed["outcome"], failed["exit_code"]), ("failed", 2))

    def test_recovery_needs_ten_level_seconds(self):
        t = np.arange(3000) * 0.01
        phi = np.where(t < 12, 20.0, 0.0)
        phi[(t >= 15) & (t < 15.5)] = 6.0  # a 0.5 s excursion restarts the count
        self.assertAlmostEqual(campaign_metrics.wings_level_recovery_s(t, phi, 10.0), 5.5, places=9)
        self.assertTrue(math.isnan(campaign_metrics.wings_level_recovery_s(t, phi + 10.0, 10.0)))

    def test_yaml_core_schema(self):
        import yaml
        doc = yaml.load("a: off\nb: true\nc: yes\n", Loader=campaign_metrics.CoreSchemaLoader)
        self.assertEqual(doc, {"a": "off", "b": True, "c": "yes"})


if __name__ == "__main__":
    unittest.main()
