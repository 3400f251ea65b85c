"""The ``relviz`` command: the window by default, and headless subcommands."""

from __future__ import annotations

import argparse
import functools
import json
import os
import signal
import stat
import sys
import threading
import warnings
from contextlib import contextmanager
from pathlib import Path

from relviz import __version__
from relviz.outputs import printable_line, to_stdout
from relviz.render import RenderNotice

INTERRUPTED = 130  # the shell's status for a command ended by SIGINT (128 + 2)
BROKEN_PIPE = 141  # and by SIGPIPE (128 + 13)
ENDING_SIGNALS = tuple(getattr(signal, name) for name in ("SIGTERM", "SIGHUP") if hasattr(signal, name))
OUTPUT_ARGUMENTS = {"render": ("output",), "panel": ("output",), "lesson": ("movie", "frames"), "figures": ("out",),
                    "worksheet": ("output",)}


def _probe(args) -> int:
    from relviz.probe import format_probe, probe, probe_json

    result = probe(args.observer, args.r, args.look, args.around, args.spacetime, args.method)
    to_stdout(probe_json(result) if args.json else format_probe(result))
    return 0


def parse_size(text: str) -> tuple[int, int]:
    """'WxH' → (W, H), with a clear error naming the option."""
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size: expected WxH, e.g. 1024x768 (got {text!r})") from None
    if not (2 <= width <= 16384 and 2 <= height <= 16384):
        raise argparse.ArgumentTypeError(f"size: width and height must be in [2, 16384] (got {text!r})")
    return width, height


def load_scene(args):
    """The scene of a command: a TOML file, a relviz PNG (--from) or else the window's opening scene,
    then each --set key=value."""
    from relviz.render.png import read_png_scene
    from relviz.scene import Scene, SceneError

    if args.from_png and args.scene:
        raise SceneError("", f"give a scene file ({args.scene}) or --from IMAGE.png ({args.from_png}), not both")
    if args.from_png:
        scene = read_png_scene(args.from_png)
    elif args.scene:
        _check_readable_file(args.scene)
        scene = Scene.from_toml(args.scene)
    else:  # the scene the window opens on: the default lesson's default step, at its start
        from relviz.teaching.lessons import DEFAULT_LESSON, DEFAULT_STEP, load_lesson

        scene = load_lesson(DEFAULT_LESSON).steps[DEFAULT_STEP].scene_at(0.0)
    changes = {}
    for item in args.set or []:
        key, sep, value = item.partition("=")
        if not sep:
            raise SceneError(key, "--set needs key=value, e.g. observer.r=6")
        changes[key.strip()] = value.strip()
    if changes and "title" not in changes:  # the old title described the scene before the changes
        from relviz.render.panel import scene_caption

        scene = scene.with_changes(changes)
        changes = {"title": scene_caption(scene.with_changes(title=""))}
    return scene.with_changes(changes) if changes else scene


def _check_readable_file(path: str) -> None:
    """A SceneError naming ``path`` unless it is a regular file (a FIFO or device would block or never end)."""
    from relviz.scene import SceneError

    try:
        mode = os.stat(path).st_mode
    except OSError as error:
        raise SceneError("", f"cannot read: {error.strerror}", path) from None
    if not stat.S_ISREG(mode):
        raise SceneError("", "not a regular file (a folder, device or FIFO)", path)


def _render(args) -> int:
    from relviz.render.gl import Renderer
    from relviz.render.png import write_png

    scene = load_scene(args)
    width, height = args.size
    with Renderer(width, height) as renderer:
        image = renderer.render(scene)
    path = write_png(args.output, image, scene)
    args.written = True
    to_stdout(printable_line(f"wrote {path} ({width}×{height})"))
    return 0


def _bench(args) -> int:
    from relviz.bench import format_bench, run_bench

    width, height = args.size
    result = run_bench(width, height, args.frames)
    to_stdout(json.dumps(result, indent=2) if args.json else format_bench(result))
    return 0


def _gui(args) -> int:
    from relviz.gui.app import run

    check_display()
    if args.scene:
        _check_readable_file(args.scene)
    return run(args.scene, lesson=args.lesson, step=args.step, size=args.size, screenshot=args.screenshot,
               measure_fps=args.measure_fps, present=args.present, full_resolution=args.full_resolution,
               divided=args.divided, labels=args.labels,
               language=args.language)


