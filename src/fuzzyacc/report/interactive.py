"""Interactive figures of runs for the HTML reports: plotly.js specifications (data and
layout as plain dicts), drawn in the browser by the plotly.js bundled in the page.

Panels are stacked on one time axis (zooming one zooms all), hover shows the values, a
legend entry toggles its traces (in a comparison one entry per controller toggles that
controller in every panel). Series are thinned for display (:mod:`.decimate`) and sent
as float32 typed arrays.
"""

from __future__ import annotations

import base64

import numpy as np

from ..metrics.run import smoothed_acceleration, time_gap
from ..metrics.suite import until_contact
from ..units import ms_to_kmh
from .decimate import keep

COLORS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b")
HOST, AHEAD, COMMAND = (
    {"color": COLORS[0]},
    {"color": COLORS[4], "dash": "dash"},
    {"color": COLORS[1], "width": 1},
)
TARGET = {"color": COLORS[3], "dash": "dot", "width": 1}
COLLISION, TAKEOVER, FOLLOWING = "#c00000", "#e08000", "rgba(44,160,44,0.18)"
PANEL_PX = 190  # height of one panel


def typed(values) -> dict:
    """A plotly.js typed array (float32, base64) of ``values``."""
    data = np.ascontiguousarray(values, dtype="<f4").tobytes()
    return {"dtype": "f4", "bdata": base64.b64encode(data).decode("ascii")}


def line(t, y, name: str, **style) -> dict:
    """One scatter trace of ``y`` against ``t``, thinned for display."""
    t, y = np.asarray(t, dtype=float), np.asarray(y, dtype=float)
    k = keep([y])
    return {"type": "scatter", "mode": "lines", "x": typed(t[k]), "y": typed(y[k]),
            "name": name, "hovertemplate": "%{y:.3g}", **style}  # fmt: skip


def level(t, value: float, name: str, color: str = "grey", **style) -> dict:
    """A horizontal line across the run (a set speed, a limit)."""
    return line([t[0], t[-1]], [value, value], name, line={"color": color, "dash": "dot",
                "width": 1}, hoverinfo="skip", **style)  # fmt: skip


def set_speed_line(frame, t, scenario, **style) -> dict:
    """The set speed over the run (km/h): the record's, which the road's bends lower,
    or the driver's as a level."""
    if "set_speed" not in frame:
        return level(t, ms_to_kmh(scenario.set_speed), "set speed", **style)
    return line(t, ms_to_kmh(frame["set_speed"].to_numpy(float)), "set speed",
                line={"color": "grey", "dash": "dot", "width": 1}, **style)  # fmt: skip


def layout(title: str, panels: list[str]) -> dict:
    """Stacked panels (y-axis titles ``panels``, top first) on one shared time axis."""
    n, space = len(panels), 0.035
    height = (1.0 - space * (n - 1)) / n
    out = {"title": {"text": title, "x": 0.01}, "height": 90 + PANEL_PX * n,
           "margin": {"l": 70, "r": 20, "t": 40, "b": 45}, "hovermode": "x unified",
           "legend": {"x": 1.01, "y": 1.0, "xanchor": "left", "yanchor": "top"}}  # fmt: skip
    for k, name in enumerate(panels):
        top = 1.0 - k * (height + space)
        suffix = "" if k == 0 else str(k + 1)
        out[f"yaxis{suffix}"] = {"title": {"text": name}, "domain": [top - height, top],
                                 "anchor": f"x{suffix}"}  # fmt: skip
        out[f"xaxis{suffix}"] = {"anchor": f"y{suffix}", "showticklabels": k == n - 1,
                                 **({"matches": "x"} if k else {})}  # fmt: skip
    out[f"xaxis{'' if n == 1 else n}"]["title"] = {"text": "time (s)"}
    return out


def axes(k: int) -> dict:
    """The axis references of panel ``k`` (0: the top one)."""
    suffix = "" if k == 0 else str(k + 1)
    return {"xaxis": f"x{suffix}", "yaxis": f"y{suffix}"}


def events(times, text: str, color: str, dash: str = "dash",
           group: str | None = None) -> tuple[list[dict], list[dict]]:  # fmt: skip
    """Vertical lines through every panel at ``times``, each labelled ``text`` on top
    (no label where ``group``, a legend group whose entry toggles the lines)."""
    shapes, notes = [], []
    for at in times:
        shape = {"type": "line", "xref": "x", "yref": "paper", "x0": at, "x1": at, "y0": 0,
                 "y1": 1, "line": {"color": color, "width": 1.5, "dash": dash}}  # fmt: skip
        if group is not None:
            shapes.append({**shape, "legendgroup": group, "showlegend": False})
            continue
        shapes.append(shape)
        notes.append({"x": at, "xref": "x", "y": 1.0, "yref": "paper", "text": text,
                      "showarrow": False, "yanchor": "bottom",
                      "font": {"color": color}})  # fmt: skip
    return shapes, notes


