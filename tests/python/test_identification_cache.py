"""The SPC's identification cache (app/include/app/identification_cache.h): the first run flies
the identification flight and stores its data and the predictor's starting factor, the second
reads the factor, and both write the same log as a run with --no-cache (the cache changes the
cost, never the result). A setting that changes only how the SPC reads the data (its output
scales) gets a factor of its own from the stored data."""
import os
import pathlib
import subprocess
import tempfile
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]


class IdentificationCache(unittest.TestCase):
    def test_cached_and_flown_identification_give_the_same_log(self):
        with tempfile.TemporaryDirectory() as tmp:
            tmp = pathlib.Path(tmp)
            env = dict(os.environ, B747SIM_CACHE_DIR=str(tmp / "cache"))

            def fly(name, *extra):
                log = tmp / (name + ".h5")
                out = subprocess.run([os.environ["B747SIM"], str(ROOT / "scenarios" / "nominal.yaml"),
                                      "--set", "duration_s=20", "--set", "references=[]",
                                      "-o", str(log), "-q", *extra],
                                     capture_output=True, text=True, cwd=ROOT, env=env, timeout=300)
                self.assertEqual(out.returncode, 0, out.stderr)
                return log.read_bytes()

            def stored():
                return {f: f.stat().st_mtime_ns for f in (tmp / "cache").glob("id-*.bin")}

            first = fly("first")
            after_first = stored()
            self.assertEqual(len(after_first), 2)  # the data and the factor
            second = fly("second")
            self.assertEqual(stored(), after_first)  # read, not rewritten
            flown = fly("flown", "--no-cache")
            self.assertEqual(first, second)
            self.assertEqual(first, flown)

            scale = "controller.spc.nominal.output_scale=[0.0175,0.0175,0.0175,2.0,0.0175,0.0175,10.0]"
            rescaled = fly("rescaled", "--set", scale)
            after_rescaled = stored()
            self.assertEqual(len(after_rescaled), 3)  # one more factor ...
            self.assertEqual({f: after_rescaled[f] for f in after_first}, after_first)  # ... from the stored data
            self.assertEqual(rescaled, fly("rescaled_flown", "--set", scale, "--no-cache"))
            self.assertNotEqual(rescaled, first)


if __name__ == "__main__":
    unittest.main()
