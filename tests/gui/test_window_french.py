"""The window's frame in French (issue 18, "Any language"): the menus, dialogs, status lines, the
observer and camera panels, the field controls and the plots speak French once the French
translator is installed, with no English source text left; the drop-downs show French words but
keep the scene's values; numbers a person reads have a decimal comma; every translation keeps its
source's {placeholders}. English is installed again after each test (other tests read English)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from html import escape

import pytest
from PySide6.QtWidgets import QAbstractButton, QApplication, QComboBox, QGroupBox, QLabel, QWidget

from relviz.gui.controls import CHOICE_NAMES, FIELD_DOCS, FIELD_LABELS, ChoiceControl
from relviz.gui.i18n import TRANSLATIONS, install_translators
from relviz.scene import FIELDS, Scene

from gui_helpers import LIGHT_SCENE, destroy_now

TS_FILE = TRANSLATIONS / "relviz_fr.ts"
PLACEHOLDER = re.compile(r"\{(\w*)\}")
WORD = re.compile(r"[A-Za-z]{2,}")  # a text with a word in it (not "r (M)", "1×", "E²")
MOVING = {**LIGHT_SCENE, "observer": {"motion": "free-fall", "r": 10.0}}


def ts_messages() -> list[tuple[str, str, str]]:
    """(context, source, translation) of every message of the French .ts."""
    root = ET.parse(TS_FILE).getroot()
    return [(context.findtext("name"), message.findtext("source"), message.findtext("translation") or "")
            for context in root.iter("context") for message in context.iter("message")]


@pytest.fixture
def speak(qapp):
    """``speak(language)`` installs that language's translators; English again at the end."""
    def install(language: str) -> None:
        problem = install_translators(qapp, language)
        assert problem == "", problem

    yield install
    install_translators(qapp, "en")


def frame_texts(window) -> list[tuple[str, str]]:
    """(where, text) of everything the window's frame says: menus, docks' titles, the status line,
    the observer and camera panels, the field controls of every panel, the plots, the dialogs.
    Left out: the lesson and effects panels' own words, the readouts and the look actions (another
    part of the window: tests/gui's panel tests)."""
    texts: list[tuple[str, str]] = []
    looks = set(map(id, window.viewport.look_actions))

    def menu(where: str, widget) -> None:
        for index, action in enumerate(widget.actions()):
            if id(action) in looks or action.isSeparator():
                continue
            texts.append((f"{where} > {index}", action.text()))
            if action.menu() is not None:
                menu(f"{where} > {index}", action.menu())

    menu("menu bar", window.menuBar())
    for name, dock in window.docks.items():
        texts.append((f"dock {name}", dock.windowTitle()))

    def widgets(where: str, root: QWidget) -> None:
        for index, widget in enumerate([root, *root.findChildren(QWidget)]):
            if widget.objectName() == "readout":
                continue
            place = f"{where} #{index} {type(widget).__name__}"
            if isinstance(widget, QLabel):
                texts.append((place, widget.text()))
            if isinstance(widget, QAbstractButton):
                texts.append((place, widget.text()))
            if isinstance(widget, QGroupBox):
                texts.append((place, widget.title()))
            if isinstance(widget, QComboBox):
                texts.extend((f"{place} item {item}", widget.itemText(item)) for item in range(widget.count()))
            for kind, text in (("tooltip", widget.toolTip()), ("accessible name", widget.accessibleName()),
                               ("accessible description", widget.accessibleDescription()),
                               ("window title", widget.windowTitle() if widget.isWindow() else "")):
                texts.append((f"{place} {kind}", text))

    widgets("observer", window.docks["Observer"].widget())
    for group in (window.effects_panel.spacetime, window.effects_panel.sky, window.effects_panel.display):
        for key, control in group.controls.items():
            widgets(key, control)
            texts.append((f"{key} label", group.form.labelForField(control).text()
                          if group.form.labelForField(control) is not None else ""))
    for switch in window.effects_panel.switches.values():
        texts.append((f"{switch.key} tooltip", switch.toolTip()))
    texts.append(("ray line", window.readout.text()))
    plots = window.plots
    texts += [(f"plots tab {index}", plots.tabText(index)) for index in range(plots.count())]
    for plot in (plots.deflection, plots.potential, plots.orbit):
        item = plot.getPlotItem()
        texts.append((f"{type(plot).__name__} title", item.titleLabel.text))
        texts += [(f"{type(plot).__name__} axis {side}", item.getAxis(side).labelText) for side in ("bottom", "left")]
    texts += [(f"deflection curve {name}", curve.name()) for name, curve in
              (("straight", plots.deflection.straight), *plots.deflection.curves.items())]
    widgets("presenter's notes", window.notes)
    from relviz.gui.window import KeysHelp, PanelExportDialog

    for name, dialog in (("export dialog", PanelExportDialog(window)), ("keys help", KeysHelp(window))):
        widgets(name, dialog)
        dialog.deleteLater()
    return texts


