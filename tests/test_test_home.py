"""The suite's own home (tests/conftest.py): what relviz, Qt and matplotlib write lands in a
temporary folder, in this process and in the commands the tests run."""

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

TEST_HOME = Path.home()  # (tests/conftest.py has set it; its module is not imported by name: tests/*/conftest.py)


def test_the_home_and_xdg_folders_are_the_suites_own():
    assert TEST_HOME.parent == Path(tempfile.gettempdir()) and TEST_HOME.name.startswith("relviz-test-home-")
    for variable in ("XDG_CACHE_HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_STATE_HOME"):
        assert Path(os.environ[variable]).is_relative_to(TEST_HOME), variable


def test_a_command_run_by_a_test_writes_its_caches_and_settings_in_the_suites_home():
    pytest.importorskip("PySide6")
    probe = """import json, matplotlib
from PySide6.QtCore import QCoreApplication, QSettings, QStandardPaths
app = QCoreApplication([]); app.setApplicationName("relviz")
where = QStandardPaths.writableLocation
print(json.dumps([where(QStandardPaths.StandardLocation.GenericCacheLocation),
                  where(QStandardPaths.StandardLocation.GenericConfigLocation),
                  QSettings().fileName(), matplotlib.get_cachedir(), matplotlib.get_configdir()]))"""
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "QT_QPA_PLATFORM": "offscreen"})
    assert done.returncode == 0, done.stderr
    for location in json.loads(done.stdout.splitlines()[-1]):
        assert Path(location).is_relative_to(TEST_HOME), location
