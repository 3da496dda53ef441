# SPDX-License-Identifier: MIT
"""strata.dask on a real distributed engine: a distributed.LocalCluster of two worker processes.

Expected values are strata's own in-process calls (strata.points, Film.generate), themselves
checked against the CLI and the references elsewhere: what is tested here is that chunking,
pickling and scheduling change nothing, bit for bit.
"""
import pickle

import numpy as np
import pytest
from distributed import Client, LocalCluster

import strata
import strata.dask
import strata.qmc


@pytest.fixture(scope="module")
def client():
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=40)
    with Client(cluster) as c:
        yield c
    cluster.close()


def bits(a):
    return np.ascontiguousarray(a).view(np.uint32 if a.dtype.itemsize == 4 else np.uint64)


POINTS = [
    dict(sequence="sobol", dims=5, scramble="fast-owen", seed=11),
    dict(sequence="halton", dims=4, scramble="digit-permutation", seed=3),
    dict(sequence="hammersley", dims=3, scramble="xor", seed=8),
    dict(sequence="hammersley-zaremba", dims=2),
]


@pytest.mark.parametrize("request_", POINTS, ids=lambda r: r["sequence"])
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_points_equal_one_call_for_every_chunking_on_the_cluster(client, request_, dtype):
    count, start = 300, 37
    expected = strata.points(count=count, start=start, dtype=dtype, **request_)
    for chunks in (1, 7, 256, count - 1, count, 5000):
        x = strata.dask.points(count=count, start=start, dtype=dtype, chunks=chunks, **request_)
        assert x.shape == expected.shape and x.dtype == expected.dtype
        assert x.numblocks[0] == -(-count // chunks)
        got = client.compute(x).result()
        assert np.array_equal(bits(got), bits(expected)), chunks


def test_hammersley_chunks_are_points_of_the_one_set():
    # The first coordinate is i / N of the whole request, not of a chunk.
    x = strata.dask.points("hammersley", 12, dims=2, chunks=5).compute(scheduler="synchronous")
    assert np.array_equal(x[:, 0], np.arange(12) / 12)


def test_points_do_not_depend_on_the_scheduler(client):
    args = dict(sequence="sobol", count=3000, dims=3, scramble="owen", seed=2, chunks=333)
    expected = strata.points(args["sequence"], args["count"], dims=3, scramble="owen", seed=2)
    x = strata.dask.points(**args)
    for scheduler in ("synchronous", "threads", "processes"):
        assert np.array_equal(bits(x.compute(scheduler=scheduler)), bits(expected)), scheduler
    assert np.array_equal(bits(client.compute(x).result()), bits(expected))


@pytest.mark.parametrize("sampler", ["zero-two", "sobol", "zsobol", "halton", "pmj02"])
def test_films_equal_generate_for_every_row_chunking_on_the_cluster(client, sampler):
    film = strata.Film(sampler=sampler, width=13, height=10, spp=4, lens=True, time=True,
                       arrays_1d=(3,), seed=5, frame=1)
    for layout in ("interleaved", "planes"):
        for dtype in (np.float32, np.uint32):
            expected = film.generate(layout=layout, dtype=dtype)
            for chunks in (1, 3, 10):
                x = film.to_dask(chunks, layout=layout, dtype=dtype)
                assert x.shape == expected.shape
                got = client.compute(x).result()
                assert np.array_equal(bits(got), bits(expected)), (layout, chunks)


def test_a_cluster_reduction_equals_the_in_process_one(client):
    # A QMC estimate as a user writes it: the mean of a product over the chunks' points.
    x = strata.dask.points("sobol", 2**16, dims=4, scramble="fast-owen", seed=1, chunks=3000)
    cluster = client.compute((1.0 + (x - 0.5)).prod(axis=1).mean()).result()
    points = strata.points("sobol", 2**16, dims=4, scramble="fast-owen", seed=1)
    local = (1.0 + (points - 0.5)).prod(axis=1).mean()
    assert abs(cluster - local) < 1e-12
    assert abs(cluster - 1.0) < 1e-3  # the integral is 1


def test_films_and_engines_pickle_to_the_same_values():
    film = strata.Film(sampler="lattice", width=8, height=6, spp=8, lens=True, seed=4,
                       frame=3, blue_noise=True, arrays_2d=(2,))
    again = pickle.loads(pickle.dumps(film))
    assert again.columns == film.columns and again.shape == film.shape
    assert (again.seed, again.frame, again.blue_noise) == (4, 3, True)
    assert np.array_equal(bits(again.generate()), bits(film.generate()))
    for engine in (strata.qmc.Sobol(3, seed=2), strata.qmc.Halton(2, seed=9),
                   strata.qmc.Hammersley(2, n=64, seed=1)):
        engine.random(8)
        copy = pickle.loads(pickle.dumps(engine))
        assert np.array_equal(copy.random(8), engine.random(8)), type(engine).__name__
    with pytest.raises(ValueError, match="not a pickled strata.Film"):
        strata.Film.__new__(strata.Film).__setstate__((99,))


def test_bad_chunks_name_the_argument():
    with pytest.raises(ValueError, match="chunks must be in"):
        strata.dask.points("sobol", 10, chunks=0)
    with pytest.raises(TypeError, match="chunks must be an integer"):
        strata.dask.points("sobol", 10, chunks=2.5)
    with pytest.raises(ValueError, match="count must be in"):
        strata.dask.points("sobol", 0)
    with pytest.raises(ValueError, match="dims"):
        strata.dask.points("sobol", 10, dims=2000)
    film = strata.Film(width=4, height=3)
    with pytest.raises(ValueError, match="chunks must be in \\[1, 3\\]"):
        film.to_dask(4)
    with pytest.raises(ValueError, match="layout"):
        film.to_dask(1, layout="tiles")
    with pytest.raises(TypeError, match="strata.Film"):
        strata.dask.film_to_dask("film")


def test_graphs_carry_arguments_not_values():
    # A task holds the film's configuration, not its samples: the pickled graph of a film of
    # 8 million values stays small.
    film = strata.Film(width=1024, height=512, spp=16)
    x = film.to_dask(64)
    assert len(pickle.dumps(dict(x.__dask_graph__()))) < 64 * 1024
