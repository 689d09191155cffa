<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU for pamsim (tests/c/ring3.c, -DMODEL_INTEGRATOR3): test_fmu.c's integrator in FMI 3.0. -->
<fmiModelDescription fmiVersion="3.0" modelName="integrator3" instantiationToken="{pamsim-test-integrator3}" generationTool="pamsim tests">
  <CoSimulation modelIdentifier="integrator3" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="x0" valueReference="1" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="u" valueReference="2" causality="input" start="0"/>
    <Float64 name="y" valueReference="3" causality="output" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <InitialUnknown valueReference="3" dependencies="1"/>
  </ModelStructure>
</fmiModelDescription>
