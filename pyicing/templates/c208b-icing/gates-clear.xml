  <!-- ==================== Gates, dropped ==================== -->
  <!-- After every gated channel: the flags are down again until the next 10 Hz frame. -->
  <channel name="Icing gates dropped" execrate="12">
    <fcs_function name="icing/gates-dropped">
      <function>
        <value> 0.0 </value>
      </function>
${outputs}
    </fcs_function>
  </channel>
