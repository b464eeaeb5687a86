"""The one explorer mechanism: controls, states, drawing in place and rendering.

An explorer is an :class:`ExplorerSpec`: its controls (:class:`Slider`,
:class:`Choice`), a ``panels`` function that lays out fixed axes once, a
``compute`` function from control values to figure data (or an
:class:`Invalid` state carrying the validation message) and a ``draw``
function that puts the data on the axes through a :class:`Canvas`.

The canvas is immediate in its interface and retained underneath: the first
call of ``canvas.line("z2", "time", t, z2)`` creates a line, later calls move
its data (``set_data``), an artist that one update does not draw is hidden, and
nothing is laid out again. :class:`Renderer` draws the static part of the
figure (axes, ticks, labels, legends) once, keeps it as a background, and on
each update restores it and draws only the moving artists on top (blitting)
before encoding the picture as PNG. :class:`Explorer` holds the control values
and the last state, so that the widgets of :mod:`.view` and the tests drive the
same object.

The ipywidgets view of an explorer: controls beside the picture, a status line under it.

:class:`ExplorerView` builds one slider or drop-down per control of an
:class:`~.mechanism.ExplorerSpec`, sends every change to its
:class:`~.mechanism.Explorer` and shows the new picture in an ``Image``
widget: the old picture stays on screen until the new one replaces it (no
blank frame), an invalid state replaces the figure by a picture of the
message, and the status line repeats the message or the state's notes.

The controls column keeps a fixed width (readouts are never squeezed) and the
picture scales to the width that is left; below about 800 px the picture
wraps under the controls. Without a running kernel (a saved notebook, the HTML
report) the output shows the saved default figure and says that the controls
need a kernel.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import html
import io
import ipywidgets as widgets
import math
import matplotlib as mpl
import numpy as np
import textwrap
import time
from PIL import Image
from collections.abc import Callable, Mapping
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from threadpoolctl import ThreadpoolController

from lg_avc.core.validation import FINITE, POSITIVE, ParameterError, ParameterSet, Rule, UnknownNameError, anything, checked, flag, function, instance, mapping, optional, pair, param, reject, sequence, text
from lg_avc.presentation.style import FIGURE_NAME_RULE, STYLE, save_figure

__all__ = ["Slider", "Choice", "Invalid", "ExplorerSpec", "Canvas", "Renderer", "Explorer", "check_values", "evaluate", "finite_or_nan", "one_blas_thread", "CONTROLS_WIDTH", "ExplorerView", "status_html", "static_html"]


def _when(value) -> tuple[str, tuple[str, ...]]:
    if isinstance(value, (str, bytes)):
        raise TypeError
    name, options = value
    return _NAME.test(name), _OPTIONS.test(options)


_NAME = text()
_OPTIONS = sequence(text())

#: When a control applies: ``(choice name, options)``.
_WHEN = optional(Rule("a pair (choice name, options) of a string and a non-empty sequence of "
                      "strings", _when))


@dataclasses.dataclass(frozen=True)
class Slider(ParameterSet):
    """A numeric control.

    Attributes
    ----------
    name : str
        Key of the value in the mapping given to ``compute``.
    label : str
        Short label shown beside the slider (with the unit).
    lo, hi, step : float
        Range and step; for ``log=True`` the range and step of ``log10`` of the value.
    log : bool
        Logarithmic slider (values ``10**lo`` .. ``10**hi``).
    fmt : str
        Format of the readout.
    when : tuple of (str, tuple of str), optional
        ``(choice name, options)``: the slider applies only while that choice
        has one of these options (it is disabled otherwise).
    """

    name: str = param(text())
    label: str = param(text())
    lo: float = param(FINITE)
    hi: float = param(FINITE)
    step: float = param(POSITIVE)
    log: bool = param(flag(), False)
    fmt: str = param(text(), ".4g")
    when: tuple[str, tuple[str, ...]] | None = param(_WHEN, None)

    def _check(self) -> None:
        if not self.hi > self.lo:
            self._fail("hi", f"a finite real number > lo = {self.lo:g}")

    @checked(value=FINITE)
    def contains(self, value: float) -> bool:
        """Whether ``value`` lies on the slider's range."""
        lo, hi = (10.0 ** self.lo, 10.0 ** self.hi) if self.log else (self.lo, self.hi)
        return lo - 1e-12 * abs(lo) <= value <= hi + 1e-12 * abs(hi)


