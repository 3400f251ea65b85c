"""Movie export that does not trust its surroundings: ffmpeg that writes nothing, stops reading, is
missing or prints escapes; SIGTERM and SIGHUP; a closed stderr; frame folders shared by two runs;
long animations streamed a frame at a time; titles of several lines; Greek without system fonts;
and a progress bar that redraws in place only on a terminal."""

import io
import os
import re
import signal
import subprocess
import sys
import textwrap
import time

import imageio_ffmpeg
import numpy as np
import pytest
from PIL import ImageFont

import relviz.movie
from relviz.cli import main
from relviz.teaching.lessons import Lesson
from relviz.movie import (FRAME_NAMES, ProgressBar, burn_caption, caption_size, frame_count, frame_name,
                          step_caption, step_frames)

LESSON = '''\
title = "Speeding up"
summary = "Flat spacetime: frames that render fast."

[scene]
spacetime = {{ mass = 0.0 }}
observer = {{ motion = "uniform", speed = 0.0 }}
render = {{ supersample = 1 }}

[[step]]
title = {title}
text = "At rest."

[[step]]
text = "To half the speed of light."

[step.animate]
key = "observer.speed"
from = 0.0
to = 0.5
seconds = {seconds}
'''


def write_lesson(folder, seconds=1.0, name="speeding_up.toml", title='"At rest"'):
    path = folder / name
    path.write_text(textwrap.dedent(LESSON.format(seconds=seconds, title=title)), encoding="utf-8")
    return path


def movie_argv(lesson, *outputs, size="16x12"):
    return ["lesson", str(lesson), *map(str, outputs), "--size", size, "--fps", "8", "--hold", "0"]


def leftovers(folder):
    return sorted(p.name for p in folder.rglob("*") if ".partial-" in p.name)


def fake_ffmpeg(folder, script: str):
    """An ffmpeg stand-in (IMAGEIO_FFMPEG_EXE) that writes its process id to ffmpeg.pid first."""
    fake = folder / "ffmpeg"
    fake.write_text(f"#!/bin/sh\necho $$ > {folder / 'ffmpeg.pid'}\n{script}\n")
    fake.chmod(0o755)
    return fake


def wait_until_running(pid_file) -> None:
    """Wait (up to a minute) until the fake ffmpeg has started and written its process id."""
    deadline = time.monotonic() + 60
    while not (pid_file.exists() and pid_file.read_text().strip()) and time.monotonic() < deadline:
        time.sleep(0.01)


def gone(pid_file) -> bool:
    pid = int(pid_file.read_text())
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    return False


@pytest.fixture()
def previous_movie(tmp_path):
    movie = tmp_path / "out.mp4"
    movie.write_bytes(b"the previous movie")
    return movie


# -- ffmpeg is not trusted ---------------------------------------------------------------------------

def test_ffmpeg_that_exits_0_without_writing_keeps_the_previous_movie(tmp_path, monkeypatch, capsys,
                                                                      previous_movie, offscreen_gl):  # noqa: F811
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(fake_ffmpeg(tmp_path, "cat > /dev/null\nexit 0")))
    assert main(movie_argv(write_lesson(tmp_path), "--movie", previous_movie)) == 2
    err = capsys.readouterr().err
    assert "ffmpeg ended (exit status 0) without writing the movie" in err and f"{previous_movie} is unchanged" in err
    assert previous_movie.read_bytes() == b"the previous movie" and leftovers(tmp_path) == []


def test_ffmpeg_that_stops_reading_is_stopped_after_the_timeout(tmp_path, monkeypatch, capsys, previous_movie,
                                                                 offscreen_gl):  # noqa: F811
    """relviz waited forever on a full pipe (and ffmpeg outlived it)."""
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(fake_ffmpeg(tmp_path, "exec sleep 600")))
    monkeypatch.setattr(relviz.movie, "FFMPEG_TIMEOUT_S", 1.0)
    assert main(movie_argv(write_lesson(tmp_path), "--movie", previous_movie, size="320x240")) == 2
    assert "ffmpeg took no frame for 1 s and was stopped" in capsys.readouterr().err
    assert gone(tmp_path / "ffmpeg.pid")
    assert previous_movie.read_bytes() == b"the previous movie" and leftovers(tmp_path) == []


