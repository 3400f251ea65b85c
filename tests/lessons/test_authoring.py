"""The lesson being written (relviz/teaching/authoring.py), without a window: recorded scenes come back
from the saved file exactly, every edit undoes to the lesson before it, and a bad lesson is refused
with the file, the step and the field before anything is written."""

from __future__ import annotations

import pytest

from relviz.scene import Scene
from relviz.teaching.authoring import (
    Draft,
    LessonEditor,
    check_draft,
    file_name,
    my_lessons,
    my_lessons_folder,
    placeholder_offers,
)
from relviz.teaching.lessons import LessonError, lesson_names, load_lesson
from relviz.teaching.placeholders import resolve, value
from relviz.teaching.questions import QuestionError

HIP_SIRIUS = 32349


def same_steps(one, other) -> None:
    """Two lessons' steps alike in everything a student sees and is asked."""
    assert len(one.steps) == len(other.steps)
    for number, (a, b) in enumerate(zip(one.steps, other.steps), start=1):
        where = f"step {number}"
        assert a.scene == b.scene, where
        assert (a.title, a.text, a.caption, a.teacher, a.labels, a.divided) == (
            b.title, b.text, b.caption, b.teacher, b.labels, b.divided), where
        assert (a.questions, a.tasks, a.animation) == (b.questions, b.tasks, b.animation), where
        assert a.asking.before == b.asking.before, where


@pytest.mark.parametrize("name", lesson_names())
def test_every_shipped_lesson_comes_back_from_its_draft(name, tmp_path):
    """load → draft → save → load: the same lesson (scenes, words, questions, tasks, animations)."""
    lesson = load_lesson(name)
    saved = Draft.from_lesson(lesson).save(tmp_path / f"{name}.toml")
    same_steps(saved, lesson)
    same_steps(load_lesson(str(tmp_path / f"{name}.toml")), lesson)
    assert saved.level == lesson.level
    assert Draft.from_lesson(saved) == Draft.from_lesson(lesson)  # the words as written, placeholders kept


def test_placeholders_are_saved_as_written_and_resolved_on_loading(tmp_path):
    editor = written_lesson()
    editor.set_words(0, text="The silhouette is {silhouette} across.")
    editor.add_question(0, {"prompt": "How far is the ring?", "answer": "{ring}", "tolerance": 0.2, "unit": "°",
                            "explain": "At {ring}."})
    lesson = editor.draft.save(tmp_path / "p.toml")
    text = (tmp_path / "p.toml").read_text(encoding="utf-8")
    assert 'text = "The silhouette is {silhouette} across."' in text and 'answer = "{ring}"' in text
    question = lesson.steps[0].questions[0]
    assert "{" not in lesson.steps[0].text and "{" not in question.explain[0]
    assert question.answer == round(value("ring", lesson.steps[0].scene), 1)
    words = [(step.title, step.text, step.questions) for step in Draft.from_lesson(lesson).steps]
    assert words == [(step.title, step.text, step.questions) for step in editor.draft.steps]


def recorded_scenes() -> list[Scene]:
    """Three views a teacher might fly to: hovering, then falling in, then looking ahead on an orbit."""
    first = Scene.from_dict({"observer": {"motion": "static", "r": 10.0}, "camera": {"look": "hole", "fov": 90.0},
                             "sky": {"background": "milky-way", "stars": True}})
    second = first.with_changes({"observer.motion": "free-fall", "observer.r": 6.0, "observer.tau": 1.25,
                                 "effects.doppler": False})
    third = second.with_changes({"observer.motion": "circular", "observer.r": 7.0, "camera.look": "forward",
                                 "camera.yaw": 12.5})
    return [first, second, third]


def written_lesson() -> LessonEditor:
    editor = LessonEditor()
    editor.set_lesson(title="Three views", summary="Hover, fall, orbit.")
    for number, scene in enumerate(recorded_scenes(), start=1):
        index = editor.add_step(scene, labels=("silhouette",) if number == 1 else ())
        editor.set_words(index, title=f"View {number}", text=f"What view {number} shows.")
    return editor


