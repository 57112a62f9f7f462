<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Rocket3DOF" instantiationToken="{109819a2-6188-aa75-95cd-2a8ba280d612}" description="3-DOF point-mass sounding rocket over a flat, non-rotating Earth with an ISA 1976 atmosphere; thrust from a Fourier series, a table or an input (Abdulkerim 2022)" version="0.1.0" generationTool="rocket3dof 0.1.0 (Rust, quick-xml)" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Rocket3DOF" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Rocket3DOF" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
    </Unit>
    <Unit name="1/N">
      <BaseUnit kg="-1" m="-1" s="2"/>
    </Unit>
    <Unit name="1/m2">
      <BaseUnit m="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m2" unit="m2"/>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="m_per_s" unit="m/s"/>
    <Float64Type name="m_per_s2" unit="m/s2"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N_s" unit="N.s"/>
    <Float64Type name="Pa" unit="Pa"/>
    <Float64Type name="kg_per_m3" unit="kg/m3"/>
    <Float64Type name="kg_per_s" unit="kg/s"/>
    <Float64Type name="rad" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad_per_s" unit="rad/s"/>
    <Float64Type name="m_per_N" unit="m/N"/>
    <Float64Type name="1_per_N" unit="1/N"/>
    <Float64Type name="1_per_m2" unit="1/m2"/>
    <EnumerationType name="ThrustModel">
      <Item name="fourier" value="1" description="Fourier series a0 + sum a[i] cos(i omega t) + b[i] sin(i omega t) (paper eq. 2.1)"/>
      <Item name="table" value="2" description="linear interpolation of table_t, table_F; zero outside the table"/>
      <Item name="input" value="3" description="the input F_in"/>
    </EnumerationType>
    <EnumerationType name="DragModel">
      <Item name="constant" value="1" description="the constant CD"/>
      <Item name="mach_table" value="2" description="CD interpolated linearly in the Mach number over cd_table_mach, cd_table_cd; constant beyond the ends"/>
    </EnumerationType>
    <EnumerationType name="AfterImpact">
      <Item name="end" value="1" description="the flight ends at ground impact"/>
      <Item name="rest" value="2" description="the vehicle rests at its impact point: time goes on, the outputs stay those of the impact, landed is true (end_at_apogee still ends the flight at apogee)"/>
    </EnumerationType>
    <EnumerationType name="ChuteTrigger">
      <Item name="apogee" value="1" description="the apogee"/>
      <Item name="altitude" value="2" description="descending through chute_altitude above the pad"/>
      <Item name="burnout" value="3" description="the end of the burn (flame-out or t_burn, whichever is first); with chute_delay, the ejection charge of a motor"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="errors: refused calls and values, with the reason"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logEvents" description="flight events: lift-off, rail exit, flame-out, apogee, impact"/>
    <Category name="logCalls" description="every FMI call (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="150" tolerance="1e-8" stepSize="0.05"/>
  <ModelVariables>
    <Float64 name="time" valueReference="100000" description="simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="m0" valueReference="0" description="lift-off mass (with propellant)" causality="parameter" variability="fixed" initial="exact" declaredType="kg" start="34.68" min="0" max="10000000"/>
    <Float64 name="m_fuel" valueReference="1" description="propellant mass; must be less than m0" causality="parameter" variability="tunable" initial="exact" declaredType="kg" start="10.84" min="0" max="10000000"/>
    <Float64 name="Isp" valueReference="2" description="specific impulse; mdot = F / (g0 Isp)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="196.5" min="0" max="100000"/>
    <Float64 name="t_burn" valueReference="3" description="burn window: thrust acts for 0 &lt;= t &lt; t_burn while propellant remains" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="6.16" min="0" max="100000"/>
    <Float64 name="S_ref" valueReference="4" description="aerodynamic reference area" causality="parameter" variability="tunable" initial="exact" declaredType="m2" start="0.01348" min="0" max="1000"/>
    <Float64 name="d" valueReference="5" description="body diameter (skin-friction wetted area pi d L)" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0.131" min="0" max="1000"/>
    <Float64 name="L" valueReference="6" description="body length (skin-friction Reynolds number)" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="3" min="0" max="1000"/>
    <Float64 name="CD" valueReference="7" description="drag coefficient, D = q S_ref CD" causality="parameter" variability="tunable" initial="exact" start="0.24059" min="0" max="1000"/>
    <Float64 name="CL" valueReference="8" description="lift coefficient, L = q S_ref CL" causality="parameter" variability="tunable" initial="exact" start="0" min="-1000" max="1000"/>
    <Float64 name="alpha_T" valueReference="9" description="thrust angle to the velocity vector" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0" min="-1.5707963267948966" max="1.5707963267948966"/>
    <Float64 name="g" valueReference="10" description="gravity (constant)" causality="parameter" variability="tunable" initial="exact" declaredType="m_per_s2" start="9.81" min="0" max="1000"/>
    <Float64 name="g0" valueReference="393" description="standard gravity of the specific impulse: exhaust velocity g0 Isp, mdot = F / (g0 Isp) (the paper&apos;s 9.81; not the flight&apos;s g)" causality="parameter" variability="tunable" initial="exact" declaredType="m_per_s2" start="9.81" min="0" max="1000"/>
    <Float64 name="gamma0" valueReference="11" description="launch flight-path angle" causality="parameter" variability="fixed" initial="exact" declaredType="rad" start="1.5706217938696971" min="0" max="3.141592653589793"/>
    <Float64 name="V0" valueReference="12" description="speed at lift-off (the paper&apos;s small start value)" causality="parameter" variability="fixed" initial="exact" declaredType="m_per_s" start="0.001" min="0" max="10000"/>
    <Float64 name="rail_length" valueReference="13" description="launch rail length; 0 for none" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0" min="0" max="10000"/>
    <Boolean name="skin_friction" valueReference="14" description="add skin-friction drag (paper eq. 2.8 to 2.10)" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Boolean name="geopotential" valueReference="15" description="convert geometric altitude to geopotential before the ISA (as JSBSim); false: altitude enters the ISA as geopotential (as MATLAB atmosisa)" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Boolean name="end_at_apogee" valueReference="16" description="end the flight at apogee, as at ground impact" causality="parameter" variability="tunable" initial="exact" start="false"/>
    <Float64 name="rel_tol" valueReference="17" description="integrator relative tolerance when the host&apos;s experiment defines none" causality="parameter" variability="tunable" initial="exact" start="1e-8" min="1e-14" max="0.01"/>
    <Enumeration name="thrust_model" valueReference="18" description="how the thrust is given" causality="parameter" variability="fixed" initial="exact" declaredType="ThrustModel" start="1"/>
    <Float64 name="a0" valueReference="19" description="Fourier constant term (default: the neutral thrust m_fuel g0 Isp / t_burn of Table 1)" causality="parameter" variability="tunable" initial="exact" declaredType="N" start="3392.189707792208" min="-1e9" max="1e9"/>
    <Float64 name="a" valueReference="20" description="Fourier cosine coefficient of harmonic k (k = 1..12)" causality="parameter" variability="tunable" initial="exact" declaredType="N" start="0 0 0 0 0 0 0 0 0 0 0 0" min="-1e9" max="1e9">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="b" valueReference="32" description="Fourier sine coefficient of harmonic k (k = 1..12)" causality="parameter" variability="tunable" initial="exact" declaredType="N" start="0 0 0 0 0 0 0 0 0 0 0 0" min="-1e9" max="1e9">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="omega" valueReference="44" description="Fourier fundamental frequency (default 2 pi / t_burn of Table 1)" causality="parameter" variability="tunable" initial="exact" declaredType="rad_per_s" start="1.0199976148018808" min="0" max="1000000"/>
    <Int32 name="table_n" valueReference="45" description="number of thrust table points in use" causality="parameter" variability="tunable" initial="exact" start="2" min="2" max="64"/>
    <Float64 name="table_t" valueReference="46" description="thrust table time k; increasing over the first table_n points (k = 1..64)" causality="parameter" variability="tunable" initial="exact" declaredType="s" start="0 6.16 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0" min="0" max="100000">
      <Dimension start="64"/>
    </Float64>
    <Float64 name="table_F" valueReference="110" description="thrust table value k (k = 1..64)" causality="parameter" variability="tunable" initial="exact" declaredType="N" start="3392.189707792208 3392.189707792208 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0" min="0" max="1e9">
      <Dimension start="64"/>
    </Float64>
    <Enumeration name="drag_model" valueReference="174" description="how the drag coefficient is given" causality="parameter" variability="fixed" initial="exact" declaredType="DragModel" start="1"/>
    <Int32 name="cd_table_n" valueReference="175" description="number of CD(Mach) table points in use for drag_model = mach_table" causality="parameter" variability="tunable" initial="exact" start="2" min="2" max="32"/>
    <Float64 name="cd_table_mach" valueReference="176" description="CD table Mach number k (of the air-relative speed); strictly increasing over the first cd_table_n points (k = 1..32)" causality="parameter" variability="tunable" initial="exact" start="0 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0" min="0" max="100">
      <Dimension start="32"/>
    </Float64>
    <Float64 name="cd_table_cd" valueReference="208" description="CD table drag coefficient k; linear between points, constant beyond the ends (k = 1..32)" causality="parameter" variability="tunable" initial="exact" start="0.24059 0.24059 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0" min="0" max="1000">
      <Dimension start="32"/>
    </Float64>
    <Float64 name="h0" valueReference="240" description="launch-site elevation above sea level; the ISA is evaluated at h0 + h (within the ISA 1976 range from -5 km; at most 30 km, a balloon launch)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="0" min="-5000" max="30000"/>
    <Int32 name="wind_n" valueReference="241" description="number of wind profile points in use; 0: calm air" causality="parameter" variability="tunable" initial="exact" start="0" min="0" max="16"/>
    <Float64 name="wind_h" valueReference="242" description="wind profile height k above the pad; strictly increasing over the first wind_n points (k = 1..16)" causality="parameter" variability="tunable" initial="exact" declaredType="m" start="0 1000 2000 3000 4000 5000 6000 7000 8000 9000 10000 11000 12000 13000 14000 15000" min="0" max="100000">
      <Dimension start="16"/>
    </Float64>
    <Float64 name="wind_speed" valueReference="258" description="horizontal wind speed at profile point k, blowing from wind_from[k] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends (k = 1..16)" causality="parameter" variability="tunable" initial="exact" declaredType="m_per_s" start="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0" min="-200" max="200">
      <Dimension start="16"/>
    </Float64>
    <Enumeration name="after_impact" valueReference="274" description="what happens at ground impact" causality="parameter" variability="fixed" initial="exact" declaredType="AfterImpact" start="1"/>
    <Boolean name="sensitivities" valueReference="275" description="integrate the forward sensitivities beside the flight and publish dh_max_da0, dh_max_da, dh_max_db, dh_max_dtable_F, dh_max_dCD" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="F_in" valueReference="276" description="thrust input for thrust_model = input; negative values deliver no thrust" causality="input" variability="continuous" declaredType="N" start="0" min="-1e9" max="1e9"/>
    <Float64 name="azimuth" valueReference="402" description="launch azimuth, clockwise from north" causality="parameter" variability="fixed" initial="exact" declaredType="rad" start="0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="wind_from" valueReference="403" description="direction the wind at profile point k blows from, clockwise from north (default pi: from the south) (k = 1..16)" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793 3.141592653589793" min="-6.283185307179586" max="6.283185307179586">
      <Dimension start="16"/>
    </Float64>
    <Float64 name="wind_scale" valueReference="419" description="factor on every wind profile speed" causality="parameter" variability="tunable" initial="exact" start="1" min="0" max="100"/>
    <Float64 name="wind_turn" valueReference="420" description="angle added to every wind_from (clockwise)" causality="parameter" variability="tunable" initial="exact" declaredType="rad" start="0" min="-6.283185307179586" max="6.283185307179586"/>
    <Float64 name="thrust_scale" valueReference="421" description="factor on the thrust of every thrust model; the propellant flow follows it" causality="parameter" variability="tunable" initial="exact" start="1" min="0" max="100"/>
    <Int32 name="chute_n" valueReference="422" description="number of recovery devices (parachutes) in use" causality="parameter" variability="fixed" initial="exact" start="0" min="0" max="4"/>
    <Float64 name="chute_cds" valueReference="423" description="drag area CD * S of recovery device k when fully open (k = 1..4)" causality="parameter" variability="fixed" initial="exact" declaredType="m2" start="1 1 1 1" min="0" max="10000">
      <Dimension start="4"/>
    </Float64>
    <Enumeration name="chute_trigger" valueReference="427" description="what starts the delay of recovery device k (k = 1..4)" causality="parameter" variability="fixed" initial="exact" declaredType="ChuteTrigger" start="1 1 1 1">
      <Dimension start="4"/>
    </Enumeration>
    <Float64 name="chute_altitude" valueReference="431" description="height above the pad, descending through which recovery device k is triggered (chute_trigger = altitude) (k = 1..4)" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="300 300 300 300" min="0" max="100000">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="chute_delay" valueReference="435" description="time from the trigger to the deployment of recovery device k (k = 1..4)" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0 0 0 0" min="0" max="100000">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="chute_fill" valueReference="439" description="time from deployment to the full drag area of recovery device k (linear growth) (k = 1..4)" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0 0 0 0" min="0" max="1000">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="descent_tol_factor" valueReference="637" description="factor on the integrator&apos;s relative tolerance once a recovery device has deployed (the product at most 1e-2); 1: the same tolerance for the whole flight" causality="parameter" variability="tunable" initial="exact" start="100" min="1" max="1000000"/>
    <Float64 name="h" valueReference="277" description="height above the launch pad" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="r" valueReference="278" description="horizontal distance from the pad" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="V" valueReference="279" description="speed" causality="output" variability="continuous" initial="calculated" declaredType="m_per_s"/>
    <Float64 name="gamma" valueReference="280" description="flight-path angle in the launch plane, atan2(vz, vx)" causality="output" variability="continuous" initial="calculated" declaredType="rad"/>
    <Float64 name="vx" valueReference="281" description="horizontal velocity along the launch azimuth" causality="output" variability="continuous" initial="calculated" declaredType="m_per_s"/>
    <Float64 name="vz" valueReference="282" description="vertical velocity" causality="output" variability="continuous" initial="calculated" declaredType="m_per_s"/>
    <Float64 name="m" valueReference="283" description="mass" causality="output" variability="continuous" initial="calculated" declaredType="kg"/>
    <Float64 name="F" valueReference="284" description="delivered thrust" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="D" valueReference="285" description="drag" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="q" valueReference="286" description="dynamic pressure of the air-relative speed" causality="output" variability="continuous" initial="calculated" declaredType="Pa"/>
    <Float64 name="rho" valueReference="287" description="air density" causality="output" variability="continuous" initial="calculated" declaredType="kg_per_m3"/>
    <Float64 name="mach" valueReference="288" description="Mach number of the air-relative speed" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="accel" valueReference="289" description="rate of change of speed dV/dt" causality="output" variability="continuous" initial="calculated" declaredType="m_per_s2"/>
    <Float64 name="h_max" valueReference="290" description="highest altitude so far (apogee once apogee_reached), located by root finding" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="t_apogee" valueReference="291" description="time of h_max" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Boolean name="apogee_reached" valueReference="292" description="the vertical velocity has crossed zero downwards" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="fuel_used" valueReference="293" description="propellant burned" causality="output" variability="continuous" initial="calculated" declaredType="kg"/>
    <Float64 name="fuel_remaining" valueReference="294" description="propellant left" causality="output" variability="continuous" initial="calculated" declaredType="kg"/>
    <Float64 name="impulse" valueReference="295" description="total impulse delivered" causality="output" variability="continuous" initial="calculated" declaredType="N_s"/>
    <Float64 name="negative_impulse" valueReference="296" description="integral of the negative part of the thrust command over the burn (not delivered)" causality="output" variability="continuous" initial="calculated" declaredType="N_s"/>
    <Float64 name="altitude" valueReference="297" description="altitude above sea level, h0 + h" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="q_max" valueReference="298" description="largest dynamic pressure so far" causality="output" variability="continuous" initial="calculated" declaredType="Pa"/>
    <Float64 name="mach_max" valueReference="299" description="largest Mach number so far" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="g_load_max" valueReference="300" description="largest |thrust + aerodynamic force| / (m * 9.80665) so far: what an accelerometer in the payload reads, rail and pad reactions excluded" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="v_rail" valueReference="301" description="speed at rail exit (without a rail: at lift-off); 0 before" causality="output" variability="continuous" initial="calculated" declaredType="m_per_s"/>
    <Boolean name="landed" valueReference="302" description="the vehicle has hit the ground (with after_impact = rest it stays there)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="dh_max_da0" valueReference="303" description="d h_max / d a0 with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated" declaredType="m_per_N"/>
    <Float64 name="dh_max_da" valueReference="304" description="d h_max / d a[k] with sensitivities on (0 otherwise), valid once apogee_reached (k = 1..12)" causality="output" variability="continuous" initial="calculated" declaredType="m_per_N">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="dh_max_db" valueReference="316" description="d h_max / d b[k] with sensitivities on (0 otherwise), valid once apogee_reached (k = 1..12)" causality="output" variability="continuous" initial="calculated" declaredType="m_per_N">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="dh_max_dtable_F" valueReference="328" description="d h_max / d table_F[k] with sensitivities on (0 otherwise), valid once apogee_reached (k = 1..64)" causality="output" variability="continuous" initial="calculated" declaredType="m_per_N">
      <Dimension start="64"/>
    </Float64>
    <Float64 name="dh_max_dCD" valueReference="392" description="d h_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table), valid once apogee_reached" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="der(downrange)" valueReference="394" description="time derivative of the state downrange" causality="local" variability="continuous" initial="calculated" declaredType="m_per_s" derivative="445"/>
    <Float64 name="der(h)" valueReference="395" description="time derivative of the state h" causality="local" variability="continuous" initial="calculated" declaredType="m_per_s" derivative="277"/>
    <Float64 name="der(vx)" valueReference="396" description="time derivative of the state vx" causality="local" variability="continuous" initial="calculated" declaredType="m_per_s2" derivative="281"/>
    <Float64 name="der(vz)" valueReference="397" description="time derivative of the state vz" causality="local" variability="continuous" initial="calculated" declaredType="m_per_s2" derivative="282"/>
    <Float64 name="der(m)" valueReference="398" description="time derivative of the state m (propellant flow)" causality="local" variability="continuous" initial="calculated" declaredType="kg_per_s" derivative="283"/>
    <Float64 name="der(negative_impulse)" valueReference="399" description="time derivative of the state negative_impulse" causality="local" variability="continuous" initial="calculated" declaredType="N" derivative="296"/>
    <Float64 name="t_impact" valueReference="400" description="time of ground contact (0 before)" causality="output" variability="continuous" initial="calculated" declaredType="s"/>
    <Float64 name="v_impact" valueReference="401" description="speed at ground contact (0 before)" causality="output" variability="continuous" initial="calculated" declaredType="m_per_s"/>
    <Float64 name="east" valueReference="443" description="distance east of the pad (the landing point once landed)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="north" valueReference="444" description="distance north of the pad (the landing point once landed)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="downrange" valueReference="445" description="distance along the launch azimuth" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="crossrange" valueReference="446" description="distance to the right of the launch azimuth" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="vy" valueReference="447" description="horizontal velocity to the right of the launch azimuth" causality="output" variability="continuous" initial="calculated" declaredType="m_per_s"/>
    <Float64 name="der(crossrange)" valueReference="448" description="time derivative of the state crossrange" causality="local" variability="continuous" initial="calculated" declaredType="m_per_s" derivative="446"/>
    <Float64 name="der(vy)" valueReference="449" description="time derivative of the state vy" causality="local" variability="continuous" initial="calculated" declaredType="m_per_s2" derivative="447"/>
    <Float64 name="t_deploy" valueReference="450" description="deployment time of recovery device k (0 before) (k = 1..4)" causality="output" variability="continuous" initial="calculated" declaredType="s">
      <Dimension start="4"/>
    </Float64>
    <Int32 name="chutes_deployed" valueReference="454" description="number of recovery devices deployed" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="apogee_east" valueReference="455" description="distance east of the pad of the highest point so far" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="apogee_north" valueReference="456" description="distance north of the pad of the highest point so far" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="dg_load_max_da0" valueReference="457" description="d g_load_max / d a0 with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated" declaredType="1_per_N"/>
    <Float64 name="dg_load_max_da" valueReference="458" description="d g_load_max / d a[k] with sensitivities on (0 otherwise) (k = 1..12)" causality="output" variability="continuous" initial="calculated" declaredType="1_per_N">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="dg_load_max_db" valueReference="470" description="d g_load_max / d b[k] with sensitivities on (0 otherwise) (k = 1..12)" causality="output" variability="continuous" initial="calculated" declaredType="1_per_N">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="dg_load_max_dtable_F" valueReference="482" description="d g_load_max / d table_F[k] with sensitivities on (0 otherwise) (k = 1..64)" causality="output" variability="continuous" initial="calculated" declaredType="1_per_N">
      <Dimension start="64"/>
    </Float64>
    <Float64 name="dg_load_max_dCD" valueReference="546" description="d g_load_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="dq_max_da0" valueReference="547" description="d q_max / d a0 with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated" declaredType="1_per_m2"/>
    <Float64 name="dq_max_da" valueReference="548" description="d q_max / d a[k] with sensitivities on (0 otherwise) (k = 1..12)" causality="output" variability="continuous" initial="calculated" declaredType="1_per_m2">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="dq_max_db" valueReference="560" description="d q_max / d b[k] with sensitivities on (0 otherwise) (k = 1..12)" causality="output" variability="continuous" initial="calculated" declaredType="1_per_m2">
      <Dimension start="12"/>
    </Float64>
    <Float64 name="dq_max_dtable_F" valueReference="572" description="d q_max / d table_F[k] with sensitivities on (0 otherwise) (k = 1..64)" causality="output" variability="continuous" initial="calculated" declaredType="1_per_m2">
      <Dimension start="64"/>
    </Float64>
    <Float64 name="dq_max_dCD" valueReference="636" description="d q_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table)" causality="output" variability="continuous" initial="calculated" declaredType="Pa"/>
    <Float64 name="event_indicator.liftoff" valueReference="100001" description="event indicator 1 of 16: on the pad: thrust along the launch direction minus the weight&apos;s component, per kg (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.rail_exit" valueReference="100002" description="event indicator 2 of 16: on the rail: distance travelled along it minus its length (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.flame_out" valueReference="100003" description="event indicator 3 of 16: while the motor may burn: propellant left (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.apogee" valueReference="100004" description="event indicator 4 of 16: in free flight: vertical velocity (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.impact" valueReference="100005" description="event indicator 5 of 16: in free flight: height above the pad (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.layer_above" valueReference="100006" description="event indicator 6 of 16: off the pad: ISA altitude minus the next layer&apos;s base above (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.layer_below" valueReference="100007" description="event indicator 7 of 16: off the pad: ISA altitude minus the current layer&apos;s base (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.wind_above" valueReference="100008" description="event indicator 8 of 16: off the pad: height minus the wind profile&apos;s next point above (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.wind_below" valueReference="100009" description="event indicator 9 of 16: off the pad: height minus the wind profile&apos;s point below (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.mach_above" valueReference="100010" description="event indicator 10 of 16: off the pad, with drag_model = mach_table: Mach number minus the table&apos;s next point (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.mach_below" valueReference="100011" description="event indicator 11 of 16: off the pad, with drag_model = mach_table: Mach number minus the table&apos;s point below (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.thrust_zero" valueReference="100012" description="event indicator 12 of 16: while a Fourier series drives the motor: its value (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.chute_altitude_1" valueReference="100013" description="event indicator 13 of 16: while the recovery device waits for its trigger altitude (in free flight): height minus chute_altitude (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.chute_altitude_2" valueReference="100014" description="event indicator 14 of 16: while the recovery device waits for its trigger altitude (in free flight): height minus chute_altitude (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.chute_altitude_3" valueReference="100015" description="event indicator 15 of 16: while the recovery device waits for its trigger altitude (in free flight): height minus chute_altitude (1 when it does not apply)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator.chute_altitude_4" valueReference="100016" description="event indicator 16 of 16: while the recovery device waits for its trigger altitude (in free flight): height minus chute_altitude (1 when it does not apply)" causality="local" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="277"/>
    <Output valueReference="278"/>
    <Output valueReference="279"/>
    <Output valueReference="280"/>
    <Output valueReference="281"/>
    <Output valueReference="282"/>
    <Output valueReference="283"/>
    <Output valueReference="284"/>
    <Output valueReference="285"/>
    <Output valueReference="286"/>
    <Output valueReference="287"/>
    <Output valueReference="288"/>
    <Output valueReference="289"/>
    <Output valueReference="290"/>
    <Output valueReference="291"/>
    <Output valueReference="292"/>
    <Output valueReference="293"/>
    <Output valueReference="294"/>
    <Output valueReference="295"/>
    <Output valueReference="296"/>
    <Output valueReference="297"/>
    <Output valueReference="298"/>
    <Output valueReference="299"/>
    <Output valueReference="300"/>
    <Output valueReference="301"/>
    <Output valueReference="302"/>
    <Output valueReference="303"/>
    <Output valueReference="304"/>
    <Output valueReference="316"/>
    <Output valueReference="328"/>
    <Output valueReference="392"/>
    <Output valueReference="400"/>
    <Output valueReference="401"/>
    <Output valueReference="443"/>
    <Output valueReference="444"/>
    <Output valueReference="445"/>
    <Output valueReference="446"/>
    <Output valueReference="447"/>
    <Output valueReference="450"/>
    <Output valueReference="454"/>
    <Output valueReference="455"/>
    <Output valueReference="456"/>
    <Output valueReference="457"/>
    <Output valueReference="458"/>
    <Output valueReference="470"/>
    <Output valueReference="482"/>
    <Output valueReference="546"/>
    <Output valueReference="547"/>
    <Output valueReference="548"/>
    <Output valueReference="560"/>
    <Output valueReference="572"/>
    <Output valueReference="636"/>
    <ContinuousStateDerivative valueReference="394"/>
    <ContinuousStateDerivative valueReference="395"/>
    <ContinuousStateDerivative valueReference="396"/>
    <ContinuousStateDerivative valueReference="397"/>
    <ContinuousStateDerivative valueReference="398"/>
    <ContinuousStateDerivative valueReference="399"/>
    <ContinuousStateDerivative valueReference="448"/>
    <ContinuousStateDerivative valueReference="449"/>
    <InitialUnknown valueReference="277"/>
    <InitialUnknown valueReference="278"/>
    <InitialUnknown valueReference="279"/>
    <InitialUnknown valueReference="280"/>
    <InitialUnknown valueReference="281"/>
    <InitialUnknown valueReference="282"/>
    <InitialUnknown valueReference="283"/>
    <InitialUnknown valueReference="284"/>
    <InitialUnknown valueReference="285"/>
    <InitialUnknown valueReference="286"/>
    <InitialUnknown valueReference="287"/>
    <InitialUnknown valueReference="288"/>
    <InitialUnknown valueReference="289"/>
    <InitialUnknown valueReference="290"/>
    <InitialUnknown valueReference="291"/>
    <InitialUnknown valueReference="292"/>
    <InitialUnknown valueReference="293"/>
    <InitialUnknown valueReference="294"/>
    <InitialUnknown valueReference="295"/>
    <InitialUnknown valueReference="296"/>
    <InitialUnknown valueReference="297"/>
    <InitialUnknown valueReference="298"/>
    <InitialUnknown valueReference="299"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="316"/>
    <InitialUnknown valueReference="328"/>
    <InitialUnknown valueReference="392"/>
    <InitialUnknown valueReference="394"/>
    <InitialUnknown valueReference="395"/>
    <InitialUnknown valueReference="396"/>
    <InitialUnknown valueReference="397"/>
    <InitialUnknown valueReference="398"/>
    <InitialUnknown valueReference="399"/>
    <InitialUnknown valueReference="400"/>
    <InitialUnknown valueReference="401"/>
    <InitialUnknown valueReference="443"/>
    <InitialUnknown valueReference="444"/>
    <InitialUnknown valueReference="445"/>
    <InitialUnknown valueReference="446"/>
    <InitialUnknown valueReference="447"/>
    <InitialUnknown valueReference="448"/>
    <InitialUnknown valueReference="449"/>
    <InitialUnknown valueReference="450"/>
    <InitialUnknown valueReference="454"/>
    <InitialUnknown valueReference="455"/>
    <InitialUnknown valueReference="456"/>
    <InitialUnknown valueReference="457"/>
    <InitialUnknown valueReference="458"/>
    <InitialUnknown valueReference="470"/>
    <InitialUnknown valueReference="482"/>
    <InitialUnknown valueReference="546"/>
    <InitialUnknown valueReference="547"/>
    <InitialUnknown valueReference="548"/>
    <InitialUnknown valueReference="560"/>
    <InitialUnknown valueReference="572"/>
    <InitialUnknown valueReference="636"/>
    <EventIndicator valueReference="100001"/>
    <EventIndicator valueReference="100002"/>
    <EventIndicator valueReference="100003"/>
    <EventIndicator valueReference="100004"/>
    <EventIndicator valueReference="100005"/>
    <EventIndicator valueReference="100006"/>
    <EventIndicator valueReference="100007"/>
    <EventIndicator valueReference="100008"/>
    <EventIndicator valueReference="100009"/>
    <EventIndicator valueReference="100010"/>
    <EventIndicator valueReference="100011"/>
    <EventIndicator valueReference="100012"/>
    <EventIndicator valueReference="100013"/>
    <EventIndicator valueReference="100014"/>
    <EventIndicator valueReference="100015"/>
    <EventIndicator valueReference="100016"/>
  </ModelStructure>
</fmiModelDescription>
