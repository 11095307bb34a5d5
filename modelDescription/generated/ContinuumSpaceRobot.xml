<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ContinuumSpaceRobot" guid="{1687d03a-b303-963a-9192-e81dafdc9855}" description="Free-floating satellite with a three-segment cable-driven continuum arm (piecewise constant curvature, Lagrangian dynamics, free base with momentum conservation); Tang et al., Appl. Sci. 2025, 15, 2730" author="spacerobot developers" version="0.1.0" generationTool="fmu-build 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ContinuumSpaceRobot" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ContinuumSpaceRobot" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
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
    <Unit name="kg.m/s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2/s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <SimpleType name="Solver" description="Integrator of the plant">
      <Enumeration>
        <Item name="euler" value="1" description="explicit Euler (the paper&apos;s ode1)"/>
        <Item name="rk4" value="2" description="classic Runge-Kutta 4"/>
        <Item name="dormand_prince" value="3" description="adaptive Dormand-Prince 5(4)"/>
        <Item name="modal" value="4" description="modal collocation with error control"/>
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
  <DefaultExperiment startTime="0" stopTime="15" tolerance="1e-5" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="tau[1]" valueReference="0" description="Generalized joint forces conjugate to q = [phi1, theta1, ..., theta3] (tau.coords = paper) or to the bending coordinates x (tau.coords = bending); the start values hold the default start pose at rest in q" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="1" description="Generalized joint forces conjugate to q = [phi1, theta1, ..., theta3] (tau.coords = paper) or to the bending coordinates x (tau.coords = bending); the start values hold the default start pose at rest in q" causality="input" variability="continuous">
      <Real unit="N.m" start="7429.333333333333"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="2" description="Generalized joint forces conjugate to q = [phi1, theta1, ..., theta3] (tau.coords = paper) or to the bending coordinates x (tau.coords = bending); the start values hold the default start pose at rest in q" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="3" description="Generalized joint forces conjugate to q = [phi1, theta1, ..., theta3] (tau.coords = paper) or to the bending coordinates x (tau.coords = bending); the start values hold the default start pose at rest in q" causality="input" variability="continuous">
      <Real unit="N.m" start="7429.333333333333"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="4" description="Generalized joint forces conjugate to q = [phi1, theta1, ..., theta3] (tau.coords = paper) or to the bending coordinates x (tau.coords = bending); the start values hold the default start pose at rest in q" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="5" description="Generalized joint forces conjugate to q = [phi1, theta1, ..., theta3] (tau.coords = paper) or to the bending coordinates x (tau.coords = bending); the start values hold the default start pose at rest in q" causality="input" variability="continuous">
      <Real unit="N.m" start="7429.333333333333"/>
    </ScalarVariable>
    <ScalarVariable name="d[1]" valueReference="6" description="Joint-acceleration disturbance, enters as the internal joint force A(q) d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d[2]" valueReference="7" description="Joint-acceleration disturbance, enters as the internal joint force A(q) d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d[3]" valueReference="8" description="Joint-acceleration disturbance, enters as the internal joint force A(q) d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d[4]" valueReference="9" description="Joint-acceleration disturbance, enters as the internal joint force A(q) d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d[5]" valueReference="10" description="Joint-acceleration disturbance, enters as the internal joint force A(q) d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="d[6]" valueReference="11" description="Joint-acceleration disturbance, enters as the internal joint force A(q) d" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="12" description="Joint angles [phi1, theta1, phi2, theta2, phi3, theta3]; theta &gt;= 0, phi unwrapped" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="13" description="Joint angles [phi1, theta1, phi2, theta2, phi3, theta3]; theta &gt;= 0, phi unwrapped" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="14" description="Joint angles [phi1, theta1, phi2, theta2, phi3, theta3]; theta &gt;= 0, phi unwrapped" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="15" description="Joint angles [phi1, theta1, phi2, theta2, phi3, theta3]; theta &gt;= 0, phi unwrapped" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="16" description="Joint angles [phi1, theta1, phi2, theta2, phi3, theta3]; theta &gt;= 0, phi unwrapped" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="17" description="Joint angles [phi1, theta1, phi2, theta2, phi3, theta3]; theta &gt;= 0, phi unwrapped" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="qd[1]" valueReference="18" description="Joint rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[2]" valueReference="19" description="Joint rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[3]" valueReference="20" description="Joint rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[4]" valueReference="21" description="Joint rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[5]" valueReference="22" description="Joint rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qd[6]" valueReference="23" description="Joint rates" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[1]" valueReference="24" description="Joint accelerations from the forward dynamics under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[2]" valueReference="25" description="Joint accelerations from the forward dynamics under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[3]" valueReference="26" description="Joint accelerations from the forward dynamics under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[4]" valueReference="27" description="Joint accelerations from the forward dynamics under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[5]" valueReference="28" description="Joint accelerations from the forward dynamics under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="qdd[6]" valueReference="29" description="Joint accelerations from the forward dynamics under the current inputs" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="base.r[1]" valueReference="30" description="Base centre of mass, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.r[2]" valueReference="31" description="Base centre of mass, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.r[3]" valueReference="32" description="Base centre of mass, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.quat[1]" valueReference="33" description="Base attitude quaternion (w, x, y, z), body to inertial, w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="base.quat[2]" valueReference="34" description="Base attitude quaternion (w, x, y, z), body to inertial, w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="base.quat[3]" valueReference="35" description="Base attitude quaternion (w, x, y, z), body to inertial, w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="base.quat[4]" valueReference="36" description="Base attitude quaternion (w, x, y, z), body to inertial, w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="base.euler[1]" valueReference="37" description="Base 3-2-1 Euler angles [phi0, theta0, psi0], R0 = Rz(psi0) Ry(theta0) Rx(phi0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="base.euler[2]" valueReference="38" description="Base 3-2-1 Euler angles [phi0, theta0, psi0], R0 = Rz(psi0) Ry(theta0) Rx(phi0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="base.euler[3]" valueReference="39" description="Base 3-2-1 Euler angles [phi0, theta0, psi0], R0 = Rz(psi0) Ry(theta0) Rx(phi0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="base.v[1]" valueReference="40" description="Velocity of the base centre of mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.v[2]" valueReference="41" description="Velocity of the base centre of mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.v[3]" valueReference="42" description="Velocity of the base centre of mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.w[1]" valueReference="43" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.w[2]" valueReference="44" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="base.w[3]" valueReference="45" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.r[1]" valueReference="46" description="End-effector position (tip of segment 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.r[2]" valueReference="47" description="End-effector position (tip of segment 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.r[3]" valueReference="48" description="End-effector position (tip of segment 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[1]" valueReference="49" description="End-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[2]" valueReference="50" description="End-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[3]" valueReference="51" description="End-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ee.quat[4]" valueReference="52" description="End-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[1]" valueReference="53" description="End-effector linear velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[2]" valueReference="54" description="End-effector linear velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.v[3]" valueReference="55" description="End-effector linear velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[1]" valueReference="56" description="End-effector angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[2]" valueReference="57" description="End-effector angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="ee.w[3]" valueReference="58" description="End-effector angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="P[1]" valueReference="59" description="Total linear momentum" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="P[2]" valueReference="60" description="Total linear momentum" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="P[3]" valueReference="61" description="Total linear momentum" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="L[1]" valueReference="62" description="Total angular momentum about the inertial origin" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="L[2]" valueReference="63" description="Total angular momentum about the inertial origin" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="L[3]" valueReference="64" description="Total angular momentum about the inertial origin" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="com[1]" valueReference="65" description="System centre of mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="com[2]" valueReference="66" description="System centre of mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="com[3]" valueReference="67" description="System centre of mass" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="K" valueReference="68" description="Kinetic energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="U" valueReference="69" description="Elastic potential energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="base.m" valueReference="70" description="Base mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="240"/>
    </ScalarVariable>
    <ScalarVariable name="base.I[1]" valueReference="71" description="Principal inertia of the base about its centre of mass, base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="104.97"/>
    </ScalarVariable>
    <ScalarVariable name="base.I[2]" valueReference="72" description="Principal inertia of the base about its centre of mass, base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="34.97"/>
    </ScalarVariable>
    <ScalarVariable name="base.I[3]" valueReference="73" description="Principal inertia of the base about its centre of mass, base frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="103.34"/>
    </ScalarVariable>
    <ScalarVariable name="base.b[1]" valueReference="74" description="Arm mount point in the base frame, from the base centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="base.b[2]" valueReference="75" description="Arm mount point in the base frame, from the base centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.b[3]" valueReference="76" description="Arm mount point in the base frame, from the base centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="seg.l" valueReference="77" description="Length of each of the 3 segments" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="rod.rho" valueReference="78" description="Elastic rod density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0" start="4510"/>
    </ScalarVariable>
    <ScalarVariable name="rod.E" valueReference="79" description="Elastic rod Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m2" min="0" start="1.05e11"/>
    </ScalarVariable>
    <ScalarVariable name="rod.A" valueReference="80" description="Elastic rod cross-section area (Table 1 prints 0.07; 7.07e-4 is consistent with Ixx and Ir)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0" start="0.000707"/>
    </ScalarVariable>
    <ScalarVariable name="rod.Ixx" valueReference="81" description="Elastic rod area moment of inertia; bending stiffness E Ixx / l per segment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4" min="0" start="3.98e-8"/>
    </ScalarVariable>
    <ScalarVariable name="rod.Ir[1]" valueReference="82" description="Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="3.23e-5"/>
    </ScalarVariable>
    <ScalarVariable name="rod.Ir[2]" valueReference="83" description="Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="3.23e-5"/>
    </ScalarVariable>
    <ScalarVariable name="rod.Ir[3]" valueReference="84" description="Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="1.61e-5"/>
    </ScalarVariable>
    <ScalarVariable name="rod.n" valueReference="85" description="Rod elements per segment, at s = (j + 1/2)/rod.n" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="disc.m" valueReference="86" description="Mass of one support disc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.117"/>
    </ScalarVariable>
    <ScalarVariable name="disc.I[1]" valueReference="87" description="Principal inertia of one support disc (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="5.42e-5"/>
    </ScalarVariable>
    <ScalarVariable name="disc.I[2]" valueReference="88" description="Principal inertia of one support disc (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="5.42e-5"/>
    </ScalarVariable>
    <ScalarVariable name="disc.I[3]" valueReference="89" description="Principal inertia of one support disc (z along the backbone)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0" start="0.0001064"/>
    </ScalarVariable>
    <ScalarVariable name="disc.n" valueReference="90" description="Support discs per segment, at s = j/disc.n" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="100" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="theta_reg" valueReference="91" description="Regularization of the phi joint force near a straight segment: mapped as tau_phi*theta/(theta^2 + theta_reg^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[1]" valueReference="92" description="Initial joint angles (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[2]" valueReference="93" description="Initial joint angles (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[3]" valueReference="94" description="Initial joint angles (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[4]" valueReference="95" description="Initial joint angles (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[5]" valueReference="96" description="Initial joint angles (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q_start[6]" valueReference="97" description="Initial joint angles (Table 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[1]" valueReference="98" description="Initial joint rates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[2]" valueReference="99" description="Initial joint rates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[3]" valueReference="100" description="Initial joint rates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[4]" valueReference="101" description="Initial joint rates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[5]" valueReference="102" description="Initial joint rates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="qd_start[6]" valueReference="103" description="Initial joint rates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.r_start[1]" valueReference="104" description="Initial base position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.r_start[2]" valueReference="105" description="Initial base position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.r_start[3]" valueReference="106" description="Initial base position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.euler_start[1]" valueReference="107" description="Initial base 3-2-1 Euler angles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.euler_start[2]" valueReference="108" description="Initial base 3-2-1 Euler angles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.euler_start[3]" valueReference="109" description="Initial base 3-2-1 Euler angles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v_start[1]" valueReference="110" description="Initial base velocity (used when zero_momentum = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v_start[2]" valueReference="111" description="Initial base velocity (used when zero_momentum = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.v_start[3]" valueReference="112" description="Initial base velocity (used when zero_momentum = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.w_start[1]" valueReference="113" description="Initial base angular velocity (used when zero_momentum = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.w_start[2]" valueReference="114" description="Initial base angular velocity (used when zero_momentum = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="base.w_start[3]" valueReference="115" description="Initial base angular velocity (used when zero_momentum = false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="zero_momentum" valueReference="116" description="Choose the initial base velocity so that the total momentum is zero" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="117" description="Integrator: 1 explicit Euler (paper&apos;s ode1), 2 classic RK4, 3 adaptive Dormand-Prince 5(4), 4 modal collocation with error control (exact bending modes; default); Co-Simulation only: no role under Model Exchange, where the host integrates (contract.integrator = 3)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" min="1" max="4" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="h_max" valueReference="118" description="Largest internal step; a communication step is split into ceil(h/h_max - 1e-9) equal steps (solvers 1, 2); Co-Simulation only: no role under Model Exchange, where the host integrates" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="tol" valueReference="119" description="Relative tolerance of the error-controlled solvers 3 and 4 (the master&apos;s tolerance from fmi2SetupExperiment or fmi3EnterInitializationMode wins when given); solver 3 needs about 1e-8 for the accuracy solver 4 has at 1e-5; Co-Simulation only: no role under Model Exchange, where the host integrates" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="1" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="dist.amp" valueReference="120" description="Amplitude of the paper&apos;s disturbance D = amp (sin t + r), added to d" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dist.seed" valueReference="121" description="Seed of the disturbance&apos;s counter-based random numbers" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="contract.geometry" valueReference="122" description="Parameter contract: fingerprint of the geometry parameters seg.l, base.b, rod.n, disc.n (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contract.inertia" valueReference="123" description="Parameter contract: fingerprint of the masses and inertias parameters base.m, base.I, rod.rho, rod.A, rod.Ir, disc.m, disc.I (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contract.stiffness" valueReference="124" description="Parameter contract: fingerprint of the rod stiffness parameters rod.E, rod.Ixx (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contract.theta_reg" valueReference="125" description="Parameter contract: fingerprint of the joint force input parameters theta_reg, tau.coords (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="contract.integrator" valueReference="126" description="Parameter contract: the plant&apos;s integrator class, 1 explicit Euler (solver = 1, needs ctrl.zoh_comp = false), 2 accurate (solver = 2, 3, 4), 3 integrated by the host (Model Exchange), 0 = not checked; the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="tau.coords" valueReference="127" description="Coordinates the joint force tau is conjugate to: paper q = [phi1, theta1, ...] (the phi force mapped as tau_phi*theta/(theta^2 + theta_reg^2), so no force across the bending plane passes where a segment is straight) or bending x = [a1, b1, ...], (a, b) = theta (cos phi, sin phi) (applied as it is; needs the controller&apos;s ctrl.coords = bending); the same value in both FMUs" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Coords" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.x[1]" valueReference="2500" description="Continuous state: bending coordinates (theta_i cos phi_i, theta_i sin phi_i) of the three segments" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="state.x[2]" valueReference="2501" description="Continuous state: bending coordinates (theta_i cos phi_i, theta_i sin phi_i) of the three segments" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="state.x[3]" valueReference="2502" description="Continuous state: bending coordinates (theta_i cos phi_i, theta_i sin phi_i) of the three segments" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="state.x[4]" valueReference="2503" description="Continuous state: bending coordinates (theta_i cos phi_i, theta_i sin phi_i) of the three segments" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="state.x[5]" valueReference="2504" description="Continuous state: bending coordinates (theta_i cos phi_i, theta_i sin phi_i) of the three segments" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="state.x[6]" valueReference="2505" description="Continuous state: bending coordinates (theta_i cos phi_i, theta_i sin phi_i) of the three segments" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="state.xd[1]" valueReference="2506" description="Continuous state: rates of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.xd[2]" valueReference="2507" description="Continuous state: rates of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.xd[3]" valueReference="2508" description="Continuous state: rates of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.xd[4]" valueReference="2509" description="Continuous state: rates of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.xd[5]" valueReference="2510" description="Continuous state: rates of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.xd[6]" valueReference="2511" description="Continuous state: rates of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="state.r0[1]" valueReference="2512" description="Continuous state: base centre of mass, inertial frame" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.r0[2]" valueReference="2513" description="Continuous state: base centre of mass, inertial frame" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.r0[3]" valueReference="2514" description="Continuous state: base centre of mass, inertial frame" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="state.quat[1]" valueReference="2515" description="Continuous state: base attitude quaternion (w, x, y, z), body to inertial, read normalized; its rate keeps its norm" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.quat[2]" valueReference="2516" description="Continuous state: base attitude quaternion (w, x, y, z), body to inertial, read normalized; its rate keeps its norm" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.quat[3]" valueReference="2517" description="Continuous state: base attitude quaternion (w, x, y, z), body to inertial, read normalized; its rate keeps its norm" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="state.quat[4]" valueReference="2518" description="Continuous state: base attitude quaternion (w, x, y, z), body to inertial, read normalized; its rate keeps its norm" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x[1])" valueReference="2600" description="Rate of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="129"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x[2])" valueReference="2601" description="Rate of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="130"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x[3])" valueReference="2602" description="Rate of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="131"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x[4])" valueReference="2603" description="Rate of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="132"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x[5])" valueReference="2604" description="Rate of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="133"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x[6])" valueReference="2605" description="Rate of the bending coordinates" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s" derivative="134"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xd[1])" valueReference="2606" description="Bending-coordinate acceleration from the forward dynamics under the inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="135"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xd[2])" valueReference="2607" description="Bending-coordinate acceleration from the forward dynamics under the inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="136"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xd[3])" valueReference="2608" description="Bending-coordinate acceleration from the forward dynamics under the inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="137"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xd[4])" valueReference="2609" description="Bending-coordinate acceleration from the forward dynamics under the inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="138"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xd[5])" valueReference="2610" description="Bending-coordinate acceleration from the forward dynamics under the inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="139"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xd[6])" valueReference="2611" description="Bending-coordinate acceleration from the forward dynamics under the inputs" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2" derivative="140"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.r0[1])" valueReference="2612" description="Base velocity, from the conserved total momentum" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="141"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.r0[2])" valueReference="2613" description="Base velocity, from the conserved total momentum" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="142"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.r0[3])" valueReference="2614" description="Base velocity, from the conserved total momentum" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="143"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quat[1])" valueReference="2615" description="Rate of the base attitude quaternion, (0, w0) (x) quat / 2 (unit 1/s)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="144"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quat[2])" valueReference="2616" description="Rate of the base attitude quaternion, (0, w0) (x) quat / 2 (unit 1/s)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="145"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quat[3])" valueReference="2617" description="Rate of the base attitude quaternion, (0, w0) (x) quat / 2 (unit 1/s)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="146"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.quat[4])" valueReference="2618" description="Rate of the base attitude quaternion, (0, w0) (x) quat / 2 (unit 1/s)" causality="local" variability="continuous" initial="calculated">
      <Real derivative="147"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies="129 130"/>
      <Unknown index="14" dependencies="129 130"/>
      <Unknown index="15" dependencies="131 132"/>
      <Unknown index="16" dependencies="131 132"/>
      <Unknown index="17" dependencies="133 134"/>
      <Unknown index="18" dependencies="133 134"/>
      <Unknown index="19" dependencies="129 130 135 136"/>
      <Unknown index="20" dependencies="129 130 135 136"/>
      <Unknown index="21" dependencies="131 132 137 138"/>
      <Unknown index="22" dependencies="131 132 137 138"/>
      <Unknown index="23" dependencies="133 134 139 140"/>
      <Unknown index="24" dependencies="133 134 139 140"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 8 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 9 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 10 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 11 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 12 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="31" dependencies="141"/>
      <Unknown index="32" dependencies="142"/>
      <Unknown index="33" dependencies="143"/>
      <Unknown index="34" dependencies="144 145 146 147"/>
      <Unknown index="35" dependencies="144 145 146 147"/>
      <Unknown index="36" dependencies="144 145 146 147"/>
      <Unknown index="37" dependencies="144 145 146 147"/>
      <Unknown index="38" dependencies="144 145 146 147"/>
      <Unknown index="39" dependencies="144 145 146 147"/>
      <Unknown index="40" dependencies="144 145 146 147"/>
      <Unknown index="41" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="42" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="43" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="44" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="45" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="46" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="47" dependencies="129 130 131 132 133 134 141 144 145 146 147"/>
      <Unknown index="48" dependencies="129 130 131 132 133 134 142 144 145 146 147"/>
      <Unknown index="49" dependencies="129 130 131 132 133 134 143 144 145 146 147"/>
      <Unknown index="50" dependencies="129 130 131 132 133 134 144 145 146 147"/>
      <Unknown index="51" dependencies="129 130 131 132 133 134 144 145 146 147"/>
      <Unknown index="52" dependencies="129 130 131 132 133 134 144 145 146 147"/>
      <Unknown index="53" dependencies="129 130 131 132 133 134 144 145 146 147"/>
      <Unknown index="54" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="55" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="56" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="57" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="58" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="59" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies="129 130 131 132 133 134 141 144 145 146 147"/>
      <Unknown index="67" dependencies="129 130 131 132 133 134 142 144 145 146 147"/>
      <Unknown index="68" dependencies="129 130 131 132 133 134 143 144 145 146 147"/>
      <Unknown index="69" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="70" dependencies="129 130 131 132 133 134"/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="148" dependencies="135"/>
      <Unknown index="149" dependencies="136"/>
      <Unknown index="150" dependencies="137"/>
      <Unknown index="151" dependencies="138"/>
      <Unknown index="152" dependencies="139"/>
      <Unknown index="153" dependencies="140"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="160" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="161" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="162" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="163" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="164" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="165" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
      <Unknown index="166" dependencies="129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="13" dependencies="93 94 95 96 97 98"/>
      <Unknown index="14" dependencies="93 94 95 96 97 98"/>
      <Unknown index="15" dependencies="93 94 95 96 97 98"/>
      <Unknown index="16" dependencies="93 94 95 96 97 98"/>
      <Unknown index="17" dependencies="93 94 95 96 97 98"/>
      <Unknown index="18" dependencies="93 94 95 96 97 98"/>
      <Unknown index="19" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="20" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="21" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="22" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="23" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="24" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 128"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 128"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 128"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 128"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 128"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 128"/>
      <Unknown index="31" dependencies="105 106 107"/>
      <Unknown index="32" dependencies="105 106 107"/>
      <Unknown index="33" dependencies="105 106 107"/>
      <Unknown index="34" dependencies="108 109 110"/>
      <Unknown index="35" dependencies="108 109 110"/>
      <Unknown index="36" dependencies="108 109 110"/>
      <Unknown index="37" dependencies="108 109 110"/>
      <Unknown index="38" dependencies="108 109 110"/>
      <Unknown index="39" dependencies="108 109 110"/>
      <Unknown index="40" dependencies="108 109 110"/>
      <Unknown index="41" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="42" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="43" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="44" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="45" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="46" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="47" dependencies="75 76 77 78 86 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="48" dependencies="75 76 77 78 86 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="49" dependencies="75 76 77 78 86 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="50" dependencies="75 76 77 78 86 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="51" dependencies="75 76 77 78 86 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="52" dependencies="75 76 77 78 86 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="53" dependencies="75 76 77 78 86 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="54" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="55" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="56" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="57" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="58" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="59" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="60" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="61" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="62" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="63" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="64" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="65" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="66" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="67" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="68" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 105 106 107 108 109 110"/>
      <Unknown index="69" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="70" dependencies="78 80 82 93 94 95 96 97 98"/>
      <Unknown index="123" dependencies="75 76 77 78 86 91"/>
      <Unknown index="124" dependencies="71 72 73 74 79 81 83 84 85 87 88 89 90"/>
      <Unknown index="125" dependencies="80 82"/>
      <Unknown index="126" dependencies="92 128"/>
      <Unknown index="127" dependencies="118"/>
      <Unknown index="129" dependencies="93 94 95 96 97 98"/>
      <Unknown index="130" dependencies="93 94 95 96 97 98"/>
      <Unknown index="131" dependencies="93 94 95 96 97 98"/>
      <Unknown index="132" dependencies="93 94 95 96 97 98"/>
      <Unknown index="133" dependencies="93 94 95 96 97 98"/>
      <Unknown index="134" dependencies="93 94 95 96 97 98"/>
      <Unknown index="135" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="136" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="137" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="138" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="139" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="140" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="141" dependencies="105 106 107"/>
      <Unknown index="142" dependencies="105 106 107"/>
      <Unknown index="143" dependencies="105 106 107"/>
      <Unknown index="144" dependencies="108 109 110"/>
      <Unknown index="145" dependencies="108 109 110"/>
      <Unknown index="146" dependencies="108 109 110"/>
      <Unknown index="147" dependencies="108 109 110"/>
      <Unknown index="148" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="149" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="150" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="151" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="152" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="153" dependencies="93 94 95 96 97 98 99 100 101 102 103 104"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 121 122 128"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 121 122 128"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 121 122 128"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 121 122 128"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 121 122 128"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 121 122 128"/>
      <Unknown index="160" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="161" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="162" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="163" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="164" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="165" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
      <Unknown index="166" dependencies="71 72 73 74 75 76 77 78 79 81 83 84 85 86 87 88 89 90 91 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