def _option(value) -> tuple[str, str]:
    if isinstance(value, (str, bytes)):
        raise TypeError
    option, label = value
    return _NAME.test(option), _NAME.test(label)


#: The options of a :class:`Choice`, ``(value, label)`` pairs.
_CHOICE_OPTIONS = sequence(Rule("a pair (value, label) of strings", _option), unique=True)


@dataclasses.dataclass(frozen=True)
class Choice(ParameterSet):
    """A selector among named options.

    Attributes
    ----------
    name, label : str
    options : tuple of (str, str)
        ``(value, label)`` pairs.
    presets : mapping, optional
        Option value -> values of other controls that selecting it loads (the
        case selector loads a row of Table 4.1).
    when : tuple of (str, tuple of str), optional
        As for :class:`Slider`.
    """

    name: str = param(text())
    label: str = param(text())
    options: tuple[tuple[str, str], ...] = param(_CHOICE_OPTIONS)
    presets: Mapping[str, Mapping[str, float]] | None = param(
        optional(mapping(text(), mapping(text()))), None)
    when: tuple[str, tuple[str, ...]] | None = param(_WHEN, None)

    @property
    def values(self) -> tuple[str, ...]:
        return tuple(v for v, _ in self.options)


@dataclasses.dataclass(frozen=True)
class Invalid:
    """A state with no figure: the controls do not make a valid model.

    Attributes
    ----------
    message : str
        The validation message (it names the parameter and its valid range).
    """

    message: str


@dataclasses.dataclass(frozen=True)
class ExplorerSpec(ParameterSet):
    """One explorer: controls, fixed panels, data and drawing.

    Attributes
    ----------
    key : str
        Short name (``"avc"``).
    title : str
    controls : tuple of Slider or Choice
    defaults : mapping
        Starting value of every control.
    panels : callable
        ``panels(figure) -> {name: Axes}``; labels, limits, titles and any
        static line are set here, once.
    compute : callable
        ``compute(values) -> data`` or :class:`Invalid`. A
        :class:`~lg_avc.core.validation.ParameterError` it raises becomes an
        :class:`Invalid` state too. ``data.notes`` (a tuple of str), if
        present, is shown under the figure (for example why a response is zero).
    draw : callable
        ``draw(canvas, data)``.
    figsize : (float, float)
        Inches at 100 dpi.
    """

    key: str = param(text())
    title: str = param(text())
    controls: tuple[Slider | Choice, ...] = param(sequence(instance((Slider, Choice))))
    defaults: Mapping[str, object] = param(mapping(text()))
    panels: Callable[[Figure], Mapping[str, object]] = param(function())
    compute: Callable[[Mapping[str, object]], object] = param(function())
    draw: Callable[["Canvas", object], None] = param(function())
    figsize: tuple[float, float] = param(pair(POSITIVE, increasing=False), (8.0, 5.0))

    def _check(self) -> None:
        names = [c.name for c in self.controls]
        if len(set(names)) != len(names) or set(names) != set(self.defaults):
            raise ParameterError(f"ExplorerSpec {self.key!r}: every control needs exactly one "
                                 f"default; controls {names}, defaults {sorted(self.defaults)}")

    @checked(name=text())
    def control(self, name: str) -> Slider | Choice:
        """The control called ``name``.

        Raises
        ------
        UnknownNameError
            For a name that is not a control of this explorer.
        """
        for c in self.controls:
            if c.name == name:
                return c
        names = tuple(c.name for c in self.controls)
        raise UnknownNameError(f"explorer {self.key!r} has no control {name!r}: "
                               f"ExplorerSpec.control.name must be one of {names}; got {name!r}")

    def evaluate(self, **changes):
        """``compute`` at the defaults with ``changes``: data or :class:`Invalid` (never raises
        for a value of a known control)."""
        return evaluate(self, check_values(self, dict(self.defaults, **changes)))


