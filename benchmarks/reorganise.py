"""Does online reorganisation (`pct reorganise`, issue 28) recover a detuned hierarchy?

Starts from a shipped hierarchy with the gains of the four-level tree (distance, direction,
position, press) set by ``--start`` and a ``reorganisation:`` section (``REORGANISATION``
below) added, written to ``WORK/<game>-<start>.yaml``. The starts (``STARTS``):

- ``factor`` (the default): every gain of the tree times ``--factor`` (0.3 by default), written
  to ``WORK/<game>-detuned.yaml``;
- ``explore``: every gain of the tree replaced by the one `pct explore ENV_ID` writes for that
  unit in its ``suggested.yaml``, the gains a new user starts from (issue 28's second target).
  The file is ``--explore PATH``, else the stored ``benchmarks/results/explore/*/suggested.yaml``
  of the spec's environment id, else the script runs ``pct explore ENV_ID --trial-frames 0``
  (no trial game: the gains are the same in every candidate) into ``WORK/explore-<game>``.
  Written to ``WORK/<game>-explore.yaml``.
- ``inputs``: the hand-tuned gains, but the perception of each unit named in ``--inputs`` (a
  YAML mapping, e.g. ``'{position: {ball_x: 1.0, paddle_x: 0.0}}'``) replaced by the weighted
  signals given: the candidate inputs, a weight of 0 one the unit does not perceive yet. Those
  units reorganise their perception's weights (from -2 to 2) instead of gains: can a unit find
  which of its inputs co-varies with what it controls (issue 28's input functions)? Written to
  ``WORK/<game>-inputs.yaml``.

``--add-units`` adds units to any of them (e.g. one of gain 0, which measures and does not act,
whose error ``--error-of`` then counts).

Then, every step a `pct` command run as a subprocess (each printed, so every number can be
re-made by hand):

1. the hand-tuned spec and the start on the evaluation seeds 0..E-1 (`pct eval`);
2. `pct reorganise` on the start spec for N episodes on the training seeds 1000..1000+N-1
   (disjoint from the evaluation seeds), no score signal entering it;
3. the learnt spec (``learnt.yaml``: where the walk stands after the last episode, the
   best's values if ``revert`` rejects that episode) and the walk's best point (``best.yaml``:
   the episode of lowest intrinsic error) on the evaluation seeds, as written (their values
   fixed); ``--score best`` or ``--score learnt`` scores one of them only, and a best.yaml with
   the learnt values reuses learnt's score;
4. the detuned and the learnt spec on the evaluation seeds reorganising *while they play*
   (`pct eval --agent reorganising`: every episode from the spec's values, nothing carried
   over between episodes).

Every episode is capped at ``--max-frames`` emulator frames (20,000 by default: about 5.5
minutes of play at frameskip 1) to keep the run affordable; the hand-tuned score is measured
at the same cap beside it. Prints the numbers and writes them to
``benchmarks/results/reorganise-<game>-<protocol>.json``. Running it again resumes the
reorganisation and reuses finished evaluations (`pct eval` resumes too).

Usage::

    nice -n 10 .venv/bin/python benchmarks/reorganise.py [--game breakout] [--protocol paper] \\
        [--episodes 50] [--eval-episodes 30] [--max-frames 20000] [--factor 0.3] \\
        [--start explore [--explore DIR/suggested.yaml]]
"""

from __future__ import annotations

import argparse
import csv
import fcntl
import hashlib
import json
import re
import shlex
import subprocess
import sys
import time
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
PCT = str(Path(sys.executable).with_name("pct"))
TREE = ("distance", "direction", "position", "press")
REORGANISATION = """
# added by benchmarks/reorganise.py: the reorganising units and what of them changes
reorganisation:
  units: [{units}]
  together: {together}{error_of}
  parameters:
    {parameters}
  measure: {measure}
  error_scale: {error_scale}
  reference: {reference}
  leak: {leak}
  every: {every}
  rate: {rate}
  seed: {walk_seed}{gate}
"""
TRAINING_SEED = 1000
GAINS = "gain: {low: 0.005, high: 20.0}"
"""The section's parameters for the starts that change gains: |gain| from 0.005 to 20."""
WEIGHTS = "weights: {low: -2.0, high: 2.0}"
"""... and for the start that changes input functions: every weight from -2 to 2."""


