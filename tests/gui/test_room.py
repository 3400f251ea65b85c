"""What the room sees and what a student alone does (issue 24, items 1–14): each half's labels in
its half, labels a room can read that grow with Ctrl + and never overlap, a prediction asked before
it is revealed, S sideways for a static observer, steps by number, and the student's side: the
explanation kept in view, find-it targets unnamed until found, hints, a confirmed reset."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from PySide6.QtCore import QPointF, QRectF, QSizeF, Qt
from PySide6.QtGui import QImage, QPainter
from PySide6.QtWidgets import QApplication, QMessageBox

from relviz.gui.overlay import LABEL_RADIUS, LABEL_SHARE, covered, paint_labels
from relviz.gui.lesson_panel import QUESTIONS_TAB
from relviz.sky.labels import view_labels
from relviz.sky.named import RING, SILHOUETTE
from relviz.teaching.glossary import WORD_JOINER, keep_together
from relviz.teaching.lessons import lesson_names, load_lesson
from relviz.view import View

from test_present_keys import presenting, press  # noqa: F401 (presenting is a fixture)


def placed_boxes(view) -> list[QRectF]:
    return [placed.box for layout in view.label_layouts() for placed in layout.texts]


def test_each_halfs_labels_are_painted_inside_that_half_only(qtbot, presenting):
    """09 step 3 and 00 step 2 divided, labels on: every name's box lies inside its half, and each
    half's labels, painted alone, leave no pixel in the other half."""
    window = presenting("09_radial_plunge", 3)
    for lesson, step in (("09_radial_plunge", 3), ("00_welcome", 2)):
        window.lesson_panel.show_lesson(lesson, step - 1)
        if window.lesson_panel.waiting:
            window.next_step()
        if window.viewport.divided is None:
            press(qtbot, window, Qt.Key.Key_D)
        window.show_labels(True)
        view = window.viewport
        layouts = view.label_layouts()
        assert len(layouts) == 2 and sum(len(layout.curves) for layout in layouts) >= 1, lesson
        half = view.width() / 2
        for index, layout in enumerate(layouts):
            assert layout.clip.left() == pytest.approx(index * half, abs=1) and layout.clip.width() <= half + 1
            assert all(layout.clip.contains(placed.box) for placed in layout.texts), (lesson, index)
            image = QImage(view.width(), view.height(), QImage.Format.Format_ARGB32_Premultiplied)
            image.fill(0)
            painter = QPainter(image)
            paint_labels(painter, layout)
            painter.end()
            alpha = np.frombuffer(image.constBits(), np.uint8).reshape(view.height(), -1, 4)[:, :view.width(), 3]
            mine = alpha[:, :int(half) - 1] if index == 0 else alpha[:, int(half) + 1:]
            other = alpha[:, int(half) + 1:] if index == 0 else alpha[:, :int(half) - 1]
            assert (mine > 0).sum() > 100 and (other > 0).sum() == 0, (lesson, index)


def test_d_compares_what_the_step_says_it_compares(qtbot, presenting):
    """09 step 3 (the blueshift on the way in) compares the gravitational shift, not the last effect
    of the list; 00 step 2 (the ring) compares light bending."""
    window = presenting("09_radial_plunge", 3)
    press(qtbot, window, Qt.Key.Key_D)
    assert window.viewport.divided == "gravitational_shift"
    window.lesson_panel.show_lesson("00_welcome", 1)
    assert window.viewport.divided == "lensing"