def window_texts(scene_data) -> list[tuple[str, str]]:
    """The frame's texts of a window on a scene (not shown: the texts are there once it is built)."""
    from relviz.gui.window import MainWindow

    window = MainWindow(Scene.from_dict(scene_data))
    window.notes.show_step("1", "2", "3")  # the step's words are the lesson's (lessons/fr)
    texts = frame_texts(window)
    destroy_now(window)
    return texts


def test_every_field_a_control_edits_has_its_words_and_its_doc():
    """Each field with a control (all but the title) has a name and a tooltip in FIELD_LABELS and
    FIELD_DOCS (a new field cannot stay English), the doc being the scene's own; each choice value
    has its word."""
    controlled = {key for key, spec in FIELDS.items() if not (spec.type is str and not spec.choices)}
    assert set(FIELD_LABELS) == controlled and set(FIELD_DOCS) == controlled
    assert {key: FIELD_DOCS[key] for key in controlled} == {key: FIELDS[key].doc for key in controlled}
    assert {value for spec in FIELDS.values() for value in spec.choices or ()} == set(CHOICE_NAMES)


def test_every_translation_keeps_its_placeholders():
    """str.format fills the translation: a {name} lost, renamed or added would raise or show wrong
    (that each is finished: tests/gui/test_translation_files.py)."""
    changed = [(context, source) for context, source, translation in ts_messages()
               if sorted(PLACEHOLDER.findall(translation)) != sorted(PLACEHOLDER.findall(source))]
    assert changed == []


@pytest.mark.parametrize("scene_data", [LIGHT_SCENE, MOVING], ids=["static", "free-fall"])
def test_no_english_left_in_the_french_frame(speak, scene_data):
    """The same walk of an English and a French window: every text with a word differs, but those
    whose words the .ts translates by themselves ("aberration", "longitude (°)")."""
    english = window_texts(scene_data)
    speak("fr")
    french = window_texts(scene_data)
    assert [where for where, _ in french] == [where for where, _ in english]
    same_in_french = {word for _context, source, translation in ts_messages() if translation == source
                      for word in WORD.findall(source)} | {"OK"}  # Qt's own OK is OK in French
    left = [(where, text) for (where, text), (_, french_text) in zip(english, french)
            if text == french_text and set(WORD.findall(text)) - same_in_french]
    assert left == []


def test_help_and_about_in_french(speak, light_scene):
    """Help ▸ Mouse and keys and About: no English source of the window's words is left; the keys
    are the same letters."""
    from relviz.gui.window import PRESENT_KEYS, VIEW_KEYS, MainWindow, key_name, keys_help

    english_help = keys_help()
    speak("fr")
    window = MainWindow(light_scene)
    french_help, about = keys_help(), window.about_text()
    destroy_now(window)
    translated = [(source, translation) for context, source, translation in ts_messages()
                  if context == "MainWindow" and translation != source]
    for source, _translation in translated:
        assert escape(source) not in french_help and source not in about, source
    assert "Souris" in french_help and "À propos" not in about and "trou noir de Schwarzschild" in about
    for _text, keys, *_ in (*VIEW_KEYS, *PRESENT_KEYS):
        assert f"<b>{' / '.join(escape(key_name(key)) for key in keys)}</b>" in french_help, keys
    assert "<b>Page suiv / Droite / Espace</b>" in french_help and "<b>Échap</b>" in french_help  # Qt's names
    assert "<b>P</b>" in french_help and "<b>D</b>" in french_help  # the letters stay
    assert french_help.count("<tr>") == english_help.count("<tr>")


def test_french_drop_downs_keep_the_scene_values_and_numbers_have_a_decimal_comma(speak, light_scene):
    """A French word chosen sets the English value; the static observer's energy E² = u_t² = 1 − 2/r
    = 0,8 at r = 10 is written with a decimal comma, and so are the plots' ticks and the time slider's range."""
    from relviz.gui.window import MainWindow

    speak("fr")
    window = MainWindow(light_scene)
    motion = window.observer_panel.motion.controls["observer.motion"]
    assert isinstance(motion, ChoiceControl) and motion.combo.currentText() == "statique"
    motion.combo.activated.emit(motion.combo.findText("chute libre"))
    assert window.model.scene.observer.motion == "free-fall"
    window.model.update({"observer.motion": "static", "observer.r": 10.0})
    assert motion.combo.currentText() == "statique"
    assert "E² = 0,8" in window.plots.potential.getPlotItem().titleLabel.text
    assert window.plots.potential.getPlotItem().getAxis("left").tickStrings([0.8, 1.0], 1.0, 0.2) == ["0,8", "1,0"]
    window.model.update({"observer.motion": "free-fall"})
    label = window.observer_panel.time.label.text()
    assert re.fullmatch(r"τ = 0 M   \(curseur de -?\d+,\d+ à -?\d+(,\d+)?\)", label), label
    destroy_now(window)


