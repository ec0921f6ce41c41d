"""The mechanical picture: spring geometry, and artists that move in place with the mass."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.figure import Figure

from oscillation.animation import MassSpringDrawing, arrow_polygon, spring_path


@pytest.mark.parametrize(("left", "right"), [(0.0, 5.0), (0.0, 2.5), (0.0, 8.7), (1.0, 1.4)])
def test_spring_spans_its_ends_and_zigzags(left, right):
    xs, ys = spring_path(left, right, coils=12, amplitude=0.35)
    assert xs[0] == left
    assert xs[-1] == right
    assert np.all(np.diff(xs) > 0)  # never folds back on itself
    corners = ys[2:-2]
    assert corners.size == 12
    assert np.array_equal(np.abs(corners), np.full(12, 0.35))
    assert np.all(corners[:-1] * corners[1:] < 0)  # alternates up and down


def test_spring_stretches_uniformly():
    short = np.diff(spring_path(0.0, 3.0)[0][2:-2])
    long = np.diff(spring_path(0.0, 6.0)[0][2:-2])
    assert np.allclose(short, short[0])
    assert np.allclose(long, long[0])
    assert long[0] == pytest.approx((6.0 - 0.6) / 12)
    assert short[0] == pytest.approx((3.0 - 0.6) / 12)


def test_spring_rejects_no_coils():
    with pytest.raises(ValueError, match="coils"):
        spring_path(0.0, 1.0, coils=0)


@pytest.mark.parametrize("length", [2.0, -1.5, 0.0])
def test_arrow_points_the_way_of_its_length(length):
    pts = arrow_polygon(1.0, 2.0, length)
    assert pts[3].tolist() == [1.0 + length, 2.0]  # the tip
    assert np.all(np.isfinite(pts))
    assert pts[0, 0] == pts[6, 0] == 1.0


def test_mass_spring_artists_move_in_place():
    ax = Figure().add_subplot()
    picture = MassSpringDrawing(ax, damped=True, max_displacement=2.0)
    before = [id(a) for a in picture.moving]
    n_children = len(ax.get_children())
    for x in np.linspace(-2.0, 2.0, 9):
        picture.update(x)
        left = picture.mass_left(x)
        assert picture.mass.get_x() == left == 5.0 + x  # scale 1: fits as it is
        assert picture.spring.get_xdata()[-1] == left  # the spring's end follows the mass
        assert picture.spring.get_xdata()[0] == 0.0  # fixed to the wall
        rod_x = picture.rod.get_xdata()
        assert rod_x[0] == left + picture.mass_width
        assert picture.piston.get_x() == rod_x[1]
    assert [id(a) for a in picture.moving] == before
    assert len(ax.get_children()) == n_children


def test_piston_stays_in_cylinder_and_large_motion_is_scaled():
    ax = Figure().add_subplot()
    picture = MassSpringDrawing(ax, damped=True, max_displacement=20.0)
    assert picture.scale == pytest.approx(2.5 / 20.0)
    cylinder = next(
        line
        for line in ax.get_lines()
        if len(line.get_xdata()) == 4 and line not in picture.moving
    )
    c0, c1 = min(cylinder.get_xdata()), max(cylinder.get_xdata())
    for x in (-20.0, 0.0, 20.0):
        picture.update(x)
        assert c0 < picture.piston.get_x() < c1 - picture.piston.get_width()
        assert picture.mass.get_x() + picture.mass_width < c0  # the mass never hits it


def test_undamped_has_no_dashpot_and_flash_toggles():
    ax = Figure().add_subplot()
    picture = MassSpringDrawing(ax, damped=False, blow=True, force_arrow=True)
    assert picture.dashpot is None
    star, arrow = picture.flash
    picture.update(0.5, blow=True, force=-1.0)
    assert star.get_visible()
    assert arrow.get_visible()
    tip = picture.arrow.get_xy()[3]
    assert tip[0] < picture.mass_left(0.5) + picture.mass_width / 2  # points left for f < 0
    picture.update(0.5, blow=False)
    assert not star.get_visible()
    assert not arrow.get_visible()


def test_animated_flag_marks_only_moving_artists():
    ax = Figure().add_subplot()
    picture = MassSpringDrawing(ax, damped=True, animated=True)
    assert all(a.get_animated() for a in picture.moving)
    static = [a for a in ax.get_children() if a not in picture.moving]
    assert not any(a.get_animated() for a in static)
    zs = [a.get_zorder() for a in picture.moving]
    assert zs == sorted(zs)
    assert min(zs) > max(a.get_zorder() for a in static if a is not ax.patch)


@pytest.mark.parametrize("damped", [True, False])
def test_ground_and_walls(damped):
    ax = Figure().add_subplot()
    picture = MassSpringDrawing(ax, damped=damped)
    walls = sorted(
        (p for p in ax.patches if p.get_hatch() and p not in picture.moving),
        key=lambda p: (p.get_y(), p.get_x()),
    )
    ground, left, *right = walls
    assert len(right) == (1 if damped else 0)  # a right wall holds the dashpot's cylinder
    assert ground.get_width() > ground.get_height()  # lying flat under everything
    assert left.get_x() + left.get_width() == 0.0  # the spring's fixed end is on it
    assert left.get_y() == ground.get_y() + ground.get_height()  # standing on the ground
    if damped:
        cylinder_end = max(line.get_xdata()[-1] for line in ax.get_lines()[:3])
        assert right[0].get_x() >= cylinder_end
        assert right[0].get_x() + right[0].get_width() <= ground.get_x() + ground.get_width()
