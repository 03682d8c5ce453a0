"""The road's plan view against closed forms: arcs, clothoids, lane changes, what a radar
on a bend sees, and the errors of road and lane fields."""

import math

import numba as nb
import numpy as np
import pytest

from fuzzyacc.errors import FormatError
from fuzzyacc.scenario import _road as K
from fuzzyacc.scenario.files import load_scenario_file
from fuzzyacc.scenario.road import (
    SAMPLE_M,
    Curve,
    centreline,
    centrelines,
    curvature_knots,
    heading,
)


@nb.njit
def _centre(cl, s0, s):
    """Position, heading and curvature."""
    x, y, tx, ty, kappa = K.centre_at(cl, 0, cl.shape[0], s0, s)
    return x, y, math.atan2(ty, tx), kappa


@nb.njit
def _seen(cl, s0, x, v, s_q, d_q, v_q, dd_q, mount_x=0.0, mount_y=0.0):
    """Range, range rate and azimuth."""
    n = cl.shape[0]
    rx, ry, tx, ty = x, mount_y, 1.0, 0.0
    if n:
        rx, ry, tx, ty = K.radar_frame(cl, 0, n, s0, x, mount_x, mount_y)
    r, rate, dx, dy, _, _, _ = K.seen_from(cl, 0, n, s0, x, v, mount_x, mount_y, rx, ry, tx, ty,
                                           s_q, d_q, v_q, dd_q)  # fmt: skip
    return r, rate, math.atan2(dy, dx)


@nb.njit
def _lane_offset(cl, s0, x, s_q, d_q, turn=0.0):
    """The offset from the host's lane of what the radar sees of a point, its bearing
    off by ``turn`` (rad)."""
    n = cl.shape[0]
    rx, ry, tx, ty = K.radar_frame(cl, 0, n, s0, x, 0.0, 0.0)
    _, _, dx, dy, qtx, qty, qk = K.seen_from(cl, 0, n, s0, x, 0.0, 0.0, 0.0, rx, ry, tx, ty, s_q,
                                             d_q, 0.0, 0.0)  # fmt: skip
    ex = (math.cos(turn) - 1.0) * dx - math.sin(turn) * dy
    ey = math.sin(turn) * dx + (math.cos(turn) - 1.0) * dy
    return K.lane_offset(tx, ty, qtx, qty, qk, d_q, ex, ey), rx, ry, tx, ty, dx + ex, dy + ey


@nb.njit
def _offset(x, y, kappa):
    return K.path_offset(x, y, kappa)


@nb.njit
def _lateral(lat_t, lat_d, t):
    return K.lateral_at(lat_t, lat_d, 0, t)


def _arc(radius=250.0, start=100.0, length=600.0, transition=0.0, left=True):
    xs, ks = curvature_knots([Curve(start, length, radius, transition, left)])
    return centreline(xs, ks)


@pytest.mark.parametrize("left", [True, False])
def test_an_arc_ends_where_the_circle_does(left):
    s0, cl = _arc(radius=250.0, length=200.0, left=left)
    sign = 1.0 if left else -1.0
    x, y, th, kappa = _centre(cl, s0, 300.0)  # 200 m into the arc: 0.8 rad
    assert x == pytest.approx(100.0 + 250.0 * math.sin(0.8), abs=1e-6)
    assert y == pytest.approx(sign * 250.0 * (1.0 - math.cos(0.8)), abs=1e-6)
    assert th == pytest.approx(sign * 0.8, abs=1e-12)
    # between samples too (the cubic interpolation), and straight on after the bend
    x, y, _, kappa = _centre(cl, s0, 100.0 + 0.37 * SAMPLE_M * 51)
    a = 0.37 * SAMPLE_M * 51 / 250.0
    assert math.hypot(x - 100.0 - 250.0 * math.sin(a), y - sign * 250.0 * (1 - math.cos(a))) < 1e-6
    assert kappa == pytest.approx(sign / 250.0)
    x, y, th, kappa = _centre(cl, s0, 400.0)
    assert th == pytest.approx(sign * 0.8) and kappa == 0.0
    assert x == pytest.approx(100.0 + 250.0 * math.sin(0.8) + 100.0 * math.cos(0.8), abs=1e-6)


