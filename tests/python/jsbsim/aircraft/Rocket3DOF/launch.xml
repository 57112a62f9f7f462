<?xml version="1.0"?>
<!--
  Initial conditions (the paper's fourth JSBSim file): at rest on the ground, pitched
  89.99 deg, heading north, at latitude 0 / longitude 0. V0 = 0 is fine for JSBSim: the
  thrust is body-fixed, so there is no 1/V singularity as in the 3-DOF gamma equation.
-->
<initialize name="launch">
  <ubody unit="M/SEC"> 0.0 </ubody>
  <vbody unit="M/SEC"> 0.0 </vbody>
  <wbody unit="M/SEC"> 0.0 </wbody>
  <latitude unit="DEG"> 0.0 </latitude>
  <longitude unit="DEG"> 0.0 </longitude>
  <phi unit="DEG"> 0.0 </phi>
  <theta unit="DEG"> 89.99 </theta>
  <psi unit="DEG"> 0.0 </psi>
  <altitude unit="M"> 0.0 </altitude>
</initialize>
