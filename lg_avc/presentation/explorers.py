"""The explorers' mechanism: controls, a figure redrawn in place, and its ipywidgets view.

An explorer is an :class:`ExplorerSpec`: its controls (:class:`Slider`, :class:`Choice`),
a ``panels`` function that lays out fixed axes once, a ``compute`` function from control
values to the data of the figure, and a ``draw`` function that puts the data on the axes
through a canvas. The canvas creates each named artist at its first call and moves its
data after; an artist one update does not draw is hidden. The static part of the figure
(axes, ticks, labels, legends) is drawn once and kept as a background; each update
restores it and draws only the moving artists on top (blitting), then encodes a PNG.

Values a person types are checked here: an unknown control or option raises
:class:`~lg_avc.core.validation.ParameterError`; a value that makes no valid model (a
slider's own rule, or a parameter table refusing it) gives a state that is the message
itself (a ``str`` naming the parameter and its valid range), shown instead of the figure.

:class:`Explorer` holds the control values, the last state and the picture, so that the
widgets of :class:`ExplorerView` and the tests drive the same object. Without a running
kernel (a saved notebook, the HTML report) the view shows the saved default figure.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import html
import io
import textwrap
import time
from collections.abc import Callable, Mapping

import ipywidgets as widgets
import matplotlib as mpl
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image
from threadpoolctl import ThreadpoolController

from lg_avc.core.validation import ParameterError, Rule, UnknownNameError
from lg_avc.presentation.style import save_figure, use_style

__all__ = ["Slider", "Choice", "ExplorerSpec", "Explorer", "ExplorerView"]


@dataclasses.dataclass(frozen=True)
class Slider:
    """A numeric control: range ``lo..hi`` by ``step`` (of ``log10`` of the value if
    ``log``), readout format ``fmt``; ``rule`` (a rule of :mod:`lg_avc.core.validation`)
    is the validity of a value, ``when = (choice, options)`` the choices it applies to."""

    name: str
    label: str
    lo: float
    hi: float
    step: float
    log: bool = False
    fmt: str = ".4g"
    when: tuple[str, tuple[str, ...]] | None = None
    rule: Rule | None = None


@dataclasses.dataclass(frozen=True)
class Choice:
    """A selector among ``(value, label)`` options; ``presets[option]`` holds the values
    of other controls that selecting it loads (the case selector loads a row of Table 4.1)."""

    name: str
    label: str
    options: tuple[tuple[str, str], ...]
    presets: Mapping[str, Mapping[str, float]] | None = None
    when: tuple[str, tuple[str, ...]] | None = None

    @property
    def values(self) -> tuple[str, ...]:
        return tuple(v for v, _ in self.options)


@dataclasses.dataclass(frozen=True)
class ExplorerSpec:
    """One explorer.

    Attributes
    ----------
    key, title : str
    controls : tuple of Slider or Choice
    defaults : mapping
        The starting value of every control.
    panels : callable
        ``panels(figure) -> {name: Axes}``: labels, limits and titles, set once.
    compute : callable
        ``compute(values) -> data``; its ``ParameterError`` makes the state invalid.
        ``data.notes`` (a tuple of str) is shown under the figure.
    draw : callable
        ``draw(canvas, data)``.
    figsize : (float, float)
        Inches at 100 dpi.
    """

    key: str
    title: str
    controls: tuple
    defaults: Mapping[str, object]
    panels: Callable
    compute: Callable
    draw: Callable
    figsize: tuple[float, float] = (8.0, 5.0)

    def __post_init__(self) -> None:
        names = [c.name for c in self.controls]
        if len(set(names)) != len(names) or set(names) != set(self.defaults):
            raise ParameterError(f"ExplorerSpec {self.key!r}: every control needs exactly one "
                                 f"default; controls {names}, defaults {sorted(self.defaults)}")

    def control(self, name: str):
        """The control called ``name`` (:class:`UnknownNameError` for another name)."""
        for c in self.controls:
            if c.name == name:
                return c
        names = tuple(c.name for c in self.controls)
        raise UnknownNameError(f"explorer {self.key!r} has no control {name!r}: "
                               f"ExplorerSpec.control.name must be one of {names}; got {name!r}")

    def evaluate(self, **changes):
        """The state at the defaults with ``changes``: the data, or the message (a str)."""
        return _evaluate(self, _checked_values(self, dict(self.defaults, **changes)))


def _checked_values(spec: ExplorerSpec, values: Mapping[str, object]) -> dict:
    """``values``, after refusing an unknown control or option (ParameterError)."""
    for name, value in values.items():
        control = spec.control(name)
        if isinstance(control, Choice) and value not in control.values:
            raise ParameterError(f"{spec.key}.{name} must be one of {control.values}; "
                                 f"got {value!r}")
    return dict(values)


def _evaluate(spec: ExplorerSpec, values: Mapping[str, object]):
    """``spec.compute(values)``, or the message of the ParameterError (or singular matrix)
    that a slider's rule or the computation raised."""
    try:
        for c in spec.controls:
            if isinstance(c, Slider) and c.rule is not None:
                c.rule(spec.key, c.name, values[c.name])
        return spec.compute(values)
    except ParameterError as exc:
        return f"Invalid parameters: {exc}"
    except (np.linalg.LinAlgError, ZeroDivisionError) as exc:
        return str(exc)


