"""The workflows on a real SLURM cluster: a one-node cluster (munge, MariaDB + slurmdbd for
accounting, slurmctld and slurmd, this host as controller and compute node) is started by the
test, three studies of the quick workflow (every rule family's machinery is the same: one
`pcbench run` per job, the report reading each run's folder) run through `--profile
workflows/profiles/slurm`, and everything is stopped and removed afterwards. Their report must
match the local quick run's on those studies, threshold by threshold.

Needs root and Debian's slurm-wlm 22.05 packages (`.ci/run` installs them). Without them the
tests skip with the reason; under CI (CI set) they fail instead, since there they must run.
"""
from __future__ import annotations

import ctypes
import html as _html
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import tempfile
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEFILE = ROOT / "workflows" / "Snakefile"
QUICK = ROOT / "workflows" / "config" / "quick.yaml"
# the studies the cluster runs: 10 jobs of five rule families, the report's and the efficiency
# benchmark's included (that one runs in every configuration) (the whole
# quick workflow took 257 s through this one-node cluster against 114 s locally, five of its
# studies 128 s: each job costs an sbatch, a job step and a snakemake start)
SLURM_STUDIES = ("hydrostatic", "collision_sensitivity", "stability")
PROFILE = ROOT / "workflows" / "profiles" / "slurm"
IN_CI = os.environ.get("CI", "").lower() not in ("", "0", "false", "no")

ACCOUNT = "pcbench-ci"
PARTITION = "ci"
CLUSTER = "pcbench"
# Debian 12 packages: slurm-wlm 22.05 daemons and clients, munge, and MariaDB for slurmdbd (sacct
# needs slurmdbd: with accounting_storage/none it answers "Slurm accounting storage is disabled").
PACKAGES = ["slurmctld", "slurmd", "slurmdbd", "slurm-client", "munge", "mariadb-server"]
BINARIES = ["munged", "munge", "slurmctld", "slurmd", "slurmdbd", "sbatch", "srun", "sacct", "sacctmgr",
            "squeue", "scancel", "sinfo", "mariadbd", "mariadb-install-db", "mariadb"]
SBIN_PATH = os.pathsep.join([os.environ.get("PATH", ""), "/usr/local/sbin", "/usr/sbin", "/sbin"])

pytestmark = [
    pytest.mark.cluster,
    pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake not installed"),
]


def _which(name):
    return shutil.which(name, path=SBIN_PATH)


def _missing():
    return [b for b in BINARIES if _which(b) is None]


def _unavailable_reason():
    """Why a SLURM cluster cannot be started here, or None. Under CI a missing package is
    installed first (apt-get), as .ci/run does before pytest."""
    if not hasattr(os, "geteuid") or os.geteuid() != 0:
        return "needs root: the test starts munged, slurmdbd, slurmctld and slurmd"
    missing = _missing()
    if missing and IN_CI and _which("apt-get"):
        env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
        policy = Path("/usr/sbin/policy-rc.d")   # keeps the packages' own services from starting
        made = not policy.exists()
        if made:
            policy.write_text("#!/bin/sh\nexit 101\n")
            policy.chmod(0o755)
        try:
            subprocess.run(["apt-get", "update", "-qq"], env=env, capture_output=True, timeout=300)
            subprocess.run(["apt-get", "install", "-y", "-qq", "--no-install-recommends", *PACKAGES],
                           env=env, capture_output=True, timeout=600)
        finally:
            if made:
                policy.unlink()
        missing = _missing()
    if missing:
        return (f"SLURM not installed (missing {', '.join(missing)}); as root: apt-get install "
                f"{' '.join(PACKAGES)}")
    return None


def _skip_or_fail(reason):
    if IN_CI:
        pytest.fail(f"CI must run the cluster tests: {reason}", pytrace=False)
    pytest.skip(reason)


