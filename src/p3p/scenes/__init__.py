"""Synthetic P3P scenes with a known pose (:mod:`~p3p.scenes.synthetic`), and the scoring of a
solver's poses against them (:mod:`~p3p.scenes.scoring`): the benchmarks' and tests' room.
May import numpy and python-flint only; nothing of the core or the exact side."""

from p3p.scenes.synthetic import (
    DEGENERATE_LAYOUTS,
    RationalScene,
    Scene,
    degenerate_scene,
    random_rational_scene,
    random_scene,
    rotation_from_quaternion,
    scene_from_camera,
)

__all__ = [
    "DEGENERATE_LAYOUTS",
    "RationalScene",
    "Scene",
    "degenerate_scene",
    "random_rational_scene",
    "random_scene",
    "rotation_from_quaternion",
    "scene_from_camera",
]
