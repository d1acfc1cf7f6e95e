"""The exploration report: Markdown with pictures, a JSON summary and the suggested YAML."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pct_core.explore.analysis import Exploration, Response, Track
from pct_core.explore.pictures import grid_picture, write_png
from pct_core.explore.suggest import Suggestion, Trial, other_player, suggest
from pct_core.paths import write_output

PLAYER_BOX = (60, 230, 90)
MOVER_BOX = (255, 220, 0)
MAX_PICTURES = 8


def _hex(rgb: tuple[int, int, int]) -> str:
    return "#%02x%02x%02x" % rgb


def _track_row(track: Track) -> str:
    w, h = track.size()
    rows, cols = track.rows(), track.columns()
    colours = ", ".join(str(list(c)) for c in track.colours())
    return (f"| {track.id} | {colours} | {w} x {h} | {rows[0]}-{rows[1]} | {cols[0]}-{cols[1]} "
            f"| {len(track.parts)} |")


def _response_rows(r: Response, limit: int) -> str:
    moves = " ".join(f"{m:+g}" for m in r.per_frame[:limit])
    return (f"| {r.action} | {r.direction:+d} | {r.displacement:+g} | {r.speed:g} | {r.onset_lag} "
            f"| {r.release_lag} | `{moves}` |")


def whose(exploration: Exploration) -> list[str]:
    """Plain sentences: which object is the agent's, how sure, and the other player."""
    control, player = exploration.control, exploration.player
    lines = []
    if control is not None:
        lines.append(f"Controllability: {control.verdict()}.")
    if player is None:
        lines.append("No player: nothing responded to the presses.")
        return lines
    rows, cols = player.rows(), player.columns()
    lines.append(f"Yours: object #{player.track.id}, colours "
                 f"{[list(c) for c in player.colours()]}, "
                 f"rows {rows[0]}-{rows[1]}, columns {cols[0]}-{cols[1]}.")
    mover = other_player(exploration)
    if mover is not None:
        other = mover.track
        o_rows, o_cols = other.rows(), other.columns()
        lines.append(f"Two players: the other one is object #{other.id}, colours "
                     f"{[list(c) for c in other.colours()]}, rows {o_rows[0]}-{o_rows[1]}, "
                     f"columns {o_cols[0]}-{o_cols[1]}: it moves by itself (not yours).")
    return lines


def summary(exploration: Exploration, suggestion: Suggestion) -> dict[str, Any]:
    """The facts a test or a script needs, as plain data."""
    run, player = exploration.run, exploration.player
    data: dict[str, Any] = {
        "env_id": run.env_id, "frameskip": run.frameskip, "frames": len(run.rgb),
        "actions": list(run.action_meanings), "background": list(exploration.background),
        "colours": [{"rgb": list(c.rgb), "gray": c.gray, "gray_shared": c.gray_shared,
                     "pixels_per_frame": round(c.pixels_per_frame, 1), "frames": c.frames,
                     "rows": list(c.rows), "columns": list(c.columns)}
                    for c in exploration.colours],
        "player": None,
        "movers": [{"colours": [list(c) for c in m.track.colours()], "size": list(m.track.size()),
                    "rows": list(m.track.rows()), "columns": list(m.track.columns()),
                    "speed": m.speed, "appeared_after": m.appeared_after}
                   for m in exploration.movers],
        "suggestion": {"obs_type": suggestion.obs_type, "positive": suggestion.positive,
                       "negative": suggestion.negative, "launch": suggestion.launch,
                       "kind": suggestion.kind,
                       "trials": [{"kind": k, "score": v} for k, v in suggestion.trials]},
        "control": None, "whose": whose(exploration),
    }
    control = exploration.control
    if control is not None:
        data["control"] = {
            "colours": [list(c) for c in control.colours],
            "rows": list(control.rows) if control.rows else None,
            "columns": list(control.columns) if control.columns else None,
            "axis": control.axis, "responded": control.responded,
            "confidence": control.confidence, "margin": control.margin,
            "runner_up": [list(c) for c in control.runner_up], "doubtful": control.doubtful,
            "probes": len(control.probes), "answered": control.answered,
            "verdict": control.verdict()}
    if player is not None:
        data["player"] = {
            "colour": list(player.colour), "colours": [list(c) for c in player.colours()],
            "axis": player.axis, "rows": list(player.rows()), "columns": list(player.columns()),
            "size": list(player.track.size()), "speed": player.speed(),
            "responses": {r.action: {"direction": r.direction, "displacement": r.displacement,
                                     "speed": r.speed, "onset_lag": r.onset_lag,
                                     "release_lag": r.release_lag,
                                     "per_frame": list(r.per_frame)}
                          for r in player.responses},
        }
    return data


