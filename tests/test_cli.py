"""The command line: relviz probe's JSON contract (SPEC §7), one-line errors naming the argument or
file, and exit 130 on Ctrl-C."""

import json
import math
import os
import struct
import subprocess
import sys
import zlib
from pathlib import Path

import numpy as np
import pytest
from PIL import Image, PngImagePlugin

from relviz.cli import main
from relviz.render.png import SCENE_KEY, read_png_scene
from relviz.scene import Scene
from relviz.physics.orbits import R_MAX, STATIC_R_MAX
from relviz.physics.spacetime import CRITICAL_IMPACT_PARAMETER as BC

KEYS = {"origin", "phi_inf_deg", "impact_parameter", "one_plus_z", "amplification", "image_order"}


def probe_json(capsys, *args):
    assert main(["probe", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_probe_runs_as_a_module_from_the_installed_package():
    out = subprocess.run([sys.executable, "-m", "relviz", "probe", "--observer", "static", "--r", "6",
                          "--look", "0", "--json"], capture_output=True, text=True, check=True).stdout
    result = json.loads(out)
    assert KEYS <= set(result)
    assert result["origin"] == "sky" and result["one_plus_z"] == pytest.approx(np.sqrt(1 - 2 / 6))


def test_probe_static_observer_closed_forms(capsys):
    """Looking away: φ∞ = 0, b = 0, 1 + z = √A, f = A; at the hole: the horizon."""
    away = probe_json(capsys, "--observer", "static", "--r", "10", "--look", "0")
    assert away["phi_inf_deg"] == 0.0 and away["image_order"] == 0 and away["impact_parameter"] == 0.0
    assert away["one_plus_z"] == pytest.approx(np.sqrt(0.8)) and away["amplification"] == pytest.approx(0.8)
    hole = probe_json(capsys, "--observer", "static", "--r", "10", "--look", "180")
    assert hole["origin"] == "horizon" and hole["phi_inf_deg"] is None
    assert probe_json(capsys, "--observer", "static", "--r", "10", "--look", "180",
                      "--spacetime", "maximal")["origin"] == "white-hole"


def test_probe_impact_parameter_of_a_static_observer(capsys):
    """A static observer sees b = r sin α/√A at angle α from the radial direction."""
    r, look = 6.0, 50.0
    result = probe_json(capsys, "--observer", "static", "--r", str(r), "--look", str(look))
    assert result["impact_parameter"] == pytest.approx(r * np.sin(np.radians(look)) / np.sqrt(1 - 2 / r), rel=1e-12)


def test_probe_inside_the_horizon_sees_the_other_universe(capsys):
    down = probe_json(capsys, "--observer", "free-fall", "--r", "1", "--look", "180", "--spacetime", "maximal")
    assert down["origin"] == "other-sky"
    assert down["one_plus_z"] == pytest.approx(np.sqrt(2) - 1)  # |E| = s − 1 for the radial ray


def test_probe_circular_orbit_around_is_measured_from_the_motion(capsys):
    ahead = probe_json(capsys, "--observer", "circular", "--r", "6", "--look", "90", "--around", "0")
    behind = probe_json(capsys, "--observer", "circular", "--r", "6", "--look", "90", "--around", "180")
    assert ahead["one_plus_z"] < 1 < behind["one_plus_z"]


def test_probe_naive_method_agrees_with_exact(capsys):
    exact = probe_json(capsys, "--observer", "free-fall", "--r", "30", "--look", "170")
    naive = probe_json(capsys, "--observer", "free-fall", "--r", "30", "--look", "170", "--method", "naive")
    assert naive["origin"] == exact["origin"] == "sky"
    assert naive["phi_inf_deg"] == pytest.approx(exact["phi_inf_deg"], abs=np.degrees(1e-6))
    assert naive["amplification"] == pytest.approx(exact["amplification"], rel=1e-4)


EDGE_30 = 180.0 - math.degrees(math.asin(BC * math.sqrt(1 - 2 / 30.0) / 30.0))  # a static observer's at r = 30


@pytest.mark.parametrize("args, closed_form", [
    (["--observer", "static", "--r", "10", "--look", "0"], 0.8),  # along the axis: f = A = 1 − 2/r
    (["--observer", "free-fall", "--r", "1", "--look", "180", "--spacetime", "maximal"], (np.sqrt(2) - 1) ** 2),
    (["--observer", "static", "--r", "30", "--look", f"{EDGE_30 - 1e-5!r}"], None),  # 1e-5° inside the edge
])
def test_probe_naive_lens_factor_on_the_axes_and_at_the_edge(capsys, args, closed_form):
    """The naive f took differences at ψ ± 2·10⁻⁴ rad: on the axes ψ = 0 and π that was "error: psi must
    lie in [0, π]", within 4·10⁻⁴ rad of the edge the stencil crossed it and f was nan."""
    exact = probe_json(capsys, *args)
    naive = probe_json(capsys, *args, "--method", "naive")
    assert naive["origin"] == exact["origin"] != "horizon"
    assert naive["amplification"] == pytest.approx(exact["amplification"], rel=1e-4)
    if closed_form is not None:
        assert naive["amplification"] == pytest.approx(closed_form, rel=1e-9)


@pytest.mark.parametrize("args, field", [
    (["--observer", "static", "--r", "1.5", "--look", "10"], "r:"),
    (["--observer", "static", "--r", "-1", "--look", "10"], "r:"),
    (["--observer", "circular", "--r", "3", "--look", "10"], "r:"),
    (["--observer", "free-fall", "--r", "0", "--look", "10"], "r:"),
    (["--observer", "static", "--r", "5", "--look", "200"], "look:"),
    (["--observer", "static", "--r", "1e8", "--look", "10", "--method", "naive"], "r:"),  # was "r_far: …"
])
def test_probe_bad_arguments_give_one_line_naming_the_argument(capsys, args, field):
    assert main(["probe", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and f"error: {field}" in err


def test_render_errors_name_the_field(capsys, tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text('[observer]\nmotion = "static"\nr = 30.0\n')
    assert main(["render", str(scene), "-o", str(tmp_path / "x.png"), "--set", "camera.fov=400"]) == 2
    assert "camera.fov" in capsys.readouterr().err
    scene.write_text("[observer\n")
    assert main(["render", str(scene), "-o", str(tmp_path / "x.png")]) == 2
    assert "s.toml" in capsys.readouterr().err


def test_grazing_ray_seen_by_the_probe_is_near_the_critical_impact_parameter(capsys):
    """Just inside Synge's edge a static observer's rays wind and have b → 3√3."""
    r = 30.0
    alpha = np.degrees(np.arcsin(BC * np.sqrt(1 - 2 / r) / r))
    result = probe_json(capsys, "--observer", "static", "--r", str(r), "--look", str(180 - alpha - 1e-6))
    assert result["origin"] == "sky" and result["image_order"] >= 2
    assert result["impact_parameter"] == pytest.approx(BC, rel=1e-6)


# -- bad inputs and outputs: one line naming the file or argument, exit 2 (issue 11) ---------------

def one_error_line(capsys) -> str:
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    assert "wrote" not in captured.out
    return lines[0]


def png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


@pytest.fixture()
def scene_file(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('[observer]\nmotion = "static"\nr = 30.0\n')
    return path


@pytest.fixture()
def bad_images(tmp_path, scene_file):
    """Files that --from cannot reopen: a decompression bomb, not a PNG, truncated, without a scene."""
    signature = b"\x89PNG\r\n\x1a\n"
    header = png_chunk(b"IHDR", struct.pack(">IIBBBBB", 100_000, 100_000, 8, 2, 0, 0, 0))
    (tmp_path / "bomb.png").write_bytes(signature + header + png_chunk(b"IDAT", zlib.compress(bytes(300_001)))
                                        + png_chunk(b"IEND", b""))
    (tmp_path / "text.png").write_bytes(b"hello, not a PNG")
    Image.new("RGB", (4, 4)).save(tmp_path / "plain.png")
    scene = Scene.from_toml(scene_file)
    info = PngImagePlugin.PngInfo()
    info.add_itxt(SCENE_KEY, scene.to_json())
    Image.new("RGB", (4, 4)).save(tmp_path / "whole.png", pnginfo=info)
    whole = (tmp_path / "whole.png").read_bytes()
    (tmp_path / "truncated.png").write_bytes(whole[:whole.index(b"iTXt") + 40])
    (tmp_path / "damaged.png").write_bytes(whole.replace(b'"static"', b'"stat1c"'))
    return tmp_path


@pytest.mark.parametrize("name, says", [
    ("bomb.png", "carries no relviz scene"),
    ("text.png", "not a PNG"),
    ("truncated.png", "truncated"),
    ("damaged.png", "CRC"),
    ("plain.png", "carries no relviz scene"),
    ("missing.png", "No such file"),
    (".", "not a regular file"),
])
def test_from_an_image_without_a_readable_scene_is_one_line_naming_it(bad_images, capsys, name, says):
    assert read_png_scene(bad_images / "whole.png").observer.r == 30.0  # the well-formed one reopens
    path = bad_images / name
    assert main(["render", "--from", str(path), "-o", str(bad_images / "out.png")]) == 2
    line = one_error_line(capsys)
    assert str(path) in line and says in line
    assert not (bad_images / "out.png").exists()


@pytest.mark.parametrize("special", ["fifo", "/dev/zero"])
@pytest.mark.parametrize("how", ["--from", "scene", "lesson"])
def test_a_fifo_or_device_as_input_is_refused_at_once(tmp_path, special, how):
    if special == "fifo":
        special = str(tmp_path / "scene.png")
        os.mkfifo(special)
    argv = {"--from": ["render", "--from", special, "-o", str(tmp_path / "x.png")],
            "scene": ["render", special, "-o", str(tmp_path / "x.png")],
            "lesson": ["lesson", special, "--movie", str(tmp_path / "x.mp4")]}[how]
    done = subprocess.run([sys.executable, "-m", "relviz", *argv], capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert done.stderr.strip().splitlines() == [f"relviz {argv[0]}: error: {special}: not a regular file "
                                                "(a folder, device or FIFO); nothing was written"]


def test_a_scene_file_and_from_together_are_refused_naming_both(scene_file, tmp_path, capsys):
    image = tmp_path / "view.png"
    assert main(["render", str(scene_file), "--from", str(image), "-o", str(tmp_path / "x.png")]) == 2
    line = one_error_line(capsys)
    assert str(scene_file) in line and str(image) in line and "not both" in line


@pytest.mark.parametrize("output, says", [
    ("folder", "is a folder"),
    ("/dev/full", "not a regular file"),
    ("view.jpg", "ending in .png"),  # a JPEG has no text chunk: the scene would be lost
    ("view", "ending in .png"),
    ("", "empty"),
])
@pytest.mark.parametrize("command", ["render", "panel"])
def test_outputs_that_cannot_carry_the_scene_are_refused_naming_the_option(scene_file, tmp_path, monkeypatch,
                                                                           capsys, command, output, says):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "folder").mkdir()
    assert main([command, str(scene_file), "-o", output, "--size", "16x12"]) == 2
    line = one_error_line(capsys)
    assert "argument -o/--output" in line and says in line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["folder", "s.toml"]


@pytest.mark.parametrize("argv, named", [
    (["bench", "--frames", "0"], "--frames"),
    (["bench", "--frames", "10000000000"], "--frames"),
    (["panel", "s.toml", "-o", "p.png", "--columns", "99999999999999999999999"], "--columns"),
    (["figures", "--only", ""], "only"),
    (["gui", "--step", "99999999999999"], "--step"),
])
def test_bad_counts_are_one_line_naming_the_argument(argv, named, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    assert named in one_error_line(capsys)
    assert list(tmp_path.iterdir()) == []


def test_probe_json_is_valid_json_with_null_where_there_is_no_value(capsys, monkeypatch):
    """JSON (RFC 8259) has no NaN: a value that is not a number is null, never the literal NaN."""
    import relviz.probe

    real = relviz.probe.probe

    def probe_without_a_value(*args):
        return {**real(*args), "phi_inf_deg": math.nan, "amplification": math.inf}

    monkeypatch.setattr(relviz.probe, "probe", probe_without_a_value)
    assert main(["probe", "--observer", "static", "--r", "6", "--look", "10", "--json"]) == 0
    result = json.loads(capsys.readouterr().out, parse_constant=lambda name: pytest.fail(f"{name} in the JSON"))
    assert result["phi_inf_deg"] is None and result["amplification"] is None
    assert result["one_plus_z"] == pytest.approx(np.sqrt(1 - 2 / 6))


@pytest.mark.parametrize("observer, r_max", [("static", STATIC_R_MAX), ("free-fall", R_MAX), ("circular", R_MAX)])
def test_probe_json_far_away_parses_strictly(capsys, observer, r_max):
    """Issue 11 item 9: at the largest r each observer takes the output is strict JSON and nearly flat
    optics (φ∞ = look and 1 + z = 1 but for the aberration and Doppler shift of a speed ≤ √(2/r));
    r = 1e154 is one line naming r. (The test asked r = 1e154 alone and took JSON or an error: since
    r was bounded its JSON half never ran.)"""
    far = probe_json(capsys, "--observer", observer, "--r", f"{r_max:g}", "--look", "90")
    speed = math.sqrt(2.0 / r_max)
    assert far["phi_inf_deg"] == pytest.approx(90.0, abs=math.degrees(2 * speed))
    assert far["one_plus_z"] == pytest.approx(1.0, abs=2 * speed)
    assert main(["probe", "--observer", observer, "--r", "1e154", "--look", "90", "--json"]) == 2
    assert capsys.readouterr().err.strip().splitlines() == [
        f"relviz probe: error: r: must be at most {r_max:g} in magnitude (got 1e+154)"]


@pytest.mark.parametrize("argv", [
    ["probe", "--observer", "static", "--r", "6", "--look", "10"],
    ["lessons"],
])
def test_ctrl_c_ends_any_command_with_one_line_and_status_130(argv, monkeypatch, capsys):
    import relviz.teaching.lessons
    import relviz.probe

    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(relviz.probe, "probe", interrupted)
    monkeypatch.setattr(relviz.teaching.lessons, "lesson_names", interrupted)
    try:
        status = main(argv)
    except KeyboardInterrupt:
        pytest.fail("KeyboardInterrupt escaped main()")
    assert status == 130
    assert capsys.readouterr().err.strip().splitlines() == [f"relviz {argv[0]}: interrupted"]


def test_a_reader_that_stops_early_ends_the_command_quietly():
    """`relviz lessons | head -1`: the pipe closes before relviz writes; no error line, status 141 (SIGPIPE)."""
    process = subprocess.Popen([sys.executable, "-m", "relviz", "lessons"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    process.stdout.close()
    assert process.wait(timeout=60) == 141
    assert process.stderr.read() == ""


@pytest.mark.parametrize("store", ["itxt", "itxt-compressed", "text", "ztxt"])
def test_the_scene_reopens_from_each_kind_of_png_text_chunk(scene_file, tmp_path, store):
    """The reader walks the chunks itself (never the pixels): every text chunk PIL can write is read."""
    scene = Scene.from_toml(scene_file).with_changes({"observer.r": "7.5"})
    info = PngImagePlugin.PngInfo()
    info.add_text("Comment", "x" * 5000)  # another keyword first
    if store.startswith("itxt"):
        info.add_itxt(SCENE_KEY, scene.to_json(), zip=store.endswith("compressed"))
    else:
        info.add_text(SCENE_KEY, scene.to_json(), zip=store == "ztxt")
    Image.new("RGB", (3, 2)).save(tmp_path / "scene.png", pnginfo=info)
    assert read_png_scene(tmp_path / "scene.png") == scene


def test_render_prints_what_this_opengl_cannot_draw_exactly_as_one_note(capsys, tmp_path, monkeypatch):
    """A context without double precision (bare GL 3.3) draws a sub-degree zoom in float32: the
    command says so in one line on stderr, once, and still writes the picture."""
    from relviz.render import glsl, passes

    EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "scene.toml"
    monkeypatch.setattr(glsl.GLSLProfile, "of", classmethod(lambda cls, ctx: cls()))
    out = tmp_path / "zoom.png"
    status = main(["render", str(EXAMPLE), "-o", str(out), "--size", "32x24", "--set", "camera.fov=0.5"])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 0 and out.is_file()
    assert err == [f"relviz render: note: {passes.FLOAT32_ZOOM_NOTICE}"]
    status = main(["render", str(EXAMPLE), "-o", str(out), "--size", "32x24", "--set", "camera.fov=5"])
    assert status == 0 and capsys.readouterr().err.strip() == ""


def test_the_window_without_a_display_is_one_line_naming_the_cause(tmp_path):
    """Qt aborted (exit 134, seven lines naming xcb-cursor) where no X11 or Wayland display is set."""
    env = {name: value for name, value in os.environ.items()
           if name not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    done = subprocess.run([sys.executable, "-m", "relviz", "gui"], capture_output=True, text=True, env=env,
                          cwd=tmp_path, timeout=120)
    assert done.returncode == 2
    assert done.stderr.splitlines() == ["relviz gui: error: no display to open the window on (DISPLAY and "
                                        "WAYLAND_DISPLAY are unset); the headless commands (render, lesson, "
                                        "figures) need none"]


def test_a_name_longer_than_the_file_system_takes_is_one_line(scene_file, tmp_path, capsys):
    """A 300-byte name gave a 51-line traceback (the check stat()ed it)."""
    assert main(["render", str(scene_file), "-o", str(tmp_path / ("v" * 296 + ".png"))]) == 2
    assert "a file name of 300 bytes (the limit is 255)" in one_error_line(capsys)
