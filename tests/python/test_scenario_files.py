"""Every scenario file shipped under scenarios/ is valid as it stands (a campaign file expands,
every run of it validated), and the baseline flights differ from the paper flights in their
controller only."""
import os
import pathlib
import subprocess
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]


class ShippedScenarios(unittest.TestCase):
    def test_every_scenario_checks(self):
        files = sorted(p for p in (ROOT / "scenarios").rglob("*.yaml") if "campaigns" not in p.parts)
        self.assertGreaterEqual(len(files), 11)
        for path in files:
            out = subprocess.run([os.environ["B747SIM"], "check", str(path)], capture_output=True, text=True,
                                 cwd=ROOT, timeout=60)
            self.assertEqual(out.returncode, 0, f"{path}: {out.stderr}")

    def test_every_campaign_expands(self):
        files = sorted((ROOT / "scenarios" / "campaigns").glob("*.yaml"))
        self.assertGreaterEqual(len(files), 5)
        with tempfile.TemporaryDirectory() as tmp:
            for path in files:
                manifest = pathlib.Path(tmp) / (path.stem + ".txt")
                out = subprocess.run([os.environ["B747SIM"], "campaign", str(path), "-o", str(manifest)],
                                     capture_output=True, text=True, cwd=ROOT, timeout=120)
                self.assertEqual(out.returncode, 0, f"{path}: {out.stderr}")
                self.assertGreater(len(manifest.read_text().splitlines()), 0, path)

    def test_baseline_flights_are_the_paper_flights_with_the_baseline(self):
        for name in ("nominal", "elevator_lock", "rudder_runaway"):
            paper = (ROOT / "scenarios" / (name + ".yaml")).read_text().replace("../config/", "CONFIG/")
            baseline = (ROOT / "scenarios" / "baseline" / (name + ".yaml")).read_text().replace("../../config/", "CONFIG/")
            strip = lambda text: [l.split("#")[0].rstrip() for l in text.splitlines()
                                  if l.split("#")[0].strip() and not l.lstrip().startswith(("name:", "kind:", "spc:"))]
            self.assertEqual(strip(paper), strip(baseline), name)
            self.assertIn("kind: baseline", baseline)


if __name__ == "__main__":
    unittest.main()
