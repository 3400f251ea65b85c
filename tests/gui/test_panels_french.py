"""The lesson panel, the effects panel, the readouts, the view's overlays and its screen-reader
description in French: every text they show or speak differs from the English window's in the same
state, unless the .ts gives French the same words ("Aberration", "Questions (2)"); numbers a person
reads take a decimal comma, and a numeric answer typed with one is read.

The English and French windows are walked in the same order (the same widgets), text by text."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ElementTree

import pytest
from PySide6.QtGui import QAction, QTextDocument
from PySide6.QtWidgets import QAbstractButton, QComboBox, QGroupBox, QLabel, QLineEdit, QTabWidget, QWidget

from gui_helpers import destroy_now, image_array
from relviz.gui import i18n
from relviz.gui.app import style_application
from relviz.gui.controls import FieldControl, FieldGroup
from relviz.gui.effects_panel import EFFECT_NAMES
from relviz.gui.lesson_panel import TRANSLATED_VERDICTS, QuestionBox, shipped_lesson, translated_lesson
from relviz.gui.overlay import EFFECT_WORDS, SKY_NAMES, curve_text, effect_words, image_text, scale_text
from relviz.gui.readout import observer_readouts, probe_pixel
from relviz.sky.named import CURVES, SKY_PLACES
from relviz.teaching.questions import NO_BREAK, VERDICT_WORDS
from relviz.render.panel import EFFECT_LABELS
from relviz.gui.window import MainWindow

from test_layout import sized_window, speaking  # noqa: F401 (fixtures)


def ts_messages(path=None) -> list[tuple[str, str | None]]:
    """(source, translation) of every message of a .ts (None where it is not translated)."""
    root = ElementTree.parse(path or i18n.TRANSLATIONS / "relviz_fr.ts").getroot()
    found = []
    for message in root.iter("message"):
        translation = message.find("translation")
        done = translation.get("type") not in ("unfinished", "vanished", "obsolete") and translation.text
        found.append((message.find("source").text, translation.text if done else None))
    return found


def same_in_french() -> list[re.Pattern]:
    """The messages French says with the English words, as patterns ({name}: any text)."""
    return [re.compile(".+".join(re.escape(part) for part in re.split(r"\{\w+\}", source)))
            for source, french in ts_messages() if french == source]


def english_left(english: list[tuple[str, str]], french: list[tuple[str, str]]) -> list[str]:
    """The texts shown the same in both windows that French should say otherwise: those with words
    (letters), once the numbers and marks at their ends are set aside, that no same-in-French
    message of the .ts accounts for."""
    assert [where for where, _ in english] == [where for where, _ in french]  # the same walk
    allowed = same_in_french()
    left = []
    for (where, text), (_, shown) in zip(english, french):
        core = re.sub(r"^[\W\d_]+|[\W\d_]+$", "", text.replace(NO_BREAK, " "))
        if text == shown and re.search(r"[^\W\d_]{2,}", core) and not any(p.fullmatch(core) for p in allowed):
            left.append(f"{where}: {text!r}")
    return left


def plain(text: str) -> str:
    """A label's or a tooltip's text without its HTML."""
    if "<" not in text:
        return text
    document = QTextDocument()
    document.setHtml(text)
    return document.toPlainText()


def widget_words(widget: QWidget) -> list[tuple[str, str]]:
    """(kind, text) of what a widget shows and what it tells a screen reader."""
    words = []
    if isinstance(widget, QLabel):
        words.append(("text", plain(widget.text())))
    elif isinstance(widget, QAbstractButton):
        words.append(("text", widget.text()))
    elif isinstance(widget, QLineEdit):
        words.append(("placeholder", widget.placeholderText()))
    elif isinstance(widget, QComboBox):
        words.append(("placeholder", widget.placeholderText()))
    elif isinstance(widget, QTabWidget):
        words += [("tab", widget.tabText(index)) for index in range(widget.count()) if widget.isTabVisible(index)]
    if isinstance(widget, QGroupBox):
        words.append(("title", widget.title()))
    words += [("name", widget.accessibleName()), ("description", widget.accessibleDescription()),
              ("tooltip", plain(widget.toolTip()))]
    return [(kind, text) for kind, text in words if text]


def controls_own(widget: QWidget, panel: QWidget) -> bool:
    """Whether a widget's words are those of relviz/gui/controls.py (the fields' names and
    tooltips): inside a field group, or a field control's tooltip. The effect switches' names,
    the groups' titles and the line under the spacetime's title are the panel's."""
    while widget is not panel and widget is not None:
        if isinstance(widget, (FieldControl, FieldGroup)):
            return True
        widget = widget.parentWidget()
    return False


