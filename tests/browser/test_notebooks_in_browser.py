"""Open the tutorial notebooks in JupyterLab, in headless Chromium, as a reader would.

``nbval`` proves that the notebooks execute; these tests prove that a reader
*sees* working widgets: every notebook is opened in a real JupyterLab page,
run with "Run All Cells", and then checked for widget errors, tracebacks and
at least one rendered widget.  Finally one control (slider, dropdown,
checkbox, toggle, ...) is changed and what the notebook draws or prints must
change with it.

The checker :func:`check_notebook_in_browser` is tested on small notebooks
that the tests generate in the server's temporary root: good ones that must
pass, and deliberately broken ones that it must catch.
"""

from __future__ import annotations

import json
import re
import time
from dataclasses import dataclass, field
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

REPO_ROOT = Path(__file__).resolve().parents[2]
TUTORIAL_NOTEBOOKS = sorted((REPO_ROOT / "notebooks").glob("[0-9][0-9]-*.ipynb"))

NOTEBOOK_TIMEOUT = 120.0  # seconds for one notebook, from opening to the last check
INTERACTION_TIMEOUT = 20.0  # seconds to wait for the output to react to a control
MAX_INTERACTION_ATTEMPTS = 4
POLL = 0.25

# --------------------------------------------------------------------------
# JavaScript run in the page.  Every function gets the notebook's path and
# finds its panel among JupyterLab's main-area widgets (the app object is
# exposed by ``--LabApp.expose_app_in_browser``).
# --------------------------------------------------------------------------
_FIND_PANEL = """
    const app = window.jupyterapp;
    let panel = null;
    if (app && app.shell) {
        for (const widget of app.shell.widgets('main')) {
            if (widget.context && widget.context.path === path && widget.content) {
                panel = widget;
            }
        }
    }
"""


def _js(body: str) -> str:
    return "(path) => {" + _FIND_PANEL + body + "}"


JS_KERNEL_STATE = _js("""
    const dialog = document.querySelector('.jp-Dialog');
    const dialogText = dialog ? dialog.innerText.slice(0, 300) : null;
    if (!app) return {stage: 'no-app', dialog: dialogText};
    if (!panel) return {stage: 'no-panel', dialog: dialogText};
    const context = panel.sessionContext;
    const kernel = context.session ? context.session.kernel : null;
    // The kernel status circle in the notebook's own toolbar.
    const indicator = panel.toolbar.node.querySelector('.jp-Notebook-ExecutionIndicator');
    return {
        stage: 'panel',
        dialog: dialogText,
        documentReady: panel.context.isReady,
        sessionReady: context.isReady,
        kernelId: kernel ? kernel.id : null,
        connection: kernel ? kernel.connectionStatus : null,
        status: kernel ? kernel.status : null,
        toolbarStatus: indicator ? indicator.getAttribute('data-status') : null,
    };
""")

JS_RUN_ALL = _js("""
    if (!panel) return 'no panel';
    app.shell.activateById(panel.id);
    // Stale outputs (e.g. saved widget views) would show errors of their own:
    // clear them, which also resets every execution count to null.
    return app.commands.execute('notebook:clear-all-cell-outputs').then(() => {
        app.commands.execute('notebook:run-all-cells');
        return 'started';
    });
""")

JS_EXECUTION_STATE = _js("""
    if (!panel) return null;
    const kernel = panel.sessionContext.session ? panel.sessionContext.session.kernel : null;
    let code = 0, running = 0, queued = 0, unexecuted = 0;
    const errors = [];
    panel.content.widgets.forEach((cell, index) => {
        if (cell.model.type !== 'code') return;
        code += 1;
        const prompt = cell.node.querySelector('.jp-InputPrompt');
        if (prompt && prompt.textContent.includes('*')) queued += 1;
        if (cell.model.executionState === 'running') running += 1;
        const source = cell.model.sharedModel.getSource();
        if (source.trim() && cell.model.executionCount === null) unexecuted += 1;
        for (let i = 0; i < cell.model.outputs.length; i++) {
            const output = cell.model.outputs.get(i).toJSON();
            if (output.output_type === 'error') {
                errors.push(`cell ${index}: ${output.ename}: ${output.evalue}`);
            }
        }
    });
    return {status: kernel ? kernel.status : null, code, running, queued, unexecuted, errors};
""")

