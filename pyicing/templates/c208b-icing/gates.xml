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
${gate_properties}
  <channel name="Icing gates" execrate="12">
${gate_functions}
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
