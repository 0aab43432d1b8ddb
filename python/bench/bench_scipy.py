#!/usr/bin/env python3
"""pqh.quality_batch against scipy.spatial.ConvexHull, what a Python user would otherwise write.

    PYTHONPATH=build/default/python /usr/bin/python3 python/bench/bench_scipy.py [--seed S] [--repeats R]

The peer is `-ConvexHull(points).equations[:, -1].max()`: the smallest distance from the origin to a
facet plane (qhull's default options, as scipy runs them). That is Q when the origin is inside;
outside it is the distance to the nearest facet plane, not to the hull, so only its sign is compared.
scipy failures are QhullError exceptions (QH6154 and friends) and wrong force-closure decisions,
counted against the exact oracle (pqh.exact) on every set where DESIGN.md owes a decision
(|exact Q| > 1e-9 s, s = max |p_ij|); sets inside that band are counted apart.

Two inputs, built as tools/bench builds them (pqh.sample_grasp is `pqh grasp`):
- table1: an 80/20 force-closure mix of 4-contact, 8-edge bar grasps (friction 0.5), presorted by
  pqh's quality and shuffled;
- fig6: 4-contact, 32-edge bar grasps, force closure or not as the draw falls.

Each round times the whole input once per side, single-threaded, alternating which side goes first;
the table reports medians over rounds. The seed is printed; rerun with --seed to get the same sets.
"""

import argparse
import random
import statistics
import sys
import time

import numpy as np
import scipy
from scipy.spatial import ConvexHull

import pqh

try:
    from scipy.spatial import QhullError
except ImportError:  # scipy < 1.11
    from scipy.spatial.qhull import QhullError


def grasp(edges, seed):
    return pqh.sample_grasp("bar", contacts=4, edges=edges, friction=0.5, seed=seed)


def table1_mix(size, rng):
    fc_quota = round(0.8 * size)
    fc, nfc = [], []
    while len(fc) < fc_quota or len(nfc) < size - fc_quota:
        points = grasp(8, int(rng.integers(0, 2**63)))
        side = fc if pqh.quality(points).force_closure else nfc
        if len(side) < (fc_quota if side is fc else size - fc_quota):
            side.append(points)
    mix = fc + nfc
    order = rng.permutation(len(mix))
    return [mix[i] for i in order]


def fig6_sets(size, rng):
    return [grasp(32, int(rng.integers(0, 2**63))) for _ in range(size)]


def scipy_quality(points):
    """(quality, error): what a scipy user gets, or the QhullError's first line."""
    try:
        return -ConvexHull(points).equations[:, -1].max(), None
    except QhullError as error:
        return None, str(error).strip().splitlines()[0]


def run(name, sets, rounds):
    pqh_times, scipy_times = [], []
    for round_index in range(rounds):
        sides = ["pqh", "scipy"] if round_index % 2 == 0 else ["scipy", "pqh"]
        for side in sides:
            start = time.perf_counter()
            if side == "pqh":
                results = pqh.quality_batch(sets, threads=1)
                pqh_times.append(time.perf_counter() - start)
            else:
                answers = [scipy_quality(points) for points in sets]
                scipy_times.append(time.perf_counter() - start)
    exact = [pqh.exact(points) for points in sets]
    # DESIGN.md: a decision is owed only where |exact Q| > 1e-9 s; inside that band either is right.
    owed = [abs(e.quality) > 1e-9 * np.abs(points).max() for e, points in zip(exact, sets)]
    errors = [error for _, error in answers if error is not None]
    wrong = sum(1 for (q, error), e, due in zip(answers, exact, owed)
                if due and error is None and (q > 0) != e.force_closure)
    pqh_wrong = sum(1 for r, e, due in zip(results, exact, owed) if due and r.force_closure != e.force_closure)
    pqh_off = sum(1 for r, e in zip(results, exact) if not r.lower_bound <= e.quality <= r.upper_bound)
    codes = sorted({error.split()[0] for error in errors})
    return {
        "name": name,
        "sets": len(sets),
        "points": sets[0].shape[0],
        "force_closure": sum(e.force_closure for e in exact),
        "in_band": owed.count(False),
        "pqh": statistics.median(pqh_times),
        "scipy": statistics.median(scipy_times),
        "scipy_errors": len(errors),
        "scipy_codes": codes,
        "scipy_wrong": wrong,
        "pqh_wrong": pqh_wrong,
        "pqh_outside_bracket": pqh_off,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=None, help="seed of the grasp draws (default: random, printed)")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--table1", type=int, default=300, help="sets in the Table I mix")
    parser.add_argument("--fig6", type=int, default=40, help="4 x 32 grasps")
    arguments = parser.parse_args()
    seed = arguments.seed if arguments.seed is not None else random.randrange(2**32)
    print(f"seed {seed}; pqh {pqh.DEFAULT_ALGORITHM} from {pqh.__file__}; scipy {scipy.__version__}, "
          f"numpy {np.__version__}, Python {sys.version.split()[0]}", flush=True)
    rng = np.random.default_rng(seed)
    rows = [run("table1", table1_mix(arguments.table1, rng), arguments.repeats),
            run("fig6", fig6_sets(arguments.fig6, rng), arguments.repeats)]
    print()
    print("| input | sets | points | force closure (exact) | exact Q within 1e-9 s of 0 | pqh.quality_batch (s) "
          "| scipy ConvexHull (s) | scipy / pqh | scipy QhullErrors | scipy wrong decisions | pqh wrong decisions |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for row in rows:
        codes = ", ".join(row["scipy_codes"])
        print(f"| {row['name']} | {row['sets']} | {row['points']} | {row['force_closure']} | {row['in_band']} "
              f"| {row['pqh']:.4f} "
              f"| {row['scipy']:.4f} | {row['scipy'] / row['pqh']:.1f} | {row['scipy_errors']}"
              f"{' (' + codes + ')' if codes else ''} | {row['scipy_wrong']} | {row['pqh_wrong']} |")
    print(f"\nmedians of {arguments.repeats} rounds, one thread each; pqh results outside their proved bracket: "
          f"{sum(row['pqh_outside_bracket'] for row in rows)}")


if __name__ == "__main__":
    main()
