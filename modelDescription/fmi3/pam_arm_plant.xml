<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PAM rehabilitation arm (Chu, Lin &amp; Chen 2022): 4 joints, 7 Festo PAMs, MPYE valves" instantiationToken="{33a73aa6-9949-8acd-cb3a-17148a7d1725}" description="The 4-DOF wearable rehabilitation arm driven by pneumatic artificial muscles: Tondu-Lopez muscle force, polytropic chamber pressures, ISO 6358 valve flow, coupled rigid-body dynamics with gravity, loads, friction and joint limits, sensors and forward kinematics." author="PAM arm toolkit" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="pam_arm_plant" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="pam_arm_plant" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
  <TypeDefinitions>
    <Float64Type name="V" unit="V"/>
    <Float64Type name="rad in deg" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s in deg/s" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="Pa in bar" unit="Pa" displayUnit="bar"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="J/(kg.K)" unit="J/(kg.K)"/>
    <Float64Type name="K" unit="K"/>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="kg/m3" unit="kg/m3"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m3" unit="m3"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="m3/(s.Pa)" unit="m3/(s.Pa)"/>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="Pa.s/kg" unit="Pa.s/kg"/>
    <Float64Type name="rad/s2" unit="rad/s2"/>
    <Float64Type name="Pa/s" unit="Pa/s"/>
    <Float64Type name="1/s" unit="1/s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps and other events of the instance"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="30" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="valve[1].u" valueReference="1" description="command of the MPYE proportional valve of axis 1: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a" causality="input" variability="continuous" declaredType="V" start="5" min="0" max="10"/>
    <Float64 name="valve[2].u" valueReference="2" description="command of the MPYE proportional valve of axis 2: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a" causality="input" variability="continuous" declaredType="V" start="5" min="0" max="10"/>
    <Float64 name="valve[3].u" valueReference="3" description="command of the MPYE proportional valve of axis 3: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a" causality="input" variability="continuous" declaredType="V" start="5" min="0" max="10"/>
    <Float64 name="valve[4].u" valueReference="4" description="command of the MPYE proportional valve of axis 4: 5 V closed centre, above 5 V fills muscle a (raises the joint), below fills muscle b / vents a" causality="input" variability="continuous" declaredType="V" start="5" min="0" max="10"/>
    <Float64 name="joint[1].angle" valueReference="5" description="angle of joint 1 (paper&apos;s axis numbering)" causality="output" variability="continuous" declaredType="rad in deg"/>
    <Float64 name="joint[2].angle" valueReference="6" description="angle of joint 2 (paper&apos;s axis numbering)" causality="output" variability="continuous" declaredType="rad in deg"/>
    <Float64 name="joint[3].angle" valueReference="7" description="angle of joint 3 (paper&apos;s axis numbering)" causality="output" variability="continuous" declaredType="rad in deg"/>
    <Float64 name="joint[4].angle" valueReference="8" description="angle of joint 4 (paper&apos;s axis numbering)" causality="output" variability="continuous" declaredType="rad in deg"/>
    <Float64 name="joint[1].velocity" valueReference="9" description="angular velocity of joint 1" causality="output" variability="continuous" declaredType="rad/s in deg/s" derivative="5"/>
    <Float64 name="joint[2].velocity" valueReference="10" description="angular velocity of joint 2" causality="output" variability="continuous" declaredType="rad/s in deg/s" derivative="6"/>
    <Float64 name="joint[3].velocity" valueReference="11" description="angular velocity of joint 3" causality="output" variability="continuous" declaredType="rad/s in deg/s" derivative="7"/>
    <Float64 name="joint[4].velocity" valueReference="12" description="angular velocity of joint 4" causality="output" variability="continuous" declaredType="rad/s in deg/s" derivative="8"/>
    <Float64 name="muscle[1].a.pressure" valueReference="13" description="absolute pressure in muscle a of axis 1 (pulls toward +angle)" causality="output" variability="continuous" declaredType="Pa in bar"/>
    <Float64 name="muscle[2].a.pressure" valueReference="14" description="absolute pressure in muscle a of axis 2 (pulls toward +angle)" causality="output" variability="continuous" declaredType="Pa in bar"/>
    <Float64 name="muscle[3].a.pressure" valueReference="15" description="absolute pressure in muscle a of axis 3 (pulls toward +angle)" causality="output" variability="continuous" declaredType="Pa in bar"/>
    <Float64 name="muscle[4].a.pressure" valueReference="16" description="absolute pressure in muscle a of axis 4 (pulls toward +angle)" causality="output" variability="continuous" declaredType="Pa in bar"/>
    <Float64 name="muscle[2].b.pressure" valueReference="17" description="absolute pressure in muscle b of axis 2 (pulls toward -angle)" causality="output" variability="continuous" declaredType="Pa in bar"/>
    <Float64 name="muscle[3].b.pressure" valueReference="18" description="absolute pressure in muscle b of axis 3 (pulls toward -angle)" causality="output" variability="continuous" declaredType="Pa in bar"/>
    <Float64 name="muscle[4].b.pressure" valueReference="19" description="absolute pressure in muscle b of axis 4 (pulls toward -angle)" causality="output" variability="continuous" declaredType="Pa in bar"/>
    <Float64 name="muscle[1].a.force" valueReference="20" description="tension of muscle a of axis 1" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="muscle[2].a.force" valueReference="21" description="tension of muscle a of axis 2" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="muscle[3].a.force" valueReference="22" description="tension of muscle a of axis 3" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="muscle[4].a.force" valueReference="23" description="tension of muscle a of axis 4" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="muscle[2].b.force" valueReference="24" description="tension of muscle b of axis 2" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="muscle[3].b.force" valueReference="25" description="tension of muscle b of axis 3" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="muscle[4].b.force" valueReference="26" description="tension of muscle b of axis 4" causality="output" variability="continuous" declaredType="N"/>
    <Float64 name="sensor[1].angle" valueReference="27" description="encoder reading of joint 1 (quantized, 10000 counts/rev)" causality="output" variability="continuous" declaredType="rad in deg"/>
    <Float64 name="sensor[2].angle" valueReference="28" description="encoder reading of joint 2 (quantized, 10000 counts/rev)" causality="output" variability="continuous" declaredType="rad in deg"/>
    <Float64 name="sensor[3].angle" valueReference="29" description="encoder reading of joint 3 (quantized, 10000 counts/rev)" causality="output" variability="continuous" declaredType="rad in deg"/>
    <Float64 name="sensor[4].angle" valueReference="30" description="encoder reading of joint 4 (quantized, 10000 counts/rev)" causality="output" variability="continuous" declaredType="rad in deg"/>
    <Float64 name="tip.x" valueReference="31" description="x of the forearm tip, world frame (y forward, z up, origin at the shoulder; forward kinematics of Table 2)" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="tip.y" valueReference="32" description="y of the forearm tip, world frame (y forward, z up, origin at the shoulder; forward kinematics of Table 2)" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="tip.z" valueReference="33" description="z of the forearm tip, world frame (y forward, z up, origin at the shoulder; forward kinematics of Table 2)" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="supply_pressure" valueReference="34" description="[E; fittable] supply pressure, gauge (above atmosphere)" causality="parameter" variability="tunable" declaredType="Pa in bar" start="500000" min="0" max="600000"/>
    <Float64 name="atmospheric_pressure" valueReference="35" description="[E] atmospheric pressure, absolute" causality="parameter" variability="fixed" declaredType="Pa in bar" start="101325" min="50000" max="120000"/>
    <Float64 name="gas.gas_constant" valueReference="36" description="[F] specific gas constant of air" causality="parameter" variability="fixed" declaredType="J/(kg.K)" start="287" min="200" max="400"/>
    <Float64 name="gas.temperature" valueReference="37" description="[E] gas temperature" causality="parameter" variability="fixed" declaredType="K" start="293" min="250" max="350"/>
    <Float64 name="gas.polytropic_in" valueReference="38" description="[F] polytropic exponent of inflow (Richer-Hurmuzlu)" causality="parameter" variability="fixed" declaredType="1" start="1.4" min="1" max="1.4"/>
    <Float64 name="gas.polytropic_out" valueReference="39" description="[F] polytropic exponent of outflow (Richer-Hurmuzlu)" causality="parameter" variability="fixed" declaredType="1" start="1" min="1" max="1.4"/>
    <Float64 name="gas.polytropic_volume" valueReference="40" description="[F] polytropic exponent of the volume-change term" causality="parameter" variability="fixed" declaredType="1" start="1.2" min="1" max="1.4"/>
    <Float64 name="gas.reference_density" valueReference="41" description="[F] ISO 6358 reference density" causality="parameter" variability="fixed" declaredType="kg/m3" start="1.185" min="1" max="1.4"/>
    <Float64 name="gas.reference_temperature" valueReference="42" description="[F] ISO 6358 reference temperature" causality="parameter" variability="fixed" declaredType="K" start="293.15" min="250" max="350"/>
    <Float64 name="load.upper_arm" valueReference="43" description="[P] load on the upper arm (point mass at mid upper arm)" causality="parameter" variability="tunable" declaredType="kg" start="0" min="0" max="5"/>
    <Float64 name="load.forearm" valueReference="44" description="[P] load on the forearm (point mass at mid forearm)" causality="parameter" variability="tunable" declaredType="kg" start="0" min="0" max="5"/>
    <Float64 name="muscle.inner_radius" valueReference="45" description="[P] inner radius r0 of the muscles" causality="parameter" variability="fixed" declaredType="m" start="0.02" min="0.004" max="0.03"/>
    <Float64 name="muscle.braid_angle" valueReference="46" description="[C; fittable] rest braid angle alpha0 (Tondu-Lopez fit)" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.4413937678293659" min="0.2" max="0.9"/>
    <Float64 name="muscle.correction_k" valueReference="47" description="[C; fittable] Tondu-Lopez correction factor k" causality="parameter" variability="fixed" declaredType="1" start="1.446" min="1" max="2"/>
    <Float64 name="muscle.dead_volume" valueReference="48" description="[E; fittable] dead volume of each muscle chamber (tubing, fittings)" causality="parameter" variability="fixed" declaredType="m3" start="0.00002" min="0.0000001" max="0.001"/>
    <Float64 name="muscle.passive_stiffness" valueReference="49" description="[E; fittable] passive stiffness when stretched, per unit strain" causality="parameter" variability="fixed" declaredType="N" start="200000" min="0" max="1000000"/>
    <Float64 name="muscle.hysteresis_half_width" valueReference="50" description="[E; fittable] hysteresis loop half-width, fraction of the static force" causality="parameter" variability="fixed" declaredType="1" start="0.05" min="0" max="0.3"/>
    <Float64 name="muscle.hysteresis_breakaway" valueReference="51" description="[E; fittable] hysteresis break-away displacement, fraction of the muscle length" causality="parameter" variability="fixed" declaredType="1" start="0.005" min="0.0001" max="0.05"/>
    <Float64 name="friction.smoothing_velocity" valueReference="52" description="[E; fittable] velocity scale of the tanh-smoothed Coulomb friction" causality="parameter" variability="fixed" declaredType="rad/s" start="0.05" min="0.001" max="1"/>
    <Float64 name="end_stop.stiffness" valueReference="53" description="[E] end-stop stiffness" causality="parameter" variability="fixed" declaredType="N.m/rad" start="10000" min="100" max="100000"/>
    <Float64 name="end_stop.damping" valueReference="54" description="[E] end-stop damping" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="10" min="0" max="100"/>
    <Float64 name="valve.sonic_conductance" valueReference="55" description="[C; fittable] sonic conductance of a fully open valve path" causality="parameter" variability="fixed" declaredType="m3/(s.Pa)" start="0.0000000033" min="0.00000000001" max="0.0000001"/>
    <Float64 name="valve.leakage_conductance" valueReference="56" description="[F; fittable] leakage conductance of every valve path" causality="parameter" variability="fixed" declaredType="m3/(s.Pa)" start="0.0000000001" min="0" max="0.00000001"/>
    <Float64 name="valve.critical_ratio" valueReference="57" description="[P] ISO 6358 critical pressure ratio b_cr" causality="parameter" variability="fixed" declaredType="1" start="0.528" min="0.1" max="0.6"/>
    <Float64 name="valve.laminar_ratio" valueReference="58" description="[F] start of the laminar flow branch b_lam" causality="parameter" variability="fixed" declaredType="1" start="0.999" min="0.9" max="0.9999"/>
    <Float64 name="valve.time_constant" valueReference="59" description="[E; fittable] spool time constant" causality="parameter" variability="fixed" declaredType="s" start="0.002" min="0.0001" max="0.05"/>
    <Float64 name="valve.centre_voltage" valueReference="60" description="[P; fittable] valve centre (closed) voltage u_w" causality="parameter" variability="fixed" declaredType="V" start="5" min="4" max="6"/>
    <Float64 name="spring.stiffness" valueReference="61" description="[E; fittable] axis-1 return-spring rate per unit cable travel" causality="parameter" variability="fixed" declaredType="N/m" start="1500" min="0" max="100000"/>
    <Float64 name="spring.preload" valueReference="62" description="[E; fittable] axis-1 return-spring preload at the lower joint limit" causality="parameter" variability="fixed" declaredType="N" start="75" min="0" max="2000"/>
    <Float64 name="sensor.encoder_counts" valueReference="63" description="[E] encoder counts per revolution" causality="parameter" variability="fixed" declaredType="1" start="10000" min="100" max="10000000"/>
    <Float64 name="sensor.pressure_noise_std" valueReference="64" description="[E] standard deviation of the pressure-sensor noise" causality="parameter" variability="tunable" declaredType="Pa in bar" start="3000" min="0" max="100000"/>
    <Float64 name="sensor.angle_noise_std" valueReference="65" description="[E] standard deviation of the noise on the angle the encoder sees (coupling jitter), before quantization" causality="parameter" variability="tunable" declaredType="rad in deg" start="0.00034906585039886593" min="0" max="0.01"/>
    <Float64 name="solver.max_substep" valueReference="66" description="[E] substep of the reference fixed-step RK4 integrator (also bounded by its stability limit); the default adaptive integrator chooses its own steps" causality="parameter" variability="fixed" declaredType="s" start="0.0005" min="0.000001" max="0.002"/>
    <Float64 name="axis[1].initial_angle" valueReference="67" description="[P] initial joint angle, axis 1" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.19198621771937624" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[2].initial_angle" valueReference="68" description="[P] initial joint angle, axis 2" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.5759586531581288" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[3].initial_angle" valueReference="69" description="[P] initial joint angle, axis 3" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.30543261909900765" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[4].initial_angle" valueReference="70" description="[P] initial joint angle, axis 4" causality="parameter" variability="fixed" declaredType="rad in deg" start="1.3788101090755203" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[1].pulley_radius" valueReference="71" description="[P] pulley radius, axis 1" causality="parameter" variability="fixed" declaredType="m" start="0.062" min="0.005" max="0.2"/>
    <Float64 name="axis[2].pulley_radius" valueReference="72" description="[P] pulley radius, axis 2" causality="parameter" variability="fixed" declaredType="m" start="0.042" min="0.005" max="0.2"/>
    <Float64 name="axis[3].pulley_radius" valueReference="73" description="[P] pulley radius, axis 3" causality="parameter" variability="fixed" declaredType="m" start="0.056" min="0.005" max="0.2"/>
    <Float64 name="axis[4].pulley_radius" valueReference="74" description="[P] pulley radius, axis 4" causality="parameter" variability="fixed" declaredType="m" start="0.034" min="0.005" max="0.2"/>
    <Float64 name="axis[1].muscle_length" valueReference="75" description="[P] nominal muscle length, axis 1" causality="parameter" variability="fixed" declaredType="m" start="1" min="0.05" max="3"/>
    <Float64 name="axis[2].muscle_length" valueReference="76" description="[P] nominal muscle length, axis 2" causality="parameter" variability="fixed" declaredType="m" start="1" min="0.05" max="3"/>
    <Float64 name="axis[3].muscle_length" valueReference="77" description="[P] nominal muscle length, axis 3" causality="parameter" variability="fixed" declaredType="m" start="0.3" min="0.05" max="3"/>
    <Float64 name="axis[4].muscle_length" valueReference="78" description="[P] nominal muscle length, axis 4" causality="parameter" variability="fixed" declaredType="m" start="0.5" min="0.05" max="3"/>
    <Float64 name="axis[1].mid_range_contraction" valueReference="79" description="[C; fittable] muscle contraction at the mid-range angle (pretension), axis 1" causality="parameter" variability="fixed" declaredType="1" start="0.04705" min="0" max="0.25"/>
    <Float64 name="axis[2].mid_range_contraction" valueReference="80" description="[C; fittable] muscle contraction at the mid-range angle (pretension), axis 2" causality="parameter" variability="fixed" declaredType="1" start="0.06" min="0" max="0.25"/>
    <Float64 name="axis[3].mid_range_contraction" valueReference="81" description="[C; fittable] muscle contraction at the mid-range angle (pretension), axis 3" causality="parameter" variability="fixed" declaredType="1" start="0.069" min="0" max="0.25"/>
    <Float64 name="axis[4].mid_range_contraction" valueReference="82" description="[C; fittable] muscle contraction at the mid-range angle (pretension), axis 4" causality="parameter" variability="fixed" declaredType="1" start="0.079" min="0" max="0.25"/>
    <Float64 name="axis[1].link_mass" valueReference="83" description="[P] link mass, axis 1" causality="parameter" variability="fixed" declaredType="kg" start="1.16" min="0" max="20"/>
    <Float64 name="axis[2].link_mass" valueReference="84" description="[P] link mass, axis 2" causality="parameter" variability="fixed" declaredType="kg" start="0.293" min="0" max="20"/>
    <Float64 name="axis[3].link_mass" valueReference="85" description="[P] link mass, axis 3" causality="parameter" variability="fixed" declaredType="kg" start="0.905" min="0" max="20"/>
    <Float64 name="axis[4].link_mass" valueReference="86" description="[P] link mass, axis 4" causality="parameter" variability="fixed" declaredType="kg" start="1.33" min="0" max="20"/>
    <Float64 name="axis[1].rotor_inertia" valueReference="87" description="[E; fittable] inertia about the joint axis not carried by the links, axis 1" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.02" min="0.0001" max="1"/>
    <Float64 name="axis[2].rotor_inertia" valueReference="88" description="[E; fittable] inertia about the joint axis not carried by the links, axis 2" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01" min="0.0001" max="1"/>
    <Float64 name="axis[3].rotor_inertia" valueReference="89" description="[E; fittable] inertia about the joint axis not carried by the links, axis 3" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.004" min="0.0001" max="1"/>
    <Float64 name="axis[4].rotor_inertia" valueReference="90" description="[E; fittable] inertia about the joint axis not carried by the links, axis 4" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.004" min="0.0001" max="1"/>
    <Float64 name="axis[1].viscous_friction" valueReference="91" description="[E; fittable] viscous joint friction, axis 1" causality="parameter" variability="tunable" declaredType="N.m.s/rad" start="0.2" min="0" max="10"/>
    <Float64 name="axis[2].viscous_friction" valueReference="92" description="[E; fittable] viscous joint friction, axis 2" causality="parameter" variability="tunable" declaredType="N.m.s/rad" start="0.2" min="0" max="10"/>
    <Float64 name="axis[3].viscous_friction" valueReference="93" description="[E; fittable] viscous joint friction, axis 3" causality="parameter" variability="tunable" declaredType="N.m.s/rad" start="0.2" min="0" max="10"/>
    <Float64 name="axis[4].viscous_friction" valueReference="94" description="[E; fittable] viscous joint friction, axis 4" causality="parameter" variability="tunable" declaredType="N.m.s/rad" start="0.2" min="0" max="10"/>
    <Float64 name="axis[1].coulomb_friction" valueReference="95" description="[E; fittable] Coulomb joint friction (tanh-smoothed), axis 1" causality="parameter" variability="tunable" declaredType="N.m" start="0.1" min="0" max="10"/>
    <Float64 name="axis[2].coulomb_friction" valueReference="96" description="[E; fittable] Coulomb joint friction (tanh-smoothed), axis 2" causality="parameter" variability="tunable" declaredType="N.m" start="0.1" min="0" max="10"/>
    <Float64 name="axis[3].coulomb_friction" valueReference="97" description="[E; fittable] Coulomb joint friction (tanh-smoothed), axis 3" causality="parameter" variability="tunable" declaredType="N.m" start="0.1" min="0" max="10"/>
    <Float64 name="axis[4].coulomb_friction" valueReference="98" description="[E; fittable] Coulomb joint friction (tanh-smoothed), axis 4" causality="parameter" variability="tunable" declaredType="N.m" start="0.1" min="0" max="10"/>
    <Float64 name="axis[1].angle_min" valueReference="99" description="[P] lower joint limit (end stop), axis 1" causality="parameter" variability="fixed" declaredType="rad in deg" start="-0.08726646259971647" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[2].angle_min" valueReference="100" description="[P] lower joint limit (end stop), axis 2" causality="parameter" variability="fixed" declaredType="rad in deg" start="-0.17453292519943295" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[3].angle_min" valueReference="101" description="[P] lower joint limit (end stop), axis 3" causality="parameter" variability="fixed" declaredType="rad in deg" start="-0.17453292519943295" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[4].angle_min" valueReference="102" description="[P] lower joint limit (end stop), axis 4" causality="parameter" variability="fixed" declaredType="rad in deg" start="0" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[1].angle_max" valueReference="103" description="[P] upper joint limit (end stop), axis 1" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.7853981633974483" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[2].angle_max" valueReference="104" description="[P] upper joint limit (end stop), axis 2" causality="parameter" variability="fixed" declaredType="rad in deg" start="1.7453292519943295" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[3].angle_max" valueReference="105" description="[P] upper joint limit (end stop), axis 3" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.3490658503988659" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="axis[4].angle_max" valueReference="106" description="[P] upper joint limit (end stop), axis 4" causality="parameter" variability="fixed" declaredType="rad in deg" start="1.7453292519943295" min="-3.141592653589793" max="3.141592653589793"/>
    <Boolean name="hysteresis" valueReference="107" description="[S] switch of the Bouc-Wen muscle hysteresis model" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="sensor_noise" valueReference="108" description="[S] switch of the sensor noise (pressure sensors, encoder coupling jitter)" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="noise_seed" valueReference="109" description="[S] seed of the sensor-noise generator" causality="parameter" variability="fixed" start="1592598562" min="0" max="2147483647"/>
    <Float64 name="valve.dead_band" valueReference="110" description="[E; fittable] half-width of the valve spool&apos;s dead band around the centre voltage: no spool motion while the command is closer than this to it" causality="parameter" variability="tunable" declaredType="V" start="0" min="0" max="2"/>
    <Float64 name="valve.hysteresis" valueReference="111" description="[E; fittable] width of the valve&apos;s hysteresis (play) loop on the command" causality="parameter" variability="tunable" declaredType="V" start="0" min="0" max="2"/>
    <Float64 name="supply.ripple_amplitude" valueReference="112" description="[E; fittable] amplitude of the supply-pressure ripple (seeded phase)" causality="parameter" variability="tunable" declaredType="Pa in bar" start="0" min="0" max="100000"/>
    <Float64 name="supply.ripple_frequency" valueReference="113" description="[E] frequency of the supply-pressure ripple" causality="parameter" variability="tunable" declaredType="Hz" start="4" min="0.01" max="1000"/>
    <Float64 name="supply.droop_resistance" valueReference="114" description="[E; fittable] supply droop per unit supply mass flow (line resistance), from the previous step&apos;s flow" causality="parameter" variability="tunable" declaredType="Pa.s/kg" start="0" min="0" max="1000000000"/>
    <Float64 name="drift.temperature_std" valueReference="115" description="[E; fittable] stationary standard deviation of the slow drift of the gas temperature (warm-up between trials)" causality="parameter" variability="tunable" declaredType="K" start="0" min="0" max="20"/>
    <Float64 name="drift.contraction_std" valueReference="116" description="[E; fittable] stationary standard deviation of the slow drift (creep) of each axis&apos;s rest contraction" causality="parameter" variability="tunable" declaredType="1" start="0" min="0" max="0.01"/>
    <Float64 name="drift.time_constant" valueReference="117" description="[E] correlation time of the muscle drifts (Ornstein-Uhlenbeck)" causality="parameter" variability="tunable" declaredType="s" start="300" min="1" max="100000"/>
    <Float64 name="wearer.torque_std" valueReference="118" description="[E; fittable] stationary standard deviation of the wearer&apos;s random interaction torque on each joint" causality="parameter" variability="tunable" declaredType="N.m" start="0" min="0" max="20"/>
    <Float64 name="wearer.bandwidth" valueReference="119" description="[E; fittable] bandwidth of the wearer&apos;s interaction torque (first-order filtered noise)" causality="parameter" variability="tunable" declaredType="Hz" start="0.5" min="0.01" max="10"/>
    <Float64 name="reset.angle_error_std" valueReference="120" description="[E; fittable] standard deviation of the start-of-trial error of the initial angles (drawn at instantiate/reset)" causality="parameter" variability="fixed" declaredType="rad in deg" start="0" min="0" max="0.05"/>
    <Int32 name="disturbance.seed" valueReference="121" description="[S] seed of the disturbance generators (independent of noise_seed)" causality="parameter" variability="fixed" start="2022" min="0" max="2147483647"/>
    <Float64 name="axis[1].valve_flow_scale" valueReference="122" description="[E; fittable] flow scale of axis 1&apos;s valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance" causality="parameter" variability="fixed" declaredType="1" start="1" min="0.01" max="10"/>
    <Float64 name="axis[2].valve_flow_scale" valueReference="123" description="[E; fittable] flow scale of axis 2&apos;s valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance" causality="parameter" variability="fixed" declaredType="1" start="1" min="0.01" max="10"/>
    <Float64 name="axis[3].valve_flow_scale" valueReference="124" description="[E; fittable] flow scale of axis 3&apos;s valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance" causality="parameter" variability="fixed" declaredType="1" start="1" min="0.01" max="10"/>
    <Float64 name="axis[4].valve_flow_scale" valueReference="125" description="[E; fittable] flow scale of axis 4&apos;s valve and tubing: its path conductances are this times valve.sonic_conductance and valve.leakage_conductance" causality="parameter" variability="fixed" declaredType="1" start="1" min="0.01" max="10"/>
    <Float64 name="axis[1].wearer_torque_scale" valueReference="126" description="[E; fittable] scale of the wearer&apos;s interaction torque on joint 1: its standard deviation is this times wearer.torque_std" causality="parameter" variability="tunable" declaredType="1" start="1" min="0" max="10"/>
    <Float64 name="axis[2].wearer_torque_scale" valueReference="127" description="[E; fittable] scale of the wearer&apos;s interaction torque on joint 2: its standard deviation is this times wearer.torque_std" causality="parameter" variability="tunable" declaredType="1" start="1" min="0" max="10"/>
    <Float64 name="axis[3].wearer_torque_scale" valueReference="128" description="[E; fittable] scale of the wearer&apos;s interaction torque on joint 3: its standard deviation is this times wearer.torque_std" causality="parameter" variability="tunable" declaredType="1" start="1" min="0" max="10"/>
    <Float64 name="axis[4].wearer_torque_scale" valueReference="129" description="[E; fittable] scale of the wearer&apos;s interaction torque on joint 4: its standard deviation is this times wearer.torque_std" causality="parameter" variability="tunable" declaredType="1" start="1" min="0" max="10"/>
    <Float64 name="axis[1].valve_dead_band_scale" valueReference="130" description="[E; fittable] scale of axis 1&apos;s valve dead band: its half-width is this times valve.dead_band" causality="parameter" variability="tunable" declaredType="1" start="1" min="0" max="10"/>
    <Float64 name="axis[2].valve_dead_band_scale" valueReference="131" description="[E; fittable] scale of axis 2&apos;s valve dead band: its half-width is this times valve.dead_band" causality="parameter" variability="tunable" declaredType="1" start="1" min="0" max="10"/>
    <Float64 name="axis[3].valve_dead_band_scale" valueReference="132" description="[E; fittable] scale of axis 3&apos;s valve dead band: its half-width is this times valve.dead_band" causality="parameter" variability="tunable" declaredType="1" start="1" min="0" max="10"/>
    <Float64 name="axis[4].valve_dead_band_scale" valueReference="133" description="[E; fittable] scale of axis 4&apos;s valve dead band: its half-width is this times valve.dead_band" causality="parameter" variability="tunable" declaredType="1" start="1" min="0" max="10"/>
    <Float64 name="valve[1].spool" valueReference="134" description="spool position of valve 1 (-1..1; +1 fills muscle a): first-order lag of the command" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="valve[2].spool" valueReference="135" description="spool position of valve 2 (-1..1; +1 fills muscle a): first-order lag of the command" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="valve[3].spool" valueReference="136" description="spool position of valve 3 (-1..1; +1 fills muscle a): first-order lag of the command" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="valve[4].spool" valueReference="137" description="spool position of valve 4 (-1..1; +1 fills muscle a): first-order lag of the command" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="muscle[1].a.hysteresis" valueReference="138" description="Bouc-Wen state of muscle a of axis 1 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="muscle[2].a.hysteresis" valueReference="139" description="Bouc-Wen state of muscle a of axis 2 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="muscle[3].a.hysteresis" valueReference="140" description="Bouc-Wen state of muscle a of axis 3 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="muscle[4].a.hysteresis" valueReference="141" description="Bouc-Wen state of muscle a of axis 4 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="muscle[2].b.hysteresis" valueReference="142" description="Bouc-Wen state of muscle b of axis 2 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="muscle[3].b.hysteresis" valueReference="143" description="Bouc-Wen state of muscle b of axis 3 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="muscle[4].b.hysteresis" valueReference="144" description="Bouc-Wen state of muscle b of axis 4 (-1..1; constant while hysteresis is off)" causality="local" variability="continuous" declaredType="1"/>
    <Float64 name="der(joint[1].velocity)" valueReference="145" description="time derivative of joint[1].velocity" causality="local" variability="continuous" declaredType="rad/s2" derivative="9"/>
    <Float64 name="der(joint[2].velocity)" valueReference="146" description="time derivative of joint[2].velocity" causality="local" variability="continuous" declaredType="rad/s2" derivative="10"/>
    <Float64 name="der(joint[3].velocity)" valueReference="147" description="time derivative of joint[3].velocity" causality="local" variability="continuous" declaredType="rad/s2" derivative="11"/>
    <Float64 name="der(joint[4].velocity)" valueReference="148" description="time derivative of joint[4].velocity" causality="local" variability="continuous" declaredType="rad/s2" derivative="12"/>
    <Float64 name="der(muscle[1].a.pressure)" valueReference="149" description="time derivative of muscle[1].a.pressure" causality="local" variability="continuous" declaredType="Pa/s" derivative="13"/>
    <Float64 name="der(muscle[2].a.pressure)" valueReference="150" description="time derivative of muscle[2].a.pressure" causality="local" variability="continuous" declaredType="Pa/s" derivative="14"/>
    <Float64 name="der(muscle[3].a.pressure)" valueReference="151" description="time derivative of muscle[3].a.pressure" causality="local" variability="continuous" declaredType="Pa/s" derivative="15"/>
    <Float64 name="der(muscle[4].a.pressure)" valueReference="152" description="time derivative of muscle[4].a.pressure" causality="local" variability="continuous" declaredType="Pa/s" derivative="16"/>
    <Float64 name="der(muscle[2].b.pressure)" valueReference="153" description="time derivative of muscle[2].b.pressure" causality="local" variability="continuous" declaredType="Pa/s" derivative="17"/>
    <Float64 name="der(muscle[3].b.pressure)" valueReference="154" description="time derivative of muscle[3].b.pressure" causality="local" variability="continuous" declaredType="Pa/s" derivative="18"/>
    <Float64 name="der(muscle[4].b.pressure)" valueReference="155" description="time derivative of muscle[4].b.pressure" causality="local" variability="continuous" declaredType="Pa/s" derivative="19"/>
    <Float64 name="der(valve[1].spool)" valueReference="156" description="time derivative of valve[1].spool" causality="local" variability="continuous" declaredType="1/s" derivative="134"/>
    <Float64 name="der(valve[2].spool)" valueReference="157" description="time derivative of valve[2].spool" causality="local" variability="continuous" declaredType="1/s" derivative="135"/>
    <Float64 name="der(valve[3].spool)" valueReference="158" description="time derivative of valve[3].spool" causality="local" variability="continuous" declaredType="1/s" derivative="136"/>
    <Float64 name="der(valve[4].spool)" valueReference="159" description="time derivative of valve[4].spool" causality="local" variability="continuous" declaredType="1/s" derivative="137"/>
    <Float64 name="der(muscle[1].a.hysteresis)" valueReference="160" description="time derivative of muscle[1].a.hysteresis" causality="local" variability="continuous" declaredType="1/s" derivative="138"/>
    <Float64 name="der(muscle[2].a.hysteresis)" valueReference="161" description="time derivative of muscle[2].a.hysteresis" causality="local" variability="continuous" declaredType="1/s" derivative="139"/>
    <Float64 name="der(muscle[3].a.hysteresis)" valueReference="162" description="time derivative of muscle[3].a.hysteresis" causality="local" variability="continuous" declaredType="1/s" derivative="140"/>
    <Float64 name="der(muscle[4].a.hysteresis)" valueReference="163" description="time derivative of muscle[4].a.hysteresis" causality="local" variability="continuous" declaredType="1/s" derivative="141"/>
    <Float64 name="der(muscle[2].b.hysteresis)" valueReference="164" description="time derivative of muscle[2].b.hysteresis" causality="local" variability="continuous" declaredType="1/s" derivative="142"/>
    <Float64 name="der(muscle[3].b.hysteresis)" valueReference="165" description="time derivative of muscle[3].b.hysteresis" causality="local" variability="continuous" declaredType="1/s" derivative="143"/>
    <Float64 name="der(muscle[4].b.hysteresis)" valueReference="166" description="time derivative of muscle[4].b.hysteresis" causality="local" variability="continuous" declaredType="1/s" derivative="144"/>
    <Float64 name="event_indicator[1]" valueReference="167" description="event indicator 1 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[2]" valueReference="168" description="event indicator 2 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[3]" valueReference="169" description="event indicator 3 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[4]" valueReference="170" description="event indicator 4 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[5]" valueReference="171" description="event indicator 5 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[6]" valueReference="172" description="event indicator 6 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[7]" valueReference="173" description="event indicator 7 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[8]" valueReference="174" description="event indicator 8 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[9]" valueReference="175" description="event indicator 9 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[10]" valueReference="176" description="event indicator 10 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[11]" valueReference="177" description="event indicator 11 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[12]" valueReference="178" description="event indicator 12 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[13]" valueReference="179" description="event indicator 13 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[14]" valueReference="180" description="event indicator 14 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[15]" valueReference="181" description="event indicator 15 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[16]" valueReference="182" description="event indicator 16 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[17]" valueReference="183" description="event indicator 17 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[18]" valueReference="184" description="event indicator 18 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[19]" valueReference="185" description="event indicator 19 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
    <Float64 name="event_indicator[20]" valueReference="186" description="event indicator 20 (an event where it changes sign; fmi3GetEventIndicators)" causality="local" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="5" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="6" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="7" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="8" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="9" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="10" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="11" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="12" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="13" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="14" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="15" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="16" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="17" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="18" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="19" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="20" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="21" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="22" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="23" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="24" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="25" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="26" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="27" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="28" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="29" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="30" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="31" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="32" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <Output valueReference="33" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 134 135 136 137 138 139 140 141 142 143 144"/>
    <ContinuousStateDerivative valueReference="9" dependencies="9"/>
    <ContinuousStateDerivative valueReference="10" dependencies="10"/>
    <ContinuousStateDerivative valueReference="11" dependencies="11"/>
    <ContinuousStateDerivative valueReference="12" dependencies="12"/>
    <ContinuousStateDerivative valueReference="145" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 138 139 140 141 142 143 144"/>
    <ContinuousStateDerivative valueReference="146" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 138 139 140 141 142 143 144"/>
    <ContinuousStateDerivative valueReference="147" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 138 139 140 141 142 143 144"/>
    <ContinuousStateDerivative valueReference="148" dependencies="5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 138 139 140 141 142 143 144"/>
    <ContinuousStateDerivative valueReference="149" dependencies="5 9 13 134 138"/>
    <ContinuousStateDerivative valueReference="150" dependencies="6 10 14 17 135 139 142"/>
    <ContinuousStateDerivative valueReference="151" dependencies="7 11 15 18 136 140 143"/>
    <ContinuousStateDerivative valueReference="152" dependencies="8 12 16 19 137 141 144"/>
    <ContinuousStateDerivative valueReference="153" dependencies="6 10 14 17 135 139 142"/>
    <ContinuousStateDerivative valueReference="154" dependencies="7 11 15 18 136 140 143"/>
    <ContinuousStateDerivative valueReference="155" dependencies="8 12 16 19 137 141 144"/>
    <ContinuousStateDerivative valueReference="156" dependencies="1 134"/>
    <ContinuousStateDerivative valueReference="157" dependencies="2 135"/>
    <ContinuousStateDerivative valueReference="158" dependencies="3 136"/>
    <ContinuousStateDerivative valueReference="159" dependencies="4 137"/>
    <ContinuousStateDerivative valueReference="160" dependencies="9 138"/>
    <ContinuousStateDerivative valueReference="161" dependencies="10 139"/>
    <ContinuousStateDerivative valueReference="162" dependencies="11 140"/>
    <ContinuousStateDerivative valueReference="163" dependencies="12 141"/>
    <ContinuousStateDerivative valueReference="164" dependencies="10 142"/>
    <ContinuousStateDerivative valueReference="165" dependencies="11 143"/>
    <ContinuousStateDerivative valueReference="166" dependencies="12 144"/>
    <InitialUnknown valueReference="5" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="6" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="7" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="8" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="9" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="10" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="11" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="12" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="13" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="14" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="15" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="16" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="17" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="18" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="19" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="20" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="21" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="22" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="23" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="24" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="25" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="26" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="27" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="28" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="29" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="30" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="31" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="32" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="33" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="134" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="135" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="136" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="137" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="138" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="139" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="140" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="141" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="142" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="143" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="144" dependencies="34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="145" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="146" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="147" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="148" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="149" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="150" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="151" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="152" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="153" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="154" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="155" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="156" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="157" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="158" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="159" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="160" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="161" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="162" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="163" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="164" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="165" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <InitialUnknown valueReference="166" dependencies="1 2 3 4 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133"/>
    <EventIndicator valueReference="167"/>
    <EventIndicator valueReference="168"/>
    <EventIndicator valueReference="169"/>
    <EventIndicator valueReference="170"/>
    <EventIndicator valueReference="171"/>
    <EventIndicator valueReference="172"/>
    <EventIndicator valueReference="173"/>
    <EventIndicator valueReference="174"/>
    <EventIndicator valueReference="175"/>
    <EventIndicator valueReference="176"/>
    <EventIndicator valueReference="177"/>
    <EventIndicator valueReference="178"/>
    <EventIndicator valueReference="179"/>
    <EventIndicator valueReference="180"/>
    <EventIndicator valueReference="181"/>
    <EventIndicator valueReference="182"/>
    <EventIndicator valueReference="183"/>
    <EventIndicator valueReference="184"/>
    <EventIndicator valueReference="185"/>
    <EventIndicator valueReference="186"/>
  </ModelStructure>
</fmiModelDescription>
