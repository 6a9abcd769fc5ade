<?xml version="1.0" encoding="UTF-8"?>
<GaitStudy name="pendulum">
  <output>out</output>
  <planner type="eipm">
    <height>0.93</height>
    <vertical_amplitude>0.02</vertical_amplitude>
    <step_length>0.5</step_length>
    <heel>-0.05</heel>
    <toe>0.18</toe>
    <metatarsal>0.14</metatarsal>
    <x_oto>-0.12</x_oto>
    <v_oto>1.2</v_oto>
    <s>0.065</s>
    <bounds>
      <x_oto>-0.18 -0.08</x_oto>
      <s>0.03 0.12</s>
    </bounds>
  </planner>
  <sample_rate>50</sample_rate>
  <cycles>2</cycles>
  <pipeline>
    <foot><clearance>0.02</clearance><pitch_ic>0.1</pitch_ic><half_width>0.04</half_width></foot>
    <include_passive>true</include_passive>
    <ik><kp>400</kp><kd>40</kd><posture_k>10</posture_k></ik>
  </pipeline>
  <static_optimization>
    <reserve_optimal_force>2</reserve_optimal_force>
    <reserve_limit_fraction>0.1</reserve_limit_fraction>
  </static_optimization>
  <weakness>
    <muscles>flex*</muscles>
    <mode>weaken</mode>
    <strength>0.4</strength>
  </weakness>
  <objectives>
    <objective type="muscle_force_integral" weight="1"><muscles>flexor</muscles></objective>
    <objective type="muscle_stress" weight="0.5"/>
    <objective type="muscle_capacity_penalty" weight="2"/>
    <objective type="reserve_penalty" weight="0.1"/>
  </objectives>
  <optimizer>
    <max_iterations>5</max_iterations>
    <tolerance>1e-4</tolerance>
    <objective_threshold>10</objective_threshold>
    <finite_difference_step>0.01</finite_difference_step>
    <threads>2</threads>
  </optimizer>
</GaitStudy>