JS_OUTPUT_STATE = _js("""
    const scope = panel ? panel.node : document.body;
    const areas = Array.from(scope.querySelectorAll('.jp-OutputArea'));
    const widgetErrors = [], loading = [], tracebacks = [], stderr = [];
    const errorLine = /^[A-Za-z_.]*(Error|Exception): /m;
    const outputs = '.jp-OutputArea .jupyter-widgets, .jp-OutputArea-output';
    for (const el of scope.querySelectorAll(outputs)) {
        const text = (el.textContent || '').trim();
        if (text.startsWith('Error displaying widget')) widgetErrors.push(text.slice(0, 200));
        if (text === 'Loading widget...') loading.push(text);
    }
    // ipywidgets 8 shows a model or view that fails to load as a broken-image
    // placeholder; a click on it reveals the JavaScript error, which we report.
    for (const el of scope.querySelectorAll('.jupyter-widgets-error-widget')) {
        if (el.classList.contains('icon-error') && el.parentElement) el.parentElement.click();
        const text = (el.innerText || el.textContent || '').trim().replace(/\\s+/g, ' ');
        widgetErrors.push('broken-widget placeholder: ' + text.slice(0, 200));
    }
    // Any other mention in an output area (e.g. nested in an Output widget).
    const allText = areas.map(a => a.textContent || '').join('\\n');
    const mentions = (allText.match(/Error displaying widget/g) || []).length;
    for (const el of scope.querySelectorAll('[data-mime-type="application/vnd.jupyter.stderr"]')) {
        const text = el.innerText || el.textContent || '';
        const failed = text.includes('Traceback') || text.includes('Javascript Error');
        if (failed || errorLine.test(text)) {
            tracebacks.push(text.slice(0, 1500));
        } else if (text.trim()) {
            stderr.push(text.slice(0, 300));
        }
    }
    const widgets = scope.querySelectorAll('.jupyter-widgets');
    let rendered = 0;
    for (const el of widgets) {
        const text = el.textContent || '';
        const broken = text.startsWith('Error displaying')
            || el.querySelector('.jupyter-widgets-error-widget');
        if (/\\bwidget-/.test(el.className) && !broken) {
            rendered += 1;
        }
    }
    return {
        widgetErrors, mentions, loading: loading.length, tracebacks, stderr,
        jupyterWidgets: widgets.length, renderedWidgets: rendered,
    };
""")

# What the notebook draws or prints, without the controls themselves (a
# slider's readout changes with the slider and must not count).
JS_OUTPUT_SIGNATURE = _js("""
    const scope = panel ? panel.node : document.body;
    const hash = (s) => {
        let h = 2166136261;
        for (let i = 0; i < s.length; i++) { h ^= s.charCodeAt(i); h = Math.imul(h, 16777619); }
        return (h >>> 0).toString(16) + '/' + s.length;
    };
    const parts = [];
    // Plain outputs, including those printed into Output widgets; an output
    // holding widget views is left out (its controls are not what is drawn).
    for (const el of scope.querySelectorAll('.jp-OutputArea-output')) {
        if (el.matches('.jupyter-widgets') || el.querySelector('.jupyter-widgets')) continue;
        parts.push('out:' + el.innerText);
    }
    const textual = '.widget-html-content, .widget-htmlmath-content,'
        + ' .widget-label-basic, .widget-textarea textarea, .widget-valid';
    for (const el of scope.querySelectorAll(textual)) {
        parts.push('text:' + (el.tagName === 'TEXTAREA' ? el.value : el.innerText));
    }
    for (const img of scope.querySelectorAll('.jp-OutputArea img')) {
        parts.push('img:' + hash(img.src));
    }
    for (const svg of scope.querySelectorAll('.jp-OutputArea svg')) {
        parts.push('svg:' + hash(svg.outerHTML));
    }
    for (const canvas of scope.querySelectorAll('.jp-OutputArea canvas')) {
        try {
            parts.push('canvas:' + hash(canvas.toDataURL()));
        } catch (e) {
            parts.push('canvas:?');
        }
    }
    return parts;
""")

