"""``relviz bench`` and ``python -m relviz.bench``: what they print is what they measured, a window that
never reports or a movie that cannot be made does not cost the run, and the hard views' outputs are
checked before the minutes of work and written atomically, with one line where they cannot be."""

import json
import subprocess

import pytest

import relviz.bench
from relviz.bench import (bench_scene, format_bench, format_hard_views, frame_benchmark, hard_view_benchmark,
                          hard_views_main, movie_benchmark, window_benchmark)


@pytest.fixture()
def small_hard_views(monkeypatch):
    """hard_view_benchmark on two of the views, two tables, one tolerance, without GL: a second, not minutes."""
    names = list(relviz.bench.HARD_VIEWS)[:2]
    monkeypatch.setattr(relviz.bench, "HARD_VIEWS", {name: relviz.bench.HARD_VIEWS[name] for name in names})
    monkeypatch.setattr(relviz.bench, "TABLE_SAMPLES", (64, 512))
    monkeypatch.setattr(relviz.bench, "NAIVE_TOLERANCES", (1e-6,))
    monkeypatch.setattr(relviz.bench, "NAIVE_RAYS", 2)
    monkeypatch.setattr(relviz.bench, "QUADRATURE_RAYS", 1)
    return lambda renderer=None: hard_view_benchmark(None)


def test_a_window_that_never_reports_is_skipped_and_the_bench_goes_on(monkeypatch):
    """subprocess.run's TimeoutExpired escaped run_bench: a traceback after every other measurement."""
    def hangs(command, **kwargs):
        raise subprocess.TimeoutExpired(command, kwargs["timeout"])

    monkeypatch.setenv("DISPLAY", ":0")
    monkeypatch.setattr(subprocess, "run", hangs)
    assert window_benchmark(frames=5) == {
        "skipped": f"the window did not report its frame rate within {relviz.bench.WINDOW_TIMEOUT_S:g} s"}


def test_a_movie_that_cannot_be_made_is_skipped_and_the_bench_goes_on(tmp_path, monkeypatch):
    """The movie's RuntimeError (no ffmpeg) ended relviz bench after its minutes of frames and views."""
    from relviz.render.gl import Renderer

    missing = tmp_path / "no-such-ffmpeg"
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(missing))
    movie = movie_benchmark()
    assert movie["lesson"] == relviz.bench.MOVIE_LESSON
    assert movie["skipped"].startswith(f"movie: cannot run ffmpeg '{missing}' (No such file or directory)")
    with Renderer(16, 16) as renderer:
        frames = [frame_benchmark(renderer, bench_scene(limit), 1) for limit in (8.0, 14.0)]
        device = renderer.device
    result = {"size": "16x16", "renderer": device, "baseline_ms_median": 1.0, "baseline_work_ms_median": 1.0,
              "frames": frames, "accuracy": [], "movie": movie}
    assert f"  movie of {movie['lesson']}: not measured: {movie['skipped']}" in format_bench(result).splitlines()


def test_the_count_of_rays_whose_origin_differs_is_printed_whole(small_hard_views):
    """A count went through the errors' .2g: 1234 rays printed as 1.2e+03."""
    result = small_hard_views()
    result["summary"]["GLSL float32"] = {"ms": 178.0, "ms_per_mray": 371.0, "position_px": 2.9, "origin_differs": 1234}
    line = next(line for line in format_hard_views(result).splitlines() if "GLSL float32" in line)
    assert line.split()[-1] == "1234"
    table = next(line for line in format_hard_views(result).splitlines() if "table 512" in line)
    assert table.split()[-1] == str(result["summary"]["table 512"]["origin_differs"])


@pytest.mark.parametrize("option, name, named", [
    ("--json", "", "json: the file name is empty"),
    ("--json", "result.txt", "json: expected a file name ending in .json"),
    ("--json", ".", "json: . is a folder"),
    ("--plot", "plot.svg", "plot: expected a file name ending in .png"),
])
def test_hard_view_outputs_are_checked_before_the_run(option, name, named, tmp_path, monkeypatch, capsys):
    """A bad --json or --plot was found by open() or savefig after the whole run: a traceback, the
    minutes of measurement lost."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(relviz.bench, "hard_view_benchmark", lambda renderer: pytest.fail("the run started"))
    assert hard_views_main([option, name]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and error[0].startswith(f"python -m relviz.bench: error: {named}")
    assert list(tmp_path.iterdir()) == []


def test_hard_views_write_strict_json_and_the_plot(small_hard_views, tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(relviz.bench, "hard_view_benchmark", small_hard_views)
    out, plot = tmp_path / "hard.json", tmp_path / "hard.png"
    assert hard_views_main(["--json", str(out), "--plot", str(plot)]) == 0
    result = json.loads(out.read_text(encoding="utf-8"), parse_constant=lambda name: pytest.fail(f"{name} in JSON"))
    assert [view["view"] for view in result["views"]] == list(relviz.bench.HARD_VIEWS)
    printed = capsys.readouterr().out
    assert all(method in printed for method in result["summary"])
    assert plot.read_bytes().startswith(b"\x89PNG\r\n\x1a\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["hard.json", "hard.png"]  # no partial files


def test_an_output_that_cannot_be_written_after_the_run_is_one_line(small_hard_views, tmp_path, monkeypatch,
                                                                   capsys):
    """A folder on the path that is a file: NotADirectoryError's traceback after the run."""
    monkeypatch.setattr(relviz.bench, "hard_view_benchmark", small_hard_views)
    (tmp_path / "notes").write_text("a file", encoding="utf-8")
    out = tmp_path / "notes" / "hard.json"
    assert hard_views_main(["--json", str(out)]) == 2
    assert capsys.readouterr().err.strip().splitlines() == [
        f"python -m relviz.bench: error: {out}: cannot write (a folder on its path is a file); nothing was written"]
