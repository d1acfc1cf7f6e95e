"""Starting hierarchy YAMLs for the generic ``objects`` perception, from an exploration.

Only a start: the regions come from a short scripted run, so a ball that
never went high, or a player that never reached a wall, gives regions that
are too small. The comments in the YAML say what to check.

Every text written here passes ``pct validate``: regions are clamped to the
frame and to non-empty ranges, the required keys are always there, and each
is the project's shared four-level tree (units ``distance``, ``direction``,
``position``, ``press``, as in ``hierarchies/kaboom-objects.yaml``), with at most
units beside it that read none of its units (a second axis, FIRE). There are
several **candidates** - the player meets the target (also with a FIRE launch
while it is unseen); the player goes to either end of its axis; each with the
axis' plain or FIRE actions; for a player on both axes, the target met on both
or beside it - and :func:`suggest` keeps the one a trial game scores best with
(:func:`trial_scores`, :func:`best_of`; the first, without a trial). With no
player found, one placeholder hierarchy says so.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Protocol

import numpy as np

from pct_core.control.actuator import combined_name
from pct_core.explore.analysis import Exploration, Mover, Track, changing_mask, on_axis
from pct_core.explore.control import axes
from pct_core.explore.trial import Played
from pct_perception.colour import pack_rgb

Rgb = tuple[int, int, int]
Span = tuple[int, int]

OWN_SHARE = 0.9
"""A player colour is its own in a region when this share of its pixels there is on the player."""


@dataclass(frozen=True)
class Candidate:
    """One suggested hierarchy and what it does."""

    kind: str
    """``target`` (meet the target), ``to-low`` / ``to-high`` (go to that end of the axis),
    ``+fire`` after either (the axis' actions with FIRE), or ``no-player``."""
    yaml: str
    positive: str | None
    negative: str | None
    launch: str | None
    target: Mover | None


@dataclass(frozen=True)
class Suggestion:
    yaml: str
    target: Mover | None
    obs_type: str
    positive: str | None
    negative: str | None
    launch: str | None
    kind: str = "target"
    trials: tuple[tuple[str, float], ...] = ()
    """``(candidate kind, trial score)`` for every candidate tried (empty: no trial)."""


def clamp(low: int, high: int, limit: int) -> Span:
    """``[low, high)`` inside ``[0, limit)`` and at least one px wide."""
    low = min(max(0, int(low)), limit - 1)
    return low, min(max(low + 1, int(high)), limit)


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


TRAVEL = 16
"""A target travels: its rows or its columns span at least this many px (a score digit's
segments jump about within a few px and are no target)."""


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
        travel = max(t_rows[1] - t_rows[0], t_cols[1] - t_cols[0]) + 1
        if gap > 30 or mover.speed == 0 or travel < TRAVEL:
            continue
        if best is None or len(mover.track.parts) * mover.speed > len(best.track.parts) * best.speed:
            best = mover
    return best


def other_player(exploration: Exploration) -> Mover | None:
    """A mover about the player's size but of other colours that moves along the player's
    axis too: the other player of a two-player game (an opponent), which moves by itself."""
    player = exploration.player
    if player is None:
        return None
    w, h = player.track.size()
    mine = set(exploration.control.colours) if exploration.control and \
        exploration.control.found else set(player.colours())
    for mover in exploration.movers:
        mw, mh = mover.track.size()
        lo, hi = mover.track.columns() if player.axis == "x" else mover.track.rows()
        along = mw if player.axis == "x" else mh
        if (not set(mover.track.colours()[:1]) & mine and len(mover.track.parts) >= 10
                and 0.5 <= (mw * mh) / max(1, w * h) <= 2.0 and hi - lo + 1 > along + 4):
            return mover
    return None


def targets(exploration: Exploration) -> list[Mover]:
    """The targets to try: the one nearest the player's line, and the other player."""
    found = [m for m in (choose_target(exploration), other_player(exploration)) if m is not None]
    return list({id(m): m for m in found}.values())


def _clear_of_bigger(exploration: Exploration, target: Mover,
                     before: bool) -> tuple[Span, Span]:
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


def own_colours(exploration: Exploration, rows: Span, cols: Span) -> list[Rgb]:
    """The player's colours whose pixels in ``rows`` x ``cols`` lie on the player (>= 90%).

    (Freeway's chicken crosses grey lane marks: grey is one of its track's colours, but
    most grey pixels in its column are not the chicken.)
    """
    player = exploration.player
    assert player is not None
    run = exploration.run
    tracks = (player.track, *player.others)
    frames = sorted({f for t in tracks for f in t.parts})[::3]
    colours = player.colours()
    inside = dict.fromkeys(colours, 0)
    total = dict.fromkeys(colours, 0)
    wanted = np.array([(r << 16) | (g << 8) | b for r, g, b in colours], dtype=np.uint32)
    for f in frames:
        packed = pack_rgb(run.rgb[f])
        on = np.zeros(packed.shape, bool)
        for t in tracks:
            part = t.parts.get(f)
            if part is not None:
                on[max(0, part.y - 1):part.y + part.h + 1,
                   max(0, part.x - 1):part.x + part.w + 1] = True
        region = np.zeros(packed.shape, bool)
        region[rows[0]:rows[1], cols[0]:cols[1]] = True
        for colour, value in zip(colours, wanted):
            hit = (packed == value) & region
            total[colour] += int(hit.sum())
            inside[colour] += int((hit & on).sum())
    own = [c for c in colours if total[c] and inside[c] >= OWN_SHARE * total[c]]
    return own


def free_run(exploration: Exploration, colours: list[Rgb], rows: Span, cols: Span, axis: str,
             keep: Span, *tracks: Track) -> Span:
    """The lines along ``axis`` (columns for x, rows for y) of the region ``rows`` x ``cols``
    free of scenery of ``colours``: the longest run of them holding the middle of ``keep``.

    (Pong's white walls would always be "the ball" in a region of the ball's colour; a
    score of the player's colour, "the player".)
    """
    run = exploration.run
    r, g, b = exploration.background
    still = ~changing_mask(run, (r << 16) | (g << 8) | b)
    wanted = np.array([(cr << 16) | (cg << 8) | cb for cr, cg, cb in colours], dtype=np.uint32)
    static = still & np.isin(pack_rgb(run.rgb[-1]), wanted)
    last = len(run.rgb) - 1
    for track in tracks:  # the object itself, if it stood still (a boxer between rounds)
        part = track.parts.get(last)
        if part is not None:
            static[max(0, part.y - 1):part.y + part.h + 1,
                   max(0, part.x - 1):part.x + part.w + 1] = False
    window = static[rows[0]:rows[1], cols[0]:cols[1]]
    blocked = window.any(axis=0) if axis == "x" else window.any(axis=1)
    low = cols[0] if axis == "x" else rows[0]
    middle = min(max((keep[0] + keep[1]) // 2 - low, 0), len(blocked) - 1)
    if not blocked.any():
        return low, low + len(blocked)
    if blocked[middle]:  # scenery where the object was seen: keep the region as it is
        return low, low + len(blocked)
    start, end = middle, middle + 1
    while start > 0 and not blocked[start - 1]:
        start -= 1
    while end < len(blocked) and not blocked[end]:
        end += 1
    return low + start, low + end


def _colours(values: list[Rgb], gray: dict[Rgb, int], use_gray: bool) -> str:
    if use_gray:
        return "[" + ", ".join(str(v) for v in dict.fromkeys(gray[c] for c in values)) + "]"
    return "[" + ", ".join(f"[{r}, {g}, {b}]" for r, g, b in values) + "]"


def _tree(perceived: str, reference: int, speed: float, shift: str | None = None) -> list[str]:
    """The shared four-level tree on ``perceived`` (``distance`` or ``player_pos``); with
    ``shift`` (a unit above it) that unit's output is added to the reference of ``distance``
    and ``position`` (kept at it instead of 0)."""
    offset = f", offset: {reference}" if reference else ""
    top = f"{{unit: {shift}}}" if shift else str(reference)
    position = (f"{{units: {{direction: 1.0, {shift}: 1.0}}}}" if shift else
                f"{{unit: direction{offset}}}")
    return ["units:", "  distance:",
            "    description: player minus where the target will cross its line (px); kept at 0"
            if perceived == "distance" else
            f"    description: the player's position (px), brought to {reference}",
            f"    perception: {perceived}",
            f"    reference: {top}",
            "    gain: 0.5",
            "    output: {function: proportional, limit: [-12.0, 12.0]}",
            "  direction:",
            "    description: the player's velocity along its axis (px per step)",
            "    perception: player_v",
            "    reference: {unit: distance}",
            "    gain: 2.0",
            "    output: {function: proportional, limit: [-24.0, 24.0]}",
            "  position:",
            "    description: the player's position error, with its velocity (px)",
            f"    perception: {perceived}",
            f"    reference: {position}",
            "    gain: 0.16",
            "    output: {function: proportional, limit: [-2, 2]}",
            "  press:",
            "    description: signed button-press rate (-1 full negative .. +1 full positive)",
            "    perception: press_rate",
            "    reference: {unit: position}",
            "    gain: 1.0",
            "    output: {function: proportional}",
            f"# the player's top speed in the scripted run: {speed:g} px per frame"]


def _actuator(positive: str, negative: str, launch: str | None, axis: str,
              seen: bool = True) -> list[str]:
    lines = ["actuator:", "  input: press",
             f"  positive: {positive}   # moves the player towards +{axis}",
             f"  negative: {negative}   # towards -{axis}",
             "  dead_band: 0.5", "  press_rate_slow: 1"]
    if launch is not None:
        lines.append(f"  launch: {{action: {launch}, when: target_absent, every: 2}}   # "
                     + (f"the target appeared after {launch}" if seen else
                        "a try: the scripted run saw no launch"))
    return lines


def _plain(action: str, meanings: tuple[str, ...]) -> str:
    """The move without FIRE (``DOWN`` for ``DOWNFIRE``) if the game has it."""
    plain = action.replace("FIRE", "")
    return plain if plain and plain in meanings else action


def _with_fire(action: str, meanings: tuple[str, ...]) -> str | None:
    fired = action + "FIRE" if action != "FIRE" else None
    return fired if fired in meanings else None


def _header(exploration: Exploration, name: str, obs_type: str) -> list[str]:
    run = exploration.run
    lines = [f"# Suggested by `pct explore {run.env_id}`: a START, check every number against",
             "# the report's pictures (regions come from a short scripted run).",
             f"name: {name}",
             f"description: {run.env_id} from YAML only, with the generic objects perception.",
             "env:", f"  id: {run.env_id}",
             f"  kwargs: {{frameskip: {run.frameskip}, repeat_action_probability: 0.0, "
             f"obs_type: {obs_type}}}"]
    if obs_type == "rgb":
        lines.append("  # rgb: some of the keyed colours share a gray level with another colour")
    control = exploration.control
    if control is not None:
        lines.append(f"# the player by controllability: {control.verdict()}")
    return lines


def _no_player(exploration: Exploration, name: str) -> Candidate:
    """A placeholder that validates and plays: everything not of the background colour."""
    run = exploration.run
    height, width = run.rgb.shape[1:3]
    gray = {c.rgb: c.gray for c in exploration.colours}
    meanings = run.action_meanings
    positive = next((a for a in ("RIGHT", "UP", "FIRE") if a in meanings), meanings[-1])
    negative = next((a for a in ("LEFT", "DOWN") if a in meanings), meanings[0])
    lines = _header(exploration, name, "grayscale")
    lines += ["# NO PLAYER FOUND: no object responded to the actions (probes and scripted run).",
              "# A placeholder: 'player' is every pixel not of the background colour, kept near",
              "# the middle. Try `pct explore` with more --noops (some games need a start",
              "# action first) and see the report's colour table.",
              "perception:", "  plugin: objects", "  params:", "    player: player",
              "    axis: x", "    objects:",
              f"      player: {{not_colours: {_colours([exploration.background], gray, True)}, "
              f"rows: [0, {height}], columns: [0, {width}]}}"]
    lines += _tree("player_pos", width // 2, 1.0)
    lines += _actuator(positive, negative, None, "x")
    lines += ["run:", "  episodes: 1", "  seed: 0"]
    return Candidate("no-player", "\n".join(lines) + "\n", positive, negative, None, None)


def candidates(exploration: Exploration, name: str) -> list[Candidate]:
    """Every suggested hierarchy, the one meeting the target (if any) first; for a player
    that moves along both axes, those along the other axis next."""
    player = exploration.player
    if player is None:
        return [_no_player(exploration, name)]
    found = []
    both = axes(exploration.control, player.axis)
    seen = {axis: exploration if axis == player.axis else replace(exploration, player=on_axis(
        exploration.run, exploration.tracks, player.track, axis,
        set(exploration.control.colours) if exploration.control else set(player.colours())))
        for axis in both}
    across = None
    if len(both) == 2:  # the other axis's moves, one the other's opposite (RIGHT and LEFT)
        positive, negative = moves(seen[both[1]])
        across = (both[1], positive, _opposite(positive, exploration.run.action_meanings,
                                               (negative,)))
    for axis in both:
        main = axis == player.axis
        found += [replace(c, kind=c.kind + ("" if main else f"@{axis}"))
                  for c in _candidates_along(seen[axis], name, across if main else None)]
    return found


def moves(exploration: Exploration) -> tuple[str, str]:
    """The plain actions (no FIRE) that move the player towards + and - along its axis."""
    player = exploration.player
    assert player is not None
    meanings = exploration.run.action_meanings
    positive = player.action_for(+1) or _probe_action(exploration, +1)
    negative = player.action_for(-1) or _probe_action(exploration, -1)
    positive = positive or _opposite(negative, meanings, ("RIGHT", "DOWN"))
    negative = negative or _opposite(positive, meanings, ("LEFT", "UP"))
    if positive == negative:
        negative = _opposite(positive, meanings, ("LEFT", "UP"))
    # an action named for the other axis (UP for +x: the player drifted while it was held)
    # gives way to the opposite of the one named for this axis
    named = {"x": {"LEFT", "RIGHT"}, "y": {"UP", "DOWN"}}[player.axis]
    if not named & set(_parts(positive)) and named & set(_parts(negative)):
        positive = _opposite(negative, meanings, (positive,))
    elif not named & set(_parts(negative)) and named & set(_parts(positive)):
        negative = _opposite(positive, meanings, (negative,))
    return _plain(positive, meanings), _plain(negative, meanings)


def _combines(meanings: tuple[str, ...], along: tuple[str, str], across: tuple[str, str],
              fire: bool) -> bool:
    """Whether every action the two axes (and FIRE) can ask for together is one of the game's:
    each axis's moves are single directions (``UP``, ``LEFT``) on different axes."""
    names = {"UP", "DOWN", "LEFT", "RIGHT"}
    if not set(along + across) <= names or len(set(along + across)) != 4:
        return False
    parts = [frozenset(), *({a} for a in along)]
    others = [frozenset(), *({a} for a in across)]
    for a in parts:
        for b in others:
            for f in ((frozenset(), frozenset({"FIRE"})) if fire else (frozenset(),)):
                if combined_name(frozenset(a | b | f)) not in meanings:
                    return False
    return True


def _across_units(axis: str, fire: bool, along: str,
                  spacing: tuple[int, int] | None = None) -> list[str]:
    """The other axis's units, the shared tree's four levels again (``across_``): the player
    minus the target along ``axis`` kept at 0, or with ``spacing`` (a gap across, an offset
    ``along``) at the gap on the side the player is (``side_`` units, each the gap or offset
    times the sign of player minus target); and a constant ``fire`` unit to press FIRE."""
    gap = f"{{signals: {{player_{axis}: 1.0, target_{axis}: -1.0}}}}"
    lines = ["units:"]
    if spacing is not None:
        for name, size in ((axis, spacing[0]), (along, spacing[1])):
            lines += [f"  side_{name}:",
                      f"    description: {size} px times the side the player is of the target "
                      f"along {name} (+1 after it, -1 before)",
                      f"    perception: {{signals: {{player_{name}: -1.0, target_{name}: 1.0}}, "
                      "transform: sign}",
                      "    reference: 0", f"    gain: {size}",
                      "    output: {function: proportional}"]
    lines += ["  across_distance:",
              f"    description: player minus target along {axis} (px); kept at "
              + ("0" if spacing is None else f"side_{axis}"),
              f"    perception: {gap}",
              "    reference: " + ("0" if spacing is None else f"{{unit: side_{axis}}}"),
              "    gain: 0.5",
              "    output: {function: proportional, limit: [-12.0, 12.0]}",
              "  across_direction:",
              f"    description: the player's velocity along {axis} (px per step)",
              f"    perception: player_v{axis}",
              "    reference: {unit: across_distance}",
              "    gain: 2.0",
              "    output: {function: proportional, limit: [-24.0, 24.0]}",
              "  across_position:",
              f"    description: the player's position error along {axis}, with its velocity",
              f"    perception: {gap}",
              "    reference: " + ("{unit: across_direction}" if spacing is None else
                                   f"{{units: {{across_direction: 1.0, side_{axis}: 1.0}}}}"),
              "    gain: 0.16",
              "    output: {function: proportional, limit: [-2, 2]}",
              "  across_press:",
              f"    description: signed press rate along {axis}",
              f"    perception: press_rate_{axis}",
              "    reference: {unit: across_position}",
              "    gain: 1.0",
              "    output: {function: proportional}"]
    if fire:
        lines += ["  fire:", "    description: always wants FIRE (pressed every other step)",
                  "    perception: 0", "    reference: 1", "    gain: 1.0",
                  "    output: {function: proportional}"]
    return lines


def _axes_actuator(axis: str, along: tuple[str, str], across: tuple[str, str, str],
                   fire: bool) -> list[str]:
    """A several-axis actuator: ``press`` along ``axis`` (first: its press rate is
    ``press_rate``), ``across_press`` along the other, and FIRE."""
    lines = ["actuator:", "  axes:",
             f"    {axis}: {{input: press, positive: {along[0]}, negative: {along[1]}, "
             f"dead_band: 0.5, press_rate_slow: 1}}",
             f"    {across[0]}: {{input: across_press, positive: {across[1]}, negative: "
             f"{across[2]}, dead_band: 0.5, press_rate_slow: 1}}"]
    if fire:
        lines.append("    fire: {input: fire, positive: FIRE, press_limit: 2}")
    return lines


def _candidates_along(exploration: Exploration, name: str,
                      other: tuple[str, str, str] | None = None) -> list[Candidate]:
    """The candidates along the player's axis (``exploration.player.axis``); with
    ``other`` (the other axis and its positive and negative actions) each target is met on both axes
    too."""
    run, player = exploration.run, exploration.player
    assert player is not None
    height, width = run.rgb.shape[1:3]
    gray = {c.rgb: c.gray for c in exploration.colours}
    shared = {c.rgb for c in exploration.colours if c.gray_shared}
    axis = player.axis
    rows, cols = player.rows(), player.columns()
    limit_across, limit_along = (height, width) if axis == "x" else (width, height)
    span = rows if axis == "x" else cols
    across = clamp(span[0] - 2, span[1] + 3, limit_across)
    along = (0, limit_along)
    region = (across, along) if axis == "x" else (along, across)
    keyed = own_colours(exploration, *region) or player.colours()[:1]
    whole = own_colours(exploration, (0, height), (0, width))
    note = None
    if whole and set(keyed) <= set(whole):
        # nothing else of its colours anywhere: look for it in the whole frame (a player
        # that changes ends of the court, or moves along both axes, stays found)
        across, note = (0, limit_across), ("# the player's colours are its own in the whole "
                                           "frame: searched everywhere (it may change ends)")
    region = (across, along) if axis == "x" else (along, across)
    along = free_run(exploration, keyed, *region, axis, cols if axis == "x" else rows,
                     player.track, *player.others)
    region = (across, along) if axis == "x" else (along, across)
    ball, opponent = choose_target(exploration), other_player(exploration)
    chosen = [("target", ball)] if ball is not None else []
    if opponent is not None and opponent is not ball:
        chosen.append(("opponent", opponent))
    t_colours = {id(m): [c for c in m.track.colours() if c not in keyed] or m.track.colours()
                 for _, m in chosen}
    use_gray = not any(c in shared for c in keyed + [c for cs in t_colours.values() for c in cs])
    obs_type = "grayscale" if use_gray else "rgb"
    objects = [f"      player: {{colours: {_colours(keyed, gray, use_gray)}, "
               f"rows: [{region[0][0]}, {region[0][1]}], columns: [{region[1][0]}, "
               f"{region[1][1]}]}}"]
    if note:
        objects.insert(0, "      " + note)
    speed = max(player.speed(), 1.0)
    meanings = run.action_meanings
    positive, negative = moves(exploration)
    perception = ["perception:", "  plugin: objects", "  params:", "    player: player",
                  f"    axis: {axis}"]
    fire = (_with_fire(positive, meanings), _with_fire(negative, meanings))
    presses = [("", positive, negative)]
    if all(fire):
        presses.append(("+fire", fire[0], fire[1]))
    found: list[Candidate] = []
    field = next(c for c in exploration.colours if c.rgb == exploration.background)
    for kind, target in chosen:
        colours = t_colours[id(target)]
        if kind == "opponent":  # it roams: the whole field (without the player's colours)
            r = clamp(field.rows[0], field.rows[1] + 1, height)
            c = clamp(field.columns[0], field.columns[1] + 1, width)
            t_rows, t_cols = target.track.rows(), target.track.columns()
        else:
            edge, before = _near_edge(exploration, target)
            t_rows, t_cols = _clear_of_bigger(exploration, target, before)
            if axis == "x":
                r = (t_rows[0], edge) if before else (edge, t_rows[1] + 1)
                c = (field.columns[0], field.columns[1] + 1)
            else:
                c = (t_cols[0], edge) if before else (edge, t_cols[1] + 1)
                r = (field.rows[0], field.rows[1] + 1)
            r, c = clamp(*r, height), clamp(*c, width)
        if axis == "x":
            c = free_run(exploration, colours, r, c, axis, t_cols, target.track)
        else:
            r = free_run(exploration, colours, r, c, axis, t_rows, target.track)
        if axis == "x" and c[1] - c[0] < 2:
            c = (0, width)
        if axis == "y" and r[1] - r[0] < 2:
            r = (0, height)
        band = target.track.size()[1 if axis == "x" else 0]
        mine, its = (region[0], r) if axis == "x" else (region[1], c)
        # "nearest" the player's line needs the region on one side of the player's; a region
        # around it (a roaming opponent, a player searched everywhere) keeps every pixel
        pick = (f", pick: nearest, band: {max(1, band)}"
                if sum(mine) != sum(its) else "")
        target_line = (f"      target: {{colours: {_colours(colours, gray, use_gray)}, "
                       f"rows: [{r[0]}, {r[1]}], columns: [{c[0]}, {c[1]}]{pick}}}")
        launch = target.appeared_after if kind == "target" else None
        variants = [(suffix, pos, neg, launch) for suffix, pos, neg in presses]
        if kind == "target" and launch is None and "FIRE" in meanings:
            # no launch seen in the scripted run: FIRE while the target is not seen may still
            # start the play (a tennis serve: the ball is held outside the target's region)
            variants.append(("+launch", positive, negative, "FIRE"))
        for suffix, pos, neg, launch in variants:
            lines = _header(exploration, name, obs_type) + perception + [
                "    target: target", "    objects:", *objects, target_line,
                "      # widen the target's region to the whole field it can be in: the",
                "      # scripted run saw only part of its path"]
            lines += _tree("distance", 0, speed)
            lines += _actuator(pos, neg, launch, axis, suffix != "+launch")
            lines += ["run:", "  episodes: 1", "  seed: 0"]
            found.append(Candidate(kind + suffix, "\n".join(lines) + "\n", pos, neg, launch,
                                   target))
        if other is None:
            continue
        pw, ph = player.track.size()
        tw, th = target.track.size()
        # beside: a gap of the two sizes' mean + 3 px across, a quarter of the player's size
        # along (a boxer's fist meets the other's head, not its fist), on the side it is
        beside = ((pw + tw) // 2 + 3, ph // 4) if other[0] == "x" else ((ph + th) // 2 + 3,
                                                                        pw // 4)
        for way, spacing in (("both", None), ("beside", beside)):
            for fire_too in (False, True):
                if not _combines(meanings, (positive, negative), other[1:], fire_too):
                    continue
                lines = _header(exploration, name, obs_type) + perception + [
                    "    target: target", "    objects:", *objects, target_line,
                    f"# both axes: the shared tree meets the {kind} along {axis}, the across_ "
                    f"units along {other[0]}" + ("" if spacing is None else
                                                 f", {spacing[1]} px and {spacing[0]} px off "
                                                 "it on the side the player is")
                    + (", FIRE pressed every other step" if fire_too else "")]
                lines += _across_units(other[0], fire_too, axis, spacing)
                lines += _tree("distance", 0, speed, f"side_{axis}" if spacing else None)[1:]
                lines += _axes_actuator(axis, (positive, negative), other, fire_too)
                lines += ["run:", "  episodes: 1", "  seed: 0"]
                found.append(Candidate(f"{kind}+{way}" + ("+fire" if fire_too else ""),
                                       "\n".join(lines) + "\n", positive, negative, None,
                                       target))
    for end, goal in (("to-low", along[0] + 4), ("to-high", along[1] - 5)):
        for suffix, pos, neg in presses:
            lines = _header(exploration, name, obs_type)
            lines += [f"# no target: the player is brought to {goal} along {axis} (the "
                      f"{'low' if end == 'to-low' else 'high'} end)"]
            lines += perception + ["    objects:", *objects]
            lines += _tree("player_pos", goal, speed)
            lines += _actuator(pos, neg, None, axis)
            lines += ["run:", "  episodes: 1", "  seed: 0"]
            found.append(Candidate(end + suffix, "\n".join(lines) + "\n", pos, neg, None, None))
    return found


OPPOSITE = {"UP": "DOWN", "DOWN": "UP", "LEFT": "RIGHT", "RIGHT": "LEFT"}


def _opposite(action: str | None, meanings: tuple[str, ...], fallback: tuple[str, ...]) -> str:
    """The action of the other direction (UP for DOWN, ...), else one of ``fallback`` the game
    has, else its last action: always one of the game's actions."""
    if action is not None:
        other = "".join(OPPOSITE.get(part, part) for part in _parts(action))
        if other in meanings and other != action:
            return other
    return next((a for a in fallback if a in meanings and a != action), meanings[-1])


def _parts(action: str) -> list[str]:
    """``UPLEFTFIRE`` -> ``["UP", "LEFT", "FIRE"]``."""
    parts, rest = [], action
    while rest:
        word = next((w for w in ("UP", "DOWN", "LEFT", "RIGHT", "FIRE") if rest.startswith(w)),
                    rest)
        parts.append(word)
        rest = rest[len(word):]
    return parts


def _probe_action(exploration: Exploration, direction: int) -> str | None:
    """The action the probes saw move the player most in ``direction`` along its axis."""
    control, player = exploration.control, exploration.player
    if control is None or player is None:
        return None
    mine = set(control.colours)
    best: tuple[float, str] | None = None
    index = 0 if player.axis == "x" else 1
    for probe in control.probes:
        for blob in probe.blobs:
            # the colour that moved most (Freeway's chicken, not the lane marks it crosses)
            moved = [shift[index] for colour, shift in zip(blob.colours, blob.shifts)
                     if colour in mine]
            if not moved:
                continue
            move = max(moved, key=abs) * direction
            if move > 0 and (best is None or (move, -len(probe.action))
                             > (best[0], -len(best[1]))):
                best = (move, probe.action)
    return best[1] if best else None


class Trial(Protocol):
    """Plays a YAML text for at most ``frames`` emulator frames (its first call: ``self.frames``)
    and says the score and whether the game ended (:class:`pct_core.explore.trial.Played`)."""

    frames: int

    def __call__(self, yaml_text: str, frames: int) -> Played: ...


LONGER = 4
"""When some trial games ended and others did not, the unfinished ones play on to this many
times the trial's frames: a score that is still running is not compared with a final one."""


def trial_scores(found: list[Candidate], trial: Trial) -> list[Played]:
    """Every candidate's trial game, their scores made comparable.

    Each plays to game over or ``trial.frames``. A game that ended has its final score; one
    that did not may still gain (a ball kept in play) or lose (a clock still running, as
    Skiing's): so if some ended and some did not, the unfinished ones play on to ``LONGER``
    times as long, and their score there is compared with the final ones. (A candidate that
    never ends a game that others finish pays for the time it keeps running.)
    """
    played = [trial(c.yaml, trial.frames) for c in found]
    if any(p.ended for p in played) and not all(p.ended for p in played):
        played = [p if p.ended else trial(c.yaml, trial.frames * LONGER)
                  for c, p in zip(found, played)]
    return played


def best_of(played: list[Played]) -> int:
    """The index of the best trial: a stalled one (a still screen: the game waits for a
    button the candidate never presses) below every other, then the highest score, then the
    first."""
    keys = [(not p.stalled, p.score) for p in played]
    return keys.index(max(keys))


def suggest(exploration: Exploration, name: str, trial: Trial | None = None) -> Suggestion:
    """The suggested YAML: the candidate ``trial`` scores best (the first on a tie or without)."""
    found = candidates(exploration, name)
    scores: list[tuple[str, float]] = []
    best = found[0]
    if trial is not None and len(found) > 1:
        played = trial_scores(found, trial)
        scores = [(c.kind, p.score) for c, p in zip(found, played)]
        best = found[best_of(played)]
    text = best.yaml
    if scores:
        tried = ", ".join(f"{k} {s:g}" for k, s in scores)
        text = text.replace("name: ", f"# chosen by a trial game (scores: {tried})\nname: ", 1)
    obs_type = "rgb" if "obs_type: rgb" in text else "grayscale"
    return Suggestion(text, best.target, obs_type, best.positive, best.negative, best.launch,
                      best.kind, tuple(scores))
