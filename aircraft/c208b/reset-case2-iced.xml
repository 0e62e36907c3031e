<?xml version="1.0"?>
<!-- Trim of case case2-iced (Case 2, wing 70 % and tail 40 % iced), written by pyicing generate. -->
<initialize name="reset-case2-iced">
  <altitudeMSL unit="FT"> 15000.0 </altitudeMSL>
  <vc unit="KTS"> 113.0 </vc>
  <gamma unit="DEG"> 0.347129913 </gamma>
  <alpha unit="DEG"> 5.142772913 </alpha>
  <beta unit="DEG"> 0.0 </beta>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
</initialize>
