"""Pictures: exact count maps and 3-D scene views (matplotlib, the ``plot`` extra:
``pip install "p3p[plot]"``)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable, Optional, Sequence

import numpy as np

__all__ = ["require_matplotlib", "saved", "plot_count_map", "plot_region_labels", "plot_count_histogram", "plot_noise_sweep",
           "plot_scene"]

# One colour per count, ordered light to dark along viridis (readable with every common colour
# vision deficiency, and in grey): 0 near white, 4 darkest; infinitely many black.
COUNT_COLOURS = {-1: "#000000", 0: "#f0f0f0", 1: "#fde725", 2: "#5ec962", 3: "#21918c", 4: "#3b528b"}
# Where no real camera has the parameters a count is only the algebraic system's: its colour
# is mixed with this much white.
PALE = 0.7


def require_matplotlib():
    """matplotlib.pyplot on the Agg backend, or ImportError saying how to install it."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError('plots need matplotlib: pip install "p3p[plot]" (or pip install matplotlib)') from None
    return plt


def saved(fig, path, bottom: float = 0.0) -> Path:
    """Lay out, write and close a figure; its path. ``bottom``: the share of the height kept
    free under the axes (for a caption written with ``fig.text``)."""
    import matplotlib.pyplot as plt

    fig.tight_layout(rect=(0, bottom, 1, 1))
    path = Path(path)
    if not path.suffix:  # what matplotlib would write: the path with the format's suffix
        path = path.with_suffix(".png")
    fig.savefig(path)
    plt.close(fig)
    return path


def _count_map_axes(cmap, curves: Sequence[tuple[str, Callable[[np.ndarray], np.ndarray]]], size: tuple[float, float],
                    lw: float):
    """(figure, axes) with the count map's cells drawn (pale where no real camera has the
    parameters) and ``curves`` (label, y = f(x)) on top."""
    plt = require_matplotlib()
    from matplotlib.colors import to_rgb

    s = cmap.slice
    x0, x1 = (float(v) for v in s.x_range)
    y0, y1 = (float(v) for v in s.y_range)
    rgb = np.array([[to_rgb(COUNT_COLOURS.get(int(c), "#777777")) for c in row] for row in cmap.counts])
    rgb[~cmap.realizable] = PALE + (1 - PALE) * rgb[~cmap.realizable]
    fig, ax = plt.subplots(figsize=size, dpi=120)
    ax.imshow(rgb, origin="lower", extent=(x0, x1, y0, y1), aspect="auto", interpolation="nearest")
    xs = np.linspace(x0, x1, 800)
    for (label, f), style in zip(curves, ["-", "--", ":", "-."]):
        with np.errstate(all="ignore"):
            ys = f(xs)
        ax.plot(xs, np.where((ys >= y0) & (ys <= y1), ys, np.nan), style, color="#222222", lw=lw, label=label)
    return fig, ax


def plot_count_map(cmap, path: Path, curves: Sequence[tuple[str, Callable[[np.ndarray], np.ndarray]]] = (),
                   note: str = "", marks: Sequence[tuple[float, float]] = (), marks_label: str = "") -> Path:
    """PNG of a :class:`p3p.scale.countmap.CountMap`: one colour per count (black: infinitely
    many), pale where no real camera has the parameters (the count there is the algebraic
    system's); ``curves`` are (label, y = f(x)) drawn on top; ``marks`` (x, y) points drawn as
    crosses, labelled ``marks_label``; ``note`` is printed under the axes. The legend stands
    beside the map, not on it."""
    from matplotlib.colors import to_rgb
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    s = cmap.slice
    fig, ax = _count_map_axes(cmap, curves, (8.6, 6), 1.2)
    if len(marks):
        mx, my = zip(*marks)
        ax.plot(mx, my, "x", color="#d62728", ms=5, mew=1.2, label=marks_label or "marked points")
    present = sorted(set(np.unique(cmap.counts).tolist()))
    handles = [Patch(color=COUNT_COLOURS.get(c, "#777777"), label="infinite" if c == -1 else f"{c} solution{'s' if c != 1 else ''}")
               for c in present]
    if not cmap.realizable.all():
        handles.append(Patch(color=(PALE + (1 - PALE) * np.array(to_rgb(COUNT_COLOURS[1]))).tolist(),
                             label="pale: no real camera\n(the algebraic count)"))
    handles += [h for h in ax.get_legend_handles_labels()[0] if isinstance(h, Line2D)]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, framealpha=0.95, borderaxespad=0)
    ax.set_xlabel(s.x)
    ax.set_ylabel(s.y)
    fixed = ", ".join([f"{k} = {v}" for k, v in s.fixed.items()] + [f"{k} = {v}" for k, v in s.tied.items()])
    ax.set_title(f"Exact number of physical P3P solutions ({fixed})", fontsize=10)
    grid = f"Each cell: the exact count at its centre, {s.res}×{s.res} cells (the steps along the curves are the grid's)."
    fig.text(0.01, 0.005, grid + ("\n" + note if note else ""), fontsize=8, color="#333333", va="bottom")
    return saved(fig, path, bottom=0.06 if note else 0.035)


