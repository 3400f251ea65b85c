"""relviz's icon (packaging/make_icon.py draws it): the files the app and the desktops take, each
loading with the sizes they need, the freedesktop entry, and the PNG the wheel carries for the window."""

from __future__ import annotations

import configparser
import importlib.util
import tomllib
from pathlib import Path

import numpy as np
from PIL import Image

ROOT = Path(__file__).resolve().parent.parent
PACKAGING = ROOT / "packaging"
WINDOW_ICON = ROOT / "relviz" / "gui" / "icons" / "relviz.png"


def load_make_icon():
    spec = importlib.util.spec_from_file_location("relviz_make_icon", PACKAGING / "make_icon.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_pngs_are_square_rgba_with_a_transparent_corner_and_a_black_centre():
    for path, size in ((PACKAGING / "relviz.png", 512), (WINDOW_ICON, 256)):
        with Image.open(path) as image:
            assert image.format == "PNG" and image.mode == "RGBA" and image.size == (size, size), path.name
            pixels = np.asarray(image)
        assert pixels[0, 0, 3] == 0  # round: the corners are transparent
        assert pixels[size // 2, size // 2].tolist() == [0, 0, 0, 255]  # the shadow
        assert pixels[..., :3].max() >= 240  # the photon ring is bright


def test_the_ico_holds_16_to_256_pixels_and_its_16_is_legible():
    with Image.open(PACKAGING / "relviz.ico") as ico:
        assert ico.format == "ICO"
        assert {(16, 16), (32, 32), (48, 48), (256, 256)} <= set(ico.info["sizes"])
        ico.size = (16, 16)
        ico.load()
        small = np.asarray(ico.convert("RGBA")).astype(int)
    assert small.shape == (16, 16, 4)
    assert small[7:9, 7:9, :3].max() < 20  # a black centre ...
    assert small[..., :3].sum(axis=-1).max() > 500  # ... in a bright ring, even at 16 px
    # the committed file is the script's drawing (drawn again at 16 px: cheap; 1 for libm's rounding)
    assert np.abs(np.asarray(load_make_icon().draw(16)).astype(int) - small).max() <= 1


def test_the_icns_opens_with_its_large_sizes():
    with Image.open(PACKAGING / "relviz.icns") as icns:
        assert icns.format == "ICNS"
        sizes = {size[:2] for size in icns.info["sizes"]}
        assert {(256, 256), (512, 512)} <= sizes
        icns.load()
        assert icns.mode == "RGBA"


def test_the_desktop_entry_runs_relviz_gui_with_its_icon():
    entry = configparser.ConfigParser(interpolation=None)
    entry.optionxform = str  # its keys are case-sensitive
    entry.read(PACKAGING / "relviz.desktop", encoding="utf-8")
    desktop = entry["Desktop Entry"]
    assert desktop["Type"] == "Application" and desktop["Name"] == "relviz"
    assert desktop["Exec"] == "relviz gui" and desktop["Icon"] == "relviz" and desktop["Terminal"] == "false"
    assert desktop["Categories"] == "Education;Science;Physics;"
    assert desktop["GenericName"] and desktop["Comment"] and "trou noir" in desktop["Comment[fr]"]


def test_the_wheel_carries_the_window_icon_and_the_script_says_where_the_icon_comes_from():
    package_data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"][
        "package-data"]["relviz.gui.icons"]
    assert "*.png" in package_data
    script = (PACKAGING / "make_icon.py").read_text(encoding="utf-8")
    assert "Provenance" in script and "own work" in script and "MIT" in script
