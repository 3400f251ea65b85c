"""``relviz bench`` and ``python -m relviz.bench``: what they print is what they measured, a window that
never reports or a movie that cannot be made does not cost the run, and the hard views' outputs are
checked before the minutes of work and written atomically, with one line where they cannot be."""

import json
import subprocess

import pytest

import relviz.bench
import numpy as np

from relviz.bench import (bench_scene, format_bench, format_hard_views, frame_benchmark, hard_view_benchmark,
                          hard_views_main, movie_benchmark, window_benchmark)
from relviz.scene import Scene
from relviz.view import View


def _small_bench(monkeypatch, views=2, harder=()):
    """The bench shrunk to seconds: `views` of HARD_VIEWS and these HARDER_VIEWS, a 40×30 window, a
    4×3 grid, two tables, one tolerance, two naive rays, one f quadrature, one timing pass."""
    names = list(relviz.bench.HARD_VIEWS)[:views]
    monkeypatch.setattr(relviz.bench, "HARD_VIEWS", {name: relviz.bench.HARD_VIEWS[name] for name in names})
    monkeypatch.setattr(relviz.bench, "HARDER_VIEWS", {name: relviz.bench.HARDER_VIEWS[name] for name in harder})
    for name, value in (("WINDOW", (40, 30)), ("GRID", (4, 3)), ("HARDEST", 2), ("TABLE_SAMPLES", (64, 512)),
                        ("NAIVE_TOLERANCES", (1e-6,)), ("NAIVE_RAYS", 2), ("QUADRATURE_F_RAYS", 1),
                        ("TIMING_REPEATS", 1), ("SUPERSAMPLES", (1,)), ("SUPERSAMPLE_REFERENCE", 2)):
        monkeypatch.setattr(relviz.bench, name, value)


@pytest.fixture()
def small_hard_views(monkeypatch):
    """hard_view_benchmark on two of the views without GL: seconds, not minutes."""
    _small_bench(monkeypatch)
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
    again = tmp_path / "again.png"  # --from-json: the same table and plot without the run
    monkeypatch.setattr(relviz.bench, "hard_view_benchmark", lambda renderer: pytest.fail("the run started"))
    assert hard_views_main(["--from-json", str(out), "--plot", str(again)]) == 0
    assert capsys.readouterr().out == printed and again.read_bytes().startswith(b"\x89PNG\r\n\x1a\n")


def test_an_output_that_cannot_be_written_after_the_run_is_one_line(small_hard_views, tmp_path, monkeypatch,
                                                                   capsys):
    """A folder on the path that is a file: NotADirectoryError's traceback after the run."""
    monkeypatch.setattr(relviz.bench, "hard_view_benchmark", small_hard_views)
    (tmp_path / "notes").write_text("a file", encoding="utf-8")
    out = tmp_path / "notes" / "hard.json"
    assert hard_views_main(["--json", str(out)]) == 2
    assert capsys.readouterr().err.strip().splitlines() == [
        f"python -m relviz.bench: error: {out}: cannot write (a folder on its path is a file); nothing was written"]


# -- the peers (issue 23) -------------------------------------------------------------------------

def _gl(width, height):
    from relviz.render.context import NoOpenGLError
    from relviz.render.gl import Renderer

    try:
        return Renderer(width, height)
    except NoOpenGLError as error:
        pytest.skip(str(error))


def test_the_integrator_peer_converges_to_the_exact_deflection_as_its_steps_grow():
    """oseiskar's method (a fixed number of leapfrog steps per pixel) is second order: each doubling of
    the steps divides its sky error by ≈ 4 on rays ≥ 0.05 rad from the edge, down to float32's floor."""
    from relviz.render.peers import PeerRenderer, integrator

    width, height = 24, 18
    view = View.from_scene(Scene.from_dict({"observer": {"motion": "static", "r": 8.0},
                                            "camera": {"look": "hole", "fov": 90.0}}))
    px, py = relviz.bench.every_pixel(width, height)
    exact = relviz.bench.trace_pixels(view, px, py, width, height)
    far = relviz.bench._from_sky(exact.origin) & (relviz.bench.edge_distance(view.observer.r, exact.psi) > 0.05)
    assert far.sum() > 100
    expected = exact.sky_direction[far] @ view.to_sky.T
    errors = []
    with _gl(width, height) as renderer:
        peers = PeerRenderer(renderer)
        for steps in (25, 50, 100, 200, 400, 800):
            got = peers.sky_directions(view, integrator(steps))[..., :3][far]
            errors.append(float(np.max(relviz.bench.angle_between(got, expected))))
    assert errors[0] > 1e-3  # 25 steps over two turns: visibly off
    for coarse, fine in zip(errors, errors[1:]):
        assert 2.5 < coarse / fine < 6.0, errors  # second order: 4
    assert errors[-1] < 3e-5, errors


