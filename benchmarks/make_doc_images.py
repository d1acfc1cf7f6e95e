"""Regenerate the pictures in docs/images/ with the pct commands themselves.

For each shipped game (hierarchies/breakout.yaml, hierarchies/pong.yaml) this runs,
exactly as a user would:

* ``pct record`` of a short episode (the MP4 goes to a temporary directory),
  keeping a few video frames as ``docs/images/<game>-frame-<step>.png``;
* ``pct trace`` of a longer episode and ``pct plot`` of it:
  ``docs/images/<game>-signals.png`` (all steps) and ``<game>-signals-zoom.png``
  (a few hundred steps, where single control actions can be seen);
* ``pct draw``: ``docs/images/<game>-tree.png`` (matplotlib, so that the picture
  does not depend on whether Graphviz is installed) and ``<game>-tree.md`` (Mermaid).

With ``--gallery`` it instead makes the stills of docs/games.md: for every game of
``hierarchies/bench.yaml``, ``pct record`` of the game's paper-protocol spec from seed 0 and
one still with the perceiver's overlays, ``docs/images/games/<game>.png``.

Run it after changing a hierarchy or a perceiver's annotations, from the
repository root::

    .venv/bin/python benchmarks/make_doc_images.py [--games breakout pong]
    .venv/bin/python benchmarks/make_doc_images.py --gallery [--still-step 900]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
IMAGES = ROOT / "docs" / "images"
PCT = [str(Path(sys.executable).with_name("pct"))]

SETTINGS = {
    # game: (video frames, stills, trace frames, zoom start, zoom end)
    "breakout": (900, (140, 420, 760), 4000, 300, 700),
    "pong": (900, (180, 520, 820), 6000, 1000, 1400),
}


def pct(*args: str) -> None:
    print("$ pct " + " ".join(args), flush=True)
    done = subprocess.run([*PCT, *args], cwd=ROOT, text=True, capture_output=True)
    if done.stdout.strip():
        print("  " + done.stdout.strip().replace("\n", "\n  "))
    if done.returncode != 0:
        sys.exit(f"pct {args[0]} failed ({done.returncode}): {done.stderr.strip()}")


def rel(path: Path) -> str:
    return str(path.relative_to(ROOT))


def gallery(step: int) -> None:
    """One still per benchmark game (its paper-protocol spec), with the perceiver's overlays."""
    import yaml

    manifest = ROOT / "hierarchies" / "bench.yaml"
    games = yaml.safe_load(manifest.read_text(encoding="utf-8"))["games"]
    out = IMAGES / "games"
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for game, entry in games.items():
            spec = entry if isinstance(entry, str) else entry.get("paper") or entry["machado"]
            video = Path(tmp) / f"{game}.mp4"
            pct("record", f"hierarchies/{spec}", "--max-frames", str(step + 200), "--scale", "2",
                "--out", str(video), "--still", str(step))
            shutil.move(str(video.with_name(f"{game}-step{step}.png")), out / f"{game}.png")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--games", nargs="+", default=list(SETTINGS), choices=list(SETTINGS))
    parser.add_argument("--gallery", action="store_true",
                        help="the stills of docs/games.md instead (every benchmark game)")
    parser.add_argument("--still-step", type=int, default=900, metavar="STEP",
                        help="with --gallery: the step of each still (default 900)")
    args = parser.parse_args()
    if args.gallery:
        gallery(args.still_step)
        return
    IMAGES.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for game in args.games:
            spec = f"hierarchies/{game}.yaml"
            frames, stills, trace_frames, zoom_start, zoom_end = SETTINGS[game]
            video = Path(tmp) / f"{game}.mp4"
            still_args = [a for step in stills for a in ("--still", str(step))]
            pct("record", spec, "--max-frames", str(frames), "--out", str(video), *still_args)
            for step in stills:
                made = video.with_name(f"{game}-step{step}.png")
                made.replace(IMAGES / f"{game}-frame-{step}.png")
            trace = Path(tmp) / f"{game}.csv"
            pct("trace", spec, "--max-frames", str(trace_frames), "--out", str(trace))
            pct("plot", str(trace), "--out", rel(IMAGES / f"{game}-signals.png"),
                "--title", f"{game}: reference and perception per level, "
                f"{trace_frames} frames from seed 0")
            pct("plot", str(trace), "--start", str(zoom_start), "--end", str(zoom_end),
                "--out", rel(IMAGES / f"{game}-signals-zoom.png"),
                "--title", f"{game}: steps {zoom_start}-{zoom_end}")
            pct("draw", spec, "--engine", "matplotlib", "--out", rel(IMAGES / f"{game}-tree.png"))
            pct("draw", spec, "--out", rel(IMAGES / f"{game}-tree.md"))


if __name__ == "__main__":
    main()
