
    <!-- 1 when this run had a final severity of 0: its severity is then exactly 0 (0 times
         its ramp, clipped), and the channel need not run again while the final severity
         stays 0 (icing/${surface}/due, the gate channel). -->
    <fcs_function name="icing/${surface}/clean-done">
      <function>
        <eq>
          <property>icing/${surface}/severity-final</property>
          <value> 0.0 </value>
        </eq>
      </function>
    </fcs_function>
