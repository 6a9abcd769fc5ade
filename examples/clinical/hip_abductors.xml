<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 18, point 3: hip abductors (gluteus medius and minimus) deactivated: SO caps them at 0.1 % of F0. Effort objective of examples/gmed_sweep (all-muscle stress +
     capacity penalty + reserve penalty); the optimizer varies the EIPM's p, the step length and
     the pipeline settings in <pipeline><bounds> (docs/study.md, "Variable settings").
     Clinical expectation: trunk lateral tilt range 7-14 deg, mean lean toward the stance leg in single support >= 3 deg, peak hip abduction moment >= 30 % lower; dynamically consistent (pelvis residual <= 2 N m, 7.4 N) and
     muscle-feasible (reserves <= 5 % of each joint's peak): summary.json status, signature.
     gaitapp examples/clinical/hip_abductors.xml  ->  out/clinical/hip_abductors/ -->
<GaitStudy name="clinical_hip_abductors">
  <output>../../out/clinical/hip_abductors</output>
  <planner type="eipm">
    <height>0.94</height>
    <vertical_amplitude>0.02</vertical_amplitude>
    <step_length>0.52</step_length>
    <pivot_height>0.15</pivot_height>
    <x_oto>-0.14</x_oto>
    <x_hr>0.14</x_hr>
    <x_oic>0.28</x_oic>
    <v_oto>1.2</v_oto>
    <s>0.065</s>
    <c_y>1.0</c_y>
    <bounds>
      <x_oto>-0.22 -0.10</x_oto>
      <x_hr>0.08 0.16</x_hr>
      <x_oic>0.22 0.30</x_oic>
      <v_oto>1.05 1.35</v_oto>
      <s>0.03 0.12</s>
      <c_y>0.5 2.5</c_y>
      <step_length>0.45 0.62</step_length>
    </bounds>
  </planner>
  <sample_rate>100</sample_rate>
  <pipeline><foot><clearance>0.01</clearance><apex_time>0.15</apex_time><tip_roll>0.6</tip_roll><l_s>0.3</l_s></foot><ik><vertical_momentum_hard>true</vertical_momentum_hard><posture_k>100</posture_k></ik><bounds><ik><posture_k>30 150</posture_k></ik></bounds></pipeline>
  <weakness>
    <muscles>glut_med*_r glut_med*_l glut_min*_r glut_min*_l</muscles>
    <mode>weaken</mode>
    <strength>0.001</strength>
  </weakness>
  <objectives>
    <objective type="muscle_stress" weight="1"/>
    <objective type="muscle_capacity_penalty" weight="1"/>
    <objective type="reserve_penalty" weight="0.1"/>
  </objectives>
  <optimizer>
    <max_iterations>25</max_iterations>
    <tolerance>1e-5</tolerance>
    <finite_difference_step>0.02</finite_difference_step>
  </optimizer>
</GaitStudy>
