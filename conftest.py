"""What plain ``pytest`` collects besides ``tests/``: doctests and notebooks.

``testpaths`` (pyproject.toml) lists ``tests``, ``marching_squares`` and
``notebooks``.  This file decides what becomes a test there:

* every module of the ``marching_squares`` package contributes its docstring
  examples (as ``--doctest-modules`` would, but only for the package: the
  scripts in ``notebooks/solutions`` and the test modules are not imported
  for doctests);
* every tutorial notebook ``notebooks/NN-*.ipynb`` is executed by nbval, in
  the current environment, its outputs compared after the substitutions of
  ``tests/nbval_sanitize.cfg``.  Nothing else with an ``.ipynb`` suffix is.

Nothing here touches a run of a single test file such as
``pytest tests/test_cli.py``: only the files a run visits are collected.
Passing ``--nbval`` or ``--doctest-modules`` explicitly hands collection back
to those plugins' own rules.
"""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent
PACKAGE = ROOT / "marching_squares"
NOTEBOOKS = ROOT / "notebooks"
SANITIZE = ROOT / "tests" / "nbval_sanitize.cfg"

#: Files of the package that are not imported for doctests.
NO_DOCTESTS = {"__main__.py"}


def nbval_active(config) -> bool:
    """nbval is installed and its plugin loaded (not disabled by ``-p no:nbval``)."""
    return config.pluginmanager.hasplugin("nbval")


def is_package_module(path: Path) -> bool:
    """A ``.py`` file inside ``marching_squares/`` whose examples we run."""
    return path.suffix == ".py" and PACKAGE in path.parents and path.name not in NO_DOCTESTS


def is_tutorial_notebook(path: Path) -> bool:
    """One of the numbered notebooks directly in ``notebooks/``."""
    return path.suffix == ".ipynb" and path.parent == NOTEBOOKS and path.name[:2].isdigit()


def pytest_configure(config):
    if not nbval_active(config):
        return
    option = config.option
    if option.nbval_sanitize_with is None and not option.sanitize_with:
        option.nbval_sanitize_with = str(SANITIZE)
    if not option.nbval_kernel_name and not option.current_env:
        option.nbval_current_env = True


def pytest_collect_file(file_path: Path, parent):
    config = parent.config
    option = config.option
    if (
        is_package_module(file_path)
        and config.pluginmanager.hasplugin("doctest")
        and not option.doctestmodules
    ):
        from _pytest.doctest import DoctestModule

        return DoctestModule.from_parent(parent, path=file_path)
    if is_tutorial_notebook(file_path):
        if not nbval_active(config):
            return NotebookNeedsNbval.from_parent(parent, path=file_path)
        if not (option.nbval or option.nbval_lax):
            from nbval.plugin import IPyNbFile

            return IPyNbFile.from_parent(parent, path=file_path)
    return None


class NotebookNeedsNbval(pytest.File):
    """Stands for a notebook when nbval is missing: one skipped item."""

    def collect(self):
        yield NotebookSkipped.from_parent(self, name=self.path.name)


class NotebookSkipped(pytest.Item):
    def runtest(self):
        pytest.skip('running the notebooks needs nbval: pip install -e ".[test]"')

    def reportinfo(self):
        return self.path, None, f"notebook {self.path.name}"
