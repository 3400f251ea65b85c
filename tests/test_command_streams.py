"""What the commands print when their text comes from a lesson file or their stdout cannot take it:
terminal escapes escaped (relviz lessons, worksheet's "wrote" line), JSON that stays JSON in an ASCII
locale, a full stdout or SIGTERM during a worksheet ending in one line, as render does (issue 26)."""

import json
import os
import signal
import subprocess
import sys
import textwrap

import pytest

import relviz.teaching.lessons
from relviz.cli import main
from relviz.teaching.worksheet import lessons_json

ESCAPES = "\x1b]0;pwned\x07\x1b[2J"
SHIPPED = "00_welcome"
# A worksheet whose pictures are blank (the pictures are not what these tests are about), from a
# child process: its stdout is /dev/full, or it is sent SIGTERM while the pictures "render".
WORKSHEET_CHILD = """import os, signal, sys, time, numpy as np, relviz.render.gl as gl
def blank(scenes, size):
    if os.environ.get("END_WHILE_RENDERING"):
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(30)
    return [np.zeros((size[1], size[0], 3), np.uint8) for _ in scenes]
gl.render_scenes = blank
import relviz.cli
sys.exit(relviz.cli.main(sys.argv[1:]))"""


def run_worksheet(output, stdout=subprocess.PIPE, **env):
    return subprocess.run([sys.executable, "-c", WORKSHEET_CHILD, "worksheet", SHIPPED, "-o", str(output),
                           "--size", "16x12"], stdout=stdout, stderr=subprocess.PIPE, text=True, timeout=120,
                          env={**os.environ, **env})


def test_relviz_lessons_escapes_a_lessons_title_and_summary(tmp_path, monkeypatch, capsys):
    (tmp_path / "evil.toml").write_text(textwrap.dedent(f"""\
        title = {json.dumps("Title" + ESCAPES)}
        summary = {json.dumps("Summary" + ESCAPES)}
        [[step]]
        text = "A step."
        """), encoding="utf-8")
    monkeypatch.setattr(relviz.teaching.lessons, "resource_dir", lambda kind: tmp_path)
    assert main(["lessons"]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out and "\x07" not in out
    escaped = "\\x1b]0;pwned\\x07\\x1b[2J"
    assert out.splitlines() == [f"evil  (1 steps)  Title{escaped}", f"    Summary{escaped}"]


def test_the_worksheets_wrote_line_escapes_the_file_name(tmp_path, monkeypatch, capsys):
    import numpy as np

    monkeypatch.setattr("relviz.render.gl.render_scenes",
                        lambda scenes, size: [np.zeros((size[1], size[0], 3), np.uint8) for _ in scenes])
    sheet = tmp_path / f"sheet{ESCAPES}.html"
    assert main(["worksheet", SHIPPED, "-o", str(sheet), "--size", "16x12"]) == 0
    out = capsys.readouterr().out
    assert "\x1b" not in out and out.strip().endswith("sheet\\x1b]0;pwned\\x07\\x1b[2J.html")
    assert sheet.is_file()


def test_lessons_json_is_json_in_an_ascii_locale():
    """LC_ALL=C without UTF-8 mode: stdout is ASCII, and its backslashreplace wrote \\xb0 for °."""
    done = subprocess.run([sys.executable, "-m", "relviz", "lessons", "--json"], capture_output=True, timeout=120,
                          env={**os.environ, "LC_ALL": "C", "LANG": "C", "PYTHONUTF8": "0", "PYTHONIOENCODING": ""})
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout.decode("ascii")) == json.loads(lessons_json("en"))


def test_a_worksheet_with_a_full_stdout_says_the_sheet_was_written(tmp_path):
    """It exited 2 saying only "No space left on device", as if the sheet had failed."""
    sheet = tmp_path / "sheet.html"
    with open("/dev/full", "w") as full:
        done = run_worksheet(sheet, stdout=full)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip().splitlines() == [
        f"relviz worksheet: error: standard output: cannot write (No space left on device); {sheet} written"]
    assert "<html" in sheet.read_text(encoding="utf-8")


@pytest.mark.skipif(not hasattr(signal, "SIGTERM") or sys.platform == "win32", reason="POSIX signals")
def test_sigterm_during_a_worksheet_leaves_no_file_and_says_so(tmp_path):
    """It was not among the outputs that clean up: killed silently, by the signal."""
    sheet = tmp_path / "sheet.html"
    done = run_worksheet(sheet, END_WHILE_RENDERING="1")
    assert done.returncode == 128 + signal.SIGTERM
    assert done.stderr.strip().splitlines()[-1] == "relviz worksheet: ended by SIGTERM; nothing was written"
    assert list(tmp_path.iterdir()) == []


def test_a_render_with_a_full_stdout_ends_with_one_line_and_status_2(tmp_path):
    """Python's flush at exit failed again after relviz's: "Exception ignored …", status 120."""
    scene, out = tmp_path / "s.toml", tmp_path / "view.png"
    scene.write_text('[observer]\nmotion = "static"\nr = 30.0\n', encoding="utf-8")
    with open("/dev/full", "w") as full:
        done = subprocess.run([sys.executable, "-m", "relviz", "render", str(scene), "-o", str(out), "--size", "8x6"],
                              stdout=full, stderr=subprocess.PIPE, text=True, timeout=120)
    assert done.returncode == 2, done.stderr
    assert done.stderr.strip().splitlines() == [
        f"relviz render: error: standard output: cannot write (No space left on device); {out} written"]
