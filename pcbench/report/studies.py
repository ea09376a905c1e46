"""Per-study analysis: read run folders, make figures, tables and acceptance verdicts.

Each function takes the results folder and the report folder and returns a Section, or None when
the study has no runs. A new study is one more function decorated with @register_study (here or
in another module of pcbench.report).
"""
from __future__ import annotations

import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..analysis.front import EXPERIMENTS, front_comparison, front_error_summary, normalised_front  # noqa: E402
from ..analysis.pareto import cheapest_within  # noqa: E402
from ..methods.mps import PARAMS as MPS_PARAMS  # noqa: E402
from ..reference import load_reference  # noqa: E402
from ..runner import load  # noqa: E402
from .model import Figure, Section, Table, Threshold  # noqa: E402
from .registry import register_study  # noqa: E402
from .where import host, slurm_job_id  # noqa: E402

FRONT_LIMIT = 0.15       # acceptance: front within 15 % of Martin & Moyce, T in [1.5, 3]
DENSITY_LIMIT = 0.03


def _finish(fig, axes, sec: Section, report: Path, name: str, caption: str, legend_size: int = 7) -> None:
    """Grid and legend on every axis, save the figure as report/name and list it in the section."""
    for ax in np.atleast_1d(axes).ravel():
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[1]:   # an axis of unlabelled lines gets no empty legend
            ax.legend(fontsize=legend_size)
    fig.tight_layout()
    fig.savefig(report / name, dpi=110)
    plt.close(fig)
    sec.figures.append(Figure(name, caption))


def _front_axes(ax) -> None:
    ax.set_xlabel("T = t sqrt(2g/L)")
    ax.set_ylabel("Z = z/L")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4.2)


def _runs_under(folder: Path) -> list:
    return [load(p.parent) for p in sorted(folder.glob("**/manifest.json"))]


def run_summary(r) -> dict:
    m = r.manifest
    return {"run": str(r.out), "case": m["case"], "method": m["method"],
            "status": m["status"], "particles": m["particles"]["total"], "fluid": m["particles"]["fluid"],
            "steps": m["steps"], "threads": m["threads"], "wall_s": m["wall_seconds_step_loop"],
            "ns_per_particle_step": m["ns_per_particle_step"], "version": m["pcbench_version"],
            "commit": m.get("git_commit"), "started": m.get("started"), "machine": m.get("machine", {}),
            "host": host(m), "slurm_job": slurm_job_id(r.out, m)}


def _label(r) -> str:
    v = r.manifest["parameters"]
    if r.manifest["method"] == "mps":
        cfl, default = v.get("cfl"), MPS_PARAMS["cfl"].default
        lab = "MPS" if cfl in (None, default) else f"MPS cfl {cfl:g}"
        if v.get("scheme", "standard") != "standard":  # a preset beside the standard scheme (methods/mps.py)
            lab += f" [{v['scheme']}]"
        return lab
    lab = f"{r.manifest['method'].upper()}-{v.get('wall', '').upper()}"
    if v.get("collision_a", 0) > 0:
        lab += f" coll({v['collision_a']:g},{v['collision_b']:g})"
    if v.get("scheme", "thesis") != "thesis":  # a preset of pair terms beside the thesis' (methods/sph.py)
        lab += f" [{v['scheme']}]"
    return lab


def _plot_experiments(ax):
    prov = []
    for exp, fname in EXPERIMENTS.items():
        ref = load_reference(fname)
        ax.plot(ref.data["T"], ref.data["Z"], "o" if "martin" in exp else "s", mfc="none", color="k",
                label=exp.replace("_", " "))
        prov.append(f"{fname}: {ref.source}")
    return prov


def _front_metrics(r, L, g):
    out = {}
    for exp in EXPERIMENTS:
        out[exp] = front_error_summary(r.timeseries, L, g, exp)
    return out