def pct(*args: str) -> float:
    """Run one `pct` command (printed first); return its wall time in seconds. A command that
    fails ends the script with one line naming it (its own message is on stderr above)."""
    print("$ pct " + shlex.join(args), flush=True)
    start = time.monotonic()
    done = subprocess.run([PCT, *args], cwd=ROOT, stdout=subprocess.DEVNULL)
    if done.returncode != 0:
        raise SystemExit(f"pct {args[0]} failed (exit {done.returncode}): pct "
                         + shlex.join(args))
    return time.monotonic() - start


def with_gains(spec: Path, gain: Callable[[str, float], float], suffix: str,
               section: str) -> str:
    """``spec``'s text with each tree unit's gain ``g`` written as ``gain(unit, g)``, its name
    ending in ``-suffix`` and ``section`` appended; every other line (comments too) kept."""
    text = spec.read_text(encoding="utf-8")
    for unit in TREE:
        text = with_unit_value(text, spec, unit, "gain", r"-?[0-9.eE+-]+",
                               lambda written, unit=unit: f"{gain(unit, float(written)):.6g}")
    return renamed(text, suffix) + section


def with_unit_value(text: str, spec: Path, unit: str, key: str, value: str,
                    new: Callable[[str], str]) -> str:
    """``text`` with the value (matching the regex ``value``) of ``unit``'s one-line ``key:``
    written as ``new(old value)``; a one-line SystemExit naming ``spec`` when there is none."""
    match = re.search(rf"(\n  {unit}:\n(?:    .*\n)*?    {key}: )({value})", text)
    if match is None:
        raise SystemExit(f"{spec}: no one-line {key} written for unit {unit}")
    return text[:match.start(2)] + new(match.group(2)) + text[match.end(2):]


def units_of(text: str) -> dict[str, dict]:
    """``--add-units``' YAML: unit name -> the unit's mapping; a one-line SystemExit when it is
    not."""
    try:
        units = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise SystemExit(f"--add-units {text!r}: not YAML ({error.problem})") from None
    if not isinstance(units, dict) or not units or not all(
            isinstance(name, str) and isinstance(unit, dict) for name, unit in units.items()):
        raise SystemExit(f"--add-units {text!r}: give a mapping unit -> its mapping, e.g. "
                         "'{speed: {perception: gate_vy, reference: -1.5, gain: 0}}'")
    return units


def with_units(text: str, spec: Path, units: Mapping[str, Mapping]) -> str:
    """``text`` with ``units`` added at the top of its ``units:`` mapping, one flow-style line
    each (the spec's loader checks them as it checks any unit); a one-line SystemExit naming
    ``spec`` when it has no ``units:`` line or already has a unit of one of those names."""
    match = re.search(r"^units:[ \t]*(?:#[^\n]*)?\n", text, flags=re.M)  # a comment may follow
    if match is None:
        raise SystemExit(f"{spec}: no 'units:' line to add --add-units under")
    taken = sorted(set(units) & set((yaml.safe_load(text) or {}).get("units") or {}))
    if taken:
        raise SystemExit(f"{spec}: --add-units: it has unit(s) {', '.join(taken)} already "
                         "(give the added units other names)")
    lines = "".join(f"  {name}: " + yaml.safe_dump(dict(unit), default_flow_style=True,
                                                   sort_keys=False, width=10**6)
                    for name, unit in units.items())
    return (text[:match.end()] + "  # added by benchmarks/reorganise.py (--add-units)\n" + lines
            + text[match.end():])


def renamed(text: str, suffix: str) -> str:
    """``text`` with the spec's ``name:`` ending in ``-suffix``."""
    return re.sub(r"^name: (.*)$", rf"name: \1-{suffix}", text, count=1, flags=re.M)


