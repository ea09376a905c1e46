"""Report section of the wave-flume study: thesis Table 5 rebuilt (zero up-crossing statistics at
both gauges, for the solid end wall, the physical sponge and the damping zone, beside the
thesis' numbers), elevation series (thesis Fig. 39), the piston transfer function against
Biesel over kh, reflection coefficients (Goda & Suzuki 1976), the CIEMito experiment, and cost."""
from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from ..analysis import waves
from ..analysis.sloshing import forced_response_noise
from ..cases.wavemaker import WavemakerCiemito
from ..reference import load_reference
from .model import Section, Table, Threshold
from .registry import register_study
from .studies import _finish, _label, _runs_under, run_summary

THESIS_TABLE5 = "wavemaker_table5_thesis"
CIEMITO = "waves_piston_ciemito"
STATS = ("H_max", "T_H_max", "H_mean", "T_mean", "H_1_3", "T_1_3", "H_1_10", "T_1_10", "H_1_20", "T_1_20")
KR_LIMIT = {"damping": (0.05, "<"), "sponge": (0.10, "<"), "wall": (0.80, ">")}
# waves established, reflections not yet back: the case's own windows (its error metrics use them)
CIEM_WINDOWS = WavemakerCiemito.GAUGE_WINDOWS


def _gauges(r) -> list[dict]:
    return [p for p in r.manifest.get("probes", []) if p.get("on") == "eta"]


def _arrival(v, x: float) -> float:
    """Time the ramped train is established at x: ramp + one period + travel at the group velocity."""
    T, h = v["period"], v["depth"]
    return (v.get("ramp_periods", 0.0) + 1.0) * T + max(x - v.get("piston_x", 0.0), 0.0) / waves.group_velocity(T, h)


def _after_arrival(r, g, analysis, *args):
    """analysis(t, eta, *args, t_start=...) of gauge g from the ramped train's arrival on; None
    when the window is too short for it."""
    ts = r.timeseries
    try:
        return analysis(ts.t.to_numpy(), ts[g["name"]].to_numpy(), *args,
                        t_start=_arrival(r.manifest["parameters"], g["x"]))
    except ValueError:
        return None


def _stats(r, g) -> waves.WaveStatistics | None:
    return _after_arrival(r, g, waves.zero_up_crossing)


def _first_harmonic(r, g) -> float | None:
    """First-harmonic height at the piston period over the same window as _stats."""
    return _after_arrival(r, g, waves.first_harmonic_height, r.manifest["parameters"]["period"])


def _wavelength(r, g1, g2) -> float | None:
    """Wavelength from the fundamental's phase lag between gauges g1 and g2 (downstream), over the
    window after the train is established at g2; None without a second gauge or a window."""
    v, ts = r.manifest["parameters"], r.timeseries
    if g2["x"] <= g1["x"]:
        return None
    try:
        return waves.phase_lag_wavelength(ts.t.to_numpy(), ts[g1["name"]].to_numpy(), ts[g2["name"]].to_numpy(),
                                          g2["x"] - g1["x"], v["period"], L_guess=waves.wavelength(v["period"], v["depth"]),
                                          t_start=_arrival(v, g2["x"]))
    except ValueError:
        return None


def _harmonic_residual(t, eta, period, t_start):
    return forced_response_noise(t, eta, period, t_start=t_start)["residual_rms"]


def _surface_noise(r, g) -> float | None:
    """RMS of a gauge's elevation about its mean and first three harmonics of the piston period,
    over the same window as _stats (the free surface's noise, m)."""
    return _after_arrival(r, g, _harmonic_residual, r.manifest["parameters"]["period"])


def _name(r) -> str:
    v = r.manifest["parameters"]
    kernel = f" h_kernel={v['h_factor']:.3g} dp" if "h_factor" in v else ""
    return f"{_label(r)} end={v.get('end', '-')} T={v['period']:g} s h={v['depth']:g} m dp={v['dp']:g} m{kernel}"


def _reflection(r):
    v = r.manifest["parameters"]
    g = _gauges(r)
    if len(g) < 2:
        return None
    ts = r.timeseries
    g = sorted(g, key=lambda p: p["x"])
    try:   # least squares over every gauge (Goda & Suzuki for two, Mansard & Funke for more)
        return waves.separate_waves(ts.t.to_numpy(), [ts[p["name"]].to_numpy() for p in g], [p["x"] for p in g],
                                    v["depth"], T=v["period"], t_start=_arrival(v, g[-1]["x"]) + 2 * v["period"])
    except ValueError:
        return None


