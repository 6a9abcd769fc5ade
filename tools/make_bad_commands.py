#!/usr/bin/env python3
"""Writes the bad-command corpus tests/bad_inputs/commands/: input files and cases.tsv.

Each case is one gaitapp command line on hostile input that once crashed, reported success
with NaN or infinity in its outputs, lost the location of its error or escaped its output
folder (issue 21). tests/bad_inputs/bad_command_inputs_test.cpp copies the folder, makes what
git cannot hold (a FIFO, a symlink loop), runs every case and requires its exit status, a
one-line message with the fragment (and the file:line when given), no NaN or infinity in any
file the run wrote and no debris (no new file at all for a failed run). As in
tools/make_bad_studies.py the expected line is found here, from the blame text. Run from the
repository root:

    python3 tools/make_bad_commands.py
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bad_corpus import blame_line, sub  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "bad_inputs", "commands")
MODEL = open(os.path.join(ROOT, "models", "osim", "komura2004_29dof86.osim")).read()
COORDS = re.findall(r'<Coordinate name="([^"]+)"', MODEL)
MUSCLE = re.findall(r'<Thelen2003Muscle name="([^"]+)"', MODEL)[0]

# The normal-gait example with its output in the case's folder: about 1 s to run.
NORMAL = open(os.path.join(ROOT, "examples", "normal_gait", "study.xml")).read()
NORMAL = sub(NORMAL, ("<output>../../out/normal_gait</output>", "<output>out</output>"))
# A one-iteration optimization on top of it (the GMED weakness), for the objective cases.
OPTIMIZE = sub(NORMAL, ("</GaitStudy>", """  <weakness><muscles>glut_med*_r glut_med*_l</muscles></weakness>
  <objectives>
    <objective type="muscle_force_integral" weight="1"/>
    <objective type="reserve_penalty" weight="0.1"/>
  </objectives>
  <optimizer><max_iterations>1</max_iterations><finite_difference_step>0.02</finite_difference_step></optimizer>
</GaitStudy>"""))


def storage(name, labels, rows):
    text = f"{name}\nversion=1\nnRows={len(rows)}\nnColumns={len(labels)}\ninDegrees=no\nendheader\n"
    text += "\t".join(labels) + "\n"
    for r in rows:
        text += "\t".join(repr(v) for v in r) + "\n"
    return text


MOTION_ROWS = [[0.01 * i] + [0.0] * len(COORDS) for i in range(8)]
FILES = {
    "motion.mot": storage("Coordinates", ["time"] + COORDS, MOTION_ROWS),
    "zero_rows.mot": storage("Coordinates", ["time"] + COORDS, []),
    "zero_rows_forces.sto": storage("Forces", ["time", MUSCLE], []),
    "frame_column.mot": storage("Coordinates", ["frame"] + COORDS, [[i] + [0.0] * len(COORDS) for i in range(8)]),
    "poses_1e300.tsv": "pose_id\t" + "\t".join(COORDS) + "\n1\t" + "\t".join(["1e300"] * len(COORDS)) + "\n",
    "normal.xml": NORMAL,
    "reserve_1e300.xml": sub(NORMAL, ("<reserve_optimal_force>1<", "<reserve_optimal_force>1e300<")),
    "weights_1e308.xml": sub(OPTIMIZE, ('weight="1"', 'weight="1e308"'), ('weight="0.1"', 'weight="1e308"')),
    "model_is_folder.xml": sub(NORMAL, ("<output>out</output>", "<output>out</output>\n  <model>a_folder</model>")),
    "model_is_dev_zero.xml": sub(NORMAL, ("<output>out</output>", "<output>out</output>\n  <model>/dev/zero</model>")),
    "model_is_fifo.xml": sub(NORMAL, ("<output>out</output>", "<output>out</output>\n  <model>fifo.osim</model>")),
    "model_symlink_loop.xml": sub(NORMAL, ("<output>out</output>", "<output>out</output>\n  <model>loop.osim</model>")),
    "output_root.xml": sub(NORMAL, ("<output>out</output>", "<output>/</output>")),
    "name_escapes_out.xml": sub(NORMAL, ('<GaitStudy name="normal_gait">', '<GaitStudy name="../../escaped">'),
                                ("  <output>out</output>\n", "")),
}

SWEEP = """<?xml version="1.0" encoding="UTF-8"?>
<GaitSweep name="bad_sweep">
  <study>normal.xml</study>
  <output>sweep_out</output>
  <axes>
    <setting path="PATH">0.5 0.55</setting>
  </axes>
