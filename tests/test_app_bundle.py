"""The one-folder app of packaging/build_app.py (PyInstaller), as a teacher without pip gets it:
built, moved to another folder (a name with a space), and run there in an environment without
relviz's virtual environment, it renders the window's opening scene, exports a movie with its own
ffmpeg and takes a screenshot of its window.

Needs PyInstaller (`pip install ".[app]"`; .ci/run installs it) and ~5 minutes on two cores to build."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from relviz.render.png import read_png_scene
from relviz.resources import resource_dir
from test_readme import check_output, is_blank
from test_release import opening_scene

ROOT = Path(__file__).resolve().parent.parent
EXE = ".exe" if os.name == "nt" else ""


@pytest.fixture(scope="module")
def app(tmp_path_factory) -> Path:
    """The app built into one folder, then moved to another; its old place removed."""
    pytest.importorskip("PyInstaller", reason="PyInstaller builds the app: pip install '.[app]'")
    built = tmp_path_factory.mktemp("built")
    done = subprocess.run([sys.executable, str(ROOT / "packaging" / "build_app.py"), "--dist", str(built / "dist"),
                           "--work", str(built / "work")], capture_output=True, text=True, timeout=1800)
    assert done.returncode == 0, (done.stdout + done.stderr)[-3000:]
    print(done.stdout.strip())  # the app's size and build time (pytest -s shows it)
    moved = tmp_path_factory.mktemp("elsewhere") / "relviz app"
    shutil.move(built / "dist" / "relviz", moved)
    shutil.rmtree(built)
    return moved


def clean_env() -> dict[str, str]:
    """This environment without its Python: no PYTHON* or VIRTUAL_ENV, no ffmpeg override, and a PATH
    without the virtual environment's bin folder (the app must bring its own Python and ffmpeg)."""
    env = {key: value for key, value in os.environ.items()
           if not key.startswith("PYTHON") and key not in ("VIRTUAL_ENV", "IMAGEIO_FFMPEG_EXE")}
    prefix = Path(sys.prefix).resolve()
    env["PATH"] = os.pathsep.join(part for part in env.get("PATH", "").split(os.pathsep)
                                  if part and not Path(part).resolve().is_relative_to(prefix))
    return env


