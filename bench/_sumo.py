"""Eclipse SUMO (libsumo, in-process) running N leader/follower pairs, the follower on
SUMO's ACC model, each pair on a road of its own; the leaders drive the bench's follow
profiles, one ramp at a time through ``slowDown`` (SUMO ramps the speed itself, so the
run is SUMO's stepping and nothing of ours)."""

from __future__ import annotations

import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

ROAD_M = 5000.0
SPACING_M = 20.0  # between the parallel roads


def _network(folder: Path, pairs: int) -> Path:
    import sumo

    nodes = "".join(f'<node id="a{i}" x="0" y="{i * SPACING_M}"/><node id="b{i}" x="{ROAD_M}" '
                    f'y="{i * SPACING_M}"/>' for i in range(pairs))  # fmt: skip
    edges = "".join(f'<edge id="e{i}" from="a{i}" to="b{i}" numLanes="1" speed="50"/>'
                    for i in range(pairs))  # fmt: skip
    (folder / "n.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (folder / "e.edg.xml").write_text(f"<edges>{edges}</edges>")
    net = folder / "road.net.xml"
    subprocess.run([f"{sumo.SUMO_HOME}/bin/netconvert", "-n", str(folder / "n.nod.xml"), "-e",
                    str(folder / "e.edg.xml"), "-o", str(net), "--no-warnings"],
                   check=True, capture_output=True)  # fmt: skip
    return net


def _routes(folder: Path, scenarios, gaps) -> Path:
    common = 'minGap="0" sigma="0" speedFactor="1" speedDev="0" length="5" emergencyDecel="9"'
    lines = [f'<vType id="lead" accel="9" decel="9" maxSpeed="50" {common}/>',
             f'<vType id="acc" carFollowModel="ACC" tau="1.0" accel="2.6" decel="4.5" '
             f'maxSpeed="36" {common}/>']  # fmt: skip
    for i, (s, gap) in enumerate(zip(scenarios, gaps, strict=True)):
        v0 = s.lead_speeds[0]
        lines.append(f'<route id="r{i}" edges="e{i}"/>')
        lines.append(f'<vehicle id="L{i}" type="lead" route="r{i}" depart="0" '
                     f'departPos="{gap + 5.0:.3f}" departSpeed="{v0:.4f}"/>')  # fmt: skip
        lines.append(f'<vehicle id="F{i}" type="acc" route="r{i}" depart="0" departPos="0" '
                     f'departSpeed="{s.speed0:.4f}"/>')  # fmt: skip
    path = folder / "r.rou.xml"
    path.write_text("<routes>" + "".join(lines) + "</routes>")
    return path


def run_pairs(scenarios, dt: float, duration: float) -> dict:
    """Run the pairs; returns wall seconds of the stepping, steps, vehicles and the
    vehicle-seconds simulated (every vehicle, leaders included)."""
    import libsumo

    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        gaps = [max(s.speed0 * 1.0, 5.0) for s in scenarios]  # SUMO's tau = 1 s
        net, routes = _network(folder, len(scenarios)), _routes(folder, scenarios, gaps)
        libsumo.start(["sumo", "-n", str(net), "-r", str(routes), "--step-length", str(dt),
                       "--no-step-log", "true", "--no-warnings", "true",
                       "--collision.action", "none"])  # fmt: skip
        try:
            libsumo.simulationStep()  # all enter
            for i in range(len(scenarios)):
                libsumo.vehicle.setSpeedMode(f"L{i}", 0)
            ramps = [_ramps(s) for s in scenarios]
            steps = round(duration / dt)
            start = time.perf_counter()
            for _ in range(steps):
                t = libsumo.simulation.getTime()
                for i, plan in enumerate(ramps):
                    while plan and plan[0][0] <= t + 1e-9:
                        _, speed, span = plan.pop(0)
                        libsumo.vehicle.slowDown(f"L{i}", speed, span)
                libsumo.simulationStep()
            wall = time.perf_counter() - start
            vehicles = libsumo.vehicle.getIDCount()
        finally:
            libsumo.close()
    return {"wall_s": wall, "steps": steps, "vehicles": vehicles,
            "vehicle_s": vehicles * steps * dt}  # fmt: skip


def _ramps(s) -> list[tuple[float, float, float]]:
    """The lead's profile as (start time, target speed, duration) ramps."""
    t, v = np.asarray(s.lead_times), np.asarray(s.lead_speeds)
    out = []
    for k in range(len(t) - 1):
        if v[k + 1] != v[k] and t[k + 1] > t[k]:
            out.append((float(t[k]), float(v[k + 1]), float(t[k + 1] - t[k])))
    return out
