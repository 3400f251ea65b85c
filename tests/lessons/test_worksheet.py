"""`relviz lessons --json` and `relviz worksheet`: every lesson, read back by a parser."""

from __future__ import annotations

import base64
import io
import json
from html.parser import HTMLParser

import pytest
from PIL import Image

from relviz.cli import main
from relviz.teaching.lessons import lesson_names, load_lesson

PICTURE = (96, 72)  # small pictures: the test reads them, nobody looks at them


def test_lessons_json_lists_every_step_with_its_questions_and_tasks(capsys):
    assert main(["lessons", "--json"]) == 0
    lessons = json.loads(capsys.readouterr().out)["lessons"]
    assert [entry["name"] for entry in lessons] == lesson_names()
    for entry in lessons:
        lesson = load_lesson(entry["name"])
        assert [step["title"] for step in entry["steps"]] == [step.title for step in lesson.steps]
        assert [step["text"] for step in entry["steps"]] == [step.text for step in lesson.steps]
        for step, record in zip(lesson.steps, entry["steps"]):
            assert [q["prompt"] for q in record["questions"]] == [q.prompt for q in step.questions]
            assert [t["prompt"] for t in record["tasks"]] == [t.prompt for t in step.tasks]
            for question, q in zip(step.questions, record["questions"]):
                if question.numeric:
                    assert (q["answer"], q["tolerance"], q["explanation"]) == (
                        question.answer, question.tolerance, question.explain[0])
                else:  # the answer counts choices from 1, as the lesson file does
                    assert q["choices"][q["answer"] - 1] == q["answer_text"] == question.choices[question.answer]
                    assert len(q["explanations"]) == len(q["choices"])
    assert sum(len(step["questions"]) for entry in lessons for step in entry["steps"]) >= 30
    assert sum(len(step["tasks"]) for entry in lessons for step in entry["steps"]) >= 8


class Page(HTMLParser):
    """What the tests look for in a worksheet: the steps' sections, their pictures, answers, styles."""

    def __init__(self):
        super().__init__()
        self.sections, self.images, self.classes, self.styles, self.open = 0, [], [], [], []
        self.in_style = False

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag not in ("img", "br", "meta"):
            self.open.append(tag)
        if tag == "section" and attrs.get("class") == "step":
            self.sections += 1
        if tag == "img":
            self.images.append((self.sections, attrs["src"], attrs.get("alt", "")))
        self.classes.append(attrs.get("class", ""))
        self.in_style = tag == "style"

    def handle_endtag(self, tag):
        assert self.open and self.open.pop() == tag, f"</{tag}> closes {self.open[-1:] or 'nothing'}"
        self.in_style = False

    def handle_data(self, data):
        if self.in_style:
            self.styles.append(data)


def read_page(path):
    page = Page()
    page.feed(path.read_text(encoding="utf-8"))
    page.close()
    assert not page.open, f"unclosed: {page.open}"
    return page


@pytest.mark.parametrize("name", lesson_names())
def test_the_worksheet_of_every_lesson_with_and_without_answers(offscreen_gl, tmp_path, name, capsys):
    lesson = load_lesson(name)
    pages = {}
    for answers in (False, True):
        path = tmp_path / f"{name}{'-answers' if answers else ''}.html"
        argv = ["worksheet", name, "-o", str(path), "--size", f"{PICTURE[0]}x{PICTURE[1]}"]
        assert main(argv + (["--answers"] if answers else [])) == 0, capsys.readouterr().err
        pages[answers] = page = read_page(path)
        assert page.sections == len(lesson.steps)
        pictures = [2 if step.predicting() and not answers else 1 for step in lesson.steps]
        assert [section for section, _, _ in page.images] == [n for n, count in enumerate(pictures, 1)
                                                              for _ in range(count)]
        for _, source, alt in page.images:  # embedded: the file is self-contained
            assert source.startswith("data:image/jpeg;base64,") and alt
            picture = Image.open(io.BytesIO(base64.b64decode(source.split(",", 1)[1])))
            assert picture.size == PICTURE
        assert any("@media print" in style for style in page.styles)
    asked = sum(len(step.questions) + len(step.tasks) for step in lesson.steps)
    assert pages[False].classes.count("question") + pages[False].classes.count("task") == asked
    assert "answer" not in pages[False].classes and "teacher" not in pages[False].classes
    assert pages[True].classes.count("answer") == asked
    assert pages[True].classes.count("teacher") == sum(bool(step.teacher) for step in lesson.steps)
    # the student's copy shows a predict step before its switches, then as the teacher's copy does
    last = {section: source for section, source, _ in pages[False].images}
    assert [last[section] for section, _, _ in pages[True].images] == [source for _, source, _ in pages[True].images]


def test_a_worksheet_to_a_bad_name_is_one_line_naming_it(tmp_path, capsys):
    assert main(["worksheet", "00_welcome", "-o", str(tmp_path / "sheet.pdf")]) != 0
    error = capsys.readouterr().err.strip()
    assert "worksheet" in error and "sheet.pdf" in error and len(error.splitlines()) == 1