def check_display(environ=os.environ, platform: str = sys.platform) -> None:
    """A RuntimeError where the window has no display to open on: on Linux and the BSDs neither
    DISPLAY (X11) nor WAYLAND_DISPLAY is set and no Qt platform is chosen (QT_QPA_PLATFORM), where
    Qt would abort. Windows and macOS always have one."""
    if platform in ("win32", "darwin") or any(environ.get(name) for name in
                                               ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")):
        return
    raise RuntimeError("no display to open the window on (DISPLAY and WAYLAND_DISPLAY are unset); "
                       "the headless commands (render, lesson, figures) need none")


def _panel(args) -> int:
    from relviz.render.panel import effect_panel
    from relviz.render.png import write_png

    scene = load_scene(args)
    image = effect_panel(scene, args.size, columns=args.columns, divided=args.divided)
    path = write_png(args.output, image, scene)
    args.written = True
    to_stdout(printable_line(f"wrote {path} ({image.shape[1]}×{image.shape[0]})"))
    return 0


def _lessons(args) -> int:
    """The shipped lessons (or the FILEs given) listed, one unreadable one said and the rest listed
    (status 1 if any was unreadable); ``relviz lessons check FILE…`` checks lesson files."""
    from relviz.i18n import QT_TRANSLATE_NOOP, translate
    from relviz.teaching.lessons import LessonError, lesson_names, load_lesson

    language = _reader_language(args.language)
    if args.files[:1] == ["check"]:
        return _check_lessons(args, args.files[1:])
    for option in ("size", "no_render"):
        if getattr(args, option) not in (None, False):
            raise ValueError(f"--{option.replace('_', '-')}: only with relviz lessons check FILE…")
    names = args.files or lesson_names()
    if args.json:
        from relviz.teaching.worksheet import lessons_json

        text = lessons_json(language, names)
        to_stdout(_json_for(sys.stdout, text))
        return 1 if any("error" in entry for entry in json.loads(text)["lessons"]) else 0
    status = 0
    for name in names:
        try:
            lesson = load_lesson(name, language)
        except LessonError as error:
            to_stdout(printable_line(f"{name}  unreadable: {error}"))
            status = 1
            continue
        steps = translate("CommandLine", QT_TRANSLATE_NOOP("CommandLine", "{count} steps"), language)
        to_stdout(printable_line(f"{lesson.name}  ({steps.format(count=len(lesson.steps))})  {lesson.title}"))
        to_stdout(printable_line(f"    {lesson.summary}"))
    return status


def _check_lessons(args, files: list[str]) -> int:
    """``relviz lessons check FILE…``: each file's findings, one line each, then a line per file;
    status 1 if any file has an error, 0 with warnings only."""
    from relviz.teaching.check import RENDER_SIZE, check_lesson

    if not files:
        raise ValueError("check: give one or more lesson files (relviz lessons check FILE…)")
    size = args.size or RENDER_SIZE
    render = None
    if not args.no_render:
        from relviz.render.gl import render_scenes

        def render(scenes):
            return render_scenes(scenes, size)

    status = 0
    for path in files:
        report = check_lesson(path, render)
        for finding in report.findings:
            to_stdout(printable_line(str(finding)))
        to_stdout(printable_line(report.summary()))
        status = max(status, 1 if report.errors else 0)
    return status


def _reader_language(given: str | None) -> str:
    """The language the command speaks: ``--language`` where given (refused with the list of
    languages relviz speaks where it has none), else the system's (LANGUAGE, LC_ALL, LANG)."""
    from relviz.i18n import checked_language, system_language
    from relviz.teaching.lessons import languages

    return system_language(available=languages()) if given is None else checked_language(given, languages())


def shipped_or_file(name: str, language: str = "en") -> str:
    """A lesson argument: a shipped lesson's name, a unique start of one ("02" → "02_light_bending"),
    or a lesson file (a name with a suffix or a folder); otherwise a ValueError listing the names."""
    from relviz.i18n import QT_TRANSLATE_NOOP, translate
    from relviz.teaching.lessons import lesson_names

    names = lesson_names()
    if name in names or Path(name).suffix or len(Path(name).parts) > 1:
        return name
    starting = [shipped for shipped in names if shipped.startswith(name)]
    if len(starting) == 1:
        return starting[0]
    words = (QT_TRANSLATE_NOOP("CommandLine", "{name}: names several lessons: {names}") if starting else
             QT_TRANSLATE_NOOP("CommandLine", "{name}: no such lesson; the lessons: {names}"))
    raise ValueError(translate("CommandLine", words, language).format(name=name, names=", ".join(starting or names)))


def _json_for(stream, text: str) -> str:
    """JSON ``text`` as ``stream`` can carry it: as it is where its encoding has every character (UTF-8),
    else with ``\\uXXXX`` escapes (an ASCII or cp1252 stdout would otherwise write ``\\xb0``, which
    is not JSON)."""
    try:
        text.encode(getattr(stream, "encoding", None) or "utf-8")
    except (UnicodeEncodeError, LookupError):
        return json.dumps(json.loads(text), ensure_ascii=True, indent=2)
    return text


def _worksheet(args) -> int:
    from relviz.i18n import QT_TRANSLATE_NOOP, translate
    from relviz.render.gl import render_scenes
    from relviz.teaching.lessons import lesson_names
    from relviz.teaching.worksheet import write_worksheet

    language = _reader_language(args.language)
    name = shipped_or_file(args.name, language)
    if name not in lesson_names():
        _check_readable_file(name)
    light = None
    if args.light:
        from relviz.render.printed import light_picture

        light = functools.partial(light_picture, language=language)
    path = write_worksheet(name, args.output, lambda scenes: render_scenes(scenes, args.size),
                           answers=args.answers, language=language, light=light)
    args.written = True
    wrote = (QT_TRANSLATE_NOOP("CommandLine", "wrote {path} (with answers)") if args.answers else
             QT_TRANSLATE_NOOP("CommandLine", "wrote {path}"))
    to_stdout(printable_line(translate("CommandLine", wrote, language).format(path=path)))
    return 0


def _lesson(args) -> int:
    from relviz.teaching.lessons import Lesson, lesson_names
    from relviz.movie import DEFAULT_FPS, DEFAULT_MOVIE_SIZE, HOLD_SECONDS, export_lesson, parse_steps

    size = args.size or DEFAULT_MOVIE_SIZE
    fps = DEFAULT_FPS if args.fps is None else args.fps
    if args.name not in lesson_names():
        _check_readable_file(args.name)  # a lesson file: not a FIFO or device, which would never end
    lesson = Lesson.load(args.name)
    steps = parse_steps(args.steps, lesson) if args.steps is not None else None
    frames, seconds = export_lesson(lesson, steps, fps, size, args.movie, args.frames,
                                    hold=HOLD_SECONDS if args.hold is None else args.hold, captions=args.captions)
    args.written = True
    written = " and ".join(str(path) for path in (args.movie, args.frames) if path)
    to_stdout(printable_line(f"wrote {written}: {frames} frames at {fps:g} fps, {size[0]}×{size[1]}, "
                             f"in {seconds:.1f} s"))
    return 0


def _figures(args) -> int:
    """The figures are rendered into a hidden folder in --out and moved out of it once all are written,
    so a failure or Ctrl-C leaves the previous set (relviz.outputs.staged_folder)."""
    from relviz.figures import DEFAULT_PANEL_SIZE, FIGURES, write_figures
    from relviz.outputs import check_folder, staged_folder

    size = args.size or DEFAULT_PANEL_SIZE
    try:
        numbers = [int(part) for part in args.only.split(",")] if args.only is not None else list(FIGURES)
    except ValueError:
        raise ValueError(f"only: expected figure numbers like 2,6,16 (got {args.only!r})") from None
    if not all(number in FIGURES for number in numbers):
        raise ValueError(f"only: figures are numbered 1–16 (got {args.only!r})")
    out = check_folder(args.out, "out")
    with staged_folder(out) as staging:
        def report(line: str) -> None:  # progress: the figure is not in --out until all are done
            to_stdout(printable_line(line.replace(str(staging), str(out)).replace("wrote ", "rendered ", 1)))

        write_figures(numbers, staging, size, report=report)
        names = sorted(path.name for path in staging.iterdir())
    args.written = True
    to_stdout(printable_line(f"wrote {len(names)} files to {out}: {', '.join(names)}"))
    return 0


def _png_output(text: str) -> str:
    """An output PNG: not a folder, device or FIFO, and named .png (a relviz PNG carries its scene)."""
    from relviz.outputs import PNG, check_output

    try:
        check_output(text, PNG, "output")
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error).removeprefix("output: ")) from None
    return text