def test_ffmpeg_that_quits_with_status_0_before_the_last_frame_keeps_the_previous_movie(
        tmp_path, monkeypatch, capsys, previous_movie, offscreen_gl):  # noqa: F811
    """The feeder swallowed the broken pipe of the last frames and close() asked only for ffmpeg's
    status and a non-empty file: 24 of 25 frames were committed as the movie, "wrote … 25 frames"."""
    lesson = write_lesson(tmp_path)
    frames, frame_bytes = frame_count(Lesson.load(lesson), [1, 2], 8.0, 0.0), 320 * 240 * 3  # > a pipe's buffer
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(fake_ffmpeg(
        tmp_path, f'head -c {(frames - 1) * frame_bytes} > /dev/null; for last; do :; done; echo movie > "$last"')))
    assert main(movie_argv(lesson, "--movie", previous_movie, size="320x240")) == 2
    err = capsys.readouterr().err
    assert f"{previous_movie}: cannot write (ffmpeg quit before the last frame); the previous file is unchanged" in err
    assert previous_movie.read_bytes() == b"the previous movie" and leftovers(tmp_path) == []


def test_ffmpeg_is_stopped_when_its_feeder_thread_cannot_start(tmp_path, monkeypatch, capsys, previous_movie,
                                                               offscreen_gl):  # noqa: F811
    """MovieWriter ran ffmpeg, then failed to start the feeder before export_lesson could register
    its release(): the ffmpeg, in its own session, outlived relviz."""
    import threading

    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(fake_ffmpeg(tmp_path, "exec sleep 600")))
    pid_file = tmp_path / "ffmpeg.pid"

    def cannot_start(thread):
        wait_until_running(pid_file)
        raise RuntimeError("can't start new thread")

    monkeypatch.setattr(threading.Thread, "start", cannot_start)
    assert main(movie_argv(write_lesson(tmp_path), "--movie", previous_movie)) == 2
    assert "can't start new thread" in capsys.readouterr().err
    assert gone(pid_file)
    assert previous_movie.read_bytes() == b"the previous movie" and leftovers(tmp_path) == []


def test_release_ends_a_feeder_that_buffered_the_queued_frames(tmp_path, monkeypatch):
    """Ctrl-C with the queue full (issue 26): release() killed ffmpeg and found no room for the end
    marker; the feeder's small writes went into stdin's buffer without an error, it emptied the
    queue and waited for ever for a frame, and release() for it."""
    import threading

    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(fake_ffmpeg(tmp_path, "exec sleep 600")))
    writer = relviz.movie.MovieWriter(tmp_path / "out.mp4", (16, 12), 8.0)
    wait_until_running(tmp_path / "ffmpeg.pid")  # else release() may kill it before it writes its id
    stdin, writing, may_write = writer._process.stdin, threading.Event(), threading.Event()

    class HeldStdin:  # the feeder is held in its first write until release() waits for it
        closed = property(lambda self: stdin.closed)

        def write(self, data):
            writing.set()
            may_write.wait()
            return stdin.write(data)

        def close(self):
            stdin.close()

    writer._process.stdin = HeldStdin()
    join = writer._feeder.join
    monkeypatch.setattr(writer._feeder, "join", lambda *args: (may_write.set(), join(*args)))
    frame = np.zeros((12, 16, 3), np.uint8)
    writer.send(frame)
    assert writing.wait(30)
    for _ in range(relviz.movie.QUEUED_FRAMES):
        writer.send(frame)
    releasing = threading.Thread(target=writer.release, daemon=True)
    releasing.start()
    releasing.join(10)
    assert not releasing.is_alive(), "release() waits for ever on the feeder"
    assert not writer._feeder.is_alive() and gone(tmp_path / "ffmpeg.pid")


