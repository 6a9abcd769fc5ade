#!/usr/bin/env python3
"""Runs the bundled example studies and prints the tables of docs/results.md from their
summary.json files, so that the numbers there can be regenerated after a change:

    python3 tools/results_tables.py [BUILD_DIR] [OUT_DIR] [--no-run]

BUILD_DIR defaults to build/, OUT_DIR to out/results/. With --no-run the summaries already in
OUT_DIR are read. Each study runs with --no-report and --threads 2 (wall times depend on the
machine's load; the script prints the load average next to them).
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = ["normal_gait", "gmed_weakness", "gmax_weakness", "vasti_weakness"]
# Issue 5's "looks like normal walking" criteria: summary key -> (lower, upper).
NORMAL_CRITERIA = [
    ("speed_m_s", "speed (m/s)", 1.1, 1.5),
    ("stance_fraction", "stance fraction", 0.58, 0.65),
    ("hip_flexion_range_deg", "hip flexion range (deg)", 35, 50),
    ("knee_peak_flexion_deg", "knee peak flexion (deg)", 50, 70),
    ("ankle_range_deg", "ankle range (deg)", 20, 35),
    ("thorax_frontal_range_deg", "thorax frontal range (deg)", None, 6),
    ("max_pelvis_residual_force_n", "max pelvis residual force (N)", None, 7.4),
    ("max_pelvis_residual_moment_nm", "max pelvis residual moment (N m)", None, 2),
    ("max_reserve_fraction_of_peak_torque", "max reserve / joint's peak torque", None, 0.05),
    ("com_max_error_m", "COG error (m)", None, 1e-3),
    ("angular_momentum_max_rel_error", "angular momentum error / peak", None, 0.01),
    ("stance_foot_max_slip_m", "stance foot slip (m)", None, 1e-3),
]


def group(forces, prefix):
    return sum(v for k, v in forces.items() if k.startswith(prefix))


def fmt(x):
    if isinstance(x, str):
        return x
    if x == 0:
        return "0"
    if abs(x) < 0.01:
        return "%.1e" % x
    return "%.3g" % x if abs(x) < 100 else "%.1f" % x


def run(build, out):
    exe = os.path.join(build, "app", "gaitapp")
    for name in EXAMPLES:
        study = os.path.join(ROOT, "examples", name, "study.xml")
        r = subprocess.run([exe, study, "--out", os.path.join(out, name), "--no-report", "--threads", "2"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("%s failed (%d): %s" % (name, r.returncode, (r.stdout + r.stderr).strip().splitlines()[-1]))


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    build = args[0] if args else os.path.join(ROOT, "build")
    out = args[1] if len(args) > 1 else os.path.join(ROOT, "out", "results")
    if "--no-run" not in sys.argv:
        run(build, out)
    S = {n: json.load(open(os.path.join(out, n, "summary.json"))) for n in EXAMPLES}

    print("### Normal gait against issue 5's criteria (examples/normal_gait)\n")
    print("| quantity | value | goal | met |\n|---|---|---|---|")
    n = S["normal_gait"]["normal"]
    for key, label, lo, hi in NORMAL_CRITERIA:
        v = n[key]
        goal = ("%g-%g" % (lo, hi)) if lo is not None else ("<= %g" % hi)
        ok = (lo is None or v >= lo) and v <= hi
        print("| %s | %s | %s | %s |" % (label, fmt(v), goal, "yes" if ok else "**no**"))

    g = S["gmed_weakness"]
    a, b = g["normal"], g["pathological"]
    fa, fb = group(a["muscle_force_integral_ns"], "glut_med"), group(b["muscle_force_integral_ns"], "glut_med")
    o = g["optimization"]
    print("\n### GMED study (examples/gmed_weakness)\n")
    print("| quantity | normal | GMED deactivated |\n|---|---|---|")
    rows = [
        ("GMED force integral (6 compartments, N s)", fmt(fa), "%s (%+.0f %%)" % (fmt(fb), 100 * (fb / fa - 1))),
        ("trunk lateral tilt range (deg)", fmt(a["thorax_frontal_range_deg"]), fmt(b["thorax_frontal_range_deg"])),
        ("mean lean toward the stance leg in single support (deg)", fmt(a["thorax_lean_toward_stance_deg"]),
         fmt(b["thorax_lean_toward_stance_deg"])),
        ("frontal angular momentum peak-to-peak (kg m^2/s)", fmt(a["frontal_angular_momentum_p2p"]),
         fmt(b["frontal_angular_momentum_p2p"])),
        ("peak hip abduction moment (N m/kg)", fmt(a["peak_hip_abduction_moment_nm_per_kg"]),
         "%s (%+.0f %%)" % (fmt(b["peak_hip_abduction_moment_nm_per_kg"]),
                            100 * (b["peak_hip_abduction_moment_nm_per_kg"] / a["peak_hip_abduction_moment_nm_per_kg"] - 1))),
        ("max pelvis residual force / moment (N, N m)",
         "%s / %s" % (fmt(a["max_pelvis_residual_force_n"]), fmt(a["max_pelvis_residual_moment_nm"])),
         "%s / %s" % (fmt(b["max_pelvis_residual_force_n"]), fmt(b["max_pelvis_residual_moment_nm"]))),
        ("max reserve (N m, fraction of peak)",
         "%s, %.1f %%" % (fmt(a["max_reserve_torque_nm"]), 100 * a["max_reserve_fraction_of_peak_torque"]),
         "%s, %.1f %%" % (fmt(b["max_reserve_torque_nm"]), 100 * b["max_reserve_fraction_of_peak_torque"])),
        ("speed (m/s)", fmt(a["speed_m_s"]), fmt(b["speed_m_s"])),
        ("p = (x_oto, x_hr, x_oic, v_oto, s, c_y)",
         "(" + ", ".join("%.3g" % v for v in o["p_initial"].values()) + ")",
         "(" + ", ".join("%.3g" % v for v in o["p_final"].values()) + ")"),
        ("optimizer", "", "%s, %d iterations, %d evaluations (%d failed), %.1f s" %
         (o["status"], o["iterations"], o["evaluations"], o.get("failed_evaluations", 0), o["wall_s"])),
    ]
    for r in rows:
        print("| %s | %s | %s |" % r)

    print("\n### The other two examples\n")
    print("| quantity | normal | gluteus maximus deactivated | vasti deactivated |\n|---|---|---|---|")
    m, v = S["gmax_weakness"], S["vasti_weakness"]
    fm0, fm1 = group(m["normal"]["muscle_force_integral_ns"], "glut_max"), group(m["pathological"]["muscle_force_integral_ns"], "glut_max")
    fv0, fv1 = group(v["normal"]["muscle_force_integral_ns"], "vas_"), group(v["pathological"]["muscle_force_integral_ns"], "vas_")
    print("| weakened muscles' force integral (N s) | %s / %s | %s (%+.0f %%) | %s (%+.0f %%) |" %
          (fmt(fm0), fmt(fv0), fmt(fm1), 100 * (fm1 / fm0 - 1), fmt(fv1), 100 * (fv1 / fv0 - 1)))
    for key, label in [("speed_m_s", "speed (m/s)"), ("hip_flexion_range_deg", "hip flexion range (deg)"),
                       ("knee_peak_flexion_deg", "knee peak flexion (deg)"), ("ankle_range_deg", "ankle range (deg)"),
                       ("thorax_frontal_range_deg", "trunk lateral tilt range (deg)"),
                       ("peak_hip_abduction_moment_nm_per_kg", "peak hip abduction moment (N m/kg)")]:
        print("| %s | %s | %s | %s |" % (label, fmt(m["normal"][key]), fmt(m["pathological"][key]), fmt(v["pathological"][key])))
    print("| optimizer | | %s, %.1f s | %s, %.1f s |" % (m["optimization"]["status"], m["optimization"]["wall_s"],
                                                      v["optimization"]["status"], v["optimization"]["wall_s"]))
    print("\nload average after the runs: %.2f" % os.getloadavg()[0])


if __name__ == "__main__":
    main()
