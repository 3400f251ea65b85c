"""Teaching in front of a room (issue 17): real key events on the presenting window, checked on the
frames it draws. P plays and pauses, 1–6 / 0 / N switch the effects (and the strip says which are
on), D divides the view into the halves its titles name, L draws the labels, and the caption keeps
within a quarter of the view on every step of every lesson at 1024×768."""

from __future__ import annotations

from html import escape

import numpy as np
import pytest
from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor
from PySide6.QtWidgets import QApplication

from relviz.gui.viewport import REFINE_DELAY_MS
from relviz.gui.overlay import CURVE_COLOURS, ON_COLOUR, STRIP_HEIGHT, covered, curve_text, strip_badges
from relviz.teaching.glossary import keep_together
from relviz.sky.labels import view_labels
from relviz.sky.named import CURVES, RING, SILHOUETTE
from relviz.teaching.lessons import lesson_names, load_lesson
from relviz.render.panel import divided_labels, divided_scenes, effects_on
from relviz.scene import EFFECT_ORDER

KEYS = {str(number): getattr(Qt.Key, f"Key_{number}") for number in range(7)}


def press(qtbot, window, key, modifier=Qt.KeyboardModifier.NoModifier) -> None:
    qtbot.keyClick(window.focusWidget() or window, key, modifier)
    QApplication.processEvents()


@pytest.fixture
def presenting(qtbot, window):
    """present(lesson, step): the window presenting that step (counted from 1), at 1024×768, active;
    a prediction's answer shown (``revealed``) or its question still asked."""
    def present(lesson: str, step: int, revealed: bool = True):
        window.lesson_panel.show_lesson(lesson, step - 1)
        window.resize(1024, 768)
        window.set_presenting(True, full_screen=False)
        window.activateWindow()
        qtbot.waitUntil(window.isActiveWindow, timeout=5000)  # its shortcuts fire from the first key
        qtbot.waitUntil(lambda: window.viewport.size() == window.view_area.size(), timeout=5000)
        if revealed and window.lesson_panel.waiting:
            window.next_step()
        return window

    return present


def settled(qtbot, view, grab) -> np.ndarray:
    """The frame once the view has refined to the scene's own quality after the last change."""
    qtbot.wait(REFINE_DELAY_MS + 150)
    return grab(view)


def scene_part(image: np.ndarray) -> np.ndarray:
    """The frame below the effect strip, as ints."""
    return image[STRIP_HEIGHT + 4:].astype(int)


def lit(window, image: np.ndarray) -> list[bool]:
    """Which of the strip's badges the frame shows lit: the badge's left end in the "on" colour."""
    texts = [badge[0] for badge in window.viewport.overlay.strip]
    on = np.array(QColor(ON_COLOUR).getRgb()[:3])
    result = []
    for box in strip_badges(texts, window.viewport.width(), 0.0):
        x, y = int(box.left() + 5), int(box.center().y())
        result.append(bool(np.abs(image[y, x].astype(int) - on).max() < 30))
    return result


def test_p_plays_the_steps_animation_and_pauses_it(qtbot, presenting, grab):
    window = presenting("01_special_relativity", 8)  # speeding up from rest to 0.9 c
    view = window.viewport
    first = grab(view)
    press(qtbot, window, Qt.Key.Key_P)
    assert window.player.playing
    qtbot.wait(700)
    playing = grab(view)
    assert np.abs(scene_part(playing) - scene_part(first)).mean() > 2  # the sky gathered ahead
    press(qtbot, window, Qt.Key.Key_P)
    assert not window.player.playing
    qtbot.wait(400)  # the full-quality frame after the last change
    paused = grab(view)
    qtbot.wait(500)
    assert np.array_equal(grab(view), paused)  # nothing moves any more
    press(qtbot, window, Qt.Key.Key_R)  # restart: from rest again, playing
    assert window.player.playing
    window.player.pause()


