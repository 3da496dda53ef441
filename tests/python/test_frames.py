# SPDX-License-Identifier: MIT
"""strata.Film(frame=...): frame 0 is the film without a frame, other frames are new
randomizations with the CLI's bits, and out-of-range frames are a ValueError naming frame."""
import numpy as np
import pytest

import strata


@pytest.mark.parametrize("sampler", strata.samplers())
def test_frame_zero_is_the_film_without_a_frame(sampler):
    plain = strata.Film(sampler=sampler, width=8, height=4, spp=16, seed=9, lens=True)
    zero = strata.Film(sampler=sampler, width=8, height=4, spp=16, seed=9, lens=True, frame=0)
    assert zero.frame == 0
    assert np.array_equal(plain.generate(dtype=np.uint32), zero.generate(dtype=np.uint32))


@pytest.mark.parametrize("sampler", strata.samplers())
def test_frames_randomize_anew(sampler):
    frames = [strata.Film(sampler=sampler, width=8, height=4, spp=16, seed=9, frame=f)
              .generate(dtype=np.uint32) for f in (0, 1, 2)]
    for a, b in ((0, 1), (1, 2)):
        # Independent randomizations agree on a value by chance only.
        assert np.mean(frames[a] == frames[b]) < 0.05


def test_frame_matches_the_cli(cli, tmp_path):
    theirs = cli(["generate", "--sampler", "lhs", "--width", "5", "--height", "3", "--spp", "4",
                  "--seed", "2", "--frame", "7"], tmp_path / "film.npy")
    film = strata.Film(sampler="lhs", width=5, height=3, spp=4, seed=2, frame=7)
    assert np.array_equal(theirs.view(np.uint32), film.generate().view(np.uint32))


@pytest.mark.parametrize("frame", [-1, 2**32, 2**70])
def test_out_of_range_frames_are_value_errors(frame):
    with pytest.raises(ValueError, match=r"frame must be in \[0, 4294967295\]"):
        strata.Film(frame=frame)


@pytest.mark.parametrize("frame", ["3", 1.0, True])
def test_frames_that_are_not_integers_are_type_errors(frame):
    with pytest.raises(TypeError, match="frame must be an integer"):
        strata.Film(frame=frame)


def test_numpy_integer_frames_are_accepted():
    assert strata.Film(frame=np.int64(5)).frame == 5
