#!/usr/bin/env python3
"""Issue 18's clinical criteria (point 3) for the examples/clinical studies, from their
summary.json files: each criterion's number, the normal and pathological values, met or not.

    python3 tools/clinical_criteria.py [OUT_DIR]     (default out/clinical)
"""
import json
import os
import sys


def load(out, name):
    path = os.path.join(out, name, "summary.json")
    return json.load(open(path)) if os.path.exists(path) else None


def pct_lower(n, p):
    return 100.0 * (n - p) / n if n else float("nan")


def rows(name, s):
    sig = s.get("signature", {})
    n, p = sig.get("normal", {}), sig.get("pathological", {})
    out = []
    if name == "hip_abductors":
        out.append(("trunk tilt range 7-14 deg", p["thorax_frontal_range_deg"], 7 <= p["thorax_frontal_range_deg"] <= 14,
                    n["thorax_frontal_range_deg"]))
        out.append(("lean toward stance >= 3 deg", p["thorax_lean_toward_stance_deg"], p["thorax_lean_toward_stance_deg"] >= 3,
                    n["thorax_lean_toward_stance_deg"]))
        d = pct_lower(n["peak_hip_abduction_moment_nm"], p["peak_hip_abduction_moment_nm"])
        out.append(("peak hip abduction moment >= 30 % lower (%)", d, d >= 30, n["peak_hip_abduction_moment_nm"]))
    elif name == "gmax":
        d = p["loading_response_trunk_extension_deg"] - n["loading_response_trunk_extension_deg"]
        out.append(("LR trunk extension >= 3 deg more (deg)", d, d >= 3, n["loading_response_trunk_extension_deg"]))
        d = pct_lower(n["loading_response_peak_hip_extension_moment_nm"], p["loading_response_peak_hip_extension_moment_nm"])
        out.append(("LR hip extension moment >= 30 % lower (%)", d, d >= 30, n["loading_response_peak_hip_extension_moment_nm"]))
    elif name == "vasti":
        r = p["loading_response_peak_knee_flexion_deg"] / n["loading_response_peak_knee_flexion_deg"]
        out.append(("LR peak knee flexion <= half of normal (ratio)", r, r <= 0.5, n["loading_response_peak_knee_flexion_deg"]))
        d = pct_lower(n["loading_response_peak_knee_extension_moment_nm"], p["loading_response_peak_knee_extension_moment_nm"])
        out.append(("LR knee extension moment >= 50 % lower (%)", d, d >= 50, n["loading_response_peak_knee_extension_moment_nm"]))
    elif name == "plantarflexors":
        d = pct_lower(n["peak_ankle_plantarflexion_moment_nm"], p["peak_ankle_plantarflexion_moment_nm"])
        out.append(("peak ankle PF moment >= 30 % lower (%)", d, d >= 30, n["peak_ankle_plantarflexion_moment_nm"]))
        lower = p["speed_m_s"] < n["speed_m_s"] or p["step_length_m"] < n["step_length_m"]
        out.append(("speed or step length lower (speed m/s)", p["speed_m_s"], lower, n["speed_m_s"]))
    elif name == "hip_flexors":
        out.append(("peak hip flexion moment (N m)", p["peak_hip_flexion_moment_nm"], True, n["peak_hip_flexion_moment_nm"]))
    g = s["pathological"]
    out.append(("pelvis residual <= 2 N m", g["max_pelvis_residual_moment_nm"], g["max_pelvis_residual_moment_nm"] <= 2, None))
    out.append(("pelvis residual <= 7.4 N", g["max_pelvis_residual_force_n"], g["max_pelvis_residual_force_n"] <= 7.4, None))
    out.append(("reserves <= 5 % of each joint's peak", g["max_reserve_fraction_of_peak_torque"],
                g["max_reserve_fraction_of_peak_torque"] <= 0.05, None))
    return out


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "out/clinical"
    print("| study | criterion | pathological | met | normal |\n|---|---|---|---|---|")
    for name in ["hip_abductors", "gmax", "vasti", "plantarflexors", "hip_flexors"]:
        s = load(out, name)
        if s is None:
            print(f"| {name} | (no summary.json) | | | |")
            continue
        for label, v, ok, normal in rows(name, s):
            nv = "" if normal is None else f"{normal:.3g}"
            print(f"| {name} | {label} | {v:.3g} | {'yes' if ok else 'no'} | {nv} |")
        v = s["feasibility"]["violations"]
        worst = list(v.values() if isinstance(v, dict) else v)[:1]  # keyed by joint (largest reserve first)
        w = f"{worst[0]['joint']} {worst[0]['amount']:.3g}" if worst else "-"
        print(f"| {name} | status | {s['status']} (worst: {w}) | | |")


if __name__ == "__main__":
    main()
