"""``relviz lessons check FILE…`` (relviz/teaching/check.py) on lesson files from elsewhere: each broken
file of tests/lessons/broken/ gives one line naming the file, the line and the field, exit status 1 and
no traceback; every shipped lesson passes. And the lesson-file faults of issue 26: many steps and a long
lesson bounded before their scenes are built, a task that could never be judged refused at load, a word
that cannot wrap refused, an unreadable file of the lessons folder listed as unreadable with the rest
listed, and terminal escapes from a lesson's name, title or summary escaped (faults 6 and 7)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

import relviz.teaching.lessons
from relviz.cli import main
from relviz.teaching.check import check_lesson
from relviz.teaching.lessons import MAX_STEPS, MAX_TASK_ORDER, Lesson, LessonError, lesson_names
from relviz.resources import resource_dir

BROKEN = Path(__file__).parent / "broken"
# Each broken file → the line its mistake is on, and the field the error names ("" where the file has
# no field at fault: a syntax error, a byte that is not UTF-8, the 51st step).
EXPECTED = {
    "animate_key_not_numeric": (11, "step 1: animate.key"),
    "animation_too_long": (11, "step 1: animate.seconds"),
    "bad_answer_type": (13, "step 1: question 1.answer"),
    "caption_too_long": (11, "step 1: caption"),
    "choice_answer_out_of_range": (14, "step 1: question 1.answer"),
    "fov_out_of_range": (11, "step 1: set.camera.fov"),
    "lesson_too_long": (22, "step 4: animate.seconds"),
    "missing_title": (1, "title"),
    "no_steps": (1, "step"),
    "not_utf8": (10, ""),
    "r_negative": (11, "step 1: set.observer.r"),
    "r_zero_in_scene": (6, "scene.observer.r"),
    "scene_not_a_table": (5, "scene"),
    "speed_of_light": (11, "step 1: set.observer.speed"),
    "static_inside_horizon": (11, "step 1: set.observer.r"),
    "syntax_error": (9, ""),
    "task_order_too_large": (14, "step 1: task 1.order"),
    "too_many_steps": (158, "step 51"),
    "unbreakable_word": (9, "step 1: title"),
    "unknown_key": (3, "colour"),
    "unknown_label": (11, "step 1: labels"),
    "unknown_placeholder": (10, "step 1: text"),
    "unknown_placeholder_answer": (13, "step 1: question 1.answer"),
    "unknown_star": (14, "step 1: task 1.star"),
    "unknown_step_key": (10, "step 1: narration"),
    "wrong_type_title": (2, "title"),
}
ESCAPES = "\x1b]0;pwned\x07\x1b[2J"


def broken_files() -> list[Path]:
    return sorted(BROKEN.glob("*.toml"))


def run_relviz(*arguments: str, **env: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "relviz", *arguments], capture_output=True, text=True, timeout=300,
                          env={**os.environ, **env})


def test_the_broken_folder_has_twenty_files_or_more_each_expected():
    assert len(broken_files()) >= 20
    assert sorted(path.stem for path in broken_files()) == sorted(EXPECTED)


@pytest.mark.parametrize("path", broken_files(), ids=lambda path: path.stem)
def test_a_broken_lesson_gives_one_error_naming_file_line_and_field(path):
    report = check_lesson(path)  # never raises: what it finds is in the report
    line, field = EXPECTED[path.stem]
    assert len(report.errors) == 1 and report.lesson is None, [str(finding) for finding in report.findings]
    said = str(report.errors[0])
    assert "\n" not in said
    assert said.startswith(f"{path}: line {line}: {field + ': ' if field else ''}error: "), said
    with pytest.raises(LessonError) as raised:  # the window reads it the same way
        Lesson.load(path)
    assert (raised.value.line, str(raised.value).startswith(f"{path}: line {line}: {field}")) == (line, True)


def test_relviz_lessons_check_on_broken_files_exits_1_with_one_line_each_and_no_traceback():
    chosen = [BROKEN / f"{name}.toml" for name in ("syntax_error", "not_utf8", "unknown_placeholder",
                                                   "too_many_steps", "r_negative")]
    done = run_relviz("lessons", "check", "--no-render", *map(str, chosen))
    assert done.returncode == 1 and done.stderr == "", done.stderr
    lines = done.stdout.splitlines()
    assert len(lines) == 2 * len(chosen)  # each file: its one error, then its summary
    for path, (error, summary) in zip(chosen, zip(lines[::2], lines[1::2])):
        line, field = EXPECTED[path.stem]
        assert error.startswith(f"{path}: line {line}: {field + ': ' if field else ''}error: ")
        assert summary == f"{path}: not loaded, 1 error, 0 warnings"


def test_every_shipped_lesson_passes_the_check():
    for name in lesson_names():
        report = check_lesson(resource_dir("lessons") / f"{name}.toml")
        assert report.errors == [], [str(error) for error in report.errors]
        assert report.lesson is not None and report.lesson.name == name
        assert all(finding.line is not None and finding.line >= 1 for finding in report.findings)


def test_a_translation_table_is_checked_with_the_lesson_it_translates(tmp_path):
    """lessons/fr/X.toml holds only words (no scene, answers written as in English): checked alone it is
    no lesson; `relviz lessons check lessons/fr/X.toml` checks X.toml and its translations instead."""
    shipped = resource_dir("lessons")
    report = check_lesson(shipped / "fr" / "04_amplification.toml")
    assert report.errors == [] and report.lesson.path == shipped / "04_amplification.toml"
    (tmp_path / "fr").mkdir()
    (tmp_path / "fr" / "alone.toml").write_text('title = "Seul"\n', encoding="utf-8")  # no lesson beside it
    assert check_lesson(tmp_path / "fr" / "alone.toml").errors


def test_relviz_lessons_check_renders_a_shipped_lesson_and_exits_0():
    path = resource_dir("lessons") / "00_welcome.toml"
    done = run_relviz("lessons", "check", str(path), "--size", "32x24")
    assert done.returncode == 0, done.stdout + done.stderr
    summary = done.stdout.splitlines()[-1]
    lesson = Lesson.load(path)
    pictures = sum(2 if step.animation else 1 for step in lesson.steps)
    assert summary.startswith(f"{path}: {len(lesson.steps)} steps, 0 errors, ")
    assert summary.endswith(f", {pictures} pictures rendered") or ", not rendered: " in summary


def test_a_flat_picture_is_a_warning_and_a_renderer_without_opengl_is_said():
    path = resource_dir("lessons") / "20_school_black_disc.toml"
    flat = check_lesson(path, lambda scenes: [np.zeros((6, 8, 3), np.uint8) for _ in scenes])
    assert flat.errors == [] and flat.rendered == len(flat.lesson.steps) + sum(
        1 for step in flat.lesson.steps if step.animation)
    assert sum("one flat colour" in str(finding) for finding in flat.warnings) == flat.rendered

    def no_gl(scenes):
        raise RuntimeError("no OpenGL 3.3 context\nmore")

    said = check_lesson(path, no_gl)
    assert said.errors == [] and said.rendered == 0 and said.render_note == "no OpenGL 3.3 context"


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return path


def test_a_hand_written_number_a_placeholder_gives_is_a_warning_naming_it(tmp_path):
    path = write(tmp_path, "ring.toml", '''\
        title = "Ring"
        summary = "S."
        [scene]
        observer = { motion = "static", r = 10.0 }
        [[step]]
        text = """The ring is {ring} from the centre,
        that is 44.9° here."""
        ''')
    report = check_lesson(path)
    assert report.errors == [] and [str(w) for w in report.warnings] == [
        f"{path}: line 7: step 1: text: warning: '44.9°' is written by hand: {{ring}} or {{ring.1}} gives it "
        "for this step's scene"]


# -- issue 26, fault 6 ------------------------------------------------------------------------------

def steps_text(count: int, animate: str = "") -> str:
    return "".join(f'\n[[step]]\ntext = "Step {n}."\n{animate}' for n in range(1, count + 1))


def test_a_lesson_of_2000_steps_is_refused_before_any_step_is_read(tmp_path, monkeypatch):
    """16 121 steps × 600 s loaded in 75 s, and 2 000 in the lessons folder delayed the window's start
    from 3.7 s to 38 s: the count is refused before a scene is built."""
    path = tmp_path / "long.toml"
    path.write_text('title = "Long"\nsummary = "S."\n' + steps_text(2000), encoding="utf-8")
    read = []
    original = relviz.teaching.lessons._LessonReader._step
    monkeypatch.setattr(relviz.teaching.lessons._LessonReader, "_step",
                        lambda self, *args: read.append(1) or original(self, *args))
    with pytest.raises(LessonError, match=f"at most {MAX_STEPS} steps in a lesson, got 2000"):
        Lesson.load(path)
    assert read == []
    path.write_text('title = "Long"\nsummary = "S."\n' + steps_text(MAX_STEPS), encoding="utf-8")
    assert len(Lesson.load(path).steps) == MAX_STEPS


def test_many_animations_within_the_step_limit_are_bounded_in_all(tmp_path):
    """Each at most 600 s, but their sum too: the lesson's animations last at most 1800 s."""
    animate = 'animate = { key = "camera.fov", to = 80.0, seconds = 600.0 }\n'
    path = tmp_path / "hours.toml"
    path.write_text('title = "Hours"\nsummary = "S."\n' + steps_text(MAX_STEPS, animate), encoding="utf-8")
    with pytest.raises(LessonError) as raised:
        Lesson.load(path)
    assert (raised.value.step, raised.value.field) == (4, "animate.seconds")
    assert "2400 s up to here; at most 1800 s in all" in str(raised.value)
    path.write_text('title = "Hours"\nsummary = "S."\n' + steps_text(3, animate), encoding="utf-8")
    assert sum(step.animation.seconds for step in Lesson.load(path).steps) == 1800.0