@register_study
def dambreak_kinematics(results: Path, report: Path) -> Section | None:
    runs = _runs_under(results / "dambreak_kinematics")
    if not runs:
        return None
    sec = Section("dambreak_kinematics", "Dam break: kinematics (thesis 3.1, 4.2)",
                  "Front tip Z = z/L against T = t sqrt(2g/L) for each method and wall treatment, "
                  "against Martin & Moyce (1952) and Koshizuka & Oka (1996); particle snapshots; "
                  "the fluid-wall gap where the run records it.")
    fig, ax = plt.subplots(figsize=(6, 4))
    sec.provenance = _plot_experiments(ax)
    rows = []
    for r in runs:
        v = r.manifest["parameters"]
        L, g = v["column_width"], v["g"]
        nf = normalised_front(r.timeseries, L, g)
        ax.plot(nf["T"], nf["Z"], label=_label(r))
        met = _front_metrics(r, L, g)
        mm = met["martin_moyce_1952"]
        gap = [c for c in r.timeseries.columns if c.startswith("gap_")]
        gap_txt = ", ".join(f"{c[4:]} {r.timeseries[c].mean() / v['dp']:.2f} dp" for c in gap) or "not recorded"
        rows.append([_label(r), r.manifest["particles"]["fluid"], f"{100 * mm['max_abs_rel_error']:.1f}",
                     f"{100 * mm['max_abs_rel_error_early']:.1f}",
                     f"{100 * met['koshizuka_oka_1996']['max_abs_rel_error']:.1f}",
                     f"{100 * r.timeseries['max_density_error'].max():.2f}", gap_txt,
                     f"{r.manifest['wall_seconds_step_loop']:.1f}"])
        if mm["points"]:
            sec.thresholds.append(Threshold(f"{_label(r)}: front max |error| vs Martin & Moyce, T in [1.5, 3]",
                                            mm["max_abs_rel_error"], FRONT_LIMIT))
        if r.manifest["method"] == "sph":  # MPS keeps rho = rho0 (incompressible): not a measure there
            sec.thresholds.append(Threshold(f"{_label(r)}: max density error",
                                            float(r.timeseries["max_density_error"].max()), DENSITY_LIMIT))
        sec.runs.append(run_summary(r))
    _front_axes(ax)
    _finish(fig, ax, sec, report, "dambreak_front.png", "Surge front against the experiments (thesis Fig. 15, 30).", 8)
    sec.tables.append(Table("Front error (%, max |Z_sim - Z_exp| / Z_exp at the experiment's points)",
                            ["run", "fluid particles", "vs M&M, T in [1.5, 3]", "vs M&M, T < 1.5 (gate)",
                             "vs K&O, T in [1.5, 3]", "max density error %", "gap (mean)", "wall s"], rows))
    sec.notes.append("Thesis: DBC leaves a gap of about re between fluid and wall; Adami removes it "
                     "(Fig. 27-28). The experiment's early phase (T < 1.5) is slowed by the gate lift; "
                     "that error is reported, not gated.")
    # snapshots side by side
    times = [0.2, 0.4, 0.8]
    snaps = {}
    for r in runs:
        got = {}
        for s in r.snapshots():
            for t in times:
                if abs(s["t"] - t) < 1e-6:
                    got[t] = s
        snaps[_label(r)] = got
    times = [t for t in times if all(t in g for g in snaps.values())]
    if times:
        fig, axes = plt.subplots(len(times), len(runs), figsize=(3.2 * len(runs), 2.2 * len(times)),
                                 squeeze=False)
        for j, r in enumerate(runs):
            v = r.manifest["parameters"]
            for i, t in enumerate(times):
                s = snaps[_label(r)][t]
                a = axes[i][j]
                fl = s["kind"] == 0
                a.scatter(s["x"][~fl], s["y"][~fl], s=0.5, c="0.6")
                sc = a.scatter(s["x"][fl], s["y"][fl], s=0.5, c=s["p"][fl], cmap="viridis", vmin=0,
                               vmax=v["rho0"] * v["g"] * v["column_height"])
                a.set_aspect("equal")
                a.set_xlim(-0.02, v["tank_length"] + 0.02)
                a.set_ylim(-0.02, v["column_height"] * 1.1)
                a.set_title(f"{_label(r)}  t = {t:.1f} s", fontsize=8)
                a.tick_params(labelsize=6)
        fig.colorbar(sc, ax=axes, shrink=0.6, label="p [Pa]")
        fig.savefig(report / "dambreak_snapshots.png", dpi=110)
        plt.close(fig)
        sec.figures.append(Figure("dambreak_snapshots.png",
                                  "Snapshots at " + ", ".join(f"{t} s" for t in times) +
                                  " (thesis Fig. 16, 27), coloured by pressure."))
    return sec


