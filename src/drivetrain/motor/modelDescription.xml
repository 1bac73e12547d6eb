<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="DriveMotor" guid="{79262787-13cf-fbf2-bbdf-74a7f275c79e}" description="Electric drive motor: PI speed controller with anti-windup, torque-speed limit min(T_rated, P_rated/|omega|), first-order torque response" author="the beveloid-gear-fmu developers" version="0.1.0" copyright="Copyright 2026 the beveloid-gear-fmu developers" license="MIT OR Apache-2.0" generationTool="beveloid-gear-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="drive_motor" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="drive_motor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="motor.rated_torque" valueReference="0" description="Rated (maximum) torque T_rated" causality="parameter" variability="fixed" initial="exact">
      <Real start="1200" min="5e-324" max="1e6" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.rated_power" valueReference="1" description="Rated power P_rated: above the base speed P_rated/T_rated the torque limit is P_rated/|omega|" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.5e5" min="5e-324" max="1e9" unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="motor.kp" valueReference="2" description="Proportional gain K_p of the PI speed controller" causality="parameter" variability="fixed" initial="exact">
      <Real start="20" min="0" max="1e6" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="motor.ki" valueReference="3" description="Integral gain K_i of the PI speed controller" causality="parameter" variability="fixed" initial="exact">
      <Real start="400" min="0" max="1e8" unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="motor.time_constant" valueReference="4" description="Time constant tau of the first-order torque response" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e-3" min="5e-324" max="10" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="motor.initial_torque" valueReference="5" description="Torque T at the start time; the controller&apos;s integral starts at T/K_i (no bump at zero speed error)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1e6" max="1e6" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="speed.setpoint" valueReference="6" description="Speed set-point omega_ref" causality="input" variability="continuous">
      <Real start="261.79938779914943" min="-1e4" max="1e4" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.speed" valueReference="7" description="Measured shaft speed omega (connect the gear&apos;s pinion.speed)" causality="input" variability="continuous">
      <Real start="261.79938779914943" min="-1e4" max="1e4" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque" valueReference="8" description="Delivered torque T (connect to the gear&apos;s drive.torque)" causality="output" variability="continuous">
      <Real unit="N.m" nominal="1e3"/>
    </ScalarVariable>
    <ScalarVariable name="motor.torque_limit" valueReference="9" description="Torque limit min(T_rated, P_rated/|omega|) at the measured speed" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.speed_error" valueReference="10" description="Speed error omega_ref - omega" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="motor.power" valueReference="11" description="Mechanical power T omega" causality="output" variability="continuous">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <ScalarVariable name="motor.integral" valueReference="12" description="Integral of the speed error, int e dt (the PI controller&apos;s state; continuous state 0)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(motor.integral)" valueReference="13" description="d/dt of the integral: the speed error e, or 0 while the command is saturated and e drives it further (conditional integration)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="13"/>
    </ScalarVariable>
    <ScalarVariable name="der(motor.torque)" valueReference="14" description="dT/dt = (clamp(K_p e + K_i int e, +-T_limit) - T)/tau (continuous state 1: motor.torque)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="9"/>
    </ScalarVariable>
    <ScalarVariable name="motor.upper_limit_margin" valueReference="15" description="Event indicator T_limit - u: the command u = K_p e + K_i int e reaches the upper torque limit where it changes sign" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="motor.lower_limit_margin" valueReference="16" description="Event indicator T_limit + u: the command reaches the lower torque limit where it changes sign" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="9" dependenciesKind="constant"/>
      <Unknown index="10" dependencies="8" dependenciesKind="dependent"/>
      <Unknown index="11" dependencies="7 8" dependenciesKind="constant constant"/>
      <Unknown index="12" dependencies="8 9" dependenciesKind="dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="14" dependencies="7 8" dependenciesKind="discrete discrete"/>
      <Unknown index="15" dependencies="7 8 9 13" dependenciesKind="dependent dependent fixed dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="9" dependencies="1 2 3 4 5 6"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 8"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 8"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
