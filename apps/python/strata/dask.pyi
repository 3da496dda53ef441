# SPDX-License-Identifier: MIT
# Types of strata.dask (strata/dask.py).  The arrays are dask.array.Array, typed Any here so that
# a checker needs no stubs of dask's.
from typing import Any, Literal, Optional

import numpy.typing as npt

from ._strata import Film

def points(
    sequence: str,
    count: int,
    start: int = 0,
    dims: int = 1,
    scramble: str = "none",
    seed: int = 0,
    scramble_seed: Optional[int] = None,
    dtype: npt.DTypeLike = ...,
    total: int = 0,
    *,
    chunks: int = 2**20,
) -> Any: ...
def film_to_dask(
    film: Film,
    chunks: int = 64,
    *,
    dtype: npt.DTypeLike = ...,
    layout: Literal["interleaved", "planes"] = "interleaved",
    threads: int = 1,
) -> Any: ...