def test_recorded_scenes_come_back_exactly_from_the_file(tmp_path):
    editor = written_lesson()
    path = tmp_path / "three.toml"
    editor.draft.save(path)
    lesson = load_lesson(str(path))
    assert [step.scene.with_changes(title="") for step in lesson.steps] == recorded_scenes()
    assert [step.title for step in lesson.steps] == ["View 1", "View 2", "View 3"]
    assert lesson.steps[0].labels == ("silhouette",) and lesson.steps[1].labels == ()
    assert lesson.title == "Three views" and lesson.summary == "Hover, fall, orbit."
    # a later step's set names only what changed since the step before
    assert dict(lesson.steps[2].changes) == {"observer.motion": "circular", "observer.r": 7.0,
                                             "camera.look": "forward", "camera.yaw": 12.5}
    assert Draft.from_lesson(lesson).to_toml() == path.read_text(encoding="utf-8")


def test_every_edit_undoes_to_the_lesson_before_it_and_redoes():
    editor = written_lesson()
    editor.open(editor.draft)  # the history starts here
    assert not editor.can_undo
    history = [editor.draft]
    edits = [lambda: editor.move_step(2, 0), lambda: editor.duplicate_step(1), lambda: editor.delete_step(0),
             lambda: editor.set_labels(0, ("Einstein ring",)),
             lambda: editor.set_words(1, caption="A caption.", teacher="A note."),
             lambda: editor.add_question(0, {"prompt": "How far?", "answer": 6.0, "tolerance": 0.1, "unit": "M",
                                             "explain": "It says so."}),
             lambda: editor.add_task(0, {"prompt": "Find Sirius.", "find": "image", "star": HIP_SIRIUS, "order": 1,
                                         "hint": "Far side.", "explain": "There."}),
             lambda: editor.set_animation(1, "observer.tau", 3.0, 4.0),
             lambda: editor.remove_question(0, 0), lambda: editor.set_lesson(title="Renamed")]
    for edit in edits:
        edit()
        assert editor.draft != history[-1]
        history.append(editor.draft)
    assert [step.title for step in history[1].steps] == ["View 3", "View 1", "View 2"]
    assert history[2].steps[1] == history[2].steps[2]
    assert history[8].steps[1].animation["from"] == recorded_scenes()[0].get("observer.tau")
    for draft in reversed(history[:-1]):
        editor.undo()
        assert editor.draft == draft
    assert not editor.can_undo
    for draft in history[1:]:
        editor.redo()
        assert editor.draft == draft
    assert not editor.can_redo


def test_typing_is_one_undo_and_a_new_edit_forgets_the_redo():
    editor = written_lesson()
    before = editor.draft
    for typed in ("T", "Th", "The ring"):
        editor.set_words(0, text=typed)
    editor.undo()
    assert editor.draft == before
    editor.redo()
    editor.set_words(1, text="Other")  # another step's words: a step of their own
    editor.undo()
    assert editor.draft.steps[0].text == "The ring" and editor.draft.steps[1].text == "What view 2 shows."
    editor.undo()
    editor.set_words(2, title="New")
    assert not editor.can_redo


def test_the_animation_starts_at_the_recorded_time(tmp_path):
    editor = written_lesson()
    editor.set_animation(1, "observer.tau", 4.0, 8.0)
    lesson = editor.draft.save(tmp_path / "a.toml")
    animation = lesson.steps[1].animation
    assert (animation.key, animation.start, animation.end, animation.seconds) == ("observer.tau", 1.25, 4.0, 8.0)
    assert lesson.steps[1].scene_at(8.0).observer.tau == 4.0
    assert lesson.steps[2].animation is None


