<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="BeveloidGearPair" instantiationToken="{1387b9bc-64c3-22ff-4096-29ca39dcd316}" description="Crossed beveloid gear pair: 8-DOF nonlinear dynamics with time-varying mesh stiffness, backlash, fractal tooth roughness and EHL friction" author="the beveloid-gear-fmu developers" version="0.1.0" copyright="Copyright 2026 the beveloid-gear-fmu developers" license="MIT OR Apache-2.0" generationTool="beveloid-gear-fmu (Rust)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="beveloid_gear" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="beveloid_gear" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="rad_deg" unit="rad" displayUnit="deg"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m_mm" unit="m" displayUnit="mm"/>
    <Float64Type name="Pa_GPa" unit="Pa" displayUnit="GPa"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="m_um" unit="m" displayUnit="um"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="N/m_N/um" unit="N/m" displayUnit="N/um"/>
    <Float64Type name="rad/s_rpm" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="Pa.s_mPa.s" unit="Pa.s" displayUnit="mPa.s"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="m_nominal1e-5" unit="m" nominal="1e-5"/>
    <Float64Type name="rad_nominal1e-4" unit="rad" nominal="1e-4"/>
    <Float64Type name="m/s_nominal0.1" unit="m/s" nominal="0.1"/>
    <Float64Type name="rad/s_nominal1" unit="rad/s" nominal="1"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="kg/m3" unit="kg/m3"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization, reset, FMU state save/restore"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard (failed steps)"/>
    <Category name="logStatusError" description="Messages with status fmi3Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal (always reported)"/>
    <Category name="logAll" description="Everything, including a trace of every FMI call (the trace only when fmi3SetDebugLogging asks for it, with no categories or naming logAll: loggingOn alone leaves it off)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.1" tolerance="1e-7" stepSize="1e-5"/>
  <ModelVariables>
    <Float64 name="time" valueReference="158" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Int32 name="pinion.teeth" valueReference="0" description="Number of teeth N" causality="parameter" variability="fixed" initial="exact" min="5" max="500" start="32"/>
    <Float64 name="pinion.helix_angle" valueReference="1" description="Helix angle beta at the pitch cylinder (sign = hand)" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="-0.7853981633974483" max="0.7853981633974483" start="0.17453292519943295"/>
    <Float64 name="pinion.cone_angle" valueReference="2" description="Beveloid cone angle delta (sign = cone orientation)" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="-0.5235987755982988" max="0.5235987755982988" start="0.06981317007977318"/>
    <Float64 name="pinion.profile_shift" valueReference="3" description="Profile shift coefficient x0 at mid face width" causality="parameter" variability="fixed" initial="exact" min="-1" max="1.5" start="0"/>
    <Float64 name="pinion.mass" valueReference="4" description="Lumped mass m; 0 (default): from the geometry, a disc of the reference diameter over the face width less the bore, of the body density (the value in use is body_mass)" causality="parameter" variability="fixed" declaredType="kg" initial="exact" min="0" max="1e6" start="0"/>
    <Float64 name="pinion.inertia" valueReference="5" description="Polar moment of inertia J; 0 (default): from the geometry as the mass (the value in use is body_inertia)" causality="parameter" variability="fixed" declaredType="kg.m2" initial="exact" min="0" max="1e6" start="0"/>
    <Float64 name="pinion.bore_radius" valueReference="6" description="Bore radius r_int (fillet-foundation stiffness)" causality="parameter" variability="fixed" declaredType="m_mm" initial="exact" min="1e-3" max="10" start="0.02"/>
    <Float64 name="pinion.young_modulus" valueReference="7" description="Young&apos;s modulus E" causality="parameter" variability="fixed" declaredType="Pa_GPa" initial="exact" min="1000000000.0000001" max="1e13" start="2.06e11"/>
    <Float64 name="pinion.poisson_ratio" valueReference="8" description="Poisson&apos;s ratio nu" causality="parameter" variability="fixed" initial="exact" min="5e-324" max="0.49999999999999994" start="0.3"/>
    <Float64 name="pinion.support_stiffness_x" valueReference="9" description="Bearing support stiffness k_x (radial, towards the mesh)" causality="parameter" variability="fixed" declaredType="N/m" initial="exact" min="0" max="1e13" start="5e8"/>
    <Float64 name="pinion.support_stiffness_y" valueReference="10" description="Bearing support stiffness k_y (tangential)" causality="parameter" variability="fixed" declaredType="N/m" initial="exact" min="0" max="1e13" start="5e8"/>
    <Float64 name="pinion.support_stiffness_z" valueReference="11" description="Bearing support stiffness k_z (axial)" causality="parameter" variability="fixed" declaredType="N/m" initial="exact" min="0" max="1e13" start="2e8"/>
    <Float64 name="pinion.support_damping_x" valueReference="12" description="Bearing support damping c_x" causality="parameter" variability="fixed" declaredType="N.s/m" initial="exact" min="0" max="1e9" start="3e3"/>
    <Float64 name="pinion.support_damping_y" valueReference="13" description="Bearing support damping c_y" causality="parameter" variability="fixed" declaredType="N.s/m" initial="exact" min="0" max="1e9" start="3e3"/>
    <Float64 name="pinion.support_damping_z" valueReference="14" description="Bearing support damping c_z" causality="parameter" variability="fixed" declaredType="N.s/m" initial="exact" min="0" max="1e9" start="2e3"/>
    <Float64 name="pinion.Ra" valueReference="15" description="Arithmetic mean roughness Ra of the flanks" causality="parameter" variability="fixed" declaredType="m_um" initial="exact" min="1e-8" max="5e-5" start="2e-7"/>
    <Float64 name="pinion.fractal_dimension" valueReference="16" description="Fractal dimension D (used when surface.calibrate_from_ra is false)" causality="parameter" variability="fixed" initial="exact" min="1.0000000000000002" max="1.9999999999999998" start="1.5"/>
    <Float64 name="pinion.fractal_roughness" valueReference="17" description="Fractal roughness scale G (used when surface.calibrate_from_ra is false)" causality="parameter" variability="fixed" declaredType="m" initial="exact" min="5e-324" max="1e-3" start="1e-10"/>
    <Int32 name="gear.teeth" valueReference="18" description="Number of teeth N" causality="parameter" variability="fixed" initial="exact" min="5" max="500" start="50"/>
    <Float64 name="gear.helix_angle" valueReference="19" description="Helix angle beta at the pitch cylinder (sign = hand)" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="-0.7853981633974483" max="0.7853981633974483" start="-0.17453292519943295"/>
    <Float64 name="gear.cone_angle" valueReference="20" description="Beveloid cone angle delta (sign = cone orientation)" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="-0.5235987755982988" max="0.5235987755982988" start="-0.10471975511965978"/>
    <Float64 name="gear.profile_shift" valueReference="21" description="Profile shift coefficient x0 at mid face width" causality="parameter" variability="fixed" initial="exact" min="-1" max="1.5" start="0"/>
    <Float64 name="gear.mass" valueReference="22" description="Lumped mass m; 0 (default): from the geometry, a disc of the reference diameter over the face width less the bore, of the body density (the value in use is body_mass)" causality="parameter" variability="fixed" declaredType="kg" initial="exact" min="0" max="1e6" start="0"/>
    <Float64 name="gear.inertia" valueReference="23" description="Polar moment of inertia J; 0 (default): from the geometry as the mass (the value in use is body_inertia)" causality="parameter" variability="fixed" declaredType="kg.m2" initial="exact" min="0" max="1e6" start="0"/>
    <Float64 name="gear.bore_radius" valueReference="24" description="Bore radius r_int (fillet-foundation stiffness)" causality="parameter" variability="fixed" declaredType="m_mm" initial="exact" min="1e-3" max="10" start="0.03"/>
    <Float64 name="gear.young_modulus" valueReference="25" description="Young&apos;s modulus E" causality="parameter" variability="fixed" declaredType="Pa_GPa" initial="exact" min="1000000000.0000001" max="1e13" start="2.06e11"/>
    <Float64 name="gear.poisson_ratio" valueReference="26" description="Poisson&apos;s ratio nu" causality="parameter" variability="fixed" initial="exact" min="5e-324" max="0.49999999999999994" start="0.3"/>
    <Float64 name="gear.support_stiffness_x" valueReference="27" description="Bearing support stiffness k_x (radial, towards the mesh)" causality="parameter" variability="fixed" declaredType="N/m" initial="exact" min="0" max="1e13" start="5e8"/>
    <Float64 name="gear.support_stiffness_y" valueReference="28" description="Bearing support stiffness k_y (tangential)" causality="parameter" variability="fixed" declaredType="N/m" initial="exact" min="0" max="1e13" start="5e8"/>
    <Float64 name="gear.support_stiffness_z" valueReference="29" description="Bearing support stiffness k_z (axial)" causality="parameter" variability="fixed" declaredType="N/m" initial="exact" min="0" max="1e13" start="2e8"/>
    <Float64 name="gear.support_damping_x" valueReference="30" description="Bearing support damping c_x" causality="parameter" variability="fixed" declaredType="N.s/m" initial="exact" min="0" max="1e9" start="3e3"/>
    <Float64 name="gear.support_damping_y" valueReference="31" description="Bearing support damping c_y" causality="parameter" variability="fixed" declaredType="N.s/m" initial="exact" min="0" max="1e9" start="3e3"/>
    <Float64 name="gear.support_damping_z" valueReference="32" description="Bearing support damping c_z" causality="parameter" variability="fixed" declaredType="N.s/m" initial="exact" min="0" max="1e9" start="2e3"/>
    <Float64 name="gear.Ra" valueReference="33" description="Arithmetic mean roughness Ra of the flanks" causality="parameter" variability="fixed" declaredType="m_um" initial="exact" min="1e-8" max="5e-5" start="2e-7"/>
    <Float64 name="gear.fractal_dimension" valueReference="34" description="Fractal dimension D (used when surface.calibrate_from_ra is false)" causality="parameter" variability="fixed" initial="exact" min="1.0000000000000002" max="1.9999999999999998" start="1.5"/>
    <Float64 name="gear.fractal_roughness" valueReference="35" description="Fractal roughness scale G (used when surface.calibrate_from_ra is false)" causality="parameter" variability="fixed" declaredType="m" initial="exact" min="5e-324" max="1e-3" start="1e-10"/>
    <Float64 name="mesh.normal_module" valueReference="36" description="Normal module m_n" causality="parameter" variability="fixed" declaredType="m_mm" initial="exact" min="1.0000000000000002e-4" max="0.1" start="4e-3"/>
    <Float64 name="mesh.normal_pressure_angle" valueReference="37" description="Normal pressure angle alpha_n" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="0.08726646259971649" max="0.6981317007977317" start="0.3490658503988659"/>
    <Float64 name="mesh.face_width" valueReference="38" description="Face width of the contact b" causality="parameter" variability="fixed" declaredType="m_mm" initial="exact" min="1e-3" max="2" start="0.03"/>
    <Float64 name="mesh.addendum_coefficient" valueReference="39" description="Addendum coefficient h_a*" causality="parameter" variability="fixed" initial="exact" min="0.5" max="2" start="1"/>
    <Float64 name="mesh.tip_clearance_coefficient" valueReference="40" description="Tip clearance coefficient c*" causality="parameter" variability="fixed" initial="exact" min="0.1" max="0.5" start="0.25"/>
    <Float64 name="mesh.backlash0" valueReference="41" description="Half backlash b0 along the mesh normal between the highest asperities" causality="parameter" variability="fixed" declaredType="m_um" initial="exact" min="0" max="0.01" start="5e-5"/>
    <Float64 name="mesh.damping_ratio" valueReference="42" description="Mesh damping ratio zeta_m (c_m = 2 zeta_m sqrt(k_mean m_e))" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.07"/>
    <Boolean name="mesh.damping_in_contact_only" valueReference="43" description="Mesh damping acts only while the teeth are in contact" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="mesh.stiffness_model" valueReference="44" description="Mesh stiffness model: 1 potential energy (slice method), 2 harmonic series" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="mesh.k_mean" valueReference="45" description="Mean mesh stiffness k_m of the harmonic model" causality="parameter" variability="fixed" declaredType="N/m_N/um" initial="exact" min="5e-324" max="1e13" start="6e8"/>
    <Float64 name="mesh.k_amp1" valueReference="46" description="Relative 1st harmonic k_1 of k(t) = k_m(1 - sum k_j cos(j w_m t + phi_j))" causality="parameter" variability="fixed" initial="exact" min="-0.9999999999999999" max="0.9999999999999999" start="0.2"/>
    <Float64 name="mesh.k_amp2" valueReference="47" description="Relative 2nd harmonic k_2 of the harmonic stiffness" causality="parameter" variability="fixed" initial="exact" min="-0.9999999999999999" max="0.9999999999999999" start="0.05"/>
    <Float64 name="mesh.k_amp3" valueReference="48" description="Relative 3rd harmonic k_3 of the harmonic stiffness" causality="parameter" variability="fixed" initial="exact" min="-0.9999999999999999" max="0.9999999999999999" start="0.02"/>
    <Float64 name="mesh.k_phase1" valueReference="49" description="Phase phi_1 of the 1st stiffness harmonic" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="-10" max="10" start="0"/>
    <Float64 name="mesh.k_phase2" valueReference="50" description="Phase phi_2 of the 2nd stiffness harmonic" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="-10" max="10" start="0"/>
    <Float64 name="mesh.k_phase3" valueReference="51" description="Phase phi_3 of the 3rd stiffness harmonic" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="-10" max="10" start="0"/>
    <Float64 name="mesh.ste_amplitude" valueReference="52" description="Amplitude e_a of the harmonic static transmission error e_a sin(w_m t + phi_e)" causality="parameter" variability="fixed" declaredType="m_um" initial="exact" min="0" max="1e-3" start="2e-6"/>
    <Float64 name="mesh.ste_phase" valueReference="53" description="Phase phi_e of the harmonic static transmission error" causality="parameter" variability="fixed" declaredType="rad_deg" initial="exact" min="-10" max="10" start="0"/>
    <Int32 name="mesh.slices" valueReference="54" description="Face-width slices of the potential-energy stiffness" causality="parameter" variability="fixed" initial="exact" min="1" max="400" start="20"/>
    <Int32 name="mesh.table_resolution" valueReference="55" description="Points per mesh cycle of the tabulated mesh data" causality="parameter" variability="fixed" initial="exact" min="16" max="262144" start="4096"/>
    <Float64 name="operating.speed" valueReference="56" description="Nominal pinion speed n (nominal-speed mode) or initial pinion speed (drivetrain mode)" causality="parameter" variability="fixed" declaredType="rad/s_rpm" initial="exact" min="0" max="2e4" start="261.79938779914943"/>
    <Float64 name="drive.torque_fluctuation" valueReference="57" description="Amplitude T_pv of the once-per-revolution driving-torque fluctuation" causality="parameter" variability="fixed" declaredType="N.m" initial="exact" min="0" max="1e7" start="0"/>
    <Float64 name="lubricant.viscosity" valueReference="58" description="Absolute inlet viscosity nu_0 of the oil" causality="parameter" variability="fixed" declaredType="Pa.s_mPa.s" initial="exact" min="5e-324" max="10" start="0.01"/>
    <Float64 name="lubricant.friction_limit" valueReference="59" description="Upper bound applied to the EHL friction coefficient mu" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.1"/>
    <Boolean name="surface.calibrate_from_ra" valueReference="60" description="Derive D from Ra and calibrate G to Ra (else use D and G given)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="surface.cutoff_wavelength" valueReference="61" description="Shortest wavelength lambda_c of the Weierstrass-Mandelbrot sum" causality="parameter" variability="fixed" declaredType="m_um" initial="exact" min="1e-6" max="0.01" start="1e-4"/>
    <Int32 name="surface.seed" valueReference="62" description="Seed of the random W-M phases (0: deterministic phases, the paper&apos;s form)" causality="parameter" variability="fixed" initial="exact" min="0" max="2147483647" start="0"/>
    <Boolean name="model.friction" valueReference="63" description="Time-varying EHL friction on the flanks" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="model.roughness" valueReference="64" description="Fractal roughness in backlash and static transmission error" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="model.translational_dofs" valueReference="65" description="Transverse and axial DOFs active (false: torsional only)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Int32 name="model.drive_mode" valueReference="66" description="Drive mode: 1 nominal speed, 2 drivetrain (mesh phase from the pinion angle)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="solver.method" valueReference="67" description="Integrator: 1 adaptive Dormand-Prince 5(4), 2 fixed-step RK4" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="solver.rel_tol" valueReference="68" description="Relative tolerance of the adaptive integrator" causality="parameter" variability="fixed" initial="exact" min="5e-324" max="0.9999999999999999" start="1e-7"/>
    <Float64 name="solver.abs_tol" valueReference="69" description="Absolute tolerance on displacements (angles and rates scaled from it); the importer&apos;s tolerance (fmi2SetupExperiment, fmi3EnterInitializationMode) sets it to tolerance x L_tol, L_tol = 2 x mesh.backlash0 but at most 10 x the mesh deflection under load plus STE and roughness (1e-4 m for the default pair)" causality="parameter" variability="fixed" declaredType="m" initial="exact" min="5e-324" max="1" start="1e-11"/>
    <Float64 name="solver.max_step" valueReference="70" description="Largest step of the adaptive integrator" causality="parameter" variability="fixed" declaredType="s" initial="exact" min="5e-324" max="1" start="5e-5"/>
    <Float64 name="solver.fixed_step" valueReference="71" description="Step of the fixed-step RK4 integrator" causality="parameter" variability="fixed" declaredType="s" initial="exact" min="5e-324" max="1" start="1e-6"/>
    <Float64 name="drive.torque" valueReference="72" description="Mean driving torque T_pm on the pinion" causality="input" variability="continuous" declaredType="N.m" min="-1e7" max="1e7" start="800"/>
    <Float64 name="load.torque" valueReference="73" description="Load torque T_g on the gear (opposes the driven rotation)" causality="input" variability="continuous" declaredType="N.m" min="-1e7" max="1e7" start="1250"/>
    <Float64 name="mesh.dte" valueReference="74" description="Dynamic transmission error delta = V.q - e(t) along the mesh normal" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="mesh.dte_rate" valueReference="75" description="Rate of the dynamic transmission error" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="mesh.force" valueReference="76" description="Normal mesh force F_m = k f(delta) + c_m d(delta)/dt" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="mesh.stiffness" valueReference="77" description="Time-varying mesh stiffness k(t)" causality="output" variability="continuous" declaredType="N/m_N/um"/>
    <Float64 name="mesh.ste" valueReference="78" description="Static transmission error e(t)" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="mesh.backlash" valueReference="79" description="Coast-side clearance b_c(t): b0 plus the coast flanks&apos; roughness gaps (half backlash of smooth flanks)" causality="output" variability="continuous" declaredType="m_um"/>
    <Int32 name="mesh.contact" valueReference="80" description="Contact state: 1 drive flank, 0 separated, -1 coast flank" causality="output" variability="discrete"/>
    <Float64 name="mesh.friction_coefficient" valueReference="81" description="Load-weighted mean friction coefficient mu" causality="output" variability="continuous"/>
    <Float64 name="mesh.friction_force" valueReference="82" description="Total friction force F_f = sum lambda_i mu_i F_i" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="mesh.contact_position" valueReference="83" description="Load-weighted contact position along the line of action from the pitch point" causality="output" variability="continuous" declaredType="m_mm"/>
    <Float64 name="mesh.phase" valueReference="84" description="Mesh phase in mesh cycles (fractional part)" causality="output" variability="continuous"/>
    <Float64 name="mesh.pair1.friction_coefficient" valueReference="85" description="Friction coefficient of the 1st tooth-pair slot" causality="output" variability="continuous"/>
    <Float64 name="mesh.pair2.friction_coefficient" valueReference="86" description="Friction coefficient of the 2nd tooth-pair slot" causality="output" variability="continuous"/>
    <Float64 name="mesh.pair3.friction_coefficient" valueReference="87" description="Friction coefficient of the 3rd tooth-pair slot" causality="output" variability="continuous"/>
    <Float64 name="pinion.x" valueReference="88" description="Radial displacement x (towards the mesh)" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="pinion.y" valueReference="89" description="Tangential displacement y" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="pinion.z" valueReference="90" description="Axial displacement z" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="pinion.theta" valueReference="91" description="Torsional vibratory displacement theta (nominal-speed mode) or absolute angle (drivetrain mode)" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="pinion.vx" valueReference="92" description="Radial velocity dx/dt" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="pinion.vy" valueReference="93" description="Tangential velocity dy/dt" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="pinion.vz" valueReference="94" description="Axial velocity dz/dt" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="pinion.theta_rate" valueReference="95" description="Rate of theta" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="pinion.speed" valueReference="96" description="Absolute shaft speed" causality="output" variability="continuous" declaredType="rad/s_rpm"/>
    <Float64 name="pinion.bearing_force_x" valueReference="97" description="Bearing force k_x x + c_x dx/dt" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="pinion.bearing_force_y" valueReference="98" description="Bearing force k_y y + c_y dy/dt" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="pinion.bearing_force_z" valueReference="99" description="Bearing force k_z z + c_z dz/dt" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="gear.x" valueReference="100" description="Radial displacement x (towards the mesh)" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="gear.y" valueReference="101" description="Tangential displacement y" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="gear.z" valueReference="102" description="Axial displacement z" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="gear.theta" valueReference="103" description="Torsional vibratory displacement theta (nominal-speed mode) or absolute angle (drivetrain mode)" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="gear.vx" valueReference="104" description="Radial velocity dx/dt" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="gear.vy" valueReference="105" description="Tangential velocity dy/dt" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="gear.vz" valueReference="106" description="Axial velocity dz/dt" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="gear.theta_rate" valueReference="107" description="Rate of theta" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="gear.speed" valueReference="108" description="Absolute shaft speed" causality="output" variability="continuous" declaredType="rad/s_rpm"/>
    <Float64 name="gear.bearing_force_x" valueReference="109" description="Bearing force k_x x + c_x dx/dt" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="gear.bearing_force_y" valueReference="110" description="Bearing force k_y y + c_y dy/dt" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="gear.bearing_force_z" valueReference="111" description="Bearing force k_z z + c_z dz/dt" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="drive.holding_torque" valueReference="112" description="Torque the speed-holding drive adds at the pinion in the nominal-speed mode (net torque imbalance, friction losses included; 0 in drivetrain mode)" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="mesh.deflection" valueReference="113" description="Elastic mesh deflection f(delta) that the stiffness multiplies: delta - delta_d in drive contact, delta - delta_c in coast contact, 0 in the dead zone" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="mesh.drive_threshold" valueReference="114" description="Drive threshold delta_d = b0: drive-flank contact for delta &gt; delta_d" causality="output" variability="continuous" declaredType="m_um"/>
    <Float64 name="mesh.coast_threshold" valueReference="115" description="Coast threshold delta_c = -(b_c + e_r), e_r the drive flanks&apos; roughness in the STE: coast-flank contact for delta &lt; delta_c" causality="output" variability="continuous" declaredType="m_um"/>
    <Int32 name="surface.contact_model" valueReference="116" description="Flank heights at the contacts: 1 line average over the contact lines (stiffness-weighted), 2 pointwise (the paper&apos;s e_n = Z_p(x) + Z_g(x) at the mid-face contact point of each pair, pairs weighted by pair stiffness)" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Int32 name="mesh.root_fillet" valueReference="117" description="Tooth root in the potential-energy stiffness: 1 straight cantilever of the base-circle width below the base circle, 2 rack-generated trochoid fillet below the form circle" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="state.pinion.x" valueReference="118" description="Pinion radial displacement x_p (towards the mesh)" causality="local" variability="continuous" declaredType="m_nominal1e-5" initial="calculated"/>
    <Float64 name="state.pinion.y" valueReference="119" description="Pinion tangential displacement y_p" causality="local" variability="continuous" declaredType="m_nominal1e-5" initial="calculated"/>
    <Float64 name="state.pinion.z" valueReference="120" description="Pinion axial displacement z_p" causality="local" variability="continuous" declaredType="m_nominal1e-5" initial="calculated"/>
    <Float64 name="state.pinion.theta" valueReference="121" description="Pinion rotation theta_p: vibratory (about the nominal rotation) in the nominal-speed mode, absolute in the drivetrain mode" causality="local" variability="continuous" declaredType="rad_nominal1e-4" initial="calculated"/>
    <Float64 name="state.gear.x" valueReference="122" description="Gear radial displacement x_g (towards the mesh)" causality="local" variability="continuous" declaredType="m_nominal1e-5" initial="calculated"/>
    <Float64 name="state.gear.y" valueReference="123" description="Gear tangential displacement y_g" causality="local" variability="continuous" declaredType="m_nominal1e-5" initial="calculated"/>
    <Float64 name="state.gear.z" valueReference="124" description="Gear axial displacement z_g" causality="local" variability="continuous" declaredType="m_nominal1e-5" initial="calculated"/>
    <Float64 name="state.gear.theta" valueReference="125" description="Gear rotation theta_g: vibratory in the nominal-speed mode, absolute in the drivetrain mode" causality="local" variability="continuous" declaredType="rad_nominal1e-4" initial="calculated"/>
    <Float64 name="state.pinion.vx" valueReference="126" description="Rate of x_p" causality="local" variability="continuous" declaredType="m/s_nominal0.1" initial="calculated"/>
    <Float64 name="state.pinion.vy" valueReference="127" description="Rate of y_p" causality="local" variability="continuous" declaredType="m/s_nominal0.1" initial="calculated"/>
    <Float64 name="state.pinion.vz" valueReference="128" description="Rate of z_p" causality="local" variability="continuous" declaredType="m/s_nominal0.1" initial="calculated"/>
    <Float64 name="state.pinion.omega" valueReference="129" description="Rate of theta_p (vibratory in the nominal-speed mode, the pinion speed in the drivetrain mode)" causality="local" variability="continuous" declaredType="rad/s_nominal1" initial="calculated"/>
    <Float64 name="state.gear.vx" valueReference="130" description="Rate of x_g" causality="local" variability="continuous" declaredType="m/s_nominal0.1" initial="calculated"/>
    <Float64 name="state.gear.vy" valueReference="131" description="Rate of y_g" causality="local" variability="continuous" declaredType="m/s_nominal0.1" initial="calculated"/>
    <Float64 name="state.gear.vz" valueReference="132" description="Rate of z_g" causality="local" variability="continuous" declaredType="m/s_nominal0.1" initial="calculated"/>
    <Float64 name="state.gear.omega" valueReference="133" description="Rate of theta_g (vibratory in the nominal-speed mode, the gear speed in the drivetrain mode)" causality="local" variability="continuous" declaredType="rad/s_nominal1" initial="calculated"/>
    <Float64 name="der(state.pinion.x)" valueReference="134" description="Time derivative of the state (its rate)" causality="local" variability="continuous" declaredType="m/s" initial="calculated" derivative="118"/>
    <Float64 name="der(state.pinion.y)" valueReference="135" description="Time derivative of the state (its rate)" causality="local" variability="continuous" declaredType="m/s" initial="calculated" derivative="119"/>
    <Float64 name="der(state.pinion.z)" valueReference="136" description="Time derivative of the state (its rate)" causality="local" variability="continuous" declaredType="m/s" initial="calculated" derivative="120"/>
    <Float64 name="der(state.pinion.theta)" valueReference="137" description="Time derivative of the state (its rate)" causality="local" variability="continuous" declaredType="rad/s" initial="calculated" derivative="121"/>
    <Float64 name="der(state.gear.x)" valueReference="138" description="Time derivative of the state (its rate)" causality="local" variability="continuous" declaredType="m/s" initial="calculated" derivative="122"/>
    <Float64 name="der(state.gear.y)" valueReference="139" description="Time derivative of the state (its rate)" causality="local" variability="continuous" declaredType="m/s" initial="calculated" derivative="123"/>
    <Float64 name="der(state.gear.z)" valueReference="140" description="Time derivative of the state (its rate)" causality="local" variability="continuous" declaredType="m/s" initial="calculated" derivative="124"/>
    <Float64 name="der(state.gear.theta)" valueReference="141" description="Time derivative of the state (its rate)" causality="local" variability="continuous" declaredType="rad/s" initial="calculated" derivative="125"/>
    <Float64 name="der(state.pinion.vx)" valueReference="142" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" declaredType="m/s2" initial="calculated" derivative="126"/>
    <Float64 name="der(state.pinion.vy)" valueReference="143" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" declaredType="m/s2" initial="calculated" derivative="127"/>
    <Float64 name="der(state.pinion.vz)" valueReference="144" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" declaredType="m/s2" initial="calculated" derivative="128"/>
    <Float64 name="der(state.pinion.omega)" valueReference="145" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" declaredType="rad/s2" initial="calculated" derivative="129"/>
    <Float64 name="der(state.gear.vx)" valueReference="146" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" declaredType="m/s2" initial="calculated" derivative="130"/>
    <Float64 name="der(state.gear.vy)" valueReference="147" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" declaredType="m/s2" initial="calculated" derivative="131"/>
    <Float64 name="der(state.gear.vz)" valueReference="148" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" declaredType="m/s2" initial="calculated" derivative="132"/>
    <Float64 name="der(state.gear.omega)" valueReference="149" description="Time derivative of the rate: the equations of motion M q&apos;&apos; = F(t, q, q&apos;)" causality="local" variability="continuous" declaredType="rad/s2" initial="calculated" derivative="133"/>
    <Float64 name="mesh.drive_indicator" valueReference="150" description="Event indicator delta - delta_d: the drive flanks come into contact where it becomes positive" causality="local" variability="continuous" declaredType="m" initial="calculated"/>
    <Float64 name="mesh.coast_indicator" valueReference="151" description="Event indicator delta - delta_c: the coast flanks come into contact where it becomes negative" causality="local" variability="continuous" declaredType="m" initial="calculated"/>
    <Float64 name="pinion.density" valueReference="152" description="Density rho of the pinion body, for its mass and inertia from the geometry (7850: steel; a hub or a share of the shaft lumped into the body raises it)" causality="parameter" variability="fixed" declaredType="kg/m3" initial="exact" min="500" max="1e5" start="7850"/>
    <Float64 name="gear.density" valueReference="153" description="Density rho of the gear body, for its mass and inertia from the geometry" causality="parameter" variability="fixed" declaredType="kg/m3" initial="exact" min="500" max="1e5" start="7850"/>
    <Float64 name="pinion.body_mass" valueReference="154" description="Pinion mass m_p in use: pinion.mass, or from the geometry where it is 0" causality="calculatedParameter" variability="fixed" declaredType="kg" initial="calculated"/>
    <Float64 name="pinion.body_inertia" valueReference="155" description="Pinion polar inertia J_p in use: pinion.inertia, or from the geometry where it is 0" causality="calculatedParameter" variability="fixed" declaredType="kg.m2" initial="calculated"/>
    <Float64 name="gear.body_mass" valueReference="156" description="Gear mass m_g in use: gear.mass, or from the geometry where it is 0" causality="calculatedParameter" variability="fixed" declaredType="kg" initial="calculated"/>
    <Float64 name="gear.body_inertia" valueReference="157" description="Gear polar inertia J_g in use: gear.inertia, or from the geometry where it is 0" causality="calculatedParameter" variability="fixed" declaredType="kg.m2" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="74" dependencies="118 119 120 121 122 123 124 125 158" dependenciesKind="fixed fixed fixed dependent fixed fixed fixed fixed dependent"/>
    <Output valueReference="75" dependencies="121 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent fixed fixed fixed dependent fixed fixed fixed fixed dependent"/>
    <Output valueReference="76" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="77" dependencies="121 158" dependenciesKind="dependent dependent"/>
    <Output valueReference="78" dependencies="121 158" dependenciesKind="dependent dependent"/>
    <Output valueReference="79" dependencies="121 158" dependenciesKind="dependent dependent"/>
    <Output valueReference="80" dependencies="118 119 120 121 122 123 124 125 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="81" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="82" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="83" dependencies="121 158" dependenciesKind="dependent dependent"/>
    <Output valueReference="84" dependencies="121 158" dependenciesKind="dependent dependent"/>
    <Output valueReference="85" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="86" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="87" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="88" dependencies="118" dependenciesKind="constant"/>
    <Output valueReference="89" dependencies="119" dependenciesKind="constant"/>
    <Output valueReference="90" dependencies="120" dependenciesKind="constant"/>
    <Output valueReference="91" dependencies="121" dependenciesKind="constant"/>
    <Output valueReference="92" dependencies="126" dependenciesKind="constant"/>
    <Output valueReference="93" dependencies="127" dependenciesKind="constant"/>
    <Output valueReference="94" dependencies="128" dependenciesKind="constant"/>
    <Output valueReference="95" dependencies="129" dependenciesKind="constant"/>
    <Output valueReference="96" dependencies="129" dependenciesKind="constant"/>
    <Output valueReference="97" dependencies="118 126" dependenciesKind="fixed fixed"/>
    <Output valueReference="98" dependencies="119 127" dependenciesKind="fixed fixed"/>
    <Output valueReference="99" dependencies="120 128" dependenciesKind="fixed fixed"/>
    <Output valueReference="100" dependencies="122" dependenciesKind="constant"/>
    <Output valueReference="101" dependencies="123" dependenciesKind="constant"/>
    <Output valueReference="102" dependencies="124" dependenciesKind="constant"/>
    <Output valueReference="103" dependencies="125" dependenciesKind="constant"/>
    <Output valueReference="104" dependencies="130" dependenciesKind="constant"/>
    <Output valueReference="105" dependencies="131" dependenciesKind="constant"/>
    <Output valueReference="106" dependencies="132" dependenciesKind="constant"/>
    <Output valueReference="107" dependencies="133" dependenciesKind="constant"/>
    <Output valueReference="108" dependencies="133" dependenciesKind="constant"/>
    <Output valueReference="109" dependencies="122 130" dependenciesKind="fixed fixed"/>
    <Output valueReference="110" dependencies="123 131" dependenciesKind="fixed fixed"/>
    <Output valueReference="111" dependencies="124 132" dependenciesKind="fixed fixed"/>
    <Output valueReference="112" dependencies="72 73 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="113" dependencies="118 119 120 121 122 123 124 125 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="114" dependencies="" dependenciesKind=""/>
    <Output valueReference="115" dependencies="121 158" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="134" dependencies="126" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="135" dependencies="127" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="136" dependencies="128" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="137" dependencies="129" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="138" dependencies="130" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="139" dependencies="131" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="140" dependencies="132" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="141" dependencies="133" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="142" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="143" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="144" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="145" dependencies="72 73 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="146" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="147" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="148" dependencies="118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="149" dependencies="72 73 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 158" dependenciesKind="fixed fixed dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="74" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="75" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="76" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="77" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="78" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="79" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="80" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="81" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="82" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="83" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="84" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="85" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="86" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="87" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="88" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="89" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="90" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="91" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="92" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="93" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="94" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="95" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="96" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="97" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="98" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="99" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="100" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="101" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="102" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="103" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="104" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="105" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="106" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="107" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="108" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="109" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="110" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="111" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="112" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="113" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="114" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="115" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 116 117 152 153 158"/>
    <InitialUnknown valueReference="118" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="119" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="120" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="121" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="122" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="123" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="124" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="125" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="126" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="127" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="128" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="129" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="130" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="131" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="132" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="133" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="134" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="135" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="136" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="137" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="138" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="139" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="140" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="141" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="142" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="143" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="144" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="145" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="146" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="147" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="148" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="149" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 116 117 152 153 158"/>
    <InitialUnknown valueReference="154" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="155" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="156" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <InitialUnknown valueReference="157" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 116 117 152 153 158"/>
    <EventIndicator valueReference="150"/>
    <EventIndicator valueReference="151"/>
  </ModelStructure>
</fmiModelDescription>