TASK = """\
    title = "Tasks"
    summary = "S."
    [scene]
    observer = {{ motion = "static", r = 10.0 }}
    [[step]]
    text = "Find it."
    [[step.task]]
    prompt = "Click on it."
    find = "{find}"
    order = {order}
    hint = "There."
    explain = "Yes."
    """


@pytest.mark.parametrize("find", ["ring", "image"])
def test_a_task_of_an_order_never_drawn_is_refused_at_load(tmp_path, find):
    star = "\nstar = 32349" if find == "image" else ""
    for order in (1_000_000, MAX_TASK_ORDER + 1):
        path = write(tmp_path, "task.toml", TASK.format(find=find, order=order) + star)
        with pytest.raises(LessonError, match=f"at most {MAX_TASK_ORDER}, got {order}"):
            Lesson.load(path)
    path = write(tmp_path, "task.toml", TASK.format(find=find, order=MAX_TASK_ORDER) + star)
    assert Lesson.load(path).steps[0].tasks[0].order == MAX_TASK_ORDER


def test_the_highest_task_order_is_the_highest_order_drawn():
    from relviz.render.stars import MAX_ORDER

    assert MAX_TASK_ORDER == MAX_ORDER


@pytest.mark.parametrize("where", ["title", "text", "caption", "teacher", "question"])
def test_a_word_too_long_to_wrap_is_refused_wherever_it_is(tmp_path, where):
    """A 120-character word in a title widened the window to 1 468 px and shrank the view to 160×502."""
    word = "W" * 120
    fields = {"title": "One", "text": "Hello.", "caption": "Short.", "teacher": "Note."}
    question = ""
    if where == "question":
        question = f'[[step.question]]\nprompt = "Why {word} ?"\nanswer = 1.0\ntolerance = 0.1\nexplain = "So."\n'
    else:
        fields[where] = f"A {word} word."
    body = "".join(f'{key} = "{value}"\n' for key, value in fields.items())
    path = tmp_path / "word.toml"
    path.write_text(f'title = "W"\nsummary = "S."\n[[step]]\n{body}{question}', encoding="utf-8")
    with pytest.raises(LessonError, match="a word of 120 characters") as raised:
        Lesson.load(path)
    assert raised.value.field == ("question 1.prompt" if where == "question" else where)
    assert raised.value.line == (9 if where == "question" else 4 + list(fields).index(where))


