<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="DriveMotor" instantiationToken="{79262787-13cf-fbf2-bbdf-74a7f275c79e}" description="Electric drive motor: PI speed controller with anti-windup, torque-speed limit min(T_rated, P_rated/|omega|), first-order torque response" author="the beveloid-gear-fmu developers" version="0.1.0" copyright="Copyright 2026 the beveloid-gear-fmu developers" license="MIT OR Apache-2.0" generationTool="beveloid-gear-fmu (Rust)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="drive_motor" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="drive_motor" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="1e-3"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="W_kW" unit="W" displayUnit="kW"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="rad/s_rpm" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="N.m_nominal1e3" unit="N.m" nominal="1e3"/>
    <Float64Type name="rad_nominal1" unit="rad" nominal="1"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="N.m/s" unit="N.m/s"/>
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
    <Float64 name="time" valueReference="17" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="motor.rated_torque" valueReference="0" description="Rated (maximum) torque T_rated" causality="parameter" variability="fixed" declaredType="N.m" initial="exact" min="5e-324" max="1e6" start="1200"/>
    <Float64 name="motor.rated_power" valueReference="1" description="Rated power P_rated: above the base speed P_rated/T_rated the torque limit is P_rated/|omega|" causality="parameter" variability="fixed" declaredType="W_kW" initial="exact" min="5e-324" max="1e9" start="2.5e5"/>
    <Float64 name="motor.kp" valueReference="2" description="Proportional gain K_p of the PI speed controller" causality="parameter" variability="fixed" declaredType="N.m.s/rad" initial="exact" min="0" max="1e6" start="20"/>
    <Float64 name="motor.ki" valueReference="3" description="Integral gain K_i of the PI speed controller" causality="parameter" variability="fixed" declaredType="N.m/rad" initial="exact" min="0" max="1e8" start="400"/>
    <Float64 name="motor.time_constant" valueReference="4" description="Time constant tau of the first-order torque response" causality="parameter" variability="fixed" declaredType="s" initial="exact" min="5e-324" max="10" start="2e-3"/>
    <Float64 name="motor.initial_torque" valueReference="5" description="Torque T at the start time; the controller&apos;s integral starts at T/K_i (no bump at zero speed error)" causality="parameter" variability="fixed" declaredType="N.m" initial="exact" min="-1e6" max="1e6" start="0"/>
    <Float64 name="speed.setpoint" valueReference="6" description="Speed set-point omega_ref" causality="input" variability="continuous" declaredType="rad/s_rpm" min="-1e4" max="1e4" start="261.79938779914943"/>
    <Float64 name="shaft.speed" valueReference="7" description="Measured shaft speed omega (connect the gear&apos;s pinion.speed)" causality="input" variability="continuous" declaredType="rad/s_rpm" min="-1e4" max="1e4" start="261.79938779914943"/>
    <Float64 name="motor.torque" valueReference="8" description="Delivered torque T (connect to the gear&apos;s drive.torque)" causality="output" variability="continuous" declaredType="N.m_nominal1e3"/>
    <Float64 name="motor.torque_limit" valueReference="9" description="Torque limit min(T_rated, P_rated/|omega|) at the measured speed" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="motor.speed_error" valueReference="10" description="Speed error omega_ref - omega" causality="output" variability="continuous" declaredType="rad/s_rpm"/>
    <Float64 name="motor.power" valueReference="11" description="Mechanical power T omega" causality="output" variability="continuous" declaredType="W_kW"/>
    <Float64 name="motor.integral" valueReference="12" description="Integral of the speed error, int e dt (the PI controller&apos;s state; continuous state 0)" causality="local" variability="continuous" declaredType="rad_nominal1" initial="calculated"/>
    <Float64 name="der(motor.integral)" valueReference="13" description="d/dt of the integral: the speed error e, or 0 while the command is saturated and e drives it further (conditional integration)" causality="local" variability="continuous" declaredType="rad/s" initial="calculated" derivative="12"/>
    <Float64 name="der(motor.torque)" valueReference="14" description="dT/dt = (clamp(K_p e + K_i int e, +-T_limit) - T)/tau (continuous state 1: motor.torque)" causality="local" variability="continuous" declaredType="N.m/s" initial="calculated" derivative="8"/>
    <Float64 name="motor.upper_limit_margin" valueReference="15" description="Event indicator T_limit - u: the command u = K_p e + K_i int e reaches the upper torque limit where it changes sign" causality="local" variability="continuous" declaredType="N.m" initial="calculated"/>
    <Float64 name="motor.lower_limit_margin" valueReference="16" description="Event indicator T_limit + u: the command reaches the lower torque limit where it changes sign" causality="local" variability="continuous" declaredType="N.m" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8" dependencies="8" dependenciesKind="constant"/>
    <Output valueReference="9" dependencies="7" dependenciesKind="dependent"/>
    <Output valueReference="10" dependencies="6 7" dependenciesKind="constant constant"/>
    <Output valueReference="11" dependencies="7 8" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="13" dependencies="6 7" dependenciesKind="discrete discrete"/>
    <ContinuousStateDerivative valueReference="14" dependencies="6 7 8 12" dependenciesKind="dependent dependent fixed dependent"/>
    <InitialUnknown valueReference="8" dependencies="0 1 2 3 4 5"/>
    <InitialUnknown valueReference="9" dependencies="0 1 2 3 4 5 7"/>
    <InitialUnknown valueReference="10" dependencies="0 1 2 3 4 5 6 7"/>
    <InitialUnknown valueReference="11" dependencies="0 1 2 3 4 5 7"/>
    <InitialUnknown valueReference="12" dependencies="0 1 2 3 4 5 6 7"/>
    <InitialUnknown valueReference="13" dependencies="0 1 2 3 4 5 6 7"/>
    <InitialUnknown valueReference="14" dependencies="0 1 2 3 4 5 6 7"/>
    <EventIndicator valueReference="15"/>
    <EventIndicator valueReference="16"/>
  </ModelStructure>
</fmiModelDescription>
