"""Optional dependencies: the core runs on NumPy + SciPy alone.

Two parts.  :func:`marching_squares._optional.import_optional` is tested
directly.  Then, in a fresh interpreter whose imports of the optional
packages are blocked (a :data:`sys.meta_path` finder that raises
ImportError for them), the core API is exercised and checked to never import
them, and the functions that do need them must raise an ImportError naming
the extra that provides them.
"""

from __future__ import annotations

import ast
import importlib.metadata
import json
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

import marching_squares
from marching_squares._optional import import_optional, install_hint

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    tomllib = pytest.importorskip("tomli")

#: Packages a core install (NumPy + SciPy) does not have.
BLOCKED = (
    "matplotlib",
    "PIL",
    "shapely",
    "ipywidgets",
    "IPython",
    "skimage",
    "contourpy",
    "pandas",
)

# Installed at the start of every child interpreter: importing any BLOCKED
# package (or a submodule) raises ModuleNotFoundError, and every attempt is
# recorded so a swallowed ImportError still shows up.
BLOCKER = textwrap.dedent(
    """
    import sys

    BLOCKED = set({blocked!r})
    ATTEMPTS = []

    class BlockOptional:
        def find_spec(self, fullname, path=None, target=None):
            if fullname.partition(".")[0] in BLOCKED:
                ATTEMPTS.append(fullname)
                raise ModuleNotFoundError(f"No module named {{fullname!r}} (blocked)",
                                          name=fullname)
            return None

    sys.meta_path.insert(0, BlockOptional())

    def imported_blocked():
        return sorted(m for m in sys.modules if m.partition(".")[0] in BLOCKED)
    """
).format(blocked=BLOCKED)


def run_blocked(body: str, *args: str) -> subprocess.CompletedProcess:
    """Run ``body`` in a child Python with the optional packages blocked."""
    code = BLOCKER + textwrap.dedent(body)
    return subprocess.run(
        [sys.executable, "-c", code, *args], capture_output=True, text=True, timeout=120
    )


def run_blocked_json(body: str) -> dict:
    """Run ``body`` (which must print one JSON line last) and return that JSON."""
    result = run_blocked(body)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


# -- import_optional ---------------------------------------------------------


def test_import_optional_returns_the_module():
    import json as expected

    assert import_optional("json", extra="plot", purpose="a test") is expected


def test_import_optional_returns_a_submodule_for_a_dotted_name():
    import os.path as expected

    assert import_optional("os.path", extra="plot", purpose="a test") is expected


@pytest.mark.parametrize("extra", ["plot", "geo", "cli"])
def test_missing_module_error_names_purpose_package_and_command(extra):
    missing = "surely_not_installed_pkg_3141"
    with pytest.raises(ImportError) as info:
        import_optional(f"{missing}.sub", extra=extra, purpose="Drawing a ring")
    message = str(info.value)
    assert message.startswith(f"Drawing a ring needs {missing};")
    assert f'pip install "marching-squares[{extra}]"' in message
    assert info.value.name == missing
    assert isinstance(info.value.__cause__, ImportError)


def test_error_names_the_distribution_not_the_import_name():
    body = """
        from marching_squares._optional import import_optional
        try:
            import_optional("PIL.Image", extra="cli", purpose="Reading an image file")
        except ImportError as exc:
            print(exc.name, "|", exc)
    """
    result = run_blocked(body)
    assert result.returncode == 0, result.stderr
    name, _, message = result.stdout.partition(" | ")
    assert name == "PIL"
    assert message.startswith("Reading an image file needs Pillow;")


def test_install_hint_quotes_the_brackets_for_the_shell():
    hint = install_hint("notebooks")
    assert hint.split(maxsplit=2)[:2] == ["pip", "install"]
    assert hint.endswith('"marching-squares[notebooks]"')


