<Scenario name="crowded">
  <Robots count="40" xmin="1" xmax="2" ymin="-1" ymax="1"/>
  <Times explore="-1" control="0"/>
  <Load porters="2" x="-1" y="0"/>
</Scenario>