def run_app(app: Path, launcher: str, args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    done = subprocess.run([str(app / f"{launcher}{EXE}"), *args], cwd=cwd, env=clean_env(),
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"{launcher} {' '.join(args)}: exit {done.returncode}\n{done.stderr[-2000:]}"
    return done


def test_the_app_holds_relviz_resources_its_ffmpeg_and_the_licence(app):
    internal = app / "_internal"
    for kind, package in (("shaders", "_shaders"), ("lessons", "_lessons"), ("data", "_data")):
        shipped = {path.name for path in resource_dir(kind).iterdir() if path.suffix != ".py" and path.is_file()}
        assert shipped <= {path.name for path in (internal / "relviz" / package).iterdir()}, kind
    (ffmpeg,) = (internal / "imageio_ffmpeg" / "binaries").glob("ffmpeg*")
    assert ffmpeg.suffix == ".xz"  # unpacked at the first movie (relviz.movie.ffmpeg_executable)
    assert (internal / "LICENSE").read_bytes() == (ROOT / "LICENSE").read_bytes()
    gui = ROOT / "relviz" / "gui"
    for shipped in [*gui.glob("icons/*.svg"), *gui.glob("icons/*.png"), *gui.glob("translations/*.ts")]:
        assert (internal / shipped.relative_to(ROOT)).read_bytes() == shipped.read_bytes(), shipped.name
    if sys.platform.startswith("linux"):  # the menu entry and its icon, beside the launchers (relviz.spec)
        for name in ("relviz.png", "relviz.desktop"):
            assert (app / name).read_bytes() == (ROOT / "packaging" / name).read_bytes(), name
    for ts in gui.glob("translations/relviz_*.ts"):  # the app has no lrelease: its .qm is built with it
        assert (internal / ts.relative_to(ROOT).with_suffix(".qm")).stat().st_size > 0, ts.name


def test_the_moved_app_renders_the_opening_scene(app, tmp_path):
    run_app(app, "relviz", ["render", "-o", "x.png", "--size", "64x48"], tmp_path)
    assert read_png_scene(tmp_path / "x.png").to_dict() == opening_scene().to_dict()
    check_output(tmp_path / "x.png")


def test_the_moved_app_exports_a_movie(app, tmp_path):
    run_app(app, "relviz", ["lesson", "09_radial_plunge", "--steps", "2", "--movie", "m.mp4", "--size", "64x48",
                            "--fps", "5", "--hold", "0"], tmp_path)
    check_output(tmp_path / "m.mp4")  # frames read back, none blank


@pytest.mark.skipif(not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")),
                    reason="the window needs a display (xvfb-run)")
def test_the_moved_windowed_launcher_takes_a_screenshot_of_its_window(app, tmp_path):
    done = run_app(app, "relviz-app", ["gui", "--screenshot", "s.png", "--size", "800x600"], tmp_path)
    assert "wrote s.png (800×600" in done.stdout
    with Image.open(tmp_path / "s.png") as image:
        assert image.size == (800, 600) and not is_blank(np.asarray(image.convert("RGB")))


@pytest.mark.skipif(not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")),
                    reason="the window needs a display (xvfb-run)")
def test_the_moved_app_speaks_french_from_its_own_translation(app, tmp_path):
    """The app has no lrelease: its French comes from the .qm built with it. The same scene's window in
    French differs from the English one (menus, panels) and no warning says it stayed English."""
    scene = ROOT / "examples" / "scene.toml"
    shots = {}
    for language in ("en", "fr"):
        done = run_app(app, "relviz-app", ["gui", str(scene), "--language", language, "--screenshot",
                                           f"{language}.png", "--size", "800x600"], tmp_path)
        assert "English" not in done.stderr, done.stderr
        with Image.open(tmp_path / f"{language}.png") as image:
            shots[language] = np.asarray(image.convert("L"), dtype=float)
    changed = np.abs(shots["fr"] - shots["en"]) > 40
    assert changed.mean() > 0.002, f"only {changed.mean():.2%} of the window changed in French"


@pytest.mark.skipif(os.name == "nt", reason="closes the streams with a POSIX shell")
def test_the_windowed_launcher_runs_without_standard_streams(app, tmp_path):
    """Windows starts `relviz-app` (console=False) with no stdin, stdout or stderr, as pythonw runs a
    gui-script: sys.stdout and sys.stderr are None, and relviz must still end with 0 once it has written."""
    command = 'exec "$0" render -o x.png --size 64x48 <&- >&- 2>&-'
    done = subprocess.run(["bash", "-c", command, str(app / f"relviz-app{EXE}")], cwd=tmp_path, env=clean_env(),
                          timeout=300)
    assert done.returncode == 0 and read_png_scene(tmp_path / "x.png").to_dict() == opening_scene().to_dict()


def test_the_app_is_at_most_380_mib_with_one_copy_of_its_code_and_qts_french_only(app):
    sys.path.insert(0, str(ROOT / "packaging"))
    from build_app import folder_bytes

    size = folder_bytes(app)
    print(f"the app: {size / 2**20:.0f} MiB")
    assert size <= 380 * 2**20, f"{size / 2**20:.0f} MiB"
    internal = app / "_internal"
    launchers = [app / f"relviz{EXE}", app / f"relviz-app{EXE}"]
    assert all(path.stat().st_size < 8 * 2**20 for path in launchers)  # the code is in _internal, once
    translations = {path.name for path in internal.rglob("translations/qt*.qm")}
    assert translations <= {"qtbase_fr.qm"}
    unused = [path.name for path in internal.rglob("*") if path.name.startswith(("libQt6Network", "libqwayland",
                                                                                   "libqeglfs", "libssl", "libcrypto"))]
    assert not unused, unused


def test_the_apps_notices_list_every_distribution_it_holds_with_its_licence(app):
    from importlib import metadata

    text = (app / "_internal" / "relviz" / "THIRD_PARTY_NOTICES.md").read_text(encoding="utf-8")
    owners = metadata.packages_distributions()
    held = {name for path in (app / "_internal").iterdir()
            for name in owners.get(path.name.split(".")[0].removesuffix(".py"), ()) if name != "relviz"}
    assert {"numpy", "scipy", "moderngl"} <= {name.lower() for name in held}
    for name in held:
        distribution = metadata.distribution(name)
        line = re.search(rf"^- {re.escape(distribution.metadata['Name'])} {re.escape(distribution.version)}: (.+)$",
                         text, re.MULTILINE)
        assert line and line[1].strip(), f"{name} is in the app but not in its notices"
    for part in ("## Python", "## Qt", "LGPL", "## ffmpeg", "GPL", "d3-celestial", "Mellinger"):
        assert part in text, part
