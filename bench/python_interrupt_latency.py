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


def main():
    film = strata.Film(sampler="sobol", randomize="owen", width=512, height=512, spp=64)
    wide = strata.Film(sampler="sobol", randomize="owen", width=4096, height=64, spp=64)
    out = np.empty(film.shape, np.float32)
    calls = {
        "Film.generate(out=) 512x512x64 owen, 2 threads": lambda: film.generate(out=out, threads=2),
        "Film.generate() 4096x64x64 owen, 1 thread": lambda: wide.generate(threads=1),
        "points sobol owen 2^22 x 8": lambda: strata.points("sobol", 2**22, dims=8,
                                                            scramble="owen", dtype=np.float32),
        "points halton 2^26 x 2": lambda: strata.points("halton", 2**26, dims=2,
                                                        dtype=np.float32),
    }
    for name, call in calls.items():
        delays = []
        for _ in range(5):
            sent = []

            def interrupt():
                time.sleep(0.3)
                sent.append(time.perf_counter())
                os.kill(os.getpid(), signal.SIGINT)

            thread = threading.Thread(target=interrupt)
            thread.start()
            try:
                call()
                print(f"{name}: finished before the interrupt (make it longer)")
            except KeyboardInterrupt:
                delays.append(time.perf_counter() - sent[0])
            thread.join()
        if delays:
            delays.sort()
            print(f"{name}: median {delays[len(delays) // 2] * 1000:.1f} ms, "
                  f"max {delays[-1] * 1000:.1f} ms")


if __name__ == "__main__":
    main()
