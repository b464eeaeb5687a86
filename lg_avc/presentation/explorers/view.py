"""The ipywidgets view of an explorer: controls beside the picture, a status line under it.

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

import html

import ipywidgets as widgets
import matplotlib as mpl

from lg_avc.core.validation import anything, checked, flag, instance, text
from lg_avc.presentation.explorers.mechanism import Choice, Explorer, ExplorerSpec, Invalid
from lg_avc.presentation.figures import FIGURE_NAME_RULE, save_figure
from lg_avc.presentation.style import STYLE

__all__ = ["CONTROLS_WIDTH", "ExplorerView", "status_html", "static_html"]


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
