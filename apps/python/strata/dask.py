# SPDX-License-Identifier: MIT
"""Dask arrays of strata's points and films, computed chunk by chunk on Dask's workers.

Every strata value is a pure function of its index (a point's, or a film pixel's and sample's),
so a chunk is simply the index range it covers, computed where the scheduler sends it: the
values are those of one in-process call, bit for bit, whatever the chunking (single points or
rows, sizes that are not powers of two) and whatever the scheduler (threads, processes, a
``distributed`` cluster of one machine or many)::

    >>> import strata.dask
    >>> x = strata.dask.points("sobol", 2**30, dims=4, scramble="fast-owen", seed=1,
    ...                        dtype="float32", chunks=2**24)
    >>> estimate = (x.prod(axis=1)).mean().compute()   # never held in one piece

On a multi-machine cluster only the scheduler address changes (``distributed.Client(
"tcp://host:8786")``); the graph carries only the arguments, and each worker builds what it
needs, so neither the code nor the bits change.
"""
import operator

import numpy as np
import dask.array as _da

from . import _strata

__all__ = ["points", "film_to_dask"]


def _count(value, name, low, high):
    """An integer argument in [low, high], or ValueError / TypeError naming it."""
    if isinstance(value, bool):
        raise TypeError(f"{name} must be an integer, got bool")
    try:
        value = operator.index(value)
    except TypeError:
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}") from None
    if not low <= value <= high:
        raise ValueError(f"{name} must be in [{low}, {high}], got {value}")
    return value


def _chunk_sizes(total, chunk):
    whole, rest = divmod(total, chunk)
    return (chunk,) * whole + ((rest,) if rest else ())


def _points_block(block_info=None, *, sequence, start, dims, scramble, seed, scramble_seed,
                  value_dtype, total):
    """One chunk of points: the index range of its place in the array."""
    (first, stop), _ = block_info[None]["array-location"]
    return _strata.points(sequence, stop - first, start=start + first, dims=dims,
                          scramble=scramble, seed=seed, scramble_seed=scramble_seed,
                          dtype=value_dtype, total=total)


def points(sequence, count, start=0, dims=1, scramble="none", seed=0, scramble_seed=None,
           dtype=np.float64, total=0, *, chunks=2**20):
    """Points start .. start + count - 1 of a sequence as a dask array of shape (count, dims).

    Parameters
    ----------
    sequence, count, start, dims, scramble, seed, scramble_seed, dtype, total
        As for :func:`strata.points`.  A Hammersley set's size is the whole request's
        (``total``, or ``start + count``), never a chunk's, so its first coordinate is i / N of
        the one set.
    chunks : int
        Points per chunk, in [1, 2^40]; the last chunk holds the rest.

    Returns
    -------
    dask.array.Array
        Chunks of ``chunks`` rows and every column; chunk k holds the points
        ``start + k * chunks ..``, computed by whichever worker runs it, equal bit for bit to
        ``strata.points(...)`` of the same arguments.

    Raises
    ------
    ValueError
        An argument out of its range (named, with the range), checked here, before any graph
        is built; the first and the last point are computed once to check the rest.
    TypeError
        A non-integer count, start or chunks.
    """
    count = _count(count, "count", 1, 2**40)
    start = _count(start, "start", 0, 2**64 - 1)
    chunks = _count(chunks, "chunks", 1, 2**40)
    total = _count(total, "total", 0, 2**40)
    dtype = np.dtype(dtype)
    if isinstance(sequence, str) and sequence.startswith("hammersley"):
        total = total or start + count
    arguments = dict(sequence=sequence, start=start, dims=dims, scramble=scramble, seed=seed,
                     scramble_seed=scramble_seed, value_dtype=dtype, total=total)
    # Every check of strata.points, on the first and the last index of the request.
    first = _strata.points(sequence, 1, start=start, dims=dims, scramble=scramble, seed=seed,
                           scramble_seed=scramble_seed, dtype=dtype, total=total)
    _strata.points(sequence, 1, start=start + count - 1, dims=dims, scramble=scramble,
                   seed=seed, scramble_seed=scramble_seed, dtype=dtype, total=total)
    width = first.shape[1]
    return _da.map_blocks(_points_block, chunks=(_chunk_sizes(count, chunks), (width,)),
                          dtype=dtype, meta=np.empty((0, width), dtype=dtype), **arguments)


def _film_block(block_info=None, *, film, axis, value_dtype, layout, threads):
    """One chunk of a film: the rows of its place in the array."""
    first, stop = block_info[None]["array-location"][axis]
    return film.generate(rows=slice(first, stop), dtype=value_dtype, layout=layout,
                         threads=threads)


def film_to_dask(film, chunks=64, *, dtype=np.float32, layout="interleaved", threads=1):
    """A film's samples as a dask array: strata.Film.to_dask.

    Parameters
    ----------
    film : strata.Film
        The film; it is pickled into the graph (its configuration, not its values).
    chunks : int
        Rows per chunk, in [1, film height]; the last chunk holds the rest.
    dtype : numpy.float32 or numpy.uint32
        As for :meth:`strata.Film.generate`.
    layout : {"interleaved", "planes"}
        (H, W, spp, D) chunked along H, or (D, H, W, spp) chunked along its H axis.
    threads : int
        Threads each chunk uses on its worker (0: all cores); 1 leaves the parallelism to
        Dask's workers.

    Returns
    -------
    dask.array.Array
        Equal bit for bit to ``film.generate(dtype=dtype, layout=layout)``.

    Raises
    ------
    ValueError
        chunks or threads out of range, or a layout or dtype generate() refuses.
    TypeError
        A non-integer chunks or threads, or something other than a strata.Film.
    """
    if not isinstance(film, _strata.Film):
        raise TypeError(f"film must be a strata.Film, got {type(film).__name__}")
    height, width, spp, columns = film.shape
    chunks = _count(chunks, "chunks", 1, height)
    threads = _count(threads, "threads", 0, 1024)
    # Every check of generate() (dtype, layout), on one row.
    probe = film.generate(rows=slice(0, 1), dtype=dtype, layout=layout, threads=1)
    rows = _chunk_sizes(height, chunks)
    if layout == "planes":
        shape_chunks, axis = ((columns,), rows, (width,), (spp,)), 1
    else:
        shape_chunks, axis = (rows, (width,), (spp,), (columns,)), 0
    return _da.map_blocks(_film_block, chunks=shape_chunks, dtype=probe.dtype,
                          meta=np.empty((0,) * 4, dtype=probe.dtype), film=film, axis=axis,
                          value_dtype=probe.dtype, layout=layout, threads=threads)