def test_a_clothoid_turns_by_half_its_curvature_times_its_length():
    xs, ks = curvature_knots([Curve(50.0, 100.0, 125.0, 60.0)])
    assert xs == [0.0, 50.0, 110.0, 210.0, 270.0] and ks[2] == pytest.approx(1 / 125.0)
    assert heading(xs, ks, [110.0])[0] == pytest.approx(60.0 / (2 * 125.0))
    assert heading(xs, ks, [400.0])[0] == pytest.approx((60.0 + 100.0) / 125.0)
    # the clothoid's end from the Fresnel integrals' series, theta = L / 2R
    s0, cl = centreline(xs, ks)
    x, y, _, _ = _centre(cl, s0, 110.0)
    theta = 60.0 / (2 * 125.0)
    assert x == pytest.approx(50.0 + 60.0 * (1 - theta**2 / 10 + theta**4 / 216), abs=1e-5)
    assert y == pytest.approx(60.0 * theta / 3 * (1 - theta**2 / 14 + theta**4 / 440), abs=1e-5)


def _fresnel_c(theta):
    """The clothoid's x over its length, at the turn ``theta`` (the series to theta**6)."""
    return 1 - theta**2 / 10 + theta**4 / 216 - theta**6 / 9360


def _fresnel_s(theta):
    """Its y over ``length * theta / 3``."""
    return 1 - theta**2 / 14 + theta**4 / 440 - theta**6 / 25200


def test_a_knot_between_samples_splits_the_integration():
    """A clothoid whose crest falls between samples: every sample on it is where the
    Fresnel integrals say (the integration splits at the knot); between the samples
    around it the heading, linear there, is off by at most ``SAMPLE_M**2 / 8`` times
    the curvature's slope, and the cubic by the curvature's kink (about ``SAMPLE_M**3``
    times its change of slope / 200)."""
    length, radius = 60.9, 125.0
    xs, ks = curvature_knots([Curve(50.3, 0.0, radius, length)])
    s0, cl = centreline(xs, ks)
    crest = 50.3 + length
    assert s0 == 50.3 and ((crest - s0) / SAMPLE_M) % 1 > 0.1  # the crest between samples
    for i in range(1, int((crest - s0) / SAMPLE_M) + 1):
        u = i * SAMPLE_M
        theta = u * u / (2 * radius * length)
        x, y, th, _ = _centre(cl, s0, s0 + u)
        assert x == pytest.approx(s0 + u * _fresnel_c(theta), abs=1e-9)
        assert y == pytest.approx(u * theta / 3 * _fresnel_s(theta), abs=1e-9)
        assert th == pytest.approx(theta, abs=1e-12)
    theta = length / (2 * radius)
    x, y, th, _ = _centre(cl, s0, crest)
    assert abs(th - theta) < SAMPLE_M**2 / 8 / (radius * length)
    kink = 2.0 / (radius * length)
    crest_x, crest_y = s0 + length * _fresnel_c(theta), length * theta / 3 * _fresnel_s(theta)
    assert 1e-7 < math.hypot(x - crest_x, y - crest_y) < SAMPLE_M**3 * kink / 100.0


def test_the_series_cosine_and_sine_are_the_librarys():
    for d in (0.0, 1e-9, -0.05, 0.13, -0.2, 0.2000001, 0.7, -2.5):
        c, s = K.cos_sin(d)
        assert c == pytest.approx(math.cos(d), abs=1e-13)
        assert s == pytest.approx(math.sin(d), abs=1e-13)


@nb.njit
def _foot_offset(cl, s0, px, py, s):
    """The signed distance of a plan point from the reference line, its foot by
    Newton's steps from station ``s``."""
    n = cl.shape[0]
    for _ in range(20):
        qx, qy, qtx, qty, _ = K.centre_at(cl, 0, n, s0, s)
        s += (px - qx) * qtx + (py - qy) * qty
    qx, qy, qtx, qty, _ = K.centre_at(cl, 0, n, s0, s)
    return -(px - qx) * qty + (py - qy) * qtx


@pytest.mark.parametrize("turn", [0.005, -0.02])
def test_a_report_off_in_bearing_is_placed_across_the_lane(turn):
    """A report whose bearing is off: its offset from the lane, from the osculating
    circle at the vehicle, is the plan point's true distance from the line, on an arc
    and on a clothoid (then to a fraction of a millimetre)."""
    for curve, x, s_q, tol in ((Curve(0.0, 2000.0, 250.0), 100.0, 180.0, 1e-7),
                               (Curve(100.0, 100.0, 125.0, 50.0), 60.0, 130.0, 3e-4)):  # fmt: skip
        s0, cl = centreline(*curvature_knots([curve]))
        for d in (0.0, 3.5, -3.5):
            lateral, rx, ry, tx, ty, dx, dy = _lane_offset(cl, s0, x, s_q, d, turn)
            px, py = rx + dx * tx - dy * ty, ry + dx * ty + dy * tx
            truth = _foot_offset(cl, s0, px, py, s_q)
            assert abs(truth - d) > 0.3 * abs(turn) * (s_q - x)  # the error is not nothing
            assert lateral == pytest.approx(truth, abs=tol)


