"""The documentation's generated pages and its build (`pcbench docs`).

The parameter reference is written from the `Param` metadata of every case and method, the command
reference from the argument parser, and the validation pages from a workflow run's report, so that
none of them can drift from the code or the runs. The Sphinx sources live in `docs/` of a source
checkout; its extension (`docs/_ext/pcbench_docs.py`) calls the generators below."""
from __future__ import annotations

import argparse
import os
from pathlib import Path

from .params import Param, format_default


class DocsError(RuntimeError):
    """The documentation cannot be built: names what is missing."""


_MD_SPECIAL = "\\`*_[]<>|$#~"


def md_escape(text: str) -> str:
    """Plain text for a Markdown table cell: every character that Markdown (with MyST's dollar
    math) would read as markup is backslash-escaped, line breaks become spaces."""
    text = " ".join(str(text).split())
    return "".join("\\" + ch if ch in _MD_SPECIAL else ch for ch in text)


def _code(text: str) -> str:
    text = str(text)
    return f"`` {text} ``" if "`" in text else f"`{text}`"


def param_table(params: list[Param], defaults: dict | None = None) -> list[str]:
    """Markdown table: name, default, unit, allowed values, description."""
    defaults = defaults or {}
    rows = ["| parameter | default | unit | allowed | description |", "|---|---|---|---|---|"]
    for p in params:
        d = format_default(defaults.get(p.name, p.default))
        rows.append(f"| {_code(p.name)} | {_code(d) if d else ''} | {md_escape(p.unit)} | "
                    f"{md_escape(p.allowed())} | {md_escape(p.doc)} |")
    return rows


def parameters_markdown() -> str:
    """The parameter reference: the cases, the parameters every case has, each case's own
    parameters and the defaults it sets, then each method's parameters and presets."""
    from .cases import CASES
    from .cases.base import COMMON
    from .methods import METHODS
    from .methods.sph import SCHEMES

    out = ["## Cases", "", "| case | what it is | methods' defaults it changes |", "|---|---|---|"]
    for name, c in CASES.items():
        changed = ", ".join(sorted(c.method_defaults)) or "none"
        out.append(f"| [{_code(name)}](#case-{name.replace('_', '-')}) | {md_escape(c.description)} | {changed} |")
    out += ["", "## Parameters of every case", "",
            "Run control and physical constants; a case may change their defaults (listed under the case).", ""]
    out += param_table(COMMON) + [""]
    out += ["## Case parameters", ""]
    for name, c in CASES.items():
        out += [f"({'case-' + name.replace('_', '-')})=", f"### {name}", "", md_escape(c.description), "",
                f"`pcbench params {name} --method sph` lists the same with the SPH parameters.", ""]
        if c.case_params:
            out += param_table(list(c.case_params), c.defaults) + [""]
        own = {p.name for p in c.case_params}
        sets = [f"{_code(k)} = {_code(format_default(v))}" for k, v in c.defaults.items() if k not in own]
        if sets:
            out += ["Defaults it sets: " + ", ".join(sets) + ".", ""]
        for method, over in c.method_defaults.items():
            if over:
                out += [f"With `--method {method}`: " + ", ".join(
                    f"{_code(k)} = {_code(format_default(v))}" for k, v in over.items()) + ".", ""]
    for method, module in METHODS.items():
        out += [f"## Method {method}", "", md_escape((module.__doc__ or "").split("\n\n")[0]), ""]
        out += param_table(list(module.PARAMS.params)) + [""]
        if method == "sph":
            out += ["### Scheme presets", "",
                    "`scheme=NAME` sets these parameters wherever the run does not set them itself.", "",
                    "| scheme | sets |", "|---|---|"]
            out += [f"| {_code(k)} | " + (", ".join(f"{_code(n)} = {_code(format_default(v))}" for n, v in s.items())
                                          or "nothing: the parameters as they stand (the thesis' scheme)") + " |"
                    for k, s in SCHEMES.items()] + [""]
    return "\n".join(out)


def _subcommands(parser: argparse.ArgumentParser) -> list[tuple[str, str, argparse.ArgumentParser]]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help for a in action._choices_actions}
            return [(name, helps.get(name, ""), p) for name, p in action.choices.items()]
    return []