VISC_KEY = {"sph": "alpha", "mps": "nu"}
THESIS_BEST = {"sph": "alpha between 1.08e-1 and 3e-1", "mps": "nu = 1e-3"}


def _model(r) -> tuple[str, str]:
    """(method, scheme) of a run, the scheme empty for the thesis' (SPH thesis, MPS standard)."""
    scheme = r.manifest["parameters"].get("scheme") or ""
    return r.manifest["method"], "" if scheme in ("thesis", "standard") else scheme


def _model_name(model: tuple[str, str]) -> str:
    """'MPS' or 'MPS [weakly_compressible]': the method and, beside the thesis', its scheme."""
    return model[0].upper() + (f" [{model[1]}]" if model[1] else "")


@register_study
def viscosity_sweep(results: Path, report: Path) -> Section | None:
    runs = _runs_under(results / "viscosity_sweep")
    if not runs:
        return None
    sec = Section("viscosity_sweep", "Viscosity sweep (thesis Table 2, Fig. 15)",
                  "Dam-break front for five viscosities per method and scheme; the equivalent viscosity of "
                  "eq 25, nu = alpha c0 h / 8, beside each SPH run; best match to Martin & Moyce.")
    models = sorted({_model(r) for r in runs})
    fig, axes = plt.subplots(1, len(models), figsize=(5.5 * len(models), 4), squeeze=False)
    rows = []
    for k, (meth, scheme) in enumerate(models):
        name = _model_name((meth, scheme))
        ax = axes[0][k]
        sec.provenance = _plot_experiments(ax)
        mr = sorted([r for r in runs if _model(r) == (meth, scheme)],
                    key=lambda r: r.manifest["parameters"][VISC_KEY[meth]])
        best = None
        for r in mr:
            v = r.manifest["parameters"]
            L, g = v["column_width"], v["g"]
            val = v[VISC_KEY[meth]]
            nf = normalised_front(r.timeseries, L, g)
            ax.plot(nf["T"], nf["Z"], label=f"{VISC_KEY[meth]} = {val:g}")
            met = _front_metrics(r, L, g)
            rms = met["martin_moyce_1952"]["rms_rel_error"]
            nu_eq = val * v["c0"] * v["h_factor"] * v["dp"] / 8 if meth == "sph" else val
            rows.append([name, f"{val:g}", f"{nu_eq:.3g}", f"{100 * met['martin_moyce_1952']['max_abs_rel_error']:.1f}",
                         f"{100 * rms:.1f}", f"{100 * met['koshizuka_oka_1996']['max_abs_rel_error']:.1f}",
                         r.manifest["status"], f"{r.manifest['wall_seconds_step_loop']:.1f}"])
            if best is None or rms < best[1]:
                best = (val, rms)
            sec.runs.append(run_summary(r))
        ax.set_title(name)
        _front_axes(ax)
        if best:
            thesis = f"; thesis: {THESIS_BEST[meth]}" if not scheme else ""
            sec.notes.append(f"{name}: best match to Martin & Moyce (rms over T in [1.5, 3]) at "
                             f"{VISC_KEY[meth]} = {best[0]:g} ({100 * best[1]:.1f} %){thesis}.")
            sec.thresholds.append(Threshold(f"{name} best-match front rms error vs Martin & Moyce",
                                            best[1], FRONT_LIMIT))
    _finish(fig, axes, sec, report, "viscosity_sweep.png", "Front for each viscosity (thesis Fig. 15).")
    sec.tables.append(Table("Viscosity sweep (front errors in %)",
                            ["method", "viscosity", "nu equivalent (eq 25) [m^2/s]", "max err M&M",
                             "rms err M&M", "max err K&O", "status", "wall s"], rows))
    return sec


