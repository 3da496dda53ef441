# SPDX-License-Identifier: MIT
# Types of the native module strata._strata (apps/python/module.cpp); checked by
# tests/python/test_typing.py with mypy --strict.
from typing import Any, Literal, Optional, Sequence

import numpy as np
import numpy.typing as npt

version: str

def samplers() -> list[str]: ...
def randomize_modes() -> list[str]: ...
def sequences() -> list[str]: ...
def isas() -> list[str]: ...
def max_dims(sequence: str) -> int: ...
def points(
    sequence: str,
    count: int,
    start: int = 0,
    dims: int = 1,
    scramble: str = "none",
    seed: int = 0,
    scramble_seed: Optional[int] = None,
    dtype: npt.DTypeLike = np.float64,
    total: int = 0,
    *,
    out: Optional[npt.NDArray[Any]] = None,
    threads: int = 0,
) -> npt.NDArray[Any]: ...

class Film:
    def __init__(
        self,
        *,
        sampler: str = "zero-two",
        width: int = 64,
        height: int = 64,
        spp: int = 16,
        seed: int = 0,
        lens: bool = False,
        time: bool = False,
        arrays_1d: Sequence[int] = (),
        arrays_2d: Sequence[int] = (),
        randomize: str = "default",
        jitter: bool = True,
        frame: int = 0,
        blue_noise: bool = False,
        isa: str = "auto",
    ) -> None: ...
    @staticmethod
    def from_scene(path: str, isa: str = "auto") -> Film: ...
    @property
    def columns(self) -> list[str]: ...
    def column(self, name: str) -> int: ...
    @property
    def spp(self) -> int: ...
    @property
    def strata(self) -> tuple[int, int]: ...
    @property
    def warnings(self) -> list[str]: ...
    @property
    def isa(self) -> str: ...
    @property
    def vectorized(self) -> bool: ...
    @property
    def reference_reason(self) -> str: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def sampler(self) -> str: ...
    @property
    def randomize(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def frame(self) -> int: ...
    @property
    def blue_noise(self) -> bool: ...
    @property
    def shape(self) -> tuple[int, int, int, int]: ...
    def generate(
        self,
        *,
        threads: int = 0,
        dtype: npt.DTypeLike = np.float32,
        rows: Optional[slice] = None,
        out: Optional[npt.NDArray[Any]] = None,
        layout: Literal["interleaved", "planes"] = "interleaved",
    ) -> npt.NDArray[Any]: ...
    def to_dask(
        self,
        chunks: int = 64,
        *,
        dtype: npt.DTypeLike = ...,
        layout: Literal["interleaved", "planes"] = "interleaved",
        threads: int = 1,
    ) -> Any: ...
    def __getstate__(self) -> tuple[Any, ...]: ...
    def __setstate__(self, state: tuple[Any, ...]) -> None: ...
    def draw(
        self,
        pixels: npt.ArrayLike,
        samples: npt.ArrayLike,
        dimension: int,
        size: int = 1,
        *,
        dtype: npt.DTypeLike = np.float32,
        out: Optional[npt.NDArray[Any]] = None,
        threads: int = 0,
    ) -> npt.NDArray[Any]: ...
