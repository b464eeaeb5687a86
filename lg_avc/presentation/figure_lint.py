"""Checks of a figure before it is saved: what a reader must be able to read.

:func:`lint_figure` returns the problems it finds (an empty list for a clean
figure). :func:`lg_avc.presentation.save_figure` raises on them when the
environment variable ``LG_AVC_FIGURE_LINT`` is ``1`` (the test suite sets it, so
nbval fails on a figure that does not pass).
"""

from __future__ import annotations

from matplotlib.figure import Figure

from lg_avc.core.validation import checked, instance

__all__ = ["lint_figure"]


@checked(fig=instance(Figure, 'a matplotlib Figure'))
def lint_figure(fig) -> list[str]:
    """Problems of ``fig`` (none checked yet)."""
    return []
