# SPDX-License-Identifier: MIT
"""scipy.stats.qmc engines backed by strata.

Subclasses of scipy's ``QMCEngine``, so ``random``, ``reset``, ``fast_forward``, ``integers`` and
``scipy.stats.qmc.discrepancy`` work unchanged::

    >>> from scipy.stats import qmc
    >>> import strata.qmc
    >>> sobol = strata.qmc.Sobol(d=2, seed=7)
    >>> qmc.discrepancy(sobol.random_base2(10))

``scramble=True`` means strata's randomization of each sequence (Sobol': hash-based Owen
scrambling; Halton and Hammersley: random digit permutations), seeded from ``seed``, which takes
what scipy's engines take (None, an int or a ``numpy.random.Generator``).
"""
import warnings

import numpy as np
from scipy.stats import qmc as _scipy_qmc

from . import _strata

__all__ = ["Sobol", "Halton", "Hammersley", "HaltonZaremba", "HammersleyZaremba", "VanDerCorput"]


class _StrataEngine(_scipy_qmc.QMCEngine):
    """Points of one strata sequence; the engine state is only the count drawn so far."""

    _sequence = None
    _scramble_name = "digit-permutation"
    _max_dims = None

    def __init__(self, d, *, scramble=True, seed=None, optimization=None):
        if self._max_dims is not None and not 1 <= int(d) <= self._max_dims:
            raise ValueError(f"d must be in [1, {self._max_dims}] for {type(self).__name__}, "
                             f"got {d}")
        super().__init__(d=d, optimization=optimization, seed=seed)
        self.scramble = bool(scramble)
        # One 64-bit strata seed, drawn once from the engine's generator (which advances a
        # Generator passed in, as scipy's engines do): reset() keeps the same sequence.
        self._strata_seed = int(self.rng.integers(0, 2**63, dtype=np.int64)) if scramble else 0

    def __getattr__(self, name):
        # Reached only for a missing attribute.  On an object made by __new__ alone (no
        # __init__) every engine attribute is missing: say so rather than name one of them.
        if "_strata_seed" not in self.__dict__:
            raise AttributeError(f"this {type(self).__name__} is not initialised (made by "
                                 f"__new__ without __init__): no attribute {name!r}",
                                 name=name, obj=self)
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}",
                             name=name, obj=self)

    def _points(self, n):
        return _strata.points(self._sequence, n, start=self.num_generated, dims=self.d,
                              scramble=self._scramble_name if self.scramble else "none",
                              seed=self._strata_seed)

    def _random(self, n=1, *, workers=1):
        if n == 0:
            return np.empty((0, self.d))
        return self._points(n)

    def fast_forward(self, n):
        """Skip ``n`` points (no points are computed)."""
        self.num_generated += int(n)
        return self


class Sobol(_StrataEngine):
    """Sobol' points (Joe and Kuo's 1024 dimensions; pbrt-v4's matrices).

    scramble=True: strata's fast Owen scramble per dimension (``strata points --sequence sobol
    --scramble fast-owen --seed S``).
    """

    _sequence = "sobol"
    _scramble_name = "fast-owen"
    _max_dims = 1024

    def random(self, n=1, *, workers=1):
        total = self.num_generated + int(n)
        if n and total & (total - 1):
            warnings.warn("The balance properties of Sobol' points require n to be a power "
                          "of 2.", stacklevel=2)
        return super().random(n, workers=workers)

    def random_base2(self, m):
        """Draw 2**m points; refused unless the points drawn in all stay a power of two."""
        n = 2 ** int(m)
        total = self.num_generated + n
        if total & (total - 1):
            raise ValueError("The balance properties of Sobol' points require n to be a power "
                             f"of 2. {self.num_generated} points have been previously "
                             f"generated, then: n={self.num_generated}+2**{m}={total}. If you "
                             "still want to do this, the function 'Sobol.random()' can be used.")
        return super().random(n)


class Halton(_StrataEngine):
    """Halton points, one prime per coordinate; scramble=True: random digit permutations."""

    _sequence = "halton"


class HaltonZaremba(_StrataEngine):
    """Halton points with Zaremba's folded radical inverse."""

    _sequence = "halton-zaremba"


class _FixedCountEngine(_StrataEngine):
    """Hammersley sets: the first coordinate is i / n, so the set's size is fixed up front."""

    def __init__(self, d, n, *, scramble=True, seed=None, optimization=None):
        if int(n) < 1:
            raise ValueError(f"n must be at least 1, got {n}")
        self.n = int(n)
        super().__init__(d, scramble=scramble, seed=seed, optimization=optimization)

    def _points(self, n):
        if self.num_generated + n > self.n:
            raise ValueError(f"this {type(self).__name__} set has n={self.n} points; "
                             f"{self.num_generated} drawn, {n} more asked for")
        # Only the points asked for, of the one set of self.n: O(n) per call, and values that
        # depend on the set's size alone, not on how the draws split it.
        return _strata.points(self._sequence, n, start=self.num_generated, dims=self.d,
                              scramble=self._scramble_name if self.scramble else "none",
                              seed=self._strata_seed, total=self.n)


class Hammersley(_FixedCountEngine):
    """Hammersley points: (i / n, Halton coordinates), a set of n points fixed up front."""

    _sequence = "hammersley"


class HammersleyZaremba(_FixedCountEngine):
    """Hammersley with Zaremba's folded radical inverse."""

    _sequence = "hammersley-zaremba"


class VanDerCorput(_StrataEngine):
    """van der Corput (d=1); scramble=True: an XOR scramble (a random digital shift)."""

    _sequence = "vdc"
    _scramble_name = "xor"
    _max_dims = 1
