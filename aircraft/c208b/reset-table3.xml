<?xml version="1.0"?>
<!--
  Trim point written by pyicing trim (altitude_ft = 15000.0, airspeed_kts = 113.0, airspeed_type = calibrated, weight_lbs = 8704.0, cg_fraction = 0.34, rate_of_climb_fpm = 210.0):
  8704 lb at 0.340 cbar, power lever 0.846194,
  elevator command 0.002904 (0.0581 deg),
  rate of climb 210.00 ft/min. A script using it sets those controls and the
  loading (loading/gross-weight-lbs, loading/cg-fraction-mac) in its <run> section.
-->
<initialize name="c208b trim">
  <altitudeMSL unit="FT"> 15000.0 </altitudeMSL>
  <vc unit="KTS"> 113.0 </vc>
  <gamma unit="DEG"> 0.83654887 </gamma>
  <alpha unit="DEG"> 4.605117939 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
