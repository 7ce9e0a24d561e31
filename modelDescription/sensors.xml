<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="sensors" guid="{c9cdd09e-8165-ab73-001c-dcb84e53ab6a}" description="Sensors of the cargo airship's flight computer: barometric and GNSS altitude, GNSS climb rate, AHRS attitude, gyro rates, vertical accelerometer, tank levels, cargo load cell, pump tachometer, valve position feedback, air data and lifting-gas temperature, each with its own update rate, lag, latency, noise, bias and resolution; ideal = true passes the truth through unchanged." generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="sensors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1201.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="ideal" valueReference="0" description="Ideal sensors: every reading is its truth input, unchanged, at every step" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="seed" valueReference="1" description="Seed of all sensor noise (each channel draws from its own stream of it)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="baro_update_period" valueReference="2" description="Barometer (MS5611 class) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.02" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="baro_lag_time_constant" valueReference="3" description="Barometer first-order lag time constant (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="baro_noise" valueReference="4" description="Barometric altitude white noise, standard deviation per sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2" min="0.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="baro_bias" valueReference="5" description="Barometric altitude turn-on bias, standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="baro_bias_random_walk" valueReference="6" description="Barometric altitude bias random walk, spread after 1 s (m/sqrt(s); 0.02 is 1.2 m after an hour)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.02" min="0.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="gnss_update_period" valueReference="7" description="GNSS receiver (single-frequency, u-blox M8 class) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="gnss_latency" valueReference="8" description="GNSS latency from the measurement epoch to the output" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.15" min="0.0"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="gnss_altitude_noise" valueReference="9" description="GNSS altitude white noise, standard deviation per fix" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="gnss_climb_rate_noise" valueReference="10" description="GNSS climb-rate white noise, standard deviation per fix" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.08" min="0.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="gnss_velocity_noise" valueReference="11" description="GNSS horizontal velocity white noise, standard deviation per fix and axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.05" min="0.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="imu_update_period" valueReference="12" description="IMU/AHRS (MEMS, Xsens MTi-600 / VectorNav VN-100 class) update period of attitude, rates and acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="ahrs_attitude_noise" valueReference="13" description="AHRS roll and pitch white noise, standard deviation per sample (0.1 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0017453292519943296" min="0.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="ahrs_attitude_bias" valueReference="14" description="AHRS roll and pitch turn-on bias, standard deviation (0.2 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.003490658503988659" min="0.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="gyro_angle_random_walk" valueReference="15" description="Gyro angle random walk, integrated-rate spread after 1 s (rad/sqrt(s); 0.3 deg/sqrt(h)); per sample sigma = ARW/sqrt(imu_update_period)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="8.726646259971648e-5" min="0.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="gyro_bias" valueReference="16" description="Gyro turn-on bias, standard deviation (3 deg/h)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="1.454441043328608e-5" min="0.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="gyro_bias_random_walk" valueReference="17" description="Gyro bias random walk, spread after 1 s (rad/s/sqrt(s); 3 deg/h per sqrt(h))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="2.42406840554768e-7" min="0.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="accelerometer_velocity_random_walk" valueReference="18" description="Accelerometer velocity random walk, spread of the integrated acceleration after 1 s (m/s/sqrt(s); 1e-3 m/s2 per sample at 50 Hz); per sample sigma = VRW/sqrt(imu_update_period)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0001414213562373095" min="0.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="accelerometer_bias" valueReference="19" description="Vertical accelerometer turn-on bias, standard deviation (1 mg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.00980665" min="0.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="accelerometer_bias_random_walk" valueReference="20" description="Vertical accelerometer bias random walk, spread after 1 s (m/s2/sqrt(s))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="1e-5" min="0.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="tank_level_update_period" valueReference="21" description="Tank level transmitters (hydrostatic, 0.1 % FS class) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="tank_level_full_scale" valueReference="22" description="Tank level measuring range (readings limited to 0..full scale)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.2" min="0.0"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="tank_level_noise_fraction" valueReference="23" description="Tank level white noise, standard deviation per sample as a fraction of full scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.001" min="0.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="tank_level_quantum" valueReference="24" description="Tank level resolution (0: not quantised)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0003" min="0.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="load_cell_update_period" valueReference="25" description="Cargo load cell (strain gauge, OIML R60 C3 class) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.02" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="load_cell_full_scale" valueReference="26" description="Load cell measuring range (readings limited to -full scale..full scale)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" displayUnit="kN" start="20000.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="load_cell_noise_fraction" valueReference="27" description="Load cell white noise, standard deviation per sample as a fraction of full scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0003" min="0.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="pump_speed_update_period" valueReference="28" description="Pump tachometer update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="pump_speed_noise" valueReference="29" description="Pump tachometer white noise, standard deviation per sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="pump_speed_quantum" valueReference="30" description="Pump tachometer resolution (0.1 rpm; 0: not quantised)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="0.010471975511965976" min="0.0"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="intake_flow_update_period" valueReference="31" description="Intake flow meter (electromagnetic, in the pump line) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="intake_flow_lag_time_constant" valueReference="32" description="Intake flow meter damping (first-order lag time constant; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2" min="0.0"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="intake_flow_noise" valueReference="33" description="Intake flow meter white noise, standard deviation per sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/s" start="2e-5" min="0.0"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="intake_flow_bias" valueReference="34" description="Intake flow meter zero offset, standard deviation (turn-on)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/s" start="3e-5" min="0.0"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="valve_position_update_period" valueReference="35" description="Valve position feedback (potentiometer, 10-bit) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="valve_position_noise" valueReference="36" description="Valve position white noise, standard deviation per sample (readings limited to 0..1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.002" min="0.0"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="valve_position_quantum" valueReference="37" description="Valve position resolution (1/1024; 0: not quantised)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0009765625" min="0.0"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="static_pressure_update_period" valueReference="38" description="Static pressure sensor (air data, 0.1 hPa class) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.1" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="static_pressure_noise" valueReference="39" description="Static pressure white noise, standard deviation per sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="2.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="static_pressure_bias" valueReference="40" description="Static pressure turn-on bias, standard deviation (0.1 hPa)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="10.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="static_pressure_quantum" valueReference="41" description="Static pressure resolution (0.01 hPa; 0: not quantised)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="outside_air_temperature_update_period" valueReference="42" description="Outside air temperature probe (Pt100 IEC 60751 class A, shielded) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="outside_air_temperature_lag_time_constant" valueReference="43" description="Outside air temperature probe lag time constant (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="5.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="outside_air_temperature_noise" valueReference="44" description="Outside air temperature white noise, standard deviation per sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="0.05" min="0.0"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="outside_air_temperature_bias" valueReference="45" description="Outside air temperature turn-on bias, standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="0.3" min="0.0"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="lifting_gas_temperature_update_period" valueReference="46" description="Lifting-gas temperature (envelope thermistors) update period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0" min="0.0001"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="lifting_gas_temperature_lag_time_constant" valueReference="47" description="Lifting-gas temperature lag time constant (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0" min="0.0"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="lifting_gas_temperature_noise" valueReference="48" description="Lifting-gas temperature white noise, standard deviation per sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="lifting_gas_temperature_bias" valueReference="49" description="Lifting-gas temperature turn-on bias, standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" start="0.5" min="0.0"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="altitude" valueReference="50" description="True altitude of O_b (airship altitude)" causality="input" variability="continuous">
      <Real unit="m" start="50.0"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="vertical_speed" valueReference="51" description="True climb rate dh/dt, up positive (airship vertical_speed)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="roll" valueReference="52" description="True roll angle phi" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="pitch" valueReference="53" description="True pitch angle theta" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="p" valueReference="54" description="True roll rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="q" valueReference="55" description="True pitch rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="r" valueReference="56" description="True yaw rate" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="u" valueReference="57" description="True body velocity u (forward)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="v" valueReference="58" description="True body velocity v (right)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="w" valueReference="59" description="True body velocity w (down)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="u_dot" valueReference="60" description="Body-frame derivative of u" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="v_dot" valueReference="61" description="Body-frame derivative of v" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="w_dot" valueReference="62" description="Body-frame derivative of w" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="air_pressure" valueReference="63" description="True ambient static pressure (start: ISA at 50 m)" causality="input" variability="continuous">
      <Real unit="Pa" start="100725.77656192872"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="air_temperature" valueReference="64" description="True ambient temperature (start: ISA at 50 m)" causality="input" variability="continuous">
      <Real unit="K" start="287.825"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="gas_temperature" valueReference="65" description="True lifting-gas temperature (the plant keeps the gas at ambient temperature)" causality="input" variability="continuous">
      <Real unit="K" start="287.825"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="cargo_connection_force" valueReference="66" description="True load-cell force of the cargo connection, tension positive (start: the 996.581 kg cargo at rest)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" start="9773.12106365"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="level_front" valueReference="67" description="True front tank water level" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="level_middle" valueReference="68" description="True middle tank water level" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="level_rear" valueReference="69" description="True rear tank water level" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="pump_speed" valueReference="70" description="True pump speed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="pump_flow" valueReference="71" description="True intake flow through the pump line (sbs pump_flow)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/s" start="0.0"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="valve_front" valueReference="72" description="True front drain valve opening" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="valve_middle" valueReference="73" description="True middle drain valve opening" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="valve_rear" valueReference="74" description="True rear drain valve opening" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="baro_altitude" valueReference="75" description="Barometric altitude (MEMS barometer: lag, bias random walk, noise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="gnss_altitude" valueReference="76" description="GNSS altitude (5 Hz fixes, latency, noise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="gnss_climb_rate" valueReference="77" description="GNSS climb rate, up positive (5 Hz fixes, latency, noise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="gnss_velocity_forward" valueReference="78" description="GNSS horizontal ground velocity along the heading (5 Hz fixes, latency, noise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="gnss_velocity_right" valueReference="79" description="GNSS horizontal ground velocity to the right of the heading (5 Hz fixes, latency, noise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="ahrs_roll" valueReference="80" description="AHRS roll angle (noise, turn-on bias)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="ahrs_pitch" valueReference="81" description="AHRS pitch angle (noise, turn-on bias)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="gyro_p" valueReference="82" description="Gyro roll rate (angle random walk, bias random walk)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="gyro_q" valueReference="83" description="Gyro pitch rate (angle random walk, bias random walk)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="gyro_r" valueReference="84" description="Gyro yaw rate (angle random walk, bias random walk)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="vertical_acceleration" valueReference="85" description="Vertical acceleration of O_b, gravity removed, up positive (velocity random walk, bias random walk)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="tank_level_front" valueReference="86" description="Front tank level (noise, resolution, 0..full scale)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="tank_level_middle" valueReference="87" description="Middle tank level (noise, resolution, 0..full scale)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="tank_level_rear" valueReference="88" description="Rear tank level (noise, resolution, 0..full scale)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="load_cell_force" valueReference="89" description="Cargo load-cell force, tension positive (noise, -full scale..full scale)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="pump_speed_measured" valueReference="90" description="Pump speed from the tachometer (noise, resolution, not negative)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="intake_flow" valueReference="91" description="Intake flow from the flow meter in the pump line (lag, noise, zero offset, not negative)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/s"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="valve_front_position" valueReference="92" description="Front drain valve position feedback (noise, resolution, 0..1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="valve_middle_position" valueReference="93" description="Middle drain valve position feedback (noise, resolution, 0..1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="valve_rear_position" valueReference="94" description="Rear drain valve position feedback (noise, resolution, 0..1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="static_pressure" valueReference="95" description="Ambient static pressure (noise, turn-on bias, resolution)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="outside_air_temperature" valueReference="96" description="Outside air temperature (lag, noise, turn-on bias)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="lifting_gas_temperature" valueReference="97" description="Lifting-gas temperature (lag, noise, turn-on bias)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 52"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 53 54 58 59 60"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 53 59 60"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 53"/>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 54"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 55"/>
      <Unknown index="84" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 56"/>
      <Unknown index="85" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 57"/>
      <Unknown index="86" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 53 54 55 56 57 58 59 60 61 62 63"/>
      <Unknown index="87" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 68"/>
      <Unknown index="88" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 69"/>
      <Unknown index="89" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 70"/>
      <Unknown index="90" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 67"/>
      <Unknown index="91" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 71"/>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 72"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 73"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 74"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 75"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 64"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 65"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 66"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
