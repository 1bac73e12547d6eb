<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FlexibleShaft" guid="{06f93660-b9c6-59ba-f9df-20bd9e0a1b27}" description="Torsionally flexible shaft: spring-damper from the driving flange (speed in, torque out) to a lumped inertia at the driven end (torque in, speed out), or (shaft.driven_end = 2) to a driven inertia-type component (speed in, torque out)" author="the beveloid-gear-fmu developers" version="0.1.0" copyright="Copyright 2026 the beveloid-gear-fmu developers" license="MIT OR Apache-2.0" generationTool="beveloid-gear-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="flexible_shaft" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="flexible_shaft" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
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
    <ScalarVariable name="shaft.stiffness" valueReference="0" description="Torsional stiffness k between flange a and the driven-end inertia" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e4" min="5e-324" max="1e10" unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.damping" valueReference="1" description="Torsional damping c in parallel with k" causality="parameter" variability="fixed" initial="exact">
      <Real start="20" min="0" max="1e7" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.inertia" valueReference="2" description="Inertia J lumped at the driven end b (propeller, entrained water, shaft)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="5e-324" max="1e5" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.initial_speed" valueReference="3" description="Driven-end speed omega_b at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="167.55160819145564" min="-1e4" max="1e4" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.initial_torque" valueReference="4" description="Spring torque k phi at the start time (initial twist = this / k)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1e7" max="1e7" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="flange_a.speed" valueReference="5" description="Speed omega_a of the driving flange (connect the gear&apos;s gear.speed)" causality="input" variability="continuous">
      <Real start="167.55160819145564" min="-1e4" max="1e4" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="flange_b.torque" valueReference="6" description="Load torque T_b on the driven end, opposing its rotation (connect the propeller&apos;s shaft.torque)" causality="input" variability="continuous">
      <Real start="0" min="-1e7" max="1e7" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="flange_a.torque" valueReference="7" description="Torque k phi + c (omega_a - omega_b) at flange a, opposing the driving side&apos;s rotation (connect to the gear&apos;s load.torque)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="flange_b.speed" valueReference="8" description="Driven-end speed omega_b (connect to the propeller&apos;s shaft.speed); with shaft.driven_end = 2 the input flange_b.speed_input" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" nominal="100"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.twist" valueReference="9" description="Twist phi = theta_a - theta_b" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg" nominal="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.spring_torque" valueReference="10" description="Spring torque k phi" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="der(shaft.twist)" valueReference="11" description="d phi/dt = omega_a - omega_b (continuous state 0: shaft.twist)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(flange_b.speed)" valueReference="12" description="d omega_b/dt = (k phi + c (omega_a - omega_b) - T_b)/J (continuous state 1: flange_b.speed; 0 with shaft.driven_end = 2, where the state is the input flange_b.speed_input)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="9"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.driven_end" valueReference="13" description="Driven end: 1 the lumped inertia J (flange_b.torque in, flange_b.speed out: before a load such as the propeller), 2 none: a massless coupling to an inertia-type component such as a second gear pair (flange_b.speed_input in, flange_b.drive_torque out to its drive.torque; shaft.inertia, shaft.initial_speed and flange_b.torque unused)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="flange_b.speed_input" valueReference="14" description="Speed omega_b of the driven component with shaft.driven_end = 2 (connect the driven gear pair&apos;s pinion.speed); unused with shaft.driven_end = 1" causality="input" variability="continuous">
      <Real start="167.55160819145564" min="-1e4" max="1e4" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="flange_b.drive_torque" valueReference="15" description="Torque k phi + c (omega_a - omega_b) the shaft applies to its driven end, in the direction of rotation (shaft.driven_end = 2: connect to the driven gear pair&apos;s drive.torque)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="6 9 10 15" dependenciesKind="fixed fixed fixed fixed"/>
      <Unknown index="9" dependencies="9 15" dependenciesKind="fixed fixed"/>
      <Unknown index="10" dependencies="10" dependenciesKind="constant"/>
      <Unknown index="11" dependencies="10" dependenciesKind="fixed"/>
      <Unknown index="16" dependencies="6 9 10 15" dependenciesKind="fixed fixed fixed fixed"/>
    </Outputs>
    <Derivatives>
      <Unknown index="12" dependencies="6 9 15" dependenciesKind="constant fixed fixed"/>
      <Unknown index="13" dependencies="6 7 9 10" dependenciesKind="fixed fixed fixed fixed"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 3 4 5 6 14 15"/>
      <Unknown index="9" dependencies="1 2 3 4 5 14 15"/>
      <Unknown index="10" dependencies="1 2 3 4 5 14"/>
      <Unknown index="11" dependencies="1 2 3 4 5 14"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 14 15"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 14 15"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 14 15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
