#!/usr/bin/env python3
"""Writes the bad-study corpus tests/bad_inputs/studies/*.xml, its expected.tsv and base/study.xml.

Each case is the valid study BASE below (the GMED experiment of examples/gmed_weakness, with
its output in the study's own folder) changed by exact text substitutions. As in
tools/make_bad_inputs.py, the expected line is found independently of gaitapp: it is the line
of the `blame` text in the derived file (the element the error should point at), and the
fragment is the part of the message a user must see. Run from the repository root:

    python3 tools/make_bad_studies.py
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bad_corpus import Corpus, sub  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "bad_inputs", "studies")

BASE = """<?xml version="1.0" encoding="UTF-8"?>
<GaitStudy name="bad_study">
  <output>out</output>
  <planner type="eipm">
    <height>0.93</height>
    <vertical_amplitude>0.03</vertical_amplitude>
    <step_length>0.55</step_length>
    <pivot_height>0.15</pivot_height>
    <x_oto>-0.12</x_oto>
    <x_hr>0.12</x_hr>
    <x_oic>0.26</x_oic>
    <v_oto>1.2</v_oto>
    <s>0.065</s>
    <c_y>1.0</c_y>
    <bounds>
      <x_oto>-0.18 -0.08</x_oto>
      <x_hr>0.08 0.16</x_hr>
      <x_oic>0.22 0.30</x_oic>
      <v_oto>1.05 1.35</v_oto>
      <s>0.03 0.12</s>
      <c_y>0.5 2.5</c_y>
    </bounds>
  </planner>
  <sample_rate>100</sample_rate>
  <static_optimization><reserve_optimal_force>1</reserve_optimal_force></static_optimization>
  <weakness>
    <muscles>glut_med*_r glut_med*_l</muscles>
    <mode>deactivate</mode>
  </weakness>
  <objectives>
    <objective type="muscle_force_integral" weight="1"/>
    <objective type="reserve_penalty" weight="0.1"/>
  </objectives>
  <optimizer>
    <max_iterations>25</max_iterations>
    <finite_difference_step>0.02</finite_difference_step>
  </optimizer>