def test_a_straight_road_has_no_samples_and_no_bends():
    xs, ks = curvature_knots([])
    s0, cl = centreline(xs, ks)
    assert cl.shape == (0, 5)
    assert _centre(cl, s0, 123.4) == (123.4, 0.0, 0.0, 0.0)


def test_a_batch_of_roads_gives_each_road_its_own_samples():
    """The roads of a batch are sampled side by side into one array, on all threads:
    each road's rows are those the one-road kernel gives it alone, a straight road
    has none, and the bounds hold them in the batch's order."""
    curved = [
        [Curve(100.0, 600.0, 250.0)],
        [],
        [Curve(50.3, 80.0, 400.0, 60.0, False), Curve(700.0, 40.0, 125.0, 30.0)],
        [Curve(0.0, 10.0, 1500.0, 5.0)],
    ]
    roads = [curvature_knots(c) for c in curved]
    s0, first, samples = centrelines(roads)
    assert first[0] == 0 and first[-1] == samples.shape[0] and np.all(np.diff(first) >= 0)
    for r, (xs, ks) in enumerate(roads):
        rows = samples[first[r] : first[r + 1]]
        if not curved[r]:
            assert rows.shape[0] == 0
            continue
        alone = np.empty_like(rows)
        K.plan_view(np.asarray(xs), np.asarray(ks), s0[r], alone)
        assert s0[r] == curved[r][0].start  # where the first bend begins
        np.testing.assert_array_equal(rows, alone)
        assert rows.shape[0] == math.ceil((xs[-1] - s0[r]) / SAMPLE_M) + 1


@pytest.mark.parametrize(("radius", "tol"), [(10.0, 1e-12), (20.0, 1e-14), (125.0, 1e-14)])
def test_the_samples_cosine_and_sine_are_the_headings(radius, tol):
    """Between the library's values every few samples, a sample's cosine and sine come
    by the angle sum from the one before: they stay those of its heading."""
    _, cl = centreline(*curvature_knots([Curve(10.0, 600.0, radius, 30.0)]))
    assert cl.shape[0] > 3 * K.RESYNC
    np.testing.assert_allclose(cl[:, 3], np.cos(cl[:, 2]), rtol=0, atol=tol)
    np.testing.assert_allclose(cl[:, 4], np.sin(cl[:, 2]), rtol=0, atol=tol)


def test_a_radar_on_a_bend_sees_the_chord():
    s0, cl = _arc(radius=250.0, start=0.0, length=2000.0)
    # 50 m ahead along the arc: a chord of 2 R sin(s / 2R) at half the arc's angle
    rng, rate, az = _seen(cl, s0, 100.0, 20.0, 150.0, 0.0, 20.0, 0.0)
    assert rng == pytest.approx(500.0 * math.sin(0.1), abs=1e-6)
    assert az == pytest.approx(0.1, abs=1e-9) and rate == pytest.approx(0.0, abs=1e-9)
    # a car in the lanes beside at the same angular speed: no range rate, and its
    # offset from the host's predicted path (the circle) is the lane width
    for d in (3.5, -3.5):
        rng, rate, az = _seen(cl, s0, 100.0, 20.0, 150.0, d, 20.0, 0.0)
        assert rate == pytest.approx(0.0, abs=1e-9)
        x, y = rng * math.cos(az), rng * math.sin(az)
        assert _offset(x, y, 1 / 250.0) == pytest.approx(d, abs=1e-9)
        assert abs(_offset(x, y, 0.0)) > abs(d) + 3.0 or d < 0  # a straight path misjudges it


def test_the_lane_path_holds_where_the_circle_does_not():
    """Past a bend's end the road runs straight on while the host, still on the arc,
    predicts a circle: the lane's geometry still places the car ahead in its lane."""
    s0, cl = _arc(radius=250.0, start=0.0, length=300.0)
    for d in (0.0, 3.5, -1.2):
        assert _lane_offset(cl, s0, 280.0, 340.0, d)[0] == pytest.approx(d, abs=1e-6)
    rng, _, az = _seen(cl, s0, 280.0, 20.0, 340.0, 0.0, 20.0, 0.0)
    assert abs(_offset(rng * math.cos(az), rng * math.sin(az), 1 / 250.0)) > 2.5


