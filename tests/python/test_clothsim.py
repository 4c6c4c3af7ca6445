"""The Python module against the core library and the headless runner.

Run by ctest (python_module): PYTHONPATH holds build/python, CLOTHSIM_BINARY
the clothsim binary, CLOTHSIM_SCENE_DIR the source tree's scene/.
"""

import json
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import clothsim

SCENES = pathlib.Path(os.environ["CLOTHSIM_SCENE_DIR"])
BINARY = os.environ["CLOTHSIM_BINARY"]


def small_cloth(**cloth):
    """A 4 x 3 horizontal cloth at y = 1, nothing pinned, no colliders."""
    spec = {"width": 0.3, "height": 0.2, "num_width_points": 4, "num_height_points": 3}
    spec.update(cloth)
    return {"cloth": spec, "self_collision": False}


def headless(tmp_path, scene, frames, threads):
    summary = tmp_path / f"summary-{threads}.json"
    obj_dir = tmp_path / f"obj-{threads}"
    subprocess.run(
        [BINARY, "--headless", "-f", str(scene), "--frames", str(frames), "--threads", str(threads),
         "--export-obj", str(obj_dir), "--every", str(frames), "--summary", str(summary)],
        check=True, capture_output=True)
    return json.loads(summary.read_text()), obj_dir / f"frame_{frames:06d}.obj"


@pytest.mark.parametrize("threads", [1, 2])
def test_the_same_bits_as_the_headless_runner(tmp_path, threads):
    scene = SCENES / "pinned2.json"
    summary, obj = headless(tmp_path, scene, 20, threads)
    sim = clothsim.load(scene, threads=threads)
    sim.run(20)
    assert sim.frames == 20
    assert sim.step_count == summary["steps"] == 20 * 30
    assert sim.time == summary["simulated_seconds"]
    assert sim.state_hash == summary["state_hash"]
    sim.export_obj(tmp_path / "python.obj")
    assert (tmp_path / "python.obj").read_text() == obj.read_text()


def test_a_dict_loads_as_its_file_does():
    path = SCENES / "sphere.json"
    from_file = clothsim.load(str(path))
    from_dict = clothsim.load(json.loads(path.read_text()))
    from_file.run(3)
    from_dict.run(3)
    assert from_dict.state_hash == from_file.state_hash
    assert (from_dict.positions == from_file.positions).all()


def test_positions_are_a_row_major_float64_copy():
    sim = clothsim.load(small_cloth())
    p = sim.positions
    assert p.dtype == np.float64 and p.shape == (12, 3)
    assert sim.particle_count == 12 and sim.grid_shape == (3, 4)
    # mass index = y * 4 + x: x along the width, z along the height, at y = 1
    grid = p.reshape(*sim.grid_shape, 3)
    assert grid[2, 3] == pytest.approx([0.3, 1.0, 0.2])
    assert grid[0, 1] == pytest.approx([0.1, 1.0, 0.0])
    p[:] = 0.0
    assert sim.positions[5, 1] == 1.0  # the copy changed, the cloth did not


def test_free_fall_follows_the_damped_verlet_sum():
    # undamped, every mass falls alike: no spring stretches, so
    # y_n = y_0 + g dt^2 (1 + 2 + ... + n) = y_0 + g dt^2 n (n + 1) / 2
    sim = clothsim.load(small_cloth())
    params = sim.params
    params.damping = 0.0
    sim.params = params
    sim.run(2)
    n = 2 * 30
    dt = 1.0 / 90 / 30
    assert sim.time == pytest.approx(n * dt, rel=1e-12)
    expected = 1.0 - 9.8 * dt * dt * n * (n + 1) / 2
    assert sim.positions[:, 1] == pytest.approx(np.full(12, expected), abs=1e-12)
    assert sim.positions[:, [0, 2]] == pytest.approx(clothsim.load(small_cloth()).positions[:, [0, 2]])


def test_params_are_validated_and_a_bad_one_changes_nothing():
    sim = clothsim.load(SCENES / "pinned2.json")
    params = sim.params
    assert params.ks == 5000.0 and params.simulation_steps == 30 and params.self_collision == "point"
    params.ks = -1.0
    with pytest.raises(clothsim.ParamError, match="ks must be a finite number >= 0"):
        sim.params = params
    assert isinstance(clothsim.ParamError("x"), ValueError)
    assert sim.params.ks == 5000.0
    with pytest.raises(clothsim.ParamError, match="self_collision must be 'off', 'point' or 'robust'"):
        params.self_collision = "sometimes"
    params.ks = 2000.0
    params.self_collision = "off"
    sim.params = params
    assert sim.params.ks == 2000.0 and sim.params.self_collision == "off"