def _pictures(exploration: Exploration, out: Path) -> list[tuple[str, str]]:
    """Write the grid pictures; return (file name, caption) pairs."""
    run, player = exploration.run, exploration.player
    mine = set() if player is None else {t.id for t in (player.track, *player.others)}
    movers = {m.track.id for m in exploration.movers}
    chosen = [(max(0, run.noops), "after the no-ops")]
    for window in run.windows:
        chosen.append((min(len(run.rgb) - 1, window.start + window.press - 1),
                       f"last frame of pressing {window.action}"))
    written = []
    for index, caption in chosen[:MAX_PICTURES]:
        boxes = []
        for track in exploration.tracks:
            part = track.parts.get(index)
            if part is None:
                continue
            if track.id in mine:
                boxes.append((part, PLAYER_BOX, "player"))
            elif track.id in movers:
                boxes.append((part, MOVER_BOX, f"#{track.id}"))
        name = f"frame-{index:04d}.png"
        write_png(str(out / name), grid_picture(run.rgb[index], boxes=boxes))
        written.append((name, f"frame {index}, {caption}"))
    return written


def _probe_rows(exploration: Exploration) -> list[str]:
    control = exploration.control
    if control is None:
        return []
    mine = set(control.colours)
    md = ["| start | action | lag (frames) | responded (colours, rows, columns) |",
          "|---|---|---|---|"]
    for probe in control.probes:
        blobs = "; ".join(f"{'**' if set(b.colours) & mine else ''}{[list(c) for c in b.colours]}"
                          f"{'**' if set(b.colours) & mine else ''} {b.rows[0]}-{b.rows[1]}, "
                          f"{b.columns[0]}-{b.columns[1]}" for b in probe.blobs[:4])
        more = f" (+{len(probe.blobs) - 4} more)" if len(probe.blobs) > 4 else ""
        md.append(f"| {probe.start} | {probe.action} | "
                  f"{'-' if probe.lag is None else probe.lag} | {blobs or 'nothing'}{more} |")
    return md