# Candidate controls, most telling first; within a kind in document order.
JS_MARK_CONTROLS = _js("""
    const scope = panel ? panel.node : document.body;
    for (const el of scope.querySelectorAll('[data-browser-check]')) {
        el.removeAttribute('data-browser-check');
    }
    const kinds = [
        ['slider', '.widget-slider .noUi-handle, .widget-slider .ui-slider-handle,'
            + ' .widget-slider input[type=range]'],
        ['dropdown', '.widget-dropdown select'],
        ['checkbox', '.widget-checkbox input[type=checkbox]'],
        ['toggle-button', 'button.widget-toggle-button'],
        ['radio', '.widget-radio-box input[type=radio]:not(:checked)'],
        ['toggle-buttons', '.widget-toggle-buttons button:not(.mod-active)'],
        ['range', '.jupyter-widgets input[type=range]'],
        ['button', 'button.widget-button'],
    ];
    const seen = new Set();
    const found = [];
    for (const [kind, selector] of kinds) {
        for (const el of scope.querySelectorAll(selector)) {
            if (seen.has(el) || !el.closest('.jp-OutputArea')) continue;
            if (kind === 'toggle-button' && el.closest('.widget-toggle-buttons')) continue;
            if (el.disabled || el.closest('[disabled]')) continue;
            if (el.getClientRects().length === 0) continue;  // hidden
            // One handle per slider (range sliders have two).
            const owner = kind === 'slider' ? el.closest('.widget-slider') : el;
            if (seen.has(owner)) continue;
            seen.add(owner); seen.add(el);
            const id = 'c' + found.length;
            el.setAttribute('data-browser-check', id);
            const container = el.closest(
                '.widget-inline-hbox, .widget-inline-vbox, .jupyter-widgets');
            const label = container ? container.querySelector('.widget-label') : null;
            const name = label ? label.textContent : (el.textContent || '');
            found.push({id, kind, label: name.trim()});
        }
    }
    return found;
""")

JS_CONTROL_VALUE = """(el) => {
    if (el.tagName === 'SELECT') return String(el.selectedIndex);
    if (el.type === 'checkbox' || el.type === 'radio') return String(el.checked);
    return el.getAttribute('aria-valuenow') || el.value || el.className || el.style.left || '';
}"""


# --------------------------------------------------------------------------
# The report
# --------------------------------------------------------------------------
@dataclass
class BrowserReport:
    """What :func:`check_notebook_in_browser` saw in one notebook.

    Attributes
    ----------
    notebook : str
        Path of the notebook relative to the server's root.
    url : str
        The page that was opened.
    screenshot : pathlib.Path or None
        Screenshot taken at the end of the check.
    failures : list of str
        Things that went wrong while driving the page (time-outs, dialogs).
    executed : bool
        Whether every code cell ran (or execution stopped at an error).
    cell_errors : list of str
        Error outputs of the cells, ``"cell i: Name: message"``.
    widget_errors : list of str
        Texts of the "Error displaying widget" messages and of the
        broken-widget placeholders of ipywidgets 8.
    loading_widgets : int
        Widget views still showing "Loading widget..." at the end.
    tracebacks : list of str
        Stderr outputs (also inside Output widgets) holding a traceback.
    stderr : list of str
        Other stderr outputs (warnings); reported, never a failure.
    rendered_widgets : int
        Widget views rendered without error.
    interaction : dict or None
        The control that made the output change (``kind``, ``label``,
        ``changed``, ``before``, ``after``), or the last one tried.
    attempts : list of dict
        Every control tried, in order.
    console_errors : list of str
        ``console.error`` messages and uncaught page errors (informative).
    """

    notebook: str
    url: str
    require_widgets: bool = True
    require_interaction: bool = True
    screenshot: Path | None = None
    failures: list[str] = field(default_factory=list)
    executed: bool = False
    cell_errors: list[str] = field(default_factory=list)
    widget_errors: list[str] = field(default_factory=list)
    widget_error_mentions: int = 0
    loading_widgets: int = 0
    tracebacks: list[str] = field(default_factory=list)
    stderr: list[str] = field(default_factory=list)
    rendered_widgets: int = 0
    interaction: dict | None = None
    attempts: list[dict] = field(default_factory=list)
    console_errors: list[str] = field(default_factory=list)
    seconds: float = 0.0

    def problems(self) -> list[str]:
        """Every reason this notebook fails the check (empty when it passes)."""
        found = list(self.failures)
        if not self.executed:
            found.append("not every code cell was executed")
        found += [f"error output: {error}" for error in self.cell_errors]
        if self.widget_errors or self.widget_error_mentions:
            count = max(len(self.widget_errors), self.widget_error_mentions)
            found.append(
                f"{count} widget(s) could not be displayed ('Error displaying widget' or a "
                f"broken-widget placeholder): {self.widget_errors[:3]}"
            )
        if self.loading_widgets:
            found.append(f"{self.loading_widgets} widget(s) still 'Loading widget...'")
        found += [f"traceback in output: {text[:400]!r}" for text in self.tracebacks]
        if self.require_widgets and self.rendered_widgets == 0:
            found.append("no widget (.jupyter-widgets) was rendered")
        if self.require_interaction and self.require_widgets:
            if not self.attempts:
                found.append("no slider, dropdown, checkbox, toggle or button to interact with")
            elif not (self.interaction and self.interaction.get("changed")):
                tried = ", ".join(f"{a['kind']} {a['label']!r}" for a in self.attempts)
                found.append(f"changing a control did not change any output (tried {tried})")
        return found

    @property
    def ok(self) -> bool:
        return not self.problems()

    def explain(self) -> str:
        """Multi-line summary for an assertion message."""
        lines = [f"{self.notebook} in the browser ({self.seconds:.1f} s):"]
        lines += [f"  - {problem}" for problem in self.problems()] or ["  no problem found"]
        if self.interaction:
            lines.append(f"  interaction: {self.interaction}")
        if self.console_errors:
            lines.append(f"  console errors (first 5): {self.console_errors[:5]}")
        lines.append(f"  screenshot: {self.screenshot}")
        return "\n".join(lines)


