"""The exception classes of ``tensionless``: one per exit code of the CLI.

===================== ==== ==================================================================
class                 exit when
===================== ==== ==================================================================
SceneError             2   a scene that is malformed, unknown, out of range, physically
                           meaningless (``.key``, ``.value``, ``.line``, ``.reason``)
UnsupportedError       2   a valid scene that asks for a capability the engine does not have
LcpInputError          2   malformed LCP data or solver settings (``tensionless.lcp``)
NoEquilibriumError     3   the problem has no solution (net uplift of a free plate, an LCP
                           proved infeasible)
CertificateError       4   a solver or the certificate failed (``.kind``: "certificate",
                           "unsolved", "numerical"); never a silent wrong answer
ResourceError          5   refused for resources (the memory budget)
FileError              1   a file that cannot be read or written (also an ``OSError``)
InternalError          —   a bug of the engine (a Rust panic), never the user's fault
===================== ==== ==================================================================

Every class derives from :class:`TensionlessError`, which has ``.exit_code``. They pickle (a
Dask worker's exception reaches the client intact). Ctrl-C during a solve raises the usual
``KeyboardInterrupt``.
"""

from __future__ import annotations


class TensionlessError(Exception):
    """Base class of the engine's errors; ``exit_code`` is the CLI's exit status for it."""

    exit_code: int = 1

    def __init__(self, message: str, *args: object) -> None:
        super().__init__(message, *args)
        self.message = message

    def __str__(self) -> str:
        return self.message


class SceneError(TensionlessError, ValueError):
    """A refused scene, naming the dotted key (``load[2].x``), the value as written, and the
    1-based line for TOML text (``None`` for scenes built from dicts or in code).

    ``str(e)`` is the CLI's message: ``line L: KEY = VALUE: REASON``.
    """

    exit_code = 2

    def __init__(
        self,
        message: str,
        key: str = "",
        value: str = "",
        line: int | None = None,
        reason: str = "",
    ) -> None:
        super().__init__(message, key, value, line, reason)
        self.key = key
        self.value = value
        self.line = line
        self.reason = reason or message


class UnsupportedError(SceneError):
    """A valid scene asking for a capability this version does not have (exit code 2)."""

    def __init__(self, message: str, *_pickled: object) -> None:
        super().__init__(message)


class LcpInputError(TensionlessError, ValueError):
    """Malformed LCP data (dimensions, non-finite entries) or solver settings (exit code 2)."""

    exit_code = 2


class NoEquilibriumError(TensionlessError):
    """The problem is well-formed but has no solution: e.g. net uplift of a free plate, a load
    the contact cannot balance, an LCP proved infeasible (exit code 3)."""

    exit_code = 3


class CertificateError(TensionlessError):
    """A solve ended without a certified answer (exit code 4): ``kind`` is "certificate" (the
    certificate refused it), "unsolved" (no solver solved the LCP) or "numerical" (a
    factorization failed)."""

    exit_code = 4

    def __init__(self, message: str, kind: str = "certificate") -> None:
        super().__init__(message, kind)
        self.kind = kind


class ResourceError(TensionlessError, MemoryError):
    """The scene would need more memory than the budget allows (exit code 5)."""

    exit_code = 5


class FileError(TensionlessError, OSError):
    """A file that cannot be read or written (exit code 1)."""

    exit_code = 1

    def __str__(self) -> str:
        return self.message


class InternalError(TensionlessError, RuntimeError):
    """A bug of the engine (a Rust panic turned into an exception); the interpreter goes on."""

    exit_code = 101


#: The exception classes by name (what a failed sweep row's ``error_class`` holds).
CLASSES = {
    c.__name__: c
    for c in (
        TensionlessError,
        SceneError,
        UnsupportedError,
        LcpInputError,
        NoEquilibriumError,
        CertificateError,
        ResourceError,
        FileError,
        InternalError,
    )
}
