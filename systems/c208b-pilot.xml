<?xml version="1.0"?>
<!--
  Pilot of the C208B for the paper's maneuvers: an elevator input generator, the
  climb pilot of cases 1-3, and a replay input (pilot/replay/elevator-deg, set each step
  by Python to fly a recorded elevator history). Both add an elevator angle, pilot/elevator-offset-deg, to the
  elevator the flight controls command (c208b.xml, channel Pitch). With both off (the
  default) the offset is exactly 0 and the airplane flies as without this system.

  Elevator input (pilot/input/*), angle in degrees, trailing edge down positive:
    shape 0 none, 1 step, 2 singlet (a pulse of duration-sec), 3 doublet (+amplitude for
    half the duration, then -amplitude), 4 ramp (0 to amplitude over duration-sec, then
    held), 5 table (the time history pilot/input/history below, its time scaled to
    duration-sec, linear between its points; shipped: a 3-2-1-1 multistep); it starts
    at start-time-sec. The same input can move the power lever: power-amplitude-norm
    (power lever units, default 0) times the same shape is added to the power lever the
    script commands (fcs/throttle-offset-norm, read by engine/pt6a-114a.xml).
  Climb pilot (pilot/climb/*): holds calibrated airspeed with small elevator inputs, as
  the paper's pilot holds 113 kn in the climb with the autopilot disengaged:
    elevator = -(kp * e + ki * integral(e) + kd * de/dt),  e = vc - target (kn),
  clipped to +/- authority-deg. Airspeed above the target pulls the nose up. The gains
  (0.05 deg/kn, 0.005 deg/(kn s), 1.0 deg/(kn/s)) are a gentle loop much slower than
  the short period; the speed-trend term is what a pilot watching the airspeed trend
  does, and it damps the phugoid (without it the loop leaves the phugoid undamped
  after case 3's overshoot). The authority of 2 deg keeps the inputs "small" (the
  paper's 700 s climb uses at most 0.2 deg). The pilot starts at
  pilot/climb/start-time-sec: case 3 sets it to the end of the overshoot, so that the
  speed hold does not cancel, while it is flown, the overcontrol the case is about.
-->
<system name="C208B pilot">
  <property value="0">pilot/input/shape</property>
  <property value="0.0">pilot/input/amplitude-deg</property>
  <property value="0.0">pilot/input/start-time-sec</property>
  <property value="1.0">pilot/input/duration-sec</property>
  <property value="0.0">pilot/input/power-amplitude-norm</property>

  <!-- Replay: an elevator time history written by Python each step (pyicing.paper.cases). -->
  <property value="0.0">pilot/replay/elevator-deg</property>

  <property value="0">pilot/climb/engage</property>
  <!-- The pilot starts holding airspeed at this time (case 3: after the overshoot). -->
  <property value="0.0">pilot/climb/start-time-sec</property>
  <property value="113.0">pilot/climb/target-kcas</property>
  <property value="0.05">pilot/climb/kp-deg_per_kt</property>
  <property value="0.005">pilot/climb/ki-deg_per_kt_sec</property>
  <property value="1.0">pilot/climb/kd-deg_per_kt_per_sec</property>
  <property value="2.0">pilot/climb/authority-deg</property>

  <channel name="Elevator input" execute="pilot/input/shape">
    <fcs_function name="pilot/input/time-in-sec">
      <function>
        <difference>
          <property>simulation/sim-time-sec</property>
          <property>pilot/input/start-time-sec</property>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="pilot/input/time-fraction">
      <function>
        <quotient>
          <property>pilot/input/time-in-sec</property>
          <max>
            <property>pilot/input/duration-sec</property>
            <value> 1e-6 </value>
          </max>
        </quotient>
      </function>
    </fcs_function>
    <!-- The input's shape, of unit amplitude. -->
    <fcs_function name="pilot/input/unit-shape">
      <function>
        <ifthen>
          <lt>
            <property>pilot/input/time-in-sec</property>
            <value> 0.0 </value>
          </lt>
          <value> 0.0 </value>
          <product>
            <value> 1.0 </value>
            <sum>
              <!-- step -->
              <eq>
                <property>pilot/input/shape</property>
                <value> 1 </value>
              </eq>
              <!-- singlet -->
              <and>
                <eq>
                  <property>pilot/input/shape</property>
                  <value> 2 </value>
                </eq>
                <lt>
                  <property>pilot/input/time-in-sec</property>
                  <property>pilot/input/duration-sec</property>
                </lt>
              </and>
              <!-- doublet: +1 for the first half, -1 for the second -->
              <product>
                <and>
                  <eq>
                    <property>pilot/input/shape</property>
                    <value> 3 </value>
                  </eq>
                  <lt>
                    <property>pilot/input/time-in-sec</property>
                    <property>pilot/input/duration-sec</property>
                  </lt>
                </and>
                <ifthen>
                  <lt>
                    <product>
                      <value> 2.0 </value>
                      <property>pilot/input/time-in-sec</property>
                    </product>
                    <property>pilot/input/duration-sec</property>
                  </lt>
                  <value> 1.0 </value>
                  <value> -1.0 </value>
                </ifthen>
              </product>
              <!-- ramp -->
              <product>
                <eq>
                  <property>pilot/input/shape</property>
                  <value> 4 </value>
                </eq>
                <min>
                  <value> 1.0 </value>
                  <quotient>
                    <property>pilot/input/time-in-sec</property>
                    <max>
                      <property>pilot/input/duration-sec</property>
                      <value> 1e-6 </value>
                    </max>
                  </quotient>
                </min>
              </product>
              <!-- table: a time history in fractions of the duration, held at its last
                   value. Shipped: the 3-2-1-1 multistep (+1 for 3/7 of the duration, -1
                   for 2/7, +1 for 1/7, -1 for 1/7, then 0), each change over 0.1 % of the
                   duration. Replace the rows to fly another history. -->
              <product>
                <eq>
                  <property>pilot/input/shape</property>
                  <value> 5 </value>
                </eq>
                <table name="pilot/input/history">
                  <independentVar>pilot/input/time-fraction</independentVar>
                  <tableData>
                    0.0000   1.0
                    0.4286   1.0
                    0.4296  -1.0
                    0.7143  -1.0
                    0.7153   1.0
                    0.8571   1.0
                    0.8581  -1.0
                    0.9990  -1.0
                    1.0000   0.0
                  </tableData>
                </table>
              </product>
            </sum>
          </product>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="pilot/input/elevator-deg">
      <function>
        <product>
          <property>pilot/input/amplitude-deg</property>
          <property>pilot/input/unit-shape</property>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="pilot/input/power-lever-norm">
      <function>
        <product>
          <property>pilot/input/power-amplitude-norm</property>
          <property>pilot/input/unit-shape</property>
        </product>
      </function>
    </fcs_function>
  </channel>

  <channel name="Climb pilot" execute="pilot/climb/engage">
    <!-- The pilot acts from the first time step at the earliest: in the initialization
         pass (frame 0) JSBSim's airspeed and accelerations are not yet the airplane's. -->
    <fcs_function name="pilot/climb/active">
      <function>
        <product>
          <property>pilot/climb/engage</property>
          <ge>
            <property>simulation/frame</property>
            <value> 1 </value>
          </ge>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>pilot/climb/start-time-sec</property>
          </ge>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="pilot/climb/speed-deviation-kts">
      <function>
        <product>
          <property>pilot/climb/active</property>
          <difference>
            <property>velocities/vc-kts</property>
            <property>pilot/climb/target-kcas</property>
          </difference>
        </product>
      </function>
    </fcs_function>
    <!-- Anti-windup: stop integrating while the output is at its authority limit. It
         reads the PI term of the previous frame, as the PID below reads it in any case;
         it comes before the PID because FlightGear 2020.3's JSBSim binds a <trigger>
         when the PID is loaded: one defined further down is silently lost ("No node
         found for pilot/climb/saturated") and the anti-windup is off. -->
    <fcs_function name="pilot/climb/saturated">
      <function>
        <ge>
          <abs><property>pilot/climb/pi-deg</property></abs>
          <property>pilot/climb/authority-deg</property>
        </ge>
      </function>
    </fcs_function>
    <pid name="pilot/climb/pi-deg">
      <input>pilot/climb/speed-deviation-kts</input>
      <kp>pilot/climb/kp-deg_per_kt</kp>
      <ki>pilot/climb/ki-deg_per_kt_sec</ki>
      <kd>0.0</kd>
      <trigger>pilot/climb/saturated</trigger>
    </pid>
    <!-- Speed trend from JSBSim's accelerations of the previous frame, as calibrated
         airspeed: dV/dt = (u du/dt + w dw/dt) / V, times sqrt(sigma), in kn/s. Zero in
         the initialization (frame 0), whose previous accelerations are not the airplane's. -->
    <fcs_function name="pilot/climb/speed-trend-kts_sec">
      <function>
        <product>
          <property>pilot/climb/active</property>
          <quotient>
            <sum>
              <product>
                <property>velocities/u-fps</property>
                <property>accelerations/udot-ft_sec2</property>
              </product>
              <product>
                <property>velocities/w-fps</property>
                <property>accelerations/wdot-ft_sec2</property>
              </product>
            </sum>
            <max>
              <property>velocities/vt-fps</property>
              <value> 1.0 </value>
            </max>
          </quotient>
          <pow>
            <property>atmosphere/sigma</property>
            <value> 0.5 </value>
          </pow>
          <value> 0.5924838 </value> <!-- kn per ft/s -->
        </product>
      </function>
    </fcs_function>
    <fcs_function name="pilot/climb/elevator-deg">
      <function>
        <product>
          <property>pilot/climb/active</property>
          <max>
            <product>
              <value> -1.0 </value>
              <property>pilot/climb/authority-deg</property>
            </product>
            <min>
              <property>pilot/climb/authority-deg</property>
              <product>
                <value> -1.0 </value>
                <sum>
                  <property>pilot/climb/pi-deg</property>
                  <product>
                    <property>pilot/climb/kd-deg_per_kt_per_sec</property>
                    <property>pilot/climb/speed-trend-kts_sec</property>
                  </product>
                </sum>
              </product>
            </min>
          </max>
        </product>
      </function>
    </fcs_function>
  </channel>

  <!-- When the pilot's outputs below can change: a pilot is on (the input's shape, the
       climb or the force pilot engaged) or the replay angle is not 0, or the last run of
       the channel below had one of them on. Otherwise its outputs are the idle ones it
       last computed (the elevator offset exactly 0: a sum from 0 of zeros; the power
       lever offset 0 times the input's power lever, which only the input's channel,
       off with the shape 0, writes), and it is skipped: the same numbers at every step,
       at less cost per step (docs/benchmarks.md, "Per-step cost"). -->
  <channel name="Pilot elevator gate">
    <switch name="pilot/outputs-due">
      <default value="0"/>
      <test logic="OR" value="1">
        pilot/input/shape NE 0
        pilot/climb/engage NE 0
        pilot/replay/elevator-deg NE 0
        pilot/force/engage NE 0
        pilot/outputs-idle-done EQ 0
      </test>
    </switch>
  </channel>

  <!-- The two channels above run only while in use (execute=); their last outputs are
       therefore weighted by the same switches here. -->
  <channel name="Pilot elevator" execute="pilot/outputs-due">
    <fcs_function name="pilot/elevator-offset-deg">
      <function>
        <sum>
          <product>
            <not>
              <eq>
                <property>pilot/input/shape</property>
                <value> 0 </value>
              </eq>
            </not>
            <property>pilot/input/elevator-deg</property>
          </product>
          <product>
            <property>pilot/climb/engage</property>
            <property>pilot/climb/elevator-deg</property>
          </product>
          <property>pilot/replay/elevator-deg</property>
          <!-- The force pilot's free elevator (systems/c208b-elevator.xml), 0 when off. -->
          <product>
            <property>pilot/force/engage</property>
            <property>pilot/force/elevator-deg</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="fcs/throttle-offset-norm">
      <function>
        <product>
          <not>
            <eq>
              <property>pilot/input/shape</property>
              <value> 0 </value>
            </eq>
          </not>
          <property>pilot/input/power-lever-norm</property>
        </product>
      </function>
    </fcs_function>
    <!-- 1 when this run had every pilot off and the replay angle 0 (the idle outputs). -->
    <fcs_function name="pilot/outputs-idle-done">
      <function>
        <and>
          <eq>
            <property>pilot/input/shape</property>
            <value> 0 </value>
          </eq>
          <eq>
            <property>pilot/climb/engage</property>
            <value> 0 </value>
          </eq>
          <eq>
            <property>pilot/replay/elevator-deg</property>
            <value> 0 </value>
          </eq>
          <eq>
            <property>pilot/force/engage</property>
            <value> 0 </value>
          </eq>
        </and>
      </function>
    </fcs_function>
  </channel>
</system>
