<Scenario name="bad">
  <Load porters="5" x="0" y="0"/>
  <Load porters="2" x="zero" y="0"/>
</Scenario>
