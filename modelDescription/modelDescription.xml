<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Rocket3DOF" guid="{7ed0a578-3e09-a5e7-22b7-f5b21611ec71}" description="3-DOF point-mass sounding rocket over a flat, non-rotating Earth with an ISA 1976 atmosphere; thrust from a Fourier series, a table or an input (Abdulkerim 2022)" version="0.1.0" generationTool="rocket3dof 0.1.0 (Rust, quick-xml)" variableNamingConvention="structured" numberOfEventIndicators="16">
  <ModelExchange modelIdentifier="Rocket3DOF" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="Rocket3DOF" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logStatusError" description="errors: refused calls and values, with the reason"/>
    <Category name="logStatusWarning" description="warnings"/>
    <Category name="logEvents" description="flight events: lift-off, rail exit, flame-out, apogee, impact"/>
    <Category name="logCalls" description="every FMI call (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="150" tolerance="1e-8" stepSize="0.05"/>
  <VendorAnnotations>
    <Tool name="rocket3dof">
      <Enumerations>
        <Enumeration variable="thrust_model" name="ThrustModel">
          <Item name="fourier" value="1" description="Fourier series a0 + sum a[i] cos(i omega t) + b[i] sin(i omega t) (paper eq. 2.1)"/>
          <Item name="table" value="2" description="linear interpolation of table_t, table_F; zero outside the table"/>
          <Item name="input" value="3" description="the input F_in"/>
        </Enumeration>
        <Enumeration variable="drag_model" name="DragModel">
          <Item name="constant" value="1" description="the constant CD"/>
          <Item name="mach_table" value="2" description="CD interpolated linearly in the Mach number over cd_table_mach, cd_table_cd; constant beyond the ends"/>
        </Enumeration>
        <Enumeration variable="after_impact" name="AfterImpact">
          <Item name="end" value="1" description="the flight ends at ground impact"/>
          <Item name="rest" value="2" description="the vehicle rests at its impact point: time goes on, the outputs stay those of the impact, landed is true (end_at_apogee still ends the flight at apogee)"/>
        </Enumeration>
        <Enumeration variable="chute_trigger[1]" name="ChuteTrigger">
          <Item name="apogee" value="1" description="the apogee"/>
          <Item name="altitude" value="2" description="descending through chute_altitude above the pad"/>
          <Item name="burnout" value="3" description="the end of the burn (flame-out or t_burn, whichever is first); with chute_delay, the ejection charge of a motor"/>
        </Enumeration>
        <Enumeration variable="chute_trigger[2]" name="ChuteTrigger">
          <Item name="apogee" value="1" description="the apogee"/>
          <Item name="altitude" value="2" description="descending through chute_altitude above the pad"/>
          <Item name="burnout" value="3" description="the end of the burn (flame-out or t_burn, whichever is first); with chute_delay, the ejection charge of a motor"/>
        </Enumeration>
        <Enumeration variable="chute_trigger[3]" name="ChuteTrigger">
          <Item name="apogee" value="1" description="the apogee"/>
          <Item name="altitude" value="2" description="descending through chute_altitude above the pad"/>
          <Item name="burnout" value="3" description="the end of the burn (flame-out or t_burn, whichever is first); with chute_delay, the ejection charge of a motor"/>
        </Enumeration>
        <Enumeration variable="chute_trigger[4]" name="ChuteTrigger">
          <Item name="apogee" value="1" description="the apogee"/>
          <Item name="altitude" value="2" description="descending through chute_altitude above the pad"/>
          <Item name="burnout" value="3" description="the end of the burn (flame-out or t_burn, whichever is first); with chute_delay, the ejection charge of a motor"/>
        </Enumeration>
      </Enumerations>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="m0" valueReference="0" description="lift-off mass (with propellant)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="34.68" min="0" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="m_fuel" valueReference="1" description="propellant mass; must be less than m0" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="10.84" min="0" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="Isp" valueReference="2" description="specific impulse; mdot = F / (g0 Isp)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="196.5" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="t_burn" valueReference="3" description="burn window: thrust acts for 0 &lt;= t &lt; t_burn while propellant remains" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="6.16" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="S_ref" valueReference="4" description="aerodynamic reference area" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m2" start="0.01348" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="5" description="body diameter (skin-friction wetted area pi d L)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.131" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="L" valueReference="6" description="body length (skin-friction Reynolds number)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="3" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="CD" valueReference="7" description="drag coefficient, D = q S_ref CD" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.24059" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="CL" valueReference="8" description="lift coefficient, L = q S_ref CL" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="-1000" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_T" valueReference="9" description="thrust angle to the velocity vector" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="10" description="gravity (constant)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s2" start="9.81" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="g0" valueReference="393" description="standard gravity of the specific impulse: exhaust velocity g0 Isp, mdot = F / (g0 Isp) (the paper&apos;s 9.81; not the flight&apos;s g)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s2" start="9.81" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="gamma0" valueReference="11" description="launch flight-path angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5706217938696971" min="0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="V0" valueReference="12" description="speed at lift-off (the paper&apos;s small start value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.001" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="rail_length" valueReference="13" description="launch rail length; 0 for none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="skin_friction" valueReference="14" description="add skin-friction drag (paper eq. 2.8 to 2.10)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="geopotential" valueReference="15" description="convert geometric altitude to geopotential before the ISA (as JSBSim); false: altitude enters the ISA as geopotential (as MATLAB atmosisa)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="end_at_apogee" valueReference="16" description="end the flight at apogee, as at ground impact" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="17" description="integrator relative tolerance when the host&apos;s experiment defines none" causality="parameter" variability="tunable" initial="exact">
      <Real start="1e-8" min="1e-14" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_model" valueReference="18" description="how the thrust is given: 1 = fourier, 2 = table, 3 = input" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="a0" valueReference="19" description="Fourier constant term (default: the neutral thrust m_fuel g0 Isp / t_burn of Table 1)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="3392.189707792208" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[1]" valueReference="20" description="Fourier cosine coefficient of harmonic 1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[2]" valueReference="21" description="Fourier cosine coefficient of harmonic 2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[3]" valueReference="22" description="Fourier cosine coefficient of harmonic 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[4]" valueReference="23" description="Fourier cosine coefficient of harmonic 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[5]" valueReference="24" description="Fourier cosine coefficient of harmonic 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[6]" valueReference="25" description="Fourier cosine coefficient of harmonic 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[7]" valueReference="26" description="Fourier cosine coefficient of harmonic 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[8]" valueReference="27" description="Fourier cosine coefficient of harmonic 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[9]" valueReference="28" description="Fourier cosine coefficient of harmonic 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[10]" valueReference="29" description="Fourier cosine coefficient of harmonic 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[11]" valueReference="30" description="Fourier cosine coefficient of harmonic 11" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="a[12]" valueReference="31" description="Fourier cosine coefficient of harmonic 12" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[1]" valueReference="32" description="Fourier sine coefficient of harmonic 1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[2]" valueReference="33" description="Fourier sine coefficient of harmonic 2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[3]" valueReference="34" description="Fourier sine coefficient of harmonic 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[4]" valueReference="35" description="Fourier sine coefficient of harmonic 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[5]" valueReference="36" description="Fourier sine coefficient of harmonic 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[6]" valueReference="37" description="Fourier sine coefficient of harmonic 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[7]" valueReference="38" description="Fourier sine coefficient of harmonic 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[8]" valueReference="39" description="Fourier sine coefficient of harmonic 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[9]" valueReference="40" description="Fourier sine coefficient of harmonic 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[10]" valueReference="41" description="Fourier sine coefficient of harmonic 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[11]" valueReference="42" description="Fourier sine coefficient of harmonic 11" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="b[12]" valueReference="43" description="Fourier sine coefficient of harmonic 12" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="44" description="Fourier fundamental frequency (default 2 pi / t_burn of Table 1)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" start="1.0199976148018808" min="0" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="table_n" valueReference="45" description="number of thrust table points in use" causality="parameter" variability="tunable" initial="exact">
      <Integer start="2" min="2" max="64"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[1]" valueReference="46" description="thrust table time 1; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[2]" valueReference="47" description="thrust table time 2; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="6.16" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[3]" valueReference="48" description="thrust table time 3; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[4]" valueReference="49" description="thrust table time 4; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[5]" valueReference="50" description="thrust table time 5; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[6]" valueReference="51" description="thrust table time 6; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[7]" valueReference="52" description="thrust table time 7; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[8]" valueReference="53" description="thrust table time 8; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[9]" valueReference="54" description="thrust table time 9; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[10]" valueReference="55" description="thrust table time 10; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[11]" valueReference="56" description="thrust table time 11; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[12]" valueReference="57" description="thrust table time 12; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[13]" valueReference="58" description="thrust table time 13; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[14]" valueReference="59" description="thrust table time 14; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[15]" valueReference="60" description="thrust table time 15; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[16]" valueReference="61" description="thrust table time 16; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[17]" valueReference="62" description="thrust table time 17; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[18]" valueReference="63" description="thrust table time 18; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[19]" valueReference="64" description="thrust table time 19; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[20]" valueReference="65" description="thrust table time 20; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[21]" valueReference="66" description="thrust table time 21; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[22]" valueReference="67" description="thrust table time 22; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[23]" valueReference="68" description="thrust table time 23; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[24]" valueReference="69" description="thrust table time 24; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[25]" valueReference="70" description="thrust table time 25; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[26]" valueReference="71" description="thrust table time 26; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[27]" valueReference="72" description="thrust table time 27; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[28]" valueReference="73" description="thrust table time 28; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[29]" valueReference="74" description="thrust table time 29; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[30]" valueReference="75" description="thrust table time 30; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[31]" valueReference="76" description="thrust table time 31; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[32]" valueReference="77" description="thrust table time 32; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[33]" valueReference="78" description="thrust table time 33; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[34]" valueReference="79" description="thrust table time 34; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[35]" valueReference="80" description="thrust table time 35; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[36]" valueReference="81" description="thrust table time 36; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[37]" valueReference="82" description="thrust table time 37; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[38]" valueReference="83" description="thrust table time 38; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[39]" valueReference="84" description="thrust table time 39; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[40]" valueReference="85" description="thrust table time 40; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[41]" valueReference="86" description="thrust table time 41; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[42]" valueReference="87" description="thrust table time 42; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[43]" valueReference="88" description="thrust table time 43; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[44]" valueReference="89" description="thrust table time 44; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[45]" valueReference="90" description="thrust table time 45; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[46]" valueReference="91" description="thrust table time 46; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[47]" valueReference="92" description="thrust table time 47; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[48]" valueReference="93" description="thrust table time 48; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[49]" valueReference="94" description="thrust table time 49; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[50]" valueReference="95" description="thrust table time 50; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[51]" valueReference="96" description="thrust table time 51; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[52]" valueReference="97" description="thrust table time 52; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[53]" valueReference="98" description="thrust table time 53; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[54]" valueReference="99" description="thrust table time 54; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[55]" valueReference="100" description="thrust table time 55; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[56]" valueReference="101" description="thrust table time 56; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[57]" valueReference="102" description="thrust table time 57; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[58]" valueReference="103" description="thrust table time 58; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[59]" valueReference="104" description="thrust table time 59; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[60]" valueReference="105" description="thrust table time 60; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[61]" valueReference="106" description="thrust table time 61; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[62]" valueReference="107" description="thrust table time 62; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[63]" valueReference="108" description="thrust table time 63; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_t[64]" valueReference="109" description="thrust table time 64; increasing over the first table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[1]" valueReference="110" description="thrust table value 1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="3392.189707792208" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[2]" valueReference="111" description="thrust table value 2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="3392.189707792208" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[3]" valueReference="112" description="thrust table value 3" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[4]" valueReference="113" description="thrust table value 4" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[5]" valueReference="114" description="thrust table value 5" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[6]" valueReference="115" description="thrust table value 6" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[7]" valueReference="116" description="thrust table value 7" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[8]" valueReference="117" description="thrust table value 8" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[9]" valueReference="118" description="thrust table value 9" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[10]" valueReference="119" description="thrust table value 10" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[11]" valueReference="120" description="thrust table value 11" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[12]" valueReference="121" description="thrust table value 12" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[13]" valueReference="122" description="thrust table value 13" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[14]" valueReference="123" description="thrust table value 14" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[15]" valueReference="124" description="thrust table value 15" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[16]" valueReference="125" description="thrust table value 16" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[17]" valueReference="126" description="thrust table value 17" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[18]" valueReference="127" description="thrust table value 18" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[19]" valueReference="128" description="thrust table value 19" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[20]" valueReference="129" description="thrust table value 20" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[21]" valueReference="130" description="thrust table value 21" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[22]" valueReference="131" description="thrust table value 22" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[23]" valueReference="132" description="thrust table value 23" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[24]" valueReference="133" description="thrust table value 24" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[25]" valueReference="134" description="thrust table value 25" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[26]" valueReference="135" description="thrust table value 26" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[27]" valueReference="136" description="thrust table value 27" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[28]" valueReference="137" description="thrust table value 28" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[29]" valueReference="138" description="thrust table value 29" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[30]" valueReference="139" description="thrust table value 30" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[31]" valueReference="140" description="thrust table value 31" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[32]" valueReference="141" description="thrust table value 32" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[33]" valueReference="142" description="thrust table value 33" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[34]" valueReference="143" description="thrust table value 34" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[35]" valueReference="144" description="thrust table value 35" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[36]" valueReference="145" description="thrust table value 36" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[37]" valueReference="146" description="thrust table value 37" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[38]" valueReference="147" description="thrust table value 38" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[39]" valueReference="148" description="thrust table value 39" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[40]" valueReference="149" description="thrust table value 40" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[41]" valueReference="150" description="thrust table value 41" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[42]" valueReference="151" description="thrust table value 42" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[43]" valueReference="152" description="thrust table value 43" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[44]" valueReference="153" description="thrust table value 44" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[45]" valueReference="154" description="thrust table value 45" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[46]" valueReference="155" description="thrust table value 46" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[47]" valueReference="156" description="thrust table value 47" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[48]" valueReference="157" description="thrust table value 48" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[49]" valueReference="158" description="thrust table value 49" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[50]" valueReference="159" description="thrust table value 50" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[51]" valueReference="160" description="thrust table value 51" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[52]" valueReference="161" description="thrust table value 52" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[53]" valueReference="162" description="thrust table value 53" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[54]" valueReference="163" description="thrust table value 54" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[55]" valueReference="164" description="thrust table value 55" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[56]" valueReference="165" description="thrust table value 56" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[57]" valueReference="166" description="thrust table value 57" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[58]" valueReference="167" description="thrust table value 58" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[59]" valueReference="168" description="thrust table value 59" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[60]" valueReference="169" description="thrust table value 60" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[61]" valueReference="170" description="thrust table value 61" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[62]" valueReference="171" description="thrust table value 62" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[63]" valueReference="172" description="thrust table value 63" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="table_F[64]" valueReference="173" description="thrust table value 64" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0" min="0" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="drag_model" valueReference="174" description="how the drag coefficient is given: 1 = constant, 2 = mach_table" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_n" valueReference="175" description="number of CD(Mach) table points in use for drag_model = mach_table" causality="parameter" variability="tunable" initial="exact">
      <Integer start="2" min="2" max="32"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[1]" valueReference="176" description="CD table Mach number 1 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[2]" valueReference="177" description="CD table Mach number 2 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[3]" valueReference="178" description="CD table Mach number 3 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[4]" valueReference="179" description="CD table Mach number 4 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[5]" valueReference="180" description="CD table Mach number 5 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[6]" valueReference="181" description="CD table Mach number 6 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[7]" valueReference="182" description="CD table Mach number 7 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[8]" valueReference="183" description="CD table Mach number 8 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[9]" valueReference="184" description="CD table Mach number 9 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[10]" valueReference="185" description="CD table Mach number 10 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[11]" valueReference="186" description="CD table Mach number 11 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[12]" valueReference="187" description="CD table Mach number 12 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[13]" valueReference="188" description="CD table Mach number 13 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[14]" valueReference="189" description="CD table Mach number 14 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[15]" valueReference="190" description="CD table Mach number 15 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[16]" valueReference="191" description="CD table Mach number 16 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[17]" valueReference="192" description="CD table Mach number 17 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[18]" valueReference="193" description="CD table Mach number 18 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[19]" valueReference="194" description="CD table Mach number 19 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[20]" valueReference="195" description="CD table Mach number 20 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[21]" valueReference="196" description="CD table Mach number 21 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[22]" valueReference="197" description="CD table Mach number 22 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[23]" valueReference="198" description="CD table Mach number 23 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[24]" valueReference="199" description="CD table Mach number 24 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[25]" valueReference="200" description="CD table Mach number 25 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[26]" valueReference="201" description="CD table Mach number 26 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[27]" valueReference="202" description="CD table Mach number 27 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[28]" valueReference="203" description="CD table Mach number 28 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[29]" valueReference="204" description="CD table Mach number 29 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[30]" valueReference="205" description="CD table Mach number 30 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[31]" valueReference="206" description="CD table Mach number 31 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_mach[32]" valueReference="207" description="CD table Mach number 32 (of the air-relative speed); strictly increasing over the first cd_table_n points" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[1]" valueReference="208" description="CD table drag coefficient 1; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.24059" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[2]" valueReference="209" description="CD table drag coefficient 2; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.24059" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[3]" valueReference="210" description="CD table drag coefficient 3; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[4]" valueReference="211" description="CD table drag coefficient 4; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[5]" valueReference="212" description="CD table drag coefficient 5; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[6]" valueReference="213" description="CD table drag coefficient 6; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[7]" valueReference="214" description="CD table drag coefficient 7; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[8]" valueReference="215" description="CD table drag coefficient 8; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[9]" valueReference="216" description="CD table drag coefficient 9; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[10]" valueReference="217" description="CD table drag coefficient 10; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[11]" valueReference="218" description="CD table drag coefficient 11; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[12]" valueReference="219" description="CD table drag coefficient 12; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[13]" valueReference="220" description="CD table drag coefficient 13; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[14]" valueReference="221" description="CD table drag coefficient 14; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[15]" valueReference="222" description="CD table drag coefficient 15; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[16]" valueReference="223" description="CD table drag coefficient 16; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[17]" valueReference="224" description="CD table drag coefficient 17; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[18]" valueReference="225" description="CD table drag coefficient 18; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[19]" valueReference="226" description="CD table drag coefficient 19; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[20]" valueReference="227" description="CD table drag coefficient 20; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[21]" valueReference="228" description="CD table drag coefficient 21; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[22]" valueReference="229" description="CD table drag coefficient 22; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[23]" valueReference="230" description="CD table drag coefficient 23; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[24]" valueReference="231" description="CD table drag coefficient 24; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[25]" valueReference="232" description="CD table drag coefficient 25; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[26]" valueReference="233" description="CD table drag coefficient 26; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[27]" valueReference="234" description="CD table drag coefficient 27; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[28]" valueReference="235" description="CD table drag coefficient 28; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[29]" valueReference="236" description="CD table drag coefficient 29; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[30]" valueReference="237" description="CD table drag coefficient 30; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[31]" valueReference="238" description="CD table drag coefficient 31; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="cd_table_cd[32]" valueReference="239" description="CD table drag coefficient 32; linear between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="h0" valueReference="240" description="launch-site elevation above sea level; the ISA is evaluated at h0 + h (within the ISA 1976 range from -5 km; at most 30 km, a balloon launch)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0" min="-5000" max="30000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_n" valueReference="241" description="number of wind profile points in use; 0: calm air" causality="parameter" variability="tunable" initial="exact">
      <Integer start="0" min="0" max="16"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[1]" valueReference="242" description="wind profile height 1 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[2]" valueReference="243" description="wind profile height 2 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[3]" valueReference="244" description="wind profile height 3 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="2000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[4]" valueReference="245" description="wind profile height 4 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="3000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[5]" valueReference="246" description="wind profile height 5 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="4000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[6]" valueReference="247" description="wind profile height 6 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="5000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[7]" valueReference="248" description="wind profile height 7 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="6000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[8]" valueReference="249" description="wind profile height 8 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="7000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[9]" valueReference="250" description="wind profile height 9 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="8000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[10]" valueReference="251" description="wind profile height 10 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="9000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[11]" valueReference="252" description="wind profile height 11 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="10000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[12]" valueReference="253" description="wind profile height 12 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="11000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[13]" valueReference="254" description="wind profile height 13 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="12000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[14]" valueReference="255" description="wind profile height 14 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="13000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[15]" valueReference="256" description="wind profile height 15 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="14000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_h[16]" valueReference="257" description="wind profile height 16 above the pad; strictly increasing over the first wind_n points" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="15000" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[1]" valueReference="258" description="horizontal wind speed at profile point 1, blowing from wind_from[1] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[2]" valueReference="259" description="horizontal wind speed at profile point 2, blowing from wind_from[2] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[3]" valueReference="260" description="horizontal wind speed at profile point 3, blowing from wind_from[3] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[4]" valueReference="261" description="horizontal wind speed at profile point 4, blowing from wind_from[4] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[5]" valueReference="262" description="horizontal wind speed at profile point 5, blowing from wind_from[5] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[6]" valueReference="263" description="horizontal wind speed at profile point 6, blowing from wind_from[6] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[7]" valueReference="264" description="horizontal wind speed at profile point 7, blowing from wind_from[7] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[8]" valueReference="265" description="horizontal wind speed at profile point 8, blowing from wind_from[8] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[9]" valueReference="266" description="horizontal wind speed at profile point 9, blowing from wind_from[9] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[10]" valueReference="267" description="horizontal wind speed at profile point 10, blowing from wind_from[10] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[11]" valueReference="268" description="horizontal wind speed at profile point 11, blowing from wind_from[11] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[12]" valueReference="269" description="horizontal wind speed at profile point 12, blowing from wind_from[12] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[13]" valueReference="270" description="horizontal wind speed at profile point 13, blowing from wind_from[13] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[14]" valueReference="271" description="horizontal wind speed at profile point 14, blowing from wind_from[14] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[15]" valueReference="272" description="horizontal wind speed at profile point 15, blowing from wind_from[15] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="wind_speed[16]" valueReference="273" description="horizontal wind speed at profile point 16, blowing from wind_from[16] (a negative speed blows towards it); east and north components linear in height between points, constant beyond the ends" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0" min="-200" max="200"/>
    </ScalarVariable>
    <ScalarVariable name="after_impact" valueReference="274" description="what happens at ground impact: 1 = end, 2 = rest" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="sensitivities" valueReference="275" description="integrate the forward sensitivities beside the flight and publish dh_max_da0, dh_max_da, dh_max_db, dh_max_dtable_F, dh_max_dCD" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="F_in" valueReference="276" description="thrust input for thrust_model = input; negative values deliver no thrust" causality="input" variability="continuous">
      <Real unit="N" start="0" min="-1e9" max="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="azimuth" valueReference="402" description="launch azimuth, clockwise from north" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[1]" valueReference="403" description="direction the wind at profile point 1 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[2]" valueReference="404" description="direction the wind at profile point 2 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[3]" valueReference="405" description="direction the wind at profile point 3 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[4]" valueReference="406" description="direction the wind at profile point 4 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[5]" valueReference="407" description="direction the wind at profile point 5 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[6]" valueReference="408" description="direction the wind at profile point 6 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[7]" valueReference="409" description="direction the wind at profile point 7 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[8]" valueReference="410" description="direction the wind at profile point 8 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[9]" valueReference="411" description="direction the wind at profile point 9 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[10]" valueReference="412" description="direction the wind at profile point 10 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[11]" valueReference="413" description="direction the wind at profile point 11 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[12]" valueReference="414" description="direction the wind at profile point 12 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[13]" valueReference="415" description="direction the wind at profile point 13 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[14]" valueReference="416" description="direction the wind at profile point 14 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[15]" valueReference="417" description="direction the wind at profile point 15 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_from[16]" valueReference="418" description="direction the wind at profile point 16 blows from, clockwise from north (default pi: from the south)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind_scale" valueReference="419" description="factor on every wind profile speed" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="wind_turn" valueReference="420" description="angle added to every wind_from (clockwise)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_scale" valueReference="421" description="factor on the thrust of every thrust model; the propellant flow follows it" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="chute_n" valueReference="422" description="number of recovery devices (parachutes) in use" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="4"/>
    </ScalarVariable>
    <ScalarVariable name="chute_cds[1]" valueReference="423" description="drag area CD * S of recovery device 1 when fully open" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="1" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_cds[2]" valueReference="424" description="drag area CD * S of recovery device 2 when fully open" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="1" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_cds[3]" valueReference="425" description="drag area CD * S of recovery device 3 when fully open" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="1" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_cds[4]" valueReference="426" description="drag area CD * S of recovery device 4 when fully open" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="1" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_trigger[1]" valueReference="427" description="what starts the delay of recovery device 1: 1 = apogee, 2 = altitude, 3 = burnout" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="chute_trigger[2]" valueReference="428" description="what starts the delay of recovery device 2: 1 = apogee, 2 = altitude, 3 = burnout" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="chute_trigger[3]" valueReference="429" description="what starts the delay of recovery device 3: 1 = apogee, 2 = altitude, 3 = burnout" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="chute_trigger[4]" valueReference="430" description="what starts the delay of recovery device 4: 1 = apogee, 2 = altitude, 3 = burnout" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="chute_altitude[1]" valueReference="431" description="height above the pad, descending through which recovery device 1 is triggered (chute_trigger = altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="300" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_altitude[2]" valueReference="432" description="height above the pad, descending through which recovery device 2 is triggered (chute_trigger = altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="300" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_altitude[3]" valueReference="433" description="height above the pad, descending through which recovery device 3 is triggered (chute_trigger = altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="300" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_altitude[4]" valueReference="434" description="height above the pad, descending through which recovery device 4 is triggered (chute_trigger = altitude)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="300" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_delay[1]" valueReference="435" description="time from the trigger to the deployment of recovery device 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_delay[2]" valueReference="436" description="time from the trigger to the deployment of recovery device 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_delay[3]" valueReference="437" description="time from the trigger to the deployment of recovery device 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_delay[4]" valueReference="438" description="time from the trigger to the deployment of recovery device 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="100000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_fill[1]" valueReference="439" description="time from deployment to the full drag area of recovery device 1 (linear growth)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_fill[2]" valueReference="440" description="time from deployment to the full drag area of recovery device 2 (linear growth)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_fill[3]" valueReference="441" description="time from deployment to the full drag area of recovery device 3 (linear growth)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="chute_fill[4]" valueReference="442" description="time from deployment to the full drag area of recovery device 4 (linear growth)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="descent_tol_factor" valueReference="637" description="factor on the integrator&apos;s relative tolerance once a recovery device has deployed (the product at most 1e-2); 1: the same tolerance for the whole flight" causality="parameter" variability="tunable" initial="exact">
      <Real start="100" min="1" max="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="277" description="height above the launch pad" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="278" description="horizontal distance from the pad" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="V" valueReference="279" description="speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="280" description="flight-path angle in the launch plane, atan2(vz, vx)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="281" description="horizontal velocity along the launch azimuth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vz" valueReference="282" description="vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="283" description="mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="F" valueReference="284" description="delivered thrust" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="D" valueReference="285" description="drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="286" description="dynamic pressure of the air-relative speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="287" description="air density" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="mach" valueReference="288" description="Mach number of the air-relative speed" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="accel" valueReference="289" description="rate of change of speed dV/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="h_max" valueReference="290" description="highest altitude so far (apogee once apogee_reached), located by root finding" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="t_apogee" valueReference="291" description="time of h_max" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="apogee_reached" valueReference="292" description="the vertical velocity has crossed zero downwards" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="fuel_used" valueReference="293" description="propellant burned" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="fuel_remaining" valueReference="294" description="propellant left" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="impulse" valueReference="295" description="total impulse delivered" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="negative_impulse" valueReference="296" description="integral of the negative part of the thrust command over the burn (not delivered)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="altitude" valueReference="297" description="altitude above sea level, h0 + h" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_max" valueReference="298" description="largest dynamic pressure so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="mach_max" valueReference="299" description="largest Mach number so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="g_load_max" valueReference="300" description="largest |thrust + aerodynamic force| / (m * 9.80665) so far: what an accelerometer in the payload reads, rail and pad reactions excluded" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="v_rail" valueReference="301" description="speed at rail exit (without a rail: at lift-off); 0 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="landed" valueReference="302" description="the vehicle has hit the ground (with after_impact = rest it stays there)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da0" valueReference="303" description="d h_max / d a0 with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[1]" valueReference="304" description="d h_max / d a[1] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[2]" valueReference="305" description="d h_max / d a[2] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[3]" valueReference="306" description="d h_max / d a[3] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[4]" valueReference="307" description="d h_max / d a[4] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[5]" valueReference="308" description="d h_max / d a[5] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[6]" valueReference="309" description="d h_max / d a[6] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[7]" valueReference="310" description="d h_max / d a[7] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[8]" valueReference="311" description="d h_max / d a[8] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[9]" valueReference="312" description="d h_max / d a[9] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[10]" valueReference="313" description="d h_max / d a[10] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[11]" valueReference="314" description="d h_max / d a[11] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_da[12]" valueReference="315" description="d h_max / d a[12] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[1]" valueReference="316" description="d h_max / d b[1] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[2]" valueReference="317" description="d h_max / d b[2] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[3]" valueReference="318" description="d h_max / d b[3] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[4]" valueReference="319" description="d h_max / d b[4] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[5]" valueReference="320" description="d h_max / d b[5] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[6]" valueReference="321" description="d h_max / d b[6] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[7]" valueReference="322" description="d h_max / d b[7] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[8]" valueReference="323" description="d h_max / d b[8] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[9]" valueReference="324" description="d h_max / d b[9] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[10]" valueReference="325" description="d h_max / d b[10] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[11]" valueReference="326" description="d h_max / d b[11] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_db[12]" valueReference="327" description="d h_max / d b[12] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[1]" valueReference="328" description="d h_max / d table_F[1] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[2]" valueReference="329" description="d h_max / d table_F[2] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[3]" valueReference="330" description="d h_max / d table_F[3] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[4]" valueReference="331" description="d h_max / d table_F[4] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[5]" valueReference="332" description="d h_max / d table_F[5] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[6]" valueReference="333" description="d h_max / d table_F[6] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[7]" valueReference="334" description="d h_max / d table_F[7] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[8]" valueReference="335" description="d h_max / d table_F[8] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[9]" valueReference="336" description="d h_max / d table_F[9] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[10]" valueReference="337" description="d h_max / d table_F[10] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[11]" valueReference="338" description="d h_max / d table_F[11] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[12]" valueReference="339" description="d h_max / d table_F[12] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[13]" valueReference="340" description="d h_max / d table_F[13] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[14]" valueReference="341" description="d h_max / d table_F[14] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[15]" valueReference="342" description="d h_max / d table_F[15] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[16]" valueReference="343" description="d h_max / d table_F[16] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[17]" valueReference="344" description="d h_max / d table_F[17] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[18]" valueReference="345" description="d h_max / d table_F[18] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[19]" valueReference="346" description="d h_max / d table_F[19] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[20]" valueReference="347" description="d h_max / d table_F[20] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[21]" valueReference="348" description="d h_max / d table_F[21] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[22]" valueReference="349" description="d h_max / d table_F[22] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[23]" valueReference="350" description="d h_max / d table_F[23] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[24]" valueReference="351" description="d h_max / d table_F[24] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[25]" valueReference="352" description="d h_max / d table_F[25] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[26]" valueReference="353" description="d h_max / d table_F[26] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[27]" valueReference="354" description="d h_max / d table_F[27] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[28]" valueReference="355" description="d h_max / d table_F[28] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[29]" valueReference="356" description="d h_max / d table_F[29] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[30]" valueReference="357" description="d h_max / d table_F[30] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[31]" valueReference="358" description="d h_max / d table_F[31] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[32]" valueReference="359" description="d h_max / d table_F[32] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[33]" valueReference="360" description="d h_max / d table_F[33] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[34]" valueReference="361" description="d h_max / d table_F[34] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[35]" valueReference="362" description="d h_max / d table_F[35] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[36]" valueReference="363" description="d h_max / d table_F[36] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[37]" valueReference="364" description="d h_max / d table_F[37] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[38]" valueReference="365" description="d h_max / d table_F[38] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[39]" valueReference="366" description="d h_max / d table_F[39] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[40]" valueReference="367" description="d h_max / d table_F[40] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[41]" valueReference="368" description="d h_max / d table_F[41] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[42]" valueReference="369" description="d h_max / d table_F[42] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[43]" valueReference="370" description="d h_max / d table_F[43] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[44]" valueReference="371" description="d h_max / d table_F[44] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[45]" valueReference="372" description="d h_max / d table_F[45] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[46]" valueReference="373" description="d h_max / d table_F[46] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[47]" valueReference="374" description="d h_max / d table_F[47] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[48]" valueReference="375" description="d h_max / d table_F[48] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[49]" valueReference="376" description="d h_max / d table_F[49] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[50]" valueReference="377" description="d h_max / d table_F[50] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[51]" valueReference="378" description="d h_max / d table_F[51] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[52]" valueReference="379" description="d h_max / d table_F[52] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[53]" valueReference="380" description="d h_max / d table_F[53] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[54]" valueReference="381" description="d h_max / d table_F[54] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[55]" valueReference="382" description="d h_max / d table_F[55] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[56]" valueReference="383" description="d h_max / d table_F[56] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[57]" valueReference="384" description="d h_max / d table_F[57] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[58]" valueReference="385" description="d h_max / d table_F[58] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[59]" valueReference="386" description="d h_max / d table_F[59] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[60]" valueReference="387" description="d h_max / d table_F[60] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[61]" valueReference="388" description="d h_max / d table_F[61] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[62]" valueReference="389" description="d h_max / d table_F[62] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[63]" valueReference="390" description="d h_max / d table_F[63] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dtable_F[64]" valueReference="391" description="d h_max / d table_F[64] with sensitivities on (0 otherwise), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="dh_max_dCD" valueReference="392" description="d h_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table), valid once apogee_reached" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(downrange)" valueReference="394" description="time derivative of the state downrange" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="447"/>
    </ScalarVariable>
    <ScalarVariable name="der(h)" valueReference="395" description="time derivative of the state h" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="321"/>
    </ScalarVariable>
    <ScalarVariable name="der(vx)" valueReference="396" description="time derivative of the state vx" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="325"/>
    </ScalarVariable>
    <ScalarVariable name="der(vz)" valueReference="397" description="time derivative of the state vz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="326"/>
    </ScalarVariable>
    <ScalarVariable name="der(m)" valueReference="398" description="time derivative of the state m (propellant flow)" causality="local" variability="continuous" initial="calculated">
      <Real unit="kg/s" derivative="327"/>
    </ScalarVariable>
    <ScalarVariable name="der(negative_impulse)" valueReference="399" description="time derivative of the state negative_impulse" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="340"/>
    </ScalarVariable>
    <ScalarVariable name="t_impact" valueReference="400" description="time of ground contact (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="v_impact" valueReference="401" description="speed at ground contact (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="east" valueReference="443" description="distance east of the pad (the landing point once landed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="north" valueReference="444" description="distance north of the pad (the landing point once landed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="downrange" valueReference="445" description="distance along the launch azimuth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="crossrange" valueReference="446" description="distance to the right of the launch azimuth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="447" description="horizontal velocity to the right of the launch azimuth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(crossrange)" valueReference="448" description="time derivative of the state crossrange" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="448"/>
    </ScalarVariable>
    <ScalarVariable name="der(vy)" valueReference="449" description="time derivative of the state vy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="449"/>
    </ScalarVariable>
    <ScalarVariable name="t_deploy[1]" valueReference="450" description="deployment time of recovery device 1 (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_deploy[2]" valueReference="451" description="deployment time of recovery device 2 (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_deploy[3]" valueReference="452" description="deployment time of recovery device 3 (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="t_deploy[4]" valueReference="453" description="deployment time of recovery device 4 (0 before)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="chutes_deployed" valueReference="454" description="number of recovery devices deployed" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="apogee_east" valueReference="455" description="distance east of the pad of the highest point so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="apogee_north" valueReference="456" description="distance north of the pad of the highest point so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da0" valueReference="457" description="d g_load_max / d a0 with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[1]" valueReference="458" description="d g_load_max / d a[1] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[2]" valueReference="459" description="d g_load_max / d a[2] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[3]" valueReference="460" description="d g_load_max / d a[3] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[4]" valueReference="461" description="d g_load_max / d a[4] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[5]" valueReference="462" description="d g_load_max / d a[5] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[6]" valueReference="463" description="d g_load_max / d a[6] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[7]" valueReference="464" description="d g_load_max / d a[7] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[8]" valueReference="465" description="d g_load_max / d a[8] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[9]" valueReference="466" description="d g_load_max / d a[9] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[10]" valueReference="467" description="d g_load_max / d a[10] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[11]" valueReference="468" description="d g_load_max / d a[11] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_da[12]" valueReference="469" description="d g_load_max / d a[12] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[1]" valueReference="470" description="d g_load_max / d b[1] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[2]" valueReference="471" description="d g_load_max / d b[2] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[3]" valueReference="472" description="d g_load_max / d b[3] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[4]" valueReference="473" description="d g_load_max / d b[4] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[5]" valueReference="474" description="d g_load_max / d b[5] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[6]" valueReference="475" description="d g_load_max / d b[6] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[7]" valueReference="476" description="d g_load_max / d b[7] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[8]" valueReference="477" description="d g_load_max / d b[8] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[9]" valueReference="478" description="d g_load_max / d b[9] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[10]" valueReference="479" description="d g_load_max / d b[10] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[11]" valueReference="480" description="d g_load_max / d b[11] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_db[12]" valueReference="481" description="d g_load_max / d b[12] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[1]" valueReference="482" description="d g_load_max / d table_F[1] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[2]" valueReference="483" description="d g_load_max / d table_F[2] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[3]" valueReference="484" description="d g_load_max / d table_F[3] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[4]" valueReference="485" description="d g_load_max / d table_F[4] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[5]" valueReference="486" description="d g_load_max / d table_F[5] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[6]" valueReference="487" description="d g_load_max / d table_F[6] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[7]" valueReference="488" description="d g_load_max / d table_F[7] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[8]" valueReference="489" description="d g_load_max / d table_F[8] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[9]" valueReference="490" description="d g_load_max / d table_F[9] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[10]" valueReference="491" description="d g_load_max / d table_F[10] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[11]" valueReference="492" description="d g_load_max / d table_F[11] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[12]" valueReference="493" description="d g_load_max / d table_F[12] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[13]" valueReference="494" description="d g_load_max / d table_F[13] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[14]" valueReference="495" description="d g_load_max / d table_F[14] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[15]" valueReference="496" description="d g_load_max / d table_F[15] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[16]" valueReference="497" description="d g_load_max / d table_F[16] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[17]" valueReference="498" description="d g_load_max / d table_F[17] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[18]" valueReference="499" description="d g_load_max / d table_F[18] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[19]" valueReference="500" description="d g_load_max / d table_F[19] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[20]" valueReference="501" description="d g_load_max / d table_F[20] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[21]" valueReference="502" description="d g_load_max / d table_F[21] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[22]" valueReference="503" description="d g_load_max / d table_F[22] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[23]" valueReference="504" description="d g_load_max / d table_F[23] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[24]" valueReference="505" description="d g_load_max / d table_F[24] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[25]" valueReference="506" description="d g_load_max / d table_F[25] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[26]" valueReference="507" description="d g_load_max / d table_F[26] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[27]" valueReference="508" description="d g_load_max / d table_F[27] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[28]" valueReference="509" description="d g_load_max / d table_F[28] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[29]" valueReference="510" description="d g_load_max / d table_F[29] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[30]" valueReference="511" description="d g_load_max / d table_F[30] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[31]" valueReference="512" description="d g_load_max / d table_F[31] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[32]" valueReference="513" description="d g_load_max / d table_F[32] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[33]" valueReference="514" description="d g_load_max / d table_F[33] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[34]" valueReference="515" description="d g_load_max / d table_F[34] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[35]" valueReference="516" description="d g_load_max / d table_F[35] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[36]" valueReference="517" description="d g_load_max / d table_F[36] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[37]" valueReference="518" description="d g_load_max / d table_F[37] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[38]" valueReference="519" description="d g_load_max / d table_F[38] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[39]" valueReference="520" description="d g_load_max / d table_F[39] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[40]" valueReference="521" description="d g_load_max / d table_F[40] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[41]" valueReference="522" description="d g_load_max / d table_F[41] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[42]" valueReference="523" description="d g_load_max / d table_F[42] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[43]" valueReference="524" description="d g_load_max / d table_F[43] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[44]" valueReference="525" description="d g_load_max / d table_F[44] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[45]" valueReference="526" description="d g_load_max / d table_F[45] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[46]" valueReference="527" description="d g_load_max / d table_F[46] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[47]" valueReference="528" description="d g_load_max / d table_F[47] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[48]" valueReference="529" description="d g_load_max / d table_F[48] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[49]" valueReference="530" description="d g_load_max / d table_F[49] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[50]" valueReference="531" description="d g_load_max / d table_F[50] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[51]" valueReference="532" description="d g_load_max / d table_F[51] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[52]" valueReference="533" description="d g_load_max / d table_F[52] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[53]" valueReference="534" description="d g_load_max / d table_F[53] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[54]" valueReference="535" description="d g_load_max / d table_F[54] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[55]" valueReference="536" description="d g_load_max / d table_F[55] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[56]" valueReference="537" description="d g_load_max / d table_F[56] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[57]" valueReference="538" description="d g_load_max / d table_F[57] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[58]" valueReference="539" description="d g_load_max / d table_F[58] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[59]" valueReference="540" description="d g_load_max / d table_F[59] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[60]" valueReference="541" description="d g_load_max / d table_F[60] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[61]" valueReference="542" description="d g_load_max / d table_F[61] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[62]" valueReference="543" description="d g_load_max / d table_F[62] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[63]" valueReference="544" description="d g_load_max / d table_F[63] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dtable_F[64]" valueReference="545" description="d g_load_max / d table_F[64] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/N"/>
    </ScalarVariable>
    <ScalarVariable name="dg_load_max_dCD" valueReference="546" description="d g_load_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da0" valueReference="547" description="d q_max / d a0 with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[1]" valueReference="548" description="d q_max / d a[1] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[2]" valueReference="549" description="d q_max / d a[2] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[3]" valueReference="550" description="d q_max / d a[3] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[4]" valueReference="551" description="d q_max / d a[4] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[5]" valueReference="552" description="d q_max / d a[5] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[6]" valueReference="553" description="d q_max / d a[6] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[7]" valueReference="554" description="d q_max / d a[7] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[8]" valueReference="555" description="d q_max / d a[8] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[9]" valueReference="556" description="d q_max / d a[9] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[10]" valueReference="557" description="d q_max / d a[10] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[11]" valueReference="558" description="d q_max / d a[11] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_da[12]" valueReference="559" description="d q_max / d a[12] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[1]" valueReference="560" description="d q_max / d b[1] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[2]" valueReference="561" description="d q_max / d b[2] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[3]" valueReference="562" description="d q_max / d b[3] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[4]" valueReference="563" description="d q_max / d b[4] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[5]" valueReference="564" description="d q_max / d b[5] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[6]" valueReference="565" description="d q_max / d b[6] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[7]" valueReference="566" description="d q_max / d b[7] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[8]" valueReference="567" description="d q_max / d b[8] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[9]" valueReference="568" description="d q_max / d b[9] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[10]" valueReference="569" description="d q_max / d b[10] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[11]" valueReference="570" description="d q_max / d b[11] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_db[12]" valueReference="571" description="d q_max / d b[12] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[1]" valueReference="572" description="d q_max / d table_F[1] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[2]" valueReference="573" description="d q_max / d table_F[2] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[3]" valueReference="574" description="d q_max / d table_F[3] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[4]" valueReference="575" description="d q_max / d table_F[4] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[5]" valueReference="576" description="d q_max / d table_F[5] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[6]" valueReference="577" description="d q_max / d table_F[6] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[7]" valueReference="578" description="d q_max / d table_F[7] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[8]" valueReference="579" description="d q_max / d table_F[8] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[9]" valueReference="580" description="d q_max / d table_F[9] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[10]" valueReference="581" description="d q_max / d table_F[10] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[11]" valueReference="582" description="d q_max / d table_F[11] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[12]" valueReference="583" description="d q_max / d table_F[12] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[13]" valueReference="584" description="d q_max / d table_F[13] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[14]" valueReference="585" description="d q_max / d table_F[14] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[15]" valueReference="586" description="d q_max / d table_F[15] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[16]" valueReference="587" description="d q_max / d table_F[16] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[17]" valueReference="588" description="d q_max / d table_F[17] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[18]" valueReference="589" description="d q_max / d table_F[18] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[19]" valueReference="590" description="d q_max / d table_F[19] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[20]" valueReference="591" description="d q_max / d table_F[20] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[21]" valueReference="592" description="d q_max / d table_F[21] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[22]" valueReference="593" description="d q_max / d table_F[22] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[23]" valueReference="594" description="d q_max / d table_F[23] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[24]" valueReference="595" description="d q_max / d table_F[24] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[25]" valueReference="596" description="d q_max / d table_F[25] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[26]" valueReference="597" description="d q_max / d table_F[26] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[27]" valueReference="598" description="d q_max / d table_F[27] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[28]" valueReference="599" description="d q_max / d table_F[28] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[29]" valueReference="600" description="d q_max / d table_F[29] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[30]" valueReference="601" description="d q_max / d table_F[30] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[31]" valueReference="602" description="d q_max / d table_F[31] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[32]" valueReference="603" description="d q_max / d table_F[32] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[33]" valueReference="604" description="d q_max / d table_F[33] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[34]" valueReference="605" description="d q_max / d table_F[34] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[35]" valueReference="606" description="d q_max / d table_F[35] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[36]" valueReference="607" description="d q_max / d table_F[36] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[37]" valueReference="608" description="d q_max / d table_F[37] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[38]" valueReference="609" description="d q_max / d table_F[38] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[39]" valueReference="610" description="d q_max / d table_F[39] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[40]" valueReference="611" description="d q_max / d table_F[40] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[41]" valueReference="612" description="d q_max / d table_F[41] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[42]" valueReference="613" description="d q_max / d table_F[42] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[43]" valueReference="614" description="d q_max / d table_F[43] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[44]" valueReference="615" description="d q_max / d table_F[44] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[45]" valueReference="616" description="d q_max / d table_F[45] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[46]" valueReference="617" description="d q_max / d table_F[46] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[47]" valueReference="618" description="d q_max / d table_F[47] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[48]" valueReference="619" description="d q_max / d table_F[48] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[49]" valueReference="620" description="d q_max / d table_F[49] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[50]" valueReference="621" description="d q_max / d table_F[50] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[51]" valueReference="622" description="d q_max / d table_F[51] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[52]" valueReference="623" description="d q_max / d table_F[52] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[53]" valueReference="624" description="d q_max / d table_F[53] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[54]" valueReference="625" description="d q_max / d table_F[54] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[55]" valueReference="626" description="d q_max / d table_F[55] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[56]" valueReference="627" description="d q_max / d table_F[56] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[57]" valueReference="628" description="d q_max / d table_F[57] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[58]" valueReference="629" description="d q_max / d table_F[58] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[59]" valueReference="630" description="d q_max / d table_F[59] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[60]" valueReference="631" description="d q_max / d table_F[60] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[61]" valueReference="632" description="d q_max / d table_F[61] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[62]" valueReference="633" description="d q_max / d table_F[62] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[63]" valueReference="634" description="d q_max / d table_F[63] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dtable_F[64]" valueReference="635" description="d q_max / d table_F[64] with sensitivities on (0 otherwise)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m2"/>
    </ScalarVariable>
    <ScalarVariable name="dq_max_dCD" valueReference="636" description="d q_max / d CD with sensitivities on (0 otherwise; 0 with drag_model = mach_table)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
    </Outputs>
    <Derivatives>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