_SPEC = instance(ExplorerSpec)
_VALUES = mapping(text())


@checked(spec=_SPEC, values=_VALUES)
def check_values(spec: ExplorerSpec, values: Mapping[str, object]) -> dict:
    """Values of ``spec``'s controls; an unknown name or option raises ParameterError."""
    out = {}
    for name, value in values.items():
        control = spec.control(name)
        if isinstance(control, Choice) and value not in control.values:
            raise ParameterError(f"{spec.key}.{name} must be one of {control.values}; got {value!r}")
        out[name] = value
    return out


@functools.cache
def _blas() -> ThreadpoolController:
    return ThreadpoolController()


def one_blas_thread():
    """A context in which BLAS and LAPACK run on one thread: the explorers' matrices are
    tiny, and waking a pool of threads for each product costs more than the product."""
    return _blas().limit(limits=1, user_api="blas")


@checked(spec=_SPEC, values=_VALUES)
def evaluate(spec: ExplorerSpec, values: Mapping[str, object]):
    """``spec.compute(values)``, or an :class:`Invalid` state with the message of the
    :class:`~lg_avc.core.validation.ParameterError` (or singular matrix) it raised."""
    try:
        return spec.compute(values)
    except (ParameterError, np.linalg.LinAlgError, ZeroDivisionError) as exc:
        return Invalid(str(exc))


_TEXT = text(nonempty=False)
#: Axis limits ``(lo, hi)`` (either order: an axis may be inverted).
_LIMITS = pair(FINITE, increasing=False)


@checked(figure=instance(Figure, "a matplotlib Figure"),
         panels=mapping(_NAME, anything("a matplotlib Axes")))
class Canvas:
    """Draw on fixed panels, creating each named artist once and updating it after.

    Every artist made here is animated (drawn over the cached background);
    :meth:`begin` and :meth:`end` bracket one update, and an artist not drawn
    in between is hidden.
    """

    def __init__(self, figure: Figure, panels: Mapping[str, object]):
        self.figure = figure
        self.panels = dict(panels)
        self.artists: dict[str, object] = {}
        self.legends: set[str] = set()
        self.static_changed = True
        self._touched: set[str] = set()

    def _panel(self, panel: str):
        try:
            return self.panels[panel]
        except KeyError:
            raise ParameterError(f"no panel {panel!r}; panels: {', '.join(self.panels)}") from None

    def begin(self) -> None:
        self._touched = set()

    def end(self) -> None:
        for key, artist in self.artists.items():
            if key not in self._touched:
                artist.set_visible(False)

    def _claim(self, key: str, kind: type):
        artist = self.artists.get(key)
        if artist is not None and not isinstance(artist, kind):
            raise ParameterError(f"artist {key!r} is a {type(artist).__name__}, not a {kind.__name__}")
        self._touched.add(key)
        return artist

    @checked(key=_NAME, panel=_NAME, x=anything("x data (array_like)"),
             y=anything("y data (array_like)"))
    def line(self, key: str, panel: str, x, y, **style):
        """A line (or markers, with ``linestyle="none"``) of data ``x``, ``y``."""
        artist = self._claim(key, mpl.lines.Line2D)
        if artist is None:
            (artist,) = self._panel(panel).plot(x, y, animated=True, **style)
            self.artists[key] = artist
        else:
            artist.set_data(x, y)
            artist.set_visible(True)
        return artist

    @checked(key=_NAME, panel=_NAME, x=FINITE, y=FINITE, text=_TEXT)
    def text(self, key: str, panel: str, x: float, y: float, text: str, **style):
        """Text at axes coordinates ``(x, y)`` of ``panel``."""
        artist = self._claim(key, mpl.text.Text)
        if artist is None:
            ax = self._panel(panel)
            style.setdefault("transform", ax.transAxes)
            artist = ax.text(x, y, text, animated=True, **style)
            self.artists[key] = artist
        else:
            artist.set_text(text)
            artist.set_visible(True)
        return artist

    @checked(panel=_NAME, keys=_OPTIONS)
    def legend(self, panel: str, keys, **style) -> None:
        """A legend of the named artists (static: made once, at the first update)."""
        if panel in self.legends:
            return
        handles = [self.artists[k] for k in keys]
        legend = self._panel(panel).legend(handles, [h.get_label() for h in handles], **style)
        for part in legend.findobj():      # the legend's copies of the handles are static
            part.set_animated(False)
            part.set_visible(True)
        self.legends.add(panel)
        self.static_changed = True

    @checked(panel=_NAME, xlim=optional(_LIMITS), ylim=optional(_LIMITS))
    def limits(self, panel: str, xlim=None, ylim=None) -> None:
        """Change a panel's limits (static: the background is drawn again)."""
        ax = self._panel(panel)
        for lim, get, set_ in ((xlim, ax.get_xlim, ax.set_xlim), (ylim, ax.get_ylim, ax.set_ylim)):
            if lim is not None and tuple(get()) != tuple(lim):
                set_(lim)
                self.static_changed = True


