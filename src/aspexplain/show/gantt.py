"""A temporal plan as a Gantt chart in SVG (design-temporal.md 6), for the HTML report.

Time runs left to right on an axis with ticks; each step is a bar from its start to its end,
in the first row where it overlaps no other bar (the parallel steps side by side), an
instantaneous step a narrow bar at its time. Init is a box left of time 0, Goal one right of
the makespan. Every link is a curve between the ends of two bars: from the producing snap (a
bar's left end for its start, its right end for its end) to the reading one (left end: start;
right end: end; a mark a little inside the left end: over all, the invariant). E-links and
causal links leave and enter the tops of the bars, D-links the bottoms.

The DOM is that of timeline.py, so the report's script, its filters and the browser test work
on both: a bar is `<g class="node" data-node="N">`, a link `<g class="link K" data-kind="K"
data-from="P" data-to="C" data-fact="...">`, with the snaps in `data-from-snap` and
`data-to-snap`. Coordinates are integers, so the same plan gives the same bytes.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from decimal import Decimal
from html import escape

from aspexplain.explanation import GOAL, INIT, Consumer, Producer, Scheduled
from aspexplain.show.pictures import KIND_NAMES, Arc, node_name
from aspexplain.show.timeline import drawing
from aspexplain.task.timeline import shown_time

MARGIN = 16
WIDTH = 1000  # the time axis spreads over about this many pixels
END_BOX = 56  # the width of the Init and Goal boxes
ROW = 52  # pixels from one row of bars to the next
BAR = 30  # a bar's height
INSTANT = 10  # an instantaneous step's width
RISE = 28  # how far a link curves above (or below) the bars it joins


def _rows(schedule: Sequence[Scheduled]) -> dict[int, int]:
    """Each step's row: the first whose last bar ends before the step starts."""
    ends: list[Decimal] = []
    rows: dict[int, int] = {}
    for entry in sorted(schedule, key=lambda e: (Decimal(e.start), e.step)):
        start, end = Decimal(entry.start), Decimal(entry.end)
        for row, last in enumerate(ends):
            if last < start:
                ends[row] = end
                rows[entry.step] = row
                break
        else:
            rows[entry.step] = len(ends)
            ends.append(end)
    return rows


