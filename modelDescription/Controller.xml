<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Controller" guid="{ccd227be-a283-ad84-27db-c0f0ba465745}" description="Controller of the dual-stage 3D concrete printer: reference tracks, pre-tension, H-infinity, feed-forward and PI for the cable-driven coarse stage, task-space PI for the Stewart-Gough fine stage, an estimator of the plant from its instruments" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Debug information, when debug logging is on"/>
    <Category name="logStatusWarning" description="Warnings: the call returned fmi2Warning"/>
    <Category name="logStatusError" description="Errors: the call returned fmi2Error"/>
    <Category name="logStatusFatal" description="Fatal errors: the instance is unusable"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.005"/>
  <ModelVariables>
    <ScalarVariable name="x_A_meas" valueReference="0" description="x_A as the unit's tracker measures it" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_A_meas" valueReference="1" description="y_A as the unit's tracker measures it" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_A_meas" valueReference="2" description="z_A as the unit's tracker measures it" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="phi_A_meas" valueReference="3" description="phi_A as the unit's 6-DoF probe measures it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_A_meas" valueReference="4" description="theta_A as the unit's 6-DoF probe measures it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_A_meas" valueReference="5" description="psi_A as the unit's 6-DoF probe measures it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_A_stamp" valueReference="6" description="time the unit tracker's sample was taken (the latency is compensated from it)" causality="input" variability="continuous">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_B_meas" valueReference="7" description="x_B (the nozzle) as the platform's tracker measures it" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_B_meas" valueReference="8" description="y_B as the platform's tracker measures it" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_B_meas" valueReference="9" description="z_B as the platform's tracker measures it" causality="input" variability="continuous">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_B_meas" valueReference="10" description="alpha_B as the platform's 6-DoF probe measures it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="beta_B_meas" valueReference="11" description="beta_B as the platform's 6-DoF probe measures it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_B_meas" valueReference="12" description="zeta_B as the platform's 6-DoF probe measures it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_B_stamp" valueReference="13" description="time the platform tracker's sample was taken" causality="input" variability="continuous">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_1_meas" valueReference="14" description="drum 1 angle as its encoder counts it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_2_meas" valueReference="15" description="drum 2 angle as its encoder counts it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_3_meas" valueReference="16" description="drum 3 angle as its encoder counts it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_4_meas" valueReference="17" description="drum 4 angle as its encoder counts it" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="encoder_stamp" valueReference="18" description="time the encoders' sample was taken" causality="input" variability="continuous">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tension_1_meas" valueReference="19" description="cable 1 tension as its drum's load cell measures it" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tension_2_meas" valueReference="20" description="cable 2 tension as its drum's load cell measures it" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tension_3_meas" valueReference="21" description="cable 3 tension as its drum's load cell measures it" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tension_4_meas" valueReference="22" description="cable 4 tension as its drum's load cell measures it" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="loadcell_stamp" valueReference="23" description="time the load cells' sample was taken" causality="input" variability="continuous">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="frame_time" valueReference="24" description="time the instruments showed these readings: the controller samples the frame of each step's start" causality="input" variability="continuous">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_1" valueReference="25" description="drum 1 torque command, tau_pre + tau_hinf + tau_ff + tau_pi, limited" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_2" valueReference="26" description="drum 2 torque command, tau_pre + tau_hinf + tau_ff + tau_pi, limited" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_3" valueReference="27" description="drum 3 torque command, tau_pre + tau_hinf + tau_ff + tau_pi, limited" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_4" valueReference="28" description="drum 4 torque command, tau_pre + tau_hinf + tau_ff + tau_pi, limited" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f_1" valueReference="29" description="leg 1 force command (7-2), positive extends it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_2" valueReference="30" description="leg 2 force command (7-2), positive extends it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_3" valueReference="31" description="leg 3 force command (7-2), positive extends it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_4" valueReference="32" description="leg 4 force command (7-2), positive extends it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_5" valueReference="33" description="leg 5 force command (7-2), positive extends it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_6" valueReference="34" description="leg 6 force command (7-2), positive extends it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref" valueReference="35" description="reference track x (4-6)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_ref" valueReference="36" description="reference track y (4-6)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e_A" valueReference="37" description="coarse error norm |(x_A - x_ref, y_A - y_ref)| as the controller estimates it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e_B" valueReference="38" description="nozzle error norm |(x_B - x_ref, y_B - y_ref)| as the controller estimates it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pre_1" valueReference="39" description="drum 1 torque: the pre-tension (4-3)-(4-9) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pre_2" valueReference="40" description="drum 2 torque: the pre-tension (4-3)-(4-9) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pre_3" valueReference="41" description="drum 3 torque: the pre-tension (4-3)-(4-9) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pre_4" valueReference="42" description="drum 4 torque: the pre-tension (4-3)-(4-9) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff_1" valueReference="43" description="drum 1 torque: the feed-forward (5-76) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff_2" valueReference="44" description="drum 2 torque: the feed-forward (5-76) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff_3" valueReference="45" description="drum 3 torque: the feed-forward (5-76) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ff_4" valueReference="46" description="drum 4 torque: the feed-forward (5-76) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pi_1" valueReference="47" description="drum 1 torque: the PI (5-1) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pi_2" valueReference="48" description="drum 2 torque: the PI (5-1) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pi_3" valueReference="49" description="drum 3 torque: the PI (5-1) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pi_4" valueReference="50" description="drum 4 torque: the PI (5-1) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hinf_1" valueReference="51" description="drum 1 torque: the H-infinity (5-4) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hinf_2" valueReference="52" description="drum 2 torque: the H-infinity (5-4) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hinf_3" valueReference="53" description="drum 3 torque: the H-infinity (5-4) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_hinf_4" valueReference="54" description="drum 4 torque: the H-infinity (5-4) term" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dx_hat_1" valueReference="55" description="identified offset x of anchor 1 from its nominal position (0 unless identify_anchors)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dy_hat_1" valueReference="56" description="identified offset y of anchor 1 from its nominal position (0 unless identify_anchors)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dx_hat_2" valueReference="57" description="identified offset x of anchor 2 from its nominal position (0 unless identify_anchors)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dy_hat_2" valueReference="58" description="identified offset y of anchor 2 from its nominal position (0 unless identify_anchors)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dx_hat_3" valueReference="59" description="identified offset x of anchor 3 from its nominal position (0 unless identify_anchors)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dy_hat_3" valueReference="60" description="identified offset y of anchor 3 from its nominal position (0 unless identify_anchors)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dx_hat_4" valueReference="61" description="identified offset x of anchor 4 from its nominal position (0 unless identify_anchors)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dy_hat_4" valueReference="62" description="identified offset y of anchor 4 from its nominal position (0 unless identify_anchors)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="printing" valueReference="63" description="the reference moves along the track (from start_delay to start_delay + track_duration): the extruder's command; the nozzle error that counts is the one while printing" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="trajectory" valueReference="64" description="reference track (4-6): spiral, circle, square or full_story" causality="parameter" variability="fixed">
      <String start="spiral"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="65" description="printing speed along the track" causality="parameter" variability="fixed">
      <Real unit="m/s" min="0.05" max="0.5" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="start_delay" valueReference="66" description="time the reference rests at the track's start before it moves; the output printing (the extruder) is off meanwhile" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="3600.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="hinf_design" valueReference="67" description="H-infinity controller (with enable_hinf): nominal (resources/hinf.json, thesis 5-4-9), robust (resources/hinf_robust.json, 5-4-10), or a .json controller file of your own (absolute, or relative to the resources folder; format in fmu-controller/src/hinf)" causality="parameter" variability="fixed">
      <String start="nominal"/>
    </ScalarVariable>
    <ScalarVariable name="enable_hinf" valueReference="68" description="H-infinity term (the controller hinf_design names)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="enable_ff" valueReference="69" description="feed-forward term (5-76)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable_pi" valueReference="70" description="coarse PI term (5-1)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable_fine" valueReference="71" description="fine-stage PI (7-2); off: zero leg forces" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enable_fine_ff" valueReference="72" description="fine-stage feed-forward of the plate's weight and acceleration (with enable_fine)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="kp_A" valueReference="73" description="coarse K_P (6-1) [N m per m of error]" causality="parameter" variability="fixed">
      <Real unit="N" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_A" valueReference="74" description="coarse K_I (6-1) [N m per m s of error]" causality="parameter" variability="fixed">
      <Real unit="1" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="integral_max_A" valueReference="75" description="anti-windup bound of |K_I int e| per axis" causality="parameter" variability="fixed">
      <Real unit="N.m" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pre_min" valueReference="76" description="least drum torque of the pre-tension (4-3)-(4-9), the floor every cable's torque stays above" causality="parameter" variability="fixed">
      <Real unit="N.m" start="1250.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_min" valueReference="77" description="lower limit of every torque command (no pushing cables)" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max" valueReference="78" description="upper limit of every torque command" causality="parameter" variability="fixed">
      <Real unit="N.m" start="12000.0"/>
    </ScalarVariable>
    <ScalarVariable name="ff_lookahead" valueReference="79" description="feed-forward stiffness term at the drum angles predicted this far ahead (0: literal 5-76)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="ff_stiffness_gain" valueReference="80" description="gain of the feed-forward's stiffness term (5-76), 0..1 (0: reference drum angles)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="kp_B_x" valueReference="81" description="fine K_P for x (8-1)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="3500.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp_B_y" valueReference="82" description="fine K_P for y (8-1)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="3500.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp_B_z" valueReference="83" description="fine K_P for z (8-1)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp_B_alpha" valueReference="84" description="fine K_P for alpha (8-1)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp_B_beta" valueReference="85" description="fine K_P for beta (8-1)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="kp_B_zeta" valueReference="86" description="fine K_P for zeta (8-1)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_B_x" valueReference="87" description="fine K_I for x (8-1) [N per m s]" causality="parameter" variability="fixed">
      <Real unit="1" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_B_y" valueReference="88" description="fine K_I for y (8-1) [N per m s]" causality="parameter" variability="fixed">
      <Real unit="1" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_B_z" valueReference="89" description="fine K_I for z (8-1) [N per m s]" causality="parameter" variability="fixed">
      <Real unit="1" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_B_alpha" valueReference="90" description="fine K_I for alpha (8-1) [N m per rad s]" causality="parameter" variability="fixed">
      <Real unit="1" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_B_beta" valueReference="91" description="fine K_I for beta (8-1) [N m per rad s]" causality="parameter" variability="fixed">
      <Real unit="1" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_B_zeta" valueReference="92" description="fine K_I for zeta (8-1) [N m per rad s]" causality="parameter" variability="fixed">
      <Real unit="1" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_B_x" valueReference="93" description="fine K_D for x (0: the thesis's PI 7-2)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_B_y" valueReference="94" description="fine K_D for y (0: the thesis's PI 7-2)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_B_z" valueReference="95" description="fine K_D for z (0: the thesis's PI 7-2)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_B_alpha" valueReference="96" description="fine K_D for alpha (0: the thesis's PI 7-2)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_B_beta" valueReference="97" description="fine K_D for beta (0: the thesis's PI 7-2)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_B_zeta" valueReference="98" description="fine K_D for zeta (0: the thesis's PI 7-2)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_ff_B" valueReference="99" description="mass of the fine feed-forward: the plate and the legs' moving parts" causality="parameter" variability="fixed">
      <Real unit="kg" start="5.8"/>
    </ScalarVariable>
    <ScalarVariable name="integral_max_B" valueReference="100" description="anti-windup bound of |K_I int e| per plate coordinate [N or N m]" causality="parameter" variability="fixed">
      <Real unit="1" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_B_ref" valueReference="101" description="nozzle height the fine stage holds (plate B centre)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.56"/>
    </ScalarVariable>
    <ScalarVariable name="f_p_ff_B" valueReference="102" description="leg damping whose pull by the base's motion the fine feed-forward cancels (0: none; 50, the plant's f_p: all of it)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="fine_ff_dynamics" valueReference="103" description="fine feed-forward (with enable_fine_ff) from the fine plant's inverse dynamics (3-65) along the reference (false: m_ff_B (a_ref, g) of the plate's weight and acceleration)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="identify_anchors" valueReference="104" description="identify the anchor positions online from the drums (their torques and angles) and the measured pose, and run pre-tension, feed-forward and PI on the identified geometry (false: the nominal anchors, as the thesis's controller)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_prior_sd" valueReference="105" description="standard deviation per axis of the anchors' misalignment the identification starts from (the set-up's tolerance)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ff_yaw_filter" valueReference="106" description="feed-forward stiffness term spans the cables at the unit's measured yaw low-pass filtered with this time constant (0: at a level unit, as 5-76)" causality="parameter" variability="fixed">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="estimator_bandwidth_A" valueReference="107" description="bandwidth of the filters that estimate the unit's pose and rates from its tracker" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="estimator_bandwidth_B" valueReference="108" description="bandwidth of the filters that estimate the plate's pose and rates from its tracker" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="estimator_bandwidth_drum" valueReference="109" description="bandwidth of the filters that estimate the drum angles and rates from the encoders" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="120.0"/>
    </ScalarVariable>
    <ScalarVariable name="track_duration" valueReference="110" description="duration of the reference track at the set speed" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="111"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
