<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="types3" instantiationToken="{pamsim-test-types3}" description="Every FMI 3.0 value type, arrays and FMU state (pamsim tests)" generationTool="pamsim tests">
  <CoSimulation modelIdentifier="types3" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true"/>
  <TypeDefinitions>
    <EnumerationType name="Mode">
      <Item name="slow" value="1"/>
      <Item name="fast" value="2"/>
    </EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="u" valueReference="2" causality="input" start="1 2 3"><Dimension valueReference="1"/></Float64>
    <Float64 name="gains" valueReference="3" causality="parameter" variability="tunable" start="2 2 2"><Dimension valueReference="1"/></Float64>
    <Float64 name="y" valueReference="4" causality="output" initial="exact" start="0 0 0"><Dimension valueReference="1"/></Float64>
    <Float32 name="f32_in" valueReference="5" causality="input" start="0.5"/>
    <Float32 name="f32_out" valueReference="6" causality="output" initial="exact" start="0"/>
    <Int8 name="i8_in" valueReference="7" causality="input" start="0"/>
    <Int8 name="i8_out" valueReference="8" causality="output" variability="discrete" initial="exact" start="0"/>
    <UInt8 name="u8_in" valueReference="9" causality="input" start="0"/>
    <UInt8 name="u8_out" valueReference="10" causality="output" variability="discrete" initial="exact" start="0"/>
    <Int16 name="i16_in" valueReference="11" causality="input" start="0"/>
    <Int16 name="i16_out" valueReference="12" causality="output" variability="discrete" initial="exact" start="0"/>
    <UInt16 name="u16_in" valueReference="13" causality="input" start="0"/>
    <UInt16 name="u16_out" valueReference="14" causality="output" variability="discrete" initial="exact" start="0"/>
    <Int32 name="i32_in" valueReference="15" causality="input" start="0"/>
    <Int32 name="i32_out" valueReference="16" causality="output" variability="discrete" initial="exact" start="0"/>
    <UInt32 name="u32_in" valueReference="17" causality="input" start="0"/>
    <UInt32 name="u32_out" valueReference="18" causality="output" variability="discrete" initial="exact" start="0"/>
    <Int64 name="i64_in" valueReference="19" causality="input" start="0"/>
    <Int64 name="i64_out" valueReference="20" causality="output" variability="discrete" initial="exact" start="0"/>
    <UInt64 name="u64_in" valueReference="21" causality="input" start="0"/>
    <UInt64 name="u64_out" valueReference="22" causality="output" variability="discrete" initial="exact" start="0"/>
    <Boolean name="bool_in" valueReference="23" causality="input" start="false"/>
    <Boolean name="bool_out" valueReference="24" causality="output" variability="discrete" initial="exact" start="false"/>
    <String name="label" valueReference="25" causality="parameter" variability="tunable"><Start value="abc"/></String>
    <String name="echo" valueReference="26" causality="output" variability="discrete" initial="exact"><Start value="abc:0"/></String>
    <Binary name="blob" valueReference="27" causality="parameter" variability="tunable"><Start value="010203"/></Binary>
    <Binary name="blob_out" valueReference="28" causality="output" variability="discrete" initial="exact"><Start value="030201"/></Binary>
    <Enumeration name="mode" valueReference="29" declaredType="Mode" causality="input" start="1"/>
    <Enumeration name="mode_out" valueReference="30" declaredType="Mode" causality="output" variability="discrete" initial="exact" start="1"/>
    <Int32 name="steps" valueReference="31" causality="output" variability="discrete" initial="exact" start="0"/>
    <Float64 name="m" valueReference="32" causality="output" variability="discrete" initial="exact" start="0 0 0 0"><Dimension start="2"/><Dimension start="2"/></Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
