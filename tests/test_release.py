"""A release as a user elsewhere gets it: `python -m build` from a fresh clone (no deprecation
warnings), an sdist that holds what the clone holds and whose tests run unpacked, a wheel that
carries the licences, one version everywhere, and a wheel that renders in a fresh virtual
environment outside the repository with no scene file (the scene the window opens on).

Building needs the `build` package (the test extra) and a package index for the build's
setuptools; the fresh environment installs relviz's dependencies from the index too. Together they
take ~5 minutes on two cores, so they run where CI=true (.ci/run) or RELVIZ_RELEASE_TESTS=1."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tarfile
import tomllib
import venv
import zipfile
from email.parser import Parser
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import relviz
from relviz.cli import main
from relviz.teaching.lessons import DEFAULT_LESSON, DEFAULT_STEP, load_lesson
from relviz.render.png import read_png_scene
from test_readme import is_blank

ROOT = Path(__file__).resolve().parent.parent
SDIST_TESTS = ["tests/test_architecture_doc.py", "tests/physics/test_rays.py", "tests/render/test_scene.py",
               "tests/lessons/test_lessons.py", "tests/test_readme.py"]
"""The tests run again from the unpacked sdist: the docs' references, the exact rays, the scene files, the
lessons and the README (the whole suite would double CI's time; docs/install.md says what else was run)."""


def tracked_files() -> list[str]:
    """The files a fresh clone holds (git's tracked files); skip outside a git checkout."""
    try:
        listing = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: cannot tell which files a fresh clone holds")
    return [name for name in listing.decode().split("\0") if name and (ROOT / name).is_file()]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """`python -m build` run in a copy of the tracked files as they are on disk: (sdist, wheel, log)."""
    if not (os.environ.get("CI") or os.environ.get("RELVIZ_RELEASE_TESTS")):
        pytest.skip("builds and installs the release (~5 min): set RELVIZ_RELEASE_TESTS=1 (CI does)")
    pytest.importorskip("build", reason="`build` (the test extra) makes the sdist and wheel")
    clone = tmp_path_factory.mktemp("clone")
    for name in tracked_files():
        (clone / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, clone / name)
    out = tmp_path_factory.mktemp("dist")
    done = subprocess.run([sys.executable, "-m", "build", "--outdir", str(out), str(clone)],
                          capture_output=True, text=True, timeout=900)
    log = done.stdout + done.stderr
    assert done.returncode == 0, log[-3000:]
    (sdist,), (wheel,) = out.glob("*.tar.gz"), out.glob("*.whl")
    return sdist, wheel, log


def test_the_build_gives_no_deprecation_warning(built):
    """setuptools deprecates the `project.license` table (an error after 2027-02-18) and licence
    classifiers beside an SPDX expression; neither may appear."""
    _, _, log = built
    assert not re.findall(r".*[Dd]eprecat.*", log)


def test_the_sdist_holds_every_file_a_clone_holds(built):
    sdist, _, _ = built
    with tarfile.open(sdist) as archive:
        names = {name.partition("/")[2] for name in archive.getnames()}
    missing = sorted(set(tracked_files()) - names)
    assert not missing, f"{len(missing)} tracked files not in the sdist: {missing[:10]}"


def test_the_wheel_carries_the_licences_the_version_and_both_launchers(built):
    _, wheel, _ = built
    info = f"relviz-{relviz.__version__}.dist-info"
    with zipfile.ZipFile(wheel) as archive:
        metadata = Parser().parsestr(archive.read(f"{info}/METADATA").decode("utf-8"))
        assert archive.read(f"{info}/licenses/LICENSE") == (ROOT / "LICENSE").read_bytes()
        entry_points = archive.read(f"{info}/entry_points.txt").decode("utf-8")
    assert metadata["Version"] == relviz.__version__ and metadata["License-Expression"] == "MIT"
    # PEP 639: the expression alone
    assert not [c for c in metadata.get_all("Classifier") if c.startswith("License ::")]
    assert "[console_scripts]\nrelviz = relviz.cli:main" in entry_points
    assert "[gui_scripts]\nrelviz-app = relviz.cli:main" in entry_points


def test_one_version_in_the_citation_and_the_changelog():
    citation = (ROOT / "CITATION.cff").read_text(encoding="utf-8")
    assert re.search(r'^version: "(.+)"$', citation, re.MULTILINE)[1] == relviz.__version__
    assert "doi: \"10.1142/S0218271819500421\"" in citation and "arXiv:1511.06025" in citation
    first = re.search(r"^## (\S+)", (ROOT / "CHANGELOG.md").read_text(encoding="utf-8"), re.MULTILINE)
    assert first[1] == relviz.__version__
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    assert "version" not in project and project["dynamic"] == ["version"]


def test_the_sdist_tests_pass_unpacked(built, tmp_path):
    sdist, _, _ = built
    with tarfile.open(sdist) as archive:
        archive.extractall(tmp_path, filter="data")
    (unpacked,) = tmp_path.iterdir()
    env = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    where = subprocess.run([sys.executable, "-c", "import relviz; print(relviz.__file__)"], cwd=unpacked,
                           env=env, capture_output=True, text=True, check=True).stdout.strip()
    assert Path(where).is_relative_to(unpacked)  # `python -m pytest` there tests the sdist's own relviz
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *SDIST_TESTS],
                          cwd=unpacked, env=env, capture_output=True, text=True, timeout=1200)
    assert done.returncode == 0, done.stdout[-3000:]
    assert " passed" in done.stdout.splitlines()[-1]