def markers(row: dict, color: str | None = None,
            group: str | None = None) -> tuple[list[dict], list[dict]]:  # fmt: skip
    """The collision (solid) and takeover-request (dashed) lines of one scored run
    (:mod:`.metrics.suite`), in ``color`` (default: red and orange), labelled unless
    they belong to a legend ``group``."""
    hit = row.get("collision_s")
    hit = [] if hit is None or not np.isfinite(hit) else [float(hit)]
    shapes, notes = events(hit, "collision", color or COLLISION, "solid", group)
    more = events(row.get("takeover_requests") or [], "takeover request", color or TAKEOVER,
                  "dash", group)  # fmt: skip
    return shapes + more[0], notes + more[1]


def run_spec(frame, scenario, row: dict, profile=None) -> dict:
    """Speeds (with the set speed the road's bends allow), accelerations (with the
    command and its limits), gap and safe distance (and, among several vehicles, the
    range of the radar's target), mode and gear of one run, as a plotly.js figure
    ``{"data", "layout"}``; the lines end at a collision, where the run ended."""
    frame = until_contact(frame)
    t = frame["t"].to_numpy(dtype=float)
    speed = frame["speed"].to_numpy(dtype=float)
    accel = smoothed_acceleration(t, speed)
    gap = frame["gap"].to_numpy(dtype=float)
    has_lead = bool(np.isfinite(gap).any())
    following = (frame["mode"] == "FC").to_numpy()
    c = {"speed": ms_to_kmh(speed), "lead": ms_to_kmh(frame["lead_speed"].to_numpy(float)),
         "accel": accel, "a_des": frame["a_des"].to_numpy(float), "gap": gap,
         "safe": np.where(np.isfinite(gap), frame["d_safe"].to_numpy(float), np.nan),
         "gear": frame["gear"].to_numpy(float), "fc": following.astype(float)}  # fmt: skip
    panels = ["speed (km/h)", "acceleration (m/s²)"] + ["distance (m)"] * has_lead
    panels.append("gear, mode")
    data = [line(t, c["speed"], "host speed", line=HOST, **axes(0)),
            set_speed_line(frame, t, scenario, **axes(0)),
            line(t, c["accel"], "host accel. (0.5 s mean)", line=HOST, **axes(1)),
            line(t, c["a_des"], "desired accel.", line=COMMAND, **axes(1))]  # fmt: skip
    if has_lead:
        data.insert(1, line(t, c["lead"], "vehicle ahead", line=AHEAD, **axes(0)))
        data += [
            line(t, c["gap"], "gap", line=HOST, **axes(2)),
            line(t, c["safe"], "safe distance", line=AHEAD, **axes(2)),
        ]
        if scenario.n_vehicles > 1 and "radar_range" in frame:  # which one it follows
            seen = frame["radar_range"].to_numpy(float)
            data.append(line(t, np.where(seen >= 0.0, seen, np.nan), "radar: its target",
                             line=TARGET, **axes(2)))  # fmt: skip
    if profile is not None:
        data += [level(t, profile.a_min, f"limits ({profile.name})", legendgroup="limits",
                       **axes(1)),
                 level(t, profile.a_max, "limits", legendgroup="limits", showlegend=False,
                       **axes(1))]  # fmt: skip
    last = len(panels) - 1
    data += [line(t, 6.5 * c["fc"], "following (FC)", fill="tozeroy", fillcolor=FOLLOWING,
                  line={"width": 0, "shape": "hv"}, hoverinfo="skip", **axes(last)),
             line(t, c["gear"], "gear", line={"shape": "hv", "color": "#444"},
                  hovertemplate="%{y:d}", **axes(last))]  # fmt: skip
    out = layout(scenario.name, panels)
    out[f"yaxis{last + 1}"]["range"] = [0, 6.5]
    out["shapes"], out["annotations"] = markers(row)
    return {"data": data, "layout": out}


