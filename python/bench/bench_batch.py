#!/usr/bin/env python3
"""pqh.quality_batch's throughput against the C++ batch API on the same sets and threads.

    PYTHONPATH=build/default/python /usr/bin/python3 python/bench/bench_batch.py [--seed S] [--threads 1 2]

The sets are 4-contact, 8-edge bar grasps (tools/bench's batch experiment), drawn from the printed
seed. Each round times pqh.quality_batch(sets, threads=T) (numpy arrays in, Result objects out) and
evaluate_batch() on the same sets called from C++ alone (pqh._pqh.time_cpp_batch: the sets
converted once beforehand, no Python inside the timed loop), alternating which goes first. The table
gives median evaluations per second and their ratio.
"""

import argparse
import random
import statistics
import sys
import time

import numpy as np

import pqh
from pqh import _pqh


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=None)
    parser.add_argument("--sets", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=9)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--algorithm", default=None)
    arguments = parser.parse_args()
    seed = arguments.seed if arguments.seed is not None else random.randrange(2**32)
    algorithm = arguments.algorithm or pqh.DEFAULT_ALGORITHM
    print(f"seed {seed}; {arguments.sets} sets of 4 x 8 bar grasps; algorithm {algorithm}; "
          f"Python {sys.version.split()[0]}", flush=True)
    rng = np.random.default_rng(seed)
    sets = [pqh.sample_grasp("bar", 4, 8, 0.5, int(rng.integers(0, 2**63))) for _ in range(arguments.sets)]
    print()
    print("| threads | quality_batch (sets/s) | C++ evaluate_batch (sets/s) | Python / C++ |")
    print("|---|---|---|---|")
    for threads in arguments.threads:
        python_rates, cpp_rates = [], []
        for round_index in range(arguments.repeats):
            order = ("python", "cpp") if round_index % 2 == 0 else ("cpp", "python")
            for side in order:
                if side == "python":
                    start = time.perf_counter()
                    pqh.quality_batch(sets, algorithm, threads)
                    python_rates.append(len(sets) / (time.perf_counter() - start))
                else:
                    seconds = _pqh.time_cpp_batch(sets, algorithm, threads, 1, pqh._as_points)[0]
                    cpp_rates.append(len(sets) / seconds)
        python_rate, cpp_rate = statistics.median(python_rates), statistics.median(cpp_rates)
        print(f"| {threads} | {python_rate:,.0f} | {cpp_rate:,.0f} | {python_rate / cpp_rate:.3f} |", flush=True)
    print(f"\nmedians of {arguments.repeats} rounds")


if __name__ == "__main__":
    main()
