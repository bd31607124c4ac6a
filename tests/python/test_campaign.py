"""tools/campaign locally with GNU parallel: the small campaign end to end, resuming after an
interruption without flying finished runs again, failing runs counted and listed, and a bad
campaign that flies nothing."""
import csv
import os
import pathlib
import signal
import subprocess
import sys
import time
import unittest

import h5py

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import PNG_MAGIC, ROOT, TempDirTest, b747sim  # noqa: E402

TOOL = ROOT / "tools" / "campaign"
SMALL = ROOT / "scenarios" / "campaigns" / "small.yaml"
NOMINAL = ROOT / "scenarios" / "nominal.yaml"


def campaign(*args, env=None, timeout=120):
    return subprocess.run([str(TOOL), *map(str, args)], capture_output=True, text=True, timeout=timeout,
                          env=env or dict(os.environ, B747SIM=b747sim()))


def run_lines(manifest):
    return [line.split("\t") for line in pathlib.Path(manifest).read_text().splitlines()
            if line and not line.startswith("#")]


def summary_rows(directory):
    with open(pathlib.Path(directory) / "summary.csv", newline="") as f:
        return list(csv.DictReader(f))


def joblog_ids(path):
    with open(path, newline="") as f:
        return [row["Command"].split()[-1] for row in csv.DictReader(f, delimiter="\t")]


