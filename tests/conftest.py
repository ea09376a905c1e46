"""The suite's shared set-ups: one run factory, the coarse still tank and the Buchner run-up.

`run_case` is the one way the tests start a run: no VTU output, two threads unless a test asks
otherwise (under pytest-xdist every run gets the worker's share of the cores, one thread on a
two-core machine with two workers), and a snapshot at t = 0 and at t_end only unless the test
reads more. SPH's particles do not depend on the thread count (measured: every timeseries
column of a dam break, Buchner run-up, sloshing tank and standing wave identical on one and two
threads but the energy budget and the collision impulse, which are sums in thread order and
differ by 1e-12 J/m and 1e-14 N s/m). The standard MPS's pressure solve sums in thread order: its runs on two threads differ
from those on one by round-off (and chaotic flows then diverge), but two runs on two threads are
identical (measured on a dam break: every column but the collision impulse, 2e-15 N s/m). The
suite's measured MPS values read the same on one and two threads. `require_ok` stops a test
whose run did not complete with `pytest.fail`, not an AssertionError, so that a strict xfail
(which names `raises=AssertionError`) cannot count a crashed or unstable run as its expected miss.
"""
from __future__ import annotations

import itertools
import os
import shutil
import subprocess
from pathlib import Path

# Under pytest-xdist (pyproject's addopts: one worker per core) each worker's runs share the cores
# among the workers: OMP_THREAD_LIMIT caps every run's threads, those of the subprocesses too
# (pcbench, snakemake jobs), before the compiled core (and its OpenMP runtime) is first loaded.
if os.environ.get("PYTEST_XDIST_WORKER_COUNT"):
    os.environ.setdefault("OMP_THREAD_LIMIT", str(max(1, (os.cpu_count() or 1)
                                                       // int(os.environ["PYTEST_XDIST_WORKER_COUNT"]))))

import numpy as np
import pytest

import pcbench

ROOT = Path(__file__).resolve().parents[1]

RHO, G = 1000.0, 9.81

# the coarse still tank: 0.5 m wide, water 0.25 m deep (10 rows at dp 0.025)
STILL_TANK = {"tank_length": 0.5, "depth": 0.25, "tank_height": 0.3}

# Buchner 2002 run-up (case buchner: column 1.2 x 0.6 m in a 3.22 m tank) to tstar = t sqrt(g/H) = 5.2
BUCHNER_H = 0.6
BUCHNER_T_END = 5.2 / np.sqrt(G / BUCHNER_H)
# SPH: share of the fluid that may be removed as out of the density bounds (a jet's tip)
BUCHNER_PARTS_OUT_MAX = 0.005


def lattice(n: int, dp: float):
    """Cell centres of an n x n square lattice of spacing dp (operator checks)."""
    ix, iy = np.meshgrid(np.arange(n), np.arange(n), indexing="xy")
    return (ix.ravel() + 0.5) * dp, (iy.ravel() + 0.5) * dp


def interior(x, y, n, dp, re):
    """The lattice particles whose support of radius re lies wholly inside the lattice."""
    lo, hi = re + 0.5 * dp, n * dp - re - 0.5 * dp
    return (x > lo) & (x < hi) & (y > lo) & (y < hi)


def run_case(case: str, out, method: str = "sph", *, threads: int | None = None, vtk: bool = False,
             snapshot_dt: float | None = None, **params) -> pcbench.RunResult:
    """pcbench.run with the suite's defaults (see the module docstring)."""
    if threads is None:
        threads = 2
    if snapshot_dt is None and "t_end" in params:
        snapshot_dt = params["t_end"]
    if snapshot_dt is not None:
        params["snapshot_dt"] = snapshot_dt
    return pcbench.run(case, method=method, out=out, threads=threads, vtk=vtk, **params)


def require_ok(r: pcbench.RunResult) -> pcbench.RunResult:
    """The run completed; otherwise the test fails (never an expected xfail) with the run's message."""
    m = r.manifest
    if not r.ok:
        pytest.fail(f"{m['case']}/{m['method']} run did not complete: {m['status']}: {m['message']}",
                    pytrace=False)
    return r


def run_once_per_key(tmp_path_factory, make):
    """get(key): make(folder, key) run once per key into a fresh folder and checked with
    require_ok, then shared by the tests of a module (its fixture returns this)."""
    cache = {}

    def get(key):
        if key not in cache:
            cache[key] = require_ok(make(tmp_path_factory.mktemp(str(key)), key))
        return cache[key]

    return get


def still_tank_wall_error(out, **params) -> dict:
    """The hydrostatic case's 1 x 0.5 m still tank at dp 0.02 for 3 s with Adami walls and `params`:
    its error metrics (wall_pressure_error, kinetic_energy)."""
    from pcbench.cases import get_case
    r = require_ok(run_case("hydrostatic", out, dp=0.02, t_end=3.0, wall="adami", **params))
    return get_case("hydrostatic").error_metrics(r.manifest["parameters"], r.timeseries, r.manifest)


@pytest.fixture
def run(tmp_path):
    """run(case, method="sph", **params): run_case into a fresh folder under the test's tmp_path."""
    counter = itertools.count()

    def _run(case: str, method: str = "sph", **params) -> pcbench.RunResult:
        return run_case(case, tmp_path / f"{case}-{method}-{next(counter)}", method, **params)

    return _run


def run_buchner_sph(out, dp: float, wall: str, threads: int = 2) -> pcbench.RunResult:
    """SPH on Buchner to tstar 5.2 with the study's set-up: collision 0.8/0.2, delta-SPH 0.1,
    alpha 0.05 (2 threads: SPH's results do not depend on the thread count). Jet particles
    rarefied along the wall (density error below -0.5) are removed, up to BUCHNER_PARTS_OUT_MAX of
    the fluid: at dp 0.01 the Adami run removed 7 of 7200 and stopped at t = 0.82 s without it."""
    r = run_case("buchner", out, dp=dp, t_end=BUCHNER_T_END, wall=wall, collision_a=0.8, collision_b=0.2,
                 delta=0.1, alpha=0.05, max_density_deviation=0.5, parts_out_max=BUCHNER_PARTS_OUT_MAX,
                 threads=threads, snapshot_dt=1.0)
    m = r.manifest
    print(f"\nSPH-{wall} dp {dp:g}: {m['status']}, {m['particles_out']} of {m['particles']['fluid']} fluid "
          f"particles removed ({m['particles_out_by_density']} by density)")
    return require_ok(r)


def run_buchner_mps(out, dp: float, threads: int) -> pcbench.RunResult:
    """MPS (defaults) on Buchner to tstar 5.2."""
    return require_ok(run_case("buchner", out, "mps", dp=dp, t_end=BUCHNER_T_END, max_density_deviation=0.5,
                               threads=threads, snapshot_dt=1.0))


@pytest.fixture(scope="session")
def thesis_dambreak_sph(tmp_path_factory):
    """Dam break at the thesis resolution (3200 fluid particles) with the case's defaults, to
    T = t sqrt(2 g / L) = 3.4 (t = 0.3 s)."""
    return require_ok(run_case("dambreak", tmp_path_factory.mktemp("dambreak_sph"), t_end=0.3,
                               snapshot_dt=0.05))


def snakemake(*args, cwd) -> subprocess.CompletedProcess:
    """The project's workflow (workflows/Snakefile) with these arguments, run in `cwd`."""
    return subprocess.run(["snakemake", "-s", str(ROOT / "workflows" / "Snakefile"), *args], cwd=cwd,
                          capture_output=True, text=True, timeout=3000)


@pytest.fixture(scope="session")
def quick_workflow(tmp_path_factory) -> Path:
    """The workflow's quick configuration run once for the session (the workflow tests and the
    documentation's validation pages read it): the working folder, whose results are in
    results-quick/."""
    if shutil.which("snakemake") is None:
        pytest.skip("snakemake not installed")
    wd = tmp_path_factory.mktemp("wf")
    r = snakemake("--cores", "2", "--configfile", str(ROOT / "workflows" / "config" / "quick.yaml"), cwd=wd)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    return wd


def headless_chromium(url: str, profile) -> "subprocess.CompletedProcess | None":
    """Open `url` in headless Chromium and dump its DOM after the page's load events (stdout;
    console messages and failed loads on stderr); None where no Chromium is installed."""
    exe = next((shutil.which(n) for n in ("chromium", "chromium-browser", "google-chrome") if shutil.which(n)), None)
    if exe is None:
        return None
    return subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
                           f"--user-data-dir={profile}", "--enable-logging=stderr", "--v=0",
                           "--virtual-time-budget=5000", "--dump-dom", url],
                          capture_output=True, text=True, timeout=120)


def pytest_configure(config):
    """`pytest -s` (print the tests' measured numbers) runs in this one process: pytest-xdist's
    workers would swallow the output."""
    if config.getoption("capture") == "no" and config.pluginmanager.hasplugin("xdist"):
        config.option.numprocesses, config.option.dist = 0, "no"


def pytest_collection_modifyitems(config, items):
    """Under pytest-xdist's loadgroup scheduling, keep each test file on one worker (its module
    fixtures run once), and the files that read the quick workflow together (it runs once)."""
    quick = {item.path for item in items if "quick_workflow" in item.fixturenames}
    for item in items:
        item.add_marker(pytest.mark.xdist_group("quick_workflow" if item.path in quick else item.path.stem))
