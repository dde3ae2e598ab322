"""Errors of the post-processing: each names the file or directory it is about.

The command line prints the message of one of these on one line and exits non-zero;
no ``report/metrics.json`` is written when one is raised.
"""

from __future__ import annotations

from pathlib import Path


class PostprocessingError(Exception):
    """Base class: something about a run directory's outputs stops the report.

    Parameters
    ----------
    path : str or Path
        The file or directory at fault; the message starts with it.
    problem : str
        What is wrong with it, in a few words.
    """

    def __init__(self, path: str | Path, problem: str) -> None:
        self.path = Path(path)
        self.problem = problem
        super().__init__(f"{self.path}: {problem}")


class RunDirectoryError(PostprocessingError):
    """The directory does not exist, or holds no run output at all."""


class MissingInputError(PostprocessingError):
    """A file that the run's other outputs say must exist is not there.

    Example: the event header says ``nRanks`` is 2 and ``events.1.bin`` is missing.
    """


class CorruptInputError(PostprocessingError):
    """A file exists but cannot be read completely (truncated, malformed, inconsistent)."""


class WindowError(PostprocessingError):
    """The requested analysis window (``--window T0 T1``) does not fit the run."""