def cli_markdown() -> str:
    """The command reference, one section per subcommand of `pcbench`, from the argument parser."""
    from .cli import build_parser

    ap = build_parser()
    out = []
    for name, helptext, p in _subcommands(ap):
        out += [f"## pcbench {name}", "", md_escape(helptext[:1].upper() + helptext[1:]) + ".", "",
                "```text", p.format_usage().strip(), "```", "",
                "| argument | default | description |", "|---|---|---|"]
        for a in p._actions:
            if isinstance(a, argparse._HelpAction):
                continue
            flags = ", ".join(a.option_strings) or a.metavar or a.dest
            if a.option_strings and a.nargs != 0 and a.metavar:
                flags += f" {a.metavar}"
            default = "" if a.default in (None, False, argparse.SUPPRESS) or a.nargs == 0 else _code(a.default)
            desc = a.help or ""
            if a.choices:
                desc += ("; " if desc else "") + "one of " + ", ".join(map(str, a.choices))
            out.append(f"| {_code(flags)} | {default} | {md_escape(desc)} |")
        out.append("")
    return "\n".join(out)


def write_generated(folder: str | os.PathLike, results: str | os.PathLike | None = None) -> list[Path]:
    """Write the generated pages into `folder`: parameters.md, cli.md and validation/validation.md
    (from the report of the workflow `results` folder, or a note saying how to make it)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    pages = []
    for name, text in (("parameters.md", parameters_markdown()), ("cli.md", cli_markdown())):
        page = folder / name
        if not page.exists() or page.read_text() != text:  # unchanged pages keep their time stamp
            page.write_text(text)
        pages.append(page)
    vdir = folder / "validation"
    vdir.mkdir(exist_ok=True)
    if results:
        from .report import write_markdown_report

        if not Path(results).is_dir():
            raise DocsError(f"--results {results}: no such folder (a workflow results folder, e.g. results-quick)")
        pages.append(write_markdown_report(results, vdir, name="validation.md", title=None))
    else:
        page = vdir / "validation.md"
        page.write_text("These pages were built without a workflow run, so the studies' results are not "
                        "shown here. Run a workflow (`snakemake -s workflows/Snakefile --cores 2 --configfile "
                        "workflows/config/quick.yaml`), then `pcbench docs --results results-quick`.\n")
        pages.append(page)
    return pages


def build_docs(source: str | os.PathLike = "docs", out: str | os.PathLike | None = None, *,
               results: str | os.PathLike | None = None, warnings_as_errors: bool = True) -> Path:
    """Build the HTML documentation with Sphinx.

    Parameters
    ----------
    source : path
        The Sphinx sources (``docs/`` of a pcbench source checkout).
    out : path, optional
        HTML folder (default ``SOURCE/_build/html``).
    results : path, optional
        A workflow results folder; its report becomes the validation pages.
    warnings_as_errors : bool
        Fail on any Sphinx warning (a broken link, a missing page, a malformed docstring).

    Returns
    -------
    Path
        The built ``index.html``.

    Raises
    ------
    DocsError
        The sources, the results folder or Sphinx are missing, or the build failed.
    """
    source = Path(source)
    if not (source / "conf.py").is_file():
        raise DocsError(f"--source {source}: no conf.py there; the documentation sources are the docs/ "
                        "folder of a pcbench source checkout")
    if results is not None and not Path(results).is_dir():
        raise DocsError(f"--results {results}: no such folder (a workflow results folder, e.g. results-quick)")
    try:
        from sphinx.cmd.build import build_main
        import myst_parser  # noqa: F401
    except ImportError as exc:
        raise DocsError(f"{exc.name} is not installed: pip install '.[docs]'") from None
    out = Path(out) if out else source / "_build" / "html"
    args = ["-b", "html", "-q", str(source), str(out)]
    if warnings_as_errors:
        args[:0] = ["-W", "--keep-going"]
    if results is not None:
        args[:0] = ["-D", f"pcbench_results={Path(results).resolve()}"]
    rc = build_main(args)
    if rc != 0:
        raise DocsError(f"sphinx-build failed (exit code {rc}); its messages are above")
    return out / "index.html"
