"""The comparison report: the suite's totals per controller, one table per metric family
(a row per scenario, a column per controller, the winner in bold), the cost of each
controller's step, and per scenario the runs overlaid."""

from __future__ import annotations

from ..metrics.controllers import FAMILIES, METRICS, totals, wide, winners
from . import html

COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b")


def _family_table(table, metric: str) -> str:
    grid = wide(table, metric)
    best = winners(table, metric)
    head = "".join(f"<th>{html.esc(c)}</th>" for c in ["scenario", *grid.columns])
    body = []
    for name, row in grid.iterrows():
        cells = [f"<td>{html.esc(name)}</td>"]
        for c in grid.columns:
            text = html.esc(html.cell(row[c]))
            cells.append(f"<td><b>{text}</b></td>" if c in best[name] else f"<td>{text}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return f"<h3>{html.esc(metric)}</h3><table><tr>{head}</tr>{''.join(body)}</table>"


def overlay_figure(runs, scenario, controllers):
    """Speed, desired acceleration and gap of every controller on one scenario."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..units import ms_to_kmh

    fig, axes = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    mine = runs[runs["scenario"] == scenario.name]
    for c, color in zip(controllers, COLORS, strict=False):
        f = mine[mine["controller"] == c]
        axes[0].plot(f["t"], ms_to_kmh(f["speed"]), color=color, label=c, lw=1.2)
        axes[1].plot(f["t"], f["a_des"], color=color, lw=1.0)
        axes[2].plot(f["t"], f["gap"], color=color, lw=1.2)
    first = mine[mine["controller"] == controllers[0]]
    axes[0].plot(first["t"], ms_to_kmh(first["lead_speed"]), "k--", lw=0.8, label="ahead")
    axes[0].set_ylabel("speed (km/h)")
    axes[1].set_ylabel("desired accel. (m/s²)")
    axes[2].set_ylabel("gap (m)")
    axes[2].set_xlabel("t (s)")
    axes[0].legend(fontsize=8, ncol=len(controllers) + 1)
    axes[0].set_title(scenario.name)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig


def compare_report(title: str, heading: str, scenarios, runs, table) -> str:
    """The HTML page; ``runs`` and ``table`` as
    :func:`fuzzyacc.metrics.controllers.compare_controllers` returns them."""
    import matplotlib.pyplot as plt

    controllers = list(table["controller"].drop_duplicates())
    summary = totals(table)
    parts = [
        f"<p>{html.esc(heading)}</p>",
        "<h2>Totals</h2>",
        html.table(summary.to_dict("records")),
        "<p>won_*: metrics of that family on which the controller is best (ties count for "
        "each); step_cost_us: mean wall time of one control step per car, measured in "
        "this run.</p>",
    ]
    for family in FAMILIES:
        parts.append(f"<h2>{family.capitalize()}</h2>")
        parts += [_family_table(table, m) for m, (fam, _) in METRICS.items() if fam == family]
    parts.append("<h2>Runs</h2>")
    for s in scenarios:
        fig = overlay_figure(runs, s, controllers)
        parts.append(html.figure(fig, f"{s.name}: every controller"))
        plt.close(fig)
    return html.page(title, parts)
