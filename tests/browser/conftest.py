"""Fixtures for the browser tests: one JupyterLab server and one headless Chromium.

The server runs for the whole test session on 127.0.0.1 with a random token,
serving a temporary root folder that holds a *copy* of ``notebooks/`` (so the
tests never touch the checkout) plus whatever notebooks the tests generate.
All Jupyter, IPython and matplotlib configuration folders point into that
temporary tree, so nothing of the developer's own set-up leaks in, and news
and update checks are switched off so that the browser never talks to
anything but the local server.

The browser is Debian's ``/usr/bin/chromium`` driven by Playwright's
synchronous API; ``playwright install`` is never needed nor run.

Without Chromium or Playwright the tests are skipped with a hint on how to
install them, except when the environment variable ``CI`` is set: there a
missing browser is a failure.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
NOTEBOOK_DIR = REPO_ROOT / "notebooks"
CHROMIUM = Path("/usr/bin/chromium")

#: Arguments for Chromium: headless, and no network traffic of its own.
#: ``--host-resolver-rules`` makes every host name but the loopback address
#: unresolvable, so a page can reach nothing but the local Jupyter server.
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-proxy-server",
    "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",
]

SERVER_START_TIMEOUT = 90.0
INSTALL_HINT = (
    "install Debian's Chromium with `apt-get install -y chromium` and the test "
    'dependencies with `pip install -e ".[test]"`'
)


# --------------------------------------------------------------------------
# Skip (developer machine) or fail (CI) when the browser stack is missing.
# --------------------------------------------------------------------------
def _missing_browser_stack(chromium: Path = CHROMIUM) -> list[str]:
    """Return a description of every missing piece of the browser stack."""
    missing = []
    if not (chromium.is_file() and os.access(chromium, os.X_OK)):
        missing.append(f"{chromium} not found")
    for module in ("playwright.sync_api", "jupyterlab", "ipywidgets", "nbformat"):
        try:
            __import__(module)
        except ImportError as error:
            missing.append(f"cannot import {module} ({error})")
    return missing


def require_browser_stack(chromium: Path = CHROMIUM) -> None:
    """Skip the calling test when the browser stack is missing; fail under CI."""
    missing = _missing_browser_stack(chromium)
    if not missing:
        return
    message = "browser tests need Chromium and Playwright: " + "; ".join(missing)
    message += f"; {INSTALL_HINT}"
    if os.environ.get("CI"):
        pytest.fail(f"CI is set, so a missing browser is an error: {message}", pytrace=False)
    pytest.skip(message)


# --------------------------------------------------------------------------
# Process helpers (everything is stopped by its own process id).
# --------------------------------------------------------------------------
def _free_port() -> int:
    """Ask the kernel for a free TCP port on the loopback interface."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def _descendant_pids(pid: int) -> list[int]:
    """Process ids of all descendants of ``pid`` (Linux ``/proc``; else empty)."""
    children: dict[int, list[int]] = {}
    proc = Path("/proc")
    if not proc.is_dir():
        return []
    for entry in proc.iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
        except OSError:
            continue
        # The command name (field 2) is in parentheses and may hold spaces.
        fields = stat[stat.rfind(")") + 2 :].split()
        children.setdefault(int(fields[1]), []).append(int(entry.name))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    # A zombie still answers signal 0; treat it as gone.
    try:
        return Path(f"/proc/{pid}/stat").read_text().split(")")[-1].split()[0] != "Z"
    except OSError:
        return True


