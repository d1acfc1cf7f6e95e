"""A starting hierarchy YAML for the generic ``objects`` perception, from an exploration.

Only a start: the regions come from a short scripted run, so a ball that
never went high, or a player that never reached a wall, gives regions that
are too small. The comments in the YAML say what to check.
"""

from __future__ import annotations

from dataclasses import dataclass

from pct_core.explore.analysis import Exploration, Mover

Rgb = tuple[int, int, int]


@dataclass(frozen=True)
class Suggestion:
    yaml: str
    target: Mover | None
    obs_type: str
    positive: str | None
    negative: str | None
    launch: str | None


def _near_edge(exploration: Exploration, mover: Mover) -> tuple[int, bool]:
    """The player's edge facing the mover (row or column) and whether the mover is before it."""
    player = exploration.player
    assert player is not None
    rows, cols = player.rows(), player.columns()
    t_rows, t_cols = mover.track.rows(), mover.track.columns()
    if player.axis == "x":
        before = sum(t_rows) < sum(rows)
        return (rows[0] if before else rows[1] + 1), before
    before = sum(t_cols) < sum(cols)
    return (cols[0] if before else cols[1] + 1), before


def choose_target(exploration: Exploration) -> Mover | None:
    """The mover that comes closest to the player's line (a ball, a bomb), most seen first."""
    player = exploration.player
    if player is None:
        return None
    rows, cols = player.rows(), player.columns()
    best = None
    for mover in exploration.movers:
        t_rows, t_cols = mover.track.rows(), mover.track.columns()
        if player.axis == "x":
            gap = max(rows[0] - t_rows[1], t_rows[0] - rows[1], 0)
        else:
            gap = max(cols[0] - t_cols[1], t_cols[0] - cols[1], 0)
        if gap > 30 or mover.speed == 0:
            continue
        if best is None or len(mover.track.parts) * mover.speed > len(best.track.parts) * best.speed:
            best = mover
    return best


def _clear_of_bigger(exploration: Exploration, target: Mover,
                     before: bool) -> tuple[tuple[int, int], tuple[int, int]]:
    """The target's rows and columns, shrunk to leave out bigger movers of its colours.

    (Kaboom!'s bomber has the bombs' colours: a region that includes it would always see a
    "bomb".) Only the far edge moves: the one away from the player.
    """
    player = exploration.player
    assert player is not None
    rows, cols = target.track.rows(), target.track.columns()
    tw, th = target.track.size()
    colours = set(target.track.colours())
    for mover in exploration.movers:
        w, h = mover.track.size()
        if mover is target or w * h < 2 * tw * th or not colours & set(mover.track.colours()):
            continue
        m_rows, m_cols = mover.track.rows(), mover.track.columns()
        if player.axis == "x":
            if before and m_rows[1] < player.rows()[0]:
                rows = (max(rows[0], m_rows[1] + 1), rows[1])
            elif not before and m_rows[0] > player.rows()[1]:
                rows = (rows[0], min(rows[1], m_rows[0] - 1))
        else:
            if before and m_cols[1] < player.columns()[0]:
                cols = (max(cols[0], m_cols[1] + 1), cols[1])
            elif not before and m_cols[0] > player.columns()[1]:
                cols = (cols[0], min(cols[1], m_cols[0] - 1))
    return rows, cols


def _colours(values: list[Rgb], gray: dict[Rgb, int], use_gray: bool) -> str:
    if use_gray:
        return "[" + ", ".join(str(gray[c]) for c in values) + "]"
    return "[" + ", ".join(f"[{r}, {g}, {b}]" for r, g, b in values) + "]"


