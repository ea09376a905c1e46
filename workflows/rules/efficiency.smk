# Efficiency (thesis 3.3, Fig. 22-23): `pcbench bench` for cost per particle-step, and dam-break
# runs at several resolutions for front error against wall time.
EFF = study("efficiency")


rule efficiency_bench:
    output:
        f"{R}/efficiency/bench.json",
    log:
        f"{R}/logs/efficiency/bench.log",
    threads: max(EFF.get("bench", {}).get("threads", [1]))
    params:
        sizes=",".join(str(s) for s in EFF.get("bench", {}).get("sizes", [1])),
        threads=",".join(str(t) for t in EFF.get("bench", {}).get("threads", [1])),
        repeats=EFF.get("bench", {}).get("repeats", 3),
        methods=",".join(EFF.get("bench", {}).get("methods", ["sph"])),
    conda:
        "../envs/pcbench.yaml"
    shell:
        "pcbench bench --method {params.methods} --sizes {params.sizes} --threads {params.threads} "
        "--repeats {params.repeats} --json {output} > {log} 2>&1"


# accuracy.schemes {method: [scheme, ...]}: one folder per scheme (METHOD-SCHEME), else METHOD
EFF_MODEL = {
    f: (m, sc)
    for f, m, sc in scheme_folders(EFF.get("accuracy", {}).get("methods", ["sph"]),
                                   EFF.get("accuracy", {}).get("schemes"))
}


rule efficiency_accuracy_run:
    output:
        f"{R}/efficiency/accuracy/{{model}}/dp{{dp}}/manifest.json",
    log:
        f"{R}/logs/efficiency/accuracy-{{model}}-{{dp}}.log",
    threads: config.get("threads", 2)
    params:
        method=lambda w: EFF_MODEL[w.model][0],
        sets=lambda w: set_args(
            EFF["accuracy"].get("set"),
            {"scheme": EFF_MODEL[w.model][1]} if EFF_MODEL[w.model][1] else {},
            {"dp": w.dp, "threads": config.get("threads", 2)},
        ),
    conda:
        "../envs/pcbench.yaml"
    shell:
        "pcbench run dambreak --quiet --overwrite --method {params.method} {params.sets} "
        "--out $(dirname {output}) > {log} 2>&1"


EFF_RUNS = [f"{R}/efficiency/bench.json"] + [
    f"{R}/efficiency/accuracy/{model}/dp{dp}/manifest.json"
    for model in EFF_MODEL
    for dp in EFF.get("accuracy", {}).get("dp", [])
]
REPORT_INPUTS.extend(EFF_RUNS)
