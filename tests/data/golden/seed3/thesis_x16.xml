<?xml version="1.0" encoding="UTF-8"?>
<Scenario name="thesis x16" seed="1">
  <Arena width="20" height="20"/>
  <Nest radius="1">
    <Marker x="10" y="-9.5"/>
    <Marker x="10" y="-8.5"/>
    <Marker x="10" y="-7.5"/>
    <Marker x="10" y="-6.5"/>
    <Marker x="10" y="-5.5"/>
    <Marker x="10" y="-4.5"/>
    <Marker x="10" y="-3.5"/>
    <Marker x="10" y="-2.5"/>
    <Marker x="10" y="-1.5"/>
    <Marker x="10" y="-0.5"/>
    <Marker x="10" y="0.5"/>
    <Marker x="10" y="1.5"/>
    <Marker x="10" y="2.5"/>
    <Marker x="10" y="3.5"/>
    <Marker x="10" y="4.5"/>
    <Marker x="10" y="5.5"/>
    <Marker x="10" y="6.5"/>
    <Marker x="10" y="7.5"/>
    <Marker x="10" y="8.5"/>
    <Marker x="10" y="9.5"/>
  </Nest>
  <Robots count="256" xmin="2" xmax="8.8" ymin="-8.8" ymax="8.8"/>
  <Times explore="10" control="120"/>
  <Load porters="2" x="-9" y="-8.25" angle="0"/>
  <Load porters="2" x="-7" y="-8.25" angle="0"/>
  <Load porters="2" x="-5" y="-8.25" angle="0"/>
  <Load porters="2" x="-3" y="-8.25" angle="0"/>
  <Load porters="2" x="-9" y="-6.75" angle="0"/>
  <Load porters="2" x="-7" y="-6.75" angle="0"/>
  <Load porters="2" x="-5" y="-6.75" angle="0"/>
  <Load porters="2" x="-3" y="-6.75" angle="0"/>
  <Load porters="2" x="-9" y="-5.25" angle="0"/>
  <Load porters="2" x="-7" y="-5.25" angle="0"/>
  <Load porters="2" x="-5" y="-5.25" angle="0"/>
  <Load porters="2" x="-3" y="-5.25" angle="0"/>
  <Load porters="2" x="-9" y="-3.75" angle="0"/>
  <Load porters="2" x="-7" y="-3.75" angle="0"/>
  <Load porters="2" x="-5" y="-3.75" angle="0"/>
  <Load porters="2" x="-3" y="-3.75" angle="0"/>
  <Load porters="2" x="-9" y="-2.25" angle="0"/>
  <Load porters="2" x="-7" y="-2.25" angle="0"/>
  <Load porters="2" x="-5" y="-2.25" angle="0"/>
  <Load porters="2" x="-3" y="-2.25" angle="0"/>
  <Load porters="2" x="-9" y="-0.75" angle="0"/>
  <Load porters="2" x="-7" y="-0.75" angle="0"/>
  <Load porters="2" x="-5" y="-0.75" angle="0"/>
  <Load porters="2" x="-3" y="-0.75" angle="0"/>
  <Load porters="2" x="-9" y="0.75" angle="0"/>
  <Load porters="2" x="-7" y="0.75" angle="0"/>
  <Load porters="2" x="-5" y="0.75" angle="0"/>
  <Load porters="2" x="-3" y="0.75" angle="0"/>
  <Load porters="2" x="-9" y="2.25" angle="0"/>
  <Load porters="2" x="-7" y="2.25" angle="0"/>
  <Load porters="2" x="-5" y="2.25" angle="0"/>
  <Load porters="2" x="-3" y="2.25" angle="0"/>
  <Load porters="2" x="-9" y="3.75" angle="0"/>
  <Load porters="2" x="-7" y="3.75" angle="0"/>
  <Load porters="2" x="-5" y="3.75" angle="0"/>
  <Load porters="2" x="-3" y="3.75" angle="0"/>
  <Load porters="2" x="-9" y="5.25" angle="0"/>
  <Load porters="2" x="-7" y="5.25" angle="0"/>
  <Load porters="2" x="-5" y="5.25" angle="0"/>
  <Load porters="2" x="-3" y="5.25" angle="0"/>
  <Load porters="2" x="-9" y="6.75" angle="0"/>
  <Load porters="2" x="-7" y="6.75" angle="0"/>
  <Load porters="2" x="-5" y="6.75" angle="0"/>
  <Load porters="2" x="-3" y="6.75" angle="0"/>
  <Load porters="2" x="-9" y="8.25" angle="0"/>
  <Load porters="2" x="-7" y="8.25" angle="0"/>
  <Load porters="2" x="-5" y="8.25" angle="0"/>
  <Load porters="2" x="-3" y="8.25" angle="0"/>
</Scenario>
