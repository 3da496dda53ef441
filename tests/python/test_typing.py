# SPDX-License-Identifier: MIT
"""The package's types and metadata: mypy --strict (Debian's mypy) accepts a typed example of the
API against strata's stubs, the example runs, and importlib.metadata knows strata's version."""
import inspect
import importlib.metadata
import os
import subprocess
import sys

import strata

EXAMPLE = os.path.join(os.environ.get("STRATA_SOURCE_DIR", os.path.join(
    os.path.dirname(__file__), "..", "..")), "examples", "python", "typed_usage.py")


def test_the_stubs_type_check_a_typed_example_strictly(tmp_path):
    # The package is found where the tests import it from (PYTHONPATH), stubs and py.typed with it.
    run = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental",
                          "--cache-dir", str(tmp_path / "mypy-cache"), EXAMPLE],
                         capture_output=True, text=True, env=dict(os.environ))
    assert run.returncode == 0, run.stdout + run.stderr


def test_the_typed_example_runs():
    run = subprocess.run([sys.executable, EXAMPLE], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "(2, 256)" in run.stdout


def test_the_package_metadata_is_the_projects_version():
    assert importlib.metadata.version("strata") == strata.__version__
    if "STRATA_PROJECT_VERSION" in os.environ:
        assert strata.__version__ == os.environ["STRATA_PROJECT_VERSION"]


def test_public_docstrings_have_numpy_sections():
    # Every public callable documents its parameters, and those that raise say what, in NumPy
    # style (the sections numpydoc and IDEs read).
    import strata.dask
    import strata.qmc
    documented = {
        "strata.Film": (strata.Film, ("Parameters", "Raises")),
        "strata.Film.generate": (strata.Film.generate, ("Parameters", "Returns", "Raises")),
        "strata.Film.draw": (strata.Film.draw, ("Parameters", "Returns", "Raises")),
        "strata.Film.column": (strata.Film.column, ("Parameters", "Returns", "Raises")),
        "strata.Film.from_scene": (strata.Film.from_scene, ("Parameters", "Returns", "Raises")),
        "strata.Film.to_dask": (strata.Film.to_dask, ("Parameters", "Returns", "Raises")),
        "strata.points": (strata.points, ("Parameters", "Returns", "Raises")),
        "strata.dask.points": (strata.dask.points, ("Parameters", "Returns", "Raises")),
        "strata.dask.film_to_dask": (strata.dask.film_to_dask,
                                     ("Parameters", "Returns", "Raises")),
    }
    for name in strata.qmc.__all__:
        documented["strata.qmc." + name] = (getattr(strata.qmc, name), ("Parameters", "Raises"))
    missing = []
    for name, (obj, sections) in documented.items():
        doc = inspect.cleandoc(obj.__doc__ or "")
        for section in sections:
            if f"{section}\n" not in doc or f"{section}\n{'-' * len(section)}" not in doc:
                missing.append(f"{name}: {section}")
    assert not missing, missing
