"""Videos of an episode: the upscaled frame with the perceiver's overlays, and the signal panel.

One video frame per agent step: the frame the agent acted on (upscaled
``scale`` times, nearest neighbour), the shapes its perceiver reported (or
the signal fallback), and :class:`~pct_core.observe.panel.SignalPanel` on the
right. MP4 goes through OpenCV's ``VideoWriter`` with the ``mp4v`` codec (the
one OpenCV's pip wheels can always write); GIF through Pillow (the ``gif``
extra).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any, Protocol

import cv2
import numpy as np

from pct_core.api import RED
from pct_core.errors import UsageError
from pct_core.observe.overlay import annotation_source, draw_annotations
from pct_core.observe.panel import SignalPanel
from pct_core.paths import write_output
from pct_core.play.agent import Agent

VIDEO_EXTENSIONS = (".mp4", ".gif")
MP4_CODEC = "mp4v"
PANEL_WIDTH = 400


class FrameRenderer:
    """Turns (frame, agent state) into one annotated RGB video frame."""

    def __init__(self, agent: Agent, action_meanings: Sequence[str], frame_shape: Sequence[int],
                 scale: int = 3, history: int = 120, title: str = "") -> None:
        self.scale = scale
        self.frame_height, self.frame_width = int(frame_shape[0]), int(frame_shape[1])
        self.height = self.frame_height * scale
        self.game_width = self.frame_width * scale
        self.width = self.game_width + PANEL_WIDTH
        self.panel = SignalPanel(agent, action_meanings, PANEL_WIDTH, self.height, history, title)
        self.annotations, self.annotation_kind = annotation_source(
            agent.perceiver, lambda: agent.signals, self.frame_width, self.frame_height)
        self._canvas = np.zeros((self.height, self.width, 3), np.uint8)
        self.score = 0.0

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the video frames."""
        return self.width, self.height

    def render(self, step: int, frame: np.ndarray, action: int, reward: float,
               info: dict[str, Any]) -> np.ndarray:
        """The video frame for this step (a view of an internal buffer: copy to keep it)."""
        self.score += reward
        canvas = self._canvas
        if frame.ndim == 2:
            frame = cv2.cvtColor(frame, cv2.COLOR_GRAY2RGB)
        game = canvas[:, :self.game_width]
        cv2.resize(frame, (self.game_width, self.height), dst=game,
                   interpolation=cv2.INTER_NEAREST)
        draw_annotations(game, self.annotations(), self.scale)
        lives = int(info.get("lives", 0))
        self.panel.update(step, reward, lives)
        if self.panel.life_lost_recently(step, 12):
            cv2.rectangle(game, (1, 1), (self.game_width - 2, self.height - 2), RED, 3)
        self.panel.draw(canvas[:, self.game_width:], step,
                        int(info.get("episode_frame_number", step)), self.score, lives, action)
        return canvas


class VideoSink(Protocol):
    def write(self, rgb: np.ndarray) -> None: ...

    def close(self) -> None: ...


def default_bitrate(fps: float, size: tuple[int, int]) -> int:
    """Bits per second that keep the panel's changing text readable: 0.15 bit per pixel."""
    return int(0.15 * fps * size[0] * size[1])


class Mp4Sink:
    """MP4 (``mp4v``) through OpenCV; raises :class:`UsageError` if it cannot be opened.

    OpenCV's default ``mp4v`` bit rate is one bit per pixel (about 33 Mbit/s here);
    ``bitrate`` (bits per second, default :func:`default_bitrate`) is set where
    OpenCV supports it (``VIDEOWRITER_PROP_BITRATE``, OpenCV >= 4.10).
    """

    def __init__(self, path: Path, fps: float, size: tuple[int, int],
                 bitrate: int | None = None) -> None:
        self.path = path
        fourcc = cv2.VideoWriter_fourcc(*MP4_CODEC)
        prop = getattr(cv2, "VIDEOWRITER_PROP_BITRATE", None)
        self.bitrate = bitrate or default_bitrate(fps, size)
        writer = None
        if prop is not None:
            try:
                writer = cv2.VideoWriter(str(path), cv2.CAP_FFMPEG, fourcc, fps, size,
                                         [prop, self.bitrate])
            except cv2.error:
                writer = None
            if writer is not None and not writer.isOpened():
                writer = None
        if writer is None:
            writer = cv2.VideoWriter(str(path), fourcc, fps, size)
        self._writer = writer
        if not self._writer.isOpened():
            raise UsageError(f"{path}: OpenCV cannot write an MP4 ({MP4_CODEC}) file here")
        self.frames = 0

    def write(self, rgb: np.ndarray) -> None:
        self._writer.write(cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        self.frames += 1

    def close(self) -> None:
        self._writer.release()


class GifSink:
    """An animated GIF through Pillow (frames kept palettised in memory until ``close``)."""

    def __init__(self, path: Path, fps: float) -> None:
        try:
            from PIL import Image
        except ImportError:
            raise UsageError("GIF output needs Pillow: pip install 'pctagent[gif]' "
                             "(or write .mp4)") from None
        self._image = Image
        self.path = path
        # GIF delays are whole hundredths of a second, and viewers treat < 2 as 10.
        self.duration_ms = max(20, int(round(100.0 / fps)) * 10)
        self._frames: list[Any] = []
        self.frames = 0

    def write(self, rgb: np.ndarray) -> None:
        image = self._image.fromarray(rgb)
        self._frames.append(image.quantize(colors=255, method=self._image.Quantize.FASTOCTREE))
        self.frames += 1

    def close(self) -> None:
        if not self._frames:
            return
        first, *rest = self._frames
        first.save(self.path, save_all=True, append_images=rest, duration=self.duration_ms,
                   loop=0, optimize=False, disposal=1)
        self._frames = []


def open_sink(path: Path, fps: float, size: tuple[int, int],
              bitrate: int | None = None) -> VideoSink:
    """A sink for ``path`` by its extension (``.mp4`` or ``.gif``)."""
    suffix = path.suffix.lower()
    if suffix == ".mp4":
        return Mp4Sink(path, fps, size, bitrate)
    if suffix == ".gif":
        return GifSink(path, fps)
    raise UsageError(f"{path}: unknown video extension {path.suffix or '(none)'!r} "
                     f"(allowed: {', '.join(VIDEO_EXTENSIONS)})")


class Recorder:
    """A run_episode observer: renders every step into ``sink``, and stills at chosen steps."""

    def __init__(self, renderer: FrameRenderer, sink: VideoSink,
                 stills: dict[int, Path] | None = None) -> None:
        self.renderer = renderer
        self.sink = sink
        self.stills = dict(stills or {})
        self.written_stills: list[Path] = []
        self.steps = 0

    def __call__(self, step: int, frame: np.ndarray, action: int, reward: float,
                 info: dict[str, Any], agent: Agent) -> None:
        image = self.renderer.render(step, frame, action, reward, info)
        self.sink.write(image)
        self.steps += 1
        still = self.stills.get(step)
        if still is not None:
            done, png = cv2.imencode(".png", cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
            if not done:
                raise UsageError(f"{still}: cannot encode the PNG")
            write_output(still, png.tobytes())
            self.written_stills.append(still)