@register_study
def wavemaker(results: Path, report: Path) -> Section | None:
    runs = _runs_under(results / "wavemaker")
    if not runs:
        return None
    sec = Section("wavemaker", "Wave flume: piston wave maker, end wall, sponge and damping zone (thesis 4.4)",
                  "Zero up-crossing statistics at the wave gauges (thesis Table 5), elevation series "
                  "(Fig. 39), the piston transfer function H/S against Biesel (thesis eq 61) over kh, the "
                  "reflection coefficient of each far end (least squares over the gauges: Goda & Suzuki 1976 "
                  "for two, Mansard & Funke 1980 for more), and the CIEMito "
                  "flume against its experiment.")
    for r in runs:
        sec.runs.append(run_summary(r))
    flumes = [r for r in runs if r.manifest["case"] == "wavemaker"]
    ciem = [r for r in runs if r.manifest["case"] == "wavemaker_ciemito"]

    if flumes:
        ref = load_reference(THESIS_TABLE5)
        sec.provenance.append(f"{THESIS_TABLE5}: {ref.source}")
        thesis = ref.data.set_index("statistic")
        cols, rows = ["statistic"], {s: [s] for s in STATS}
        for r in flumes:
            for g in _gauges(r)[:2]:
                st = _stats(r, g)
                cols.append(f"{_name(r)}, {g['name']} (x = {g['x']:g} m)")
                for s in STATS:
                    rows[s].append(f"{getattr(st, s):.3f}" if st is not None and st.n_waves else "-")
        for c in thesis.columns:
            cols.append(f"thesis {c}")
            for s in STATS:
                rows[s].append(f"{thesis.loc[s, c]:.3f}")
        sec.tables.append(Table("Zero up-crossing statistics after the wave train is established (H in m, T in s), "
                                "beside thesis Table 5", cols, list(rows.values())))

        fig, axes = plt.subplots(len(flumes), 1, figsize=(7, 1.9 * len(flumes)), sharex=False, squeeze=False)
        for a, r in zip(axes[:, 0], flumes):
            for g in _gauges(r)[:2]:
                a.plot(r.timeseries.t, r.timeseries[g["name"]], lw=0.8, label=f"{g['name']} x = {g['x']:g} m")
            a.set_ylabel("eta [m]")
            a.set_title(_name(r), fontsize=7)
        axes[-1, 0].set_xlabel("t [s]")
        _finish(fig, axes, sec, report, "wavemaker_eta.png",
                "Elevation at the wave gauges of each flume run (thesis Fig. 39).")

        # transfer function: runs with an absorbing end, first gauge, H / S vs kh
        tf = [r for r in flumes if r.manifest["parameters"].get("end") in ("damping", "sponge")]
        rows = []
        if tf:
            fig, ax = plt.subplots(figsize=(5.5, 3.6))
            kh = np.linspace(0.05, 5.0, 300)
            ax.plot(kh, waves.biesel_height_to_stroke(kh), "k-", lw=1, label="Biesel (thesis eq 61)")
            for r in tf:
                v = r.manifest["parameters"]
                g = _gauges(r)
                st = _stats(r, g[0]) if g else None
                if st is None or not st.n_waves:
                    continue
                k = waves.dispersion_wavenumber(v["period"], v["depth"]) * v["depth"]
                S = _stroke(r)
                H1 = _first_harmonic(r, g[0])
                if H1 is None:
                    continue
                ratio = H1 / S      # first-order theory's quantity; the crest-to-trough height beside it
                theory = float(waves.biesel_height_to_stroke(k))
                L_th = waves.wavelength(v["period"], v["depth"])
                L = _wavelength(r, g[0], g[1]) if len(g) > 1 else None
                noise = _surface_noise(r, g[0])
                ax.plot(k, ratio, "o" if r.manifest["method"] == "sph" else "s", mfc="none",
                        label=f"{_label(r)} T={v['period']:g} s")
                rows.append([_name(r), f"{k:.3f}", f"{S:.4f}", f"{H1:.4f}", f"{st.H_mean:.4f}", f"{ratio:.3f}",
                             f"{theory:.3f}", f"{100 * (ratio / theory - 1):+.1f}",
                             f"{100 * (st.H_mean / S / theory - 1):+.1f}",
                             f"{100 * H1 / L_th:.2f}",
                             "-" if L is None else f"{100 * (L / L_th - 1):+.1f}",
                             "-" if noise is None else f"{noise / v['dp']:.3f}"])
                sec.thresholds.append(Threshold(f"{_name(r)}: |H1 / H_Biesel - 1| at {g[0]['name']}",
                                                abs(ratio / theory - 1), 0.10))
                if L is not None:
                    sec.thresholds.append(Threshold(f"{_name(r)}: |L / L_Airy - 1|, {g[0]['name']} to {g[1]['name']}",
                                                    abs(L / L_th - 1), 0.03))
                if noise is not None:
                    sec.thresholds.append(Threshold(f"{_name(r)}: surface noise at {g[0]['name']} / dp", noise / v["dp"], 0.2))
            ax.set_xlabel("kh")
            ax.set_ylabel("H / S")
            ax.set_xscale("log")
            _finish(fig, ax, sec, report, "wavemaker_transfer.png",
                    "Piston transfer function: measured first-harmonic height H1 / S at the first gauge "
                    "against Biesel over kh (absorbing far end; SPH circles, MPS squares).")
            sec.tables.append(Table("Transfer function (first gauge; H1 first harmonic at the piston period, "
                                    "H zero up-crossing mean)",
                                    ["run", "kh", "stroke S [m]", "H1 [m]", "H [m]", "H1 / S", "Biesel",
                                     "H1 error %", "H error %", "H1 / L %",
                                    "L error % (phase lag, first two gauges, against Airy)",
                                    "noise / dp (RMS about the mean and three harmonics, first gauge)"], rows))

        rows = []
        for r in flumes:
            res = _reflection(r)
            if res is None:
                continue
            end = r.manifest["parameters"].get("end", "wall")
            rows.append([_name(r), end, f"{res.H_incident:.4f}", f"{res.H_reflected:.4f}", f"{res.Kr:.3f}"])
            lim, cmp = KR_LIMIT.get(end, (None, "<"))
            if lim is not None:
                sec.thresholds.append(Threshold(f"{_name(r)}: reflection coefficient", res.Kr, lim, cmp))
            # a wave cannot reflect more than it brings: Kr above 1.1 says the separation window or
            # the gauge spacing is unfit, not that the end reflects well
            sec.thresholds.append(Threshold(f"{_name(r)}: reflection coefficient physical (Kr <= 1.1)", res.Kr, 1.1))
        if rows:
            sec.tables.append(Table("Incident and reflected waves (Goda & Suzuki 1976, the two gauges, after the "
                                    "reflected train is back)", ["run", "end", "H incident [m]", "H reflected [m]",
                                                                 "Kr"], rows))

    rte = [r for r in flumes if r.out.name.startswith("rte-")]
    if len(rte) >= 2:
        _runtime_against_error(sec, report, rte)

    if ciem:
        ref = load_reference(CIEMITO)
        sec.provenance.append(f"{CIEMITO}: {ref.source}")
        exp = ref.data
        fig, axes = plt.subplots(2, 1, figsize=(7, 4.0), sharex=True)
        rows = []
        for a, (g, (t0, t1)) in zip(axes, CIEM_WINDOWS.items()):
            a.plot(exp.t, exp[g.lower()], "k-", lw=0.8, label=f"experiment {g}")
            a.axvspan(t0, t1, color="0.9")
            for r in ciem:
                ts = r.timeseries
                a.plot(ts.t, ts[g], lw=0.9, label=_label(r))
                err = waves.gauge_rms_error(ts.t, ts[g], exp.t, exp[g.lower()], t0, t1)
                if not np.isfinite(err["rms"]):
                    continue
                rms, H_exp = err["rms"], err["H_exp"]
                rows.append([_label(r), g, f"[{t0}, {t1}]", f"{H_exp:.4f}", f"{1e3 * rms:.1f}", f"{100 * rms / H_exp:.1f}"])
                sec.thresholds.append(Threshold(f"CIEMito {g}, {_label(r)} dp={r.manifest['parameters']['dp']:g}: "
                                                "RMS error / H_exp", rms / H_exp, 0.15))
            a.set_ylabel("eta [m]")
        axes[-1].set_xlabel("t [s]")
        _finish(fig, axes, sec, report, "wavemaker_ciemito.png",
                "CIEMito flume (depth 0.31 m, piston driven by its measured record): gauges WG1 (1.38 m) and "
                "WG2 (2.83 m) against the experiment; shaded: the window before reflections from the "
                "unpublished structure return.")
        sec.tables.append(Table("CIEMito elevation error", ["run", "gauge", "window [s]", "H exp [m]", "RMS [mm]",
                                                            "RMS / H %"], rows))

    sec.notes.append("Thesis case: Biesel asks for H = 0.318 m at L0 = 1.56 m (H/S = 1.9885), above the breaking "
                     f"limit H_b = 0.142 L tanh(kh) = {waves.breaking_height(1.0, 1.0):.3f} m: the wave must break. "
                     "The thesis measured 0.21 m and lost about half of it between its gauges (Table 5); the "
                     "transfer function is therefore checked in the linear regime (H/L below 0.02).")
    sec.tables.append(Table("Cost of each run (step loop)", ["run", "fluid", "steps", "wall s", "ns/particle/step",
                                                            "threads", "status"],
                            [[_name(r), r.manifest["particles"]["fluid"], r.manifest["steps"],
                              f"{r.manifest['wall_seconds_step_loop']:.1f}",
                              f"{(r.manifest['ns_per_particle_step'] or 0):.0f}", r.manifest["threads"],
                              r.manifest["status"]] for r in runs]))
    return sec