def _png(rgba: np.ndarray) -> bytes:
    """PNG of an RGBA buffer, fastest compression (the picture is sent, not stored)."""
    out = io.BytesIO()
    h, w = rgba.shape[:2]
    Image.frombuffer("RGBA", (w, h), rgba, "raw", "RGBA", 0, 1).save(out, format="PNG",
                                                                    compress_level=1)
    return out.getvalue()


def _data(value):
    if isinstance(value, (type, Invalid)) or not dataclasses.is_dataclass(value):
        raise TypeError
    return value


#: The data of a spec's ``compute``: a dataclass instance, not an :class:`Invalid` state.
_DATA = Rule("the data of the spec's compute (a dataclass instance, not Invalid)", _data)


@checked(spec=_SPEC)
class Renderer:
    """A fixed figure for one explorer, redrawn by blitting; PNG out."""

    def __init__(self, spec: ExplorerSpec):
        self.spec = spec
        with mpl.rc_context(STYLE):
            self.figure = Figure(figsize=spec.figsize, dpi=100, layout="constrained")
            FigureCanvasAgg(self.figure)
            self.canvas = Canvas(self.figure, spec.panels(self.figure))
        self._background = None

    @property
    def size(self) -> tuple[int, int]:
        """Picture width and height, pixels."""
        w, h = self.figure.canvas.get_width_height()
        return w, h

    @checked(data=_DATA)
    def draw(self, data) -> None:
        """Update the artists for ``data`` and paint them (no encoding)."""
        agg = self.figure.canvas
        with mpl.rc_context(STYLE):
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
        """The figure with every artist static (drawn by a plain ``savefig``), inside the block."""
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

    def png(self) -> bytes:
        return _png(self.pixels())

    def panel_boxes(self) -> dict[str, tuple[float, float, float, float]]:
        """Each panel's box as fractions of the picture ``(left, top, right, bottom)``."""
        out = {}
        for name, ax in self.canvas.panels.items():
            (x0, y0), (x1, y1) = ax.get_position().get_points()
            out[name] = (x0, 1.0 - y1, x1, 1.0 - y0)
        return out

    @checked(message=text())
    def message_png(self, message: str) -> bytes:
        """A picture of the figure's size showing only ``message``."""
        with mpl.rc_context(STYLE):
            fig = Figure(figsize=self.spec.figsize, dpi=100)
            agg = FigureCanvasAgg(fig)
            wrapped = "\n".join(textwrap.wrap(message, 70))
            fig.text(0.5, 0.5, wrapped, ha="center", va="center", color="#b00000", fontsize=12,
                     wrap=False)
            agg.draw()
            return _png(np.asarray(agg.buffer_rgba()))


