"""Figures and HTML reports of recorded traffic replayed (:mod:`fuzzyacc.metrics.replay`):
our follower over the recorded one, and platoons with their car-to-car amplification.
The reports' time series are interactive (:mod:`.interactive`); the frequency test is
a static figure."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..metrics.catalogue import label
from ..metrics.string import damps
from ..units import ms_to_kmh
from . import html
from .interactive import platoon_spec, replay_spec

METRICS_SHOWN = (
    "min_gap_m",
    "min_time_gap_s",
    "min_ttc_s",
    "collision",
    "max_accel",
    "min_accel",
    "rms_accel",
    "max_jerk",
    "rms_jerk",
    "peak_speed_kmh",
    "final_gap_m",
)


def _side_by_side(ours: dict, recorded: dict | None) -> list[dict]:
    return [
        {"metric": label(k), "ours": ours.get(k), "recorded": (recorded or {}).get(k)}
        for k in METRICS_SHOWN
    ]


def replay_report(results, heading: str) -> str:
    """One HTML page: per trace the metrics of ours beside the recorded car's, and the
    overlay figure."""
    parts = [f"<p>{html.esc(heading)}</p>"]
    for k, r in enumerate(results):
        parts.append(f"<h2>{html.esc(r.trace.name)}</h2>")
        parts.append(
            f"<p>Our car starts at the recorded follower's gap ({r.scenario.lead_gap0:.1f} m) "
            f"and speed ({r.scenario.speed0:.2f} m/s); set speed "
            f"{ms_to_kmh(r.scenario.set_speed):.0f} km/h, policy {html.esc(r.scenario.policy)}.</p>"
        )
        parts.append(html.table(_side_by_side(r.ours, r.recorded)))
        parts.append(html.plot(replay_spec(r), str(k)))
    return html.page("Recorded traffic replayed", parts, interactive=True)


def frequency_figure(response) -> Figure:
    """Car-to-car speed gain against frequency, one line per controller and car, with
    the gain of 1 (0 dB) marked."""
    fig = Figure(figsize=(8, 4.5), layout="constrained")
    ax = fig.subplots()
    for i, (controller, rows) in enumerate(response.groupby("controller", sort=False)):
        for k, car in rows.groupby("car"):
            ax.semilogx(
                car["frequency_hz"],
                20 * np.log10(car["gain"]),
                color=f"C{i}",
                alpha=0.4 + 0.6 * (k == 1),
                lw=1.6 if k == 1 else 0.8,
                label=f"{controller}" if k == 1 else None,
            )
    ax.axhline(0.0, color="k", lw=0.9, ls="--", label="gain 1 (0 dB)")
    ax.set(
        xlabel="frequency of the lead's speed oscillation (Hz)",
        ylabel="gain car k-1 to car k (dB)",
        title="string stability: bold the lead to car 1, thin the later cars",
    )
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return fig


def verdict(result) -> str:
    """The plain sentence the platoon report states."""
    ours = "damps" if damps(result["ours"]) else "amplifies"
    worst = max(result["ours"]["l2_ratio"], default=float("nan"))
    text = f"Our platoon {ours} the head's disturbances (largest L2 ratio {worst:.2f})"
    if result["recorded"] is None:
        return text + "; no recorded platoon to set beside it."
    rec = "damped" if damps(result["recorded"]) else "amplified"
    rworst = max(result["recorded"]["l2_ratio"], default=float("nan"))
    return text + f"; the recorded production platoon {rec} them (largest L2 ratio {rworst:.2f})."


def _ratio_rows(result) -> list[dict]:
    rows = []
    for key in ("l2_ratio", "peak_ratio", "relative_speed_l2_ratio", "relative_speed_peak_ratio"):
        for who in ("ours", "recorded"):
            if result[who] is not None:
                row = {"ratio": key, "platoon": who}
                row.update({f"car {k + 2}/{k + 1}": r for k, r in enumerate(result[who][key])})
                rows.append(row)
    return rows


def platoon_report(result, trace, heading: str, response=None) -> str:
    """One HTML page: the verdict, amplification tables, per-car figures, the figures
    of the run and (optionally) of the frequency test."""
    parts = [f"<p>{html.esc(heading)}</p>", f'<p class="verdict">{html.esc(verdict(result))}</p>']
    parts.append("<h2>Amplification from car to car (spacing error; relative speed)</h2>")
    parts.append(html.table(_ratio_rows(result)))
    for who in ("ours", "recorded"):
        if result[who] is not None:
            parts.append(f"<h2>Per car: {who}</h2>")
            parts.append(html.table(result[who]["cars"]))
    runs = [{"car": k, **r} for k, r in enumerate(result["ours_runs"], start=1)]
    parts.append("<h2>Safety and comfort of our cars</h2>")
    parts.append(html.table(runs, ["car", *METRICS_SHOWN], labels=True))
    parts.append(html.plot(platoon_spec(result, trace), "platoon"))
    if response is not None:
        parts.append("<h2>Frequency test</h2>")
        parts.append(html.figure(frequency_figure(response), "car-to-car gain"))
    return html.page(f"Platoon behind {trace.name}", parts, interactive=True)