def _count(high: int):
    """An argparse type: a whole number in [1, high] (a bigger one would only fail later, unnamed)."""
    def count(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = 0
        if not 1 <= value <= high:
            raise argparse.ArgumentTypeError(f"expected a whole number from 1 to {high} (got {text!r})")
        return value

    return count


def _add_scene_arguments(p) -> None:
    p.add_argument("scene", nargs="?", help="scene file (TOML); default: the scene the window opens on")
    p.add_argument("--from", dest="from_png", metavar="IMAGE", help="reopen the scene stored in a relviz PNG")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="change one scene key (repeatable)")


class _Parser(argparse.ArgumentParser):
    """Bad arguments are one line naming the argument, like every other error of the command."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {printable_line(message)}\n")


class _HelpWithDefaults(argparse.HelpFormatter):
    """Each option's help ends with its default where it has one and does not say it already."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        default = action.default
        if (default is None or default is False or default == argparse.SUPPRESS or "default" in text
                or action.nargs == 0
                or isinstance(default, list) or not action.option_strings):
            return text
        if isinstance(default, tuple) and len(default) == 2:  # a size
            shown = f"{default[0]}x{default[1]}"
        else:
            shown = str(default).replace("%", "%%")
        return f"{text} (default: {shown})" if text else f"default: {shown}"


