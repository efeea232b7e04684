"""The plan as an arc diagram in SVG, drawn here, so the report needs no layout engine.

Init, the steps and Goal are boxes on one horizontal line, evenly spaced in plan order. Every
link is an elliptical arc between its producer and its consumer: E-links and causal links
above the line, D-links below. An arc is as high as half its span, up to a cap, so long links
stay flat; the arcs of one kind between the same two boxes are drawn one above the other (up
to `MAX_STACK`, then at the same height).

A long plan is drawn compact: boxes show only their numbers, and a link from Init or to the
goal is a short stub at its step, ending in a dot, rather than an arc across the whole plan
(in visitall p06, 9,644 of 13,371 links come from Init, and 1,131 go to the goal: as arcs they
would cover every other link, and cost the browser seconds to paint).

The DOM is the report script's interface and the browser test's: a box is
`<g class="node" data-node="N">` (N a step number, "init" or "goal"), a link is
`<g class="link K" data-kind="K" data-from="P" data-to="C" data-fact="(p a)">` with K one of
E, D, C (causal). Coordinates are integers, so the same plan gives the same bytes.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from html import escape
from typing import NamedTuple

from aspexplain.explanation import GOAL, INIT, Consumer, Producer
from aspexplain.show.pictures import KIND_NAMES, Arc, by_ends, node_name

MARGIN = 16
WIDEST_GAP, NARROWEST_GAP = 200, 34  # pixels from one box to the next
WIDTH_TO_FILL = 1100  # a short plan spreads over about this width; a long one scrolls
LABELLED_GAP = 120  # from this gap on, boxes name their action and arcs their fact
MAX_STACK = 8  # arcs between the same two boxes stacked one above the other, at most
LONG_SPAN = 30  # in a compact drawing, a link across more steps is two stubs, one at each end


class Layout(NamedTuple):
    """Where things go for a plan of some length (`layout_of`): box centres `gap` apart,
    arcs starting at the boxes' edges; `labelled` boxes name their action."""

    gap: int
    labelled: bool

    @property
    def box_width(self) -> int:
        return self.gap - 10

    @property
    def box_height(self) -> int:
        return 44 if self.labelled else 20

    @property
    def max_rise(self) -> int:
        return 150 if self.labelled else 120

    @property
    def stacking(self) -> int:
        return 18 if self.labelled else 5

    @property
    def stub_width(self) -> int:
        return self.gap * 3 // 4

    def x(self, position: int) -> int:
        return MARGIN + self.gap // 2 + position * self.gap

    def stubbed(self, arc: Arc, steps: int) -> bool:
        """Whether `arc` is drawn as a stub at its step (its steps) rather than as an arc."""
        if self.labelled:
            return False
        return (arc.producer == INIT or arc.consumer == GOAL or
                _position(arc.consumer, steps) - _position(arc.producer, steps) > LONG_SPAN)