def test_one_unreadable_file_in_the_lessons_folder_is_listed_and_the_rest_too(tmp_path, monkeypatch, capsys):
    """One unreadable file ended relviz lessons half-way, status 2."""
    good = 'title = "{title}"\nsummary = "S."\n[[step]]\ntext = "Hi."\n'
    (tmp_path / "a_first.toml").write_text(good.format(title="First"), encoding="utf-8")
    (tmp_path / "b_latin1.toml").write_bytes(good.format(title="Caf\xe9").encode("latin-1"))
    (tmp_path / "c_folder.toml").mkdir()
    (tmp_path / "d_link.toml").symlink_to(tmp_path / "nowhere")
    (tmp_path / "e_last.toml").write_text(good.format(title="Last"), encoding="utf-8")
    monkeypatch.setattr(relviz.teaching.lessons, "resource_dir", lambda kind: tmp_path)
    assert main(["lessons", "--language", "en"]) == 1
    lines = capsys.readouterr().out.splitlines()
    assert lines[:2] == ["a_first  (1 steps)  First", "    S."] and lines[-2:] == ["e_last  (1 steps)  Last", "    S."]
    assert lines[2] == (f"b_latin1  unreadable: {tmp_path / 'b_latin1.toml'}: line 1: not UTF-8 text "
                        "(byte 0xe9 at offset 12)")
    assert lines[3] == f"c_folder  unreadable: {tmp_path / 'c_folder.toml'}: cannot read: Is a directory"
    assert lines[4].startswith(f"d_link  unreadable: {tmp_path / 'd_link.toml'}: cannot read: ")
    assert len(lines) == 7


