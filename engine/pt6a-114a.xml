<?xml version="1.0"?>
<!--
  PT6A-114A turboprop and McCauley three-blade constant-speed, full-feathering,
  reversible propeller of the Cessna 208B, as a JSBSim system (project "pyicing").

  Dynamics without a JSBSim <engine>: the gas generator, the propeller governor, the
  feathering and the BETA (reverse) blade travel are <actuator> components, and
  everything else is algebra.  An actuator's output equals its input while JSBSim's
  trim status is set (pyicing's C208B.evaluate, JSBSim's FGTrim and FGStateSpace), so
  every trim, linearization and dt = 0 evaluation sees exactly the algebraic
  powerplant, whatever the lever history: with BETA and feather off and a power lever
  of 0.2 or more (below it the windmilling idle is new), bit-identical to the system
  before its dynamics.  In flight, a state within powerplant/param/settle-tolerance of its
  command is taken as at it, so a steady state in flight is that same algebra, bit
  for bit.  No lag_filter, integrator or pid: those move at dt = 0 too.

  The airframe receives powerplant/thrust-lbs as an external force along body x at
  the propeller hub (defined in the aircraft file).  The standard engine properties
  (propulsion/engine[0]/n1, itt-c, propeller-rpm, ...) are published for instruments.

  Model, equations, sources and limits: docs/powerplant.md.
  Every table and constant below is computed and printed by
  pyicing/performance/propeller_tables.py (python -m pyicing.performance.propeller_tables),
  from the numbers of pyicing/performance/powerplant_data.py; tests/test_powerplant.py
  checks that they agree.

  Included from aircraft/c208b/ as <system file="../../engine/pt6a-114a"/>.
