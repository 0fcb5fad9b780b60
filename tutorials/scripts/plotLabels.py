"""Labels beside the points of a matplotlib chart that overlap neither each other nor a point
(the tutorials' plots)."""
import numpy as np
from matplotlib.transforms import Bbox


def place_labels(ax, items, obstacles=(), fontsize=7.5, angles=(0, 180, 45, 135, -45, -135, 90, -90)):
    """items: (x, y, text) in data coordinates. Each label goes to the first of rings of
    positions around its point (nearest first) where it overlaps no label, no point (of items
    and of obstacles, (x, y) more points to keep clear) and stays inside the axes; far
    positions get a leader line. angles: the directions tried, in degrees, first preferred.
    Call it after the axes' limits are final."""
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    frame = ax.get_window_extent(renderer)
    taken = []
    for x, y in [(i[0], i[1]) for i in items] + list(obstacles):
        px, py = ax.transData.transform((x, y))
        taken.append(Bbox([[px - 7, py - 7], [px + 7, py + 7]]))
    for x, y, text in items:
        placed = None
        for r in (7, 16, 28, 42, 60):
            for a in angles:
                dx, dy = r * np.cos(np.radians(a)), r * np.sin(np.radians(a))
                ha = "left" if dx > 1 else "right" if dx < -1 else "center"
                va = "bottom" if dy > 1 else "top" if dy < -1 else "center"
                t = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points",
                                ha=ha, va=va, fontsize=fontsize, zorder=4,
                                bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none",
                                          alpha=0.8),
                                arrowprops=dict(arrowstyle="-", lw=0.5, color="0.5",
                                                shrinkA=0, shrinkB=3) if r > 7 else None)
                bb = t.get_window_extent(renderer).expanded(1.04, 1.1)
                inside = (bb.x0 >= frame.x0 and bb.x1 <= frame.x1 and bb.y0 >= frame.y0
                          and bb.y1 <= frame.y1)
                if inside and not any(bb.overlaps(o) for o in taken):
                    placed = bb
                    break
                t.remove()
            if placed is not None:
                break
        if placed is None:      # no free place: at the nearest position all the same
            t = ax.annotate(text, (x, y), xytext=(7, 0), textcoords="offset points",
                            fontsize=fontsize, va="center", zorder=4)
            placed = t.get_window_extent(renderer)
        taken.append(placed)
