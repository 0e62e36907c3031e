    <fcs_function name="icing/${surface}/due-now">
      <function>
        <or>
          <nq>
            <property>icing/${surface}/severity-final</property>
            <value> 0.0 </value>
          </nq>
          <not>
            <property>icing/${surface}/clean-done</property>
          </not>
        </or>
      </function>
      <output>icing/${surface}/due</output>
    </fcs_function>
