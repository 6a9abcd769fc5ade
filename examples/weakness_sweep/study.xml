<?xml version="1.0" encoding="UTF-8"?>
<!-- The base study of the weakness sweep (examples/weakness_sweep/sweep.xml; issue 18, point 4):
     the effort objective of examples/gmed_sweep (all-muscle stress + capacity penalty + reserve
     penalty), varying the EIPM's p, the step length and the trunk pitch target (docs/study.md,
     "Variable settings"). The sweep replaces the weakened muscles and the strength. -->
<GaitStudy name="weakness_effort">
  <output>../../out/weakness_effort</output>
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
  <pipeline><foot><clearance>0.01</clearance><apex_time>0.15</apex_time><tip_roll>0.6</tip_roll><l_s>0.3</l_s></foot><ik><vertical_momentum_hard>true</vertical_momentum_hard></ik><bounds><ik><trunk_pitch>-0.2 0.2</trunk_pitch></ik></bounds></pipeline>
  <weakness>
    <muscles>glut_med*_r glut_med*_l</muscles>
    <mode>weaken</mode>
    <strength>0.6</strength>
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
