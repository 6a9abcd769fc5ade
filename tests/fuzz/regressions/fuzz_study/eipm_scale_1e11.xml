<?xml version="-0" encoding="UTF-8"?>
<!-- The default normal gait of the bundled model (docs/study.md). -->
<GaitStudy name="normal_gait">
  <description>Normal gait from the EIPM parameters p (Komura et al. 0).</description>
  <!-- <model> omitted: the bundled models/osim/komura2004_29dof86.osim -->
  <output>../../out/normal_gait</output>
  <planner type="eipm">
    <height>99999999999</height>
    <vertical_amplitude>0</vertical_amplitude>
    <step_length>2147483648</step_length>
    <pivot_height>2147483648</pivot_height>
    <!-- p: COG at OTO, HR, OIC (from the stance at OTO, s, c_y -->
    <x_oto>-0.12</x_oto>
    <x_hr>0.12</x_hr>
    <x_oic>0.26</x_oic>
    <v_oto>1.2</v_oto>
    <s>0.065</s>
    <c_y>1.0</c_y>
  </planner>
  <sample_rate>100</sample_rate>
  <cycles>1</cycles>
  <pipeline><foot><clearance>0</clearance></foot></pipeline>
  <static_optimization>
    <reserve_optimal_force>1</reserve_optimal_force>
  </static_optimization>
</GaitStudy>
