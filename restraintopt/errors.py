"""Errors and warnings that reach the user as one clear message.

An :class:`InputError` ends a command with exit code 2; an :class:`InputWarning` is
printed (``restraintopt check`` prints them per file) and the work goes on.
"""

from __future__ import annotations

from pathlib import Path


def _message(source: str | None, key: str | None, expected: str) -> str:
    return ": ".join([p for p in (source, key) if p] + [expected])


class InputError(Exception):
    """Bad user input: a model, study or RAO file, or a command-line argument.

    The message names the file, the key path inside it and what was expected, e.g.::

        models/aircraft/lynx.yaml: aircraft.mass_kg: expected a positive number, got -5
    """

    def __init__(self, source: str | Path | None, key: str | None, expected: str) -> None:
        self.source = None if source is None else str(source)
        self.key = key
        self.expected = expected
        super().__init__(_message(self.source, key, expected))


class InputWarning(UserWarning):
    """Input that is accepted but may not mean what was intended (e.g. an aircraft mass
    changed while the limits that depend on it were set for another mass).

    Like :class:`InputError` it names the file (if any), the key path and the concern.
    """

    def __init__(self, source: str | Path | None, key: str | None, text: str) -> None:
        self.source = None if source is None else str(source)
        self.key = key
        self.text = text
        super().__init__(_message(self.source, key, text))


def output_directory(out: str | Path, key: str = "--out") -> Path:
    """The output directory ``out``, made if need be; one :class:`InputError` naming
    ``key`` where it cannot be made or written."""
    path = Path(out)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(
            None,
            key,
            f"expected a directory that can be written, got {str(out)!r} ({err.strerror})",
        ) from None
    return path
