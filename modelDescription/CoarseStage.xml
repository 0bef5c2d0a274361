<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CoarseStage" guid="{8c018c30-93d9-e55d-923e-ec5c623f35ac}" description="Coarse stage of the dual-stage 3D concrete printer: printing unit on a crane and four sagging cables wound on torque-driven drums, with wind, misalignment and support deflection (thesis 3-3, 4-4)" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CoarseStage" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <ScalarVariable name="tau_1" valueReference="0" description="drum torque (3-6); positive winds cable in" causality="input" variability="continuous">
      <Real unit="N.m" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_2" valueReference="1" description="drum torque (3-6); positive winds cable in" causality="input" variability="continuous">
      <Real unit="N.m" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_3" valueReference="2" description="drum torque (3-6); positive winds cable in" causality="input" variability="continuous">
      <Real unit="N.m" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_4" valueReference="3" description="drum torque (3-6); positive winds cable in" causality="input" variability="continuous">
      <Real unit="N.m" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed" valueReference="4" description="wind speed, used when wind_mode = external" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_direction" valueReference="5" description="wind direction from +Y (4-10), (4-11), used when wind_mode = external" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_A" valueReference="6" description="printing unit centre of mass x (global frame)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_A" valueReference="7" description="printing unit centre of mass y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_A" valueReference="8" description="printing unit centre of mass z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi_A" valueReference="9" description="printing unit angle phi, Q_A = Qz(psi) Qx(phi) Qy(theta) (3-5)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_A" valueReference="10" description="printing unit angle theta" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="psi_A" valueReference="11" description="printing unit angle psi" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="vx_A" valueReference="12" description="printing unit centre of mass velocity x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy_A" valueReference="13" description="printing unit centre of mass velocity y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vz_A" valueReference="14" description="printing unit centre of mass velocity z" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dphi_A" valueReference="15" description="rate of phi_A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dtheta_A" valueReference="16" description="rate of theta_A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dpsi_A" valueReference="17" description="rate of psi_A" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_1" valueReference="18" description="drum angle; cable length l = l_0 - r_m phi_m" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_2" valueReference="19" description="drum angle; cable length l = l_0 - r_m phi_m" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_3" valueReference="20" description="drum angle; cable length l = l_0 - r_m phi_m" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_4" valueReference="21" description="drum angle; cable length l = l_0 - r_m phi_m" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m_1" valueReference="22" description="drum angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m_2" valueReference="23" description="drum angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m_3" valueReference="24" description="drum angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_m_4" valueReference="25" description="drum angular velocity" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="tension_1" valueReference="26" description="cable tension at the drum, t_m of (3-6) (0 when slack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_2" valueReference="27" description="cable tension at the drum, t_m of (3-6) (0 when slack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_3" valueReference="28" description="cable tension at the drum, t_m of (3-6) (0 when slack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_4" valueReference="29" description="cable tension at the drum, t_m of (3-6) (0 when slack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="H_1" valueReference="30" description="horizontal cable tension of the catenary (3-13) (0 when slack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="H_2" valueReference="31" description="horizontal cable tension of the catenary (3-13) (0 when slack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="H_3" valueReference="32" description="horizontal cable tension of the catenary (3-13) (0 when slack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="H_4" valueReference="33" description="horizontal cable tension of the catenary (3-13) (0 when slack)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sag_1" valueReference="34" description="mid-span sag of the cable below its chord (3-9)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sag_2" valueReference="35" description="mid-span sag of the cable below its chord (3-9)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sag_3" valueReference="36" description="mid-span sag of the cable below its chord (3-9)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sag_4" valueReference="37" description="mid-span sag of the cable below its chord (3-9)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deflection_1" valueReference="38" description="support deflection of the anchor along its cable, towards the unit (0 when off)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deflection_2" valueReference="39" description="support deflection of the anchor along its cable, towards the unit (0 when off)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deflection_3" valueReference="40" description="support deflection of the anchor along its cable, towards the unit (0 when off)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="deflection_4" valueReference="41" description="support deflection of the anchor along its cable, towards the unit (0 when off)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="F_wind_x" valueReference="42" description="wind force x at the centre of mass (4-10)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_wind_y" valueReference="43" description="wind force y at the centre of mass (4-11)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed_actual" valueReference="44" description="wind speed acting on the unit (model, input or 0)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="crane_tension" valueReference="45" description="crane cable tension" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="slack" valueReference="46" description="a cable was slack during the last step (it then carries no force)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="time_A" valueReference="47" description="the time these outputs hold at: a time stamp for the instruments, whatever order a master steps the FMUs in" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="motor_torque_1" valueReference="48" description="torque the drum motor delivers: its command after the drive's lag and limits" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor_torque_2" valueReference="49" description="torque the drum motor delivers: its command after the drive's lag and limits" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor_torque_3" valueReference="50" description="torque the drum motor delivers: its command after the drive's lag and limits" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor_torque_4" valueReference="51" description="torque the drum motor delivers: its command after the drive's lag and limits" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor_limited" valueReference="52" description="a drum motor's torque, slew-rate or speed limit cut in during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="tau_eq_1" valueReference="53" description="drum torque of the start equilibrium (holds the unit at rest)" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_eq_2" valueReference="54" description="drum torque of the start equilibrium (holds the unit at rest)" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_eq_3" valueReference="55" description="drum torque of the start equilibrium (holds the unit at rest)" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_eq_4" valueReference="56" description="drum torque of the start equilibrium (holds the unit at rest)" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tension_eq_1" valueReference="57" description="cable tension of the start equilibrium" causality="calculatedParameter" variability="fixed">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_eq_2" valueReference="58" description="cable tension of the start equilibrium" causality="calculatedParameter" variability="fixed">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_eq_3" valueReference="59" description="cable tension of the start equilibrium" causality="calculatedParameter" variability="fixed">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_eq_4" valueReference="60" description="cable tension of the start equilibrium" causality="calculatedParameter" variability="fixed">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="m_A" valueReference="61" description="mass of the printing unit (Table 4-3)" causality="parameter" variability="fixed">
      <Real unit="kg" start="250.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_A" valueReference="62" description="radius of the cylindrical unit" causality="parameter" variability="fixed">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="h_A" valueReference="63" description="height of the unit; inertias m(3r^2+h^2)/12, m r^2/2" causality="parameter" variability="fixed">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="rho_c" valueReference="64" description="cable density (Table 4-1)" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_c" valueReference="65" description="cable radius" causality="parameter" variability="fixed">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="E_c" valueReference="66" description="cable Young's modulus (already halved, Table 4-1)" causality="parameter" variability="fixed">
      <Real unit="Pa" start="60000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_m" valueReference="67" description="drum radius (0.1 m: SPEC erratum of Table 4-2)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="I_m" valueReference="68" description="drum inertia" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_m" valueReference="69" description="drum friction" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="c_split" valueReference="70" description="split-point offset c from the centre of mass towards the cable's anchor" causality="parameter" variability="fixed">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="d_split" valueReference="71" description="height offset d of the split parts' attachments (rigid split parts: no effect on the dynamics)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_x_1" valueReference="72" description="nominal anchor (drum) x position, numbered clockwise from bottom-left" causality="parameter" variability="fixed">
      <Real unit="m" start="-6.823"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_x_2" valueReference="73" description="nominal anchor (drum) x position, numbered clockwise from bottom-left" causality="parameter" variability="fixed">
      <Real unit="m" start="-6.823"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_x_3" valueReference="74" description="nominal anchor (drum) x position, numbered clockwise from bottom-left" causality="parameter" variability="fixed">
      <Real unit="m" start="6.823"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_x_4" valueReference="75" description="nominal anchor (drum) x position, numbered clockwise from bottom-left" causality="parameter" variability="fixed">
      <Real unit="m" start="6.823"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_y_1" valueReference="76" description="nominal anchor y position" causality="parameter" variability="fixed">
      <Real unit="m" start="-4.549"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_y_2" valueReference="77" description="nominal anchor y position" causality="parameter" variability="fixed">
      <Real unit="m" start="4.549"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_y_3" valueReference="78" description="nominal anchor y position" causality="parameter" variability="fixed">
      <Real unit="m" start="4.549"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_y_4" valueReference="79" description="nominal anchor y position" causality="parameter" variability="fixed">
      <Real unit="m" start="-4.549"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dx_1" valueReference="80" description="anchor misalignment in x, known to the plant only" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dx_2" valueReference="81" description="anchor misalignment in x, known to the plant only" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dx_3" valueReference="82" description="anchor misalignment in x, known to the plant only" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dx_4" valueReference="83" description="anchor misalignment in x, known to the plant only" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dy_1" valueReference="84" description="anchor misalignment in y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dy_2" valueReference="85" description="anchor misalignment in y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dy_3" valueReference="86" description="anchor misalignment in y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="anchor_dy_4" valueReference="87" description="anchor misalignment in y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="l_0" valueReference="88" description="reference cable length of l = l_0 - r_m phi_m" causality="parameter" variability="fixed">
      <Real unit="m" start="7.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_pre" valueReference="89" description="pre-tension: least drum torque of the start equilibrium (4-4-3)" causality="parameter" variability="fixed">
      <Real unit="N.m" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="crane_stiffness" valueReference="90" description="crane cable stiffness (a 5 m Dyneema cable)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="3769911.1843077517"/>
    </ScalarVariable>
    <ScalarVariable name="crane_length" valueReference="91" description="crane cable length from its tip to the top of the unit" causality="parameter" variability="fixed">
      <Real unit="m" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="structural_damping" valueReference="92" description="fraction of critical damping on the crane's axial mode and the unit's rotations (0: the thesis)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="93" description="gravity" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="rho_air" valueReference="94" description="air density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="1.225"/>
    </ScalarVariable>
    <ScalarVariable name="C_w" valueReference="95" description="drag coefficient of the unit (4-12)" causality="parameter" variability="fixed">
      <Real unit="1" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="wind_mean" valueReference="96" description="mean wind speed of the turbulence model" causality="parameter" variability="fixed">
      <Real unit="m/s" start="9.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_std" valueReference="97" description="standard deviation of the turbulence model's wind speed" causality="parameter" variability="fixed">
      <Real unit="m/s" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_length_scale" valueReference="98" description="turbulence length scale (time constant = length / mean speed)" causality="parameter" variability="fixed">
      <Real unit="m" start="18.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_direction_mean" valueReference="99" description="direction of the model's wind, from +Y (4-10), (4-11)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="m_b" valueReference="100" description="support-structure mass per anchor (6-5-3)" causality="parameter" variability="fixed">
      <Real unit="kg" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="d_b" valueReference="101" description="support-structure damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="15000.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_b" valueReference="102" description="support-structure stiffness (6-2)" causality="parameter" variability="fixed">
      <Real unit="N/m" start="580000.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_A_start" valueReference="103" description="start position x of the centre of mass (a pre-tension equilibrium)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_A_start" valueReference="104" description="start position y" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_A_start" valueReference="105" description="height of the centre of mass and of the anchors" causality="parameter" variability="fixed">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="phi_A_start" valueReference="106" description="start angle phi added to the equilibrium" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_A_start" valueReference="107" description="start angle theta added to the equilibrium" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_A_start" valueReference="108" description="start angle psi added to the equilibrium" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="109" description="longest internal RK4 step" causality="parameter" variability="fixed">
      <Real unit="s" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="slack_tension" valueReference="110" description="horizontal tension below which a cable counts as slack and carries nothing" causality="parameter" variability="fixed">
      <Real unit="N" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_mode" valueReference="111" description="wind source: off, model (seeded turbulence) or external (inputs wind_speed, wind_direction)" causality="parameter" variability="fixed">
      <String start="off"/>
    </ScalarVariable>
    <ScalarVariable name="wind_seed" valueReference="112" description="seed of the turbulence model: same seed, same wind on every platform" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="deflection_enabled" valueReference="113" description="support-structure deflection: each anchor a guided mass-spring-damper (6-5-3)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="motor_tau_max" valueReference="114" description="drum motor torque limit (the drive's short-time maximum; fmu-coarse/README.md names the class)" causality="parameter" variability="fixed">
      <Real unit="N.m" start="12000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_tau_rate_max" valueReference="115" description="drum motor torque slew-rate limit" causality="parameter" variability="fixed">
      <Real unit="N.m/s" start="2400000.0"/>
    </ScalarVariable>
    <ScalarVariable name="motor_time_constant" valueReference="116" description="drum motor current-loop lag: delivered torque follows the command as a first-order lag" causality="parameter" variability="fixed">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="motor_omega_max" valueReference="117" description="drum motor speed limit" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="15.707963267948966"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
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
      <Unknown index="43" dependencies="5 6"/>
      <Unknown index="44" dependencies="5 6"/>
      <Unknown index="45" dependencies="5"/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
