"""Case catalogue: one module a case (GUIDE section 2).

``CASES`` maps each case name to its :class:`~pcbench.cases.base.Case` instance:

- ``dambreak``, ``dambreak_pressure``, ``buchner``: dam breaks (:mod:`pcbench.cases.dambreak`);
- ``hydrostatic``: water at rest in a tank (:mod:`pcbench.cases.hydrostatic`);
- ``sloshing``, ``sloshing_faltinsen``, ``sloshing_spheric10``: sloshing tanks
  (:mod:`pcbench.cases.sloshing`);
- ``standing_wave``: free decay of a standing wave (:mod:`pcbench.cases.standing_wave`);
- ``wavemaker``, ``wavemaker_ciemito``: piston wave flumes (:mod:`pcbench.cases.wavemaker`).
"""
from ..params import ParameterError
from . import dambreak, hydrostatic, sloshing, standing_wave, wavemaker

CASES = {c.name: c for c in (dambreak.CASE, *dambreak.PRESETS, hydrostatic.CASE, sloshing.CASE,
                             *sloshing.PRESETS, standing_wave.CASE, wavemaker.CASE, *wavemaker.PRESETS)}


def get_case(name: str):
    """The registered case of a name.

    Parameters
    ----------
    name : str
        Case name, a key of ``CASES`` (e.g. ``"dambreak"``).

    Returns
    -------
    pcbench.cases.base.Case
        The case instance.

    Raises
    ------
    pcbench.ParameterError
        On ``case`` for an unknown name; the message lists the known ones.

    Examples
    --------
    >>> from pcbench.cases import get_case
    >>> case = get_case("dambreak")
    >>> case.primary_metric
    'front_rms_error'
    """
    if name not in CASES:
        raise ParameterError("case", f"unknown case {name!r}; allowed: {', '.join(CASES)}")
    return CASES[name]
