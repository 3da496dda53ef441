# SPDX-License-Identifier: MIT
# Types of strata.qmc (strata/qmc.py).  At run time every engine subclasses
# scipy.stats.qmc.QMCEngine; scipy has no type information, so the stub declares the methods
# strata's engines have and takes no base class.
from typing import Any, Optional, Union

import numpy as np
import numpy.typing as npt

SeedLike = Union[None, int, np.random.Generator, np.random.RandomState]

class _StrataEngine:
    d: int
    num_generated: int
    scramble: bool
    rng: np.random.Generator
    def __init__(
        self, d: int, *, scramble: bool = True, seed: SeedLike = None, optimization: Optional[str] = None
    ) -> None: ...
    def random(self, n: int = 1, *, workers: int = 1) -> npt.NDArray[np.float64]: ...
    def integers(
        self,
        l_bounds: npt.ArrayLike,
        *,
        u_bounds: Optional[npt.ArrayLike] = None,
        n: int = 1,
        endpoint: bool = False,
        workers: int = 1,
    ) -> npt.NDArray[np.int64]: ...
    def reset(self) -> Any: ...
    def fast_forward(self, n: int) -> Any: ...

class Sobol(_StrataEngine):
    MAXDIM: int
    bits: int
    def __init__(
        self,
        d: int,
        *,
        scramble: bool = True,
        bits: Optional[int] = None,
        seed: SeedLike = None,
        optimization: Optional[str] = None,
    ) -> None: ...
    def random_base2(self, m: int) -> npt.NDArray[np.float64]: ...

class Halton(_StrataEngine): ...
class HaltonZaremba(_StrataEngine): ...

class _FixedCountEngine(_StrataEngine):
    n: int
    def __init__(
        self,
        d: int,
        n: int,
        *,
        scramble: bool = True,
        seed: SeedLike = None,
        optimization: Optional[str] = None,
    ) -> None: ...

class Hammersley(_FixedCountEngine): ...
class HammersleyZaremba(_FixedCountEngine): ...
class VanDerCorput(_StrataEngine): ...

__all__: list[str]
