    <fcs_function name="icing/${surface}/k-${derivative}">
      <function>
        <sum>
          <value> 1.0 </value>
          <product>
            <property>icing/${surface}/severity</property>
            <property>icing/f-ice/${derivative}</property>
          </product>
        </sum>
      </function>
    </fcs_function>
