"""Dam-break leading edge against the experiments, in T = t sqrt(2 g / L), Z = front_x / L.

The simulation is interpolated at the experiment's own sample times (never the reverse).
``EXPERIMENTS`` maps the experiment names ``"martin_moyce_1952"`` (Martin & Moyce 1952) and
``"koshizuka_oka_1996"`` (Koshizuka & Oka 1996) to their reference data sets; any other name is
taken as a reference data set's own name.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..reference import load_reference

EXPERIMENTS = {
    "martin_moyce_1952": "dambreak_front_martin_moyce_1952",
    "koshizuka_oka_1996": "dambreak_front_koshizuka_oka_1996",
}


def normalised_front(timeseries: pd.DataFrame, L: float, g: float) -> pd.DataFrame:
    """The front position in the experiments' normalisation.

    Parameters
    ----------
    timeseries : pandas.DataFrame
        A dam-break run's timeseries (columns ``t`` in s, ``front_x`` in m).
    L : float
        Initial column width, m.
    g : float
        Gravitational acceleration, m/s^2.

    Returns
    -------
    pandas.DataFrame
        Columns ``T = t sqrt(2 g / L)`` and ``Z = front_x / L`` (both dimensionless).

    Examples
    --------
    >>> import pandas as pd
    >>> ts = pd.DataFrame({"t": [0.0, 0.1], "front_x": [0.15, 0.2]})
    >>> normalised_front(ts, 0.15, 9.81).round(3).values.tolist()
    [[0.0, 1.0], [1.144, 1.333]]
    """
    return pd.DataFrame({"T": timeseries["t"].to_numpy() * np.sqrt(2.0 * g / L),
                         "Z": timeseries["front_x"].to_numpy() / L})


def front_comparison(timeseries: pd.DataFrame, L: float, g: float, experiment: str) -> pd.DataFrame:
    """The simulated front at each experimental point.

    Parameters
    ----------
    timeseries : pandas.DataFrame
        A dam-break run's timeseries (``t`` in s, ``front_x`` in m).
    L : float
        Initial column width, m.
    g : float
        Gravitational acceleration, m/s^2.
    experiment : str
        ``"martin_moyce_1952"``, ``"koshizuka_oka_1996"`` or a reference data set's name.

    Returns
    -------
    pandas.DataFrame
        One row per experimental point within the simulated time: ``T``, ``Z_exp``, ``Z_sim``
        (the simulation interpolated linearly at the point's T) and ``rel_error``
        ``(Z_sim - Z_exp) / Z_exp``.
    """
    ref = load_reference(EXPERIMENTS.get(experiment, experiment)).data
    sim = normalised_front(timeseries, L, g)
    ref = ref[(ref["T"] >= sim["T"].min()) & (ref["T"] <= sim["T"].max())]
    z_sim = np.interp(ref["T"].to_numpy(), sim["T"].to_numpy(), sim["Z"].to_numpy())
    return pd.DataFrame({"T": ref["T"].to_numpy(), "Z_exp": ref["Z"].to_numpy(), "Z_sim": z_sim,
                         "rel_error": (z_sim - ref["Z"].to_numpy()) / ref["Z"].to_numpy()})


def front_error_summary(timeseries: pd.DataFrame, L: float, g: float, experiment: str,
                        t_range: tuple[float, float] = (1.5, 3.0)) -> dict:
    """Summary of the front's relative error against an experiment.

    Parameters
    ----------
    timeseries : pandas.DataFrame
        A dam-break run's timeseries (``t`` in s, ``front_x`` in m).
    L : float
        Initial column width, m.
    g : float
        Gravitational acceleration, m/s^2.
    experiment : str
        ``"martin_moyce_1952"``, ``"koshizuka_oka_1996"`` or a reference data set's name.
    t_range : tuple of float, optional
        The window ``(T_low, T_high)`` in ``T = t sqrt(2 g / L)`` that the errors are taken over.

    Returns
    -------
    dict
        ``experiment``; over the window ``max_abs_rel_error`` and ``rms_rel_error`` of
        ``(Z_sim - Z_exp) / Z_exp`` and their count ``points``; before it
        ``max_abs_rel_error_early`` and ``points_early``. The errors are NaN where a range holds
        no point.

    See Also
    --------
    front_comparison : The errors point by point.
    """
    cmp = front_comparison(timeseries, L, g, experiment)
    early = cmp[cmp["T"] < t_range[0]]
    late = cmp[(cmp["T"] >= t_range[0]) & (cmp["T"] <= t_range[1])]
    f = (lambda d: float(np.max(np.abs(d["rel_error"]))) if len(d) else float("nan"))
    r = (lambda d: float(np.sqrt(np.mean(d["rel_error"] ** 2))) if len(d) else float("nan"))
    return {"experiment": experiment, "max_abs_rel_error": f(late), "rms_rel_error": r(late),
            "max_abs_rel_error_early": f(early), "points": len(late), "points_early": len(early)}