def test_import_optional_reports_a_blocked_package():
    body = """
        from marching_squares._optional import import_optional
        try:
            import_optional("matplotlib.pyplot", extra="plot", purpose="Contours.plot()")
        except ImportError as exc:
            print(exc)
    """
    result = run_blocked(body)
    assert result.returncode == 0, result.stderr
    assert (
        'Contours.plot() needs matplotlib; install it with pip install "marching-squares[plot]"'
        in (result.stdout)
    )


# -- the core without optional packages --------------------------------------

CORE_WORK = """
    import json
    import numpy as np
    import marching_squares
    from marching_squares import bands, marching_squares as trace

    yy, xx = np.mgrid[:40, :40]
    r = np.hypot(xx - 19.5, yy - 19.5)
    field = np.cos(r / 3) * np.exp(-r / 12)
    c = trace(field, 0.1)
    band = bands(field, -0.1, 0.1)
    facts = {
        "rings": len(c),
        "parents": c.parents.tolist(),
        "depth": c.depth.tolist(),
        "shapes": len(c.shapes()),
        "band_rings": len(band),
        "geojson_type": c.to_geojson()["type"],
        "svg": c.to_svg().startswith("<"),
    }
    facts["blocked_imported"] = imported_blocked()
    print(json.dumps(facts))
"""


@pytest.fixture(scope="module")
def core_facts():
    return run_blocked_json(CORE_WORK)


def test_core_api_works_without_optional_packages(core_facts):
    assert core_facts["rings"] >= 2
    assert len(core_facts["parents"]) == len(core_facts["depth"]) == core_facts["rings"]
    assert core_facts["shapes"] >= 1
    assert core_facts["band_rings"] >= 1
    assert core_facts["geojson_type"] in {"Polygon", "MultiPolygon", "Feature"}
    assert core_facts["svg"]


PICKLE_WORK = """
    import json, pickle
    import numpy as np
    from marching_squares import bands, marching_squares

    yy, xx = np.mgrid[:24, :24]
    field = np.hypot(xx - 11.5, yy - 11.5)
    same = []
    for result in (marching_squares(field, 6.0), bands(field, 3.0, 8.0)):
        again = pickle.loads(pickle.dumps(result))
        same.append(
            type(again) is type(result)
            and np.array_equal(again.vertices, result.vertices)
            and np.array_equal(again.offsets, result.offsets)
            and np.array_equal(again.closed, result.closed)
        )
    print(json.dumps({"same": same, "blocked_imported": imported_blocked()}))
"""


def test_results_pickle_without_optional_packages():
    facts = run_blocked_json(PICKLE_WORK)
    assert facts["same"] == [True, True]
    assert facts["blocked_imported"] == []


def test_core_never_imports_an_optional_package(core_facts):
    assert core_facts["blocked_imported"] == []


