"""The whole suite runs with a home of its own: HOME and the XDG folders (so Qt's settings, the
translation cache, matplotlib's and Mesa's caches) point into one temporary folder, set before any
test module imports Qt and inherited by every command a test runs. pip's user configuration is copied
there (a package index the machine needs). At the end the real home's relviz folders are compared
with what they held at the start: a change is reported, and fails the run under CI=true (on a shared
machine another checkout's tests may write there at the same time)."""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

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