</GaitSweep>
"""
for name, path in [("sweep_path_dot", "./model"), ("sweep_path_dotdot", "planner/../model"),
                   ("sweep_path_attribute", "planner/@type")]:
    FILES[name + ".xml"] = SWEEP.replace("PATH", path)
FILES["sweep_threads_huge.xml"] = SWEEP.replace("PATH", "planner/step_length").replace(
    "  <axes>", "  <threads>1e12</threads>\n  <axes>")

# name, expected exit status, arguments ({D} the case folder, {M} the bundled model),
# blame (file, text) for the file:line the message must name or None, message fragment.
M = "{M}"
CASES = [
    # 1. Crashes: zero data rows, a first column that is not time, through every command.
    ("zero_rows_centroidal", 2, f"centroidal --model {M} --coordinates {{D}}/zero_rows.mot --out {{D}}/c.sto",
     ("zero_rows.mot", "time\t"), "0 data rows"),
    ("zero_rows_id", 2, f"id --model {M} --coordinates {{D}}/zero_rows.mot --out {{D}}/id.sto",
     ("zero_rows.mot", "time\t"), "0 data rows"),
    ("zero_rows_so", 2, f"so --model {M} --coordinates {{D}}/zero_rows.mot --out {{D}}/so",
     ("zero_rows.mot", "time\t"), "0 data rows"),
    ("zero_rows_render", 2, f"render --model {M} --motion {{D}}/zero_rows.mot --out {{D}}/v.mp4",
     ("zero_rows.mot", "time\t"), "0 data rows"),
    ("zero_rows_forces_render", 2,
     f"render --model {M} --motion {{D}}/motion.mot --forces {{D}}/zero_rows_forces.sto --out {{D}}/v.mp4 --width 64 --height 64",
     ("zero_rows_forces.sto", "time\t"), "--forces file has 0 data rows"),
    ("first_column_not_time", 2, f"centroidal --model {M} --coordinates {{D}}/frame_column.mot --out {{D}}/c.sto",
     ("frame_column.mot", "frame\t"), "the first column must be 'time', got 'frame'"),
    # 2. Non-finite results: refused or a numerical failure, never written.
    ("reserve_optimal_force_1e300", 3, "{D}/reserve_1e300.xml --no-report", None, "numerical failure"),
    ("objective_weights_1e308", 3, "{D}/weights_1e308.xml --no-report", None, "objective J at the initial p: not finite"),
    ("paths_at_1e300", 3, f"paths --model {M} --poses {{D}}/poses_1e300.tsv --out {{D}}/paths", None, "not finite"),
    # 3. A model path that is no file: the study's error, exit 2.
    ("model_is_folder", 2, "{D}/model_is_folder.xml --no-report", ("model_is_folder.xml", "  <model>"), "not a regular file"),
    ("model_is_dev_zero", 2, "{D}/model_is_dev_zero.xml --no-report", ("model_is_dev_zero.xml", "  <model>"), "not a regular file"),
    ("model_is_fifo", 2, "{D}/model_is_fifo.xml --no-report", ("model_is_fifo.xml", "  <model>"), "not a regular file"),
    ("model_symlink_loop", 2, "{D}/model_symlink_loop.xml --no-report", None, "loop.osim"),
    # 6. Sweep files: setting paths that are no element path, threads out of range.
    ("sweep_setting_path_dot", 2, "sweep {D}/sweep_path_dot.xml", ("sweep_path_dot.xml", "<setting"),
     "setting path './model' must be element names"),
    ("sweep_setting_path_dotdot", 2, "sweep {D}/sweep_path_dotdot.xml", ("sweep_path_dotdot.xml", "<setting"),
     "setting path 'planner/../model' must be element names"),
    ("sweep_setting_path_attribute", 2, "sweep {D}/sweep_path_attribute.xml", ("sweep_path_attribute.xml", "<setting"),
     "setting path 'planner/@type' must be element names"),
    ("sweep_threads_huge", 2, "sweep {D}/sweep_threads_huge.xml", ("sweep_threads_huge.xml", "<threads>"),
     "threads must be a whole number in [0, 1024], got 1e12"),
    # 7. Options and output folders.
    ("threads_out_of_range", 2, "{D}/normal.xml --threads 99999999999 --no-report", None,
     "option --threads expects a whole number in [0, 1024], got '99999999999'"),
    ("output_is_root", 2, "{D}/output_root.xml --no-report", ("output_root.xml", "<output>"), "file-system root"),
    ("study_name_escapes_out", 2, "{D}/name_escapes_out.xml --no-report", ("name_escapes_out.xml", "<GaitStudy"),
     "study name '../../escaped' must be a plain name"),
]


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, text in FILES.items():
        with open(os.path.join(OUT, name), "w") as f:
            f.write(text)
    os.makedirs(os.path.join(OUT, "a_folder"), exist_ok=True)
    with open(os.path.join(OUT, "a_folder", "README"), "w") as f:
        f.write("A folder named as a model (model_is_folder.xml).\n")
    rows = ["# case\texit\targuments\tlocation (file:line or -)\texpected message fragment"]
    for name, code, args, blame, fragment in CASES:
        loc = "-" if blame is None else f"{blame[0]}:{blame_line(FILES[blame[0]], blame[1], 1)}"
        rows.append(f"{name}\t{code}\t{args}\t{loc}\t{fragment}")
    with open(os.path.join(OUT, "cases.tsv"), "w") as f:
        f.write("\n".join(rows) + "\n")
    print(f"wrote {len(CASES)} cases and {len(FILES)} files to {OUT}")


if __name__ == "__main__":
    main()
