<?xml version="1.0" encoding="UTF-8"?>
<!-- The default normal gait of the bundled model (docs/study.md). -->
<GaitStudy name="normal_gait">
  <description>Normal gait from the EIPM parameters p (Komura et al. 2004).</description>
  <!-- <model> omitted: the bundled models/osim/komura2004_29dof86.osim -->
  <output>../../out/normal_gait</output>
  <planner type="eipm">
    <height>0.95</height>  <!-- issue 17: smallest stance knee flexion 26 -> 15 deg (0.94 m) -->
    <vertical_amplitude>0.02</vertical_amplitude>
    <step_length>0.56</step_length>  <!-- issue 17: cadence 119 /min at 1.11 m/s (0.52 m: 131 /min); docs/results.md -->
    <pivot_height>0.2</pivot_height>
    <!-- p: COG at OTO, HR, OIC (from the stance ankle), velocity at OTO, s, c_y -->
    <x_oto>-0.16</x_oto>
    <x_hr>0.14</x_hr>
    <x_oic>0.30</x_oic>
    <v_oto>1.19</v_oto>
    <s>0.065</s>
    <c_y>0.68</c_y>  <!-- issue 17: frontal angular momentum 6.5 kg m^2/s p-p (subject01 7.6; c_y 1: 0) -->
  </planner>
  <sample_rate>100</sample_rate>
  <cycles>1</cycles>  <!-- from the stored steady state: no run-in cycle needed (docs/whole_body_ik.md, "Steady start") -->
  <!-- issue 17: continuous foot accelerations (acceleration_blend, docs/whole_body_ik.md section 2); the
       C2 roll from rest needs the longer tip_roll 0.65 (0.6: reserves 14-25 % of the joint's peak) -->
  <pipeline><foot><clearance>0.01</clearance><apex_time>0.15</apex_time><tip_roll>0.65</tip_roll><l_s>0.3</l_s>
    <acceleration_blend>0.1</acceleration_blend></foot></pipeline>
  <static_optimization>
    <reserve_optimal_force>1</reserve_optimal_force>
  </static_optimization>
</GaitStudy>
