"""The lessons' questions and find-it tasks, checked against the physics of their steps.

Every numeric answer is recomputed here from its step's scene (the way test_narration recomputes the
narration's numbers), written to the digits the lesson gives; some multiple-choice answers are read
off the traced rays. Every find-it task is solved independently (rays traced exactly and a root
found with brentq, not the deflection table the judge uses): the true place must be accepted and a
place three tolerances away refused. The format's errors name their field.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from relviz.teaching.lessons import LessonError, Lesson, lesson_names
from relviz.physics.camera import direction_to_pixel
from relviz.physics.orbits import hyperbolic_threshold_speed, tau_at_radius
from relviz.physics.rays import ORIGIN_NAMES
from relviz.teaching.questions import NO_BREAK, Question, Task, star_image_pixel, trace_pixels, with_unit
from relviz.view import View

from test_narration import (L00, L01, L02, L03, L04, L05, L06, L07, L08, L09, L10, Look, circular_periods,
                            diameter, lesson, scene, seen_angle_from_motion, sky_angle_from_motion, speed, star,
                            tau_at)

SIZE = (800, 600)  # the view the tasks are judged in (any size: the tolerance is in its pixels)


def static_shift(name, number, r):
    """1 + z of the sky seen by a static observer at r (in the step's scene), looking away from the hole."""
    return Look(scene(name, number, **{"observer.motion": "static", "observer.r": r})).one_plus_z(180.0)


def photon_sphere():
    """The r of least impact parameter b = r/√(1 − 2/r): where light circles the hole."""
    return minimize_scalar(lambda r: r / math.sqrt(1 - 2 / r), bounds=(2.1, 10.0), method="bounded",
                           options={"xatol": 1e-10}).x


def speed_at_radius(name, number, r):
    """Speed relative to the static observers where the step's orbit (coming in) reaches r."""
    s = scene(name, number)
    return speed(s.with_changes({"observer.tau": tau_at_radius(s.trajectory(), r, direction=-1)}))


# (lesson, step, question): (the answer computed for that step's scene, decimals the lesson writes)
NUMERIC = {
    (L00, 1, 1): (photon_sphere, 0),
    (L00, 3, 1): (lambda: brentq(lambda r: static_shift(L00, 3, r) ** -4 - 2.0, 2.1, 50.0), 2),
    (L01, 2, 1): (lambda: seen_angle_from_motion(Look(scene(L01, 2)), 90.0), 1),
    (L01, 4, 1): (lambda: brentq(lambda v: 2 * sky_angle_from_motion(Look(scene(L01, 4, **{"observer.speed": v})),
                                                                      scene(L01, 4).camera.fov / 2) - 180.0,
                                 0.1, 0.95), 3),
    (L01, 6, 1): (lambda: brentq(lambda a: Look(scene(L01, 6, **{"observer.speed": 0.6, "camera.look": "forward"}))
                                 .one_plus_z(a) - 1.0, 1.0, 179.0), 1),
    (L02, 2, 2): (lambda: brentq(lambda r: Look(scene(L02, 2, **{"observer.r": r})).edge() - 10.0, 10.0, 60.0), 1),
    (L03, 2, 1): (lambda: Look(scene(L03, 2)).edge(), 0),
    (L03, 3, 1): (lambda: brentq(lambda r: static_shift(L03, 3, r) ** -4 - 100.0, 2.01, 3.0), 3),
    (L04, 2, 1): (lambda: Look(scene(L04, 2)).at(30.0, 90.0)[2], 2),
    (L05, 1, 1): (lambda: Look(scene(L05, 1)).image(star(32548), 0)[0]
                  + Look(scene(L05, 1)).image(star(32548), 1)[0], 1),
    (L05, 3, 1): (lambda: 3600 * (Look(scene(L05, 1)).ring(4 * math.pi) - Look(scene(L05, 1)).edge(90.0)), 1),
    (L06, 1, 1): (lambda: speed(scene(L06, 1, **{"observer.r": 10.0})), 3),
    (L06, 3, 1): (lambda: Look(scene(L06, 3)).one_plus_z(180.0) ** 4, 1),
    (L06, 5, 1): (lambda: circular_periods(scene(L06, 5, **{"observer.r": 30.0}))[0], 1),
    (L07, 1, 1): (lambda: speed_at_radius(L07, 1, 10.0), 3),
    (L08, 1, 1): (lambda: hyperbolic_threshold_speed(3.1), 4),
    (L09, 1, 1): (lambda: speed(scene(L09, 1, **{"observer.r": 8.0})), 1),
    (L09, 3, 2): (lambda: Look(scene(L09, 3, **{"observer.r": 0.5, "camera.look": "backward"})).one_plus_z(), 1),
    (L10, 5, 1): (lambda: Look(scene(L10, 5, **{"observer.tau": tau_at(L10, 5, 0.25)})).one_plus_z(), 2),
}


def blue_choices(look):
    """Lesson 01 step 5's choices, from the rays: ahead blue, behind blue, all equal, 90° blue."""
    ahead, behind, side = (look.one_plus_z(a) for a in (0.0, 180.0, 90.0))
    return [ahead < 1, behind < 1, abs(ahead - behind) < 1e-9, side < 1]


def direction_choices(look):
    """Lesson 02 step 4's choices: the same shift everywhere, least toward the hole (5° outside its
    edge), least away from it."""
    toward, away = look.one_plus_z(look.edge() + 5.0), look.one_plus_z(180.0)
    return [abs(toward - away) < 1e-12, toward < away - 1e-12, away < toward - 1e-12]


def origin_choices(look):
    """Lesson 10 step 2's choices, from the origin of the ray at the silhouette's centre."""
    origin = ORIGIN_NAMES[look.at(0.0)[0]]
    return [origin == "white-hole", origin == "horizon", origin not in ORIGIN_NAMES]


def crossing_choices():
    """Lesson 09 step 3's choices: the silhouette's size just before and after r = 2 differs by a
    hair (smooth), and the sky behind is still seen (not black), redshifted by 2."""
    before, after = (diameter(Look(scene(L09, 3, **{"observer.r": r}))) for r in (2.0 + 1e-4, 2.0 - 1e-4))
    behind = Look(scene(L09, 3, **{"observer.r": 2.0, "camera.look": "backward"})).at(0.0)
    smooth = abs(after - before) < 0.01
    return [smooth, not smooth, behind[0] != 0]


# (lesson, step, question): which choices the physics makes true (the right one alone)
CHOICES = {
    (L01, 5, 1): lambda: blue_choices(Look(scene(L01, 5))),
    (L02, 4, 1): lambda: direction_choices(Look(scene(L02, 4))),
    (L10, 2, 1): lambda: origin_choices(Look(scene(L10, 2))),
    (L09, 3, 1): crossing_choices,
}


def all_questions():
    for name in sorted(lesson_names()):
        for number, step in enumerate(lesson(name).steps, start=1):
            for index, question in enumerate(step.questions, start=1):
                yield (name, number, index), question


def all_tasks():
    for name in sorted(lesson_names()):
        for number, step in enumerate(lesson(name).steps, start=1):
            for index, task in enumerate(step.tasks, start=1):
                yield (name, number, index), task


QUESTIONS = dict(all_questions())
TASKS = dict(all_tasks())


def test_every_lesson_asks_at_least_two_questions_and_there_are_enough_tasks():
    per_lesson = {name: sum(len(step.questions) for step in lesson(name).steps) for name in lesson_names()}
    assert min(per_lesson.values()) >= 2, per_lesson
    assert len(QUESTIONS) >= 30
    assert len(TASKS) >= 8
    assert {task.find for task in TASKS.values()} == {"image", "ring", "edge", "bluest", "reddest"}


def test_every_numeric_answer_has_its_computation():
    numeric = {key for key, question in QUESTIONS.items() if question.numeric}
    assert numeric == set(NUMERIC)


@pytest.mark.parametrize("key", sorted(NUMERIC), ids=[f"{k[0][:2]}-{k[1]}-{k[2]}" for k in sorted(NUMERIC)])
def test_each_numeric_answer_is_the_physics_of_its_step(key):
    compute, decimals = NUMERIC[key]
    question = QUESTIONS[key]
    value = compute()
    assert f"{question.answer:.{decimals}f}" == f"{value:.{decimals}f}", f"{key}: the answer should be {value}"
    assert 0 < question.tolerance <= max(0.05 * abs(value), 10.0 ** -decimals)  # no answer-for-all tolerance


@pytest.mark.parametrize("key", sorted(CHOICES), ids=[f"{k[0][:2]}-{k[1]}-{k[2]}" for k in sorted(CHOICES)])
def test_multiple_choice_answers_read_off_the_rays(key):
    truth = CHOICES[key]()
    assert len(truth) == len(QUESTIONS[key].choices)
    assert [index for index, true in enumerate(truth) if true] == [QUESTIONS[key].answer]


def test_predict_questions_hold_back_the_steps_set():
    """A predict question's step starts from the previous scene, which differs in what the step sets."""
    predicting = [(key, lesson(key[0]).steps[key[1] - 1]) for key, q in QUESTIONS.items() if q.predict]
    assert len(predicting) >= 4
    for key, step in predicting:
        before = step.asking.before
        assert any(before.get(name) != value for name, value in step.changes.items()), key


def pixel_of(look, angle_deg, toward_deg, shown=None):
    """Where the ray at angle_deg from the centre of `look` toward a screen direction is drawn in the
    view `shown` (SIZE; default: the same look)."""
    shown = shown or look
    camera = shown.scene.camera
    local = look.directions([angle_deg], toward_deg)[0]
    x, y, _ = direction_to_pixel(local @ shown.view.camera_basis, *SIZE, camera.fov, camera.projection)
    return float(x), float(y)


def solved(key, task):
    """An independent solution of the task: a pixel on what it asks for, and the screen direction
    (0 right, 90 up) in which moving away from it leaves it."""
    look = Look(scene(key[0], key[1]))
    if task.find == "image":
        toward = look.image_toward(star(task.star), task.order)
        return pixel_of(look, look.image(star(task.star), task.order)[0], toward), toward
    if task.find == "ring":  # found from the hole's direction: the view may be turned off it
        centred = Look(look.scene.with_changes({"camera.yaw": 0.0, "camera.pitch": 0.0}))
        return pixel_of(centred, centred.ring(task.order * math.pi, 90.0), 90.0, shown=look), 90.0
    if task.find == "edge":
        for toward in (90.0, 0.0, 180.0, 270.0):
            for angle in look.transitions(toward):
                sides = {ORIGIN_NAMES[look.at(angle + d, toward)[0]] for d in (-1e-6, 1e-6)}
                if not task.between or sides == set(task.between):
                    x, y = pixel_of(look, angle, toward)
                    if 0 <= x <= SIZE[0] and 0 <= y <= SIZE[1]:
                        return (x, y), toward
        raise AssertionError(f"{key}: no such edge in view")
    width, height = SIZE  # bluest / reddest: the least / greatest 1 + z found by a search of its own
    sign = 1.0 if task.find == "bluest" else -1.0
    xs, ys = np.meshgrid(np.linspace(0, width, 161), np.linspace(0, height, 121))
    traced = trace_pixels(View.from_scene(look.scene), xs.ravel(), ys.ravel(), width, height)
    shift = sign * np.asarray(traced.one_plus_z)
    shift[~np.isfinite(shift)] = np.inf  # no light: never the answer
    best = int(np.argmin(shift))
    x, y = float(xs.ravel()[best]), float(ys.ravel()[best])
    return (x, y), math.degrees(math.atan2(height / 2 - y, x - width / 2)) + 180.0


@pytest.mark.parametrize("key", sorted(TASKS), ids=[f"{k[0][:2]}-{k[1]}-{k[2]}" for k in sorted(TASKS)])
def test_each_task_accepts_its_true_place_and_refuses_a_wrong_one(key):
    task = TASKS[key]
    view = View.from_scene(scene(key[0], key[1]))
    (x, y), away = solved(key, task)
    right = task.judge(view, x, y, *SIZE)
    assert right.right and right.text.startswith("Found it.")
    if task.find == "image":  # the judge's target (the table's inverse) agrees with the root finding
        tx, ty = task.target(view, *SIZE)
        assert math.hypot(tx - x, ty - y) < 1.0
    if task.find in ("bluest", "reddest"):
        away += 180.0 if (x in (0, SIZE[0]) or y in (0, SIZE[1])) else 0.0  # into the view from an edge
    distance = 3 * task.tolerance
    wrong_x, wrong_y = x + distance * math.cos(math.radians(away)), y - distance * math.sin(math.radians(away))
    wrong = task.judge(view, wrong_x, wrong_y, *SIZE)
    assert not wrong.right and wrong.text == "Not there. " + task.hint


def test_questions_judge_choices_and_numbers():
    choice = Question(prompt="Which?", answer=1, explain=("a is wrong", "b is right"), choices=("a", "b"))
    assert choice.judge(0) == choice.judge(0) and not choice.judge(0).right
    assert choice.judge(0).text == "Not quite. a is wrong"
    assert choice.judge(1).right and choice.judge(1).text == "Right. b is right"
    number = Question(prompt="How far?", answer=3.1, explain=("Because.",), tolerance=0.05, unit="M")
    assert not number.judge("3.2").right and "too high" in number.judge("3.2").text
    assert not number.judge(3.0).right and "too low" in number.judge(3.0).text
    assert number.judge("3,12").right and number.judge("3.12").text == f"Right: 3.1{NO_BREAK}M. Because."
    assert not number.judge("three").right and not number.judge("nan").right
    assert with_unit(19.3, "°") == "19.3°" and with_unit(0.954, "c") == f"0.954{NO_BREAK}c"


def test_an_image_outside_the_view_is_said_so():
    view = View.from_scene(scene(L05, 1))
    canopus = Task(prompt="p", find="image", hint="h", explain="e", star=30438, order=0)
    assert star_image_pixel(view, 30438, 0, *SIZE) is None
    verdict = canopus.judge(view, 400, 300, *SIZE)
    assert not verdict.right and "not in the view" in verdict.text


BAD = [
    ('[[step.question]]\nprompt = "?"\nchoices = ["a", "b"]\nanswer = 3\nexplain = ["x", "y"]', "question 1.answer"),
    ('[[step.question]]\nprompt = "?"\nchoices = ["a", "b"]\nanswer = 1\nexplain = ["x"]', "question 1.explain"),
    ('[[step.question]]\nprompt = "?"\nanswer = 2.0\nexplain = "x"', "question 1.tolerance"),
    ('[[step.question]]\nprompt = "?"\nanswer = "two"\ntolerance = 1.0\nexplain = "x"', "question 1.answer"),
    ('[[step.question]]\nprompt = ""\nanswer = 1.0\ntolerance = 1.0\nexplain = "x"', "question 1.prompt"),
    ('[[step.question]]\nprompt = "?"\nanswer = 1.0\ntolerance = 1.0\nexplain = "x"\npredict = true',
     "question.predict"),
    ('[[step.question]]\nprompt = "?"\nanswer = 1.0\ntolerance = 1.0\nexplain = "x"\ncolour = 1', "question 1.colour"),
    ('[[step.task]]\nprompt = "?"\nfind = "sirius"\nhint = "h"\nexplain = "e"', "task 1.find"),
    ('[[step.task]]\nprompt = "?"\nfind = "image"\nhint = "h"\nexplain = "e"', "task 1.star"),
    ('[[step.task]]\nprompt = "?"\nfind = "image"\nstar = 999999999\nhint = "h"\nexplain = "e"', "task 1.star"),
    ('[[step.task]]\nprompt = "?"\nfind = "edge"\nbetween = ["sky", "moon"]\nhint = "h"\nexplain = "e"',
     "task 1.between"),
    ('[[step.task]]\nprompt = "?"\nfind = "ring"\norder = 0\nhint = "h"\nexplain = "e"', "task 1.order"),
    ('[[step.task]]\nprompt = "?"\nfind = "bluest"\ntolerance = -1\nhint = "h"\nexplain = "e"', "task 1.tolerance"),
    ('[[step.task]]\nprompt = "?"\nfind = "bluest"\nexplain = "e"', "task 1.hint"),
    ('teacher = 3', "teacher"),
]


@pytest.mark.parametrize("table, field", BAD, ids=[field for _, field in BAD])
def test_bad_questions_and_tasks_name_their_field(tmp_path, table, field):
    path = tmp_path / "bad.toml"
    path.write_text('title = "t"\nsummary = "s"\n[[step]]\ntext = "x"\n' + table + "\n", encoding="utf-8")
    with pytest.raises(LessonError) as error:
        Lesson.load(path)
    assert error.value.step == 1 and error.value.field == field, str(error.value)
