"""The window's translations (relviz/gui/i18n.py): every string the code marks for translation has a
finished translation in every relviz_<lang>.ts (gathered again by pyside6-lupdate from the code as it
is now), the .qm is built once into the cache and again when the .ts changes, installing a language
translates and switches the decimal sign, and the system's language is the default."""

from __future__ import annotations

import shutil
import subprocess
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import pytest
from PySide6.QtCore import QLocale

from relviz.gui import i18n

GUI = Path(i18n.__file__).resolve().parent
LANGUAGES = [language for language in i18n.window_languages() if language != i18n.SOURCE_LANGUAGE]


def gathered(ts: Path, tmp_path: Path) -> ElementTree.Element:
    """The .ts as lupdate leaves it after reading relviz/gui/*.py now (new strings come in unfinished)."""
    copy = tmp_path / ts.name
    shutil.copy(ts, copy)
    subprocess.run([i18n.qt_tool("lupdate"), "-silent", *sorted(map(str, GUI.glob("*.py"))), "-ts", str(copy)],
                   check=True)
    return ElementTree.parse(copy).getroot()


@pytest.mark.parametrize("language", LANGUAGES)
def test_every_marked_string_of_the_window_is_translated(language, tmp_path):
    root = gathered(i18n.TRANSLATIONS / f"relviz_{language}.ts", tmp_path)
    live = [(context.findtext("name"), message) for context in root.iter("context")
            for message in context.iter("message")
            if message.find("translation").get("type") not in ("obsolete", "vanished")]
    assert len(live) > 50, "lupdate found almost no strings in relviz/gui"
    missing = [f"{name}: {message.findtext('source')!r}" for name, message in live
               if message.find("translation").get("type") == "unfinished" or not message.findtext("translation")]
    assert not missing, (f"{len(missing)} of {len(live)} strings untranslated in relviz_{language}.ts:\n"
                         + "\n".join(missing[:20]))


@pytest.mark.parametrize("language", LANGUAGES)
def test_the_shipped_qm_holds_every_translation_of_its_ts(language):
    """The .qm beside the .ts (in the sdist, the wheel; a start needs no lrelease and no writable
    cache) says what the .ts says: rebuild it with `python -m relviz.gui.i18n release` after an edit."""
    from PySide6.QtCore import QTranslator

    ts = i18n.TRANSLATIONS / f"relviz_{language}.ts"
    assert i18n.compiled_translation(language) == ts.with_suffix(".qm")
    translator = QTranslator()
    assert translator.load(str(ts.with_suffix(".qm")))
    messages = [(context.findtext("name"), message.findtext("source"), message.findtext("translation"))
                for context in ElementTree.parse(ts).getroot().iter("context") for message in context.iter("message")
                if message.find("translation").get("type") not in ("obsolete", "vanished", "unfinished")]
    assert len(messages) > 50
    differing = [(context, source) for context, source, translation in messages
                 if translator.translate(context, source) != translation]
    assert not differing, f"{len(differing)} of {len(messages)} differ, first {differing[:3]}"


def without_qm(tmp_path: Path, monkeypatch) -> Path:
    """The translations in a copy with no .qm beside the .ts (a language being added)."""
    copy = tmp_path / "translations"
    copy.mkdir()
    for ts in i18n.TRANSLATIONS.glob("*.ts"):
        shutil.copy(ts, copy / ts.name)
    monkeypatch.setattr(i18n, "TRANSLATIONS", copy)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    return copy


def test_a_ts_with_no_qm_is_built_once_into_the_cache_and_again_when_it_changes(tmp_path, monkeypatch):
    edited = without_qm(tmp_path, monkeypatch)
    first = i18n.compiled_translation("fr")
    assert first.is_relative_to(tmp_path / "cache") and first.stat().st_size > 0
    built = first.stat().st_mtime_ns
    assert i18n.compiled_translation("fr") == first and first.stat().st_mtime_ns == built  # not built again
    ts = edited / "relviz_fr.ts"
    ts.write_text(ts.read_text(encoding="utf-8").replace("</TS>", "<!-- edited -->\n</TS>"), encoding="utf-8")
    second = i18n.compiled_translation("fr")
    assert second != first and second.is_file()


def test_a_qm_left_empty_by_a_full_disk_is_not_put_in_place_and_one_that_will_not_load_is_rebuilt(
        tmp_path, monkeypatch):
    without_qm(tmp_path, monkeypatch)
    real_release = i18n.release

    def full_disk(source, qm):
        qm.write_bytes(b"")  # lrelease on a full disk: exit 0, a 0-byte file
    monkeypatch.setattr(i18n, "release", full_disk)
    with pytest.raises(OSError, match="disk full"):
        i18n.compiled_translation("fr")
    assert not [path for path in (tmp_path / "cache").rglob("*") if path.is_file()]  # nothing renamed into place
    monkeypatch.setattr(i18n, "release", real_release)  # the space freed
    target = i18n.compiled_translation("fr")
    assert i18n.loads(target)
    target.write_bytes(b"")  # one left by an older relviz
    assert i18n.compiled_translation("fr") == target and i18n.loads(target)


def test_installing_french_translates_and_writes_a_decimal_comma(qapp):
    source = ElementTree.parse(i18n.TRANSLATIONS / "relviz_fr.ts").getroot()
    context, message = next((context.findtext("name"), message) for context in source.iter("context")
                            for message in context.iter("message") if message.findtext("translation"))
    english, french = message.findtext("source"), message.findtext("translation")
    try:
        assert i18n.install_translators(qapp, "fr") == ""
        assert i18n.translate(context, english) == french != english
        assert i18n.number(19.3, ".1f") == "19,3" and QLocale().decimalPoint() == ","
        assert i18n.install_translators(qapp, "fr") == "" and len(qapp._relviz_translators) == 2  # replaced, not added
    finally:
        assert i18n.install_translators(qapp, "en") == ""
    assert i18n.translate(context, english) == english
    assert i18n.number(19.3, ".1f") == "19.3"


@pytest.mark.parametrize("ui_languages, expected", [
    (["fr-FR", "en-US"], "fr"), (["fr-CA"], "fr"), (["tr-TR", "fr-FR"], "fr"), (["tr-TR"], "en"), ([], "en"),
])
def test_the_default_language_is_the_first_of_the_systems_that_relviz_speaks(ui_languages, expected, monkeypatch):
    class System:
        @staticmethod
        def uiLanguages():
            return ui_languages

    class Locale:
        @staticmethod
        def system():
            return System()

    monkeypatch.setattr(i18n, "QLocale", Locale)
    assert i18n.system_language(["en", "fr"]) == expected
