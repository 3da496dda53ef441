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
strata.dask          points and films as dask arrays, chunks computed by Dask's workers
"""
from ._strata import Film, isas, points, randomize_modes, samplers, sequences, version

__all__ = ["Film", "isas", "points", "randomize_modes", "samplers", "sequences", "version",
           "qmc", "dask"]
__version__ = version


def _film_to_dask(self, chunks=64, *, dtype="float32", layout="interleaved", threads=1):
    """The film's samples as a dask array, ``chunks`` rows per chunk (strata.dask.film_to_dask).

    Parameters
    ----------
    chunks : int
        Rows per chunk, in [1, height].
    dtype : numpy.float32 or numpy.uint32
        As for generate().
    layout : {"interleaved", "planes"}
        As for generate().
    threads : int
        Threads each chunk uses on its worker (1: Dask's workers are the parallelism).

    Returns
    -------
    dask.array.Array
        Bit for bit ``self.generate(dtype=dtype, layout=layout)``, whatever the chunks and the
        scheduler.

    Raises
    ------
    ValueError, TypeError
        As strata.dask.film_to_dask.
    """
    from .dask import film_to_dask
    return film_to_dask(self, chunks, dtype=dtype, layout=layout, threads=threads)


Film.to_dask = _film_to_dask


def __getattr__(name):
    # strata.qmc imports scipy and strata.dask imports dask: only when asked for, so that
    # `import strata` needs neither.
    if name in ("qmc", "dask"):
        import importlib
        module = importlib.import_module("." + name, __name__)
        globals()[name] = module
        return module
    raise AttributeError(f"module 'strata' has no attribute {name!r}")
