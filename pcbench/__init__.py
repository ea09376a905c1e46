"""pcbench: particle CFD (WCSPH and MPS) for violent free-surface flow.

Two-dimensional weakly compressible SPH (``method="sph"``) and the moving particle
semi-implicit method (``method="mps"``) on a compiled core, with the cases of the thesis and
their experiments: dam break, hydrostatic tank, sloshing tanks, standing-wave decay and a piston
wave flume (:mod:`pcbench.cases`), and their analysis (:mod:`pcbench.analysis`).

The package exports:

- :func:`run`: run a case with a method and write a run folder;
- :func:`resume`: continue a killed or interrupted run from its latest checkpoint;
- :func:`load`: open an existing run folder;
- :class:`RunResult`: what the three return (manifest, timeseries, snapshots);
- :class:`ParameterError`: raised for bad input, naming the parameter;
- ``__version__``: the installed version (``"0.0.0+unknown"`` from a source tree without
  install).

All quantities are SI: lengths in m, times in s, pressures in Pa, densities in kg/m^3; the flow
is 2D, so masses, forces and energies are per metre of width.

Examples
--------
>>> import pcbench
>>> result = pcbench.run("dambreak", out="runs/db", dp=0.02, t_end=0.1, vtk=False)
>>> result.ok
True
>>> result.timeseries[["t", "front_x"]].tail(1)
      t   front_x
20  0.1  0.216541
"""
from importlib.metadata import PackageNotFoundError, version as _version

try:
    __version__ = _version("pcbench")
except PackageNotFoundError:  # running from a source tree without install
    __version__ = "0.0.0+unknown"

import os as _os

if _os.environ.get("PCBENCH_CORE"):
    # Benchmark hook: run on another build of the compiled core (an older commit's, or one built
    # with -DPCBENCH_STRIP_OPTIONAL_TERMS=ON); `pcbench bench --compare-core` sets this.
    import sys as _sys
    from importlib.util import module_from_spec, spec_from_file_location

    if not _os.path.isfile(_os.environ["PCBENCH_CORE"]):
        raise ImportError(f"PCBENCH_CORE={_os.environ['PCBENCH_CORE']!r}: no such file "
                          "(a built pcbench/_core*.so; unset PCBENCH_CORE for the installed one)")
    _spec = spec_from_file_location("pcbench._core", _os.environ["PCBENCH_CORE"])
    if _spec is None or _spec.loader is None:
        raise ImportError(f"PCBENCH_CORE={_os.environ['PCBENCH_CORE']!r} is not a loadable extension module")
    _core = module_from_spec(_spec)
    _sys.modules["pcbench._core"] = _core
    _spec.loader.exec_module(_core)

from .params import ParameterError  # noqa: E402
from .runner import RunResult, load, resume, run  # noqa: E402

__all__ = ["run", "resume", "load", "RunResult", "ParameterError", "__version__"]
