"""The tune report: one self-contained HTML file with the convergence, the trade-off
between the first two objective terms over every candidate (its front among those that
break the constraints least), the tuned values and the start beside
the best on the training and validation sets."""

from __future__ import annotations

import numpy as np

from . import html


def _convergence(frame):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.2), layout="constrained")
    per = frame.groupby("generation")["objective"]
    g = np.array(sorted(frame["generation"].unique()))
    ax.plot(g, per.median().to_numpy(), color="0.6", label="median of the generation")
    ax.plot(g, np.minimum.accumulate(per.min().to_numpy()), color="C0", label="best so far")
    ax.set_xlabel("generation")
    ax.set_ylabel("objective (start = 1 + penalties)")
    ax.set_yscale("log")
    ax.legend()
    return fig


def pareto(x, y) -> np.ndarray:
    """Which points of (x, y) no other point beats in both (lower is better)."""
    order = np.lexsort((y, x))
    keep = np.zeros(x.size, dtype=bool)
    best = np.inf
    for i in order:
        if y[i] < best:
            keep[i], best = True, y[i]
    return keep


def _tradeoff(frame, terms):
    import matplotlib.pyplot as plt

    a, b = (frame[f"sum:{t}"].to_numpy(float) for t in terms[:2])
    violations = frame["violations"].to_numpy(float)
    least = violations.min()  # the front among those that break the constraints least
    feasible = violations <= least
    front = pareto(np.where(feasible, a, np.inf), np.where(feasible, b, np.inf)) & feasible
    fig, ax = plt.subplots(figsize=(5.5, 4), layout="constrained")
    ax.scatter(a[~feasible], b[~feasible], s=6, color="0.8", label="more violations")
    ax.scatter(a[feasible], b[feasible], s=6, color="C0", alpha=0.5,
               label=f"the fewest violations ({least:.3g})")  # fmt: skip
    order = np.argsort(a[front])
    ax.plot(a[front][order], b[front][order], "o-", color="C3", ms=4, label="front")
    ax.set_xlabel(f"{terms[0]} (sum over the scenarios)")
    ax.set_ylabel(f"{terms[1]} (sum over the scenarios)")
    ax.legend()
    return fig


def tune_report(title: str, heading: str, study, tune) -> str:
    """The HTML page of a :class:`fuzzyacc.tune.Study` of the tune file ``tune``."""
    import matplotlib.pyplot as plt

    from ..tune.save import totals

    terms = list(tune.spec.objectives)
    best = study.best
    parts = [f"<p>{html.esc(heading)}</p>",
             f'<p class="verdict">objective {html.cell(best["objective"])} against the '
             f'start\'s {html.cell(best["start_objective"])}; stopped: '
             f"{html.esc(study.stopped)}.</p>"]  # fmt: skip
    frame = study.candidates
    if len(frame):
        fig = _convergence(frame)
        parts += ["<h2>Convergence</h2>", html.figure(fig, "objective by generation")]
        plt.close(fig)
        if len(terms) >= 2:
            fig = _tradeoff(frame, terms)
            parts += [f"<h2>Trade-off: {html.esc(terms[0])} against {html.esc(terms[1])}</h2>",
                      html.figure(fig, "every candidate's two first terms")]  # fmt: skip
            plt.close(fig)
    rows = [{"parameter": p, "start": tune.start[p], "best": best[p],
             "min": tune.spec.parameters[p].min, "max": tune.spec.parameters[p].max}
            for p in tune.paths]  # fmt: skip
    parts += ["<h2>Tuned values</h2>", html.table(rows)]
    for name, sums in totals(study.per_scenario).items():
        keys = [*terms, "collisions", "scenarios_with_violations", "min_gap_m", "min_ttc_s",
                "rms_jerk", "min_decel_2s"]  # fmt: skip
        table = [{"settings": label, **{k: row.get(k) for k in keys}} for label, row in
                 sums.items()]  # fmt: skip
        parts += [f"<h2>{html.esc(name)}: means over the scenarios</h2>", html.table(table)]
        per = study.per_scenario[name]
        parts.append(html.table(per.to_dict("records")))
    return html.page(title, parts)