def panel_texts(window) -> list[tuple[str, str]]:
    """(where, text) of everything the lesson and effects panels show or speak, in widget order."""
    found = []
    for panel in (window.lesson_panel, window.effects_panel):
        name = type(panel).__name__
        for widget in [panel, *panel.findChildren(QWidget)]:
            own = widget_words(widget)
            if controls_own(widget, panel):
                own = [(kind, text) for kind, text in own if kind == "text" and widget.objectName() in
                       ("effectSwitch", "spacetimeKind")] + ([("title", widget.title())]
                                                             if isinstance(widget, FieldGroup) else [])
            found += [(f"{name} {type(widget).__name__} {widget.objectName()} {kind}", text) for kind, text in own]
        found += [(f"{name} action", action.text()) for action in panel.findChildren(QAction)]
    return found


def view_texts(window) -> list[tuple[str, str]]:
    """(where, text) of what the view draws over its picture and says: the strip, the halves'
    titles, the labels' names (a star's IAU name is the same in every language: left out), the
    ray readout, the observer's readouts, its look actions and its accessible name and description."""
    view = window.viewport
    found = [("strip", text) for text, _on, _active in view.overlay.strip or []]
    found += [("half", text) for half in view.overlay.halves for text in half]
    if view.labels_on:
        width, height = view.device_size()
        for drawn, _left, part_width in view.drawn_views():
            labels = view.view_labels(drawn, part_width, height)
            found += [("label", image_text(image)) for image in labels.images if image.name in SKY_NAMES]
            found += [("curve", curve_text(curve)) for curve in labels.curves]
            found += [("scale", scale_text(ring)) for ring in labels.scale]
    found.append(("ray", probe_pixel(window.model.view, 40.0, 30.0, 400, 300).text()))
    found += [(f"observer {name}", text) for name, text in observer_readouts(window.model.view).items()]
    found += [("look action", action.text()) for action in view.look_actions]
    return found + [("view name", view.accessibleName()), ("view description", view.accessibleDescription())]


def walked(qtbot, speaking, light_scene, language: str) -> list[tuple[str, str]]:
    """Every text of this issue's widgets and overlays in a 1024×768 window speaking ``language``:
    lesson 02 step 2 with a wrong answer to its numeric question, lesson 04 step 4 with the labels
    on, and lesson 02 step 3 presenting with the strip and the divided view."""
    speaking(language)
    window = MainWindow(light_scene)
    try:
        window.resize(1024, 768)
        window.show()
        qtbot.waitExposed(window)
        return walk(window, language)
    finally:
        destroy_now(window)


def walk(window, language: str) -> list[tuple[str, str]]:
    panel = window.lesson_panel
    panel.ask_predictions = False
    panel.set_language(language)
    panel.show_lesson("02_light_bending", 1)
    numeric = next(box for box in panel.questions if box.question.numeric)
    numeric.number.setText("1")
    numeric.check_button.click()
    found = panel_texts(window) + view_texts(window)
    panel.show_lesson("04_amplification", 3)  # an English lesson: only the window's words are French
    if not window.viewport.labels_on:
        window.toggle_labels()
    found += view_texts(window)
    panel.show_lesson("02_light_bending", 2)
    window.set_presenting(True, full_screen=False)
    window.toggle_divided()
    found += view_texts(window)
    window.set_presenting(False)
    return found


