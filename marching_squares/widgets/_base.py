"""The shape shared by every experiment: controls -> computation -> drawing."""

from __future__ import annotations

import numpy as np

from .. import viz
from .._optional import import_optional
from ..samples import WORKED_EXAMPLE_ISO, worked_example

ipywidgets = import_optional(
    "ipywidgets", extra="notebooks", purpose="marching_squares.widgets (the experiments)"
)

__all__ = [
    "CirclePanel",
    "Experiment",
    "float_slider",
    "int_slider",
    "iso_slider",
    "worked_example_or",
]


class Experiment:
    """An interactive experiment: controls, a pure computation, a drawing.

    Subclasses set up their controls and figure in ``__init__`` (calling
    ``super().__init__(controls, figure)``) and implement:

    ``compute(**values)``
        A pure function of the control values, returning a result object.
        It must not touch widgets or figures, so tests can call it directly.
    ``draw(result)``
        Update the figure's artists in place from a result (``set_data``,
        ``set_text``, ...); it should not create a new figure.

    Whenever a control changes, :meth:`update` runs ``compute`` and then
    ``draw``, and re-renders the figure into the experiment's output area.
    This works with Matplotlib's default inline backend, where a figure
    cannot refresh itself once shown.

    Parameters
    ----------
    controls : dict of str -> ipywidgets.ValueWidget
        The controls, keyed by the name ``compute`` expects.
    figure : matplotlib.figure.Figure
        The figure that ``draw`` updates.

    Attributes
    ----------
    result
        The latest result of ``compute``.
    output : ipywidgets.Output
        Where the figure (and any text) is shown.
    """

    def __init__(self, controls, figure):
        self.controls = dict(controls)
        self.figure = figure
        self.output = ipywidgets.Output()
        self.result = None
        self.updates = 0
        for control in self.controls.values():
            control.observe(self.update, names="value")
        # The figure is shown through the output area only: keep the inline
        # backend from also showing it when the cell ends.
        try:
            import matplotlib.pyplot as plt

            plt.close(figure)
        except Exception:  # pragma: no cover - pyplot not usable
            pass
        self.update()

    # -- the three parts -------------------------------------------------
    def values(self) -> dict:
        """The current control values, by name."""
        return {name: control.value for name, control in self.controls.items()}

    def compute(self, **values):  # pragma: no cover - abstract
        raise NotImplementedError

    def draw(self, result) -> None:  # pragma: no cover - abstract
        raise NotImplementedError

    # -- plumbing --------------------------------------------------------
    def update(self, change=None) -> None:
        """Recompute from the controls and redraw (the controls' callback)."""
        self.result = self.compute(**self.values())
        self.draw(self.result)
        self.updates += 1
        from IPython import get_ipython
        from IPython.display import display

        if get_ipython() is None:  # a script or a test: nothing to show
            return
        with self.output:
            self.output.clear_output(wait=True)
            display(self.figure)

    def layout(self):
        """The widget to display: the controls above the output area."""
        return ipywidgets.VBox([ipywidgets.HBox(list(self.controls.values())), self.output])

    def _ipython_display_(self):
        from IPython.display import display

        display(self.layout())


def _released_slider(slider_class, description, value, low, high, step, options):
    """A `slider_class` that reports its value only when the handle is released."""
    return slider_class(
        value=value,
        min=low,
        max=high,
        step=step,
        description=description,
        continuous_update=False,
        **options,
    )


def float_slider(description, value, low, high, step, *, readout_format=".2f", **kwargs):
    """A FloatSlider over ``[low, high]`` that reports its value when released.

    Parameters
    ----------
    description : str
        The label in front of the slider.
    value, low, high, step : float
        Start, range and step.
    readout_format : str, optional
        Format of the number shown next to the slider.
    **kwargs
        Passed to :class:`ipywidgets.FloatSlider` (for example ``tooltip``).

    Returns
    -------
    ipywidgets.FloatSlider

    Examples
    --------
    >>> float_slider("blur", 1.5, 0.0, 4.0, 0.5).value
    1.5
    """
    kwargs["readout_format"] = readout_format
    return _released_slider(
        ipywidgets.FloatSlider, description, float(value), low, high, step, kwargs
    )