def plot_region_labels(cmap, path: Path, regions: Sequence[tuple[str, float, float, str]],
                       curves: Sequence[tuple[str, Callable[[np.ndarray], np.ndarray]]] = (), reading: str = "") -> Path:
    """PNG of a count map (as :func:`plot_count_map`, without its legend) with a label written
    at each region: ``regions`` are (label, x, y, component) — e.g. ("2", 1.5, 1.9, "(17)") —
    drawn as "label: component" at (x, y); ``reading`` (the source's own table, say) is
    printed beside the map, so that the two can be read side by side."""
    s = cmap.slice
    fig, ax = _count_map_axes(cmap, curves, (9.6, 6), 1.0)
    for label, x, y, component in regions:
        ax.annotate(f"{label}: {component}", (x, y), fontsize=8, ha="center", va="center",
                    bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="#444444", lw=0.6, alpha=0.9))
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, framealpha=0.95, borderaxespad=0)
    if reading:
        ax.text(1.02, 0.62, reading, transform=ax.transAxes, fontsize=8, va="top", family="monospace")
    ax.set_xlabel(s.x)
    ax.set_ylabel(s.y)
    ax.set_title("Regions: the exact count and the component(s) supplying it", fontsize=10)
    return saved(fig, path)


def plot_count_histogram(counts: Sequence[int], path: Path, title: str, geometric: Optional[Sequence[bool]] = None) -> Path:
    """PNG of how often each number of solutions occurs (-1: infinitely many), on a log axis
    (the rare counts stay visible), the share printed on each bar. With ``geometric`` (one
    flag per count: a real camera has those parameters) each bar is split into the sets a
    camera realises and the rest, whose count is only the algebraic system's."""
    plt = require_matplotlib()
    counts = np.asarray(counts)
    real = np.ones(len(counts), dtype=bool) if geometric is None else np.asarray(geometric, dtype=bool)
    values = np.unique(counts)
    labels = [str(v) if v >= 0 else "inf" for v in values]
    with_camera = np.array([np.sum((counts == v) & real) for v in values])
    without = np.array([np.sum((counts == v) & ~real) for v in values])
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=120)
    colours = [COUNT_COLOURS.get(int(v), "#777777") for v in values]
    x = np.arange(len(values))
    width = 0.4 if geometric is not None else 0.8
    total = len(counts)
    left = x - width / 2 if geometric is not None else x
    ax.bar(left, with_camera, width, color=colours, edgecolor="#333333")
    for k, w in enumerate(with_camera):
        ax.text(left[k], max(w, 1), f"{100 * w / total:.1f}%", ha="center", va="bottom", fontsize=8)
    if geometric is not None:
        ax.bar(x + width / 2, without, width, color="white", edgecolor="#555555", hatch="///")
        for k, o in enumerate(without):
            ax.text(x[k] + width / 2, max(o, 1), f"{100 * o / total:.1f}%", ha="center", va="bottom", fontsize=8,
                    color="#555555")
        from matplotlib.patches import Patch

        ax.legend(handles=[Patch(facecolor="#9ecae1", edgecolor="#333333", label="a real camera has the parameters"),
                           Patch(facecolor="white", edgecolor="#555555", hatch="///",
                                 label="no real camera: the algebraic count")], fontsize=8, loc="upper right")
    ax.set_xticks(x, labels)
    ax.set_yscale("log")
    ax.set_ylim(0.8, total * 3)
    ax.set_xlabel("number of physical solutions")
    ax.set_ylabel(f"parameter sets (of {total:,}; log scale)")
    ax.set_title(title, fontsize=10)
    return saved(fig, path)


