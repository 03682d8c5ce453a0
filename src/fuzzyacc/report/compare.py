"""The comparison report: the suite's totals per controller, then each scenario's status
per controller (worst first, each row linking to its scenario), one table per metric
family (a row per scenario, a column per controller, the winner in bold; a collision
wins nothing), and per scenario every controller's run overlaid in one interactive
figure (:mod:`.interactive`), a legend entry toggling each controller."""

from __future__ import annotations

from ..metrics.catalogue import label
from ..metrics.controllers import FAMILIES, METRICS, totals, wide, winners
from ..metrics.status import rank, severity, status
from . import html
from .interactive import overlay_spec


def _family_table(table, metric: str) -> str:
    grid = wide(table, metric)
    best = winners(table, metric)
    head = "".join(f"<th>{html.esc(c)}</th>" for c in [label("scenario"), *grid.columns])
    body = []
    for name, row in grid.iterrows():
        cells = [f'<td><a href="#{html.anchor(name)}">{html.esc(name)}</a></td>']
        for c in grid.columns:
            text = html.esc(html.cell(row[c]))
            cells.append(f"<td><b>{text}</b></td>" if c in best[name] else f"<td>{text}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return (f'<h3 title="{html.esc(metric)}">{html.esc(label(metric))}</h3>'
            f"<table><tr>{head}</tr>{''.join(body)}</table>")  # fmt: skip


def _status_grid(table, controllers) -> str:
    """A row per scenario (worst first by its worst controller), a status cell per
    controller."""
    by_scenario = {}
    for row in table.to_dict("records"):
        by_scenario.setdefault(row["scenario"], {})[row["controller"]] = row
    order = sorted(by_scenario, key=lambda s: min(rank(r) for r in by_scenario[s].values()))
    head = "".join(f"<th>{html.esc(c)}</th>" for c in [label("scenario"), *controllers])
    body = []
    for name in order:
        where = html.esc(html.anchor(name))
        cells = [f'<td><a href="#{where}">{html.esc(name)}</a></td>']
        for c in controllers:
            r = by_scenario[name][c]
            cells.append(f'<td class="{severity(r)}">{html.esc(status(r))}</td>')
        body.append(f'<tr class="link" data-target="{where}">{"".join(cells)}</tr>')
    return f'<div class="wide"><table class="summary"><tr>{head}</tr>{"".join(body)}</table></div>'


def compare_report(title: str, heading: str, scenarios, runs, table, progress=None) -> str:
    """The HTML page; ``runs`` and ``table`` as
    :func:`fuzzyacc.metrics.controllers.compare_controllers` returns them;
    ``progress(done, total)`` is called after each scenario's figure."""
    controllers = list(table["controller"].drop_duplicates())
    summary = totals(table)
    parts = [
        f"<p>{html.esc(heading)}</p>",
        "<h2>Totals</h2>",
        html.table(summary.to_dict("records"), labels=True),
        "<p>Metrics won: of that family, those on which the controller is best (ties count "
        "for each; a run that collided wins none); step cost: mean wall time of one "
        "control step per car, measured in this run.</p>",
        "<h2>Status</h2>",
        _status_grid(table, controllers),
    ]
    for family in FAMILIES:
        parts.append(f"<h2>{family.capitalize()}</h2>")
        parts += [_family_table(table, m) for m, (fam, _) in METRICS.items() if fam == family]
    parts.append("<h2>Runs</h2>")
    parts.append("<p>In each controller's colour, a solid line marks its collision and a "
                 "dashed one each takeover request; a legend entry shows or hides a "
                 "controller in every panel.</p>")  # fmt: skip
    rows = table.set_index(["scenario", "controller"])
    for k, s in enumerate(scenarios):
        mine = {c: {"collision_s": rows.loc[(s.name, c), "collision_s"],
                    "takeover_requests": rows.loc[(s.name, c), "takeover_requests"]}
                for c in controllers}  # fmt: skip
        parts.append(f'<section id="{html.anchor(s.name)}"><h3>{html.esc(s.name)}</h3>'
                     f"<p>{html.esc(s.description)}</p>"
                     f"{html.plot(overlay_spec(runs, s, mine), str(k))}</section>")  # fmt: skip
        if progress is not None:
            progress(k + 1, len(scenarios))
    return html.page(title, parts, interactive=True)
