<?xml version="1.0"?>
<!--
  Sounding rocket of the paper (Table 1), written for JSBSim 1.3.x as a point mass:
  the paper's first JSBSim file (metrics, mass balance, propulsion, aerodynamics).

  * Reference area Sw = S_ref = pi/4 * 0.131^2 = 0.01348 m2 (d = 131 mm), L = 3 m.
  * Mass: empty 23.84 kg + 10.84 kg propellant in one tank = 34.68 kg at lift-off.
  * Aerodynamics: drag only, D = CD * qbar * Sw with CD = 0.24059 (CL = 0: no LIFT axis,
    no side force, no moments).
  * Point mass: the CG, the aerodynamic reference point, the tank and the engine all sit at
    the same station, so neither drag nor thrust makes a moment, the body keeps its launch
    attitude (pitch 89.99 deg) and the thrust acts along the body x axis through the CG.
    (The paper's 3-DOF model points the thrust along the velocity; the two directions
    differ by less than 0.05 deg during the burn, a cos() effect of 1e-7.)
  * The moments of inertia are those of a 3 m rod; they only have to be non-zero.
  * Propulsion: a solid rocket (rocket_motor.xml: Isp and thrust over burned propellant)
    with a nozzle of zero exit area (rocket_nozzle.xml). The engine file is regenerated
    by jsbsim_rocket.py for each thrust profile; the committed one is the neutral curve.
  * No ground reactions: the rocket starts at h = 0 with thrust well above its weight, and
    the flight is stopped at apogee.
  The planet (flat, non-rotating, g = 9.81) is a separate file, ../../planet/flat_earth.xml,
  loaded with fdm.load_planet() so the same aircraft can also fly JSBSim's default Earth.
-->
<fdm_config name="Rocket3DOF" version="2.0" release="ALPHA"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author> project tests (after Abdulkerim's appendix) </author>
    <description> 3-DOF point-mass sounding rocket, drag from CD alone </description>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 0.01348 </wingarea>
    <wingspan unit="M"> 0.131 </wingspan>
    <chord unit="M"> 3.0 </chord>
    <htailarea unit="M2"> 0.0 </htailarea>
    <htailarm unit="M"> 0.0 </htailarm>
    <vtailarea unit="M2"> 0.0 </vtailarea>
    <vtailarm unit="M"> 0.0 </vtailarm>
    <location name="AERORP" unit="M">
      <x> 1.5508 </x> <y> 0.0 </y> <z> 0.0 </z>
    </location>
  </metrics>

  <mass_balance>
    <ixx unit="KG*M2"> 0.0744 </ixx>
    <iyy unit="KG*M2"> 26.01 </iyy>
    <izz unit="KG*M2"> 26.01 </izz>
    <emptywt unit="KG"> 23.84 </emptywt>
    <location name="CG" unit="M">
      <x> 1.5508 </x> <y> 0.0 </y> <z> 0.0 </z>
    </location>
  </mass_balance>

  <ground_reactions/>

  <propulsion>
    <engine file="rocket_motor">
      <!-- no <location>/<orient> here: JSBSim uses the thruster's (and warns otherwise) -->
      <feed> 0 </feed>
      <thruster file="rocket_nozzle">
        <location unit="M">
          <x> 1.5508 </x> <y> 0.0 </y> <z> 0.0 </z>
        </location>
        <orient unit="DEG">
          <roll> 0.0 </roll> <pitch> 0.0 </pitch> <yaw> 0.0 </yaw>
        </orient>
      </thruster>
    </engine>
    <tank type="FUEL"> <!-- the solid propellant grain -->
      <location unit="M">
        <x> 1.5508 </x> <y> 0.0 </y> <z> 0.0 </z>
      </location>
      <capacity unit="KG"> 10.84 </capacity>
      <contents unit="KG"> 10.84 </contents>
    </tank>
  </propulsion>

  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/drag_CD">
        <description> D = qbar * Sw * CD </description>
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <value> 0.24059 </value>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <!-- empty: a point mass has no aerodynamic moments (declaring the body moment axes
           also stops JSBSim announcing that it chose them by default) -->
    </axis>
  </aerodynamics>
</fdm_config>
