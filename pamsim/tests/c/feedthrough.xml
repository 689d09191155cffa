<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU for pamsim (tests/c/test_fmu.c, -DMODEL_FEEDTHROUGH). inputs copied to outputs -->
<fmiModelDescription fmiVersion="2.0" modelName="feedthrough" guid="{pamsim-test-feedthrough}" description="inputs copied to outputs" generationTool="pamsim tests" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="feedthrough" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <LogCategories>
    <Category name="logStatusWarning"/>
    <Category name="logStatusDiscard"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="real_in" valueReference="1" causality="input" variability="continuous">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="real_out" valueReference="2" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="integer_in" valueReference="3" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="integer_out" valueReference="4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="boolean_in" valueReference="5" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="boolean_out" valueReference="6" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="string_in" valueReference="7" causality="input" variability="discrete">
      <String start="start"/>
    </ScalarVariable>
    <ScalarVariable name="string_out" valueReference="8" causality="output" variability="discrete">
      <String/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies="1"/>
      <Unknown index="4" dependencies="3"/>
      <Unknown index="6" dependencies="5"/>
      <Unknown index="8" dependencies="7"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="4"/>
      <Unknown index="6"/>
      <Unknown index="8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