-->
<system name="PT6A-114A powerplant">

  <description>PT6A-114A (675 shp flat rated) with a governed, feathering and
    reversing 106 in McCauley three-blade propeller: table-driven thrust, with
    gas-generator, governor, feather and beta dynamics exact at dt = 0.</description>

  <!-- ==================== Inputs (pilot levers) ==================== -->
  <!-- power lever: 0 = flight idle, 1 = maximum power (clipped below) -->
  <property value="0">fcs/throttle-cmd-norm</property>
  <!-- Added to the power lever by input generators (systems/c208b-pilot.xml); 0 otherwise. -->
  <property value="0">fcs/throttle-offset-norm</property>
  <!-- propeller lever: 0 = 1600 rpm, 1 = 1900 rpm governed maximum (clipped below) -->
  <property value="1">fcs/advance-cmd-norm</property>
  <!-- power lever aft of IDLE, the BETA range (prohibited in flight, 208B POH Section 2):
       0 = at IDLE, 0.5 = the zero-thrust point (the leaf-spring detent), 1 = maximum
       reverse.  A second input because the catalog's power-lever bounds are the trim's
       search box (docs/powerplant.md). -->
  <property value="0">fcs/beta-cmd-norm</property>
  <!-- propeller lever in FEATHER (JSBSim's own name for the command): 0 = no, >= 0.5 = feather -->
  <property value="0">fcs/feather-cmd-norm</property>

  <!-- ==================== Constants ==================== -->
  <!-- TCDS A37CE (208B, PT6A-114A): takeoff and maximum continuous power, shp -->
  <property value="675.0">powerplant/param/shp-flat-rating-hp</property>
  <!-- Fitted: sea-level-static ISA thermodynamic (ITT-limited) power, shp, with the
       installed efficiency below, to the 208B's published climb, cruise and ceiling
       (pyicing/performance/fit.py; 577 shp at 15,000 ft ISA, 142 KTAS) -->
  <property value="939.0">powerplant/param/thermo-power-ref-hp</property>
  <!-- Estimate: flight-idle power as a fraction of the thermodynamic power
       (50 shp at sea-level-static ISA), = 50 / thermo-power-ref-hp -->
  <property value="0.053248">powerplant/param/idle-power-fraction</property>
  <!-- Propeller lever range: 1600 rpm (lever 0) to 1900 rpm (lever 1, TCDS A37CE maximum) -->
  <property value="1600.0">powerplant/param/prop-rpm-min</property>
  <property value="300.0">powerplant/param/prop-rpm-range</property>
  <!-- McCauley three-blade propeller, 106 in diameter (208B), ft = 106/12 -->
  <property value="8.833333333333">powerplant/param/prop-diameter-ft</property>
  <!-- Fitted (pyicing/performance/fit.py): installed propulsive efficiency, the governed
       thrust over the isolated propeller table's (slipstream scrubbing of the cowl, pod,
       nose gear and fuselage; docs/powerplant.md) -->
  <property value="0.913">powerplant/param/installed-efficiency</property>
  <!-- Estimate: residual jet thrust along the thrust line per shaft hp, lbf/shp
       (54 lbf at 675 shp); see docs/powerplant.md -->
  <property value="0.08">powerplant/param/jet-thrust-lbf-per-hp</property>
  <!-- Estimate: power-specific fuel consumption, lb/(shp h) (PT6A-114A quoted ~0.64) -->
  <property value="0.64">powerplant/param/psfc-lb_hp_hr</property>
  <!-- Disk area pi/4 D^2, ft^2 (106 in propeller) -->
  <property value="61.282873361">powerplant/param/prop-disk-area-ft2</property>
  <!-- Estimate: flight-idle shaft power falls linearly with the advance ratio, to none at
       J = 1.0 (166 KTAS at 1900 rpm): the airstream turns the propeller to governed speed,
       where a power turbine at idle gas flow gives little (JSBSim's shipped PT6A-27 power
       table: 32 hp at idle N1 and low propeller speed, 0.1-5 hp near governed speed) -->
  <property value="1.0">powerplant/param/windmill-advance-ratio</property>
  <!-- Estimate: that idle deficit fades out over the first 20 % of power lever (zero from
       0.2 on: every trimmed lever of the paper's cases, 0.36 and above, is unaffected) -->
  <property value="0.2">powerplant/param/windmill-fade-lever-norm</property>
  <!-- Gas-generator speed Ng, %: idle 52 % (208B POH: "a static, 52 % idle condition");
       at the thermodynamic (maximum climb ITT) limit 100 % (estimate); the published
       maximum 101.6 % (208B POH Section 2, TCDS) -->
  <property value="52.0">powerplant/param/ng-idle-pct</property>
  <property value="100.0">powerplant/param/ng-climb-pct</property>
  <property value="101.6">powerplant/param/ng-limit-pct</property>
  <!-- Gas generator: first order (time constant 1 s, in its actuator below) with a rate
       limit.  Estimate: the fuel control's acceleration (and deceleration) limit,
       normalised Ng per s: idle to maximum gives 90 % of the power change in 3.2 s, 95 %
       in 3.7 s (14 CFR 33.73(b): flight idle to 95 % of takeoff power within 5 s) -->
  <property value="0.3">powerplant/param/gg-rate-per-s</property>
  <!-- ITT, deg C: idle 550 (estimate: JSBSim's PC-7 PT6A ITT_N1 table, 547 at idle N1;
       below the 685 idle limit PT6A POHs list); at the thermodynamic limit 765 (208B POH
       maximum climb ITT, the rating P_thermo stands for); maximum 805 (TCDS A37CE,
       POH: takeoff) -->
  <property value="550.0">powerplant/param/itt-idle-degc</property>
  <property value="765.0">powerplant/param/itt-climb-degc</property>
  <property value="805.0">powerplant/param/itt-limit-degc</property>
  <!-- powerplant/torque-exceeded: torque above its limit by more than this, ft-lbf (far
       above round-off at the limit, far below a gauge's resolution) -->
  <property value="0.5">powerplant/param/torque-flag-margin-lbft</property>
  <!-- Estimates, propeller governor (time constants 0.5 s, in its actuators below): the
       reference's rate limit following the propeller lever (lever travel per s, 150
       rpm/s), and the over/underspeed per unit power fraction out of step (rpm: about
       +35 rpm on a slam) -->
  <property value="0.5">powerplant/param/gov-rate-per-s</property>
  <property value="150.0">powerplant/param/np-transient-gain-rpm</property>
  <!-- A lagging state within this of its command (normalised units) is at it exactly -->
  <property value="1e-09">powerplant/param/settle-tolerance</property>
  <!-- Estimates, feathering: full blade travel in 5 s; feathered propeller speed (rpm: a few
       hundred with the gas generator at idle, near zero shut down); feathered drag / (q A):
       blade planform (solidity 0.12) times a profile drag coefficient of 0.05 -->
  <property value="0.2">powerplant/param/feather-rate-per-s</property>
  <property value="200.0">powerplant/param/prop-rpm-feathered</property>
  <property value="0.006">powerplant/param/feathered-drag-coefficient</property>
  <!-- BETA range: blade travel (estimate: flight-idle stop to full reverse in 2 s); the
       lever position of zero thrust (the POH's detent); reverse power as a fraction of
       idle-to-available (JSBSim's shipped PT6A files: reversemaxpower 60 %); the reverse
       thrust factor k = FM_rev^(2/3), calibrated by pyicing/performance/propeller_tables.py
       to zero thrust at the detent, static, sea-level ISA, idle, 1900 rpm (208B POH:
       "near zero thrust in a static, 52 % idle condition") -->
  <property value="0.5">powerplant/param/beta-rate-per-s</property>
  <property value="0.5">powerplant/param/beta-zero-thrust-norm</property>
  <property value="0.6">powerplant/param/reverse-power-fraction</property>
  <property value="0.501365">powerplant/param/reverse-thrust-factor</property>

  <!-- 10 Hz (execrate 12 at JSBSim's 120 Hz) in flight, and at every trim or
       linearization evaluation (JSBSim runs every channel while trimming): the thrust
       follows airspeed and levers within 0.1 s, and the dynamics (time constants of
       0.5 s and more) are integrated at 0.1 s.  JSBSim gives each component the
       channel's time step when it loads: set dt before loading (pyicing.jsbsim.model does). -->
  <channel name="PT6A-114A powerplant" execrate="12">

    <!-- ==================== Levers ==================== -->

    <fcs_function name="powerplant/throttle-norm">
      <description>Power lever (command plus input offset) clipped to 0 (flight idle) .. 1 (maximum power)</description>
      <function>
        <sum>
          <p>fcs/throttle-cmd-norm</p>
          <p>fcs/throttle-offset-norm</p>
        </sum>
      </function>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </fcs_function>

    <fcs_function name="powerplant/advance-norm">
      <description>Propeller lever clipped to 0 (1600 rpm) .. 1 (1900 rpm)</description>
      <function>
        <p>fcs/advance-cmd-norm</p>
      </function>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </fcs_function>

    <fcs_function name="powerplant/beta-norm">
      <description>Power lever in the BETA range, clipped to 0 (IDLE) .. 1 (maximum reverse)</description>
      <function>
        <p>fcs/beta-cmd-norm</p>
      </function>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </fcs_function>

    <switch name="powerplant/feather/command-norm">
      <description>Feather commanded (1) when fcs/feather-cmd-norm is 0.5 or more</description>
      <default value="0"/>
      <test value="1"> <!-- the command is an on/off detent: half way or more is on -->
        fcs/feather-cmd-norm GE 0.5
      </test>
    </switch>

    <!-- ==================== Gas generator ==================== -->

    <fcs_function name="powerplant/reverse-power-norm">
      <description>Power demanded by the BETA range: none up to the zero-thrust point,
        then rising to the reverse power at maximum reverse (fraction of idle-to-available)</description>
      <function>
        <product>
          <p>powerplant/param/reverse-power-fraction</p>
          <max>
            <v>0</v>
            <quotient>
              <difference>
                <p>powerplant/beta-norm</p>
                <p>powerplant/param/beta-zero-thrust-norm</p>
              </difference>
              <difference>
                <v>1</v>
                <p>powerplant/param/beta-zero-thrust-norm</p>
              </difference>
            </quotient>
          </max>
        </product>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/power-demand-norm">
      <description>Power the levers ask for, as a fraction of idle-to-available: the
        power lever, or the BETA range's reverse power if larger</description>
      <function>
        <max>
          <p>powerplant/throttle-norm</p>
          <p>powerplant/reverse-power-norm</p>
        </max>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/gg/speed-cmd-norm">
      <description>Gas-generator speed the levers ask for, normalised: 0 idle, 1 the
        lever's maximum; steady power fraction = its square</description>
      <function>
        <sqrt>
          <p>powerplant/power-demand-norm</p>
        </sqrt>
      </function>
    </fcs_function>

    <actuator name="powerplant/gg/speed-lag-norm">
      <description>Gas-generator speed, normalised (0 idle .. 1 the lever's maximum): first
        order with a rate limit, accelerating and decelerating alike; equal to its command
        under trim status</description>
      <input>powerplant/gg/speed-cmd-norm</input>
      <lag>1.0</lag> <!-- 1/s: time constant 1 s, JSBSim's shipped PT6A files (DHC-6, PC-7: n1idle_max_delay 1) -->
      <rate_limit>powerplant/param/gg-rate-per-s</rate_limit>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </actuator>

    <fcs_function name="powerplant/gg/speed-gap-norm">
      <description>How far the gas generator is from its command, normalised</description>
      <function>
        <abs>
          <difference>
            <p>powerplant/gg/speed-lag-norm</p>
            <p>powerplant/gg/speed-cmd-norm</p>
          </difference>
        </abs>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/gg/speed-norm">
      <description>Gas-generator speed, normalised: its command once within the settle
        tolerance of it (exactly), the lagging state otherwise</description>
      <function>
        <ifthen>
          <lt>
            <p>powerplant/gg/speed-gap-norm</p>
            <p>powerplant/param/settle-tolerance</p>
          </lt>
          <p>powerplant/gg/speed-cmd-norm</p>
          <p>powerplant/gg/speed-lag-norm</p>
        </ifthen>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/gg/power-norm">
      <description>Power fraction of idle-to-available the gas generator delivers: the
        demand itself once settled (so a steady state is the algebraic powerplant bit for
        bit), the square of its speed otherwise</description>
      <function>
        <ifthen>
          <lt>
            <p>powerplant/gg/speed-gap-norm</p>
            <p>powerplant/param/settle-tolerance</p>
          </lt>
          <p>powerplant/power-demand-norm</p>
          <product>
            <p>powerplant/gg/speed-lag-norm</p>
            <p>powerplant/gg/speed-lag-norm</p>
          </product>
        </ifthen>
      </function>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </fcs_function>

    <!-- ==================== Propeller governor ==================== -->

    <fcs_function name="powerplant/governor/rpm-set">
      <description>Propeller speed the lever selects, rpm (1600 + 300 x lever)</description>
      <function>
        <sum>
          <p>powerplant/param/prop-rpm-min</p>
          <product>
            <p>powerplant/param/prop-rpm-range</p>
            <p>powerplant/advance-norm</p>
          </product>
        </sum>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/governor/setting-cmd-norm">
      <description>Governor setting asked for, 0 = 1900 rpm .. 1 = 1600 rpm (so that the
        zeroed state after a JSBSim reset matches the default lever)</description>
      <function>
        <difference>
          <v>1</v>
          <p>powerplant/advance-norm</p>
        </difference>
      </function>
    </fcs_function>

    <actuator name="powerplant/governor/setting-lag-norm">
      <description>Governor setting following the lever with a lag and a rate limit</description>
      <input>powerplant/governor/setting-cmd-norm</input>
      <lag>2.0</lag> <!-- 1/s: time constant 0.5 s (estimate) -->
      <rate_limit>powerplant/param/gov-rate-per-s</rate_limit>
    </actuator>

    <fcs_function name="powerplant/governor/rpm-ref">
      <description>Governor reference speed, rpm: the lever's speed once settled (exactly),
        the lagging setting otherwise</description>
      <function>
        <ifthen>
          <lt>
            <abs>
              <difference>
                <p>powerplant/governor/setting-lag-norm</p>
                <p>powerplant/governor/setting-cmd-norm</p>
              </difference>
            </abs>
            <p>powerplant/param/settle-tolerance</p>
          </lt>
          <p>powerplant/governor/rpm-set</p>
          <sum>
            <p>powerplant/param/prop-rpm-min</p>
            <product>
              <p>powerplant/param/prop-rpm-range</p>
              <difference>
                <v>1</v>
                <p>powerplant/governor/setting-lag-norm</p>
              </difference>
            </product>
          </sum>
        </ifthen>
      </function>
    </fcs_function>

    <actuator name="powerplant/governor/power-seen-norm">
      <description>The power fraction as the governor has caught up with it</description>
      <input>powerplant/gg/power-norm</input>
      <lag>2.0</lag> <!-- 1/s: the governor catches up with a power change in 0.5 s (estimate) -->
    </actuator>

    <fcs_function name="powerplant/governor/np-transient-rpm">
      <description>Propeller over/underspeed after a power change, rpm: gain x (power
        fraction - what the governor has caught up with); exactly 0 once settled</description>
      <function>
        <ifthen>
          <lt>
            <abs>
              <difference>
                <p>powerplant/gg/power-norm</p>
                <p>powerplant/governor/power-seen-norm</p>
              </difference>
            </abs>
            <p>powerplant/param/settle-tolerance</p>
          </lt>
          <v>0</v>
          <product>
            <p>powerplant/param/np-transient-gain-rpm</p>
            <difference>
              <p>powerplant/gg/power-norm</p>
              <p>powerplant/governor/power-seen-norm</p>
            </difference>
          </product>
        </ifthen>
      </function>
    </fcs_function>

    <!-- ==================== Feathering, propeller speed ==================== -->

    <actuator name="powerplant/feather/blade-norm">
      <description>Blade travel to feather, 0 (governed) .. 1 (feathered), at a constant rate</description>
      <input>powerplant/feather/command-norm</input>
      <rate_limit>powerplant/param/feather-rate-per-s</rate_limit>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </actuator>

    <fcs_function name="powerplant/prop-rpm">
      <description>Propeller speed Np, rpm: governor reference plus the transient, falling
        with the feathering blade to the feathered speed</description>
      <function>
        <difference>
          <sum>
            <p>powerplant/governor/rpm-ref</p>
            <p>powerplant/governor/np-transient-rpm</p>
          </sum>
          <product>
            <p>powerplant/feather/blade-norm</p>
            <difference>
              <sum>
                <p>powerplant/governor/rpm-ref</p>
                <p>powerplant/governor/np-transient-rpm</p>
              </sum>
              <p>powerplant/param/prop-rpm-feathered</p>
            </difference>
          </product>
        </difference>
      </function>
      <output>propulsion/engine[0]/propeller-rpm</output>
    </fcs_function>

    <fcs_function name="powerplant/prop-rps">
      <description>Propeller speed n, rev/s</description>
      <function>
        <quotient>
          <p>powerplant/prop-rpm</p>
          <v>60</v> <!-- s per min -->
        </quotient>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/advance-ratio">
      <description>Advance ratio J = V/(n D), true airspeed along the shaft axis assumed</description>
      <function>
        <quotient>
          <p>velocities/vt-fps</p>
          <product>
            <p>powerplant/prop-rps</p>
            <p>powerplant/param/prop-diameter-ft</p>
          </product>
        </quotient>
      </function>
      <output>propulsion/engine[0]/advance-ratio</output>
    </fcs_function>

    <!-- ==================== Power ==================== -->

    <fcs_function name="powerplant/thermo-power-hp">
      <description>Thermodynamic (ITT-limited) power, shp:
        P_ref * delta/sqrt(theta) * (1 + 0.2 M^2)^3, i.e. P_ref * delta_t/sqrt(theta_t)
        with isentropic ram at the inlet (estimate, docs/powerplant.md)</description>
      <function>
        <product>
          <p>powerplant/param/thermo-power-ref-hp</p>
          <quotient>
            <p>atmosphere/delta</p>
            <sqrt>
              <p>atmosphere/theta</p>
            </sqrt>
          </quotient>
          <pow>
            <sum>
              <v>1</v>
              <product>
                <v>0.2</v> <!-- (gamma - 1)/2 for air -->
                <p>velocities/mach</p>
                <p>velocities/mach</p>
              </product>
            </sum>
            <v>3</v> <!-- gamma/(gamma-1) - 1/2 = 3.5 - 0.5 -->
          </pow>
        </product>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/torque-limit-lbft">
      <description>Torque limit versus the governed propeller speed, ft-lbf (TCDS A37CE)</description>
      <function>
        <table>
          <independentVar lookup="row">powerplant/governor/rpm-ref</independentVar>
          <tableData>
              1600    1970  <!-- TCDS A37CE: 1970 ft-lbf at reduced prop speed -->
              1800    1970  <!-- 675 shp at 1800 rpm = 1969.5 ft-lbf -->
              1900    1865  <!-- TCDS A37CE: 1865 ft-lbf at 1900 rpm -->
          </tableData>
        </table>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/shaft-power-available-hp">
      <description>Maximum shaft power, shp: the least of the flat rating, the torque
        limit at the governed speed, and the thermodynamic limit</description>
      <function>
        <min>
          <p>powerplant/param/shp-flat-rating-hp</p>
          <quotient>
            <product>
              <p>powerplant/torque-limit-lbft</p>
              <p>powerplant/governor/rpm-ref</p>
            </product>
            <v>5252.113122</v> <!-- 33000/(2 pi): shp = torque[ft-lbf] x rpm / 5252.113 -->
          </quotient>
          <p>powerplant/thermo-power-hp</p>
        </min>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/idle-power-hp">
      <description>Flight-idle shaft power, static, shp (estimate), never above the available power</description>
      <function>
        <min>
          <product>
            <p>powerplant/param/idle-power-fraction</p>
            <p>powerplant/thermo-power-hp</p>
          </product>
          <p>powerplant/shaft-power-available-hp</p>
        </min>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/gas-power-hp">
      <description>Power the engine delivers, shp: linear in the gas generator's power
        fraction from idle to available (the power lever's fraction in steady state)</description>
      <function>
        <sum>
          <p>powerplant/idle-power-hp</p>
          <product>
            <p>powerplant/gg/power-norm</p>
            <difference>
              <p>powerplant/shaft-power-available-hp</p>
              <p>powerplant/idle-power-hp</p>
            </difference>
          </product>
        </sum>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/windmill-deficit-hp">
      <description>Idle power the windmilling propeller does not receive, shp: the idle
        power times min(1, J / windmill-advance-ratio), faded out over the first part of
        the power fraction ((1 - phi/fade)^2, zero from phi = fade on)</description>
      <function>
        <product>
          <pow>
            <max>
              <v>0</v>
              <difference>
                <v>1</v>
                <quotient>
                  <p>powerplant/gg/power-norm</p>
                  <p>powerplant/param/windmill-fade-lever-norm</p>
                </quotient>
              </difference>
            </max>
            <v>2</v> <!-- quadratic fade: smooth where it ends -->
          </pow>
          <p>powerplant/idle-power-hp</p>
          <min>
            <v>1</v>
            <quotient>
              <p>powerplant/advance-ratio</p>
              <p>powerplant/param/windmill-advance-ratio</p>
            </quotient>
          </min>
        </product>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/shaft-power-hp">
      <description>Shaft power into the propeller, shp: the engine's power less the
        windmilling deficit, falling to none with the feathering blade</description>
      <function>
        <product>
          <difference>
            <p>powerplant/gas-power-hp</p>
            <p>powerplant/windmill-deficit-hp</p>
          </difference>
          <difference>
            <v>1</v>
            <p>powerplant/feather/blade-norm</p>
          </difference>
        </product>
      </function>
      <output>propulsion/engine[0]/power-hp</output>
    </fcs_function>

    <fcs_function name="powerplant/torque-lbft">
      <description>Propeller shaft torque, ft-lbf</description>
      <function>
        <quotient>
          <product>
            <p>powerplant/shaft-power-hp</p>
            <v>5252.113122</v> <!-- 33000/(2 pi) -->
          </product>
          <p>powerplant/prop-rpm</p>
        </quotient>
      </function>
      <output>propulsion/engine[0]/propeller-torque-ftlb</output>
    </fcs_function>

    <!-- ==================== Propeller ==================== -->

    <fcs_function name="powerplant/power-coefficient">
      <description>Power coefficient Cp = P/(rho n^3 D^5)</description>
      <function>
        <quotient>
          <product>
            <p>powerplant/shaft-power-hp</p>
            <v>550</v> <!-- ft-lbf/s per hp -->
          </product>
          <product>
            <p>atmosphere/rho-slugs_ft3</p>
            <pow>
              <p>powerplant/prop-rps</p>
              <v>3</v>
            </pow>
            <pow>
              <p>powerplant/param/prop-diameter-ft</p>
              <v>5</v>
            </pow>
          </product>
        </quotient>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/thrust-coefficient">
      <description>Thrust coefficient CT = T/(rho n^2 D^4) versus J (rows) and Cp
        (columns): actuator-disk momentum theory with induced-power factor 1.08 and
        blade profile drag, the windmill state at the smallest Cp
        (pyicing/performance/propeller_model.py); clamped at the table edges</description>
      <function>
        <table>
          <independentVar lookup="row">powerplant/advance-ratio</independentVar>
          <independentVar lookup="column">powerplant/power-coefficient</independentVar>
          <tableData>
            <!-- columns: Cp = P/(rho n^3 D^5); Cp 0.1 = 738 shp at SL ISA, 1900 rpm -->
                   0.0000   0.0025   0.0050   0.0100   0.0200   0.0300   0.0400   0.0600   0.0800   0.1000   0.1200   0.1400   0.1600   0.1800   0.2100   0.2400
             0.0  0.00000  0.00000  0.01516  0.03684  0.06629  0.08947  0.10954  0.14427  0.17452  0.20184  0.22703  0.25057  0.27280  0.29393  0.32393  0.35224  <!-- J=0: static -->
             0.1 -0.00353 -0.00353  0.01046  0.02966  0.05698  0.07889  0.09802  0.13137  0.16057  0.18704  0.21150  0.23440  0.25605  0.27666  0.30593  0.33358  <!--  17 KTAS at 1900 rpm,  14 at 1600 -->
             0.2 -0.01385 -0.00491  0.00691  0.02308  0.04792  0.06842  0.08654  0.11843  0.14656  0.17217  0.19591  0.21819  0.23928  0.25938  0.28798  0.31502  <!--  33 KTAS at 1900 rpm,  28 at 1600 -->
             0.3 -0.01395 -0.00323  0.00478  0.01789  0.03984  0.05868  0.07564  0.10588  0.13283  0.15752  0.18050  0.20213  0.22266  0.24225  0.27018  0.29662  <!--  50 KTAS at 1900 rpm,  42 at 1600 -->
             0.4 -0.00978 -0.00258  0.00349  0.01414  0.03317  0.05018  0.06580  0.09415  0.11977  0.14343  0.16557  0.18650  0.20641  0.22547  0.25269  0.27853  <!--  66 KTAS at 1900 rpm,  56 at 1600 -->
             0.5 -0.00783 -0.00225  0.00263  0.01147  0.02790  0.04308  0.05731  0.08360  0.10773  0.13023  0.15143  0.17157  0.19080  0.20927  0.23573  0.26091  <!--  83 KTAS at 1900 rpm,  70 at 1600 -->
             0.6 -0.00666 -0.00207  0.00201  0.00950  0.02379  0.03731  0.05018  0.07437  0.09691  0.11815  0.13832  0.15758  0.17607  0.19388  0.21949  0.24395  <!--  99 KTAS at 1900 rpm,  84 at 1600 -->
             0.7 -0.00590 -0.00199  0.00152  0.00801  0.02057  0.03263  0.04427  0.06644  0.08738  0.10731  0.12638  0.14471  0.16238  0.17947  0.20415  0.22782  <!-- 116 KTAS at 1900 rpm,  98 at 1600 -->
             0.8 -0.00536 -0.00196  0.00112  0.00684  0.01799  0.02883  0.03937  0.05968  0.07909  0.09772  0.11567  0.13303  0.14984  0.16617  0.18985  0.21266  <!-- 133 KTAS at 1900 rpm, 112 at 1600 -->
             0.9 -0.00499 -0.00197  0.00078  0.00588  0.01589  0.02569  0.03529  0.05393  0.07190  0.08929  0.10615  0.12253  0.13847  0.15402  0.17666  0.19856  <!-- 149 KTAS at 1900 rpm, 126 at 1600 -->
             1.0 -0.00472 -0.00201  0.00048  0.00507  0.01415  0.02307  0.03185  0.04901  0.06568  0.08190  0.09771  0.11315  0.12823  0.14300  0.16458  0.18554  <!-- 166 KTAS at 1900 rpm, 140 at 1600 -->
             1.1 -0.00453 -0.00207  0.00020  0.00438  0.01267  0.02085  0.02893  0.04479  0.06028  0.07543  0.09026  0.10479  0.11905  0.13304  0.15358  0.17360  <!-- 182 KTAS at 1900 rpm, 154 at 1600 -->
             1.2 -0.00441 -0.00215 -0.00006  0.00378  0.01140  0.01895  0.02641  0.04113  0.05556  0.06974  0.08366  0.09735  0.11082  0.12408  0.14359  0.16269  <!-- 199 KTAS at 1900 rpm, 167 at 1600 -->
             1.3 -0.00433 -0.00224 -0.00031  0.00324  0.01029  0.01729  0.02422  0.03793  0.05142  0.06471  0.07781  0.09072  0.10345  0.11601  0.13455  0.15274  <!-- 215 KTAS at 1900 rpm, 181 at 1600 -->
             1.4 -0.00429 -0.00235 -0.00055  0.00275  0.00931  0.01583  0.02230  0.03512  0.04777  0.06026  0.07260  0.08479  0.09683  0.10874  0.12636  0.14369  <!-- 232 KTAS at 1900 rpm, 195 at 1600 -->
             1.5 -0.00428 -0.00248 -0.00079  0.00229  0.00843  0.01453  0.02059  0.03262  0.04451  0.05628  0.06793  0.07946  0.09087  0.10218  0.11893  0.13545  <!-- 249 KTAS at 1900 rpm, 209 at 1600 -->
             1.6 -0.00430 -0.00261 -0.00102  0.00187  0.00763  0.01336  0.01906  0.03038  0.04160  0.05272  0.06374  0.07466  0.08549  0.09623  0.11218  0.12793  <!-- 265 KTAS at 1900 rpm, 223 at 1600 -->
             1.7 -0.00435 -0.00275 -0.00125  0.00147  0.00689  0.01229  0.01767  0.02837  0.03898  0.04951  0.05995  0.07032  0.08062  0.09084  0.10603  0.12106  <!-- 282 KTAS at 1900 rpm, 237 at 1600 -->
             1.8 -0.00441 -0.00291 -0.00148  0.00109  0.00621  0.01132  0.01641  0.02654  0.03660  0.04659  0.05652  0.06638  0.07618  0.08592  0.10041  0.11478  <!-- 298 KTAS at 1900 rpm, 251 at 1600 -->
          </tableData>
        </table>
      </function>
      <output>propulsion/engine[0]/thrust-coefficient</output>
    </fcs_function>

    <fcs_function name="powerplant/prop-efficiency">
      <description>Installed propeller efficiency eta = eta_installed CT J / Cp, thrust power
        over shaft power (0 at J = 0, and where no power is absorbed)</description>
      <function>
        <ifthen>
          <gt>
            <p>powerplant/power-coefficient</p>
            <v>0</v>
          </gt>
          <quotient>
            <product>
              <p>powerplant/param/installed-efficiency</p>
              <p>powerplant/thrust-coefficient</p>
              <p>powerplant/advance-ratio</p>
            </product>
            <p>powerplant/power-coefficient</p>
          </quotient>
          <v>0</v>
        </ifthen>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/governed-thrust-lbs">
      <description>Thrust of the propeller in its governed (forward) range, installed, lbf:
        eta_installed CT rho n^2 D^4</description>
      <function>
        <product>
          <p>powerplant/param/installed-efficiency</p>
          <p>powerplant/thrust-coefficient</p>
          <p>atmosphere/rho-slugs_ft3</p>
          <pow>
            <p>powerplant/prop-rps</p>
            <v>2</v>
          </pow>
          <pow>
            <p>powerplant/param/prop-diameter-ft</p>
            <v>4</v>
          </pow>
        </product>
      </function>
    </fcs_function>

    <!-- ==================== BETA range, feathered drag ==================== -->

    <actuator name="powerplant/beta/blade-norm">
      <description>Blade angle below the flight-idle stop, 0 (at the stop) .. 1 (full
        reverse), following the BETA lever at a limited rate</description>
      <input>powerplant/beta-norm</input>
      <rate_limit>powerplant/param/beta-rate-per-s</rate_limit>
      <clipto>
        <min>0</min>
        <max>1</max>
      </clipto>
    </actuator>

    <fcs_function name="powerplant/reverse-thrust-lbs">
      <description>Reverse-pitch thrust at the shaft power, lbf: -k (2 rho A P^2)^(1/3),
        momentum theory's static thrust with a reverse figure of merit FM = k^1.5 (k
        calibrated to the POH's zero-thrust point)</description>
      <function>
        <product>
          <v>-1</v> <!-- thrust forwards -->
          <p>powerplant/param/reverse-thrust-factor</p>
          <pow>
            <product>
              <v>2</v> <!-- momentum theory, static: T^3 = 2 rho A P^2 -->
              <p>atmosphere/rho-slugs_ft3</p>
              <p>powerplant/param/prop-disk-area-ft2</p>
              <pow>
                <product>
                  <p>powerplant/shaft-power-hp</p>
                  <v>550</v> <!-- ft-lbf/s per hp -->
                </product>
                <v>2</v>
              </pow>
            </product>
            <v>0.333333333333333333</v> <!-- cube root -->
          </pow>
        </product>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/feathered-drag-lbs">
      <description>Drag of the feathered propeller, lbf: C q A_disk (estimate)</description>
      <function>
        <product>
          <p>powerplant/param/feathered-drag-coefficient</p>
          <v>0.5</v> <!-- q = rho V^2 / 2 -->
          <p>atmosphere/rho-slugs_ft3</p>
          <p>velocities/vt-fps</p>
          <p>velocities/vt-fps</p>
          <p>powerplant/param/prop-disk-area-ft2</p>
        </product>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/prop-thrust-lbs">
      <description>Propeller thrust, lbf: (1 - f) ((1 - b) T_governed + b T_reverse) - f D_feathered,
        b the BETA blade, f the feathering blade (both 0 in normal flight)</description>
      <function>
        <difference>
          <product>
            <difference>
              <v>1</v>
              <p>powerplant/feather/blade-norm</p>
            </difference>
            <sum>
              <product>
                <difference>
                  <v>1</v>
                  <p>powerplant/beta/blade-norm</p>
                </difference>
                <p>powerplant/governed-thrust-lbs</p>
              </product>
              <product>
                <p>powerplant/beta/blade-norm</p>
                <p>powerplant/reverse-thrust-lbs</p>
              </product>
            </sum>
          </product>
          <product>
            <p>powerplant/feather/blade-norm</p>
            <p>powerplant/feathered-drag-lbs</p>
          </product>
        </difference>
      </function>
    </fcs_function>

    <!-- ==================== Exhaust, total thrust, fuel flow ==================== -->

    <fcs_function name="powerplant/jet-thrust-lbs">
      <description>Residual exhaust thrust along the thrust line, lbf (estimate)</description>
      <function>
        <product>
          <p>powerplant/param/jet-thrust-lbf-per-hp</p>
          <p>powerplant/gas-power-hp</p>
        </product>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/thrust-lbs">
      <description>Total thrust applied to the airframe, lbf</description>
      <function>
        <sum>
          <p>powerplant/prop-thrust-lbs</p>
          <p>powerplant/jet-thrust-lbs</p>
        </sum>
      </function>
      <output>propulsion/engine[0]/thrust-lbs</output>
    </fcs_function>

    <fcs_function name="powerplant/fuel-flow-pph">
      <description>Fuel flow, lb/h: PSFC x engine power (published only, no tank drain)</description>
      <function>
        <product>
          <p>powerplant/param/psfc-lb_hp_hr</p>
          <p>powerplant/gas-power-hp</p>
        </product>
      </function>
    </fcs_function>

    <!-- ==================== Engine instruments ==================== -->

    <fcs_function name="powerplant/thermo-share-norm">
      <description>The gas generator's share of the thermodynamic power,
        (P - P_idle)/(P_thermo - P_idle), from its speed: s^2 (P_avail - P_idle)/(P_thermo - P_idle)</description>
      <function>
        <quotient>
          <product>
            <p>powerplant/gg/speed-norm</p>
            <p>powerplant/gg/speed-norm</p>
            <difference>
              <p>powerplant/shaft-power-available-hp</p>
              <p>powerplant/idle-power-hp</p>
            </difference>
          </product>
          <difference>
            <p>powerplant/thermo-power-hp</p>
            <p>powerplant/idle-power-hp</p>
          </difference>
        </quotient>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/ng-pct">
      <description>Gas-generator speed Ng, %: idle + (climb - idle) sqrt(share) (estimate:
        power above idle ~ (Ng - Ng_idle)^2)</description>
      <function>
        <sum>
          <p>powerplant/param/ng-idle-pct</p>
          <product>
            <difference>
              <p>powerplant/param/ng-climb-pct</p>
              <p>powerplant/param/ng-idle-pct</p>
            </difference>
            <sqrt>
              <p>powerplant/thermo-share-norm</p>
            </sqrt>
          </product>
        </sum>
      </function>
      <output>propulsion/engine[0]/n1</output>
    </fcs_function>

    <fcs_function name="powerplant/itt-degc">
      <description>Inter-turbine temperature, deg C: idle + (climb - idle) x share
        (quasi-steady estimate)</description>
      <function>
        <sum>
          <p>powerplant/param/itt-idle-degc</p>
          <product>
            <difference>
              <p>powerplant/param/itt-climb-degc</p>
              <p>powerplant/param/itt-idle-degc</p>
            </difference>
            <p>powerplant/thermo-share-norm</p>
          </product>
        </sum>
      </function>
      <output>propulsion/engine[0]/itt-c</output>
    </fcs_function>

    <fcs_function name="powerplant/itt-exceeded">
      <description>1 when the ITT is above its maximum (805 C), else 0</description>
      <function>
        <gt>
          <p>powerplant/itt-degc</p>
          <p>powerplant/param/itt-limit-degc</p>
        </gt>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/torque-exceeded">
      <description>1 when the torque is above its limit at the governed speed (by more than
        the flag margin), else 0</description>
      <function>
        <gt>
          <difference>
            <p>powerplant/torque-lbft</p>
            <p>powerplant/torque-limit-lbft</p>
          </difference>
          <p>powerplant/param/torque-flag-margin-lbft</p>
        </gt>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/fuel-flow-pps">
      <description>Fuel flow, lb/s (JSBSim's engine unit)</description>
      <function>
        <quotient>
          <p>powerplant/fuel-flow-pph</p>
          <v>3600</v> <!-- s per h -->
        </quotient>
      </function>
      <output>propulsion/engine[0]/fuel-flow-rate-pps</output>
    </fcs_function>

  </channel>

</system>
