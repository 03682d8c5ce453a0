"""The suite report: one self-contained HTML file with a summary table (pass/fail
against the safety and ISO checks, key numbers) and every scenario's figure."""

from __future__ import annotations

from ..control.saturation import load_profiles
from . import html
from .run import run_figure

SUMMARY = ("scenario", "beyond_authority", "safety_pass", "iso_pass", "collision_s",
           "takeover_request_s", "min_gap_m", "min_time_gap_s", "time_gap_below_s",
           "min_ttc_s", "min_decel_2s", "max_accel", "max_required_decel",
           "rms_spacing_error_m", "rms_speed_error_kmh")  # fmt: skip


def suite_report(title: str, heading: str, cases, runs, rows, settings=None) -> str:
    """The HTML page; ``cases``: (Scenario, reference) pairs, ``runs`` and ``rows`` as
    :func:`fuzzyacc.metrics.suite.run_suite` returns them."""
    profiles = load_profiles(settings)
    n = len(rows)
    safe = sum(r["safety_pass"] for r in rows)
    iso = sum(r["iso_pass"] for r in rows)
    parts = [
        f"<p>{html.esc(heading)}</p>",
        f'<p class="verdict">{safe} of {n} scenarios pass the safety check, {iso} of {n} '
        "the ISO 15622 checks.</p>",
        "<h2>Summary</h2>",
        html.table(rows, SUMMARY),
        "<p>safety: within authority, no collision; beyond it, a takeover request before "
        "any collision. ISO: 2 s-mean deceleration, acceleration and command jerk within "
        "the ISO 15622 profile.</p>",
    ]
    for (scenario, _), row in zip(cases, rows, strict=True):
        frame = runs[runs["scenario"] == scenario.name]
        parts.append(f'<h2 id="{html.esc(scenario.name)}">{html.esc(scenario.name)}</h2>')
        parts.append(f"<p>{html.esc(scenario.description)}</p>")
        fig = run_figure(frame, scenario, scenario.name, profiles[row["profile"]], mode_gear=True)
        parts.append(html.figure(fig, f"{scenario.name}: speeds, acceleration, gap, mode"))
    return html.page(title, parts)
