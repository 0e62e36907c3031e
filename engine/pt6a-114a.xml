<?xml version="1.0"?>
<!--
  PT6A-114A turboprop and McCauley three-blade constant-speed propeller of the
  Cessna 208B, as a purely algebraic JSBSim system (project "pyicing").

  Every quantity is recomputed each frame from the current inputs only: there is
  no lag, filter, integrator, actuator or any other component with memory, so the
  same inputs give bit-identical outputs at dt = 0 (trim, linearization, run_ic)
  and in flight.  The airframe receives powerplant/thrust-lbs as an external force
  along body x at the propeller hub (defined in the aircraft file).

  Model, equations, sources and limits: docs/powerplant.md.
  Every table and derived constant below is computed and printed by
  tools/propeller_tables.py; tests/test_powerplant.py checks that they agree.

  Included from aircraft/c208b/ as <system file="../../engine/pt6a-114a"/>.
-->
<system name="PT6A-114A powerplant">

  <description>PT6A-114A (675 shp flat rated) with a governed 106 in McCauley
    three-blade propeller: table-driven, algebraic thrust model.</description>

  <!-- ==================== Inputs (pilot levers) ==================== -->
  <!-- power lever: 0 = flight idle, 1 = maximum power (clipped below) -->
  <property value="0">fcs/throttle-cmd-norm</property>
  <!-- Added to the power lever by input generators (systems/c208b-pilot.xml); 0 otherwise. -->
  <property value="0">fcs/throttle-offset-norm</property>
  <!-- propeller lever: 0 = 1600 rpm, 1 = 1900 rpm governed maximum (clipped below) -->
  <property value="1">fcs/advance-cmd-norm</property>

  <!-- ==================== Constants ==================== -->
  <!-- TCDS A37CE (208B, PT6A-114A): takeoff and maximum continuous power, shp -->
  <property value="675.0">powerplant/param/shp-flat-rating-hp</property>
  <!-- Estimate: sea-level-static ISA thermodynamic (ITT-limited) power, shp; set by
       tools/propeller_tables.py so that the limit is 560 shp at 15,000 ft ISA, 142 KTAS -->
  <property value="911.4">powerplant/param/thermo-power-ref-hp</property>
  <!-- Estimate: flight-idle power as a fraction of the thermodynamic power
       (50 shp at sea-level-static ISA), = 50 / thermo-power-ref-hp -->
  <property value="0.054861">powerplant/param/idle-power-fraction</property>
  <!-- Propeller lever range: 1600 rpm (lever 0) to 1900 rpm (lever 1, TCDS A37CE maximum) -->
  <property value="1600.0">powerplant/param/prop-rpm-min</property>
  <property value="300.0">powerplant/param/prop-rpm-range</property>
  <!-- McCauley three-blade propeller, 106 in diameter (208B), ft = 106/12 -->
  <property value="8.833333333333">powerplant/param/prop-diameter-ft</property>
  <!-- Estimate: residual jet thrust along the thrust line per shaft hp, lbf/shp
       (54 lbf at 675 shp); see docs/powerplant.md -->
  <property value="0.08">powerplant/param/jet-thrust-lbf-per-hp</property>
  <!-- Estimate: power-specific fuel consumption, lb/(shp h) (PT6A-114A quoted ~0.64) -->
  <property value="0.64">powerplant/param/psfc-lb_hp_hr</property>

  <!-- 10 Hz (execrate 12 at JSBSim's 120 Hz) in flight, and at every trim or
       linearization evaluation (JSBSim runs every channel while trimming): the thrust
       follows airspeed and levers within 0.1 s, faster than the engine itself (a PT6
       spools in seconds) and far faster than the phugoid. -->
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

    <fcs_function name="powerplant/prop-rpm">
      <description>Governed propeller speed, rpm: the governor is assumed to hold
        the lever setting exactly (1600 + 300 x lever)</description>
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

    <fcs_function name="powerplant/prop-rps">
      <description>Propeller speed n, rev/s</description>
      <function>
        <quotient>
          <p>powerplant/prop-rpm</p>
          <v>60</v> <!-- s per min -->
        </quotient>
      </function>
    </fcs_function>

    <!-- ==================== Power available ==================== -->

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
      <description>Torque limit versus propeller speed, ft-lbf (TCDS A37CE)</description>
      <function>
        <table>
          <independentVar lookup="row">powerplant/prop-rpm</independentVar>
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
              <p>powerplant/prop-rpm</p>
            </product>
            <v>5252.113122</v> <!-- 33000/(2 pi): shp = torque[ft-lbf] x rpm / 5252.113 -->
          </quotient>
          <p>powerplant/thermo-power-hp</p>
        </min>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/idle-power-hp">
      <description>Flight-idle shaft power, shp (estimate), never above the available power</description>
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

    <fcs_function name="powerplant/shaft-power-hp">
      <description>Shaft power, shp: linear in the power lever from idle to available</description>
      <function>
        <sum>
          <p>powerplant/idle-power-hp</p>
          <product>
            <p>powerplant/throttle-norm</p>
            <difference>
              <p>powerplant/shaft-power-available-hp</p>
              <p>powerplant/idle-power-hp</p>
            </difference>
          </product>
        </sum>
      </function>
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
    </fcs_function>

    <!-- ==================== Propeller ==================== -->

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
    </fcs_function>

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
        blade profile drag (tools/propeller_tables.py); clamped at the table edges</description>
      <function>
        <table>
          <independentVar lookup="row">powerplant/advance-ratio</independentVar>
          <independentVar lookup="column">powerplant/power-coefficient</independentVar>
          <tableData>
            <!-- columns: Cp = P/(rho n^3 D^5); Cp 0.1 = 738 shp at SL ISA, 1900 rpm -->
                    0.005    0.010    0.020    0.030    0.040    0.060    0.080    0.100    0.120    0.140    0.160    0.180    0.210    0.240
             0.0  0.01516  0.03684  0.06629  0.08947  0.10954  0.14427  0.17452  0.20184  0.22703  0.25057  0.27280  0.29393  0.32393  0.35224  <!-- J=0: static -->
             0.1  0.01046  0.02966  0.05698  0.07889  0.09802  0.13137  0.16057  0.18704  0.21150  0.23440  0.25605  0.27666  0.30593  0.33358  <!--  17 KTAS at 1900 rpm,  14 at 1600 -->
             0.2  0.00691  0.02308  0.04792  0.06842  0.08654  0.11843  0.14656  0.17217  0.19591  0.21819  0.23928  0.25938  0.28798  0.31502  <!--  33 KTAS at 1900 rpm,  28 at 1600 -->
             0.3  0.00478  0.01789  0.03984  0.05868  0.07564  0.10588  0.13283  0.15752  0.18050  0.20213  0.22266  0.24225  0.27018  0.29662  <!--  50 KTAS at 1900 rpm,  42 at 1600 -->
             0.4  0.00349  0.01414  0.03317  0.05018  0.06580  0.09415  0.11977  0.14343  0.16557  0.18650  0.20641  0.22547  0.25269  0.27853  <!--  66 KTAS at 1900 rpm,  56 at 1600 -->
             0.5  0.00263  0.01147  0.02790  0.04308  0.05731  0.08360  0.10773  0.13023  0.15143  0.17157  0.19080  0.20927  0.23573  0.26091  <!--  83 KTAS at 1900 rpm,  70 at 1600 -->
             0.6  0.00201  0.00950  0.02379  0.03731  0.05018  0.07437  0.09691  0.11815  0.13832  0.15758  0.17607  0.19388  0.21949  0.24395  <!--  99 KTAS at 1900 rpm,  84 at 1600 -->
             0.7  0.00152  0.00801  0.02057  0.03263  0.04427  0.06644  0.08738  0.10731  0.12638  0.14471  0.16238  0.17947  0.20415  0.22782  <!-- 116 KTAS at 1900 rpm,  98 at 1600 -->
             0.8  0.00112  0.00684  0.01799  0.02883  0.03937  0.05968  0.07909  0.09772  0.11567  0.13303  0.14984  0.16617  0.18985  0.21266  <!-- 133 KTAS at 1900 rpm, 112 at 1600 -->
             0.9  0.00078  0.00588  0.01589  0.02569  0.03529  0.05393  0.07190  0.08929  0.10615  0.12253  0.13847  0.15402  0.17666  0.19856  <!-- 149 KTAS at 1900 rpm, 126 at 1600 -->
             1.0  0.00048  0.00507  0.01415  0.02307  0.03185  0.04901  0.06568  0.08190  0.09771  0.11315  0.12823  0.14300  0.16458  0.18554  <!-- 166 KTAS at 1900 rpm, 140 at 1600 -->
             1.1  0.00020  0.00438  0.01267  0.02085  0.02893  0.04479  0.06028  0.07543  0.09026  0.10479  0.11905  0.13304  0.15358  0.17360  <!-- 182 KTAS at 1900 rpm, 154 at 1600 -->
             1.2 -0.00006  0.00378  0.01140  0.01895  0.02641  0.04113  0.05556  0.06974  0.08366  0.09735  0.11082  0.12408  0.14359  0.16269  <!-- 199 KTAS at 1900 rpm, 167 at 1600 -->
             1.3 -0.00031  0.00324  0.01029  0.01729  0.02422  0.03793  0.05142  0.06471  0.07781  0.09072  0.10345  0.11601  0.13455  0.15274  <!-- 215 KTAS at 1900 rpm, 181 at 1600 -->
             1.4 -0.00055  0.00275  0.00931  0.01583  0.02230  0.03512  0.04777  0.06026  0.07260  0.08479  0.09683  0.10874  0.12636  0.14369  <!-- 232 KTAS at 1900 rpm, 195 at 1600 -->
             1.5 -0.00079  0.00229  0.00843  0.01453  0.02059  0.03262  0.04451  0.05628  0.06793  0.07946  0.09087  0.10218  0.11893  0.13545  <!-- 249 KTAS at 1900 rpm, 209 at 1600 -->
             1.6 -0.00102  0.00187  0.00763  0.01336  0.01906  0.03038  0.04160  0.05272  0.06374  0.07466  0.08549  0.09623  0.11218  0.12793  <!-- 265 KTAS at 1900 rpm, 223 at 1600 -->
             1.7 -0.00125  0.00147  0.00689  0.01229  0.01767  0.02837  0.03898  0.04951  0.05995  0.07032  0.08062  0.09084  0.10603  0.12106  <!-- 282 KTAS at 1900 rpm, 237 at 1600 -->
             1.8 -0.00148  0.00109  0.00621  0.01132  0.01641  0.02654  0.03660  0.04659  0.05652  0.06638  0.07618  0.08592  0.10041  0.11478  <!-- 298 KTAS at 1900 rpm, 251 at 1600 -->
          </tableData>
        </table>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/prop-efficiency">
      <description>Propeller efficiency eta = CT J / Cp (0 at J = 0)</description>
      <function>
        <quotient>
          <product>
            <p>powerplant/thrust-coefficient</p>
            <p>powerplant/advance-ratio</p>
          </product>
          <p>powerplant/power-coefficient</p>
        </quotient>
      </function>
    </fcs_function>

    <fcs_function name="powerplant/prop-thrust-lbs">
      <description>Propeller thrust, lbf: CT rho n^2 D^4</description>
      <function>
        <product>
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

    <!-- ==================== Exhaust, total thrust, fuel flow ==================== -->

    <fcs_function name="powerplant/jet-thrust-lbs">
      <description>Residual exhaust thrust along the thrust line, lbf (estimate)</description>
      <function>
        <product>
          <p>powerplant/param/jet-thrust-lbf-per-hp</p>
          <p>powerplant/shaft-power-hp</p>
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
    </fcs_function>

    <fcs_function name="powerplant/fuel-flow-pph">
      <description>Fuel flow, lb/h: PSFC x shaft power (published only, no tank drain)</description>
      <function>
        <product>
          <p>powerplant/param/psfc-lb_hp_hr</p>
          <p>powerplant/shaft-power-hp</p>
        </product>
      </function>
    </fcs_function>

  </channel>

</system>