class _Chart:
    def __init__(self, schedule: Sequence[Scheduled]) -> None:
        self.schedule = {entry.step: entry for entry in schedule}
        self.rows = _rows(schedule)
        makespan = max((Decimal(e.end) for e in schedule), default=Decimal(1)) or Decimal(1)
        self.scale = Decimal(WIDTH) / makespan
        self.left = MARGIN + END_BOX + 24  # time 0
        self.top = MARGIN + 28 + RISE  # the first row's bars
        self.row_count = max(self.rows.values(), default=0) + 1

    def x(self, time: str) -> int:
        return self.left + int(Decimal(time) * self.scale)

    def bar(self, step: int) -> tuple[int, int, int]:
        """The bar's left and right x and its top y."""
        entry = self.schedule[step]
        left, right = self.x(entry.start), self.x(entry.end)
        if right - left < INSTANT:
            middle = (left + right) // 2
            left, right = middle - INSTANT // 2, middle + INSTANT // 2
        return left, right, self.top + self.rows[step] * ROW

    @property
    def axis(self) -> int:
        return self.top + self.row_count * ROW

    @property
    def middle(self) -> int:
        return self.top + (self.row_count * ROW - (ROW - BAR)) // 2

    def point(self, end: Producer | Consumer, snap: str | None, above: bool) -> tuple[int, int]:
        """Where a link leaves or enters a bar (or the Init or Goal box)."""
        if end == INIT:
            return MARGIN + END_BOX, self.middle
        if end == GOAL:
            return self.x(str(max(Decimal(e.end) for e in self.schedule.values()))) + 24, \
                self.middle
        left, right, top = self.bar(int(end))
        y = top if above else top + BAR
        if snap == "end":
            return right, y
        if snap == "over all":
            return min(left + 12, (left + right) // 2), y
        return left, y


def _link(arc: Arc, chart: _Chart,
          notes: Mapping[tuple[str, Producer, str, Consumer], str]) -> str:
    above = arc.kind != "D"
    x1, y1 = chart.point(arc.producer, arc.producer_snap, above)
    x2, y2 = chart.point(arc.consumer, arc.consumer_snap, above)
    rise = -RISE if above else RISE
    more = f" (one arc for {arc.producers} producers)" if arc.producers > 1 else ""
    note = notes.get((arc.kind, arc.producer, arc.fact, arc.consumer))
    source = ("Init" if arc.producer == INIT else f"the {arc.producer_snap} of step {arc.producer}"
              if arc.producer_snap else f"step {arc.producer}")
    target = ("the goal" if arc.consumer == GOAL else
              f"step {arc.consumer} (throughout)" if arc.consumer_snap == "over all" else
              f"the {arc.consumer_snap} of step {arc.consumer}" if arc.consumer_snap
              else f"step {arc.consumer}")
    tip = (f"{KIND_NAMES[arc.kind]} from {source} to {target}: {arc.phrase}{more}"
           + (f". {note}" if note else ""))
    return (f'<g class="link {arc.kind}" data-kind="{arc.kind}" '
            f'data-from="{node_name(arc.producer)}" data-to="{node_name(arc.consumer)}" '
            f'data-from-snap="{arc.producer_snap or ""}" data-to-snap="{arc.consumer_snap or ""}" '
            f'data-fact="{escape(arc.fact)}"><title>{escape(tip)}</title>'
            f'<path d="M{x1} {y1}C{x1} {y1 + rise} {x2} {y2 + rise} {x2} {y2}"/></g>')


def _box(end: Producer | Consumer, x: int, chart: _Chart) -> str:
    label = "Init" if end == INIT else "Goal"
    tip = "Init: the initial state" if end == INIT else "Goal"
    y = chart.middle - BAR // 2
    return (f'<g class="node end" data-node="{node_name(end)}" tabindex="0" role="button">'
            f"<title>{tip}</title>"
            f'<rect x="{x}" y="{y}" width="{END_BOX}" height="{BAR}" rx="6"/>'
            f'<text x="{x + END_BOX // 2}" y="{y + BAR // 2 + 4}" class="num">{label}</text></g>')


def _bar(step: int, action: str, chart: _Chart, superfluous: bool) -> str:
    left, right, top = chart.bar(step)
    entry = chart.schedule[step]
    when = (f"at {entry.start}" if entry.start == entry.end
            else f"{entry.start}\N{EN DASH}{entry.end}")
    tip = f"{step} {action} {when}" + (" (superfluous)" if superfluous else "")
    classes = "node bar" + (" superfluous" if superfluous else "")
    width = right - left
    label = str(step)
    fits = max(width // 7, 0)
    words = action if len(action) <= fits - len(label) - 1 else ""
    return (f'<g class="{classes}" data-node="{step}" tabindex="0" role="button">'
            f"<title>{escape(tip)}</title>"
            f'<rect x="{left}" y="{top}" width="{width}" height="{BAR}" rx="4"/>'
            f'<text x="{(left + right) // 2}" y="{top + BAR // 2 + 4}" class="num">'
            f"{escape(label + (' ' + words if words else ''))}</text></g>")


def _ticks(chart: _Chart, makespan: Decimal) -> list[str]:
    """About ten ticks on the time axis, at round times."""
    raw = makespan / 10 if makespan else Decimal(1)
    magnitude = Decimal(10) ** (raw.adjusted())
    step = next(m * magnitude for m in (1, 2, 5, 10) if m * magnitude >= raw)
    ticks = []
    time = Decimal(0)
    y = chart.axis
    while time <= makespan:
        x = chart.x(str(time))
        ticks.append(f'<line class="tick" x1="{x}" y1="{y}" x2="{x}" y2="{y + 5}"/>'
                     f'<text class="tick" x="{x}" y="{y + 17}">{shown_time(time)}</text>')
        time += step
    return ticks


def gantt_svg(plan: Sequence[str], schedule: Sequence[Scheduled], superfluous: Sequence[int],
              arcs: Sequence[Arc],
              notes: Mapping[tuple[str, Producer, str, Consumer], str] | None = None,
              lazy_links: bool = False) -> str:
    """The Gantt chart of a temporal plan's steps and of `arcs` between their snaps (with
    `lazy_links`, in a template after it: see `timeline.drawing`)."""
    chart = _Chart(schedule)
    makespan = max((Decimal(e.end) for e in schedule), default=Decimal(0))
    goal_x = chart.x(str(makespan)) + 24
    width = goal_x + END_BOX + MARGIN
    height = chart.axis + 24 + MARGIN
    ordered = sorted(arcs, key=lambda arc: arc.kind == "D")
    layer = [(arc, _link(arc, chart, notes or {})) for arc in ordered]
    dropped = set(superfluous)
    boxes = [_box(INIT, MARGIN, chart)]
    boxes += [_bar(step, action, chart, step in dropped) for step, action in enumerate(plan)]
    boxes.append(_box(GOAL, goal_x, chart))
    return drawing("arcs gantt labelled", width, height,
                   "The plan's steps on a time axis, and their links", [
                       f'<line class="axis" x1="{chart.left}" y1="{chart.axis}" '
                       f'x2="{goal_x - 12}" y2="{chart.axis}"/>',
                       '<g class="ticks">', *_ticks(chart, makespan), "</g>"],
                   layer, [], boxes, lazy_links)
