"""The energy budget of a run from its timeseries (the core's energy_* columns): where the energy
that moving walls and falling water supplied went, and the share the scheme itself lost."""
from __future__ import annotations

import math

# the budget's stages outside the pair terms, as the core names them (timeseries energy_<stage>):
# the collision model (eq 35), damping zones, particle shifting, MPS dynamic stabilisation, and
# particles removed when they leave the domain
STAGES = ("collision", "damping", "shifting", "stabilisation", "parts_out")


def energy_budget_summary(ts) -> dict | None:
    """At the last row of a timeseries: supplied, the work of moving walls plus the potential
    energy released since t = 0 (PE0 - PE where positive), J per unit width; wall_work; each stage's
    change of the fluid's mechanical energy; scheme_loss, what the pair terms and the integrator lost;
    and scheme_loss_share = scheme_loss / supplied (NaN when nothing was supplied). None for a run
    without the budget's columns (written before the core booked it)."""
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