class JupyterServer:
    """A JupyterLab server started for the tests, and a few REST helpers.

    Parameters
    ----------
    root : pathlib.Path
        Folder served as the server's root directory.
    base : pathlib.Path
        Temporary folder for the server's configuration, runtime and log.
    """

    def __init__(self, root: Path, base: Path) -> None:
        self.root = root
        self.base = base
        self.token = secrets.token_hex(24)
        self.port = _free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.log_path = base / "jupyter-server.log"
        self.process: subprocess.Popen | None = None
        self._log_file = None
        self._kernel_pids: set[int] = set()

    # -- set-up -------------------------------------------------------------
    def _environment(self) -> dict[str, str]:
        """Environment of the server (and so of its kernels): temporary dirs only."""
        env = dict(os.environ)
        for name in ("JUPYTER_PATH", "JUPYTER_CONFIG_PATH", "MPLBACKEND", "JUPYTER_TOKEN"):
            env.pop(name, None)
        folders = {
            "JUPYTER_CONFIG_DIR": "config",
            "JUPYTER_DATA_DIR": "data",
            "JUPYTER_RUNTIME_DIR": "runtime",
            "JUPYTERLAB_SETTINGS_DIR": "lab-settings",
            "JUPYTERLAB_WORKSPACES_DIR": "lab-workspaces",
            "IPYTHONDIR": "ipython",
            "MPLCONFIGDIR": "matplotlib",
        }
        for name, folder in folders.items():
            path = self.base / folder
            path.mkdir(parents=True, exist_ok=True)
            env[name] = str(path)
        env["JUPYTER_PLATFORM_DIRS"] = "1"
        # The kernels import the checkout's package, whether or not it is installed.
        env["PYTHONPATH"] = os.pathsep.join(
            [str(REPO_ROOT)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
        )
        return env

    def _write_settings(self, env: dict[str, str]) -> None:
        """Front-end settings: no news, no update check, every cell kept in the DOM."""
        settings = Path(env["JUPYTERLAB_SETTINGS_DIR"])
        overrides = {
            "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
                "fetchNews": "false",
                "checkForUpdates": False,
                "doNotDisturbMode": True,
            },
            # Default windowing would drop cells outside the viewport from the DOM.
            "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {
                "windowingMode": "none",
            },
        }
        for relative, values in overrides.items():
            path = settings / relative
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(values, indent=2))
        labconfig = Path(env["JUPYTER_CONFIG_DIR"]) / "labconfig"
        labconfig.mkdir(parents=True, exist_ok=True)
        (labconfig / "page_config.json").write_text(
            json.dumps(
                {"disabledExtensions": {"@jupyterlab/apputils-extension:announcements": True}}
            )
        )

    def command(self) -> list[str]:
        """Command line that starts the server."""
        cmd = [
            sys.executable,
            "-m",
            "jupyterlab",
            "--no-browser",
            "--ServerApp.ip=127.0.0.1",
            f"--ServerApp.port={self.port}",
            "--ServerApp.port_retries=0",
            f"--IdentityProvider.token={self.token}",
            f"--ServerApp.root_dir={self.root}",
            "--ServerApp.terminals_enabled=False",
            "--LabApp.news_url=None",
            "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
            "--LabApp.expose_app_in_browser=True",
        ]
        if hasattr(os, "geteuid") and os.geteuid() == 0:
            cmd.append("--allow-root")
        return cmd

    def start(self, timeout: float = SERVER_START_TIMEOUT) -> None:
        """Start the server and wait until ``/api/status`` answers."""
        env = self._environment()
        self._write_settings(env)
        self._log_file = open(self.log_path, "ab")  # noqa: SIM115 - closed in stop()
        self.process = subprocess.Popen(
            self.command(),
            cwd=self.root,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=self._log_file,
            stderr=subprocess.STDOUT,
            start_new_session=True,  # own process group, so stop() can signal all of it
        )
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(
                    f"jupyter lab exited with code {self.process.returncode} before answering; "
                    f"log tail:\n{self.log_tail()}"
                )
            try:
                status = self.api("GET", "/api/status", timeout=2)
            except (OSError, ValueError):
                time.sleep(0.25)
                continue
            if isinstance(status, dict) and "started" in status:
                return
            time.sleep(0.25)
        raise RuntimeError(
            f"jupyter lab did not answer /api/status within {timeout:.0f} s; "
            f"log tail:\n{self.log_tail()}"
        )

    # -- REST ---------------------------------------------------------------
    def api(self, method: str, path: str, body: dict | None = None, timeout: float = 10):
        """Call the server's REST API with the token; return the decoded JSON (or None)."""
        query = urllib.parse.urlencode({"token": self.token})
        separator = "&" if "?" in path else "?"
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(
            f"{self.url}{path}{separator}{query}", data=data, method=method
        )
        request.add_header("Authorization", f"token {self.token}")
        if data is not None:
            request.add_header("Content-Type", "application/json")
        with urllib.request.urlopen(request, timeout=timeout) as response:  # noqa: S310
            raw = response.read()
        return json.loads(raw) if raw else None

    def sessions(self) -> list[dict]:
        """The server's current sessions (``/api/sessions``)."""
        return self.api("GET", "/api/sessions") or []

    def lab_url(self, notebook: str) -> str:
        """URL that opens ``notebook`` (relative to the root) in JupyterLab."""
        path = urllib.parse.quote(notebook)
        return f"{self.url}/lab/tree/{path}?reset&token={self.token}"

    def shut_down_sessions(self, path: str | None = None) -> None:
        """Delete the sessions (and so kernels) of ``path``, or all of them."""
        try:
            sessions = self.sessions()
        except (OSError, ValueError):
            return
        for session in sessions:
            if path is None or session.get("path") == path:
                self._remember_kernel_pids()
                try:
                    self.api("DELETE", f"/api/sessions/{session['id']}")
                except (OSError, ValueError):
                    pass

    def _remember_kernel_pids(self) -> None:
        """Note the server's child processes (kernels run in their own group)."""
        if self.process is not None and self.process.poll() is None:
            self._kernel_pids.update(_descendant_pids(self.process.pid))

    def log_tail(self, lines: int = 40) -> str:
        try:
            text = self.log_path.read_text(errors="replace")
        except OSError:
            return "(no log)"
        return "\n".join(text.splitlines()[-lines:])

    # -- tear-down ----------------------------------------------------------
    def stop(self) -> None:
        """Stop the server and every process it started, by process id."""
        process = self.process
        if process is None:
            return
        try:
            if process.poll() is None:
                self._remember_kernel_pids()
                self.shut_down_sessions()
                self._remember_kernel_pids()
                try:
                    self.api("POST", "/api/shutdown", timeout=5)
                except (OSError, ValueError):
                    pass
                try:
                    process.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    pass
            for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 5)):
                if process.poll() is not None:
                    break
                try:
                    os.killpg(process.pid, sig)  # group id == pid (start_new_session)
                except ProcessLookupError:
                    break
                try:
                    process.wait(timeout=wait)
                except subprocess.TimeoutExpired:
                    pass
            # Kernels live in process groups of their own: stop leftovers one by one.
            for pid in sorted(self._kernel_pids):
                if _pid_alive(pid):
                    try:
                        os.kill(pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
        finally:
            if self._log_file is not None:
                self._log_file.close()
                self._log_file = None
            self.process = None


def _copy_notebooks(destination: Path) -> None:
    """Copy ``notebooks/`` (numbered notebooks and everything they may import).

    The notebooks are copied into a ``notebooks`` folder of `destination`
    beside a copy of ``benchmarks/``, which notebook 11 imports and reads
    through ``../benchmarks``, as in a checkout.
    """
    ignore = shutil.ignore_patterns(".ipynb_checkpoints", "__pycache__", "*.pyc")
    if NOTEBOOK_DIR.is_dir():
        shutil.copytree(NOTEBOOK_DIR, destination, ignore=ignore)
    else:
        destination.mkdir(parents=True)
    benchmarks = REPO_ROOT / "benchmarks"
    if benchmarks.is_dir():
        shutil.copytree(benchmarks, destination.parent / "benchmarks", ignore=ignore)


# --------------------------------------------------------------------------
# Fixtures
# --------------------------------------------------------------------------
@pytest.fixture
def browser_stack_requirement():
    """The skip-or-fail check itself, for testing it."""
    return require_browser_stack


@pytest.fixture(scope="session")
def jupyter_server(tmp_path_factory):
    """A running JupyterLab server (one per test session), stopped in any case."""
    require_browser_stack()
    base = tmp_path_factory.mktemp("jupyter")
    root = base / "root"
    root.mkdir()
    _copy_notebooks(root / "notebooks")
    server = JupyterServer(root, base)
    try:
        server.start()
    except BaseException:
        server.stop()
        raise
    try:
        yield server
    finally:
        server.stop()


@pytest.fixture(scope="session")
def browser_context(tmp_path_factory):
    """One headless Chromium (persistent context, fresh profile) for the session."""
    require_browser_stack()
    from playwright.sync_api import sync_playwright

    user_data_dir = tmp_path_factory.mktemp("chromium-profile")
    playwright = sync_playwright().start()
    try:
        context = playwright.chromium.launch_persistent_context(
            str(user_data_dir),
            executable_path=str(CHROMIUM),
            headless=True,
            args=CHROMIUM_ARGS,
            viewport={"width": 1280, "height": 1000},
            accept_downloads=False,
            service_workers="block",
        )
    except Exception:
        playwright.stop()
        raise
    try:
        yield context
    finally:
        try:
            context.close()
        finally:
            playwright.stop()


@pytest.fixture
def browser_page(browser_context):
    """A new tab for one test, closed afterwards."""
    page = browser_context.new_page()
    page.on("dialog", lambda dialog: dialog.dismiss())
    try:
        yield page
    finally:
        page.close()


@pytest.fixture(scope="session")
def screenshot_dir(tmp_path_factory) -> Path:
    """Folder for one screenshot per checked notebook."""
    return tmp_path_factory.mktemp("browser-screenshots")