class _Deadline:
    def __init__(self, seconds: float) -> None:
        self.end = time.monotonic() + seconds

    def left(self, cap: float | None = None) -> float:
        left = max(0.0, self.end - time.monotonic())
        return left if cap is None else min(left, cap)

    @property
    def passed(self) -> bool:
        return time.monotonic() >= self.end


# --------------------------------------------------------------------------
# The checker
# --------------------------------------------------------------------------
def check_notebook_in_browser(
    page,
    server,
    notebook: str,
    *,
    screenshot_path: Path | None = None,
    timeout: float = NOTEBOOK_TIMEOUT,
    interaction_timeout: float = INTERACTION_TIMEOUT,
    require_widgets: bool = True,
    require_interaction: bool = True,
) -> BrowserReport:
    """Open ``notebook`` in JupyterLab, run all cells, and check what a reader sees.

    Parameters
    ----------
    page : playwright.sync_api.Page
        A browser tab.
    server : conftest.JupyterServer
        The running JupyterLab server (see ``conftest.py``).
    notebook : str
        Path of the notebook relative to the server's root, e.g.
        ``"notebooks/01-intro.ipynb"``.
    screenshot_path : pathlib.Path, optional
        Where to save a screenshot of the page at the end.
    timeout : float
        Seconds for the whole check.
    interaction_timeout : float
        Seconds to wait for the output to react to one control.
    require_widgets, require_interaction : bool
        Whether a notebook without rendered widgets, or without a control
        that changes the output, fails the check.

    Returns
    -------
    BrowserReport
        Everything seen; ``report.ok`` tells whether the notebook passes and
        ``report.explain()`` why not.
    """
    from playwright.sync_api import Error as PlaywrightError

    started = time.monotonic()
    deadline = _Deadline(timeout)
    report = BrowserReport(
        notebook=notebook,
        url=server.lab_url(notebook),
        require_widgets=require_widgets,
        require_interaction=require_interaction,
    )

    def on_console(message):
        if message.type == "error":
            report.console_errors.append(message.text[:300])

    def on_page_error(error):
        report.console_errors.append(f"page error: {str(error)[:300]}")

    page.on("console", on_console)
    page.on("pageerror", on_page_error)
    focus = None  # a locator to scroll into view for the screenshot
    try:
        page.goto(report.url, wait_until="domcontentloaded", timeout=deadline.left(60) * 1000)
        _wait_for_idle_kernel(page, server, notebook, deadline, report)
        if page.evaluate(JS_RUN_ALL, notebook) != "started":
            raise RuntimeError("could not start 'Run All Cells'")
        _wait_for_execution(page, notebook, deadline, report)
        _wait_for_widgets(page, notebook, deadline)
        _collect_output_state(page, notebook, report)
        focus = _interact(page, server, notebook, deadline, interaction_timeout, report)
        # Callbacks may print tracebacks into Output widgets: look again.
        _collect_output_state(page, notebook, report)
        if report.widget_errors:
            focus = page.get_by_text("Error displaying widget").first
        elif report.tracebacks:
            focus = page.locator('[data-mime-type="application/vnd.jupyter.stderr"]').first
    except (PlaywrightError, RuntimeError, TimeoutError) as error:
        report.failures.append(f"{type(error).__name__}: {str(error).splitlines()[0][:300]}")
    finally:
        if screenshot_path is not None:
            report.screenshot = _screenshot(page, focus, screenshot_path)
        page.remove_listener("console", on_console)
        page.remove_listener("pageerror", on_page_error)
        server.shut_down_sessions(notebook)
        report.seconds = time.monotonic() - started
    return report