def _free_ports(n):
    socks = []
    try:
        for _ in range(n):
            s = socket.socket()
            s.bind(("127.0.0.1", 0))
            socks.append(s)
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


def _die_with_parent():
    """Child processes get SIGTERM should pytest itself die without its teardown."""
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def _tail(path, n=40):
    try:
        return "\n".join(Path(path).read_text(errors="replace").splitlines()[-n:])
    except OSError:
        return f"({path} not written)"


def _wait(what, ok, timeout, logs=()):
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if ok():
            return
        time.sleep(0.2)
    raise RuntimeError(f"{what} not ready after {timeout} s\n" +
                       "\n".join(f"--- {p}\n{_tail(p)}" for p in logs))


class OneNodeCluster:
    """munged, mariadbd, slurmdbd, slurmctld and slurmd in a private folder with private ports
    and sockets, so that nothing of the machine's own configuration is read or changed, and two
    of them (two engineers' test runs) do not meet. Every daemon runs in the foreground as our
    child: stop() ends exactly these processes (and the jobs' processes they started)."""

    def __init__(self):
        # munged wants its socket folder accessible to all; a short path keeps the unix sockets
        # under the 108-character limit.
        self.dir = Path(tempfile.mkdtemp(prefix="pcbench-slurm-", dir="/tmp"))
        self.dir.chmod(0o755)
        self.node = socket.gethostname().split(".")[0]
        self.cpus = max(2, os.cpu_count() or 1)   # the quick workflow's runs take 2 threads
        mem_total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // 2**20
        self.memory_mb = max(4000, int(mem_total * 0.9))
        self.procs: list[tuple[str, subprocess.Popen]] = []
        # The jobstep plugin starts each job's command with `srun` and drops SLURM_CONF (it keeps
        # only the allocation's SLURM_JOB_ID and the like) from srun's environment, so srun would
        # look for /etc/slurm/slurm.conf, which a real cluster has and this private one must not
        # touch: a shim first on PATH hands srun our configuration.
        shim = self.dir / "bin"
        shim.mkdir(mode=0o755)
        (shim / "srun").write_text(f'#!/bin/sh\nSLURM_CONF={self.dir / "slurm.conf"} exec {_which("srun")} "$@"\n')
        (shim / "srun").chmod(0o755)
        self.env = {**os.environ, "PATH": os.pathsep.join([str(shim), SBIN_PATH]),
                    "SLURM_CONF": str(self.dir / "slurm.conf")}
        for k in [k for k in self.env if k.startswith(("SLURM_", "SBATCH_", "SALLOC_", "SRUN_"))]:
            if k != "SLURM_CONF":
                del self.env[k]
        self.started_at = time.strftime("%Y-%m-%dT%H:%M:%S", time.localtime(time.time() - 60))

    # -- commands ----------------------------------------------------------------------------
    def run(self, *cmd, check=True, timeout=60, **kw):
        r = subprocess.run(list(cmd), env=self.env, capture_output=True, text=True, timeout=timeout, **kw)
        if check and r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stdout}\n{r.stderr}")
        return r

    def _daemon(self, name, *cmd):
        log = open(self.dir / "log" / f"{name}.out", "w")
        p = subprocess.Popen(list(cmd), env=self.env, stdout=log, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL, cwd=self.dir, start_new_session=True,
                             preexec_fn=_die_with_parent)
        log.close()
        self.procs.append((name, p))
        time.sleep(0.1)
        if p.poll() is not None:
            raise RuntimeError(f"{name} exited at once ({p.returncode}):\n{_tail(self.dir / 'log' / f'{name}.out')}")
        return p

    # -- start -------------------------------------------------------------------------------
    def start(self):
        d = self.dir
        for sub in ("log", "munge", "key", "db", "state", "spool"):
            (d / sub).mkdir()
            (d / sub).chmod(0o755)   # whatever the umask: munged refuses writable folders
        (d / "key").chmod(0o700)
        db_port, dbd_port, ctld_port, slurmd_port = _free_ports(4)
        sock = d / "munge" / "munge.socket"

        # munge: a fresh key, a private socket
        key = d / "key" / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        self._daemon("munged", _which("munged"), "--foreground", f"--key-file={key}", f"--socket={sock}",
                     f"--pid-file={d / 'munge' / 'munged.pid'}", f"--log-file={d / 'log' / 'munged.log'}",
                     f"--seed-file={d / 'munge' / 'munged.seed'}")
        _wait("munged", sock.exists, 20, [d / "log" / "munged.log"])

        # MariaDB for slurmdbd: private data folder, socket and port, no binary log
        self.run(_which("mariadb-install-db"), "--no-defaults", f"--datadir={d / 'db'}", "--user=root",
                 "--auth-root-authentication-method=socket", "--skip-test-db", timeout=120)
        dbsock = d / "mysqld.sock"
        self._daemon("mariadbd", _which("mariadbd"), "--no-defaults", f"--datadir={d / 'db'}", "--user=root",
                     f"--socket={dbsock}", f"--port={db_port}", "--bind-address=127.0.0.1",
                     f"--pid-file={d / 'mysqld.pid'}", f"--log-error={d / 'log' / 'mysqld.log'}",
                     "--innodb-buffer-pool-size=64M", "--innodb-lock-wait-timeout=900", "--skip-log-bin")
        _wait("mariadbd", dbsock.exists, 60, [d / "log" / "mysqld.log"])
        self.run(_which("mariadb"), "--no-defaults", "-S", str(dbsock), "-u", "root", "-e",
                 "CREATE USER 'slurm'@'127.0.0.1' IDENTIFIED BY 'pcbench';"
                 "CREATE USER 'slurm'@'localhost' IDENTIFIED BY 'pcbench';"
                 "GRANT ALL ON slurm_acct_db.* TO 'slurm'@'127.0.0.1';"
                 "GRANT ALL ON slurm_acct_db.* TO 'slurm'@'localhost';")

        # slurmdbd.conf beside slurm.conf (slurmdbd finds it through SLURM_CONF's folder)
        dbd_conf = d / "slurmdbd.conf"
        dbd_conf.write_text("\n".join([
            "AuthType=auth/munge", f"AuthInfo=socket={sock}",
            "DbdHost=localhost", "DbdAddr=127.0.0.1", f"DbdPort={dbd_port}", "SlurmUser=root",
            f"PidFile={d / 'slurmdbd.pid'}", f"LogFile={d / 'log' / 'slurmdbd.log'}",
            "StorageType=accounting_storage/mysql", "StorageHost=127.0.0.1", f"StoragePort={db_port}",
            "StorageUser=slurm", "StoragePass=pcbench", "StorageLoc=slurm_acct_db", ""]))
        dbd_conf.chmod(0o600)
        (d / "slurm.conf").write_text("\n".join([
            f"ClusterName={CLUSTER}",
            f"SlurmctldHost={self.node}(127.0.0.1)",
            f"SlurmctldPort={ctld_port}", f"SlurmdPort={slurmd_port}",
            "AuthType=auth/munge", "CredType=cred/munge", f"AuthInfo=socket={sock}",
            "SlurmUser=root", "SlurmdUser=root",
            f"StateSaveLocation={d / 'state'}", f"SlurmdSpoolDir={d / 'spool'}",
            f"SlurmctldPidFile={d / 'slurmctld.pid'}", f"SlurmdPidFile={d / 'slurmd.pid'}",
            f"SlurmctldLogFile={d / 'log' / 'slurmctld.log'}", f"SlurmdLogFile={d / 'log' / 'slurmd.log'}",
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none", "MpiDefault=none",
            "SchedulerType=sched/backfill", "SelectType=select/cons_tres",
            "SelectTypeParameters=CR_CPU_Memory", "SlurmdParameters=config_overrides",
            "ReturnToService=2", "KillWait=5", "InactiveLimit=0", "MinJobAge=300",
            "JobAcctGatherType=jobacct_gather/linux", "JobAcctGatherFrequency=task=1",
            "AccountingStorageType=accounting_storage/slurmdbd", "AccountingStorageHost=127.0.0.1",
            f"AccountingStoragePort={dbd_port}",
            # the munge socket for slurmdbd connections (AuthInfo covers the others only)
            f"AccountingStoragePass={sock}",
            "AccountingStorageEnforce=associations,limits", "AccountingStoreFlags=job_comment",
            f"NodeName={self.node} NodeAddr=127.0.0.1 CPUs={self.cpus} RealMemory={self.memory_mb} State=UNKNOWN",
            f"PartitionName={PARTITION} Nodes={self.node} Default=NO MaxTime=INFINITE State=UP",
            ""]))

        self._daemon("slurmdbd", _which("slurmdbd"), "-D")
        _wait("slurmdbd", lambda: self.run("sacctmgr", "-n", "list", "cluster", check=False,
                                           timeout=20).returncode == 0, 60,
              [d / "log" / "slurmdbd.log", d / "log" / "slurmdbd.out"])
        self.run("sacctmgr", "-i", "add", "cluster", CLUSTER)
        self.run("sacctmgr", "-i", "add", "account", ACCOUNT, f"Cluster={CLUSTER}",
                 "Description=pcbench CI", "Organization=pcbench")
        self.run("sacctmgr", "-i", "add", "user", "root", f"Account={ACCOUNT}", f"Cluster={CLUSTER}")

        self._daemon("slurmctld", _which("slurmctld"), "-D")
        self._daemon("slurmd", _which("slurmd"), "-D", "-N", self.node)
        _wait("the compute node", lambda: self.run("sinfo", "-h", "-p", PARTITION, "-o", "%T", check=False,
                                                   timeout=20).stdout.strip() == "idle", 60,
              [d / "log" / "slurmctld.log", d / "log" / "slurmd.log"])

    # -- stop --------------------------------------------------------------------------------
    def _ours(self):
        """PIDs of processes started under this cluster: its daemons, slurmstepd and the jobs
        (they all carry our SLURM_CONF in their environment)."""
        tag = f"SLURM_CONF={self.env['SLURM_CONF']}".encode()
        pids = []
        for p in Path("/proc").iterdir():
            if not p.name.isdigit() or int(p.name) == os.getpid():
                continue
            try:
                if tag in (p / "environ").read_bytes().split(b"\0"):
                    pids.append(int(p.name))
            except OSError:
                pass
        return pids

    def stop(self):
        if any(n == "slurmctld" and p.poll() is None for n, p in self.procs):
            self.run("scancel", "--full", f"--partition={PARTITION}", check=False, timeout=20)
            try:
                _wait("the queue to drain", lambda: not self.run("squeue", "-h", check=False, timeout=20)
                      .stdout.strip(), 30)
            except RuntimeError:
                pass
        for name, p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait(timeout=10)
        for pid in self._ours():   # a job step that outlived slurmd
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        shutil.rmtree(self.dir, ignore_errors=True)

    def left_running(self):
        return [(n, p.pid) for n, p in self.procs if p.poll() is None] + [("job", pid) for pid in self._ours()]

    # -- accounting --------------------------------------------------------------------------
    def sacct(self, fields="JobIDRaw,JobName,Comment%200,State,ExitCode,Account,Partition,NodeList,Elapsed"):
        r = self.run("sacct", "-X", "--parsable2", "--noheader", f"--starttime={self.started_at}",
                     f"--format={fields}")
        keys = [f.split("%")[0] for f in fields.split(",")]
        return [dict(zip(keys, line.split("|"))) for line in r.stdout.splitlines() if line.strip()]