def detuned_text(spec: Path, factor: float, section: str) -> str:
    """``spec``'s text with the tree's gains times ``factor`` and ``section`` appended."""
    return with_gains(spec, lambda _unit, value: value * factor, "detuned", section)


def inputs_of(text: str) -> dict[str, dict[str, float]]:
    """``--inputs``' YAML: unit -> {signal: weight}; a one-line SystemExit when it is not."""
    try:
        inputs = yaml.safe_load(text)
    except yaml.YAMLError as error:
        raise SystemExit(f"--inputs {text!r}: not YAML ({error.problem})") from None
    if not isinstance(inputs, dict) or not inputs or not all(
            isinstance(u, str) and isinstance(w, dict) and w and all(
                isinstance(s, str) and isinstance(v, (int, float)) and not isinstance(v, bool)
                for s, v in w.items()) for u, w in inputs.items()):
        raise SystemExit(f"--inputs {text!r}: give a mapping unit -> {{signal: weight}}, e.g. "
                         "'{position: {ball_x: 1.0, paddle_x: 0.0}}'")
    return {u: {s: float(v) for s, v in w.items()} for u, w in inputs.items()}


def inputs_text(spec: Path, inputs: Mapping[str, Mapping[str, float]], section: str) -> str:
    """``spec``'s text with each unit of ``inputs`` perceiving its weighted signals instead of
    what it perceives (its one-line ``perception:``), its name ending in ``-inputs`` and
    ``section`` appended; every other line (comments too) kept."""
    text = spec.read_text(encoding="utf-8")
    for unit, signals in inputs.items():
        written = ", ".join(f"{name}: {weight:g}" for name, weight in signals.items())
        text = with_unit_value(text, spec, unit, "perception", r".*",
                               lambda _old, written=written: f"{{signals: {{{written}}}}}")
    return renamed(text, "inputs") + section


def suggested_gains(suggested: Path) -> dict[str, float]:
    """The tree's gains in a ``suggested.yaml`` of `pct explore` (every unit of ``TREE``)."""
    units = (yaml.safe_load(suggested.read_text(encoding="utf-8")) or {}).get("units") or {}
    missing = [u for u in TREE if not isinstance(units.get(u), dict) or "gain" not in units[u]]
    if missing:
        raise SystemExit(f"{suggested}: no gain for unit(s) {', '.join(missing)} "
                         f"(a suggested tree has {', '.join(TREE)})")
    return {u: float(units[u]["gain"]) for u in TREE}


def explore_text(spec: Path, suggested: Path, section: str) -> str:
    """``spec``'s text with every tree gain replaced by ``suggested``'s for the same unit."""
    gains = suggested_gains(suggested)
    return with_gains(spec, lambda unit, _value: gains[unit], "explore", section)


def stored_suggestion(env_id: str, stored: Path = ROOT / "benchmarks" / "results" / "explore"
                      ) -> Path | None:
    """The stored ``suggested.yaml`` that `pct explore ENV_ID` wrote (its first line names
    the command), or None."""
    for path in sorted(stored.glob("*/suggested.yaml")):
        with open(path, encoding="utf-8") as handle:
            if f"`pct explore {env_id}`" in handle.readline():
                return path
    return None


def suggestion(spec: Path, args: argparse.Namespace, work: Path) -> Path:
    """The ``suggested.yaml`` the explore start reads: ``--explore``, the stored one of the
    spec's environment, or a fresh `pct explore` of it (no trial game)."""
    if args.explore is not None:
        return args.explore
    env_id = yaml.safe_load(spec.read_text(encoding="utf-8"))["env"]["id"]
    stored = stored_suggestion(env_id)
    if stored is not None:
        return stored
    out = work / f"explore-{args.game}"
    if not (out / "suggested.yaml").exists():
        pct("explore", env_id, "--out", str(out), "--trial-frames", "0", "--force")
    return out / "suggested.yaml"


