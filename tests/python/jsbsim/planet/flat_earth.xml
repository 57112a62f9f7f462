<?xml version="1.0"?>
<!--
  A "flat", non-rotating Earth with constant gravity for JSBSim 1.3.x, matching the
  paper's assumptions (flat Earth, no rotation, g = 9.81 m/s2 constant).

  JSBSim always flies over an ellipsoid with point-mass (+J2) gravity, so the closest
  equivalent of a flat Earth is a huge sphere:
    radius R = 1e10 m        (1570 Earth radii: over a 12.7 km climb GM/(R+h)^2 falls by
                              2h/R = 2.5e-6 relative, about 2 cm of apogee; the double
                              precision of the ECEF position is still 2e-6 m)
    GM = g * R^2 = 9.81e20 m3/s2   (so GM/R^2 = 9.81 m/s2 at sea level exactly)
    rotation_rate = 0        (no Coriolis, no centrifugal term)
    J2 = 0                   (a sphere; with J2 = 0 JSBSim's "WGS84" gravity is GM/r^2)
  FGInertial::Load reads exactly these elements (equatorial_radius/semimajor_axis,
  polar_radius/semiminor_axis, rotation_rate, GM, J2); FGFDMExec::LoadPlanet accepts this
  file on its own (fdm.load_planet) or as a <planet> element inside <fdm_config>.
  The standard atmosphere does not depend on the planet: FGStandardAtmosphere converts the
  geometric altitude to geopotential with the ISA 1976 radius 6356766 m whatever R is.
-->
<planet name="FlatEarth">
  <equatorial_radius unit="M"> 1.0e10 </equatorial_radius>
  <polar_radius unit="M"> 1.0e10 </polar_radius>
  <rotation_rate unit="RAD/SEC"> 0.0 </rotation_rate>
  <GM unit="M3/SEC2"> 9.81e20 </GM>
  <J2> 0.0 </J2>
</planet>