def layout_of(steps: int) -> Layout:
    gap = max(NARROWEST_GAP, min(WIDEST_GAP, WIDTH_TO_FILL // (steps + 2)))
    gap -= gap % 2  # even, so every arc's half span is a whole number
    return Layout(gap, gap >= LABELLED_GAP)


def _position(end: Producer | Consumer, steps: int) -> int:
    return 0 if end == INIT else steps + 1 if end == GOAL else int(end) + 1


def _end_name(end: Producer | Consumer) -> str:
    return "Init" if end == INIT else "the goal" if end == GOAL else f"step {end}"


def _shortened(text: str, width: int) -> str:
    """At most as many characters as fit `width` pixels at the labels' size."""
    fits = max(width // 7, 3)
    return text if len(text) <= fits else text[:fits - 1] + "\N{HORIZONTAL ELLIPSIS}"


class _Rise(NamedTuple):
    arc: Arc
    rise: int  # the arc's height above (or depth below) the line, in pixels


def _rises(arcs: Sequence[Arc], layout: Layout, steps: int) -> list[_Rise]:
    placed = []
    for bundle in by_ends(arcs).values():
        for rank, arc in enumerate(bundle):
            if layout.stubbed(arc, steps):  # counted, not stacked
                placed.append(_Rise(arc, layout.stub_width // 2))
                continue
            span = (_position(arc.consumer, steps) - _position(arc.producer, steps)) * \
                layout.gap
            base = min(span // 2, layout.max_rise)
            placed.append(_Rise(arc, base + min(rank, MAX_STACK) * layout.stacking))
    return placed


def _node(end: Producer | Consumer, label: str, layout: Layout, steps: int, axis: int,
          superfluous: bool) -> str:
    x = layout.x(_position(end, steps))
    width, height = layout.box_width, layout.box_height
    classes = "node" + (" end" if end in (INIT, GOAL) else "") + (
        " superfluous" if superfluous else "")
    number = "Init" if end == INIT else "Goal" if end == GOAL else str(end)
    tip = label + (" (superfluous)" if superfluous else "")
    parts = [f'<g class="{classes}" data-node="{node_name(end)}" tabindex="0" role="button">',
             f"<title>{escape(tip)}</title>",
             f'<rect x="{x - width // 2}" y="{axis - height // 2}" width="{width}" '
             f'height="{height}" rx="6"/>']
    if layout.labelled and end not in (INIT, GOAL):
        parts.append(f'<text x="{x}" y="{axis - 4}" class="num">{number}</text>')
        parts.append(f'<text x="{x}" y="{axis + 13}" class="act">'
                     f"{escape(_shortened(label.split(' ', 1)[1], width))}</text>")
    else:
        parts.append(f'<text x="{x}" y="{axis + 4}" class="num">{number}</text>')
    parts.append("</g>")
    return "".join(parts)


def _link(placed: _Rise, layout: Layout, steps: int, axis: int,
          notes: Mapping[tuple[str, Producer, str, Consumer], str]) -> str:
    arc = placed.arc
    x1 = layout.x(_position(arc.producer, steps))
    x2 = layout.x(_position(arc.consumer, steps))
    above = arc.kind != "D"
    y = axis - layout.box_height // 2 if above else axis + layout.box_height // 2
    rise = placed.rise
    more = f" (one arc for {arc.producers} producers)" if arc.producers > 1 else ""
    note = notes.get((arc.kind, arc.producer, arc.fact, arc.consumer))
    tip = (f"{KIND_NAMES[arc.kind]} from {_end_name(arc.producer)} to "
           f"{_end_name(arc.consumer)}: {arc.phrase}{more}" + (f". {note}" if note else ""))
    parts = [f'<g class="link {arc.kind}" data-kind="{arc.kind}" '
             f'data-from="{node_name(arc.producer)}" data-to="{node_name(arc.consumer)}" '
             f'data-fact="{escape(arc.fact)}"><title>{escape(tip)}</title>']
    top = y - rise if above else y + rise
    if not layout.stubbed(arc, steps):
        parts.append(f'<path d="M{x1} {y}A{(x2 - x1) // 2} {rise} 0 0 {1 if above else 0} '
                     f'{x2} {y}"/>')
    if layout.stubbed(arc, steps) and (arc.consumer != GOAL or arc.producer == INIT):
        # into the consumer from a dot up (down) and left of it: Init or a step far before
        start = x2 - layout.stub_width
        parts.append(f'<path d="M{start} {top}Q{x2} {top} {x2} {y}"/>'
                     f'<circle cx="{start}" cy="{top}" r="2"/>')
    if layout.stubbed(arc, steps) and arc.producer != INIT:
        # out of the producer to a dot up (down) and right of it: the goal or a step far after
        end = x1 + layout.stub_width
        parts.append(f'<path d="M{x1} {y}Q{x1} {top} {end} {top}"/>'
                     f'<circle cx="{end}" cy="{top}" r="2"/>')
    if layout.labelled:
        label_y = y - rise - 4 if above else y + rise + 12
        parts.append(f'<text x="{(x1 + x2) // 2}" y="{label_y}">{escape(arc.phrase)}</text>')
    parts.append("</g>")
    return "".join(parts)


def _counts(placed: Sequence[_Rise], layout: Layout, steps: int,
            axis: int) -> list[tuple[str, str]]:
    """A number at the dot of each side of a box where more than one stub of a kind ends."""
    ends: dict[tuple[int, str, str], tuple[int, int, int]] = {}  # position, side, kind
    for rise in placed:
        arc = rise.arc
        if not layout.stubbed(arc, steps):
            continue
        above = arc.kind != "D"
        y = axis - layout.box_height // 2 if above else axis + layout.box_height // 2
        top = y - rise.rise if above else y + rise.rise
        if arc.consumer != GOAL or arc.producer == INIT:
            x = layout.x(_position(arc.consumer, steps)) - layout.stub_width
            key = (_position(arc.consumer, steps), "in", arc.kind)
            ends[key] = (x, top, ends.get(key, (0, 0, 0))[2] + 1)
        if arc.producer != INIT:
            x = layout.x(_position(arc.producer, steps)) + layout.stub_width
            key = (_position(arc.producer, steps), "out", arc.kind)
            ends[key] = (x, top, ends.get(key, (0, 0, 0))[2] + 1)
    said = []
    for (position, side, kind), (x, y, count) in sorted(ends.items()):
        if count < 2:
            continue
        node = "init" if position == 0 else "goal" if position == steps + 1 else str(position - 1)
        anchor = "end" if side == "in" else "start"
        shift = -3 if side == "in" else 3
        said.append((node, f'<text class="count {kind}" data-node="{node}" data-side="{side}" '
                           f'x="{x + shift}" y="{y + (-2 if kind != "D" else 9)}" '
                           f'text-anchor="{anchor}">{count}</text>'))
    return said


def timeline_svg(plan: Sequence[str], superfluous: Sequence[int], arcs: Sequence[Arc],
                 notes: Mapping[tuple[str, Producer, str, Consumer], str] | None = None,
                 lazy_links: bool = False) -> str:
    """The arc diagram of `arcs` over the steps of `plan` (each step as in the plan file).

    `notes` adds a sentence to a link's tooltip, by (kind, producer, fact, consumer): the slot
    for what other parts say about one link (a D-link's counterfactual witness). With
    `lazy_links`, the links and counts are data after the drawing, for the report's script to
    draw those in view.
    """
    steps = len(plan)
    layout = layout_of(steps)
    placed = _rises(arcs, layout, steps)
    label_room = 16 if layout.labelled else 0
    above = max((p.rise for p in placed if p.arc.kind != "D"), default=0) + label_room
    below = max((p.rise for p in placed if p.arc.kind == "D"), default=0) + label_room
    axis = MARGIN + above + layout.box_height // 2
    width = layout.x(steps + 1) + layout.gap // 2 + MARGIN
    height = axis + layout.box_height // 2 + below + MARGIN
    # links first, so that boxes are drawn over the arcs' ends; E and causal, then D
    ordered = sorted(placed, key=lambda p: p.arc.kind == "D")
    layer = [(p.arc, _link(p, layout, steps, axis, notes or {})) for p in ordered]
    dropped = set(superfluous)
    boxes = [_node(INIT, "Init: the initial state", layout, steps, axis, False)]
    boxes += [_node(step, f"{step} {action}", layout, steps, axis, step in dropped)
              for step, action in enumerate(plan)]
    boxes.append(_node(GOAL, "Goal", layout, steps, axis, False))
    size = "labelled" if layout.labelled else "compact"
    return drawing(f"arcs {size}", width, height, "The plan's links on a timeline", [
        f'<line class="axis" x1="{layout.x(0)}" y1="{axis}" x2="{layout.x(steps + 1)}" '
        f'y2="{axis}"/>'], layer, _counts(placed, layout, steps, axis), boxes, lazy_links)


def drawing(classes: str, width: int, height: int, label: str, head: list[str],
            links: Sequence[tuple[Arc, str]], counts: Sequence[tuple[str, str]],
            boxes: list[str], lazy_links: bool) -> str:
    """The SVG of a plan's picture: `head` (its axis), its `links` (each arc and its markup),
    the `counts` of stubs (each box's name and the markup) and its `boxes`.

    With `lazy_links`, the links and counts are not in it but data after it, for the report's
    script to draw from, into an empty layer of their own under the boxes:
    `<script type="application/json" id="all-links">` holds
    `{"links": [[kind, from, to, markup, shape], ...], "counts": [[node, markup], ...]}`,
    where links of the same `shape` number draw the same pixels (`_picture`).
    """
    size = f'width="{width}" height="{height}" viewBox="0 0 {width} {height}"'
    drawn = [] if lazy_links else [*(markup for _, markup in links),
                                   *(markup for _, markup in counts)]
    named = escape(label, quote=False)
    parts = [f'<svg class="{classes}" {size} role="img" aria-label="{named}">', *head,
             '<g class="links">', *drawn, "</g>", '<g class="nodes">', *boxes, "</g>", "</svg>"]
    if lazy_links:
        layer = classes.replace("arcs", "link-layer")
        parts.append(f'<svg class="{layer}" {size} aria-hidden="true"><g class="links"></g></svg>')
        shapes: dict[str, int] = {}
        data = {"links": [[arc.kind, node_name(arc.producer), node_name(arc.consumer), markup,
                           shapes.setdefault(_picture(markup), len(shapes))]
                          for arc, markup in links],
                "counts": [list(count) for count in counts]}
        parts.append(data_script("all-links", data))
    return "\n".join(parts)


def _picture(markup: str) -> str:
    """What a link's markup draws: the markup without its tooltip and its fact, which are all
    that tell apart the stubs of one kind into one box (or out of it)."""
    return _FACT.sub("", _TITLE.sub("", markup))


_TITLE = re.compile(r"<title>.*?</title>", re.DOTALL)
_FACT = re.compile(r' data-fact="[^"]*"')


def data_script(name: str, data: object) -> str:
    """`data` as JSON in a script element that is not run, `<script type="application/json"
    id="NAME">`, for the report's script to read."""
    text = json.dumps(data, ensure_ascii=False, separators=(",", ":"))
    # nothing in it may end the script element, or open a comment in it
    text = text.replace("</", "<\\/").replace("<!--", "<\\u0021--")
    return f'<script type="application/json" id="{name}">{text}</script>'
