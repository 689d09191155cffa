<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU for pamsim (tests/c/me_fmu.c, -DMODEL_TIMER): time events every `period`, a state
     reset at each, terminateSimulation after `limit` ticks. Model Exchange only. -->
<fmiModelDescription fmiVersion="2.0" modelName="timer" guid="{pamsim-test-timer}" description="Time events and a state reset" generationTool="pamsim tests" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="timer" canNotUseMemoryManagementFunctions="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="period" valueReference="1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="ticks" valueReference="2" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="3" causality="output" variability="continuous" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="limit" valueReference="5" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1000"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="4" dependencies=""/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