def test_the_panels_overlays_and_readouts_leave_no_english_in_french(qtbot, qapp, speaking, light_scene):
    style_application(qapp)
    english = walked(qtbot, speaking, light_scene, "en")
    french = walked(qtbot, speaking, light_scene, "fr")
    assert len(french) > 100 and english_left(english, french) == []
    shown = dict(french)
    assert "1 + z = " in shown["ray"] and re.search(r"\d,\d", shown["ray"])  # a decimal comma
    assert re.fullmatch(r"0,\d{4} c par rapport à l'observateur statique", shown["observer speed"])
    assert any(re.search(r"anneau d'Einstein, à \d+,\d° du trou", text) for where, text in french if where == "curve")
    halves = [text for where, text in french if where == "half"]
    assert halves[0].startswith("sans ") and halves[2].startswith("avec ")


def test_a_missing_translation_is_found_by_the_walk(qapp, speaking, tmp_path, monkeypatch):
    """The comparison fails when one message loses its French: the Check button's "Vérifier"."""
    source = (i18n.TRANSLATIONS / "relviz_fr.ts").read_text(encoding="utf-8")
    assert source.count("<translation>Vérifier</translation>") == 1
    (tmp_path / "relviz_fr.ts").write_text(source.replace("<translation>Vérifier</translation>",
                                                          '<translation type="unfinished"></translation>'),
                                           encoding="utf-8")
    question = translated_lesson("02_light_bending", "fr").steps[1].questions[1]

    def box_words(language: str) -> list[tuple[str, str]]:
        speaking(language)
        box = QuestionBox(2, question, done=False)
        words = [(type(widget).__name__, text) for widget in [box, *box.findChildren(QWidget)]
                 for _kind, text in widget_words(widget)]
        box.deleteLater()
        return words

    english = box_words("en")
    assert english_left(english, box_words("fr")) == []
    monkeypatch.setattr(i18n, "TRANSLATIONS", tmp_path)
    assert english_left(english, box_words("fr")) == ["QPushButton: 'Check'"]


def test_a_numeric_answer_with_a_decimal_comma_is_read_and_answered_with_one(qapp, speaking):
    speaking("fr")
    question = translated_lesson("02_light_bending", "fr").steps[1].questions[1]
    box = QuestionBox(2, question, done=False)
    right = f"{question.answer:g}".replace(".", ",")  # as a French student types it: "28,9"
    box.number.setText(right)
    box.check_button.click()
    assert box.outcome.text().replace(NO_BREAK, " ").startswith(f"✔  Exact : {right}")
    box.number.setText("100,5")
    box.check_button.click()
    assert box.outcome.text().replace(NO_BREAK, " ") == "✘  Pas tout à fait : 100,5 est trop grand. Réessayez."
    box.deleteLater()


def description(window) -> str:
    return window.viewport.accessibleDescription().replace(NO_BREAK, " ")


@pytest.mark.parametrize("language", ["en", "fr"])
def test_the_views_description_follows_the_step_and_the_switches(sized_window, speaking, language):  # noqa: F811
    speaking(language)
    window = sized_window(1024, 768)
    panel = window.lesson_panel
    panel.ask_predictions = False
    panel.set_language(language)
    lesson = translated_lesson("02_light_bending", language) if language == "fr" else \
        shipped_lesson("02_light_bending")
    panel.show_lesson("02_light_bending", 1)
    words = {"en": ("{lesson}, step {number} of {count}: {title}.", "Effects on: ", "; off: ", "Every effect is off."),
             "fr": ("{lesson}, étape {number} sur {count} : {title}.", "Effets activés : ", " ; désactivés : ",
                    "Tous les effets sont désactivés.")}[language]
    step = lesson.steps[1]
    assert description(window).startswith(words[0].format(lesson=lesson.title, number=2, count=len(lesson.steps),
                                                           title=step.title))
    on = [name for name in EFFECT_LABELS if getattr(step.scene.effects, name)]
    assert "lensing" in on and f"{words[1]}" in description(window)
    said_on = description(window).partition(words[1])[2].partition(words[2])[0].split(", ")
    assert said_on == [effect_words(name) for name in on]
    window.effects_panel.switches["lensing"].check_box.click()  # a switch: the description follows
    assert not window.model.scene.effects.lensing
    said_off = description(window).partition(words[2])[2].rstrip(".").split(", ")
    assert effect_words("lensing") in said_off
    window.effects_panel.all_off()
    assert description(window).endswith(words[3])
    panel.show_step(2)  # a step: the description names it
    assert description(window).startswith(words[0].format(lesson=lesson.title, number=3, count=len(lesson.steps),
                                                           title=lesson.steps[2].title))


