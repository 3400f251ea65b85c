"""Every step of every shipped lesson renders (issue 5): at its start and, when animated, its middle
and end, with finite light everywhere. (A view may be black: near the singularity, looking ahead
sees only the silhouette.)"""

import numpy as np
import pytest

from relviz.teaching.lessons import lesson_names, load_lesson
from relviz.view import View


@pytest.fixture(scope="module")
def renderer(offscreen_gl):
    from relviz.render.gl import Renderer

    with Renderer(48, 36) as r:
        yield r


@pytest.mark.parametrize("name", lesson_names())
def test_every_step_renders(renderer, name):
    lesson = load_lesson(name)
    for number, step in enumerate(lesson.steps, start=1):
        times = [0.0] if step.animation is None else [0.0, step.animation.seconds / 2, step.animation.seconds]
        for t in times:
            scene = step.scene_at(t)
            linear = renderer.render_linear(View.from_scene(scene))
            where = f"{name} step {number} at t = {t:g} s"
            assert np.isfinite(linear).all(), where
            assert renderer.render(scene).shape == (36, 48, 3), where
