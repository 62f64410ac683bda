"""Path construction: clothoid geometry, pushback mirroring, polyline smoothing (thesis 5.6.1)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from etaxi_cosim.errors import InputError
from etaxi_cosim.params import FLEETS_DIR
from etaxi_cosim.path import (
    STOP_SPEED_MPS,
    _path_from_polyline,
    path_from_polyline,
    path_from_route_table,
    smoothest_path,
)

TABLE_5_1 = FLEETS_DIR / "routes" / "thesis_table_5_1.csv"


def write_route(
    tmp_path, rows, header="element,length_m,radius_m,transition_m,step_m,speed_limit_mps"
):
    p = tmp_path / "route.csv"
    p.write_text(header + "\n" + "\n".join(rows) + "\n")
    return p


def test_table_5_1_length_and_end_heading():
    path = path_from_route_table(TABLE_5_1)
    # Table 5.1: sum of element lengths (transitions included) is 5457 m
    assert path.length_m == pytest.approx(5457.0, abs=1e-9)
    # end heading = sum over curves of (L + l_t) / R (a clothoid of length l_t turns l_t/(2R) twice)
    expected = (372 + 20) / 250 - (215 + 40) / 100 + (215 + 30) / 200 + (115 + 30) / 450
    assert path.heading_rad[-1] == pytest.approx(expected, abs=1e-12)
    # the route starts and ends at the quasi-zero speed of section 5.4.2
    assert path.speed_limit_mps[0] == path.speed_limit_mps[-1] == STOP_SPEED_MPS


def test_clothoid_curvature_is_continuous_and_linear():
    path = path_from_route_table(TABLE_5_1)
    k = path.curvature_1pm
    # clothoid slopes of Table 5.1: 1/(R l_t); the largest is 1/(100 * 40)
    max_slope = 1 / (100 * 40)
    jumps = np.abs(np.diff(k)) / np.diff(path.s_m)
    assert jumps.max() <= max_slope * (1 + 1e-9)
    # in the arc of corner 2 the curvature is -1/100
    arc = (path.s_m > 2912 + 40 + 1) & (path.s_m < 3207 - 40 - 1)
    np.testing.assert_allclose(k[arc], -0.01, atol=1e-12)
    # dkappa/ds equals the clothoid slope in the middle of the entry transition of corner 2
    mid = np.argmin(np.abs(path.s_m - (2912 + 20)))
    assert path.dcurvature_1pm2[mid] == pytest.approx(-1 / (100 * 40), rel=1e-9)
    # heading increments agree with the integral of the curvature (exact for linear curvature)
    dpsi = np.diff(path.heading_rad)
    np.testing.assert_allclose(dpsi, 0.5 * (k[:-1] + k[1:]) * np.diff(path.s_m), atol=1e-12)


def test_arc_nodes_lie_on_the_circle(tmp_path):
    route = write_route(tmp_path, ["curve,157.0796,50,0,1,8"])
    path = path_from_route_table(route)
    # a left arc of R = 50 m starting at the origin heading +x has its centre at (0, 50)
    r = np.hypot(path.x_m - 0.0, path.y_m - 50.0)
    np.testing.assert_allclose(r, 50.0, atol=1e-4)
    assert path.heading_rad[-1] == pytest.approx(math.pi, abs=1e-5)


def test_clothoid_end_position_matches_fresnel(tmp_path):
    from scipy.special import fresnel

    lt, radius = 40.0, 100.0
    route = write_route(tmp_path, [f"curve,1e-9,{radius},{lt},0.5,8"])
    path = path_from_route_table(route)
    # entry clothoid: x + i y = int_0^l exp(i s^2/(2 R l)) ds -> Fresnel integrals
    a = math.sqrt(math.pi * radius * lt)
    s_, c_ = fresnel(lt / a)
    k = np.argmin(np.abs(path.s_m - lt))
    assert path.x_m[k] == pytest.approx(a * c_, abs=1e-4)
    assert path.y_m[k] == pytest.approx(a * s_, abs=1e-4)


def test_pushback_leg_is_mirrored(tmp_path):
    header = "element,length_m,radius_m,transition_m,step_m,speed_limit_mps,reverse,stop_s"
    route = write_route(
        tmp_path,
        [
            "straight,30,,,5,2,true,",
            "curve,47.12389,30,0,1,2,true,20",
            "straight,100,,,10,8,false,",
        ],
        header,
    )
    path = path_from_route_table(route)
    k_cusp = path.node_index(30 + 47.12389)
    assert path.reverse[:k_cusp].all() and not path.reverse[k_cusp:].any()
    # the reversal point is a stop with the quasi-zero limit (section 5.6.1)
    assert path.stop_flags[k_cusp] and path.speed_limit_mps[k_cusp] == STOP_SPEED_MPS
    assert dict(path.stops)[path.s_m[k_cusp]] == 20.0
    # the travelled heading turns by pi at the cusp
    assert path.heading_rad[k_cusp] - path.heading_rad[k_cusp - 1] == pytest.approx(
        math.pi, abs=0.05
    )
    fwd = path.forward_equivalent()
    # curvature of the mirrored leg changes sign, the forward leg keeps it
    np.testing.assert_allclose(fwd.curvature_1pm[:k_cusp], -path.curvature_1pm[:k_cusp])
    np.testing.assert_allclose(fwd.curvature_1pm[k_cusp:], path.curvature_1pm[k_cusp:])
    # heading of the equivalent is continuous
    assert np.abs(np.diff(fwd.heading_rad)).max() < 0.05
    # Figure 5.20: the mirrored leg is the reflection of the pushback leg about the axis through
    # the reversal point perpendicular to the forward track
    c = np.array([path.x_m[k_cusp], path.y_m[k_cusp]])
    h = np.array([math.cos(path.heading_rad[k_cusp]), math.sin(path.heading_rad[k_cusp])])
    pts = np.column_stack([path.x_m[:k_cusp], path.y_m[:k_cusp]])
    mirrored = pts - 2 * ((pts - c) @ h)[:, None] * h
    fpts = np.column_stack([fwd.x_m[:k_cusp], fwd.y_m[:k_cusp]])
    # the equivalent's coordinates are integrated at node resolution: 1 m steps on the arc
    np.testing.assert_allclose(fpts, mirrored, atol=0.05)
    # forward part untouched
    np.testing.assert_allclose(fwd.x_m[k_cusp:], path.x_m[k_cusp:], atol=1e-9)


def test_polyline_of_a_circle_has_its_curvature_without_spikes():
    radius = 60.0
    ang = np.linspace(0, math.pi / 2, 10)  # vertices every ~10.5 m
    x, y = radius * np.sin(ang), radius * (1 - np.cos(ang))
    x = np.concatenate([np.linspace(-100, 0, 6)[:-1], x, x[-1] + 0 * np.linspace(0, 1, 5)[1:]])
    y = np.concatenate([np.zeros(5), y, y[-1] + np.linspace(0, 100, 5)[1:]])
    path = path_from_polyline(x, y, 8.0, step_m=2.0, smoothing_m=6.0)
    # interior of the arc: curvature close to 1/R (smoothing spreads the ends of the arc)
    k = path.curvature_1pm
    arc_mid = (path.s_m > path.length_m / 2 - 15) & (path.s_m < path.length_m / 2 + 15)
    np.testing.assert_allclose(k[arc_mid], 1 / radius, rtol=0.1)
    # no spikes at vertices: curvature never exceeds the arc's by more than the smoothing overshoot
    assert np.abs(k).max() < 1.3 / radius
    # total turn is preserved
    assert path.heading_rad[-1] - path.heading_rad[0] == pytest.approx(math.pi / 2, abs=0.02)
    # dkappa/ds is bounded (finite differences of the raw polyline would give (pi/18)/10.5 m^-2
    # curvature jumps at every vertex)
    assert np.abs(path.dcurvature_1pm2).max() < 0.02


def test_polyline_sharp_corner_is_smoothed_within_a_metre():
    x = np.array([0.0, 100.0, 100.0])
    y = np.array([0.0, 0.0, 100.0])
    path = path_from_polyline(x, y, [10.0, 10.0, 10.0], step_m=1.0, smoothing_m=6.0)
    # curvature bounded: a 90 deg vertex becomes a bend of about the smoothing length
    assert np.abs(path.curvature_1pm).max() < 0.5
    # the smoothed track stays close to the polyline away from the corner and cuts the corner
    # by only a few metres
    far = path.s_m < 70
    assert np.abs(path.y_m[far]).max() < 0.5
    d_corner = np.min(np.hypot(path.x_m - 100, path.y_m))
    assert d_corner < 5.0


def test_polyline_pushback_flags_and_cusp_stop():
    x = np.array([0.0, 0.0, 0.0, 50.0, 100.0])
    y = np.array([40.0, 20.0, 0.0, 0.0, 0.0])
    rev = [True, True, False, False, False]
    path = path_from_polyline(x, y, 5.0, step_m=2.0, reverse=rev, smoothing_m=2.0)
    assert path.reverse[0] and not path.reverse[-1]
    k = int(np.flatnonzero(~path.reverse)[0])
    assert path.stop_flags[k] and path.speed_limit_mps[k] == STOP_SPEED_MPS
    # each polyline segment is driven once: 40 m backwards, then 100 m forwards (the smoothing
    # cuts the corner only where a leg bends; both legs here are straight)
    assert path.length_m == pytest.approx(140.0, abs=1.0)
    # the body yaw is continuous through the cusp: pushed south with the nose north, then driven
    # east, the aircraft turns by 90 deg there, never flips by 180 deg
    yaw = np.unwrap(path.body_yaw_rad)
    assert np.degrees(np.abs(np.diff(yaw)).max()) < 91.0
    assert path.s_m[k] == pytest.approx(40.0, abs=1.0)


@pytest.mark.parametrize("smooth_cusps", [False, True])
def test_a_pushback_of_one_polyline_segment_is_driven_backwards(smooth_cusps):
    """A pushback leg of a single polyline segment (pushed 35 m south, then driven east): the
    leg keeps its flag (it once took the next leg's), so the path has a cusp stop at 35 m."""
    x = np.array([0.0, 0.0, 60.0, 120.0])
    y = np.array([35.0, 0.0, 0.0, 0.0])
    rev = [True, False, False, False]
    path = path_from_polyline(
        x, y, 5.0, step_m=2.0, reverse=rev, smoothing_m=2.0, smooth_cusps=smooth_cusps
    )
    back = path.reverse
    assert back[0] and not back[-1]
    k = int(np.flatnonzero(~back)[0])
    assert path.s_m[k] == pytest.approx(35.0, abs=2.0)
    assert path.stop_flags[k]
    assert path.length_m == pytest.approx(155.0, abs=2.0)


def test_to_frame_columns():
    df = path_from_route_table(TABLE_5_1).to_frame()
    for col in (
        "s_m",
        "x_m",
        "heading_rad",
        "curvature_1pm",
        "dcurvature_1pm2",
        "stop",
        "waypoint",
    ):
        assert col in df.columns
    assert len(df) > 700


@pytest.mark.parametrize(
    ("row", "field", "reason"),
    [
        ("straight,100,,,0,8", "step_m", "positive"),
        ("straight,100,,,-5,8", "step_m", "positive"),
        ("straight,100,,,10,0", "speed_limit_mps", "positive"),
        ("straight,nan,,,10,8", "length_m", "finite"),
        ("bend,100,50,,10,8", "element", "unknown element"),
        ("curve,100,,,10,8", "radius_m", "missing"),
        ("curve,100,0,,10,8", "radius_m", "non-zero"),
        ("straight,100,50,,10,8", "radius_m", "no radius"),
        ("straight,abc,,,10,8", "length_m", "not a number"),
    ],
)
def test_bad_rows_name_row_and_field(tmp_path, row, field, reason):
    route = write_route(tmp_path, ["straight,100,,,10,8", row])
    with pytest.raises(InputError) as exc:
        path_from_route_table(route)
    msg = str(exc.value)
    assert "row 3" in msg and f"'{field}'" in msg and reason in msg


def test_min_times_out_of_order(tmp_path):
    route = write_route(
        tmp_path,
        ["straight,100,,,10,8,300", "straight,100,,,10,8,200"],
        "element,length_m,radius_m,transition_m,step_m,speed_limit_mps,min_time_s",
    )
    with pytest.raises(InputError, match=r"row 3.*out of order"):
        path_from_route_table(route)


def test_stop_beyond_route_end():
    with pytest.raises(InputError, match="outside the polyline"):
        path_from_polyline([0, 100], [0, 0], 8.0, step_m=5.0, stops=[(150.0, 30.0)])


def test_smoothing_spline_agrees_with_scipy():
    """The O(n) Reinsch fit and scipy's B-spline fit minimise the same criterion."""
    from scipy.interpolate import make_smoothing_spline

    from etaxi_cosim.path import smoothing_spline

    rng = np.random.default_rng(7)
    u = np.cumsum(rng.uniform(0.5, 2.0, 800))  # non-uniform spacing
    y = np.cumsum(rng.normal(size=u.size)) + 30.0 * np.sin(u / 90.0)
    w = np.ones_like(u)
    w[400] = 1e9  # a pinned sample, as at a cusp
    uf = np.linspace(u[0], u[-1], 5001)
    for lam in (1.0, 15.0**4, 60.0**4):
        ref = make_smoothing_spline(u, y, w=w, lam=lam)
        got = smoothing_spline(u, np.column_stack([y, -y]), w, lam)
        for nu in (0, 1, 2):
            scale = np.max(np.abs(ref(uf, nu)))
            assert np.max(np.abs(got(uf, nu)[:, 0] - ref(uf, nu))) < 1e-7 * scale, (lam, nu)
            np.testing.assert_allclose(got(uf, nu)[:, 1], -got(uf, nu)[:, 0], atol=1e-12 * scale)
        assert got(u[400])[0] == pytest.approx(y[400], abs=1e-4)  # the pinned sample is held


def _kinked_pushback_polyline():
    """Pushed 60 m south tail first, then driven off east: a 90 deg body-yaw kink at the cusp."""
    x = np.array([0.0, 0.0, 0.0, 50.0, 150.0])
    y = np.array([60.0, 30.0, 0.0, 0.0, 0.0])
    return x, y, [True, True, False, False, False]


def test_smooth_cusps_give_an_aligned_pushback_end():
    x, y, rev = _kinked_pushback_polyline()
    kinked = path_from_polyline(x, y, 5.0, step_m=2.0, reverse=rev, smoothing_m=15.0)
    path = path_from_polyline(
        x, y, 5.0, step_m=2.0, reverse=rev, smoothing_m=15.0, smooth_cusps=True
    )
    k = int(np.flatnonzero(~path.reverse)[0])  # the cusp node
    assert path.stop_flags[k] and path.speed_limit_mps[k] == STOP_SPEED_MPS
    # the cusp vertex is held: pushback ends there, the forward leg starts there
    assert math.hypot(path.x_m[k], path.y_m[k]) < 0.01
    # per-leg smoothing keeps the polyline's 90 deg kink of the body yaw at the cusp ...
    yaw_kinked = np.degrees(np.abs(np.diff(np.unwrap(kinked.body_yaw_rad))))
    assert yaw_kinked.max() > 80.0
    # ... the chain fit turns the aircraft through the corner instead: the direction of travel
    # reverses exactly at the cusp, the body yaw changes by no more than the bend's curvature
    yaw = np.unwrap(path.body_yaw_rad)
    bend = np.abs(path.curvature_1pm).max() * np.diff(path.s_m).max()
    assert np.abs(np.diff(yaw)).max() <= bend + 1e-6
    assert abs(path.heading_rad[k] - path.heading_rad[k - 1]) == pytest.approx(math.pi, abs=bend)
    # the profile's view of the pushback (forward equivalent, Figure 5.20): a smooth bend of
    # the order of the smoothing length, no 2 m radius spike at the cusp
    fwd = path.forward_equivalent()
    seg_kappa = np.abs(np.diff(fwd.heading_rad) / fwd.ds_m)
    assert seg_kappa.max() < 1.0 / 8.0
    assert np.abs(np.diff(kinked.forward_equivalent().heading_rad)).max() > math.radians(80.0)
    # the corner is turned through on both legs: the body yaw goes from about north (+90 deg)
    # to east (0 deg) (the pinned cusp tilts the free pushback start by a few degrees). A smooth
    # curve through the corner vertex itself bulges out of the corner on both legs: measured
    # 3.5 m for this 90 deg corner at 15 m smoothing, a quarter of the smoothing length
    assert np.degrees(yaw[-1] - yaw[0]) == pytest.approx(-90.0, abs=8.0)
    push, fwd_leg = path.reverse, ~path.reverse
    assert np.abs(path.x_m[push]).max() < 0.3 * 15.0
    assert np.abs(path.y_m[fwd_leg]).max() < 0.3 * 15.0
    assert np.abs(path.x_m[path.y_m > 40.0]).max() < 1.5  # away from the corner: tilted only
    # both legs keep their lengths within the corner cut
    assert path.s_m[k] == pytest.approx(60.0, abs=5.0)
    assert path.length_m - path.s_m[k] == pytest.approx(150.0, abs=5.0)


def test_smooth_cusps_leave_single_legs_alone():
    """Without a cusp the chain fit is the per-leg fit."""
    x = np.array([0.0, 100.0, 100.0, 180.0])
    y = np.array([0.0, 0.0, 100.0, 120.0])
    a = path_from_polyline(x, y, 8.0, step_m=2.0, smoothing_m=15.0)
    b = path_from_polyline(x, y, 8.0, step_m=2.0, smoothing_m=15.0, smooth_cusps=True)
    np.testing.assert_allclose(a.x_m, b.x_m, atol=1e-9)
    np.testing.assert_allclose(a.curvature_1pm, b.curvature_1pm, atol=1e-12)


def _ladder_by_hand(x, y, ladder, max_kappa, **kw):
    """The first length of ``ladder`` whose full path turns no tighter than ``max_kappa``."""
    for k, sm in enumerate(ladder):
        path = path_from_polyline(x, y, 8.0, smoothing_m=sm, **kw)
        if k == len(ladder) - 1 or np.abs(path.curvature_1pm).max() <= max_kappa:
            return path, sm


@pytest.mark.parametrize("smooth_cusps", [True, False])
@pytest.mark.parametrize("corner_deg", [30.0, 60.0, 90.0, 120.0])
def test_smoothest_path_is_the_ladder_of_full_paths(smooth_cusps, corner_deg):
    """The early rejection of too-tight tracks gives the path the ladder of full paths gives:
    the same smoothing length and the same arrays, bit for bit (pushback cusp included)."""
    a = math.radians(corner_deg)
    # pushback 60 m north to a cusp at the origin, 150 m east, then a corner, 200 m on
    x = np.array([0.0, 0.0, 0.0, 50.0, 150.0, 150.0 + 200.0 * math.cos(a)])
    y = np.array([60.0, 30.0, 0.0, 0.0, 0.0, 200.0 * math.sin(a)])
    rev = [True, True, False, False, False, False]
    ladder = (2.0, 5.0, 15.0, 25.0, 40.0, 60.0)
    kw = dict(step_m=5.0, reverse=rev, smooth_cusps=smooth_cusps, source="test")
    max_kappa = 1.0 / 25.0
    want, length = _ladder_by_hand(x, y, ladder, max_kappa, **kw)
    assert length > ladder[0]  # the first lengths are rejected
    got = smoothest_path(x, y, 8.0, smoothing_ladder_m=ladder, max_curvature_1pm=max_kappa, **kw)
    for name in ("s_m", "x_m", "y_m", "heading_rad", "curvature_1pm", "dcurvature_1pm2"):
        np.testing.assert_array_equal(getattr(got, name), getattr(want, name), err_msg=name)
    np.testing.assert_array_equal(got.reverse, want.reverse)
    assert got.stops == want.stops
    # and the rejection does happen early: the shortest length is given up unfinished
    assert _path_from_polyline(x, y, 8.0, smoothing_m=2.0, reject_above_1pm=max_kappa, **kw) is None


def test_smoothest_path_falls_back_to_the_last_length():
    """A corner no length in the ladder smooths enough: the last length's path."""
    x = np.array([0.0, 100.0, 100.0])
    y = np.array([0.0, 0.0, 100.0])
    got = smoothest_path(
        x, y, 8.0, smoothing_ladder_m=(5.0, 10.0), max_curvature_1pm=1e-4, step_m=2.0
    )
    want = path_from_polyline(x, y, 8.0, step_m=2.0, smoothing_m=10.0)
    np.testing.assert_array_equal(got.curvature_1pm, want.curvature_1pm)
    assert np.abs(got.curvature_1pm).max() > 1e-4
    with pytest.raises(InputError, match="ladder is empty"):
        smoothest_path(x, y, 8.0, smoothing_ladder_m=(), max_curvature_1pm=0.1, step_m=2.0)


def test_smoothing_span_keeps_a_loop_that_the_path_length_would_flatten():
    """A balloon loop of 30 m arcs on a straight route, smoothed at 60 m: the loop alone
    shrinks to a fraction of its radius (a smoothing spline damps a circle of radius R by
    1 / (1 + (length / R)^4)); with a 10 m span over it, it keeps its radius and length and
    the straight route beside it is smoothed as before."""
    from etaxi_cosim.traffic.turnaround import balloon_loop

    lx, ly = balloon_loop(200.0, 0.0, 0.0, 1.0, 30.0)
    x = np.concatenate([np.linspace(0.0, 200.0, 11), lx, np.linspace(200.0, 0.0, 11)[1:]])
    y = np.concatenate([np.zeros(11), ly, np.zeros(10)])
    chord = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
    a, b = 200.0, 200.0 + 7.0 * math.pi * 30.0 / 3.0
    plain = path_from_polyline(x, y, 8.0, step_m=2.0, smoothing_m=60.0)
    kept = path_from_polyline(
        x, y, 8.0, step_m=2.0, smoothing_m=60.0, smoothing_spans=[(a, b, 10.0)]
    )
    assert chord[-1] == pytest.approx(400.0 + b - a, rel=1e-3)
    assert kept.length_m == pytest.approx(chord[-1], rel=0.01)
    assert plain.length_m < chord[-1] - 50.0  # the loop flattened
    loop = (np.asarray(kept.s_m) > a + 40.0) & (np.asarray(kept.s_m) < b - 40.0)
    # the long arc: 1/R to within a few per cent
    k = np.asarray(kept.curvature_1pm)[loop]
    assert np.median(np.abs(k)) == pytest.approx(1.0 / 30.0, rel=0.03)
    assert np.max(np.abs(plain.curvature_1pm)) > 1.5 / 30.0
    # it reaches 2.73 R ahead of the tip, as drawn
    assert np.max(kept.x_m) == pytest.approx(200.0 + 2.732 * 30.0, abs=1.0)