@register_study
def efficiency(results: Path, report: Path) -> Section | None:
    folder = results / "efficiency"
    bench_file = folder / "bench.json"
    acc = _runs_under(folder / "accuracy")
    if not bench_file.exists() and not acc:
        return None
    sec = Section("efficiency", "Efficiency (thesis 3.3, Fig. 22-23)",
                  "Cost per particle per step of the step loop (`pcbench bench`, median of repeats) "
                  "and the dam-break front error against the wall time that bought it.")
    if bench_file.exists():
        rows = json.loads(bench_file.read_text())
        fig, ax = plt.subplots(figsize=(5.5, 3.8))
        for key in sorted({(r["method"], r["wall"], r["threads"]) for r in rows}):
            rr = sorted([r for r in rows if (r["method"], r["wall"], r["threads"]) == key],
                        key=lambda r: r["particles"])
            ax.plot([r["particles"] for r in rr], [r["ns_per_particle_step"] for r in rr], "o-",
                    label=f"{key[0]}-{key[1]} {key[2]} thr")
        ax.set_xscale("log")
        ax.set_xlabel("particles")
        ax.set_ylabel("ns per particle per step")
        _finish(fig, ax, sec, report, "efficiency_cost.png", "Cost per particle-step against size (thesis Fig. 22).", 8)
        one = [r for r in rows if r["threads"] == 1 and r["method"] == "sph"]
        if one:
            worst = max(one, key=lambda r: r["ns_per_particle_step"])
            sec.thresholds.append(Threshold(
                f"1-thread cost, {worst['method']}-{worst['wall']} {worst['particles']} particles, ns/particle/step "
                "(DualSPHysics CPU: about 680)", worst["ns_per_particle_step"], 680.0))
        sec.tables.append(Table("pcbench bench", ["method", "wall", "particles", "threads", "steps",
                                                  "ns/particle/step", "parallel efficiency"],
                                [[r["method"], r["wall"], r["particles"], r["threads"], r["steps"],
                                  f"{r['ns_per_particle_step']:.1f}",
                                  f"{100 * r['parallel_efficiency']:.0f} %" if "parallel_efficiency" in r else ""]
                                 for r in rows]))
    if acc:
        fig, ax = plt.subplots(figsize=(5.5, 3.8))
        rows = []
        for model in sorted({_model(r) for r in acc}):
            name = _model_name(model)
            pts = []
            for r in sorted([r for r in acc if _model(r) == model],
                            key=lambda r: r.manifest["particles"]["fluid"]):
                v = r.manifest["parameters"]
                s = front_error_summary(r.timeseries, v["column_width"], v["g"], "martin_moyce_1952")
                pts.append((r.manifest["wall_seconds_step_loop"], s["rms_rel_error"], v["dp"]))
                rows.append([name, f"{v['dp']:g}", r.manifest["particles"]["fluid"],
                             f"{r.manifest['wall_seconds_step_loop']:.2f}", f"{100 * s['rms_rel_error']:.2f}",
                             f"{100 * s['max_abs_rel_error']:.2f}"])
                sec.runs.append(run_summary(r))
            ax.plot([p[0] for p in pts], [100 * p[1] for p in pts], "o-", label=name)
            k = cheapest_within([p[0] for p in pts], [p[1] for p in pts], rel=0.05)
            sec.notes.append(f"{name}: the cheapest run within 5 % (relative) of its best front rms "
                             f"error is dp {pts[k][2]:g} ({pts[k][0]:.2f} s, {100 * pts[k][1]:.2f} %).")
        # acceptance: each MPS scheme's time to solution no worse than SPH's (thesis scheme) at the same dp
        wall = {(_model(r), r.manifest["parameters"]["dp"]): r.manifest["wall_seconds_step_loop"] for r in acc}
        for (model, dp), w in sorted(wall.items()):
            if model[0] == "mps" and (("sph", ""), dp) in wall:
                sec.thresholds.append(Threshold(f"{_model_name(model)} / SPH wall seconds to T = 3, dp = {dp:g}",
                                                w / wall[(("sph", ""), dp)], 1.0))
        ax.set_xscale("log")
        ax.set_xlabel("wall seconds of the step loop")
        ax.set_ylabel("front rms error vs Martin & Moyce [%]")
        _finish(fig, ax, sec, report, "efficiency_pareto.png", "Front error against runtime (thesis Fig. 23).", 8)
        sec.tables.append(Table("Accuracy against cost", ["method", "dp [m]", "fluid particles", "wall s",
                                                          "rms err %", "max err %"], rows))
    return sec


