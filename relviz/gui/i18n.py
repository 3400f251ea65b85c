"""The window's own words in the user's language, through Qt's translation system.

Every user-visible string in relviz/gui is written in English inside ``self.tr("…")`` (in a widget)
or ``translate("Context", "…")`` (elsewhere), with ``{name}`` placeholders filled by ``str.format``
after translation. ``pyside6-lupdate`` gathers them into ``relviz/gui/translations/relviz_<lang>.ts``
(``python -m relviz.gui.i18n update``); a translator fills the .ts (Qt Linguist or any editor); it is
built to the binary .qm Qt loads by ``pyside6-lrelease``: once, at the first start in that language,
into the user's cache folder (a pip or source install), or when the app is built
(packaging/build_app.py puts the .qm beside the .ts). Qt's own words (OK, Cancel, the file dialogs)
come from Qt's qtbase_<lang>.qm. Numbers a person reads use the language's decimal sign (``number``).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QLibraryInfo, QLocale, QStandardPaths, QTranslator

TRANSLATIONS = Path(__file__).resolve().parent / "translations"
SOURCE_LANGUAGE = "en"


def translate(context: str, text: str) -> str:
    """``text`` in the window's language (``context``: the class or module it belongs to, as in the .ts)."""
    return QCoreApplication.translate(context, text)


def window_languages() -> list[str]:
    """The languages the window speaks: English and each relviz_<lang>.ts in translations/."""
    return [SOURCE_LANGUAGE] + sorted(path.stem.removeprefix("relviz_") for path in TRANSLATIONS.glob("relviz_*.ts"))


def system_language(available: list[str]) -> str:
    """The system's language (QLocale.system(), from LANG/LC_ALL or the OS settings) where relviz has
    it, else English."""
    for name in QLocale.system().uiLanguages():
        code = name.replace("-", "_").split("_")[0].lower()
        if code in available:
            return code
    return SOURCE_LANGUAGE


def qt_tool(name: str) -> str:
    """PySide6's ``lrelease`` or ``lupdate`` (PySide6-Essentials ships them beside the package), or one
    on PATH."""
    import PySide6

    bundled = Path(PySide6.__file__).resolve().parent / (f"{name}.exe" if sys.platform == "win32" else name)
    if bundled.is_file():
        return str(bundled)
    found = shutil.which(f"pyside6-{name}") or shutil.which(name)
    if found is None:
        raise FileNotFoundError(f"{name} (from PySide6-Essentials) is not installed")
    return found


def compiled_translation(language: str) -> Path:
    """The .qm of ``language``: the one built beside its .ts (the app), or one built now from the .ts
    into the user's cache folder, named by the .ts's hash so that an edited .ts is built again."""
    source = TRANSLATIONS / f"relviz_{language}.ts"
    beside = source.with_suffix(".qm")
    if beside.is_file() and beside.stat().st_mtime >= source.stat().st_mtime:
        return beside
    digest = hashlib.sha256(source.read_bytes()).hexdigest()[:16]
    cache = Path(QStandardPaths.writableLocation(QStandardPaths.StandardLocation.GenericCacheLocation) or
                 Path.home() / ".cache") / "relviz" / "translations"
    target = cache / f"relviz_{language}-{digest}.qm"
    if not target.is_file():
        cache.mkdir(parents=True, exist_ok=True)
        partial = target.with_suffix(f".{os.getpid()}.part")
        done = subprocess.run([qt_tool("lrelease"), "-silent", str(source), "-qm", str(partial)],
                              capture_output=True, text=True)
        if done.returncode != 0 or not partial.is_file():
            raise OSError(f"lrelease could not build {source.name}: {(done.stderr or done.stdout).strip()}")
        os.replace(partial, target)
    return target


def install_translators(app: QCoreApplication, language: str) -> str:
    """Make the window speak ``language`` (one of window_languages()): relviz's translator and Qt's
    own, and the locale numbers are written in. Returns why it could not ("" when it did); the
    window then stays English. Installing again replaces the previous language."""
    for old in getattr(app, "_relviz_translators", []):
        app.removeTranslator(old)
    app._relviz_translators = []
    QLocale.setDefault(QLocale(language))
    if language == SOURCE_LANGUAGE:
        return ""
    try:
        path = compiled_translation(language)
    except OSError as error:
        QLocale.setDefault(QLocale(SOURCE_LANGUAGE))
        return str(error)
    translators = [QTranslator(app), QTranslator(app)]
    if not translators[0].load(str(path)):
        QLocale.setDefault(QLocale(SOURCE_LANGUAGE))
        return f"cannot load the translation {path}"
    translators[1].load(f"qtbase_{language}", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath))
    for translator in translators:
        if not translator.isEmpty():
            app.installTranslator(translator)
            app._relviz_translators.append(translator)
    return ""


def with_decimal_sign(text: str) -> str:
    """Numbers written with a point, in the window's decimal sign ("19.3" → "19,3" in French)."""
    point = QLocale().decimalPoint()
    return text.replace(".", point) if point != "." else text


def number(value: float, spec: str) -> str:
    """``format(value, spec)`` with the decimal sign of the window's language (19.3 → "19,3" in French)."""
    return with_decimal_sign(format(value, spec))


def refusal_text(error) -> str:
    """A scene's refusal (relviz.scene.SceneError) as the window shows it: in the window's language,
    through the one catalogue (relviz.i18n.refusal), the file it came from first where it names one."""
    from relviz.i18n import refusal

    text = refusal(error.field, error.message, QLocale().name().split("_")[0])
    return f"{error.source}: {text}" if getattr(error, "source", None) else text


def update_sources() -> None:
    """Gather the window's strings into every translations/relviz_<lang>.ts (pyside6-lupdate keeps
    what is translated and marks what vanished as obsolete)."""
    for ts in sorted(TRANSLATIONS.glob("relviz_*.ts")):
        subprocess.run([qt_tool("lupdate"), *translated_sources(), "-ts", str(ts)], check=True)


def translated_sources() -> list[str]:
    """The modules whose words the .ts holds: the window's, and every other one that speaks through
    the one catalogue (relviz.i18n: the worksheet, the command line, the scene's refusals)."""
    package = Path(__file__).resolve().parent.parent
    window = set(Path(__file__).resolve().parent.glob("*.py"))
    speaking = {path for path in package.rglob("*.py") if "from relviz.i18n import" in path.read_text(encoding="utf-8")}
    return sorted(str(path) for path in window | speaking)


if __name__ == "__main__":
    if sys.argv[1:] != ["update"]:
        sys.exit("usage: python -m relviz.gui.i18n update")
    update_sources()
