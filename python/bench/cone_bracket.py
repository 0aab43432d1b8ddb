#!/usr/bin/env python3
"""How the true-cone bracket narrows with the number of cone edges k, on 4-contact bar grasps.

    PYTHONPATH=build/default/python /usr/bin/python3 python/bench/cone_bracket.py [--seeds N] [--markdown FILE]

The grasps are those of `pqh grasp --object bar --contacts 4 --friction 0.5 --seed S` for S = 1..N
(pqh.sample_contacts gives the same contacts), kept when the 4-edge inscribed pyramid is proved force
closure (its certified lower bound > 0). Each k-edge pyramid with k a multiple of 4 holds the 4-edge
one, so the same grasps are force closure at every k of the table, and the relative width
(Q+ - Q-) / Q- is defined for all. Per k the table gives, over those grasps, the median bracket width
Q+ - Q- (true_cone_upper - true_cone_lower), the median and largest relative width, how many brackets
were certified, and the median compute seconds of the bracket (both pyramids' quality() runs; per
grasp the median of --repeats runs). For reference, 1/cos(pi/k) - 1 is how much the circumscribed
pyramid inflates mu. The seeds are printed; the same --seeds gives the same grasps and widths.
"""

import argparse
import math
import os
import statistics
import sys

import pqh

EDGES = (4, 8, 16, 32, 64)


def machine():
    model = "unknown CPU"
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as cpuinfo:
            model = next((line.split(":", 1)[1].strip() for line in cpuinfo if line.startswith("model name")), model)
        with open("/proc/loadavg", encoding="utf-8") as loadavg:
            load = " ".join(loadavg.read().split()[:3])
    except OSError:
        load = "unknown"
    return f"{os.cpu_count()} x {model}, load average at the start {load}"


def spread(values):
    return statistics.median(values), max(values)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", type=int, default=1000, help="grasps of seeds 1..N are drawn")
    parser.add_argument("--repeats", type=int, default=5, help="timed runs per grasp and k (the median is kept)")
    parser.add_argument("--algorithm", default=None)
    parser.add_argument("--markdown", default=None, help="also write the section to this file")
    arguments = parser.parse_args()
    algorithm = arguments.algorithm or pqh.DEFAULT_ALGORITHM
    where = machine()
    print(f"seeds 1..{arguments.seeds}; algorithm {algorithm}; {where}", file=sys.stderr, flush=True)
    contacts = {seed: pqh.sample_contacts("bar", 4, seed=seed) for seed in range(1, arguments.seeds + 1)}
    chosen = [seed for seed, (p, n) in contacts.items()
              if pqh.cone_bracket(p, n, edges=4, algorithm=algorithm).inscribed["lower_bound"] > 0]
    command = (f"PYTHONPATH=build/default/python /usr/bin/python3 python/bench/cone_bracket.py "
               f"--seeds {arguments.seeds} --repeats {arguments.repeats}")
    if arguments.algorithm:
        command += f" --algorithm {arguments.algorithm}"
    lines = [
        "## cone: the true-cone bracket by the number of cone edges k",
        "",
        f"`{command}`: seeds 1..{arguments.seeds} of `pqh grasp --object bar --contacts 4 --friction 0.5 "
        f"--seed S`, of which {len(chosen)} are force closure with 4 edges (and so with every k below); "
        f"algorithm {algorithm}, Python {sys.version.split()[0]}, {where}. Q- is the inscribed pyramid's certified "
        "lower bound and Q+ the circumscribed one's (friction mu / cos(pi/k)) certified upper bound: the "
        "quality of the true friction cones lies between them (docs/design.md, \"The true-cone bracket\").",
        "",
        "| k | grasps | certified | 1/cos(pi/k) - 1 | median Q- | width Q+ - Q-: median [max] "
        "| relative width (Q+ - Q-) / Q-: median [max] | bracket time: median |",
        "|---:|---:|---:|---:|---:|---|---|---:|",
    ]
    for k in EDGES:
        widths, relative, lowers, seconds = [], [], [], []
        certified = 0
        for seed in chosen:
            positions, normals = contacts[seed]
            runs = [pqh.cone_bracket(positions, normals, edges=k, algorithm=algorithm)
                    for _ in range(arguments.repeats)]
            bracket = runs[0]
            width = bracket.true_cone_upper - bracket.true_cone_lower
            widths.append(width)
            relative.append(width / bracket.true_cone_lower)
            lowers.append(bracket.true_cone_lower)
            certified += bracket.certified
            seconds.append(statistics.median(r.inscribed["seconds"] + r.circumscribed["seconds"] for r in runs))
        width_median, width_max = spread(widths)
        relative_median, relative_max = spread(relative)
        lines.append(f"| {k} | {len(chosen)} | {certified} | {1 / math.cos(math.pi / k) - 1:.3g} "
                     f"| {statistics.median(lowers):.3g} | {width_median:.3g} [{width_max:.3g}] "
                     f"| {relative_median:.3g} [{relative_max:.3g}] | {statistics.median(seconds) * 1e3:.3g} ms |")
        print(f"k = {k}: done", file=sys.stderr, flush=True)
    text = "\n".join(lines) + "\n"
    print()
    print(text, end="")
    if arguments.markdown:
        with open(arguments.markdown, "w", encoding="utf-8") as out:
            out.write(text)


if __name__ == "__main__":
    main()