# each --start: the suffix of its spec file (and of the spec's name)
STARTS: Mapping[str, str] = {"factor": "detuned", "explore": "explore", "inputs": "inputs"}


def evaluate(spec: str, out: Path, args: argparse.Namespace, agent: str = "hierarchy") -> dict:
    seconds = pct("eval", "--agent", agent, spec, "--protocol", args.protocol, "--episodes",
                  str(args.eval_episodes), "--seed", "0", "--max-frames", str(args.max_frames),
                  "--workers", "1", "--out", str(out), "--no-plot")
    summary = json.loads((out / "summary.json").read_text())
    return {"spec": spec, "episodes": summary["n"], "seeds": f"0-{args.eval_episodes - 1}",
            "mean": summary["mean"], "median": summary["median"], "std": summary["std"],
            "wall_seconds": round(seconds, 1),
            "command": f"pct eval --agent {agent} {spec} --protocol {args.protocol} --episodes "
                       f"{args.eval_episodes} --seed 0 --max-frames {args.max_frames} "
                       f"--workers 1 --out {out}"}


@contextmanager
def taking_turns(directory: Path) -> Iterator[None]:
    """Hold an exclusive lock on ``directory`` (its ``.benchmark-lock``), waiting for it while
    another run holds it: runs that share the hand-tuned and start evaluations (one per
    ``--work``, whatever the walk) evaluate them in turn, so the second reuses what the first
    wrote instead of failing on the lock of the `pct eval` the first is running. The kernel
    drops the lock when its holder ends, killed or not."""
    directory.mkdir(parents=True, exist_ok=True)
    with open(directory / ".benchmark-lock", "w", encoding="utf-8") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            print(f"waiting for another run's evaluations in {directory}", flush=True)
            fcntl.flock(handle, fcntl.LOCK_EX)
        yield


def settle_label(text: str) -> str:
    """``--settle '{below: 5, episodes: 0.5}'`` as a part of the work directory's name: 5x0.5."""
    settle = yaml.safe_load(text)
    if not isinstance(settle, dict) or set(settle) != {"below", "episodes"}:
        raise SystemExit(f"--settle {text!r}: give a mapping {{below: X, episodes: N}}")
    return f"{settle['below']:g}x{settle['episodes']:g}"


def against_hand(mean: float, hand: float) -> str:
    """A mean beside the hand-tuned one: as % of it when that is above 0, else as the
    difference (on Skiing, -4086 is worse than -4065, not 100.5% of it)."""
    if hand > 0:
        return f"{100 * mean / hand:5.1f}% of hand-tuned"
    return f"{mean - hand:+.1f} against hand-tuned"


def start_label(args: argparse.Namespace) -> str:
    """The start as a part of a directory's name: x0.3, explore, inputs-position-ball_x1-..."""
    label = f"x{args.factor:g}" if args.start == "factor" else args.start
    if args.inputs is not None:
        label += "".join(f"-{unit}-" + "-".join(f"{s}{w:g}" for s, w in signals.items())
                         for unit, signals in args.inputs.items())
    if args.add_units is not None:  # another spec is another start
        label += f"-with-{args.add_name}"
    if args.explore is not None:  # another suggestion is another start
        label += "-" + hashlib.sha256(args.explore.read_bytes()).hexdigest()[:8]
    return label


