<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MarinePropeller" guid="{786b0d1a-ae1d-70b1-a6bd-df708303798e}" description="Marine propeller load in open water: Q = K_Q(J) rho n^2 D^5, J = V_s(1 - w)/(n D), quadratic K_Q(J)" author="the beveloid-gear-fmu developers" version="0.1.0" copyright="Copyright 2026 the beveloid-gear-fmu developers" license="MIT OR Apache-2.0" generationTool="beveloid-gear-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="marine_propeller" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="marine_propeller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1e3"/>
      <DisplayUnit name="um" factor="1e6"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="1e-3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization, reset, FMU state save/restore"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (failed steps)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always reported)"/>
    <Category name="logAll" description="Everything, including a trace of every FMI call (the trace only when fmi2SetDebugLogging asks for it, with no categories or naming logAll: loggingOn alone leaves it off)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-7" stepSize="1e-4"/>
  <ModelVariables>
    <ScalarVariable name="propeller.diameter" valueReference="0" description="Propeller diameter D" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.57" min="5e-324" max="49.99999999999999" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.water_density" valueReference="1" description="Water density rho" causality="parameter" variability="fixed" initial="exact">
      <Real start="1025" min="5e-324" max="1999.9999999999998" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.kq0" valueReference="2" description="Open-water torque coefficient K_Q(J) = kq0 + kq1 J + kq2 J^2: constant term (K_Q at J = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.045" min="5e-324" max="0.9999999999999999"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.kq1" valueReference="3" description="K_Q(J): linear coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.015" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.kq2" valueReference="4" description="K_Q(J): quadratic coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.02" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.wake_fraction" valueReference="5" description="Wake fraction w: advance speed V_a = V_s (1 - w)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0" max="0.9999999999999999"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.speed" valueReference="6" description="Propeller shaft speed omega (connect the gear&apos;s gear.speed)" causality="input" variability="continuous">
      <Real start="167.55160819145564" min="-1e4" max="1e4" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="ship.speed" valueReference="7" description="Ship speed V_s" causality="input" variability="continuous">
      <Real start="10" min="0" max="99.99999999999999" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.torque" valueReference="8" description="Shaft torque Q = K_Q(J) rho n|n| D^5 absorbed by the propeller, with the sign of omega (connect to the gear&apos;s load.torque)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="propeller.kq" valueReference="9" description="Torque coefficient K_Q(J) in use, J = V_a/(|n| D) (0 at standstill)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="shaft.power" valueReference="10" description="Power absorbed Q omega" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="7 8" dependenciesKind="dependent dependent"/>
      <Unknown index="10" dependencies="7 8" dependenciesKind="dependent dependent"/>
      <Unknown index="11" dependencies="7 8" dependenciesKind="dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