def test_number_keys_switch_the_effects_and_the_strip_shows_them(qtbot, presenting, grab):
    """Flat space at 0.9 c with aberration only: 1 takes it away (the view changes), 2 and 3 add the
    Doppler shift and the intensity; 4–6 have no hole to act on (the picture stays, the badges are
    dim); 0 all off; N turns aberration on first (the starting picture again)."""
    window = presenting("01_special_relativity", 4)
    view = window.viewport
    start = settled(qtbot, view, grab)
    assert lit(window, start) == [True] + [False] * 5
    press(qtbot, window, KEYS["1"])
    no_aberration = grab(view)
    assert lit(window, no_aberration) == [False] * 6
    assert np.abs(scene_part(no_aberration) - scene_part(start)).mean() > 5
    press(qtbot, window, KEYS["1"])
    for number in (2, 3):
        before = grab(view)
        press(qtbot, window, KEYS[str(number)])
        after = grab(view)
        assert lit(window, after)[number - 1] and not lit(window, before)[number - 1]
        assert np.abs(scene_part(after) - scene_part(before)).mean() > 2, number
    for number in (4, 5, 6):
        before = settled(qtbot, view, grab)
        press(qtbot, window, KEYS[str(number)])
        assert getattr(window.model.scene.effects, EFFECT_ORDER[number - 1])
        assert np.array_equal(scene_part(settled(qtbot, view, grab)), scene_part(before)), number  # nothing to bend
    press(qtbot, window, KEYS["0"])
    assert not any(lit(window, grab(view)))
    press(qtbot, window, Qt.Key.Key_N)
    again = settled(qtbot, view, grab)
    assert lit(window, again) == [True] + [False] * 5
    assert np.array_equal(scene_part(again), scene_part(start))


def test_4_takes_the_silhouette_away_and_the_look_keys_work_while_presenting(qtbot, presenting, grab, centre):
    window = presenting("02_light_bending", 2)
    assert centre(grab(window.viewport)).max() < 10  # the silhouette
    press(qtbot, window, KEYS["4"])
    assert centre(grab(window.viewport)).mean() > 60  # straight rays: the sky behind the hole
    press(qtbot, window, Qt.Key.Key_A)
    assert window.model.scene.camera.look == "away"
    press(qtbot, window, Qt.Key.Key_B)  # B blanks while presenting
    assert window.model.scene.camera.look == "away" and window.view_area.blank.isVisible()


