"""Energy budget of every run in the results: what the moving walls and the falling water supplied
and where it went (collision model, damping zone, shifting, the scheme's own loss)."""
from __future__ import annotations

import math
from pathlib import Path

from ..analysis.energy import STAGES, energy_budget_summary
from .model import Section, Table
from .registry import register_study
from .studies import _label, _runs_under


def _scheme(r) -> str:
    v = r.manifest["parameters"]
    return v.get("scheme", "") or ("standard" if r.manifest["method"] == "mps" else "")


@register_study
def energy_budget(results: Path, report: Path) -> Section | None:
    rows = []
    for r in _runs_under(results):
        b = energy_budget_summary(r.timeseries)
        if b is None or not b["supplied"] > 0:
            continue
        study = r.out.relative_to(results).parts[0]
        pct = (lambda e: f"{100 * e / b['supplied']:+.1f}")
        rows.append([study, _label(r), _scheme(r), f"{r.manifest['parameters']['dp']:g}",
                     f"{b['supplied']:.4g}", pct(b["wall_work"]), pct(b["released"]),
                     *[pct(b[s]) for s in STAGES],
                     "nan" if math.isnan(b["scheme_loss_share"]) else f"{100 * b['scheme_loss_share']:.1f}"])
    if not rows:
        return None
    sec = Section("energy", "Energy budget",
                  "For every run, at its end: the energy supplied (work of the moving walls on the fluid "
                  "plus the potential energy released since t = 0), and what each stage outside the pair "
                  "terms changed the fluid's mechanical energy by, in % of the supply (negative: taken "
                  "away). The scheme's loss is the rest: what the pair terms (viscosity, density "
                  "diffusion, the pressure solve) and the time integration dissipated, or, in WCSPH, hold "
                  "as compression. A scheme that conserves energy loses only what viscosity and the "
                  "modelled losses take.")
    sec.tables.append(Table("Energy budget at the end of each run (% of the supply)",
                            ["study", "run", "scheme", "dp", "supplied (J/m)", "wall work", "released PE",
                             *STAGES, "scheme loss %"], rows))
    sec.notes.append("MPS: eq 8 with P_min is no pair force, so its wall work is booked from the wall "
                     "neighbours' terms of eq 8 and eq 10; the momentum the gradient does not conserve "
                     "falls into the scheme's loss.")
    return sec
