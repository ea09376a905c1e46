"""Case catalogue: one module a case (GUIDE section 2)."""
from ..params import ParameterError
from . import dambreak, hydrostatic, sloshing, standing_wave, wavemaker

CASES = {c.name: c for c in (dambreak.CASE, *dambreak.PRESETS, hydrostatic.CASE, sloshing.CASE,
                             *sloshing.PRESETS, standing_wave.CASE, wavemaker.CASE, *wavemaker.PRESETS)}


def get_case(name: str):
    if name not in CASES:
        raise ParameterError("case", f"unknown case {name!r}; allowed: {', '.join(CASES)}")
    return CASES[name]
