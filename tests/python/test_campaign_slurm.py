"""tools/campaign --slurm for real: a one-machine Slurm cluster (munged, slurmctld, slurmd on
this host; config, state, sockets and ports private to a temporary directory) is started, the
small campaign is submitted as a job array that packs two runs per task, and every run's log
must arrive, identical to the same run flown locally. Everything started is stopped.

Slurm missing is a failure with the command that installs it, never a skip.
(/work/shared/reference/slurm-single-node.md is the recipe.)"""
import csv
import os
import pathlib
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import h5py

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from b747sim_testing import ROOT, b747sim  # noqa: E402

SMALL = ROOT / "scenarios" / "campaigns" / "small.yaml"
DAEMONS = ("/usr/sbin/munged", "/usr/sbin/slurmctld", "/usr/sbin/slurmd")
CLIENTS = ("munge", "unmunge", "sbatch", "squeue", "sinfo", "scancel")
MUNGE_KEY = pathlib.Path("/etc/munge/munge.key")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def pid_alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie still answers kill 0 until it is reaped; it no longer runs
    try:
        return pathlib.Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def wait_for(predicate, timeout_s, what):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.1)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


class SingleNodeSlurm:
    """munged + slurmctld + slurmd in the foreground, as children of this process."""

    def __init__(self, directory):
        self.dir = pathlib.Path(directory)
        self.processes = []
        self.host = socket.gethostname().split(".")[0]
        self.env = dict(os.environ, SLURM_CONF=str(self.dir / "slurm.conf"))

    @staticmethod
    def require_installed():
        missing = [p for p in DAEMONS if not os.access(p, os.X_OK)]
        missing += [c for c in CLIENTS if shutil.which(c) is None]
        if missing:
            raise AssertionError(
                "Slurm is not installed (missing: " + ", ".join(missing) + "); install it with "
                "`DEBIAN_FRONTEND=noninteractive apt-get install -y slurm-wlm munge` "
                "(tools/install-deps.sh)")
        if not MUNGE_KEY.exists():
            raise AssertionError(f"{MUNGE_KEY} is missing: create it with `mungekey --create` "
                                 "(chown munge:munge, chmod 0400)")
        if os.geteuid() != 0:
            raise AssertionError("the single-node Slurm test starts slurmd and must run as root")

    def start(self):
        self.require_installed()
        try:
            socket.gethostbyname(self.host)
        except OSError:
            raise AssertionError(f"host name {self.host} does not resolve; Slurm needs it "
                                 f"(add '127.0.0.1 {self.host}' to /etc/hosts)")
        os.chmod(self.dir, 0o755)  # munged runs as user munge and must reach its socket
        for sub in ("state", "spool", "log"):
            (self.dir / sub).mkdir()
        munge_dir = self.dir / "munge"
        munge_dir.mkdir()
        os.chmod(munge_dir, 0o755)  # munged wants its socket directory searchable by all
        shutil.chown(munge_dir, "munge", "munge")
        self.munge_socket = munge_dir / "munge.socket"
        self.spawn("munged", ["runuser", "-u", "munge", "--", "/usr/sbin/munged", "--foreground",
                    f"--socket={self.munge_socket}", f"--pid-file={munge_dir / 'munged.pid'}",
                    f"--log-file={munge_dir / 'munged.log'}", f"--seed-file={munge_dir / 'munged.seed'}",
                    f"--key-file={MUNGE_KEY}"])
        wait_for(self.munge_works, 10, "munged")
        (self.dir / "slurm.conf").write_text(self.config())
        self.spawn("slurmctld", ["/usr/sbin/slurmctld", "-D"], env=self.env)
        self.spawn("slurmd", ["/usr/sbin/slurmd", "-D"], env=self.env)
        wait_for(lambda: self.node_state() == "idle", 20, "the node to register as idle")

    def config(self):
        d = self.dir
        return "\n".join([
            "ClusterName=b747sim-test",
            f"SlurmctldHost={self.host}",
            f"SlurmctldPort={free_port()}",
            f"SlurmdPort={free_port()}",
            "SlurmUser=root",
            "AuthType=auth/munge",
            "CredType=cred/munge",
            f"AuthInfo=socket={self.munge_socket}",
            f"StateSaveLocation={d / 'state'}",
            f"SlurmdSpoolDir={d / 'spool'}",
            f"SlurmctldPidFile={d / 'slurmctld.pid'}",
            f"SlurmdPidFile={d / 'slurmd.pid'}",
            f"SlurmctldLogFile={d / 'log' / 'slurmctld.log'}",
            f"SlurmdLogFile={d / 'log' / 'slurmd.log'}",
            "ProctrackType=proctrack/linuxproc",
            "TaskPlugin=task/none",
            "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_Core",
            "MpiDefault=none",
            "ReturnToService=2",
            "AccountingStorageType=accounting_storage/none",
            "JobAcctGatherType=jobacct_gather/none",
            "JobCompType=jobcomp/none",
            "MailProg=/bin/true",
            f"NodeName={self.host} CPUs={os.cpu_count()} State=UNKNOWN",
            "PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP",
            ""])

    def spawn(self, name, command, env=None):
        log = open(self.dir / "log" / f"{name}.stdout", "w")
        self.processes.append(subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT,
                                               stdin=subprocess.DEVNULL))
        log.close()

    def munge_works(self):
        s = str(self.munge_socket)
        encoded = subprocess.run(["munge", "-n", "-S", s], capture_output=True)
        if encoded.returncode != 0:
            return False
        return subprocess.run(["unmunge", "-S", s], input=encoded.stdout, capture_output=True).returncode == 0

    def node_state(self):
        out = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.env, capture_output=True, text=True)
        return out.stdout.strip() if out.returncode == 0 else ""

    def stop(self):
        # slurmd, slurmctld, munged: the reverse of the start
        for process in reversed(self.processes):
            if process.poll() is None:
                process.terminate()
                try:
                    process.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
        self.processes = []
        # munged is runuser's child: it must be gone too, not just its parent
        pid_file = self.dir / "munge" / "munged.pid"
        if pid_file.exists():
            pid = int(pid_file.read_text().split()[0])
            deadline = time.monotonic() + 10
            while time.monotonic() < deadline and pid_alive(pid):
                time.sleep(0.1)
            if pid_alive(pid):
                os.kill(pid, 9)


