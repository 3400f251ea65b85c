"""The whole suite runs with a home of its own: HOME and the XDG folders (so Qt's settings, the
translation cache, matplotlib's and Mesa's caches) point into one temporary folder, set before any
test module imports Qt and inherited by every command a test runs. pip's user configuration is copied
there (a package index the machine needs). At the end the real home's relviz folders are compared
with what they held at the start: a change is reported, and fails the run under CI=true (on a shared
machine another checkout's tests may write there at the same time).

It also marks the tests for CI's extra passes (.ci/run), which run again only what differs there:
``gl_caps``, the tests whose result depends on the OpenGL version (they compile and run the shaders,
whose #version, double precision and derivatives follow the context: GL_CAPS below); and
``locale_sensitive``, those whose result depends on the locale (text in and out: files, standard
streams, JSON, HTML, ffmpeg's messages, and the window's words, keys and PySide6 keywords under
Turkish upper-casing: LOCALE_SENSITIVE). ``slow`` marks the slowest (SLOW: over ~4 s on an idle
2-core machine, `pytest --durations`); the extra passes leave them to the full run."""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import pytest

REAL_HOME = Path.home()
# What relviz (its translation cache, the window's settings) wrote into the real home before this.
WATCHED = [REAL_HOME / part for part in (".cache/relviz", ".config/relviz", ".config/Unknown Organization",
                                         ".local/share/relviz", ".local/state/relviz")]
XDG_FOLDERS = {"XDG_CACHE_HOME": ".cache", "XDG_CONFIG_HOME": ".config", "XDG_DATA_HOME": ".local/share",
               "XDG_STATE_HOME": ".local/state"}
TEST_HOME = Path(tempfile.mkdtemp(prefix="relviz-test-home-"))


def _snapshot() -> dict[str, tuple[int, int]]:
    """Every file under the watched folders: (size, modification time in ns)."""
    files = {}
    for folder in WATCHED:
        for path in folder.rglob("*") if folder.is_dir() else ():
            if path.is_file():
                stat = path.stat()
                files[str(path)] = (stat.st_size, stat.st_mtime_ns)
    return files


def _isolate_home() -> None:
    for variable, relative in XDG_FOLDERS.items():
        (TEST_HOME / relative).mkdir(parents=True, exist_ok=True)
        os.environ[variable] = str(TEST_HOME / relative)
    pip_config = REAL_HOME / ".config" / "pip" / "pip.conf"
    if pip_config.is_file():  # the package index (tests/test_release.py installs the wheel under CI)
        (TEST_HOME / ".config" / "pip").mkdir(exist_ok=True)
        shutil.copyfile(pip_config, TEST_HOME / ".config" / "pip" / "pip.conf")
    os.environ["HOME"] = str(TEST_HOME)
    os.environ.pop("MPLCONFIGDIR", None)  # matplotlib's caches follow HOME


BEFORE = _snapshot()
_isolate_home()

TESTS = Path(__file__).resolve().parent
GL_CAPS = [  # files, or files::test-name prefixes, relative to tests/
    "render/test_black_background.py", "render/test_encodings.py", "render/test_gl_floor.py",
    "render/test_gl_limits.py", "render/test_gl_memory.py", "render/test_glsl_parity.py",
    "render/test_hard_views.py", "render/test_panel.py", "render/test_render.py", "render/test_star_blobs.py",
    "render/test_star_images.py", "render/test_white_hole.py",
    "lessons/test_lessons_render.py", "gui/test_gl_floor_window.py", "gui/test_viewport.py",
    "test_cli.py::test_render_prints_what_this_opengl_cannot_draw_exactly",
    "test_readme.py::test_the_top_level_renderer_renders",
]
LOCALE_SENSITIVE = [
    "test_cli.py", "test_outputs.py", "test_untrusted_text.py", "test_encoding.py", "test_command_streams.py",
    "render/test_encodings.py", "lessons/test_written_outputs.py", "lessons/test_movie_exits.py",
    "lessons/test_movie.py", "lessons/test_worksheet.py", "lessons/test_translations.py",
    # the window under Turkish upper-casing (PySide6 keywords, key sequences) and the system's language:
    # each of these builds the window, starts `relviz gui`, or reads keys, words and numbers
    "gui/test_window_french.py", "gui/test_present_keys.py", "gui/test_translation_files.py",
    "gui/test_file_text_labels.py", "gui/test_gui_command.py", "gui/test_model_and_controls.py",
    "gui/test_progress_settings.py",
]
SLOW = [  # the slowest, measured with --durations (docs/install.md): the full run keeps them
    "gui/test_lesson_panel_questions.py::test_the_lessons_and_their_questions_fit_the_panel_at_1024x768",
    "gui/test_labels.py::test_each_labelled_star_image_sits_on_its_rendered_blob",
    "render/test_render.py::test_no_nan_or_inf_reaches_a_pixel_for_random_scenes",
    "lessons/test_written_outputs.py::test_sigint_over_a_complete_movie_leaves_it",
    "gui/test_window.py::test_a_typed_radius_is_judged_by_scene_validate",
    "gui/test_window.py::test_any_failure_while_opening_is_a_message_not_a_traceback",
    "gui/test_present.py::test_present_screenshot_is_the_view_with_its_caption",
    "gui/test_present.py::test_the_view_paints_the_caption_and_the_blank_screen_over_itself",
    "gui/test_present.py::test_b_blanks_the_screen_while_presenting_and_looks_backward_otherwise",
    "gui/test_present_keys.py::test_the_caption_covers_at_most_a_quarter_of_the_view_on_every_step",
    "gui/test_present_keys.py::test_number_keys_switch_the_effects_and_the_strip_shows_them",
    "gui/test_present_keys.py::test_the_einstein_rings_name_is_drawn_above_the_caption_not_under_it",
    "gui/test_window_french.py::test_the_keys_help_fits_the_screen_and_scrolls_to_its_last_line",
    "gui/test_readout_spacetime.py::test_flat_space_hides_the_radius_and_region_rows",
]


def _matches(item, entries: list[str]) -> bool:
    try:
        relative = Path(str(item.fspath)).resolve().relative_to(TESTS).as_posix()
    except ValueError:
        return False
    for entry in entries:
        path, _, name = entry.partition("::")
        if relative == path and (not name or item.name.startswith(name)):
            return True
    return False


def pytest_configure(config):
    config.addinivalue_line("markers", "gl_caps: the result depends on the OpenGL version (CI reruns under 3.3, 4.1)")
    config.addinivalue_line("markers", "locale_sensitive: the result depends on the locale (CI reruns in cp1252, "
                                       "Turkish)")
    config.addinivalue_line("markers", "slow: one of the slowest tests (CI's extra passes leave it out)")


def pytest_collection_modifyitems(config, items):
    for item in items:
        for marker, entries in (("gl_caps", GL_CAPS), ("locale_sensitive", LOCALE_SENSITIVE), ("slow", SLOW)):
            if _matches(item, entries):
                item.add_marker(getattr(pytest.mark, marker))


def pytest_sessionfinish(session, exitstatus):
    changed = sorted(set(_snapshot().items()) ^ set(BEFORE.items()))
    if changed:
        names = sorted({name for name, _ in changed})
        message = f"tests wrote outside their temporary folders: {', '.join(names[:5])}"
        reporter = session.config.pluginmanager.get_plugin("terminalreporter")
        if reporter is not None:
            reporter.write_line(message, red=True)
        if os.environ.get("CI") == "true":
            session.exitstatus = 1


def pytest_unconfigure(config):
    shutil.rmtree(TEST_HOME, ignore_errors=True)
