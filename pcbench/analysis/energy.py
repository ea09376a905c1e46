"""The energy budget of a run from its timeseries (the core's energy_* columns): where the energy
that moving walls and falling water supplied went, and the share the scheme itself lost."""
from __future__ import annotations

import math

#: The budget's stages outside the pair terms, as the core names them (timeseries columns
#: ``energy_<stage>``): the collision model (eq 35), damping zones, particle shifting, MPS dynamic
#: stabilisation, and particles removed when they leave the domain.
STAGES = ("collision", "damping", "shifting", "stabilisation", "parts_out")


def energy_budget_summary(ts) -> dict | None:
    """The energy budget at the last row of a timeseries.

    Parameters
    ----------
    ts : pandas.DataFrame
        A run's timeseries (:attr:`pcbench.RunResult.timeseries`), with the columns
        ``potential_energy``, ``energy_wall_work``, ``energy_scheme_loss`` and
        ``energy_<stage>``.

    Returns
    -------
    dict or None
        All energies in J per metre of width, since t = 0:

        - ``supplied``: the work of moving walls (where positive) plus the potential energy
          released;
        - ``wall_work``: the work of moving walls on the fluid;
        - ``released``: ``PE0 - PE`` where positive, else 0;
        - one entry per stage of :data:`STAGES`: that stage's change of the fluid's mechanical
          energy (negative: it took energy away);
        - ``scheme_loss``: what the pair terms and the time integration lost;
        - ``scheme_loss_share``: ``scheme_loss / supplied`` (NaN when nothing was supplied).

        None for an empty timeseries or a run without the budget's columns (written before the
        core booked it).

    Examples
    --------
    >>> import pcbench
    >>> from pcbench.analysis.energy import energy_budget_summary
    >>> budget = energy_budget_summary(pcbench.load("runs/db").timeseries)
    >>> round(budget["released"], 1), round(budget["scheme_loss_share"], 2)
    (11.1, 0.26)
    """
    if "energy_scheme_loss" not in ts or "potential_energy" not in ts or len(ts) == 0:
        return None
    last = ts.iloc[-1]
    released = max(float(ts["potential_energy"].iloc[0] - last["potential_energy"]), 0.0)
    wall = float(last["energy_wall_work"])
    supplied = max(wall, 0.0) + released
    out = {"supplied": supplied, "wall_work": wall, "released": released,
           "scheme_loss": float(last["energy_scheme_loss"])}
    for s in STAGES:
        out[s] = float(last.get(f"energy_{s}", 0.0))
    out["scheme_loss_share"] = out["scheme_loss"] / supplied if supplied > 0 else math.nan
    return out
