<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PAM rehabilitation arm (Chu, Lin &amp; Chen 2022): 4 joints, 7 Festo PAMs, MPYE valves" guid="{4390243d-b1ef-df43-ebd8-786ee090a97b}" description="The 4-DOF wearable rehabilitation arm driven by pneumatic artificial muscles: Tondu-Lopez muscle force, polytropic chamber pressures, ISO 6358 valve flow, coupled rigid-body dynamics with gravity, loads, friction and joint limits, sensors and forward kinematics." author="PAM arm toolkit" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="20">
  <ModelExchange modelIdentifier="pam_arm_plant" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="pam_arm_plant" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="0.00001"/>
      <DisplayUnit name="kPa" factor="0.001"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Pa.s/kg">
      <BaseUnit m="-1" s="-1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
      <DisplayUnit name="bar/s" factor="0.00001"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps and other events of the instance"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="valve[1].u" valueReference="0" description="command of the MPYE proportional valve of axis 1: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a" causality="input" variability="continuous">
      <Real unit="V" min="0" max="10" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="valve[2].u" valueReference="1" description="command of the MPYE proportional valve of axis 2: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a" causality="input" variability="continuous">
      <Real unit="V" min="0" max="10" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="valve[3].u" valueReference="2" description="command of the MPYE proportional valve of axis 3: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a" causality="input" variability="continuous">
      <Real unit="V" min="0" max="10" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="valve[4].u" valueReference="3" description="command of the MPYE proportional valve of axis 4: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a" causality="input" variability="continuous">
      <Real unit="V" min="0" max="10" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].angle" valueReference="4" description="angle of joint 1 (paper's axis numbering)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].angle" valueReference="5" description="angle of joint 2 (paper's axis numbering)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].angle" valueReference="6" description="angle of joint 3 (paper's axis numbering)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].angle" valueReference="7" description="angle of joint 4 (paper's axis numbering)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="joint[1].velocity" valueReference="8" description="angular velocity of joint 1" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="joint[2].velocity" valueReference="9" description="angular velocity of joint 2" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="joint[3].velocity" valueReference="10" description="angular velocity of joint 3" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="7"/>
    </ScalarVariable>
    <ScalarVariable name="joint[4].velocity" valueReference="11" description="angular velocity of joint 4" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" derivative="8"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[1].a.pressure" valueReference="12" description="absolute pressure in muscle a of axis 1 (pulls toward +angle)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[2].a.pressure" valueReference="13" description="absolute pressure in muscle a of axis 2 (pulls toward +angle)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[3].a.pressure" valueReference="14" description="absolute pressure in muscle a of axis 3 (pulls toward +angle)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[4].a.pressure" valueReference="15" description="absolute pressure in muscle a of axis 4 (pulls toward +angle)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[2].b.pressure" valueReference="16" description="absolute pressure in muscle b of axis 2 (pulls toward -angle)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[3].b.pressure" valueReference="17" description="absolute pressure in muscle b of axis 3 (pulls toward -angle)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[4].b.pressure" valueReference="18" description="absolute pressure in muscle b of axis 4 (pulls toward -angle)" causality="output" variability="continuous">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[1].a.force" valueReference="19" description="tension of muscle a of axis 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[2].a.force" valueReference="20" description="tension of muscle a of axis 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[3].a.force" valueReference="21" description="tension of muscle a of axis 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[4].a.force" valueReference="22" description="tension of muscle a of axis 4" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[2].b.force" valueReference="23" description="tension of muscle b of axis 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[3].b.force" valueReference="24" description="tension of muscle b of axis 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[4].b.force" valueReference="25" description="tension of muscle b of axis 4" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[1].angle" valueReference="26" description="encoder reading of joint 1 (quantized, 10000 counts/rev)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[2].angle" valueReference="27" description="encoder reading of joint 2 (quantized, 10000 counts/rev)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[3].angle" valueReference="28" description="encoder reading of joint 3 (quantized, 10000 counts/rev)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[4].angle" valueReference="29" description="encoder reading of joint 4 (quantized, 10000 counts/rev)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tip.x" valueReference="30" description="x of the forearm tip, world frame (y forward, z up, origin at the shoulder; forward kinematics of Table 2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.y" valueReference="31" description="y of the forearm tip, world frame (y forward, z up, origin at the shoulder; forward kinematics of Table 2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tip.z" valueReference="32" description="z of the forearm tip, world frame (y forward, z up, origin at the shoulder; forward kinematics of Table 2)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="supply_pressure" valueReference="33" description="[E; fittable] supply pressure, gauge (above atmosphere)" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="0" max="600000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="atmospheric_pressure" valueReference="34" description="[E] atmospheric pressure, absolute" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" min="50000" max="120000" start="101325"/>
    </ScalarVariable>
    <ScalarVariable name="gas.gas_constant" valueReference="35" description="[F] specific gas constant of air" causality="parameter" variability="fixed">
      <Real unit="J/(kg.K)" min="200" max="400" start="287"/>
    </ScalarVariable>
    <ScalarVariable name="gas.temperature" valueReference="36" description="[E] gas temperature" causality="parameter" variability="fixed">
      <Real unit="K" min="250" max="350" start="293"/>
    </ScalarVariable>
    <ScalarVariable name="gas.polytropic_in" valueReference="37" description="[F] polytropic exponent of inflow (Richer-Hurmuzlu)" causality="parameter" variability="fixed">
      <Real unit="1" min="1" max="1.4" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="gas.polytropic_out" valueReference="38" description="[F] polytropic exponent of outflow (Richer-Hurmuzlu)" causality="parameter" variability="fixed">
      <Real unit="1" min="1" max="1.4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="gas.polytropic_volume" valueReference="39" description="[F] polytropic exponent of the volume-change term" causality="parameter" variability="fixed">
      <Real unit="1" min="1" max="1.4" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="gas.reference_density" valueReference="40" description="[F] ISO 6358 reference density" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="1" max="1.4" start="1.185"/>
    </ScalarVariable>
    <ScalarVariable name="gas.reference_temperature" valueReference="41" description="[F] ISO 6358 reference temperature" causality="parameter" variability="fixed">
      <Real unit="K" min="250" max="350" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="load.upper_arm" valueReference="42" description="[P] load on the upper arm (point mass at mid upper arm)" causality="parameter" variability="tunable">
      <Real unit="kg" min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="load.forearm" valueReference="43" description="[P] load on the forearm (point mass at mid forearm)" causality="parameter" variability="tunable">
      <Real unit="kg" min="0" max="5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="muscle.inner_radius" valueReference="44" description="[P] inner radius r0 of the muscles" causality="parameter" variability="fixed">
      <Real unit="m" min="0.004" max="0.03" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="muscle.braid_angle" valueReference="45" description="[C; fittable] rest braid angle alpha0 (Tondu-Lopez fit)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="0.2" max="0.9" start="0.4413937678293659"/>
    </ScalarVariable>
    <ScalarVariable name="muscle.correction_k" valueReference="46" description="[C; fittable] Tondu-Lopez correction factor k" causality="parameter" variability="fixed">
      <Real unit="1" min="1" max="2" start="1.446"/>
    </ScalarVariable>
    <ScalarVariable name="muscle.dead_volume" valueReference="47" description="[E; fittable] dead volume of each muscle chamber (tubing, fittings)" causality="parameter" variability="fixed">
      <Real unit="m3" min="0.0000001" max="0.001" start="0.00002"/>
    </ScalarVariable>
    <ScalarVariable name="muscle.passive_stiffness" valueReference="48" description="[E; fittable] passive stiffness when stretched, per unit strain" causality="parameter" variability="fixed">
      <Real unit="N" min="0" max="1000000" start="200000"/>
    </ScalarVariable>
    <ScalarVariable name="muscle.hysteresis_half_width" valueReference="49" description="[E; fittable] hysteresis loop half-width, fraction of the static force" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.3" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="muscle.hysteresis_breakaway" valueReference="50" description="[E; fittable] hysteresis break-away displacement, fraction of the muscle length" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0001" max="0.05" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="friction.smoothing_velocity" valueReference="51" description="[E; fittable] velocity scale of the tanh-smoothed Coulomb friction" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.001" max="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="end_stop.stiffness" valueReference="52" description="[E] end-stop stiffness" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="100" max="100000" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="end_stop.damping" valueReference="53" description="[E] end-stop damping" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="valve.sonic_conductance" valueReference="54" description="[C; fittable] sonic conductance of a fully open valve path" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" min="0.00000000001" max="0.0000001" start="0.0000000033"/>
    </ScalarVariable>
    <ScalarVariable name="valve.leakage_conductance" valueReference="55" description="[F; fittable] leakage conductance of every valve path" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" min="0" max="0.00000001" start="0.0000000001"/>
    </ScalarVariable>
    <ScalarVariable name="valve.critical_ratio" valueReference="56" description="[P] ISO 6358 critical pressure ratio b_cr" causality="parameter" variability="fixed">
      <Real unit="1" min="0.1" max="0.6" start="0.528"/>
    </ScalarVariable>
    <ScalarVariable name="valve.laminar_ratio" valueReference="57" description="[F] start of the laminar flow branch b_lam" causality="parameter" variability="fixed">
      <Real unit="1" min="0.9" max="0.9999" start="0.999"/>
    </ScalarVariable>
    <ScalarVariable name="valve.time_constant" valueReference="58" description="[E; fittable] spool time constant" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0001" max="0.05" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="valve.centre_voltage" valueReference="59" description="[P; fittable] valve centre (closed) voltage u_w" causality="parameter" variability="fixed">
      <Real unit="V" min="4" max="6" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="spring.stiffness" valueReference="60" description="[E; fittable] axis-1 return-spring rate per unit cable travel" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="100000" start="1500"/>
    </ScalarVariable>
    <ScalarVariable name="spring.preload" valueReference="61" description="[E; fittable] axis-1 return-spring preload at the lower joint limit" causality="parameter" variability="fixed">
      <Real unit="N" min="0" max="2000" start="75"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.encoder_counts" valueReference="62" description="[E] encoder counts per revolution" causality="parameter" variability="fixed">
      <Real unit="1" min="100" max="10000000" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.pressure_noise_std" valueReference="63" description="[E] standard deviation of the pressure-sensor noise" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="0" max="100000" start="3000"/>
    </ScalarVariable>
    <ScalarVariable name="sensor.angle_noise_std" valueReference="64" description="[E] standard deviation of the noise on the angle the encoder sees (coupling jitter), before quantization" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0" max="0.01" start="0.00034906585039886593"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_substep" valueReference="65" description="[E] substep of the reference fixed-step RK4 integrator (also bounded by its stability limit); the default adaptive integrator chooses its own steps" causality="parameter" variability="fixed">
      <Real unit="s" min="0.000001" max="0.002" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].initial_angle" valueReference="66" description="[P] initial joint angle, axis 1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.19198621771937624"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].initial_angle" valueReference="67" description="[P] initial joint angle, axis 2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.5759586531581288"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].initial_angle" valueReference="68" description="[P] initial joint angle, axis 3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.30543261909900765"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].initial_angle" valueReference="69" description="[P] initial joint angle, axis 4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.3788101090755203"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].pulley_radius" valueReference="70" description="[P] pulley radius, axis 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.005" max="0.2" start="0.062"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].pulley_radius" valueReference="71" description="[P] pulley radius, axis 2" causality="parameter" variability="fixed">
      <Real unit="m" min="0.005" max="0.2" start="0.042"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].pulley_radius" valueReference="72" description="[P] pulley radius, axis 3" causality="parameter" variability="fixed">
      <Real unit="m" min="0.005" max="0.2" start="0.056"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].pulley_radius" valueReference="73" description="[P] pulley radius, axis 4" causality="parameter" variability="fixed">
      <Real unit="m" min="0.005" max="0.2" start="0.034"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].muscle_length" valueReference="74" description="[P] nominal muscle length, axis 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].muscle_length" valueReference="75" description="[P] nominal muscle length, axis 2" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].muscle_length" valueReference="76" description="[P] nominal muscle length, axis 3" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="3" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].muscle_length" valueReference="77" description="[P] nominal muscle length, axis 4" causality="parameter" variability="fixed">
      <Real unit="m" min="0.05" max="3" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].mid_range_contraction" valueReference="78" description="[C; fittable] muscle contraction at the mid-range angle (pretension), axis 1" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.25" start="0.04705"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].mid_range_contraction" valueReference="79" description="[C; fittable] muscle contraction at the mid-range angle (pretension), axis 2" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.25" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].mid_range_contraction" valueReference="80" description="[C; fittable] muscle contraction at the mid-range angle (pretension), axis 3" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.25" start="0.069"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].mid_range_contraction" valueReference="81" description="[C; fittable] muscle contraction at the mid-range angle (pretension), axis 4" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.25" start="0.079"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].link_mass" valueReference="82" description="[P] link mass, axis 1" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="20" start="1.16"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].link_mass" valueReference="83" description="[P] link mass, axis 2" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="20" start="0.293"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].link_mass" valueReference="84" description="[P] link mass, axis 3" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="20" start="0.905"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].link_mass" valueReference="85" description="[P] link mass, axis 4" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="20" start="1.33"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].rotor_inertia" valueReference="86" description="[E; fittable] inertia about the joint axis not carried by the links, axis 1" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0001" max="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].rotor_inertia" valueReference="87" description="[E; fittable] inertia about the joint axis not carried by the links, axis 2" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0001" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].rotor_inertia" valueReference="88" description="[E; fittable] inertia about the joint axis not carried by the links, axis 3" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0001" max="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].rotor_inertia" valueReference="89" description="[E; fittable] inertia about the joint axis not carried by the links, axis 4" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0001" max="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].viscous_friction" valueReference="90" description="[E; fittable] viscous joint friction, axis 1" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].viscous_friction" valueReference="91" description="[E; fittable] viscous joint friction, axis 2" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].viscous_friction" valueReference="92" description="[E; fittable] viscous joint friction, axis 3" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].viscous_friction" valueReference="93" description="[E; fittable] viscous joint friction, axis 4" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0" max="10" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].coulomb_friction" valueReference="94" description="[E; fittable] Coulomb joint friction (tanh-smoothed), axis 1" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].coulomb_friction" valueReference="95" description="[E; fittable] Coulomb joint friction (tanh-smoothed), axis 2" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].coulomb_friction" valueReference="96" description="[E; fittable] Coulomb joint friction (tanh-smoothed), axis 3" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].coulomb_friction" valueReference="97" description="[E; fittable] Coulomb joint friction (tanh-smoothed), axis 4" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].angle_min" valueReference="98" description="[P] lower joint limit (end stop), axis 1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.08726646259971647"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].angle_min" valueReference="99" description="[P] lower joint limit (end stop), axis 2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].angle_min" valueReference="100" description="[P] lower joint limit (end stop), axis 3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].angle_min" valueReference="101" description="[P] lower joint limit (end stop), axis 4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].angle_max" valueReference="102" description="[P] upper joint limit (end stop), axis 1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.7853981633974483"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].angle_max" valueReference="103" description="[P] upper joint limit (end stop), axis 2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.7453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].angle_max" valueReference="104" description="[P] upper joint limit (end stop), axis 3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].angle_max" valueReference="105" description="[P] upper joint limit (end stop), axis 4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.7453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="hysteresis" valueReference="0" description="[S] switch of the Bouc-Wen muscle hysteresis model" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_noise" valueReference="1" description="[S] switch of the sensor noise (pressure sensors, encoder coupling jitter)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="0" description="[S] seed of the sensor-noise generator" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1592598562"/>
    </ScalarVariable>
    <ScalarVariable name="valve.dead_band" valueReference="106" description="[E; fittable] half-width of the valve spool's dead band around the centre voltage: no spool motion while the command is closer than this to it" causality="parameter" variability="tunable">
      <Real unit="V" min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="valve.hysteresis" valueReference="107" description="[E; fittable] width of the valve's hysteresis (play) loop on the command" causality="parameter" variability="tunable">
      <Real unit="V" min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="supply.ripple_amplitude" valueReference="108" description="[E; fittable] amplitude of the supply-pressure ripple (seeded phase)" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="bar" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="supply.ripple_frequency" valueReference="109" description="[E] frequency of the supply-pressure ripple" causality="parameter" variability="tunable">
      <Real unit="Hz" min="0.01" max="1000" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="supply.droop_resistance" valueReference="110" description="[E; fittable] supply droop per unit supply mass flow (line resistance), from the previous step's flow" causality="parameter" variability="tunable">
      <Real unit="Pa.s/kg" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drift.temperature_std" valueReference="111" description="[E; fittable] stationary standard deviation of the slow drift of the gas temperature (warm-up between trials)" causality="parameter" variability="tunable">
      <Real unit="K" min="0" max="20" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drift.contraction_std" valueReference="112" description="[E; fittable] stationary standard deviation of the slow drift (creep) of each axis's rest contraction" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="0.01" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drift.time_constant" valueReference="113" description="[E] correlation time of the muscle drifts (Ornstein-Uhlenbeck)" causality="parameter" variability="tunable">
      <Real unit="s" min="1" max="100000" start="300"/>
    </ScalarVariable>
    <ScalarVariable name="wearer.torque_std" valueReference="114" description="[E; fittable] stationary standard deviation of the wearer's random interaction torque on each joint" causality="parameter" variability="tunable">
      <Real unit="N.m" min="0" max="20" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wearer.bandwidth" valueReference="115" description="[E; fittable] bandwidth of the wearer's interaction torque (first-order filtered noise)" causality="parameter" variability="tunable">
      <Real unit="Hz" min="0.01" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="reset.angle_error_std" valueReference="116" description="[E; fittable] standard deviation of the start-of-trial error of the initial angles (drawn at instantiate/reset)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="0" max="0.05" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance.seed" valueReference="1" description="[S] seed of the disturbance generators (independent of noise_seed)" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="2022"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].valve_flow_scale" valueReference="117" description="[E; fittable] flow scale of axis 1's valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].valve_flow_scale" valueReference="118" description="[E; fittable] flow scale of axis 2's valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].valve_flow_scale" valueReference="119" description="[E; fittable] flow scale of axis 3's valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].valve_flow_scale" valueReference="120" description="[E; fittable] flow scale of axis 4's valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance" causality="parameter" variability="fixed">
      <Real unit="1" min="0.01" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].wearer_torque_scale" valueReference="121" description="[E; fittable] scale of the wearer's interaction torque on joint 1: its standard deviation is this times wearer.torque_std" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].wearer_torque_scale" valueReference="122" description="[E; fittable] scale of the wearer's interaction torque on joint 2: its standard deviation is this times wearer.torque_std" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].wearer_torque_scale" valueReference="123" description="[E; fittable] scale of the wearer's interaction torque on joint 3: its standard deviation is this times wearer.torque_std" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].wearer_torque_scale" valueReference="124" description="[E; fittable] scale of the wearer's interaction torque on joint 4: its standard deviation is this times wearer.torque_std" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[1].valve_dead_band_scale" valueReference="125" description="[E; fittable] scale of axis 1's valve dead band: its half-width is this times valve.dead_band" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[2].valve_dead_band_scale" valueReference="126" description="[E; fittable] scale of axis 2's valve dead band: its half-width is this times valve.dead_band" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[3].valve_dead_band_scale" valueReference="127" description="[E; fittable] scale of axis 3's valve dead band: its half-width is this times valve.dead_band" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="axis[4].valve_dead_band_scale" valueReference="128" description="[E; fittable] scale of axis 4's valve dead band: its half-width is this times valve.dead_band" causality="parameter" variability="tunable">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="valve[1].spool" valueReference="129" description="spool position of valve 1 (-1..1; +1 fills muscle a): first-order lag of the command" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="valve[2].spool" valueReference="130" description="spool position of valve 2 (-1..1; +1 fills muscle a): first-order lag of the command" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="valve[3].spool" valueReference="131" description="spool position of valve 3 (-1..1; +1 fills muscle a): first-order lag of the command" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="valve[4].spool" valueReference="132" description="spool position of valve 4 (-1..1; +1 fills muscle a): first-order lag of the command" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[1].a.hysteresis" valueReference="133" description="Bouc-Wen state of muscle a of axis 1 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[2].a.hysteresis" valueReference="134" description="Bouc-Wen state of muscle a of axis 2 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[3].a.hysteresis" valueReference="135" description="Bouc-Wen state of muscle a of axis 3 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[4].a.hysteresis" valueReference="136" description="Bouc-Wen state of muscle a of axis 4 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[2].b.hysteresis" valueReference="137" description="Bouc-Wen state of muscle b of axis 2 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[3].b.hysteresis" valueReference="138" description="Bouc-Wen state of muscle b of axis 3 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="muscle[4].b.hysteresis" valueReference="139" description="Bouc-Wen state of muscle b of axis 4 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(joint[1].velocity)" valueReference="140" description="time derivative of joint[1].velocity" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="9"/>
    </ScalarVariable>
    <ScalarVariable name="der(joint[2].velocity)" valueReference="141" description="time derivative of joint[2].velocity" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(joint[3].velocity)" valueReference="142" description="time derivative of joint[3].velocity" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(joint[4].velocity)" valueReference="143" description="time derivative of joint[4].velocity" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="12"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[1].a.pressure)" valueReference="144" description="time derivative of muscle[1].a.pressure" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="13"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[2].a.pressure)" valueReference="145" description="time derivative of muscle[2].a.pressure" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="14"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[3].a.pressure)" valueReference="146" description="time derivative of muscle[3].a.pressure" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="15"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[4].a.pressure)" valueReference="147" description="time derivative of muscle[4].a.pressure" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="16"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[2].b.pressure)" valueReference="148" description="time derivative of muscle[2].b.pressure" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[3].b.pressure)" valueReference="149" description="time derivative of muscle[3].b.pressure" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[4].b.pressure)" valueReference="150" description="time derivative of muscle[4].b.pressure" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(valve[1].spool)" valueReference="151" description="time derivative of valve[1].spool" causality="local" variability="continuous">
      <Real unit="1/s" derivative="134"/>
    </ScalarVariable>
    <ScalarVariable name="der(valve[2].spool)" valueReference="152" description="time derivative of valve[2].spool" causality="local" variability="continuous">
      <Real unit="1/s" derivative="135"/>
    </ScalarVariable>
    <ScalarVariable name="der(valve[3].spool)" valueReference="153" description="time derivative of valve[3].spool" causality="local" variability="continuous">
      <Real unit="1/s" derivative="136"/>
    </ScalarVariable>
    <ScalarVariable name="der(valve[4].spool)" valueReference="154" description="time derivative of valve[4].spool" causality="local" variability="continuous">
      <Real unit="1/s" derivative="137"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[1].a.hysteresis)" valueReference="155" description="time derivative of muscle[1].a.hysteresis" causality="local" variability="continuous">
      <Real unit="1/s" derivative="138"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[2].a.hysteresis)" valueReference="156" description="time derivative of muscle[2].a.hysteresis" causality="local" variability="continuous">
      <Real unit="1/s" derivative="139"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[3].a.hysteresis)" valueReference="157" description="time derivative of muscle[3].a.hysteresis" causality="local" variability="continuous">
      <Real unit="1/s" derivative="140"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[4].a.hysteresis)" valueReference="158" description="time derivative of muscle[4].a.hysteresis" causality="local" variability="continuous">
      <Real unit="1/s" derivative="141"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[2].b.hysteresis)" valueReference="159" description="time derivative of muscle[2].b.hysteresis" causality="local" variability="continuous">
      <Real unit="1/s" derivative="142"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[3].b.hysteresis)" valueReference="160" description="time derivative of muscle[3].b.hysteresis" causality="local" variability="continuous">
      <Real unit="1/s" derivative="143"/>
    </ScalarVariable>
    <ScalarVariable name="der(muscle[4].b.hysteresis)" valueReference="161" description="time derivative of muscle[4].b.hysteresis" causality="local" variability="continuous">
      <Real unit="1/s" derivative="144"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="6" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="7" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="8" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="9" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="10" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="11" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="12" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="13" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="14" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="15" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="16" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="17" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="18" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="19" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="20" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="21" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="22" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="23" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="24" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="25" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="26" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="27" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="28" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="29" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="30" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="31" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="32" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
      <Unknown index="33" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    </Outputs>
    <Derivatives>
      <Unknown index="9" dependencies="9"/>
      <Unknown index="10" dependencies="10"/>
      <Unknown index="11" dependencies="11"/>
      <Unknown index="12" dependencies="12"/>
      <Unknown index="145" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 138 139 140 141 142 143 144"/>
      <Unknown index="146" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 138 139 140 141 142 143 144"/>
      <Unknown index="147" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 138 139 140 141 142 143 144"/>
      <Unknown index="148" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 138 139 140 141 142 143 144"/>
      <Unknown index="149" dependencies="5 9 13 134 138"/>
      <Unknown index="150" dependencies="6 10 14 17 135 139 142"/>
      <Unknown index="151" dependencies="7 11 15 18 136 140 143"/>
      <Unknown index="152" dependencies="8 12 16 19 137 141 144"/>
      <Unknown index="153" dependencies="6 10 14 17 135 139 142"/>
      <Unknown index="154" dependencies="7 11 15 18 136 140 143"/>
      <Unknown index="155" dependencies="8 12 16 19 137 141 144"/>
      <Unknown index="156" dependencies="1 134"/>
      <Unknown index="157" dependencies="2 135"/>
      <Unknown index="158" dependencies="3 136"/>
      <Unknown index="159" dependencies="4 137"/>
      <Unknown index="160" dependencies="9 138"/>
      <Unknown index="161" dependencies="10 139"/>
      <Unknown index="162" dependencies="11 140"/>
      <Unknown index="163" dependencies="12 141"/>
      <Unknown index="164" dependencies="10 142"/>
      <Unknown index="165" dependencies="11 143"/>
      <Unknown index="166" dependencies="12 144"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="6" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="7" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="8" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="9" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="10" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="11" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="12" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="13" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="14" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="15" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="16" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="17" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="18" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="19" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="20" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="21" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="22" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="23" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="24" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="25" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="26" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="27" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="28" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="29" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="30" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="31" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="32" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="33" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="134" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="135" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="136" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="137" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="138" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="139" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="140" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="141" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="142" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="143" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="144" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="145" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="146" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="147" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="148" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="149" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="150" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="151" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="152" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="153" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="154" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="155" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="156" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="157" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="158" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="159" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="160" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="161" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="162" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="163" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="164" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="165" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
      <Unknown index="166" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
