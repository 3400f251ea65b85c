"""Text from files that people share (a scene key in a PNG, a lesson's name, ffmpeg's message about
them) reaches the terminal as one line of printable characters: a newline cannot split an error in
two, and terminal escapes (ESC ] 0 ; title BEL, ESC [ 2 J) are shown as escapes, never obeyed."""

import json

import pytest
from PIL import Image, PngImagePlugin

from relviz.cli import main
from relviz.outputs import printable_line
from relviz.render.png import SCENE_KEY

ESCAPES = "\n\u001b]0;you have been pwned\u0007\u001b[2J\u2028!"
SHOWN = r"\n\x1b]0;you have been pwned\x07\x1b[2J\u2028!"


def assert_one_printable_line(text: str) -> str:
    assert text.endswith("\n") and text.count("\n") == 1, text
    assert text[:-1].isprintable(), text
    return text


def test_a_key_from_a_shared_png_is_shown_escaped_on_one_line(tmp_path, capsys):
    info = PngImagePlugin.PngInfo()
    info.add_itxt(SCENE_KEY, json.dumps({"observer": {"motion": "static", "r" + ESCAPES: 10.0}}))
    Image.new("RGB", (4, 4)).save(tmp_path / "shared.png", pnginfo=info)
    assert main(["render", "--from", str(tmp_path / "shared.png"), "-o", str(tmp_path / "out.png")]) == 2
    err = assert_one_printable_line(capsys.readouterr().err)
    assert f"observer.r{SHOWN}: unknown key" in err and str(tmp_path / "shared.png") in err


def test_a_set_key_and_a_bad_choice_are_shown_escaped_on_one_line(tmp_path, capsys):
    scene = tmp_path / "scene.toml"
    scene.write_text('[observer]\nmotion = "static"\nr = 30.0\n', encoding="utf-8")
    assert main(["render", str(scene), "--set", f"observer.r{ESCAPES}=3", "-o", str(tmp_path / "out.png")]) == 2
    assert SHOWN in assert_one_printable_line(capsys.readouterr().err)
    assert main(["probe", "--observer", f"static{ESCAPES}", "--r", "6", "--look", "0"]) == 2
    assert SHOWN in assert_one_printable_line(capsys.readouterr().err)


@pytest.mark.parametrize("text, shown", [
    ("plain ASCII, φ∞ and 1–2 stay", "plain ASCII, φ∞ and 1–2 stay"),
    ("tab\there", r"tab\there"),
    ("\u009b31m C1 control, DEL\u007f", r"\x9b31m C1 control, DEL\x7f"),
    (ESCAPES, SHOWN),
])
def test_printable_line_escapes_exactly_what_a_terminal_would_obey(text, shown):
    assert printable_line(text) == shown
