#include "core/setup/run_tool.h"

#include "core/setup/analyze_tool.h"
#include "core/setup/id_tool.h"

namespace gaitapp {

ToolRun runSetupFile(const std::string& setupFile, const Registry& registry, const std::string& modelOverride,
                     ToolModels* models) {
  SetupDocument doc;
  loadSetup(setupFile, doc);
  const std::string type = doc.toolType();
  if (type == "InverseKinematicsTool") return runIkTool(readIkTool(doc), registry, modelOverride, models);
  if (type == "InverseDynamicsTool") return runIdTool(readIdTool(doc), registry, modelOverride, models);
  if (type == "AnalyzeTool") return runAnalyzeTool(readAnalyzeTool(doc), registry, modelOverride, models);
  throw InputError(SourceLoc{setupFile, doc.tool->GetLineNum(), type},
                   "tool '" + type + "' is not supported (run-tool runs InverseKinematicsTool, InverseDynamicsTool, AnalyzeTool)");
}

}  // namespace gaitapp

namespace gaitapp {

std::string setupTemplate(const std::string& tool) {
  const std::string head = "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n";
  const std::string tail = "</OpenSimDocument>\n";
  if (tool == "InverseKinematicsTool")
    return head +
           "\t<InverseKinematicsTool name=\"trial\">\n"
           "\t\t<!--Folder of the marker errors file (relative to this file).-->\n"
           "\t\t<results_directory>./</results_directory>\n"
           "\t\t<!--Folder that relative input files are read from (default: this file's folder).-->\n"
           "\t\t<input_directory />\n"
           "\t\t<model_file>model.osim</model_file>\n"
           "\t\t<!--Infinity: constraints are enforced exactly (gaitapp refuses a finite weight when the model has constraints).-->\n"
           "\t\t<constraint_weight>Inf</constraint_weight>\n"
           "\t\t<!--gaitapp converges each frame further than this (steps below 1e-10).-->\n"
           "\t\t<accuracy>1e-05</accuracy>\n"
           "\t\t<IKTaskSet>\n\t\t\t<objects>\n"
           "\t\t\t\t<IKMarkerTask name=\"marker\">\n\t\t\t\t\t<apply>true</apply>\n\t\t\t\t\t<weight>1</weight>\n\t\t\t\t</IKMarkerTask>\n"
           "\t\t\t\t<IKCoordinateTask name=\"coordinate\">\n\t\t\t\t\t<apply>true</apply>\n\t\t\t\t\t<weight>1</weight>\n"
           "\t\t\t\t\t<!--default_value, manual_value or from_file-->\n"
           "\t\t\t\t\t<value_type>default_value</value_type>\n\t\t\t\t\t<value>0</value>\n\t\t\t\t</IKCoordinateTask>\n"
           "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</IKTaskSet>\n"
           "\t\t<marker_file>markers.trc</marker_file>\n"
           "\t\t<!--Coordinates for from_file coordinate tasks (.mot/.sto).-->\n"
           "\t\t<coordinate_file />\n"
           "\t\t<time_range>0 1</time_range>\n"
           "\t\t<report_errors>true</report_errors>\n"
           "\t\t<!--Relative to this file's folder, as OpenSim writes it.-->\n"
           "\t\t<output_motion_file>trial_ik.mot</output_motion_file>\n"
           "\t\t<report_marker_locations>false</report_marker_locations>\n"
           "\t</InverseKinematicsTool>\n" +
           tail;
  if (tool == "InverseDynamicsTool")
    return head +
           "\t<InverseDynamicsTool name=\"trial\">\n"
           "\t\t<results_directory>./</results_directory>\n"
           "\t\t<input_directory />\n"
           "\t\t<model_file>model.osim</model_file>\n"
           "\t\t<time_range>0 1</time_range>\n"
           "\t\t<!--Every model force must be excluded (gaitapp's inverse dynamics applies none): muscles, actuators or all.-->\n"
           "\t\t<forces_to_exclude>muscles</forces_to_exclude>\n"
           "\t\t<external_loads_file>grf.xml</external_loads_file>\n"
           "\t\t<coordinates_file>trial_ik.mot</coordinates_file>\n"
           "\t\t<lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>\n"
           "\t\t<output_gen_force_file>inverse_dynamics.sto</output_gen_force_file>\n"
           "\t</InverseDynamicsTool>\n" +
           tail;
  if (tool == "AnalyzeTool")
    return head +
           "\t<AnalyzeTool name=\"trial\">\n"
           "\t\t<model_file>model.osim</model_file>\n"
           "\t\t<replace_force_set>false</replace_force_set>\n"
           "\t\t<!--ForceSets of CoordinateActuator, PointActuator, TorqueActuator appended to the muscles (SO reserves/residuals).-->\n"
           "\t\t<force_set_files>residual_actuators.xml</force_set_files>\n"
           "\t\t<results_directory>results</results_directory>\n"
           "\t\t<initial_time>0</initial_time>\n"
           "\t\t<final_time>1</final_time>\n"
           "\t\t<!--Fiber lengths in equilibrium with the tendons (else at default_fiber_length) for MuscleAnalysis and Kinematics' accelerations.-->\n"
           "\t\t<solve_for_equilibrium_for_auxiliary_states>true</solve_for_equilibrium_for_auxiliary_states>\n"
           "\t\t<AnalysisSet name=\"Analyses\">\n\t\t\t<objects>\n"
           "\t\t\t\t<Kinematics name=\"Kinematics\">\n\t\t\t\t\t<on>true</on>\n\t\t\t\t\t<start_time>0</start_time>\n"
           "\t\t\t\t\t<end_time>1</end_time>\n\t\t\t\t\t<step_interval>1</step_interval>\n\t\t\t\t\t<in_degrees>true</in_degrees>\n"
           "\t\t\t\t\t<coordinates>all</coordinates>\n\t\t\t\t</Kinematics>\n"
           "\t\t\t\t<StaticOptimization name=\"StaticOptimization\">\n\t\t\t\t\t<on>true</on>\n\t\t\t\t\t<start_time>0</start_time>\n"
           "\t\t\t\t\t<end_time>1</end_time>\n\t\t\t\t\t<step_interval>1</step_interval>\n"
           "\t\t\t\t\t<use_model_force_set>true</use_model_force_set>\n\t\t\t\t\t<activation_exponent>2</activation_exponent>\n"
           "\t\t\t\t\t<use_muscle_physiology>true</use_muscle_physiology>\n\t\t\t\t</StaticOptimization>\n"
           "\t\t\t\t<MuscleAnalysis name=\"MuscleAnalysis\">\n\t\t\t\t\t<on>true</on>\n\t\t\t\t\t<start_time>0</start_time>\n"
           "\t\t\t\t\t<end_time>1</end_time>\n\t\t\t\t\t<step_interval>1</step_interval>\n\t\t\t\t\t<muscle_list>all</muscle_list>\n"
           "\t\t\t\t\t<moment_arm_coordinate_list>knee_angle_r</moment_arm_coordinate_list>\n"
           "\t\t\t\t\t<compute_moments>true</compute_moments>\n\t\t\t\t</MuscleAnalysis>\n"
           "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</AnalysisSet>\n"
           "\t\t<external_loads_file>grf.xml</external_loads_file>\n"
           "\t\t<coordinates_file>trial_ik.mot</coordinates_file>\n"
           "\t\t<lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>\n"
           "\t</AnalyzeTool>\n" +
           tail;
  throw InputError(SourceLoc{"", 0, tool}, "unknown tool '" + tool +
                                               "' (print-setup knows InverseKinematicsTool, InverseDynamicsTool, AnalyzeTool)");
}

}  // namespace gaitapp
