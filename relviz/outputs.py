"""Outputs written atomically: a failed or interrupted write leaves the previous file (or set of files).

A file is written to a temporary name in its destination's folder, flushed to disk (fsync) and then
renamed over the destination (os.replace, atomic on one file system): a reader sees the old file or
the new one, never a truncated one. A set of files (figures, movie frames) is written into a hidden
temporary folder inside its destination folder and moved in only once complete, with Ctrl-C (and
SIGTERM, SIGHUP) held during the moves: a failed or interrupted run leaves the previous set, not a mix.

A destination that is a symbolic link is replaced itself: the file it pointed to is never written
(a shared lesson or a link planted in a shared folder cannot make relviz overwrite another file).
Temporary names are ``.NAME.partial-PID-HEX`` (NAME shortened so that the name stays within 255
bytes); a run removes those of its destination whose process is gone (killed with SIGKILL or lost
power), so they do not pile up.
"""

from __future__ import annotations

import os
import re
import secrets
import shutil
import signal
import stat
import sys
import threading
import time
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

PNG = (".png",)
NAME_MAX = 255  # bytes in one file name (ext4, APFS, NTFS in UTF-16 units: 255)
PARTIAL_PATTERN = re.compile(r"\.(.*)\.partial-(\d+)-[0-9a-f]{8}(.*)")  # NAME, PID, suffix
STAGING = "staging"  # the NAME of a staged folder's temporary folder
HELD_SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))
STALE_AGE_S = 86_400  # where a process cannot be asked whether it lives (Windows): a day-old partial file is stale


class OutputError(OSError):
    """A write that failed; the message names the file and says what was left of it."""


def printable_line(text: str) -> str:
    """``text`` with every character that is not printable (newlines, tabs, terminal escapes such as
    ESC ] 0 ; … BEL, the line and paragraph separators) written as its Python escape: a message
    quoting a file's text stays one line and cannot retitle or clear the terminal."""
    return "".join(char if char.isprintable() else char.encode("unicode_escape").decode("ascii") for char in text)


def to_stdout(line: str | None = None) -> None:
    """Print ``line`` of a command's result and flush standard output (without a line: flush what was
    printed). Standard output that cannot take it (a full disk: ``> /dev/full``; a pipe whose reader
    stopped) is pointed at os.devnull, so that Python's own flush at exit does not fail again, and
    the error raised: a BrokenPipeError as it is (the reader stopped: the command ends quietly), any
    other as an OSError naming standard output."""
    try:
        if line is not None:
            print(line)
        sys.stdout.flush()
    except OSError as error:
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except (OSError, ValueError, AttributeError):  # no descriptor (a test's captured stdout)
            pass
        if isinstance(error, BrokenPipeError):
            raise
        raise OSError(f"standard output: cannot write ({error.strerror or error})") from None


def check_output(path: str | Path, suffixes: Sequence[str], what: str = "output") -> Path:
    """The destination as a Path, or a ValueError naming ``what`` if it cannot take a file: an
    existing folder, a device or FIFO (/dev/full), a name longer than NAME_MAX bytes, or a name
    not ending in one of ``suffixes``. A symbolic link is fine: it is replaced (module docstring)."""
    if not str(path).strip():
        raise ValueError(f"{what}: the file name is empty")
    path = Path(path)
    check_name_length(path, what)
    try:
        mode = path.lstat().st_mode
    except (FileNotFoundError, NotADirectoryError):  # to be made (the write names a file on its path)
        mode = None
    except OSError as error:
        raise ValueError(f"{what}: {path}: {error.strerror}") from None
    if mode is not None and stat.S_ISDIR(mode):
        raise ValueError(f"{what}: {path} is a folder; give a file name ending in {' or '.join(suffixes)}")
    if mode is not None and not (stat.S_ISREG(mode) or stat.S_ISLNK(mode)):
        raise ValueError(f"{what}: {path} is not a regular file (a device, FIFO or socket)")
    if path.suffix.lower() not in suffixes:
        raise ValueError(f"{what}: expected a file name ending in {' or '.join(suffixes)} (got {str(path)!r})")
    return path