@functools.cache
def _blas() -> ThreadpoolController:
    return ThreadpoolController()


class _Canvas:
    """Draw on fixed panels, creating each named artist once and updating it after.

    Every artist is animated (drawn over the cached background); an artist not drawn
    between :meth:`begin` and :meth:`end` is hidden.
    """

    def __init__(self, panels: Mapping[str, object]):
        self.panels = dict(panels)
        self.artists: dict[str, object] = {}
        self.legends: set[str] = set()
        self.static_changed = True
        self._touched: set[str] = set()

    def begin(self) -> None:
        self._touched = set()

    def end(self) -> None:
        for key, artist in self.artists.items():
            if key not in self._touched:
                artist.set_visible(False)

    def line(self, key: str, panel: str, x, y, **style):
        """A line (or markers, with ``linestyle="none"``) of data ``x``, ``y``."""
        self._touched.add(key)
        artist = self.artists.get(key)
        if artist is None:
            (artist,) = self.panels[panel].plot(x, y, animated=True, **style)
            self.artists[key] = artist
        else:
            artist.set_data(x, y)
            artist.set_visible(True)
        return artist

    def text(self, key: str, panel: str, x: float, y: float, text: str, **style):
        """Text at axes coordinates ``(x, y)`` of ``panel``."""
        self._touched.add(key)
        artist = self.artists.get(key)
        if artist is None:
            ax = self.panels[panel]
            artist = ax.text(x, y, text, animated=True, **{"transform": ax.transAxes, **style})
            self.artists[key] = artist
        else:
            artist.set_text(text)
            artist.set_visible(True)
        return artist

    def legend(self, panel: str, keys, **style) -> None:
        """A legend of the named artists (static: made once, at the first update)."""
        if panel in self.legends:
            return
        handles = [self.artists[k] for k in keys]
        legend = self.panels[panel].legend(handles, [h.get_label() for h in handles], **style)
        for part in legend.findobj():      # the legend's copies of the handles are static
            part.set_animated(False)
            part.set_visible(True)
        self.legends.add(panel)
        self.static_changed = True


def _png(rgba: np.ndarray) -> bytes:
    """PNG of an RGBA buffer, fastest compression (the picture is sent, not stored)."""
    out = io.BytesIO()
    h, w = rgba.shape[:2]
    Image.frombuffer("RGBA", (w, h), rgba, "raw", "RGBA", 0, 1).save(out, format="PNG",
                                                                    compress_level=1)
    return out.getvalue()


class _Renderer:
    """A fixed figure for one explorer, in the workbook's style, redrawn by blitting."""

    def __init__(self, spec: ExplorerSpec):
        self.spec = spec
        with mpl.rc_context():
            use_style()
            self.figure = Figure(figsize=spec.figsize, dpi=100, layout="constrained")
            FigureCanvasAgg(self.figure)
            self.canvas = _Canvas(spec.panels(self.figure))
        self._background = None

    def draw(self, data) -> None:
        """Update the artists for ``data`` and paint them (no encoding)."""
        agg = self.figure.canvas
        with mpl.rc_context():
            use_style()
            self.canvas.begin()
            self.spec.draw(self.canvas, data)
            self.canvas.end()
            if self._background is None or self.canvas.static_changed:
                agg.draw()                          # lays out once, then the layout is frozen
                self.figure.set_layout_engine("none")
                self._background = agg.copy_from_bbox(self.figure.bbox)
                self.canvas.static_changed = False
            else:
                agg.restore_region(self._background)
            for artist in self.canvas.artists.values():
                if artist.get_visible():
                    self.figure.draw_artist(artist)

    @contextlib.contextmanager
    def whole(self):
        """The figure with every artist static (drawn by a plain ``savefig``), in the block."""
        artists = list(self.canvas.artists.values())
        for artist in artists:
            artist.set_animated(False)
        try:
            yield self.figure
        finally:
            for artist in artists:
                artist.set_animated(True)

    def pixels(self) -> np.ndarray:
        """The current picture, RGBA, shape (height, width, 4)."""
        return np.asarray(self.figure.canvas.buffer_rgba())

    def panel_boxes(self) -> dict[str, tuple[float, float, float, float]]:
        """Each panel's box as fractions of the picture ``(left, top, right, bottom)``."""
        out = {}
        for name, ax in self.canvas.panels.items():
            (x0, y0), (x1, y1) = ax.get_position().get_points()
            out[name] = (x0, 1.0 - y1, x1, 1.0 - y0)
        return out

    def message_png(self, message: str) -> bytes:
        """A picture of the figure's size showing only ``message``."""
        with mpl.rc_context():
            use_style()
            fig = Figure(figsize=self.spec.figsize, dpi=100)
            agg = FigureCanvasAgg(fig)
            fig.text(0.5, 0.5, "\n".join(textwrap.wrap(message, 70)), ha="center", va="center",
                     color="#b00000", fontsize=12, wrap=False)
            agg.draw()
            return _png(np.asarray(agg.buffer_rgba()))