def _spectral_height(r, g) -> float | None:
    """H_m0 = 4 sqrt(m0) over the same window as _stats."""
    return _after_arrival(r, g, waves.spectral_height)


def _runtime_against_error(sec: Section, report: Path, runs: list) -> None:
    """Spectral wave height H_m0 at the first gauge of each (c0, dp) run against the most resolved
    run's (smallest dp, then largest c0), over the cost of each run in particle-steps (particles
    times steps; wall seconds = particle-steps x ns per particle-step, free of the machine's load,
    which changes the wall seconds of runs that shared the cores); the cheapest setting within 5 %
    of it is named. The thesis wave breaks, and behind the break the gauges see an irregular train whose zero
    up-crossings count noise (a mean period of half the piston's at dp 0.04): H_m0 counts no
    crossings. The zero up-crossing mean height and period are listed beside it."""
    pts, unstable = [], []
    for r in runs:
        v = r.manifest["parameters"]
        if r.manifest["status"] != "completed":
            unstable.append(f"c0 {v['c0']:g}, dp {v['dp']:g}: {r.manifest['status']} ({r.manifest.get('message') or ''})")
            continue
        g = _gauges(r)
        hm0 = _spectral_height(r, g[0]) if g else None
        if hm0 is not None:
            st = _stats(r, g[0])
            pts.append((r.manifest["particles"]["total"] * r.manifest["steps"], hm0, v["c0"], v["dp"],
                        st.H_mean if st is not None and st.n_waves else float("nan"),
                        st.T_mean if st is not None and st.n_waves else float("nan"), r.manifest["threads"],
                        r.manifest["wall_seconds_step_loop"], r.manifest["ns_per_particle_step"] or float("nan")))
    if unstable:
        sec.notes.append("Runtime against error, runs that did not complete: " + "; ".join(unstable) + ".")
    if len(pts) < 2:
        return
    ref = min(pts, key=lambda p: (p[3], -p[2]))  # the most resolved: smallest dp, then largest c0
    rows, fig = [], plt.figure(figsize=(5.5, 3.8))
    ax = fig.add_subplot(111)
    for cost, H, c0, dp, h_zc, t_zc, threads, wall, ns in sorted(pts):
        err = abs(H / ref[1] - 1)
        rows.append([f"{c0:g}", f"{dp:g}", f"{cost / 1e9:.2f}", f"{wall:.0f}", threads, f"{ns:.0f}", f"{H:.4f}",
                     f"{100 * err:.1f}", f"{h_zc:.4f}", f"{t_zc:.3f}"])
        if (c0, dp) != ref[2:4]:
            ax.plot(cost, max(err, 1e-4), "o", color="C0")
            ax.annotate(f"c0 {c0:g}, dp {dp:g}", (cost, max(err, 1e-4)), fontsize=6)
    ok = [p for p in pts if abs(p[1] / ref[1] - 1) <= 0.05]
    cheapest = min(ok, key=lambda p: p[0])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("particle-steps (particles x steps)")
    ax.set_ylabel("|H_m0 / H_m0,ref - 1| at the first gauge")
    _finish(fig, ax, sec, report, "wavemaker_runtime_error.png",
            f"Thesis flume (damping zone, {max(r.manifest['parameters']['t_end'] for r in runs):g} s, SPH): "
            f"wave-height error against the most resolved run "
            f"(c0 {ref[2]:g}, dp {ref[3]:g}) over the cost in particle-steps, one point per (c0, dp).")
    sec.tables.append(Table("Runtime against error (first gauge)", ["c0 [m/s]", "dp [m]", "particle-steps [1e9]",
                                                                    "wall s", "threads", "ns/particle/step",
                                                                    "H_m0 [m]", "error %", "zero-crossing H [m]",
                                                                    "zero-crossing T [s]"], rows))
    sec.notes.append("The reference here is the most resolved run, not an answer: at fixed alpha the artificial "
                     "viscosity alpha c0 h / 8 grows with c0, so the finest dp at the largest c0 is also the "
                     "most damped point of the grid, and errors against it measure the grid's sensitivity to c0 "
                     "as much as its convergence.")
    sec.notes.append(f"Cheapest setting within 5 % of the most resolved run's wave height: c0 = {cheapest[2]:g} m/s, "
                     f"dp = {cheapest[3]:g} m ({cheapest[0] / 1e9:.2f}e9 particle-steps, {cheapest[7]:.0f} s, against "
                     f"{ref[0] / 1e9:.2f}e9, {ref[7]:.0f} s).")


def _stroke(r) -> float:
    """Piston stroke of a run from its parameters (Biesel from the target height when given)."""
    from ..cases import get_case

    return float(get_case(r.manifest["case"]).stroke(r.manifest["parameters"]))


__all__ = ["wavemaker"]
