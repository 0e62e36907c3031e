<?xml version="1.0"?>
<!--
  The display an ice-identification system would drive (docs/identify.md, "Stall
  predictions"): the identified wing and tail severities, the predicted iced stall angles
  and the 1 g stall speed at the current weight, each with its 95 % interval, and whether
  each surface was identifiable (1) or not (0, its estimate then held at clean and not to be
  shown as a number). pyicing.identify.stall.publish writes them from an identification;
  nothing in the model reads them. All 0 until written.
-->
<system name="C208B ice identification display">
  <property value="0">identify/wing-severity-est</property>
  <property value="0">identify/wing-severity-lo</property>
  <property value="0">identify/wing-severity-hi</property>
  <property value="0">identify/tail-severity-est</property>
  <property value="0">identify/tail-severity-lo</property>
  <property value="0">identify/tail-severity-hi</property>
  <property value="0">identify/wing-alpha-stall-est-deg</property>
  <property value="0">identify/wing-alpha-stall-lo-deg</property>
  <property value="0">identify/wing-alpha-stall-hi-deg</property>
  <property value="0">identify/tail-alpha-stall-est-deg</property>
  <property value="0">identify/tail-alpha-stall-lo-deg</property>
  <property value="0">identify/tail-alpha-stall-hi-deg</property>
  <property value="0">identify/stall-speed-est-kcas</property>
  <property value="0">identify/stall-speed-lo-kcas</property>
  <property value="0">identify/stall-speed-hi-kcas</property>
  <property value="0">identify/wing-identifiable</property>
  <property value="0">identify/tail-identifiable</property>
</system>