</GaitStudy>
"""

WEAKEN = ("<mode>deactivate</mode>", "<mode>weaken</mode>\n    <strength>0.5</strength>")


CORPUS = Corpus()
case = CORPUS.case


def bad(name, pairs, blame, fragment, occurrence=1):
    case(name, sub(BASE, *pairs), blame, fragment, occurrence)


# Weakness (#6): strength k outside (0, 1], unknown mode, patterns that match nothing.
bad("strength_zero.xml", [WEAKEN, ("<strength>0.5<", "<strength>0<")], "<strength>",
    "strength must be in (0, 1], got 0")
bad("strength_above_one.xml", [WEAKEN, ("<strength>0.5<", "<strength>1.5<")], "<strength>",
    "strength must be in (0, 1], got 1.5")
bad("strength_negative.xml", [WEAKEN, ("<strength>0.5<", "<strength>-0.2<")], "<strength>",
    "strength must be in (0, 1], got -0.2")
bad("strength_nan.xml", [WEAKEN, ("<strength>0.5<", "<strength>nan<")], "<strength>",
    "expected a finite number, got 'nan'")
bad("strength_not_a_number.xml", [WEAKEN, ("<strength>0.5<", "<strength>half<")], "<strength>",
    "expected a number, got 'half'")
bad("unknown_weakness_mode.xml", [("<mode>deactivate<", "<mode>cripple<")], "<mode>",
    "mode must be 'deactivate' or 'weaken', got 'cripple'")
bad("weakness_pattern_matches_nothing.xml", [("glut_med*_l", "glut_mid*_l")], "<weakness>",
    "'glut_mid*_l' matches no muscle of the model")
bad("weakness_unknown_muscle.xml", [("glut_med*_r glut_med*_l", "glut_med1_r gluteus_medius_l")], "<weakness>",
    "'gluteus_medius_l' matches no muscle of the model")
bad("weakness_names_no_muscle.xml", [("<muscles>glut_med*_r glut_med*_l</muscles>", "<muscles> </muscles>")],
    "<weakness>", "<muscles> names no muscle")
bad("weakness_without_muscles.xml", [("    <muscles>glut_med*_r glut_med*_l</muscles>\n", "")], "<weakness>",
    "missing <muscles>")
bad("weakness_unknown_element.xml", [("<mode>deactivate</mode>", "<mode>deactivate</mode>\n    <side>left</side>")],
    "<side>", "unknown element in <weakness>")

# Parameter bounds (#5, #6): p outside its bounds, bounds that exclude the initial p, min > max.
bad("parameter_outside_bounds.xml", [("<v_oto>1.2</v_oto>", "<v_oto>9.0</v_oto>")], "<v_oto>9.0",
    "eipm parameter v_oto = 9.000000 is outside its bounds [1.050000, 1.350000]")
bad("bounds_exclude_initial.xml", [("<x_oto>-0.18 -0.08</x_oto>", "<x_oto>-0.10 -0.08</x_oto>")], "<x_oto>-0.12",
    "eipm parameter x_oto = -0.120000 is outside its bounds [-0.100000, -0.080000]")
bad("bounds_min_above_max.xml", [("<s>0.03 0.12</s>", "<s>0.12 0.03</s>")], "<s>0.12 0.03",
    "bounds of s must be two numbers, min <= max")
bad("bounds_one_number.xml", [("<c_y>0.5 2.5</c_y>", "<c_y>0.5</c_y>")], "<c_y>0.5<",
    "bounds of c_y must be two numbers, min <= max")
bad("bounds_not_numbers.xml", [("<x_hr>0.08 0.16</x_hr>", "<x_hr>low high</x_hr>")], "<x_hr>low",
    "expected a number, got 'low'")

# Planner (#5): unknown planner, negative step length, a parameter that is not a number.
bad("unknown_planner.xml", [('type="eipm"', 'type="lipm"')], "<planner", "unknown planner 'lipm'; registered: eipm")
bad("negative_step_length.xml", [("<step_length>0.55<", "<step_length>-0.55<")], "<step_length>", "step_length")
bad("huge_step_length.xml", [("<step_length>0.55<", "<step_length>1e6<")], "<step_length>",
    "must be at most twice the COG height")
bad("step_length_1e308.xml", [("<step_length>0.55<", "<step_length>1e308<")], "<step_length>",
    "must be at most twice the COG height")
# Repeated singleton elements (issue 21, class 7): refused at the second one.
bad("duplicate_output.xml", [("<output>out</output>", "<output>out</output>\n  <output>out2</output>")],
    "<output>out2", "duplicate <output> (the first is at line 3)")
bad("duplicate_planner.xml", [("  <sample_rate>100</sample_rate>", '  <planner type="eipm"><height>0.9</height></planner>\n  <sample_rate>100</sample_rate>')],
    '<planner type="eipm"><height>0.9', "duplicate <planner>")
bad("duplicate_mode.xml", [("<mode>deactivate</mode>", "<mode>deactivate</mode>\n    <mode>weaken</mode>")],
    "<mode>weaken", "duplicate <mode>")
bad("duplicate_bound.xml", [("<s>0.03 0.12</s>", "<s>0.03 0.12</s>\n      <s>0.04 0.10</s>")],
    "<s>0.04 0.10", "duplicate <bounds.s> (the first is at line 20)")
# Foot settings out of range (issue 21, class 3): named at their line.
FOOT = ("  <sample_rate>100</sample_rate>", "  <sample_rate>100</sample_rate>\n  <pipeline><foot><apex_time>0.15</apex_time><l_s>0.3</l_s></foot></pipeline>")
bad("foot_apex_time_negative.xml", [FOOT, ("<apex_time>0.15<", "<apex_time>-1<")], "<apex_time>",
    "apex_time must lie in (0, 1), got -1")
bad("foot_l_s_zero.xml", [FOOT, ("<l_s>0.3<", "<l_s>0<")], "<l_s>", "l_s must be > 0 m, got 0")
bad("foot_acceleration_blend_too_long.xml",
    [FOOT, ("<l_s>0.3</l_s>", "<l_s>0.3</l_s><acceleration_blend>0.5</acceleration_blend>")], "<acceleration_blend>",
    "acceleration_blend must lie in [0, 0.2] s, got 0.5")
bad("contact_height_too_large.xml",
    [FOOT, ("</foot></pipeline>", "</foot><contact><height>0.2</height></contact></pipeline>")], "<height>0.2",
    "contact.height must lie in [0.002, 0.05] m, got 0.2")
bad("step_length_two_metres.xml", [("<step_length>0.55<", "<step_length>2<")], "<step_length>",
    "must be at most twice the COG height")
bad("parameter_not_a_number.xml", [("<x_hr>0.12</x_hr>", "<x_hr>0,12</x_hr>")], "<x_hr>0,12",
    "expected a number, got '0,12'")
bad("vertical_profile_unknown.xml",
    [("<vertical_amplitude>0.03</vertical_amplitude>", "<vertical_profile>sine</vertical_profile>")],
    "<vertical_profile>", "vertical_profile must be constant, cosine or arc")
bad("double_support_zmp_unknown.xml",
    [("<vertical_amplitude>0.03</vertical_amplitude>",
      "<vertical_amplitude>0.03</vertical_amplitude><double_support_zmp>cubic</double_support_zmp>")],
    "<double_support_zmp>", "double_support_zmp must be linear or smooth, got 'cubic'")
bad("vertical_arc_without_radius.xml",
    [("<vertical_amplitude>0.03</vertical_amplitude>", "<vertical_profile>arc</vertical_profile>")],
    "<vertical_profile>", "vertical_profile arc needs vertical_radius")
bad("vertical_arc_too_short.xml",
    [("<vertical_amplitude>0.03</vertical_amplitude>",
      "<vertical_profile>arc</vertical_profile><vertical_radius>0.1</vertical_radius>")],
    "<vertical_radius>", "shorter than the COG's distance from the arc's apex")
bad("vertical_amplitude_with_arc.xml",
    [("<vertical_amplitude>0.03</vertical_amplitude>",
      "<vertical_amplitude>0.03</vertical_amplitude><vertical_profile>arc</vertical_profile>"
      "<vertical_radius>1.1</vertical_radius>")],
    "<vertical_amplitude>", "vertical_amplitude applies to vertical_profile cosine only")
bad("vertical_amplitude_too_large.xml", [("<vertical_amplitude>0.03<", "<vertical_amplitude>0.2<")],
    "<vertical_amplitude>", "vertical_amplitude must be in [0, 0.1) m")
bad("no_planner.xml", [(BASE[BASE.index("  <planner"):BASE.index("  <sample_rate>")], "")], "<GaitStudy",
    "missing <planner>")

# Objectives (#6): unknown name, negative or NaN weight, no type, a muscle pattern matching nothing.
bad("unknown_objective.xml", [('"muscle_force_integral"', '"muscle_force_integrl"')], "<objective ",
    "unknown objective 'muscle_force_integrl'; registered:")
bad("objective_negative_weight.xml", [('weight="0.1"', 'weight="-0.1"')], 'weight="-0.1"',
    "objective 'reserve_penalty': weight must be >= 0, got -0.1")
bad("objective_nan_weight.xml", [('weight="1"', 'weight="NaN"')], 'weight="NaN"',
    "expected a finite number, got 'NaN'")
bad("objective_weight_not_a_number.xml", [('weight="1"', 'weight="heavy"')], 'weight="heavy"',
    "expected a number, got 'heavy'")
bad("objective_without_type.xml", [('type="reserve_penalty" ', "")], '<objective weight="0.1"',
    "objective has no type attribute")
bad("objective_muscles_match_nothing.xml",
    [('<objective type="muscle_force_integral" weight="1"/>',
      '<objective type="muscle_force_integral" weight="1">\n      <muscles>vast_nothing*</muscles>\n'
      '    </objective>')],
    "<muscles>vast", "'vast_nothing*' matches no muscle of the model")
bad("optimizer_without_objectives.xml",
    [(BASE[BASE.index("  <objectives>"):BASE.index("  <optimizer>")], "")], "<optimizer>",
    "<optimizer> needs at least one <objective>")

# Optimizer and pipeline settings.
bad("finite_difference_step_too_large.xml", [("<finite_difference_step>0.02<", "<finite_difference_step>0.5<")],
    "<optimizer>", "finite_difference_step must be in (0, 0.1)")
bad("negative_max_iterations.xml", [("<max_iterations>25<", "<max_iterations>-3<")], "<max_iterations>",
    "max_iterations must be a whole number in [0, 100000], got -3")
bad("fractional_max_iterations.xml", [("<max_iterations>25<", "<max_iterations>2.5<")], "<max_iterations>",
    "max_iterations must be a whole number in [0, 100000], got 2.5")
bad("negative_threads.xml", [("</optimizer>", "  <threads>-2</threads>\n  </optimizer>")], "<threads>",
    "threads must be a whole number in [0, 1024], got -2")
bad("unknown_optimizer_element.xml", [("<max_iterations>25</max_iterations>", "<max_iteration>25</max_iteration>")],
    "<max_iteration>", "unknown element in <optimizer>")
bad("sample_rate_out_of_range.xml", [("<sample_rate>100<", "<sample_rate>5<")], "<sample_rate>",
    "sample_rate must be in [10, 2000] Hz")
bad("zero_cycles.xml", [("<sample_rate>100</sample_rate>", "<sample_rate>100</sample_rate>\n  <cycles>0</cycles>")],
    "<cycles>", "cycles must be a whole number in [1, 20], got 0")
bad("huge_cycles.xml", [("<sample_rate>100</sample_rate>", "<sample_rate>100</sample_rate>\n  <cycles>1e300</cycles>")],
    "<cycles>", "cycles must be a whole number in [1, 20], got 1e+300")
bad("zero_reserve_optimal_force.xml", [("<reserve_optimal_force>1<", "<reserve_optimal_force>0<")],
    "<static_optimization>", "reserve_optimal_force must be > 0")

# The study file itself (#5): missing model, unknown element, not a study, broken XML, output.
bad("missing_model.xml", [("<output>out</output>", "<output>out</output>\n  <model>no_such_model.osim</model>")],
    "<model>", "no_such_model.osim' does not exist")
bad("unknown_element.xml", [("<sample_rate>100</sample_rate>", "<sample_rat>100</sample_rat>")], "<sample_rat>",
    "unknown element in <GaitStudy>")
bad("not_a_study.xml", [("<GaitStudy name", "<GaitStudio name"), ("</GaitStudy>", "</GaitStudio>")], "<GaitStudio",
    "not a gaitapp study (root element must be GaitStudy)")
case("truncated.xml", BASE[:BASE.index("  <weakness>") + len("  <weakness>\n")], "<weakness>",
     "malformed XML: an element opened here is never closed")
case("empty.xml", "", 1, "empty")
# Roles (issue 19, point 6; docs/study.md "Roles"): a declared part the model lacks, named at its line.
ROLES = ("  <sample_rate>100</sample_rate>", "  <roles>\n    <pelvis>pelvis</pelvis>\n  </roles>\n  <sample_rate>100</sample_rate>")
bad("role_pelvis_not_a_body.xml", [ROLES, ("<pelvis>pelvis</pelvis>", "<pelvis>hips</pelvis>")], "<pelvis>hips",
    "has no body 'hips' for the gait role 'pelvis'")
bad("role_driven_not_a_coordinate.xml", [ROLES, ("<pelvis>pelvis</pelvis>", "<driven>hip_flexion_r elbow_flex_r</driven>")],
    "<driven>", "has no coordinate 'elbow_flex_r' for the gait role 'muscle-driven coordinates'")
bad("role_panel_matches_no_muscle.xml", [ROLES, ("<pelvis>pelvis</pelvis>", '<panel label="GMED">glmed*_r</panel>')],
    "<panel label", "glmed*_r")
bad("unwritable_output_folder.xml", [("<output>out</output>", "<output>/dev/null/out</output>")], "<output>",
    "output folder is not writable")

# Settings as optimization variables (issue 18, point 1; docs/study.md "Bounds"): a bound that
# excludes the setting's value or leaves its range, and names that are not variables.
C_Y_BOUND = "      <c_y>0.5 2.5</c_y>\n"
bad("bounds_exclude_setting.xml", [(C_Y_BOUND, C_Y_BOUND + "      <step_length>0.6 0.7</step_length>\n")],
    "<step_length>0.6", "step_length = 0.55 (its setting or default) is outside its bounds [0.6, 0.7] m")
bad("bounds_leave_setting_range.xml", [(C_Y_BOUND, C_Y_BOUND + "      <step_length>0.1 0.7</step_length>\n")],
    "<step_length>0.1", "bounds of step_length [0.1, 0.7] leave its range [0.2, 1.2] m")
bad("bounds_not_a_variable.xml", [(C_Y_BOUND, C_Y_BOUND + "      <mass>70 80</mass>\n")], "<mass>",
    "names 'mass', which is not a variable; variables: x_oto, x_hr, x_oic, v_oto, s, c_y, height, step_length, "
    "pivot_height, vertical_amplitude")
SO_LINE = "  <static_optimization><reserve_optimal_force>1</reserve_optimal_force></static_optimization>\n"


def pipeline(xml):
    return (SO_LINE, xml + SO_LINE)


def pipeline_bounds(inner):
    return pipeline("  <pipeline>\n    <bounds>" + inner + "</bounds>\n  </pipeline>\n")


bad("pipeline_bounds_exclude_default.xml", [pipeline_bounds("<ik><trunk_pitch>0.1 0.2</trunk_pitch></ik>")],
    "<trunk_pitch>", "ik.trunk_pitch = 0 (its setting or default) is outside its bounds [0.1, 0.2] rad")
bad("pipeline_bounds_fixed_setting.xml", [pipeline_bounds("<foot><half_width>0.03 0.05</half_width></foot>")],
    "<half_width>", "names 'foot.half_width', which is not a variable")
bad("pipeline_bounds_one_number.xml", [pipeline_bounds("<ik><trunk_pitch>0.1</trunk_pitch></ik>")],
    "<trunk_pitch>", "bounds of ik.trunk_pitch must be two numbers, min <= max")
bad("pipeline_bounds_unknown.xml", [pipeline_bounds("<foot><width>0.1 0.2</width></foot>")],
    "<width>", "names 'foot.width', which is not a variable; variables: foot.clearance, foot.pitch_ic")
# Height from the legs (issue 17; docs/eipm.md "Height from the legs"): its settings' ranges.
bad("height_harmonics_fraction.xml",
    [pipeline("  <pipeline><height><from_legs>true</from_legs><harmonics>2.5</harmonics></height></pipeline>\n")],
    "<harmonics>", "height.harmonics must be a whole number in [1, 30]")
bad("height_knots_out_of_order.xml",
    [pipeline("  <pipeline><height><from_legs>true</from_legs><peak_at>0.7</peak_at><min_at>0.6</min_at></height>"
              "</pipeline>\n")],
    "<pipeline><height>", "height: 0 < peak_at < min_at < 1 is needed")


def main():
    CORPUS.write(OUT)
    # The valid study every case is derived from (a test checks that it passes every check).
    os.makedirs(os.path.join(OUT, "base"), exist_ok=True)
    with open(os.path.join(OUT, "base", "study.xml"), "w") as f:
        f.write(BASE)


if __name__ == "__main__":
    main()