def test_ffmpeg_killed_by_a_signal_is_said_so(tmp_path, monkeypatch, capsys, previous_movie,
                                              offscreen_gl):  # noqa: F811
    """Popen's status of a killed ffmpeg is minus the signal: the error read "exit status -9"."""
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(fake_ffmpeg(tmp_path, "head -c 1000 > /dev/null; kill -KILL $$")))
    assert main(movie_argv(write_lesson(tmp_path), "--movie", previous_movie)) == 2
    assert (f"{previous_movie}: cannot write (ffmpeg failed (killed by SIGKILL): no message); the previous file is "
            "unchanged") in capsys.readouterr().err
    assert previous_movie.read_bytes() == b"the previous movie" and leftovers(tmp_path) == []


def test_a_wrapper_ffmpeg_that_stops_reading_is_stopped_with_what_it_started(tmp_path, previous_movie,
                                                                            offscreen_gl):  # noqa: F811
    """An ffmpeg that is a script running the real one (not exec'd): the kill stopped the script, its
    child kept the pipe open, the feeder stayed blocked on it and relviz waited forever."""
    child = tmp_path / "child.pid"
    env = {**os.environ, "IMAGEIO_FFMPEG_EXE": str(fake_ffmpeg(tmp_path, f"sh -c 'echo $$ > {child}; exec sleep 600'"))}
    quick = ("import sys, relviz.movie, relviz.cli; relviz.movie.FFMPEG_TIMEOUT_S = 1.0; "
             "sys.exit(relviz.cli.main(sys.argv[1:]))")
    done = subprocess.run([sys.executable, "-c", quick, *movie_argv(write_lesson(tmp_path), "--movie", previous_movie,
                                                                    size="320x240")],
                          capture_output=True, text=True, env=env, timeout=120)
    assert done.returncode == 2 and "ffmpeg took no frame for 1 s and was stopped" in done.stderr
    deadline = time.monotonic() + 30  # the killed child is reaped by whoever adopted it
    while not gone(child) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert gone(tmp_path / "ffmpeg.pid") and gone(child)
    assert previous_movie.read_bytes() == b"the previous movie" and leftovers(tmp_path) == []


def test_a_missing_ffmpeg_is_named_as_the_problem_not_the_movie(tmp_path, monkeypatch, capsys, previous_movie):
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(tmp_path / "no-such-ffmpeg"))
    assert main(movie_argv(write_lesson(tmp_path), "--movie", previous_movie)) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"relviz lesson: error: movie: cannot run ffmpeg '{tmp_path / 'no-such-ffmpeg'}' "
                          "(No such file or directory)")
    assert f"{previous_movie}: cannot write" not in err and previous_movie.read_bytes() == b"the previous movie"


def test_ffmpegs_message_is_shown_escaped_on_one_line(tmp_path, monkeypatch, capsys, previous_movie,
                                                      offscreen_gl):  # noqa: F811
    """ffmpeg quotes the file names it was given: its last words may carry a shared file's escapes."""
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(fake_ffmpeg(
        tmp_path, r"cat > /dev/null; printf 'bad \033]0;pwned\007\033[2J name\n' >&2; exit 1")))
    assert main(movie_argv(write_lesson(tmp_path), "--movie", previous_movie)) == 2
    lines = capsys.readouterr().err.replace("\r", "\n").strip().splitlines()
    assert lines[-1].isprintable() and r"bad \x1b]0;pwned\x07\x1b[2J name" in lines[-1]


# -- signals and closed streams ------------------------------------------------------------------------

