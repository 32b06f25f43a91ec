"""The exception hierarchy of hyperfan.

Everything hyperfan raises on purpose derives from :class:`HyperfanError`.  Problems with
what a user handed in derive from :class:`InputError`, which is also a :class:`ValueError`,
and their message says what is wrong and where ("half-edge ~3 has no twin").  An
:class:`InternalError` means that the theory says something cannot happen and it did:
that is a bug in hyperfan, and the message asks for a report.
"""

from __future__ import annotations


class HyperfanError(Exception):
    """Base class of every error that hyperfan raises deliberately."""


class InputError(HyperfanError, ValueError):
    """The input (a number, a triangulation, a file) is not acceptable; the message says why."""


class NumberError(InputError):
    """A number is not an exact rational (a float, a malformed string, ...)."""


class BackendUnavailableError(NumberError):
    """An arithmetic backend was asked for whose library is not installed (the message names
    the pip extra that installs it)."""


class TriangulationError(InputError):
    """The combinatorics of a triangulation are inconsistent or not a hyperbolic surface."""


class LengthError(InputError):
    """A Penner length is missing, not positive or not rational."""


class FormatError(InputError):
    """A file could not be read in the format it claims to be in."""


class FlipError(InputError):
    """An edge cannot be flipped (its two sides are the same triangle)."""


class PointConfigurationError(InputError):
    """A planar point configuration is not acceptable (repeated points, all points on a line, ...)."""


class CertificateError(InputError):
    """A polytopality certificate does not prove what it claims (the message says which check failed)."""


class InternalError(HyperfanError, RuntimeError):
    """Something the theory rules out has happened: a bug in hyperfan, please report it."""
