"""Runs inside Blender (blender -b --python-exit-code 1 --python THIS -- ARGS):
imports frame 0 of an OBJ sequence, plays each point cache on it through the
Mesh Cache modifier as docs/capture.md says to, and compares every sample's
evaluated vertices with the OBJ frame it was taken from.

ARGS: OBJ_DIR EVERY SAMPLES FORMAT=PATH [FORMAT=PATH ...]
"""

import pathlib
import sys

import bpy

TOLERANCE = 1e-6  # m: float32 near 1 m is 6e-8, the OBJ's 9 digits 1e-9


def obj_vertices(path):
    with open(path) as f:
        return [tuple(float(c) for c in line.split()[1:4]) for line in f if line.startswith("v ")]


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    obj_dir, every, samples = pathlib.Path(args[0]), int(args[1]), int(args[2])
    caches = [a.split("=", 1) for a in args[3:]]
    for cache_format, cache_path in caches:
        bpy.ops.wm.read_factory_settings(use_empty=True)
        bpy.ops.wm.obj_import(filepath=str(obj_dir / "frame_000000.obj"))
        (cloth,) = bpy.context.selected_objects
        modifier = cloth.modifiers.new("clothsim", "MESH_CACHE")
        modifier.cache_format = cache_format
        modifier.filepath = cache_path
        modifier.frame_start = 1  # as docs/capture.md says: Blender's first frame shows sample 0
        worst = 0.0
        for k in range(samples):
            bpy.context.scene.frame_set(k + 1)
            mesh = cloth.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
            expected = obj_vertices(obj_dir / f"frame_{k * every:06d}.obj")
            if len(mesh.vertices) != len(expected):
                sys.exit(f"{cache_format} sample {k}: {len(mesh.vertices)} vertices, the OBJ {len(expected)}")
            for i, (v, e) in enumerate(zip(mesh.vertices, expected)):
                diff = max(abs(a - b) for a, b in zip(v.co, e))
                if diff > TOLERANCE:
                    sys.exit(f"{cache_format} sample {k} (frame {k * every}) vertex {i}: {tuple(v.co)} != {e}")
                worst = max(worst, diff)
        print(f"blender: {cache_format} {cache_path}: {samples} samples of {len(expected)} vertices match "
              f"the OBJ frames within {worst:.2g} m")


main()
