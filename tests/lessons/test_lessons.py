"""Lessons: the shipped files load and play, the format's rules hold, and bad files are named."""

import math
import os
import subprocess
import sys
import textwrap

import pytest

from relviz.teaching import lessons
from relviz.teaching.lessons import (
    DEFAULT_LESSON, DEFAULT_STEP, FAR_FACTOR, Animation, Lesson, LessonError, Step, lesson_names,
    load_lesson)
from relviz.physics import orbits
from relviz.physics.orbits import R_MIN
from relviz.resources import resource_dir
from relviz.scene import FIELDS, Scene

SHIPPED = lesson_names()

TOPICS = ("special_relativity", "light_bending", "blueshift", "amplification", "multiple_images",
          "circular", "whirl", "hyperbolic", "plunge", "maximal")


def write_lesson(tmp_path, body: str, name: str = "bad.toml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(body), encoding="utf-8")
    return path


def flat(scene: Scene) -> dict:
    """The scene as {dotted key: value}."""
    return {key: scene.get(key) for key in FIELDS}


def assert_playable(scene: Scene) -> None:
    """The scene validates and its observer.tau lies on its trajectory."""
    scene.validate()
    trajectory = scene.trajectory()
    if trajectory is not None:
        state = trajectory.state(scene.observer.tau)
        assert math.isfinite(state.r) and state.r > 0


# -- the shipped lessons -------------------------------------------------------------------------

@pytest.mark.parametrize("name", SHIPPED)
def test_every_step_and_every_animation_point_is_playable(name):
    lesson = load_lesson(name)
    assert lesson.name == name and lesson.title and lesson.summary and lesson.steps
    for step in lesson.steps:
        assert step.title and step.text
        assert_playable(step.scene)
        if step.animation is not None:
            for t in (0.0, step.animation.seconds / 2, step.animation.seconds):
                assert_playable(step.scene_at(t))


@pytest.mark.parametrize("name", SHIPPED)
def test_a_step_changes_only_what_its_set_names(name):
    steps = load_lesson(name).steps
    for before, after in zip(steps, steps[1:]):
        old, new = flat(before.scene), flat(after.scene)
        changed = {key for key in FIELDS if old[key] != new[key]}
        assert changed <= set(after.changes), f"{after.title}: {changed - set(after.changes)}"
        for key, value in after.changes.items():
            assert new[key] == value


def test_teaching_order_covers_the_papers_sections_and_starts_at_the_default():
    assert SHIPPED == lesson_names()
    assert SHIPPED[0] == DEFAULT_LESSON
    prefixes = [int(name.split("_")[0]) for name in SHIPPED]
    assert prefixes == sorted(prefixes) and len(set(prefixes)) == len(prefixes)
    positions = [next(i for i, name in enumerate(SHIPPED) if topic in name) for topic in TOPICS]
    assert positions == sorted(positions)
    assert {path.stem for path in resource_dir("lessons").glob("*.toml")} == set(SHIPPED)


def test_teaching_order_is_numeric_then_unnumbered_by_name(tmp_path, monkeypatch):
    for stem in ("10_late", "2_early", "appendix", "01_first"):
        write_lesson(tmp_path, "", f"{stem}.toml")
    monkeypatch.setattr(lessons, "resource_dir", lambda kind: tmp_path)
    assert lesson_names() == ["01_first", "2_early", "10_late", "appendix"]


def test_the_app_opens_on_the_milky_way_behind_the_hole():
    scene = load_lesson(DEFAULT_LESSON).steps[DEFAULT_STEP].scene
    assert scene.sky.background == "milky-way" and scene.sky.stars
    assert scene.camera.look == "hole" and scene.effects.lensing
    assert scene.observer.motion == "static" and scene.observer.r == 10.0


def test_loading_by_name_and_by_path_agree():
    path = resource_dir("lessons") / "02_light_bending.toml"
    assert Lesson.load(path) == load_lesson("02_light_bending") == Lesson.load(str(path))


def test_an_unknown_lesson_name_lists_the_shipped_ones():
    with pytest.raises(LessonError, match="02_light_bending"):
        load_lesson("no_such_lesson")


# -- what the lessons teach ----------------------------------------------------------------------

def test_special_relativity_adds_speed_then_doppler_then_intensity_in_flat_space():
    steps = load_lesson("01_special_relativity").steps
    assert all(step.scene.spacetime.mass == 0 for step in steps)
    speeds = [step.scene.observer.speed for step in steps[:4]]
    assert speeds == [0.0, 0.3, 0.6, 0.9]
    switched_on = [[name for name in ("aberration", "doppler", "intensity")
                    if getattr(step.scene.effects, name)] for step in steps]
    assert switched_on[0] == ["aberration"] and switched_on[-1] == ["aberration", "doppler", "intensity"]
    assert all(not step.scene.effects.lensing for step in steps)
    last = steps[-1].animation
    assert (last.key, last.start, last.end) == ("observer.speed", 0.0, 0.9)


def test_light_bending_puts_the_hole_toward_latitude_minus_32_4():
    scene = load_lesson("02_light_bending").steps[0].scene
    assert scene.camera.look == "hole" and scene.observer.latitude == pytest.approx(32.4)
    assert not scene.effects.lensing
    assert load_lesson("02_light_bending").steps[1].scene.effects.lensing


def test_the_ghost_image_zoom_is_aimed_at_the_silhouette_edge():
    """The edge of a static observer's silhouette is at Synge's angle from the hole."""
    steps = load_lesson("05_multiple_images").steps
    zooms = [step for step in steps if step.animation and step.animation.key == "camera.fov"]
    assert zooms[0].animation.start == 90.0 and zooms[-1].animation.end <= 0.1
    for step in zooms:
        r = step.scene.observer.r
        synge = math.degrees(math.asin(3.0 * math.sqrt(3.0) * math.sqrt(1.0 - 2.0 / r) / r))
        assert step.scene.camera.pitch == pytest.approx(synge, abs=1e-3)


def test_the_circular_orbit_animation_is_one_orbit():
    step = load_lesson("06_circular_orbits").steps[-1]
    trajectory = step.scene.trajectory()
    turned = trajectory.state(step.animation.end).phi - trajectory.state(step.animation.start).phi
    assert turned == pytest.approx(2.0 * math.pi, abs=1e-4)


@pytest.mark.parametrize("name", ["07_zoom_whirl", "08_hyperbolic_flybys"])
def test_orbit_animations_come_from_far_away_to_periastron(name):
    for step in load_lesson(name).steps:
        if step.animation is None:
            continue
        trajectory = step.scene.trajectory()
        assert trajectory.state(step.animation.start).r > 30.0
        assert step.animation.start < 0.0 <= step.animation.end   # τ = 0 is the periastron


def test_the_fly_bys_are_just_above_their_threshold_speeds():
    for step in load_lesson("08_hyperbolic_flybys").steps:
        r_p, v = step.scene.observer.r_periastron, step.scene.observer.v_infinity
        threshold = math.sqrt(4.0 - r_p) / (r_p - 2.0)
        assert threshold < v < 1.01 * threshold


def test_the_plunge_crosses_the_horizon_and_ends_at_the_singularity():
    steps = load_lesson("09_radial_plunge").steps
    plunge = next(step for step in steps if step.animation)
    trajectory = plunge.scene.trajectory()
    assert trajectory.state(plunge.animation.start).r > 2.0
    assert trajectory.state(plunge.animation.end).r == pytest.approx(R_MIN)
    assert {step.scene.camera.look for step in steps} >= {"forward", "right"}


def test_the_maximal_extension_is_seen_from_inside_the_horizon():
    steps = load_lesson("10_maximal_extension").steps
    inside = [step.scene for step in steps if step.scene.trajectory().state(step.scene.observer.tau).r < 2]
    assert {scene.spacetime.extension for scene in inside} == {"collapse", "maximal"}


# -- animations ----------------------------------------------------------------------------------

def test_an_animation_is_linear_in_time_and_clamped():
    animation = Animation(key="camera.fov", start=90.0, end=10.0, seconds=8.0)
    assert animation.value_at(0.0) == 90.0 and animation.value_at(8.0) == 10.0
    for t in (1.0, 2.5, 4.0, 7.0):
        assert animation.value_at(t) == pytest.approx(90.0 - 80.0 * t / 8.0)
    assert animation.value_at(-3.0) == 90.0 and animation.value_at(100.0) == 10.0


def test_an_animation_ends_exactly_on_its_end_values():
    animation = Animation(key="observer.tau", start=0.1, end=0.7, seconds=3.0)
    assert animation.value_at(3.0) == 0.7 and animation.value_at(0.0) == 0.1


def test_scene_at_and_frames_follow_the_animation(tmp_path):
    path = write_lesson(tmp_path, """
        title = "t"
        summary = "s"
        [[step]]
        text = "zoom"
        animate = { key = "camera.fov", from = 90.0, to = 30.0, seconds = 2.0 }
        [[step]]
        text = "still"
        """)
    zoom, still = Lesson.load(path).steps
    assert zoom.scene_at(1.0).camera.fov == pytest.approx(60.0)
    assert zoom.scene_at(-1.0).camera.fov == 90.0 and zoom.scene_at(5.0).camera.fov == 30.0
    fovs = [scene.camera.fov for scene in zoom.frames(fps=4)]
    assert fovs == pytest.approx([90.0 - 7.5 * k for k in range(9)])
    assert [scene.camera.fov for scene in still.frames(fps=30)] == [still.scene.camera.fov]
    assert still.scene.camera.fov == 90.0   # an animation does not carry over to the next step


def test_scene_at_returns_a_copy():
    step = load_lesson(DEFAULT_LESSON).steps[0]
    step.scene_at(0.0).observer.r = 20.0
    assert step.scene.observer.r == 10.0


def free_fall_lesson(tmp_path, animate: str, motion: str = 'motion = "free-fall", r = 10.0'):
    return write_lesson(tmp_path, f"""
        title = "t"
        summary = "s"
        [scene]
        observer = {{ {motion} }}
        [[step]]
        text = "fall"
        animate = {animate}
        """)


def test_end_resolves_to_the_trajectorys_tau_max(tmp_path):
    path = free_fall_lesson(tmp_path, '{ key = "observer.tau", to = "end", seconds = 5 }')
    step = Lesson.load(path).steps[0]
    trajectory = step.scene.trajectory()
    assert step.animation.start == 0.0 and step.animation.end == trajectory.tau_max
    assert step.scene_at(5.0).observer.tau == trajectory.tau_max
    assert trajectory.state(step.animation.end).r == pytest.approx(R_MIN)


def test_a_finite_start_resolves_to_tau_min(tmp_path):
    path = free_fall_lesson(tmp_path, '{ key = "observer.tau", from = "start", to = 1.0, seconds = 5 }',
                            motion='motion = "free-fall-from", r0 = 12.0')
    assert Lesson.load(path).steps[0].animation.start == 0.0   # at rest at r0 at τ = 0


@pytest.mark.parametrize("motion", ['motion = "free-fall", r = 10.0',
                                    'motion = "parabolic", r_periastron = 5.0'])
def test_an_infinite_start_is_clipped_far_out(tmp_path, motion):
    path = free_fall_lesson(tmp_path, '{ key = "observer.tau", from = "start", to = 0.0, seconds = 5 }',
                            motion=motion)
    step = Lesson.load(path).steps[0]
    trajectory = step.scene.trajectory()
    assert trajectory.tau_min == -math.inf and step.animation.start < 0.0
    assert trajectory.state(step.animation.start).r == pytest.approx(FAR_FACTOR * trajectory.state(0.0).r)


# -- malformed lessons ---------------------------------------------------------------------------

STATIC = 'observer = { motion = "static", r = 10.0 }'
STEP = '[[step]]\ntext = "x"\n'


def lesson_text(steps: str, scene: str = STATIC, head: str = 'title = "t"\nsummary = "s"\n') -> str:
    return f"{head}[scene]\n{scene}\n{steps}"


def animated(animate: str, scene: str = STATIC) -> str:
    return lesson_text(f"{STEP}animate = {animate}\n", scene)


BAD_LESSONS = {
    "unknown top-level key": ('colour = "red"\n' + lesson_text(STEP), [": colour: unknown key"]),
    "unknown scene key": (lesson_text(STEP, scene='colour = "red"'), [": scene.colour: unknown key"]),
    "no steps": (lesson_text(""), [": step:", "at least one"]),
    "missing summary": (lesson_text(STEP, head='title = "t"\n'), [": summary: missing"]),
    "bad base scene": (lesson_text(STEP, scene="observer = { r = -1.0 }"), [": scene.observer.r:", "-1.0"]),
    "unknown step key": (lesson_text(STEP * 2 + 'sett = { "camera.fov" = 30.0 }\n'),
                         ["step 2: sett:", "unknown key"]),
    "missing text": (lesson_text('[[step]]\ntitle = "only a title"\n'), ["step 1: text:", "missing"]),
    "value the scene rejects": (lesson_text(STEP * 3 + 'set = { "observer.r" = 1.5 }\n'),
                                ["step 3: set.observer.r:", "r > 2", "1.5"]),
    "wrong type": (lesson_text(STEP + 'set = { "observer.r" = "far" }\n'), ["step 1: set.observer.r:", "number"]),
    "unknown set key": (lesson_text(STEP + 'set = { "observer.radius" = 3.0 }\n'),
                        ["step 1: set.observer.radius:", "unknown"]),
    "rule between fields": (lesson_text(STEP + 'set = { "spacetime.mass" = 0.0, '
                                                   '"observer.motion" = "free-fall" }\n'),
                            ["step 1: set.observer.motion:", "black hole"]),
    "field broken by another": (lesson_text(STEP + 'set = { "spacetime.mass" = 0.0 }\n',
                                            scene='observer = { motion = "free-fall" }'),
                                ["step 1: observer.motion:", "black hole"]),
    "tau off the trajectory": (lesson_text(STEP + 'set = { "observer.tau" = 100.0 }\n',
                                           scene='observer = { motion = "free-fall", r = 10.0 }'),
                               ["step 1: set.observer.tau:", "100"]),
    "animate without seconds": (animated('{ key = "camera.fov", to = 10.0 }'),
                                ["step 1: animate.seconds:", "missing"]),
    "animate for no time": (animated('{ key = "camera.fov", to = 10.0, seconds = -2 }'),
                            ["step 1: animate.seconds:", "positive"]),
    "animate a text key": (animated('{ key = "camera.look", to = 1.0, seconds = 2 }'),
                           ["step 1: animate.key:", "camera.look", "numeric"]),
    "animate an unknown key": (animated('{ key = "camera.zoom", to = 1.0, seconds = 2 }'),
                               ["step 1: animate.key:", "camera.zoom"]),
    "animate with an extra key": (animated('{ key = "camera.fov", to = 1.0, seconds = 2, ease = "in" }'),
                                  ["step 1: animate.ease:", "unknown key"]),
    "end of a key other than tau": (animated('{ key = "camera.fov", to = "end", seconds = 2 }'),
                                    ["step 1: animate.to:", "observer.tau"]),
    "start of an endless orbit": (animated('{ key = "observer.tau", from = "start", to = 0.0, seconds = 2 }',
                                           scene='observer = { motion = "circular", r = 8.0 }'),
                                  ["step 1: animate.from:", "never reaches"]),
    "animation leaving the valid range": (animated('{ key = "observer.r", to = 1.5, seconds = 2 }'),
                                          ["step 1: animate.to:", "observer.r", "1.5"]),
    "animation through a forbidden band": (
        animated('{ key = "observer.r", to = 3.0, seconds = 2 }',
                 scene='observer = { motion = "geodesic", energy = 0.97, angular_momentum = 4.0, r = 10.0 }'),
        ["step 1: animate: at ", "observer.energy"]),
    "bad TOML": ('title = "t"\nsummary = "s"\n[[step]]\ntext = "x"\nset = { "camera.fov" 30 }\n',
                 ["invalid TOML", "line 5"]),
}


@pytest.mark.parametrize("case", BAD_LESSONS)
def test_a_malformed_lesson_names_its_file_step_and_field(tmp_path, case):
    body, fragments = BAD_LESSONS[case]
    path = write_lesson(tmp_path, body)
    with pytest.raises(LessonError) as caught:
        Lesson.load(path)
    message = str(caught.value)
    assert message.startswith(f"{path}: ")
    for fragment in fragments:
        assert fragment in message


@pytest.mark.parametrize("where, body", [
    ("set.observer.tau", lesson_text(STEP + 'set = { "observer.tau" = 80.0 }\n',
                                     scene='observer = { motion = "circular", r = 8.0 }')),
    ("animate.to", animated('{ key = "observer.tau", to = 80.0, seconds = 2 }',
                            scene='observer = { motion = "circular", r = 8.0 }')),
    ("scene.observer.tau", lesson_text(STEP, scene='observer = { motion = "circular", r = 8.0, tau = 80.0 }')),
])
def test_a_physics_failure_is_a_lesson_error_naming_step_and_field(tmp_path, monkeypatch, where, body):
    """Scene.validate is the one judge: whatever the physics raises becomes a LessonError."""
    real_state = orbits.CircularOrbit.state

    def state(self, tau):
        if tau > 75.0:
            raise OverflowError("(34, 'Numerical result out of range')")
        return real_state(self, tau)

    monkeypatch.setattr(orbits.CircularOrbit, "state", state)
    path = write_lesson(tmp_path, body)
    with pytest.raises(LessonError) as caught:
        Lesson.load(path)
    assert caught.value.field == where and "Numerical result out of range" in str(caught.value)
    assert str(caught.value).startswith(f"{path}: ")


@pytest.mark.parametrize("body, field, words", [
    (animated('{ key = "camera.fov", to = 10.0, seconds = ' + "9" * 400 + " }"), "animate.seconds",
     ["positive", "400 digits"]),
    (animated('{ key = "camera.fov", to = ' + "9" * 400 + ", seconds = 2 }"), "animate.to", ["400 digits"]),
    (lesson_text(STEP + 'set = { "render.supersample" = ' + "9" * 400 + " }\n"), "set.render.supersample",
     ["[1, 4]", "400 digits"]),
    (lesson_text(STEP + 'set = { "camera.fov" = ' + "9" * 5000 + " }\n"), "", ["more than 4300 digits"]),
    (lesson_text(STEP + "set = " + "{ a = " * 400 + "1" + " }" * 400 + "\n"), "", ["nested more than"]),
    ('title = "t"\nsummary = "s"\nx = ' + "[" * 400 + "]" * 400 + "\n" + STEP, "x", ["nested more than"]),
])
def test_overflowing_and_deep_lessons_are_one_lesson_error(tmp_path, body, field, words):
    """Issue 11 items 2 and 11: OverflowError, ValueError and RecursionError escaped Lesson.load."""
    path = write_lesson(tmp_path, body)
    with pytest.raises(LessonError) as caught:
        Lesson.load(path)
    assert caught.value.field == field and str(caught.value).startswith(f"{path}: ")
    assert "\n" not in str(caught.value) and len(str(caught.value)) < 300
    for word in words:
        assert word in str(caught.value)


def test_a_lesson_with_a_byte_order_mark_loads(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + lesson_text(STEP).encode())
    assert len(Lesson.load(path).steps) == 1


def test_a_fifo_or_a_device_is_not_a_lesson(tmp_path):
    fifo = tmp_path / "fifo.toml"
    os.mkfifo(fifo)
    zero = tmp_path / "zero.toml"
    zero.symlink_to("/dev/zero")
    for path in (fifo, zero):
        with pytest.raises(LessonError, match="not a regular file"):
            Lesson.load(path)


def test_a_lesson_error_carries_its_parts(tmp_path):
    path = write_lesson(tmp_path, lesson_text(STEP * 2 + 'set = { "camera.fov" = 500.0 }\n'))
    with pytest.raises(LessonError) as caught:
        Lesson.load(path)
    error = caught.value
    assert (error.source, error.step, error.field) == (str(path), 2, "set.camera.fov")
    assert isinstance(error, ValueError)


def test_frames_need_a_positive_rate():
    step = Step(title="t", text="x", scene=Scene())
    with pytest.raises(ValueError, match="fps"):
        list(step.frames(0))


def test_the_lesson_module_imports_neither_qt_nor_gl():
    code = ("import sys, relviz.teaching.lessons; "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('PySide6', 'moderngl', 'pyqtgraph')]; "
            "print(bad); sys.exit(1 if bad else 0)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
