# SPDX-License-Identifier: MIT
"""A typed use of strata's Python API: tests/python/test_typing.py runs mypy --strict on it (the
stubs must describe the API), then runs it (the API must do what the stubs say)."""
import numpy as np
import numpy.typing as npt

import strata
import strata.dask
import strata.qmc


def film_mean(sampler: str, blue_noise: bool) -> float:
    film = strata.Film(sampler=sampler, width=8, height=4, spp=4, lens=True, blue_noise=blue_noise)
    samples: npt.NDArray[np.float32] = film.generate()
    height, width, spp, columns = film.shape
    assert samples.shape == (height, width, spp, columns)
    assert film.columns[film.column("lens.u")] == "lens.u"
    return float(samples.mean())


def ray_draws() -> npt.NDArray[np.float32]:
    film = strata.Film(sampler="pmj02", width=16, height=16, spp=8)
    pixels = np.arange(256, dtype=np.uint32)
    samples = np.zeros(256, dtype=np.uint32)
    return film.draw(pixels, samples, 6, 2)


def qmc_points(d: int) -> npt.NDArray[np.float64]:
    engine = strata.qmc.Sobol(d, seed=np.random.default_rng(3))
    first = engine.random_base2(4)
    engine.reset()
    again = engine.random(16)
    assert np.array_equal(first, again)
    hammersley = strata.qmc.Hammersley(d, 64, scramble=False)
    return np.concatenate([hammersley.random(10), hammersley.random(54)])


def on_dask(chunks: int) -> float:
    """A film as planes and points in chunks, through Dask's local scheduler."""
    film = strata.Film(sampler="sobol", width=8, height=4, spp=4, lens=True)
    planes = film.generate(layout="planes", threads=1)
    lazy = film.to_dask(chunks, layout="planes")
    assert np.array_equal(lazy.compute(scheduler="synchronous"), planes)
    points = strata.dask.points("halton", 100, dims=2, scramble="digit-permutation", seed=1,
                                chunks=chunks)
    return float(points.mean().compute(scheduler="synchronous"))


def main() -> None:
    names: list[str] = strata.samplers()
    assert "lattice" in names and strata.__version__ == strata.version
    print(f"{film_mean('lattice', True):.3f} {ray_draws().shape} {qmc_points(3).shape}")
    print(strata.points("halton", 4, dims=2, total=0).tolist())
    print(f"{on_dask(3):.3f}")


if __name__ == "__main__":
    main()
