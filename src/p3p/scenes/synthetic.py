"""Synthetic P3P scenes with a known pose: float scenes for solvers, rational ones for exact checks.

A float scene draws three bearings uniformly inside a cone of half-angle ``fov/2``
around the optical axis (+z), depths along the rays uniform in ``depth``, a
uniformly random rotation and a translation uniform in ``[-5, 5]^3``; the world
points are ``X = R^T (lambda x - t)``.

A rational scene has exactly unit rational bearings (inverse stereographic
projection of rational points), rational depths, a rational rotation (Cayley
transform of a rational vector) and a rational translation, so its parameters
(a, b, p, q, r) and its design solution ``(x, y)`` are exact rationals.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from flint import fmpq

__all__ = [
    "Scene",
    "random_scene",
    "RationalScene",
    "random_rational_scene",
    "rotation_from_quaternion",
    "DEGENERATE_LAYOUTS",
    "degenerate_scene",
]


def rotation_from_quaternion(q) -> np.ndarray:
    """Rotation matrix of a quaternion (w, x, y, z), normalised first."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


@dataclass
class Scene:
    bearings: np.ndarray  # (3,3) unit rows, camera frame
    points: np.ndarray  # (3,3) rows, world frame
    R: np.ndarray  # cam_from_world rotation
    t: np.ndarray  # cam_from_world translation


def _cone_directions(rng: np.random.Generator, n: int, half_angle: float) -> np.ndarray:
    cos_max = np.cos(half_angle)
    cz = rng.uniform(cos_max, 1.0, n)  # uniform on the spherical cap
    phi = rng.uniform(0, 2 * np.pi, n)
    sz = np.sqrt(1 - cz * cz)
    return np.column_stack([sz * np.cos(phi), sz * np.sin(phi), cz])


def random_scene(rng: np.random.Generator, fov_deg: float = 60.0, depth=(1.0, 10.0)) -> Scene:
    """A random scene as described in the module docstring."""
    bearings = _cone_directions(rng, 3, np.radians(fov_deg) / 2)
    depths = rng.uniform(depth[0], depth[1], 3)
    R = rotation_from_quaternion(rng.normal(size=4))
    t = rng.uniform(-5, 5, 3)
    cam = bearings * depths[:, None]
    points = (cam - t) @ R  # rows: R^T (cam_i - t)
    return Scene(bearings, points, R, t)


@dataclass
class RationalScene:
    bearings: list[list[fmpq]]  # exactly unit
    points: list[list[fmpq]]
    R: list[list[fmpq]]
    t: list[fmpq]
    x: fmpq  # |PA| / |PC| of the design pose
    y: fmpq  # |PB| / |PC|


def _rand_fmpq(rng: np.random.Generator, lo: float, hi: float, den: int) -> fmpq:
    return fmpq(int(rng.integers(int(lo * den), int(hi * den) + 1)), den)


def _rational_unit(rng: np.random.Generator, spread: float) -> list[fmpq]:
    # Inverse stereographic projection from the south pole: (u, v) -> unit vector near +z.
    u, v = _rand_fmpq(rng, -spread, spread, 97), _rand_fmpq(rng, -spread, spread, 89)
    s = u * u + v * v
    return [2 * u / (1 + s), 2 * v / (1 + s), (1 - s) / (1 + s)]


def _cayley(w: list[fmpq]) -> list[list[fmpq]]:
    """Rational rotation (I - W)^-1 (I + W) of the rational vector w (W its cross matrix)."""
    a, b, c = w
    n = 1 + a * a + b * b + c * c
    return [
        [(1 + a * a - b * b - c * c) / n, 2 * (a * b - c) / n, 2 * (a * c + b) / n],
        [2 * (a * b + c) / n, (1 - a * a + b * b - c * c) / n, 2 * (b * c - a) / n],
        [2 * (a * c - b) / n, 2 * (b * c + a) / n, (1 - a * a - b * b + c * c) / n],
    ]


def random_rational_scene(rng: np.random.Generator, spread: float = 0.5) -> RationalScene:
    """A random scene whose every coordinate is an exact rational (see the module docstring)."""
    bearings = [_rational_unit(rng, spread) for _ in range(3)]
    depths = [_rand_fmpq(rng, 1, 10, 7) for _ in range(3)]
    R = _cayley([_rand_fmpq(rng, -2, 2, 13) for _ in range(3)])
    t = [_rand_fmpq(rng, -5, 5, 11) for _ in range(3)]
    cam = [[d * c for c in b] for d, b in zip(depths, bearings)]
    points = [[sum(R[k][i] * (cam[j][k] - t[k]) for k in range(3)) for i in range(3)] for j in range(3)]
    return RationalScene(bearings, points, R, t, depths[0] / depths[2], depths[1] / depths[2])


