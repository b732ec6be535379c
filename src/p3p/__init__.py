"""p3p: complete Perspective-Three-Point solving that knows how many solutions there are.

This package is the float API (solve, certify, absolute pose, cameras, Pose) on the compiled
core ``p3p._core``; ``p3p.exact`` the exact side (rationals only, never the core);
``p3p.derive`` the re-derivation of its tables; ``p3p.papers`` the two papers reproduced;
``p3p.scale`` sweeps and count maps; ``p3p.io`` problem files; ``p3p.scenes`` synthetic
scenes and scoring; ``p3p.plots`` figures; ``p3p.cli`` the ``p3p`` command.

Conventions: rows 0, 1, 2 of every (3,3) input are A, B, C; a pose is
``cam_from_world`` (``lambda_i * x_i = R @ X_i + t``, ``lambda_i > 0``); quaternions
are w-first; a, b, p, q, r are the parameters of Gao et al. 2003 and Zhou & Wang 2016.
"""

from p3p.exact import (
    Classification,
    InfiniteSolutions,
    OracleResult,
    Params,
    PhysicalSolution,
    classify,
    count_physical_solutions,
)
from p3p.solver import (BatchSolution, NoisePose, Status, empty_batch_solution, solve, solve_batch, solve_batch_chunks,
                        solve_pixels)
from p3p.certify import (BatchCertificate, Certificate, CertifiedSolve, Critical, StabilityRadius, certify, certify_batch,
                         solve_certified, stability_radius, stability_radius_pixels, certified_noise_radius)
from p3p.absolute_pose import AbsolutePose, PoseStatistics, estimate_absolute_pose, refine_pose
from p3p.camera import bearings_from_pixels
from p3p.geometry import (
    FloatParams,
    Pose,
    exact_params_from_correspondences,
    exact_pose_count,
    exact_poses,
    params_from_correspondences,
    poses_from_solutions,
)

__version__ = "0.1.0"


__all__ = [
    "AbsolutePose",
    "PoseStatistics",
    "BatchCertificate",
    "Certificate",
    "CertifiedSolve",
    "Critical",
    "certify",
    "certify_batch",
    "solve_certified",
    "StabilityRadius",
    "certified_noise_radius",
    "stability_radius",
    "stability_radius_pixels",
    "BatchSolution",
    "NoisePose",
    "Classification",
    "classify",
    "FloatParams",
    "InfiniteSolutions",
    "OracleResult",
    "Params",
    "PhysicalSolution",
    "Pose",
    "Status",
    "bearings_from_pixels",
    "count_physical_solutions",
    "estimate_absolute_pose",
    "exact_params_from_correspondences",
    "exact_pose_count",
    "exact_poses",
    "params_from_correspondences",
    "poses_from_solutions",
    "refine_pose",
    "solve",
    "empty_batch_solution",
    "solve_batch",
    "solve_batch_chunks",
    "solve_pixels",
]
