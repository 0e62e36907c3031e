<?xml version="1.0"?>
<!--
  Trim point written by pyicing trim (altitude_ft = 4631.0, airspeed_kts = 101.92, airspeed_type = true, weight_lbs = 7591.0, cg_fraction = 0.291, gamma_deg = 0.0):
  7591 lb at 0.291 cbar, power lever 0.361645,
  elevator command -0.116634 (-2.9158 deg),
  rate of climb 0.00 ft/min. A script using it sets those controls and the
  loading (loading/gross-weight-lbs, loading/cg-fraction-mac) in its <run> section.
-->
<initialize name="c208b trim">
  <altitudeMSL unit="FT"> 4631.0 </altitudeMSL>
  <vt unit="FT/SEC"> 172.021585008 </vt>
  <gamma unit="DEG"> 0.0 </gamma>
  <alpha unit="DEG"> 6.536589021 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