def opening_scene():
    """The scene the window opens on (relviz.gui.app.run: the default lesson's default step, at 0 s)."""
    return load_lesson(DEFAULT_LESSON).steps[DEFAULT_STEP].scene_at(0.0)


def test_render_without_a_scene_file_renders_the_scene_the_window_opens_on(tmp_path, capsys):
    out = tmp_path / "x.png"
    assert main(["render", "-o", str(out), "--size", "64x48"]) == 0, capsys.readouterr().err
    scene = read_png_scene(out)
    assert scene.to_dict() == opening_scene().to_dict()
    assert scene.observer.r == 10.0 and scene.sky.background == "milky-way"  # README: the Milky Way from r = 10M
    with Image.open(out) as image:
        assert not is_blank(np.asarray(image.convert("RGB")))


def test_the_wheel_renders_in_a_fresh_environment_outside_the_repository(built, tmp_path):
    _, wheel, _ = built
    env_dir, work = tmp_path / "env", tmp_path / "work"
    venv.create(env_dir, with_pip=True)
    work.mkdir()
    bin_dir = env_dir / ("Scripts" if os.name == "nt" else "bin")
    install = subprocess.run([bin_dir / "python", "-m", "pip", "install", "-q", "--no-compile", str(wheel)],
                             capture_output=True, text=True, timeout=900)
    assert install.returncode == 0, install.stderr[-3000:]
    env = {key: value for key, value in os.environ.items() if key not in ("PYTHONPATH", "VIRTUAL_ENV")}
    where = subprocess.run([bin_dir / "python", "-c", "from relviz.resources import resource_dir; "
                            "print(resource_dir('shaders'))"], cwd=work, env=env, capture_output=True,
                           text=True, check=True).stdout.strip()
    assert "site-packages" in Path(where).parts  # the wheel's resources, not the checkout's
    done = subprocess.run([bin_dir / "relviz", "render", "-o", "x.png", "--size", "64x48"], cwd=work, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    assert read_png_scene(work / "x.png").to_dict() == opening_scene().to_dict()
    with Image.open(work / "x.png") as image:
        assert not is_blank(np.asarray(image.convert("RGB")))
    assert (bin_dir / "relviz-app").exists()
    env["XDG_CACHE_HOME"] = str(tmp_path / "cache")  # the French window's .qm, built by the wheel's lrelease
    qm = subprocess.run([bin_dir / "python", "-c", "from relviz.gui.i18n import compiled_translation; "
                         "print(compiled_translation('fr'))"], cwd=work, env=env, capture_output=True, text=True)
    assert qm.returncode == 0, qm.stderr[-2000:]
    assert Path(qm.stdout.strip()).is_relative_to(tmp_path / "cache") and Path(qm.stdout.strip()).stat().st_size > 0
