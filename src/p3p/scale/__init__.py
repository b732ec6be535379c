"""Work at scale: certified Monte-Carlo sweeps of the pose count (:mod:`~p3p.scale.sweep`, all
cores or Dask) and exact count maps of parameter slices (:mod:`~p3p.scale.countmap`).
May import the float API, p3p.exact and p3p.scenes; never p3p.papers or the CLI."""

from p3p.scale.countmap import FIG2_SLICE, CountMap, Slice, count_map
from p3p.scale.sweep import SweepResult, SweepSpec, run_grid_sweep, run_sweep, wilson_interval

__all__ = ["FIG2_SLICE", "CountMap", "Slice", "SweepResult", "SweepSpec", "count_map", "run_grid_sweep", "run_sweep",
           "wilson_interval"]
