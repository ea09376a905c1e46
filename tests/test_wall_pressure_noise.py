"""Wall-pressure noise under gentle forcing: the sloshing tank rolled 2 degrees about the centre of
its bottom at T = 2.6 s (2.2 times its first natural period, 1.19 s), dp 0.01, its default c0
(50 m/s) and Adami walls; the side-wall probes 4 cm above the bed read as a user reads them (no
filter, every output row of 5 ms). What is not the mean or the first three harmonics of the
forcing (pcbench.analysis.sloshing.forced_response_noise, over the last two of four periods) is
noise; the mission's bound is 30 % of the forced amplitude. The thesis scheme runs two periods
and is read over the second: its noise is there from the first period on (measured: 49 / 40
over the last two of four periods, 74 / 71 over the second of two).

Measured (ratio of noise rms to the first harmonic, @wall / @force probe; 2 threads): thesis
scheme 74 / 71 over its second period (the probe swings by +-15 kPa, 7.2 kPa rms, about a
forced 98 Pa: acoustic noise of the weakly compressible fluid, which alpha 0.1 does not damp);
low_dissipation 0.066 / 0.052 (0.065 / 0.052
without its close-pair term; 0.069 / 0.049 with alpha 0; 0.070 / 0.063 with alpha 0 and the
density's Verlet forward step on every 40th step only); over five periods (fit over the
last three) riemann 0.081 / 0.055 beside low_dissipation, shifting on every step, 0.077 / 0.056
(riemann is not run here: 91 s). Forced amplitude 128 Pa (low_dissipation) and 129 Pa (riemann),
against 103 Pa of the quasi-static tilt of the free surface (rho g L/2 tan 2
deg) times the sloshing gain 1 / (1 - (1.19 / 2.6)^2) = 1.27: 131 Pa."""
import pytest

from pcbench.analysis.sloshing import forced_response_noise

from conftest import run_case, run_once_per_key

T = 2.6
PITCH = {"motion": "roll", "amplitude": 2.0, "period": T, "ramp_periods": 1, "dp": 0.01,
         "output_dt": 0.005, "probes": "P:0,0.04@wall;F:0,0.04@force"}
# periods run, and the periods read (the last ones)
PERIODS = {"low_dissipation": (4, 2), "thesis": (2, 1)}
NOISE_BOUND = 0.30
# measured ratios with this set-up (four periods): (@wall, @force)
MEASURED = {"thesis": (74.0, 71.0), "low_dissipation": (0.066, 0.052)}


@pytest.fixture(scope="module")
def pitched(tmp_path_factory):
    return run_once_per_key(tmp_path_factory,
                            lambda out, scheme: run_case("sloshing", out, scheme=scheme, threads=2,
                                                         t_end=PERIODS[scheme][0] * T, **PITCH))


def _noise(r, column):
    ts = r.timeseries
    run, read = PERIODS[r.manifest["parameters"]["scheme"]]
    n = forced_response_noise(ts["t"], ts[column], T, (run - read) * T)
    print(f"\n{r.manifest['parameters']['scheme']} {column}: forced amplitude {n['amplitude']:.1f} Pa, "
          f"noise rms {n['residual_rms']:.1f} Pa, ratio {n['ratio']:.3f}")
    return n


@pytest.mark.acceptance
@pytest.mark.parametrize("column", ["P", "F"])
def test_low_dissipation_wall_pressure_noise_within_30pct_of_the_forced_amplitude(pitched, column):
    """Gate: the mission's 30 % and 1.5x the measured ratio."""
    n = _noise(pitched("low_dissipation"), column)
    measured = MEASURED["low_dissipation"][column == "F"]
    assert n["ratio"] <= min(NOISE_BOUND, 1.5 * measured)
    assert 110.0 <= n["amplitude"] <= 160.0  # the forced response itself: about 131 Pa (docstring)


@pytest.mark.acceptance
@pytest.mark.parametrize("column", ["P", "F"])
@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="measured 74x (@wall) and 71x (@force) the forced amplitude over the second "
                          "period: the thesis scheme's acoustic noise, 7.2 kPa rms on a 98 Pa response")
def test_thesis_wall_pressure_noise_within_30pct_of_the_forced_amplitude(pitched, column):
    assert _noise(pitched("thesis"), column)["ratio"] <= NOISE_BOUND


def test_low_dissipation_cuts_the_thesis_wall_pressure_noise_a_hundredfold(pitched):
    """What the modern pair terms do to the probe a user reads: the rms noise falls from thousands
    of Pa to about 10 Pa (measured 7199 against 8.4 Pa, a ratio of 857); gate 100."""
    thesis = _noise(pitched("thesis"), "P")["residual_rms"]
    modern = _noise(pitched("low_dissipation"), "P")["residual_rms"]
    assert thesis >= 100.0 * modern