@pytest.fixture(scope="module")
def cluster():
    reason = _unavailable_reason()
    if reason:
        _skip_or_fail(reason)
    c = OneNodeCluster()
    try:
        c.start()
        yield c
    finally:
        c.stop()
        left = c.left_running()
        assert not left, f"still running after the cluster was stopped: {left}"


def snakemake(cluster, *args, cwd, timeout=1500):
    """snakemake through the SLURM profile with the account and partition of the test cluster,
    as the README says (--default-resources replaces the profile's block, so the line repeats
    the profile's fallback runtime and mem_mb)."""
    fallback = yaml.safe_load((PROFILE / "config.yaml").read_text())["default-resources"]
    cmd = ["snakemake", "-s", str(SNAKEFILE), "--profile", str(PROFILE),
           "--default-resources", f"slurm_account={ACCOUNT}", f"slurm_partition={PARTITION}",
           *[f"{k}={v}" for k, v in fallback.items()],
           # this cluster answers at once: first status check after 2 s (the plugin's 40 s
           # default suits a real one)
           "--slurm-init-seconds-before-status-checks", "2", *args]
    t0 = time.monotonic()
    r = subprocess.run(cmd, cwd=cwd, env=cluster.env, capture_output=True, text=True, timeout=timeout)
    r.seconds = time.monotonic() - t0
    return r


