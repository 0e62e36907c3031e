<?xml version="1.0"?>
<!-- Trim of case case1-clean (Cases 1-2, clean: Table 3 climb at the paper's climb power, 700 s), written by pyicing generate. -->
<initialize name="reset-case1-clean">
  <altitudeMSL unit="FT"> 15000.0 </altitudeMSL>
  <vc unit="KTS"> 113.0 </vc>
  <gamma unit="DEG"> 0.83654887 </gamma>
  <alpha unit="DEG"> 4.605117939 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