# -- issue 26, fault 7 ------------------------------------------------------------------------------

def test_relviz_lessons_escapes_a_lessons_file_name(tmp_path, monkeypatch, capsys):
    """The lesson's key is its file's name: the release's test covers its title and summary."""
    (tmp_path / f"key{ESCAPES}.toml").write_text('title = "T"\nsummary = "S."\n[[step]]\ntext = "Hi."\n',
                                                 encoding="utf-8")
    (tmp_path / f"bad{ESCAPES}.toml").write_text('title = "T"\n', encoding="utf-8")
    monkeypatch.setattr(relviz.teaching.lessons, "resource_dir", lambda kind: tmp_path)
    assert main(["lessons", "--language", "en"]) == 1
    out = capsys.readouterr().out
    assert "\x1b" not in out and "\x07" not in out
    escaped = "\\x1b]0;pwned\\x07\\x1b[2J"
    assert out.splitlines()[0].startswith(f"bad{escaped}  unreadable: ")
    assert f"key{escaped}  (1 steps)  T" in out.splitlines()


def test_relviz_gui_escapes_a_lessons_path_and_text_in_its_errors(tmp_path):
    path = tmp_path / f"evil{ESCAPES}.toml"
    path.write_text(f'title = {json.dumps("T" + ESCAPES)}\nsummary = "S."\n[[step]]\ntext = "Hi."\n'
                    'labels = ["N\\u001b[2J"]\n', encoding="utf-8")
    done = run_relviz("gui", "--lesson", str(path), QT_QPA_PLATFORM="offscreen")
    assert done.returncode == 2
    assert "\x1b" not in done.stderr and "\x07" not in done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(
        f"relviz gui: error: --lesson: {tmp_path}/evil\\x1b]0;pwned\\x07\\x1b[2J.toml: line 5: step 1: labels: "
        "'N\\x1b[2J' is not a label; known: "), lines


MUTANT_VALUES = ["-1.0", "0", "1e400", "nan", "true", '"x"', "[]", "{}", '"{ring}"', '"{nothing}"', "999999999",
                 '"start"', "359.5", '"' + "W" * 60 + '"', '"\\u001b[2J"']


def test_mutants_of_shipped_lessons_give_reports_never_tracebacks(tmp_path):
    """Thirty shipped lessons each with one line deleted, given another value, cut short or with a stray
    table: the check reports (each error one line, with its line), it never raises. (Run by hand
    with other seeds: 270 mutants, none raised.)"""
    import random

    chooser = random.Random(26)
    sources = [resource_dir("lessons") / f"{name}.toml" for name in ("00_welcome", "04_amplification",
                                                                     "09_radial_plunge")]
    errors = 0
    for _ in range(30):
        source = chooser.choice(sources)
        lines = source.read_text(encoding="utf-8").splitlines()
        at, how = chooser.randrange(len(lines)), chooser.random()
        if how < 0.3:
            del lines[at]
        elif how < 0.8 and "=" in lines[at]:
            lines[at] = lines[at].split("=", 1)[0] + "= " + chooser.choice(MUTANT_VALUES)
        elif how < 0.9:
            lines.insert(at, chooser.choice(["[[step]]", "[[step.task]]", "[[step.question]]", "[scene]"]))
        else:
            lines[at] = lines[at][:chooser.randrange(len(lines[at]) + 1)]
        path = tmp_path / source.name
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        report = check_lesson(path)
        for finding in report.findings:
            assert "\n" not in str(finding) and str(finding).startswith(f"{path}: ")
            assert not finding.error or finding.line is not None, str(finding)
        errors += bool(report.errors)
    assert errors >= 10  # most mutants are broken: the check is not passing them unread