def _wait_for_idle_kernel(page, server, notebook, deadline, report) -> None:
    """Wait until the notebook's kernel is connected and idle, in the page and on the server.

    An idle indicator alone is not enough: right after the page loads the
    kernel may still be starting, or the page not yet connected to it, and
    cells run then are lost.  So wait until the front end's session is
    ready, its kernel connection is open and idle, and the server's
    ``/api/sessions`` reports the same kernel idle with a connection.
    """
    state = None
    while not deadline.passed:
        state = page.evaluate(JS_KERNEL_STATE, notebook)
        if state.get("dialog"):
            raise RuntimeError(f"a dialog blocks the notebook: {state['dialog']!r}")
        if (
            state.get("stage") == "panel"
            and state["documentReady"]
            and state["sessionReady"]
            and state["connection"] == "connected"
            and state["status"] == "idle"
            and state["toolbarStatus"] in (None, "idle")
        ):
            for session in server.sessions():
                kernel = session.get("kernel") or {}
                if (
                    session.get("path") == notebook
                    and kernel.get("id") == state["kernelId"]
                    and kernel.get("execution_state") == "idle"
                    and kernel.get("connections", 0) >= 1
                ):
                    return
        time.sleep(POLL)
    raise RuntimeError(f"the notebook's kernel did not become connected and idle: {state}")


def _wait_for_execution(page, notebook, deadline, report) -> None:
    """Wait until no cell is queued or running and the kernel is idle again."""
    state, stable = None, 0
    while not deadline.passed:
        time.sleep(POLL * 2)
        state = page.evaluate(JS_EXECUTION_STATE, notebook)
        if state is None:
            raise RuntimeError("the notebook panel disappeared while running")
        if state["status"] in ("dead", "unknown"):
            raise RuntimeError(f"the kernel died while running: {state}")
        finished = (
            state["status"] == "idle"
            and state["running"] == 0
            and state["queued"] == 0
            and (state["unexecuted"] == 0 or state["errors"])
        )
        stable = stable + 1 if finished else 0
        if stable >= 2:
            report.executed = state["unexecuted"] == 0
            report.cell_errors = list(state["errors"])
            return
    raise RuntimeError(f"the cells did not finish running in time: {state}")


def _wait_for_widgets(page, notebook, deadline, settle: float = 1.0, cap: float = 15.0) -> None:
    """Give widget views time to render: until their count is stable and none is loading."""
    end = time.monotonic() + deadline.left(cap)
    last, since = None, time.monotonic()
    while time.monotonic() < end:
        state = page.evaluate(JS_OUTPUT_STATE, notebook)
        key = (state["jupyterWidgets"], state["renderedWidgets"], state["loading"])
        if key != last:
            last, since = key, time.monotonic()
        elif state["loading"] == 0 and time.monotonic() - since >= settle:
            return
        time.sleep(POLL)


