# SPDX-License-Identifier: MIT
"""strata: stratified and low-discrepancy sample patterns for renderers and Monte Carlo.

    >>> import strata
    >>> film = strata.Film(sampler="zsobol", width=64, height=64, spp=16, lens=True)
    >>> samples = film.generate()            # numpy.float32, shape (64, 64, 16, 4)
    >>> film.columns
    ['image.x', 'image.y', 'lens.u', 'lens.v']

strata.Film          a film's samples as an (H, W, spp, D) array, filled in place
strata.points        the points of a sequence (the values of `strata points`)
strata.qmc           scipy.stats.qmc engines backed by strata (when scipy is installed)
"""
from ._strata import Film, isas, points, randomize_modes, samplers, sequences, version

__all__ = ["Film", "isas", "points", "randomize_modes", "samplers", "sequences", "version",
           "qmc"]
__version__ = version


def __getattr__(name):
    # strata.qmc imports scipy: only when asked for, so that `import strata` never needs it.
    if name == "qmc":
        import importlib
        module = importlib.import_module(".qmc", __name__)
        globals()["qmc"] = module
        return module
    raise AttributeError(f"module 'strata' has no attribute {name!r}")
