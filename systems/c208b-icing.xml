<?xml version="1.0"?>
<!--
  GENERATED FILE: do not edit. Written by pyicing.paper.generate (the command pyicing generate)
  from the templates in pyicing/templates/c208b-icing/ and the paper's Table 1 (section
  table1 of pyicing/data/paper_reference.toml); edit those and regenerate.

  Airframe icing of the C208B, per surface, after Lampton & Valasek (2007), Eq. (1),
  (16), (17), Table 1 and Section VI. Usable from a plain JSBSim script: set the
  properties below (e.g. in a <run> section or an <event>).

  Each iced derivative is (1 + eta * f_ice) times the clean one, eta being the
  surface's severity (0 clean, 1 the paper's fully iced airplane). The aerodynamics of
  aircraft/c208b/c208b.xml multiply each derivative of each component (wing-fuselage,
  horizontal tail, vertical tail) by that component's factor icing/<surface>/k-<derivative>,
  and each component's drag by icing/<surface>/k-CD (Section VI's total-drag rise, shared
  by the components' drag). The wing has two halves (icing/left-wing/, icing/right-wing/),
  which take the wing's severity unless icing/wing/asymmetric is 1; the wing-fuselage's
  factors use the mean of the halves. docs/icing.md gives the details and choices.

  Severity of a surface (all algebraic in simulation time, so a trim at t = 0 sees it):
    A(t)   = severity-final * clip((t - onset) / transient, 0, 1)   (a step if transient = 0)
    with boots, after each cycle (first at boot-time-sec, then every boot-period-sec,
    or once if the period is 0), the surface keeps boot-residual of its ice and
    re-accretes at severity-final / reaccretion-time-sec, never above A(t):
    eta(t) = min(A(t), residual * A(t_last) + severity-final * (t - t_last) / reaccretion)
  A(t_last) is the no-boot severity at the last cycle: exact for the first cycle, and
  for later ones when the period is long enough for the ice to rebuild between cycles.
  The ramp follows the UIUC Smart Icing Systems Twin Otter model (iceTime,
  transientTime, eta_ice_final).

  Rate: the channels run at 10 Hz (execrate 12 at JSBSim's 120 Hz), and on every trim
  or linearization evaluation (JSBSim runs channels at every frame while trimming,
  which pyicing's evaluations declare). Ice changes over tens of seconds; 0.1 s steps in
  a ramp are far below what the flight can feel, and the per-step cost falls by a fifth.
-->
<system name="C208B icing">
  <!-- Table 1 of the paper, f_ice per derivative (Twin Otter data, paper ref. [6]), from
       pyicing/data/paper_reference.toml. Put another airplane's icing data there
       without editing the aerodynamics. -->
  <property value="0.0">icing/f-ice/CZ0</property>
  <property value="-0.1">icing/f-ice/CZalpha</property>
  <property value="-0.014">icing/f-ice/CZq</property>
  <property value="-0.095">icing/f-ice/CZde</property>
  <property value="0.0">icing/f-ice/Cm0</property>
  <property value="-0.099">icing/f-ice/Cmalpha</property>
  <property value="-0.035">icing/f-ice/Cmq</property>
  <property value="-0.1">icing/f-ice/Cmde</property>
  <!-- Section VI: total-drag rise of the fully iced airplane, as a fraction of the clean
       drag (the paper's choice; Twin Otter: 5-30 %). -->
  <property value="0.15">icing/f-ice/CD</property>
  <!-- Lateral-directional icing factors (section lateral_ice of the TOML): the UIUC Twin
       Otter model's k's times 0.0675, the factor that turns its longitudinal k's into
       Table 1. Each multiplies its derivative's part on each surface owning one. -->
  <property value="-0.2">icing/f-ice/CYbeta</property>
  <property value="-0.1">icing/f-ice/Clbeta</property>
  <property value="-0.1">icing/f-ice/Clp</property>
  <property value="-0.1">icing/f-ice/Clda</property>
  <property value="-0.08">icing/f-ice/Cldr</property>
  <property value="-0.2">icing/f-ice/Cnbeta</property>
  <property value="-0.06">icing/f-ice/Cnr</property>
  <property value="-0.08">icing/f-ice/Cndr</property>
  <property value="-0.08">icing/f-ice/CYdr</property>
  <!-- Asymmetric wing ice: 0 (default) both halves take the wing's severity
       (icing/wing/*); 1 each half its own (icing/left-wing/*, icing/right-wing/*). -->
  <property value="0.0">icing/wing/asymmetric</property>

  <!-- wing: severity command and encounter timing (defaults: clean, static). -->
  <property value="0.0">icing/wing/severity-final</property>
  <property value="0.0">icing/wing/onset-time-sec</property>
  <property value="0.0">icing/wing/transient-time-sec</property>
  <!-- wing de-icing boots: first cycle time (negative: none), period (0: one cycle). -->
  <property value="-1.0">icing/wing/boot-time-sec</property>
  <property value="0.0">icing/wing/boot-period-sec</property>
  <!-- Fraction of the ice left after a cycle: residual and intercycle ice (Broeren, Addy and Bragg, paper ref. [11]); 0.2 is an engineering assumption. -->
  <property value="0.2">icing/wing/boot-residual</property>
  <!-- Time to rebuild the full ice after a cycle (engineering assumption). -->
  <property value="60.0">icing/wing/reaccretion-time-sec</property>
  <!-- Fall of the wing stall angle of attack at full ice, deg: engineering assumption within the 3-8 deg reported for leading-edge ice shapes (Lee and Bragg, paper ref. [10]; Bragg, ref. [14]). -->
  <property value="4.0">icing/wing/delta-alpha-stall-deg</property>

  <!-- tail: severity command and encounter timing (defaults: clean, static). -->
  <property value="0.0">icing/tail/severity-final</property>
  <property value="0.0">icing/tail/onset-time-sec</property>
  <property value="0.0">icing/tail/transient-time-sec</property>
  <!-- tail de-icing boots: first cycle time (negative: none), period (0: one cycle). -->
  <property value="-1.0">icing/tail/boot-time-sec</property>
  <property value="0.0">icing/tail/boot-period-sec</property>
  <!-- Fraction of the ice left after a cycle: residual and intercycle ice (Broeren, Addy and Bragg, paper ref. [11]); 0.2 is an engineering assumption. -->
  <property value="0.2">icing/tail/boot-residual</property>
  <!-- Time to rebuild the full ice after a cycle (engineering assumption). -->
  <property value="60.0">icing/tail/reaccretion-time-sec</property>
  <!-- Fall of the tail stall angle of attack at full ice, deg: larger than the wing's because the tail's thinner, smaller-chord section collects relatively more ice (NASA Twin Otter tailplane icing program); engineering assumption. -->
  <property value="6.0">icing/tail/delta-alpha-stall-deg</property>

  <!-- left-wing: severity command and encounter timing (defaults: clean, static). -->
  <property value="0.0">icing/left-wing/severity-final</property>
  <property value="0.0">icing/left-wing/onset-time-sec</property>
  <property value="0.0">icing/left-wing/transient-time-sec</property>
  <!-- left-wing de-icing boots: first cycle time (negative: none), period (0: one cycle). -->
  <property value="-1.0">icing/left-wing/boot-time-sec</property>
  <property value="0.0">icing/left-wing/boot-period-sec</property>
  <!-- Fraction of the ice left after a cycle: residual and intercycle ice (Broeren, Addy and Bragg, paper ref. [11]); 0.2 is an engineering assumption. -->
  <property value="0.2">icing/left-wing/boot-residual</property>
  <!-- Time to rebuild the full ice after a cycle (engineering assumption). -->
  <property value="60.0">icing/left-wing/reaccretion-time-sec</property>

  <!-- right-wing: severity command and encounter timing (defaults: clean, static). -->
  <property value="0.0">icing/right-wing/severity-final</property>
  <property value="0.0">icing/right-wing/onset-time-sec</property>
  <property value="0.0">icing/right-wing/transient-time-sec</property>
  <!-- right-wing de-icing boots: first cycle time (negative: none), period (0: one cycle). -->
  <property value="-1.0">icing/right-wing/boot-time-sec</property>
  <property value="0.0">icing/right-wing/boot-period-sec</property>
  <!-- Fraction of the ice left after a cycle: residual and intercycle ice (Broeren, Addy and Bragg, paper ref. [11]); 0.2 is an engineering assumption. -->
  <property value="0.2">icing/right-wing/boot-residual</property>
  <!-- Time to rebuild the full ice after a cycle (engineering assumption). -->
  <property value="60.0">icing/right-wing/reaccretion-time-sec</property>

  <!-- vertical-tail: severity command and encounter timing (defaults: clean, static). -->
  <property value="0.0">icing/vertical-tail/severity-final</property>
  <property value="0.0">icing/vertical-tail/onset-time-sec</property>
  <property value="0.0">icing/vertical-tail/transient-time-sec</property>
  <!-- vertical-tail de-icing boots: first cycle time (negative: none), period (0: one cycle). -->
  <property value="-1.0">icing/vertical-tail/boot-time-sec</property>
  <property value="0.0">icing/vertical-tail/boot-period-sec</property>
  <!-- Fraction of the ice left after a cycle: residual and intercycle ice (Broeren, Addy and Bragg, paper ref. [11]); 0.2 is an engineering assumption. -->
  <property value="0.2">icing/vertical-tail/boot-residual</property>
  <!-- Time to rebuild the full ice after a cycle (engineering assumption). -->
  <property value="60.0">icing/vertical-tail/reaccretion-time-sec</property>

  <!-- ==================== Gates ==================== -->
  <!-- The wing's and the tail's channels and the wing halves' channel run at the 10 Hz
       frames (and at every trim evaluation) only while they can give other numbers than
       the clean airplane's: a surface's while its final severity is not 0, or until it
       has run once with a final severity of 0 (its severity is then exactly 0); the
       halves' while the wing's channel runs, the wing is asymmetric or the fin's final
       severity is not 0, or until they have run once with the wing's and the fin's
       severities 0 (every factor is then exactly 1). Skipped,
       a channel's outputs keep the numbers it would compute, so every flight is the same
       bit for bit; its intermediate properties (the ramp's fraction, the boots' timing)
       keep their last values. The flags icing/<surface>/due are raised here, at the
       10 Hz frames, and dropped by the last channel of this system in the same frame:
       each gated channel runs at every frame (execrate 1) while its flag is up, so at
       the 10 Hz frames the other channels run in, in step with them. -->
  <property value="0">icing/wing/due</property>
  <property value="0">icing/tail/due</property>
  <property value="0">icing/halves/due</property>
  <channel name="Icing gates" execrate="12">
    <fcs_function name="icing/wing/due-now">
      <function>
        <or>
          <nq>
            <property>icing/wing/severity-final</property>
            <value> 0.0 </value>
          </nq>
          <not>
            <property>icing/wing/clean-done</property>
          </not>
        </or>
      </function>
      <output>icing/wing/due</output>
    </fcs_function>
    <fcs_function name="icing/tail/due-now">
      <function>
        <or>
          <nq>
            <property>icing/tail/severity-final</property>
            <value> 0.0 </value>
          </nq>
          <not>
            <property>icing/tail/clean-done</property>
          </not>
        </or>
      </function>
      <output>icing/tail/due</output>
    </fcs_function>
    <fcs_function name="icing/halves/due-now">
      <function>
        <or>
          <not>
            <property>icing/halves/clean-done</property>
          </not>
          <nq>
            <property>icing/wing/asymmetric</property>
            <value> 0.0 </value>
          </nq>
          <property>icing/wing/due-now</property>
          <nq>
            <property>icing/vertical-tail/severity-final</property>
            <value> 0.0 </value>
          </nq>
        </or>
      </function>
      <output>icing/halves/due</output>
    </fcs_function>
  </channel>

  <!-- ==================== Wing-fuselage ==================== -->
  <channel name="Wing-fuselage icing" execrate="1" execute="icing/wing/due">
    <!-- No-boot accretion A(t): 0 before the onset, then a linear ramp over the transient
         time to the final severity (or a step at the onset when the transient time is 0). -->
    <fcs_function name="icing/wing/accretion-fraction">
      <function>
        <ifthen>
          <gt>
            <property>icing/wing/transient-time-sec</property>
            <value> 0.0 </value>
          </gt>
          <min>
            <value> 1.0 </value>
            <max>
              <value> 0.0 </value>
              <quotient>
                <difference>
                  <property>simulation/sim-time-sec</property>
                  <property>icing/wing/onset-time-sec</property>
                </difference>
                <property>icing/wing/transient-time-sec</property>
              </quotient>
            </max>
          </min>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/wing/onset-time-sec</property>
          </ge>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/severity-no-boots">
      <function>
        <product>
          <property>icing/wing/severity-final</property>
          <property>icing/wing/accretion-fraction</property>
        </product>
      </function>
    </fcs_function>

    <!-- Boots: active once sim time passes the first cycle (boot-time-sec >= 0). -->
    <fcs_function name="icing/wing/boots-active">
      <function>
        <and>
          <ge>
            <property>icing/wing/boot-time-sec</property>
            <value> 0.0 </value>
          </ge>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/wing/boot-time-sec</property>
          </ge>
        </and>
      </function>
    </fcs_function>
    <!-- Time since the last cycle: one cycle (period 0) or one every period. -->
    <fcs_function name="icing/wing/time-since-boot-sec">
      <function>
        <ifthen>
          <gt>
            <property>icing/wing/boot-period-sec</property>
            <value> 0.0 </value>
          </gt>
          <mod>
            <max>
              <value> 0.0 </value>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/wing/boot-time-sec</property>
              </difference>
            </max>
            <property>icing/wing/boot-period-sec</property>
          </mod>
          <max>
            <value> 0.0 </value>
            <difference>
              <property>simulation/sim-time-sec</property>
              <property>icing/wing/boot-time-sec</property>
            </difference>
          </max>
        </ifthen>
      </function>
    </fcs_function>
    <!-- No-boot severity at the last cycle, A(t - tau). -->
    <fcs_function name="icing/wing/severity-at-boot">
      <function>
        <product>
          <property>icing/wing/severity-final</property>
          <ifthen>
            <gt>
              <property>icing/wing/transient-time-sec</property>
              <value> 0.0 </value>
            </gt>
            <min>
              <value> 1.0 </value>
              <max>
                <value> 0.0 </value>
                <quotient>
                  <difference>
                    <difference>
                      <property>simulation/sim-time-sec</property>
                      <property>icing/wing/time-since-boot-sec</property>
                    </difference>
                    <property>icing/wing/onset-time-sec</property>
                  </difference>
                  <property>icing/wing/transient-time-sec</property>
                </quotient>
              </max>
            </min>
            <ge>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/wing/time-since-boot-sec</property>
              </difference>
              <property>icing/wing/onset-time-sec</property>
            </ge>
          </ifthen>
        </product>
      </function>
    </fcs_function>
    <!-- After a cycle: the residual fraction stays, then ice re-accretes at
         severity-final / reaccretion-time, never above the no-boot severity. -->
    <fcs_function name="icing/wing/severity-with-boots">
      <function>
        <min>
          <property>icing/wing/severity-no-boots</property>
          <sum>
            <product>
              <property>icing/wing/boot-residual</property>
              <property>icing/wing/severity-at-boot</property>
            </product>
            <product>
              <quotient>
                <property>icing/wing/severity-final</property>
                <max>
                  <property>icing/wing/reaccretion-time-sec</property>
                  <value> 1e-6 </value>
                </max>
              </quotient>
              <property>icing/wing/time-since-boot-sec</property>
            </product>
          </sum>
        </min>
      </function>
    </fcs_function>
    <!-- The severity its ramp and boots give, clipped to [0, 1]. -->
    <fcs_function name="icing/wing/severity-symmetric">
      <function>
        <min>
          <value> 1.0 </value>
          <max>
            <value> 0.0 </value>
            <ifthen>
              <property>icing/wing/boots-active</property>
              <property>icing/wing/severity-with-boots</property>
              <property>icing/wing/severity-no-boots</property>
            </ifthen>
          </max>
        </min>
      </function>
    </fcs_function>
    <!-- 1 when this run had a final severity of 0: its severity is then exactly 0 (0 times
         its ramp, clipped), and the channel need not run again while the final severity
         stays 0 (icing/wing/due, the gate channel). -->
    <fcs_function name="icing/wing/clean-done">
      <function>
        <eq>
          <property>icing/wing/severity-final</property>
          <value> 0.0 </value>
        </eq>
      </function>
    </fcs_function>
  </channel>

  <!-- ==================== Horizontal tail ==================== -->
  <channel name="Horizontal tail icing" execrate="1" execute="icing/tail/due">
    <!-- No-boot accretion A(t): 0 before the onset, then a linear ramp over the transient
         time to the final severity (or a step at the onset when the transient time is 0). -->
    <fcs_function name="icing/tail/accretion-fraction">
      <function>
        <ifthen>
          <gt>
            <property>icing/tail/transient-time-sec</property>
            <value> 0.0 </value>
          </gt>
          <min>
            <value> 1.0 </value>
            <max>
              <value> 0.0 </value>
              <quotient>
                <difference>
                  <property>simulation/sim-time-sec</property>
                  <property>icing/tail/onset-time-sec</property>
                </difference>
                <property>icing/tail/transient-time-sec</property>
              </quotient>
            </max>
          </min>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/tail/onset-time-sec</property>
          </ge>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/severity-no-boots">
      <function>
        <product>
          <property>icing/tail/severity-final</property>
          <property>icing/tail/accretion-fraction</property>
        </product>
      </function>
    </fcs_function>

    <!-- Boots: active once sim time passes the first cycle (boot-time-sec >= 0). -->
    <fcs_function name="icing/tail/boots-active">
      <function>
        <and>
          <ge>
            <property>icing/tail/boot-time-sec</property>
            <value> 0.0 </value>
          </ge>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/tail/boot-time-sec</property>
          </ge>
        </and>
      </function>
    </fcs_function>
    <!-- Time since the last cycle: one cycle (period 0) or one every period. -->
    <fcs_function name="icing/tail/time-since-boot-sec">
      <function>
        <ifthen>
          <gt>
            <property>icing/tail/boot-period-sec</property>
            <value> 0.0 </value>
          </gt>
          <mod>
            <max>
              <value> 0.0 </value>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/tail/boot-time-sec</property>
              </difference>
            </max>
            <property>icing/tail/boot-period-sec</property>
          </mod>
          <max>
            <value> 0.0 </value>
            <difference>
              <property>simulation/sim-time-sec</property>
              <property>icing/tail/boot-time-sec</property>
            </difference>
          </max>
        </ifthen>
      </function>
    </fcs_function>
    <!-- No-boot severity at the last cycle, A(t - tau). -->
    <fcs_function name="icing/tail/severity-at-boot">
      <function>
        <product>
          <property>icing/tail/severity-final</property>
          <ifthen>
            <gt>
              <property>icing/tail/transient-time-sec</property>
              <value> 0.0 </value>
            </gt>
            <min>
              <value> 1.0 </value>
              <max>
                <value> 0.0 </value>
                <quotient>
                  <difference>
                    <difference>
                      <property>simulation/sim-time-sec</property>
                      <property>icing/tail/time-since-boot-sec</property>
                    </difference>
                    <property>icing/tail/onset-time-sec</property>
                  </difference>
                  <property>icing/tail/transient-time-sec</property>
                </quotient>
              </max>
            </min>
            <ge>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/tail/time-since-boot-sec</property>
              </difference>
              <property>icing/tail/onset-time-sec</property>
            </ge>
          </ifthen>
        </product>
      </function>
    </fcs_function>
    <!-- After a cycle: the residual fraction stays, then ice re-accretes at
         severity-final / reaccretion-time, never above the no-boot severity. -->
    <fcs_function name="icing/tail/severity-with-boots">
      <function>
        <min>
          <property>icing/tail/severity-no-boots</property>
          <sum>
            <product>
              <property>icing/tail/boot-residual</property>
              <property>icing/tail/severity-at-boot</property>
            </product>
            <product>
              <quotient>
                <property>icing/tail/severity-final</property>
                <max>
                  <property>icing/tail/reaccretion-time-sec</property>
                  <value> 1e-6 </value>
                </max>
              </quotient>
              <property>icing/tail/time-since-boot-sec</property>
            </product>
          </sum>
        </min>
      </function>
    </fcs_function>
    <!-- The severity its ramp and boots give, clipped to [0, 1]. -->
    <fcs_function name="icing/tail/severity">
      <function>
        <min>
          <value> 1.0 </value>
          <max>
            <value> 0.0 </value>
            <ifthen>
              <property>icing/tail/boots-active</property>
              <property>icing/tail/severity-with-boots</property>
              <property>icing/tail/severity-no-boots</property>
            </ifthen>
          </max>
        </min>
      </function>
    </fcs_function>

    <!-- Factors 1 + severity * f_ice (Eq. 1, 16, 17), one per derivative part this
         surface owns (Table 1, the drag of Section VI, the lateral_ice factors). -->
    <fcs_function name="icing/tail/k-CZ0">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/CZ0</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/k-CZalpha">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/CZalpha</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/k-CZq">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/CZq</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/k-CZde">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/CZde</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/k-Cm0">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/Cm0</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/k-Cmalpha">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/Cmalpha</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/k-Cmq">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/Cmq</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/k-Cmde">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/Cmde</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/tail/k-CD">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/tail/severity</property>
            <property>icing/f-ice/CD</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- 1 when this run had a final severity of 0: its severity is then exactly 0 (0 times
         its ramp, clipped), and the channel need not run again while the final severity
         stays 0 (icing/tail/due, the gate channel). -->
    <fcs_function name="icing/tail/clean-done">
      <function>
        <eq>
          <property>icing/tail/severity-final</property>
          <value> 0.0 </value>
        </eq>
      </function>
    </fcs_function>
  </channel>

  <!-- ==================== Left wing half ==================== -->
  <channel name="Left wing half icing" execrate="12" execute="icing/wing/asymmetric">
    <!-- No-boot accretion A(t): 0 before the onset, then a linear ramp over the transient
         time to the final severity (or a step at the onset when the transient time is 0). -->
    <fcs_function name="icing/left-wing/accretion-fraction">
      <function>
        <ifthen>
          <gt>
            <property>icing/left-wing/transient-time-sec</property>
            <value> 0.0 </value>
          </gt>
          <min>
            <value> 1.0 </value>
            <max>
              <value> 0.0 </value>
              <quotient>
                <difference>
                  <property>simulation/sim-time-sec</property>
                  <property>icing/left-wing/onset-time-sec</property>
                </difference>
                <property>icing/left-wing/transient-time-sec</property>
              </quotient>
            </max>
          </min>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/left-wing/onset-time-sec</property>
          </ge>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="icing/left-wing/severity-no-boots">
      <function>
        <product>
          <property>icing/left-wing/severity-final</property>
          <property>icing/left-wing/accretion-fraction</property>
        </product>
      </function>
    </fcs_function>

    <!-- Boots: active once sim time passes the first cycle (boot-time-sec >= 0). -->
    <fcs_function name="icing/left-wing/boots-active">
      <function>
        <and>
          <ge>
            <property>icing/left-wing/boot-time-sec</property>
            <value> 0.0 </value>
          </ge>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/left-wing/boot-time-sec</property>
          </ge>
        </and>
      </function>
    </fcs_function>
    <!-- Time since the last cycle: one cycle (period 0) or one every period. -->
    <fcs_function name="icing/left-wing/time-since-boot-sec">
      <function>
        <ifthen>
          <gt>
            <property>icing/left-wing/boot-period-sec</property>
            <value> 0.0 </value>
          </gt>
          <mod>
            <max>
              <value> 0.0 </value>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/left-wing/boot-time-sec</property>
              </difference>
            </max>
            <property>icing/left-wing/boot-period-sec</property>
          </mod>
          <max>
            <value> 0.0 </value>
            <difference>
              <property>simulation/sim-time-sec</property>
              <property>icing/left-wing/boot-time-sec</property>
            </difference>
          </max>
        </ifthen>
      </function>
    </fcs_function>
    <!-- No-boot severity at the last cycle, A(t - tau). -->
    <fcs_function name="icing/left-wing/severity-at-boot">
      <function>
        <product>
          <property>icing/left-wing/severity-final</property>
          <ifthen>
            <gt>
              <property>icing/left-wing/transient-time-sec</property>
              <value> 0.0 </value>
            </gt>
            <min>
              <value> 1.0 </value>
              <max>
                <value> 0.0 </value>
                <quotient>
                  <difference>
                    <difference>
                      <property>simulation/sim-time-sec</property>
                      <property>icing/left-wing/time-since-boot-sec</property>
                    </difference>
                    <property>icing/left-wing/onset-time-sec</property>
                  </difference>
                  <property>icing/left-wing/transient-time-sec</property>
                </quotient>
              </max>
            </min>
            <ge>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/left-wing/time-since-boot-sec</property>
              </difference>
              <property>icing/left-wing/onset-time-sec</property>
            </ge>
          </ifthen>
        </product>
      </function>
    </fcs_function>
    <!-- After a cycle: the residual fraction stays, then ice re-accretes at
         severity-final / reaccretion-time, never above the no-boot severity. -->
    <fcs_function name="icing/left-wing/severity-with-boots">
      <function>
        <min>
          <property>icing/left-wing/severity-no-boots</property>
          <sum>
            <product>
              <property>icing/left-wing/boot-residual</property>
              <property>icing/left-wing/severity-at-boot</property>
            </product>
            <product>
              <quotient>
                <property>icing/left-wing/severity-final</property>
                <max>
                  <property>icing/left-wing/reaccretion-time-sec</property>
                  <value> 1e-6 </value>
                </max>
              </quotient>
              <property>icing/left-wing/time-since-boot-sec</property>
            </product>
          </sum>
        </min>
      </function>
    </fcs_function>
    <!-- The severity its ramp and boots give, clipped to [0, 1]. -->
    <fcs_function name="icing/left-wing/severity-own">
      <function>
        <min>
          <value> 1.0 </value>
          <max>
            <value> 0.0 </value>
            <ifthen>
              <property>icing/left-wing/boots-active</property>
              <property>icing/left-wing/severity-with-boots</property>
              <property>icing/left-wing/severity-no-boots</property>
            </ifthen>
          </max>
        </min>
      </function>
    </fcs_function>
  </channel>

  <!-- ==================== Right wing half ==================== -->
  <channel name="Right wing half icing" execrate="12" execute="icing/wing/asymmetric">
    <!-- No-boot accretion A(t): 0 before the onset, then a linear ramp over the transient
         time to the final severity (or a step at the onset when the transient time is 0). -->
    <fcs_function name="icing/right-wing/accretion-fraction">
      <function>
        <ifthen>
          <gt>
            <property>icing/right-wing/transient-time-sec</property>
            <value> 0.0 </value>
          </gt>
          <min>
            <value> 1.0 </value>
            <max>
              <value> 0.0 </value>
              <quotient>
                <difference>
                  <property>simulation/sim-time-sec</property>
                  <property>icing/right-wing/onset-time-sec</property>
                </difference>
                <property>icing/right-wing/transient-time-sec</property>
              </quotient>
            </max>
          </min>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/right-wing/onset-time-sec</property>
          </ge>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="icing/right-wing/severity-no-boots">
      <function>
        <product>
          <property>icing/right-wing/severity-final</property>
          <property>icing/right-wing/accretion-fraction</property>
        </product>
      </function>
    </fcs_function>

    <!-- Boots: active once sim time passes the first cycle (boot-time-sec >= 0). -->
    <fcs_function name="icing/right-wing/boots-active">
      <function>
        <and>
          <ge>
            <property>icing/right-wing/boot-time-sec</property>
            <value> 0.0 </value>
          </ge>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/right-wing/boot-time-sec</property>
          </ge>
        </and>
      </function>
    </fcs_function>
    <!-- Time since the last cycle: one cycle (period 0) or one every period. -->
    <fcs_function name="icing/right-wing/time-since-boot-sec">
      <function>
        <ifthen>
          <gt>
            <property>icing/right-wing/boot-period-sec</property>
            <value> 0.0 </value>
          </gt>
          <mod>
            <max>
              <value> 0.0 </value>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/right-wing/boot-time-sec</property>
              </difference>
            </max>
            <property>icing/right-wing/boot-period-sec</property>
          </mod>
          <max>
            <value> 0.0 </value>
            <difference>
              <property>simulation/sim-time-sec</property>
              <property>icing/right-wing/boot-time-sec</property>
            </difference>
          </max>
        </ifthen>
      </function>
    </fcs_function>
    <!-- No-boot severity at the last cycle, A(t - tau). -->
    <fcs_function name="icing/right-wing/severity-at-boot">
      <function>
        <product>
          <property>icing/right-wing/severity-final</property>
          <ifthen>
            <gt>
              <property>icing/right-wing/transient-time-sec</property>
              <value> 0.0 </value>
            </gt>
            <min>
              <value> 1.0 </value>
              <max>
                <value> 0.0 </value>
                <quotient>
                  <difference>
                    <difference>
                      <property>simulation/sim-time-sec</property>
                      <property>icing/right-wing/time-since-boot-sec</property>
                    </difference>
                    <property>icing/right-wing/onset-time-sec</property>
                  </difference>
                  <property>icing/right-wing/transient-time-sec</property>
                </quotient>
              </max>
            </min>
            <ge>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/right-wing/time-since-boot-sec</property>
              </difference>
              <property>icing/right-wing/onset-time-sec</property>
            </ge>
          </ifthen>
        </product>
      </function>
    </fcs_function>
    <!-- After a cycle: the residual fraction stays, then ice re-accretes at
         severity-final / reaccretion-time, never above the no-boot severity. -->
    <fcs_function name="icing/right-wing/severity-with-boots">
      <function>
        <min>
          <property>icing/right-wing/severity-no-boots</property>
          <sum>
            <product>
              <property>icing/right-wing/boot-residual</property>
              <property>icing/right-wing/severity-at-boot</property>
            </product>
            <product>
              <quotient>
                <property>icing/right-wing/severity-final</property>
                <max>
                  <property>icing/right-wing/reaccretion-time-sec</property>
                  <value> 1e-6 </value>
                </max>
              </quotient>
              <property>icing/right-wing/time-since-boot-sec</property>
            </product>
          </sum>
        </min>
      </function>
    </fcs_function>
    <!-- The severity its ramp and boots give, clipped to [0, 1]. -->
    <fcs_function name="icing/right-wing/severity-own">
      <function>
        <min>
          <value> 1.0 </value>
          <max>
            <value> 0.0 </value>
            <ifthen>
              <property>icing/right-wing/boots-active</property>
              <property>icing/right-wing/severity-with-boots</property>
              <property>icing/right-wing/severity-no-boots</property>
            </ifthen>
          </max>
        </min>
      </function>
    </fcs_function>
  </channel>

  <!-- ==================== Vertical tail ==================== -->
  <channel name="Vertical tail icing" execrate="12" execute="icing/vertical-tail/severity-final">
    <!-- No-boot accretion A(t): 0 before the onset, then a linear ramp over the transient
         time to the final severity (or a step at the onset when the transient time is 0). -->
    <fcs_function name="icing/vertical-tail/accretion-fraction">
      <function>
        <ifthen>
          <gt>
            <property>icing/vertical-tail/transient-time-sec</property>
            <value> 0.0 </value>
          </gt>
          <min>
            <value> 1.0 </value>
            <max>
              <value> 0.0 </value>
              <quotient>
                <difference>
                  <property>simulation/sim-time-sec</property>
                  <property>icing/vertical-tail/onset-time-sec</property>
                </difference>
                <property>icing/vertical-tail/transient-time-sec</property>
              </quotient>
            </max>
          </min>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/vertical-tail/onset-time-sec</property>
          </ge>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="icing/vertical-tail/severity-no-boots">
      <function>
        <product>
          <property>icing/vertical-tail/severity-final</property>
          <property>icing/vertical-tail/accretion-fraction</property>
        </product>
      </function>
    </fcs_function>

    <!-- Boots: active once sim time passes the first cycle (boot-time-sec >= 0). -->
    <fcs_function name="icing/vertical-tail/boots-active">
      <function>
        <and>
          <ge>
            <property>icing/vertical-tail/boot-time-sec</property>
            <value> 0.0 </value>
          </ge>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/vertical-tail/boot-time-sec</property>
          </ge>
        </and>
      </function>
    </fcs_function>
    <!-- Time since the last cycle: one cycle (period 0) or one every period. -->
    <fcs_function name="icing/vertical-tail/time-since-boot-sec">
      <function>
        <ifthen>
          <gt>
            <property>icing/vertical-tail/boot-period-sec</property>
            <value> 0.0 </value>
          </gt>
          <mod>
            <max>
              <value> 0.0 </value>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/vertical-tail/boot-time-sec</property>
              </difference>
            </max>
            <property>icing/vertical-tail/boot-period-sec</property>
          </mod>
          <max>
            <value> 0.0 </value>
            <difference>
              <property>simulation/sim-time-sec</property>
              <property>icing/vertical-tail/boot-time-sec</property>
            </difference>
          </max>
        </ifthen>
      </function>
    </fcs_function>
    <!-- No-boot severity at the last cycle, A(t - tau). -->
    <fcs_function name="icing/vertical-tail/severity-at-boot">
      <function>
        <product>
          <property>icing/vertical-tail/severity-final</property>
          <ifthen>
            <gt>
              <property>icing/vertical-tail/transient-time-sec</property>
              <value> 0.0 </value>
            </gt>
            <min>
              <value> 1.0 </value>
              <max>
                <value> 0.0 </value>
                <quotient>
                  <difference>
                    <difference>
                      <property>simulation/sim-time-sec</property>
                      <property>icing/vertical-tail/time-since-boot-sec</property>
                    </difference>
                    <property>icing/vertical-tail/onset-time-sec</property>
                  </difference>
                  <property>icing/vertical-tail/transient-time-sec</property>
                </quotient>
              </max>
            </min>
            <ge>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/vertical-tail/time-since-boot-sec</property>
              </difference>
              <property>icing/vertical-tail/onset-time-sec</property>
            </ge>
          </ifthen>
        </product>
      </function>
    </fcs_function>
    <!-- After a cycle: the residual fraction stays, then ice re-accretes at
         severity-final / reaccretion-time, never above the no-boot severity. -->
    <fcs_function name="icing/vertical-tail/severity-with-boots">
      <function>
        <min>
          <property>icing/vertical-tail/severity-no-boots</property>
          <sum>
            <product>
              <property>icing/vertical-tail/boot-residual</property>
              <property>icing/vertical-tail/severity-at-boot</property>
            </product>
            <product>
              <quotient>
                <property>icing/vertical-tail/severity-final</property>
                <max>
                  <property>icing/vertical-tail/reaccretion-time-sec</property>
                  <value> 1e-6 </value>
                </max>
              </quotient>
              <property>icing/vertical-tail/time-since-boot-sec</property>
            </product>
          </sum>
        </min>
      </function>
    </fcs_function>
    <!-- The severity its ramp and boots give, clipped to [0, 1]. -->
    <fcs_function name="icing/vertical-tail/severity-own">
      <function>
        <min>
          <value> 1.0 </value>
          <max>
            <value> 0.0 </value>
            <ifthen>
              <property>icing/vertical-tail/boots-active</property>
              <property>icing/vertical-tail/severity-with-boots</property>
              <property>icing/vertical-tail/severity-no-boots</property>
            </ifthen>
          </max>
        </min>
      </function>
    </fcs_function>
  </channel>

  <!-- ==================== Wing halves ==================== -->
  <!-- After the surfaces' channels, so that it reads their severities of this frame. -->
  <!-- Gated (icing/halves/due, the gate channel): it runs while a severity it reads is not
       0, or until it has run once with all of them 0. -->
  <channel name="Wing halves icing" execrate="1" execute="icing/halves/due">
    <!-- Each half's severity: the symmetric wing's (icing/wing/*, today's input) unless
         icing/wing/asymmetric is 1, then the half's own (icing/left-wing/*,
         icing/right-wing/*). -->
    <fcs_function name="icing/left-wing/severity">
      <function>
        <ifthen>
          <property>icing/wing/asymmetric</property>
          <property>icing/left-wing/severity-own</property>
          <property>icing/wing/severity-symmetric</property>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="icing/right-wing/severity">
      <function>
        <ifthen>
          <property>icing/wing/asymmetric</property>
          <property>icing/right-wing/severity-own</property>
          <property>icing/wing/severity-symmetric</property>
        </ifthen>
      </function>
    </fcs_function>
    <!-- The wing-fuselage's severity, the mean of the halves': each half carries half of
         every wing term, and a term linear in each half's factor is then the clean one
         times 1 + mean * f_ice. With symmetric ice 0.5 * (s + s) is s exactly, so the
         wing's terms are today's bit for bit. Its stall and all its factors use it. -->
    <fcs_function name="icing/wing/severity">
      <function>
        <product>
          <value> 0.5 </value>
          <sum>
            <property>icing/left-wing/severity</property>
            <property>icing/right-wing/severity</property>
          </sum>
        </product>
      </function>
    </fcs_function>
    <!-- The fin's severity: its channel's, or exactly 0 when its final severity is 0
         (its channel is then off; its ramp and boots would give 0). -->
    <fcs_function name="icing/vertical-tail/severity">
      <function>
        <ifthen>
          <property>icing/vertical-tail/severity-final</property>
          <property>icing/vertical-tail/severity-own</property>
          <value> 0.0 </value>
        </ifthen>
      </function>
    </fcs_function>

    <!-- Factors 1 + severity * f_ice (Eq. 1, 16, 17), one per derivative part this
         surface owns (Table 1, the drag of Section VI, the lateral_ice factors). -->
    <fcs_function name="icing/wing/k-CZ0">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/CZ0</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/k-CZalpha">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/CZalpha</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/k-CZq">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/CZq</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/k-CZde">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/CZde</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/k-Cm0">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Cm0</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/k-Cmalpha">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Cmalpha</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/k-Cmq">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Cmq</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/k-Cmde">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Cmde</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="icing/wing/k-CD">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/CD</property>
          </product>
        </sum>
      </function>
    </fcs_function>

    <!-- Lateral-directional factors: each derivative's parts (pyicing/paper/lateral.py,
         lateral_split), each times its surface's 1 + eta * f_ice, summed over the clean
         total: 1 + s_wf * eta_wing * f_ice + s_vt * eta_vertical-tail * f_ice, with the
         shares s = part / total. docs/icing.md, "Lateral-directional ice". -->
    <!-- CYbeta = -0.393: vertical tail -0.3117; -0.0813 not iced -->
    <fcs_function name="icing/lateral/k-CYbeta">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> 0.7931297709923664 </value>
            <property>icing/vertical-tail/severity</property>
            <property>icing/f-ice/CYbeta</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Clbeta = -0.0923: wing-fuselage -0.0678, vertical tail -0.0245 -->
    <fcs_function name="icing/lateral/k-Clbeta">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> 0.7345612134344529 </value>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Clbeta</property>
          </product>
          <product>
            <value> 0.26543878656554715 </value>
            <property>icing/vertical-tail/severity</property>
            <property>icing/f-ice/Clbeta</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Clp = -0.484: wing-fuselage -0.480148, vertical tail -0.003852 -->
    <fcs_function name="icing/lateral/k-Clp">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> 0.9920413223140496 </value>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Clp</property>
          </product>
          <product>
            <value> 0.007958677685950414 </value>
            <property>icing/vertical-tail/severity</property>
            <property>icing/f-ice/Clp</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Clda = 0.229: wing-fuselage 0.229 -->
    <fcs_function name="icing/lateral/k-Clda">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> 1.0 </value>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Clda</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Cldr = 0.0147: vertical tail 0.0147 -->
    <fcs_function name="icing/lateral/k-Cldr">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> 1.0 </value>
            <property>icing/vertical-tail/severity</property>
            <property>icing/f-ice/Cldr</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Cnbeta = 0.0587: wing-fuselage -0.0488, vertical tail 0.1075 -->
    <fcs_function name="icing/lateral/k-Cnbeta">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> -0.8313458262350937 </value>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Cnbeta</property>
          </product>
          <product>
            <value> 1.8313458262350937 </value>
            <property>icing/vertical-tail/severity</property>
            <property>icing/f-ice/Cnbeta</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Cnr = -0.0937: wing-fuselage -0.01954, vertical tail -0.07416 -->
    <fcs_function name="icing/lateral/k-Cnr">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> 0.2085378868729989 </value>
            <property>icing/wing/severity</property>
            <property>icing/f-ice/Cnr</property>
          </product>
          <product>
            <value> 0.7914621131270011 </value>
            <property>icing/vertical-tail/severity</property>
            <property>icing/f-ice/Cnr</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- Cndr = -0.0645: vertical tail -0.0645 -->
    <fcs_function name="icing/lateral/k-Cndr">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> 1.0 </value>
            <property>icing/vertical-tail/severity</property>
            <property>icing/f-ice/Cndr</property>
          </product>
        </sum>
      </function>
    </fcs_function>
    <!-- CYdr = 0.187: vertical tail 0.187 -->
    <fcs_function name="icing/lateral/k-CYdr">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <value> 1.0 </value>
            <property>icing/vertical-tail/severity</property>
            <property>icing/f-ice/CYdr</property>
          </product>
        </sum>
      </function>
    </fcs_function>

    <!-- 1 when this run had the wing's and the fin's severities 0: every factor above is
         then exactly 1 (1 + 0 f_ice), and the channel need not run again while the
         severities it reads stay 0 (icing/halves/due, the gate channel). -->
    <fcs_function name="icing/halves/clean-done">
      <function>
        <and>
          <eq>
            <property>icing/wing/severity</property>
            <value> 0.0 </value>
          </eq>
          <eq>
            <property>icing/vertical-tail/severity</property>
            <value> 0.0 </value>
          </eq>
        </and>
      </function>
    </fcs_function>
  </channel>

  <!-- ==================== Gates, dropped ==================== -->
  <!-- After every gated channel: the flags are down again until the next 10 Hz frame. -->
  <channel name="Icing gates dropped" execrate="12">
    <fcs_function name="icing/gates-dropped">
      <function>
        <value> 0.0 </value>
      </function>
      <output>icing/wing/due</output>
      <output>icing/tail/due</output>
      <output>icing/halves/due</output>
    </fcs_function>
  </channel>

</system>
