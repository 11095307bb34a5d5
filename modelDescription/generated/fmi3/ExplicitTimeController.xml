<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ExplicitTimeController" instantiationToken="{5d508c17-afba-28bf-df1d-03a8d995e41e}" description="Explicit-time pose-feedback trajectory planner with dynamic-damping DLS and explicit-time terminal sliding-mode tracking controller (plus finite-time, predefined-time, proportional and conventional comparison laws) for the continuum free-floating space robot; Tang et al., Appl. Sci. 2025, 15, 2730" author="spacerobot developers" version="0.1.0" generationTool="fmu-build 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="ExplicitTimeController" canGetAndSetFMUState="true" canSerializeFMUState="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="ExplicitTimeController" canGetAndSetFMUState="true" canSerializeFMUState="true" providesPerElementDependencies="true" canHandleVariableCommunicationStepSize="true" hasEventMode="false"/>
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
    <EnumerationType name="PlanMethod" description="Planner law">
      <Item name="explicit_time" value="1" description="explicit-time (the paper&apos;s method)"/>
      <Item name="finite_time" value="2" description="finite-time"/>
      <Item name="proportional" value="3" description="proportional -K e"/>
      <Item name="dls_only" value="4" description="damped least squares feed-forward, no pose feedback"/>
      <Item name="predefined_time" value="5" description="predefined-time"/>
    </EnumerationType>
    <EnumerationType name="TrackMethod" description="Tracking law">
      <Item name="off" value="0" description="no torque"/>
      <Item name="explicit_time" value="1" description="explicit-time terminal sliding mode (the paper&apos;s method)"/>
      <Item name="predefined_time" value="2" description="predefined-time sliding mode"/>
      <Item name="finite_time" value="3" description="finite-time sliding mode"/>
      <Item name="conventional" value="4" description="conventional sliding mode, linear surface"/>
    </EnumerationType>
    <EnumerationType name="Delay" description="Handling of a measurement one sample late">
      <Item name="off" value="1" description="inputs taken as they are"/>
      <Item name="on" value="2" description="the state always predicted one sample ahead of the last sample"/>
      <Item name="auto" value="3" description="predicted when tau is read before new measured inputs"/>
    </EnumerationType>
    <EnumerationType name="ModelStart" description="Start of the planner&apos;s own model">
      <Item name="q_start" value="1" description="at plan.q_start"/>
      <Item name="measured" value="2" description="at the angles measured at the first sample"/>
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
  <DefaultExperiment startTime="0" stopTime="15" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000000" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="q" valueReference="0" description="Measured joint angles [phi1, theta1, ..., theta3]" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.8 0.8 0.8 0.8 0.8 0.8">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="qd" valueReference="6" description="Measured joint rates" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0 0 0 0 0 0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="base.r" valueReference="12" description="Measured base centre of mass" causality="input" variability="continuous" unit="m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.quat" valueReference="15" description="Measured base attitude quaternion (w, x, y, z)" causality="input" variability="continuous" start="1 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="base.v" valueReference="19" description="Measured base velocity" causality="input" variability="continuous" unit="m/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.w" valueReference="22" description="Measured base angular velocity, inertial frame" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee.r" valueReference="25" description="Measured end-effector position" causality="input" variability="continuous" unit="m" start="1.0308802953472922 0.7010606048254118 0.8799480390600224">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee.quat" valueReference="28" description="Measured end-effector attitude quaternion (w, x, y, z)" causality="input" variability="continuous" start="0.36235775447667345 -0.6686039152750138 0.6493578845671661 -0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="tau" valueReference="32" description="Joint force command, conjugate to q (tau.coords = paper) or to the bending coordinates x (tau.coords = bending)" causality="output" variability="discrete" initial="calculated" unit="N.m">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="q_d" valueReference="38" description="Planned joint angles" causality="output" variability="discrete" initial="calculated" unit="rad" displayUnit="deg">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="qd_d" valueReference="44" description="Planned joint rates (eq. 61)" causality="output" variability="discrete" initial="calculated" unit="rad/s" displayUnit="deg/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="qdd_d" valueReference="50" description="Planned joint accelerations" causality="output" variability="discrete" initial="calculated" unit="rad/s2" displayUnit="deg/s2">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="ee_d.r" valueReference="56" description="Desired end-effector position at this time" causality="output" variability="discrete" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee_d.quat" valueReference="59" description="Desired end-effector attitude quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="discrete" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="e_pose" valueReference="63" description="Planner pose error [p - p_d (m); sigma (MRP of q_d^-1 q)]" causality="output" variability="discrete" initial="calculated">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="s" valueReference="69" description="Tracking controller&apos;s sliding variable" causality="output" variability="discrete" initial="calculated" unit="rad/s" displayUnit="deg/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="err.pos" valueReference="75" description="End-effector position error ||p - p_d||" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="err.att" valueReference="76" description="End-effector attitude error angle 4 atan ||sigma||" causality="output" variability="discrete" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="base.m" valueReference="77" description="Base mass" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" start="240"/>
    <Float64 name="base.I" valueReference="78" description="Principal inertia of the base about its centre of mass, base frame" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="104.97 34.97 103.34">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.b" valueReference="81" description="Arm mount point in the base frame, from the base centre of mass" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.35 0 0.5">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="seg.l" valueReference="84" description="Length of each of the 3 segments" causality="parameter" variability="fixed" initial="exact" unit="m" min="0" start="0.45"/>
    <Float64 name="rod.rho" valueReference="85" description="Elastic rod density" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="0" start="4510"/>
    <Float64 name="rod.E" valueReference="86" description="Elastic rod Young&apos;s modulus" causality="parameter" variability="fixed" initial="exact" unit="N/m2" min="0" start="1.05e11"/>
    <Float64 name="rod.A" valueReference="87" description="Elastic rod cross-section area (Table 1 prints 0.07; 7.07e-4 is consistent with Ixx and Ir)" causality="parameter" variability="fixed" initial="exact" unit="m2" min="0" start="0.000707"/>
    <Float64 name="rod.Ixx" valueReference="88" description="Elastic rod area moment of inertia; bending stiffness E Ixx / l per segment" causality="parameter" variability="fixed" initial="exact" unit="m4" min="0" start="3.98e-8"/>
    <Float64 name="rod.Ir" valueReference="89" description="Principal inertia of one rod element of length seg.l/rod.n (z along the backbone)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="3.23e-5 3.23e-5 1.61e-5">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="rod.n" valueReference="92" description="Rod elements per segment, at s = (j + 1/2)/rod.n" causality="parameter" variability="fixed" initial="exact" min="1" max="100" start="10"/>
    <Float64 name="disc.m" valueReference="93" description="Mass of one support disc" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0" start="0.117"/>
    <Float64 name="disc.I" valueReference="94" description="Principal inertia of one support disc (z along the backbone)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="0" start="5.42e-5 5.42e-5 0.0001064">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="disc.n" valueReference="97" description="Support discs per segment, at s = j/disc.n" causality="parameter" variability="fixed" initial="exact" min="1" max="100" start="3"/>
    <Float64 name="theta_reg" valueReference="98" description="Regularization of the phi joint force near a straight segment: mapped as tau_phi*theta/(theta^2 + theta_reg^2)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0" start="0.001"/>
    <Float64 name="task.r_goal" valueReference="99" description="Goal end-effector position" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.85 0.48 0.38">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="task.quat_goal" valueReference="102" description="Goal end-effector attitude (w, x, y, z), normalized at initialization" causality="parameter" variability="fixed" initial="exact" start="0.22 -0.67 0.71 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="task.t0" valueReference="106" description="Start of the task, measured from the experiment&apos;s start time: the task starts at startTime + task.t0 (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0"/>
    <Float64 name="task.T" valueReference="107" description="Duration of the task" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="10"/>
    <Float64 name="task.accel_frac" valueReference="108" description="Fraction of task.T of each acceleration phase (trapezoidal profiles)" causality="parameter" variability="fixed" initial="exact" min="0" max="0.5" start="0.2"/>
    <Float64 name="plan.q_start" valueReference="109" description="Joint angles the desired task starts from (the paper&apos;s expected initial state)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" start="0.8 0.8 0.8 0.8 0.8 0.8">
      <Dimension start="6"/>
    </Float64>
    <Enumeration name="plan.method" valueReference="115" description="Planner law: 1 explicit-time, 2 finite-time, 3 proportional, 4 DLS only, 5 predefined-time" causality="parameter" variability="fixed" declaredType="PlanMethod" initial="exact" min="1" max="5" start="1"/>
    <Boolean name="plan.feedback" valueReference="116" description="Pose feedback: false the planner&apos;s own kinematic model (Section 7.1), true the measured end-effector pose (Section 7.3)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="plan.Tp" valueReference="117" description="Explicit-time / predefined-time planning horizon T_p" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="5"/>
    <Float64 name="plan.m" valueReference="118" description="Explicit-time exponent m, 0 &lt; m &lt; 1/2" causality="parameter" variability="fixed" initial="exact" min="0" max="0.5" start="0.25"/>
    <Float64 name="plan.ec" valueReference="119" description="Explicit-time error bound e_c" causality="parameter" variability="fixed" initial="exact" min="0" start="3"/>
    <Float64 name="plan.K" valueReference="120" description="Proportional planner gain K (1/s)" causality="parameter" variability="fixed" initial="exact" min="0" start="3"/>
    <Float64 name="plan.c" valueReference="121" description="Finite-time planner gain c" causality="parameter" variability="fixed" initial="exact" min="0" start="0.2"/>
    <Float64 name="plan.alpha" valueReference="122" description="Finite-time planner exponent alpha, 1/2 &lt; alpha &lt; 1" causality="parameter" variability="fixed" initial="exact" min="0.5" max="1" start="0.7"/>
    <Float64 name="plan.p" valueReference="123" description="Predefined-time planner exponent p, 0 &lt; p &lt; 1" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.3"/>
    <Float64 name="plan.lambda_max" valueReference="124" description="Largest damping of the damped least squares" causality="parameter" variability="fixed" initial="exact" min="0" start="0.01"/>
    <Float64 name="plan.eps" valueReference="125" description="Singular-value threshold below which damping acts (the paper gives none)" causality="parameter" variability="fixed" initial="exact" min="0" start="0.01"/>
    <Float64 name="plan.h_max" valueReference="126" description="Largest internal explicit Euler step of the planner&apos;s own model" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.001"/>
    <Enumeration name="ctrl.method" valueReference="127" description="Tracking law: 0 off, 1 explicit-time SMC, 2 predefined-time SMC, 3 finite-time SMC, 4 conventional SMC" causality="parameter" variability="fixed" declaredType="TrackMethod" initial="exact" min="0" max="4" start="1"/>
    <Boolean name="ctrl.zoh_comp" valueReference="128" description="Held-step correction for an accurately integrated plant: add the spring change expected over the held sample period, K (Ts/2) thetadot, to the bending torques, with thetadot and the law&apos;s rate error taken as means over the previous period, (q_k - q_{k-1})/Ts (sampled rates at the first sample); false for the paper&apos;s Euler scheme" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="ctrl.Ts" valueReference="129" description="Sample period: the controller samples its inputs and computes its outputs at startTime + k Ts only (k an integer; a communication point within 1e-3 Ts of one is that instant) and holds them in between" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="0.001"/>
    <Float64 name="ctrl.Tc" valueReference="130" description="Explicit-time / predefined-time tracking horizon T_c" causality="parameter" variability="fixed" initial="exact" unit="s" min="0" start="2.5"/>
    <Float64 name="ctrl.m" valueReference="131" description="Explicit-time tracking exponent m, 0 &lt; m &lt; 1/2" causality="parameter" variability="fixed" initial="exact" min="0" max="0.5" start="0.3"/>
    <Float64 name="ctrl.esc" valueReference="132" description="Explicit-time joint error bound e_sc" causality="parameter" variability="fixed" initial="exact" min="0" start="0.05"/>
    <Float64 name="ctrl.sc" valueReference="133" description="Explicit-time sliding variable bound s_c" causality="parameter" variability="fixed" initial="exact" min="0" start="1"/>
    <Float64 name="ctrl.p" valueReference="134" description="Predefined-time tracking exponent p" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.3"/>
    <Float64 name="ctrl.beta" valueReference="135" description="Finite-time surface gain beta" causality="parameter" variability="fixed" initial="exact" min="0" start="1"/>
    <Float64 name="ctrl.g" valueReference="136" description="Finite-time exponent g" causality="parameter" variability="fixed" initial="exact" min="0" max="1" start="0.5"/>
    <Float64 name="ctrl.rho" valueReference="137" description="Finite-time reaching gain rho" causality="parameter" variability="fixed" initial="exact" min="0" start="2"/>
    <Float64 name="ctrl.lambda" valueReference="138" description="Conventional sliding surface slope lambda (1/s)" causality="parameter" variability="fixed" initial="exact" min="0" start="2"/>
    <Float64 name="ctrl.k" valueReference="139" description="Robust gain k of k sat(s/phi), an acceleration (k &gt; |D|)" causality="parameter" variability="fixed" initial="exact" unit="rad/s2" displayUnit="deg/s2" min="0" start="45"/>
    <Float64 name="ctrl.phi" valueReference="140" description="Boundary layer phi of sat(s/phi)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" displayUnit="deg/s" min="0" start="0.05"/>
    <Float64 name="ctrl.delta" valueReference="141" description="Floor of |e| in the |e|^-m factors" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0" start="1e-6"/>
    <Float64 name="ctrl.u_max" valueReference="142" description="Elementwise torque saturation (0 = none)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0" start="0"/>
    <Int32 name="contract.geometry" valueReference="143" description="Parameter contract: fingerprint of the geometry parameters seg.l, base.b, rod.n, disc.n (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete" start="0"/>
    <Int32 name="contract.inertia" valueReference="144" description="Parameter contract: fingerprint of the masses and inertias parameters base.m, base.I, rod.rho, rod.A, rod.Ir, disc.m, disc.I (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete" start="0"/>
    <Int32 name="contract.stiffness" valueReference="145" description="Parameter contract: fingerprint of the rod stiffness parameters rod.E, rod.Ixx (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete" start="0"/>
    <Int32 name="contract.theta_reg" valueReference="146" description="Parameter contract: fingerprint of the joint force input parameters theta_reg, tau.coords (FNV-1a of their exact bits, 0 = not checked); the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete" start="0"/>
    <Int32 name="contract.integrator" valueReference="147" description="Parameter contract: the plant&apos;s integrator class, 1 explicit Euler (solver = 1, needs ctrl.zoh_comp = false), 2 accurate (solver = 2, 3, 4), 3 integrated by the host (Model Exchange), 0 = not checked; the plant&apos;s output is connected to the controller&apos;s input of the same name" causality="input" variability="discrete" start="0"/>
    <Boolean name="ctrl.check_params" valueReference="148" description="Check the parameter contract at every step (fmi2DoStep, fmi3DoStep): a connected contract.* input (non-zero) that differs from this controller&apos;s own fingerprint, or a plant integrating with explicit Euler under ctrl.zoh_comp = true, is an error; false for deliberate model-error studies" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="ctrl.delay" valueReference="149" description="Measurement one sample late (a Jacobi-order master reads tau before it sets the measured inputs): off takes the inputs as they are; on always predicts the state at the sample instant from the last sample, the robot model and the torque held since; auto predicts when tau is read and no measured input was set since the last step. Ignored under Model Exchange: the event iteration at each sample instant gives the inputs of that instant, there is nothing to predict" causality="parameter" variability="fixed" declaredType="Delay" initial="exact" min="1" max="3" start="3"/>
    <Enumeration name="plan.model_start" valueReference="150" description="Where the planner&apos;s own model starts with plan.feedback = 0: q_start at plan.q_start (the expected state the task starts from: no planning error, Section 7.2), measured at the angles of the first sample (a start away from plan.q_start is an initial pose error, Section 7.1); with plan.feedback = 1 always measured" causality="parameter" variability="fixed" declaredType="ModelStart" initial="exact" min="1" max="2" start="1"/>
    <Enumeration name="plan.coords" valueReference="151" description="Coordinates the planner integrates the joint path in: paper q = [phi1, theta1, ...] (the paper&apos;s; phi is singular where a segment is straight) or bending x = [a1, b1, ...], (a, b) = theta (cos phi, sin phi) (smooth through straight; needs ctrl.coords = bending)" causality="parameter" variability="fixed" declaredType="Coords" initial="exact" min="1" max="2" start="1"/>
    <Enumeration name="ctrl.coords" valueReference="152" description="Coordinates the tracking law acts in: paper (on q - q_d, the paper&apos;s; bending coordinates blended in near straight) or bending (on x - x_d with the same gains and bounds; the force f_x conjugate to x sent as tau = (dx/dq)^T f_x, or as f_x itself with tau.coords = bending)" causality="parameter" variability="fixed" declaredType="Coords" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="x_d" valueReference="153" description="Planned bending coordinates [a1, b1, ..., b3], (a, b) = theta (cos phi, sin phi)" causality="output" variability="discrete" initial="calculated" unit="rad" displayUnit="deg">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="xd_d" valueReference="159" description="Planned bending-coordinate rates" causality="output" variability="discrete" initial="calculated" unit="rad/s" displayUnit="deg/s">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="xdd_d" valueReference="165" description="Planned bending-coordinate accelerations" causality="output" variability="discrete" initial="calculated" unit="rad/s2" displayUnit="deg/s2">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="tau_fb" valueReference="171" description="Feedback part of tau: tau minus the model feed-forward B + A qdd_d (the law in ctrl.coords, the force in tau.coords), before the held-step correction and ctrl.u_max" causality="output" variability="discrete" initial="calculated" unit="N.m">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="plan.sigma_min" valueReference="177" description="Smallest singular value of the planner&apos;s Jacobian where it is below plan.eps (the damping acts there); plan.eps where every singular value is at or above it (not computed there)" causality="output" variability="discrete" initial="calculated"/>
    <Enumeration name="tau.coords" valueReference="178" description="Coordinates the joint force tau is conjugate to: paper q = [phi1, theta1, ...] (the phi force mapped as tau_phi*theta/(theta^2 + theta_reg^2), so no force across the bending plane passes where a segment is straight) or bending x = [a1, b1, ...], (a, b) = theta (cos phi, sin phi) (applied as it is; needs the controller&apos;s ctrl.coords = bending); the same value in both FMUs" causality="parameter" variability="fixed" declaredType="Coords" initial="exact" min="1" max="2" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="32" dependencies="0 6 12 15 19 22 25 28"/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="44" dependencies="25 28"/>
    <Output valueReference="50" dependencies="25 28"/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="59" dependencies=""/>
    <Output valueReference="63" dependencies="25 28"/>
    <Output valueReference="69" dependencies="0 6 12 15 25 28"/>
    <Output valueReference="75" dependencies="25 28"/>
    <Output valueReference="76" dependencies="25 28"/>
    <Output valueReference="153" dependencies="25 28"/>
    <Output valueReference="159" dependencies="25 28"/>
    <Output valueReference="165" dependencies="25 28"/>
    <Output valueReference="171" dependencies="0 6 12 15 19 22 25 28"/>
    <Output valueReference="177" dependencies="25 28"/>
    <InitialUnknown valueReference="32" dependencies="0 6 12 15 19 22 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 98 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 150 151 152 178"/>
    <InitialUnknown valueReference="38" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="44" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="50" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="56" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="59" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="63" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="69" dependencies="0 6 12 15 19 22 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 98 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 150 151 152 178"/>
    <InitialUnknown valueReference="75" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="76" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="153" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="159" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="165" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
    <InitialUnknown valueReference="171" dependencies="0 6 12 15 19 22 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 98 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 150 151 152 178"/>
    <InitialUnknown valueReference="177" dependencies="0 12 15 25 28 77 78 81 84 85 86 87 88 89 92 93 94 97 99 102 106 107 108 109 115 116 117 118 119 120 121 122 123 124 125 126 150 151"/>
  </ModelStructure>
</fmiModelDescription>
