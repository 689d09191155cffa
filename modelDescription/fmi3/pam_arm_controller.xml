<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PAM arm controller: PID, LMS-PID and ILC with rehabilitation trajectories (Chu, Lin &amp; Chen 2022)" instantiationToken="{7c7d7ac4-795c-0036-5b85-69bdfc14bf91}" description="Controller of the four joints of the PAM rehabilitation arm: PID (Eq. 40), LMS-adaptive PID (Eqs. 41-43) and iterative learning control (Eqs. 44-46, P-type or robust with zero-phase Q filter and phase lead) on trajectories planned by inverse kinematics (Tables 7-8). The learned feed-forward carries from trial to trial inside the instance." author="PAM arm toolkit" version="0.1.0" generationTool="fmi2-export 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="pam_arm_controller" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="pam_arm_controller" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="V/deg">
      <BaseUnit kg="1" m="2" s="-3" A="-1" rad="-1" factor="57.29577951308232"/>
    </Unit>
    <Unit name="V/(deg.s)"/>
    <Unit name="V/deg3"/>
    <Unit name="V/(deg3.s)"/>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="rad in deg" unit="rad" displayUnit="deg"/>
    <Float64Type name="V" unit="V"/>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="V/deg" unit="V/deg"/>
    <Float64Type name="V/(deg.s)" unit="V/(deg.s)"/>
    <Float64Type name="V/deg3" unit="V/deg3"/>
    <Float64Type name="V/(deg3.s)" unit="V/(deg3.s)"/>
    <Float64Type name="Hz" unit="Hz"/>
    <EnumerationType name="Mode" description="controller of the four joints">
      <Item name="pid" value="1" description="PID of Eq. 40 with fixed gains"/>
      <Item name="lms_pid" value="2" description="LMS-adaptive PID of Eqs. 41-43 (Widrow-Hoff)"/>
      <Item name="ilc" value="3" description="iterative learning control (Eq. 46, or its robust form) on top of the PID"/>
    </EnumerationType>
    <EnumerationType name="Trajectory" description="reference of the joints">
      <Item name="external" value="1" description="external_reference[i].angle inputs"/>
      <Item name="sine" value="2" description="the 0.066 Hz sine of section 3.1 on one axis"/>
      <Item name="rehabilitation_1" value="3" description="Table 7, as a round trip planned by inverse kinematics"/>
      <Item name="rehabilitation_2" value="4" description="Table 8, circle forward then backward, planned by inverse kinematics"/>
      <Item name="file" value="5" description="a joint or Cartesian path read from trajectory_file"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps and other events of the instance"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="600" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="joint[1].angle" valueReference="1" description="measured angle of joint 1 (connect to the plant&apos;s joint[1].angle or sensor[1].angle)" causality="input" variability="continuous" declaredType="rad in deg" start="0.19198621771937624"/>
    <Float64 name="joint[2].angle" valueReference="2" description="measured angle of joint 2 (connect to the plant&apos;s joint[2].angle or sensor[2].angle)" causality="input" variability="continuous" declaredType="rad in deg" start="0.5759586531581288"/>
    <Float64 name="joint[3].angle" valueReference="3" description="measured angle of joint 3 (connect to the plant&apos;s joint[3].angle or sensor[3].angle)" causality="input" variability="continuous" declaredType="rad in deg" start="0.30543261909900765"/>
    <Float64 name="joint[4].angle" valueReference="4" description="measured angle of joint 4 (connect to the plant&apos;s joint[4].angle or sensor[4].angle)" causality="input" variability="continuous" declaredType="rad in deg" start="1.3788101090755203"/>
    <Float64 name="external_reference[1].angle" valueReference="5" description="reference of joint 1 when trajectory = external" causality="input" variability="continuous" declaredType="rad in deg" start="0.19198621771937624"/>
    <Float64 name="external_reference[2].angle" valueReference="6" description="reference of joint 2 when trajectory = external" causality="input" variability="continuous" declaredType="rad in deg" start="0.5759586531581288"/>
    <Float64 name="external_reference[3].angle" valueReference="7" description="reference of joint 3 when trajectory = external" causality="input" variability="continuous" declaredType="rad in deg" start="0.30543261909900765"/>
    <Float64 name="external_reference[4].angle" valueReference="8" description="reference of joint 4 when trajectory = external" causality="input" variability="continuous" declaredType="rad in deg" start="1.3788101090755203"/>
    <Float64 name="valve[1].u" valueReference="9" description="command of the valve of axis 1 (Eq. 40: u = u_w + u_PID + u_ILC, clamped)" causality="output" variability="discrete" declaredType="V" start="5" initial="exact" min="0" max="10"/>
    <Float64 name="valve[2].u" valueReference="10" description="command of the valve of axis 2 (Eq. 40: u = u_w + u_PID + u_ILC, clamped)" causality="output" variability="discrete" declaredType="V" start="5" initial="exact" min="0" max="10"/>
    <Float64 name="valve[3].u" valueReference="11" description="command of the valve of axis 3 (Eq. 40: u = u_w + u_PID + u_ILC, clamped)" causality="output" variability="discrete" declaredType="V" start="5" initial="exact" min="0" max="10"/>
    <Float64 name="valve[4].u" valueReference="12" description="command of the valve of axis 4 (Eq. 40: u = u_w + u_PID + u_ILC, clamped)" causality="output" variability="discrete" declaredType="V" start="5" initial="exact" min="0" max="10"/>
    <Float64 name="reference[1].angle" valueReference="13" description="reference of joint 1 in use" causality="output" variability="discrete" declaredType="rad in deg"/>
    <Float64 name="reference[2].angle" valueReference="14" description="reference of joint 2 in use" causality="output" variability="discrete" declaredType="rad in deg"/>
    <Float64 name="reference[3].angle" valueReference="15" description="reference of joint 3 in use" causality="output" variability="discrete" declaredType="rad in deg"/>
    <Float64 name="reference[4].angle" valueReference="16" description="reference of joint 4 in use" causality="output" variability="discrete" declaredType="rad in deg"/>
    <Float64 name="error[1]" valueReference="17" description="tracking error of joint 1: reference - measured (Eq. 45)" causality="output" variability="discrete" declaredType="rad in deg" start="0" initial="exact"/>
    <Float64 name="error[2]" valueReference="18" description="tracking error of joint 2: reference - measured (Eq. 45)" causality="output" variability="discrete" declaredType="rad in deg" start="0" initial="exact"/>
    <Float64 name="error[3]" valueReference="19" description="tracking error of joint 3: reference - measured (Eq. 45)" causality="output" variability="discrete" declaredType="rad in deg" start="0" initial="exact"/>
    <Float64 name="error[4]" valueReference="20" description="tracking error of joint 4: reference - measured (Eq. 45)" causality="output" variability="discrete" declaredType="rad in deg" start="0" initial="exact"/>
    <Float64 name="feedforward[1]" valueReference="21" description="learned ILC feed-forward of axis 1 at this sample" causality="output" variability="discrete" declaredType="V" start="0" initial="exact"/>
    <Float64 name="feedforward[2]" valueReference="22" description="learned ILC feed-forward of axis 2 at this sample" causality="output" variability="discrete" declaredType="V" start="0" initial="exact"/>
    <Float64 name="feedforward[3]" valueReference="23" description="learned ILC feed-forward of axis 3 at this sample" causality="output" variability="discrete" declaredType="V" start="0" initial="exact"/>
    <Float64 name="feedforward[4]" valueReference="24" description="learned ILC feed-forward of axis 4 at this sample" causality="output" variability="discrete" declaredType="V" start="0" initial="exact"/>
    <Float64 name="rmse[1]" valueReference="25" description="RMSE of joint 1 over the last finished trial (0 before the first ends)" causality="output" variability="discrete" declaredType="rad in deg" start="0" initial="exact"/>
    <Float64 name="rmse[2]" valueReference="26" description="RMSE of joint 2 over the last finished trial (0 before the first ends)" causality="output" variability="discrete" declaredType="rad in deg" start="0" initial="exact"/>
    <Float64 name="rmse[3]" valueReference="27" description="RMSE of joint 3 over the last finished trial (0 before the first ends)" causality="output" variability="discrete" declaredType="rad in deg" start="0" initial="exact"/>
    <Float64 name="rmse[4]" valueReference="28" description="RMSE of joint 4 over the last finished trial (0 before the first ends)" causality="output" variability="discrete" declaredType="rad in deg" start="0" initial="exact"/>
    <Float64 name="lms[1].wp" valueReference="29" description="LMS-PID weight wp of axis 1 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[1].wi" valueReference="30" description="LMS-PID weight wi of axis 1 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[1].wd" valueReference="31" description="LMS-PID weight wd of axis 1 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[2].wp" valueReference="32" description="LMS-PID weight wp of axis 2 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[2].wi" valueReference="33" description="LMS-PID weight wi of axis 2 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[2].wd" valueReference="34" description="LMS-PID weight wd of axis 2 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[3].wp" valueReference="35" description="LMS-PID weight wp of axis 3 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[3].wi" valueReference="36" description="LMS-PID weight wi of axis 3 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[3].wd" valueReference="37" description="LMS-PID weight wd of axis 3 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[4].wp" valueReference="38" description="LMS-PID weight wp of axis 4 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[4].wi" valueReference="39" description="LMS-PID weight wi of axis 4 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Float64 name="lms[4].wd" valueReference="40" description="LMS-PID weight wd of axis 4 (Eq. 42; the fixed PID gain when the axis does not adapt)" causality="output" variability="discrete"/>
    <Int32 name="trial" valueReference="41" description="number of the trial (period of the reference) in progress, from 1" causality="output" variability="discrete" start="1" initial="exact"/>
    <String name="trajectory_file" valueReference="42" description="[S] CSV path (absolute, or relative to the FMU&apos;s resources/ folder) when trajectory = file" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Enumeration name="mode" valueReference="43" description="[S] controller: 1 = pid, 2 = lms_pid, 3 = ilc (Eq. 40; Eqs. 41-43; Eq. 46 on the PID)" causality="parameter" variability="fixed" declaredType="Mode" start="3"/>
    <Enumeration name="trajectory" valueReference="44" description="[S] reference: 1 = external, 2 = sine, 3 = rehabilitation_1, 4 = rehabilitation_2, 5 = file (rehabilitation 1: Table 7, rehabilitation 2: Table 8)" causality="parameter" variability="fixed" declaredType="Trajectory" start="3"/>
    <Float64 name="sample_period" valueReference="45" description="[S] communication step Ts at which the controller is stepped" causality="parameter" variability="fixed" declaredType="s" start="0.01" min="0.0001" max="1"/>
    <Float64 name="external.period" valueReference="46" description="[S] trial period when the reference is external (at most 1e7 samples of sample_period)" causality="parameter" variability="fixed" declaredType="s" start="30" min="0.001" max="100000"/>
    <Float64 name="axis[1].kp" valueReference="47" description="[E] proportional gain K_p of axis 1 (Eq. 40, Table 9)" causality="parameter" variability="tunable" declaredType="V/deg" start="1" min="0" max="100"/>
    <Float64 name="axis[1].ki" valueReference="48" description="[E] integral gain K_i of axis 1 (Eq. 40, Table 9)" causality="parameter" variability="tunable" declaredType="V/(deg.s)" start="0.05" min="0" max="1000"/>
    <Float64 name="axis[1].kd" valueReference="49" description="[P] derivative gain K_d of axis 1 (Eq. 40, Table 9); V/deg per sample, or V.s/deg when pid.derivative_per_sample = 0" causality="parameter" variability="tunable" declaredType="V/deg" start="0.0045" min="0" max="100"/>
    <Float64 name="axis[1].eta_p" valueReference="50" description="[P] LMS convergence factor of W_p, axis 1 (Table 5)" causality="parameter" variability="tunable" declaredType="V/deg3" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[1].eta_i" valueReference="51" description="[P] LMS convergence factor of W_i, axis 1 (Table 5)" causality="parameter" variability="tunable" declaredType="V/(deg3.s)" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[1].eta_d" valueReference="52" description="[P] LMS convergence factor of W_d, axis 1 (Table 5)" causality="parameter" variability="tunable" declaredType="V/deg3" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[1].learning_rate" valueReference="53" description="[P] ILC learning rate L of axis 1 (Eq. 46, Table 9)" causality="parameter" variability="tunable" declaredType="V/deg" start="0.2" min="0" max="10"/>
    <Boolean name="axis[1].lms_enabled" valueReference="54" description="[S] 1: axis 1 adapts its gains in LMS-PID mode; 0: it runs the fixed PID" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="axis[1].hold_angle" valueReference="55" description="[P] angle at which the sine trajectory holds axis 1 when it is not the sine axis; nominal posture for external references and IK seed for Cartesian files" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.19198621771937624" min="-0.08726646259971647" max="0.7853981633974483"/>
    <Float64 name="axis[2].kp" valueReference="56" description="[P] proportional gain K_p of axis 2 (Eq. 40, Table 9)" causality="parameter" variability="tunable" declaredType="V/deg" start="0.485" min="0" max="100"/>
    <Float64 name="axis[2].ki" valueReference="57" description="[P] integral gain K_i of axis 2 (Eq. 40, Table 9)" causality="parameter" variability="tunable" declaredType="V/(deg.s)" start="0.01" min="0" max="1000"/>
    <Float64 name="axis[2].kd" valueReference="58" description="[P] derivative gain K_d of axis 2 (Eq. 40, Table 9); V/deg per sample, or V.s/deg when pid.derivative_per_sample = 0" causality="parameter" variability="tunable" declaredType="V/deg" start="0.015" min="0" max="100"/>
    <Float64 name="axis[2].eta_p" valueReference="59" description="[P] LMS convergence factor of W_p, axis 2 (Table 5)" causality="parameter" variability="tunable" declaredType="V/deg3" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[2].eta_i" valueReference="60" description="[P] LMS convergence factor of W_i, axis 2 (Table 5)" causality="parameter" variability="tunable" declaredType="V/(deg3.s)" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[2].eta_d" valueReference="61" description="[P] LMS convergence factor of W_d, axis 2 (Table 5)" causality="parameter" variability="tunable" declaredType="V/deg3" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[2].learning_rate" valueReference="62" description="[P] ILC learning rate L of axis 2 (Eq. 46, Table 9)" causality="parameter" variability="tunable" declaredType="V/deg" start="0.1" min="0" max="10"/>
    <Boolean name="axis[2].lms_enabled" valueReference="63" description="[S] 1: axis 2 adapts its gains in LMS-PID mode; 0: it runs the fixed PID" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="axis[2].hold_angle" valueReference="64" description="[P] angle at which the sine trajectory holds axis 2 when it is not the sine axis; nominal posture for external references and IK seed for Cartesian files" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.5759586531581288" min="-0.17453292519943295" max="1.7453292519943295"/>
    <Float64 name="axis[3].kp" valueReference="65" description="[P] proportional gain K_p of axis 3 (Eq. 40, Table 9)" causality="parameter" variability="tunable" declaredType="V/deg" start="0.65" min="0" max="100"/>
    <Float64 name="axis[3].ki" valueReference="66" description="[P] integral gain K_i of axis 3 (Eq. 40, Table 9)" causality="parameter" variability="tunable" declaredType="V/(deg.s)" start="0.02" min="0" max="1000"/>
    <Float64 name="axis[3].kd" valueReference="67" description="[P] derivative gain K_d of axis 3 (Eq. 40, Table 9); V/deg per sample, or V.s/deg when pid.derivative_per_sample = 0" causality="parameter" variability="tunable" declaredType="V/deg" start="0.016" min="0" max="100"/>
    <Float64 name="axis[3].eta_p" valueReference="68" description="[P] LMS convergence factor of W_p, axis 3 (Table 5)" causality="parameter" variability="tunable" declaredType="V/deg3" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[3].eta_i" valueReference="69" description="[P] LMS convergence factor of W_i, axis 3 (Table 5)" causality="parameter" variability="tunable" declaredType="V/(deg3.s)" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[3].eta_d" valueReference="70" description="[P] LMS convergence factor of W_d, axis 3 (Table 5)" causality="parameter" variability="tunable" declaredType="V/deg3" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[3].learning_rate" valueReference="71" description="[P] ILC learning rate L of axis 3 (Eq. 46, Table 9)" causality="parameter" variability="tunable" declaredType="V/deg" start="0.2" min="0" max="10"/>
    <Boolean name="axis[3].lms_enabled" valueReference="72" description="[S] 1: axis 3 adapts its gains in LMS-PID mode; 0: it runs the fixed PID" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="axis[3].hold_angle" valueReference="73" description="[P] angle at which the sine trajectory holds axis 3 when it is not the sine axis; nominal posture for external references and IK seed for Cartesian files" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.30543261909900765" min="-0.17453292519943295" max="0.3490658503988659"/>
    <Float64 name="axis[4].kp" valueReference="74" description="[P] proportional gain K_p of axis 4 (Eq. 40, Table 9)" causality="parameter" variability="tunable" declaredType="V/deg" start="0.365" min="0" max="100"/>
    <Float64 name="axis[4].ki" valueReference="75" description="[P] integral gain K_i of axis 4 (Eq. 40, Table 9)" causality="parameter" variability="tunable" declaredType="V/(deg.s)" start="0.015" min="0" max="1000"/>
    <Float64 name="axis[4].kd" valueReference="76" description="[P] derivative gain K_d of axis 4 (Eq. 40, Table 9); V/deg per sample, or V.s/deg when pid.derivative_per_sample = 0" causality="parameter" variability="tunable" declaredType="V/deg" start="0.006" min="0" max="100"/>
    <Float64 name="axis[4].eta_p" valueReference="77" description="[P] LMS convergence factor of W_p, axis 4 (Table 5)" causality="parameter" variability="tunable" declaredType="V/deg3" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[4].eta_i" valueReference="78" description="[P] LMS convergence factor of W_i, axis 4 (Table 5)" causality="parameter" variability="tunable" declaredType="V/(deg3.s)" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[4].eta_d" valueReference="79" description="[P] LMS convergence factor of W_d, axis 4 (Table 5)" causality="parameter" variability="tunable" declaredType="V/deg3" start="0.000002" min="0" max="1"/>
    <Float64 name="axis[4].learning_rate" valueReference="80" description="[P] ILC learning rate L of axis 4 (Eq. 46, Table 9)" causality="parameter" variability="tunable" declaredType="V/deg" start="0.1" min="0" max="10"/>
    <Boolean name="axis[4].lms_enabled" valueReference="81" description="[S] 1: axis 4 adapts its gains in LMS-PID mode; 0: it runs the fixed PID" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="axis[4].hold_angle" valueReference="82" description="[P] angle at which the sine trajectory holds axis 4 when it is not the sine axis; nominal posture for external references and IK seed for Cartesian files" causality="parameter" variability="fixed" declaredType="rad in deg" start="1.3788101090755203" min="0" max="1.7453292519943295"/>
    <Boolean name="ilc.robust" valueReference="83" description="[S] 1: robust ILC u = Q[u + L e(t + lead)]; 0: P-type ILC of Eq. 46" causality="parameter" variability="tunable" start="true"/>
    <Int32 name="ilc.lead" valueReference="84" description="[S] phase lead of the robust ILC update, samples" causality="parameter" variability="tunable" start="10" min="0" max="1000"/>
    <Float64 name="ilc.q_cutoff" valueReference="85" description="[S] cut-off of the zero-phase Butterworth Q filter of the robust ILC (below 1/(2 Ts))" causality="parameter" variability="tunable" declaredType="Hz" start="2" min="0.01" max="500"/>
    <Int32 name="ilc.max_trials" valueReference="86" description="[S] learning updates after which the ILC feed-forward is frozen" causality="parameter" variability="tunable" start="20" min="0" max="1000000"/>
    <Float64 name="ilc.feedforward_limit" valueReference="87" description="[S] bound on the magnitude of the learned feed-forward" causality="parameter" variability="tunable" declaredType="V" start="5" min="0" max="10"/>
    <Float64 name="ilc.safeguard_tolerance" valueReference="88" description="[S] robust ILC: a trial whose RMSE exceeds the last accepted one by this fraction is rejected (feed-forward restored, that axis&apos;s L halved)" causality="parameter" variability="tunable" start="0.05" min="0" max="1000000"/>
    <Float64 name="valve.centre" valueReference="89" description="[P] u_w: valve voltage of the closed centre (Eqs. 40/41)" causality="parameter" variability="tunable" declaredType="V" start="5" min="0" max="10"/>
    <Float64 name="valve.u_min" valueReference="90" description="[F] lower clamp of the valve voltage" causality="parameter" variability="tunable" declaredType="V" start="0" min="0" max="10"/>
    <Float64 name="valve.u_max" valueReference="91" description="[F] upper clamp of the valve voltage" causality="parameter" variability="tunable" declaredType="V" start="10" min="0" max="10"/>
    <Boolean name="pid.derivative_per_sample" valueReference="92" description="[S] 1: derivative term is the per-sample difference e_k - e_(k-1); 0: (e_k - e_(k-1))/Ts" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="pid.derivative_cutoff" valueReference="93" description="[S] cut-off of the first-order low-pass on the derivative" causality="parameter" variability="tunable" declaredType="Hz" start="10" min="0.01" max="10000"/>
    <Float64 name="lms.w_max_p" valueReference="94" description="[S] upper box limit of the LMS weight W_p" causality="parameter" variability="tunable" declaredType="V/deg" start="2" min="0" max="100"/>
    <Float64 name="lms.w_max_i" valueReference="95" description="[S] upper box limit of the LMS weight W_i" causality="parameter" variability="tunable" declaredType="V/(deg.s)" start="1" min="0" max="1000"/>
    <Float64 name="lms.w_max_d" valueReference="96" description="[S] upper box limit of the LMS weight W_d" causality="parameter" variability="tunable" declaredType="V/deg" start="1" min="0" max="100"/>
    <Float64 name="lms.leakage" valueReference="97" description="[S] LMS leakage per sample: W &lt;- (1 - leakage) W + eta e X" causality="parameter" variability="tunable" start="0" min="0" max="1"/>
    <Int32 name="sine.axis" valueReference="98" description="[S] axis (1..4) moved by the sine trajectory" causality="parameter" variability="fixed" start="4" min="1" max="4"/>
    <Float64 name="sine.frequency" valueReference="99" description="[P] sine frequency (section 3.1: 0.066 Hz), rounded to a whole number of samples per period" causality="parameter" variability="fixed" declaredType="Hz" start="0.066" min="0.001" max="10"/>
    <Float64 name="sine.amplitude" valueReference="100" description="[S] sine amplitude: q = offset - amplitude cos(2 pi f t)" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.5235987755982988" min="0" max="3.141592653589793"/>
    <Float64 name="sine.offset" valueReference="101" description="[S] sine centre angle" causality="parameter" variability="fixed" declaredType="rad in deg" start="0.8726646259971648" min="-3.141592653589793" max="3.141592653589793"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <InitialUnknown valueReference="13" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="14" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="15" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="16" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="29" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="30" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="31" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="32" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="33" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="34" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="35" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="36" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="37" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="38" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="39" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
    <InitialUnknown valueReference="40" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101"/>
  </ModelStructure>
</fmiModelDescription>
