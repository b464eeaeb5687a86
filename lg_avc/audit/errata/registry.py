"""Every erratum and confirmation of the audit, collected from the modules that define them."""

from __future__ import annotations

from lg_avc.audit.errata import avc_model, quarter_car
from lg_avc.audit.errata.base import Confirmation, Erratum
from lg_avc.core.validation import UnknownNameError, checked, reject, text

__all__ = ["ERRATA_SOURCES", "all_errata", "all_confirmed", "erratum"]

#: The modules whose ``ERRATA`` and ``CONFIRMED`` tuples are collected, in thesis order.
ERRATA_SOURCES = (avc_model, quarter_car)


def all_errata() -> tuple[Erratum, ...]:
    """Every erratum of :data:`ERRATA_SOURCES`, in thesis order."""
    return tuple(e for module in ERRATA_SOURCES for e in getattr(module, "ERRATA", ()))


def all_confirmed() -> tuple[Confirmation, ...]:
    """Every confirmation of :data:`ERRATA_SOURCES`."""
    return tuple(e for module in ERRATA_SOURCES for e in getattr(module, "CONFIRMED", ()))


@checked(id=text())
def erratum(id: str) -> Erratum:
    """The entry of :func:`all_errata` or :func:`all_confirmed` with this id.

    Raises
    ------
    KeyError
        For an unknown id (the message lists the known ones).
    """
    entries = all_errata() + all_confirmed()
    for e in entries:
        if e.id == id:
            return e
    reject("erratum", "id", f"one of the known errata ({', '.join(e.id for e in entries)})", id,
           UnknownNameError)