HYDRO_LIMIT = 0.02      # acceptance: mid-bottom wall pressure within 2 % of rho g h


@register_study
def hydrostatic(results: Path, report: Path) -> Section | None:
    runs = _runs_under(results / "hydrostatic")
    if not runs:
        return None
    sec = Section("hydrostatic", "Hydrostatic tank (thesis 4.1, Fig. 24-26)",
                  "Water at rest: the mid-bottom wall pressure, read directly from the wall "
                  "particles (SPH wall probe at the face; MPS wall particle), against rho g h over "
                  "time; particles through the walls; the fluid-wall gap.")
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    rows = []
    for r in runs:
        v = r.manifest["parameters"]
        ts = r.timeseries
        rgh = v["rho0"] * v["g"] * v["depth"]
        p = ts["P_bottom"]  # wall probe at the mid-bottom face (default probe of the case)
        ax.plot(ts["t"], p / rgh, label=_label(r), lw=0.8)
        late = ts["t"] >= ts["t"].iloc[-1] - 0.5
        err = float(p[late].mean() / rgh - 1.0)
        crossed = int(ts["crossed_walls"].max())
        gap = float(ts["gap_bottom"][late].mean() / v["dp"]) if "gap_bottom" in ts else float("nan")
        rows.append([_label(r), f"{v['dp']:g}", f"{100 * err:+.2f}", f"{100 * float(p[late].std() / rgh):.2f}",
                     crossed, f"{gap:+.3f}", r.manifest["status"]])
        if r.manifest["method"] == "mps" or v.get("wall") == "adami" and v.get("collision_a", 0) > 0:
            sec.thresholds.append(Threshold(f"{_label(r)}: |wall pressure / rho g h - 1|, last 0.5 s", abs(err), HYDRO_LIMIT))
            sec.thresholds.append(Threshold(f"{_label(r)}: fluid particles through walls", crossed, 0.5))
        sec.runs.append(run_summary(r))
    ax.axhline(1.0, color="k", lw=0.6)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("p / (rho g h), mid-bottom wall")
    ax.set_ylim(0.5, 1.5)
    _finish(fig, ax, sec, report, "hydrostatic_pressure.png", "Mid-bottom wall pressure over time (thesis Fig. 26).", 7)
    sec.tables.append(Table("Settled wall pressure (last 0.5 s)", ["run", "dp", "error %", "std %",
                                                                   "through walls", "bottom gap / dp", "status"], rows))
    sec.notes.append("Thesis: with DBC the wall particle pressure cannot be read as the load; Adami with the "
                     "collision model reads it directly and keeps every particle inside (Fig. 24, 26).")
    return sec


