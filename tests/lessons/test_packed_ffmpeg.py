"""The app's ffmpeg ships xz-compressed (packaging/relviz.spec): relviz.movie unpacks it once into
the user's cache folder, or the temporary folder where that cannot be written, and never puts a
partial unpacking in place."""

from __future__ import annotations

import lzma
import os
import subprocess

import imageio_ffmpeg
import pytest

from relviz import movie


@pytest.fixture
def packed(tmp_path, monkeypatch):
    """imageio-ffmpeg as the app holds it: binaries/ffmpeg-….xz, a program that says who it is."""
    package = tmp_path / "imageio_ffmpeg"
    (package / "binaries").mkdir(parents=True)
    program = b"#!/bin/sh\necho packed ffmpeg \"$@\"\n"
    (package / "binaries" / "ffmpeg-test-v1.xz").write_bytes(lzma.compress(program))
    monkeypatch.setattr(imageio_ffmpeg, "__file__", str(package / "__init__.py"))
    monkeypatch.delenv("IMAGEIO_FFMPEG_EXE", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    return program


@pytest.mark.skipif(os.name == "nt", reason="runs the unpacked program with a POSIX shell")
def test_a_packed_ffmpeg_is_unpacked_once_into_the_cache_and_runs(packed, tmp_path):
    first = movie.ffmpeg_executable()
    assert first.startswith(str(tmp_path / "cache" / "relviz" / "ffmpeg"))
    assert open(first, "rb").read() == packed and os.access(first, os.X_OK)
    assert subprocess.run([first, "-version"], capture_output=True, text=True).stdout == "packed ffmpeg -version\n"
    made = os.stat(first).st_mtime_ns
    assert movie.ffmpeg_executable() == first and os.stat(first).st_mtime_ns == made  # not unpacked again
    assert not [name for name in os.listdir(os.path.dirname(first)) if ".partial" in name]


def test_an_unwritable_cache_unpacks_into_the_temporary_folder(packed, tmp_path, monkeypatch):
    (tmp_path / "not-a-folder").write_text("")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "not-a-folder"))
    monkeypatch.setattr(movie.tempfile, "gettempdir", lambda: str(tmp_path / "tmp"))
    assert movie.ffmpeg_executable().startswith(str(tmp_path / "tmp" / "relviz"))


def test_ffmpeg_from_the_environment_comes_first(packed, monkeypatch, tmp_path):
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", "/usr/bin/true")
    assert movie.ffmpeg_executable() == "/usr/bin/true"
