<?xml version="1.0" encoding="UTF-8"?>
<!-- Gluteus maximus deactivated on both sides (from the journal version of the paper); as in examples/gmed_weakness, the outer optimization over the EIPM
     parameters p minimizes their force integral plus the reserve penalty (eq. 9). docs/results.md -->
<GaitStudy name="gmax_weakness">
  <output>../../out/gmax_weakness</output>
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
    </bounds>
  </planner>
  <sample_rate>100</sample_rate>
  <pipeline><foot><clearance>0.01</clearance><apex_time>0.15</apex_time><tip_roll>0.6</tip_roll><l_s>0.3</l_s></foot></pipeline>
  <weakness>
    <muscles>glut_max*_r glut_max*_l</muscles>
    <mode>deactivate</mode>
  </weakness>
  <objectives>
    <objective type="muscle_force_integral" weight="1"/>
    <objective type="reserve_penalty" weight="0.1"/>
  </objectives>
  <optimizer>
    <max_iterations>25</max_iterations>
    <tolerance>1e-5</tolerance>
    <finite_difference_step>0.02</finite_difference_step>
  </optimizer>
</GaitStudy>