def overlay_spec(runs, scenario, rows: dict) -> dict:
    """Speed, desired acceleration and gap of every controller on one scenario, a legend
    entry per controller toggling it in every panel; ``rows``: controller -> its scored
    row, for its collision (a solid line) and takeover requests (dashed), in its colour."""
    mine = runs[runs["scenario"] == scenario.name]
    data, shapes = [], []
    has_lead = bool(np.isfinite(mine["gap"].to_numpy(float)).any())
    for n, (controller, color) in enumerate(zip(rows, COLORS, strict=False)):
        f = until_contact(mine[mine["controller"] == controller])
        t = f["t"].to_numpy(dtype=float)
        columns = [
            ms_to_kmh(f["speed"].to_numpy(float)),
            f["a_des"].to_numpy(float),
            f["gap"].to_numpy(float),
            ms_to_kmh(f["lead_speed"].to_numpy(float)),
        ]
        style = {"legendgroup": controller, "line": {"color": color, "width": 1.3}}
        data += [
            line(t, columns[0], controller, **style, **axes(0)),
            line(t, columns[1], controller, showlegend=False, **style, **axes(1)),
        ]
        if has_lead:
            data.append(line(t, columns[2], controller, showlegend=False, **style,
                             **axes(2)))  # fmt: skip
        if n == 0 and has_lead:
            data.append(line(t, columns[3], "vehicle ahead", line={"color": "black",
                             "dash": "dash", "width": 1}, **axes(0)))  # fmt: skip
        shapes += markers(rows[controller], color, group=controller)[0]
    panels = ["speed (km/h)", "desired accel. (m/s²)"] + ["gap (m)"] * has_lead
    out = layout(scenario.name, panels)
    out["shapes"] = shapes
    return {"data": data, "layout": out}


def replay_spec(result) -> dict:
    """Speed, gap, time gap and acceleration of our car over the recorded follower's
    behind a recorded leader (:class:`fuzzyacc.metrics.replay.Replay`), as a plotly.js
    figure."""
    tr, frame = result.trace, until_contact(result.frame)
    t = frame["t"].to_numpy(dtype=float)
    v, gap = frame["speed"].to_numpy(dtype=float), frame["gap"].to_numpy(dtype=float)
    recorded = {"line": {"color": COLORS[4], "width": 1}}
    data = [line(tr.t, ms_to_kmh(tr.speeds[0]), "recorded leader",
                 line={"color": "grey", "width": 1}, **axes(0)),
            line(t, ms_to_kmh(v), "ours", legendgroup="ours", line=HOST, **axes(0)),
            line(t, gap, "ours", legendgroup="ours", showlegend=False, line=HOST, **axes(1)),
            line(t, frame["d_safe"].to_numpy(float), "our safe distance",
                 line={**HOST, "dash": "dash", "width": 1}, **axes(1)),
            line(t, time_gap(v, gap), "ours", legendgroup="ours", showlegend=False, line=HOST,
                 **axes(2)),
            line(t, smoothed_acceleration(t, v), "ours", legendgroup="ours", showlegend=False,
                 line=HOST, **axes(3))]  # fmt: skip
    if tr.followers >= 1:
        follower = tr.speeds[1]
        data += [line(tr.t, ms_to_kmh(follower), "recorded follower", legendgroup="recorded",
                      **recorded, **axes(0)),
                 line(tr.t, tr.gaps[0], "recorded follower", legendgroup="recorded",
                      showlegend=False, **recorded, **axes(1)),
                 line(tr.t, time_gap(follower, tr.gaps[0]), "recorded follower",
                      legendgroup="recorded", showlegend=False, **recorded, **axes(2)),
                 line(tr.t, smoothed_acceleration(tr.t, follower), "recorded follower",
                      legendgroup="recorded", showlegend=False, **recorded,
                      **axes(3))]  # fmt: skip
    out = layout(tr.name, ["speed (km/h)", "gap (m)", "time gap (s)",
                           "accel. (m/s², 0.5 s mean)"])  # fmt: skip
    out["yaxis3"]["range"] = [0, 5]
    return {"data": data, "layout": out}


def platoon_spec(result, trace) -> dict:
    """Speeds down the platoon behind the recorded head: ours, and (where the trace has
    them) the recorded cars, each in a panel of its own on one time axis."""
    frame = result["frame"]
    cars = int(frame["car"].max())
    n_rec = trace.followers if result["recorded"] else 0
    head = {"line": {"color": "black", "width": 1}}
    data = [line(trace.t, ms_to_kmh(trace.speeds[0]), "head", legendgroup="head", **head,
                 **axes(0))]  # fmt: skip
    for k in range(1, cars + 1):
        rows = until_contact(frame[frame["car"] == k])
        data.append(line(rows["t"], ms_to_kmh(rows["speed"]), f"our car {k}",
                         line={"color": COLORS[(k - 1) % len(COLORS)], "width": 1},
                         **axes(0)))  # fmt: skip
    panels = ["ours: speed (km/h)"]
    if n_rec:
        panels.append("recorded: speed (km/h)")
        data.append(line(trace.t, ms_to_kmh(trace.speeds[0]), "head", legendgroup="head",
                         showlegend=False, **head, **axes(1)))  # fmt: skip
        for k in range(1, min(cars, n_rec) + 1):
            data.append(line(trace.t, ms_to_kmh(trace.speeds[k]), trace.cars[k],
                             line={"color": COLORS[(k - 1) % len(COLORS)], "width": 1,
                                   "dash": "dot"}, **axes(1)))  # fmt: skip
    return {"data": data, "layout": layout(trace.name, panels)}
