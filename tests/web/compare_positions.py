#!/usr/bin/env python3
"""The WebAssembly core against the native one: one simulated second of each
seed scene under both solvers, every mass's position within 1e-9 m.

    compare_positions.py --native DUMP --wasm DUMP.js --scene-dir scene/

Exits 77 (skipped) when the browser build or node is missing."""
import argparse
import os
import shutil
import subprocess
import sys

SEED_SCENES = ["pinned2", "pinned4", "plane", "selfCollision", "sphere"]
SOLVERS = ["verlet", "xpbd"]
TOLERANCE = 1e-9  # m


def run(command):
    done = subprocess.run(command, capture_output=True, text=True, timeout=300)
    if done.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {done.returncode}: {done.stderr.strip()}")
    lines = done.stdout.splitlines()
    header = lines[0].split()  # masses N steps S time T
    if len(header) != 6 or header[0] != "masses":
        sys.exit(f"FAIL: {' '.join(command)} printed no 'masses' line first: {lines[0]!r}")
    masses = int(header[1])
    positions = [tuple(float(v) for v in line.split()) for line in lines[1:]]
    if len(positions) != masses:
        sys.exit(f"FAIL: {' '.join(command)} printed {len(positions)} positions for {masses} masses")
    return int(header[3]), positions


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--native", required=True)
    parser.add_argument("--wasm", required=True)
    parser.add_argument("--scene-dir", required=True)
    parser.add_argument("--node", default=shutil.which("node"))
    args = parser.parse_args()
    if not os.path.isfile(args.wasm):
        print(f"SKIP: no browser build ({args.wasm}); run scripts/build-web.sh")
        return 77
    if not args.node:
        print("SKIP: no node on PATH")
        return 77

    failures = 0
    for scene in SEED_SCENES:
        path = os.path.join(args.scene_dir, scene + ".json")
        for solver in SOLVERS:
            native_steps, native = run([args.native, path, "1", solver])
            wasm_steps, wasm = run([args.node, args.wasm, path, "1", solver])
            worst = 0.0
            if native_steps != wasm_steps or len(native) != len(wasm):
                print(f"FAIL {scene} {solver}: native {native_steps} steps, {len(native)} masses; "
                      f"wasm {wasm_steps} steps, {len(wasm)} masses")
                failures += 1
                continue
            for a, b in zip(native, wasm):
                worst = max(worst, max(abs(x - y) for x, y in zip(a, b)))
            ok = worst <= TOLERANCE
            failures += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {scene:14s} {solver:6s} {len(native):6d} masses "
                  f"{native_steps:5d} steps  largest difference {worst:.3g} m")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