class SlurmCampaign(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="b747sim-slurm-")
        self.cluster = SingleNodeSlurm(self.tmp.name)
        self.addCleanup(self.tmp.cleanup)
        self.addCleanup(self.cluster.stop)
        self.cluster.start()

    def test_array_flies_every_run_of_the_small_campaign(self):
        out = pathlib.Path(self.tmp.name) / "small"
        env = dict(self.cluster.env, B747SIM=b747sim())
        run = subprocess.run([str(ROOT / "tools" / "campaign"), str(SMALL), "-o", str(out), "--slurm",
                              "--runs-per-task", "3"], env=env, capture_output=True, text=True, timeout=120)
        self.assertEqual(run.returncode, 0, run.stdout + run.stderr)
        self.assertIn("submitted 8 runs as array job", run.stdout)
        self.assertIn("(3 tasks of up to 3 runs)", run.stdout)

        manifest = [line.split("\t") for line in (out / "manifest.txt").read_text().splitlines()
                    if line and not line.startswith("#")]
        ids = [fields[0] for fields in manifest]
        self.assertEqual(len(ids), 8)
        for run_id in ids:
            with h5py.File(out / "logs" / f"{run_id}.h5", "r") as f:
                self.assertEqual(f.attrs["status"], "completed", run_id)
                self.assertEqual(len(f["plant/time_s"]), 2000)
        # each array task flew its own slice of the manifest, through its own joblog
        slices = []
        for task in range(3):
            with open(out / "slurm" / f"joblog.{task}.tsv") as f:
                rows = list(csv.DictReader(f, delimiter="\t"))
            self.assertTrue(all(r["Exitval"] == "0" for r in rows))
            slices.append([r["Command"].split()[-1] for r in rows])
        self.assertEqual(sorted(slices[0]), ids[0:3])
        self.assertEqual(sorted(slices[1]), ids[3:6])
        self.assertEqual(sorted(slices[2]), ids[6:8])
        # the summary job ran after the array
        with open(out / "summary.csv") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([r["run_id"] for r in rows], ids)
        self.assertTrue(all(r["outcome"] == "completed" and r["exit_code"] == "0" for r in rows))
        self.assertTrue((out / "report.md").exists())

        # a log flown by Slurm is the log the same run writes locally, byte for byte
        local = pathlib.Path(self.tmp.name) / "local.h5"
        fields = manifest[5]
        sets = [a for assignment in fields[2:] for a in ("--set", assignment)]
        flown = subprocess.run([b747sim(), fields[1], "-o", str(local), "--quiet", *sets], timeout=60)
        self.assertEqual(flown.returncode, 0)
        self.assertEqual(local.read_bytes(), (out / "logs" / f"{ids[5]}.h5").read_bytes())


if __name__ == "__main__":
    unittest.main()
