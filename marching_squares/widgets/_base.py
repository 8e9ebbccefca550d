"""The shape shared by every experiment: controls -> computation -> drawing."""

from __future__ import annotations

import numpy as np

from .._optional import import_optional
from ..samples import WORKED_EXAMPLE_ISO, worked_example

ipywidgets = import_optional(
    "ipywidgets", extra="notebooks", purpose="marching_squares.widgets (the experiments)"
)

__all__ = ["Experiment", "iso_slider", "worked_example_or"]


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
    return ipywidgets.FloatSlider(
        value=float(np.clip(start, low, high)),
        min=low,
        max=high,
        step=float(10.0 ** np.floor(np.log10((high - low) / 100.0))),
        description=description,
        readout_format=".2f",
        continuous_update=False,
    )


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
