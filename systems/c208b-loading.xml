<?xml version="1.0"?>
<!--
  Loading of the C208B: sets the payload point mass (pointmass 0 of c208b.xml) so the
  airplane has the gross weight and CG asked for, given the empty airplane and the fuel
  in the tanks. Usable from a plain JSBSim script: set loading/gross-weight-lbs and
  loading/cg-fraction-mac (fraction of the reference chord aft of its leading edge).

  Fuel: the wing tanks are point masses 1 and 2 of c208b.xml (not JSBSim tanks, which
  JSBSim before 1.2.0, FlightGear 2020.3's included, rejects in an aircraft without a
  JSBSim engine). Their contents are the properties propulsion/tank[0]/contents-lbs and
  propulsion/tank[1]/contents-lbs, declared here; the Fuel channel burns the fuel flow from
  them (propulsion/fuel-burn-enabled, 1 by default) and copies them into the point masses'
  weights every frame, as JSBSim's tanks took effect at once. The loading's gross weight
  is the weight at loading: the payload stays what was loaded while the fuel burns
  (propulsion/engine[0]/fuel-used-lbs counts what has been burned).

  Constants (their sources are in c208b.xml's mass_balance and pyicing/paper/derivation.py,
  MassModel): empty weight 4900 lb at x = 186.0 in; tanks at x = 203.8 in; leading
  edge of the reference chord at x = 177.6 in; reference chord 64.28 in (5.3566 ft).

  payload weight  = W - W_empty - W_fuel        (W_fuel as loaded: tanks + fuel used)
  payload station = (W x_cg - W_empty x_empty - W_fuel x_fuel) / payload weight
  x_cg            = 177.6 + cg_fraction * 64.28

  The channel runs at 10 Hz (and at every trim evaluation): a loading changed
  mid-flight takes effect within 0.1 s.

  The default loading is FC1's (Table 2): 7591 lb at 0.291 cbar. Python checks that the
  payload is positive before it writes a loading; a script that asks for less than the
  empty airplane plus fuel gets a payload of 1 lb placed to keep the requested CG as
  nearly as possible (see loading/payload-feasible).