def job_stats(output):
    """{rule: count} from snakemake's 'Job stats' table."""
    m = re.search(r"Job stats:\n.*?\n-+\s+-+\n(.*?)\ntotal\s+\d+", output, re.S)
    assert m, "no job stats in snakemake's output"
    return {rule: int(n) for rule, n in re.findall(r"^(\w+)\s+(\d+)$", m.group(1), re.M)}


def verdicts(index: Path, studies=None):
    """{study title: [(threshold, measured, verdict)]} from a report's threshold tables; only the
    sections of `studies` (their ids are the configuration's study keys) when given."""
    text = index.read_text()
    out = {}
    for key, title, body in re.findall(r'<section id="([^"]+)">\s*<h2>(.*?)</h2>(.*?)</section>', text, re.S):
        if studies is not None and key not in studies:
            continue
        rows = re.findall(r'<tr class="threshold"><td>(.*?)</td><td class="measured">([^<]*)</td>'
                          r'.*?<td class="(pass|fail)">', body, re.S)
        out[_html.unescape(title)] = [(_html.unescape(n), m, v) for n, m, v in rows]
    return out


def run_rows(index: Path):
    """(run folder, host, SLURM job) for every row of the report's run tables."""
    text = index.read_text()
    return re.findall(r'<tr><td>([^<]*)</td>(?:(?!</tr>).)*?<td class="host">([^<]*)</td>'
                      r'<td class="slurm-job">([^<]*)</td></tr>', text, re.S)


