"""THIRD_PARTY_NOTICES.md: what a relviz wheel or app carries that others made, each part's licence
and its full licence text, generated from what is bundled.

    python packaging/notices.py                # the wheel's: relviz/THIRD_PARTY_NOTICES.md
    (packaging/relviz.spec)                    # the app's: every distribution PyInstaller collected,
                                               #   Python, Qt (LGPL) and ffmpeg (GPL) besides

The wheel carries the third-party data in data/ (WHEEL_DATA: the star catalogue, BSD-3-Clause;
the Milky Way panorama, free to redistribute with credit); its dependencies are installed beside it
by pip and carry their own licences. The app carries those dependencies too, so its file adds every
distribution whose modules or libraries are in it (``bundled_distributions``), read from the
installed metadata. tests/test_release.py checks the wheel's file is this script's output and lists
every bundled data file; tests/test_app_bundle.py that the app's lists every distribution it holds.
Help ▸ About relviz shows the file (relviz.resources.notices_text)."""

from __future__ import annotations

import re
import sys
from collections.abc import Iterable
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
WHEEL_NOTICES = ROOT / "relviz" / "THIRD_PARTY_NOTICES.md"

WHEEL_DATA = [  # (files in data/, what they are, licence, the file with the licence or notice)
    (("stars.npz",), "the star catalogue: d3-celestial 0.7.35's stars.14.json (XHIP-based), © 2015 Olaf Frohn",
     "BSD-3-Clause", "LICENSE.d3-celestial.txt"),
    (("milkyway.png", "milkyway_temperature.npz"),
     "the all-sky Milky Way panorama by Axel Mellinger (from Debian's stellarium-data 0.22.2-1), and the "
     "temperatures relviz derived from it",
     "redistribution with credit (the author's permission)", "NOTICE.milkyway.txt"),
    (("blackbody_srgb.npz",), "the black-body colour table: relviz's numbers (MIT) from the CIE 1931 "
     "colour-matching functions as tabulated in colour-science (BSD-3-Clause)", "MIT; BSD-3-Clause", None),
]

QT_NOTICE = """Qt {qt} is used under the GNU Lesser General Public License v3 (LGPL-3.0-only), through
PySide6 and shiboken6 (the same licence). Qt's libraries are shared libraries in the app's folder
(`_internal/PySide6/Qt/lib` on Linux, `_internal/PySide6` on Windows, `Frameworks` on macOS): you may
replace them with your own build of Qt {qt} of the same configuration, and relviz uses yours. Qt's
source: https://download.qt.io/official_releases/qt/ ; PySide6's: https://code.qt.io/cgit/pyside/pyside-setup.git/ .
The LGPL's text: https://www.gnu.org/licenses/lgpl-3.0.txt (and the GPL it extends:
https://www.gnu.org/licenses/gpl-3.0.txt)."""

FFMPEG_NOTICE = """ffmpeg ({ffmpeg}), the program that writes relviz's movies, is the build shipped by
imageio-ffmpeg {imageio_ffmpeg}: it is licensed under the GNU General Public License v3 (GPL-3.0-or-later,
its build enables GPL parts such as libx264). It runs as a separate program (`{binary}` in the
app's folder). Its source: the release named above at https://ffmpeg.org/releases/ , built by
the scripts of https://github.com/imageio/imageio-binaries (whoever distributes the app passes on
this source or a written offer of it, GPL-3.0 section 6). The GPL's text:
https://www.gnu.org/licenses/gpl-3.0.txt"""

LICENCE_FILE = re.compile(r"(^|/)(LICEN[CS]E|COPYING|NOTICE|AUTHORS)[^/]*$", re.IGNORECASE)


def licence_of(distribution: metadata.Distribution) -> str:
    """A distribution's licence in one line: its SPDX expression, a short License field, or its
    classifiers' names."""
    meta = distribution.metadata
    if meta.get("License-Expression"):
        return meta["License-Expression"]
    field = (meta.get("License") or "").strip()
    if field and "\n" not in field and len(field) <= 80:
        return field
    classifiers = [c.split(" :: ")[-1] for c in meta.get_all("Classifier") or [] if c.startswith("License ::")]
    return "; ".join(classifiers) or (field.splitlines()[0][:80] if field else "see its licence text")


