<?xml version="1.0"?>
<!-- Trim of case fc1-singlet (Verification elevator singlet at FC1 (Table 2): -2 deg (nose up) for 1 s at t = 5 s, 60 s, level), written by pyicing generate. -->
<initialize name="reset-fc1-singlet">
  <altitudeMSL unit="FT"> 4631.0 </altitudeMSL>
  <vt unit="FT/SEC"> 172.021585008 </vt>
  <gamma unit="DEG"> 0.0 </gamma>
  <alpha unit="DEG"> 6.536589021 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
