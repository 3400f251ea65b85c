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
import os
import re
import shutil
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
    and path.name != "THIRD_PARTY_NOTICES.md"  # the app's own: generated below from what it holds
]
resources.append((str(ROOT / "LICENSE"), "."))
compiled = Path(workpath) / "translations"  # noqa: F821 (workpath: set by PyInstaller)
compiled.mkdir(parents=True, exist_ok=True)
for ts in sorted((ROOT / "relviz" / "gui" / "translations").glob("relviz_*.ts")):
    qm = compiled / ts.with_suffix(".qm").name
    subprocess.run([qt_tool("lrelease"), "-silent", str(ts), "-qm", str(qm)], check=True)
    resources.append((str(qm), "relviz/gui/translations"))  # the .ts came with relviz.gui's package data

# Qt modules and plugins relviz does not use (issue 26: 527 MiB → under 380): networking and its TLS
# and OpenSSL, Wayland and EglFS (the app runs on X11/xcb, Windows or Cocoa; on a Wayland desktop Qt
# uses XWayland), QML and Quick, and the Qt tools pyqtgraph could reach. The input contexts stay
# (dead keys and compose: a French é).
UNUSED_QT = ["PySide6.QtNetwork", "PySide6.QtQml", "PySide6.QtQuick", "PySide6.QtQuickWidgets", "PySide6.QtDBus",
             "PySide6.QtPdf", "PySide6.QtDesigner", "PySide6.QtHelp", "PySide6.QtSql", "PySide6.QtTest",
             "PySide6.QtXml", "PySide6.QtConcurrent", "PySide6.QtPrintSupport", "PySide6.QtUiTools",
             "PySide6.Qt3DCore"]  # QtOpenGL stays: the live view is a QOpenGLWindow
UNUSED_FILES = re.compile(
    r"(libQt6(Network|Qml|Quick|Wayland|EglFS|Pdf|Designer|Sql|Test|VirtualKeyboard)[^/]*$"
    r"|libQt6(WlShellIntegration|EglFsKms)[^/]*$"
    r"|/plugins/platformthemes/libqgtk3[^/]*$"  # GTK's dialogs and theme: relviz styles itself (26 MiB of GTK)
    r"|/plugins/(tls|networkinformation|wayland-[^/]*|egldeviceintegrations|sqldrivers"
    r"|qmltooling|generic)/"
    r"|/plugins/platforms/lib(qwayland|qeglfs|qlinuxfb|qminimalegl|qvnc|qvkkhrdisplay)[^/]*$"
    r"|(^|/)lib(ssl|crypto)[^/]*$"
    r"|/qml/)")
languages = [ts.stem.removeprefix("relviz_") for ts in (ROOT / "relviz" / "gui" / "translations").glob("relviz_*.ts")]
QT_TRANSLATION = re.compile(r"/translations/(qt[a-z_]*?)_([a-z]{2}(_[A-Z]{2})?)\.qm$")


def kept(entry) -> bool:
    """Whether a collected file stays in the app: not an unused Qt part, and of Qt's translations
    only qtbase's in a language relviz speaks (relviz.gui.i18n loads nothing else)."""
    name = "/" + entry[0].replace(os.sep, "/")
    if UNUSED_FILES.search(name):
        return False
    translation = QT_TRANSLATION.search(name)
    return translation is None or (translation[1] == "qtbase" and translation[2] in languages)


analysis = Analysis(  # noqa: F821 (the spec's globals)
    [str(ROOT / "packaging" / "launch.py")],
    pathex=[str(ROOT)],  # relviz from this folder (an editable install hides it from the analysis)
    datas=resources,
    # relviz imports its public names and subcommands by name at run time; glcontext picks its
    # platform's backend (x11/egl, wgl, darwin) the same way.
    hiddenimports=collect_submodules("relviz") + collect_submodules("glcontext"),
    excludes=["tkinter", "pytest", "hypothesis", "colour", "IPython", "pyqtgraph.examples", "pyqtgraph.opengl",
              "pyqtgraph.jupyter", "PIL._avif", "PIL._webp", "PIL._imagingtk", "PIL.ImageTk", *UNUSED_QT],
    # The modules as files in _internal, shared by both launchers (an archive is embedded in each:
    # the bundled Python code was stored twice, 2 × 14 MiB).
    noarchive=True,
)
analysis.binaries = [entry for entry in analysis.binaries if kept(entry)]
analysis.datas = [entry for entry in analysis.datas if kept(entry)]

# imageio-ffmpeg's ffmpeg (165 MiB, a third of the app) goes in xz-compressed (~50 MiB); relviz.movie
# unpacks it into the user's cache folder at the first movie (ffmpeg_executable).
FFMPEG = re.compile(r"(^|[/\\])imageio_ffmpeg[/\\]binaries[/\\]ffmpeg[^/\\]*$")


def packed_ffmpeg(entry):
    import lzma

    source = Path(entry[1])
    packed = compiled / f"{source.name}-{source.stat().st_size}.xz"
    if not packed.is_file():
        partial = packed.with_suffix(".partial")
        with open(source, "rb") as raw, lzma.open(partial, "wb", preset=6) as out:  # 1: 54 MiB, 6: 47 MiB
            shutil.copyfileobj(raw, out, 1 << 20)
        os.replace(partial, packed)
    return (entry[0] + ".xz", str(packed), "DATA")


