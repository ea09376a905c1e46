"""The report over the workflow's run folders: one section per study, with verdicts, as HTML (the
report) or Markdown (the documentation's validation pages)."""
from .html import write_report
from .markdown import write_markdown_report

__all__ = ["write_report", "write_markdown_report"]
