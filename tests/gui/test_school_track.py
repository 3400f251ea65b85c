"""The school track in the window (issue 24, "A track for schools"): the chooser lists the school
lessons under their own heading, and while one is open the cursor's readout speaks in plain words."""

from __future__ import annotations

from relviz.teaching.lessons import lesson_names, load_lesson

SCHOOL = [name for name in lesson_names() if load_lesson(name).level == "school"]


def rows(chooser):
    model = chooser.model()
    return [(chooser.itemText(row), model.item(row).isEnabled(), chooser.itemData(row, 257))
            for row in range(chooser.count())]


def test_the_chooser_groups_the_school_lessons_under_their_heading(window):
    from relviz.gui.lesson_panel import NAME_ROLE

    panel = window.lesson_panel
    chooser = panel.chooser
    assert int(NAME_ROLE) == 257
    listed = rows(chooser)
    names = [name for _, _, name in listed if name]
    assert names == [n for n in lesson_names() if n not in SCHOOL] + SCHOOL  # every shipped lesson, once
    heading = next(row for row, (text, _, _) in enumerate(listed) if text.startswith("For schools"))
    assert not listed[heading][1] and listed[heading][2] is None  # a heading: it cannot be chosen
    assert [name for _, _, name in listed[heading + 1: heading + 1 + len(SCHOOL)]] == SCHOOL
    assert all(load_lesson(name).level == "university" for _, _, name in listed[:heading] if name)
    row = chooser.findData(SCHOOL[1], 257)
    chooser.activated.emit(row)  # choosing a school lesson opens it
    assert panel.lesson.name == SCHOOL[1] and chooser.currentIndex() == row
    panel.show_lesson(lesson_names()[0])
    assert chooser.currentIndex() == 0


def test_a_school_lesson_readout_says_the_ray_without_formulas(window, qtbot):
    panel = window.lesson_panel
    panel.ask_predictions = False
    panel.show_lesson("24_school_speed_and_the_sky", 3)  # 0.9 c, colour on, looking ahead
    qtbot.wait(50)
    view = window.viewport
    view.probe(view.width() / 2, view.height() / 2)
    text = window.readout.text()
    assert "this light is bluer: you move toward it" in text and "1 + z" not in text and "ψ" not in text, text
    panel.show_lesson("01_special_relativity", 4)  # the same shift in a university lesson: the numbers
    qtbot.wait(50)
    view.probe(view.width() / 2, view.height() / 2)
    assert "1 + z" in window.readout.text()


def test_the_heading_and_the_readout_in_french(window, qapp, qtbot):
    from relviz.gui.i18n import install_translators

    try:
        assert install_translators(qapp, "fr") == ""
        panel = window.lesson_panel
        panel.set_language("fr")
        assert any(text.startswith("Pour le collège et le lycée") for text, _, _ in rows(panel.chooser))
        panel.ask_predictions = False
        panel.show_lesson("24_school_speed_and_the_sky", 4)  # looking back
        assert panel.lesson.level == "school" and panel.lesson.title == load_lesson(SCHOOL[-1], "fr").title
        qtbot.wait(50)
        view = window.viewport
        view.probe(view.width() / 2, view.height() / 2)
        assert "cette lumière est plus rouge\u00a0: vous vous éloignez d'elle" in window.readout.text()
    finally:
        install_translators(qapp, "en")
        window.lesson_panel.set_language("en")
