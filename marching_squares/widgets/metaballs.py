"""Experiment of notebook 09: metaballs, contoured live.

:func:`metaball_explorer` runs a :class:`~marching_squares.metaballs.Metaballs`
system and contours its field at every frame.  The controls are the iso
value, the number of balls and the frame number, which an
:class:`ipywidgets.Play` button advances (play / pause).  The computation is
a pure function of the three values: frame ``k`` is always the seeded
initial system advanced by ``k`` steps of ``dt``, stepped on a copy (a cache
only saves re-stepping from the start when the frames go forward).

:func:`animate_metaballs` makes the short inline animation of the notebook:
a Matplotlib :class:`~matplotlib.animation.FuncAnimation` to be shown with
``to_jshtml()``.
"""

from __future__ import annotations

from dataclasses import dataclass

import ipywidgets
import numpy as np
from matplotlib.figure import Figure

from .. import marching_squares, viz
from ..contours import Contours
from ..metaballs import DEFAULT_ISO, Metaballs
from ..tutorial.measures import count_blobs
from ._base import Experiment, float_slider, int_slider

__all__ = [
    "MetaballFrame",
    "MetaballExperiment",
    "metaball_explorer",
    "animate_metaballs",
]

#: Field size of the experiment and of the animation (rows, columns).
DEFAULT_SHAPE = (48, 64)
#: Time step between frames.
DEFAULT_DT = 0.1


def _system(n_balls: int, shape, seed) -> Metaballs:
    """The seeded initial system filling an image of the given shape."""
    height, width = shape
    return Metaballs.random(int(n_balls), width=width - 1.0, height=height - 1.0, seed=seed)


@dataclass(frozen=True)
class MetaballFrame:
    """One frame of the experiment.

    Attributes
    ----------
    frame : int
    time : float
        ``frame * dt``.
    positions : ndarray, shape (N, 2)
        Particle positions (x, y) in pixels.
    field : ndarray, shape (H, W)
        The metaball field.
    contours : Contours
        ``marching_squares(field, iso)``.
    blobs : int
        :func:`count_blobs` of `contours`.
    """

    frame: int
    time: float
    positions: np.ndarray
    field: np.ndarray
    contours: Contours
    blobs: int


class MetaballExperiment(Experiment):
    """Iso slider, number of balls and a played frame counter.

    Controls: ``iso``, ``n_balls`` and ``frame``; the ``play`` widget is
    linked to ``frame``.
    """

    def __init__(
        self, shape=DEFAULT_SHAPE, *, n_balls=8, seed=0, dt=DEFAULT_DT, max_frames=300, interval=100
    ):
        self.shape = (int(shape[0]), int(shape[1]))
        self.seed = seed
        self.dt = float(dt)
        self._cache = {}  # n_balls -> (frame, system)
        controls = {
            "iso": float_slider("iso", DEFAULT_ISO, 0.2, 3.0, 0.05),
            "n_balls": int_slider("balls", n_balls, 1, 16),
            "frame": int_slider("frame", 0, 0, int(max_frames)),
        }
        self.play = ipywidgets.Play(
            value=0,
            min=0,
            max=int(max_frames),
            step=1,
            interval=int(interval),
            description="play",
        )
        # A kernel-side link: works without a front end (and in tests).
        self.link = ipywidgets.link((self.play, "value"), (controls["frame"], "value"))

        self.figure = Figure(figsize=(5.6, 4.5))
        self.ax = self.figure.add_subplot()
        viz.image_axes(self.ax, self.shape)
        self.image = viz.plot_field(self.ax, np.zeros(self.shape), cmap="magma", vmin=0.0, vmax=3.0)
        self.dots = self.ax.scatter(
            [], [], s=12, c="white", edgecolors="black", linewidths=0.5, zorder=5
        )
        self.title = self.ax.set_title("", fontsize=10)
        self.contour_artists = {}
        self.figure.subplots_adjust(left=0.02, right=0.98, bottom=0.02, top=0.93)
        super().__init__(controls, self.figure)

    # -- the pure part -----------------------------------------------------
    def system_at(self, n_balls: int, frame: int) -> Metaballs:
        """The system after `frame` steps, as a fresh copy."""
        n_balls, frame = int(n_balls), int(frame)
        if frame < 0:
            raise ValueError(f"frame must be non-negative, got {frame!r}")
        done, system = self._cache.get(n_balls, (None, None))
        if done is None or done > frame:
            done, system = 0, _system(n_balls, self.shape, self.seed)
        system = system.copy()
        for _ in range(frame - done):
            system.step(self.dt)
        self._cache[n_balls] = (frame, system.copy())
        return system

    def compute(self, iso, n_balls, frame) -> MetaballFrame:
        """The field and contours of frame `frame` with `n_balls` balls."""
        system = self.system_at(n_balls, frame)
        field = system.field(self.shape)
        contours = marching_squares(field, float(iso))
        return MetaballFrame(
            int(frame),
            system.time,
            system.positions.copy(),
            field,
            contours,
            count_blobs(contours),
        )

    # -- drawing -----------------------------------------------------------
    def draw(self, result: MetaballFrame) -> None:
        """Update the field image and the particles; redraw the contours."""
        viz.remove_artists(self.contour_artists)
        self.image.set_data(result.field)
        self.contour_artists = viz.plot_contours(
            self.ax,
            result.contours,
            color=viz.INSIDE_COLOR,
            alpha=0.55,
            linewidth=1.2,
            edgecolor="white",
        )
        self.dots.set_offsets(result.positions)
        self.title.set_text(
            f"t = {result.time:.1f}: {result.blobs} blobs, {len(result.contours)} rings"
        )

    def layout(self):
        """Iso and ball sliders, then play / pause with the frame slider."""
        return ipywidgets.VBox(
            [
                ipywidgets.HBox([self.controls["iso"], self.controls["n_balls"]]),
                ipywidgets.HBox([self.play, self.controls["frame"]]),
                self.output,
            ]
        )