def test_d_divides_the_view_into_the_halves_its_titles_name(qtbot, presenting, grab):
    """After 4 (off, on) light bending is the effect switched on last: D shows the view without it on
    the left, with it on the right, each drawn as ``relviz panel --divided`` draws its halves."""
    window = presenting("02_light_bending", 2)
    press(qtbot, window, Qt.Key.Key_L)  # the step's labels off: the halves as drawn, and their titles
    press(qtbot, window, KEYS["4"])
    press(qtbot, window, KEYS["4"])
    press(qtbot, window, Qt.Key.Key_D)
    view = window.viewport
    scene = window.model.scene
    image = settled(qtbot, view, grab)
    assert view.divided == "lensing"
    assert view.overlay.halves == divided_labels(scene, "lensing")
    assert [title for title, _ in view.overlay.halves] == ["without light bending", "with light bending"]
    height, width = image.shape[:2]
    half = width // 2
    left, right = image[:, :half].astype(int), image[:, half:].astype(int)
    middle = (slice(height // 2 - 10, height // 2 + 10), slice(half // 2 - 10, half // 2 + 10))
    assert right[middle].max() < 10 and left[middle].mean() > 60  # the silhouette on the right only
    without, with_ = divided_scenes(scene, "lensing")
    assert [set(effects_on(half)) for half in (without, with_)] == [set(effects_on(scene)) - {"lensing"},
                                                                    set(effects_on(scene)) | {"lensing"}]
    for drawn, expected in ((left, view.render_image(half, height, without)),
                            (right, view.render_image(width - half, height, with_))):
        below_titles = slice(height // 3, height - height // 4)  # clear of the titles and the caption
        assert np.abs(drawn[below_titles, 10:-10] - expected[below_titles, 10:-10].astype(int)).mean() < 3
    press(qtbot, window, Qt.Key.Key_D)
    assert view.divided is None and view.overlay.halves == []


def test_l_draws_the_silhouette_and_the_steps_labels(qtbot, presenting, grab):
    window = presenting("02_light_bending", 1)  # no labels on this step
    view = window.viewport
    red = np.array(QColor(CURVE_COLOURS[SILHOUETTE]).getRgb()[:3])

    def red_pixels(image) -> int:
        return int((np.abs(image.astype(int) - red).max(axis=2) < 40).sum())

    press(qtbot, window, KEYS["4"])  # light bending on: there is a silhouette to draw
    assert not view.labels_on and red_pixels(grab(view)) == 0
    press(qtbot, window, Qt.Key.Key_L)
    assert view.labels_on and red_pixels(grab(view)) > 200  # the dashed circle round the silhouette
    press(qtbot, window, Qt.Key.Key_L)
    assert red_pixels(grab(view)) == 0
    press(qtbot, window, Qt.Key.Key_PageDown)  # step 2 asks its prediction first,
    press(qtbot, window, Qt.Key.Key_PageDown)  # then labels its silhouette and Einstein ring itself
    assert view.labels_on and view.label_names == ("silhouette", "Einstein ring")
    assert red_pixels(grab(view)) > 200


def test_the_presenters_notes_show_the_full_narration_and_teacher_note_and_follow_the_steps(qtbot, presenting):
    window = presenting("02_light_bending", 2)
    press(qtbot, window, Qt.Key.Key_N, Qt.KeyboardModifier.ControlModifier)
    notes = window.notes
    assert notes.isVisible() and notes.text.textFormat() == Qt.TextFormat.PlainText
    plain = lambda text: " ".join(text.replace("\u200b", "").split())  # noqa: E731 (the panel's break chances)
    assert plain(notes.text.text()) == plain(load_lesson("02_light_bending").steps[1].text)
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=5000)
    press(qtbot, window, Qt.Key.Key_PageDown)
    lesson = load_lesson("02_light_bending")
    assert plain(notes.text.text()) == plain(lesson.steps[2].text)
    assert "Ghost images" in notes.title.text()
    assert lesson.steps[2].teacher and notes.teacher.text() == f"Teacher: {lesson.steps[2].teacher}"
    assert lesson.steps[2].teacher not in window.lesson_panel.caption()[1]  # never in the student's text


def test_ctrl_plus_and_minus_scale_the_caption_and_the_lesson_text(qtbot, presenting):
    window = presenting("00_welcome", 1)
    caption = window.view_area.caption
    height = caption.height()
    press(qtbot, window, Qt.Key.Key_Plus, Qt.KeyboardModifier.ControlModifier)
    assert window.text_scale > 1.0 and caption.height() > height
    assert "font-size" in window.docks["Lesson"].styleSheet()
    press(qtbot, window, Qt.Key.Key_Minus, Qt.KeyboardModifier.ControlModifier)
    press(qtbot, window, Qt.Key.Key_Minus, Qt.KeyboardModifier.ControlModifier)
    assert window.text_scale < 1.0 and caption.height() < height


def test_the_caption_covers_at_most_a_quarter_of_the_view_on_every_step(qtbot, presenting, grab):
    """Every step of every lesson at 1024×768, even at the largest text: the caption is its step's
    short caption, within 25 % of the view, and off the images the step labels."""
    window = presenting("00_welcome", 1)
    for _ in range(10):
        window.scale_text(1)
    view = window.viewport
    size = view.device_size()
    ratio = view.devicePixelRatioF()
    for name in lesson_names():
        for index, step in enumerate(load_lesson(name).steps):
            window.lesson_panel.show_step(index) if window.lesson_panel.lesson.name == name \
                else window.lesson_panel.show_lesson(name, index)
            caption = window.view_area.caption
            if window.lesson_panel.waiting:  # a prediction: its question and choices first, within 45 %
                question = window.lesson_panel.prediction()
                assert caption.isVisible() and keep_together(escape(question.prompt)) in caption.text(), (name, index)
                assert caption.width() * caption.height() <= 0.45 * view.width() * view.height(), (name, index + 1)
                assert caption.heightForWidth(caption.width()) <= caption.height(), (name, index + 1)
                window.next_step()  # the reveal
            assert caption.isVisible() and step.caption, (name, index)
            assert keep_together(escape(step.caption)) in caption.text(), (name, index)
            share = caption.width() * caption.height() / (view.width() * view.height())
            assert share <= 0.25, (name, index + 1, share)
            assert caption.heightForWidth(caption.width()) <= caption.height(), (name, index + 1)  # not cut
            box = caption.geometry().translated(-view.geometry().topLeft())
            images = view_labels(window.model.view, *size, step.labels).images if step.labels else []
            assert images or not step.labels or any(n in CURVES for n in step.labels), (name, index + 1)
            assert not any(box.contains(round(i.x / ratio), round(i.y / ratio)) for i in images), (name, index + 1)
            avoid = covered(view.overlay, view.width(), view.height())  # the labels' names: clear of it too
            names = [placed.box for layout in view.label_layouts() for placed in layout.texts]
            assert not any(b.intersects(rect) for b in names for rect in avoid), (name, index + 1)
    image = grab(view).astype(int)  # the last step's caption is drawn where it was placed
    box = window.view_area.caption.geometry().translated(-view.geometry().topLeft())
    inside = image[box.top(): box.bottom(), box.left(): box.right()]
    assert (inside.min(axis=2) > 200).mean() > 0.005


def test_the_einstein_rings_name_is_drawn_above_the_caption_not_under_it(qtbot, presenting, grab):
    """Lesson 00 step 2 (the Einstein ring): the ring's lower right, where its name goes, is under the
    caption at 1024×768; the name moves along the ring to where the frame shows it."""
    window = presenting("00_welcome", 2)
    view = window.viewport
    window.show_labels(True)  # the step turns them on (its labels key); this keeps them on whatever it says
    size, ratio = view.device_size(), view.devicePixelRatioF()
    (ring,) = [curve for curve in view_labels(window.model.view, *size, [RING]).curves]
    caption = covered(view.overlay, view.width(), view.height())[-1]
    lower_right = ring.points[np.nanargmax(ring.points[:, 0] + ring.points[:, 1])] / ratio
    named = [placed.text for layout in view.label_layouts() for placed in layout.texts]
    assert curve_text(ring) not in named  # the step's find-it task asks for the ring: not named before it is found
    on_ring = ring.points[np.isfinite(ring.points).all(axis=1)][0]
    assert window.lesson_panel.judge_click(*on_ring, *size).right
    (box,) = [placed.box for layout in view.label_layouts() for placed in layout.texts
              if placed.text == curve_text(ring)]
    assert QRectF(QPointF(*(lower_right + 4)), box.size()).intersects(caption)  # where its name went first
    assert not box.intersects(caption)
    image = settled(qtbot, view, grab).astype(int)
    inside = image[int(box.top() * ratio): int(box.bottom() * ratio), int(box.left() * ratio): int(box.right() * ratio)]
    ring_colour = np.array(QColor(CURVE_COLOURS[RING]).getRgb()[:3])
    assert (np.abs(inside - ring_colour).max(axis=2) < 60).sum() >= 20  # its letters, in the ring's colour


def test_help_and_the_app_doc_list_every_key():
    """Help ▸ Mouse and keys is built from the window's key tables; docs/app.md's presenting tables
    name each key too (the effect keys as one row, "1 … 6")."""
    from pathlib import Path

    from relviz.gui.window import PRESENT_KEYS, VIEW_KEYS, keys_help

    shown = {"PgDown": "PageDown", "PgUp": "PageUp", "Right": "→", "Left": "←", "Ctrl++": "Ctrl +",
             "Ctrl+=": "Ctrl +", "Ctrl+-": "Ctrl −"}
    doc = (Path(__file__).parents[2] / "docs" / "app.md").read_text(encoding="utf-8")
    rows = [line.split("|")[1].strip() for line in doc.partition("## Presenting")[2].splitlines()
            if line.startswith("| ") and not line.startswith("| key")]
    for text, keys, *_ in (*VIEW_KEYS, *PRESENT_KEYS):
        assert all(escape(key) in keys_help() for key in keys), text
        for key in keys:
            name = "1 … 6" if key.isdigit() and key != "0" else shown.get(key, key)
            assert any(name in row.split(", ") or row == name for row in rows), (text, name, rows)
