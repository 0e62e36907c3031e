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
    </fcs_function>${factors}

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