def work_name(args: argparse.Namespace, error_label: str) -> str:
    """The run's directory under ``--work``: every option that changes the walk or its start is
    in it (an option at its default is left out; a gate or an ``--error-of`` mapping by the
    name ``--gate-name`` / ``--error-name`` gives it), so that a different run does not resume
    another's directory (``pct reorganise`` would go on with its episodes, and ``pct eval``
    refuse its evaluation)."""
    return (f"{args.game}-{args.protocol}-{start_label(args)}-rate{args.rate:g}"
            + (f"-scale{args.error_scale:g}" if args.error_scale != 5.0 else "")
            + (f"-ref{args.reference:g}" if args.reference else "")
            + ("-together" if args.together else "")
            + ("-squared" if args.measure == "squared" else "")
            + (f"-of-{error_label}" if args.error_of else "")
            + (f"-over-{args.over_name}" if args.over_limit else "")
            + (f"-leak{args.leak:g}" if args.leak != 0.02 else "")
            + (f"-every{args.every}" if args.every != 50 else "")
            + (f"-{args.gate_name}" if args.gate else "")
            + (f"-settle{settle_label(args.settle)}" if args.settle else "")
            + (f"-tumble-{args.tumble}" if args.tumble != "rises" else "")
            + ("-reflect" if args.at_bounds == "reflect" else "")
            + ("-between" if args.walk == "episodes" else "")
            + (f"-revert{args.revert:g}" if args.revert is not None else "")
            + (f"b{args.revert_below:g}" if args.revert_below is not None else "")
            + (f"-walk{args.walk_seed}" if args.walk_seed else "")
            + (f"-cap{args.max_frames}" if args.max_frames != 20_000 else "")
            + (f"-ep{args.episodes}" if args.episodes != 50 else "")
            + (f"-units-{'-'.join(args.units)}" if args.units != TREE
               and args.inputs is None else ""))


