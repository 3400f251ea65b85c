"""Property-based checks (hypothesis) over the documented ranges and just outside them.

- Scenes with every field drawn from its documented range (and the observer's physics ranges:
  docs/scene.md) validate and render (48×36) with finite linear light (linear sRGB: a cool black body lies
  outside the gamut, so a component may be negative).
- A field given a value just outside its range, NaN, infinity, a wrong type or an unknown choice is
  refused with a SceneError naming that field.
- A valid lesson mutated anywhere loads or is refused with a LessonError naming the file (and the
  step and field where there is one); never another exception.
- ``relviz.cli.main`` with bad arguments exits 2 with one line on stderr.

The example budget is fixed (derandomized) so the file runs in well under a minute; the tallies
are printed at the end of the module (``-s`` or the terminal summary).
"""

from __future__ import annotations

import collections
import math

import numpy as np
import pytest
import tomli_w

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from relviz.teaching.lessons import Lesson, LessonError  # noqa: E402
from relviz.physics.camera import LOOKS, MAX_FOV, PROJECTIONS  # noqa: E402
from relviz.physics.orbits import R_MIN, effective_potential  # noqa: E402
from relviz.scene import EFFECT_ORDER, FIELDS, Scene, SceneError  # noqa: E402
from relviz.view import View  # noqa: E402

TALLY: collections.Counter = collections.Counter()