@register_study
def collision_sensitivity(results: Path, report: Path) -> Section | None:
    runs = _runs_under(results / "collision_sensitivity")
    if not runs:
        return None
    sec = Section("collision_sensitivity", "Collision sensitivity (thesis Table 3, Fig. 32)",
                  "Pressure at P = (2.5L, 0.25L) on the right wall of the dam-break pressure set-up for "
                  "DBC (case 1) and Adami with four collision settings (cases 2-5).")
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    rows = []
    for r in sorted(runs, key=lambda r: str(r.out)):
        v = r.manifest["parameters"]
        ts = r.timeseries
        L = v["column_width"]
        tn = ts["t"] * np.sqrt(v["g"] / L)
        pn = ts["P"] / (v["rho0"] * v["g"] * L)
        name = Path(r.out).name
        ax.plot(tn, pn, lw=0.7, label=f"{name}: {_label(r)}")
        hit = np.flatnonzero(pn.to_numpy() > 0.1)
        t_imp = float(tn.iloc[hit[0]]) if hit.size else float("nan")
        rows.append([name, _label(r), f"{t_imp:.3f}", f"{float(pn.max()):.3f}", f"{float(tn.iloc[int(pn.to_numpy().argmax())]):.3f}",
                     f"{float(pn[tn > t_imp].min()) if hit.size else float('nan'):.3f}",
                     int(ts["crossed_walls"].max()) if "crossed_walls" in ts else "", r.manifest["status"]])
        sec.thresholds.append(Threshold(f"{name}: fluid particles through walls",
                                        int(ts["crossed_walls"].max()) if "crossed_walls" in ts else float("nan"), 0.5))
        sec.runs.append(run_summary(r))
    ax.set_xlabel("t sqrt(g/L)")
    ax.set_ylabel("p / (rho g L) at P")
    _finish(fig, ax, sec, report, "collision_pressure.png", "Pressure at P for the Table 3 cases (thesis Fig. 32).", 7)
    sec.tables.append(Table("Impact at P (normalised)", ["case", "run", "first impact (p > 0.1)", "peak",
                                                        "peak time", "min after impact", "through walls", "status"], rows))
    sec.notes.append("Thesis: a higher restitution b lowers the minimum pressure of the first impact, a lower b "
                     "shifts the peak slightly later; a = 0.80-0.92 with b = 0.20 keeps the overall pressure history.")
    return sec


BUCHNER_LEVEL = 0.25   # first impact: pstar above the experiment's pre-impact noise (max 0.163)


def _first_crossing(t, p, level):
    i = int(np.argmax(p > level))
    return float(t[i]) if p[i] > level else float("nan")


@register_study
def buchner_pressure(results: Path, report: Path) -> Section | None:
    runs = _runs_under(results / "buchner_pressure")
    if not runs:
        return None
    ref = load_reference("dambreak_pressure_buchner_2002_p1")
    d = ref.data.sort_values("tstar")
    sec = Section("buchner_pressure", "Dam-break impact pressure at P1 vs Buchner (2002)",
                  "Pressure at P1 on the downstream wall, tstar = t sqrt(g/H), pstar = p/(rho g H); first "
                  "impact time and the time mean over tstar in [3, 5], read at the sensor centre 0.16 m and at "
                  "0.2 H = 0.12 m (where PySPH, which carries this curve, and Proteus compare it). At 0.16 m "
                  "the simulation stays near 0.3: converged in dp and consistent with the inflow momentum "
                  "flux (tests/test_walls.py).", provenance=[f"{ref.name}: {line}" for line in ref.provenance])
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    ax.plot(d["tstar"], d["pstar"], "o", mfc="none", color="k", ms=3, label="Buchner 2002 (experiment)")
    t_exp = _first_crossing(d["tstar"].to_numpy(), d["pstar"].to_numpy(), BUCHNER_LEVEL)
    win = (d["tstar"] >= 3.0) & (d["tstar"] <= 5.0)
    mean_exp = float(d["pstar"][win].mean())
    rows = []
    for r in runs:
        v = r.manifest["parameters"]
        H = v["column_height"]
        ts = r.timeseries
        tstar = ts["t"].to_numpy() * np.sqrt(v["g"] / H)
        pstar = ts["P1"].to_numpy() / (v["rho0"] * v["g"] * H)
        ax.plot(tstar, pstar, lw=0.7, label=_label(r))
        t_sim = _first_crossing(tstar, pstar, BUCHNER_LEVEL)
        # time mean over every output row in the window (the signal carries acoustic noise)
        sim_win = (tstar >= 3.0) & (tstar <= 5.0)
        mean_sim = float(pstar[sim_win].mean()) if tstar[-1] >= 5.0 else float("nan")
        mean_02h = float("nan")
        if "P1_02H" in ts and tstar[-1] >= 5.0:
            mean_02h = float(ts["P1_02H"].to_numpy()[sim_win].mean() / (v["rho0"] * v["g"] * H))
        rows.append([_label(r), f"{v['dp']:g}", f"{t_sim:.3f}", f"{t_exp:.3f}", f"{mean_sim:.3f}",
                     f"{mean_02h:.3f}", f"{mean_exp:.3f}", r.manifest["status"]])
        sec.thresholds.append(Threshold(f"{_label(r)}: |first impact time / experiment - 1|", abs(t_sim / t_exp - 1), 0.05))
        sec.thresholds.append(Threshold(f"{_label(r)}: |mean pstar [3, 5] at 0.16 m / experiment - 1|", abs(mean_sim / mean_exp - 1), 0.20))
        sec.thresholds.append(Threshold(f"{_label(r)}: |mean pstar [3, 5] at 0.2 H / experiment - 1|", abs(mean_02h / mean_exp - 1), 0.20))
        sec.runs.append(run_summary(r))
    ax.set_xlabel("t sqrt(g/H)")
    ax.set_ylabel("p / (rho g H) at P1")
    ax.set_xlim(0, 7)
    ax.set_ylim(-0.5, 2.0)
    _finish(fig, ax, sec, report, "buchner_p1.png", "P1 pressure against the experiment.", 7)
    sec.tables.append(Table("P1 impact", ["run", "dp", "first impact tstar", "experiment",
                                          "mean pstar [3,5] at 0.16 m", "at 0.2 H = 0.12 m",
                                          "experiment", "status"], rows))
    _buchner_wall_load(runs, sec, report, mean_exp)
    return sec


