"""``pct record SPEC --out FILE.mp4``: a video of one episode with overlays and a signal panel."""

from __future__ import annotations

import argparse

from pct_core.commands import summary
from pct_core.commands.options import (
    add_episode_arguments,
    episode_settings,
    positive_int,
    whole_number,
)
from pct_core.errors import UsageError
from pct_core.limits import sigterm_interrupts
from pct_core.observe import session
from pct_core.observe.video import (
    MP4_CODEC,
    VIDEO_EXTENSIONS,
    FrameRenderer,
    Recorder,
    VideoSink,
    open_sink,
)
from pct_core.paths import check_output_file, staged_output


MAX_SCALE = 16
"""The largest --scale: a 160x210 frame at 16x is 2560x3360 px, already more than a screen."""


MAX_GIF_BYTES = 512 * 1024 * 1024
"""Pixels of a GIF's palettised frames held in memory at most (about twice that resident)."""


MAX_HISTORY = 10_000
"""The longest strip-chart history: more steps than a panel has pixels to show them."""


MAX_BITRATE_KBPS = 1_000_000
"""The highest --bitrate (1 Gbit/s): OpenCV's encoder takes a 32-bit number of bit/s, and it
is already far above what any frame size here needs."""


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("record", help=summary("record"),
                       description="Play one episode and write a video with one frame per agent "
                       "step: the game upscaled, what the perceiver detected drawn over it (ball "
                       "and paddle boxes, the predicted landing or crossing point), and a panel "
                       "with every unit's reference, perception and error. MP4 is written with "
                       f"OpenCV ({MP4_CODEC}); GIF needs Pillow (pip install 'pctagent[gif]'). "
                       "See docs/observing.md.")
    add_episode_arguments(p)
    p.add_argument("--out", required=True, metavar="FILE",
                   help=f"the video to write ({', '.join(VIDEO_EXTENSIONS)})")
    p.add_argument("--scale", type=whole_number(1, MAX_SCALE), default=3, metavar="N",
                   help=f"upscale the frame N times, nearest neighbour, 1-{MAX_SCALE} "
                   "(default: 3)")
    p.add_argument("--fps", type=whole_number(1, 1000), metavar="N",
                   help="frames per second of the video (default: real time, 60 / frameskip)")
    p.add_argument("--bitrate", type=whole_number(1, MAX_BITRATE_KBPS), metavar="KBPS",
                   help=f"MP4 bit rate in kbit/s, 1-{MAX_BITRATE_KBPS} (default: 0.15 bit per "
                   "pixel, about 5000 at 60 fps and scale 3)")
    p.add_argument("--history", type=whole_number(1, MAX_HISTORY), default=120, metavar="N",
                   help=f"steps shown in the panel's strip charts, 1-{MAX_HISTORY} (default: 120)")
    p.add_argument("--still", type=positive_int, action="append", default=[], metavar="STEP",
                   help="also save the video frame of agent step STEP as OUT-stepSTEP.png "
                   "(repeatable)")
    p.add_argument("--force", action="store_true",
                   help="replace the --out file if it exists (without it, an existing file is kept)")
    p.set_defaults(handler=main)


def main(args: argparse.Namespace) -> int:
    out = check_output_file(args.out, VIDEO_EXTENSIONS, replace=args.force)
    checked, agent = session.load(args.spec)
    settings = episode_settings(checked.spec.run, args)
    info = checked.env_info
    fps = args.fps or max(1, round(60 / max(1, info.frameskip)))
    renderer = FrameRenderer(agent, info.action_meanings, info.obs_shape, scale=args.scale,
                             history=args.history, title=checked.spec.name)
    if out.suffix.lower() == ".gif":
        _check_gif_length(args, settings.max_frames, info.frameskip, renderer.size)
    stills = {step: out.with_name(f"{out.stem}-step{step}.png") for step in args.still}
    # the video becomes --out only once it is complete; SIGTERM, like Ctrl-C, removes it
    with sigterm_interrupts(), staged_output(out, replace=args.force) as staged:
        try:
            sink = open_sink(staged, fps, renderer.size,
                             args.bitrate * 1000 if args.bitrate else None)
        except UsageError as exc:  # it names the temporary file; the user knows --out
            raise UsageError(str(exc).replace(str(staged), f"--out {args.out}")) from None
        recorder = Recorder(renderer, sink, stills)
        try:
            result = session.play(checked, agent, settings, recorder)
        finally:
            _finish(sink, args.out)
    width, height = renderer.size
    print(f"{checked.spec.name}: {result.steps} steps (seed {result.seed}, score "
          f"{result.score:g}, frames {result.frames}) -> {out} ({width}x{height}, {fps} fps, "
          f"{recorder.steps} video frames; overlays from "
          f"{'the perceiver' if renderer.annotation_kind == 'perceiver' else 'its signals'})")
    missing = sorted(s for s, path in stills.items() if path not in recorder.written_stills)
    for path in recorder.written_stills:
        print(f"still: {path}")
    if missing:
        raise UsageError(f"--still {', '.join(map(str, missing))}: the episode ended after "
                         f"{result.steps} steps")
    return 0


def _check_gif_length(args: argparse.Namespace, max_frames: int | None, frameskip: int,
                      size: tuple[int, int]) -> None:
    """Refuse a GIF whose frames could not all be held in memory (Pillow writes a GIF only
    once it has every frame): the frame cap must bound it, at most :data:`MAX_GIF_BYTES`.

    Why: an uncapped Pong episode at --scale 3 is some 20,000 video frames, over 20 GB.
    """
    frameskip = max(1, frameskip)
    allowed = max(1, MAX_GIF_BYTES // (size[0] * size[1]))
    steps = None if max_frames is None else -(-max_frames // frameskip)
    if steps is None or steps > allowed:
        got = "no frame cap" if max_frames is None else f"--max-frames {max_frames}"
        raise UsageError(f"--out {args.out}: a GIF is held in memory until the episode ends, "
                         f"at most {allowed} video frames at --scale {args.scale} ({got}); give "
                         f"--max-frames {allowed * frameskip} or less, a smaller --scale, or "
                         "write .mp4")


def _finish(sink: VideoSink, text: str) -> None:
    """Close the video; a write that fails now (disk full) is one line, not a traceback."""
    try:
        sink.close()
    except OSError as exc:
        raise UsageError(f"--out {text}: cannot write: {exc.strerror or exc}") from None