class LocalCampaign(TempDirTest):
    prefix = "b747sim-campaign-"

    def write_campaign(self, name, text):
        path = self.dir / f"{name}.yaml"
        path.write_text(f"name: {name}\nscenario: {NOMINAL}\n" + text)
        return path

    def test_small_campaign_end_to_end(self):
        out = self.dir / "small"
        run = campaign(SMALL, "-o", out, "--jobs", "2")
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        self.assertIn("8 runs: 8 completed", run.stdout)

        # the manifest is what `b747sim campaign` writes for this file, every time
        again = self.dir / "again.txt"
        subprocess.run([b747sim(), "campaign", str(SMALL), "-o", str(again)], check=True, capture_output=True)
        self.assertEqual((out / "manifest.txt").read_text(), again.read_text())
        lines = run_lines(out / "manifest.txt")
        ids = [fields[0] for fields in lines]
        self.assertEqual(ids, [f"run_{i:04d}" for i in range(8)])

        rows = summary_rows(out)
        self.assertEqual([r["run_id"] for r in rows], ids)
        for fields, row in zip(lines, rows):
            with h5py.File(out / "logs" / f"{row['run_id']}.h5", "r") as f:
                self.assertEqual(row["outcome"], f.attrs["status"])
                self.assertEqual(row["message"], f.attrs["message"])
                self.assertEqual(float(row["end_time_s"]), f.attrs["end_time_s"])
                # the metrics are those of this log
                t, h, phi = f["plant/time_s"][:], f["plant/h_m"][:], f["plant/phi_deg"][:]
                onset = float(f["events/time_s"][0])
                after = t >= onset
                self.assertAlmostEqual(float(row["max_altitude_loss_m"]),
                                       max(h[after][0] - h[after].min(), 0.0), delta=1e-5 * max(1.0, h.max()))
                self.assertAlmostEqual(float(row["max_abs_phi_deg"]), abs(phi[after]).max(), places=3)
            self.assertEqual(row["exit_code"], "0")
            overrides = dict(a.split("=", 1) for a in fields[2:])
            self.assertEqual(row["axis:faults[0].kind"], overrides["faults[0].kind"])
            self.assertEqual(row["fault_kind"], overrides["faults[0].kind"])
            self.assertEqual(row["turbulence"], overrides["turbulence.intensity"])
            self.assertEqual(row["seed"], overrides["seed"])
            self.assertGreater(float(row["real_time_factor"]), 0.0)
        with h5py.File(out / "summary.h5", "r") as f:
            self.assertEqual([x.decode() for x in f["runs/run_id"][:]], ids)
            self.assertEqual(f.attrs["campaign"], "small")

        report = (out / "report.md").read_text()
        for heading in ("## Outcomes", "## Errors", "## Fault classification", "## Speed", "## Failures"):
            self.assertIn(heading, report)
        self.assertIn("| runaway | open_loop | 4 | 4 | 100 % |", report)
        # the scenario flies the classifier: the open-loop runaways are declared unanticipated, and
        # nothing is declared before a fault
        self.assertIn("| runaway | unanticipated | 4 |", report)
        self.assertIn("false-alarm rate: 0 of 8 runs", report)
        for png in ("outcomes.png", "altitude_loss.png"):
            self.assertEqual((out / png).read_bytes()[:8], PNG_MAGIC, png)
        self.assertEqual((out / "failures.txt").read_text(), "")

        # a finished campaign resumes to nothing: no run flown again
        stamps = {p.name: p.stat().st_mtime_ns for p in (out / "logs").iterdir()}
        rerun = campaign(SMALL, "-o", out)
        self.assertEqual(rerun.returncode, 0, rerun.stderr)
        self.assertEqual({p.name: p.stat().st_mtime_ns for p in (out / "logs").iterdir()}, stamps)
        self.assertEqual(sorted(joblog_ids(out / "joblog.tsv")), ids)

        # another campaign must not mix its runs into this directory
        other = self.write_campaign("other", "set: {duration_s: 2, references: []}\naxes: {seed: [1, 2]}\n")
        refused = campaign(other, "-o", out)
        self.assertEqual(refused.returncode, 2)
        self.assertIn("holds the runs of another campaign", refused.stderr)

    def test_resume_after_interruption_flies_only_what_is_left(self):
        # runs that take at least 0.5 s each, so the interruption lands mid-campaign
        slow = self.dir / "slow_b747sim"
        slow.write_text(f"#!/bin/sh\nsleep 0.5\nexec '{b747sim()}' \"$@\"\n")
        slow.chmod(0o755)
        env = dict(os.environ, B747SIM=str(slow))
        path = self.write_campaign("resume", "set: {duration_s: 5, references: []}\n"
                                             "axes: {seed: [1, 2, 3, 4, 5, 6]}\n")
        out = self.dir / "resume"
        process = subprocess.Popen([str(TOOL), str(path), "-o", str(out), "--jobs", "1"], env=env,
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                   start_new_session=True)
        deadline = time.monotonic() + 60
        while len(list((out / "logs").glob("*.run"))) < 2 and time.monotonic() < deadline:
            time.sleep(0.02)
        os.killpg(process.pid, signal.SIGINT)  # Ctrl-C: the whole process group
        stdout, stderr = process.communicate(timeout=60)
        self.assertEqual(process.returncode, 130, stdout + stderr)
        self.assertIn("run the same command again to resume", stderr)

        # the joblog holds the finished runs; a run that ended as parallel was stopped may
        # have its record without a joblog line, and is then flown again (harmless)
        ended = sorted(p.stem for p in (out / "logs").glob("*.run"))
        done = sorted(joblog_ids(out / "joblog.tsv"))
        self.assertGreaterEqual(len(done), 1)
        self.assertLess(len(ended), 6, "the campaign finished before the interruption: nothing was tested")
        self.assertTrue(set(done) <= set(ended), (done, ended))
        stamps = {run_id: (out / "logs" / f"{run_id}.h5").stat().st_mtime_ns for run_id in done}

        resumed = campaign(path, "-o", out, "--jobs", "2", env=env)
        self.assertEqual(resumed.returncode, 0, resumed.stdout + resumed.stderr)
        for run_id, stamp in stamps.items():
            self.assertEqual((out / "logs" / f"{run_id}.h5").stat().st_mtime_ns, stamp, f"{run_id} flown again")
        ids = joblog_ids(out / "joblog.tsv")
        self.assertEqual(sorted(ids), [f"run_{i:04d}" for i in range(6)])  # each run once
        rows = summary_rows(out)
        self.assertEqual([r["outcome"] for r in rows], ["completed"] * 6)

    def test_failing_runs_are_counted_and_listed(self):
        # max_num_steps 10 with 0.5 ms steps: CVODE gives up in the first tick (exit 3, log kept);
        # one trim iteration cannot trim (exit 2, nothing flown); the validation cannot know either
        path = self.write_campaign(
            "failing", "set: {duration_s: 3, references: [], integrator.max_step_s: 0.0005}\n"
                       "axes:\n  integrator.max_num_steps: [500, 10]\n  initial.max_iterations: [100, 1]\n")
        out = self.dir / "failing"
        run = campaign(path, "-o", out)
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        self.assertIn("4 runs: 1 completed, 1 diverged, 2 failed", run.stdout)
        self.assertIn("3 failed (exit code not 0)", run.stdout)
        rows = {r["run_id"]: r for r in summary_rows(out)}
        self.assertEqual([(rows[i]["outcome"], rows[i]["exit_code"]) for i in sorted(rows)],
                         [("completed", "0"), ("failed", "2"), ("diverged", "3"), ("failed", "2")])
        self.assertIn("CV_TOO_MUCH_WORK", rows["run_0002"]["message"])
        self.assertIn("cannot trim", rows["run_0001"]["message"])
        with h5py.File(out / "logs" / "run_0002.h5", "r") as f:  # the diverged run's log is kept
            self.assertEqual(f.attrs["status"], "diverged")
        failures = (out / "failures.txt").read_text().splitlines()
        self.assertEqual([line.split("\t")[:3] for line in failures],
                         [["run_0001", "exit 2", "failed"], ["run_0002", "exit 3", "diverged"],
                          ["run_0003", "exit 2", "failed"]])
        report = (out / "report.md").read_text()
        self.assertIn("3 runs exited non-zero", report)
        # a resume does not fly the diverged run again; --retry-failed does
        stamp = (out / "logs" / "run_0002.h5").stat().st_mtime_ns
        self.assertEqual(campaign(path, "-o", out).returncode, 1)
        self.assertEqual((out / "logs" / "run_0002.h5").stat().st_mtime_ns, stamp)
        self.assertEqual(campaign(path, "-o", out, "--retry-failed").returncode, 1)
        self.assertNotEqual((out / "logs" / "run_0002.h5").stat().st_mtime_ns, stamp)

    def test_a_crashed_run_is_recorded_with_its_log(self):
        # the run is killed (SIGKILL) in mid-flight, as a crash would end it
        crashing = self.dir / "crashing_b747sim"
        crashing.write_text("#!/bin/bash\n"
                            f"case \"$*\" in *seed=2*) '{b747sim()}' \"$@\" & pid=$!\n"
                            "  while [ ! -s \"$3\" ]; do sleep 0.01; done\n"  # $3: the log, once created
                            "  sleep 0.1; kill -KILL $pid; wait $pid; exit $? ;;\nesac\n"
                            f"exec '{b747sim()}' \"$@\"\n")
        crashing.chmod(0o755)
        path = self.write_campaign("crash", "set: {duration_s: 300}\naxes: {seed: [2]}\n")
        out = self.dir / "crash"
        run = campaign(path, "-o", out, env=dict(os.environ, B747SIM=str(crashing)))
        self.assertEqual(run.returncode, 1, run.stdout + run.stderr)
        rows = {r["run_id"]: r for r in summary_rows(out)}
        self.assertEqual((rows["run_0000"]["outcome"], rows["run_0000"]["exit_code"]), ("failed", "137"))
        self.assertTrue(rows["run_0000"]["message"].startswith("exit 137 (signal 9)"), rows["run_0000"]["message"])
        self.assertTrue((out / "logs" / "run_0000.h5").exists())  # kept, for a look
        self.assertIn("run_0000\texit 137\tfailed", (out / "failures.txt").read_text())

    def test_a_bad_campaign_flies_nothing(self):
        path = self.write_campaign("bad", "set: {duration_s: 3, references: []}\n"
                                          "axes: {turbulence.intensity: [light, extreme]}\n")
        out = self.dir / "bad"
        run = campaign(path, "-o", out)
        self.assertEqual(run.returncode, 2)
        self.assertIn(f"{path}:4:", run.stderr)
        self.assertIn("turbulence.intensity: expected one of", run.stderr)
        self.assertEqual(list((out / "logs").iterdir()), [])
        self.assertFalse((out / "manifest.txt").exists())
        self.assertEqual(campaign(path).returncode, 2)  # no -o


if __name__ == "__main__":
    unittest.main()