@pytest.mark.parametrize("ending", ["SIGTERM", "SIGHUP"])
def test_sigterm_and_sighup_remove_the_partial_movie_and_stop_ffmpeg(tmp_path, previous_movie, ending):
    env = {**os.environ, "IMAGEIO_FFMPEG_EXE": str(fake_ffmpeg(tmp_path, "exec sleep 600"))}
    process = subprocess.Popen([sys.executable, "-m", "relviz", *movie_argv(write_lesson(tmp_path), "--movie",
                                                                            previous_movie, size="320x240")],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    deadline = time.monotonic() + 120
    while not (leftovers(tmp_path) and (tmp_path / "ffmpeg.pid").exists()) and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)  # some frames in
    process.send_signal(getattr(signal, ending))
    out, err = process.communicate(timeout=60)
    assert process.returncode == 128 + getattr(signal, ending), err
    assert err.replace("\r", "\n").strip().splitlines()[-1] == (
        f"relviz lesson: ended by {ending}; nothing was written ({previous_movie} is unchanged)")
    assert leftovers(tmp_path) == [] and gone(tmp_path / "ffmpeg.pid")
    assert previous_movie.read_bytes() == b"the previous movie"


def test_a_movie_exports_with_stderr_closed(tmp_path, offscreen_gl):  # noqa: F811
    movie = tmp_path / "out.mp4"
    argv = " ".join(movie_argv(write_lesson(tmp_path), "--movie", movie))
    done = subprocess.run(["sh", "-c", f"exec {sys.executable} -m relviz {argv} 2>&-"], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0 and done.stdout.startswith(f"wrote {movie}: ")
    lesson = Lesson.load(tmp_path / "speeding_up.toml")
    assert imageio_ffmpeg.count_frames_and_secs(str(movie))[0] == frame_count(lesson, [1, 2], 8.0, 0.0)


# -- frames --------------------------------------------------------------------------------------------

def test_a_shorter_export_into_a_frames_folder_leaves_no_stale_frames(tmp_path, capsys, offscreen_gl):  # noqa: F811
    lesson_path = write_lesson(tmp_path)
    frames = tmp_path / "frames"
    assert main(movie_argv(lesson_path, "--frames", frames)) == 0
    assert main(movie_argv(lesson_path, "--frames", frames, "--steps", "1")) == 0
    expected = frame_count(Lesson.load(lesson_path), [1], 8.0, 0.0)
    assert sorted(p.name for p in frames.iterdir()) == [f"frame_{index:05d}.png" for index in range(expected)]


def test_a_full_disk_under_the_frames_is_named_as_the_frames_not_the_movie(tmp_path, monkeypatch, capsys,
                                                                           previous_movie, offscreen_gl):  # noqa: F811
    """The movie's atomic_file took the frame's OSError for its own: "out.mp4: cannot write (No space
    left on device); the previous file is unchanged", and the frames folder went unnamed."""
    import errno

    import relviz.render.png

    frames = tmp_path / "frames"
    frames.mkdir()
    (frames / "frame_00000.png").write_bytes(b"the previous frame")
    real, written = relviz.render.png.write_png, []

    def disk_fills(path, *args, **kwargs):
        if len(written) == 3:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))
        written.append(path)
        return real(path, *args, **kwargs)

    monkeypatch.setattr(relviz.render.png, "write_png", disk_fills)
    assert main(movie_argv(write_lesson(tmp_path), "--movie", previous_movie, "--frames", frames)) == 2
    assert capsys.readouterr().err.strip().splitlines()[-1] == (
        f"relviz lesson: error: frames: {frames}: cannot write (No space left on device); nothing was written "
        f"({previous_movie} is unchanged, {frames} is unchanged)")
    assert previous_movie.read_bytes() == b"the previous movie" and leftovers(tmp_path) == []
    assert [p.name for p in frames.iterdir()] == ["frame_00000.png"]


