# SPDX-License-Identifier: GPL-3.0-or-later
"""Exceptions carrying the C library's status and message."""
import re

# core.h's status codes (values are API)
OK, ENOMEM, EINVAL, EINPUT, EIO, ESINGULAR, ECONV, ESOLVER, ERECOVERABLE, EUNAVAIL, \
    ERANGE, ENOTFOUND, EINTERNAL = range(13)

_LOCATION = re.compile(r"^(?P<file>[^\s:][^:]*):(?P<line>\d+):(?P<col>\d+): ")


class CorosubError(Exception):
    """A C function failed. `status` is its code (corosub.errors.EINPUT, ...),
    `status_name` the library's text for it, `message` the context's last error
    message; for model-file errors `file`, `line`, `col` give the location the
    message starts with (None otherwise)."""

    def __init__(self, status, status_name, message, where=""):
        self.status, self.status_name, self.message = status, status_name, message
        m = _LOCATION.match(message or "")
        self.file = m.group("file") if m else None
        self.line = int(m.group("line")) if m else None
        self.col = int(m.group("col")) if m else None
        self.where = where
        text = message or status_name
        super().__init__(f"{where}: {text}" if where else text)


class InputError(CorosubError):
    """Bad input: model file, overrides, options (CSUB_EINPUT, CSUB_EINVAL, CSUB_ERANGE,
    CSUB_ENOTFOUND; the CLI's exit code 2)."""


class SolverError(CorosubError):
    """A solver failed (CSUB_ECONV, CSUB_ESOLVER, CSUB_ESINGULAR, CSUB_ERECOVERABLE; the
    CLI's exit code 1); the files written so far stay in the result folder."""


class UnavailableError(CorosubError):
    """A model or study this version does not implement (CSUB_EUNAVAIL)."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C stopped a study; `dir` holds its checkpoint (run: checkpoint.bin, path:
    path.ckpt, sweep: sweep.journal): call the study again with resume=True."""

    def __init__(self, verb, dir):
        self.verb, self.dir = verb, dir
        super().__init__(f"{verb} interrupted; its checkpoint is in {dir}/ "
                         f"(continue with resume=True)")


def error_class(status):
    if status in (EINPUT, EINVAL, ERANGE, ENOTFOUND):
        return InputError
    if status in (ECONV, ESOLVER, ESINGULAR, ERECOVERABLE):
        return SolverError
    if status == EUNAVAIL:
        return UnavailableError
    return CorosubError
