"""Writing result files: checked before the work, written atomically, together or not at all.

Every file the package writes (run results, traces, tables, figures, reports) goes through
:func:`write_atomic` or :class:`OutputSet`: contents go to a hidden temporary file in the
target's folder and ``os.replace`` puts it in place, so a reader never sees half a file, and
a failure (an exception, Ctrl-C, SIGTERM turned into ``SystemExit``) leaves no temporary file.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import IO, Any

import numpy as np

Writer = Callable[[IO[bytes]], object]

_UMASK = os.umask(0)
os.umask(_UMASK)


class OutputError(ValueError):
    """An output path that cannot be written (the message names the option or path)."""


def jsonable(value: Any) -> Any:
    """Plain JSON types; non-finite floats become ``None`` (strict JSON has no Infinity)."""
    if isinstance(value, dict):
        return {k: jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if hasattr(value, "item"):  # numpy scalar
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def json_writer(obj: Any) -> Writer:
    """Writer of ``obj`` as indented, key-sorted strict JSON."""
    text = json.dumps(jsonable(obj), indent=1, sort_keys=True) + "\n"
    return lambda f: f.write(text.encode())


def text_writer(text: str) -> Writer:
    return lambda f: f.write(text.encode())


def npz_writer(arrays: Mapping[str, Any]) -> Writer:
    return lambda f: np.savez_compressed(f, **arrays)


def _temporary(path: Path) -> tuple[IO[bytes], Path]:
    """A new hidden file beside ``path``, with the permissions a plain ``open`` would give."""
    handle, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.fchmod(handle, 0o666 & ~_UMASK)
    return os.fdopen(handle, "wb"), Path(name)


def write_atomic(path: str | Path, write: Writer) -> None:
    """Write one file through a temporary file in its folder (created if missing)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    OutputSet({str(path): path}, create_folders=False).commit({str(path): write})


def write_text(path: str | Path, text: str) -> None:
    """Write a text file atomically (:func:`write_atomic`)."""
    write_atomic(path, text_writer(text))


class OutputSet:
    """Output files named by an option (``{"--out": path}``), checked now and written later together.

    Checking creates missing parent folders and writes a probe file in each, so an unwritable
    target fails before any work; :meth:`discard` removes the folders it created when the work
    fails.  :meth:`commit` writes every file to a temporary, then replaces the targets in order
    (put the file whose presence marks completion, e.g. the result JSON, last); on any failure
    it removes the temporaries and the targets it already replaced.
    """

    def __init__(self, paths: Mapping[str, Path | None], create_folders: bool = True):
        self.paths = {name: Path(path) for name, path in paths.items() if path is not None}
        self._created: list[Path] = []
        if create_folders:
            for name, path in self.paths.items():
                self._check(name, path)

    def _check(self, name: str, path: Path) -> None:
        if path.is_dir():
            raise OutputError(f"{name} {path}: is a directory; give a file name")
        missing = [parent for parent in [path.parent, *path.parent.parents] if not parent.exists()]
        try:
            for folder in reversed(missing):
                folder.mkdir()
                self._created.append(folder)
            probe, probe_path = _temporary(path)
            probe.close()
            probe_path.unlink()
        except OSError as error:
            self.discard()
            raise OutputError(f"{name} {path}: cannot write there ({error.strerror or error})") from None

    def discard(self) -> None:
        """Remove the folders this set created (if still empty): nothing is left after a failed run."""
        for folder in reversed(self._created):
            try:
                folder.rmdir()
            except OSError:
                pass
        self._created.clear()

    def commit(self, writers: Mapping[str, Writer]) -> None:
        """Write ``writers[name]`` to ``self.paths[name]`` for every name given, all or none."""
        staged: list[tuple[Path, Path]] = []
        replaced: list[Path] = []
        target = None
        try:
            for name, write in writers.items():
                target = self.paths[name]
                handle, temporary = _temporary(target)
                staged.append((temporary, target))
                with handle:
                    write(handle)
            for temporary, target in staged:
                os.replace(temporary, target)
                replaced.append(target)
        except OSError as error:  # e.g. a full disk or `ulimit -f` ("File too large"): name the file
            self._remove(staged, replaced)
            raise OutputError(f"{target}: cannot write it ({error.strerror or error}); nothing was written") from None
        except BaseException:
            self._remove(staged, replaced)
            raise

    @staticmethod
    def _remove(staged: list[tuple[Path, Path]], replaced: list[Path]) -> None:
        for temporary, _ in staged:
            temporary.unlink(missing_ok=True)
        for target in replaced:
            target.unlink(missing_ok=True)
