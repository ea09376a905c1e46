"""The documentation: it builds with Sphinx warnings as errors, its generated references name every
case, parameter and command, no page links to a missing file or anchor, the validation page is the
quick workflow's report, and headless Chromium opens it without console errors."""
from __future__ import annotations

import re
import shutil
from html import unescape
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

from pcbench.cases import CASES
from pcbench.cli import build_parser
from pcbench.docs import DocsError, _subcommands, build_docs, md_escape
from pcbench.methods import METHODS

from conftest import headless_chromium

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"

pytest.importorskip("sphinx")
pytest.importorskip("myst_parser")


@pytest.fixture(scope="module")
def built_docs(quick_workflow, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("docs") / "html"
    build_docs(DOCS, out, results=quick_workflow / "results-quick", warnings_as_errors=True)
    return out


def page_text(html_file: Path) -> str:
    """The visible text of a page (tags removed, entities decoded, whitespace collapsed)."""
    html = re.sub(r"<(script|style)\b.*?</\1>", " ", html_file.read_text(), flags=re.S)
    return " ".join(unescape(re.sub(r"<[^>]+>", " ", html)).split())


def every_parameter() -> set[str]:
    names = set()
    for case in CASES.values():
        for method, module in METHODS.items():
            names |= {p.name for p in case.param_set(module.PARAMS, method).params}
    return names


def test_docs_parameter_reference_names_every_case_and_every_parameter_with_its_allowed_range(built_docs):
    text = page_text(built_docs / "reference" / "parameters.html")
    words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text))
    missing_cases = [c for c in CASES if c not in words]
    missing_params = sorted(every_parameter() - words)
    assert not missing_cases and not missing_params, (missing_cases, missing_params)
    # the allowed range is printed as the code states it, e.g. "0 < dp" or "one of sextic, koshizuka, gaussian"
    for module in METHODS.values():
        for p in module.PARAMS.params:
            assert " ".join(p.allowed().split()) in text, (p.name, p.allowed())


def test_docs_command_reference_names_every_subcommand_and_option(built_docs):
    text = page_text(built_docs / "reference" / "cli.html")
    subs = _subcommands(build_parser())
    assert len(subs) >= 8
    for name, _, parser in subs:
        assert f"pcbench {name}" in text, name
        for action in parser._actions:
            for flag in action.option_strings:
                assert flag in text, (name, flag)


def local_targets(html_file: Path) -> list[tuple[str, Path, str]]:
    """(link as written, file it points at, fragment) of every local href/src of a page."""
    html = html_file.read_text()
    out = []
    for link in re.findall(r'(?:href|src)="([^"]+)"', html):
        u = urlsplit(unescape(link))
        if u.scheme or u.netloc or link.startswith(("mailto:", "data:", "javascript:")):
            continue
        target = html_file if not u.path else (html_file.parent / unquote(u.path)).resolve()
        out.append((link, target, unquote(u.fragment)))
    return out


def test_docs_no_page_links_to_a_missing_file_or_anchor(built_docs):
    pages = sorted(built_docs.rglob("*.html"))
    assert len(pages) >= 20
    broken, ids = [], {}
    for page in pages:
        for link, target, fragment in local_targets(page):
            if not target.exists():
                broken.append((page.relative_to(built_docs), link))
            elif fragment and target.suffix == ".html":
                if target not in ids:
                    ids[target] = set(re.findall(r'\bid="([^"]+)"', target.read_text()))
                if fragment not in ids[target]:
                    broken.append((page.relative_to(built_docs), link))
    assert not broken, broken[:20]


def test_docs_validation_page_is_the_quick_workflows_report_with_its_figures_and_verdicts(built_docs, quick_workflow):
    page = built_docs / "validation" / "results.html"
    text = page_text(page)
    report = (quick_workflow / "results-quick" / "report" / "index.html").read_text()
    titles = [unescape(t) for t in re.findall(r"<section id=\"[^\"]+\">\s*<h2>(.*?)</h2>", report)]
    assert len(titles) >= 7
    for title in titles:
        assert " ".join(title.split()) in text, title
    imgs = re.findall(r'<img[^>]+src="([^"]+)"', page.read_text())
    assert len(imgs) >= 4 and all((page.parent / unquote(s)).is_file() for s in imgs)
    # the report's threshold verdicts, pass and fail, are the page's
    n_pass = len(re.findall(r'<td class="pass">pass</td>', report))
    n_fail = len(re.findall(r'<td class="fail">FAIL</td>', report))
    assert n_pass + n_fail == report.count('<tr class="threshold">') >= 20
    html = page.read_text()
    assert len(re.findall(r"<td><p>pass</p></td>", html)) == n_pass
    assert len(re.findall(r"<td><p><strong>FAIL</strong></p></td>", html)) == n_fail


def test_docs_build_fails_on_a_link_to_a_missing_page(tmp_path):
    src = tmp_path / "docs"
    shutil.copytree(DOCS, src, ignore=shutil.ignore_patterns("_build", "_generated"))
    (src / "getting_started.md").write_text((src / "getting_started.md").read_text()
                                            + "\n\nSee [the missing page](no_such_page.md).\n")
    with pytest.raises(DocsError, match="sphinx-build failed"):
        build_docs(src, tmp_path / "html", warnings_as_errors=True)


def test_markdown_escape_keeps_parameter_text_literal():
    assert md_escape("n < beta1 n0 | P_min * 2 $x$") == r"n \< beta1 n0 \| P\_min \* 2 \$x\$"


@pytest.mark.parametrize("page", ["index.html", "validation/results.html"])
def test_docs_page_opens_in_headless_chromium_without_console_errors(built_docs, tmp_path, page):
    r = headless_chromium((built_docs / page).as_uri(), tmp_path / "profile")
    if r is None:
        pytest.skip("chromium not installed (.ci/run installs it)")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "<h1>" in r.stdout or "<h1 " in r.stdout
    console = [ln for ln in r.stderr.splitlines() if "CONSOLE" in ln or "Uncaught" in ln
               or "ERR_FILE_NOT_FOUND" in ln or "Failed to load resource" in ln]
    assert not console, console[:10]


def test_every_test_the_docs_and_readme_name_exists():
    """A command like `pytest -s tests/test_walls.py::test_x` in a page must name a test that is
    there: the findings cite them as the command that shows each number."""
    pages = [ROOT / "README.md", *DOCS.rglob("*.md")]
    cited = set()
    for page in pages:
        if "_generated" in page.parts or "_build" in page.parts:
            continue
        cited |= {(page.name, f, t) for f, t in re.findall(r"tests/(test_\w+\.py)::(\w+)", page.read_text())}
    assert len(cited) >= 10
    missing = [c for c in sorted(cited)
               if not re.search(rf"^\s*def {c[2]}\(", (ROOT / "tests" / c[1]).read_text(), re.M)]
    assert not missing, missing