def test_core_agrees_with_the_full_environment(core_facts):
    """The blocked run computes what an ordinary run computes."""
    normal = subprocess.run(
        [sys.executable, "-c", textwrap.dedent(CORE_WORK.replace("imported_blocked()", "[]"))],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert normal.returncode == 0, normal.stderr
    assert json.loads(normal.stdout.strip().splitlines()[-1]) == core_facts


NEEDS_EXTRA = """
    import json
    import numpy as np
    from marching_squares import marching_squares

    c = marching_squares([[0, 0, 0], [0, 1, 0], [0, 0, 0]], 0.5)
    call = {call!r}
    try:
        eval(call, {{"c": c}})
        print(json.dumps({{"raised": None}}))
    except ImportError as exc:
        print(json.dumps({{"raised": str(exc)}}))
"""


@pytest.mark.parametrize(
    ("call", "package", "extra"),
    [
        ("c.to_shapely()", "shapely", "geo"),
        ("c.plot()", "matplotlib", "plot"),
    ],
)
def test_optional_feature_names_its_extra(call, package, extra):
    facts = run_blocked_json(NEEDS_EXTRA.format(call=call))
    message = facts["raised"]
    assert message is not None, f"{call} did not raise ImportError with {package} blocked"
    assert package in message
    assert f'pip install "marching-squares[{extra}]"' in message


# -- the command line without optional packages ------------------------------

CLI_RUN = """
    import runpy, sys
    sys.argv = ["marching-squares", *sys.argv[1:]]
    try:
        runpy.run_module("marching_squares", run_name="__main__")
    except SystemExit as exc:
        code = exc.code or 0
    else:
        code = 0
    print("BLOCKED-IMPORTED:", imported_blocked())
    sys.exit(code)
"""


@pytest.mark.parametrize("argument", ["--help", "--version"])
def test_command_line_help_and_version_without_optional_packages(argument):
    result = run_blocked(CLI_RUN, argument)
    assert result.returncode == 0, result.stderr
    assert "marching-squares" in result.stdout
    assert "BLOCKED-IMPORTED: []" in result.stdout


def test_trace_help_without_optional_packages():
    result = run_blocked(CLI_RUN, "trace", "--help")
    assert result.returncode == 0, result.stderr
    assert "usage: marching-squares trace" in result.stdout


def test_trace_without_pillow_names_the_cli_extra(tmp_path):
    image = tmp_path / "in.png"
    image.write_bytes(b"not really a png")
    result = run_blocked(CLI_RUN, "trace", str(image), "-o", str(tmp_path / "out.svg"))
    assert result.returncode == 1
    assert 'pip install "marching-squares[cli]"' in result.stderr
    assert result.stderr.count("\n") == 1, "the error is one line"


# -- every import_optional call names an extra that installs the module ------

PACKAGE_DIR = Path(marching_squares.__file__).resolve().parent
PYPROJECT = PACKAGE_DIR.parent / "pyproject.toml"


def import_optional_calls() -> list[tuple[str, str, str]]:
    """(file, module, extra) of every literal ``import_optional(...)`` call in the package."""
    calls = []
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for node in ast.walk(tree):
            if not (
                isinstance(node, ast.Call) and getattr(node.func, "id", None) == "import_optional"
            ):
                continue
            keywords = {k.arg: k.value for k in node.keywords}
            module, extra = node.args[0], keywords["extra"]
            if isinstance(module, ast.Constant) and isinstance(extra, ast.Constant):
                calls.append((path.name, module.value, extra.value))
    return calls


def extra_distributions(extra: str) -> set[str]:
    """Normalised names of the distributions an extra installs, self-references expanded."""
    table = tomllib.loads(PYPROJECT.read_text(encoding="utf-8"))["project"]["optional-dependencies"]
    names, pending, seen = set(), [extra], set()
    while pending:
        current = pending.pop()
        if current in seen:
            continue
        seen.add(current)
        for spec in table[current]:
            match = re.match(r"([A-Za-z0-9_.\-]+)(?:\[([^\]]*)\])?", spec)
            name = re.sub(r"[-_.]+", "-", match.group(1)).lower()
            if name == "marching-squares":
                pending.extend(e.strip() for e in match.group(2).split(","))
            else:
                names.add(name)
    return names


def test_the_package_uses_import_optional():
    assert {module.partition(".")[0] for _, module, _ in import_optional_calls()} >= {"PIL"}


@pytest.mark.parametrize(("file", "module", "extra"), import_optional_calls())
def test_import_optional_names_an_extra_that_installs_the_module(file, module, extra):
    top = module.partition(".")[0]
    providers = importlib.metadata.packages_distributions().get(top)
    assert providers, f"{file}: {top} is not installed here, cannot tell its distribution"
    provided = {re.sub(r"[-_.]+", "-", name).lower() for name in providers}
    assert provided & extra_distributions(extra), (
        f"{file}: import_optional({module!r}, extra={extra!r}) but extra {extra!r} "
        f"installs none of {sorted(provided)}"
    )
