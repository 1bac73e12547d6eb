<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FlexibleShaft" instantiationToken="{06f93660-b9c6-59ba-f9df-20bd9e0a1b27}" description="Torsionally flexible shaft: spring-damper from the driving flange (speed in, torque out) to a lumped inertia at the driven end (torque in, speed out), or (shaft.driven_end = 2) to a driven inertia-type component (speed in, torque out)" author="the beveloid-gear-fmu developers" version="0.1.0" copyright="Copyright 2026 the beveloid-gear-fmu developers" license="MIT OR Apache-2.0" generationTool="beveloid-gear-fmu (Rust)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="flexible_shaft" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="flexible_shaft" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="rad/s_rpm" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="rad/s_rpm_nominal100" unit="rad/s" displayUnit="rpm" nominal="100"/>
    <Float64Type name="rad_deg_nominal0.01" unit="rad" displayUnit="deg" nominal="0.01"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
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
    <Float64 name="time" valueReference="16" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="shaft.stiffness" valueReference="0" description="Torsional stiffness k between flange a and the driven-end inertia" causality="parameter" variability="fixed" declaredType="N.m/rad" initial="exact" min="5e-324" max="1e10" start="2e4"/>
    <Float64 name="shaft.damping" valueReference="1" description="Torsional damping c in parallel with k" causality="parameter" variability="fixed" declaredType="N.m.s/rad" initial="exact" min="0" max="1e7" start="20"/>
    <Float64 name="shaft.inertia" valueReference="2" description="Inertia J lumped at the driven end b (propeller, entrained water, shaft)" causality="parameter" variability="fixed" declaredType="kg.m2" initial="exact" min="5e-324" max="1e5" start="0.5"/>
    <Float64 name="shaft.initial_speed" valueReference="3" description="Driven-end speed omega_b at the start time" causality="parameter" variability="fixed" declaredType="rad/s_rpm" initial="exact" min="-1e4" max="1e4" start="167.55160819145564"/>
    <Float64 name="shaft.initial_torque" valueReference="4" description="Spring torque k phi at the start time (initial twist = this / k)" causality="parameter" variability="fixed" declaredType="N.m" initial="exact" min="-1e7" max="1e7" start="0"/>
    <Float64 name="flange_a.speed" valueReference="5" description="Speed omega_a of the driving flange (connect the gear&apos;s gear.speed)" causality="input" variability="continuous" declaredType="rad/s_rpm" min="-1e4" max="1e4" start="167.55160819145564"/>
    <Float64 name="flange_b.torque" valueReference="6" description="Load torque T_b on the driven end, opposing its rotation (connect the propeller&apos;s shaft.torque)" causality="input" variability="continuous" declaredType="N.m" min="-1e7" max="1e7" start="0"/>
    <Float64 name="flange_a.torque" valueReference="7" description="Torque k phi + c (omega_a - omega_b) at flange a, opposing the driving side&apos;s rotation (connect to the gear&apos;s load.torque)" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="flange_b.speed" valueReference="8" description="Driven-end speed omega_b (connect to the propeller&apos;s shaft.speed); with shaft.driven_end = 2 the input flange_b.speed_input" causality="output" variability="continuous" declaredType="rad/s_rpm_nominal100"/>
    <Float64 name="shaft.twist" valueReference="9" description="Twist phi = theta_a - theta_b" causality="output" variability="continuous" declaredType="rad_deg_nominal0.01"/>
    <Float64 name="shaft.spring_torque" valueReference="10" description="Spring torque k phi" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="der(shaft.twist)" valueReference="11" description="d phi/dt = omega_a - omega_b (continuous state 0: shaft.twist)" causality="local" variability="continuous" declaredType="rad/s" initial="calculated" derivative="9"/>
    <Float64 name="der(flange_b.speed)" valueReference="12" description="d omega_b/dt = (k phi + c (omega_a - omega_b) - T_b)/J (continuous state 1: flange_b.speed; 0 with shaft.driven_end = 2, where the state is the input flange_b.speed_input)" causality="local" variability="continuous" declaredType="rad/s2" initial="calculated" derivative="8"/>
    <Int32 name="shaft.driven_end" valueReference="13" description="Driven end: 1 the lumped inertia J (flange_b.torque in, flange_b.speed out: before a load such as the propeller), 2 none: a massless coupling to an inertia-type component such as a second gear pair (flange_b.speed_input in, flange_b.drive_torque out to its drive.torque; shaft.inertia, shaft.initial_speed and flange_b.torque unused)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="flange_b.speed_input" valueReference="14" description="Speed omega_b of the driven component with shaft.driven_end = 2 (connect the driven gear pair&apos;s pinion.speed); unused with shaft.driven_end = 1" causality="input" variability="continuous" declaredType="rad/s_rpm" min="-1e4" max="1e4" start="167.55160819145564"/>
    <Float64 name="flange_b.drive_torque" valueReference="15" description="Torque k phi + c (omega_a - omega_b) the shaft applies to its driven end, in the direction of rotation (shaft.driven_end = 2: connect to the driven gear pair&apos;s drive.torque)" causality="output" variability="continuous" declaredType="N.m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="5 8 9 14" dependenciesKind="fixed fixed fixed fixed"/>
    <Output valueReference="8" dependencies="8 14" dependenciesKind="fixed fixed"/>
    <Output valueReference="9" dependencies="9" dependenciesKind="constant"/>
    <Output valueReference="10" dependencies="9" dependenciesKind="fixed"/>
    <Output valueReference="15" dependencies="5 8 9 14" dependenciesKind="fixed fixed fixed fixed"/>
    <ContinuousStateDerivative valueReference="11" dependencies="5 8 14" dependenciesKind="constant fixed fixed"/>
    <ContinuousStateDerivative valueReference="12" dependencies="5 6 8 9" dependenciesKind="fixed fixed fixed fixed"/>
    <InitialUnknown valueReference="7" dependencies="0 1 2 3 4 5 13 14"/>
    <InitialUnknown valueReference="8" dependencies="0 1 2 3 4 13 14"/>
    <InitialUnknown valueReference="9" dependencies="0 1 2 3 4 13"/>
    <InitialUnknown valueReference="10" dependencies="0 1 2 3 4 13"/>
    <InitialUnknown valueReference="11" dependencies="0 1 2 3 4 5 6 13 14"/>
    <InitialUnknown valueReference="12" dependencies="0 1 2 3 4 5 6 13 14"/>
    <InitialUnknown valueReference="15" dependencies="0 1 2 3 4 5 13 14"/>
  </ModelStructure>
</fmiModelDescription>
