<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Sensors" guid="{bd22a373-0747-ab85-837b-4005a36c1f24}" description="Instruments of the dual-stage 3D concrete printer: laser trackers with 6-DoF probes on the platform and on the unit, drum encoders and load cells, with seeded noise, sample rates, latency, quantization and dropouts" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Sensors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
    <ScalarVariable name="x_A" valueReference="0" description="printing unit centre of mass x (global frame)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_A" valueReference="1" description="printing unit centre of mass y" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_A" valueReference="2" description="printing unit centre of mass z" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="phi_A" valueReference="3" description="printing unit angle phi, Q_A = Qz(psi) Qx(phi) Qy(theta) (3-5)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_A" valueReference="4" description="printing unit angle theta" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_A" valueReference="5" description="printing unit angle psi" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="time_A" valueReference="6" description="the coarse plant's clock: the time its outputs hold at" causality="input" variability="continuous">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_1" valueReference="7" description="drum 1 angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_2" valueReference="8" description="drum 2 angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_3" valueReference="9" description="drum 3 angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_4" valueReference="10" description="drum 4 angle" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tension_1" valueReference="11" description="cable 1 tension at its drum" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tension_2" valueReference="12" description="cable 2 tension at its drum" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tension_3" valueReference="13" description="cable 3 tension at its drum" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tension_4" valueReference="14" description="cable 4 tension at its drum" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_B" valueReference="15" description="plate B centre x (global frame): the nozzle" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_B" valueReference="16" description="plate B centre y" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_B" valueReference="17" description="plate B centre z" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_B" valueReference="18" description="plate B angle about X_B, Q_B = Qz(zeta) Qy(beta) Qx(alpha) (3-41)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="beta_B" valueReference="19" description="plate B angle about Y_B" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_B" valueReference="20" description="plate B angle about Z_B" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="time_B" valueReference="21" description="the fine plant's clock: the time its outputs hold at" causality="input" variability="continuous">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_A_meas" valueReference="22" description="x_A as the unit's tracker measures it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_A_meas" valueReference="23" description="y_A as the unit's tracker measures it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_A_meas" valueReference="24" description="z_A as the unit's tracker measures it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi_A_meas" valueReference="25" description="phi_A as the unit's 6-DoF probe measures it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_A_meas" valueReference="26" description="theta_A as the unit's 6-DoF probe measures it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="psi_A_meas" valueReference="27" description="psi_A as the unit's 6-DoF probe measures it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_A_stamp" valueReference="28" description="time the unit tracker's sample shown was taken" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_A_valid" valueReference="29" description="the unit tracker's newest sample arrived (false while a lost one's predecessor is held)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="x_B_meas" valueReference="30" description="x_B (the nozzle) as the platform's tracker measures it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_B_meas" valueReference="31" description="y_B as the platform's tracker measures it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_B_meas" valueReference="32" description="z_B as the platform's tracker measures it" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_B_meas" valueReference="33" description="alpha_B as the platform's 6-DoF probe measures it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="beta_B_meas" valueReference="34" description="beta_B as the platform's 6-DoF probe measures it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_B_meas" valueReference="35" description="zeta_B as the platform's 6-DoF probe measures it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_B_stamp" valueReference="36" description="time the platform tracker's sample shown was taken" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_B_valid" valueReference="37" description="the platform tracker's newest sample arrived" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_1_meas" valueReference="38" description="drum 1 angle as its encoder counts it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_2_meas" valueReference="39" description="drum 2 angle as its encoder counts it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_3_meas" valueReference="40" description="drum 3 angle as its encoder counts it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m_4_meas" valueReference="41" description="drum 4 angle as its encoder counts it" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="encoder_stamp" valueReference="42" description="time the encoders' sample shown was taken" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tension_1_meas" valueReference="43" description="cable 1 tension as its drum's load cell measures it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_2_meas" valueReference="44" description="cable 2 tension as its drum's load cell measures it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_3_meas" valueReference="45" description="cable 3 tension as its drum's load cell measures it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_4_meas" valueReference="46" description="cable 4 tension as its drum's load cell measures it" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="loadcell_stamp" valueReference="47" description="time the load cells' sample shown was taken" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="frame_time" valueReference="48" description="the time these readings are shown at: a controller that samples at t uses the frame of t" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_noise" valueReference="49" description="laser tracker position noise, 1 sigma per axis (both trackers)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="1.0" start="5e-5"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_angle_noise" valueReference="50" description="6-DoF probe angle noise, 1 sigma per angle" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" max="1.0" start="0.00017453292519943296"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_rate" valueReference="51" description="laser tracker sample rate" causality="parameter" variability="fixed">
      <Real unit="Hz" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_latency" valueReference="52" description="laser tracker latency: a sample arrives this long after it is taken" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="10.0" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_dropout" valueReference="53" description="probability that a burst of tracker samples is lost (the last good one is held)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="0.99" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tracker_dropout_length" valueReference="54" description="tracker samples per lost burst" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="encoder_counts" valueReference="55" description="drum encoder counts per revolution (the angle's quantization step is 2 pi / counts)" causality="parameter" variability="fixed">
      <Integer start="8192"/>
    </ScalarVariable>
    <ScalarVariable name="encoder_rate" valueReference="56" description="drum encoder sample rate" causality="parameter" variability="fixed">
      <Real unit="Hz" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="encoder_latency" valueReference="57" description="drum encoder latency" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="10.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="loadcell_noise" valueReference="58" description="load cell noise, 1 sigma" causality="parameter" variability="fixed">
      <Real unit="N" min="0.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="loadcell_bias" valueReference="59" description="load cell bias (zero-point offset), on every cell" causality="parameter" variability="fixed">
      <Real unit="N" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="loadcell_rate" valueReference="60" description="load cell sample rate" causality="parameter" variability="fixed">
      <Real unit="Hz" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="loadcell_latency" valueReference="61" description="load cell latency" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="10.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_seed" valueReference="62" description="seed of the instruments' noise and losses: same seed, same readings on every platform" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ideal" valueReference="63" description="ideal instruments: every output is its input, bit for bit, at the same instant" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="use_plant_clocks" valueReference="64" description="time-stamp the plant signals with the plants' clocks time_A and time_B (exact under any master order); false: with this FMU's own time at each step" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7"/>
      <Unknown index="31" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="32" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="33" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="34" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="35" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="36" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="37" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="38" dependencies="16 17 18 19 20 21 22"/>
      <Unknown index="39" dependencies="7 8 9 10 11"/>
      <Unknown index="40" dependencies="7 8 9 10 11"/>
      <Unknown index="41" dependencies="7 8 9 10 11"/>
      <Unknown index="42" dependencies="7 8 9 10 11"/>
      <Unknown index="43" dependencies="7 8 9 10 11"/>
      <Unknown index="44" dependencies="7 12 13 14 15"/>
      <Unknown index="45" dependencies="7 12 13 14 15"/>
      <Unknown index="46" dependencies="7 12 13 14 15"/>
      <Unknown index="47" dependencies="7 12 13 14 15"/>
      <Unknown index="48" dependencies="7 12 13 14 15"/>
      <Unknown index="49" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
