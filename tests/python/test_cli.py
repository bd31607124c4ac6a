"""The b747sim command line as a user and a campaign script meet it: exit codes, --set,
--seed, check, the log it leaves, and SIGINT in the middle of a run."""
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time
import unittest

import h5py

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import ROOT, TempDirTest, b747sim  # noqa: E402

SCENARIO = str(ROOT / "scenarios" / "nominal.yaml")
# a short flight: the paper's reference events come later than this
SHORT = ["--set", "references=[]"]


def run(*args, **kwargs):
    return subprocess.run([b747sim(), *args], capture_output=True, text=True, cwd=ROOT,
                          timeout=120, **kwargs)


class CommandLine(TempDirTest):
    def test_version_and_help(self):
        out = run("--version")
        self.assertEqual(out.returncode, 0)
        self.assertRegex(out.stdout, r"^b747sim \d+\.\d+\.\d+ \(\S+\)")
        # the commit is looked up at build time, not at configure time: it is the checkout's
        # (without "-dirty", which an edit after the build may add)
        commit = "unknown"
        if shutil.which("git"):
            described = subprocess.run(["git", "describe", "--always", "--abbrev=12"], cwd=ROOT,
                                       capture_output=True, text=True)
            commit = described.stdout.strip() if described.returncode == 0 else commit
        self.assertRegex(out.stdout, r"\(" + re.escape(commit) + r"(-dirty)?\)")
        out = run("--help")
        self.assertEqual(out.returncode, 0)
        self.assertIn("check", out.stdout)

    def test_usage_errors_exit_2(self):
        self.assertEqual(run().returncode, 2)
        self.assertEqual(run("--no-such-flag", SCENARIO).returncode, 2)
        out = run(str(self.dir / "missing.yaml"))
        self.assertEqual(out.returncode, 2)
        self.assertIn("missing.yaml", out.stderr)

    def test_check_validates_without_flying(self):
        out = run("check", SCENARIO)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(list(self.dir.iterdir()), [])

    def test_bad_override_is_positioned_and_exits_2(self):
        out = run("check", SCENARIO, "--set", "duration_s=forever")
        self.assertEqual(out.returncode, 2)
        self.assertIn("--set duration_s", out.stderr)
        out = run("check", SCENARIO, "--set", "no_such_key=1")
        self.assertEqual(out.returncode, 2)
        self.assertIn("no_such_key", out.stderr)

    def test_limits_that_exclude_the_trim_exit_2_without_a_log(self):
        # the trimmed elevator is 0 deg: an upper limit of 0 leaves it no room; and a PID output
        # range that is empty is rejected by the reader, positioned
        log = self.dir / "never.h5"
        baseline = str(ROOT / "scenarios" / "baseline" / "nominal.yaml")
        out = run(baseline, "-o", str(log), "--set", "controller.baseline.pitch.elevator_max_deg=0")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertIn("pitch.elevator_max_deg: the trimmed elevator (0 deg) is not inside", out.stderr)
        self.assertFalse(log.exists())
        out = run("check", baseline, "--set", "controller.baseline.pitch.elevator_max_deg=0")
        self.assertEqual(out.returncode, 2, out.stderr)  # check trims too
        self.assertIn("the trimmed elevator (0 deg) is not inside", out.stderr)
        out = run("check", SCENARIO, "--set", "controller.spc.outer.phi_max_rad=0")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertRegex(out.stderr, r"spc_default\.yaml:\d+:\d+: controller\.spc\.outer\.phi_max_rad: must be > 0")

    def test_identification_data_that_cannot_identify_exit_2_with_a_failed_log(self):
        # a PRBS that flips every sample is one frequency: the batch factor is singular
        log = self.dir / "failed.h5"
        out = run(SCENARIO, "-q", "-o", str(log), "--set", "controller.spc.excitation.switch_probability=1",
                  "--set", "duration_s=3", *SHORT, env={**os.environ, "B747SIM_CACHE_DIR": "off"})
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertIn("controller.spc.nominal: its identification data do not determine the predictor", out.stderr)
        with h5py.File(log, "r") as f:
            self.assertEqual(f.attrs["status"], "failed")
            self.assertIn("identification data", f.attrs["message"])

    def test_flies_and_logs(self):
        log = self.dir / "run.h5"
        out = run(SCENARIO, "-o", str(log), "--set", "duration_s=5", "--seed", "7", *SHORT)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn(str(log), out.stdout)
        with h5py.File(log, "r") as f:
            self.assertEqual(f.attrs["status"], "completed")
            self.assertEqual(int(f.attrs["seed"]), 7)
            self.assertIn("duration_s: 5", f.attrs["scenario"])
            t = f["/plant/time_s"][:]
            self.assertEqual(len(t), 500)
            self.assertAlmostEqual(t[-1], 4.99, places=12)
            self.assertEqual(f["/plant/h_m"].attrs["units"], "m")
            self.assertEqual(f["/plant/wind/v_body_mps"].attrs["units"], "m/s")
            self.assertEqual(len(f["/plant/wind/v_body_mps"]), 500)

    def test_same_seed_same_log_bytes(self):
        logs = [self.dir / "a.h5", self.dir / "b.h5"]
        for log in logs:
            time.sleep(1.1)  # so that anything stamped with wall-clock seconds would differ
            out = run(SCENARIO, "-o", str(log), "--set", "duration_s=3", "-q", *SHORT)
            self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(logs[0].read_bytes(), logs[1].read_bytes())

    def test_unwritable_log_exits_4(self):
        out = run(SCENARIO, "-o", str(self.dir / "no" / "such" / "dir" / "x.h5"), "--set", "duration_s=1", *SHORT)
        self.assertEqual(out.returncode, 4, out.stderr)

    def test_sigint_leaves_a_readable_interrupted_log(self):
        log = self.dir / "long.h5"
        proc = subprocess.Popen([b747sim(), SCENARIO, "-o", str(log), "--set", "duration_s=100000", "--set", "controller.kind=open_loop", "-q"],
                                cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        deadline = time.time() + 60
        while not log.exists() and time.time() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)
        proc.send_signal(signal.SIGINT)
        proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, 130)
        with h5py.File(log, "r") as f:
            self.assertEqual(f.attrs["status"], "interrupted")
            n = len(f["/plant/time_s"])
            self.assertGreater(n, 0)
            self.assertEqual(len(f["/plant/h_m"]), n)


if __name__ == "__main__":
    unittest.main()
