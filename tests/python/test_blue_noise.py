# SPDX-License-Identifier: MIT
"""strata.Film(blue_noise=True): the CLI's --blue-noise bits, pixel errors whose spectrum is
blue (little low-frequency energy), and a ValueError naming blue_noise for samplers without
tables."""
import numpy as np
import pytest

import strata

WITH_TABLES = ["lattice", "pmj02", "sobol"]


def low_frequency_share(error):
    """The share of the error image's energy below a quarter of Nyquist, over white noise's."""
    n = error.shape[0]
    spectrum = np.abs(np.fft.fft2(error - error.mean())) ** 2
    f = np.fft.fftfreq(n) * 2  # fractions of Nyquist
    radius = np.hypot(f[:, None], f[None, :])
    low = (radius < 0.25) & (radius > 0)
    return spectrum[low].sum() / spectrum.sum() / (low.sum() / (n * n - 1))


@pytest.mark.parametrize("sampler", WITH_TABLES)
def test_blue_noise_matches_the_cli(cli, tmp_path, sampler):
    theirs = cli(["generate", "--sampler", sampler, "--width", "70", "--height", "3", "--spp", "4",
                  "--seed", "2", "--lens", "--blue-noise"], tmp_path / "film.npy")
    film = strata.Film(sampler=sampler, width=70, height=3, spp=4, seed=2, lens=True,
                       blue_noise=True)
    assert film.blue_noise
    assert np.array_equal(theirs.view(np.uint32), film.generate().view(np.uint32))


@pytest.mark.parametrize("sampler", WITH_TABLES)
@pytest.mark.parametrize("spp", [1, 4])
def test_pixel_errors_are_blue(sampler, spp):
    # A smooth bump over each pixel's image samples: the 64 x 64 error image.
    film = strata.Film(sampler=sampler, width=64, height=64, spp=spp, seed=5, blue_noise=True)
    xy = film.generate().astype(np.float64)
    f = np.exp(-((xy[..., 0] - 0.5) ** 2 + (xy[..., 1] - 0.5) ** 2) / 0.08)
    assert low_frequency_share(f.mean(axis=2) - f.mean()) < 0.5


@pytest.mark.parametrize("sampler", ["zero-two", "zsobol", "pmj02bn", "random"])
def test_samplers_without_tables_refuse_it(sampler):
    with pytest.raises(ValueError, match="blue_noise is not available for the"):
        strata.Film(sampler=sampler, blue_noise=True)