def licence_texts(distribution: metadata.Distribution) -> list[tuple[str, str]]:
    """(file name, text) of the licence files a distribution installed (its dist-info's licenses/,
    LICENSE, COPYING, NOTICE), or of its License field where it has none."""
    texts = []
    for file in distribution.files or ():
        name = str(file)
        if ".dist-info/" in name and LICENCE_FILE.search(name):
            try:
                texts.append((name.split(".dist-info/", 1)[1], Path(distribution.locate_file(file)).read_text(
                    encoding="utf-8", errors="replace").strip()))
            except OSError:
                continue
    field = (distribution.metadata.get("License") or "").strip()
    if not texts and "\n" in field:
        texts.append(("License (from its metadata)", field))
    return texts


def name_of(distribution: metadata.Distribution) -> str:
    return distribution.metadata["Name"]


def bundled_distributions(modules: Iterable[str]) -> list[metadata.Distribution]:
    """The installed distributions the given modules (dotted names, or top-level folders such as
    numpy.libs) come from, relviz not among them, sorted by name."""
    owners = metadata.packages_distributions()
    names = set()
    for module in modules:
        top = module.split(".")[0]
        for candidate in (top, module.split("/")[0]):
            names.update(owners.get(candidate, ()))
    names.discard("relviz")
    found = {}
    for name in names:
        try:
            distribution = metadata.distribution(name)
        except metadata.PackageNotFoundError:
            continue
        found[name_of(distribution).lower()] = distribution
    return [found[key] for key in sorted(found)]


def notices_text(version: str, distributions: Iterable[metadata.Distribution] = (), app_parts: str = "") -> str:
    """The notices: relviz's own licence, the bundled data, then (for the app) Python, Qt, ffmpeg and
    every distribution with its licence and licence texts."""
    distributions = list(distributions)
    lines = [f"# Third-party notices of relviz {version}", "",
             "relviz itself is MIT-licensed (LICENSE). It carries these parts that others made, each under "
             "its own licence.", "", "## Data (in relviz/_data)", ""]
    for files, what, licence, _ in WHEEL_DATA:
        lines.append(f"- {', '.join(files)}: {what}. Licence: {licence}.")
    for _, _, _, notice in WHEEL_DATA:
        if notice:
            lines += ["", f"### {notice}", "", "```", (ROOT / "data" / notice).read_text(encoding="utf-8").strip(),
                      "```"]
    if app_parts:
        lines += ["", app_parts.strip()]
    if distributions:
        lines += ["", "## Python distributions in the app", ""]
        lines += [f"- {name_of(d)} {d.version}: {licence_of(d)}" for d in distributions]
        for distribution in distributions:
            for file, text in licence_texts(distribution):
                lines += ["", f"### {name_of(distribution)} {distribution.version}: {file}", "", "```",
                          text.replace("```", "'''"), "```"]
    return "\n".join(lines) + "\n"


def app_parts(qt: str, ffmpeg: str, imageio_ffmpeg: str, binary: str) -> str:
    """The app's parts that are not Python distributions' code: Python itself, Qt, ffmpeg."""
    python_licence = Path(sys.base_prefix) / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / \
        "LICENSE.txt"
    text = python_licence.read_text(encoding="utf-8", errors="replace").strip() if python_licence.is_file() else \
        "https://docs.python.org/3/license.html"
    return "\n".join(["## Python", "", f"Python {sys.version.split()[0]}: PSF-2.0 (Python Software Foundation "
                      "License).", "", "```", text, "```", "", "## Qt", "", QT_NOTICE.format(qt=qt), "",
                      "## ffmpeg", "", FFMPEG_NOTICE.format(ffmpeg=ffmpeg, imageio_ffmpeg=imageio_ffmpeg,
                                                            binary=binary)])


def wheel_notices() -> str:
    from relviz import __version__

    return notices_text(__version__)


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    WHEEL_NOTICES.write_text(wheel_notices(), encoding="utf-8")
    print(f"wrote {WHEEL_NOTICES}")