def _buchner_runup_shapes(runs, sec: Section, report: Path, tstar: float = 4.0) -> None:
    """The run-up on the downstream wall at the snapshot nearest to t sqrt(g/H) = tstar, every run."""
    picks = []
    for r in runs:
        v = r.manifest["parameters"]
        t_want = tstar * np.sqrt(v["column_height"] / v["g"])
        best = min(r.snapshots(), key=lambda snap: abs(snap["t"] - t_want), default=None)
        if best is not None and abs(best["t"] - t_want) < 0.1 * t_want:
            picks.append((r, best))
    if not picks:
        return
    ncol = min(3, len(picks))
    nrow = -(-len(picks) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.4 * ncol, 2.9 * nrow), squeeze=False)
    for a in axes.ravel()[len(picks):]:
        a.axis("off")
    for a, (r, snap) in zip(axes.ravel(), picks):
        v = r.manifest["parameters"]
        L, H = v["tank_length"], v["column_height"]
        near = snap["x"] > L - 1.2
        fl, wall = near & (snap["kind"] == 0), near & ((snap["kind"] == 1) | (snap["kind"] == 2))
        a.scatter(snap["x"][wall], snap["y"][wall], s=0.3, c="0.7")
        sc = a.scatter(snap["x"][fl], snap["y"][fl], s=0.6, c=snap["p"][fl] / (v["rho0"] * v["g"] * H),
                       cmap="viridis", vmin=0, vmax=1.0)
        a.set_xlim(L - 1.2, L + 0.1)
        a.set_ylim(-0.05, 2.0)
        a.set_aspect("equal")
        a.set_title(f"{_label(r)} dp {v['dp']:g}, t sqrt(g/H) = {snap['t'] * np.sqrt(v['g'] / H):.2f}", fontsize=7)
        fig.colorbar(sc, ax=a, shrink=0.7, label="p / (rho g H)")
    fig.tight_layout()
    fig.savefig(report / "buchner_runup.png", dpi=110)
    plt.close(fig)
    sec.figures.append(Figure("buchner_runup.png", f"Run-up on the downstream wall near t sqrt(g/H) = {tstar:g}, "
                                                   "particles coloured by pressure, every model and resolution."))


