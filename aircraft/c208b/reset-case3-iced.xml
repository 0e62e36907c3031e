<?xml version="1.0"?>
<!-- Trim of case case3-iced (Case 3, fully iced: the same overshoot), written by pyicing generate. -->
<initialize name="reset-case3-iced">
  <altitudeMSL unit="FT"> 15000.0 </altitudeMSL>
  <vc unit="KTS"> 113.0 </vc>
  <gamma unit="DEG"> 0.124928932 </gamma>
  <alpha unit="DEG"> 5.398573905 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
