"""A lesson's steps as a movie (H.264 through imageio-ffmpeg) or as PNG frames that carry their scene.

Animated steps play their ``Step.frames(fps)`` (both ends included) after their first frame is
held ``hold`` seconds (HOLD_SECONDS), so that a step never jumps straight into motion; a still step
is held for STILL_SECONDS. Each frame carries the step's title burned into a band along its top
(``captions="none"`` leaves the view bare). Frames are rendered headless
(relviz.render.gl.Renderer); a held frame is rendered once and repeated. Progress goes to stderr as
a one-line text bar.
"""

from __future__ import annotations

import math
import os
import queue
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator, Sequence
from contextlib import ExitStack, contextmanager
from fractions import Fraction
from pathlib import Path
from typing import TextIO

import numpy as np

from relviz.fonts import label_font
from relviz.teaching.lessons import Lesson, Step
from relviz.scene import Scene

STILL_SECONDS = 2.0
HOLD_SECONDS = 1.0  # an animated step's first frame, held before it moves
CAPTIONS = ("title", "none")
CAPTION_BAND = 0.11  # the title band's height, a fraction of the frame's
CAPTION_COLOUR = (255, 210, 74)  # the window's step-title yellow
CAPTION_SHADE = 0.35  # the view under the band is darkened to this fraction
DEFAULT_FPS = 24.0
DEFAULT_MOVIE_SIZE = (320, 240)
MOVIE_CRF = 25  # libx264's constant rate factor (imageio-ffmpeg's quality 5)
MOVIE_SUFFIXES = (".mp4", ".m4v", ".mov", ".mkv")  # containers that hold H.264
FRAME_NAMES = r"frame_\d{5,}\.png"  # the PNG frames (frame_name): a new export replaces the whole set
FFMPEG_TIMEOUT_S = 60.0  # ffmpeg taking no frame, or not finishing after the last, this long has hung
QUEUED_FRAMES = 4  # frames waiting for ffmpeg while the next ones render
FEEDER_POLL_S = 0.25  # how often a feeder waiting for a frame looks whether the movie was released


def parse_steps(text: str, lesson: Lesson) -> list[int]:
    """'3,4' → [3, 4]: step numbers counted from 1, each within the lesson."""
    try:
        numbers = [int(part) for part in text.split(",")]
    except ValueError:
        raise ValueError(f"steps: expected step numbers like 3,4 (got {text!r})") from None
    for number in numbers:
        if not 1 <= number <= len(lesson.steps):
            raise ValueError(f"steps: {lesson.name} has steps 1–{len(lesson.steps)} (got {number})")
    return numbers


def check_fps(fps: float) -> float:
    """Frames per second of a movie: 1 to 240 (ffmpeg takes the rate as a ratio of 32-bit integers,
    so a tiny one fails inside ffmpeg, and under a frame a second nothing looks animated)."""
    if not (math.isfinite(fps) and 1.0 <= fps <= 240.0):
        raise ValueError(f"fps: must be in [1, 240] (got {fps!r})")
    return float(fps)


def check_hold(hold: float) -> float:
    """Seconds an animated step's first frame is held: 0 to 10."""
    if not (math.isfinite(hold) and 0.0 <= hold <= 10.0):
        raise ValueError(f"hold: must be in [0, 10] seconds (got {hold!r})")
    return float(hold)


def step_schedule(step: Step, fps: float, hold: float = HOLD_SECONDS) -> list[tuple[float, int]]:
    """The step's distinct frames as (seconds into the step, how many movie frames it lasts): a
    still step STILL_SECONDS; an animated one its frames, the first held ``hold`` seconds more."""
    times = step.frame_times(fps)
    if step.animation is None:
        return [(times[0], max(1, round(STILL_SECONDS * fps)))]
    return [(times[0], 1 + round(hold * fps))] + [(t, 1) for t in times[1:]]


def step_frames(step: Step, fps: float, hold: float = HOLD_SECONDS) -> Iterator[tuple[Scene, int]]:
    """The step's distinct scenes, each with how many movie frames it lasts (step_schedule), built
    one at a time as they are drawn (a long animation never holds every frame's scene)."""
    for t, repeat in step_schedule(step, fps, hold):
        yield step.scene_at(t), repeat


def frame_count(lesson: Lesson, step_numbers: Sequence[int], fps: float, hold: float = HOLD_SECONDS) -> int:
    """Movie frames of those steps at fps (counted without building their scenes)."""
    return sum(repeat for number in step_numbers for _t, repeat in step_schedule(lesson.steps[number - 1], fps, hold))


def frame_name(index: int, total: int) -> str:
    """The PNG file of frame ``index`` (from 0) of ``total``: frame_00042.png, the index padded to the
    digits of the last one (at least five), so that the names sort in frame order."""
    return f"frame_{index:0{max(5, len(str(total - 1)))}d}.png"


