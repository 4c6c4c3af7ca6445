#!/usr/bin/env python3
"""Writes docs/errors.md by running the clothsim binary on every error a user
can cause and recording its exit code and exact message (nothing is typed by
hand). Usage: make_errors_doc.py BUILD/clothsim docs/errors.md"""
import os
import shutil
import subprocess
import sys
import tempfile

CLOTH = '"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 3'


def cloth(extra=""):
    return '{"cloth": {' + CLOTH + (", " + extra if extra else "") + "}}"


def scene(top):
    return '{"cloth": {' + CLOTH + "}, " + top + "}"


# (section, what, file name, file contents or None, extra arguments)
SCENE_CASES = [
    ("Unknown key", "unknown_key.json", cloth('"colour": "red"')),
    ("Unknown top-level key", "unknown_top.json", scene('"breeze": [1, 0, 0]')),
    ("Missing key: no cloth", "no_cloth.json", '{"sphere": {"origin": [0, 0, 0], "radius": 1}}'),
    ("Missing key: cloth attribute", "no_width.json",
     '{"cloth": {"height": 1, "num_width_points": 4, "num_height_points": 3}}'),
    ("Missing key: sphere radius", "no_radius.json", scene('"sphere": {"origin": [0, 0, 0]}')),
    ("Wrong type: number expected", "width_string.json",
     '{"cloth": {"width": "1", "height": 1, "num_width_points": 4, "num_height_points": 3}}'),
    ("Wrong type: boolean expected", "bending_number.json", cloth('"enable_bending": 1')),
    ("Wrong type: vector of 3", "origin_short.json", scene('"sphere": {"origin": [0, 0], "radius": 1}')),
    ("Wrong type: vector element", "gravity_string.json", scene('"gravity": [0, "down", 0]')),
    ("Wrong type: cloth not an object", "cloth_array.json", '{"cloth": [1, 2]}'),
    ("Wrong type: collider list element", "sphere_list.json",
     scene('"sphere": [{"origin": [0, 0, 0], "radius": 1}, 5]')),
    ("Wrong type: description", "description.json", scene('"description": 42')),
    ("Non-finite number", "non_finite.json",
     '{"cloth": {"width": 1e999, "height": 1, "num_width_points": 4, "num_height_points": 3}}'),
    ("Out of range: cloth.width", "width_zero.json",
     '{"cloth": {"width": 0, "height": 1, "num_width_points": 4, "num_height_points": 3}}'),
    ("Out of range: cloth.height", "height_negative.json",
     '{"cloth": {"width": 1, "height": -2, "num_width_points": 4, "num_height_points": 3}}'),
    ("Out of range: cloth.num_width_points", "points_zero.json",
     '{"cloth": {"width": 1, "height": 1, "num_width_points": 0, "num_height_points": 3}}'),
    ("Out of range: cloth.num_height_points (not whole)", "points_fraction.json",
     '{"cloth": {"width": 1, "height": 1, "num_width_points": 4, "num_height_points": 2.5}}'),
    ("Out of range: points per side", "points_huge.json",
     '{"cloth": {"width": 1, "height": 1, "num_width_points": 200000, "num_height_points": 1}}'),
    ("Out of range: cloth.thickness", "thickness.json", cloth('"thickness": -0.1')),
    ("Out of range: cloth.damping", "damping.json", cloth('"damping": 150')),
    ("Out of range: cloth.density", "density.json", cloth('"density": 0')),
    ("Out of range: cloth.ks", "ks.json", cloth('"ks": -1')),
    ("Out of range: cloth.orientation", "orientation.json", cloth('"orientation": 2')),
    ("Out of range: frames_per_sec", "fps.json", scene('"frames_per_sec": 0')),
    ("Out of range: simulation_steps", "steps.json", scene('"simulation_steps": 1000000')),
    ("Out of range: seed", "seed.json", scene('"seed": -1')),
    ("Out of range: self_collision", "self_collision.json", scene('"self_collision": "sometimes"')),
    ("Out of range: solver", "solver.json", scene('"solver": "implicit"')),
    ("Out of range: self_friction", "self_friction.json", scene('"self_friction": 1.5')),
    ("Pinned index outside the grid", "pinned_outside.json", cloth('"pinned": [[0, 0], [4, 0]]')),
    ("Pinned index negative", "pinned_negative.json", cloth('"pinned": [[0, -1]]')),
    ("Pinned entry not a pair", "pinned_triple.json", cloth('"pinned": [[0, 0, 0]]')),
    ("Zero plane normal", "zero_normal.json", scene('"plane": {"point": [0, 0, 0], "normal": [0, 0, 0]}')),
    ("Negative sphere radius", "radius.json", scene('"sphere": {"origin": [0, 0, 0], "radius": -1}')),
    ("Friction outside [0, 1] (sphere)", "friction.json",
     scene('"sphere": {"origin": [0, 0, 0], "radius": 1, "friction": 1.5}')),
    ("Friction outside [0, 1] (plane in a list)", "plane_friction.json",
     scene('"plane": [{"point": [0, 0, 0], "normal": [0, 1, 0]}, '
           '{"point": [0, 0, 0], "normal": [1, 0, 0], "friction": -0.1}]')),
    ("Malformed JSON: truncated", "truncated.json", '{"cloth": {"width": 1, "height"'),
    ("Malformed JSON: trailing comma", "trailing_comma.json", '{"cloth": {"width": 1,}}'),
    ("Malformed JSON: comment", "comment.json", '{"cloth": {"width": 1 /* m */}}'),
    ("Malformed JSON: empty file", "empty.json", ""),
    ("Not an object at the top level", "top_array.json", "[1, 2, 3]"),
    ("NaN or Infinity literal (not JSON)", "nan.json",
     '{"cloth": {"width": NaN, "height": 1, "num_width_points": 4, "num_height_points": 3}}'),
    ("Tear stretch not above 1", "tear_stretch.json", cloth('"tear_stretch": 0.9')),
    ("Wind speed negative", "wind_speed.json", scene('"wind": {"direction": [1, 0, 0], "speed": -2}')),
    ("Wind direction zero", "wind_direction.json", scene('"wind": {"direction": [0, 0, 0], "speed": 2}')),
    ("Box half extents not positive", "box.json",
     scene('"box": {"center": [0, 0, 0], "half_extents": [0.2, 0, 0.2]}')),
    ("Capsule radius not positive", "capsule.json", scene('"capsule": {"a": [0, 0, 0], "b": [1, 0, 0], "radius": 0}')),
    ("Mesh OBJ file missing", "mesh_missing.json", scene('"mesh": {"obj": "no_such.obj"}')),
    ("Mesh OBJ file not a regular file (a device)", "mesh_device.json", scene('"mesh": {"obj": "/dev/zero"}')),
    ("Mesh OBJ path a directory", "mesh_directory.json", scene('"mesh": {"obj": "scenes"}')),
    ("Motion period not positive", "motion_period.json",
     scene('"sphere": {"origin": [0, 0, 0], "radius": 1, '
           '"motion": {"oscillation": {"amplitude": [0, 0.1, 0], "period": 0}}}')),
    ("Spin axis zero", "spin_axis.json",
     scene('"box": {"center": [0, 0, 0], "half_extents": [1, 1, 1], '
           '"motion": {"spin": {"axis": [0, 0, 0], "degrees_per_second": 45}}}')),
    ("Shading mode unknown", "shading_mode.json", scene('"shading": {"mode": "glossy"}')),
    ("Shading texture file missing", "shading_texture.json", scene('"shading": {"texture": "no_such.png"}')),
    ("Shading value out of range", "shading_repeat.json", scene('"shading": {"texture_repeat": 0}')),
    ("Deeply nested value", "deep.json", '{"cloth": ' + "[" * 200000 + "]" * 200000 + "}"),
    ("Grid too large for memory", "grid_too_large.json",
     '{"cloth": {"width": 1, "height": 1, "num_width_points": 100000, "num_height_points": 100000}}'),
]

