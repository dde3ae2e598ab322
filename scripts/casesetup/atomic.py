"""Atomic file writes: a reader sees the old file or the whole new one, never a half file.

The text goes to a temporary file with a unique name beside the target (concurrent
writers of one path do not share a temporary), is flushed to disk, then renamed over the
target. A killed writer leaves at most a hidden ``.<name>.*`` temporary, never a
truncated ``<name>``. The file gets the mode a plain ``open`` would give it (the old
file's, else 0666 less the umask), not the temporary's 0600. A bottom-layer module: it
imports nothing of the project.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def _mode(path: Path) -> int:
    try:
        return path.stat().st_mode & 0o7777
    except FileNotFoundError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


@contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """A unique temporary path beside ``path``, for writers that take a file name (meshio).

    When the block ends without an exception, the temporary is flushed to disk, given
    the mode a plain ``open`` would give ``path``, and renamed over it; otherwise it is
    removed and ``path`` is untouched.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = _mode(path)
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix)
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        os.chmod(tmp, mode)
        with tmp.open("rb+") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` so that a killed run never leaves a partial file."""
    with atomic_path(path) as tmp:
        tmp.write_text(text)
