<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BeveloidGearPair" guid="{1387b9bc-64c3-22ff-4096-29ca39dcd316}" description="Crossed beveloid gear pair: 8-DOF nonlinear dynamics with time-varying mesh stiffness, backlash, fractal tooth roughness and EHL friction" author="the beveloid-gear-fmu developers" version="0.1.0" copyright="Copyright 2026 the beveloid-gear-fmu developers" license="MIT OR Apache-2.0" generationTool="beveloid-gear-fmu (Rust)" variableNamingConvention="structured" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="beveloid_gear" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="beveloid_gear" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1e3"/>
      <DisplayUnit name="um" factor="1e6"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/um" factor="1e-6"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
      <DisplayUnit name="mPa.s" factor="1e3"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
  <DefaultExperiment startTime="0" stopTime="0.1" tolerance="1e-7" stepSize="1e-5"/>
  <ModelVariables>
    <ScalarVariable name="pinion.teeth" valueReference="0" description="Number of teeth N" causality="parameter" variability="fixed" initial="exact">
      <Integer start="32" min="5" max="500"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.helix_angle" valueReference="1" description="Helix angle beta at the pitch cylinder (sign = hand)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.17453292519943295" min="-0.7853981633974483" max="0.7853981633974483" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.cone_angle" valueReference="2" description="Beveloid cone angle delta (sign = cone orientation)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.06981317007977318" min="-0.5235987755982988" max="0.5235987755982988" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.profile_shift" valueReference="3" description="Profile shift coefficient x0 at mid face width" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.mass" valueReference="4" description="Lumped mass m; 0 (default): from the geometry, a disc of the reference diameter over the face width less the bore, of the body density (the value in use is body_mass)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="1e6" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.inertia" valueReference="5" description="Polar moment of inertia J; 0 (default): from the geometry as the mass (the value in use is body_inertia)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="1e6" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.bore_radius" valueReference="6" description="Bore radius r_int (fillet-foundation stiffness)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" min="1e-3" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.young_modulus" valueReference="7" description="Young&apos;s modulus E" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.06e11" min="1000000000.0000001" max="1e13" unit="Pa" displayUnit="GPa"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.poisson_ratio" valueReference="8" description="Poisson&apos;s ratio nu" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="5e-324" max="0.49999999999999994"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.support_stiffness_x" valueReference="9" description="Bearing support stiffness k_x (radial, towards the mesh)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5e8" min="0" max="1e13" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.support_stiffness_y" valueReference="10" description="Bearing support stiffness k_y (tangential)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5e8" min="0" max="1e13" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.support_stiffness_z" valueReference="11" description="Bearing support stiffness k_z (axial)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e8" min="0" max="1e13" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.support_damping_x" valueReference="12" description="Bearing support damping c_x" causality="parameter" variability="fixed" initial="exact">
      <Real start="3e3" min="0" max="1e9" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.support_damping_y" valueReference="13" description="Bearing support damping c_y" causality="parameter" variability="fixed" initial="exact">
      <Real start="3e3" min="0" max="1e9" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.support_damping_z" valueReference="14" description="Bearing support damping c_z" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e3" min="0" max="1e9" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.Ra" valueReference="15" description="Arithmetic mean roughness Ra of the flanks" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e-7" min="1e-8" max="5e-5" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.fractal_dimension" valueReference="16" description="Fractal dimension D (used when surface.calibrate_from_ra is false)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" min="1.0000000000000002" max="1.9999999999999998"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.fractal_roughness" valueReference="17" description="Fractal roughness scale G (used when surface.calibrate_from_ra is false)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-10" min="5e-324" max="1e-3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="gear.teeth" valueReference="18" description="Number of teeth N" causality="parameter" variability="fixed" initial="exact">
      <Integer start="50" min="5" max="500"/>
    </ScalarVariable>
    <ScalarVariable name="gear.helix_angle" valueReference="19" description="Helix angle beta at the pitch cylinder (sign = hand)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.17453292519943295" min="-0.7853981633974483" max="0.7853981633974483" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="gear.cone_angle" valueReference="20" description="Beveloid cone angle delta (sign = cone orientation)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.10471975511965978" min="-0.5235987755982988" max="0.5235987755982988" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="gear.profile_shift" valueReference="21" description="Profile shift coefficient x0 at mid face width" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-1" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="gear.mass" valueReference="22" description="Lumped mass m; 0 (default): from the geometry, a disc of the reference diameter over the face width less the bore, of the body density (the value in use is body_mass)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="1e6" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="gear.inertia" valueReference="23" description="Polar moment of inertia J; 0 (default): from the geometry as the mass (the value in use is body_inertia)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="1e6" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="gear.bore_radius" valueReference="24" description="Bore radius r_int (fillet-foundation stiffness)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.03" min="1e-3" max="10" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="gear.young_modulus" valueReference="25" description="Young&apos;s modulus E" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.06e11" min="1000000000.0000001" max="1e13" unit="Pa" displayUnit="GPa"/>
    </ScalarVariable>
    <ScalarVariable name="gear.poisson_ratio" valueReference="26" description="Poisson&apos;s ratio nu" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="5e-324" max="0.49999999999999994"/>
    </ScalarVariable>
    <ScalarVariable name="gear.support_stiffness_x" valueReference="27" description="Bearing support stiffness k_x (radial, towards the mesh)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5e8" min="0" max="1e13" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="gear.support_stiffness_y" valueReference="28" description="Bearing support stiffness k_y (tangential)" causality="parameter" variability="fixed" initial="exact">
      <Real start="5e8" min="0" max="1e13" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="gear.support_stiffness_z" valueReference="29" description="Bearing support stiffness k_z (axial)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e8" min="0" max="1e13" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="gear.support_damping_x" valueReference="30" description="Bearing support damping c_x" causality="parameter" variability="fixed" initial="exact">
      <Real start="3e3" min="0" max="1e9" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="gear.support_damping_y" valueReference="31" description="Bearing support damping c_y" causality="parameter" variability="fixed" initial="exact">
      <Real start="3e3" min="0" max="1e9" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="gear.support_damping_z" valueReference="32" description="Bearing support damping c_z" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e3" min="0" max="1e9" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="gear.Ra" valueReference="33" description="Arithmetic mean roughness Ra of the flanks" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e-7" min="1e-8" max="5e-5" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="gear.fractal_dimension" valueReference="34" description="Fractal dimension D (used when surface.calibrate_from_ra is false)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" min="1.0000000000000002" max="1.9999999999999998"/>
    </ScalarVariable>
    <ScalarVariable name="gear.fractal_roughness" valueReference="35" description="Fractal roughness scale G (used when surface.calibrate_from_ra is false)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-10" min="5e-324" max="1e-3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.normal_module" valueReference="36" description="Normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real start="4e-3" min="1.0000000000000002e-4" max="0.1" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.normal_pressure_angle" valueReference="37" description="Normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3490658503988659" min="0.08726646259971649" max="0.6981317007977317" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.face_width" valueReference="38" description="Face width of the contact b" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.03" min="1e-3" max="2" unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.addendum_coefficient" valueReference="39" description="Addendum coefficient h_a*" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.tip_clearance_coefficient" valueReference="40" description="Tip clearance coefficient c*" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.25" min="0.1" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.backlash0" valueReference="41" description="Half backlash b0 along the mesh normal between the highest asperities" causality="parameter" variability="fixed" initial="exact">
      <Real start="5e-5" min="0" max="0.01" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.damping_ratio" valueReference="42" description="Mesh damping ratio zeta_m (c_m = 2 zeta_m sqrt(k_mean m_e))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.07" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.damping_in_contact_only" valueReference="43" description="Mesh damping acts only while the teeth are in contact" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.stiffness_model" valueReference="44" description="Mesh stiffness model: 1 potential energy (slice method), 2 harmonic series" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.k_mean" valueReference="45" description="Mean mesh stiffness k_m of the harmonic model" causality="parameter" variability="fixed" initial="exact">
      <Real start="6e8" min="5e-324" max="1e13" unit="N/m" displayUnit="N/um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.k_amp1" valueReference="46" description="Relative 1st harmonic k_1 of k(t) = k_m(1 - sum k_j cos(j w_m t + phi_j))" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" min="-0.9999999999999999" max="0.9999999999999999"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.k_amp2" valueReference="47" description="Relative 2nd harmonic k_2 of the harmonic stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" min="-0.9999999999999999" max="0.9999999999999999"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.k_amp3" valueReference="48" description="Relative 3rd harmonic k_3 of the harmonic stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" min="-0.9999999999999999" max="0.9999999999999999"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.k_phase1" valueReference="49" description="Phase phi_1 of the 1st stiffness harmonic" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-10" max="10" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.k_phase2" valueReference="50" description="Phase phi_2 of the 2nd stiffness harmonic" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-10" max="10" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.k_phase3" valueReference="51" description="Phase phi_3 of the 3rd stiffness harmonic" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-10" max="10" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.ste_amplitude" valueReference="52" description="Amplitude e_a of the harmonic static transmission error e_a sin(w_m t + phi_e)" causality="parameter" variability="fixed" initial="exact">
      <Real start="2e-6" min="0" max="1e-3" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.ste_phase" valueReference="53" description="Phase phi_e of the harmonic static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="-10" max="10" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.slices" valueReference="54" description="Face-width slices of the potential-energy stiffness" causality="parameter" variability="fixed" initial="exact">
      <Integer start="20" min="1" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.table_resolution" valueReference="55" description="Points per mesh cycle of the tabulated mesh data" causality="parameter" variability="fixed" initial="exact">
      <Integer start="4096" min="16" max="262144"/>
    </ScalarVariable>
    <ScalarVariable name="operating.speed" valueReference="56" description="Nominal pinion speed n (nominal-speed mode) or initial pinion speed (drivetrain mode)" causality="parameter" variability="fixed" initial="exact">
      <Real start="261.79938779914943" min="0" max="2e4" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="drive.torque_fluctuation" valueReference="57" description="Amplitude T_pv of the once-per-revolution driving-torque fluctuation" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="1e7" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="lubricant.viscosity" valueReference="58" description="Absolute inlet viscosity nu_0 of the oil" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.01" min="5e-324" max="10" unit="Pa.s" displayUnit="mPa.s"/>
    </ScalarVariable>
    <ScalarVariable name="lubricant.friction_limit" valueReference="59" description="Upper bound applied to the EHL friction coefficient mu" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="surface.calibrate_from_ra" valueReference="60" description="Derive D from Ra and calibrate G to Ra (else use D and G given)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="surface.cutoff_wavelength" valueReference="61" description="Shortest wavelength lambda_c of the Weierstrass-Mandelbrot sum" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-4" min="1e-6" max="0.01" unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="surface.seed" valueReference="62" description="Seed of the random W-M phases (0: deterministic phases, the paper&apos;s form)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="2147483647"/>
    </ScalarVariable>
    <ScalarVariable name="model.friction" valueReference="63" description="Time-varying EHL friction on the flanks" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="model.roughness" valueReference="64" description="Fractal roughness in backlash and static transmission error" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="model.translational_dofs" valueReference="65" description="Transverse and axial DOFs active (false: torsional only)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="model.drive_mode" valueReference="66" description="Drive mode: 1 nominal speed, 2 drivetrain (mesh phase from the pinion angle)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="solver.method" valueReference="67" description="Integrator: 1 adaptive Dormand-Prince 5(4), 2 fixed-step RK4" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rel_tol" valueReference="68" description="Relative tolerance of the adaptive integrator" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-7" min="5e-324" max="0.9999999999999999"/>
    </ScalarVariable>
    <ScalarVariable name="solver.abs_tol" valueReference="69" description="Absolute tolerance on displacements (angles and rates scaled from it); the importer&apos;s tolerance (fmi2SetupExperiment, fmi3EnterInitializationMode) sets it to tolerance x L_tol, L_tol = 2 x mesh.backlash0 but at most 10 x the mesh deflection under load plus STE and roughness (1e-4 m for the default pair)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-11" min="5e-324" max="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_step" valueReference="70" description="Largest step of the adaptive integrator" causality="parameter" variability="fixed" initial="exact">
      <Real start="5e-5" min="5e-324" max="1" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="solver.fixed_step" valueReference="71" description="Step of the fixed-step RK4 integrator" causality="parameter" variability="fixed" initial="exact">
      <Real start="1e-6" min="5e-324" max="1" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="drive.torque" valueReference="72" description="Mean driving torque T_pm on the pinion" causality="input" variability="continuous">
      <Real start="800" min="-1e7" max="1e7" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="load.torque" valueReference="73" description="Load torque T_g on the gear (opposes the driven rotation)" causality="input" variability="continuous">
      <Real start="1250" min="-1e7" max="1e7" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.dte" valueReference="74" description="Dynamic transmission error delta = V.q - e(t) along the mesh normal" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.dte_rate" valueReference="75" description="Rate of the dynamic transmission error" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.force" valueReference="76" description="Normal mesh force F_m = k f(delta) + c_m d(delta)/dt" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.stiffness" valueReference="77" description="Time-varying mesh stiffness k(t)" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="N/um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.ste" valueReference="78" description="Static transmission error e(t)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.backlash" valueReference="79" description="Coast-side clearance b_c(t): b0 plus the coast flanks&apos; roughness gaps (half backlash of smooth flanks)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.contact" valueReference="80" description="Contact state: 1 drive flank, 0 separated, -1 coast flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="mesh.friction_coefficient" valueReference="81" description="Load-weighted mean friction coefficient mu" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mesh.friction_force" valueReference="82" description="Total friction force F_f = sum lambda_i mu_i F_i" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.contact_position" valueReference="83" description="Load-weighted contact position along the line of action from the pitch point" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.phase" valueReference="84" description="Mesh phase in mesh cycles (fractional part)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mesh.pair1.friction_coefficient" valueReference="85" description="Friction coefficient of the 1st tooth-pair slot" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mesh.pair2.friction_coefficient" valueReference="86" description="Friction coefficient of the 2nd tooth-pair slot" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mesh.pair3.friction_coefficient" valueReference="87" description="Friction coefficient of the 3rd tooth-pair slot" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pinion.x" valueReference="88" description="Radial displacement x (towards the mesh)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.y" valueReference="89" description="Tangential displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.z" valueReference="90" description="Axial displacement z" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.theta" valueReference="91" description="Torsional vibratory displacement theta (nominal-speed mode) or absolute angle (drivetrain mode)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.vx" valueReference="92" description="Radial velocity dx/dt" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.vy" valueReference="93" description="Tangential velocity dy/dt" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.vz" valueReference="94" description="Axial velocity dz/dt" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.theta_rate" valueReference="95" description="Rate of theta" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.speed" valueReference="96" description="Absolute shaft speed" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.bearing_force_x" valueReference="97" description="Bearing force k_x x + c_x dx/dt" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.bearing_force_y" valueReference="98" description="Bearing force k_y y + c_y dy/dt" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.bearing_force_z" valueReference="99" description="Bearing force k_z z + c_z dz/dt" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="gear.x" valueReference="100" description="Radial displacement x (towards the mesh)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="gear.y" valueReference="101" description="Tangential displacement y" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="gear.z" valueReference="102" description="Axial displacement z" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="gear.theta" valueReference="103" description="Torsional vibratory displacement theta (nominal-speed mode) or absolute angle (drivetrain mode)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="gear.vx" valueReference="104" description="Radial velocity dx/dt" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="gear.vy" valueReference="105" description="Tangential velocity dy/dt" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="gear.vz" valueReference="106" description="Axial velocity dz/dt" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="gear.theta_rate" valueReference="107" description="Rate of theta" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="gear.speed" valueReference="108" description="Absolute shaft speed" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="gear.bearing_force_x" valueReference="109" description="Bearing force k_x x + c_x dx/dt" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="gear.bearing_force_y" valueReference="110" description="Bearing force k_y y + c_y dy/dt" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="gear.bearing_force_z" valueReference="111" description="Bearing force k_z z + c_z dz/dt" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drive.holding_torque" valueReference="112" description="Torque the speed-holding drive adds at the pinion in the nominal-speed mode (net torque imbalance, friction losses included; 0 in drivetrain mode)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.deflection" valueReference="113" description="Elastic mesh deflection f(delta) that the stiffness multiplies: delta - delta_d in drive contact, delta - delta_c in coast contact, 0 in the dead zone" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.drive_threshold" valueReference="114" description="Drive threshold delta_d = b0: drive-flank contact for delta &gt; delta_d" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.coast_threshold" valueReference="115" description="Coast threshold delta_c = -(b_c + e_r), e_r the drive flanks&apos; roughness in the STE: coast-flank contact for delta &lt; delta_c" causality="output" variability="continuous">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="surface.contact_model" valueReference="116" description="Flank heights at the contacts: 1 line average over the contact lines (stiffness-weighted), 2 pointwise (the paper&apos;s e_n = Z_p(x) + Z_g(x) at the mid-face contact point of each pair, pairs weighted by pair stiffness)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.root_fillet" valueReference="117" description="Tooth root in the potential-energy stiffness: 1 straight cantilever of the base-circle width below the base circle, 2 rack-generated trochoid fillet below the form circle" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="state.pinion.x" valueReference="118" description="Pinion radial displacement x_p (towards the mesh)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="state.pinion.y" valueReference="119" description="Pinion tangential displacement y_p" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="state.pinion.z" valueReference="120" description="Pinion axial displacement z_p" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="state.pinion.theta" valueReference="121" description="Pinion rotation theta_p: vibratory (about the nominal rotation) in the nominal-speed mode, absolute in the drivetrain mode" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="state.gear.x" valueReference="122" description="Gear radial displacement x_g (towards the mesh)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="state.gear.y" valueReference="123" description="Gear tangential displacement y_g" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="state.gear.z" valueReference="124" description="Gear axial displacement z_g" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" nominal="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="state.gear.theta" valueReference="125" description="Gear rotation theta_g: vibratory in the nominal-speed mode, absolute in the drivetrain mode" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1e-4"/>
    </ScalarVariable>
    <ScalarVariable name="state.pinion.vx" valueReference="126" description="Rate of x_p" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.pinion.vy" valueReference="127" description="Rate of y_p" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.pinion.vz" valueReference="128" description="Rate of z_p" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.pinion.omega" valueReference="129" description="Rate of theta_p (vibratory in the nominal-speed mode, the pinion speed in the drivetrain mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.gear.vx" valueReference="130" description="Rate of x_g" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.gear.vy" valueReference="131" description="Rate of y_g" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.gear.vz" valueReference="132" description="Rate of z_g" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" nominal="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="state.gear.omega" valueReference="133" description="Rate of theta_g (vibratory in the nominal-speed mode, the gear speed in the drivetrain mode)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.pinion.x)" valueReference="134" description="Time derivative of the state (its rate)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="119"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.pinion.y)" valueReference="135" description="Time derivative of the state (its rate)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="120"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.pinion.z)" valueReference="136" description="Time derivative of the state (its rate)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="121"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.pinion.theta)" valueReference="137" description="Time derivative of the state (its rate)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="122"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.gear.x)" valueReference="138" description="Time derivative of the state (its rate)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="123"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.gear.y)" valueReference="139" description="Time derivative of the state (its rate)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="124"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.gear.z)" valueReference="140" description="Time derivative of the state (its rate)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="125"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.gear.theta)" valueReference="141" description="Time derivative of the state (its rate)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="126"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.pinion.vx)" valueReference="142" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="127"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.pinion.vy)" valueReference="143" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="128"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.pinion.vz)" valueReference="144" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="129"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.pinion.omega)" valueReference="145" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="130"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.gear.vx)" valueReference="146" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="131"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.gear.vy)" valueReference="147" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="132"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.gear.vz)" valueReference="148" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="133"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.gear.omega)" valueReference="149" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="134"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.drive_indicator" valueReference="150" description="Event indicator delta - delta_d: the drive flanks come into contact where it becomes positive" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.coast_indicator" valueReference="151" description="Event indicator delta - delta_c: the coast flanks come into contact where it becomes negative" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.density" valueReference="152" description="Density rho of the pinion body, for its mass and inertia from the geometry (7850: steel; a hub or a share of the shaft lumped into the body raises it)" causality="parameter" variability="fixed" initial="exact">
      <Real start="7850" min="500" max="1e5" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="gear.density" valueReference="153" description="Density rho of the gear body, for its mass and inertia from the geometry" causality="parameter" variability="fixed" initial="exact">
      <Real start="7850" min="500" max="1e5" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.body_mass" valueReference="154" description="Pinion mass m_p in use: pinion.mass, or from the geometry where it is 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="pinion.body_inertia" valueReference="155" description="Pinion polar inertia J_p in use: pinion.inertia, or from the geometry where it is 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="gear.body_mass" valueReference="156" description="Gear mass m_g in use: gear.mass, or from the geometry where it is 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="gear.body_inertia" valueReference="157" description="Gear polar inertia J_g in use: gear.inertia, or from the geometry where it is 0" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="75" dependencies="119 120 121 122 123 124 125 126" dependenciesKind="fixed fixed fixed dependent fixed fixed fixed fixed"/>
      <Unknown index="76" dependencies="122 127 128 129 130 131 132 133 134" dependenciesKind="dependent fixed fixed fixed dependent fixed fixed fixed fixed"/>
      <Unknown index="77" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="122" dependenciesKind="dependent"/>
      <Unknown index="79" dependencies="122" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="122" dependenciesKind="dependent"/>
      <Unknown index="81" dependencies="119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="122" dependenciesKind="dependent"/>
      <Unknown index="85" dependencies="122" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="89" dependencies="119" dependenciesKind="constant"/>
      <Unknown index="90" dependencies="120" dependenciesKind="constant"/>
      <Unknown index="91" dependencies="121" dependenciesKind="constant"/>
      <Unknown index="92" dependencies="122" dependenciesKind="constant"/>
      <Unknown index="93" dependencies="127" dependenciesKind="constant"/>
      <Unknown index="94" dependencies="128" dependenciesKind="constant"/>
      <Unknown index="95" dependencies="129" dependenciesKind="constant"/>
      <Unknown index="96" dependencies="130" dependenciesKind="constant"/>
      <Unknown index="97" dependencies="130" dependenciesKind="constant"/>
      <Unknown index="98" dependencies="119 127" dependenciesKind="fixed fixed"/>
      <Unknown index="99" dependencies="120 128" dependenciesKind="fixed fixed"/>
      <Unknown index="100" dependencies="121 129" dependenciesKind="fixed fixed"/>
      <Unknown index="101" dependencies="123" dependenciesKind="constant"/>
      <Unknown index="102" dependencies="124" dependenciesKind="constant"/>
      <Unknown index="103" dependencies="125" dependenciesKind="constant"/>
      <Unknown index="104" dependencies="126" dependenciesKind="constant"/>
      <Unknown index="105" dependencies="131" dependenciesKind="constant"/>
      <Unknown index="106" dependencies="132" dependenciesKind="constant"/>
      <Unknown index="107" dependencies="133" dependenciesKind="constant"/>
      <Unknown index="108" dependencies="134" dependenciesKind="constant"/>
      <Unknown index="109" dependencies="134" dependenciesKind="constant"/>
      <Unknown index="110" dependencies="123 131" dependenciesKind="fixed fixed"/>
      <Unknown index="111" dependencies="124 132" dependenciesKind="fixed fixed"/>
      <Unknown index="112" dependencies="125 133" dependenciesKind="fixed fixed"/>
      <Unknown index="113" dependencies="73 74 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="" dependenciesKind=""/>
      <Unknown index="116" dependencies="122" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="135" dependencies="127" dependenciesKind="constant"/>
      <Unknown index="136" dependencies="128" dependenciesKind="constant"/>
      <Unknown index="137" dependencies="129" dependenciesKind="constant"/>
      <Unknown index="138" dependencies="130" dependenciesKind="constant"/>
      <Unknown index="139" dependencies="131" dependenciesKind="constant"/>
      <Unknown index="140" dependencies="132" dependenciesKind="constant"/>
      <Unknown index="141" dependencies="133" dependenciesKind="constant"/>
      <Unknown index="142" dependencies="134" dependenciesKind="constant"/>
      <Unknown index="143" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="73 74 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="73 74 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134" dependenciesKind="fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 117 118 153 154"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 117 118 153 154"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 117 118 153 154"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