def _buchner_wall_load(runs, sec: Section, report: Path, mean_exp: float) -> None:
    """The run-up's wall load against the momentum balance of the control volume between the
    control section and the wall, the inflow against Ritter, the energy the scheme lost before
    the front met the wall, and the wall pressure profile (pcbench.analysis.momentum)."""
    from ..analysis.momentum import runup_summary

    done = [r for r in runs if "cv_flux" in r.timeseries and r.manifest["status"] == "completed"]
    if not done:
        return
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    rows, by_dp = [], {}
    for r in done:
        v = r.manifest["parameters"]
        H, T = v["column_height"], np.sqrt(v["column_height"] / v["g"])
        if r.timeseries["t"].iloc[-1] < 5.0 * T:
            continue
        m = runup_summary(r.timeseries, v, 3.0 * T, 5.0 * T)
        by_dp.setdefault(v["dp"], []).append((r, m["wall_load"]))
        pair = f"{m['wall_force_sensor']:.0f}" if np.isfinite(m["wall_force_sensor"]) else "-"
        rows.append([_label(r), f"{v['dp']:g}", f"{m['wall_force_pressure']:.0f}", pair, f"{m['wall_force_collision']:.0f}",
                     f"{m['wall_load']:.0f}", f"{m['balance']:.0f}", f"{m['ratio_load']:.3f}",
                     f"{m['depth']:.3f} / {m['depth_ritter']:.3f}", f"{m['velocity']:.2f} / {m['velocity_ritter']:.2f}",
                     f"{m['runup']:.2f}", f"{100 * m['energy_loss']:.1f}"])
        sec.thresholds.append(Threshold(f"{_label(r)} dp {v['dp']:g}: |wall load / control-volume balance - 1|",
                                        abs(m["ratio_load"] - 1.0), 0.10))
        if m["profile_y"].size:
            ax.plot(m["profile_p"] / (v["rho0"] * v["g"] * H), m["profile_y"] / H, ".-", lw=0.8, ms=3,
                    label=f"{_label(r)} dp {v['dp']:g}")
    if not rows:
        plt.close(fig)
        return
    _buchner_runup_shapes(done, sec, report)
    ax.plot([mean_exp], [0.16 / 0.6], "ks", mfc="none", label="Buchner 2002, P1 (0.16 m)")
    ax.set_xlabel("time-mean p / (rho g H), t sqrt(g/H) in [3, 5]")
    ax.set_ylabel("height on the wall y / H")
    ax.set_ylim(0, 1.0)
    ax.set_xlim(-0.1, 1.5)
    _finish(fig, ax, sec, report, "buchner_wall_profile.png",
            "Downstream-wall pressure profile, time mean over the run-up plateau, every model (axis cut at "
            "1.5: the DBC wall particles' own pressure, 6 to 12 rho g H low on the wall at dp 0.02, is not "
            "the load; the force sensor in the table is).")
    sec.tables.append(Table(
        "Run-up wall load, t sqrt(g/H) in [3, 5] (N/m): the first-layer pressure integral; the force "
        "sensor (SPH: the fluid's pair forces on every layer of the wall, eq 23-24; MPS has none, its "
        "pressure gradient acting on pressure differences); the collision model's share (the impulse it "
        "takes from the fluid into the wall, not seen by either); the load = sensor (SPH) or pressure "
        "(MPS) plus collision, against the control-volume balance flux - dM/dt at the control section "
        "(ratio = load / balance); inflow depth and velocity "
        "against Ritter; mean run-up height; energy lost before the front met the wall (% of the potential "
        "energy released)",
        ["run", "dp", "pressure", "force sensor", "collision", "load", "balance", "ratio", "depth / Ritter (m)",
         "velocity / Ritter (m/s)", "run-up (m)", "energy lost (%)"], rows))
    # each MPS scheme's load (at the default Courant number) against the thesis' SPH-Adami at the same dp
    cfl_default = MPS_PARAMS["cfl"].default
    for dp, loads in sorted(by_dp.items()):
        sph = next((f for r, f in loads if _model(r) == ("sph", "") and r.manifest["parameters"].get("wall") == "adami"),
                   None)
        for r, load in loads:
            if sph and _model(r)[0] == "mps" and r.manifest["parameters"].get("cfl", cfl_default) == cfl_default:
                sec.thresholds.append(Threshold(f"dp {dp:g}: |{_model_name(_model(r))} wall load / SPH-Adami wall load - 1|",
                                                abs(load / sph - 1.0), 0.10))


