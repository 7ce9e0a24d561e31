<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="controller_frozen" guid="{41d3624f-13a3-7aa7-44cb-14f504d27af6}" description="Frozen-inertia mission controller of the cargo airship (paper Algorithm 1, fair ablation): identical to controller_vpa except that the inverse dynamics uses I_yy = 6.674e5 kg m2 and no inertia-rate term. 50 Hz." generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="controller_frozen" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg.m2/s">
      <BaseUnit kg="1" m="2" s="-1"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/s" factor="1000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, with the reason"/>
    <Category name="logInfo" description="Informational messages of the model (only with debug logging on)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1201.0" stepSize="0.02"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="pump_max_head" valueReference="0" description="Pump shut-off head at rated speed H0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="120.0" min="0.1" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="pump_rated_head" valueReference="1" description="Pump head at rated flow and speed H_R (&lt; H0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="110.0" min="0.1" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="pump_rated_flow" valueReference="2" description="Pump rated flow Q_R, also the delivery cap" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/s" start="0.02" min="1e-6" max="10.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="pump_rated_speed" valueReference="3" description="Pump rated speed N_R (1450 rpm), also the top of the speed range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="151.84364492350667" min="0.1" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="pipe_length" valueReference="4" description="Suction pipe length L; the pipe hangs from the middle tank, its end must be in the sea" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="50.0" min="0.1" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="pipe_diameter" valueReference="5" description="Suction pipe inner diameter D" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2" min="0.001" max="10.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="pipe_friction_factor" valueReference="6" description="Darcy friction factor f of the suction pipe" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="discharge_coefficient" valueReference="7" description="Drain valve discharge coefficient C_d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.62" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="valve_area" valueReference="8" description="Drain valve area A_v, fully open" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.012" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="tank_floor_area" valueReference="9" description="Tank floor area A_w (level h = V / A_w)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.5" min="0.001" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="tank_front_x" valueReference="10" description="Front tank reference point x (body FRD from O_b; the front drain's lever arm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="tank_front_y" valueReference="11" description="Front tank reference point y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-50.0" max="50.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="tank_front_z" valueReference="12" description="Front tank reference point z (floor, where the water is lumped; positive down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2" min="-50.0" max="50.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="tank_front_capacity" valueReference="13" description="Front tank capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" start="0.3" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="tank_middle_x" valueReference="14" description="Middle tank reference point x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="tank_middle_y" valueReference="15" description="Middle tank reference point y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-50.0" max="50.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="tank_middle_z" valueReference="16" description="Middle tank reference point z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4" min="-50.0" max="50.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="tank_middle_capacity" valueReference="17" description="Middle tank capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" start="0.6" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="tank_rear_x" valueReference="18" description="Rear tank reference point x (the rear drain's lever arm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-10.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="tank_rear_y" valueReference="19" description="Rear tank reference point y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-50.0" max="50.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="tank_rear_z" valueReference="20" description="Rear tank reference point z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2" min="-50.0" max="50.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="tank_rear_capacity" valueReference="21" description="Rear tank capacity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" start="0.3" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="sample_period" valueReference="22" description="Control sample period T; the law runs at start + k T" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.02" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="structural_mass" valueReference="23" description="Design data: structural mass m_o of the empty ship" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1383.31" min="0.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="structure_cg_x" valueReference="24" description="Design data: structure CG x in body axes (forward)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="structure_cg_z" valueReference="25" description="Design data: structure CG z in body axes (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="structure_ixx" valueReference="26" description="Design data: structure roll inertia about its own CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="150000.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="structure_iyy" valueReference="27" description="Design data: structure pitch inertia about its own CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="628000.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="structure_izz" valueReference="28" description="Design data: structure yaw inertia about its own CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="628000.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="cargo_design_mass" valueReference="29" description="Design data: cargo design mass (the load cell's reading is kept within 0 .. this)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="996.581" min="0.0"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="cargo_x" valueReference="30" description="Design data: cargo attachment x in body axes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="cargo_z" valueReference="31" description="Design data: cargo attachment z in body axes (down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="helium_mass" valueReference="32" description="Design data: helium mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="380.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="envelope_volume" valueReference="33" description="Design data: envelope volume V (displaced air rho V)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" start="2383.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="ballonet_volume" valueReference="34" description="Design data: ballonet volume V_b (145 kg of air at 50 m in the standard atmosphere)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" start="118.70034112543131" min="0.0"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="envelope_overpressure" valueReference="35" description="Design data: ballonet air overpressure over ambient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="200.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="weigh_off_heaviness" valueReference="36" description="Static heaviness at the start from the pre-flight weigh-off, positive heavy (start: the nominal ship's, the airship FMU's static_heaviness at its nominal start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="-0.3261696286822371" min="-1000.0" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="baro_altitude" valueReference="37" description="Barometric altitude (sensors)" causality="input" variability="continuous">
      <Real unit="m" start="50.0"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="gnss_altitude" valueReference="38" description="GNSS altitude (sensors)" causality="input" variability="continuous">
      <Real unit="m" start="50.0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="gnss_climb_rate" valueReference="39" description="GNSS climb rate dh/dt, positive up (sensors)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="vertical_acceleration" valueReference="40" description="Vertical acceleration, up positive, gravity removed (sensors, accelerometer)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="gnss_velocity_forward" valueReference="41" description="GNSS horizontal ground velocity along the heading (sensors)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="gnss_velocity_right" valueReference="42" description="GNSS horizontal ground velocity to the right of the heading (sensors)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="ahrs_roll" valueReference="43" description="AHRS roll angle phi (sensors)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="ahrs_pitch" valueReference="44" description="AHRS pitch angle theta, positive nose up (sensors)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="gyro_p" valueReference="45" description="Gyro body roll rate p (sensors)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="gyro_q" valueReference="46" description="Gyro body pitch rate q, positive nose up (sensors)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="gyro_r" valueReference="47" description="Gyro body yaw rate r (sensors)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="tank_level_front" valueReference="48" description="Front tank water level (sensors)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="tank_level_middle" valueReference="49" description="Middle tank water level (sensors)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="tank_level_rear" valueReference="50" description="Rear tank water level (sensors)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="load_cell_force" valueReference="51" description="Cargo load-cell force, positive while the cargo hangs on it (sensors)" causality="input" variability="continuous">
      <Real unit="N" start="9773.12106365"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="pump_speed_measured" valueReference="52" description="Pump speed, tachometer (sensors)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="intake_flow" valueReference="53" description="Intake flow in the pump line, flow meter (sensors)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="valve_front_position" valueReference="54" description="Front drain-valve position feedback, 0..1 (sensors)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="valve_middle_position" valueReference="55" description="Middle drain-valve position feedback, 0..1 (sensors)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="valve_rear_position" valueReference="56" description="Rear drain-valve position feedback, 0..1 (sensors)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="static_pressure" valueReference="57" description="Ambient static pressure (sensors)" causality="input" variability="continuous">
      <Real unit="Pa" start="100725.77656192872"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="outside_air_temperature" valueReference="58" description="Outside-air temperature (sensors)" causality="input" variability="continuous">
      <Real unit="K" start="287.825"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="lifting_gas_temperature" valueReference="59" description="Lifting-gas temperature, envelope thermistors (sensors)" causality="input" variability="continuous">
      <Real unit="K" start="287.825"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="pump_speed_cmd" valueReference="60" description="Pump speed command (to sbs pump_speed_cmd), 0..pump_rated_speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="valve_front_cmd" valueReference="61" description="Front drain-valve opening command (to sbs valve_front_cmd), 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="valve_middle_cmd" valueReference="62" description="Middle drain-valve opening command (to sbs valve_middle_cmd), 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="valve_rear_cmd" valueReference="63" description="Rear drain-valve opening command (to sbs valve_rear_cmd), 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="fill_split" valueReference="64" description="Share of the side-tank fill going to the front tank (to sbs fill_split), 0..1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="cargo_release" valueReference="65" description="Cargo release command (to airship), latched true from the start of phase 2" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="mission_phase" valueReference="66" description="Mission phase: 1 DESCENT, 2 BALANCE, 3 TRIM, 4 CLIMB" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="phase_time" valueReference="67" description="Time since the current phase began" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="ballast_flow_request" valueReference="68" description="Net ballast flow the vertical channel asks for (positive intake, negative drainage)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/s"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="pitch_moment_request" valueReference="69" description="Pitch moment request M_y,req of the inverse dynamics (phase 4, else 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="drain_front_request" valueReference="70" description="Allocated front drain flow (phase 4, else 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/s"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="drain_rear_request" valueReference="71" description="Allocated rear drain flow (phase 4, else 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/s"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="achieved_drain_flow" valueReference="72" description="Total drain flow achieved by the allocation, first row of A Q" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/s"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="achieved_pitch_moment" valueReference="73" description="Pitch moment achieved by the allocation, second row of A Q" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="allocation_residual" valueReference="74" description="Weighted allocation residual ||W (A Q - w_req)|| (phase 4, else 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="allocation_saturated" valueReference="75" description="Some drain flow is held by a bound the allocation optimum presses against" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="valve_capacity_saturated" valueReference="76" description="Some drain would need more than its fully open valve delivers" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="input_fault" valueReference="77" description="The inputs of the last sample were rejected; the safe command (pump stopped, valves shut) is out" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="altitude_estimate" valueReference="78" description="Estimated altitude: barometric, its bias removed against the GNSS, filtered with the accelerometer" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="climb_rate_estimate" valueReference="79" description="Estimated climb rate dh/dt, positive up: the baro/accelerometer filter's" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="pitch_rate_estimate" valueReference="80" description="Estimated body pitch rate q: the gyro's, low-passed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="heaviness_estimate" valueReference="81" description="Estimated static heaviness: air-data buoyancy model corrected by the vertical observer (positive = heavy)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="mass_estimate" valueReference="82" description="Estimated total mass: design data plus measured water and cargo" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="cg_x_estimate" valueReference="83" description="Estimated CG x from O_b, body axes" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="cg_z_estimate" valueReference="84" description="Estimated CG z from O_b, body axes (down)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="inertia_yy_estimate" valueReference="85" description="Estimated I_yy about O_b" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="inertia_yy_rate_estimate" valueReference="86" description="Estimated dI_yy/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="pitch_moment_estimate" valueReference="87" description="Observed persisting pitching moment about O_b besides gravity (nose up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="ballast_plan_status" valueReference="88" description="Ballast plan of the cargo transfer, made on entering BALANCE from the weighed cargo: 0 not made yet, 1 feasible, 2 the water exceeds the tanks, 3 the climb's trim is out of reach (ballast_plan.rs)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="planned_hover_water" valueReference="89" description="Planned water after the transfer, neutral at the hover" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="planned_end_water" valueReference="90" description="Planned water at the end of the climb, neutral at 167 m and 12 deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