@pytest.mark.parametrize("language", ["en", "fr"])
def test_every_field_editor_is_reached_by_tab_with_a_name_and_a_description(speak, light_scene, language):
    """Keyboard and screen reader: each field's editor (and the time slider) takes Tab focus and has
    an accessible name (a check box: its text) and a description, in the window's language."""
    from PySide6.QtCore import Qt
    from PySide6.QtWidgets import QCheckBox, QLineEdit, QSlider

    from relviz.gui.controls import FieldControl, field_label
    from relviz.gui.window import MainWindow

    speak(language)
    window = MainWindow(light_scene)
    controls = window.findChildren(FieldControl)
    assert {control.key for control in controls} >= set(FIELD_LABELS) - {"observer.tau"}
    editors = [(control, editor) for control in controls for kind in (QLineEdit, QSlider, QComboBox, QCheckBox)
               for editor in control.findChildren(kind)]
    assert len(editors) >= len(controls)
    for control, editor in editors:
        assert editor.focusPolicy() & Qt.FocusPolicy.TabFocus, control.key
        name = editor.text() if isinstance(editor, QCheckBox) else editor.accessibleName()
        assert name and (isinstance(editor, QCheckBox) or name == field_label(control.spec)), control.key
        assert editor.accessibleDescription() == control.toolTip() and control.key in control.toolTip()
    time = window.observer_panel.time
    assert time.slider.accessibleName() == ("temps propre τ" if language == "fr" else "proper time τ")
    destroy_now(window)


@pytest.mark.parametrize("language", ["en", "fr"])
def test_a_number_typed_with_the_languages_decimal_sign_is_taken(speak, scene_model, language):
    """French: "12,5" in the r field puts the observer at r = 12.5 and the field shows "12,5" back (a
    point, as pasted from a scene file, is read too); English reads "12,5" as no number."""
    from relviz.gui.controls import NumberControl

    speak(language)
    control = NumberControl(scene_model, "observer.r")
    control.line_edit.setText("12,5")
    control.line_edit.editingFinished.emit()
    if language == "fr":
        assert scene_model.scene.observer.r == 12.5 and control.error_label.isHidden()
        scene_model.set("observer.r", 7.25)
        assert control.line_edit.text() == "7,25"
        control.line_edit.setText("6.5")
        control.line_edit.editingFinished.emit()
        assert scene_model.scene.observer.r == 6.5 and control.line_edit.text() == "6,5"
    else:
        assert scene_model.scene.observer.r == 10.0 and not control.error_label.isHidden()
    control.deleteLater()


@pytest.fixture
def scene_model(qapp, light_scene):
    from relviz.gui.model import SceneModel

    return SceneModel(light_scene)


@pytest.mark.parametrize("language", ["en", "fr"])
def test_the_keys_help_fits_the_screen_and_scrolls_to_its_last_line(qapp, speak, light_scene, language):
    """Help ▸ Mouse and keys on this screen: inside it, and every line of the list on view or reached by
    scrolling; on a 1024×768 projector it keeps below the screen's height too (in the window's font the
    list is longer than that: a message box ran off such a screen)."""
    from PySide6.QtCore import QSize

    from relviz.gui.app import style_application
    from relviz.gui.window import HELP_SCREEN_SHARE, KeysHelp, MainWindow

    style_application(qapp)
    speak(language)
    window = MainWindow(light_scene)
    help_window = KeysHelp(window)
    help_window.show()
    QApplication.processEvents()
    screen = window.screen().availableGeometry()
    assert help_window.frameGeometry().height() <= screen.height() and help_window.width() <= screen.width()
    label, area = help_window.text, help_window.area
    assert label.height() >= label.heightForWidth(label.width())  # the label itself is not cut
    assert area.viewport().height() + area.verticalScrollBar().maximum() >= label.height()
    projector = help_window.fitting_size(QSize(1024, 768))
    assert projector.height() <= HELP_SCREEN_SHARE * 768 < label.heightForWidth(label.width())
    help_window.deleteLater()
    destroy_now(window)


def test_the_status_lines_in_french(speak, light_scene, tmp_path):
    """What the status bar says after saving and opening a scene, and the frame line (a decimal comma
    in the frame rate, no-break spaces before the units)."""
    from relviz.gui.window import MainWindow

    speak("fr")
    window = MainWindow(light_scene)
    path = tmp_path / "scène.toml"
    window.save_scene(path)
    assert window.message.text() == f"Scène enregistrée dans {path}"
    assert window.open_scene(path) and window.message.text() == f"Scène ouverte\u00a0: {path}"
    assert window._frame_line(1024, 768, False, 0.5, 35.2, 28.46) == \
        "1024×768  aperçu à 50\u00a0% de la résolution  35\u00a0ms  28,5\u00a0im/s"
    destroy_now(window)