def versions() -> str:
    """relviz's version and what a bug report needs: Python, Qt, OpenGL (an offscreen context's
    version and renderer, or why there is none), numpy, scipy, moderngl and the platform."""
    import platform
    from importlib import metadata

    def version(distribution: str) -> str:
        try:
            return metadata.version(distribution)
        except metadata.PackageNotFoundError:
            return "not installed"

    try:
        from PySide6 import QtCore

        qt = f"{QtCore.qVersion()} (PySide6 {version('PySide6-Essentials')})"
    except ImportError as error:
        qt = f"unavailable ({error})"
    try:
        from relviz.render.context import standalone_context

        context = standalone_context()
        try:
            gl = f"{context.info['GL_VERSION']} ({context.info['GL_RENDERER']})"
        finally:
            context.release()
    except Exception as error:  # noqa: BLE001 - no context is an answer here, not an error
        gl = f"unavailable ({printable_line(str(error))[:200]})"
    return "\n".join([f"relviz {__version__}",
                      f"Python {platform.python_version()} ({sys.executable})",
                      f"Qt {qt}", f"OpenGL {gl}",
                      f"numpy {version('numpy')}, scipy {version('scipy')}, moderngl {version('moderngl')}, "
                      f"mpmath {version('mpmath')}",
                      f"{platform.platform()}"])


class _Versions(argparse.Action):
    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        try:
            to_stdout(versions())
        except BrokenPipeError:
            pass
        except OSError as error:
            parser.exit(2, f"relviz: {error}\n")
        parser.exit()


