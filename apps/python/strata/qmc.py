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
what scipy's engines take (None, an int, a ``numpy.random.Generator`` or a
``numpy.random.RandomState``).  ``d=0`` gives points of no coordinates, as scipy's engines do,
and ``scipy.integrate.qmc_quad`` (scipy 1.10: ``scipy.integrate._quadrature._qmc_quad``) takes
every engine: it rebuilds engines from ``_init_quad``.
"""
import operator
import warnings

import numpy as np
from scipy.stats import qmc as _scipy_qmc

from . import _strata

__all__ = ["Sobol", "Halton", "Hammersley", "HaltonZaremba", "HammersleyZaremba", "VanDerCorput"]


def _index(value, name):
    """An integer argument as a Python int, or TypeError naming it (bools are refused)."""
    if isinstance(value, bool):
        raise TypeError(f"{name} must be an integer, got bool")
    try:
        return operator.index(value)
    except TypeError:
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}") from None


def _draw_seed(rng):
    """strata's 64-bit seed from the engine's generator: a Generator or a RandomState."""
    if isinstance(rng, np.random.RandomState):
        return int(rng.randint(0, 2**63, dtype=np.int64))
    return int(rng.integers(0, 2**63, dtype=np.int64))


def _strata_max_dims(sequence):
    """The coordinates a Halton-family sequence has: one per prime strata holds (+1 Hammersley)."""
    return int(_strata.max_dims(sequence))


class _StrataEngine(_scipy_qmc.QMCEngine):
    """Points of one strata sequence; the engine state is only the count drawn so far."""

    _sequence = None
    _scramble_name = "digit-permutation"
    _max_dims = None

    def __init__(self, d, *, scramble=True, seed=None, optimization=None):
        d = _index(d, "d")
        most = self._max_dims if self._max_dims is not None else _strata_max_dims(self._sequence)
        if not 0 <= d <= most:
            raise ValueError(f"d must be in [0, {most}] for {type(self).__name__}, got {d}")
        super().__init__(d=d, optimization=optimization, seed=seed)
        self.scramble = bool(scramble)
        # What scipy.integrate's qmc_quad passes to type(engine)(seed=..., **_init_quad) to make
        # independent randomizations of this engine.
        self._init_quad = {"d": d, "scramble": True, "optimization": optimization}
        # One 64-bit strata seed, drawn once from the engine's generator (which advances a
        # Generator or RandomState passed in, as scipy's engines do): reset() keeps the sequence.
        self._strata_seed = _draw_seed(self.rng) if scramble else 0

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
        n = _index(n, "n")
        if n < 0:
            raise ValueError(f"n must be a non-negative integer, got {n}")
        _index(workers, "workers")  # scipy's spelling; strata's points use every core anyway
        if n == 0 or self.d == 0:
            return np.empty((n, self.d))
        return self._points(n)

    def fast_forward(self, n):
        """Skip ``n`` points (no points are computed).

        Parameters
        ----------
        n : int
            Points to skip.

        Returns
        -------
        The engine itself.
        """
        self.num_generated += int(n)
        return self


class Sobol(_StrataEngine):
    """Sobol' points (Joe and Kuo's 1024 dimensions; pbrt-v4's matrices).

    Parameters
    ----------
    d : int
        Coordinates per point, in [0, 1024] (``MAXDIM``).
    scramble : bool
        True: strata's fast Owen scramble per dimension (``strata points --sequence sobol
        --scramble fast-owen --seed S``); False: the plain sequence.
    bits : int or None
        Bits of every value, in [1, 32]; None is 32 (strata's fractions have 32 bits).
    seed : None, int, numpy.random.Generator or numpy.random.RandomState
        Where the scramble's 64-bit seed is drawn from, as scipy's engines take it.
    optimization : None
        scipy's post-processing of the points (None, "random-cd" or "lloyd").

    Raises
    ------
    ValueError
        d or bits out of range, named with the range.
    TypeError
        A non-integer d or bits.
    """

    _sequence = "sobol"
    _scramble_name = "fast-owen"
    _max_dims = 1024
    MAXDIM = 1024  #: scipy's name for the dimensions the engine has

    def __init__(self, d, *, scramble=True, bits=None, seed=None, optimization=None):
        # strata's Sobol' values have 32 bits: bits=None or 32 keeps them, fewer truncates them
        # to that many (scipy's meaning: values on a grid of 2**-bits); more have no meaning.
        bits = 32 if bits is None else _index(bits, "bits")
        if not 1 <= bits <= 32:
            raise ValueError(f"bits must be in [1, 32] for strata's Sobol' points (32-bit "
                             f"fractions), got {bits}")
        self.bits = bits
        super().__init__(d, scramble=scramble, seed=seed, optimization=optimization)
        self._init_quad["bits"] = bits

    def _points(self, n):
        points = super()._points(n)
        if self.bits < 32:
            points = np.floor(points * 2.0**self.bits) / 2.0**self.bits
        return points

    def random(self, n=1, *, workers=1):
        total = self.num_generated + int(n)
        if n and total & (total - 1):
            warnings.warn("The balance properties of Sobol' points require n to be a power "
                          "of 2.", stacklevel=2)
        return super().random(n, workers=workers)

    def random_base2(self, m):
        """Draw 2**m points; refused unless the points drawn in all stay a power of two.

        Parameters
        ----------
        m : int
            log2 of the points to draw.

        Returns
        -------
        numpy.ndarray
            Shape (2**m, d).

        Raises
        ------
        ValueError
            num_generated + 2**m is not a power of two.
        """
        n = 2 ** int(m)
        total = self.num_generated + n
        if total & (total - 1):
            raise ValueError("The balance properties of Sobol' points require n to be a power "
                             f"of 2. {self.num_generated} points have been previously "
                             f"generated, then: n={self.num_generated}+2**{m}={total}. If you "
                             "still want to do this, the function 'Sobol.random()' can be used.")
        return super().random(n)


class Halton(_StrataEngine):
    """Halton points, one prime per coordinate.

    Parameters
    ----------
    d : int
        Coordinates per point, in [0, the primes strata holds] (``strata._strata.max_dims``).
    scramble : bool
        True: a random permutation of each digit position (Faure and Tezuka), seeded from
        ``seed``; False: the plain sequence.
    seed : None, int, numpy.random.Generator or numpy.random.RandomState
        As scipy's engines take it.
    optimization : None
        As scipy's engines take it.

    Raises
    ------
    ValueError
        d out of range, named with the range.
    """

    _sequence = "halton"


class HaltonZaremba(_StrataEngine):
    """Halton points with Zaremba's folded radical inverse."""

    _sequence = "halton-zaremba"


class _FixedCountEngine(_StrataEngine):
    """Hammersley sets: the first coordinate is i / n, so the set's size is fixed up front.

    Parameters
    ----------
    d : int
        Coordinates per point (the first is i / n).
    n : int
        The set's size, in [1, 2^40]; draws in any pieces are points of this one set, O(n) in
        all.
    scramble, seed, optimization
        As for Halton.

    Raises
    ------
    ValueError
        d or n out of range, or more points drawn than the set has.
    """

    def __init__(self, d, n, *, scramble=True, seed=None, optimization=None):
        n = _index(n, "n")
        if not 1 <= n <= 2**40:
            raise ValueError(f"n must be in [1, 2^40], got {n}")
        self.n = n
        super().__init__(d, scramble=scramble, seed=seed, optimization=optimization)
        self._init_quad["n"] = n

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



def _sections_of(engine):
    """The Parameters / Raises sections of an engine's docstring, for its variants to share."""
    doc = engine.__doc__
    return doc[doc.index("    Parameters"):]


HaltonZaremba.__doc__ = ("Halton points with Zaremba's folded radical inverse: digit k of each "
                         "coordinate becomes\n    (d_k + k) mod b before the randomization.\n\n"
                         + _sections_of(Halton))
Hammersley.__doc__ = ("Hammersley points: (i / n, Halton coordinates), a set of n points fixed "
                      "up front.\n\n" + _sections_of(_FixedCountEngine))
HammersleyZaremba.__doc__ = ("Hammersley with Zaremba's folded radical inverse in the Halton "
                             "coordinates.\n\n" + _sections_of(_FixedCountEngine))
VanDerCorput.__doc__ = ("van der Corput points (d = 1); scramble=True: an XOR scramble (a random "
                        "digital shift).\n\n" + _sections_of(Halton).replace(
                            "in [0, the primes strata holds] (``strata._strata.max_dims``)",
                            "0 or 1"))