def test_frame_names_sort_in_frame_order_past_99999_frames(tmp_path):
    """A 600 s step at 240 fps has 144 001 frames: frame_99999.png was followed by frame_100000.png,
    which sorts before frame_10001.png, and FRAME_NAMES (five digits) left such frames behind as stale."""
    lesson = Lesson.load(write_lesson(tmp_path, seconds=600.0))
    total = frame_count(lesson, [1, 2], 240.0, 0.0)
    assert total > 100_000
    names = [frame_name(index, total) for index in (0, 9, 10_000, 10_001, 99_999, 100_000, total - 1)]
    assert sorted(names) == names and all(re.fullmatch(FRAME_NAMES, name) for name in names)
    assert frame_name(24, 25) == "frame_00024.png" and re.fullmatch(FRAME_NAMES, "frame_100000.png")


# -- bounded work, captions, fonts, progress -----------------------------------------------------------

def test_a_steps_scenes_are_built_one_at_a_time(tmp_path, monkeypatch):
    """Export built every frame's scene before drawing the first (14 401 scenes for a 600 s step)."""
    step = Lesson.load(write_lesson(tmp_path, seconds=600.0)).steps[1]
    built = []
    real = type(step).scene_at
    monkeypatch.setattr(type(step), "scene_at", lambda self, t: built.append(t) or real(self, t))
    frames = step_frames(step, 24.0, 0.0)
    first_scene, repeat = next(iter(frames))
    assert built == [0.0] and repeat == 1 and first_scene.observer.speed == 0.0


def test_a_title_of_several_lines_is_one_caption_line(tmp_path):
    """Pillow cannot anchor text of several lines: export failed with "can't measure length of multiline text"."""
    lesson = Lesson.load(write_lesson(tmp_path, title='"""Two lines\nof title"""'))
    caption = step_caption(lesson, 1)
    assert caption == "Step 1 of 2: Two lines of title"
    image = burn_caption(np.zeros((240, 320, 3), np.uint8), caption, caption_size([caption], 320, 240))
    assert image[:26].max() > 200 and image[26:].max() == 0  # the yellow caption, in the band only


def test_greek_captions_have_their_glyphs_without_system_fonts(monkeypatch):
    """Where DejaVu is not installed (Windows, macOS) Pillow's fallback font drew φ and ψ as the same empty box."""
    truetype = ImageFont.truetype

    def without_system_fonts(font, *args, **kwargs):
        if isinstance(font, (str, os.PathLike)) and not os.path.isabs(font):  # a name looked up in the system
            raise OSError("cannot open resource")
        return truetype(font, *args, **kwargs)

    monkeypatch.setattr(ImageFont, "truetype", without_system_fonts)
    blank = np.zeros((120, 160, 3), np.uint8)
    phi, psi, box = (burn_caption(blank, text, 12) for text in ("φ", "ψ", "\ue000"))  # \ue000: no glyph anywhere
    assert not np.array_equal(phi, psi) and not np.array_equal(phi, box)


def test_the_progress_bar_redraws_in_place_only_on_a_terminal():
    log = io.StringIO()
    bar = ProgressBar(95, "lesson", log)
    for _ in range(95):
        bar.advance()
    bar.finish()
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue() and 2 <= len(lines) <= 11
    assert lines[-1].startswith("lesson [" + "#" * 30 + "] 95/95 frames")

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    terminal = Terminal()
    bar = ProgressBar(3, "lesson", terminal)
    for _ in range(3):
        bar.advance()
    bar.finish()
    assert terminal.getvalue().count("\r") == 3 and "] 3/3 frames" in terminal.getvalue()
    assert terminal.getvalue().endswith(" s\n")


@pytest.mark.parametrize("seconds", ["600.001", "1e8", "1e300"])
def test_an_animation_longer_than_the_bound_is_refused_naming_its_field(tmp_path, capsys, seconds):
    """1e8 s ran past a minute before the first frame; 1e300 s ended in MemoryError."""
    lesson = write_lesson(tmp_path, seconds=seconds)
    assert main(movie_argv(lesson, "--frames", tmp_path / "frames")) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "step 2: animate.seconds: expected a positive number of at most 600 seconds" in err
    assert not (tmp_path / "frames").exists()
    assert Lesson.load(write_lesson(tmp_path, seconds=600.0)).steps[1].animation.seconds == 600.0