def test_a_bad_scene_raises_scene_error_naming_file_path_and_expectation(tmp_path):
    with pytest.raises(clothsim.SceneError) as dict_error:
        clothsim.load(small_cloth(width=-1))
    assert isinstance(dict_error.value, ValueError)
    assert str(dict_error.value) == "<dict>: cloth.width: expected a number > 0, got -1"
    bad = tmp_path / "bad.json"
    bad.write_text('{"cloth": {"width": 1, "height": 1, "num_width_points": 2}}')
    with pytest.raises(clothsim.SceneError, match=r"bad\.json: cloth\.num_height_points: missing required key$"):
        clothsim.load(bad)
    with pytest.raises(clothsim.SceneError, match=r"missing\.json: cannot open the file$"):
        clothsim.load(tmp_path / "missing.json")
    with pytest.raises(TypeError, match="a scene path"):
        clothsim.load(42)


def test_pinning_holds_a_mass_and_reset_brings_back_the_scenes_pins():
    sim = clothsim.load(SCENES / "pinned2.json")
    original = sim.pinned.copy()
    assert original.sum() == 2
    middle = sim.index(25, 25)
    start = sim.positions[middle]
    sim.pin(middle)
    sim.run(5)
    assert (sim.positions[middle] == start).all()
    corner = sim.index(0, 0)
    assert original[corner]
    sim.unpin(corner)
    sim.run(5)
    assert sim.positions[corner, 1] < 1.0 - 1e-4
    with pytest.raises(clothsim.Error, match="mass 2500 is out of range"):
        sim.pin(2500)
    sim.reset()
    assert sim.time == 0.0 and sim.frames == 0
    assert (sim.pinned == original).all()
    assert (sim.positions == clothsim.load(SCENES / "pinned2.json").positions).all()


def test_a_moved_sphere_is_where_the_cloth_meets_it():
    sim = clothsim.load(SCENES / "sphere.json")
    (sphere,) = sim.colliders
    top = sphere["origin"][1] + sphere["radius"]  # 0.4
    sim.move_collider("sphere", 0, translation=[0.0, 0.5, 0.0])
    (moved,) = sim.colliders
    assert moved["origin"] == pytest.approx(sphere["origin"] + np.array([0.0, 0.5, 0.0]))
    middle = sim.index(25, 25)
    sim.run(40)
    # the cloth's middle rests on the raised sphere's top (its thickness and Provot's 0.1 mm aside)
    assert sim.positions[middle, 1] == pytest.approx(top + 0.5, abs=2e-3)
    sim.reset()
    assert [c["origin"].tolist() for c in sim.colliders] == [sphere["origin"].tolist()]
    sim.run(40)
    assert sim.positions[middle, 1] < top + 0.2  # still falling through where the raised sphere was
    with pytest.raises(clothsim.Error, match="sphere 1 is out of range"):
        sim.move_collider("sphere", 1)
    with pytest.raises(clothsim.Error, match="unknown collider kind 'cone'"):
        sim.move_collider("cone", 0)


def test_a_box_turns_about_its_centre():
    scene = small_cloth()
    scene["box"] = {"center": [1, 2, 3], "half_extents": [0.1, 0.2, 0.3]}
    sim = clothsim.load(scene)
    quarter = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # 90 degrees about z
    sim.move_collider("box", 0, translation=[0.5, 0, 0], rotation=quarter)
    (box,) = sim.colliders
    assert box["center"] == pytest.approx([1.5, 2, 3])
    assert box["rotation"] == pytest.approx(quarter)


def test_export_obj_writes_the_cloth_and_names_an_unwritable_path(tmp_path):
    sim = clothsim.load(small_cloth())
    sim.export_obj(tmp_path / "cloth.obj")
    lines = (tmp_path / "cloth.obj").read_text().splitlines()
    assert sum(line.startswith("v ") for line in lines) == 12
    assert sum(line.startswith("f ") for line in lines) == 2 * 3 * 2
    with pytest.raises(clothsim.ExportError, match="cannot write .*nowhere/cloth.obj") as error:
        sim.export_obj(tmp_path / "nowhere" / "cloth.obj")
    assert isinstance(error.value, OSError)


def test_an_unstable_frame_raises_and_negative_frames_are_refused():
    sim = clothsim.load(small_cloth())
    params = sim.params
    params.ks = 1e12
    params.simulation_steps = 1
    sim.params = params
    sim.pin(0)
    with pytest.raises(clothsim.UnstableError, match="became unstable at step"):
        sim.run(50)
    with pytest.raises(clothsim.Error, match="frames must be >= 0"):
        clothsim.load(small_cloth()).run(-1)


def test_the_documented_data_set_example_runs(tmp_path):
    example = pathlib.Path(__file__).resolve().parents[2] / "python" / "examples" / "drape_dataset.py"
    out = tmp_path / "drapes.npz"
    subprocess.run([sys.executable, str(example), "--samples", "3", "--frames", "4", "--grid", "10", "--out", str(out)],
                   check=True, capture_output=True)
    data = np.load(out)
    assert data["positions"].shape == (3, 100, 3)
    assert data["radius"].shape == (3,)
    assert ((0.1 <= data["radius"]) & (data["radius"] <= 0.3)).all()
    assert np.isfinite(data["positions"]).all()
    assert data["triangles"].shape == (2 * 9 * 9, 3)