# Thresholds on wall time (cost per particle-step, MPS against SPH wall seconds) follow the
# machine's load, not the computation: for them the names are compared, not the measured values
# or verdicts (a shared test machine cannot promise the same load to both runs).
TIMING = re.compile(r"ns/particle/step|wall seconds")


def subset_config(folder: Path) -> Path:
    """The quick configuration with only SLURM_STUDIES, written into `folder`."""
    cfg = yaml.safe_load(QUICK.read_text())
    missing = [k for k in SLURM_STUDIES if k not in cfg["studies"]]
    assert not missing, f"quick.yaml has no {missing}"
    cfg["studies"] = {k: v for k, v in cfg["studies"].items() if k in SLURM_STUDIES}
    path = folder / "quick-slurm.yaml"
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def slurm_quick(cluster, tmp_path_factory):
    wd = tmp_path_factory.mktemp("wf-slurm")
    r = snakemake(cluster, "--configfile", str(subset_config(wd)), cwd=wd)
    print(f"\n{len(SLURM_STUDIES)} quick studies through SLURM: {r.seconds:.0f} s")
    assert r.returncode == 0, r.stdout[-4000:] + r.stderr[-6000:]
    return wd, r


def run_local_quick(tmp_path_factory):
    """The cluster's studies run locally (when the session has no local quick run of its own)."""
    wd = tmp_path_factory.mktemp("wf-local")
    t0 = time.monotonic()
    r = subprocess.run(["snakemake", "-s", str(SNAKEFILE), "--cores", "2", "--configfile", str(subset_config(wd))],
                       cwd=wd, capture_output=True, text=True, timeout=1500)
    print(f"\nquick studies locally: {time.monotonic() - t0:.0f} s")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return wd


