"""Plays the headless runner's PC2 and MDD caches in Blender and compares
them with its OBJ sequence (play_point_caches.py does it inside Blender).
Exits 77, which ctest reports as skipped, when Blender is not installed.

python3 point_cache_blender_test.py CLOTHSIM_BINARY SCENE WORK_DIR
"""

import pathlib
import shutil
import subprocess
import sys

FRAMES, EVERY = 30, 3


def main():
    binary, scene, work = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
    blender = shutil.which("blender")
    if not blender:
        print("SKIPPED: blender is not installed (apt-get install blender); the point caches were not played")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    subprocess.run([binary, "--headless", "-f", scene, "--frames", str(FRAMES), "--every", str(EVERY),
                    "--export-obj", str(work / "obj"), "--export-pc2", str(work / "cloth.pc2"),
                    "--export-mdd", str(work / "cloth.mdd")], check=True, stdout=subprocess.DEVNULL)
    samples = FRAMES // EVERY + 1
    script = pathlib.Path(__file__).with_name("play_point_caches.py")
    result = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                             str(script), "--", str(work / "obj"), str(EVERY), str(samples),
                             f"PC2={work / 'cloth.pc2'}", f"MDD={work / 'cloth.mdd'}"],
                            capture_output=True, text=True, timeout=600)
    print("\n".join(line for line in result.stdout.splitlines() if line.startswith("blender:")))
    if result.returncode != 0:
        print(result.stdout[-4000:], result.stderr[-4000:], sep="\n")
        return 1
    return 0


sys.exit(main())