def options() -> argparse.ArgumentParser:
    """The script's command line."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--game", default="breakout", help="hierarchies/<game>.yaml")
    parser.add_argument("--protocol", default="paper")
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--eval-episodes", type=int, default=30)
    parser.add_argument("--max-frames", type=int, default=20_000)
    parser.add_argument("--start", choices=tuple(STARTS), default="factor",
                        help="the start: the shipped tree's gains x --factor (default), what "
                        "`pct explore` suggests for each unit, or --inputs' perceptions (see "
                        "the module's doc)")
    parser.add_argument("--factor", type=float, default=0.3)
    parser.add_argument("--explore", type=Path, metavar="SUGGESTED_YAML",
                        help="with --start explore: the suggested.yaml to read the gains from")
    parser.add_argument("--inputs", type=inputs_of, metavar="MAPPING",
                        help="with --start inputs: unit -> {signal: weight}, the candidate "
                        "inputs those units perceive at the start and reorganise")
    parser.add_argument("--units", type=lambda text: tuple(text.split(",")), default=TREE,
                        help="comma-separated units of the tree that reorganise (default: all "
                        "four; leave out one of gain 0, which a walk of factors cannot move)")
    parser.add_argument("--leak", type=float, default=0.02)
    parser.add_argument("--every", type=int, default=50)
    parser.add_argument("--rate", type=float, default=0.1)
    parser.add_argument("--error-scale", type=float, default=5.0)
    parser.add_argument("--measure", choices=("absolute", "squared"), default="absolute")
    parser.add_argument("--reference", type=float, default=0.0,
                        help="the intrinsic reference: the error the walk rests at")
    parser.add_argument("--error-of", metavar="UNITS",
                        help="comma-separated units whose errors drive the walks (default: "
                        "each walk's own units), or the section's error_of as a YAML mapping "
                        "of factors: e.g. '{distance: {closed: 0}, press: {open: 0}}' (then "
                        "give --error-name)")
    parser.add_argument("--error-name", help="names a mapping --error-of in the work "
                        "directory")
    parser.add_argument("--over-limit", metavar="MAPPING",
                        help="the section's over_limit, as YAML: e.g. '{distance: 5, position: "
                        "5}' (each unit's drive beyond its output limit, in half-widths, times "
                        "the factor, in the measure; then give --over-name)")
    parser.add_argument("--over-name", help="names --over-limit in the work directory")
    parser.add_argument("--add-units", type=units_of, metavar="MAPPING",
                        help="units added to the start spec, as YAML: e.g. '{speed: "
                        "{perception: gate_vy, reference: -1.5, gain: 0}}' (a unit of gain 0 "
                        "measures and does not act: --error-of can count its error); then "
                        "give --add-name")
    parser.add_argument("--add-name", help="names --add-units in the work directory")
    parser.add_argument("--gate", metavar="MAPPING",
                        help="the section's gate, as YAML: e.g. '{signal: steps_to_landing, "
                        "below: 1.5}' (the measure only on the steps the ball reaches the "
                        "paddle's row)")
    parser.add_argument("--settle", metavar="MAPPING",
                        help="the section's settle, as YAML: e.g. '{below: 5, episodes: 0.5}' "
                        "(each episode's rate / (1 + k / episodes), k the episodes in a row "
                        "whose intrinsic error was below 5)")
    parser.add_argument("--at-bounds", choices=("clip", "reflect"), default="clip",
                        help="the section's at_bounds: a step past a bound is clipped "
                        "(default) or reflected back inside")
    parser.add_argument("--tumble", choices=("rises", "unless_falls"), default="rises",
                        help="the section's tumble: when the measure rose (default), or "
                        "unless it fell (a flat measure tumbles too)")
    parser.add_argument("--revert", type=float, metavar="ABOVE",
                        help="the section's revert: an episode starts from the best episode's "
                        "values when the last one's intrinsic error was above ABOVE x the "
                        "best's")
    parser.add_argument("--revert-below", type=float, metavar="BELOW",
                        help="with --revert: go back only to a best episode whose intrinsic "
                        "error was below BELOW (the section's revert.below)")
    parser.add_argument("--walk", choices=("play", "episodes"), default="play",
                        help="the section's walk: e-coli steps while it plays (default), or "
                        "one between two episodes, on each episode's intrinsic error")
    parser.add_argument("--gate-name", default="gated", help="names the gate in the work "
                        "directory (default: gated)")
    parser.add_argument("--walk-seed", type=int, default=0, help="seed of the walk's "
                        "directions (the section's seed)")
    parser.add_argument("--no-online", action="store_true", help="skip the two evaluations "
                        "that reorganise while they play")
    parser.add_argument("--score", choices=("both", "best", "learnt"), default="both",
                        help="which spec of the run to score on the evaluation seeds: "
                        "best.yaml, learnt.yaml or both (default)")
    parser.add_argument("--together", action="store_true",
                        help="one walk of the four gains on the sum of their units' errors")
    parser.add_argument("--work", type=Path, default=ROOT / "pct-reorganise" / "benchmark")
    parser.add_argument("--results", type=Path, help="the JSON file written (default: "
                        "benchmarks/results/reorganise-<game>-<protocol>.json)")
    return parser


def main() -> int:
    parser = options()
    args = parser.parse_args()
    if not args.units or not set(args.units) <= set(TREE):
        parser.error(f"--units: {','.join(args.units)!r} is not a list of the tree's units "
                     f"({', '.join(TREE)})")
    if args.explore is not None and args.start != "explore":
        parser.error("--explore is read only with --start explore")
    if args.explore is not None and not args.explore.is_file():
        parser.error(f"--explore: no such file: {args.explore}")
    if (args.over_limit is None) != (args.over_name is None):
        parser.error("--over-limit and --over-name go together (the name labels the work "
                     "directory)")
    if (args.add_units is None) != (args.add_name is None):
        parser.error("--add-units and --add-name go together (the name labels the start)")
    if args.revert_below is not None and args.revert is None:
        parser.error("--revert-below is read only with --revert")
    if (args.inputs is not None) != (args.start == "inputs"):
        parser.error("--start inputs needs --inputs, and --inputs is read only with it")
    if args.inputs is not None:
        args.units = tuple(args.inputs)  # the units whose inputs reorganise
    hand = f"hierarchies/{args.game}.yaml"
    mapping = args.error_of is not None and args.error_of.lstrip().startswith("{")
    if mapping and not args.error_name:
        parser.error("a mapping --error-of needs --error-name (it names the work directory)")
    error_label = args.error_name if mapping else (args.error_of or "").replace(",", "-")
    error_of = args.error_of if mapping else f"[{args.error_of}]"
    work = args.work / work_name(args, error_label)
    work.mkdir(parents=True, exist_ok=True)
    detuned = work / f"{args.game}-{STARTS[args.start]}.yaml"
    section = REORGANISATION.format(
        leak=args.leak, every=args.every, rate=args.rate, error_scale=args.error_scale,
        reference=args.reference, together=str(args.together).lower(), measure=args.measure,
        error_of=f"\n  error_of: {error_of}" if args.error_of else "",
        gate=f"\n  gate: {args.gate}" if args.gate else "", walk_seed=args.walk_seed,
        units=", ".join(args.units),
        parameters=WEIGHTS if args.start == "inputs" else GAINS) \
        + (f"  over_limit: {args.over_limit}\n" if args.over_limit else "") \
        + (f"  settle: {args.settle}\n" if args.settle else "") \
        + (f"  tumble: {args.tumble}\n" if args.tumble != "rises" else "") \
        + (f"  at_bounds: {args.at_bounds}\n" if args.at_bounds != "clip" else "") \
        + (f"  walk: {args.walk}\n" if args.walk != "play" else "") \
        + (f"  revert: {{above: {args.revert:g}"
           + (f", below: {args.revert_below:g}" if args.revert_below is not None else "")
           + "}\n" if args.revert is not None else "")
    if args.start == "factor":
        detuned.write_text(detuned_text(ROOT / hand, args.factor, section), encoding="utf-8")
        print(f"detuned spec (gains of {', '.join(TREE)} x {args.factor:g}): {detuned}")
    elif args.start == "inputs":
        detuned.write_text(inputs_text(ROOT / hand, args.inputs, section), encoding="utf-8")
        print(f"start spec (perceptions {args.inputs}): {detuned}")
    else:
        suggested = suggestion(ROOT / hand, args, args.work)
        detuned.write_text(explore_text(ROOT / hand, suggested, section), encoding="utf-8")
        print(f"start spec (gains of {', '.join(TREE)} from {suggested}: "
              f"{suggested_gains(suggested)}): {detuned}")
    if args.add_units is not None:
        detuned.write_text(with_units(detuned.read_text(encoding="utf-8"), ROOT / hand,
                                      args.add_units), encoding="utf-8")
        print(f"with the units {', '.join(args.add_units)} added (--add-units)")

    results: dict = {"game": args.game, "protocol": args.protocol, "start": args.start,
                     "factor": args.factor if args.start == "factor" else None,
                     "start_gains": {u: float(yaml.safe_load(detuned.read_text())["units"][u]
                                              ["gain"]) for u in TREE},
                     "max_frames": args.max_frames, "episodes": args.episodes,
                     "leak": args.leak, "every": args.every, "rate": args.rate,
                     "error_scale": args.error_scale, "reference": args.reference,
                     "together": args.together, "error_of": args.error_of,
                     "over_limit": args.over_limit, "add_units": args.add_units,
                     "measure": args.measure, "gate": args.gate, "settle": args.settle,
                     "tumble": args.tumble, "at_bounds": args.at_bounds, "revert": args.revert,
                     "revert_below": args.revert_below, "walk": args.walk,
                     "walk_seed": args.walk_seed, "units": list(args.units),
                     "inputs": args.inputs}
    # the hand-tuned and detuned evaluations do not depend on the walk's settings: shared
    shared = args.work / f"{args.game}-{args.protocol}-cap{args.max_frames}-eval{args.eval_episodes}"
    with taking_turns(shared):
        results["hand"] = evaluate(hand, shared / "eval-hand", args)
        results["before"] = evaluate(str(detuned), shared / f"eval-before-{start_label(args)}",
                                     args)
    reorg = work / "reorganise"
    seconds = pct("reorganise", str(detuned), "--protocol", args.protocol, "--episodes",
                  str(args.episodes), "--seed", str(TRAINING_SEED), "--max-frames",
                  str(args.max_frames), "--out", str(reorg))
    with open(reorg / "reorganise.csv", newline="", encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    run = json.loads((reorg / "run.json").read_text())
    results["reorganise"] = {
        "command": f"pct reorganise {detuned} --protocol {args.protocol} --episodes "
                   f"{args.episodes} --seed {TRAINING_SEED} --max-frames {args.max_frames} "
                   f"--out {reorg}",
        "wall_seconds": round(seconds, 1),
        "frames": sum(int(r["frames"]) for r in rows),
        "scores": [float(r["score"]) for r in rows],
        "intrinsic_error": [float(r["intrinsic_error"]) for r in rows],
        "gains": {u: [float(r[f"{u}.gain"]) for r in rows] for u in args.units
                  if f"{u}.gain" in rows[0]},
        "weights": {key: [float(r[key]) for r in rows] for key in rows[0]
                    if key.split(".")[0] in args.units and ".weight." in key},
        "best": run["best"],
        "learnt_episode": run.get("learnt_episode", len(rows) - 1),
    }
    if args.score in ("both", "learnt"):
        results["after"] = evaluate(str(reorg / "learnt.yaml"), work / "eval-after", args)
    best = results["reorganise"]["best"]
    if args.score in ("both", "best") and best is not None:
        if "after" in results and best["episode"] == results["reorganise"]["learnt_episode"]:
            results["best"] = dict(results["after"], same_as="after")  # learnt.yaml's values
        else:
            results["best"] = evaluate(str(reorg / "best.yaml"), work / "eval-best", args)
    # the same two specs reorganising while they play (each episode from the spec's values)
    if not args.no_online:
        results["online_before"] = evaluate(str(detuned), work / "eval-online-before", args,
                                            "reorganising")
        results["online_after"] = evaluate(str(reorg / "learnt.yaml"),
                                           work / "eval-online-after", args, "reorganising")

    hand_mean = results["hand"]["mean"]
    scores, errors = results["reorganise"]["scores"], results["reorganise"]["intrinsic_error"]
    tenth = max(1, len(scores) // 10)
    start = {"factor": f"gains x {args.factor:g}", "explore": "gains from pct explore's "
             "suggestion", "inputs": f"perceptions {args.inputs}"}[args.start]
    print(f"\n{args.game}, protocol {args.protocol}, {start}, "
          f"episodes capped at {args.max_frames} frames; evaluation seeds 0-"
          f"{args.eval_episodes - 1}:")
    for key, name in (("hand", "hand-tuned"), ("before", "start (before)"),
                      ("after", "learnt (after reorganising)"),
                      ("best", "best (lowest intrinsic error)"),
                      ("online_before", "start, reorganising online"),
                      ("online_after", "learnt, reorganising online")):
        if key not in results:
            continue
        r = results[key]
        print(f"  {name:30s} mean {r['mean']:8.1f}  median {r['median']:8.1f}  "
              f"({against_hand(r['mean'], hand_mean)})")
    print(f"  reorganising: {len(scores)} episodes (seeds {TRAINING_SEED}-"
          f"{TRAINING_SEED + len(scores) - 1}), {results['reorganise']['frames']:,} frames; "
          f"mean score of the first / last {tenth}: {sum(scores[:tenth]) / tenth:.1f} / "
          f"{sum(scores[-tenth:]) / tenth:.1f}; intrinsic error {sum(errors[:tenth]) / tenth:.4g}"
          f" / {sum(errors[-tenth:]) / tenth:.4g}")
    moved = {f"{u}.gain": v for u, v in results["reorganise"]["gains"].items()}
    moved.update(results["reorganise"]["weights"])
    home = results["reorganise"]["learnt_episode"]
    print(f"  learnt: episode {home}, "
          + ", ".join(f"{key} {values[home]:.4g}" for key, values in moved.items()))
    if best is not None:
        print(f"  best: episode {best['episode']} (intrinsic error "
              f"{best['intrinsic_error']:.4g}), "
              + ", ".join(f"{key} {best['values'][key]:.4g}" for key in moved))
    out = args.results or (ROOT / "benchmarks" / "results" /
                           f"reorganise-{args.game}-{args.protocol}"
                           f"{'' if args.start == 'factor' else '-' + args.start}.json")
    out.write_text(json.dumps(results, indent=2) + "\n")
    print(f"results: {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
