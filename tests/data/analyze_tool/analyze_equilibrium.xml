<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
	<AnalyzeTool name="subject01_walk1">
		<model_file>subject01_simbody_adjusted.osim</model_file>
		<replace_force_set>false</replace_force_set>
		<force_set_files>gait2392_SO_Residual_Actuators.xml</force_set_files>
		<results_directory>eq</results_directory>
		<output_precision>17</output_precision>
		<initial_time>0.6</initial_time>
		<final_time>0.7</final_time>
		<solve_for_equilibrium_for_auxiliary_states>true</solve_for_equilibrium_for_auxiliary_states>
		<maximum_number_of_integrator_steps>20000</maximum_number_of_integrator_steps>
		<maximum_integrator_step_size>1</maximum_integrator_step_size>
		<minimum_integrator_step_size>1e-08</minimum_integrator_step_size>
		<integrator_error_tolerance>1.0000000000000001e-05</integrator_error_tolerance>
		<AnalysisSet name="Analyses">
			<objects>
				<Kinematics name="Kinematics">
					<on>true</on>
					<start_time>0.6</start_time>
					<end_time>0.7</end_time>
					<step_interval>1</step_interval>
					<in_degrees>false</in_degrees>
					<coordinates>all</coordinates>
				</Kinematics>
				<StaticOptimization name="StaticOptimization">
					<on>true</on>
					<start_time>0.6</start_time>
					<end_time>0.7</end_time>
					<step_interval>1</step_interval>
					<in_degrees>true</in_degrees>
					<use_model_force_set>true</use_model_force_set>
					<activation_exponent>2</activation_exponent>
					<use_muscle_physiology>true</use_muscle_physiology>
					<optimizer_convergence_criterion>0.0001</optimizer_convergence_criterion>
					<optimizer_max_iterations>100</optimizer_max_iterations>
				</StaticOptimization>
				<MuscleAnalysis name="MuscleAnalysis">
					<on>true</on>
					<start_time>0.6</start_time>
					<end_time>0.7</end_time>
					<step_interval>1</step_interval>
					<in_degrees>false</in_degrees>
					<muscle_list>glut_med1_r semimem_r rect_fem_r vas_int_r med_gas_r soleus_r tib_ant_r psoas_l</muscle_list>
					<moment_arm_coordinate_list>hip_flexion_r knee_angle_r ankle_angle_l</moment_arm_coordinate_list>
					<compute_moments>true</compute_moments>
				</MuscleAnalysis>
			</objects>
			<groups />
		</AnalysisSet>
		<ControllerSet name="Controllers"><objects /><groups /></ControllerSet>
		<external_loads_file>subject01_walk1_grf.xml</external_loads_file>
		<states_file />
		<coordinates_file>subject01_walk1_ik.mot</coordinates_file>
		<speeds_file />
		<lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>
	</AnalyzeTool>
</OpenSimDocument>