def _collect_output_state(page, notebook, report) -> None:
    state = page.evaluate(JS_OUTPUT_STATE, notebook)
    report.widget_errors = state["widgetErrors"]
    report.widget_error_mentions = state["mentions"]
    report.loading_widgets = state["loading"]
    report.tracebacks = state["tracebacks"]
    report.stderr = state["stderr"]
    report.rendered_widgets = state["renderedWidgets"]


def _kernel_status(page, notebook) -> str | None:
    state = page.evaluate(JS_EXECUTION_STATE, notebook)
    return None if state is None else state["status"]


def _settled_signature(page, notebook, deadline, cap: float = 10.0) -> list[str]:
    """The output signature once the kernel is idle and the signature is stable."""
    end = time.monotonic() + deadline.left(cap)
    previous = None
    while True:
        signature = page.evaluate(JS_OUTPUT_SIGNATURE, notebook)
        idle = _kernel_status(page, notebook) == "idle"
        if (idle and signature == previous) or time.monotonic() >= end:
            return signature
        previous = signature
        time.sleep(POLL * 2)


def _operate(page, control: dict, locator) -> str:
    """Change one control as a user would; return what was done."""
    kind = control["kind"]
    if kind in ("slider", "range"):
        before = locator.evaluate(JS_CONTROL_VALUE)
        locator.focus()
        for key in ("ArrowRight", "ArrowLeft"):
            page.keyboard.press(key)
            page.wait_for_timeout(300)
            if locator.evaluate(JS_CONTROL_VALUE) != before:
                return f"pressed {key}"
        # Keyboard had no effect: drag the handle by a fifth of the track.
        track = locator.evaluate_handle(
            "(el) => el.closest('.widget-slider') || el.parentElement"
        ).as_element()
        box, track_box = locator.bounding_box(), track.bounding_box() if track else None
        if box and track_box:
            x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
            page.mouse.move(x, y)
            page.mouse.down()
            page.mouse.move(x - track_box["width"] / 5, y, steps=5)
            page.mouse.up()
        return "dragged the handle"
    if kind == "dropdown":
        count = locator.evaluate("(el) => el.options.length")
        current = locator.evaluate("(el) => el.selectedIndex")
        if count < 2:
            return "only one option"
        locator.select_option(index=(current + 1) % count)
        return f"selected option {(current + 1) % count}"
    locator.click()
    return "clicked"


def _interact(page, server, notebook, deadline, interaction_timeout, report):
    """Change controls one by one until what the notebook shows changes.

    Returns a locator of the last control tried (for the screenshot), or None.
    """
    controls = page.evaluate(JS_MARK_CONTROLS, notebook)
    last = None
    for control in controls[:MAX_INTERACTION_ATTEMPTS]:
        if deadline.left() < 2:
            report.failures.append("no time left to interact with the widgets")
            break
        locator = page.locator(f'[data-browser-check="{control["id"]}"]')
        last = locator
        before = _settled_signature(page, notebook, deadline)
        attempt = {"kind": control["kind"], "label": control["label"][:60]}
        locator.scroll_into_view_if_needed(timeout=5000)
        attempt["action"] = _operate(page, control, locator)
        end = time.monotonic() + deadline.left(interaction_timeout)
        changed = False
        while time.monotonic() < end:
            if page.evaluate(JS_OUTPUT_SIGNATURE, notebook) != before:
                changed = True
                break
            time.sleep(POLL)
        after = _settled_signature(page, notebook, deadline) if changed else before
        attempt["changed"] = after != before
        attempt["before"], attempt["after"] = _summarise_difference(before, after)
        report.attempts.append(attempt)
        report.interaction = attempt
        if attempt["changed"]:
            break
    return last


def _summarise_difference(before: list[str], after: list[str]) -> tuple[list[str], list[str]]:
    """The signature entries that differ, shortened."""
    gone = [part[:80] for part in before if part not in after]
    new = [part[:80] for part in after if part not in before]
    return gone[:5], new[:5]


def _screenshot(page, focus, path: Path) -> Path | None:
    try:
        if focus is not None and focus.count():
            focus.first.scroll_into_view_if_needed(timeout=3000)
        path.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(path), timeout=15000)
        return path
    except Exception:  # noqa: BLE001 - a screenshot must never hide the real result
        return None


