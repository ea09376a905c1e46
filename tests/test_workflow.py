"""The snakemake workflow: lint, dry run of every study, the quick configuration end to end,
incremental rerun, and the report rendered in headless Chromium."""
import re
import shutil
from html import unescape
from pathlib import Path

import pytest
import yaml

from conftest import headless_chromium, snakemake

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "workflows" / "config" / "quick.yaml"
# every rule of every study file (a new study is one more rules file: nothing to list here)
STUDY_RULES = sorted({m for f in (ROOT / "workflows" / "rules").glob("*.smk")
                      for m in re.findall(r"^rule (\w+):", f.read_text(), re.M)})
# every study of the quick configuration must have its section (id = study key) in the report
QUICK_STUDIES = sorted(yaml.safe_load(QUICK.read_text())["studies"])

pytestmark = pytest.mark.skipif(shutil.which("snakemake") is None, reason="snakemake not installed")


def test_workflow_lint_is_clean(tmp_path):
    r = snakemake("--lint", cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "Congratulations" in r.stdout + r.stderr


@pytest.mark.parametrize("config", ["config.yaml", "quick.yaml"])
def test_dry_run_lists_every_study(tmp_path, config):
    r = snakemake("-n", "--cores", "2", "--configfile", str(ROOT / "workflows" / "config" / config), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    for rule in STUDY_RULES:
        assert re.search(rf"^{rule}\s+\d+", r.stdout, re.M), f"{rule} missing from the dry run"


def test_slurm_profile_sizes_every_rule():
    # a rule left to the fallback block gets its 30 min and no cpus_per_task: a long flume run
    # would be killed by the cluster, a 2-thread run given one core
    profile = yaml.safe_load((ROOT / "workflows" / "profiles" / "slurm" / "config.yaml").read_text())
    sized = profile["set-resources"]
    missing = [r for r in STUDY_RULES if r not in sized]
    assert not missing, f"rules without set-resources in the SLURM profile: {missing}"
    for rule, res in sized.items():
        assert rule in STUDY_RULES, f"set-resources names {rule}, which no rules file defines"
        assert res["runtime"] > 0 and res["mem_mb"] > 0 and "cpus_per_task" in res, rule


def test_bad_config_is_rejected_by_schema(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(QUICK.read_text().replace("dp: [0.015, 0.0075]", "dp: [-1]"))
    r = snakemake("-n", "--cores", "1", "--configfile", str(bad), cwd=tmp_path)
    assert r.returncode != 0
    msg = r.stdout + r.stderr
    assert "exclusiveMinimum" in msg and "['dp']" in msg, msg[-2000:]


@pytest.fixture(scope="module")
def quick_report(quick_workflow):
    return quick_workflow


THRESHOLD_ROW = re.compile(r'<tr class="threshold"><td>(.*?)</td><td class="measured">([^<]*)</td>\s*'
                           r'<td>(&lt;|&gt;) ([^<]*)</td><td class="(pass|fail)">', re.S)
# the quick configuration's coarse runs miss these report thresholds (measured: 23 of 68; every
# other threshold of the report passes there): a new miss fails the test
QUICK_MISSES = {
    "MPS: |wall pressure / rho g h - 1|, last 0.5 s",
    "SPH-ADAMI coll(0.8,0.2): |wall pressure / rho g h - 1|, last 0.5 s",
    "MPS: |first impact time / experiment - 1|",
    "MPS: |mean pstar [3, 5] at 0.16 m / experiment - 1|",
    "MPS: |mean pstar [3, 5] at 0.2 H / experiment - 1|",
    "SPH-ADAMI coll(0.8,0.2): |mean pstar [3, 5] at 0.16 m / experiment - 1|",
    "dp 0.04: |MPS wall load / SPH-Adami wall load - 1|",
    "SPH-ADAMI coll(0.92,0.2), dp = 0.015 m: max density error after the first cycle",
    "Faltinsen, SPH-ADAMI coll(0.92,0.2), dp = 0.04 m: elevation RMS error / max |eta_exp|",
    # the low-dissipation scheme beside the thesis' misses the same checks at these coarse settings
    "Faltinsen, SPH-ADAMI coll(0.92,0.2) [low_dissipation], dp = 0.04 m: elevation RMS error / max |eta_exp|",
    "SPH-ADAMI coll(0.8,0.2) [low_dissipation]: |mean pstar [3, 5] at 0.16 m / experiment - 1|",
    "SPH-ADAMI coll(0.8,0.2) [low_dissipation]: |wall pressure / rho g h - 1|, last 0.5 s",
    "SPH-ADAMI coll(0.92,0.2) [low_dissipation], dp = 0.015 m: max density error after the first cycle",
    # the run-up at dp 0.04 (15 particles deep) reads its wall load 18.0 % above its momentum balance
    # with the density's forward step on every 10th step, 9.5 % with every 40th, 4.5 % with every
    # 20th: at this dp the reading moves by about 10 % with the integration's details
    "SPH-ADAMI coll(0.8,0.2) [low_dissipation] dp 0.04: |wall load / control-volume balance - 1|",
    # the dam break at dp 0.0075 under low_dissipation reads a largest density error of 6.0 % at the
    # wall impact (t 0.315 s) with the close-pair term at 0.5 dp, 2.5 % at 0.4 dp, 1.7 % without it;
    # a shallow tank's impacts reach 4-6 % under every scheme (thesis 4.9 %, no close-pair term 4.1 %)
    "SPH-ADAMI coll(0.8,0.2) [low_dissipation]: max density error",
    # weakly-compressible MPS on the run-up at dp 0.04 (15 particles deep): first impact 8.8 % late,
    # plateau at P1 49 % (0.16 m) and 25 % (0.2 H) off the experiment, where the standard scheme reads
    # 28 %, 78 % and 68 %; its wall load reads 0.93 of its momentum balance and 1.12 of SPH-Adami's
    "MPS [weakly_compressible]: |first impact time / experiment - 1|",
    "MPS [weakly_compressible]: |mean pstar [3, 5] at 0.16 m / experiment - 1|",
    "MPS [weakly_compressible]: |mean pstar [3, 5] at 0.2 H / experiment - 1|",
    "dp 0.04: |MPS [weakly_compressible] wall load / SPH-Adami wall load - 1|",
    # Faltinsen over 2 s at dp 0.04: 21 % (standard), 30 % (weakly compressible); SPH-Adami 27 %
    "Faltinsen, MPS, dp = 0.04 m: elevation RMS error / max |eta_exp|",
    "Faltinsen, MPS [weakly_compressible], dp = 0.04 m: elevation RMS error / max |eta_exp|",
    # the weakly-compressible MPS step is bound by the speed of sound: to T = 3 it takes 1.1x (dp
    # 0.015) and 2.8x (dp 0.0075) the thesis SPH's wall time here, where the standard MPS takes 0.19x and 0.60x
    "MPS [weakly_compressible] / SPH wall seconds to T = 3, dp = 0.015",
    "MPS [weakly_compressible] / SPH wall seconds to T = 3, dp = 0.0075",
    # the coarse flume's five-gauge fit reads Kr 2.36 in front of the solid wall at dp 0.03
    "SPH-ADAMI coll(0.8,0.2) end=wall T=1.5 s h=0.3 m dp=0.03 m h_kernel=2 dp: reflection coefficient "
    "physical (Kr <= 1.1)",
}


def threshold_rows(html: str) -> list[tuple[str, float, str, float, str]]:
    """(name, measured, comparison, limit, verdict) of every threshold row (the report escapes its text)."""
    return [(unescape(n), float(m), unescape(c), float(lim), v) for n, m, c, lim, v in THRESHOLD_ROW.findall(html)]


@pytest.mark.acceptance
def test_quick_workflow_report_names_every_study_and_its_threshold_verdicts_follow_the_measured_values(quick_report):
    index = quick_report / "results-quick" / "report" / "index.html"
    html = index.read_text()
    assert len(STUDY_RULES) >= 9 and len(QUICK_STUDIES) >= 7
    for key in QUICK_STUDIES:
        assert f'<section id="{key}">' in html, key
    imgs = re.findall(r'<img src="([^"]+)"', html)
    assert len(imgs) >= 4
    for src in imgs:
        assert (index.parent / src).is_file(), src
    rows = threshold_rows(html)
    assert len(rows) == html.count('<tr class="threshold">') and rows, "threshold rows not parsed"
    misses = set()
    for name, measured, comparison, limit, verdict in rows:
        # the report's verdict is the comparison it prints (4 significant digits), not a label
        passed = measured < limit if comparison == "<" else measured > limit
        assert verdict == ("pass" if passed else "fail"), (name, measured, comparison, limit, verdict)
        if not passed:
            misses.add(name)
    print(f"{len(rows)} thresholds, {len(rows) - len(misses)} pass; missed: {sorted(misses)}")
    assert misses <= QUICK_MISSES, sorted(misses - QUICK_MISSES)


@pytest.mark.acceptance
def test_quick_workflow_runtime_error_section_has_a_figure_and_a_table_row_for_every_grid(quick_report):
    grids = yaml.safe_load(QUICK.read_text())["studies"]["runtime_error"]["grids"]
    assert len(grids) >= 8, "a runtime_error grid per study: dam break, still tank, Buchner, three sloshing, standing wave, flume"
    html = (quick_report / "results-quick" / "report" / "index.html").read_text()
    section = html.split('<section id="runtime_error">', 1)[1].split("</section>", 1)[0]
    for name in grids:
        assert f'src="runtime_error_{name}.png"' in section, name
        assert re.search(rf"<tr>\s*<td>{name}</td>", section), f"no summary row for grid {name}"


@pytest.mark.acceptance
def test_quick_workflow_second_run_has_nothing_to_do(quick_report):
    r = snakemake("-n", "--cores", "2", "--configfile", str(QUICK), cwd=quick_report)
    assert r.returncode == 0
    assert "Nothing to be done" in r.stdout + r.stderr


@pytest.mark.acceptance
def test_report_renders_in_headless_chromium_without_missing_resources(quick_report, tmp_path):
    index = quick_report / "results-quick" / "report" / "index.html"
    r = headless_chromium(index.as_uri(), tmp_path / "profile")
    if r is None:
        pytest.skip("chromium not installed (.ci/run installs it)")
    assert r.returncode == 0, r.stderr[-2000:]
    m = re.search(r'data-images-ok="(\d+)/(\d+)"', r.stdout)
    assert m, "the report's load check did not run"
    ok, total = int(m.group(1)), int(m.group(2))
    assert total >= 4 and ok == total
    assert "ERR_FILE_NOT_FOUND" not in r.stderr and "Failed to load resource" not in r.stderr
