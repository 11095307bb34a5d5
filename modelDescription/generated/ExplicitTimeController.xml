<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ExplicitTimeController" guid="{6014f921-3723-6c72-df1f-bc1373baad63}" description="Explicit-time pose-feedback trajectory planner with dynamic-damping DLS and explicit-time terminal sliding-mode tracking controller (plus finite-time, predefined-time, proportional and conventional comparison laws) for the continuum free-floating space robot; Tang et al., Appl. Sci. 2025, 15, 2730" author="spacerobot developers" version="0.1.0" generationTool="fmu-build 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ExplicitTimeController" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <CoSimulation modelIdentifier="ExplicitTimeController" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N/m2">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="PlanMethod" description="Planner law">
      <Enumeration>
        <Item name="explicit_time" value="1" description="explicit-time (the paper&apos;s method)"/>
        <Item name="finite_time" value="2" description="finite-time"/>
        <Item name="proportional" value="3" description="proportional -K e"/>
        <Item name="dls_only" value="4" description="damped least squares feed-forward, no pose feedback"/>
        <Item name="predefined_time" value="5" description="predefined-time"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TrackMethod" description="Tracking law">
      <Enumeration>
        <Item name="off" value="0" description="no torque"/>
        <Item name="explicit_time" value="1" description="explicit-time terminal sliding mode (the paper&apos;s method)"/>
        <Item name="predefined_time" value="2" description="predefined-time sliding mode"/>
        <Item name="finite_time" value="3" description="finite-time sliding mode"/>
        <Item name="conventional" value="4" description="conventional sliding mode, linear surface"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Delay" description="Handling of a measurement one sample late">
      <Enumeration>
        <Item name="off" value="1" description="inputs taken as they are"/>
        <Item name="on" value="2" description="the state always predicted one sample ahead of the last sample"/>
        <Item name="auto" value="3" description="predicted when tau is read before new measured inputs"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ModelStart" description="Start of the planner&apos;s own model">
      <Enumeration>
        <Item name="q_start" value="1" description="at plan.q_start"/>
        <Item name="measured" value="2" description="at the angles measured at the first sample"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Coords" description="Joint coordinates">
      <Enumeration>
        <Item name="paper" value="1" description="the paper&apos;s q = [phi1, theta1, ..., phi3, theta3]"/>
        <Item name="bending" value="2" description="bending coordinates x = [a1, b1, ..., a3, b3], (a, b) = theta (cos phi, sin phi)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Messages of calls that return an error status, fmi2Error or fmi3Error (always logged)"/>
    <Category name="logStatusWarning" description="Messages of calls that return a warning or discard status (fmi2Warning, fmi2Discard, fmi3Warning, fmi3Discard)"/>
    <Category name="logEvents" description="Noteworthy model events (initialization, one summary of the run at terminate)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logIntegrator" description="Integrator statistics of each communication step, one line per step (internal steps taken and rejected)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="15" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="Measured joint angles [phi1, theta1, ..., theta3]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="Measured joint angles [phi1, theta1, ..., theta3]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="Measured joint angles [phi1, theta1, ..., theta3]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="Measured joint angles [phi1, theta1, ..., theta3]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="Measured joint angles [phi1, theta1, ..., theta3]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="Measured joint angles [phi1, theta1, ..., theta3]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="6" description="Measured joint rates" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="7" description="Measured joint rates" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="8" description="Measured joint rates" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="9" description="Measured joint rates" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="10" description="Measured joint rates" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="11" description="Measured joint rates" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.r[1]" valueReference="12" description="Measured base centre of mass" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.r[2]" valueReference="13" description="Measured base centre of mass" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.r[3]" valueReference="14" description="Measured base centre of mass" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.quat[1]" valueReference="15" description="Measured base attitude quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="base.quat[2]" valueReference="16" description="Measured base attitude quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.quat[3]" valueReference="17" description="Measured base attitude quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.quat[4]" valueReference="18" description="Measured base attitude quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v[1]" valueReference="19" description="Measured base velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v[2]" valueReference="20" description="Measured base velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v[3]" valueReference="21" description="Measured base velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.w[1]" valueReference="22" description="Measured base angular velocity, inertial frame" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.w[2]" valueReference="23" description="Measured base angular velocity, inertial frame" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.w[3]" valueReference="24" description="Measured base angular velocity, inertial frame" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.r[1]" valueReference="25" description="Measured end-effector position" causality="input" variability="continuous">
      <Real unit="m" start="1.0308802953472922"/>
    </ScalarVariable>
    <ScalarVariable name="ee.r[2]" valueReference="26" description="Measured end-effector position" causality="input" variability="continuous">
      <Real unit="m" start="0.7010606048254118"/>
    </ScalarVariable>
    <ScalarVariable name="ee.r[3]" valueReference="27" description="Measured end-effector position" causality="input" variability="continuous">
      <Real unit="m" start="0.8799480390600224"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[1]" valueReference="28" description="Measured end-effector attitude quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.36235775447667345"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[2]" valueReference="29" description="Measured end-effector attitude quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="-0.6686039152750138"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[3]" valueReference="30" description="Measured end-effector attitude quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.6493578845671661"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[4]" valueReference="31" description="Measured end-effector attitude quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="-0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="32" description="Joint force command, conjugate to q (tau.coords = paper) or to the bending coordinates x (tau.coords = bending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="33" description="Joint force command, conjugate to q (tau.coords = paper) or to the bending coordinates x (tau.coords = bending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="34" description="Joint force command, conjugate to q (tau.coords = paper) or to the bending coordinates x (tau.coords = bending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="35" description="Joint force command, conjugate to q (tau.coords = paper) or to the bending coordinates x (tau.coords = bending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="36" description="Joint force command, conjugate to q (tau.coords = paper) or to the bending coordinates x (tau.coords = bending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="37" description="Joint force command, conjugate to q (tau.coords = paper) or to the bending coordinates x (tau.coords = bending)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[1]" valueReference="38" description="Planned joint angles" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[2]" valueReference="39" description="Planned joint angles" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[3]" valueReference="40" description="Planned joint angles" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[4]" valueReference="41" description="Planned joint angles" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[5]" valueReference="42" description="Planned joint angles" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[6]" valueReference="43" description="Planned joint angles" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[1]" valueReference="44" description="Planned joint rates (eq. 61)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[2]" valueReference="45" description="Planned joint rates (eq. 61)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[3]" valueReference="46" description="Planned joint rates (eq. 61)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[4]" valueReference="47" description="Planned joint rates (eq. 61)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[5]" valueReference="48" description="Planned joint rates (eq. 61)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd_d[6]" valueReference="49" description="Planned joint rates (eq. 61)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[1]" valueReference="50" description="Planned joint accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[2]" valueReference="51" description="Planned joint accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[3]" valueReference="52" description="Planned joint accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[4]" valueReference="53" description="Planned joint accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[5]" valueReference="54" description="Planned joint accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd_d[6]" valueReference="55" description="Planned joint accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ee_d.r[1]" valueReference="56" description="Desired end-effector position at this time" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_d.r[2]" valueReference="57" description="Desired end-effector position at this time" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_d.r[3]" valueReference="58" description="Desired end-effector position at this time" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee_d.quat[1]" valueReference="59" description="Desired end-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ee_d.quat[2]" valueReference="60" description="Desired end-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ee_d.quat[3]" valueReference="61" description="Desired end-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ee_d.quat[4]" valueReference="62" description="Desired end-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_pose[1]" valueReference="63" description="Planner pose error [p - p_d (m); sigma (MRP of q_d^-1 q)]" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_pose[2]" valueReference="64" description="Planner pose error [p - p_d (m); sigma (MRP of q_d^-1 q)]" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_pose[3]" valueReference="65" description="Planner pose error [p - p_d (m); sigma (MRP of q_d^-1 q)]" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_pose[4]" valueReference="66" description="Planner pose error [p - p_d (m); sigma (MRP of q_d^-1 q)]" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_pose[5]" valueReference="67" description="Planner pose error [p - p_d (m); sigma (MRP of q_d^-1 q)]" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="e_pose[6]" valueReference="68" description="Planner pose error [p - p_d (m); sigma (MRP of q_d^-1 q)]" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="s[1]" valueReference="69" description="Tracking controller&apos;s sliding variable" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="s[2]" valueReference="70" description="Tracking controller&apos;s sliding variable" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="s[3]" valueReference="71" description="Tracking controller&apos;s sliding variable" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="s[4]" valueReference="72" description="Tracking controller&apos;s sliding variable" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="s[5]" valueReference="73" description="Tracking controller&apos;s sliding variable" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="s[6]" valueReference="74" description="Tracking controller&apos;s sliding variable" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="err.pos" valueReference="75" description="End-effector position error ||p - p_d||" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="err.att" valueReference="76" description="End-effector attitude error angle 4 atan ||sigma||" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="base.m" valueReference="77" description="Base mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="240"/>
    </ScalarVariable>
    <ScalarVariable name="base.I[1]" valueReference="78" description="Principal inertia of the base about its centre of mass, base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="104.97"/>
    </ScalarVariable>
    <ScalarVariable name="base.I[2]" valueReference="79" description="Principal inertia of the base about its centre of mass, base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="34.97"/>
    </ScalarVariable>
    <ScalarVariable name="base.I[3]" valueReference="80" description="Principal inertia of the base about its centre of mass, base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="103.34"/>
    </ScalarVariable>
    <ScalarVariable name="base.b[1]" valueReference="81" description="Arm mount point in the base frame, from the base centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="base.b[2]" valueReference="82" description="Arm mount point in the base frame, from the base centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.b[3]" valueReference="83" description="Arm mount point in the base frame, from the base centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="seg.l" valueReference="84" description="Length of each of the 3 segments" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="rod.rho" valueReference="85" description="Elastic rod density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="4510"/>
    </ScalarVariable>
    <ScalarVariable name="rod.E" valueReference="86" description="Elastic rod Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m2" min="0" start="1.05e11"/>
    </ScalarVariable>
    <ScalarVariable name="rod.A" valueReference="87" description="Elastic rod cross-section area (Table 1 prints 0.07; 7.07e-4 is consistent with Ixx and Ir)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" start="0.000707"/>
    </ScalarVariable>
    <ScalarVariable name="rod.Ixx" valueReference="88" description="Elastic rod area moment of inertia; bending stiffness E Ixx / l per segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="0" start="3.98e-8"/>
    </ScalarVariable>
    <ScalarVariable name="rod.Ir[1]" valueReference="89" description="Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="3.23e-5"/>
    </ScalarVariable>
    <ScalarVariable name="rod.Ir[2]" valueReference="90" description="Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="3.23e-5"/>
    </ScalarVariable>
    <ScalarVariable name="rod.Ir[3]" valueReference="91" description="Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1.61e-5"/>
    </ScalarVariable>
    <ScalarVariable name="rod.n" valueReference="92" description="Rod elements per segment, at s = (j + 1/2)/rod.n" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="disc.m" valueReference="93" description="Mass of one support disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.117"/>
    </ScalarVariable>
    <ScalarVariable name="disc.I[1]" valueReference="94" description="Principal inertia of one support disc (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="5.42e-5"/>
    </ScalarVariable>
    <ScalarVariable name="disc.I[2]" valueReference="95" description="Principal inertia of one support disc (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="5.42e-5"/>
    </ScalarVariable>
    <ScalarVariable name="disc.I[3]" valueReference="96" description="Principal inertia of one support disc (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0001064"/>
    </ScalarVariable>
    <ScalarVariable name="disc.n" valueReference="97" description="Support discs per segment, at s = j/disc.n" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="theta_reg" valueReference="98" description="Regularization of the phi joint force near a straight segment: mapped as tau_phi*theta/(theta^2 + theta_reg^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="task.r_goal[1]" valueReference="99" description="Goal end-effector position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="task.r_goal[2]" valueReference="100" description="Goal end-effector position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.48"/>
    </ScalarVariable>
    <ScalarVariable name="task.r_goal[3]" valueReference="101" description="Goal end-effector position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.38"/>
    </ScalarVariable>
    <ScalarVariable name="task.quat_goal[1]" valueReference="102" description="Goal end-effector attitude (w, x, y, z), normalized at initialization" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.22"/>
    </ScalarVariable>
    <ScalarVariable name="task.quat_goal[2]" valueReference="103" description="Goal end-effector attitude (w, x, y, z), normalized at initialization" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.67"/>
    </ScalarVariable>
    <ScalarVariable name="task.quat_goal[3]" valueReference="104" description="Goal end-effector attitude (w, x, y, z), normalized at initialization" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.71"/>
    </ScalarVariable>
    <ScalarVariable name="task.quat_goal[4]" valueReference="105" description="Goal end-effector attitude (w, x, y, z), normalized at initialization" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="task.t0" valueReference="106" description="Start of the task, measured from the experiment&apos;s start time: the task starts at startTime + task.t0 (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="task.T" valueReference="107" description="Duration of the task" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="task.accel_frac" valueReference="108" description="Fraction of task.T of each acceleration phase (trapezoidal profiles)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="plan.q_start[1]" valueReference="109" description="Joint angles the desired task starts from (the paper&apos;s expected initial state)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="plan.q_start[2]" valueReference="110" description="Joint angles the desired task starts from (the paper&apos;s expected initial state)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="plan.q_start[3]" valueReference="111" description="Joint angles the desired task starts from (the paper&apos;s expected initial state)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="plan.q_start[4]" valueReference="112" description="Joint angles the desired task starts from (the paper&apos;s expected initial state)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="plan.q_start[5]" valueReference="113" description="Joint angles the desired task starts from (the paper&apos;s expected initial state)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="plan.q_start[6]" valueReference="114" description="Joint angles the desired task starts from (the paper&apos;s expected initial state)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="plan.method" valueReference="115" description="Planner law: 1 explicit-time, 2 finite-time, 3 proportional, 4 DLS only, 5 predefined-time" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PlanMethod" min="1" max="5" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="plan.feedback" valueReference="116" description="Pose feedback: false the planner&apos;s own kinematic model (Section 7.1), true the measured end-effector pose (Section 7.3)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="plan.Tp" valueReference="117" description="Explicit-time / predefined-time planning horizon T_p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="plan.m" valueReference="118" description="Explicit-time exponent m, 0 &lt; m &lt; 1/2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="plan.ec" valueReference="119" description="Explicit-time error bound e_c" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="plan.K" valueReference="120" description="Proportional planner gain K (1/s)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="plan.c" valueReference="121" description="Finite-time planner gain c" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="plan.alpha" valueReference="122" description="Finite-time planner exponent alpha, 1/2 &lt; alpha &lt; 1" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="1" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="plan.p" valueReference="123" description="Predefined-time planner exponent p, 0 &lt; p &lt; 1" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="plan.lambda_max" valueReference="124" description="Largest damping of the damped least squares" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="plan.eps" valueReference="125" description="Singular-value threshold below which damping acts (the paper gives none)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="plan.h_max" valueReference="126" description="Largest internal explicit Euler step of the planner&apos;s own model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.method" valueReference="127" description="Tracking law: 0 off, 1 explicit-time SMC, 2 predefined-time SMC, 3 finite-time SMC, 4 conventional SMC" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TrackMethod" min="0" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.zoh_comp" valueReference="128" description="Held-step correction for an accurately integrated plant: add the spring change expected over the held sample period, K (Ts/2) thetadot, to the bending torques, with thetadot and the law&apos;s rate error taken as means over the previous period, (q_k - q_{k-1})/Ts (sampled rates at the first sample); false for the paper&apos;s Euler scheme" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.Ts" valueReference="129" description="Sample period: the controller samples its inputs and computes its outputs at startTime + k Ts only (k an integer; a communication point within 1e-3 Ts of one is that instant) and holds them in between" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.Tc" valueReference="130" description="Explicit-time / predefined-time tracking horizon T_c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.m" valueReference="131" description="Explicit-time tracking exponent m, 0 &lt; m &lt; 1/2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.5" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.esc" valueReference="132" description="Explicit-time joint error bound e_sc" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.sc" valueReference="133" description="Explicit-time sliding variable bound s_c" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.p" valueReference="134" description="Predefined-time tracking exponent p" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.beta" valueReference="135" description="Finite-time surface gain beta" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.g" valueReference="136" description="Finite-time exponent g" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.rho" valueReference="137" description="Finite-time reaching gain rho" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.lambda" valueReference="138" description="Conventional sliding surface slope lambda (1/s)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.k" valueReference="139" description="Robust gain k of k sat(s/phi), an acceleration (k &gt; |D|)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" min="0" start="45"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.phi" valueReference="140" description="Boundary layer phi of sat(s/phi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.delta" valueReference="141" description="Floor of |e| in the |e|^-m factors" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.u_max" valueReference="142" description="Elementwise torque saturation (0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contract.geometry" valueReference="143" description="Parameter contract: fingerprint of the geometry parameters seg.l, base.b, rod.n, disc.n (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contract.inertia" valueReference="144" description="Parameter contract: fingerprint of the masses and inertias parameters base.m, base.I, rod.rho, rod.A, rod.Ir, disc.m, disc.I (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contract.stiffness" valueReference="145" description="Parameter contract: fingerprint of the rod stiffness parameters rod.E, rod.Ixx (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contract.theta_reg" valueReference="146" description="Parameter contract: fingerprint of the joint force input parameters theta_reg, tau.coords (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contract.integrator" valueReference="147" description="Parameter contract: the plant&apos;s integrator class, 1 explicit Euler (solver = 1, needs ctrl.zoh_comp = false), 2 accurate (solver = 2, 3, 4), 3 integrated by the host (Model Exchange), 0 = not checked; the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.check_params" valueReference="148" description="Check the parameter contract at every step (fmi2DoStep, fmi3DoStep): a connected contract.* input (non-zero) that differs from this controller&apos;s own fingerprint, or a plant integrating with explicit Euler under ctrl.zoh_comp = true, is an error; false for deliberate model-error studies" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.delay" valueReference="149" description="Measurement one sample late (a Jacobi-order master reads tau before it sets the measured inputs): off takes the inputs as they are; on always predicts the state at the sample instant from the last sample, the robot model and the torque held since; auto predicts when tau is read and no measured input was set since the last step. Ignored under Model Exchange: the event iteration at each sample instant gives the inputs of that instant, there is nothing to predict" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Delay" min="1" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="plan.model_start" valueReference="150" description="Where the planner&apos;s own model starts with plan.feedback = 0: q_start at plan.q_start (the expected state the task starts from: no planning error, Section 7.2), measured at the angles of the first sample (a start away from plan.q_start is an initial pose error, Section 7.1); with plan.feedback = 1 always measured" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ModelStart" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="plan.coords" valueReference="151" description="Coordinates the planner integrates the joint path in: paper q = [phi1, theta1, ...] (the paper&apos;s; phi is singular where a segment is straight) or bending x = [a1, b1, ...], (a, b) = theta (cos phi, sin phi) (smooth through straight; needs ctrl.coords = bending)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Coords" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ctrl.coords" valueReference="152" description="Coordinates the tracking law acts in: paper (on q - q_d, the paper&apos;s; bending coordinates blended in near straight) or bending (on x - x_d with the same gains and bounds; the force f_x conjugate to x sent as tau = (dx/dq)^T f_x, or as f_x itself with tau.coords = bending)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Coords" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[1]" valueReference="153" description="Planned bending coordinates [a1, b1, ..., b3], (a, b) = theta (cos phi, sin phi)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[2]" valueReference="154" description="Planned bending coordinates [a1, b1, ..., b3], (a, b) = theta (cos phi, sin phi)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[3]" valueReference="155" description="Planned bending coordinates [a1, b1, ..., b3], (a, b) = theta (cos phi, sin phi)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[4]" valueReference="156" description="Planned bending coordinates [a1, b1, ..., b3], (a, b) = theta (cos phi, sin phi)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[5]" valueReference="157" description="Planned bending coordinates [a1, b1, ..., b3], (a, b) = theta (cos phi, sin phi)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="x_d[6]" valueReference="158" description="Planned bending coordinates [a1, b1, ..., b3], (a, b) = theta (cos phi, sin phi)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="xd_d[1]" valueReference="159" description="Planned bending-coordinate rates" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="xd_d[2]" valueReference="160" description="Planned bending-coordinate rates" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="xd_d[3]" valueReference="161" description="Planned bending-coordinate rates" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="xd_d[4]" valueReference="162" description="Planned bending-coordinate rates" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="xd_d[5]" valueReference="163" description="Planned bending-coordinate rates" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="xd_d[6]" valueReference="164" description="Planned bending-coordinate rates" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="xdd_d[1]" valueReference="165" description="Planned bending-coordinate accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="xdd_d[2]" valueReference="166" description="Planned bending-coordinate accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="xdd_d[3]" valueReference="167" description="Planned bending-coordinate accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="xdd_d[4]" valueReference="168" description="Planned bending-coordinate accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="xdd_d[5]" valueReference="169" description="Planned bending-coordinate accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="xdd_d[6]" valueReference="170" description="Planned bending-coordinate accelerations" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tau_fb[1]" valueReference="171" description="Feedback part of tau: tau minus the model feed-forward B + A qdd_d (the law in ctrl.coords, the force in tau.coords), before the held-step correction and ctrl.u_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_fb[2]" valueReference="172" description="Feedback part of tau: tau minus the model feed-forward B + A qdd_d (the law in ctrl.coords, the force in tau.coords), before the held-step correction and ctrl.u_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_fb[3]" valueReference="173" description="Feedback part of tau: tau minus the model feed-forward B + A qdd_d (the law in ctrl.coords, the force in tau.coords), before the held-step correction and ctrl.u_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_fb[4]" valueReference="174" description="Feedback part of tau: tau minus the model feed-forward B + A qdd_d (the law in ctrl.coords, the force in tau.coords), before the held-step correction and ctrl.u_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_fb[5]" valueReference="175" description="Feedback part of tau: tau minus the model feed-forward B + A qdd_d (the law in ctrl.coords, the force in tau.coords), before the held-step correction and ctrl.u_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_fb[6]" valueReference="176" description="Feedback part of tau: tau minus the model feed-forward B + A qdd_d (the law in ctrl.coords, the force in tau.coords), before the held-step correction and ctrl.u_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="plan.sigma_min" valueReference="177" description="Smallest singular value of the planner&apos;s Jacobian where it is below plan.eps (the damping acts there); plan.eps where every singular value is at or above it (not computed there)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tau.coords" valueReference="178" description="Coordinates the joint force tau is conjugate to: paper q = [phi1, theta1, ...] (the phi force mapped as tau_phi*theta/(theta^2 + theta_reg^2), so no force across the bending plane passes where a segment is straight) or bending x = [a1, b1, ...], (a, b) = theta (cos phi, sin phi) (applied as it is; needs the controller&apos;s ctrl.coords = bending); the same value in both FMUs" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Coords" min="1" max="2" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="46" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="47" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="48" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="49" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="50" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="51" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="52" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="53" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="54" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="55" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="56" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="65" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="66" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="67" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="68" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="69" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 26 27 28 29 30 31 32"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 26 27 28 29 30 31 32"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 26 27 28 29 30 31 32"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 26 27 28 29 30 31 32"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 26 27 28 29 30 31 32"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 26 27 28 29 30 31 32"/>
      <Unknown index="76" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="77" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="154" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="155" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="156" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="157" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="158" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="159" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="160" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="161" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="162" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="163" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="164" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="165" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="166" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="167" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="168" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="169" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="170" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="171" dependencies="26 27 28 29 30 31 32"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32"/>
      <Unknown index="178" dependencies="26 27 28 29 30 31 32"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 151 152 153 179"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 13 14 15 16 17 18 19 26 27 28 29 30 31 32 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 151 152"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
