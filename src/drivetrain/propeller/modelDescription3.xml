<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="MarinePropeller" instantiationToken="{786b0d1a-ae1d-70b1-a6bd-df708303798e}" description="Marine propeller load in open water: Q = K_Q(J) rho n^2 D^5, J = V_s(1 - w)/(n D), quadratic K_Q(J)" author="the beveloid-gear-fmu developers" version="0.1.0" copyright="Copyright 2026 the beveloid-gear-fmu developers" license="MIT OR Apache-2.0" generationTool="beveloid-gear-fmu (Rust)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="marine_propeller" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="marine_propeller" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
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
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="kg/m3" unit="kg/m3"/>
    <Float64Type name="rad/s_rpm" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="W_kW" unit="W" displayUnit="kW"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization, reset, FMU state save/restore"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard (failed steps)"/>
    <Category name="logStatusError" description="Messages with status fmi3Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal (always reported)"/>
    <Category name="logAll" description="Everything, including a trace of every FMI call (the trace only when fmi3SetDebugLogging asks for it, with no categories or naming logAll: loggingOn alone leaves it off)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-7" stepSize="1e-4"/>
  <ModelVariables>
    <Float64 name="time" valueReference="11" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="propeller.diameter" valueReference="0" description="Propeller diameter D" causality="parameter" variability="fixed" declaredType="m" initial="exact" min="5e-324" max="49.99999999999999" start="0.57"/>
    <Float64 name="propeller.water_density" valueReference="1" description="Water density rho" causality="parameter" variability="fixed" declaredType="kg/m3" initial="exact" min="5e-324" max="1999.9999999999998" start="1025"/>
    <Float64 name="propeller.kq0" valueReference="2" description="Open-water torque coefficient K_Q(J) = kq0 + kq1 J + kq2 J^2: constant term (K_Q at J = 0)" causality="parameter" variability="fixed" initial="exact" min="5e-324" max="0.9999999999999999" start="0.045"/>
    <Float64 name="propeller.kq1" valueReference="3" description="K_Q(J): linear coefficient" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="-0.015"/>
    <Float64 name="propeller.kq2" valueReference="4" description="K_Q(J): quadratic coefficient" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="-0.02"/>
    <Float64 name="propeller.wake_fraction" valueReference="5" description="Wake fraction w: advance speed V_a = V_s (1 - w)" causality="parameter" variability="fixed" initial="exact" min="0" max="0.9999999999999999" start="0.1"/>
    <Float64 name="shaft.speed" valueReference="6" description="Propeller shaft speed omega (connect the gear&apos;s gear.speed)" causality="input" variability="continuous" declaredType="rad/s_rpm" min="-1e4" max="1e4" start="167.55160819145564"/>
    <Float64 name="ship.speed" valueReference="7" description="Ship speed V_s" causality="input" variability="continuous" declaredType="m/s" min="0" max="99.99999999999999" start="10"/>
    <Float64 name="shaft.torque" valueReference="8" description="Shaft torque Q = K_Q(J) rho n|n| D^5 absorbed by the propeller, with the sign of omega (connect to the gear&apos;s load.torque)" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="propeller.kq" valueReference="9" description="Torque coefficient K_Q(J) in use, J = V_a/(|n| D) (0 at standstill)" causality="output" variability="continuous"/>
    <Float64 name="shaft.power" valueReference="10" description="Power absorbed Q omega" causality="output" variability="continuous" declaredType="W_kW"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8" dependencies="6 7" dependenciesKind="dependent dependent"/>
    <Output valueReference="9" dependencies="6 7" dependenciesKind="dependent dependent"/>
    <Output valueReference="10" dependencies="6 7" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="8" dependencies="0 1 2 3 4 5 6 7"/>
    <InitialUnknown valueReference="9" dependencies="0 1 2 3 4 5 6 7"/>
    <InitialUnknown valueReference="10" dependencies="0 1 2 3 4 5 6 7"/>
  </ModelStructure>
</fmiModelDescription>