def step_caption(lesson: Lesson, number: int) -> str:
    """The title a step's frames carry: "Step 2 of 5: The photon sphere" (a title of several lines
    on one line)."""
    title = " ".join(lesson.steps[number - 1].title.split())  # the band holds one line
    return f"Step {number} of {len(lesson.steps)}" + (f": {title}" if title else "")


def caption_size(texts: Sequence[str], width: int, height: int) -> int:
    """The font size (px) of the captions: 0.7 of the band, less where the longest text needs it to
    fit the width (one size for the whole movie, so that the titles do not jump in size)."""
    from PIL import Image, ImageDraw

    band = max(8, round(height * CAPTION_BAND))
    measure = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    size = max(6, round(band * 0.7))
    def widest(size: int) -> float:
        return max(measure.textlength(text, font=label_font(size, bold=True)) for text in texts)

    while size > 6 and widest(size) > width - band // 2:
        size -= 1
    return size


def burn_caption(image: np.ndarray, text: str, size: int) -> np.ndarray:
    """The image with ``text`` (``size`` px) in a darkened band along its top (CAPTION_BAND of the height)."""
    from PIL import Image, ImageDraw

    band = max(8, round(image.shape[0] * CAPTION_BAND))
    out = image.copy()
    out[:band] = (out[:band] * CAPTION_SHADE).astype(np.uint8)
    picture = Image.fromarray(out)
    ImageDraw.Draw(picture).text((band // 4, band // 2), text, fill=CAPTION_COLOUR, font=label_font(size, bold=True),
                                 anchor="lm")
    return np.asarray(picture)


def rendered_frames(lesson: Lesson, step_numbers: Sequence[int], fps: float, size: tuple[int, int],
                    hold: float = HOLD_SECONDS, captions: str = "title"
                    ) -> Iterator[tuple[int, Scene, np.ndarray, int]]:
    """(step number, scene, image, repeats) for each distinct frame, rendered headless, with the
    step's title burned in unless ``captions`` is "none"."""
    from relviz.render.gl import Renderer

    font_size = caption_size([step_caption(lesson, number) for number in step_numbers], *size)
    with Renderer(*size) as renderer:
        for number in step_numbers:
            caption = step_caption(lesson, number)
            for frame_scene, repeat in step_frames(lesson.steps[number - 1], fps, hold):
                image = renderer.render(frame_scene)
                if captions != "none":
                    image = burn_caption(image, caption, font_size)
                yield number, frame_scene, image, repeat


class ProgressBar:
    """A text bar of a stream: [#####.....] done/total frames, seconds so far. On a terminal it is
    redrawn in place (carriage return); elsewhere (a log, a pipe) it is a new line at each tenth
    of the frames, so that a log holds no carriage returns and at most 11 lines."""

    def __init__(self, total: int, label: str, stream: TextIO | None = None, width: int = 30):
        self.total, self.label, self.width = total, label, width
        self.stream = sys.stderr if stream is None else stream
        self.terminal = _is_terminal(self.stream)
        self.done = self._tenths = 0
        self.start = time.perf_counter()

    def advance(self, count: int = 1) -> None:
        self.done += count
        filled = round(self.width * self.done / max(self.total, 1))
        line = (f"{self.label} [{'#' * filled}{'.' * (self.width - filled)}] "
                f"{self.done}/{self.total} frames, {time.perf_counter() - self.start:.1f} s")
        if self.terminal:
            self.stream.write(f"\r{line}")
        elif (tenths := 10 * self.done // max(self.total, 1)) > self._tenths or self.done == count:
            self._tenths = tenths
            self.stream.write(f"{line}\n")
        else:
            return
        self.stream.flush()

    def finish(self) -> float:
        """End the line (if one was drawn in place); the seconds it took."""
        if self.done and self.terminal:
            self.stream.write("\n")
            self.stream.flush()
        return time.perf_counter() - self.start


def _is_terminal(stream: TextIO) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):  # no isatty, or closed
        return False


def export_lesson(lesson: Lesson, step_numbers: Sequence[int] | None = None, fps: float = DEFAULT_FPS,
                  size: tuple[int, int] = DEFAULT_MOVIE_SIZE, movie: str | Path | None = None,
                  frames_dir: str | Path | None = None, stream: TextIO | None = None,
                  hold: float = HOLD_SECONDS, captions: str = "title") -> tuple[int, float]:
    """Render the steps (default: all) to an H.264 movie and/or PNG frames; (frames, seconds).
    Progress goes to ``stream`` (default: stderr); ``hold`` and ``captions`` as the module says.

    The PNG frames are the movie's frames, each carrying its scene (reopen with ``relviz render
    --from``), the lesson and the step. H.264 (yuv420p) needs an even width and height. Both are
    written atomically (relviz.outputs): the movie to a temporary file renamed over ``movie`` once
    ffmpeg has finished it without error, the frames into a temporary folder moved into
    ``frames_dir`` once all are written; a failure or Ctrl-C leaves the previous movie and frames.
    A frame that cannot be written (a full disk) is an OSError naming the frames folder, not the movie.
    """
    from relviz.outputs import atomic_file, check_folder, check_output, held_interrupt, staged_folder
    from relviz.render.png import write_png

    fps, hold = check_fps(fps), check_hold(hold)
    if captions not in CAPTIONS:
        raise ValueError(f"captions: one of {', '.join(CAPTIONS)} (got {captions!r})")
    if movie is None and frames_dir is None:
        raise ValueError("movie: give a movie file, a frames folder, or both")
    numbers = list(step_numbers or range(1, len(lesson.steps) + 1))
    width, height = size
    if movie is not None:
        check_output(movie, MOVIE_SUFFIXES, "movie")
        if width % 2 or height % 2:
            raise ValueError(f"size: H.264 needs an even width and height (got {width}x{height})")
    if frames_dir is not None:
        check_folder(frames_dir, "frames")
    with _frames_named(frames_dir), ExitStack() as outputs:
        writer = None
        if movie is not None:
            writer = MovieWriter(outputs.enter_context(atomic_file(movie)), size, fps)
            outputs.callback(writer.release)
        folder = outputs.enter_context(staged_folder(frames_dir, FRAME_NAMES)) if frames_dir is not None else None
        bar = ProgressBar(frame_count(lesson, numbers, fps, hold), lesson.name, stream)
        try:
            for number, frame_scene, image, repeat in rendered_frames(lesson, numbers, fps, size, hold, captions):
                for _ in range(repeat):
                    if folder is not None:
                        try:
                            write_png(folder / frame_name(bar.done, bar.total), image, frame_scene,
                                      {"relviz-lesson": lesson.name, "relviz-step": str(number),
                                       "relviz-caption": step_caption(lesson, number)}, atomic=False)
                        except OSError as error:
                            raise _FrameWriteError(error) from None
                    if writer is not None:
                        writer.send(image)
                    bar.advance()
            if writer is not None:
                writer.close()
        finally:
            seconds = bar.finish()
        with held_interrupt():  # the movie and the frames are moved into place together
            outputs.close()
    return bar.done, seconds


class _Released(Exception):
    """(The feeder thread) MovieWriter.release was called: stop feeding ffmpeg."""


class _FrameWriteError(Exception):
    """An OSError writing a PNG frame, carried past the movie's atomic_file (which reports every
    OSError of its block as the movie's) to _frames_named."""

    def __init__(self, error: OSError):
        super().__init__(error)
        self.reason = error.strerror or str(error)


@contextmanager
def _frames_named(frames_dir: str | Path | None) -> Iterator[None]:
    """A frame's write error raised as an OSError naming the frames folder."""
    try:
        yield
    except _FrameWriteError as failed:
        raise OSError(f"frames: {frames_dir}: cannot write ({failed.reason})") from None


class MovieWriter:
    """H.264 (libx264, yuv420p) through the ffmpeg that imageio-ffmpeg ships (or IMAGEIO_FFMPEG_EXE):
    send (H, W, 3) uint8 frames, then close(), which fails unless ffmpeg took every frame, exited with
    status 0 and wrote a movie that is not empty.

    ffmpeg is not trusted to behave: it runs in its own process group (a Ctrl-C reaches relviz
    alone, which stops it), a thread feeds it the frames while relviz renders the next ones (the
    queue holds QUEUED_FRAMES), and one that takes no frame, or does not finish, for
    FFMPEG_TIMEOUT_S is killed with a RuntimeError saying so."""

    def __init__(self, path: str | Path, size: tuple[int, int], fps: float):
        import imageio_ffmpeg

        self.path, self.size = Path(path), size
        executable = imageio_ffmpeg.get_ffmpeg_exe()  # a RuntimeError saying how to get one if there is none
        command = [executable, "-y", "-loglevel", "error",
                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{size[0]}x{size[1]}",
                   "-r", str(Fraction(fps).limit_denominator()), "-i", "-", "-an",
                   "-c:v", "libx264", "-crf", str(MOVIE_CRF), "-pix_fmt", "yuv420p", str(self.path)]
        self._log = tempfile.TemporaryFile()
        try:
            self._process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                             stderr=self._log, start_new_session=True)
        except OSError as error:  # not the movie's fault: say which program could not run
            self._log.close()
            raise RuntimeError(f"movie: cannot run ffmpeg {executable!r} ({error.strerror or error}); "
                               "reinstall imageio-ffmpeg or point IMAGEIO_FFMPEG_EXE at an ffmpeg") from None
        self._frames: queue.Queue[bytes | None] = queue.Queue(maxsize=QUEUED_FRAMES)
        self._delivered = False  # set by the feeder once ffmpeg has taken every frame and the end
        self._released = threading.Event()  # set by release(): the feeder stops at its next frame
        self._feeder = threading.Thread(target=self._feed, name="ffmpeg frames", daemon=True)
        try:
            self._feeder.start()
        except BaseException:  # no thread (or Ctrl-C): nobody would release() this ffmpeg
            self._kill()
            self._log.close()
            raise

    def _feed(self) -> None:
        """(The feeder thread) write each queued frame to ffmpeg; at None, close its input and mark
        every frame delivered (``_delivered``)."""
        try:
            while (frame := self._next_frame()) is not None:
                self._process.stdin.write(frame)
            self._process.stdin.close()
            self._delivered = True
        except (OSError, ValueError, _Released):  # ffmpeg quit (or was killed): send() and close() say why
            pass

    def _next_frame(self) -> bytes | None:
        """(The feeder thread) the next queued frame; _Released once release() was called. It never
        waits on the queue alone: small frames are buffered by ffmpeg's stdin rather than failing
        once ffmpeg is killed, so a feeder could empty a full queue and wait for ever for the end."""
        while not self._released.is_set():
            try:
                return self._frames.get(timeout=FEEDER_POLL_S)
            except queue.Empty:
                pass
        raise _Released

    def send(self, image: np.ndarray) -> None:
        if image.shape != (self.size[1], self.size[0], 3):
            raise ValueError(f"movie: a frame of shape {image.shape} in a {self.size[0]}x{self.size[1]} movie")
        self._queue(np.ascontiguousarray(image, dtype=np.uint8).tobytes())

    def close(self) -> None:
        """Finish the movie: an OSError with ffmpeg's own last words if it failed, or if it quit (even
        with status 0) before it had taken every frame; a RuntimeError if it hung or wrote nothing."""
        self._queue(None)
        try:
            status = self._process.wait(timeout=FFMPEG_TIMEOUT_S)
        except subprocess.TimeoutExpired:
            self.release()
            raise RuntimeError(f"movie: ffmpeg did not finish the movie {FFMPEG_TIMEOUT_S:g} s after its last "
                               "frame and was stopped") from None
        self._feeder.join()
        if status != 0:
            self._log.seek(0)
            lines = self._log.read().decode(errors="replace").strip().splitlines()
            how = f"exit status {status}" if status > 0 else "killed by " + {  # Popen's status: −signal
                number.value: number.name for number in signal.Signals}.get(-status, f"signal {-status}")
            raise OSError(f"ffmpeg failed ({how}): {lines[-1] if lines else 'no message'}")
        if not self._delivered:
            raise OSError("ffmpeg quit before the last frame")
        if not self.path.is_file() or self.path.stat().st_size == 0:
            raise RuntimeError("movie: ffmpeg ended (exit status 0) without writing the movie")

    def _queue(self, frame: bytes | None) -> None:
        """Hand a frame (None: the end) to the feeder, waiting at most FFMPEG_TIMEOUT_S for room."""
        deadline = time.monotonic() + FFMPEG_TIMEOUT_S
        while self._feeder.is_alive():
            try:
                self._frames.put(frame, timeout=min(0.25, FFMPEG_TIMEOUT_S))
                return
            except queue.Full:
                if time.monotonic() > deadline:
                    self.release()
                    raise RuntimeError(f"movie: ffmpeg took no frame for {FFMPEG_TIMEOUT_S:g} s and was "
                                       "stopped") from None
        if frame is not None:  # ffmpeg quit early: close() raises with its status and message
            self.close()

    def _kill(self) -> None:
        """Kill the running ffmpeg with whatever it started (its session's process group, on POSIX: the
        ffmpeg of a wrapper script would keep the pipe open, and the feeder blocked on it), and reap it."""
        if hasattr(os, "killpg"):
            os.killpg(self._process.pid, signal.SIGKILL)  # start_new_session: the group is ffmpeg's pid
        else:
            self._process.kill()
        self._process.wait()

    def release(self) -> None:
        """Stop ffmpeg if it still runs (after a failure, a hang or Ctrl-C: the movie is discarded);
        end the feeder; free the log."""
        if self._process.poll() is None:
            self._kill()
        self._released.set()  # a feeder waiting for a frame ends; one writing fails now that ffmpeg is gone
        self._feeder.join()
        if self._process.stdin and not self._process.stdin.closed:
            try:
                self._process.stdin.close()
            except OSError:
                pass
        self._log.close()