class Explorer:
    """The state of one explorer: control values, the last data (or message), the picture.

    ``Explorer(spec, **values)`` starts from ``spec.defaults`` with ``values`` changed.
    """

    def __init__(self, spec: ExplorerSpec, **values):
        self.spec = spec
        self.values = _checked_values(spec, dict(spec.defaults, **values))
        self.renderer = _Renderer(spec)
        self.state = None
        self.picture = b""
        self.timing: dict[str, float] = {}
        self._messages: dict[str, bytes] = {}
        self.update()

    @property
    def valid(self) -> bool:
        """Whether the current values make a valid model (the state is not a message)."""
        return not isinstance(self.state, str)

    @property
    def notes(self) -> tuple[str, ...]:
        """What the status line under the figure says."""
        return tuple(getattr(self.state, "notes", ())) if self.valid else (self.state,)

    def update(self, **changes):
        """Set control values, recompute and redraw; return the data or the message.

        ``timing`` then holds the seconds spent computing, drawing and encoding, their
        ``total`` and the processor time of the update (``cpu``).
        """
        self.values.update(_checked_values(self.spec, changes))
        c0, t0 = time.process_time(), time.perf_counter()
        # the matrices are tiny: waking a pool of BLAS threads costs more than the products
        with _blas().limit(limits=1, user_api="blas"):
            self.state = _evaluate(self.spec, self.values)
            t1 = time.perf_counter()
            if self.valid:
                self.renderer.draw(self.state)
                t2 = time.perf_counter()
                self.picture = _png(self.renderer.pixels())
            else:
                if self.state not in self._messages:
                    self._messages[self.state] = self.renderer.message_png(self.state)
                t2 = time.perf_counter()
                self.picture = self._messages[self.state]
        t3 = time.perf_counter()
        self.timing = {"compute": t1 - t0, "draw": t2 - t1, "encode": t3 - t2, "total": t3 - t0,
                       "cpu": time.process_time() - c0}
        return self.state

    def select(self, name: str, option: str):
        """Set a :class:`Choice` and load its preset values; return the new state."""
        presets = getattr(self.spec.control(name), "presets", None) or {}
        changes = _checked_values(self.spec, {name: option})
        changes.update(presets.get(option, {}))
        return self.update(**changes)

    def active(self, name: str) -> bool:
        """Whether control ``name`` applies to the current choices (its ``when``)."""
        when = self.spec.control(name).when
        return when is None or self.values[when[0]] in when[1]

    def default_figure(self) -> Figure:
        """The figure of the default state, drawn whole, in a figure of its own."""
        renderer = _Renderer(self.spec)
        data = self.spec.evaluate()
        if isinstance(data, str):
            raise ParameterError(f"explorer {self.spec.key!r}: the default state is invalid: "
                                 f"{data}")
        renderer.draw(data)
        for artist in renderer.canvas.artists.values():
            artist.set_animated(False)
        return renderer.figure


#: Width of the controls column, CSS.
_CONTROLS_WIDTH = "300px"


def _status_html(explorer: Explorer) -> str:
    """The status line: the validation message (red) or the notes of the state."""
    if not explorer.notes:
        return "<div class='lg-avc-status'>&nbsp;</div>"
    color = "#7a4b00" if explorer.valid else "#b00000"
    lines = "<br>".join(html.escape(n) for n in explorer.notes)
    return (f"<div class='lg-avc-status' style='color:{color}; text-align:left; width:100%; "
            f"white-space:normal; line-height:1.35; overflow-wrap:anywhere'>{lines}</div>")


