<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="stair3" instantiationToken="{fmi-import-test-stair3}" description="FMI 3.0 double of the Reference FMU Stair (fmi-import tests)" generationTool="fmi-import tests">
  <CoSimulation modelIdentifier="stair3" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Int32 name="counter" valueReference="1" causality="output" variability="discrete" initial="exact" start="1"/>
    <Float64 name="gain" valueReference="2" causality="parameter" variability="tunable" start="1"/>
    <Float64 name="scaled" valueReference="3" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="done" valueReference="4" causality="output" variability="discrete" initial="exact" start="false"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <Output valueReference="3" dependencies="2"/>
    <Output valueReference="4"/>
    <InitialUnknown valueReference="3" dependencies="2"/>
  </ModelStructure>
</fmiModelDescription>
