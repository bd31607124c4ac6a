"""The SPC's identification data cache (app/include/app/identification_cache.h): the first run
flies the identification flight and stores it, the second reads it, and both write the same
log as a run with --no-cache (the cache changes the cost, never the result)."""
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

            first = fly("first")
            stored = sorted((tmp / "cache").glob("id-*.bin"))
            self.assertEqual(len(stored), 1)
            mtime = stored[0].stat().st_mtime_ns
            second = fly("second")
            self.assertEqual(stored[0].stat().st_mtime_ns, mtime)  # read, not rewritten
            flown = fly("flown", "--no-cache")
            self.assertEqual(first, second)
            self.assertEqual(first, flown)


if __name__ == "__main__":
    unittest.main()
