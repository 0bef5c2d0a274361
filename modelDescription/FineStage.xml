<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FineStage" guid="{ea8b37e9-8a99-59ee-21d6-99f8375220c5}" description="Fine stage of the dual-stage 3D concrete printer: a six-legged Stewart-Gough platform under the printing unit, force-controlled legs, plate B carries the nozzle" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FineStage" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <ScalarVariable name="f_1" valueReference="6" description="force of leg 1, positive extends it; starts at the force that holds the plate at its nominal pose under the default base" causality="input" variability="continuous">
      <Real unit="N" start="-20.399866657470447"/>
    </ScalarVariable>
    <ScalarVariable name="f_2" valueReference="7" description="force of leg 2, positive extends it; starts at the force that holds the plate at its nominal pose under the default base" causality="input" variability="continuous">
      <Real unit="N" start="-20.399866657470447"/>
    </ScalarVariable>
    <ScalarVariable name="f_3" valueReference="8" description="force of leg 3, positive extends it; starts at the force that holds the plate at its nominal pose under the default base" causality="input" variability="continuous">
      <Real unit="N" start="-20.39986665747045"/>
    </ScalarVariable>
    <ScalarVariable name="f_4" valueReference="9" description="force of leg 4, positive extends it; starts at the force that holds the plate at its nominal pose under the default base" causality="input" variability="continuous">
      <Real unit="N" start="-20.399866657470454"/>
    </ScalarVariable>
    <ScalarVariable name="f_5" valueReference="10" description="force of leg 5, positive extends it; starts at the force that holds the plate at its nominal pose under the default base" causality="input" variability="continuous">
      <Real unit="N" start="-20.399866657470447"/>
    </ScalarVariable>
    <ScalarVariable name="f_6" valueReference="11" description="force of leg 6, positive extends it; starts at the force that holds the plate at its nominal pose under the default base" causality="input" variability="continuous">
      <Real unit="N" start="-20.39986665747045"/>
    </ScalarVariable>
    <ScalarVariable name="x_B" valueReference="12" description="plate B centre x (global frame): the nozzle" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_B" valueReference="13" description="plate B centre y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_B" valueReference="14" description="plate B centre z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_B" valueReference="15" description="plate B angle about X_B, Q_B = Qz(zeta) Qy(beta) Qx(alpha) (3-41)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="beta_B" valueReference="16" description="plate B angle about Y_B" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_B" valueReference="17" description="plate B angle about Z_B" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="vx_B" valueReference="18" description="plate B velocity x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy_B" valueReference="19" description="plate B velocity y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vz_B" valueReference="20" description="plate B velocity z" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dalpha_B" valueReference="21" description="rate of alpha_B" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dbeta_B" valueReference="22" description="rate of beta_B" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dzeta_B" valueReference="23" description="rate of zeta_B" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg_length_1" valueReference="24" description="length of leg 1, |A_i - B_i| (3-48)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg_length_2" valueReference="25" description="length of leg 2, |A_i - B_i| (3-48)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg_length_3" valueReference="26" description="length of leg 3, |A_i - B_i| (3-48)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg_length_4" valueReference="27" description="length of leg 4, |A_i - B_i| (3-48)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg_length_5" valueReference="28" description="length of leg 5, |A_i - B_i| (3-48)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg_length_6" valueReference="29" description="length of leg 6, |A_i - B_i| (3-48)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="leg_velocity_1" valueReference="30" description="extension rate of leg 1, u . (dA/dt - dB/dt)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg_velocity_2" valueReference="31" description="extension rate of leg 2, u . (dA/dt - dB/dt)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg_velocity_3" valueReference="32" description="extension rate of leg 3, u . (dA/dt - dB/dt)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg_velocity_4" valueReference="33" description="extension rate of leg 4, u . (dA/dt - dB/dt)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg_velocity_5" valueReference="34" description="extension rate of leg 5, u . (dA/dt - dB/dt)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="leg_velocity_6" valueReference="35" description="extension rate of leg 6, u . (dA/dt - dB/dt)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="stroke_exceeded" valueReference="36" description="a leg is outside [leg_length_min, leg_length_max] or the plate outside +-0.1 m / +-10 deg of its nominal pose" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="time_B" valueReference="37" description="the time these outputs hold at: a time stamp for the instruments, whatever order a master steps the FMUs in" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="leg_force_1" valueReference="38" description="force leg 1's motor delivers: its command after the drive's lag and limit" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg_force_2" valueReference="39" description="force leg 2's motor delivers: its command after the drive's lag and limit" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg_force_3" valueReference="40" description="force leg 3's motor delivers: its command after the drive's lag and limit" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg_force_4" valueReference="41" description="force leg 4's motor delivers: its command after the drive's lag and limit" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg_force_5" valueReference="42" description="force leg 5's motor delivers: its command after the drive's lag and limit" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg_force_6" valueReference="43" description="force leg 6's motor delivers: its command after the drive's lag and limit" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="leg_limited" valueReference="44" description="a leg motor's force limit cut in during the last step" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="r_A" valueReference="45" description="base-plate radius (the printing unit's)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_A" valueReference="46" description="angle between the two base points of a leg pair" causality="parameter" variability="fixed">
      <Real unit="rad" start="1.0471975511965979"/>
    </ScalarVariable>
    <ScalarVariable name="h_A" valueReference="47" description="printing-unit height; the base plate is h_A/2 under its centre of mass" causality="parameter" variability="fixed">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="r_B" valueReference="48" description="moving-plate radius, smaller than r_A" causality="parameter" variability="fixed">
      <Real unit="m" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_B" valueReference="49" description="angle between the two plate points of a leg pair" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.3141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="h_B" valueReference="50" description="plate thickness; the legs attach to its upper face" causality="parameter" variability="fixed">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="h_AB" valueReference="51" description="vertical gap between base and plate attachment points at the nominal pose (7-3)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="m_B" valueReference="52" description="plate mass" causality="parameter" variability="fixed">
      <Real unit="kg" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="I_Bx" valueReference="53" description="plate inertia about X_B" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="I_By" valueReference="54" description="plate inertia about Y_B" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="I_Bz" valueReference="55" description="plate inertia about Z_B" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_1" valueReference="56" description="mass of a leg's fixed part, at l_1/2 from the base point" causality="parameter" variability="fixed">
      <Real unit="kg" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="m_2" valueReference="57" description="mass of a leg's moving part, at l_2/2 from the plate point" causality="parameter" variability="fixed">
      <Real unit="kg" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="l_1" valueReference="58" description="length of a leg's fixed part" causality="parameter" variability="fixed">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="l_2" valueReference="59" description="length of a leg's moving part" causality="parameter" variability="fixed">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="f_p" valueReference="60" description="leg damping on the leg's extension rate" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="61" description="gravity" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="leg_length_min" valueReference="62" description="shortest allowed leg" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="leg_length_max" valueReference="63" description="longest allowed leg" causality="parameter" variability="fixed">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="max_substep" valueReference="64" description="longest internal RK4 step" causality="parameter" variability="fixed">
      <Real unit="s" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="leg_f_max" valueReference="65" description="leg force limit (the leg motor's peak force; fmu-fine/README.md names the class)" causality="parameter" variability="fixed">
      <Real unit="N" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="leg_time_constant" valueReference="66" description="leg motor current-loop lag: delivered force follows the command as a first-order lag" causality="parameter" variability="fixed">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