@nb.njit
def _sight(cl, s0, kmax, x, s_q, d_q, mount_x, mount_y, max_range):
    """Whether :func:`out_of_sight` culls the point, and the range and distance ahead
    the lookup gives it."""
    n = cl.shape[0]
    rx, ry, tx, ty = K.radar_frame(cl, 0, n, s0, x, mount_x, mount_y)
    rng, _, dx, _, _, _, _ = K.seen_from(cl, 0, n, s0, x, 0.0, mount_x, mount_y, rx, ry, tx,
                                         ty, s_q, d_q, 0.0, 0.0)  # fmt: skip
    reach = abs(d_q) + math.sqrt(mount_x * mount_x + mount_y * mount_y)
    return K.out_of_sight(kmax, x, s_q, reach, max_range), rng, dx


@pytest.mark.parametrize("least_radius", [10.0, 60.0, 400.0])
def test_a_point_culled_without_a_lookup_is_out_of_range_or_behind(least_radius):
    """The bound that spares the radar a centreline lookup never culls a point the
    lookup would place in range and ahead, on random winding roads down to a 10 m
    radius; on gentle roads it culls most points far along them and just behind."""
    rng = np.random.default_rng(5)
    culled = far = 0
    for _ in range(40):
        curves, start = [], 0.0
        for _ in range(6):
            start += rng.uniform(0.0, 80.0)
            c = Curve(start, rng.uniform(5.0, 150.0), rng.uniform(least_radius, 4 * least_radius),
                      rng.choice([0.0, rng.uniform(1.0, 60.0)]), bool(rng.integers(2)))  # fmt: skip
            curves.append(c)
            start += c.length + 2 * c.transition
        xs, ks = curvature_knots(curves)
        s0, cl = centreline(xs, ks)
        kmax = max(abs(k) for k in ks)
        for _ in range(200):
            x = rng.uniform(-50.0, xs[-1] + 50.0)
            s_q = x + rng.uniform(-250.0, 400.0)
            d_q, mx, my = rng.uniform(-7.0, 7.0), rng.uniform(-1.0, 3.0), rng.uniform(-1.0, 1.0)
            out, r, dx = _sight(cl, s0, kmax, x, s_q, d_q, mx, my, 150.0)
            assert not out or r > 150.0 or dx < 0.0, (least_radius, x, s_q, d_q, mx, my)
            culled += out
            far += s_q - x > 200.0 or -150.0 < s_q - x < -20.0
    if least_radius >= 400.0:
        assert culled > 0.9 * far
    assert culled > 0


def test_on_a_straight_road_the_radar_reads_the_gap_exactly():
    empty = np.zeros((0, 5))
    assert _seen(empty, 0.0, 100.0, 25.0, 137.3, 0.0, 20.0, 0.0) == (137.3 - 100.0, -5.0, 0.0)
    rng, rate, az = _seen(empty, 0.0, 100.0, 25.0, 140.0, 3.0, 25.0, 1.0)
    assert rng == pytest.approx(math.hypot(40.0, 3.0)) and az == pytest.approx(math.atan2(3, 40))
    assert rate == pytest.approx(1.0 * 3.0 / rng)  # only the lateral motion moves it
    # a radar mounted 0.5 m to the left sees the point 0.5 m nearer its axis
    _, _, az = _seen(empty, 0.0, 100.0, 25.0, 140.0, 3.0, 25.0, 0.0, 0.0, 0.5)
    assert az == pytest.approx(math.atan2(2.5, 40.0))


def test_a_lane_change_is_a_minimum_jerk_quintic():
    lat_t, lat_d = np.array([[0.0, 2.0, 5.0]]), np.array([[3.5, 3.5, 0.0]])
    assert _lateral(lat_t, lat_d, 1.0) == (3.5, 0.0)
    assert _lateral(lat_t, lat_d, 9.0) == (0.0, 0.0)
    d, rate = _lateral(lat_t, lat_d, 3.5)  # halfway: half across at 15/8 of the mean speed
    assert d == pytest.approx(1.75) and rate == pytest.approx(-1.875 * 3.5 / 3.0)
    # the rate is the derivative of the offset, and it starts and ends at rest
    h = 1e-6
    for t in (2.3, 3.1, 4.6):
        numeric = (_lateral(lat_t, lat_d, t + h)[0] - _lateral(lat_t, lat_d, t - h)[0]) / (2 * h)
        assert _lateral(lat_t, lat_d, t)[1] == pytest.approx(numeric, rel=1e-6)
    assert abs(_lateral(lat_t, lat_d, 2.0 + 1e-9)[1]) < 1e-6