def _screenshot_name(notebook: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", notebook) + ".png"


# --------------------------------------------------------------------------
# The tutorial notebooks
# --------------------------------------------------------------------------
def _browser_options(path: Path) -> dict:
    """Per-notebook options from its metadata ``browser_test`` (see README)."""
    metadata = json.loads(path.read_text(encoding="utf-8")).get("metadata", {})
    options = metadata.get("browser_test", {})
    return {
        "require_widgets": bool(options.get("require_widgets", True)),
        "require_interaction": bool(options.get("require_interaction", True)),
    }


@pytest.mark.parametrize("notebook", TUTORIAL_NOTEBOOKS, ids=lambda path: path.name)
def test_tutorial_notebook_in_browser(notebook, jupyter_server, browser_page, screenshot_dir):
    relative = f"notebooks/{notebook.name}"
    report = check_notebook_in_browser(
        browser_page,
        jupyter_server,
        relative,
        screenshot_path=screenshot_dir / _screenshot_name(relative),
        **_browser_options(notebook),
    )
    assert report.ok, report.explain()


# --------------------------------------------------------------------------
# Tests of the checker, on generated notebooks
# --------------------------------------------------------------------------
GOOD_SLIDER_OUTPUT = """\
import ipywidgets as widgets
from IPython.display import display

# continuous_update=False: the kernel hears only of finished changes (the harder case).
slider = widgets.IntSlider(value=3, min=0, max=10, description="n", continuous_update=False)
out = widgets.Output()


def show(change=None):
    out.clear_output(wait=True)
    with out:
        print(f"n squared is {slider.value ** 2}")


slider.observe(show, names="value")
show()
display(widgets.VBox([slider, out]))
"""

GOOD_DROPDOWN_PLOT = """\
import matplotlib.pyplot as plt
import numpy as np
from ipywidgets import interact


@interact(power=[1, 2, 3])
def draw(power=1):
    x = np.linspace(0, 1, 30)
    fig, ax = plt.subplots(figsize=(3, 2))
    ax.plot(x, x ** power)
    ax.set_title(f"x to the power {power}")
    plt.show()
"""

BROKEN_UNKNOWN_MODULE = '''\
import ipywidgets as widgets
from traitlets import Unicode


class NowhereWidget(widgets.DOMWidget):
    """A widget whose front-end code does not exist."""

    _model_name = Unicode("NowhereModel").tag(sync=True)
    _model_module = Unicode("no-such-module").tag(sync=True)
    _model_module_version = Unicode("0.0.1").tag(sync=True)
    _view_name = Unicode("NowhereView").tag(sync=True)
    _view_module = Unicode("no-such-module").tag(sync=True)
    _view_module_version = Unicode("0.0.1").tag(sync=True)


NowhereWidget()
'''

BROKEN_UNKNOWN_VIEW = '''\
import ipywidgets as widgets
from traitlets import Unicode


class NoViewSlider(widgets.IntSlider):
    """A real slider model with a view name the front end does not know."""

    _view_name = Unicode("NoSuchSliderView").tag(sync=True)


NoViewSlider(value=1)
'''

UNWIRED_SLIDER = """\
import ipywidgets as widgets

print("this text never changes")
widgets.IntSlider(value=5, min=0, max=10, description="idle")
"""

DANGLING_WIDGET_VIEW = """\
from IPython.display import display

# A widget view whose model exists neither in the kernel nor in the page.
view = {"model_id": "0123456789abcdef", "version_major": 2, "version_minor": 0}
display({"application/vnd.jupyter.widget-view+json": view}, raw=True)
"""

RAISES = "1 / 0\n"


def _write_notebook(path: Path, *sources: str) -> None:
    import nbformat

    notebook = nbformat.v4.new_notebook()
    notebook.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    notebook.cells = [nbformat.v4.new_markdown_cell("Generated by the browser tests.")]
    notebook.cells += [nbformat.v4.new_code_cell(source) for source in sources]
    nbformat.validate(notebook)
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(notebook, str(path))


@pytest.fixture(scope="module")
def generated(jupyter_server) -> dict[str, str]:
    """Small notebooks written into the server's temporary root (never the repo)."""
    notebooks = {
        "good_slider": (GOOD_SLIDER_OUTPUT,),
        "good_dropdown_plot": (GOOD_DROPDOWN_PLOT,),
        "broken_widgets": (BROKEN_UNKNOWN_MODULE, BROKEN_UNKNOWN_VIEW, DANGLING_WIDGET_VIEW),
        "unwired_and_raising": (UNWIRED_SLIDER, RAISES),
    }
    paths = {}
    for name, sources in notebooks.items():
        relative = f"generated/{name}.ipynb"
        _write_notebook(jupyter_server.root / relative, *sources)
        paths[name] = relative
    return paths


def _check_generated(name, generated, jupyter_server, browser_page, screenshot_dir, **options):
    relative = generated[name]
    return check_notebook_in_browser(
        browser_page,
        jupyter_server,
        relative,
        screenshot_path=screenshot_dir / _screenshot_name(relative),
        **options,
    )


def test_checker_passes_slider_printing_into_output(
    generated, jupyter_server, browser_page, screenshot_dir
):
    report = _check_generated(
        "good_slider", generated, jupyter_server, browser_page, screenshot_dir
    )
    assert report.ok, report.explain()
    assert report.interaction["kind"] == "slider", report.explain()

    # The printed text is an independent witness of the new slider value.
    def printed(parts):
        return {int(m) for part in parts for m in re.findall(r"n squared is (\d+)", part)}

    assert printed(report.interaction["before"]) == {9}, report.explain()
    # One step left or right of 3.
    assert printed(report.interaction["after"]) in ({4}, {16}), report.explain()
    assert report.screenshot is not None and report.screenshot.stat().st_size > 0


def test_checker_passes_interact_dropdown_redrawing_a_figure(
    generated, jupyter_server, browser_page, screenshot_dir
):
    report = _check_generated(
        "good_dropdown_plot", generated, jupyter_server, browser_page, screenshot_dir
    )
    assert report.ok, report.explain()
    assert report.interaction["kind"] == "dropdown", report.explain()
    assert any(part.startswith("img:") for part in report.interaction["after"]), report.explain()


def test_checker_catches_widgets_the_front_end_cannot_display(
    generated, jupyter_server, browser_page, screenshot_dir
):
    report = _check_generated(
        "broken_widgets", generated, jupyter_server, browser_page, screenshot_dir
    )
    assert not report.ok, report.explain()
    assert report.executed, report.explain()  # the kernel side is fine...
    assert not report.cell_errors, report.explain()
    # ...but none of the three widgets can be shown in the page.
    assert report.rendered_widgets == 0, report.explain()
    errors = report.widget_errors
    placeholders = [e for e in errors if e.startswith("broken-widget placeholder")]
    assert any("no-such-module" in e for e in placeholders), report.explain()
    assert any("NoSuchSliderView" in e for e in placeholders), report.explain()
    dangling = [e for e in errors if e.startswith("Error displaying widget")]
    assert dangling or report.loading_widgets, report.explain()
    assert any("could not be displayed" in p for p in report.problems()), report.explain()


def test_checker_catches_tracebacks_and_controls_that_change_nothing(
    generated, jupyter_server, browser_page, screenshot_dir
):
    report = _check_generated(
        "unwired_and_raising",
        generated,
        jupyter_server,
        browser_page,
        screenshot_dir,
        interaction_timeout=5.0,
    )
    assert not report.ok, report.explain()
    assert any("ZeroDivisionError" in error for error in report.cell_errors), report.explain()
    assert any("ZeroDivisionError" in text for text in report.tracebacks), report.explain()
    assert report.rendered_widgets >= 1, report.explain()
    assert [a["kind"] for a in report.attempts] == ["slider"], report.explain()
    assert "pressed" in report.attempts[0]["action"], report.explain()
    assert report.interaction["changed"] is False, report.explain()
    assert any("did not change any output" in p for p in report.problems()), report.explain()


def test_missing_browser_is_a_skip_locally_and_a_failure_under_ci(
    browser_stack_requirement, tmp_path, monkeypatch
):
    nowhere = tmp_path / "no-chromium"
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception, match="apt-get install -y chromium"):
        browser_stack_requirement(chromium=nowhere)
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match="CI is set"):
        browser_stack_requirement(chromium=nowhere)