def test_a_bad_lesson_is_refused_naming_file_step_and_field_and_nothing_is_written(tmp_path):
    editor = written_lesson()
    editor.set_words(1, text="")
    path = tmp_path / "bad.toml"
    with pytest.raises(LessonError) as refused:
        editor.draft.save(path)
    assert (refused.value.source, refused.value.step, refused.value.field) == (str(path), 2, "text")
    assert not path.exists()
    editor.set_words(1, text="Back.")
    editor.set_animation(0, "observer.r", 1.0, 5.0)  # a static observer inside the horizon
    with pytest.raises(LessonError) as refused:
        editor.draft.save(path)
    assert (refused.value.step, refused.value.field) == (1, "animate.to") and not path.exists()


def test_a_bad_question_or_task_is_refused_at_once_naming_its_field():
    editor = written_lesson()
    before = editor.draft
    with pytest.raises(QuestionError, match="question 1.tolerance"):
        editor.add_question(0, {"prompt": "How far?", "answer": 6.0, "explain": "So."})
    with pytest.raises(QuestionError, match="task 1.star: HIP 999999 is not in the star catalogue"):
        editor.add_task(0, {"prompt": "Find it.", "find": "image", "star": 999999, "hint": "h", "explain": "e"})
    assert editor.draft == before and not editor.can_redo


def test_my_lessons_folder_and_free_file_names(tmp_path):
    folder = my_lessons_folder(tmp_path)
    assert folder == tmp_path / "lessons" and my_lessons(folder) == []
    folder.mkdir()
    first = file_name("The silhouette, seen from r = 3 M!", folder)
    assert first.name == "the_silhouette_seen_from_r_3_m.toml"
    first.write_text("", encoding="utf-8")
    assert file_name("The silhouette, seen from r = 3 M!", folder).name == "the_silhouette_seen_from_r_3_m_2.toml"
    assert file_name("???", folder).name == "lesson.toml"
    assert my_lessons(folder) == [first]


def test_the_editor_offers_each_placeholder_of_the_step_with_its_value_in_the_readers_language():
    scene = Scene.from_dict({"observer": {"motion": "static", "r": 10.0}})
    offers = dict(placeholder_offers(scene, ("Sirius",)))
    assert offers["{r}"] == "10\u00a0M" and offers["{ring}"] == resolve("{ring}", scene)
    assert abs(float(offers["{ring}"].rstrip("°")) - value("ring", scene)) <= 0.05 + 1e-12
    assert {"{image.Sirius.0}", "{image.Sirius.1}"} <= set(offers)
    assert "{period}" not in offers  # a static observer has no orbit: not offered
    assert dict(placeholder_offers(scene, (), "fr"))["{ring}"] == offers["{ring}"].replace(".", ",")


def test_the_check_of_the_lesson_being_written_names_it_its_line_step_and_field():
    editor = LessonEditor()
    editor.set_lesson(title="Ring", summary="S.")
    scene = Scene.from_dict({"observer": {"motion": "static", "r": 10.0}})
    editor.add_step(scene)
    written = resolve("{ring}", scene)
    editor.set_words(0, text=f"The ring is {written} from the centre.")
    report = check_draft(editor.draft)
    assert report.errors == [] and [(w.source, w.step, w.field) for w in report.warnings] == [
        ("the lesson being written", 1, "text")]
    assert f"'{written}' is written by hand: {{ring}} or {{ring.1}} gives it" in str(report.warnings[0])
    line = report.warnings[0].line
    assert f'text = "The ring is {written}' in editor.draft.to_toml().splitlines()[line - 1]
    editor.set_words(0, text="The ring is {ring} from the centre.")
    editor.add_task(0, {"prompt": "Click.", "find": "ring", "order": 8, "hint": "H.", "explain": "E."})
    report = check_draft(editor.draft, "/somewhere/ring.toml")
    assert [str(error).split(": error: ")[0] for error in report.errors] == [
        f"/somewhere/ring.toml: line {report.errors[0].line}: step 1: task 1.find"]
    assert "could never be found" in str(report.errors[0])
