<?xml version="1.0"?>
<!-- Trim of case case3-clean (Case 3, clean: 1.5 deg nose-up elevator overshoot for 4 s at the start of the climb, 100 s), written by pyicing generate. -->
<initialize name="reset-case3-clean">
  <altitudeMSL unit="FT"> 15000.0 </altitudeMSL>
  <vc unit="KTS"> 113.0 </vc>
  <gamma unit="DEG"> 0.83654887 </gamma>
  <alpha unit="DEG"> 4.605117939 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