def local_quick_runs_later(session):
    """Whether this session also runs test_workflow.py's tests on its local quick run (its
    quick_report fixture, in a basetemp folder wf0, wf1, ...): they come after this file."""
    return any(Path(str(item.fspath)).name == "test_workflow.py" and "quick_report" in getattr(item, "fixturenames", ())
               for item in session.items)


@pytest.fixture(scope="session")
def at_session_end():
    """Checks to make once every other test has run."""
    checks = []
    yield checks
    for check in checks:
        check()


def test_quick_workflow_through_slurm_one_completed_job_per_run(cluster, slurm_quick):
    wd, r = slurm_quick
    stats = job_stats(r.stdout + r.stderr)
    stats.pop("all")   # a target without a command: snakemake's own, not a job
    jobs = cluster.sacct()
    print("\n" + "\n".join("|".join(j.values()) for j in jobs))
    assert len(jobs) == sum(stats.values()), (stats, jobs)
    for rule, n in stats.items():
        mine = [j for j in jobs if j["Comment"] == f"rule_{rule}" or j["Comment"].startswith(f"rule_{rule}_wildcards_")]
        assert len(mine) == n, (rule, n, mine)
        for j in mine:
            assert (j["State"], j["ExitCode"]) == ("COMPLETED", "0:0"), j
            assert (j["Account"], j["Partition"], j["NodeList"]) == (ACCOUNT, PARTITION, cluster.node), j


def test_slurm_report_records_host_and_job_of_every_run(cluster, slurm_quick):
    wd, _ = slurm_quick
    jobs = {j["JobIDRaw"]: j for j in cluster.sacct()}
    rows = run_rows(wd / "results-quick" / "report" / "index.html")
    assert len(rows) >= 5, rows
    for run, host, job in rows:
        assert host == cluster.node, (run, host)
        assert job in jobs, (run, job)
        study = (wd / run).resolve().relative_to((wd / "results-quick").resolve()).parts[0]
        assert jobs[job]["Comment"].startswith(f"rule_{study}"), (run, jobs[job])


def compare_with_local(slurm_index: Path, local_wd: Path):
    """Each of SLURM_STUDIES in the SLURM report against the same study in the local report (which
    may hold more: test_workflow.py's local run is the whole quick workflow). The efficiency
    section, which every report has (the cost of its runs), is left out: it is all wall time."""
    slurm = verdicts(slurm_index, SLURM_STUDIES)
    local = verdicts(local_wd / "results-quick" / "report" / "index.html", SLURM_STUDIES)
    assert len(slurm) == len(SLURM_STUDIES), f"the SLURM report's studies: {list(slurm)}"
    assert list(local) == list(slurm), f"studies: SLURM {list(slurm)}, local {list(local)}"
    for study in slurm:
        assert [n for n, _, _ in slurm[study]] == [n for n, _, _ in local[study]], study
        same = [(n, m, v) for n, m, v in local[study] if not TIMING.search(n)]
        assert [(n, m, v) for n, m, v in slurm[study] if not TIMING.search(n)] == same, \
            f"{study}: the SLURM run's verdicts differ from the local run's ({local_wd})"
    rows = run_rows(local_wd / "results-quick" / "report" / "index.html")
    assert rows and all(job == "" for _, _, job in rows), "a local run reported as a SLURM job"


