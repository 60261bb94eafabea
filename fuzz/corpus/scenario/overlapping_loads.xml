<Scenario name="overlap">
  <Robots count="4"/>
  <Load porters="2" x="0" y="0"/>
  <Load porters="3" x="0.3" y="0.2"/>
  <Load porters="4" x="2.3" y="0"/>
</Scenario>