def unreached_libraries(binaries):
    """On Linux, the top-level shared libraries (lib*.so*) that no kept binary needs any more (readelf's
    NEEDED, from every module, Qt library and plugin): GTK and the rest that only Qt's gtk3 theme or
    Pillow's AVIF and WebP plugins pulled in."""
    if not sys.platform.startswith("linux") or shutil.which("readelf") is None:
        return set()
    top = {Path(dest).name: dest for dest, _, _ in binaries if "/" not in dest.replace(os.sep, "/")
           and Path(dest).name.startswith("lib") and ".so" in dest}
    source = {dest: src for dest, src, _ in binaries}

    def needed(path):
        out = subprocess.run(["readelf", "-d", path], capture_output=True, text=True).stdout
        return [line.split("[", 1)[1].split("]", 1)[0] for line in out.splitlines() if "(NEEDED)" in line]

    stack = [src for dest, src, _ in binaries if dest not in top.values() or Path(dest).name.startswith("libpython")]
    reached = set()
    while stack:
        for name in needed(stack.pop()):
            if name in top and name not in reached:
                reached.add(name)
                stack.append(source[top[name]])
    return {dest for name, dest in top.items() if name not in reached and not name.startswith("libpython")}


unreached = unreached_libraries(analysis.binaries)
analysis.binaries = [entry for entry in analysis.binaries if entry[0] not in unreached]

def stripped_libpython(entry):
    """libpython without its symbol table where it has one (pyenv's: 22 → 5.5 MiB). Only libpython:
    the wheels' libraries were rewritten by auditwheel, and strip breaks them ("ELF load command
    address/offset not page-aligned")."""
    if not (sys.platform.startswith("linux") and Path(entry[0]).name.startswith("libpython") and shutil.which("strip")):
        return entry
    copy = compiled / Path(entry[0]).name
    subprocess.run(["strip", "--strip-unneeded", "-o", str(copy), entry[1]], check=True)
    return (entry[0], str(copy), entry[2])


analysis.binaries = [stripped_libpython(entry) for entry in analysis.binaries]

for toc in ("binaries", "datas"):
    setattr(analysis, toc, [packed_ffmpeg(entry) if FFMPEG.search(entry[0]) and not entry[0].endswith(".xz") else entry
                            for entry in getattr(analysis, toc)])

# The app's third-party notices (packaging/notices.py): every distribution whose modules or
# libraries it holds, with Python, Qt and ffmpeg; shown by Help ▸ About relviz.
sys.path.insert(0, str(ROOT / "packaging"))
import imageio_ffmpeg  # noqa: E402
import notices  # noqa: E402
from PySide6.QtCore import qVersion  # noqa: E402

held = [entry[0].replace(os.sep, "/").removesuffix(".py").replace("/", ".")
        for entry in [*analysis.pure, *analysis.binaries, *analysis.datas]]
ffmpeg = imageio_ffmpeg.get_ffmpeg_exe()
ffmpeg_version = subprocess.run([ffmpeg, "-version"], capture_output=True, text=True).stdout.split("\n")[0]
notices_file = compiled / "THIRD_PARTY_NOTICES.md"
notices_file.write_text(notices.notices_text(__version__, notices.bundled_distributions(held), notices.app_parts(
    qVersion(), ffmpeg_version, imageio_ffmpeg.__version__, "_internal/imageio_ffmpeg/binaries/" + Path(ffmpeg).name
    + ".xz, unpacked into the user's cache folder at the first movie")),
    encoding="utf-8")
analysis.datas.append(("relviz/THIRD_PARTY_NOTICES.md", str(notices_file), "DATA"))
pyz = PYZ(analysis.pure)  # noqa: F821


# The icon (packaging/make_icon.py draws it): the executables' on Windows, the bundle's on macOS; on
# Linux the app's folder holds relviz.png and relviz.desktop (copied below) for a menu entry.
ICON = {"win32": ROOT / "packaging" / "relviz.ico", "darwin": ROOT / "packaging" / "relviz.icns"}.get(sys.platform)


def launcher(name: str, console: bool):
    return EXE(  # noqa: F821
        pyz, analysis.scripts, [], exclude_binaries=True, name=name, console=console,
        upx=False, argv_emulation=False, icon=str(ICON) if ICON else None,
    )


app = launcher("relviz-app", console=False)  # first: the executable of the macOS bundle
command = launcher("relviz", console=True)
folder = COLLECT(app, command, analysis.binaries, analysis.datas, name="relviz", upx=False)  # noqa: F821
if sys.platform == "darwin":
    BUNDLE(folder, name="relviz.app", icon=str(ICON),  # noqa: F821
           info_plist={"NSHighResolutionCapable": True, "CFBundleShortVersionString": __version__})
elif sys.platform.startswith("linux"):  # beside the launchers: docs/install.md says where they go
    for name in ("relviz.png", "relviz.desktop"):
        shutil.copy2(ROOT / "packaging" / name, Path(DISTPATH) / "relviz" / name)  # noqa: F821 (DISTPATH)
