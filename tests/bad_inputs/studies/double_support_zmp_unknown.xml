<?xml version="1.0" encoding="UTF-8"?>
<GaitStudy name="bad_study">
  <output>out</output>
  <planner type="eipm">
    <height>0.93</height>
    <vertical_amplitude>0.03</vertical_amplitude><double_support_zmp>cubic</double_support_zmp>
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
