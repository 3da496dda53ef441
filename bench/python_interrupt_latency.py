# SPDX-License-Identifier: MIT
"""How long Ctrl-C takes to stop a long strata call from Python.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_interrupt_latency.py

For each call, five times: a thread sends SIGINT to the process 0.3 s into the call, and the
time from the signal to the KeyboardInterrupt is recorded (median and maximum printed).  Full
Owen scrambling runs on the scalar reference, the slowest path per value: the worst case.
"""
import os
import signal
import threading
import time

import numpy as np

import strata


def time_interrupts(call, attempts=5, delay=0.3):
    """Run `call` `attempts` times, each interrupted by SIGINT `delay` seconds in.

    Returns the seconds from each signal to its KeyboardInterrupt, the notes each exception
    carried, and how many calls finished before their interrupt (so were not measured).
    """
    delays, notes, finished = [], [], 0
    for _ in range(attempts):
        sent = []

        def interrupt():
            time.sleep(delay)
            sent.append(time.perf_counter())
            os.kill(os.getpid(), signal.SIGINT)

        thread = threading.Thread(target=interrupt)
        thread.start()
        try:
            call()
            finished += 1
        except KeyboardInterrupt as e:
            delays.append(time.perf_counter() - sent[0])
            notes.append(" ".join(getattr(e, "__notes__", [])))
        thread.join()
    return delays, notes, finished


def long_calls(threads=2, films=None):
    """The calls measured: full Owen (the scalar reference) and a fast sequence, seconds each.
    The films they use are appended to `films` when it is a list (to use them afterwards)."""
    film = strata.Film(sampler="sobol", randomize="owen", width=512, height=512, spp=64)
    wide = strata.Film(sampler="sobol", randomize="owen", width=4096, height=64, spp=64)
    if films is not None:
        films += [film, wide]
    out = np.empty(film.shape, np.float32)
    return {
        "Film.generate(out=) 512x512x64 owen": lambda: film.generate(out=out, threads=threads),
        "Film.generate() 4096x64x64 owen, 1 thread": lambda: wide.generate(threads=1),
        "points sobol owen 2^22 x 8": lambda: strata.points("sobol", 2**22, dims=8,
                                                            scramble="owen", dtype=np.float32),
        "points halton 2^26 x 2": lambda: strata.points("halton", 2**26, dims=2,
                                                        dtype=np.float32),
    }


def main():
    for name, call in long_calls().items():
        delays, _, finished = time_interrupts(call)
        if finished:
            print(f"{name}: {finished} calls finished before the interrupt (make it longer)")
        if delays:
            delays.sort()
            print(f"{name}: median {delays[len(delays) // 2] * 1000:.1f} ms, "
                  f"max {delays[-1] * 1000:.1f} ms")


if __name__ == "__main__":
    main()