# -- what each picture shows, where the text goes, room to write, pictures for print --------

def scene_keys(scene):
    """A rendered scene's identity, as the fake renderer below records it."""
    return scene.to_toml() if hasattr(scene, "to_toml") else repr(scene)


class Recorder:
    """A renderer that paints each scene's picture one flat grey, its index, and remembers the scenes."""

    def __init__(self):
        self.scenes = []

    def __call__(self, scenes):
        import numpy as np

        first = len(self.scenes)
        self.scenes += list(scenes)
        return [np.full((PICTURE[1], PICTURE[0], 3), first + index, dtype=np.uint8) for index in range(len(scenes))]


class Order(HTMLParser):
    """The page's figures, questions' writing spaces, narrations and tasks, in reading order."""

    def __init__(self):
        super().__init__()
        self.items = []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "section":
            self.items.append(("section", None))
        elif tag == "img":
            self.items.append(("figure", attrs["alt"]))
        elif attrs.get("class") in ("lines", "narration", "task", "question"):
            self.items.append((attrs["class"], attrs.get("data-lines")))


def order_of(page_html):
    parser = Order()
    parser.feed(page_html)
    sections, current = [], None
    for kind, value in parser.items:
        if kind == "section":
            sections.append(current := [])
        elif current is not None:
            current.append((kind, value))
    return sections


def test_a_find_it_task_is_set_under_the_picture_it_needs_and_the_reveal_after_the_answer_space():
    """Lesson 02 step 2 asks to mark the Einstein ring: the student's copy shows the prediction under
    the picture before the switch (straight rays, no ring), then the room to answer it, then the
    step's own view (lensing on: the ring is there), and only after it the narration that tells."""
    from relviz.teaching.worksheet import worksheet_html

    lesson = load_lesson("02_light_bending")
    render = Recorder()
    sections = order_of(worksheet_html(lesson, False, render))
    step = sections[1]
    kinds = [kind for kind, _ in step]
    figures = [index for index, kind in enumerate(kinds) if kind == "figure"]
    assert len(figures) == 2
    prediction_room = kinds.index("lines")
    assert figures[0] < kinds.index("question") < prediction_room < figures[1] < kinds.index("narration")
    assert figures[1] < kinds.index("task")
    pictured = render.scenes[1:3]  # step 1 has one picture, step 2 two
    assert not pictured[0].effects.lensing and pictured[1].effects.lensing  # the ring is in the task's picture
    assert pictured[1] == lesson.steps[1].scene_at(0.0)


def test_room_to_write_grows_with_what_the_answer_needs():
    """Every question of the student's copy has ruled lines to write on, at least two; a question
    whose model answer (its explanation) is longer never gets fewer lines than a shorter one."""
    from relviz.teaching.worksheet import MIN_LINES, worksheet_html

    sized = []
    for name in lesson_names():
        lesson = load_lesson(name)
        sections = order_of(worksheet_html(lesson, False, Recorder()))
        questions = [q for step in lesson.steps for q in
                     [q for q in step.questions if q.predict] + [q for q in step.questions if not q.predict]]
        lines = [int(value) for section in sections for kind, value in section if kind == "lines"]
        assert len(lines) == len(questions), name
        sized += [(len(q.explain[0] if q.numeric else q.explain[q.answer]), count)
                  for q, count in zip(questions, lines)]
    assert min(count for _, count in sized) >= MIN_LINES
    ordered = [count for _, count in sorted(sized)]
    assert ordered == sorted(ordered) and ordered[-1] > ordered[0]


def test_the_light_print_picture_saves_ink_and_keeps_its_labels(offscreen_gl):
    """--light: lesson 00 step 2 (the ring, the silhouette labelled) printed light uses under half the
    ink of the rendering (ink: 1 − lightness, averaged), its silhouette is hatched, not blank paper,
    and each label is written in dark ink beside what it names."""
    import numpy as np

    from relviz.render.gl import render_scenes
    from relviz.sky.labels import view_labels
    from relviz.render.printed import light_picture
    from relviz.view import View

    step = load_lesson("00_welcome").steps[1]
    scene = step.scene_at(0.0)
    size = (480, 360)
    dark = render_scenes([scene], size)[0]
    assert step.labels
    light = light_picture(dark, scene, step.labels)
    plain = light_picture(dark, scene, ())

    def ink(image):
        return 1.0 - image.astype(float).mean() / 255.0

    assert ink(light) < 0.5 * ink(dark)
    view = View.from_scene(scene)
    found = view_labels(view, *size, step.labels)
    edge = next(curve for curve in found.curves if curve.name == "silhouette")
    centre = np.nanmean(edge.points, axis=0).round().astype(int)
    patch = light[centre[1] - 10: centre[1] + 10, centre[0] - 10: centre[0] + 10].mean(axis=2)
    assert patch.min() < 200 and patch.max() > 230  # hatched: ink lines on paper
    written = (light.astype(int) - plain.astype(int)).any(axis=2)  # what the labels added
    for label in found.images:
        x, y = round(label.x), round(label.y)
        assert written[max(y - 12, 0): y + 12, x: x + 60].sum() > 20, label.text


