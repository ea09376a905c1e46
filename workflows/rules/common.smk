# Helpers shared by the study files: a study is a case, common --set values and named
# variants (method + their own --set values); each variant is one run folder.
import shlex

REPORT_INPUTS = []  # every study's rules file appends its run outputs; the report rule needs them all

def set_args(*dicts):
    """--set arguments for pcbench from one or more parameter dicts (later ones win)."""
    merged = {}
    for d in dicts:
        merged.update(d or {})
    if not merged:
        return ""
    return "--set " + " ".join(shlex.quote(f"{k}={v}") for k, v in merged.items())


def study(name):
    return STUDIES.get(name, {})


def variant_method(st):
    return lambda w: st["variants"][w.variant].get("method", "sph")


def variant_case(st, default):
    """The case of a variant: its own `case` key, else the study's."""
    return lambda w: st["variants"][w.variant].get("case", default)


def run_shell(case=None):
    """Shell command of a study's runs, one pcbench run per variant folder (case=None: the rule's
    params.case, for studies whose variants run several cases). --overwrite: snakemake removes the
    manifest (the rule's output) before a rerun, but the folder keeps the old run's other outputs,
    which pcbench otherwise refuses to replace."""
    case = case or "{params.case}"
    return (f"pcbench run {case} --quiet --overwrite --method {{params.method}} {{params.sets}} "
            "--out $(dirname {output}) > {log} 2>&1")


def variant_sets(st):
    return lambda w: set_args(st.get("set"), st["variants"][w.variant].get("set"), {"threads": config.get("threads", 2)})


def variant_outputs(key, st):
    """Run outputs of a variant study, also registered as inputs of the report."""
    outs = [f"{R}/{key}/{v}/manifest.json" for v in st.get("variants", {})]
    REPORT_INPUTS.extend(outs)
    return outs



def scheme_folders(methods, schemes):
    """(folder, method, scheme or None) of each method: one folder per entry of the method's
    optional list in `schemes` ({method: [scheme, ...]}), named METHOD-SCHEME, else one (METHOD)."""
    out = []
    for m in methods:
        listed = (schemes or {}).get(m)
        out += [(m, m, None)] if not listed else [(f"{m}-{s}", m, s) for s in listed]
    return out
