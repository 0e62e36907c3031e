<?xml version="1.0"?>
<!--
  Cessna 208B Super Cargomaster with per-surface airframe ice: the pyicing JSBSim model
  (Lampton & Valasek, "Prediction of Icing Effects on the Dynamic Response of Light
  Airplanes", JGCD 30(3), 2007) as a FlightGear aircraft.

  Copyright (C) the pyicing developers. License: LGPL-2.1-or-later (GNU Lesser General
  Public License, version 2.1 or, at your option, any later version); the full text is
  LICENSE in this folder.

  GENERATED FILE: do not edit. Written by `pyicing flightgear` (pyicing ${version},
  ${git}) from the repository's JSBSim model and pyicing/templates/flightgear/; edit those
  and assemble again.

  The start is pyicing's trim at
    ${start_label}.
  FlightGear's JSBSim trims an in-air start with JSBSim's own trim, which moves the power
  only through a JSBSim <engine>, and this airplane's powerplant is a system. So the
  power lever and elevator of pyicing's trim are the controls' initial values, the engine
  levers reach the model from its first frame (aliases below), the loading is preset,
  JSBSim's initial condition gets the calibrated airspeed and the angle of attack, and
  the pitch attitude equals the angle of attack (level flight). FlightGear's trim then
  finds the power balanced and only refines the angle of attack and pitch trim to
  FlightGear's air. Another altitude or speed on the command line starts at this angle of
  attack and these controls, untrimmed (FlightGear's trim cannot move the power).
  docs/flightgear.md of pyicing explains each step.
-->
<PropertyList>
  <sim>
    <description>Cessna 208B Super Cargomaster (pyicing airframe icing)</description>
    <long-description>The pyicing model of the Cessna 208B Super Cargomaster: the PT6A-114A turboprop and its propeller as a table-driven system, longitudinal aerodynamics derived from the Lampton and Valasek (2007) linear models, and per-surface airframe ice (wing, each half-wing, horizontal and vertical tail severities, ice build-up, de-icing boots, iced stall). Menu "C208B icing" sets the ice.</long-description>
    <author>pyicing developers</author>
    <status>development</status>
    <aircraft-version>${version}</aircraft-version>
    <minimum-fg-version>2020.3</minimum-fg-version>
    <tags>
      <tag>cessna</tag>
      <tag>ga</tag>
      <tag>turboprop</tag>
      <tag>single-engine</tag>
      <tag>high-wing</tag>
      <tag>fixed-gear</tag>
      <tag>research</tag>
    </tags>
    <flight-model>jsb</flight-model>
    <aero>c208b</aero>
    <thumbnail>thumbnail.png</thumbnail>

    <model>
      <path>Aircraft/c208b/Models/c208b.xml</path>
    </model>

    <!-- Cockpit view at the model's EYEPOINT (view offsets: x right, y up, z aft, metres). -->
    <view n="0">
      <internal type="bool" archive="y">true</internal>
      <config>
        <x-offset-m archive="y" type="double">${eye_x_m}</x-offset-m>
        <y-offset-m archive="y" type="double">${eye_y_m}</y-offset-m>
        <z-offset-m archive="y" type="double">${eye_z_m}</z-offset-m>
        <pitch-offset-deg type="double">-8</pitch-offset-deg>
        <default-field-of-view-deg type="double">70</default-field-of-view-deg>
      </config>
    </view>
    <!-- Helicopter and chase views look at the centre of gravity of the start. -->
    <view n="1">
      <config>
        <target-y-offset-m archive="y" type="double">${target_y_m}</target-y-offset-m>
        <target-z-offset-m archive="y" type="double">${target_z_m}</target-z-offset-m>
      </config>
    </view>
    <view n="2">
      <config>
        <target-y-offset-m archive="y" type="double">${target_y_m}</target-y-offset-m>
        <target-z-offset-m archive="y" type="double">${target_z_m}</target-z-offset-m>
      </config>
    </view>
    <chase-distance-m type="double" archive="y">-30</chase-distance-m>

    <!-- The HUD ('h') shows the ice, the stall margins and the powerplant. -->
    <hud>
      <path n="1">Aircraft/c208b/Huds/c208b-icing.xml</path>
      <visibility n="1" type="bool">true</visibility>
    </hud>

    <menubar>
      <default>
        <menu n="100">
          <label>C208B icing</label>
          <enabled type="bool">true</enabled>
          <item>
            <label>Airframe ice and boots</label>
            <binding>
              <command>dialog-show</command>
              <dialog-name>c208b-icing</dialog-name>
            </binding>
          </item>
          <item>
            <label>Clean the airframe</label>
            <binding>
              <command>nasal</command>
              <script>c208b.ice(0, 0, 0)</script>
            </binding>
          </item>${pushover_menu}
        </menu>
      </default>
    </menubar>

    <presets>
      <pitch-deg type="double">${pitch_deg}</pitch-deg>
      <glideslope-deg type="double">0</glideslope-deg>
    </presets>
  </sim>

  <controls>
    <flight>
      <elevator type="double">${elevator_cmd_norm}</elevator>
      <elevator-trim type="double">0</elevator-trim>
      <aileron type="double">0</aileron>
      <rudder type="double">0</rudder>
      <flaps type="double">${flaps_norm}</flaps>
    </flight>
    <engines>
      <engine n="0">
        <throttle type="double">${throttle_norm}</throttle>
        <propeller-pitch type="double">${propeller_norm}</propeller-pitch>
        <!-- Typed: the model's fcs/feather-cmd-norm reads it through an alias, as 1 or 0. -->
        <feather type="bool">false</feather>
      </engine>
    </engines>
  </controls>

  <engines>
    <engine n="0">
      <!-- The powerplant system has no start or shutdown: the engine always runs. -->
      <running type="bool">true</running>
    </engine>
  </engines>

  <!-- FlightGear 2020.3 hands its weather to JSBSim once more while it initializes the FDM,
       before the weather has settled, and the initial condition's calibrated airspeed is
       turned into a true airspeed in that atmosphere (measured: 113 KCAS at 15,000 ft in
       ISA weather started at 109.98 KCAS). Off, the initial condition is computed in
       JSBSim's standard atmosphere; from the first frame on, the weather still sets the
       FDM's temperature and pressure (FGJSBsim::copy_to_JSBsim does that every frame). -->
  <environment>
    <params>
      <control-fdm-atmosphere type="bool">false</control-fdm-atmosphere>
    </params>
  </environment>

  <fdm>
    <jsbsim>
      <!-- Values for the model's own inputs before it loads: JSBSim keeps a node it finds
           (and says the property "is already defined"), so the start is flown at this
           loading from its first frame; set after the FDM is up, it would take effect only
           at the loading channel's next 10 Hz frame, a jolt of the FC1 default weight. -->
      <!-- The engine levers (pyicing/flightgear/bindings.py, ENGINE_CONTROLS): aliases
           before the model loads, so that JSBSim's own trim at start-up already flies the
           lever (and a powerplant with spool-up dynamics starts spooled to it). -->
${control_aliases}
      <loading>
        <gross-weight-lbs type="double">${weight_lbs}</gross-weight-lbs>
        <cg-fraction-mac type="double">${cg_fraction}</cg-fraction-mac>
      </loading>
      <!-- JSBSim's initial condition, bound when the FDM is made (before the presets are
           applied): the calibrated airspeed first, so that the angle of attack is set on a
           moving airplane; FlightGear's presets then keep it. -->
      <ic>
        <vc-kts type="double">${vc_kts}</vc-kts>
        <alpha-deg type="double">${alpha_deg}</alpha-deg>
      </ic>
    </jsbsim>
  </fdm>

  <c208b>
    <!-- The trim the start holds (pyicing ${version}), for reference. -->
    <trim>
      <condition type="string">${start_label}</condition>
      <alpha-deg type="double">${alpha_deg}</alpha-deg>
      <theta-deg type="double">${pitch_deg}</theta-deg>
      <elevator-cmd-norm type="double">${elevator_cmd_norm}</elevator-cmd-norm>
      <throttle-norm type="double">${throttle_norm}</throttle-norm>
      <shaft-power-hp type="double">${shaft_power_hp}</shaft-power-hp>
    </trim>
    <!-- The dialog's ice encounter: final severities and build-up time. The half-wings'
         severities are used only with the dialog's "Asymmetric wing" box ticked. -->
    <icing>
      <wing-severity type="double">1</wing-severity>
      <tail-severity type="double">1</tail-severity>
      <left-wing-severity type="double">1</left-wing-severity>
      <right-wing-severity type="double">0.3</right-wing-severity>
      <vertical-tail-severity type="double">0</vertical-tail-severity>
      <asymmetric type="bool">false</asymmetric>
      <transient-time-sec type="double">0</transient-time-sec>
    </icing>
  </c208b>

  <nasal>
    <c208b>
      <file>Aircraft/c208b/Nasal/c208b.nas</file>
    </c208b>
  </nasal>
</PropertyList>
