<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU for pamsim (tests/c/me_fmu.c, -DMODEL_VANDERPOL): a double of the Reference FMU
     VanDerPol, Model Exchange only; stiff for mu large. -->
<fmiModelDescription fmiVersion="2.0" modelName="vanderpol" guid="{pamsim-test-vanderpol}" description="Van der Pol oscillator" generationTool="pamsim tests" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="vanderpol" canNotUseMemoryManagementFunctions="true"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="x0" valueReference="1" causality="output" variability="continuous" initial="exact">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(x0)" valueReference="2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="x1" valueReference="3" causality="output" variability="continuous" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="der(x1)" valueReference="4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="5" causality="parameter" variability="fixed" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="2" dependencies="3"/>
      <Unknown index="4" dependencies="1 3 5"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="4" dependencies="5"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