def metaball_explorer(
    shape=DEFAULT_SHAPE, *, n_balls=8, seed=0, dt=DEFAULT_DT, max_frames=300
) -> MetaballExperiment:
    """Return the live metaballs experiment of notebook 09.

    Parameters
    ----------
    shape : (int, int), optional
        Field size (H, W); the box is ``[0, W - 1] x [0, H - 1]``.
    n_balls : int, optional
        Initial number of balls (the slider goes from 1 to 16).
    seed : int, optional
        Seed of :meth:`~marching_squares.metaballs.Metaballs.random`.
    dt : float, optional
        Time step per frame.
    max_frames : int, optional
        Last frame of the frame slider and the play button.

    Returns
    -------
    MetaballExperiment
        Display it (leave it as the last expression of a cell).

    Examples
    --------
    >>> experiment = metaball_explorer()  # doctest: +SKIP
    >>> experiment.play.value = 20  # doctest: +SKIP
    >>> experiment.result.frame  # doctest: +SKIP
    20
    """
    return MetaballExperiment(shape, n_balls=n_balls, seed=seed, dt=dt, max_frames=max_frames)


def animate_metaballs(
    n_frames=40,
    *,
    n_balls=8,
    shape=DEFAULT_SHAPE,
    dt=DEFAULT_DT,
    iso=DEFAULT_ISO,
    seed=0,
    figsize=(3.6, 2.9),
    dpi=60,
):
    """Make a short animation of contoured metaballs.

    Every frame shows the filled contours of the field at `iso` and the
    particles.  Show it in a notebook with
    ``IPython.display.HTML(animation.to_jshtml())``; keep `n_frames`, `shape`
    and `dpi` small, since every frame is embedded as an image.

    Parameters
    ----------
    n_frames : int, optional
        Number of frames, 1 to 200.  Default 40.
    n_balls : int, optional
    shape : (int, int), optional
        Field size (H, W).
    dt : float, optional
        Time between frames.
    iso : float, optional
    seed : int, optional
    figsize : (float, float), optional
    dpi : float, optional

    Returns
    -------
    matplotlib.animation.FuncAnimation
        The contours of every frame are kept on its ``contours`` attribute
        (a list of Contours, one per frame), for checks.

    Raises
    ------
    ValueError
        If `n_frames` is not between 1 and 200.
    """
    from matplotlib.animation import FuncAnimation

    n_frames = int(n_frames)
    if not 1 <= n_frames <= 200:
        raise ValueError(f"n_frames must be between 1 and 200, got {n_frames!r}")
    shape = (int(shape[0]), int(shape[1]))
    system = _system(n_balls, shape, seed)
    frames = list(system.frames(n_frames, dt=dt, shape=shape))
    contours = [marching_squares(field, iso) for _, field in frames]

    figure = Figure(figsize=figsize, dpi=dpi)
    ax = figure.add_axes((0.0, 0.0, 1.0, 0.9))
    viz.image_axes(ax, shape, margin=1.0)
    viz.draw_image_outline(ax, shape, color="0.3", linewidth=1.0)
    dots = ax.scatter([], [], s=6, c="black", zorder=5)
    title = ax.set_title("", fontsize=8)
    state = {"artists": {}}

    def update(index):
        viz.remove_artists(state["artists"])
        state["artists"] = viz.plot_contours(
            ax, contours[index], color=viz.INSIDE_COLOR, linewidth=1.0
        )
        dots.set_offsets(frames[index][0])
        title.set_text(f"t = {index * dt:.1f}: {count_blobs(contours[index])} blobs")
        return [dots, title, *viz.flatten_artists(state["artists"])]

    animation = FuncAnimation(figure, update, frames=n_frames, interval=100, blit=False)
    animation.contours = contours
    return animation
