"""Find the shipped resources (shaders/, lessons/, data/) in a checkout or an installed wheel.

In a source checkout they sit at the top level beside the package (the design card's layout);
a wheel carries them as the resource packages ``relviz._shaders``, ``relviz._lessons`` and
``relviz._data`` (see pyproject.toml). The one-folder app (packaging/relviz.spec) puts them in the
same places beside its frozen modules, where the same lookup finds them.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

_KINDS = {"shaders": "relviz._shaders", "lessons": "relviz._lessons", "data": "relviz._data"}


def resource_dir(kind: str) -> Path:
    """The folder holding the resources of ``kind`` ("shaders", "lessons" or "data")."""
    if kind not in _KINDS:
        raise ValueError(f"unknown resource kind {kind!r}; expected one of {sorted(_KINDS)}")
    root = Path(__file__).resolve().parent.parent
    if (root / "pyproject.toml").is_file() and (root / kind).is_dir():
        return root / kind
    spec = importlib.util.find_spec(_KINDS[kind])  # a namespace package: no __init__.py needed
    if spec is None or not spec.submodule_search_locations:
        raise FileNotFoundError(f"relviz resources {kind}/ are not installed ({_KINDS[kind]})")
    return Path(list(spec.submodule_search_locations)[0])


def load_data_arrays(name: str, version: int) -> tuple[Path, dict]:
    """The arrays of a shipped npz in data/, after checking that it is the file version this code reads."""
    import numpy as np

    path = resource_path("data", name)
    with np.load(path, allow_pickle=False) as data:
        found = int(data["version"])
        if found != version:
            raise ValueError(f"{path}: file version {found}, this relviz reads {version}")
        return path, {key: data[key] for key in data.files}


def resource_path(kind: str, name: str) -> Path:
    """Path of one shipped resource file; a clear error if it is missing."""
    path = resource_dir(kind) / name
    if not path.exists():
        raise FileNotFoundError(f"relviz resource {kind}/{name} is missing (looked in {path.parent})")
    return path


NOTICES = Path(__file__).resolve().parent / "THIRD_PARTY_NOTICES.md"
"""The third-party notices relviz ships beside its modules: the wheel's are written by
packaging/notices.py from the data it carries, the app's generated when it is built from every
distribution it holds. Help ▸ About relviz shows them."""


def notices_text() -> str:
    """The third-party notices' text, or a line saying where they should have been."""
    try:
        return NOTICES.read_text(encoding="utf-8")
    except OSError as error:
        return f"The third-party notices cannot be read ({NOTICES}: {error.strerror or error})."