def test_the_command_line_speaks_the_system_language(tmp_path, capsys, monkeypatch):
    """LANG=fr_FR.UTF-8: `relviz lessons` lists the French titles; `--language fr` does too; the
    worksheet's own words are French."""
    from relviz.teaching.worksheet import worksheet_html

    for variable in ("LANGUAGE", "LC_ALL", "LC_MESSAGES"):
        monkeypatch.delenv(variable, raising=False)
    monkeypatch.setenv("LANG", "fr_FR.UTF-8")
    assert main(["lessons"]) == 0
    french = capsys.readouterr().out
    assert load_lesson("02_light_bending", "fr").title in french and "étapes" in french
    monkeypatch.setenv("LANG", "C.UTF-8")
    assert main(["lessons", "--language", "fr"]) == 0
    assert capsys.readouterr().out == french
    assert main(["lessons"]) == 0
    assert load_lesson("02_light_bending").title in capsys.readouterr().out
    page = worksheet_html(load_lesson("02_light_bending", "fr"), True, Recorder(), "fr")
    assert "Réponse\u00a0:" in page and "Étape 2" in page and "28,9" in page and "28.9" not in page


def test_an_unknown_language_is_refused_in_one_line_listing_those_there_are(tmp_path, capsys):
    for argv in (["lessons", "--language", "de"],
                 ["worksheet", "02", "-o", str(tmp_path / "s.html"), "--language", "de"]):
        assert main(argv) == 2
        error = capsys.readouterr().err.strip()
        assert len(error.splitlines()) == 1 and "'de'" in error and "en, fr" in error
    assert not (tmp_path / "s.html").exists()


def test_a_short_lesson_name_is_its_unique_start_or_a_list_of_the_names(tmp_path, capsys):
    from relviz.cli import shipped_or_file

    assert shipped_or_file("02") == "02_light_bending"
    assert shipped_or_file("10_max") == "10_maximal_extension"
    for name, listed in (("0", [n for n in lesson_names() if n.startswith("0")]), ("nothing", lesson_names())):
        assert main(["worksheet", name, "-o", str(tmp_path / "s.html")]) == 2
        error = capsys.readouterr().err.strip()
        assert len(error.splitlines()) == 1 and all(n in error for n in listed)


def test_a_printed_step_never_leaves_its_heading_alone_at_the_foot_of_a_page():
    """Each step's heading and its first picture are one block the print stylesheet keeps whole, and a
    heading never ends a page (a school sheet printed from Chromium left "Step 2" alone under step 1)."""
    import re

    from relviz.teaching.worksheet import STYLE, worksheet_html

    page = worksheet_html(load_lesson("21_school_every_star_twice"), False, Recorder())
    steps = page.split('<section class="step">')[1:]
    assert len(steps) == 3
    for step in steps:
        assert re.match(r'<div class="opening"><h2>[^<]*</h2><figure>.*?</figure></div>', step, re.DOTALL), step[:200]
    printed = STYLE.split("@media print", 1)[1]
    assert re.search(r"\.opening[^{]*\{[^}]*break-inside: avoid", printed)
    assert re.search(r"h2 \{[^}]*break-after: avoid", printed)


def test_printed_labels_never_overlap_and_stay_inside_the_picture():
    """--light: on every labelled step of every lesson, at the worksheet's picture size, no two printed
    labels' boxes meet, none covers another's marker, and each lies inside the picture; a star's name
    sits beside its own marker (lesson 21 step 2 printed "silhouette" across "LMC (3)")."""
    from relviz.fonts import label_font
    from relviz.render.printed import label_boxes
    from relviz.view import View

    width, height = 480, 360  # relviz worksheet's --size default
    font = label_font(max(11, round(height * 0.035)))
    checked = 0
    for name in lesson_names():
        for number, step in enumerate(load_lesson(name).steps, start=1):
            if not step.labels:
                continue
            placed = label_boxes(View.from_scene(step.scene_at(0.0)), step.labels, width, height, font)
            boxes = [where.box for _, where in placed]
            markers = [where.marker for _, where in placed if where.marker is not None]
            for index, (text, where) in enumerate(placed):
                left, top, right, bottom = where.box
                assert 0 <= left and 0 <= top and right <= width and bottom <= height, (name, number, text)
                for other in boxes[index + 1:]:
                    assert not (left < other[2] and other[0] < right and top < other[3] and other[1] < bottom), \
                        (name, number, text)
                for x, y in markers:
                    if where.marker != (x, y):
                        covers = left < x + 4 and x - 4 < right and top < y + 4 and y - 4 < bottom
                        assert not covers, (name, number, text)
                if where.marker is not None:  # beside its own marker
                    x, y = where.marker
                    assert min(abs(left - x), abs(right - x), abs(top - y), abs(bottom - y)) < 12
            checked += len(placed)
    assert checked > 40
