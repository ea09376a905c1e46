"""Bad input gives one clear error naming the field and the allowed range, a non-zero exit code,
and writes nothing."""
import subprocess
import sys

import pytest

import pcbench
from pcbench.cli import main

BAD = [
    (["run", "nocase"], "case", "allowed: dambreak"),
    (["run", "dambreak", "--set", "colum_width=0.1"], "colum_width", "unknown parameter"),
    (["run", "dambreak", "--set", "c0=fast"], "c0", "expected float"),
    (["run", "dambreak", "--set", "wall_layers=2.5"], "wall_layers", "expected int"),
    (["run", "dambreak", "--set", "dp=0"], "dp", "0 < dp"),
    (["run", "dambreak", "--set", "dp=-0.001"], "dp", "0 < dp"),
    (["run", "dambreak", "--set", "cfl=0"], "cfl", "0 < cfl <= 1"),
    (["run", "dambreak", "--set", "cfl=1.5"], "cfl", "0 < cfl <= 1"),
    (["run", "dambreak", "--set", "c0=0"], "c0", "0 < c0"),
    (["run", "dambreak", "--set", "c0=-10"], "c0", "0 < c0"),
    (["run", "dambreak", "--set", "column_width=0.7"], "column_width", "column_width <= tank_length"),
    (["run", "dambreak", "--set", "column_height=0.5"], "column_height", "column_height <= tank_height"),
    (["run", "dambreak", "--set", "kernel=spline"], "kernel", "one of wendland"),
    (["run", "dambreak", "--method", "fem"], "method", "allowed:"),
    (["run", "dambreak", "--set", "probes=P1:0.1"], "probes", "NAME:X,Y"),
    (["run", "hydrostatic", "--method", "mps", "--set", "probes=F:0.5,0@force"], "probes",
     "allowed: @force with sph"),
    (["run", "hydrostatic", "--set", "probes=F:0.5,0.3@force"], "probes", "no wall within 3 dp"),
    (["run", "dambreak", "--set", "wall_layers=2"], "wall_layers", "wall_layers >= 3 for SPH"),
    (["run", "dambreak", "--set", "h_factor=2"], "wall_layers", "wall_layers >= 4 for SPH"),
    (["run", "wavemaker", "--set", "wall_layers=3"], "wall_layers", "wall_layers >= 4 for SPH"),
    # a probe named like a column the run writes would overwrite it (the case's own, the runner's)
    (["run", "dambreak", "--set", "probes=front_x:0.3,0.1"], "probes", "['front_x'] are columns"),
    (["run", "hydrostatic", "--method", "mps", "--set", "probes=ppe_iterations:0.25,0.1"], "probes",
     "['ppe_iterations'] are columns"),
]


@pytest.mark.parametrize("argv,field,allowed", BAD, ids=[b[1] + ":" + b[0][-1] for b in BAD])
def test_bad_input_names_field_and_range_and_writes_nothing(argv, field, allowed, tmp_path, capsys):
    out = tmp_path / "out"
    rc = main(argv + ["--out", str(out)])
    err = capsys.readouterr().err
    assert rc == 2
    assert f"'{field}'" in err and allowed in err, err
    assert not out.exists()


def test_bad_input_from_python_api_raises_parameter_error(tmp_path):
    with pytest.raises(pcbench.ParameterError, match="'dp'.*0 < dp"):
        pcbench.run("dambreak", out=tmp_path / "x", dp=-1.0)
    assert not (tmp_path / "x").exists()


def test_console_script_exit_code_is_nonzero_on_bad_input(tmp_path):
    r = subprocess.run([sys.executable, "-m", "pcbench", "run", "dambreak", "--set", "cfl=3",
                        "--out", str(tmp_path / "o")], capture_output=True, text=True,
                       cwd=tmp_path)  # not the source tree: it has no compiled _core
    assert r.returncode == 2 and "'cfl'" in r.stderr
    assert not (tmp_path / "o").exists()


def test_every_case_default_is_an_allowed_value_for_every_method():
    """A case's defaults apply to both methods' parameter sets: each resolved value must pass its
    own parameter's check (a default outside the method's choices would be recorded as used)."""
    from pcbench.cases import CASES
    from pcbench.methods import METHODS
    from pcbench.params import ParameterError
    from pcbench.runner import resolve

    bad = []
    for name, case in CASES.items():
        for method, module in METHODS.items():
            values = resolve(name, method)[2]
            for p in case.param_set(module.PARAMS, method).params:
                if p.kind is list or values.get(p.name) is None:
                    continue
                try:
                    p.convert(values[p.name])
                except ParameterError as exc:
                    bad.append((name, method, str(exc)))
    assert not bad, bad