def _look_at(rng: np.random.Generator, centre: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A random cam_from_world pose at ``centre`` whose optical axis points at ``target``."""
    z = target - centre
    z /= np.linalg.norm(z)
    helper = rng.normal(size=3)
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.vstack([x, y, z])
    return R, -R @ centre


def scene_from_camera(rng: np.random.Generator, points: np.ndarray, centre: np.ndarray, delta: float = 0.0) -> Scene:
    """The scene seen from ``centre`` (moved by ``delta`` times the viewing distance in a
    random direction), looking at the points' centroid, with a random world placement."""
    target = points.mean(axis=0)
    if delta:
        step = rng.normal(size=3)
        centre = centre + delta * np.linalg.norm(centre - target) * step / np.linalg.norm(step)
    R, t = _look_at(rng, centre, target)
    cam = points @ R.T + t
    bearings = cam / np.linalg.norm(cam, axis=1, keepdims=True)
    # Place the world frame randomly too, so no coordinate is special.
    Q = rotation_from_quaternion(rng.normal(size=4))
    s = rng.uniform(-5, 5, 3)
    world = points @ Q.T + s  # X' = Q X + s; then cam = R Q^T (X' - s) + t
    R_w = R @ Q.T
    return Scene(bearings, world, R_w, t - R_w @ s)


def _isosceles_symmetric(rng):
    h = rng.uniform(0.5, 3)
    pts = np.array([[-1.0, 0, 0], [1.0, 0, 0], [0, h, 0]])
    centre = np.array([0.0, rng.uniform(-2, 4), rng.uniform(1, 8)])  # on the symmetry plane x = 0
    return pts, centre


def _equilateral_axis(rng):
    ang = np.array([np.pi / 2, np.pi / 2 + 2 * np.pi / 3, np.pi / 2 + 4 * np.pi / 3])
    pts = np.column_stack([np.cos(ang), np.sin(ang), np.zeros(3)])
    return pts, np.array([0.0, 0.0, rng.uniform(0.3, 8)])


def _orthogonal_rays(rng):
    R = rotation_from_quaternion(rng.normal(size=4))
    centre = rng.uniform(-3, 3, 3)
    pts = centre + (R * rng.uniform(1, 10, 3)[:, None])  # rows: d_i * e_i rotated
    return pts, centre


def _danger_cylinder(rng):
    """Camera on the cylinder through the circumcircle of ABC, perpendicular to its plane."""
    # A triangle inscribed in the unit circle with all angles >= 20 degrees (central
    # angles >= 40), so the cylinder stays at the scale of the triangle.
    while True:
        ang = np.sort(rng.uniform(0, 2 * np.pi, 3))
        gaps = np.diff(np.concatenate([ang, ang[:1] + 2 * np.pi]))
        if gaps.min() >= np.radians(40):
            break
    radius = rng.uniform(0.5, 3)
    pts = np.column_stack([radius * np.cos(ang), radius * np.sin(ang), np.zeros(3)])
    phi = rng.uniform(0, 2 * np.pi)
    height = rng.uniform(0.3, 3) * radius * rng.choice([-1, 1])
    return pts, np.array([radius * np.cos(phi), radius * np.sin(phi), height])


def _equilateral_symmetric_plane(rng):
    """a = b = 1, q = r: equilateral triangle, camera on the symmetry plane through A."""
    pts, _ = _equilateral_axis(rng)  # A = (0, 1, 0): the plane x = 0 holds A and the axis
    return pts, np.array([0.0, rng.uniform(-3, 3), rng.uniform(0.3, 8)])


def _right_angle_at_c(rng):
    """a + b = 1: a right angle at C (man-made structures)."""
    pts = np.array([[rng.uniform(0.5, 3), 0, 0], [0, rng.uniform(0.5, 3), 0], [0.0, 0, 0]])
    return pts, np.array([rng.uniform(-2, 3), rng.uniform(-2, 3), rng.uniform(1, 8)])


def _a_is_one(rng):
    """a = 1: |BC| = |AB| (isosceles at B), general camera."""
    ang = rng.uniform(0.3, 2.8)
    pts = np.array([[1.0, 0, 0], [0, 0, 0], [np.cos(ang), np.sin(ang), 0]])
    return pts, np.array([rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(1, 8)])


#: Degenerate layouts that real scenes produce; each returns (points, camera centre).
DEGENERATE_LAYOUTS = {
    "isosceles_symmetric_plane": _isosceles_symmetric,
    "equilateral_axis": _equilateral_axis,
    "orthogonal_rays": _orthogonal_rays,
    "danger_cylinder": _danger_cylinder,
    "equilateral_symmetric_plane": _equilateral_symmetric_plane,
    "right_angle_at_c": _right_angle_at_c,
    "a_is_one": _a_is_one,
}


def degenerate_scene(rng: np.random.Generator, layout: str, delta: float = 0.0) -> Scene:
    """A scene of the named degenerate layout, the camera moved off it by ``delta`` (relative)."""
    points, centre = DEGENERATE_LAYOUTS[layout](rng)
    return scene_from_camera(rng, points, centre, delta)
