#!/usr/bin/env python3
"""Grid search over normal-gait study settings: runs `gaitapp STUDY --no-report` for each
combination and prints the summary numbers the normal-gait criteria use (docs/results.md).

Usage: tools/tune/normal_gait_grid.py GAITAPP 'height=0.93,0.94' 'pitch_to=-0.6,-0.8' ...
A setting is a planner element (height, vertical_amplitude, step_length, x_oto, ...) or a
foot element (clearance, pitch_ic, pitch_to, l_s, half_width) or an ik element (kp, kd,
posture_k, posture_d). CYCLES=n in the environment sets <cycles>. Development tool only."""
import itertools, json, os, subprocess, sys, tempfile

PLANNER = dict(height=0.93, vertical_amplitude=0.03, step_length=0.55, pivot_height=0.15,
               x_oto=-0.12, x_hr=0.12, x_oic=0.26, v_oto=1.2, s=0.065, c_y=1.0)
FOOT = dict(clearance=0.01)
IK = dict()
PLANNER_EXTRA = ("heel", "metatarsal", "toe", "mass", "gravity")
IK_KEYS = ("kp", "kd", "posture_k", "posture_d")
KEYS = ["speed_m_s", "stance_fraction", "hip_flexion_range_deg", "knee_peak_flexion_deg",
        "ankle_range_deg", "thorax_frontal_range_deg", "max_pelvis_residual_force_n",
        "max_pelvis_residual_moment_nm", "max_reserve_fraction_of_peak_torque"]
SHORT = ["v", "stf", "hip", "knee", "ank", "thx", "resF", "resM", "rsv"]


def study(planner, foot, ik):
    p = "".join(f"<{k}>{v}</{k}>" for k, v in planner.items())
    f = "".join(f"<{k}>{v}</{k}>" for k, v in foot.items()) + "</foot><ik>" + "".join(f"<{k}>{v}</{k}>" for k, v in ik.items())
    return (f'<GaitStudy name="grid"><planner type="eipm">{p}</planner><sample_rate>100</sample_rate>'
            f'<cycles>{CYCLES}</cycles><pipeline><foot>{f}</ik></pipeline><static_optimization>'
            f'<reserve_optimal_force>1</reserve_optimal_force></static_optimization></GaitStudy>')


CYCLES = os.environ.get("CYCLES", "1")


def main():
    exe, axes = sys.argv[1], []
    for a in sys.argv[2:]:
        k, vals = a.split("=")
        axes.append((k, vals.split(",")))
    print(" ".join(k for k, _ in axes), " ".join(f"{s:>6}" for s in SHORT))
    with tempfile.TemporaryDirectory() as tmp:
        for combo in itertools.product(*[v for _, v in axes]):
            planner, foot, ik = dict(PLANNER), dict(FOOT), dict(IK)
            for (k, _), v in zip(axes, combo):
                (planner if k in PLANNER or k in PLANNER_EXTRA else ik if k in IK_KEYS else foot)[k] = v
            path = os.path.join(tmp, "s.xml")
            open(path, "w").write(study(planner, foot, ik))
            out = os.path.join(tmp, "out")
            r = subprocess.run([exe, path, "--out", out, "--no-report"], capture_output=True, text=True)
            tag = " ".join(combo)
            if r.returncode != 0:
                print(tag, "FAIL", r.stderr.strip().splitlines()[-1][:150])
                continue
            n = json.load(open(os.path.join(out, "summary.json")))["normal"]
            print(tag, " ".join(f"{n.get(k, float('nan')):6.3f}" for k in KEYS))


if __name__ == "__main__":
    main()