@checked(spec=_SPEC)
class Explorer:
    """The state of one explorer: control values, the last data or message, the picture.

    Parameters
    ----------
    spec : ExplorerSpec
    **values
        Starting values that differ from ``spec.defaults``.
    """

    def __init__(self, spec: ExplorerSpec, **values):
        self.spec = spec
        self.values = check_values(spec, dict(spec.defaults, **values))
        self.renderer = Renderer(spec)
        self.state = None
        self.picture = b""
        self.timing: dict[str, float] = {}
        self._messages: dict[str, bytes] = {}
        self.update()

    @property
    def notes(self) -> tuple[str, ...]:
        """What the status line under the figure says."""
        if isinstance(self.state, Invalid):
            return (self.state.message,)
        return tuple(getattr(self.state, "notes", ()))

    def update(self, **changes):
        """Set control values, recompute and redraw; return the data or :class:`Invalid`.

        ``timing`` then holds the seconds spent computing, drawing and encoding, their
        ``total`` and the processor time of the update (``cpu``, which other processes on
        the machine do not inflate).
        """
        self.values.update(check_values(self.spec, changes))
        c0 = time.process_time()
        t0 = time.perf_counter()
        with one_blas_thread():
            self.state = evaluate(self.spec, self.values)
            t1 = time.perf_counter()
            if isinstance(self.state, Invalid):
                message = self.state.message
                if message not in self._messages:
                    self._messages[message] = self.renderer.message_png(message)
                t2 = time.perf_counter()
                self.picture = self._messages[message]
            else:
                self.renderer.draw(self.state)
                t2 = time.perf_counter()
                self.picture = self.renderer.png()
        t3 = time.perf_counter()
        self.timing = {"compute": t1 - t0, "draw": t2 - t1, "encode": t3 - t2, "total": t3 - t0,
                       "cpu": time.process_time() - c0}
        return self.state

    @checked(name=text(), option=text())
    def select(self, name: str, option: str):
        """Set a :class:`Choice` and load its preset values; return the new state."""
        control = self.spec.control(name)
        if not isinstance(control, Choice):
            choices = tuple(c.name for c in self.spec.controls if isinstance(c, Choice))
            reject("Explorer.select", "name", f"a choice of explorer {self.spec.key!r} "
                   f"{choices}", name)
        changes = {name: option}
        check_values(self.spec, changes)
        if control.presets and option in control.presets:
            changes.update(control.presets[option])
        return self.update(**changes)

    def default_figure(self) -> Figure:
        """The figure of the default state, drawn whole (every artist static), for
        :func:`~lg_avc.presentation.save_figure`; a figure of its own, so the live one is
        left as it is."""
        renderer = Renderer(self.spec)
        data = self.spec.evaluate()
        if isinstance(data, Invalid):
            raise ParameterError(f"explorer {self.spec.key!r}: the default state is invalid: "
                                 f"{data.message}")
        renderer.draw(data)
        for artist in renderer.canvas.artists.values():
            artist.set_animated(False)
        return renderer.figure

    @checked(name=text())
    def active(self, name: str) -> bool:
        """Whether control ``name`` applies to the current choices (see ``Slider.when``)."""
        when = self.spec.control(name).when
        return when is None or self.values[when[0]] in when[1]


def _reals(value) -> np.ndarray:
    if isinstance(value, (str, bytes, Mapping)) or value is None or np.iscomplexobj(value):
        raise TypeError
    return np.asarray(value, dtype=float)


@checked(x=Rule("a real number or an array of them (inf and NaN allowed)", _reals))
def finite_or_nan(x) -> np.ndarray:
    """``x`` as float with non-finite entries replaced by NaN (not drawn)."""
    a = x
    return np.where(np.isfinite(a), a, math.nan)


#: Width of the controls column, CSS.
CONTROLS_WIDTH = "300px"


@checked(explorer=instance(Explorer))
def status_html(explorer: Explorer) -> str:
    """The status line: the validation message (red) or the notes of the state."""
    if not explorer.notes:
        return "<div class='lg-avc-status'>&nbsp;</div>"
    color = "#b00000" if isinstance(explorer.state, Invalid) else "#7a4b00"
    lines = "<br>".join(html.escape(n) for n in explorer.notes)
    return (f"<div class='lg-avc-status' style='color:{color}; text-align:left; width:100%; "
            f"white-space:normal; line-height:1.35; overflow-wrap:anywhere'>{lines}</div>")


