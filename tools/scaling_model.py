#!/usr/bin/env python3
"""The MPI scaling model of docs/scaling.md: halo volume against domain
volume, bytes per step per rank against network bandwidth, and the parallel
efficiency it predicts, for 10^6..10^9 particles on 1..1024 ranks.

    tools/scaling_model.py                  the efficiency tables (Markdown)
    tools/scaling_model.py --check RUN.json ...
                                            predicted halo against the ghosts
                                            and bytes a run counted

A cube of fluid, n = N^(1/3) particles a side, spacing dx, support radius
k dx. Per step each rank computes its N/P particles at r updates/s per core
and receives its ghosts' fields (B bytes per ghost per step) and a fixed
number of collective calls:

    ghosts  slabs (what the code does): 2 k n^2 per inner rank, and more when
            a slab is thinner than k planes (n/P < k: it needs several
            neighbours' particles);
            cubes (recursive bisection, the next step): about 6 k (N/P)^(2/3)
    t_halo  = ghosts * B / bandwidth + messages * latency
            messages per exchange: P for MPI_Alltoallv (the code today,
            Open MPI's pairwise algorithm), 2 (slabs) or 26 (cubes) with
            neighbour-only point-to-point messages
    t_sum   = reductions * (log2 P latency)
    t_ghost = ghosts * (work per ghost: packing, unpacking, binning)
    E(P)    = t_compute / (t_compute + t_ghost + t_halo + t_sum), no overlap.
"""
import argparse
import json
import math
from pathlib import Path

# Measured on this project's 2-core machine (docs/scaling.md), the 96k dam
# break on 2 cores: particle steps per second per core (WCSPH 96k x 300
# steps in 10 s; DFSPH 96k x 91 steps in 18.8 s, ~30 Jacobi exchanges a step).
UPDATES_PER_CORE = {"wcsph": 1.6e6, "dfsph": 0.23e6}
# Bytes per ghost per step: WCSPH with the summation density, counted in
# run.json (halo build 48 B + position 12 B + forces 32 B = 92 B; measured
# 92.0 B); DFSPH with 30 exchanges of v and s a step, as measured at the
# start of the 96k dam break (build 64 B + factors 16 B + forces 32 B + 16 B
# per exchange: 592 B; measured 599 B).
DFSPH_EXCHANGES = 30
BYTES_PER_GHOST = {"wcsph": 92.0, "dfsph": 64 + 16 + 32 + 16 * DFSPH_EXCHANGES}
# Exchanges and reductions per step, counted in the code (Simulation.cpp,
# DivergenceFreeSph.cpp, SlabDecomposition.cpp).
EXCHANGES = {"wcsph": 4, "dfsph": 4 + 2 * DFSPH_EXCHANGES}
REDUCTIONS = {"wcsph": 10, "dfsph": 10 + 2 * DFSPH_EXCHANGES}
SUPPORT = 2.0  # k = r_c / dx (cubic spline default)
# Work per ghost per step on its rank (packing, unpacking, binning in the
# neighbour grid), measured here: the lesser rank's halo seconds of the 96k
# dam break on 2 ranks over its ghost-steps (docs/scaling.md): WCSPH
# 0.16 s / (300 x 9,542), DFSPH 0.31 s / (91 x 8,682).
SECONDS_PER_GHOST = {"wcsph": 56e-9, "dfsph": 390e-9}
# A cluster network: InfiniBand HDR100-like.
LATENCY = 2e-6  # s per message
BANDWIDTH = 12e9  # bytes/s per rank


def ghosts_slabs(n_total, ranks, k=SUPPORT):
    if ranks == 1:
        return 0.0
    n = n_total ** (1 / 3)
    planes = n / ranks  # thickness of a slab in particle planes
    # A rank's halo reaches k planes past each border, across as many slabs as it takes.
    return 2 * min(k, n - planes) * n * n if planes < n else 0.0


def ghosts_cubes(n_total, ranks, k=SUPPORT):
    if ranks == 1:
        return 0.0
    side = (n_total / ranks) ** (1 / 3)
    return (side + 2 * k) ** 3 - side**3


def efficiency(n_total, ranks, solver, layout):
    own = n_total / ranks
    compute = own / UPDATES_PER_CORE[solver]
    if ranks == 1:
        return 1.0, 0.0, 0.0
    ghosts = ghosts_slabs(n_total, ranks) if layout == "slabs" else ghosts_cubes(n_total, ranks)
    halo_bytes = ghosts * BYTES_PER_GHOST[solver]
    messages = ranks if layout == "slabs" else 26  # Alltoallv today; neighbour messages next
    halo = halo_bytes / BANDWIDTH + EXCHANGES[solver] * messages * LATENCY
    sums = REDUCTIONS[solver] * math.log2(ranks) * LATENCY
    return compute / (compute + ghosts * SECONDS_PER_GHOST[solver] + halo + sums), ghosts / own, halo_bytes


def table(solver, layout):
    sizes = [1e6, 1e7, 1e8, 1e9]
    rank_counts = [1, 2, 4, 16, 64, 256, 1024]
    name = "slabs, MPI_Alltoallv (the code today)" if layout == "slabs" else "cubes, neighbour messages (next step)"
    lines = [f"{solver}, {name}: efficiency (ghosts / own particles)", "",
             "| particles | " + " | ".join(f"{p} ranks" for p in rank_counts) + " |",
             "|---|" + "---|" * len(rank_counts)]
    for n in sizes:
        cells = []
        for p in rank_counts:
            e, ratio, _ = efficiency(n, p, solver, layout)
            cells.append(f"{100 * e:.0f} % ({ratio:.2g})")
        lines.append(f"| {n:.0e} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def check(paths):
    print("| run | ranks | own / rank | ghosts / rank, mean (counted) | halo bytes / step (counted) | bytes / ghost / step |")
    print("|---|---|---|---|---|---|")
    for path in paths:
        run = json.loads(Path(path).read_text())
        parallel = run.get("parallel", {})
        ranks = parallel.get("ranks", 1)
        if ranks == 1:
            continue
        own = sum(parallel["particles_per_rank"]) / ranks
        ghosts = sum(parallel["mean_ghosts_per_rank"]) / ranks
        per_step = parallel["halo_bytes_per_step"]
        print(f"| {path} | {ranks} | {own:.0f} | {ghosts:.0f} | {per_step:.0f} | {per_step / (ghosts * ranks):.1f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", nargs="+", metavar="RUN_JSON", help="runs to compare with the model")
    args = parser.parse_args()
    if args.check:
        check(args.check)
        return
    for solver in ("wcsph", "dfsph"):
        for layout in ("slabs", "cubes"):
            print(table(solver, layout))
            print()


if __name__ == "__main__":
    main()