def _static_html(spec: ExplorerSpec, figure: str) -> str:
    """What the output shows without a kernel: the saved default figure and a line."""
    return (f"<div class='lg-avc-explorer-static'><img src='../figures/{figure}.png' "
            f"alt='{html.escape(spec.title)}: default state' style='max-width:100%'>"
            f"<p><em>{html.escape(spec.title)}, default state. The controls need a running "
            "kernel: open this notebook in JupyterLab (<code>make lab</code>) and run it.</em></p>"
            "</div>")


class ExplorerView:
    """Widgets for one explorer: controls beside the picture, a status line under it.

    Parameters
    ----------
    spec : ExplorerSpec
    figure : str
        Name of the saved default figure (``figures/<figure>.png``), shown without a kernel.
    continuous_update : bool
        Redraw while a slider is dragged (default) or only when it is released.
    **values
        Starting values that differ from the defaults.

    The controls column keeps a fixed width and the picture scales to the width that is
    left (below about 800 px it wraps under the controls); the old picture stays on screen
    until the new one replaces it.
    """

    def __init__(self, spec: ExplorerSpec, figure: str, continuous_update: bool = True, **values):
        self.explorer = Explorer(spec, **values)
        self.figure = figure
        self._syncing = False
        self.controls: dict[str, widgets.Widget] = {}
        for control in spec.controls:
            common = dict(value=self.explorer.values[control.name], description=control.label,
                          style={"description_width": "6.2em"}, layout=widgets.Layout(width="100%"))
            if isinstance(control, Choice):
                w = widgets.Dropdown(options=[(label, v) for v, label in control.options], **common)
            else:
                kind = widgets.FloatLogSlider if control.log else widgets.FloatSlider
                w = kind(min=control.lo, max=control.hi, step=control.step,
                         readout_format=control.fmt, continuous_update=continuous_update,
                         **({"base": 10.0} if control.log else {}), **common)
            w.observe(self._changed, names="value")
            w.add_class(f"lg-avc-control-{control.name}")
            self.controls[control.name] = w
        width, _ = self.explorer.renderer.figure.canvas.get_width_height()
        self.image = widgets.Image(value=self.explorer.picture, format="png",
                                   layout=widgets.Layout(width="100%", height="auto"))
        self.image.add_class("lg-avc-picture")
        self.status = widgets.HTML(value=_status_html(self.explorer),
                                   layout=widgets.Layout(min_height="3.2em", width="100%"))
        self.status.add_class("lg-avc-status-line")
        column = widgets.VBox(list(self.controls.values()), layout=widgets.Layout(
            flex=f"0 0 {_CONTROLS_WIDTH}", width=_CONTROLS_WIDTH, min_width=_CONTROLS_WIDTH))
        picture = widgets.VBox([self.image, self.status],
                               layout=widgets.Layout(flex="1 1 480px", min_width="320px",
                                                     max_width=f"{width}px"))
        self.widget = widgets.HBox([column, picture],
                                   layout=widgets.Layout(flex_flow="row wrap",
                                                         align_items="flex-start", width="100%"))
        self.widget.add_class("lg-avc-explorer")
        self.widget.add_class(f"lg-avc-explorer-{spec.key}")
        self._enable()

    def _enable(self) -> None:
        for name, w in self.controls.items():
            w.disabled = not self.explorer.active(name)

    def _changed(self, change) -> None:
        if self._syncing:
            return
        name = next(n for n, w in self.controls.items() if w is change["owner"])
        if isinstance(self.explorer.spec.control(name), Choice):
            self.explorer.select(name, change["new"])
            self._syncing = True
            try:
                for other, w in self.controls.items():
                    if w.value != self.explorer.values[other]:
                        w.value = self.explorer.values[other]
            finally:
                self._syncing = False
            self._enable()
        else:
            self.explorer.update(**{name: change["new"]})
        # the status first: the picture's arrival is what a reader (and the browser test)
        # waits for, and the line under it must already say what it shows
        self.status.value = _status_html(self.explorer)
        self.image.value = self.explorer.picture

    def set(self, name: str, value) -> None:
        """Move one control as a reader would (the same path as a slider or selector change)."""
        self.controls[name].value = value

    def save_default_figure(self):
        """Save the default state as ``figures/<figure>.png`` (:func:`save_figure`), in the
        workbook's style whatever the caller's ``rcParams``."""
        explorer = self.explorer
        with mpl.rc_context():
            use_style()
            if explorer.values == dict(explorer.spec.defaults) and explorer.valid:
                with explorer.renderer.whole() as fig:       # the live figure, not a second one
                    return save_figure(fig, self.figure, close=False)
            return save_figure(explorer.default_figure(), self.figure)

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        bundle["text/plain"] = (f"{self.explorer.spec.title}: live controls (they need a "
                                "running kernel)")
        bundle["text/html"] = _static_html(self.explorer.spec, self.figure)
        return bundle
