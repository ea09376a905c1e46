"""Runtime against error: the Pareto front of a set of (cost, error) points and the cheapest point
whose error is within a relative margin of the best one. Cost is what a setting takes (wall
seconds, particle-steps), error what it gets wrong against the reference; both lower is better.
Points with a non-finite cost or error (a run that did not complete) take no part. An error is a
magnitude: a negative one (a signed quantity passed as an error) is a ValueError, since it would
rank as better than every right answer."""
from __future__ import annotations

import math
from collections.abc import Sequence


def _valid(cost: Sequence[float], error: Sequence[float]) -> list[int]:
    if len(cost) != len(error):
        raise ValueError(f"cost and error differ in length ({len(cost)} and {len(error)})")
    valid = [i for i, (c, e) in enumerate(zip(cost, error)) if math.isfinite(c) and math.isfinite(e)]
    negative = [i for i in valid if error[i] < 0]
    if negative:
        raise ValueError(f"error must be a magnitude (>= 0); point {negative[0]} has {error[negative[0]]:g}")
    return valid


def pareto_front(cost: Sequence[float], error: Sequence[float]) -> list[int]:
    """The Pareto front of (cost, error) points, both lower is better.

    A point is on the front when no other point dominates it (is as cheap or cheaper and as
    accurate or more, and better in one of the two). Points with a non-finite cost or error take
    no part.

    Parameters
    ----------
    cost : sequence of float
        Cost of each point (e.g. wall seconds or particle-steps).
    error : sequence of float
        Error of each point against the reference.

    Returns
    -------
    list of int
        Indices of the front's points, ordered by cost. Of points equal in both, the first is
        kept.

    Raises
    ------
    ValueError
        When `cost` and `error` differ in length, or an error is negative.

    Examples
    --------
    >>> pareto_front([1.0, 2.0, 3.0, 4.0], [0.3, 0.1, 0.2, float("nan")])
    [0, 1]
    """
    front, best = [], math.inf
    for i in sorted(_valid(cost, error), key=lambda i: (cost[i], error[i], i)):
        if error[i] < best:
            front.append(i)
            best = error[i]
    return front


def cheapest_within(cost: Sequence[float], error: Sequence[float], rel: float = 0.05) -> int:
    """The cheapest point whose error is within a relative margin of the best one.

    Parameters
    ----------
    cost : sequence of float
        Cost of each point.
    error : sequence of float
        Error of each point.
    rel : float, optional
        Margin: the point's error may be at most ``(1 + rel)`` times the smallest error.

    Returns
    -------
    int
        Its index (of equal costs, the smaller error, then the first). Points with a non-finite
        cost or error take no part.

    Raises
    ------
    ValueError
        When `rel` is negative, the lengths differ, an error is negative, or no point has a
        finite cost and error.

    Examples
    --------
    >>> cheapest_within([1.0, 2.0, 3.0], [0.104, 0.1, 0.2], rel=0.05)
    0
    >>> cheapest_within([1.0, 2.0, 3.0], [0.104, 0.1, 0.2], rel=0.01)
    1
    """
    if rel < 0:
        raise ValueError(f"rel must be >= 0, got {rel}")
    valid = _valid(cost, error)
    if not valid:
        raise ValueError("no point with a finite cost and error")
    return cheapest_reaching(cost, error, (1.0 + rel) * min(error[i] for i in valid))


def cheapest_reaching(cost: Sequence[float], error: Sequence[float], target: float) -> int | None:
    """The cheapest point whose error is at or below a target error (e.g. that of the case's own
    setting): what it costs to be as right as a reference setting.

    Parameters
    ----------
    cost : sequence of float
        Cost of each point.
    error : sequence of float
        Error of each point.
    target : float
        The error to reach (finite, >= 0).

    Returns
    -------
    int or None
        Its index (of equal costs, the smaller error, then the first); None when no point with a
        finite cost and error reaches the target.

    Raises
    ------
    ValueError
        When `target` is negative or not finite, the lengths differ, or an error is negative.

    Examples
    --------
    >>> cheapest_reaching([1.0, 2.0, 3.0], [0.3, 0.1, 0.05], target=0.1)
    1
    >>> cheapest_reaching([1.0, 2.0], [0.3, 0.2], target=0.1) is None
    True
    """
    if not (math.isfinite(target) and target >= 0):
        raise ValueError(f"target must be a finite error >= 0, got {target}")
    ok = [i for i in _valid(cost, error) if error[i] <= target]
    return min(ok, key=lambda i: (cost[i], error[i], i)) if ok else None
