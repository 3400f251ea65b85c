# PyInstaller spec of the one-folder relviz app; run it with `python packaging/build_app.py`.
#
# One folder, two launchers that run the same `relviz` command (with no arguments: the window):
#   relviz-app  windowed: no console window on Windows, the executable of relviz.app on macOS;
#   relviz      a console program, for `relviz render`, `relviz lesson ... --movie` and the others.
# relviz's resources go where the wheel puts them (relviz/_shaders, relviz/_lessons, relviz/_data,
# read from pyproject's package-data, the one list of them), so relviz.resources finds them in the
# frozen app as in an installed wheel; imageio-ffmpeg's ffmpeg comes with its hook. The window's
# translations go beside relviz/gui/i18n.py with their .qm built now from the .ts (the app has no
# lrelease), not copied from the checkout.
import subprocess
import sys
import tomllib
from pathlib import Path

from PyInstaller.utils.hooks import collect_submodules

from relviz import __version__
from relviz.gui.i18n import qt_tool

ROOT = Path(SPECPATH).parent  # noqa: F821 (SPECPATH: set by PyInstaller)
setuptools_config = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]
folders = {package: setuptools_config["package-dir"].get(package, package.replace(".", "/"))
           for package in setuptools_config["package-data"]}
resources = [  # file by file, each in its own sub-folder (lessons/fr/ must not overwrite lessons/)
    (str(path), str(Path(package.replace(".", "/")) / path.parent.relative_to(ROOT / folder)))
    for package, folder in folders.items()
    for pattern in setuptools_config["package-data"][package]
    for path in sorted((ROOT / folder).glob(pattern))
    if path.suffix != ".qm"  # the window's .qm: built below from the .ts, now
]
resources.append((str(ROOT / "LICENSE"), "."))
compiled = Path(workpath) / "translations"  # noqa: F821 (workpath: set by PyInstaller)
compiled.mkdir(parents=True, exist_ok=True)
for ts in sorted((ROOT / "relviz" / "gui" / "translations").glob("relviz_*.ts")):
    qm = compiled / ts.with_suffix(".qm").name
    subprocess.run([qt_tool("lrelease"), "-silent", str(ts), "-qm", str(qm)], check=True)
    resources.append((str(qm), "relviz/gui/translations"))  # the .ts came with relviz.gui's package data

analysis = Analysis(  # noqa: F821 (the spec's globals)
    [str(ROOT / "packaging" / "launch.py")],
    pathex=[str(ROOT)],  # relviz from this folder (an editable install hides it from the analysis)
    datas=resources,
    # relviz imports its public names and subcommands by name at run time; glcontext picks its
    # platform's backend (x11/egl, wgl, darwin) the same way.
    hiddenimports=collect_submodules("relviz") + collect_submodules("glcontext"),
    excludes=["tkinter", "pytest", "hypothesis", "colour", "IPython"],
    noarchive=False,
)
pyz = PYZ(analysis.pure)  # noqa: F821


def launcher(name: str, console: bool):
    return EXE(  # noqa: F821
        pyz, analysis.scripts, [], exclude_binaries=True, name=name, console=console,
        upx=False, argv_emulation=False,
    )


app = launcher("relviz-app", console=False)  # first: the executable of the macOS bundle
command = launcher("relviz", console=True)
folder = COLLECT(app, command, analysis.binaries, analysis.datas, name="relviz", upx=False)  # noqa: F821
if sys.platform == "darwin":
    BUNDLE(folder, name="relviz.app",  # noqa: F821
           info_plist={"NSHighResolutionCapable": True, "CFBundleShortVersionString": __version__})