def check_name_length(path: Path, what: str) -> None:
    """A ValueError naming ``what`` if a part of ``path`` is longer than NAME_MAX bytes."""
    for part in path.parts:
        size = len(os.fsencode(part))
        if size > NAME_MAX:
            raise ValueError(f"{what}: a file name of {size} bytes (the limit is {NAME_MAX}): {part[:40]}…")


def check_folder(path: str | Path, what: str = "folder") -> Path:
    """The destination folder as a Path, or a ValueError naming ``what`` if it exists and is not a folder."""
    path = Path(path)
    check_name_length(path, what)
    if path.exists() and not path.is_dir():
        raise ValueError(f"{what}: {path} exists and is not a folder")
    return path


def partial_name(name: str, suffix: str = "") -> str:
    """The temporary name ``.NAME.partial-PID-HEX`` + suffix for an output called ``name``, with
    NAME cut (at a character) so that the whole stays within NAME_MAX bytes."""
    tail = f".partial-{os.getpid()}-{secrets.token_hex(4)}{suffix}"
    room = NAME_MAX - 1 - len(os.fsencode(tail))
    return f".{_cut(name, room)}{tail}"


def _cut(name: str, room: int) -> str:
    """``name`` cut to at most ``room`` bytes of its file-system encoding, at a whole character."""
    while len(os.fsencode(name)) > room:
        name = name[:-1]
    return name


