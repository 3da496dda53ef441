# SPDX-License-Identifier: MIT
"""Issue 20's Python items: every method safe on an uninitialised object (by introspection),
Ctrl-C honoured within 100 ms during long calls, and integer arguments' error types."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import strata


def run_isolated(script):
    """Run `script` in a fresh interpreter (a crash there fails the test instead of pytest)."""
    env = dict(os.environ)
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(script)], env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, (f"exit status {done.returncode} (negative: killed by that "
                                  f"signal)\nstdout:\n{done.stdout}\nstderr:\n{done.stderr}")
    return done.stdout


def test_every_member_of_every_class_is_safe_uninitialised():
    # Guard: Film's methods check that their object was initialised (module.cpp: live()), and
    # strata.qmc's engines say so for missing attributes.  Film.__new__(Film).generate() crashed
    # the interpreter (SIGSEGV) and .shape returned garbage.
    out = run_isolated("""
        import inspect
        import strata, strata.qmc
        classes = [strata.Film] + [getattr(strata.qmc, n) for n in strata.qmc.__all__]
        candidates = [(), ("image.x",), (4,), (2, 4), ([0], [0], 5)]
        for cls in classes:
            for name in sorted(n for n in dir(cls) if not n.startswith("_")):
                member = inspect.getattr_static(cls, name)
                if isinstance(member, (staticmethod, classmethod)) or name == "from_scene":
                    continue  # not a method of an object
                if isinstance(member, (int, str)):
                    continue  # a class constant (Sobol.MAXDIM): no object involved
                messages = []
                for args in candidates:
                    obj = cls.__new__(cls)
                    try:
                        value = getattr(obj, name)
                        if callable(value):
                            value(*args)
                        messages.append("no error")
                    except Exception as e:  # noqa: BLE001 - any exception is the contract
                        messages.append(type(e).__name__ + ": " + str(e))
                    if not callable(getattr(cls, name, None)) or isinstance(member, property):
                        break  # a property: one access is the whole member
                reached = [m for m in messages if "not initialised" in m]
                print(cls.__name__, name, "ok" if reached else "NOT CHECKED: " + repr(messages))
        """)
    lines = out.splitlines()
    assert len(lines) > 20, out  # Film's members and the engines' random, reset, ...
    unchecked = [line for line in lines if not line.endswith(" ok")]
    assert not unchecked, "\n".join(unchecked)


def test_init_twice_is_refused_and_init_after_new_works():
    film = strata.Film(width=4, height=2, spp=1)
    with pytest.raises(TypeError, match="already initialised"):
        film.__init__(width=8)
    assert film.width == 4
    late = strata.Film.__new__(strata.Film)
    late.__init__(width=3, height=2, spp=1)
    assert late.generate().shape == (2, 3, 1, 2)
    with pytest.raises(TypeError, match="expected a strata.Film"):
        strata.Film.columns.fget(3)


def test_keyboard_interrupt_arrives_within_100_ms():
    # Guard: long calls run on a worker thread while this thread polls PyErr_CheckSignals every
    # 10 ms, stopping the engine through its stop token.  Ctrl-C was honoured only when the
    # call returned (3-5 s later for a 3-5 s call).
    bench = os.path.join(os.environ.get("STRATA_SOURCE_DIR",
                                        os.path.join(os.path.dirname(__file__), "..", "..")),
                         "bench")
    out = run_isolated(f"""
        import sys
        sys.path.insert(0, {bench!r})
        from python_interrupt_latency import long_calls, time_interrupts
        films = []
        calls = long_calls(films=films)
        for name in ["Film.generate(out=) 512x512x64 owen", "points sobol owen 2^22 x 8"]:
            delays, notes, finished = time_interrupts(calls[name], attempts=3)
            if finished:
                print(name, "NOT INTERRUPTED")
            print(name.replace(" ", "_"), min(delays), max(delays), "partly filled" in notes[0])
        # The interrupted film still works.
        assert films[0].generate(rows=slice(0, 1), threads=1).shape == (1, 512, 64, 2)
        """)
    results = {}
    for line in out.splitlines():
        assert "NOT INTERRUPTED" not in line, out
        name, best, worst, noted = line.rsplit(" ", 3)
        results[name] = (float(best), float(worst), noted == "True")
    assert set(results) == {"Film.generate(out=)_512x512x64_owen", "points_sobol_owen_2^22_x_8"}, out
    for name, (best, worst, noted) in results.items():
        # The best of three: the machine is shared, a single late wake-up is not the code's.
        assert best < 0.1, f"{name}: KeyboardInterrupt {best * 1000:.0f} ms after SIGINT"
        # A caller's out= is left partly filled, and the exception says so; new arrays are
        # discarded, so nothing needs saying.
        assert noted == name.startswith("Film.generate(out=)"), (name, out)


@pytest.mark.parametrize("sizes, error", [
    ([2**70], ValueError),
    ([-1], ValueError),
    ([0], ValueError),
    ([65537], ValueError),
    ([np.int64(2**40)], ValueError),
    (["4"], TypeError),
    ([4.0], TypeError),
    ([True], TypeError),
    ("44", TypeError),
    (4, TypeError),
])
def test_array_sizes_raise_the_documented_error_types(sizes, error):
    # Guard: sizes are Python integers or integer-likes (__index__), compared as Python integers.
    # [2**70] raised RuntimeError, and numpy.array([4, 2]) raised TypeError.
    with pytest.raises(error, match="arrays_1d"):
        strata.Film(width=2, height=2, spp=1, arrays_1d=sizes)


def test_array_sizes_take_numpy_integers():
    plain = strata.Film(width=2, height=2, spp=2, arrays_1d=[4, 2], arrays_2d=(3,))
    for sizes in (np.array([4, 2]), np.array([4, 2], dtype=np.uint8), [np.int32(4), np.int64(2)]):
        film = strata.Film(width=2, height=2, spp=2, arrays_1d=sizes,
                           arrays_2d=np.array([3], dtype=np.int16))
        assert film.columns == plain.columns
        np.testing.assert_array_equal(film.generate(), plain.generate())
