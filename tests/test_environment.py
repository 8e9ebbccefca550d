"""environment.yml (conda, Binder) must say what pyproject.toml says.

Same package set (runtime dependencies plus the ``notebooks`` and ``test``
extras, pip names mapped to conda-forge names), the same lower bounds, the
Python pin equal to ``requires-python``, the conda-forge channel, the
environment name, and an editable install of the package itself through pip.

The YAML file is read by a tiny parser written for its simple shape (a
mapping of scalars and block lists, one nested ``pip:`` list), so PyYAML is
not a test dependency; when PyYAML happens to be installed, the tiny parser
is checked against it.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    tomllib = pytest.importorskip("tomli")

ROOT = Path(__file__).resolve().parent.parent
ENVIRONMENT = ROOT / "environment.yml"
PYPROJECT = ROOT / "pyproject.toml"

#: pip (PyPI) name -> conda-forge name, where they differ.
PIP_TO_CONDA: dict[str, str] = {}

#: Packages the conda file lists for conda's own sake, not from pyproject.
CONDA_ONLY = {"python", "pip"}


def parse_simple_yaml(text: str):
    """Parse the subset of YAML environment.yml uses.

    Top-level ``key: value`` and ``key:`` followed by a block list of
    ``- item`` lines; a list item may itself be ``name:`` followed by a more
    deeply indented block list (conda's ``- pip:``).  Comments and blank
    lines are ignored.
    """
    result: dict[str, object] = {}
    current_list = None  # the top-level list being filled
    nested = None  # the nested list of a "- name:" item
    nested_indent = None
    for raw in text.splitlines():
        line = raw.split(" #")[0].rstrip() if not raw.lstrip().startswith("#") else ""
        if not line.strip():
            continue
        indent = len(line) - len(line.lstrip())
        body = line.strip()
        if indent == 0:
            key, _, value = body.partition(":")
            assert _, f"not a mapping line: {raw!r}"
            value = value.strip()
            if value:
                result[key.strip()] = value
                current_list = None
            else:
                current_list = []
                result[key.strip()] = current_list
            nested = None
            continue
        assert body.startswith("- "), f"unsupported line: {raw!r}"
        item = body[2:].strip()
        if nested is not None and indent > nested_indent:
            nested.append(item)
            continue
        assert current_list is not None, f"list item outside a list: {raw!r}"
        if item.endswith(":"):
            nested = []
            nested_indent = indent
            current_list.append({item[:-1].strip(): nested})
        else:
            nested = None
            current_list.append(item)
    return result


def split_spec(spec: str) -> tuple[str, str]:
    """'numpy>=1.26' -> ('numpy', '>=1.26'); names normalised (PEP 503)."""
    match = re.fullmatch(r"\s*([A-Za-z0-9_.\-]+)\s*(\[[^\]]*\])?\s*(.*?)\s*", spec)
    assert match, f"cannot parse requirement {spec!r}"
    name = re.sub(r"[-_.]+", "-", match.group(1)).lower()
    return name, match.group(3).replace(" ", "")


@pytest.fixture(scope="module")
def environment():
    return parse_simple_yaml(ENVIRONMENT.read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def project():
    return tomllib.loads(PYPROJECT.read_text(encoding="utf-8"))["project"]


def pyproject_requirements(project) -> dict[str, str]:
    """Runtime + notebooks + test requirements; self-references left out."""
    specs = list(project["dependencies"])
    extras = project.get("optional-dependencies", {})
    for extra in ("notebooks", "test"):
        specs += extras.get(extra, [])
    own = split_spec(project["name"])[0]
    requirements: dict[str, str] = {}
    for spec in specs:
        name, bound = split_spec(spec.split(";")[0])
        if name == own:
            continue
        assert requirements.get(name, bound) == bound, f"{name} has two different bounds"
        requirements[PIP_TO_CONDA.get(name, name)] = bound
    return requirements


def conda_requirements(environment) -> dict[str, str]:
    requirements = {}
    for item in environment["dependencies"]:
        if isinstance(item, dict):
            continue
        name, bound = split_spec(item)
        requirements[name] = bound
    return requirements


def test_parser_handles_the_file_shape():
    text = "name: x\nchannels:\n  - a\n# c\ndependencies:\n  - p>=1\n  - pip:\n      - -e .\n"
    assert parse_simple_yaml(text) == {
        "name": "x",
        "channels": ["a"],
        "dependencies": ["p>=1", {"pip": ["-e ."]}],
    }


def test_parser_agrees_with_pyyaml_when_available(environment):
    yaml = pytest.importorskip("yaml")
    assert yaml.safe_load(ENVIRONMENT.read_text(encoding="utf-8")) == environment


def test_name_and_channel(environment):
    assert environment["name"] == "marching-squares"
    assert environment["channels"] == ["conda-forge"]


def test_same_packages_and_lower_bounds(environment, project):
    conda = conda_requirements(environment)
    pip = pyproject_requirements(project)
    conda_packages = {k: v for k, v in conda.items() if k not in CONDA_ONLY}
    assert set(conda_packages) == set(pip), (
        f"only in environment.yml: {sorted(set(conda_packages) - set(pip))}; "
        f"only in pyproject.toml: {sorted(set(pip) - set(conda_packages))}"
    )
    for name, bound in pip.items():
        assert conda_packages[name] == bound, f"{name}: {conda_packages[name]!r} != {bound!r}"
        assert bound.startswith(">="), f"{name} should have a lower bound, got {bound!r}"


def test_python_pin_equals_requires_python(environment, project):
    conda = conda_requirements(environment)
    assert conda["python"] == project["requires-python"].replace(" ", "")


def test_package_itself_installed_editable_with_pip(environment):
    conda = conda_requirements(environment)
    assert "pip" in conda
    nested = [item for item in environment["dependencies"] if isinstance(item, dict)]
    assert nested == [{"pip": ["-e ."]}]
