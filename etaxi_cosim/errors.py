"""Exception hierarchy shared by all layers.

Every error a user can provoke with bad input derives from :class:`EtaxiError`, carries
*where* (file, row/line, flight, field) and *why*, and is printed by the CLI as one line
without a traceback.  Never raise bare ``ValueError`` from solver or SUMO internals to the
user: wrap it in one of these.
"""

from __future__ import annotations


class EtaxiError(Exception):
    """Base class of every error the tool reports to its user."""


class InputError(EtaxiError, ValueError):
    """Malformed or physically invalid input data.

    Parameters
    ----------
    reason : str
        What is wrong, in words a user understands.
    source : str, optional
        File (or object) the input came from.
    row : int, optional
        1-based line or row number in ``source``.
    field : str, optional
        Column or key that is wrong.
    flight : str, optional
        Flight identifier the input belongs to.
    """

    def __init__(
        self,
        reason: str,
        *,
        source: str | None = None,
        row: int | None = None,
        field: str | None = None,
        flight: str | None = None,
    ) -> None:
        self.reason = reason
        self.source = source
        self.row = row
        self.field = field
        self.flight = flight
        super().__init__(self._format())

    def _format(self) -> str:
        where = []
        if self.flight is not None:
            where.append(f"flight {self.flight}")
        if self.source is not None:
            where.append(str(self.source))
        if self.row is not None:
            where.append(f"row {self.row}")
        if self.field is not None:
            where.append(f"field '{self.field}'")
        return (", ".join(where) + ": " if where else "") + self.reason


class UnknownNameError(InputError, KeyError):
    """A name (aircraft type, ETS variant, stand, taxiway, runway) that is not defined."""

    def __str__(self) -> str:  # KeyError would quote the message
        return self._format()


class InfeasibleError(EtaxiError):
    """A physically infeasible request, e.g. a profile no admissible speed can follow."""


class SolverError(EtaxiError):
    """A numerical solver failed or returned an inaccurate status."""


class SimulationError(EtaxiError):
    """A dynamic or traffic simulation failed (deadlock, divergence, SUMO error)."""