def suggest(exploration: Exploration, name: str) -> Suggestion:
    """The suggested YAML text and the choices it made."""
    run, player = exploration.run, exploration.player
    height, width = run.rgb.shape[1:3]
    gray = {c.rgb: c.gray for c in exploration.colours}
    shared = {c.rgb for c in exploration.colours if c.gray_shared}
    lines = [f"# Suggested by `pct explore {run.env_id}`: a START, check every number against",
             "# the report's pictures (regions come from a short scripted run).",
             f"name: {name}",
             f"description: {run.env_id} from YAML only, with the generic objects perception.",
             "env:", f"  id: {run.env_id}"]
    if player is None:
        lines += ["# No object responded to the actions: no player found. Try a longer script",
                  "# (--noops, --press) or another seed; see the report's colour table."]
        return Suggestion("\n".join(lines) + "\n", None, "rgb", None, None, None)
    target = choose_target(exploration)
    keyed = player.colours() + (target.track.colours() if target else [])
    use_gray = not any(c in shared for c in keyed)
    obs_type = "grayscale" if use_gray else "rgb"
    lines.append(f"  kwargs: {{frameskip: {run.frameskip}, repeat_action_probability: 0.0, "
                 f"obs_type: {obs_type}}}")
    if not use_gray:
        lines.append("  # rgb: some of the keyed colours share a gray level with another colour")
    axis = player.axis
    rows, cols = player.rows(), player.columns()
    across = (max(0, rows[0] - 2), min(height, rows[1] + 3)) if axis == "x" else \
        (max(0, cols[0] - 2), min(width, cols[1] + 3))
    along = (0, width) if axis == "x" else (0, height)
    player_rows, player_cols = (across, along) if axis == "x" else (along, across)
    lines += ["perception:", "  plugin: objects", "  params:", "    player: player",
              f"    axis: {axis}"]
    if target is not None:
        lines.append("    target: target")
    lines += ["    objects:",
              f"      player: {{colours: {_colours(player.colours(), gray, use_gray)}, "
              f"rows: [{player_rows[0]}, {player_rows[1]}], columns: [{player_cols[0]}, "
              f"{player_cols[1]}]}}"]
    launch = None
    if target is not None:
        edge, before = _near_edge(exploration, target)
        # across the axis: from the farthest the target was seen to the player's edge; along
        # it: the field (where the background colour is)
        field = next(c for c in exploration.colours if c.rgb == exploration.background)
        t_rows, t_cols = _clear_of_bigger(exploration, target, before)
        if axis == "x":
            r = (t_rows[0], edge) if before else (edge, t_rows[1] + 1)
            c = (field.columns[0], field.columns[1] + 1)
        else:
            c = (t_cols[0], edge) if before else (edge, t_cols[1] + 1)
            r = (field.rows[0], field.rows[1] + 1)
        band = target.track.size()[1 if axis == "x" else 0]
        lines.append(f"      target: {{colours: {_colours(target.track.colours(), gray, use_gray)}, "
                     f"rows: [{r[0]}, {r[1]}], columns: [{c[0]}, {c[1]}], pick: nearest, "
                     f"band: {max(1, band)}}}")
        lines.append("      # widen the target's region to the whole field it can be in: the")
        lines.append("      # scripted run saw only part of its path")
        launch = target.appeared_after
    speed = max(player.speed(), 1.0)
    positive, negative = player.action_for(+1), player.action_for(-1)
    perceived = "distance" if target is not None else "player_pos"
    lines += ["units:", "  distance:",
              "    description: player minus where the target will cross its line (px); kept at 0"
              if target is not None else
              "    description: the player's position (px); set a reference",
              f"    perception: {perceived}",
              "    reference: 0" if target is not None else f"    reference: {along[1] // 2}",
              f"    gain: {round(1.0 / speed, 4)}   # 1 / the player's top speed "
              f"({speed:g} px per frame)",
              "    output: {function: limit, limit: [-2.0, 2.0]}   # above the press rate's "
              "+-1: full speed holds",
              "  press:",
              "    description: signed button-press rate, set by the distance unit",
              "    perception: press_rate",
              "    reference: {unit: distance}",
              "    gain: 1.0",
              "actuator:",
              f"  positive: {positive or 'RIGHT'}   # moves the player towards +{axis}",
              f"  negative: {negative or 'LEFT'}   # towards -{axis}",
              "  dead_band: 0.05",
              "  press_rate_slow: 3"]
    if launch is not None:
        lines.append(f"  launch: {{action: {launch}, when: target_absent, every: 2}}   # the "
                     f"target appeared after {launch}")
    lines += ["run:", "  episodes: 1", "  seed: 0"]
    return Suggestion("\n".join(lines) + "\n", target, obs_type, positive, negative, launch)
