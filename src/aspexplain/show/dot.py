"""The plan's links as a Graphviz DOT graph (`--format dot`): plain text, no dependency.

Init, the steps in plan order and Goal stand left to right on one line: each is a rank of a
left-to-right graph, held in line by an invisible chain of heavy weight and one node group.
(All on one rank of a top-down graph, Graphviz lays the labels of the "flat" edges between
them over one another.) E-links are solid, D-links dashed and red; with `--links causal`, the causal
links alone are drawn, solid and grey. The links of one kind between the same two nodes are
one edge whose label lists their facts' phrases, one per line. Superfluous steps are grey.
A temporal plan's step is a start and an end node, joined by a bold line, in time order
(design-temporal.md 6); an invariant's links go to its step's end, "(throughout)".
Render it with `dot -Tsvg plan.dot > plan.svg`.
"""

from __future__ import annotations

from decimal import Decimal

from aspexplain.explanation import GOAL, INIT, Consumer, Explanation, Producer
from aspexplain.show.pictures import (
    Arc,
    Kind,
    Phrases,
    by_ends,
    causal_arcs,
    link_arcs,
    snap_node,
)

_EDGE_STYLE: dict[Kind, str] = {
    "E": 'color="#1f5fa6", fontcolor="#1f5fa6"',
    "D": 'style=dashed, color="#b8322a", fontcolor="#b8322a"',
    "C": 'color="#555555", fontcolor="#555555"',
}
_GREY = "#9a9a9a"


def _quoted(text: str) -> str:
    """A DOT string: backslashes and quotes escaped, so a name cannot end the string, and
    each line break a centred line break of Graphviz."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def _node_id(end: Producer | Consumer) -> str:
    return "init" if end == INIT else "goal" if end == GOAL else f"s{end}"


def _label(arcs: list[Arc]) -> str:
    """The facts of the links one edge stands for, one line each (an invariant's with
    "throughout")."""
    return "\n".join(arc.phrase + (" (throughout)" if arc.consumer_snap == "over all" else "")
                     + (f" (and {arc.producers - 1} more producers)"
                        if arc.producers > 1 else "") for arc in arcs)


def _snap_id(end: Producer | Consumer, snap: str | None) -> str:
    if end in (INIT, GOAL):
        return _node_id(end)
    return "s" + snap_node(end, snap).replace("-", "_")


def _temporal_nodes(explanation: Explanation) -> tuple[list[str], list[str]]:
    """A temporal plan's nodes: a start and an end per durative step (one node for an
    instantaneous one), labelled with their times, and their order in time."""
    superfluous = set(explanation.superfluous_steps)
    lines, events = [], []
    for entry in explanation.schedule:
        step, action = entry.step, explanation.plan[entry.step]
        grey = (f', style="rounded,dashed", color="{_GREY}", fontcolor="{_GREY}"'
                if step in superfluous else "")
        if entry.start == entry.end:
            lines.append(f"  s{step} [label={_quoted(f'{step} {action} at {entry.start}')}"
                         f"{grey}];")
            events.append((Decimal(entry.start), 1, step, f"s{step}"))
            continue
        lines.append(f"  s{step}_start [label={_quoted(f'{step} {action} starts {entry.start}')}"
                     f"{grey}];")
        lines.append(f"  s{step}_end [label={_quoted(f'{step} {action} ends {entry.end}')}"
                     f"{grey}];")
        lines.append(f"  s{step}_start -> s{step}_end [style=bold, color=\"#999999\", "
                     "arrowhead=none];")
        events.append((Decimal(entry.start), 1, step, f"s{step}_start"))
        events.append((Decimal(entry.end), 0, step, f"s{step}_end"))
    return lines, [node for *_, node in sorted(events)]


def to_dot(explanation: Explanation, phrase: Phrases, causal: bool = False) -> str:
    """The DOT graph of the E- and D-links, or with `causal` of the causal links."""
    superfluous = set(explanation.superfluous_steps)
    lines = [
        "// aspexplain: E-links solid, D-links dashed"
        if not causal else "// aspexplain: the causal links (the standard approach)",
        "digraph plan {",
        '  graph [rankdir=LR, fontname="Helvetica"];',
        '  node [group=plan, shape=box, style=rounded, fontname="Helvetica", fontsize=11];',
        '  edge [fontname="Helvetica", fontsize=9];',
        '  init [label="Init", shape=ellipse];',
    ]
    if explanation.schedule:
        nodes, chain = _temporal_nodes(explanation)
        lines += nodes
        lines.append('  goal [label="Goal", shape=ellipse];')
        lines.append(f"  {' -> '.join(['init', *chain, 'goal'])} [style=invis, weight=100];")
        arcs = causal_arcs(explanation, phrase) if causal else link_arcs(explanation, phrase)[0]
        for (kind, _, _), bundle in by_ends(arcs).items():
            first = bundle[0]
            lines.append(f"  {_snap_id(first.producer, first.producer_snap)} -> "
                         f"{_snap_id(first.consumer, first.consumer_snap)} "
                         f"[{_EDGE_STYLE[kind]}, label={_quoted(_label(bundle))}];")
        lines.append("}")
        return "\n".join(lines) + "\n"
    for step, action in enumerate(explanation.plan):
        if step in superfluous:
            label = _quoted(f"{step} {action}\nsuperfluous")
            lines.append(f'  s{step} [label={label}, style="rounded,dashed", color="{_GREY}", '
                         f'fontcolor="{_GREY}"];')
        else:
            lines.append(f"  s{step} [label={_quoted(f'{step} {action}')}];")
    lines.append('  goal [label="Goal", shape=ellipse];')
    chain = ["init", *(f"s{step}" for step in range(len(explanation.plan))), "goal"]
    lines.append(f"  {' -> '.join(chain)} [style=invis, weight=100];")
    arcs = causal_arcs(explanation, phrase) if causal else link_arcs(explanation, phrase)[0]
    for (kind, _, _), bundle in by_ends(arcs).items():
        first = bundle[0]
        lines.append(f"  {_node_id(first.producer)} -> {_node_id(first.consumer)} "
                     f"[{_EDGE_STYLE[kind]}, label={_quoted(_label(bundle))}];")
    lines.append("}")
    return "\n".join(lines) + "\n"
