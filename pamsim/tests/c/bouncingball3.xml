<?xml version="1.0" encoding="UTF-8"?>
<!-- Test FMU for pamsim (tests/c/bouncingball3.c): the BouncingBall of me_fmu.c in FMI 3.0,
     Model Exchange only. -->
<fmiModelDescription fmiVersion="3.0" modelName="bouncingball3" instantiationToken="{pamsim-test-bouncingball3}" description="A ball dropped from 1 m, bouncing with restitution e" generationTool="pamsim tests" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="bouncingball3"/>
  <LogCategories>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="h" valueReference="1" causality="output" variability="continuous" initial="exact" start="1" reinit="true"/>
    <Float64 name="der(h)" valueReference="2" causality="local" variability="continuous" initial="calculated" derivative="1"/>
    <Float64 name="v" valueReference="3" causality="output" variability="continuous" initial="exact" start="0" reinit="true"/>
    <Float64 name="der(v)" valueReference="4" causality="local" variability="continuous" initial="calculated" derivative="3"/>
    <Float64 name="g" valueReference="5" causality="parameter" variability="fixed" initial="exact" start="-9.81"/>
    <Float64 name="e" valueReference="6" causality="parameter" variability="tunable" initial="exact" start="0.7" min="0.5" max="1"/>
    <Float64 name="v_min" valueReference="7" causality="local" variability="constant" start="0.1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <ContinuousStateDerivative valueReference="2" dependencies="3"/>
    <ContinuousStateDerivative valueReference="4" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies="3"/>
    <InitialUnknown valueReference="4" dependencies=""/>
    <EventIndicator valueReference="1" dependencies="1"/>
  </ModelStructure>
</fmiModelDescription>
