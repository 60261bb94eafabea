<Scenario name="typo" seeds="3">
  <Arena width="5" hieght="5"/>
  <Robot count="16"/>
  <Load porters="2" x="0" y="0"/>
</Scenario>