def budget(examples: int):
    return settings(max_examples=examples, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


@pytest.fixture(scope="module", autouse=True)
def report_tally(request):
    """Print the tallies once the module is done (past pytest's output capture)."""
    yield
    capture = request.config.pluginmanager.getplugin("capturemanager")
    with capture.global_and_fixture_disabled():
        for name, count in sorted(TALLY.items()):
            print(f"\nhypothesis tally: {name} = {count}", end="")
        print()


@pytest.fixture(scope="module")
def renderer():
    from relviz.render.gl import Renderer

    try:
        made = Renderer(48, 36)
    except RuntimeError as error:
        pytest.skip(f"no offscreen OpenGL 4.5 (EGL) here: {error}")
    yield made
    made.close()


# -- in-range scenes --------------------------------------------------------------------------

def log_uniform(low: float, high: float):
    return st.floats(math.log10(low), math.log10(high)).map(lambda x: 10.0 ** x)


def angle(limit: float):
    return st.floats(-limit, limit)


@st.composite
def observers(draw, mass: float) -> dict:
    """An observer inside its motion's physics range (docs/scene.md), lengths in units of M."""
    motion = draw(st.sampled_from(["static", "uniform"] if mass == 0 else
                                  ["static", "free-fall", "free-fall-from", "circular", "parabolic",
                                   "hyperbolic", "geodesic"]))
    o = {"motion": motion, "longitude": draw(angle(360.0)), "latitude": draw(angle(90.0)),
         "heading": draw(angle(360.0))}
    if motion == "uniform":
        o["speed"] = draw(st.floats(0.0, 0.99))
    elif motion == "static":
        o["r"] = draw(log_uniform(1e-3, 1e6) if mass == 0 else log_uniform(2.001, 1e6))
    elif motion == "free-fall":
        o["r"] = draw(log_uniform(R_MIN * 2, 1e6))
    elif motion == "free-fall-from":
        o["r0"] = draw(log_uniform(2.001, 1e6))
    elif motion == "circular":
        o["r"] = draw(log_uniform(3.001, 1e6))
    elif motion == "parabolic":
        o["r_periastron"] = draw(log_uniform(4.001, 1e6))
    elif motion == "hyperbolic":
        o["r_periastron"] = draw(log_uniform(4.001, 1e6))
        o["v_infinity"] = draw(st.floats(0.01, 0.99))
    else:  # a geodesic through r with E² above the potential there
        r = draw(log_uniform(2.001, 1e4))
        angular_momentum = draw(st.floats(-10.0, 10.0))
        o.update(r=r, angular_momentum=angular_momentum, direction=draw(st.sampled_from(["in", "out"])),
                 energy=math.sqrt(float(effective_potential(r, angular_momentum)) + draw(st.floats(1e-3, 3.0))))
    for name in ("r", "r0", "r_periastron", "angular_momentum"):
        if name in o and mass > 0:
            o[name] *= mass
    return o


@st.composite
def in_range_scenes(draw) -> tuple[dict, float]:
    """Nested tables of a scene with every field in range, and a fraction that places τ on the
    trajectory's span (clipped to ±50 M around τ = 0; not at a horizon end, where γ diverges)."""
    mass = draw(st.sampled_from([0.0, 1.0]) | st.floats(0.25, 4.0))
    projection = draw(st.sampled_from(PROJECTIONS))
    data = {
        "title": draw(st.text(max_size=20)),
        "spacetime": {"mass": mass, "extension": draw(st.sampled_from(["collapse", "maximal"])),
                      "white_hole_temperature": draw(log_uniform(1.0, 1e6))},
        "observer": draw(observers(mass)),
        "camera": {"look": draw(st.sampled_from(LOOKS)), "yaw": draw(angle(360.0)),
                   "pitch": draw(angle(90.0)), "roll": draw(angle(360.0)), "projection": projection,
                   "fov": draw(st.floats(1.0, MAX_FOV[projection]))},
        "effects": {name: draw(st.booleans()) for name in EFFECT_ORDER},
        "sky": {"background": draw(st.sampled_from(FIELDS["sky.background"].choices)),
                "stars": False, "star_magnitude_limit": draw(st.floats(-2.0, 14.0)),
                "temperature": draw(log_uniform(1.0, 1e6))},
        "render": {"exposure": draw(log_uniform(1e-3, 1e3)), "amplification_map": draw(st.booleans()),
                   "supersample": draw(st.integers(1, 4))},
    }
    return data, draw(st.floats(0.05, 0.95))


def place_tau(scene: Scene, fraction: float) -> Scene:
    trajectory = scene.trajectory()
    if trajectory is None or scene.observer.motion in ("static", "uniform"):
        return scene
    low, high = max(trajectory.tau_min, -50.0), min(trajectory.tau_max, 50.0)
    tau = low + (high - low) * fraction
    return scene.with_changes({"observer.tau": tau})


@budget(60)
@given(in_range_scenes())
def test_in_range_scenes_validate_and_render_finite_light(renderer, case):
    data, fraction = case
    scene = place_tau(Scene.from_dict(data), fraction)
    linear = renderer.render_linear(View.from_scene(scene))
    assert linear.shape == (36, 48, 3)
    assert np.isfinite(linear).all(), f"non-finite light for {scene.to_dict()}"
    TALLY["in-range scenes rendered with finite light"] += 1


@st.composite
def far_observers(draw) -> dict:
    """Scene tables whose observer fields roam the documented ranges far beyond the physics' own
    (any motion, lengths to 1e150, any energy and L, tiny and huge masses). Lengths over ~1e180
    and τ beyond 1e4 are left to the bounded-work tests of relviz.physics.orbits (issue 11 item 1:
    there the orbit integration itself does not end)."""
    length = log_uniform(1e-300, 1e150)
    return {
        "spacetime": {"mass": draw(st.sampled_from([0.0, 1.0]) | log_uniform(1e-300, 1e10))},
        "observer": {
            "motion": draw(st.sampled_from(FIELDS["observer.motion"].choices)),
            "r": draw(length), "r0": draw(length), "r_periastron": draw(length),
            "tau": draw(st.just(0.0) | st.floats(-1e4, 1e4)),
            "energy": draw(st.floats(0.0, 2.0) | st.floats(-1e150, 1e150)),
            "angular_momentum": draw(st.floats(-10.0, 10.0) | st.floats(-1e150, 1e150)),
            "v_infinity": draw(st.floats(0.0, 1.0, exclude_max=True)),
            "speed": draw(st.floats(0.0, 1.0, exclude_max=True)),
            "direction": draw(st.sampled_from(["in", "out"])),
        },
        "render": {"supersample": 1},
    }


@budget(80)
@given(far_observers())
def test_a_scene_that_validates_draws_and_one_that_cannot_names_its_field(renderer, data):
    """The one judge (issue 11): Scene validation either accepts the scene, and then it renders
    with finite light, or refuses it with a SceneError naming an observer field or the mass."""
    try:
        scene = Scene.from_dict(data)
    except SceneError as error:
        assert error.field.startswith("observer.") or error.field == "spacetime.mass", str(error)
        assert "\n" not in str(error)
        TALLY["far observers refused naming their field"] += 1
        return
    linear = renderer.render_linear(View.from_scene(scene))
    assert np.isfinite(linear).all(), f"non-finite light for {scene.to_dict()}"
    TALLY["far observers validated and rendered with finite light"] += 1


# -- just outside the ranges ------------------------------------------------------------------

@st.composite
def out_of_range_values(draw, keys=tuple(sorted(FIELDS))) -> tuple[str, object]:  # noqa: B008 (a tuple, once)
    """A dotted key (one of ``keys``) and a value its field must refuse."""
    key = draw(st.sampled_from(keys))
    spec = FIELDS[key]
    wrong_types = st.sampled_from([[1.0], [], ("a", 1)])
    if spec.type is bool:
        bad = st.sampled_from([0, 1, 2, 0.5, "maybe", "", [True]])
    elif spec.type is str:
        bad = (st.text(min_size=1).filter(lambda text: text not in spec.choices) if spec.choices
               else st.sampled_from([1, 2.5, True, [1]]))
    else:
        options = [st.sampled_from([math.nan, math.inf, -math.inf, "twelve", "", True]), wrong_types]
        if spec.type is int:
            options.append(st.sampled_from([2.5, 1.0, 10 ** 400, -(10 ** 400)]))
        if spec.low is not None:
            below = st.floats(max(-1e300, spec.low - 1e6), math.nextafter(spec.low, -math.inf))
            options.append(below if spec.type is float else st.integers(int(spec.low) - 10 ** 6, int(spec.low) - 1))
            if spec.low_open:
                options.append(st.just(spec.low))
        if spec.high is not None:
            above = st.floats(math.nextafter(spec.high, math.inf), spec.high + 1e6)
            options.append(above if spec.type is float else st.integers(int(spec.high) + 1, int(spec.high) + 10 ** 6))
            if spec.high_open:
                options.append(st.just(spec.high))
        bad = st.one_of(options)
    return key, draw(bad)


@budget(300)
@given(out_of_range_values())
def test_values_outside_their_range_are_refused_naming_the_field(case):
    key, value = case
    if "." in key:
        section, name = key.split(".")
        data = {section: {name: value}}
    else:
        data = {key: value}
    for make in (lambda: Scene.from_dict(data), lambda: Scene().with_changes({key: value})):
        with pytest.raises(SceneError) as caught:
            make()
        assert caught.value.field == key, str(caught.value)
        assert "\n" not in str(caught.value) and len(str(caught.value)) < 300
    TALLY["out-of-range values refused naming their field"] += 1


# -- mutated lessons --------------------------------------------------------------------------

BASE_LESSON = {
    "title": "t",
    "summary": "s",
    "scene": {"observer": {"motion": "free-fall", "r": 10.0}, "render": {"supersample": 1}},
    "step": [
        {"title": "one", "text": "look", "set": {"camera.fov": 60.0}},
        {"text": "fall", "animate": {"key": "observer.tau", "to": "end", "seconds": 2.0}},
        {"text": "orbit", "set": {"observer.motion": "circular", "observer.r": 8.0, "observer.tau": 0.0}},
    ],
}

NASTY = st.one_of(
    st.sampled_from([math.nan, math.inf, -math.inf, -1.0, 0.0, 1e300, -1e300, 5e-324, 10 ** 400, -(10 ** 30),
                     "", "end", "start", "observer.tau", "camera.fov", True, [], [1, "a"], {}, {"x": 1}]),
    st.integers(), st.floats(allow_nan=False), st.text(max_size=30),
    st.recursive(st.integers(), lambda inner: st.lists(inner, max_size=2) | st.dictionaries(
        st.sampled_from(["a", "key", "to"]), inner, max_size=2), max_leaves=30),
)


def paths(node, prefix=()):
    """Every (path, container) position in a nested lesson."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield prefix + (key,)
            yield from paths(value, prefix + (key,))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield prefix + (index,)
            yield from paths(value, prefix + (index,))


@st.composite
def mutated_lessons(draw) -> dict:
    import copy

    lesson = copy.deepcopy(BASE_LESSON)
    for _ in range(draw(st.integers(1, 3))):
        where = draw(st.sampled_from(list(paths(lesson))))
        *parents, last = where
        container = lesson
        for part in parents:
            container = container[part]
        action = draw(st.sampled_from(["replace", "delete", "add"]))
        if action == "delete" and isinstance(container, dict):
            del container[last]
        elif action == "add" and isinstance(container, dict):
            container[draw(st.sampled_from(["extra", "observer.zoom", "seconds", "from", "sky.stars"]))] = \
                copy.deepcopy(draw(NASTY))
        else:
            container[last] = copy.deepcopy(draw(NASTY))
    return lesson


@budget(120)
@given(mutated_lessons())
def test_a_mutated_lesson_loads_or_is_one_lesson_error(tmp_path_factory, lesson):
    path = tmp_path_factory.mktemp("lesson") / "mutated.toml"
    try:
        path.write_text(tomli_w.dumps(lesson), encoding="utf-8")
    except (TypeError, ValueError):  # a value TOML cannot hold (e.g. a heterogeneous nesting): skip
        hypothesis.assume(False)
    try:
        Lesson.load(path)
    except LessonError as error:
        assert str(error).startswith(f"{path}: ") and "\n" not in str(error) and len(str(error)) < 400
        if error.step is not None:
            assert error.field, str(error)
        TALLY["mutated lessons refused with a LessonError"] += 1
    else:
        TALLY["mutated lessons still valid"] += 1


# -- bad command-line arguments ---------------------------------------------------------------

NUMERIC_KEYS = tuple(key for key, spec in sorted(FIELDS.items()) if spec.type in (int, float))


@st.composite
def bad_arguments(draw, scene_path: str) -> list[str]:
    bad_number = st.sampled_from(["-1", "0", "nan", "inf", "-inf", "x", "", "1e999", "9" * 400, "--"])
    kind = draw(st.sampled_from(["set", "size", "probe", "choice", "unknown", "missing", "steps"]))
    if kind == "set":  # numeric fields: on the command line "1" is a fine boolean and any text a title
        key, value = draw(out_of_range_values(NUMERIC_KEYS))
        text = value if isinstance(value, str) else repr(value)
        return ["render", scene_path, "-o", "out.png", "--set", f"{key}={text}"]
    if kind == "size":
        size = draw(st.sampled_from(["0x0", "1x1", "99999x2", "axb", "", "10", "-4x-4", "2x2x2", "1e3x5"]))
        return [draw(st.sampled_from(["render", "panel"])), scene_path, "-o", "out.png", "--size", size]
    if kind == "probe":
        return ["probe", "--observer", draw(st.sampled_from(["static", "free-fall", "circular"])),
                "--r", draw(bad_number), "--look", draw(st.sampled_from(["10", "nan", "x"]))]
    if kind == "choice":
        return ["probe", "--observer", draw(st.text(min_size=1, max_size=8).filter(
            lambda text: text not in ("static", "free-fall", "circular") and not text.startswith("-"))),
                "--r", "10", "--look", "10"]
    if kind == "unknown":
        return [draw(st.sampled_from(["render", "probe", "lesson", "bench"])), "--no-such-option"]
    if kind == "missing":  # a required argument left out (a scene file is not one: the default scene renders)
        return draw(st.sampled_from([["render", scene_path], ["probe", "--observer", "static", "--r", "6"]]))
    return ["lesson", "00_welcome", "--frames", "frames", "--steps",
            draw(st.sampled_from(["0", "-1", "99", "a", "2,0", "1,99"]))]


@pytest.fixture(scope="module")
def cli_scene(tmp_path_factory):
    path = tmp_path_factory.mktemp("cli") / "scene.toml"
    Scene().write_toml(path)
    return str(path)


@budget(80)
@given(data=st.data())
def test_bad_command_lines_exit_2_with_one_line(cli_scene, capsys, tmp_path_factory, monkeypatch, data):
    from relviz.cli import main

    monkeypatch.chdir(tmp_path_factory.mktemp("cwd"))
    argv = data.draw(bad_arguments(cli_scene))
    capsys.readouterr()
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2, f"{argv}: exit {code}"
    assert len(err.splitlines()) == 1, f"{argv}: {err}"
    TALLY["bad command lines refused with exit 2 and one line"] += 1


@budget(40)
@given(observer=st.sampled_from(["static", "free-fall", "circular"]),
       r=st.sampled_from(["1e9", "4e8", "1e10", "1e154", "1e200", "1e300", "1.7976931348623157e308"]),
       look=st.floats(0.0, 180.0), as_json=st.booleans())
def test_probe_far_out_answers_or_refuses_in_one_line(capsys, observer, r, look, as_json):
    """Documented-valid but extreme radii (issue 11 items 2, 9, 13): an answer (valid JSON with
    --json: no NaN) or one line and exit 2; never a traceback."""
    import json

    from relviz.cli import main

    capsys.readouterr()
    code = main(["probe", "--observer", observer, "--r", r, "--look", f"{look!r}"] + ["--json"] * as_json)
    out, err = capsys.readouterr()
    assert code in (0, 2) and len(err.strip().splitlines()) == (code == 2)
    if code == 0 and as_json:
        json.loads(out, parse_constant=lambda name: pytest.fail(f"probe --json printed {name}"))
    TALLY[f"far-out probes {'answered' if code == 0 else 'refused in one line'}"] += 1