def test_the_texture_peers_deflection_is_the_exact_one_at_its_nodes():
    """Bruneton's Δ(e, u) texture (the one the shader reads) against relviz's exact φ∞ (elliptic,
    float64) at every node off its ends (u = 0: the observer at infinity; u = 1: on the horizon): the
    ray of inverse impact parameter e (units r_s) seen by the static observer at r = 2/u looking out,
    sin ψ_s = u√(1 − u)/e, carried to the free-fall frame; Δ = φ∞ − δ with cot δ = √(1 − u) cot ψ_s.
    Tolerance 1e-5 rad: float32's half ulp (≤ 5e-7 at |Δ| ≤ 14) and the 3-point Gauss–Legendre
    panels' error where the integrand peaks (near-critical rays at their apsis, measured 2e-6); a
    wrong mapping or branch errs by ≥ 1e-2. (The bench measures the bilinear reading's error.)"""
    from relviz.physics.rays import sky_azimuth
    from relviz.physics.spacetime import aberrate
    from relviz.render.peers import MU, apsis, deflection_texture, texel_e2

    table = deflection_texture()
    size = table.shape[0]
    nodes = np.arange(size) / (size - 1.0)
    e2 = texel_e2(nodes)[None, :]
    y = nodes[:, None]
    c = np.sqrt(2.0 / 3.0) + np.sqrt(1.0 / 3.0)
    w = y * c - np.sqrt(2.0 / 3.0)
    u = np.where(e2 < MU, apsis(np.minimum(e2, MU)) * (1.0 - (1.0 - y) ** 2), 2.0 / 3.0 + np.sign(w) * w * w)
    u, e2 = np.broadcast_arrays(u, e2)
    inside = (u > 0.0) & (u < 1.0)
    u, e2, got = u[inside], e2[inside], table.astype(float)[inside]
    sin_s = np.minimum(u * np.sqrt(1.0 - u) / np.sqrt(e2), 1.0)
    cos_s = np.sqrt(1.0 - sin_s**2)
    r = 2.0 / u
    n_p, _ = aberrate(np.stack([cos_s, sin_s, 0 * u], -1), np.stack([np.sqrt(2.0 / r), 0 * u, 0 * u], -1))
    psi_p = np.arctan2(n_p[:, 1], n_p[:, 0])
    exact = sky_azimuth(r, psi_p) - np.arctan2(sin_s, np.sqrt(1.0 - u) * cos_s)
    assert np.all(np.isfinite(exact)) and np.ptp(exact) > 1.0  # the strong field is among the nodes
    assert np.max(np.abs(got - exact)) < 1e-5


def test_the_bench_json_has_every_gl_method_and_the_peers_rows(monkeypatch, tmp_path, capsys):
    """One table: relviz's rows and each peer's on the ordinary view and the hard views, a row that
    says why where a peer cannot draw the view (inside the horizon), relviz's place as ratios."""
    from relviz.render.peers import PEERS

    _small_bench(monkeypatch, views=3, harder=(relviz.bench.ORDINARY_VIEW,))  # r = 3 ± 1e-6, r = 1.5
    out = tmp_path / "hard.json"
    assert hard_views_main(["--json", str(out)]) == 0
    result = json.loads(out.read_text(encoding="utf-8"))
    methods = ["relviz GLSL float32", "relviz GLSL double", relviz.bench.RELVIZ_AS_DRAWN] + [
        f"{peer.name} {peer.setting}" for peer in PEERS]
    assert list(result["peers"]) == methods
    for method in methods:
        entry = result["peers"][method]
        assert entry["ordinary"]["ms"] > 0 and entry["ordinary"]["position_px"] >= 0
        assert entry["ordinary"]["origin_differs"] >= 0
    for view in result["views"]:
        assert [row["peer"] + " " + row["setting"] for row in view["peers"]] == methods[3:]
        inside = view["r"] < 2.0
        assert all(("cannot" in row) == inside for row in view["peers"])
        if inside:
            assert all("inside the horizon" in row["cannot"] for row in view["peers"])
        else:
            assert all("one_plus_z_rel" in row for row in view["peers"])
    peer = methods[-1]
    assert len(result["peers"][peer]["cannot"]) == 1 and result["peers"][peer]["hard_views_drawn"] == 2
    assert set(result["relviz_place"]) == set(methods[3:])
    assert {"ms_ratio", "position_ratio_median"} <= set(result["relviz_place"][peer]["ordinary"])
    printed = capsys.readouterr().out
    assert "relviz's place" in printed and "cannot draw: inside the horizon" in printed
