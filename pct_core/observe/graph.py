"""The hierarchy as a graph: units, their perceptions and gains, and which output sets which reference.

:func:`hierarchy_graph` builds a small neutral model (nodes and edges) from a
checked spec; :func:`to_dot` and :func:`to_mermaid` write it as text (always
available); :func:`pct_core.observe.graph_picture.render_picture` draws it as PNG/SVG with Graphviz's ``dot``
when it is on the PATH, else with matplotlib.

Nodes: one per unit (name, level, gain, input function, output function, the
constant reference), one per perceived or referenced signal, the actuator,
the environment and the perception plugin. Edges:

* ``reference``: a unit's output (or a signal) sets another unit's reference,
  one edge per source of a fan-in sum (labelled with its weight unless 1), or
  is read by another unit's output function (labelled with the parameter);
* ``perception``: a signal, or a lower unit's perception (the perceptual
  hierarchy), enters a unit's input function (labelled with its weight unless
  that is +1 or -1: the unit's formula shows the sign);
* ``drive``: the actuator's input unit drives the buttons (one edge per axis,
  labelled with the axis's name, for an actuator with ``axes``);
* ``action`` / ``frames`` / ``signals``: actuator -> game -> perception -> signals,
  and ``press_rate`` from the actuator (the loop through the world).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from pct_core.binding.check import CheckedSpec, core_signals
from pct_core.spec.model import ActuatorSpec, PerceptionInput, ReferenceInput, UnitSpec

TEXT_EXTENSIONS = (".dot", ".gv", ".md", ".mmd")
PICTURE_EXTENSIONS = (".png", ".svg")
DRAW_EXTENSIONS = (".dot", ".gv", ".md", ".mmd", ".png", ".svg")


def _node_id(kind: str, name: str) -> str:
    """``<kind>_<name>``, a valid DOT and Mermaid id: a character other than a letter, digit or
    ``_`` (the ``.`` of a look-ahead's ``catch.rest``) is written as ``_<hex>_``."""
    return f"{kind}_" + re.sub(r"[^A-Za-z0-9_]", lambda m: f"_{ord(m.group()):x}_", name)


@dataclass(frozen=True)
class Node:
    id: str
    kind: str
    """``unit``, ``signal``, ``actuator``, ``env`` or ``perception``."""
    title: str
    lines: tuple[str, ...] = ()
    level: int = 0
    switch: bool = False
    """A unit written as a switch (it routes a choice or compares): drawn apart."""


@dataclass(frozen=True)
class Edge:
    source: str
    target: str
    kind: str
    """``reference``, ``perception``, ``drive``, ``action``, ``frames``, ``signals``."""
    label: str = ""


@dataclass
class Graph:
    name: str
    nodes: dict[str, Node] = field(default_factory=dict)
    edges: list[Edge] = field(default_factory=list)

    def add(self, node: Node) -> None:
        self.nodes.setdefault(node.id, node)

    @property
    def max_level(self) -> int:
        return max((n.level for n in self.nodes.values() if n.kind == "unit"), default=0)


def _num(value: float) -> str:
    return f"{value:g}"


def _formula(terms: list[tuple[str, float]], bias: float) -> str:
    """``a - 0.5*b + 1``: a weighted sum as text."""
    parts = []
    for name, weight in terms:
        sign = "-" if weight < 0 else "+"
        magnitude = abs(weight)
        parts.append((sign, name if magnitude == 1 else f"{_num(magnitude)}*{name}"))
    if not parts:
        return _num(bias)
    text = ("-" if parts[0][0] == "-" else "") + parts[0][1]
    for sign, term in parts[1:]:
        text += f" {sign} {term}"
    if bias:
        text += f" {'-' if bias < 0 else '+'} {_num(abs(bias))}"
    return text


def perception_text(spec: PerceptionInput) -> str:
    """``paddle_x - landing_x``, ``abs(0.5*a + b + 1)``, ``distance.p + b``: the input function."""
    terms = list(spec.signals.items()) + [(f"{n}.p", w) for n, w in spec.units.items()]
    text = _formula(terms, spec.bias)
    if spec.transform != "none":
        text = f"{spec.transform}({text})"
    return text


def reference_text(spec: ReferenceInput) -> str:
    """``3``, ``aim + landing_x + 2``: the reference as a formula (``x.out`` is unit x's output)."""
    if not spec.is_sum:
        assert spec.value is not None
        return _num(spec.value * spec.scale + spec.offset)
    terms = [(f"{n}.out", w) for n, w in spec.units.items()] + list(spec.signals.items())
    text = _formula(terms, spec.value or 0.0)
    scaling = _scaling(spec)
    return f"({text}) {scaling}" if scaling else text


def _scaling(spec: ReferenceInput) -> str:
    text = ""
    if spec.scale != 1.0:
        text += f"x{_num(spec.scale)}"
    if spec.offset:
        text += f" {'-' if spec.offset < 0 else '+'}{_num(abs(spec.offset))}"
    return text.strip()


def _weight(weight: float) -> str:
    return f"x{_num(weight)}"


def _press_text(dead_band: float, press_limit: int,
                band_signals: dict[str, float] | None = None,
                band_units: dict[str, float] | None = None) -> str:
    """``dead band 0.35 + 0.025 paddle_width  press limit 3`` (the parts that are set); a band
    unit is written ``+ 1 unit settle``."""
    moving = "".join(f" + {_num(w)} {name}" for name, w in (band_signals or {}).items())
    moving += "".join(f" + {_num(w)} unit {name}" for name, w in (band_units or {}).items())
    return (f"dead band {_num(dead_band)}{moving}"
            + (f"  press limit {press_limit}" if press_limit else ""))


def actuator_lines(actuator: ActuatorSpec) -> list[str]:
    """The actuator's box: its actions and dead band, or one line per axis.

    One axis: ``+ RIGHT   - LEFT   0 NOOP`` and ``dead band 0.7``; several axes:
    ``horizontal: + RIGHT - LEFT, dead band 0.7``, ``fire: + FIRE, dead band 0``, ...
    """
    if actuator.axes is None:
        return [f"+ {actuator.positive}   - {actuator.negative}   0 {actuator.neutral}",
                _press_text(actuator.dead_band, actuator.press_limit,
                            actuator.dead_band_signals, actuator.dead_band_units)]
    lines = []
    for name, axis in actuator.axes.items():
        buttons = f"+ {axis.positive}" + (f" - {axis.negative}" if axis.negative else "")
        press = _press_text(axis.dead_band, axis.press_limit, axis.dead_band_signals,
                            axis.dead_band_units)
        lines.append(f"{name}: {buttons}, {press}")
    lines.append("pressed buttons combine into one action")
    return lines


def switch_text(unit: UnitSpec, output_label: str) -> str:
    """What a switch does, in a line: ``ball_x > 79.5`` for a comparison, else its function."""
    if unit.output.function != "sign" or unit.reference.is_sum:
        return output_label
    side = ">" if unit.gain < 0 else "<"
    return f"{perception_text(unit.perception)} {side} {_num(unit.reference.value or 0.0)}"


def hierarchy_graph(checked: CheckedSpec) -> Graph:
    """The graph of a checked spec."""
    spec = checked.spec
    graph = Graph(spec.name)
    for name in checked.order:
        unit = spec.units[name]
        entry, params = checked.outputs[name]
        if unit.kind == "switch":
            lines = [f"level {checked.levels[name]}  switch", switch_text(unit, entry.label(params))]
        else:
            lines = [f"level {checked.levels[name]}  gain {_num(unit.gain)}",
                     f"p = {perception_text(unit.perception)}"]
            if unit.reference.value is not None or unit.reference.is_sum:
                lines.append(f"r = {reference_text(unit.reference)}")
            lines.append(f"out: {entry.label(params)}")
        graph.add(Node(f"unit_{name}", "unit", name, tuple(lines), checked.levels[name],
                       switch=unit.kind == "switch"))
    used: list[str] = []
    for name in checked.order:
        unit = spec.units[name]
        ref = unit.reference
        target = f"unit_{name}"
        scaling = "" if ref.is_sum else _scaling(ref)
        for kind, weights in (("unit", ref.unit_weights()), ("signal", ref.signal_weights())):
            for source, weight in weights.items():
                if kind == "signal":
                    used.append(source)
                label = " ".join(p for p in ("reference", scaling,
                                             "" if weight == 1 else _weight(weight)) if p)
                graph.edges.append(Edge(_node_id(kind, source), target, "reference", label))
        for source, weight in unit.perception.units.items():
            graph.edges.append(Edge(f"unit_{source}", target, "perception",
                                    "perception" + ("" if abs(weight) == 1 else
                                                    " " + _weight(weight))))
        for signal, weight in unit.perception.signals.items():
            used.append(signal)
            graph.edges.append(Edge(_node_id("signal", signal), target, "perception",
                                    "" if abs(weight) == 1 else _weight(weight)))
        params = checked.outputs[name][1]
        for path, signal in params.signals():
            used.append(signal)
            graph.edges.append(Edge(_node_id("signal", signal), target, "perception",
                                    str(path[0])))
        for path, reference in params.references():
            label = " ".join(str(p) for p in path)
            for kind, weights in (("unit", reference.unit_weights()),
                                  ("signal", reference.signal_weights())):
                for source in weights:
                    if kind == "signal":
                        used.append(source)
                    graph.edges.append(Edge(_node_id(kind, source), target, "reference", label))
    actuator = spec.actuator
    launch = actuator.launch
    launch_action = launch.action or checked.provider.launch_action
    launch_signal = launch.when or checked.provider.launch_signal
    lines = actuator_lines(actuator)
    if launch.enabled and launch_action and launch_signal:
        lines.append(f"{launch_action} while {launch_signal}")
        used.append(launch_signal)
    graph.add(Node("actuator", "actuator", "actuator", tuple(lines), graph.max_level + 1))
    if launch.enabled and launch_action and launch_signal:
        graph.edges.append(Edge(_node_id("signal", launch_signal), "actuator", "perception",
                                "launch"))
    if actuator.axes is None:
        input_unit = actuator.input or list(spec.units)[-1]
        graph.edges.append(Edge(f"unit_{input_unit}", "actuator", "drive", "output"))
    for name, axis in (actuator.axes or {}).items():
        graph.edges.append(Edge(f"unit_{axis.input}", "actuator", "drive", name))
    env_level = graph.max_level + 2
    graph.add(Node("env", "env", spec.env.id, ("the game (ALE)",), env_level))
    looks = tuple(f"look-ahead {item.name}: {item.entry.name}, horizon {item.spec.horizon}"
                  for item in checked.lookahead)
    graph.add(Node("perception", "perception", f"perception '{checked.provider.name}'",
                   ("from pixels", *looks), env_level))
    graph.edges.append(Edge("actuator", "env", "action", "action"))
    graph.edges.append(Edge("env", "perception", "frames", "frame"))
    seen: set[str] = set()
    core = core_signals(actuator)
    for signal in used:
        if signal in seen:
            continue
        seen.add(signal)
        graph.add(Node(_node_id("signal", signal), "signal", signal, ()))
        source = "actuator" if signal in core else "perception"
        graph.edges.append(Edge(source, _node_id("signal", signal), "signals", ""))
    # Signal nodes sit one row below the first unit that uses them.
    first_use: dict[str, int] = {}
    for edge in graph.edges:
        if edge.source.startswith("signal_") and edge.target in graph.nodes:
            level = graph.nodes[edge.target].level
            first_use[edge.source] = min(first_use.get(edge.source, level), level)
    for node_id, level in first_use.items():
        old = graph.nodes[node_id]
        graph.nodes[node_id] = Node(old.id, old.kind, old.title, old.lines, level)
    return graph


# --------------------------------------------------------------------- DOT

_DOT_STYLE = {
    "unit": 'shape=box, style="rounded,filled", fillcolor="#e8f0fe", color="#3b6fd6"',
    "signal": 'shape=ellipse, style=filled, fillcolor="#fff4d6", color="#c99a1a", fontsize=10',
    "actuator": 'shape=box, style="filled", fillcolor="#e6f6e6", color="#2f8f2f"',
    "env": 'shape=box3d, style="filled", fillcolor="#eeeeee", color="#555555"',
    "perception": 'shape=component, style="filled", fillcolor="#fff4d6", color="#c99a1a"',
}
_DOT_SWITCH = 'shape=hexagon, style="filled", fillcolor="#f1e6fa", color="#8e44ad"'
_DOT_EDGE = {
    "reference": 'color="#3b6fd6", penwidth=1.6',
    "perception": 'color="#c99a1a", fontcolor="#8a6a10"',
    "drive": 'color="#2f8f2f", penwidth=1.6',
    "action": 'color="#555555"',
    "frames": 'color="#555555"',
    "signals": 'color="#c99a1a", style=dashed, arrowsize=0.6',
}


def _dot_quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _dot_label(node: Node) -> str:
    return _dot_quote("\\n".join((node.title, *node.lines)).replace('"', "'")).replace(
        "\\\\n", "\\n")


def to_dot(graph: Graph) -> str:
    """Graphviz DOT source of the graph (``dot -Tpng`` draws it)."""
    out = [f"digraph {_dot_quote(graph.name)} {{",
           '  graph [rankdir=TB, fontname="Helvetica", nodesep=0.35, ranksep=0.45, '
           f'label={_dot_quote(f"PCT hierarchy: {graph.name}")}, labelloc=t];',
           '  node [fontname="Helvetica", fontsize=11];',
           '  edge [fontname="Helvetica", fontsize=9];']
    for node in graph.nodes.values():
        style = _DOT_SWITCH if node.switch else _DOT_STYLE[node.kind]
        out.append(f"  {node.id} [label={_dot_label(node)}, {style}];")
    by_level: dict[int, list[str]] = {}
    for node in graph.nodes.values():  # signals sit beside the first unit that uses them
        if node.kind in ("unit", "actuator", "env", "perception") or node.level:
            by_level.setdefault(node.level, []).append(node.id)
    for level in sorted(by_level):
        out.append(f"  {{ rank=same; {'; '.join(by_level[level])}; }}")
    for edge in graph.edges:
        attrs = _DOT_EDGE[edge.kind]
        if edge.label:
            attrs += f", label={_dot_quote(edge.label)}"
        if edge.kind in ("perception", "signals"):
            attrs += ", constraint=false"
        out.append(f"  {edge.source} -> {edge.target} [{attrs}];")
    out.append("}")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------- Mermaid

def _mermaid_text(text: str) -> str:
    return text.replace('"', "'").replace("<", "&lt;").replace(">", "&gt;")


def to_mermaid(graph: Graph) -> str:
    """A Mermaid ``flowchart`` of the graph (GitHub renders it in Markdown)."""
    shapes = {"unit": ('("', '")'), "signal": ('(["', '"])'), "actuator": ('["', '"]'),
              "env": ('[/"', '"/]'), "perception": ('[["', '"]]')}
    out = ["flowchart TD"]
    for node in graph.nodes.values():
        left, right = ('{{"', '"}}') if node.switch else shapes[node.kind]
        body = "<br/>".join(_mermaid_text(t) for t in (f"<b>{node.title}</b>", *node.lines))
        body = body.replace("&lt;b&gt;", "<b>").replace("&lt;/b&gt;", "</b>")
        out.append(f"  {node.id}{left}{body}{right}")
    arrows = {"reference": "==>", "perception": "-->", "drive": "==>", "action": "-->",
              "frames": "-->", "signals": "-.->"}
    for edge in graph.edges:
        arrow = arrows[edge.kind]
        label = f"|{_mermaid_text(edge.label)}|" if edge.label else ""
        out.append(f"  {edge.source} {arrow}{label} {edge.target}")
    out += ["  classDef unit fill:#e8f0fe,stroke:#3b6fd6",
            "  classDef signal fill:#fff4d6,stroke:#c99a1a",
            "  classDef actuator fill:#e6f6e6,stroke:#2f8f2f",
            "  classDef world fill:#eeeeee,stroke:#555555",
            "  classDef switch fill:#f1e6fa,stroke:#8e44ad"]
    for kind, cls in (("unit", "unit"), ("signal", "signal"), ("actuator", "actuator"),
                      ("env", "world"), ("perception", "signal")):
        ids = [n.id for n in graph.nodes.values() if n.kind == kind and not n.switch]
        if ids:
            out.append(f"  class {','.join(ids)} {cls}")
    switches = [n.id for n in graph.nodes.values() if n.switch]
    if switches:
        out.append(f"  class {','.join(switches)} switch")
    return "\n".join(out) + "\n"


def to_markdown(graph: Graph, source: str) -> str:
    """A Markdown page holding the Mermaid chart."""
    return (f"# PCT hierarchy: {graph.name}\n\n"
            f"Drawn by `pct draw {source}`. Thick arrows: an output sets a reference "
            "(or drives the actuator); thin arrows: signals entering input functions, "
            "with their weights; dashed: where signals come from.\n\n"
            f"```mermaid\n{to_mermaid(graph)}```\n")