def test_path_offset_is_the_signed_distance_to_the_circle():
    for kappa in (1 / 125.0, -1 / 300.0):
        r = 1.0 / kappa
        for angle, d in ((0.2, 1.0), (0.4, -2.0)):
            radius = abs(r) - d * np.sign(r)  # d to the left of the path
            x = radius * math.sin(angle)
            y = r - np.sign(r) * radius * math.cos(angle)
            assert _offset(x, y, kappa) == pytest.approx(d, abs=1e-9)
    assert _offset(40.0, 1.2, 0.0) == 1.2


def _scenario(tmp_path, body):
    f = tmp_path / "road.yaml"
    f.write_text("duration_s: 10\nhost: {speed_kmh: 80, set_speed_kmh: 80, lane: 2}\n" + body)
    return load_scenario_file(f)[0]


def test_lanes_and_lane_changes_read_from_a_file(tmp_path):
    s = _scenario(tmp_path, "road: {lanes: 3, lane_width_m: 3.6, curves: [{start_m: 100, "
                  "radius_m: 400, length_m: 200, transition_m: 50, turn: right}]}\n"
                  "vehicles:\n  - {gap_m: 30, speed_kmh: 70, lane: 3, offset_m: -0.3, events: "
                  "[{at_s: 2, cut_in: {duration_s: 4}}, {at_s: 8, cut_out: true}]}\n")  # fmt: skip
    lead = s.vehicles()[0]
    assert lead.t_in == 0.0 and lead.gap0 == 30.0
    assert lead.lateral_t == (0.0, 2.0, 6.0, 8.0, 11.0)
    assert lead.lateral_d == pytest.approx((3.3, 3.3, -0.3, -0.3, 3.3))  # out to lane 3
    assert s.curvature_x == [0.0, 100.0, 150.0, 350.0, 400.0]
    assert s.curvature[2] == pytest.approx(-1 / 400.0)
    assert s.radar.half_width is None and s.in_path_half_width == pytest.approx(1.8)


@pytest.mark.parametrize(
    "body, message",
    [
        (
            "road: {curves: [{start_m: 0, radius_m: 200, length_m: 100}, "
            "{start_m: 50, radius_m: 300, length_m: 10}]}\n",
            r"road: .*starts at 50 m, inside",
        ),
        ("road: {lanes: 1}\n", r"host.lane: 2, the road has 1 lane"),
        ("road: {lanes: 2}\nlead: {gap_m: 20, speed_kmh: 50, lane: 3}\n", r"lead.lane: 3"),
        ("lead: {gap_m: 20, speed_kmh: 50, lane: 1}\n", r"host.lane: 2, the road has 1 lane"),
        (
            "road: {lanes: 2}\nlead: {gap_m: 20, speed_kmh: 50, in_lane_s: [0, 5]}\n",
            r"lead.in_lane_s: on a road with lanes",
        ),
        (
            "road: {lanes: 2}\nlead: {gap_m: 20, speed_kmh: 50, lane: 1, events: "
            "[{at_s: 1, cut_in: {gap_m: 10}}]}\n",
            r"cut_in.gap_m: on a road with lanes",
        ),
        (
            "road: {lanes: 2}\nlead: {gap_m: 20, speed_kmh: 50, "
            "events: [{at_s: 1, cut_in: true}]}\n",
            r"lead.lane: a vehicle that cuts in starts in another lane",
        ),
        (
            "road: {lanes: 2}\nlead: {gap_m: 20, speed_kmh: 50, events: [{at_s: 1, lane_change: "
            "{to_lane: 1, duration_s: 4}}, {at_s: 3, lane_change: {to_lane: 2}}]}\n",
            r"lead.events\[1\]: starts at 3 s, before the lane change before it ends \(5 s\)",
        ),
        (
            "road: {curves: [{start_m: 0, radius_m: 5, length_m: 10}]}\n",
            r"road.curves\[0\].radius_m",
        ),
        (
            "road: {curves: [{start_m: 99000, radius_m: 500, length_m: 5000}]}\n",
            r"road: curves: the bends end at 104000 m, beyond 100000 m",
        ),
    ],
)
def test_road_and_lane_mistakes_name_the_field(tmp_path, body, message):
    with pytest.raises(FormatError, match=message):
        _scenario(tmp_path, body)
