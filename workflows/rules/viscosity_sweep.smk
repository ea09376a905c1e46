# Viscosity sweep (thesis Table 2, Fig. 15): SPH alpha and MPS nu, one run each; a method's
# optional `schemes` list runs the sweep once per scheme (folder METHOD-SCHEME).
VS = study("viscosity_sweep")
VS_PARAM = {"sph": "alpha", "mps": "nu"}


VS_FOLDERS = scheme_folders(VS_PARAM, {m: VS.get(m, {}).get("schemes") for m in VS_PARAM})
VS_MODEL = {f: (m, s) for f, m, s in VS_FOLDERS}


rule viscosity_sweep_run:
    output:
        f"{R}/viscosity_sweep/{{model}}/{{value}}/manifest.json",
    log:
        f"{R}/logs/viscosity_sweep/{{model}}-{{value}}.log",
    threads: config.get("threads", 2)
    params:
        method=lambda w: VS_MODEL[w.model][0],
        sets=lambda w: set_args(
            VS["set"],
            {"scheme": VS_MODEL[w.model][1]} if VS_MODEL[w.model][1] else {},
            {VS_PARAM[VS_MODEL[w.model][0]]: w.value, "threads": config.get("threads", 2)},
        ),
    conda:
        "../envs/pcbench.yaml"
    shell:
        "pcbench run dambreak --quiet --overwrite --method {params.method} {params.sets} "
        "--out $(dirname {output}) > {log} 2>&1"


VS_RUNS = [
    f"{R}/viscosity_sweep/{folder}/{v}/manifest.json"
    for folder, m, _ in VS_FOLDERS
    for v in VS.get(m, {}).get(VS_PARAM[m], [])
]
REPORT_INPUTS.extend(VS_RUNS)