def test_slurm_report_same_studies_and_verdicts_as_local_run(slurm_quick, request, tmp_path_factory,
                                                             at_session_end):
    """Each study's thresholds, measured values and verdicts as in the local quick run. Where the
    session runs test_workflow.py's local quick run anyway, the comparison waits for it (at the
    end of the session: a difference then shows as an error at teardown of the session's last
    test) rather than run the quick workflow locally a second time."""
    wd, _ = slurm_quick
    index = wd / "results-quick" / "report" / "index.html"

    def compare_at_end():
        done = sorted(tmp_path_factory.getbasetemp().glob("wf[0-9]*/results-quick/report/index.html"))
        compare_with_local(index, done[-1].parents[2] if done else run_local_quick(tmp_path_factory))

    if local_quick_runs_later(request.session):
        at_session_end.append(compare_at_end)
        print("\ncompared with test_workflow.py's local quick run at the end of the session")
    else:
        compare_with_local(index, run_local_quick(tmp_path_factory))


def test_second_invocation_submits_nothing(cluster, slurm_quick):
    wd, _ = slurm_quick
    before = len(cluster.sacct())
    r = snakemake(cluster, "--configfile", str(wd / "quick-slurm.yaml"), cwd=wd)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "Nothing to be done" in r.stdout + r.stderr
    assert len(cluster.sacct()) == before


FAILING = """results: results-fail
threads: 2
studies:
  dambreak_kinematics:
    set: {dp: 0.02, t_end: 0.2, vtk: false, snapshot_dt: 0.1}
    snapshot_times: [0.1]
    variants:
      stable: {method: sph, set: {alpha: 0.1}}
      unstable: {method: sph, set: {alpha: 0.1, max_density_deviation: 0.0001}}
"""


def test_unstable_run_fails_its_job_with_its_message_and_the_rest_completes(cluster, tmp_path):
    (tmp_path / "failing.yaml").write_text(FAILING)
    runs = tmp_path / "results-fail" / "dambreak_kinematics"
    before = {j["JobIDRaw"] for j in cluster.sacct()}
    targets = [str((runs / v / "manifest.json").relative_to(tmp_path)) for v in ("unstable", "stable")]
    r = snakemake(cluster, *targets, "--configfile", str(tmp_path / "failing.yaml"), cwd=tmp_path, timeout=600)
    out = r.stdout + r.stderr
    assert r.returncode != 0, out[-3000:]
    # snakemake names the failed rule and SLURM job, and shows the run's own message (its log)
    assert re.search(r"Error in rule dambreak_kinematics_run:(?:(?!Error in rule).)*?"
                     r"output: results-fail/dambreak_kinematics/unstable/manifest.json", out, re.S), out[-3000:]
    assert "SLURM-job" in out and "FAILED" in out, out[-3000:]
    assert re.search(r"unstable at t = \S+ s \(step \d+\): density error .* beyond \S*0\.0001", out), out[-3000:]
    # --keep-going: the stable run still completed
    assert json.loads((runs / "stable" / "manifest.json").read_text())["status"] == "completed"
    assert not (runs / "unstable" / "manifest.json").exists() or \
        json.loads((runs / "unstable" / "manifest.json").read_text())["status"] == "unstable"
    new = {j["Comment"]: j for j in cluster.sacct() if j["JobIDRaw"] not in before}
    # the job's exit code is the job step's snakemake's (1), which wraps pcbench's 3
    assert new["rule_dambreak_kinematics_run_wildcards_unstable"]["State"] == "FAILED"
    assert new["rule_dambreak_kinematics_run_wildcards_unstable"]["ExitCode"] != "0:0"
    assert new["rule_dambreak_kinematics_run_wildcards_stable"]["State"] == "COMPLETED"
    assert len(new) == 2, new
    print("\n" + out[out.index("Error in rule"):][:2500])