@pytest.mark.parametrize("size", [(1024, 768), (1920, 1080)])
def test_labels_are_readable_grow_with_ctrl_plus_and_never_overlap_on_any_step(qtbot, presenting, size):
    """Every step of every lesson, labels on (the step's, or L's everything in view), at text scale 1
    and after Ctrl + ×3: each name's text at least 2.5 % of the view's height and growing with the
    text, no two names' boxes intersecting, none under the caption, the strip or the halves' titles."""
    window = presenting("00_welcome", 1)
    window.resize(*size)
    view = window.viewport
    qtbot.waitUntil(lambda: view.size() == window.view_area.size() and window.width() == size[0], timeout=5000)
    window.show_labels(True)
    checked = 0
    for scale_steps in (0, 3):
        for _ in range(scale_steps):
            press(qtbot, window, Qt.Key.Key_Plus, Qt.KeyboardModifier.ControlModifier)
        for name in lesson_names():
            for index in range(len(load_lesson(name).steps)):
                window.lesson_panel.show_lesson(name, index)
                if window.lesson_panel.waiting:
                    window.next_step()
                window.show_labels(True)
                boxes = placed_boxes(view)
                layouts = view.label_layouts()
                texts = [placed for layout in layouts for placed in layout.texts]
                where = (name, index + 1, scale_steps)
                share = 0.025 * view.height() * window.text_scale
                assert all(placed.font.pixelSize() >= share for placed in texts), where
                circles = [QRectF(centre - QPointF(LABEL_RADIUS, LABEL_RADIUS), QSizeF(2, 2) * LABEL_RADIUS)
                           for layout in layouts for centre in layout.circles]
                assert not any(box.intersects(circle) for box in boxes for circle in circles), where
                assert all(box.height() >= 0.025 * view.height() for box in boxes), where
                for first, second in itertools.combinations(boxes, 2):
                    assert not first.intersects(second), (where, first, second)
                avoid = covered(view.overlay, view.width(), view.height())
                assert not any(box.intersects(rect) for box in boxes for rect in avoid), where
                checked += len(boxes)
    assert window.text_scale > 1.2 and checked > 50
    for _ in range(6):  # Ctrl − down to the smallest text: the labels stay at their floor
        press(qtbot, window, Qt.Key.Key_Minus, Qt.KeyboardModifier.ControlModifier)
    assert window.text_scale < 1 and all(placed.font.pixelSize() >= 0.025 * view.height()
                                         for layout in view.label_layouts() for placed in layout.texts)


def test_labels_name_only_what_the_sky_draws(window):
    """10 step 4 draws no stars (sky.stars = false): no star is named; the Magellanic Clouds only on
    the Milky Way."""
    panel = window.lesson_panel
    panel.show_lesson("10_maximal_extension", 3)
    scene = window.model.scene
    assert not scene.sky.stars
    names = {image.name for image in view_labels(window.model.view, 640, 480).images}
    from relviz.sky.labels import PLACE_BACKGROUNDS

    assert names <= {place for place, background in PLACE_BACKGROUNDS.items() if background == scene.sky.background}
    with_stars = View.from_scene(scene.with_changes({"sky.stars": True, "sky.background": "checkerboard"}))
    starry = {image.name for image in view_labels(with_stars, 640, 480).images}
    assert starry - set(PLACE_BACKGROUNDS) and not starry & {"LMC", "SMC", "Galactic centre"}


def test_the_prediction_is_on_screen_while_presenting_until_the_next_key(qtbot, presenting, grab):
    """02 step 2 presenting: the caption shows the question and its choices (not the answer), the
    scene is the one before the switch; PageDown reveals the step and its own caption."""
    window = presenting("02_light_bending", 2, revealed=False)
    panel, caption = window.lesson_panel, window.view_area.caption
    step = panel.lesson.steps[1]
    question = panel.prediction()
    assert panel.waiting and question is not None and caption.isVisible()
    assert all(keep_together(choice) in caption.text() for choice in question.choices)
    assert keep_together(step.caption) not in caption.text() and window.model.scene != step.scene
    assert caption.height() > 0.1 * window.viewport.height()  # the question big enough for the room
    press(qtbot, window, Qt.Key.Key_PageDown)
    assert not panel.waiting and panel.step_index == 1 and window.model.scene == step.scene
    assert keep_together(step.caption) in caption.text()


def test_s_looks_sideways_for_a_static_observer_and_again_to_the_other_side(qtbot, presenting):
    window = presenting("00_welcome", 1)
    assert window.model.scene.observer.motion == "static"
    seen = []
    for _ in range(3):
        press(qtbot, window, Qt.Key.Key_S)
        seen.append(window.model.view.camera_basis[:, 2])
    for forward in seen:  # square to the hole's direction (e_r) each time
        assert abs(forward[0]) < 1e-9
    assert np.allclose(seen[0], -seen[1]) and np.allclose(seen[0], seen[2])


def test_a_steps_number_then_enter_home_and_end_move_between_steps(qtbot, presenting):
    window = presenting("01_special_relativity", 1)
    panel = window.lesson_panel
    press(qtbot, window, Qt.Key.Key_End)
    assert panel.step_index == len(panel.lesson.steps) - 1
    press(qtbot, window, Qt.Key.Key_Home)
    assert panel.step_index == 0
    press(qtbot, window, Qt.Key.Key_3)
    press(qtbot, window, Qt.Key.Key_Return)
    assert panel.step_index == 2
    assert window.model.scene == panel.lesson.steps[2].scene  # the digit's effect switch undone by the step


