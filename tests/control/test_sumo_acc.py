"""Our SUMO ACC law against Eclipse SUMO itself: the same lead, the same parameters,
SUMO's own point-mass update (Euler: the speed first, the position with the new speed;
the acceleration within the vehicle type's accel and decel). Runs where libsumo is
installed (the test extra)."""

from __future__ import annotations

import subprocess

import numpy as np
import pytest

from fuzzyacc.control.peers import SumoACC, peer_parameters

libsumo = pytest.importorskip("libsumo", reason="libsumo (PyPI, the test extra) not installed")
sumo = pytest.importorskip("sumo")

DT = 0.1  # s, SUMO's step
LENGTH = 5.0  # m, the lead's length
ACCEL, DECEL = 2.6, 4.5  # m/s², the follower's vehicle type
SET_SPEED = 30.0  # m/s, the follower's maximum speed: its set speed


def _lead_speed(t):
    """70 s: 20 m/s, down to 12.5 at 1.5 m/s² from 10 s, back up at 1 m/s² from 30 s,
    down again at 2.5 m/s² to 8 m/s from 50 s."""
    v = 20.0 - 1.5 * np.clip(t - 10.0, 0.0, 5.0) + 1.0 * np.clip(t - 30.0, 0.0, 7.5)
    return v - 2.5 * np.clip(t - 50.0, 0.0, 4.8)


def _run_sumo(tmp_path, p) -> np.ndarray:
    """Rows (t, lead position, lead speed, follower position, follower speed) per step."""
    (tmp_path / "n.nod.xml").write_text(
        '<nodes><node id="a" x="0" y="0"/><node id="b" x="5000" y="0"/></nodes>'
    )
    (tmp_path / "e.edg.xml").write_text(
        '<edges><edge id="ab" from="a" to="b" numLanes="1" speed="50"/></edges>'
    )
    net = tmp_path / "road.net.xml"
    netconvert = f"{sumo.SUMO_HOME}/bin/netconvert"
    subprocess.run([netconvert, "-n", str(tmp_path / "n.nod.xml"), "-e",
                    str(tmp_path / "e.edg.xml"), "-o", str(net), "--no-warnings"],
                   check=True, capture_output=True)  # fmt: skip
    common = 'minGap="0" sigma="0" speedFactor="1" speedDev="0" emergencyDecel="9"'
    routes = tmp_path / "r.rou.xml"
    routes.write_text(f"""<routes>
<vType id="lead" length="{LENGTH}" accel="9" decel="9" maxSpeed="50" {common}/>
<vType id="acc" carFollowModel="ACC" tau="{p["time_gap"]}" length="5" accel="{ACCEL}"
 decel="{DECEL}" maxSpeed="{SET_SPEED}" {common}/>
<route id="r" edges="ab"/>
<vehicle id="L" type="lead" route="r" depart="0" departPos="60" departSpeed="20"/>
<vehicle id="F" type="acc" route="r" depart="0" departPos="0" departSpeed="20"/>
</routes>""")
    libsumo.start(["sumo", "-n", str(net), "-r", str(routes), "--step-length", str(DT),
                   "--no-step-log", "true", "--no-warnings", "true"])  # fmt: skip
    try:
        libsumo.simulationStep()  # both enter
        libsumo.vehicle.setSpeedMode("L", 0)  # the lead drives its profile exactly
        rows = []
        for _ in range(700):
            t = libsumo.simulation.getTime()
            libsumo.vehicle.setSpeed("L", float(_lead_speed(t + DT)))
            v = libsumo.vehicle
            rows.append((t, v.getLanePosition("L"), v.getSpeed("L"), v.getLanePosition("F"),
                         v.getSpeed("F")))  # fmt: skip
            libsumo.simulationStep()
    finally:
        libsumo.close()
    return np.array(rows)


def test_our_law_on_a_point_mass_is_sumo(tmp_path):
    p = peer_parameters()["sumo-acc"]
    rows = _run_sumo(tmp_path, p)
    t, x_lead, v_lead, x_sumo, v_sumo = rows.T
    assert t[-1] - t[0] >= 69.9 and v_lead.min() < 9.0  # the lead's whole profile ran
    law = SumoACC([SET_SPEED])
    x, v = x_sumo[0], v_sumo[0]
    xs, vs = [x], [v]
    for n in range(t.size - 1):  # the radar: the gap and the lead's speed at step start
        gap = x_lead[n] - LENGTH - x
        a = law.step(gap, v_lead[n] - v, v)[0]
        v = min(max(v + a * DT, v - DECEL * DT, 0.0), v + ACCEL * DT)
        x += v * DT
        xs.append(x)
        vs.append(v)
    gap_ours = x_lead - LENGTH - np.array(xs)
    gap_sumo = x_lead - LENGTH - x_sumo
    assert np.abs(gap_ours - gap_sumo).max() < 0.5  # the bounds ...
    assert np.abs(np.array(vs) - v_sumo).max() < 0.2
    # ... and in fact the same law and update, to rounding (without SUMO's d0 margin the
    # gap would differ by 0.4 m here)
    assert np.abs(gap_ours - gap_sumo).max() < 1e-6
    assert gap_sumo.min() > 5.0 and np.ptp(v_sumo) > 10.0  # a real follow, not a cruise