class _SubParser(_Parser):
    """A subcommand's parser: its help ends each option with its default."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _HelpWithDefaults)
        super().__init__(*args, **kwargs)


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="relviz", description="See relativity near a Schwarzschild black hole.",
                     formatter_class=_HelpWithDefaults)
    parser.add_argument("--version", action=_Versions,
                        help="relviz's version, and Python's, Qt's, OpenGL's, numpy's and scipy's (for a bug report)")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_SubParser)

    p = commands.add_parser("probe", help="where one ray comes from, and how it arrives (JSON with --json)")
    p.add_argument("--observer", required=True, choices=("static", "free-fall", "circular"),
                   help="the observer's motion")
    p.add_argument("--r", required=True, type=float, help="radius in units of M")
    p.add_argument("--look", required=True, type=float, help="degrees from the outward radial direction")
    p.add_argument("--around", default=0.0, type=float,
                   help="degrees about the radial axis, 0 toward the direction of motion")
    p.add_argument("--spacetime", default="collapse", choices=("collapse", "maximal"),
                   help="a collapsed star's spacetime or the maximally extended one (a white hole, another sky)")
    p.add_argument("--method", default="exact", choices=("exact", "naive"),
                   help="the exact ray tracing or the naive (flat-space) one")
    p.add_argument("--json", action="store_true", help="one JSON object")
    p.set_defaults(run=_probe)

    p = commands.add_parser("render", help="render a scene to a PNG that carries the scene")
    _add_scene_arguments(p)
    p.add_argument("-o", "--output", required=True, type=_png_output, help="PNG to write (it carries the scene)")
    p.add_argument("--size", type=parse_size, default=(1024, 768), metavar="WxH", help="image size")
    p.set_defaults(run=_render)

    p = commands.add_parser("bench", help="speed against error: frame times and the accuracy of each method")
    p.add_argument("--size", type=parse_size, default=(1024, 1024), metavar="WxH", help="frame size")
    p.add_argument("--frames", type=_count(10_000), default=15, metavar="N", help="frames to time (default 15)")
    p.add_argument("--json", action="store_true", help="one JSON object")
    p.set_defaults(run=_bench)

    p = commands.add_parser("gui", help="open the window (what relviz does without a command)")
    p.add_argument("scene", nargs="?", help="scene to open: TOML, or a PNG that relviz wrote")
    p.add_argument("--lesson", metavar="NAME",
                   help="open this lesson: a shipped one's name or a lesson file (default: the welcome lesson)")
    p.add_argument("--step", type=_count(1000), metavar="N", help="the lesson's step, counted from 1")
    p.add_argument("--size", type=parse_size, metavar="WxH", help="window size, e.g. 1280x800")
    p.add_argument("--screenshot", metavar="PATH", type=_png_output,
                   help="save a PNG of the whole window once the view has drawn a full frame, and quit")
    p.add_argument("--measure-fps", type=_count(100_000), metavar="FRAMES",
                   help="play the step with an 800x600 view, print its frame rate over FRAMES frames, and quit")
    p.add_argument("--full-resolution", action="store_true",
                   help="while the view moves, keep its full resolution even where the machine cannot draw "
                        "15 frames a second (sharper, slower)")
    p.add_argument("--present", action="store_true",
                   help="present: the view full screen (or at --size) with the step's caption; PageDown/PageUp, "
                        "arrows and Space step, C caption, B blank, Esc leaves")
    p.add_argument("--divided", action="store_true",
                   help="open with the view divided (D): without the effect switched on last, and with it")
    p.add_argument("--labels", action="store_true", help="open with the labels on (L)")
    p.add_argument("--language", default=None, metavar="LANG",
                   help="the window's and the lessons' language: en, or fr (the window and every lesson; "
                        "default: the system's language where relviz has it, else en)")
    p.set_defaults(run=_gui)

    p = commands.add_parser("panel", help="an effect panel: the view with the effects added one at a time")
    _add_scene_arguments(p)
    p.add_argument("-o", "--output", required=True, type=_png_output, help="PNG to write (it carries the scene)")
    p.add_argument("--size", type=parse_size, default=(480, 360), metavar="WxH", help="size of each view")
    p.add_argument("--columns", type=_count(64), metavar="N", help="default: 4 (2 with --divided)")
    p.add_argument("--divided", metavar="EFFECT",
                   help="the window's divided view instead: the scene without EFFECT and with it (aberration, "
                        "doppler, intensity, lensing, gravitational_shift, amplification)")
    p.set_defaults(run=_panel)

    p = commands.add_parser("lessons", help="list the shipped lessons (or lesson files); check lesson files",
                            description="relviz lessons [FILE…]: list the shipped lessons, or the lesson files "
                                        "given. relviz lessons check FILE…: check lesson files as the window "
                                        "would use them (exit 1 on an error, 0 with warnings listed).")
    p.add_argument("files", nargs="*", metavar="FILE", help="lesson files (default: the shipped lessons); "
                                                            "'check FILE…' checks them")
    p.add_argument("--json", action="store_true",
                   help="every lesson with its steps: title, text, teacher note, questions and tasks")
    p.add_argument("--language", metavar="LANG",
                   help="the lessons' language: en, fr (default: the system's language where relviz has it, else en)")
    p.add_argument("--size", type=parse_size, metavar="WxH",
                   help="with check: the size each step is rendered at (default 160x120)")
    p.add_argument("--no-render", action="store_true", help="with check: do not render the steps")
    p.set_defaults(run=_lessons)

    p = commands.add_parser("worksheet", help="a printable HTML worksheet of a lesson (one picture per step)")
    p.add_argument("name", help="a shipped lesson's name or its unique start, e.g. 02 (see relviz lessons), "
                                "or a lesson file")
    p.add_argument("-o", "--output", required=True, metavar="SHEET.html", help="HTML file to write")
    p.add_argument("--answers", action="store_true", help="the teacher's copy: answers, explanations, notes")
    p.add_argument("--language", metavar="LANG",
                   help="the sheet's language: en, fr (default: the system's language where relviz has it, else en)")
    p.add_argument("--light", action="store_true",
                   help="pictures that save ink for print: light sky, hatched silhouette, labels in dark ink")
    p.add_argument("--size", type=parse_size, default=(480, 360), metavar="WxH", help="size of each picture")
    p.set_defaults(run=_worksheet)

    p = commands.add_parser("lesson", help="render a lesson's steps to a movie or PNG frames")
    p.add_argument("name", help="a shipped lesson's name (see relviz lessons) or a lesson file")
    p.add_argument("--movie", metavar="OUT.mp4", help="H.264 movie to write (.mp4, .m4v, .mov or .mkv)")
    p.add_argument("--frames", metavar="DIR", help="folder for PNG frames, each carrying its scene")
    p.add_argument("--size", type=parse_size, metavar="WxH",
                   help="frame size (default 320x240; H.264 needs even sizes)")
    p.add_argument("--fps", type=float, help="frames per second, 1 to 240 (default 24)")
    p.add_argument("--steps", metavar="N,N", help="steps to render, counted from 1 (default: all)")
    p.add_argument("--hold", type=float, metavar="SECONDS",
                   help="hold an animated step's first frame this long before it moves, 0 to 10 (default 1)")
    p.add_argument("--captions", choices=("title", "none"), default="title",
                   help="burn the step's title into a band along the top of each frame (default), or not")
    p.set_defaults(run=_lesson)

    p = commands.add_parser("figures", help="regenerate the paper's figures 1-16 with JSON sidecars")
    p.add_argument("--out", default="figures", metavar="DIR", help="folder for figNN.png and figNN.json")
    p.add_argument("--only", metavar="N,N", help="figure numbers (default: all)")
    p.add_argument("--size", type=parse_size, metavar="WxH", help="size of each view (default 480x360)")
    p.set_defaults(run=_figures)
    for listed in commands._choices_actions:  # each command's --help starts with its one line
        command = commands.choices[listed.dest]
        if command.description is None:
            command.description = listed.help[0].upper() + listed.help[1:] + "."
    return parser


def main(argv: list[str] | None = None) -> int:
    standard_streams()
    parser = build_parser()
    try:
        args, extra = parser.parse_known_args(argv)
        if args.command == "lessons" and extra and not any(word.startswith("-") for word in extra):
            args.files += extra  # relviz lessons check --no-render FILE…: files after an option
        elif extra:
            parser.parse_args(argv)  # the unknown arguments refused in one line
        if args.command is None:
            args = parser.parse_args(["gui"])
    except SystemExit as done:  # --help, --version, or a bad argument (already reported in one line)
        return int(done.code or 0)
    try:
        with warnings.catch_warnings(), ended_by_signals(args.command in OUTPUT_ARGUMENTS):
            warnings.showwarning = _print_render_notice(args.command, warnings.showwarning)
            warnings.simplefilter("once", RenderNotice)
            status = args.run(args)
        to_stdout()  # a closed pipe or a full disk shows here, not at exit (where Python would end with status 120)
        return status
    except KeyboardInterrupt:
        print(printable_line(f"relviz {args.command}: interrupted{_outputs_left(args)}"), file=sys.stderr)
        return INTERRUPTED
    except Ended as ended:
        name = signal.Signals(ended.number).name
        print(printable_line(f"relviz {args.command}: ended by {name}{_outputs_left(args)}"), file=sys.stderr)
        return 128 + ended.number
    except BrokenPipeError:  # whoever read the output stopped (relviz lessons | head -1): end quietly, as cat does
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except (OSError, ValueError, AttributeError):  # no descriptor (a test's captured stdout)
            pass
        return BROKEN_PIPE
    except (ValueError, RuntimeError, OSError, ArithmeticError) as error:  # SceneError etc. name the field or file
        from relviz.outputs import OutputError

        left = "" if isinstance(error, OutputError) else _outputs_left(args)
        print(printable_line(f"relviz {args.command}: error: {error}{left}"), file=sys.stderr)
        return 2


def standard_streams() -> None:
    """Make stdin, stdout and stderr usable whatever relviz was started with: a closed descriptor
    0–2 is opened on os.devnull (so that no file or pipe relviz opens later takes its number, and
    ffmpeg inherits a harmless one), a missing sys.stdout/sys.stderr (Python sets them to None when
    their descriptor is closed) writes to os.devnull, and text a non-UTF-8 terminal cannot encode
    (ASCII, ISO-8859-1, cp1252) is written as escapes instead of failing the command."""
    for number in (0, 1, 2):
        try:
            os.fstat(number)
        except OSError:
            handle = os.open(os.devnull, os.O_RDWR)
            if handle != number:
                os.dup2(handle, number)
                os.close(handle)
    for name in ("stdout", "stderr"):
        stream = getattr(sys, name)
        if stream is None:
            setattr(sys, name, stream := open(os.devnull, "w", encoding="utf-8"))
        if hasattr(stream, "reconfigure"):
            stream.reconfigure(errors="backslashreplace")


class Ended(BaseException):
    """SIGTERM or SIGHUP arrived: raised in the main thread so that partial outputs are removed
    (relviz.outputs) and ffmpeg is stopped before relviz ends with status 128 + the signal."""

    def __init__(self, number: int):
        super().__init__(number)
        self.number = number


@contextmanager
def ended_by_signals(writes: bool = True):
    """While the block of a command that ``writes`` outputs runs, SIGTERM and SIGHUP raise Ended
    (where they would end relviz at once, i.e. their handler is the default one; nohup's ignored
    SIGHUP stays ignored). The window keeps the default: Python handlers wait for Qt's event loop."""
    def end(number, _frame):
        raise Ended(number)

    previous = {}
    if writes and threading.current_thread() is threading.main_thread():
        previous = {number: signal.signal(number, end) for number in ENDING_SIGNALS
                    if signal.getsignal(number) == signal.SIG_DFL}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


def _print_render_notice(command: str, show):
    """warnings.showwarning that prints a RenderNotice as one line, and everything else as before."""
    def showwarning(message, category, *rest, **kwargs):
        if issubclass(category, RenderNotice):
            print(f"relviz {command}: note: {printable_line(str(message))}", file=sys.stderr)
        else:
            show(message, category, *rest, **kwargs)
    return showwarning


def _outputs_left(args) -> str:
    """What a command that stopped early left of its outputs: they are written atomically
    (relviz.outputs), so either all of them are in place (``args.written``), or nothing new is and
    each previous one is as it was."""
    paths = [getattr(args, name) for name in OUTPUT_ARGUMENTS.get(args.command, ())]
    if not any(paths):
        return ""
    if getattr(args, "written", False):  # stopped after its outputs were in place
        return f"; {' and '.join(path for path in paths if path)} written"
    kept = [f"{path} is unchanged" for path in paths if path and (Path(path).is_file() or Path(path).is_dir())]
    return "; nothing was written" + (f" ({', '.join(kept)})" if kept else "")


if __name__ == "__main__":
    sys.exit(main())