def write_report(exploration: Exploration, out: Path, name: str,
                 trial: Trial | None = None) -> Suggestion:
    """Write ``report.md``, the pictures, ``explore.json`` and ``suggested.yaml`` into ``out``."""
    out.mkdir(parents=True, exist_ok=True)
    run, player = exploration.run, exploration.player
    suggestion = suggest(exploration, name, trial)
    write_output(out / "suggested.yaml", suggestion.yaml)
    write_output(out / "explore.json",
                 json.dumps(summary(exploration, suggestion), indent=1) + "\n")
    pictures = _pictures(exploration, out)
    md = [f"# `pct explore {run.env_id}`", "",
          f"A scripted run of {len(run.rgb)} frames (frameskip {run.frameskip}, no sticky "
          f"actions): {run.noops} NOOPs, then each action pressed for "
          f"{run.windows[0].press if run.windows else 0} frames and released for "
          f"{run.windows[0].release if run.windows else 0}. Actions: "
          f"{', '.join(run.action_meanings)}. Reward during the script: {run.rewards:g}.", "",
          "Coordinates: x = column (0 at the left), y = row (0 at the top), in frame pixels; "
          "regions in a YAML are half-open `[first, last + 1)`.", ""]
    md += ["## Which object is mine", "",
           "Each probe starts from one emulator state (cloned) and plays it twice: with no press "
           "and with one action held. What first differs between the two is what the action "
           "controls; timers, scores and anything that moves by itself are the same in both. "
           "Bold: the player's colours.", ""]
    md += [f"- {line}" for line in whose(exploration)] + [""]
    md += _probe_rows(exploration) + [""]
    md += ["## The player", ""]
    if player is None:
        md += ["No object moved with the actions. The colour table below still helps; try "
               "`--noops`/`--press` (some games need a start action first).", ""]
    else:
        rows, cols = player.rows(), player.columns()
        w, h = player.track.size()
        md += [f"**Object #{player.track.id}**, colours "
               f"{', '.join(f'{list(c)} ({_hex(c)})' for c in player.colours())}, "
               f"{w} x {h} px, rows {rows[0]}-{rows[1]}, columns {cols[0]}-{cols[1]} during the "
               f"script; it moves along **{player.axis}** at up to **{player.speed():g} px per "
               f"frame**.", "",
               "How it responds (the bottom level's dynamics): `moves` is its move in each frame "
               "since the first press (press frames, then release frames); `lag` is the frames "
               "before the first visible move; `after` the frames it kept moving after the "
               "release.", "",
               "| action | direction | total px | top px/frame | lag | after | moves |",
               "|---|---|---|---|---|---|---|"]
        limit = run.windows[0].press + 8 if run.windows else 20
        md += [_response_rows(r, limit) for r in player.responses]
        md += [""]
    md += ["## Objects that move by themselves", "",
           "Blobs of changing, non-background pixels linked from frame to frame (the ball, "
           "bombs, an opponent, a changing score).", ""]
    if exploration.movers:
        md += ["| # | colours | size (w x h) | rows | columns | frames seen | px/frame | "
               "appeared while |", "|---|---|---|---|---|---|---|---|"]
        for m in exploration.movers[:12]:
            md.append(_track_row(m.track) + f" {m.speed:g} | {m.appeared_after or '-'} |")
    else:
        md.append("None.")
    md += ["", "## Pictures", "",
           "Grid lines every 10 px (brighter every 50), numbered every 20; green: the player, "
           "yellow: objects that move by themselves.", ""]
    md += [f"![{caption}]({file})\n\n{caption}\n" for file, caption in pictures]
    md += ["## Colours", "",
           f"Background (most pixels): {list(exploration.background)}. `gray` is the level the "
           "emulator draws the colour with in grayscale frames; *shared* means another colour has "
           "the same level (use RGB frames to tell them apart).", "",
           "| rgb | hex | gray | px per frame | frames | rows | columns |",
           "|---|---|---|---|---|---|---|"]
    for c in exploration.colours:
        md.append(f"| {list(c.rgb)} | {_hex(c.rgb)} | {c.gray}{' (shared)' if c.gray_shared else ''} "
                  f"| {c.pixels_per_frame:.1f} | {c.frames} | {c.rows[0]}-{c.rows[1]} "
                  f"| {c.columns[0]}-{c.columns[1]} |")
    md += ["", "## Objects that do not move", ""]
    static = exploration.static()
    if static:
        md += ["| # | colours | size (w x h) | rows | columns | frames seen |",
               "|---|---|---|---|---|---|"]
        md += [_track_row(t) for t in static[:20]]
    else:
        md.append("None (walls and other scenery are left out: pixels that keep one colour).")
    md += ["", "## Suggested hierarchy", "",
           "Also in `suggested.yaml`: the generic `objects` perception with the player and the "
           "object it should meet (or an end of its axis to go to), and the shared four-level "
           "tree" + (f"; picked by a trial game among {len(suggestion.trials)} candidates ("
                     + ", ".join(f"{k}: {v:g}" for k, v in suggestion.trials) + ")"
                     if suggestion.trials else "") + ". Check it with `pct validate`, play it "
           "with `pct run`, and see docs/new-game.md.", "", "```yaml", suggestion.yaml.rstrip(),
           "```", ""]
    write_output(out / "report.md", "\n".join(md))
    return suggestion
