<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU for pamsim (tests/c/test_fmu.c, -DMODEL_NOSTATE). cannot save its state -->
<fmiModelDescription fmiVersion="2.0" modelName="nostate" guid="{pamsim-test-nostate}" description="cannot save its state" generationTool="pamsim tests" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="nostate" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="false" canNotUseMemoryManagementFunctions="true"/>
  <LogCategories>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
