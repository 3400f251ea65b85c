"""What the commands leave on disk when a write fails or Ctrl-C comes: the previous movie, frames,
figures or PNG, byte for byte, one line saying so, and no success reported that did not happen."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import imageio_ffmpeg
import pytest
from PIL import Image

from relviz.cli import main
from relviz.render.png import read_png_scene

LESSON = """\
title = "Speeding up"
summary = "One animated step, flat spacetime: frames that render fast."
scene.spacetime.mass = 0.0
scene.observer = {{ motion = "uniform", speed = 0.0 }}
scene.render.supersample = 1

[[step]]
text = "To half the speed of light."
animate = {{ key = "observer.speed", from = 0.0, to = 0.5, seconds = {seconds} }}
"""


def write_lesson(folder, seconds=1.0, name="speeding_up.toml"):
    path = folder / name
    path.write_text(textwrap.dedent(LESSON.format(seconds=seconds)), encoding="utf-8")
    return path


def movie_argv(lesson, *outputs, fps=8):
    return ["lesson", str(lesson), *map(str, outputs), "--size", "16x12", "--fps", str(fps),
            "--hold", "0"]  # the frames of the motion alone (relviz.movie holds the first 1 s by default)


def leftovers(folder):
    return sorted(p.name for p in folder.rglob("*") if ".partial-" in p.name)


def one_line(capsys) -> str:
    captured = capsys.readouterr()
    lines = captured.err.replace("\r", "\n").strip().splitlines()
    assert "wrote" not in captured.out, captured.out
    return lines[-1]


@pytest.fixture()
def complete_movie(tmp_path, offscreen_gl):  # noqa: F811
    movie = tmp_path / "out.mp4"
    assert main(movie_argv(write_lesson(tmp_path), "--movie", movie)) == 0
    assert imageio_ffmpeg.count_frames_and_secs(str(movie))[0] == 9
    return movie


@pytest.fixture()
def interrupt_at_render(monkeypatch):
    """Make the n-th frame rendered from now on raise KeyboardInterrupt, as Ctrl-C would."""
    from relviz.render.gl import Renderer

    real = Renderer.render

    def arm(n):
        calls = []

        def render(self, scene):
            calls.append(scene)
            if len(calls) == n:
                raise KeyboardInterrupt
            return real(self, scene)

        monkeypatch.setattr(Renderer, "render", render)

    return arm


def run_main(argv) -> int:
    try:
        return main(argv)
    except KeyboardInterrupt:
        pytest.fail("KeyboardInterrupt escaped main()")


# -- PNGs ------------------------------------------------------------------------------------------

@pytest.mark.parametrize("command", ["render", "panel"])
def test_a_png_write_failing_midway_leaves_the_previous_png_byte_identical(tmp_path, monkeypatch, capsys, command,
                                                                           offscreen_gl):  # noqa: F811
    scene = tmp_path / "s.toml"
    scene.write_text('[observer]\nmotion = "static"\nr = 30.0\n')
    out = tmp_path / "view.png"
    assert main([command, str(scene), "-o", str(out), "--size", "32x24"]) == 0
    before = out.read_bytes()
    capsys.readouterr()

    def full_disk(image, fp, filename):  # the encoder has written part of the file when the disk fills
        fp.write(before[:100])
        raise OSError(28, "No space left on device")

    monkeypatch.setitem(Image.SAVE, "PNG", full_disk)
    assert main([command, str(scene), "-o", str(out), "--size", "32x24", "--set", "observer.r=10"]) == 2
    line = one_line(capsys)
    assert str(out) in line and "No space left on device" in line and "previous file is unchanged" in line
    assert out.read_bytes() == before
    assert leftovers(tmp_path) == []


# -- movies ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("target, says", [
    ("folder", "is a folder"),
    ("/dev/full", "not a regular file"),
    ("movie", "ending in .mp4"),
    ("s.toml/out.mp4", "a folder on its path is a file"),
    ("/sys/relviz-test.mp4", "cannot write"),  # a folder nobody may write in, not even root
])
def test_a_movie_that_cannot_be_written_is_one_line_and_no_success(tmp_path, monkeypatch, capsys, target, says,
                                                                   offscreen_gl):  # noqa: F811
    monkeypatch.chdir(tmp_path)
    (tmp_path / "folder").mkdir()
    (tmp_path / "s.toml").write_text("")
    lesson = write_lesson(tmp_path)
    before = sorted(tmp_path.rglob("*"))
    capsys.readouterr()
    assert run_main(movie_argv(lesson, "--movie", target)) == 2
    line = one_line(capsys)
    assert line.startswith("relviz lesson: error: ") and says in line and "nothing was written" in line
    assert sorted(tmp_path.rglob("*")) == before and not os.path.exists("/sys/relviz-test.mp4")


def test_ffmpeg_failing_is_reported_and_the_previous_movie_kept(complete_movie, tmp_path, monkeypatch, capsys):
    """ffmpeg reads every frame, then fails to finish the file (as on a full disk): no "wrote"."""
    fake = tmp_path / "ffmpeg"
    fake.write_text("#!/bin/sh\ncat > /dev/null\necho 'out.mp4: No space left on device' >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(fake))
    before = complete_movie.read_bytes()
    capsys.readouterr()
    assert run_main(movie_argv(write_lesson(tmp_path, 2.0), "--movie", complete_movie)) == 2
    line = one_line(capsys)
    assert "ffmpeg failed (exit status 1): out.mp4: No space left on device" in line
    assert "previous file is unchanged" in line
    assert complete_movie.read_bytes() == before and leftovers(tmp_path) == []


def test_ctrl_c_over_a_complete_movie_leaves_it(complete_movie, tmp_path, capsys, interrupt_at_render):
    before = complete_movie.read_bytes()
    capsys.readouterr()
    interrupt_at_render(5)
    assert run_main(movie_argv(write_lesson(tmp_path, 2.0), "--movie", complete_movie)) == 130
    assert one_line(capsys) == f"relviz lesson: interrupted; nothing was written ({complete_movie} is unchanged)"
    assert complete_movie.read_bytes() == before and leftovers(tmp_path) == []


def test_sigint_over_a_complete_movie_leaves_it(complete_movie, tmp_path):
    """A real SIGINT to a running `relviz lesson --movie`, as Ctrl-C in a terminal sends."""
    before = complete_movie.read_bytes()
    long_lesson = write_lesson(tmp_path, 600.0, "long.toml")  # 4801 frames: far from done when interrupted
    # SIGINT as in a terminal: a suite started in the background (`pytest &`, CI's parallel passes) hands
    # its children SIGINT ignored, and Python then keeps it ignored: the movie would run to its end.
    process = subprocess.Popen([sys.executable, "-m", "relviz", *movie_argv(long_lesson, "--movie", complete_movie)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 120
    while not leftovers(tmp_path) and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)  # a few frames into the movie
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    assert err.replace("\r", "\n").strip().splitlines()[-1] == (
        f"relviz lesson: interrupted; nothing was written ({complete_movie} is unchanged)")
    assert "wrote" not in out and "Traceback" not in err
    assert complete_movie.read_bytes() == before and leftovers(tmp_path) == []


def test_ctrl_c_during_frames_leaves_the_previous_frames(tmp_path, capsys, interrupt_at_render,
                                                         offscreen_gl):  # noqa: F811
    frames = tmp_path / "frames"
    assert main(movie_argv(write_lesson(tmp_path), "--frames", frames)) == 0
    before = {path.name: path.read_bytes() for path in frames.iterdir()}
    capsys.readouterr()
    assert read_png_scene(frames / "frame_00008.png").observer.speed == 0.5
    interrupt_at_render(4)
    assert run_main(movie_argv(write_lesson(tmp_path, 3.0), "--frames", frames)) == 130
    assert one_line(capsys) == f"relviz lesson: interrupted; nothing was written ({frames} is unchanged)"
    assert {path.name: path.read_bytes() for path in frames.iterdir()} == before
    assert leftovers(tmp_path) == []


# -- figures ---------------------------------------------------------------------------------------

def test_ctrl_c_during_figures_leaves_the_previous_set_and_says_so(tmp_path, monkeypatch, capsys,
                                                                   offscreen_gl):  # noqa: F811
    import relviz.render.png

    out = tmp_path / "figures"
    assert main(["figures", "--only", "1,2", "--size", "32x24", "--out", str(out)]) == 0
    before = {path.name: path.read_bytes() for path in out.iterdir()}
    assert sorted(before) == ["fig01.json", "fig01.png", "fig02.json", "fig02.png"]
    assert "wrote 4 files to" in capsys.readouterr().out
    real = relviz.render.png.write_png

    def written_then_interrupted(path, *args, **kwargs):  # Ctrl-C once the first figure is written
        real(path, *args, **kwargs)
        raise KeyboardInterrupt

    monkeypatch.setattr(relviz.render.png, "write_png", written_then_interrupted)
    assert run_main(["figures", "--only", "1,2", "--size", "48x36", "--out", str(out)]) == 130
    assert one_line(capsys) == f"relviz figures: interrupted; nothing was written ({out} is unchanged)"
    assert {path.name: path.read_bytes() for path in out.iterdir()} == before
    assert leftovers(tmp_path) == []