@checked(spec=instance(ExplorerSpec), figure=FIGURE_NAME_RULE)
def static_html(spec: ExplorerSpec, figure: str) -> str:
    """What the output shows without a kernel: the saved default figure and a line."""
    return (f"<div class='lg-avc-explorer-static'><img src='../figures/{figure}.png' "
            f"alt='{html.escape(spec.title)}: default state' style='max-width:100%'>"
            f"<p><em>{html.escape(spec.title)}, default state. The controls need a running "
            "kernel: open this notebook in JupyterLab (<code>make lab</code>) and run it.</em></p>"
            "</div>")


@checked(spec=instance(ExplorerSpec), figure=FIGURE_NAME_RULE, continuous_update=flag())
class ExplorerView:
    """Widgets for one explorer.

    Parameters
    ----------
    spec : ExplorerSpec
    figure : str
        Name of the saved default figure (``figures/<figure>.png``), shown without a kernel.
    continuous_update : bool
        Redraw while a slider is dragged (default) or only when it is released.
    **values
        Starting values that differ from the defaults.
    """

    def __init__(self, spec: ExplorerSpec, figure: str, continuous_update: bool = True, **values):
        self.explorer = Explorer(spec, **values)
        self.figure = figure
        self._syncing = False
        style = {"description_width": "6.2em"}
        self.controls: dict[str, widgets.Widget] = {}
        for control in spec.controls:
            value = self.explorer.values[control.name]
            common = dict(description=control.label, style=style,
                          layout=widgets.Layout(width="100%"))
            if isinstance(control, Choice):
                w = widgets.Dropdown(options=[(label, v) for v, label in control.options],
                                     value=value, **common)
            else:
                kind = widgets.FloatLogSlider if control.log else widgets.FloatSlider
                extra = {"base": 10.0} if control.log else {}
                w = kind(value=value, min=control.lo, max=control.hi, step=control.step,
                         readout_format=control.fmt, continuous_update=continuous_update,
                         **extra, **common)
            w.observe(self._changed, names="value")
            w.add_class(f"lg-avc-control-{control.name}")
            self.controls[control.name] = w
        width, _ = self.explorer.renderer.size
        self.image = widgets.Image(value=self.explorer.picture, format="png",
                                   layout=widgets.Layout(width="100%", height="auto"))
        self.image.add_class("lg-avc-picture")
        self.status = widgets.HTML(value=status_html(self.explorer),
                                   layout=widgets.Layout(min_height="3.2em", width="100%"))
        self.status.add_class("lg-avc-status-line")
        column = widgets.VBox(list(self.controls.values()),
                              layout=widgets.Layout(flex=f"0 0 {CONTROLS_WIDTH}",
                                                    width=CONTROLS_WIDTH, min_width=CONTROLS_WIDTH))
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
        self.status.value = status_html(self.explorer)
        self.image.value = self.explorer.picture

    @checked(name=text(), value=anything("a value of that control"))
    def set(self, name: str, value) -> None:
        """Move one control as a reader would (the same path as a slider or selector change)."""
        self.controls[name].value = value

    def save_default_figure(self):
        """Save the default state as ``figures/<figure>.png`` (see :func:`save_figure`), in the
        workbook's style whatever the caller's ``rcParams``."""
        explorer = self.explorer
        with mpl.rc_context(STYLE):
            if explorer.values == dict(explorer.spec.defaults) and not isinstance(explorer.state,
                                                                                  Invalid):
                with explorer.renderer.whole() as fig:       # the live figure, not a second one
                    return save_figure(fig, self.figure, close=False)
            return save_figure(explorer.default_figure(), self.figure)

    def _repr_mimebundle_(self, **kwargs):
        bundle = self.widget._repr_mimebundle_(**kwargs)
        bundle["text/plain"] = (f"{self.explorer.spec.title}: live controls (they need a "
                                "running kernel)")
        bundle["text/html"] = static_html(self.explorer.spec, self.figure)
        return bundle
