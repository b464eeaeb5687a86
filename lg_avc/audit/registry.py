"""The one registry of reproducers: every printed value and the function that recomputes it.

Each module of :mod:`lg_avc.audit.reproducers` maps the ledger keys it owns to
reproducers (``f(printed) -> Reproduction``). This module imports them by name
and merges them into :data:`REPRODUCERS`, checking at import time that every
printed value of :data:`lg_avc.audit.printed.PRINTED_VALUES` has exactly one
reproducer and that no reproducer is registered for a value the thesis does
not print: forgetting one is an error here, not a ledger row.
"""

from __future__ import annotations

import types
from collections.abc import Callable, Mapping
from types import MappingProxyType

from lg_avc.audit.printed import PRINTED_VALUES, PrintedValue
from lg_avc.audit.reproducers import (
    bode_statements,
    case_study,
    methodology,
    quarter_car,
    stability,
)
from lg_avc.core.validation import checked, instance, sequence

__all__ = ["REPRODUCERS", "REPRODUCER_SOURCES", "RegistryError", "merge"]

#: The reproducer modules, in thesis order.
REPRODUCER_SOURCES = (stability, methodology, bode_statements, quarter_car, case_study)


class RegistryError(RuntimeError):
    """A printed value without a reproducer, or a reproducer without a printed value."""


@checked(
    sources=sequence(instance(types.ModuleType, 'a reproducer module')),
    values=sequence(instance(PrintedValue), nonempty=False),
)
def merge(sources=REPRODUCER_SOURCES, values=PRINTED_VALUES) -> Mapping[str, Callable]:
    """Merge the ``REPRODUCERS`` of ``sources`` and check them against ``values``.

    Raises
    ------
    RegistryError
        If two modules register the same key, a printed value has no
        reproducer, or a reproducer's key is not a printed value.
    """
    merged: dict[str, Callable] = {}
    for module in sources:
        for key, fn in module.REPRODUCERS.items():
            if key in merged:
                raise RegistryError(f"printed value {key!r} has two reproducers "
                                    f"({module.__name__})")
            merged[key] = fn
    keys = [v.key for v in values]
    missing = [k for k in keys if k not in merged]
    unknown = sorted(set(merged) - set(keys))
    if missing:
        raise RegistryError(f"no reproducer is registered for {', '.join(missing)}")
    if unknown:
        raise RegistryError(f"reproducers registered for values the thesis does not print: "
                            f"{', '.join(unknown)}")
    return MappingProxyType(merged)


#: Ledger key -> reproducer, for every printed value.
REPRODUCERS: Mapping[str, Callable] = merge()