def int_slider(description, value, low, high, step=1, **kwargs):
    """An IntSlider over ``[low, high]`` that reports its value when released.

    Parameters are those of :func:`float_slider`, in integers.

    Examples
    --------
    >>> int_slider("pixels", 16, 8, 48, step=2).value
    16
    """
    return _released_slider(ipywidgets.IntSlider, description, int(value), low, high, step, kwargs)


def iso_slider(image, start, *, description="iso"):
    """An iso FloatSlider over the finite range of `image`, starting at `start`.

    The step is a power of ten, about a hundredth of the range; `start` is
    clipped into the range, and a constant image gets the range [v, v + 1].

    Parameters
    ----------
    image : ndarray
    start : float
    description : str, optional

    Returns
    -------
    ipywidgets.FloatSlider
    """
    finite = image[np.isfinite(image)]
    low, high = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    if high <= low:
        high = low + 1.0
    step = float(10.0 ** np.floor(np.log10((high - low) / 100.0)))
    return float_slider(description, np.clip(start, low, high), low, high, step)


def worked_example_or(image, iso):
    """The image and iso an experiment starts from: the given pair or the worked example.

    Parameters
    ----------
    image : array_like, shape (H, W), or None
        None for :func:`marching_squares.samples.worked_example`.
    iso : float or None
        Required with `image`; with no image, None means
        :data:`~marching_squares.samples.WORKED_EXAMPLE_ISO`.

    Returns
    -------
    image : ndarray of float64
    iso : float

    Raises
    ------
    ValueError
        If `image` is given without `iso`.

    Examples
    --------
    >>> image, iso = worked_example_or(None, None)
    >>> image.shape, iso
    ((6, 7), 1.5)
    """
    if image is None:
        image = worked_example()
        iso = WORKED_EXAMPLE_ISO if iso is None else iso
    if iso is None:
        raise ValueError("give iso together with image")
    return np.asarray(image, dtype=np.float64), float(iso)


class CirclePanel:
    """A sampled image with the true circle, the contour polygon and its vertices over it.

    The left panel of the experiments of notebooks 05 and 11; :meth:`show`
    updates its artists in place.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    cmap, vmin, vmax
        Colour map and range of the image.
    polygon_color : color
        Colour of the polygon and (unless `vertex_color` is given) its vertices.
    polygon_width : float
    vertex_color : color, optional
    """

    def __init__(self, ax, *, cmap, vmin, vmax, polygon_color, polygon_width, vertex_color=None):
        self.ax = ax
        self.image = viz.plot_field(ax, np.zeros((2, 2)), cmap=cmap, vmin=vmin, vmax=vmax)
        (self.circle,) = ax.plot(
            [],
            [],
            color=viz.HIGHLIGHT_COLOR,
            linewidth=1.5,
            linestyle="--",
            label="true circle",
            zorder=3,
        )
        (self.polygon,) = ax.plot(
            [], [], color=polygon_color, linewidth=polygon_width, label="polygon", zorder=3.5
        )
        self.vertices = ax.scatter(
            [], [], marker="s", color=vertex_color or polygon_color, zorder=4
        )
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2, frameon=False, fontsize=9)

    def show(self, image, centre, radius, vertices, *, vertex_size, samples=200):
        """Show `image`, the circle (`centre`, `radius`) and the polygon through `vertices`."""
        size = image.shape[0]
        self.image.set_data(image)
        self.image.set_extent((-0.5, size - 0.5, size - 0.5, -0.5))
        viz.image_axes(self.ax, image.shape)
        angle = np.linspace(0.0, 2.0 * np.pi, samples)
        self.circle.set_data(centre[0] + radius * np.cos(angle), centre[1] + radius * np.sin(angle))
        vertices = np.asarray(vertices, dtype=float).reshape(-1, 2)
        ring = np.vstack([vertices, vertices[:1]])
        self.polygon.set_data(ring[:, 0], ring[:, 1])
        self.vertices.set_offsets(vertices)
        self.vertices.set_sizes([vertex_size])
