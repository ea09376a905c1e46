"""Runtime against error: the Pareto front and the cheapest-within-5 % rule on synthetic points
with known answers."""
import math

import pytest

from pcbench.analysis.pareto import cheapest_reaching, cheapest_within, pareto_front


def test_front_keeps_only_points_no_other_point_beats_on_both_cost_and_error():
    # (cost, error): 0, 2 and 4 form the front; 1 is dominated by 0, 3 by 2
    cost = [1.0, 2.0, 4.0, 5.0, 10.0]
    error = [0.30, 0.35, 0.10, 0.12, 0.02]
    assert pareto_front(cost, error) == [0, 2, 4]


def test_front_is_ordered_by_cost_whatever_the_input_order_and_keeps_one_of_equal_points():
    cost = [10.0, 1.0, 4.0, 1.0, 4.0]
    error = [0.02, 0.30, 0.10, 0.30, 0.20]
    assert pareto_front(cost, error) == [1, 2, 0]   # 3 equals 1; 4 is as cheap as 2 but worse


def test_front_and_rule_skip_runs_without_a_finite_error():
    cost = [1.0, 2.0, math.inf, 3.0]
    error = [0.5, math.nan, 0.01, 0.2]
    assert pareto_front(cost, error) == [0, 3]
    assert cheapest_within(cost, error) == 3


def test_cheapest_within_5pct_of_the_best_error_picks_the_cheaper_of_two_near_best_points():
    cost = [100.0, 30.0, 10.0, 5.0]
    error = [0.100, 0.104, 0.106, 0.30]
    # best 0.100: 0.104 is within 5 % of it, 0.106 is not
    assert cheapest_within(cost, error, rel=0.05) == 1
    assert cheapest_within(cost, error, rel=0.07) == 2
    assert cheapest_within(cost, error, rel=0.0) == 0


def test_cheapest_within_is_on_the_front():
    cost = [8.0, 3.0, 6.0, 1.0, 2.0]
    error = [0.05, 0.052, 0.051, 0.4, 0.6]
    i = cheapest_within(cost, error)
    assert i == 1 and i in pareto_front(cost, error)


def test_bad_input_is_a_clear_error():
    with pytest.raises(ValueError, match="differ in length"):
        pareto_front([1.0, 2.0], [0.1])
    with pytest.raises(ValueError, match="no point"):
        cheapest_within([1.0], [math.nan])
    with pytest.raises(ValueError, match="rel must be >= 0"):
        cheapest_within([1.0], [0.1], rel=-0.1)


def test_cheapest_reaching_a_target_error_picks_the_cheapest_point_at_or_below_it():
    cost = [100.0, 30.0, 10.0, 5.0, 1.0]
    error = [0.080, 0.100, 0.090, 0.30, math.nan]
    # target 0.1 (say the case setting's error): 10 s at 0.09 is the cheapest that reaches it
    assert cheapest_reaching(cost, error, 0.100) == 2
    assert cheapest_reaching(cost, error, 0.085) == 0
    assert cheapest_reaching(cost, error, 0.050) is None
    assert cheapest_reaching(cost, error, 0.300) == 3


def test_a_negative_error_is_refused_not_ranked_best():
    # a signed quantity (a growing wave's negative viscosity) passed as an error would otherwise win
    with pytest.raises(ValueError, match="magnitude"):
        pareto_front([1.0, 2.0], [-5.0, 0.1])
    with pytest.raises(ValueError, match="magnitude"):
        cheapest_within([1.0, 2.0], [-5.0, 0.1])
    with pytest.raises(ValueError, match="target"):
        cheapest_reaching([1.0], [0.1], target=-0.1)