def test_the_translation_tables_hold_every_word_of_the_headless_names():
    """The window's tables name what relviz.teaching.questions, relviz.sky.named and relviz.render.panel
    name (those stay English for the command line and the figures)."""
    assert set(TRANSLATED_VERDICTS) == set(VERDICT_WORDS)
    assert set(SKY_NAMES) == {name for name, _ in SKY_PLACES} | set(CURVES)
    assert EFFECT_WORDS == EFFECT_LABELS
    assert EFFECT_NAMES == {name: label[:1].upper() + label[1:] for name, label in EFFECT_LABELS.items()}


def test_an_effect_switch_that_is_on_shows_a_check_mark_not_only_a_colour(window, as_array):
    """The box of a switch that is on holds white (the check mark over the blue fill); off, none."""
    from PySide6.QtWidgets import QStyle, QStyleOptionButton

    box = window.effects_panel.switches["aberration"].check_box
    option = QStyleOptionButton()
    option.initFrom(box)
    indicator = box.style().subElementRect(QStyle.SubElement.SE_CheckBoxIndicator, option, box)

    def white_in_box(checked: bool) -> int:
        box.setChecked(checked)
        image = as_array(box.grab().toImage())
        ratio = image.shape[1] / box.width()
        part = image[int(indicator.top() * ratio):int(indicator.bottom() * ratio),
                     int(indicator.left() * ratio):int(indicator.right() * ratio)]
        return int((part.min(axis=2) > 220).sum())

    assert white_in_box(True) > 10 and white_in_box(False) == 0


def test_a_badge_that_is_off_is_struck_through(qapp):
    """An effect strip's badge that is off carries a line across its words (not told by colour alone)."""
    import numpy as np
    from PySide6.QtGui import QImage, QPainter

    from relviz.gui.overlay import STRIP_HEIGHT, paint_strip

    def longest_lit_run(on: bool) -> int:
        image = QImage(400, STRIP_HEIGHT, QImage.Format.Format_RGB32)
        image.fill(0)
        painter = QPainter(image)
        paint_strip(painter, [("1 Aberration", on, True)], 400.0, 0.0)
        painter.end()
        text = image_array(image)[8:STRIP_HEIGHT - 8, 20:380].min(axis=2) > 110  # the words, not the badge
        runs = [max((len(run) for run in "".join("x" if lit else " " for lit in row).split()), default=0)
                for row in text]
        return int(np.max(runs))

    assert longest_lit_run(False) > 3 * longest_lit_run(True)


def test_a_halfs_long_detail_is_wrapped_to_the_halfs_width(qapp, speaking):
    """With five other effects on, the French detail of a 1024 px view's half takes two lines, each within it."""
    from PySide6.QtGui import QFontMetricsF

    from relviz.gui.overlay import _font, half_titles, wrapped
    from relviz.scene import Scene

    speaking("fr")
    scene = Scene.from_dict({"observer": {"motion": "static", "r": 10.0}})  # every effect on
    detail = half_titles(scene, "amplification")[0][1]
    lines = wrapped(detail, _font(10), 1024 / 2 - 24)  # a half of a 1024 px view, less its margins
    assert " ".join(lines) == detail and len(lines) == 2
    assert all(QFontMetricsF(_font(10)).horizontalAdvance(line) <= 1024 / 2 - 24 for line in lines)