def plot_count_distribution(results: Sequence, path: Path) -> Path:
    """PNG of sweep results (p3p.scale.sweep.SweepResult, one per field of view): the share of
    scenes with 1, 2, 3 and 4 physical solutions against the field of view, with the 95%
    intervals as bands (on a log scale: the rare counts stay visible; a count never seen
    at a field of view has no point there, only its interval's upper end)."""
    plt = require_matplotlib()
    results = sorted(results, key=lambda r: r.spec.fov)
    fov = np.array([r.spec.fov for r in results])
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    n = min(r.n for r in results)
    floor = 0.3 / n  # below any non-zero share: where a count was never seen
    for k in range(0, 5):
        shares = np.array([r.share(k) for r in results])
        seen = shares[:, 0] > 0
        if not seen.any():
            continue
        colour = COUNT_COLOURS.get(k, "#777777")
        ax.plot(fov[seen], shares[seen, 0], "o-", color=colour, label=f"{k} pose{'s' if k != 1 else ''}")
        ax.fill_between(fov, np.maximum(shares[:, 1], floor), np.maximum(shares[:, 2], floor), color=colour, alpha=0.25)
    ax.set_yscale("log")
    ax.set_ylim(floor, 1.5)
    ax.set_xlabel("field of view (degrees)")
    ax.set_ylabel("share of random scenes")
    ax.set_title(f"How many poses a camera sees: certified counts, {n:,} scenes per field of view", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return saved(fig, path)


def plot_noise_sweep(rows: Sequence[dict], path: Path) -> Path:
    """PNG of a noise sweep (p3p.scale.sweep.run_noise_sweep): the share of random scenes
    whose count is ambiguous within the bearing noise sigma, against sigma (log scale), one
    line per field of view, the 95% intervals as bands."""
    plt = require_matplotlib()
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    for fov in sorted({r["fov"] for r in rows}):
        sel = sorted((r for r in rows if r["fov"] == fov), key=lambda r: r["sigma"])
        sig = np.array([r["sigma"] for r in sel])
        ax.plot(sig, [r["share"] for r in sel], "o-", label=f"{fov:g}°")
        ax.fill_between(sig, [r["interval"][0] for r in sel], [r["interval"][1] for r in sel], alpha=0.25)
    ax.set_xscale("log")
    ax.set_xlabel("bearing noise σ (radians)")
    ax.set_ylabel("share of scenes with an ambiguous count")
    n = sum(r["n"] for r in rows)
    ax.set_title(f"P3P counts that the noise can change: {n:,} certified samples", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(title="field of view", fontsize=8)
    return saved(fig, path)


def plot_scene(bearings: Any, points: Any, poses: Sequence, path: Path, truth: Optional[Any] = None) -> Path:
    """PNG of a P3P scene: the triangle ABC, every candidate camera centre with its rays
    to A, B, C, and (if given) the true camera."""
    plt = require_matplotlib()
    X = np.asarray(points, dtype=float)
    fig = plt.figure(figsize=(7, 6), dpi=120)
    ax = fig.add_subplot(projection="3d")
    tri = np.vstack([X, X[:1]])
    ax.plot(tri[:, 0], tri[:, 1], tri[:, 2], "-", color="#333333", lw=2)
    for name, P in zip("ABC", X):
        ax.text(*P, f" {name}", fontsize=10)
    colours = ["#cb181d", "#2171b5", "#238b45", "#6a51a3"]
    for k, pose in enumerate(poses):
        c = pose.camera_center
        col = colours[k % 4]
        ax.scatter(*c, color=col, s=40, label=f"pose {k + 1}" + (" (double)" if pose.multiplicity > 1 else ""))
        for P in X:
            ax.plot(*np.column_stack([c, P]), color=col, lw=0.8, alpha=0.7)
    if truth is not None:
        ax.scatter(*np.asarray(truth, float), marker="x", color="black", s=60, label="true camera")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.legend(fontsize=8)
    ax.set_title(f"{len(poses)} candidate camera centre{'s' if len(poses) != 1 else ''}", fontsize=10)
    return saved(fig, path)
