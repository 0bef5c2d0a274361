<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{ed12e567-d985-e32f-ddc8-513e206f9b14}" description="Damped mass-spring driven by a force (test fixture with an exact solution)" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Oscillator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
    <ScalarVariable name="F" valueReference="0" description="force on the mass" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="1" description="position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="2" description="velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="3" description="acceleration (depends directly on F)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="4" description="mass" causality="parameter" variability="fixed">
      <Real unit="kg" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="5" description="spring stiffness" causality="parameter" variability="fixed">
      <Real unit="N/m" start="39.47841760435743"/>
    </ScalarVariable>
    <ScalarVariable name="c" valueReference="6" description="viscous damping" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="7" description="initial position" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="8" description="initial velocity" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_d" valueReference="9" description="damped eigenfrequency" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies="1"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