def test_the_heads_up_line_shows_r_and_tau_while_a_plunge_plays_and_i_toggles_it(qtbot, presenting):
    window = presenting("09_radial_plunge", 4)
    view = window.viewport
    line = view.overlay.heads_up
    assert "r = " in line and "τ = " in line
    assert "0.5774 c relative to the static observer" in line  # √(2/r) at r = 6, falling from rest far away
    step = window.lesson_panel.lesson.steps[3]
    window.model.replace(step.scene_at(0.9 * step.animation.seconds))  # past the horizon: no static observer
    assert "inside the horizon" in view.overlay.heads_up and "static" not in view.overlay.heads_up
    r = float(view.overlay.heads_up.split()[2])
    assert r < 2 and f"{window.model.scene.observer.tau:.4g}" in view.overlay.heads_up
    press(qtbot, window, Qt.Key.Key_I)
    assert view.overlay.heads_up == ""
    press(qtbot, window, Qt.Key.Key_I)
    assert view.overlay.heads_up.startswith("r = ")


def test_answering_a_prediction_keeps_its_explanation_in_view(window):
    panel = window.lesson_panel
    panel.show_lesson("01_special_relativity", 4)
    panel.tabs.setCurrentIndex(QUESTIONS_TAB)
    box = panel.questions[0]
    box.choices.button(1).click()  # wrong: its explanation is what the question is there for
    box.check_button.click()
    assert not panel.waiting and panel.tabs.currentIndex() == QUESTIONS_TAB and box.outcome.text().startswith("✘")


def test_find_it_targets_are_named_after_the_task_only(window):
    """04 step 4 asks for Sirius's image of order 1: its label waits until it is found (the keyboard
    route: the arrow keys' cross-hair and Enter)."""
    panel, view = window.lesson_panel, window.viewport
    panel.show_lesson("04_amplification", 3)
    size = view.device_size()
    labels = view.view_labels(window.model.view, *size)
    assert ("Sirius", 1) not in {(image.name, image.order) for image in labels.images}
    assert view.finding
    target = next(image for image in view_labels(window.model.view, *size, ["Sirius"]).images if image.order == 1)
    ratio = view.devicePixelRatioF()
    clicks = []
    view.clicked.connect(lambda *args: clicks.append(args))
    from relviz.gui.viewport import CROSSHAIR_STEP

    view.overlay.crosshair = None
    view.keyPressEvent(_key(Qt.Key.Key_Right))
    assert view.overlay.crosshair.x() == pytest.approx(view.width() / 2 + CROSSHAIR_STEP * view.width())
    view.overlay.crosshair = QPointF(target.x / ratio, target.y / ratio)
    view.keyPressEvent(_key(Qt.Key.Key_Return))
    assert clicks and panel.tasks[0].found
    names = {(image.name, image.order) for image in view.view_labels(window.model.view, *size).images}
    assert ("Sirius", 1) in names


def _key(key):
    from PySide6.QtGui import QKeyEvent
    from PySide6.QtCore import QEvent

    return QKeyEvent(QEvent.Type.KeyPress, key, Qt.KeyboardModifier.NoModifier)


def test_wrong_numbers_get_a_hint_after_two_and_the_answer_after_three(window):
    panel = window.lesson_panel
    panel.show_lesson("06_circular_orbits", 0)
    box = panel.questions[0]
    for tries, value in enumerate(("0.5", "0.1", "2"), start=1):
        box.number.setText(value)
        box.check_button.click()
        assert ("Hint:" in box.outcome.text()) == (tries >= 2), tries
        assert (not box.show_answer_button.isHidden()) == (tries >= 3), tries
    assert "less than half" not in box.outcome.text() and "more than twice" in box.outcome.text()
    box.show_answer_button.click()
    text = box.outcome.text()
    assert "0.354" in text and keep_together(box.question.explain[0]) in text


