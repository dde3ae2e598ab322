"""Atomic file writes of the post-processing: the project's one writer, ``casesetup.atomic``.

A unique temporary beside the target, flushed to disk, renamed over it: concurrent
writers of one path do not collide (the fixed ``<name>.part`` temporary of before did),
and a killed writer never leaves a half file under the target's name.
"""

from __future__ import annotations

from casesetup.atomic import write_atomic as write_atomically

__all__ = ["write_atomically"]