@contextmanager
def atomic_file(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path`` (same suffix) to write the whole file to; when the block
    succeeds, fsync it and rename it over ``path``; when it fails or is interrupted, delete it, so
    ``path`` keeps its previous content. An OSError while writing names the file and what was left.

    A symbolic link at ``path`` is replaced by the file (its target is left as it was)."""
    target = Path(os.path.abspath(path))
    existing = _lstat(target)
    left = "the previous file is unchanged" if existing is not None else "nothing was written"
    temporary = target.with_name(partial_name(target.name, target.suffix))
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        remove_stale_partials(target.parent, target.name, target.suffix)
        os.close(os.open(temporary, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o666))  # the umask applies
    except OSError as error:
        raise _write_error(path, error, left) from None
    try:
        try:
            yield temporary
            _fsync(temporary)
            if existing is not None and stat.S_ISREG(existing.st_mode):
                os.chmod(temporary, stat.S_IMODE(existing.st_mode))
            with held_interrupt():
                os.replace(temporary, target)
            _fsync_folder(target.parent)
        except OSError as error:
            raise _write_error(path, error, left) from None
    finally:
        temporary.unlink(missing_ok=True)


@contextmanager
def staged_folder(path: str | Path, replaces: str | None = None) -> Iterator[Path]:
    """Yield a temporary folder (hidden, inside the folder ``path``, so on its file system) to write a
    set of files into; when the block succeeds, move each file into ``path`` (Ctrl-C held until all
    are in); when it fails or is interrupted, remove the temporary folder, so ``path`` keeps its
    previous files. Files of ``path`` that the new set does not have are left as they were, except
    those whose names match the regular expression ``replaces`` (a movie's frames: a shorter run
    leaves no frames of a longer one). Runs into one folder commit one at a time (a lock on the
    folder where the platform has one), so their sets never interleave."""
    target = Path(os.path.abspath(check_folder(path)))
    created = not target.exists()
    try:
        target.mkdir(parents=True, exist_ok=True)
        remove_stale_partials(target, STAGING)
        temporary = target / partial_name(STAGING)
        temporary.mkdir()
    except OSError as error:
        raise _write_error(path, error, "nothing was written") from None
    try:
        yield temporary
        files, moved = sorted(temporary.iterdir()), 0
        try:
            for file in files:
                _fsync(file)
            with held_interrupt(), _folder_lock(target):
                new = {file.name for file in files}
                for old in target.iterdir() if replaces else ():
                    if re.fullmatch(replaces, old.name) and old.name not in new:
                        old.unlink()
                for file in files:
                    os.replace(file, target / file.name)
                    moved += 1
            _fsync_folder(target)
        except OSError as error:
            raise _write_error(path, error, f"{moved} of its {len(files)} new files were moved in") from None
    finally:
        shutil.rmtree(temporary, ignore_errors=True)
        if created and not any(target.iterdir()):
            target.rmdir()


def remove_stale_partials(folder: Path, name: str, suffix: str = "") -> list[str]:
    """Remove the temporary files (or staging folders) that an earlier write of ``name`` in
    ``folder`` left when its process was killed; the names removed. A partial file whose process
    still runs is another relviz's write in progress and is left alone."""
    removed = []
    for entry in os.scandir(folder):
        found = PARTIAL_PATTERN.fullmatch(entry.name)
        if found is None or found[3] != suffix:
            continue
        tail = len(os.fsencode(entry.name)) - 1 - len(os.fsencode(found[1]))
        if found[1] != _cut(name, NAME_MAX - 1 - tail) or not _abandoned(int(found[2]), entry):
            continue
        if entry.is_dir(follow_symlinks=False):
            shutil.rmtree(entry.path, ignore_errors=True)
        else:
            os.unlink(entry.path)
        removed.append(entry.name)
    return removed


def _abandoned(pid: int, entry: os.DirEntry) -> bool:
    """Whether the process that made a partial file is gone: asked with signal 0 on POSIX; on
    Windows (where os.kill would end the process) judged by the file's age, STALE_AGE_S."""
    if pid == os.getpid():
        return False
    if sys.platform == "win32":
        return time.time() - entry.stat(follow_symlinks=False).st_mtime > STALE_AGE_S
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except OSError:  # it runs under another user
        return False
    return False


@contextmanager
def held_interrupt() -> Iterator[None]:
    """Hold Ctrl-C (SIGINT), SIGTERM and SIGHUP while the block runs, then deliver the first that
    came: a commit is not cut in half. Off the main thread (where Python cannot set signal
    handlers), or where a handler not set from Python would be lost, the block just runs."""
    if threading.current_thread() is not threading.main_thread() or signal.getsignal(signal.SIGINT) is None:
        yield
        return
    caught = []
    previous = {number: signal.signal(number, lambda *received: caught.append(received)) for number in HELD_SIGNALS}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
        if caught:
            number, frame = caught[0]
            if callable(previous[number]):
                previous[number](number, frame)
            elif previous[number] == signal.SIG_DFL:
                signal.raise_signal(number)


@contextmanager
def _folder_lock(folder: Path) -> Iterator[None]:
    """An exclusive lock on ``folder`` for the block (flock on POSIX; none on Windows)."""
    if sys.platform == "win32":
        yield
        return
    import fcntl

    handle = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX)
        yield
    finally:
        os.close(handle)


def _lstat(path: Path) -> os.stat_result | None:
    try:
        return path.lstat()
    except (FileNotFoundError, NotADirectoryError):
        return None


def _write_error(path, error: OSError, left: str) -> OutputError:
    reason = "a folder on its path is a file" if isinstance(error, (FileExistsError, NotADirectoryError)) else (
        error.strerror or str(error))
    return OutputError(f"{path}: cannot write ({reason}); {left}")


def _fsync(path: Path) -> None:
    """Flush a file (or, on POSIX, a folder's entries) to disk. Windows flushes only a handle open
    for writing; POSIX flushes a read-only one (which a file of mode 0o444 still allows)."""
    handle = os.open(path, os.O_RDWR if sys.platform == "win32" else os.O_RDONLY)
    try:
        os.fsync(handle)
    finally:
        os.close(handle)


def _fsync_folder(folder: Path) -> None:
    """Flush a folder's entries (the rename) to disk where the platform can: Windows cannot open a
    folder as a file (EACCES), and flushes its metadata itself."""
    if sys.platform != "win32":
        _fsync(folder)
