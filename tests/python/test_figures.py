"""Chart helpers: point labels that do not write over each other."""

from mpsvalidation import figures


def _boxes(anns):
    renderer = anns[0].figure.canvas.get_renderer()
    return [a.get_window_extent(renderer) for a in anns]


def _overlap(a, b):
    return (min(a.x1, b.x1) > max(a.x0, b.x0)
            and min(a.y1, b.y1) > max(a.y0, b.y0))


def test_labels_of_coincident_points_do_not_overlap():
    # Two methods at the same spacing and nearly the same cost and error
    # (the 10.4 mm MPS points of the dam-break chart): with one fixed offset
    # their labels were drawn over each other.
    plt = figures.pyplot()
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(1, 100)
    ax.set_ylim(0.1, 1)
    points = [(3.0, 0.55, "10.4", "C0"), (3.1, 0.53, "10.4", "C2"),
              (3.05, 0.54, "10.4", "C1")]
    anns = figures.label_points(ax, points)
    assert len(anns) == 3
    boxes = _boxes(anns)
    for i in range(3):
        for j in range(i):
            assert not _overlap(boxes[i], boxes[j])
    # each label is still its own point's (text and colour)
    assert [a.get_text() for a in anns] == ["10.4"]*3
    assert [a.get_color() for a in anns] == ["C0", "C2", "C1"]
    assert [a.xy for a in anns] == [(3.0, 0.55), (3.1, 0.53), (3.05, 0.54)]
    plt.close(fig)


def test_a_lone_label_takes_the_first_place():
    plt = figures.pyplot()
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 10)
    ann, = figures.label_points(ax, [(5.0, 5.0, "5 mm", "k")])
    assert ann.get_position() == figures.LABEL_PLACES[0]
    # and it clears its own marker
    renderer = fig.canvas.get_renderer()
    box = ann.get_window_extent(renderer)
    px, _ = ax.transData.transform((5.0, 5.0))
    assert box.x0 >= px + 5*fig.dpi/72.0 - 1e-6
    plt.close(fig)