-->
<system name="C208B loading">
  <property value="7591.0">loading/gross-weight-lbs</property>
  <property value="0.291">loading/cg-fraction-mac</property>
  <!-- The wing tanks' contents (lb); 500 each, as c208b.xml's fuel point masses. -->
  <property value="500.0">propulsion/tank[0]/contents-lbs</property>
  <property value="500.0">propulsion/tank[1]/contents-lbs</property>
  <!-- Fuel burn on (1, free flight) or off (0, the weight held: the paper's cases). -->
  <property value="1">propulsion/fuel-burn-enabled</property>
  <!-- Fuel burned since the start (JSBSim's engine name; reset it with the loading). -->
  <property value="0.0">propulsion/engine[0]/fuel-used-lbs</property>

  <channel name="Fuel" execrate="12">
    <!--
      Fuel burn: the powerplant's fuel flow drawn from both tanks in proportion to their
      contents (they empty together), over the channel's time step simulation/channel-dt
      (12 of JSBSim's steps: the channel runs at 10 Hz, as the loading does; the weight
      changes by 0.01 lb a step). That step is 0 while JSBSim or pyicing trims (integration
      suspended), so trims and linearizations do not burn fuel. Off (propulsion/fuel-burn-enabled 0) the weight is held, as in the
      paper's cases, whose scripts switch it off. The engine does not flame out when the
      tanks are empty; propulsion/fuel-exhausted says that they are.
    -->
    <fcs_function name="propulsion/fuel-total-lbs">
      <function>
        <sum>
          <property>propulsion/tank[0]/contents-lbs</property>
          <property>propulsion/tank[1]/contents-lbs</property>
        </sum>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/fuel-burn-step-lbs">
      <function>
        <min>
          <property>propulsion/fuel-total-lbs</property>
          <product>
            <property>propulsion/fuel-burn-enabled</property>
            <property>powerplant/fuel-flow-pps</property>
            <property>simulation/channel-dt</property>
          </product>
        </min>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/tank[0]/burned-contents-lbs">
      <function>
        <ifthen>
          <gt>
            <property>propulsion/fuel-burn-step-lbs</property>
            <value> 0.0 </value>
          </gt>
          <product>
            <property>propulsion/tank[0]/contents-lbs</property>
            <difference>
              <value> 1.0 </value>
              <quotient>
                <property>propulsion/fuel-burn-step-lbs</property>
                <property>propulsion/fuel-total-lbs</property>
              </quotient>
            </difference>
          </product>
          <property>propulsion/tank[0]/contents-lbs</property>
        </ifthen>
      </function>
      <output>propulsion/tank[0]/contents-lbs</output>
    </fcs_function>
    <fcs_function name="propulsion/tank[1]/burned-contents-lbs">
      <function>
        <ifthen>
          <gt>
            <property>propulsion/fuel-burn-step-lbs</property>
            <value> 0.0 </value>
          </gt>
          <product>
            <property>propulsion/tank[1]/contents-lbs</property>
            <difference>
              <value> 1.0 </value>
              <quotient>
                <property>propulsion/fuel-burn-step-lbs</property>
                <property>propulsion/fuel-total-lbs</property>
              </quotient>
            </difference>
          </product>
          <property>propulsion/tank[1]/contents-lbs</property>
        </ifthen>
      </function>
      <output>propulsion/tank[1]/contents-lbs</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel-used-sum-lbs">
      <function>
        <sum>
          <property>propulsion/engine[0]/fuel-used-lbs</property>
          <property>propulsion/fuel-burn-step-lbs</property>
        </sum>
      </function>
      <output>propulsion/engine[0]/fuel-used-lbs</output>
    </fcs_function>
    <fcs_function name="propulsion/fuel-exhausted">
      <function>
        <le>
          <property>propulsion/fuel-total-lbs</property>
          <value> 0.0 </value>
        </le>
      </function>
    </fcs_function>
    <fcs_function name="loading/left-wing-fuel-lbs">
      <function>
        <property>propulsion/tank[0]/contents-lbs</property>
      </function>
      <output>inertia/pointmass-weight-lbs[1]</output>
    </fcs_function>
    <fcs_function name="loading/right-wing-fuel-lbs">
      <function>
        <property>propulsion/tank[1]/contents-lbs</property>
      </function>
      <output>inertia/pointmass-weight-lbs[2]</output>
    </fcs_function>
  </channel>

  <channel name="Loading" execrate="12">
    <!-- The fuel as loaded: both wing tanks and what has been burned since, so that the
         payload stays what the loading put aboard while the fuel burns (the gross weight
         asked is the weight at loading; inertia/weight-lbs falls as the fuel burns). -->
    <fcs_function name="loading/fuel-lbs">
      <function>
        <sum>
          <property>propulsion/tank[0]/contents-lbs</property>
          <property>propulsion/tank[1]/contents-lbs</property>
          <property>propulsion/engine[0]/fuel-used-lbs</property>
        </sum>
      </function>
    </fcs_function>

    <fcs_function name="loading/cg-station-in">
      <function>
        <sum>
          <value> 177.6 </value>
          <product>
            <property>loading/cg-fraction-mac</property>
            <value> 64.28 </value>
          </product>
        </sum>
      </function>
    </fcs_function>

    <fcs_function name="loading/payload-unclipped-lbs">
      <function>
        <difference>
          <property>loading/gross-weight-lbs</property>
          <sum>
            <value> 4900.0 </value>
            <property>loading/fuel-lbs</property>
          </sum>
        </difference>
      </function>
    </fcs_function>

    <fcs_function name="loading/payload-feasible">
      <function>
        <gt>
          <property>loading/payload-unclipped-lbs</property>
          <value> 1.0 </value>
        </gt>
      </function>
    </fcs_function>

    <fcs_function name="loading/payload-weight-lbs">
      <function>
        <max>
          <property>loading/payload-unclipped-lbs</property>
          <value> 1.0 </value>
        </max>
      </function>
      <output>inertia/pointmass-weight-lbs[0]</output>
    </fcs_function>

    <fcs_function name="loading/payload-station-in">
      <function>
        <quotient>
          <difference>
            <product>
              <property>loading/gross-weight-lbs</property>
              <property>loading/cg-station-in</property>
            </product>
            <sum>
              <value> 911400.0 </value> <!-- 4900 lb * 186.0 in -->
              <product>
                <property>loading/fuel-lbs</property>
                <value> 203.8 </value>
              </product>
            </sum>
          </difference>
          <property>loading/payload-weight-lbs</property>
        </quotient>
      </function>
      <output>inertia/pointmass-location-X-inches[0]</output>
    </fcs_function>
  </channel>
</system>
