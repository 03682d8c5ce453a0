"""Self-contained HTML reports: inline style, static figures embedded as PNG data,
interactive ones drawn by the plotly.js bundled in the page; nothing is fetched, so a
report opens offline and can be mailed as one file."""

from __future__ import annotations

import base64
import html
import io
import json

import numpy as np

from ..metrics.catalogue import label
from ..metrics.status import rank, severity, status

STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 90em; color: #222;
  padding: 0 1em; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em; font-size: 0.85em; }
.wide { overflow-x: auto; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: right; }
th:first-child, td:first-child { text-align: left; }
th { background: #eee; }
img { max-width: 100%; }
table.summary td:first-child, td.fail, td.warn, td.pass { white-space: nowrap; }
tr.link { cursor: pointer; }
tr.link:hover td { background: #eef4ff; }
td.fail, td.warn, td.pass { text-align: left; }
td.fail { background: #f8d0d0; color: #700; font-weight: bold; }
td.warn { background: #fbe9c4; color: #6a4400; }
td.pass { background: #d8f0d8; color: #145214; }
section:target h2 { background: #eef4ff; }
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


def table(rows: list[dict], columns=None, labels: bool = False) -> str:
    """An HTML table of ``rows`` (dicts) over ``columns`` (default: the first row's keys);
    ``labels``: headers with the catalogue's human names and units."""
    columns = list(columns or (rows[0] if rows else []))
    head = "".join(f'<th title="{esc(c)}">{esc(label(c) if labels else c)}</th>'
                   for c in columns)  # fmt: skip
    body = "".join(
        "<tr>" + "".join(f"<td>{esc(cell(r.get(c)))}</td>" for c in columns) + "</tr>" for r in rows
    )
    return f"<table><tr>{head}</tr>{body}</table>"


def status_table(rows: list[dict], columns, target=lambda r: r["scenario"]) -> str:
    """A summary table of scored runs, worst first: a status column in words and colour
    (:mod:`fuzzyacc.metrics.status`) after the first of ``columns``, headers with their
    human names and units, each row a link to the section ``target(row)`` names."""
    columns = list(columns)
    head = "".join(f'<th title="{esc(c)}">{esc(label(c))}</th>'
                   for c in [columns[0], "status", *columns[1:]])  # fmt: skip
    body = []
    for r in sorted(rows, key=rank):
        where = esc(anchor(target(r)))
        cells = [f'<td><a href="#{where}">{esc(cell(r.get(columns[0])))}</a></td>',
                 f'<td class="{severity(r)}">{esc(status(r))}</td>']  # fmt: skip
        cells += [f"<td>{esc(cell(r.get(c)))}</td>" for c in columns[1:]]
        body.append(f'<tr class="link" data-target="{where}">{"".join(cells)}</tr>')
    return f'<div class="wide"><table class="summary"><tr>{head}</tr>{"".join(body)}</table></div>'


def anchor(name: str) -> str:
    """The id of a report's section about ``name``."""
    return "s-" + "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in name)


def plot(spec: dict, key: str) -> str:
    """A placeholder drawn with plotly.js once scrolled into view (:data:`DRAW`), and its
    figure as JSON beside it."""
    data = json.dumps(spec, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    height = int(spec["layout"].get("height", 450))  # held before drawing: anchors stay put
    return (
        f'<div class="plot" id="plot-{esc(key)}" data-spec="spec-{esc(key)}" '
        f'style="height: {height}px"></div>'
        f'<script type="application/json" id="spec-{esc(key)}">{data}</script>'
    )


#: draws each plot as it nears the view; a summary row's click goes to its section
DRAW = """
const drawn = new Set();
function draw(el) {
  if (drawn.has(el.id)) return;
  drawn.add(el.id);
  const spec = JSON.parse(document.getElementById(el.dataset.spec).textContent);
  Plotly.newPlot(el, spec.data, spec.layout, {responsive: true, displaylogo: false});
}
const seen = new IntersectionObserver(
  (entries) => entries.forEach((e) => { if (e.isIntersecting) draw(e.target); }),
  {rootMargin: "600px"});
document.querySelectorAll(".plot").forEach((el) => seen.observe(el));
document.querySelectorAll("tr.link").forEach((tr) => tr.addEventListener("click", () => {
  location.hash = tr.dataset.target;
}));
"""


def figure(fig, alt: str, dpi: int = 100) -> str:
    """A matplotlib figure as an embedded PNG."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return f'<p><img alt="{esc(alt)}" src="data:image/png;base64,{data}"></p>'


def page(title: str, parts: list[str], interactive: bool = False) -> str:
    """The whole document; ``parts`` are HTML fragments (escape text with :func:`esc`).
    ``interactive``: with plotly.js inline (about 5 MB) to draw the :func:`plot` parts."""
    body = "\n".join(parts)
    scripts = ""
    if interactive:
        from plotly.offline import get_plotlyjs

        scripts = f"<script>{get_plotlyjs()}</script><script>{DRAW}</script>"
    return (
        f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f"<title>{esc(title)}</title><style>{STYLE}</style></head>"
        f"<body><h1>{esc(title)}</h1>\n{body}\n{scripts}</body></html>\n"
    )
