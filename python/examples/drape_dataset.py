"""A small data set: a cloth dropped on spheres of random radius, one
simulation per process, the final positions saved with the radii.

    PYTHONPATH=build/python python3 python/examples/drape_dataset.py --samples 16 --out drapes.npz
"""

import argparse
import concurrent.futures
import multiprocessing

import numpy as np

import clothsim


def scene(radius, grid):
    # a 1 m cloth at y = 1 falls on a sphere whose top is at y = 0.8
    return {
        "cloth": {"width": 1, "height": 1, "num_width_points": grid, "num_height_points": grid},
        "sphere": {"origin": [0.5, 0.8 - radius, 0.5], "radius": radius, "friction": 0.3},
        "self_collision": False,
    }


def drape(radius, grid, frames):
    sim = clothsim.load(scene(radius, grid), threads=1)  # one thread each: the processes share the cores
    sim.run(frames)
    return sim.positions


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=16)
    parser.add_argument("--frames", type=int, default=180, help="simulated frames each (90 a second)")
    parser.add_argument("--grid", type=int, default=30, help="masses per side")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=None, help="processes (default: one per core)")
    parser.add_argument("--out", default="drapes.npz")
    args = parser.parse_args()

    radii = np.random.default_rng(args.seed).uniform(0.1, 0.3, args.samples)
    # spawn, not fork: a forked child would inherit the parent's OpenMP threads' state
    context = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(args.workers, mp_context=context) as pool:
        positions = list(pool.map(drape, radii, [args.grid] * args.samples, [args.frames] * args.samples))
    triangles = clothsim.load(scene(0.1, args.grid)).triangles
    np.savez(args.out, positions=np.stack(positions), radius=radii, triangles=triangles)
    print(f"{args.out}: {args.samples} drapes of {args.grid * args.grid} masses")


if __name__ == "__main__":
    main()
