"""A signal that arrives while a shader program is compiled ends `relviz figures` as it ends any
command (its status, a message, no partial files), not with a crash: moderngl's C program() calls
its Python helpers (make_uniform, …) and does not check what they return, so an exception raised
there by a signal handler made it crash (SIGSEGV, status 139; issue 26, fault 10)."""

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# the child sends itself the signal from inside moderngl's first make_uniform call, where the
# handler runs when the signal arrives during a compile (the C code then calls that helper)
CHILD = """
import os, signal, sys
import _moderngl
make_uniform = _moderngl.make_uniform
sent = []
def sending(*args):
    if not sent:
        sent.append(True)
        os.kill(os.getpid(), getattr(signal, sys.argv[2]))
    return make_uniform(*args)
_moderngl.make_uniform = sending
from relviz.cli import main
sys.exit(main(["figures", "--out", sys.argv[1], "--size", "32x24", "--only", "2"]))
"""


def _environment():
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
            "PYTHONFAULTHANDLER": "1"}


def _leftovers(folder: Path) -> list[str]:
    return [p.name for p in folder.rglob("*")] if folder.exists() else []


@pytest.mark.parametrize("name, status", [("SIGTERM", 128 + 15), ("SIGHUP", 128 + 1), ("SIGINT", 130)])
def test_a_signal_during_a_shader_compile_ends_figures_cleanly(tmp_path, name, status):
    if not hasattr(signal, name):
        pytest.skip(f"no {name} here")
    out = tmp_path / "figures"
    done = subprocess.run([sys.executable, "-c", CHILD, str(out), name], capture_output=True, text=True,
                          env=_environment(), timeout=120)
    assert done.returncode == status, done.stderr[-3000:]
    ended = "interrupted" if name == "SIGINT" else f"ended by {name}"
    assert f"relviz figures: {ended}; nothing was written" in done.stderr
    assert "Fatal Python error" not in done.stderr
    assert _leftovers(out) == []


@pytest.mark.slow
@pytest.mark.skipif(not hasattr(signal, "SIGTERM") or sys.platform == "win32", reason="POSIX signals")
def test_sigterm_at_any_moment_ends_figures_with_its_status(tmp_path):
    """SIGTERM sent from outside at several delays after the first figure is rendered (relviz's
    handler is in place by then): relviz ends with 143 and leaves no partial files, never with a
    crash. A run that had already written its figures may end at once (0, or the default action's
    -15 in the moment between its last line and its exit)."""
    rng = random.Random(26)
    for attempt, delay in enumerate([0.0, 0.05, 0.1, 0.2] + [rng.uniform(0.0, 1.0) for _ in range(4)]):
        out, log = tmp_path / f"run{attempt}", tmp_path / f"run{attempt}.txt"
        with open(log, "w") as stdout:
            process = subprocess.Popen([sys.executable, "-m", "relviz", "figures", "--out", str(out), "--size",
                                        "64x48", "--only", "2,6,9,11"], stdout=stdout, stderr=subprocess.PIPE,
                                       text=True, env=_environment())
        deadline = time.monotonic() + 60
        while "rendered" not in log.read_text() and process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(delay)
        process.send_signal(signal.SIGTERM)
        _, stderr = process.communicate(timeout=120)
        finished = "wrote 8 files" in log.read_text()
        assert process.returncode == 143 or (finished and process.returncode in (0, -15)), (
            f"delay {delay:.2f} s: status {process.returncode}\n{stderr[-3000:]}")
        assert not [name for name in _leftovers(out) if ".partial-" in name]
        if process.returncode == 143:
            assert "relviz figures: ended by SIGTERM" in stderr
