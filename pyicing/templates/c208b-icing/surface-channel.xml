  <!-- ==================== ${title} ==================== -->
  <channel name="${title} icing" execrate="${execrate}"${execute}>
    <!-- No-boot accretion A(t): 0 before the onset, then a linear ramp over the transient
         time to the final severity (or a step at the onset when the transient time is 0). -->
    <fcs_function name="icing/${surface}/accretion-fraction">
      <function>
        <ifthen>
          <gt>
            <property>icing/${surface}/transient-time-sec</property>
            <value> 0.0 </value>
          </gt>
          <min>
            <value> 1.0 </value>
            <max>
              <value> 0.0 </value>
              <quotient>
                <difference>
                  <property>simulation/sim-time-sec</property>
                  <property>icing/${surface}/onset-time-sec</property>
                </difference>
                <property>icing/${surface}/transient-time-sec</property>
              </quotient>
            </max>
          </min>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/${surface}/onset-time-sec</property>
          </ge>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="icing/${surface}/severity-no-boots">
      <function>
        <product>
          <property>icing/${surface}/severity-final</property>
          <property>icing/${surface}/accretion-fraction</property>
        </product>
      </function>
    </fcs_function>

    <!-- Boots: active once sim time passes the first cycle (boot-time-sec >= 0). -->
    <fcs_function name="icing/${surface}/boots-active">
      <function>
        <and>
          <ge>
            <property>icing/${surface}/boot-time-sec</property>
            <value> 0.0 </value>
          </ge>
          <ge>
            <property>simulation/sim-time-sec</property>
            <property>icing/${surface}/boot-time-sec</property>
          </ge>
        </and>
      </function>
    </fcs_function>
    <!-- Time since the last cycle: one cycle (period 0) or one every period. -->
    <fcs_function name="icing/${surface}/time-since-boot-sec">
      <function>
        <ifthen>
          <gt>
            <property>icing/${surface}/boot-period-sec</property>
            <value> 0.0 </value>
          </gt>
          <mod>
            <max>
              <value> 0.0 </value>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/${surface}/boot-time-sec</property>
              </difference>
            </max>
            <property>icing/${surface}/boot-period-sec</property>
          </mod>
          <max>
            <value> 0.0 </value>
            <difference>
              <property>simulation/sim-time-sec</property>
              <property>icing/${surface}/boot-time-sec</property>
            </difference>
          </max>
        </ifthen>
      </function>
    </fcs_function>
    <!-- No-boot severity at the last cycle, A(t - tau). -->
    <fcs_function name="icing/${surface}/severity-at-boot">
      <function>
        <product>
          <property>icing/${surface}/severity-final</property>
          <ifthen>
            <gt>
              <property>icing/${surface}/transient-time-sec</property>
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
                      <property>icing/${surface}/time-since-boot-sec</property>
                    </difference>
                    <property>icing/${surface}/onset-time-sec</property>
                  </difference>
                  <property>icing/${surface}/transient-time-sec</property>
                </quotient>
              </max>
            </min>
            <ge>
              <difference>
                <property>simulation/sim-time-sec</property>
                <property>icing/${surface}/time-since-boot-sec</property>
              </difference>
              <property>icing/${surface}/onset-time-sec</property>
            </ge>
          </ifthen>
        </product>
      </function>
    </fcs_function>
    <!-- After a cycle: the residual fraction stays, then ice re-accretes at
         severity-final / reaccretion-time, never above the no-boot severity. -->
    <fcs_function name="icing/${surface}/severity-with-boots">
      <function>
        <min>
          <property>icing/${surface}/severity-no-boots</property>
          <sum>
            <product>
              <property>icing/${surface}/boot-residual</property>
              <property>icing/${surface}/severity-at-boot</property>
            </product>
            <product>
              <quotient>
                <property>icing/${surface}/severity-final</property>
                <max>
                  <property>icing/${surface}/reaccretion-time-sec</property>
                  <value> 1e-6 </value>
                </max>
              </quotient>
              <property>icing/${surface}/time-since-boot-sec</property>
            </product>
          </sum>
        </min>
      </function>
    </fcs_function>
    <!-- The severity its ramp and boots give, clipped to [0, 1]. -->
    <fcs_function name="icing/${surface}/${severity_output}">
      <function>
        <min>
          <value> 1.0 </value>
          <max>
            <value> 0.0 </value>
            <ifthen>
              <property>icing/${surface}/boots-active</property>
              <property>icing/${surface}/severity-with-boots</property>
              <property>icing/${surface}/severity-no-boots</property>
            </ifthen>
          </max>
        </min>
      </function>
    </fcs_function>${factors}${clean_done}
  </channel>
