# SPDX-License-Identifier: MIT
"""Shared fixtures: the CLI binary (the reference the binding must match) and a scratch dir."""
import os
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("STRATA_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("STRATA_CLI does not name the strata binary (run through ctest)")

    def run(args, out):
        subprocess.run([path] + args + ["--out", str(out)], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return np.load(out)

    return run


@pytest.fixture(scope="session")
def source_dir():
    return os.environ.get("STRATA_SOURCE_DIR",
                          os.path.join(os.path.dirname(__file__), "..", ".."))
