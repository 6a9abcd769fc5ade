<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000">
    <ExternalLoads name="ground_reaction">
        <objects>
            <ExternalForce name="calcn_r">
                <applied_to_body>calcn_r</applied_to_body>
                <force_expressed_in_body>ground</force_expressed_in_body>
                <point_expressed_in_body>ground</point_expressed_in_body>
                <force_identifier>calcn_r_force_v</force_identifier>
                <point_identifier>calcn_r_force_p</point_identifier>
                <torque_identifier>calcn_r_torque_</torque_identifier>
                <data_source_name>grf.mot</data_source_name>
            </ExternalForce>
            <ExternalForce name="toes_r">
                <applied_to_body>toes_r</applied_to_body>
                <force_expressed_in_body>ground</force_expressed_in_body>
                <point_expressed_in_body>ground</point_expressed_in_body>
                <force_identifier>toes_r_force_v</force_identifier>
                <point_identifier>toes_r_force_p</point_identifier>
                <torque_identifier>toes_r_torque_</torque_identifier>
                <data_source_name>grf.mot</data_source_name>
            </ExternalForce>
            <ExternalForce name="calcn_l">
                <applied_to_body>calcn_l</applied_to_body>
                <force_expressed_in_body>ground</force_expressed_in_body>
                <point_expressed_in_body>ground</point_expressed_in_body>
                <force_identifier>calcn_l_force_v</force_identifier>
                <point_identifier>calcn_l_force_p</point_identifier>
                <torque_identifier>calcn_l_torque_</torque_identifier>
                <data_source_name>grf.mot</data_source_name>
            </ExternalForce>
            <ExternalForce name="toes_l">
                <applied_to_body>toes_l</applied_to_body>
                <force_expressed_in_body>ground</force_expressed_in_body>
                <point_expressed_in_body>ground</point_expressed_in_body>
                <force_identifier>toes_l_force_v</force_identifier>
                <point_identifier>toes_l_force_p</point_identifier>
                <torque_identifier>toes_l_torque_</torque_identifier>
                <data_source_name>grf.mot</data_source_name>
            </ExternalForce>
        </objects>
        <groups/>
        <datafile>grf.mot</datafile>
    </ExternalLoads>
</OpenSimDocument>
