# SPDX-License-Identifier: MIT
"""The package's types and metadata: mypy --strict (Debian's mypy) accepts a typed example of the
API against strata's stubs, the example runs, and importlib.metadata knows strata's version."""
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
