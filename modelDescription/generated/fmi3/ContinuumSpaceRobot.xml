<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ContinuumSpaceRobot" instantiationToken="{882ee7e9-a395-194c-5d24-1d5d6ea2b4ec}" description="Free-floating satellite with a three-segment cable-driven continuum arm (piecewise constant curvature, Lagrangian dynamics, free base with momentum conservation); Tang et al., Appl. Sci. 2025, 15, 2730" author="spacerobot developers" version="0.1.0" generationTool="fmu-build 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="ContinuumSpaceRobot" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="ContinuumSpaceRobot" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesPerElementDependencies="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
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
    <EnumerationType name="Solver" description="Integrator of the plant">
      <Item name="euler" value="1" description="explicit Euler (the paper&apos;s ode1)"/>
      <Item name="rk4" value="2" description="classic Runge-Kutta 4"/>
      <Item name="dormand_prince" value="3" description="adaptive Dormand-Prince 5(4)"/>
      <Item name="modal" value="4" description="modal collocation with error control"/>
    </EnumerationType>
    <EnumerationType name="Coords" description="Joint coordinates">
      <Item name="paper" value="1" description="the paper&apos;s q = [phi1, theta1, ..., phi3, theta3]"/>
      <Item name="bending" value="2" description="bending coordinates x = [a1, b1, ..., a3, b3], (a, b) = theta (cos phi, sin phi)"/>
    </EnumerationType>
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
    <Float64 name="time" valueReference="1000000" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="tau" valueReference="0" description="Generalized joint forces conjugate to q = [phi1, theta1, ..., theta3] (tau.coords = paper) or to the bending coordinates x (tau.coords = bending); the start values hold the default start pose at rest in q" causality="input" variability="continuous" unit="N.m" start="0 7429.333333333333 0 7429.333333333333 0 7429.333333333333">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="d" valueReference="6" description="Joint-acceleration disturbance, enters as the internal joint force A(q) d" causality="input" variability="continuous" unit="rad/s2" displayUnit="deg/s2" start="0 0 0 0 0 0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="q" valueReference="12" description="Joint angles [phi1, theta1, phi2, theta2, phi3, theta3]; theta &gt;= 0, phi unwrapped" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="qd" valueReference="18" description="Joint rates" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="qdd" valueReference="24" description="Joint accelerations from the forward dynamics under the current inputs" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="base.r" valueReference="30" description="Base centre of mass, inertial frame" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.quat" valueReference="33" description="Base attitude quaternion (w, x, y, z), body to inertial, w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="base.euler" valueReference="37" description="Base 3-2-1 Euler angles [phi0, theta0, psi0], R0 = Rz(psi0) Ry(theta0) Rx(phi0)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.v" valueReference="40" description="Velocity of the base centre of mass" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.w" valueReference="43" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee.r" valueReference="46" description="End-effector position (tip of segment 3)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee.quat" valueReference="49" description="End-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="ee.v" valueReference="53" description="End-effector linear velocity" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee.w" valueReference="56" description="End-effector angular velocity" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="P" valueReference="59" description="Total linear momentum" causality="output" variability="continuous" initial="calculated" unit="kg.m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="L" valueReference="62" description="Total angular momentum about the inertial origin" causality="output" variability="continuous" initial="calculated" unit="kg.m2/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="com" valueReference="65" description="System centre of mass" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="K" valueReference="68" description="Kinetic energy" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="U" valueReference="69" description="Elastic potential energy" causality="output" variability="continuous" initial="calculated" unit="J"/>
    <Float64 name="base.m" valueReference="70" description="Base mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" start="240"/>
    <Float64 name="base.I" valueReference="71" description="Principal inertia of the base about its centre of mass, base frame" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="104.97 34.97 103.34">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.b" valueReference="74" description="Arm mount point in the base frame, from the base centre of mass" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.35 0 0.5">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="seg.l" valueReference="77" description="Length of each of the 3 segments" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.45"/>
    <Float64 name="rod.rho" valueReference="78" description="Elastic rod density" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="0" start="4510"/>
    <Float64 name="rod.E" valueReference="79" description="Elastic rod Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact" unit="N/m2" min="0" start="1.05e11"/>
    <Float64 name="rod.A" valueReference="80" description="Elastic rod cross-section area (Table 1 prints 0.07; 7.07e-4 is consistent with Ixx and Ir)" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="0.000707"/>
    <Float64 name="rod.Ixx" valueReference="81" description="Elastic rod area moment of inertia; bending stiffness E Ixx / l per segment" causality="parameter" variability="fixed" initial="exact" unit="m4" min="0" start="3.98e-8"/>
    <Float64 name="rod.Ir" valueReference="82" description="Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="3.23e-5 3.23e-5 1.61e-5">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="rod.n" valueReference="85" description="Rod elements per segment, at s = (j + 1/2)/rod.n" causality="parameter" variability="fixed" initial="exact" min="1" max="100" start="10"/>
    <Float64 name="disc.m" valueReference="86" description="Mass of one support disc" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" start="0.117"/>
    <Float64 name="disc.I" valueReference="87" description="Principal inertia of one support disc (z along the backbone)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="5.42e-5 5.42e-5 0.0001064">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="disc.n" valueReference="90" description="Support discs per segment, at s = j/disc.n" causality="parameter" variability="fixed" initial="exact" min="1" max="100" start="3"/>
    <Float64 name="theta_reg" valueReference="91" description="Regularization of the phi joint force near a straight segment: mapped as tau_phi*theta/(theta^2 + theta_reg^2)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0" start="0.001"/>
    <Float64 name="q_start" valueReference="92" description="Initial joint angles (Table 2)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0.8 0.8 0.8 0.8 0.8 0.8">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="qd_start" valueReference="98" description="Initial joint rates" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0 0 0 0 0 0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="base.r_start" valueReference="104" description="Initial base position" causality="parameter" variability="fixed" initial="exact" unit="m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.euler_start" valueReference="107" description="Initial base 3-2-1 Euler angles" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.v_start" valueReference="110" description="Initial base velocity (used when zero_momentum = false)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.w_start" valueReference="113" description="Initial base angular velocity (used when zero_momentum = false)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="zero_momentum" valueReference="116" description="Choose the initial base velocity so that the total momentum is zero" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="solver" valueReference="117" description="Integrator: 1 explicit Euler (paper&apos;s ode1), 2 classic RK4, 3 adaptive Dormand-Prince 5(4), 4 modal collocation with error control (exact bending modes; default); Co-Simulation only: no role under Model Exchange, where the host integrates (contract.integrator = 3)" causality="parameter" variability="fixed" declaredType="Solver" initial="exact" min="1" max="4" start="4"/>
    <Float64 name="h_max" valueReference="118" description="Largest internal step; a communication step is split into ceil(h/h_max - 1e-9) equal steps (solvers 1, 2); Co-Simulation only: no role under Model Exchange, where the host integrates" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.001"/>
    <Float64 name="tol" valueReference="119" description="Relative tolerance of the error-controlled solvers 3 and 4 (the master&apos;s tolerance from fmi2SetupExperiment or fmi3EnterInitializationMode wins when given); solver 3 needs about 1e-8 for the accuracy solver 4 has at 1e-5; Co-Simulation only: no role under Model Exchange, where the host integrates" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="1e-5"/>
    <Float64 name="dist.amp" valueReference="120" description="Amplitude of the paper&apos;s disturbance D = amp (sin t + r), added to d" causality="parameter" variability="fixed" initial="exact" unit="rad/s2" displayUnit="deg/s2" start="0"/>
    <Int32 name="dist.seed" valueReference="121" description="Seed of the disturbance&apos;s counter-based random numbers" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1"/>
    <Int32 name="contract.geometry" valueReference="122" description="Parameter contract: fingerprint of the geometry parameters seg.l, base.b, rod.n, disc.n (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="contract.inertia" valueReference="123" description="Parameter contract: fingerprint of the masses and inertias parameters base.m, base.I, rod.rho, rod.A, rod.Ir, disc.m, disc.I (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="contract.stiffness" valueReference="124" description="Parameter contract: fingerprint of the rod stiffness parameters rod.E, rod.Ixx (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="contract.theta_reg" valueReference="125" description="Parameter contract: fingerprint of the joint force input parameters theta_reg, tau.coords (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="contract.integrator" valueReference="126" description="Parameter contract: the plant&apos;s integrator class, 1 explicit Euler (solver = 1, needs ctrl.zoh_comp = false), 2 accurate (solver = 2, 3, 4), 3 integrated by the host (Model Exchange), 0 = not checked; the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="output" variability="discrete" initial="calculated"/>
    <Enumeration name="tau.coords" valueReference="127" description="Coordinates the joint force tau is conjugate to: paper q = [phi1, theta1, ...] (the phi force mapped as tau_phi*theta/(theta^2 + theta_reg^2), so no force across the bending plane passes where a segment is straight) or bending x = [a1, b1, ...], (a, b) = theta (cos phi, sin phi) (applied as it is; needs the controller&apos;s ctrl.coords = bending); the same value in both FMUs" causality="parameter" variability="fixed" declaredType="Coords" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="state.x" valueReference="2500" description="Continuous state: bending coordinates (theta_i cos phi_i, theta_i sin phi_i) of the three segments" causality="local" variability="continuous" initial="calculated" unit="rad" displayUnit="deg">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="state.xd" valueReference="2506" description="Continuous state: rates of the bending coordinates" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="state.r0" valueReference="2512" description="Continuous state: base centre of mass, inertial frame" causality="local" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="state.quat" valueReference="2515" description="Continuous state: base attitude quaternion (w, x, y, z), body to inertial, read normalized; its rate keeps its norm" causality="local" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="der(state.x)" valueReference="2600" description="Rate of the bending coordinates" causality="local" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s" derivative="2500">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="der(state.xd)" valueReference="2606" description="Bending-coordinate acceleration from the forward dynamics under the inputs" causality="local" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2" derivative="2506">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="der(state.r0)" valueReference="2612" description="Base velocity, from the conserved total momentum" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="2512">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="der(state.quat)" valueReference="2615" description="Rate of the base attitude quaternion, (0, w0) (x) quat / 2 (unit 1/s)" causality="local" variability="continuous" initial="calculated" derivative="2515">
      <Dimension start="4"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="12" dependencies="2500"/>
    <Output valueReference="18" dependencies="2500 2506"/>
    <Output valueReference="24" dependencies="0 6 2500 2506 2512 2515"/>
    <Output valueReference="30" dependencies="2512"/>
    <Output valueReference="33" dependencies="2515"/>
    <Output valueReference="37" dependencies="2515"/>
    <Output valueReference="40" dependencies="2500 2506 2512 2515"/>
    <Output valueReference="43" dependencies="2500 2506 2512 2515"/>
    <Output valueReference="46" dependencies="2500 2512 2515"/>
    <Output valueReference="49" dependencies="2500 2515"/>
    <Output valueReference="53" dependencies="2500 2506 2512 2515"/>
    <Output valueReference="56" dependencies="2500 2506 2512 2515"/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="62" dependencies=""/>
    <Output valueReference="65" dependencies="2500 2512 2515"/>
    <Output valueReference="68" dependencies="2500 2506 2512 2515"/>
    <Output valueReference="69" dependencies="2500"/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies=""/>
    <ContinuousStateDerivative valueReference="2600" dependencies="2506"/>
    <ContinuousStateDerivative valueReference="2606" dependencies="0 6 2500 2506 2512 2515"/>
    <ContinuousStateDerivative valueReference="2612" dependencies="2500 2506 2512 2515"/>
    <ContinuousStateDerivative valueReference="2615" dependencies="2500 2506 2512 2515"/>
    <InitialUnknown valueReference="12" dependencies="92"/>
    <InitialUnknown valueReference="18" dependencies="92 98"/>
    <InitialUnknown valueReference="24" dependencies="0 6 70 71 74 77 78 79 80 81 82 85 86 87 90 91 92 98 104 107 110 113 116 127"/>
    <InitialUnknown valueReference="30" dependencies="104"/>
    <InitialUnknown valueReference="33" dependencies="107"/>
    <InitialUnknown valueReference="37" dependencies="107"/>
    <InitialUnknown valueReference="40" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
    <InitialUnknown valueReference="43" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
    <InitialUnknown valueReference="46" dependencies="74 77 85 90 92 104 107"/>
    <InitialUnknown valueReference="49" dependencies="74 77 85 90 92 104 107"/>
    <InitialUnknown valueReference="53" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
    <InitialUnknown valueReference="56" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
    <InitialUnknown valueReference="59" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
    <InitialUnknown valueReference="62" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
    <InitialUnknown valueReference="65" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 104 107"/>
    <InitialUnknown valueReference="68" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
    <InitialUnknown valueReference="69" dependencies="77 79 81 92"/>
    <InitialUnknown valueReference="122" dependencies="74 77 85 90"/>
    <InitialUnknown valueReference="123" dependencies="70 71 78 80 82 86 87"/>
    <InitialUnknown valueReference="124" dependencies="79 81"/>
    <InitialUnknown valueReference="125" dependencies="91 127"/>
    <InitialUnknown valueReference="126" dependencies="117"/>
    <InitialUnknown valueReference="2500" dependencies="92"/>
    <InitialUnknown valueReference="2506" dependencies="92 98"/>
    <InitialUnknown valueReference="2512" dependencies="104"/>
    <InitialUnknown valueReference="2515" dependencies="107"/>
    <InitialUnknown valueReference="2600" dependencies="92 98"/>
    <InitialUnknown valueReference="2606" dependencies="0 6 70 71 74 77 78 79 80 81 82 85 86 87 90 91 92 98 104 107 110 113 116 120 121 127"/>
    <InitialUnknown valueReference="2612" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
    <InitialUnknown valueReference="2615" dependencies="70 71 74 77 78 80 82 85 86 87 90 92 98 104 107 110 113 116"/>
  </ModelStructure>
</fmiModelDescription>
