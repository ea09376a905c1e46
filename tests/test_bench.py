"""Benchmark plumbing: memory accounting against the issue-6 target, the core-swap hook."""
import json
import os
import subprocess
import sys

import pytest

from pcbench import _core
from pcbench.bench import bench_one
from pcbench.runner import resolve

from conftest import STILL_TANK


def _solver(method="sph", **params):
    c, m, v = resolve("dambreak", method, **params)
    g = c.build(v)
    s = m.build_solver(v, g)
    s.advance(1e9, 2)
    return s


def test_sph_verlet_heap_bytes_per_particle_at_most_300():
    # the DualSPHysics-like configuration (Verlet, Wendland, delta-SPH, DBC)
    s = _solver(delta=0.1, dp=0.00375 / 2)
    per_particle = s.heap_bytes() / s.num_particles
    assert s.store_bytes() < s.heap_bytes()
    assert per_particle <= 300.0, f"{per_particle:.0f} B/particle"


def test_unused_arrays_not_allocated_without_xsph_moving_walls_or_predictor():
    plain = _solver()
    pc_xsph = _solver(integrator="predictor_corrector", xsph_eps=0.5)
    # XSPH velocities (16 B) and start-of-step positions (16 B) exist only when used
    extra = (pc_xsph.store_bytes() - plain.store_bytes()) / plain.num_particles
    assert extra == pytest.approx(32.0, abs=1.0)


def test_bench_row_counts_the_case_particles_and_steps_and_the_solver_heap():
    row = bench_one("dambreak", "sph", threads=1, steps=3, warmup=1, repeats=1)
    c, _, v = resolve("dambreak", "sph")
    g = c.build(v)
    assert row["particles"] == g.x.size and row["fluid_particles"] == int((g.kind == 0).sum()) == 3200
    assert row["steps"] == 3 and row["threads"] == 1 and row["method"] == "sph" and row["wall"] == "dbc"
    same = _solver()
    assert row["heap_bytes_per_particle"] == pytest.approx(same.heap_bytes() / same.num_particles, rel=0.05)
    assert row["store_bytes_per_particle"] == pytest.approx(same.store_bytes() / same.num_particles, rel=1e-9)
    assert sum(row["phase_share"].values()) == pytest.approx(1.0, rel=1e-9)
    assert row["dt_mean"] > 0 and row["projected_wall_s_to_t_end"] == pytest.approx(
        v["t_end"] / row["dt_mean"] * row["ns_per_particle_step"] * 1e-9 * row["particles"], rel=1e-6)


def test_pcbench_core_hook_rejects_a_missing_file_with_its_name(tmp_path):
    env = dict(os.environ, PCBENCH_CORE=str(tmp_path / "nope.so"))
    r = subprocess.run([sys.executable, "-c", "import pcbench"], env=env, capture_output=True, text=True)
    assert r.returncode != 0
    assert "nope.so" in r.stderr


def test_pcbench_core_hook_loads_the_named_build():
    env = dict(os.environ, PCBENCH_CORE=_core.__file__)
    r = subprocess.run([sys.executable, "-c", "from pcbench import _core; print(_core.__file__)"],
                       env=env, capture_output=True, text=True, check=True)
    assert r.stdout.strip() == _core.__file__


def test_run_bench_interleaves_repeats_and_reports_median_min_and_efficiency(tmp_path):
    from pcbench.bench import run_bench

    rows = run_bench(sizes=(1,), threads=(1, 2), steps=3, warmup=1, repeats=3,
                     json_path=str(tmp_path / "b.json"), echo=lambda *a: None)
    assert [r["threads"] for r in rows] == [1, 2]
    for r in rows:
        assert r["repeats"] == 3 and len(r["ns_samples"]) == 3
        assert r["ns_per_particle_step"] == sorted(r["ns_samples"])[1]          # the median sample
        assert r["ns_per_particle_step_min"] == min(r["ns_samples"])
    one, two = rows
    assert two["parallel_efficiency"] == pytest.approx(one["ns_per_particle_step"] / (2 * two["ns_per_particle_step"]))
    assert two["parallel_efficiency_min"] == pytest.approx(
        one["ns_per_particle_step_min"] / (2 * two["ns_per_particle_step_min"]))
    written = json.loads((tmp_path / "b.json").read_text())
    assert [r["ns_samples"] for r in written] == [r["ns_samples"] for r in rows]


def test_compare_core_with_a_setting_a_method_rejects_is_a_parameter_error_before_any_run():
    from pcbench.bench import compare_cores
    from pcbench.params import ParameterError

    started = []
    with pytest.raises(ParameterError, match="'wall'"):
        compare_cores([_core.__file__], sizes=(1,), threads=(1,), steps=1, warmup=0, repeats=1,
                      methods=["sph", "mps"], extra={"wall": "adami"}, echo=started.append)
    assert started == []


def test_compare_core_times_the_case_and_variants_it_is_given():
    """--compare-core with --case and --variant: the rows are the case's (its particle count, not
    the dam break's), one per variant, each timed on both builds."""
    from pcbench.bench import compare_cores, run_bench

    rows = compare_cores([_core.__file__], sizes=(1,), threads=(1,), steps=2, warmup=0, repeats=1,
                         methods=["sph"], case="hydrostatic", variants=["a:", "b:alpha=0.05"],
                         extra={**STILL_TANK, "dp": 0.05}, echo=lambda *a: None)
    own = run_bench(sizes=(1,), threads=(1,), steps=2, warmup=0, repeats=1, methods=["sph"],
                    case="hydrostatic", extra={**STILL_TANK, "dp": 0.05}, echo=lambda *a: None)
    assert sorted(r["variant"] for r in rows) == ["a", "b"]
    for r in rows:
        assert r["particles"] == own[0]["particles"]
        assert set(r["ns_per_particle_step"]) == {"installed", _core.__file__}