def test_the_view_describes_what_is_in_the_picture(window):
    panel, view = window.lesson_panel, window.viewport
    panel.show_lesson("04_amplification", 3)
    view.describe_picture()
    description = view.accessibleDescription()
    assert "silhouette" in description and "Sirius" in description and "Einstein ring" in description
    r = window.model.scene.observer.r  # a static observer at r = 30: the edge at sin α = 3√3/r · √(1 − 2/r)
    across = 2 * np.degrees(np.arcsin(3 * np.sqrt(3) / r * np.sqrt(1 - 2 / r)))
    assert f"is {across:.1f}° across" in description
    assert f"bluer than at its source: 1 + z = {np.sqrt(1 - 2 / r):.2f}" in description  # light falling in


def test_small_words_one_space_after_the_colon_and_formulas_kept_together(window):
    panel = window.lesson_panel
    assert "  " not in panel.step_heading(0, 4, "What you see")
    panel.show_lesson("00_welcome", 0)
    assert "tasks 0 of 1" not in panel.done_label.text() or "find-it" in panel.done_label.text()
    assert "r/" + WORD_JOINER + "√(" in keep_together("b = r/√(1 − 2/r)")
    explain = load_lesson("04_amplification").steps[4].questions[0].explain[0]
    assert "wrong, and that is the point" not in explain


def test_the_teacher_tab_keeps_every_tab_in_view_and_reads_from_the_top(window):
    panel = window.lesson_panel
    window.resize(1024, 768)
    QApplication.processEvents()
    assert not panel.tabs.usesScrollButtons()
    bar = panel.tabs.tabBar()
    shown = [index for index in range(panel.tabs.count()) if bar.isTabVisible(index)]
    assert all(bar.rect().contains(bar.tabRect(index)) for index in shown)
    assert panel.teacher.alignment() & Qt.AlignmentFlag.AlignTop


def test_the_settings_have_an_organisation(tmp_path):
    """The application relviz.gui.app makes names its organisation, so the settings (a student's
    progress) do not land in "Unknown Organization"."""
    import os
    import subprocess
    import sys

    code = ("from relviz.gui.app import application; from PySide6.QtCore import QSettings; "
            "app = application(); print(app.organizationName(), QSettings().organizationName())")
    env = {**os.environ, "QT_QPA_PLATFORM": "offscreen", "HOME": str(tmp_path), "XDG_CONFIG_HOME": str(tmp_path)}
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["relviz", "relviz"]


def test_reset_asks_before_forgetting(window, monkeypatch):
    panel = window.lesson_panel
    panel.show_lesson("06_circular_orbits", 0)
    panel.questions[0].number.setText("0.354")
    panel.questions[0].check_button.click()
    monkeypatch.setattr(QMessageBox, "question", lambda *args: QMessageBox.StandardButton.No)
    panel.reset_action.trigger()
    assert panel.progress.is_answered("06_circular_orbits", 0, 0)
    monkeypatch.setattr(QMessageBox, "question", lambda *args: QMessageBox.StandardButton.Yes)
    panel.reset_action.trigger()
    assert not panel.progress.is_answered("06_circular_orbits", 0, 0)


def test_task_targets_name_the_silhouette_the_ring_and_a_stars_image():
    from relviz.gui.lesson_panel import task_targets

    lesson = load_lesson("00_welcome")
    targets = set().union(*(task_targets(task) for step in lesson.steps for task in step.tasks))
    assert {SILHOUETTE, RING} <= targets
    assert LABEL_SHARE >= 0.025


def test_a_caption_kept_off_labelled_images_at_both_edges_narrows_instead_of_shrinking(qtbot, presenting):
    """05 step 1 at 1920×1080 labels images of HIP 32548 at the top and the bottom of the view: the
    caption goes to a corner at its full text size (22 pt) rather than shrinking to unreadable; the
    window's resize (1024×768 to 1920×1080) moves what it keeps off."""
    window = presenting("05_multiple_images", 1)
    window.resize(1920, 1080)
    view = window.viewport
    qtbot.waitUntil(lambda: view.size() == window.view_area.size() and window.width() == 1920, timeout=5000)
    caption = window.view_area.caption
    box = caption.geometry().translated(-view.geometry().topLeft())
    points = window.view_area.avoid
    assert any(y < view.height() / 4 for _, y in points) and any(y > 3 * view.height() / 4 for _, y in points)
    assert not any(box.contains(round(x), round(y)) for x, y in points)
    assert "font-size:22.0pt" in caption.text() and box.width() < 0.5 * view.width()
