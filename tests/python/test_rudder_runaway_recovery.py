"""The paper's rudder runaway flown by the SPC (issue 6 acceptance, docs/results.md): declared
unanticipated no later than the paper's T = 23.2 s, the dead rudder isolated by the SPC's
dead-input test and held (not banged between its stops), back on its roll reference within 40 s
of the fault, the heading change within 5 deg by T = 200 s and the descent flown. Seed 8 of the eight
reported in docs/results.md; and seed 6, which climbed away before the altitude law's rate was
low-passed and was the weakest in roll on the unanticipated model identified at 0.03 EPR (10.8 deg
RMS off its reference over 58-100 s; 1.8 deg now), and flies the heading change and the descent.
Beyond the paper, with the same configuration (issue 6's generalisation; the campaign
scenarios/campaigns/rudder_runaway_robustness.yaml has the counts over seeds 1-24): the runaway
to +25 deg, in moderate turbulence, and with its onset at T = 40 s, each on seed 1."""
import sys
import pathlib

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import ROOT, TempDirTest, fly, text  # noqa: E402



def read_events(log):
    """The log's events table as (time_s, kind, text) tuples."""
    return [(float(a), text(b), text(c)) for a, b, c in
            zip(log["events/time_s"][:], log["events/kind"][:], log["events/text"][:])]


class RudderRunawayRecovery(TempDirTest):
    def test_spc_isolates_the_dead_rudder_and_flies_the_trajectory(self):
        log = self.dir / "rr.h5"
        fly(ROOT / "scenarios" / "rudder_runaway.yaml", log, "--seed", "8", timeout=300)
        with h5py.File(log, "r") as f:
            self.assertEqual(text(f.attrs["status"]), "completed")
            events = read_events(f)
            p = f["plant"]
            t = p["time_s"][:]
            phi, psi, h = p["phi_deg"][:], p["psi_deg"][:], p["h_m"][:]
            rudder_cmd = p["commands/upper_rudder"][:]
            t_fdi, mode = f["fdi/time_s"][:], f["fdi/mode"][:]
            t_ctl, phi_ref = f["control/time_s"][:], f["control/reference/phi_ref_deg"][:]
        declared = t_fdi[np.nonzero(mode)[0][0]]
        self.assertTrue(np.all(mode[t_fdi >= declared] == -1), "not declared unanticipated")
        self.assertLessEqual(declared, 23.2)
        dead = [(a, c) for a, b, c in events if b == "dead input"]
        self.assertEqual(len(dead), 1, dead)
        self.assertTrue(dead[0][1].startswith("rudder held at"), dead)
        self.assertLess(dead[0][0] - declared, 3.0)
        # held: the rudder command no longer swings (before the test it went stop to stop)
        after = t >= dead[0][0] + 0.5
        rate = np.diff(rudder_cmd[after][::10]) / 0.1
        self.assertLess(np.sqrt(np.mean(rate ** 2)), 3.0)
        self.assertLess(np.ptp(rudder_cmd[after]), 10.0)
        # back on the roll reference within 40 s of the fault (the outer loop banks to regain
        # the heading the yaw took), and no steep bank, until the heading change at 100 s
        w = (t_ctl >= 58) & (t_ctl < 100)
        roll_error = np.interp(t_ctl[w], t, phi) - phi_ref[w]
        self.assertLess(np.sqrt(np.mean(roll_error ** 2)), 5.0)
        self.assertLess(np.abs(phi[(t >= 58) & (t < 100)]).max(), 15.0)
        self.assertLess(abs(psi[np.searchsorted(t, 200.0)] - 300.0), 5.0)
        self.assertLess(h[-1], 150.0)
        self.assertGreater(h.min(), 80.0)

    def test_the_weakest_seed_still_flies_the_heading_change_and_the_descent(self):
        log = self.dir / "rr6.h5"
        fly(ROOT / "scenarios" / "rudder_runaway.yaml", log, "--seed", "6", timeout=300)
        with h5py.File(log, "r") as f:
            self.assertEqual(text(f.attrs["status"]), "completed")
            t, psi, h = f["plant/time_s"][:], f["plant/psi_deg"][:], f["plant/h_m"][:]
        self.assertLess(abs(psi[np.searchsorted(t, 200.0)] - 300.0), 5.0)
        self.assertGreater(h[t > 200].min(), 90.0)
        self.assertLess(abs(h[-1] - 100.0), 10.0)

    def test_the_same_configuration_recovers_beyond_the_paper(self):
        cases = {"to +25 deg": (18, ("--set", "faults[0].target_deg=25")),
                 "moderate turbulence": (18, ("--set", "turbulence.intensity=moderate")),
                 "onset at 40 s": (40, ("--set", "faults[0].t_s=40"))}
        for name, (onset, extra) in cases.items():
            with self.subTest(name):
                log = self.dir / (name.replace(" ", "_") + ".h5")
                fly(ROOT / "scenarios" / "rudder_runaway.yaml", log, "--seed", "1", *extra, timeout=300)
                with h5py.File(log, "r") as f:
                    self.assertEqual(text(f.attrs["status"]), "completed")
                    events = read_events(f)
                    t, psi, h = f["plant/time_s"][:], f["plant/psi_deg"][:], f["plant/h_m"][:]
                declared = [(a, c) for a, b, c in events if b == "fdi"]
                self.assertEqual([c for _, c in declared], ["declared unanticipated"], events)
                self.assertLessEqual(declared[0][0] - onset, 5.2)  # the paper's 23.2 s for its onset at 18 s
                dead = [c for a, b, c in events if b == "dead input"]
                self.assertEqual(len(dead), 1, events)
                self.assertTrue(dead[0].startswith("rudder held at"), dead)
                self.assertLess(abs(psi[np.searchsorted(t, 200.0)] - 300.0), 5.0)
                self.assertGreater(h[t > 200].min(), 80.0)
                self.assertLess(h[t > 200].min(), 110.0)
