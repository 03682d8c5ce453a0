"""Self-contained HTML reports: inline style, figures embedded as PNG data, no script and
nothing fetched, so a report opens offline and can be mailed as one file."""

from __future__ import annotations

import base64
import html
import io

import numpy as np

STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 70em; color: #222; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em; font-size: 0.92em; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: right; }
th:first-child, td:first-child { text-align: left; }
th { background: #eee; }
img { max-width: 100%; }
.verdict { font-weight: bold; padding: 0.4em 0.6em; background: #f4f4f4;
  border-left: 4px solid #888; }
"""


def esc(text) -> str:
    return html.escape(str(text))


def cell(value) -> str:
    """A table cell's text (HTML and the terminal's tables): 4 significant figures, whole
    numbers from 1000 on, '-' for None or NaN, yes/no."""
    if value is None or (isinstance(value, float | np.floating) and not np.isfinite(value)):
        return "-"
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, float | np.floating):
        return f"{value:.4g}" if abs(value) < 1000 else f"{value:.0f}"
    return str(value)


def table(rows: list[dict], columns=None) -> str:
    """An HTML table of ``rows`` (dicts) over ``columns`` (default: the first row's keys)."""
    columns = list(columns or (rows[0] if rows else []))
    head = "".join(f"<th>{esc(c)}</th>" for c in columns)
    body = "".join(
        "<tr>" + "".join(f"<td>{esc(cell(r.get(c)))}</td>" for c in columns) + "</tr>" for r in rows
    )
    return f"<table><tr>{head}</tr>{body}</table>"


def figure(fig, alt: str, dpi: int = 100) -> str:
    """A matplotlib figure as an embedded PNG."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return f'<p><img alt="{esc(alt)}" src="data:image/png;base64,{data}"></p>'


def page(title: str, parts: list[str]) -> str:
    """The whole document; ``parts`` are HTML fragments (escape text with :func:`esc`)."""
    body = "\n".join(parts)
    return (
        f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{esc(title)}</title><style>{STYLE}</style></head>"
        f"<body><h1>{esc(title)}</h1>\n{body}\n</body></html>\n"
    )