SMALL = ('{"cloth": {"width": 1, "height": 1, "num_width_points": 6, "num_height_points": 5, '
         '"pinned": [[0, 0], [5, 0]]}, "frames_per_sec": 30, "simulation_steps": 5, "self_collision": false}')
COARSE = ('{"cloth": {"width": 1, "height": 1, "num_width_points": 16, "num_height_points": 16, '
          '"thickness": 0.0095, "orientation": 1}, "plane": {"point": [0, 0, 0], "normal": [0, 1, 0]}}')
EXPLODE = ('{"cloth": {"width": 1, "height": 1, "num_width_points": 10, "num_height_points": 10, '
           '"ks": 1e9, "pinned": [[0, 0], [9, 0]]}, "frames_per_sec": 30, "simulation_steps": 1}')


def run(binary, cwd, args):
    p = subprocess.run([binary] + args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True, errors="replace", timeout=120)
    lines = [l for l in p.stderr.splitlines() if not l.startswith("progress:")]
    return p.returncode, "\n".join(lines)


def cell(text):
    return text.replace("|", "\\|").replace("\n", "<br>")


def code(text):
    if text == "":
        return "*(empty file)*"
    return "`" + cell(text).replace("`", "'") + "`"


def main():
    binary, output = os.path.abspath(sys.argv[1]), sys.argv[2]
    work = tempfile.mkdtemp(prefix="clothsim_errors_")
    try:
        os.mkdir(os.path.join(work, "scenes"))  # a directory where a file is expected
        rows_scene = []
        for what, name, text in SCENE_CASES:
            with open(os.path.join(work, name), "w") as f:
                f.write(text)
            rc, msg = run(binary, work, ["--headless", "-f", name, "--frames", "1"])
            if rc != 2:  # a crash or an escaped exception is a bug, not documentation
                print("make_errors_doc: %s: exit %d, left out of the table: %s" % (name, rc, msg[:200]),
                      file=sys.stderr)
                continue
            shown = code(text) if len(text) < 400 else code(text[:14] + "..." + text[-6:]) + \
                " (200000 levels of `[`)"
            rows_scene.append((what, shown, "clothsim --headless -f " + name, rc, cell(msg[:400])))
        rc, msg = run(binary, work, ["--headless", "-f", "missing.json"])
        rows_scene.append(("Missing file", "*(no such file)*", "clothsim --headless -f missing.json", rc, msg))
        rc, msg = run(binary, work, ["--headless", "-f", "scenes"])
        rows_scene.append(("Directory instead of file", "*(scenes/ is a directory)*",
                           "clothsim --headless -f scenes", rc, msg))
        rc, msg = run(binary, work, ["--headless", "-f", "/dev/zero"])
        rows_scene.append(("Device instead of file", "*(/dev/zero)*", "clothsim --headless -f /dev/zero", rc, msg))

        with open(os.path.join(work, "small.json"), "w") as f:
            f.write(SMALL)
        with open(os.path.join(work, "explode.json"), "w") as f:
            f.write(EXPLODE)
        rows_out = []
        os.mkdir(os.path.join(work, "frames"))
        with open(os.path.join(work, "frames", "frame_000000.obj"), "w") as f:
            f.write("an earlier export\n")
        cases = [
            ("Export directory exists and is not empty", "frames/ holds earlier files",
             ["--export-obj", "frames", "--frames", "2"]),
            ("Export path is a regular file", "notes.txt is a file", ["--export-obj", "notes.txt", "--frames", "2"]),
            ("Export path under a regular file", "notes.txt is a file",
             ["--export-obj", "notes.txt/frames", "--frames", "2"]),
            ("Summary path under a regular file", "notes.txt is a file",
             ["--summary", "notes.txt/summary.json", "--frames", "2"]),
            ("Point cache path under a regular file", "notes.txt is a file",
             ["--export-pc2", "notes.txt/cloth.pc2", "--frames", "2"]),
            ("--every below 1", "", ["--export-obj", "out", "--every", "0", "--frames", "2"]),
            ("Negative --frames", "", ["--frames", "-1"]),
            ("Both --frames and --seconds", "", ["--frames", "2", "--seconds", "1"]),
            ("Negative --seconds", "", ["--seconds", "-1"]),
            ("Not a number", "", ["--frames", "abc"]),
            ("Unknown option", "", ["--frame", "2"]),
        ]
        with open(os.path.join(work, "notes.txt"), "w") as f:
            f.write("notes\n")
        for what, setup, args in cases:
            rc, msg = run(binary, work, ["--headless", "-f", "small.json"] + args)
            rows_out.append((what, setup, "clothsim --headless -f small.json " + " ".join(args), rc, msg))
        rc, msg = run(binary, work, ["--headless", "-f", "explode.json", "--frames", "100"])
        rows_out.append(("Unstable simulation", code(EXPLODE), "clothsim --headless -f explode.json --frames 100",
                         rc, msg))
        with open(os.path.join(work, "coarse.json"), "w") as f:
            f.write(COARSE)
        rc, msg = run(binary, work, ["--headless", "-f", "coarse.json", "--frames", "1"])
        rows_out.append(("Point self-collision cannot hold (a warning; the run goes on)", code(COARSE),
                         "clothsim --headless -f coarse.json --frames 1", rc, msg))
    finally:
        shutil.rmtree(work)

    version = subprocess.run(["git", "-C", os.path.dirname(os.path.abspath(__file__)), "log", "-1",
                              "--format=%h"], stdout=subprocess.PIPE, text=True).stdout.strip()
    out = []
    out.append("# Errors a user can cause\n")
    out.append("Every error below is a typed exception in the library (`SceneError`, `ExportError`, "
               "`ParamError`, all `clothsim::Error`) and one line on stderr from the front end. "
               "Exit codes: **2** for a user error (bad scene, bad option, unwritable output), "
               "**3** when the simulation became unstable (see the last table), **0** otherwise; "
               "anything else is a bug.\n")
    out.append("Scene errors read `FILE: JSON_PATH: MESSAGE` (`FILE: MESSAGE` when no path applies): "
               "the file, where in it, and what was expected. The loader stops at the first error.\n")
    out.append("These messages were produced by running the binary (commit %s), not typed by hand: "
               "regenerate with `tests/reliability/make_errors_doc.py build/clothsim docs/errors.md`. "
               "The tests that hold them are `tests/scene_loader_test.cpp` and "
               "`tests/reliability/headless_reliability_test.cpp`.\n" % version)
    out.append("## Scene files\n")
    out.append("Scenes used below are `{\"cloth\": {%s, ...}}` with the one faulty value shown.\n" % CLOTH)
    out.append("| Error | Input | Command | Exit | Message (stderr) |")
    out.append("|---|---|---|---|---|")
    for what, text, cmd, rc, msg in rows_scene:
        out.append("| %s | %s | `%s` | %d | `%s` |" % (what, text, cmd, rc, msg))
    out.append("\nJSON has no literal for NaN or infinity, so a non-finite number reaches the loader "
               "only as a decimal too large for a double (`1e999`); every number is still checked "
               "with `std::isfinite`.\n")
    out.append("The memory estimate is `estimated_memory_bytes()` in `core/include/clothsim/scene.h` "
               "(880 bytes per mass for model, state and workspace, as measured on the heap); grids above 2 GiB are refused "
               "before anything is allocated.\n")
    out.append("Scene files and mesh OBJ files are read only when they are regular files of at most 64 MiB "
               "(`max_scene_file_bytes`, scene.h) and 256 MiB (`max_obj_file_bytes`, obj_loader.h): a "
               "directory, a device, a FIFO, a socket or a larger file is refused before it is opened, so "
               "nothing blocks or reads without end.\n")
    out.append("## Output files and options\n")
    out.append("Every file is written to `NAME.tmp` and renamed over `NAME` when complete, so an "
               "earlier file is either left as it was or replaced whole; a failed write removes its "
               "temporary. A path under a regular file fails even for root, which is how the tests "
               "check the unwritable case.\n")
    out.append("| Error | Setup | Command | Exit | Message (stderr) |")
    out.append("|---|---|---|---|---|")
    for what, setup, cmd, rc, msg in rows_out:
        out.append("| %s | %s | `%s` | %d | `%s` |" % (what, setup, cmd, rc, cell(msg)))
    out.append("\nOn an unstable run the stepper stops at the first frame where a position is non-finite "
               "or a mass moved farther than the cloth's size in one step; nothing after that frame is "
               "exported, and the summary (stdout and `--summary`) has `\"finite\": false`, `null` for "
               "`centroid`, `lowest_point` and `max_stretch`, and an `unstable` object with `step`, "
               "`particle` and `reason`.\n")
    out.append("The self-collision warning is `point_self_collision_warning()` in "
               "`core/include/clothsim/self_collision_check.h` (docs/self-collision.md, \"When the point test "
               "cannot hold\"); it comes before the first step, and only in the `point` mode.\n")
    with open(output, "w") as f:
        f.write("\n".join(out))


if __name__ == "__main__":
    main()
