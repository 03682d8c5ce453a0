"""The suite report: one self-contained HTML file with a summary table first (worst
first, a status in words and colour, each row linking to its scenario) and every
scenario's interactive figure (:mod:`.interactive`)."""

from __future__ import annotations

from ..control.saturation import load_profiles
from . import html
from .interactive import run_spec

SUMMARY = ("scenario", "beyond_authority", "safety_pass", "iso_pass", "collision_s",
           "takeover_request_s", "min_gap_m", "min_time_gap_s", "time_gap_below_s",
           "min_ttc_s", "min_decel_2s", "max_accel", "max_required_decel",
           "rms_spacing_error_m", "rms_speed_error_kmh")  # fmt: skip


def suite_report(title: str, heading: str, cases, runs, rows, settings=None,
                 progress=None) -> str:  # fmt: skip
    """The HTML page; ``cases``: (Scenario, reference) pairs, ``runs`` and ``rows`` as
    :func:`fuzzyacc.metrics.suite.run_suite` returns them; ``progress(done, total)`` is
    called after each scenario's figure."""
    profiles = load_profiles(settings)
    n = len(rows)
    safe = sum(r["safety_pass"] for r in rows)
    iso = sum(r["iso_pass"] for r in rows)
    parts = [
        f"<p>{html.esc(heading)}</p>",
        f'<p class="verdict">{safe} of {n} scenarios pass the safety check, {iso} of {n} '
        "the ISO 15622 checks.</p>",
        "<h2>Summary</h2>",
        html.status_table(rows, SUMMARY),
        "<p>Worst first; a row opens its scenario. Safety: within authority, no collision; "
        "beyond it, a takeover request before any collision. ISO: 2 s-mean deceleration, "
        "acceleration and command jerk within the ISO 15622 profile.</p>",
    ]
    groups = runs.groupby("scenario", sort=False)
    for k, ((scenario, _), row) in enumerate(zip(cases, rows, strict=True)):
        frame = groups.get_group(scenario.name)
        parts.append(f'<section id="{html.anchor(scenario.name)}">'
                     f"<h2>{html.esc(scenario.name)}</h2>"
                     f"<p>{html.esc(scenario.description)}</p>")  # fmt: skip
        spec = run_spec(frame, scenario, row, profiles[row["profile"]])
        parts.append(html.plot(spec, str(k)) + "</section>")
        if progress is not None:
            progress(k + 1, n)
    return html.page(title, parts, interactive=True)
