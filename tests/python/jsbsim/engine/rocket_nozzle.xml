<?xml version="1.0"?>
<!--
  Nozzle of the sounding rocket (the paper's third JSBSim file). The exit area is zero so
  that FGNozzle adds no pressure thrust (F = F_vac - p_ambient * A_exit = F_vac): thrust does
  not depend on altitude, as in the paper's equations.
-->
<nozzle name="Rocket3DOF nozzle">
  <area unit="M2"> 0.0 </area>
</nozzle>
