"""Figures of the reports: one way to get pyplot, and the axis helpers that
keep the charts readable (log ticks as plain numbers, labels inside the
saved image).

    plt = figures.pyplot()               # matplotlib with the Agg backend
    figures.plain_log_ticks(ax.xaxis)    # 2, 5, 10, 20 ... not 10^1
    figures.label_points(ax, labels)     # point labels that do not overlap
    figures.save(fig, path)              # tight bounding box, closed
"""

DPI = 120


def pyplot():
    """matplotlib.pyplot on the file-only Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plain_log_ticks(axis):
    """Label a log axis with plain numbers at 1-2-5 steps (1, 2, 5, 10, 20,
    ...) instead of powers of ten, and no minor labels that would overlap."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
    axis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    axis.set_major_formatter(FuncFormatter(lambda v, _: "%g" % v))
    axis.set_minor_formatter(NullFormatter())


def save(fig, path, dpi=DPI, tight=False):
    """Write the figure and close it; tight=True trims to the drawn area
    (nothing, a long axis label included, is cut off)."""
    import matplotlib.pyplot as plt
    if tight:
        fig.savefig(path, dpi=dpi, bbox_inches="tight")
    else:
        fig.savefig(path, dpi=dpi)
    plt.close(fig)


# Where a point's label may go, in points from the point, in the order
# tried: right and up, right and down, left and up, left and down, then
# farther out.  The first place that overlaps no label already placed and
# no marker wins; if none is free, the one overlapping least.
LABEL_PLACES = [(5, 4), (5, -11), (-5, 4), (-5, -11), (9, 12), (9, -19),
                (-9, 12), (-9, -19)]


def label_points(ax, labels, fontsize=7, marker_radius=5):
    """Write each (x, y, text, color) of labels beside its point in data
    coordinates, choosing per label the first of LABEL_PLACES where its
    text overlaps neither a label placed before it nor any labelled point's
    marker (marker_radius points around it).  Call it once the axes' scales
    and limits are final (after set_xscale / set_yscale): the overlap is
    judged on the drawn figure.  Returns the annotations."""
    from matplotlib.transforms import Bbox
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    to_pixels = fig.dpi/72.0
    r = marker_radius*to_pixels
    markers = []
    for x, y, _, _ in labels:
        px, py = ax.transData.transform((x, y))
        markers.append(Bbox([[px - r, py - r], [px + r, py + r]]))
    placed, out = [], []

    def overlap(a, b):
        w = min(a.x1, b.x1) - max(a.x0, b.x0)
        h = min(a.y1, b.y1) - max(a.y0, b.y0)
        return w*h if w > 0 and h > 0 else 0.0

    for x, y, text, color in labels:
        best = None
        for dx, dy in LABEL_PLACES:
            ann = ax.annotate(text, (x, y), textcoords="offset points",
                              xytext=(dx, dy), fontsize=fontsize,
                              color=color,
                              ha="left" if dx >= 0 else "right")
            box = ann.get_window_extent(renderer)
            cost = sum(overlap(box, b) for b in placed + markers)
            if best is None or cost < best[0]:
                if best is not None:
                    best[1].remove()
                best = (cost, ann, box)
            else:
                ann.remove()
            if cost == 0:
                break
        placed.append(best[2])
        out.append(best[1])
    return out
