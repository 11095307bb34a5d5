//! `documentation/index.html` of an FMU, generated from its description:
//! static HTML with inline CSS, no scripts.

use std::fmt::Write;

use model_description::fmi3::{view, View3};
use model_description::writer::{
    causality_str, format_real, initial_str, variability_str, TIME_NAME,
};
use model_description::{ModelDescription, ScalarVariable, VarType};

use crate::version::FmiVersion;

/// The paper the models implement.
pub const PAPER: &str = "Tang, Liu, Yang, Ma, Yan: Explicit-Time Trajectory Tracking for a \
State-Constraint Continuum Free-Floating Space Robot with Smooth Joint-Path and Low Input. \
Applied Sciences 2025, 15, 2730.";

const STYLE: &str = "body{font-family:system-ui,sans-serif;max-width:72em;margin:2em auto;\
padding:0 1em;line-height:1.45;color:#222}\
h1{font-size:1.6em}h2{font-size:1.25em;margin-top:1.6em;border-bottom:1px solid #ccc}\
table{border-collapse:collapse;margin:.5em 0}\
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left;vertical-align:top}\
th{background:#f2f2f2}td.num{text-align:right;font-variant-numeric:tabular-nums}\
code{font-family:ui-monospace,monospace}";

/// HTML-escapes `s` for element content and attribute values.
pub fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

fn type_name(v: &ScalarVariable) -> &'static str {
    match v.var_type {
        VarType::Real { .. } => "Real",
        VarType::Integer { .. } => "Integer",
        VarType::Enumeration { .. } => "Enumeration",
        VarType::Boolean { .. } => "Boolean",
    }
}

fn unit_text(v: &ScalarVariable) -> String {
    match &v.var_type {
        VarType::Real {
            unit: Some(u),
            display_unit,
            ..
        } => match display_unit {
            Some(d) => format!("{} (shown in {})", esc(u), esc(d)),
            None => esc(u),
        },
        _ => String::new(),
    }
}

/// The start value; an Enumeration's as `value (item name)`.
fn start_text(md: &ModelDescription, v: &ScalarVariable) -> String {
    match &v.var_type {
        VarType::Real { start, .. } => start.map(format_real).unwrap_or_default(),
        VarType::Integer { start, .. } => start.map(|x| x.to_string()).unwrap_or_default(),
        VarType::Enumeration {
            start,
            declared_type,
            ..
        } => start
            .map(|x| {
                let item = md
                    .type_definitions
                    .iter()
                    .find(|t| &t.name == declared_type)
                    .and_then(|t| t.items.iter().find(|i| i.value == x));
                match item {
                    Some(i) => format!("{x} ({})", esc(&i.name)),
                    None => x.to_string(),
                }
            })
            .unwrap_or_default(),
        VarType::Boolean { start } => start.map(|b| b.to_string()).unwrap_or_default(),
    }
}

fn row(out: &mut String, cells: &[String]) {
    out.push_str("<tr>");
    for c in cells {
        let _ = write!(out, "<td>{c}</td>");
    }
    out.push_str("</tr>\n");
}

/// The documentation page of `md`.
/// The section on connecting the plant and the controller: the parameter
/// contract and the initial dependencies (for an FMU with `contract.*`
/// variables).
fn connecting(h: &mut String, md: &ModelDescription) {
    use spacerobot::fmus::contract::{GROUPS, INTEGRATOR};
    let Some(first) = md.variable_by_name(GROUPS[0].name) else {
        return;
    };
    let plant = first.causality == model_description::Causality::Output;
    h.push_str("<h2>Connecting the FMUs: the parameter contract</h2>\n");
    h.push_str(
        "<p>Connect every plant output to the controller input of the same name \
         (<code>q</code>, <code>qd</code>, <code>base.*</code>, <code>ee.*</code>, and the Integers \
         <code>contract.*</code>) and the controller's <code>tau</code> to the plant's. The controller's \
         model uses the robot parameters both FMUs have (same names, same defaults); the plant publishes \
         a fingerprint of each group of them, and the controller compares it with its own:</p>\n<table>\n\
         <tr><th>Integer</th><th>Parameters (equal in both FMUs)</th></tr>\n",
    );
    for g in &GROUPS {
        let _ = writeln!(
            h,
            "<tr><th><code>{}</code></th><td>{}: <code>{}</code></td></tr>",
            g.name,
            esc(g.what),
            esc(&g.params.join(", "))
        );
    }
    let _ = writeln!(
        h,
        "<tr><th><code>{INTEGRATOR}</code></th><td>the plant's integrator class: 1 explicit Euler \
         (<code>solver = 1</code>), 2 accurate (<code>solver</code> 2, 3, 4)</td></tr>\n</table>"
    );
    h.push_str(
        "<p>A fingerprint is FNV-1a 64 over the group's name and the exact bits of its values \
         (<code>-0.0</code> as <code>0.0</code>), folded to a non-zero 32-bit integer; 0 means \
         \u{201c}not checked\u{201d}. ",
    );
    if plant {
        h.push_str(
            "This plant computes them from its parameters (<code>initial=\"calculated\"</code>, \
             readable in Initialization Mode).</p>\n",
        );
    } else {
        h.push_str(
            "At every <code>fmi2DoStep</code> (so first at its first sample) the controller \
             compares each non-zero <code>contract.*</code> input with its own fingerprint: a \
             mismatch is <code>fmi2Error</code>, and the message names the group and the \
             parameters to make equal, with this controller's values. An explicit Euler plant \
             (<code>contract.integrator = 1</code>) with <code>ctrl.zoh_comp = true</code> is an error \
             too (set <code>ctrl.zoh_comp = false</code>, the paper's scheme). \
             <code>ctrl.check_params = false</code> turns the check off for deliberate model-error \
             studies. Inputs left at 0 are not checked.</p>\n",
        );
    }
    h.push_str(
        "<p>The <code>InitialUnknowns</code> list each output's exact dependencies on the inputs and \
         the exact parameters. The plant's initial outputs depend on its start parameters \
         (<code>q_start</code>, ...) and robot parameters, not on <code>tau</code>; only \
         <code>qdd</code> depends on <code>tau</code> and <code>d</code>. The controller's initial \
         outputs depend on its measured inputs and its parameters, never on <code>contract.*</code>, so \
         a master sees no algebraic loop at initialization.</p>\n",
    );
    h.push_str(
        "<h2>Master orders and steps</h2>\n<p><b>Gauss-Seidel</b> (plant outputs to the controller, then \
         <code>tau</code> to the plant, then both <code>fmi2DoStep</code>) is the order the controller is \
         made for. <b>Jacobi</b> (every output read, then every input set: libcosim, parallel masters) \
         gives the plant a <code>tau</code> read before the measurement at that point reached the \
         controller; the controller's <code>ctrl.delay</code> (Enumeration <code>off</code>, \
         <code>on</code>, <code>auto</code>; default <code>auto</code>) handles it: with <code>auto</code>, \
         when its outputs are read at a sample instant and no measured input was set since the last \
         <code>fmi2DoStep</code>, it predicts the state there from its last sample, its robot model \
         (one step of the plant's default integrator over the sample) and the torque held since, and computes <code>tau</code> \
         for that state; once the inputs are set a read gives the Gauss-Seidel torque again. The torque \
         the controller takes as held (what its next prediction integrates) is the predicted one when an \
         output was read before the inputs were set, else the one of the inputs, so a Gauss-Seidel master \
         computes no prediction at all. <code>on</code> always predicts, <code>off</code> never (the torque \
         is then one step late and the default scenario ends 0.1 m off). A prediction costs about one plant \
         step. Measured on 3 s of the default scenario: Jacobi with the prediction follows the \
         Gauss-Seidel loop to 1e-12 rad.</p>\n\
         <p>The controller is a sampled-data system with period <code>ctrl.Ts</code> (default 1 ms): it \
         samples its inputs and computes its outputs only at <code>startTime + k Ts</code> (<code>k</code> \
         an integer; a communication point within 1e-3 <code>Ts</code> of one is that instant) and holds \
         them in between, so any communication steps that land on those instants give the same loop, \
         whatever the master's time arithmetic and start time. The task starts at <code>startTime + \
         task.t0</code>. A step that jumps over an instant is done, but the controller samples at its end \
         only: the first such step answers <code>fmi2Warning</code> with a message under \
         <code>logStatusWarning</code>, and <code>fmi2Terminate</code> answers <code>fmi2Warning</code> \
         with their count. Until every measured input (<code>q</code>, <code>qd</code>, \
         <code>base.*</code>, <code>ee.*</code>) was set once, every output read and every step answers \
         <code>fmi2Warning</code>: the outputs come from the inputs' start values (the message, logged \
         once, names the inputs; pass the plant's outputs in Initialization Mode). The plant is accurate \
         at any step with its default integrator (<code>solver = 4</code>).</p>\n",
    );
}

/// The section on Model Exchange of an FMU that implements it, in the
/// functions of `version`: the plant's continuous states, or the
/// controller as a discrete-time FMU with time events.
fn model_exchange(h: &mut String, md: &ModelDescription, version: FmiVersion) {
    if md.model_exchange.is_none() {
        return;
    }
    let v3 = version == FmiVersion::V3;
    let f = |two: &'static str, three: &'static str| if v3 { three } else { two };
    let instantiate = f(
        "<code>fmi2Instantiate</code> with <code>fmi2ModelExchange</code>",
        "<code>fmi3InstantiateModelExchange</code>",
    );
    let update = f("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates");
    let (exit, set_time, error) = (
        f("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
        f("fmi2SetTime", "fmi3SetTime"),
        f("fmi2Error", "fmi3Error"),
    );
    let _ = write!(
        h,
        "<h2 id=\"model-exchange\">Model Exchange</h2>\n<p>The same binary also implements Model Exchange ({instantiate}). "
    );
    if !md.model_structure.derivatives.is_empty() {
        let _ = writeln!(
            h,
            "The host integrates the plant's {} continuous states (<code>state.x</code>, \
             <code>state.xd</code>: the bending coordinates and their rates; <code>state.r0</code>: the \
             base position; <code>state.quat</code>: the base attitude) with its own solver; each \
             derivative evaluation is one evaluation of the dynamics, and <code>solver</code>, \
             <code>h_max</code> and <code>tol</code> have no role. The plant has no event indicators \
             and no time events. With the controller as Model Exchange too, the host integrates the \
             plant between the controller's time events, <code>tau</code> held.</p>",
            md.model_structure.derivatives.len()
        );
        return;
    }
    let _ = writeln!(
        h,
        "The controller is then a discrete-time FMU: no continuous states, no event indicators. Its \
         first sample is taken in the event iteration (<code>{update}</code>) right after \
         <code>{exit}</code>, at <code>startTime</code>; each event iteration at a sample instant \
         <code>startTime + k ctrl.Ts</code> samples the measured inputs set by then and computes \
         <code>tau</code> and every other output, which stay constant until the next instant (the \
         outputs are declared <code>variability=\"discrete\"</code>). An input set in Continuous-Time \
         Mode, or an event iteration between two instants, changes no output; a repeated event \
         iteration at one instant samples the inputs set last. Every event iteration announces the next \
         instant as its time event, <code>nextEventTime = startTime + (k+1) ctrl.Ts</code> computed \
         from the integer sample count, which the host handles there: <code>{set_time}</code> past it \
         holds the outputs (an integrator may evaluate past the event and interpolate back, as CVode \
         without a stop time does), an event iteration after the instant skipped its sample and is \
         <code>{error}</code> with a message. The samples, the held-step correction \
         (<code>ctrl.zoh_comp</code>, from the angles of the previous sample) and the parameter \
         contract (checked at every sample) are those of Co-Simulation: for the same inputs at every \
         instant the outputs equal those of a Co-Simulation controller under a Gauss-Seidel master, \
         bit for bit. <code>ctrl.delay</code> is ignored: the event iteration gives the inputs of the \
         instant, there is nothing to predict. The FMU state can be saved, restored and serialized \
         under Model Exchange; a state is restored only into an instance of the interface type it was \
         taken on.</p>"
    );
}

/// The FMI 2.0 documentation page of `md`.
pub fn index_html(md: &ModelDescription) -> String {
    index_html_for(md, FmiVersion::V2)
}

/// The section on the directional derivatives of an FMU that provides them
/// (`providesDirectionalDerivative` in `<CoSimulation>` or
/// `<ModelExchange>`); nothing otherwise.
fn directional_derivatives(h: &mut String, md: &ModelDescription, version: FmiVersion) {
    let me = md
        .model_exchange
        .as_ref()
        .is_some_and(|me| me.provides_directional_derivative);
    if !(me || md.co_simulation.provides_directional_derivative) {
        return;
    }
    let f = match version {
        FmiVersion::V2 => "fmi2GetDirectionalDerivative",
        FmiVersion::V3 => "fmi3GetDirectionalDerivative",
    };
    let _ = writeln!(
        h,
        "<h2>Directional derivatives</h2>\n<p><code>{f}</code> gives the partial derivatives \
         of unknowns with respect to knowns along a seed at the current point. Under Model \
         Exchange the unknowns are the state derivatives and the Real outputs (in \
         Initialization Mode every initial unknown) and the knowns the continuous states and \
         the inputs; under Co-Simulation the unknowns are the outputs at the current \
         communication point and the knowns the inputs. Any other variable, a NaN seed or \
         NULL arrays are an error with a message. The call leaves the instance as it was.</p>\n\
         <p>They are computed from the model's equations, never by an integrator: the parts \
         known in closed form exactly (the rates of the positions, the stiff elastic part of \
         the accelerations), the rest by one central difference along the seed with steps of \
         6e-6 of the nominal values. One call costs about three evaluations of the \
         right-hand side. The <code>dependencies</code> of the outputs in the \
         modelDescription.xml list exactly the states and inputs each is computed from.</p>\n\
         <p>The linear model <code>A, B, C, D</code> at an operating point follows from one \
         call per state and input; the project's packager writes it as CSV with the \
         eigenvalues of <code>A</code>: <code>fmu-build linearize --q ... --out DIR</code>.</p>"
    );
}

/// The documentation page of the `version` archive of `md`. The FMI 3.0
/// page is the FMI 2.0 one with the FMI 3.0 names of the functions, binary
/// folder and token, plus a section on the FMI 3.0 variables.
pub fn index_html_for(md: &ModelDescription, version: FmiVersion) -> String {
    let cs = &md.co_simulation;
    let id = esc(&cs.model_identifier);
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>{name} ({id}) - FMU documentation</title>\n<style>{STYLE}</style>\n</head>\n<body>\n\
         <h1>{name}</h1>\n",
        name = esc(&md.model_name),
    );
    if crate::terminals::covers(&cs.model_identifier) {
        let icon = match version {
            FmiVersion::V2 => format!("../{}", crate::terminals::MODEL_PNG),
            FmiVersion::V3 => format!("../{}", crate::terminals::ICON_PNG),
        };
        let _ = writeln!(
            h,
            "<p><img src=\"{icon}\" alt=\"icon of {id}\" width=\"100\"></p>"
        );
    }
    if !md.description.is_empty() {
        let _ = writeln!(h, "<p>{}</p>", esc(&md.description));
    }
    match version {
        FmiVersion::V2 => {
            let _ = writeln!(
                h,
                "<p>This is an FMI 2.0 Co-Simulation FMU (model identifier <code>{id}</code>) for \
                 64-bit Linux. The binary <code>binaries/linux64/{id}.so</code> implements the \
                 model; an importer sets parameters and inputs, calls <code>fmi2DoStep</code> and \
                 reads the outputs. The modelDescription.xml and this page are generated from the \
                 same variable table.</p>"
            );
        }
        FmiVersion::V3 => {
            let _ = writeln!(
                h,
                "<p>This is an FMI 3.0 Co-Simulation FMU (model identifier <code>{id}</code>) for \
                 64-bit Linux. The binary <code>binaries/x86_64-linux/{id}.so</code> implements the \
                 model (the same binary as in the FMI 2.0 archive); an importer sets parameters and \
                 inputs, calls <code>fmi3DoStep</code> and reads the outputs. The modelDescription.xml \
                 and this page are generated from the same variable table; the section \
                 <a href=\"#fmi3\">FMI 3.0 variables</a> shows how the FMI 2.0 scalars below form \
                 the FMI 3.0 variables.</p>"
            );
        }
    }

    if md.model_exchange.is_some() {
        h.push_str(
            "<p>The same binary and variables also serve Model Exchange: see \
             <a href=\"#model-exchange\">Model Exchange</a>.</p>\n",
        );
    }
    h.push_str("<h2>Overview</h2>\n<table>\n");
    let mut info = vec![
        ("Model name", esc(&md.model_name)),
        ("Model identifier", format!("<code>{id}</code>")),
        (
            "FMI version",
            if md.model_exchange.is_some() {
                format!("{} (Co-Simulation and Model Exchange)", version.label())
            } else {
                format!("{} (Co-Simulation)", version.label())
            },
        ),
    ];
    match version {
        FmiVersion::V2 => info.push(("GUID", format!("<code>{}</code>", esc(&md.guid)))),
        FmiVersion::V3 => {
            let token = version.token(md).unwrap_or_default();
            info.push((
                "Instantiation token",
                format!("<code>{}</code>", esc(&token)),
            ));
        }
    }
    for (k, v) in [
        ("Version", &md.version),
        ("Author", &md.author),
        ("Generated by", &md.generation_tool),
    ] {
        if !v.is_empty() {
            info.push((k, esc(v)));
        }
    }
    let flags: Vec<&str> = [
        (
            cs.can_handle_variable_communication_step_size,
            "variable communication step size",
        ),
        (cs.can_interpolate_inputs, "input interpolation"),
        (cs.can_get_and_set_fmu_state, "get/set FMU state"),
        (cs.can_serialize_fmu_state, "serialize FMU state"),
        (
            cs.provides_directional_derivative,
            "directional derivatives",
        ),
        (
            cs.can_be_instantiated_only_once_per_process,
            "only one instance per process",
        ),
        (cs.needs_execution_tool, "needs an execution tool"),
    ]
    .into_iter()
    .filter_map(|(on, s)| on.then_some(s))
    .collect();
    info.push((
        "Capabilities",
        if flags.is_empty() {
            "none".into()
        } else {
            flags.join(", ")
        },
    ));
    for (k, v) in info {
        let _ = writeln!(h, "<tr><th>{k}</th><td>{v}</td></tr>");
    }
    h.push_str("</table>\n");

    match version {
        FmiVersion::V2 => connecting(&mut h, md),
        FmiVersion::V3 => {
            // The same text with the FMI 3.0 functions (fmi3DoStep,
            // fmi3Error, ...), which play the same roles.
            let mut c = String::new();
            connecting(&mut c, md);
            h.push_str(&c.replace("fmi2", "fmi3"));
        }
    }
    model_exchange(&mut h, md, version);

    directional_derivatives(&mut h, md, version);

    let _ = writeln!(h, "<h2>Variables ({})</h2>", md.variables.len());
    h.push_str(
        "<table>\n<tr><th>Name</th><th>Causality</th><th>Variability</th><th>Initial</th>\
         <th>Type</th><th>Unit</th><th>Start</th><th>Range</th><th>Description</th></tr>\n",
    );
    let ranges = spacerobot::fmus::ranges(md);
    for v in &md.variables {
        row(
            &mut h,
            &[
                format!("<code>{}</code>", esc(&v.name)),
                causality_str(v.causality).into(),
                variability_str(v.variability).into(),
                v.initial.map(initial_str).unwrap_or("").into(),
                type_name(v).into(),
                unit_text(v),
                start_text(md, v),
                ranges
                    .and_then(|r| r.describe(v.value_reference))
                    .map(esc)
                    .unwrap_or_default(),
                esc(&v.description),
            ],
        );
    }
    h.push_str("</table>\n");

    if version == FmiVersion::V3 {
        fmi3_section(&mut h, md);
    }

    if !md.units.is_empty() {
        h.push_str(
            "<h2>Units</h2>\n<table>\n<tr><th>Unit</th><th>In SI base units</th>\
             <th>Display units</th></tr>\n",
        );
        for u in &md.units {
            let b = &u.base;
            let mut si: Vec<String> = b
                .exponents()
                .into_iter()
                .filter(|(_, e)| *e != 0)
                .map(|(n, e)| {
                    if e == 1 {
                        n.to_string()
                    } else {
                        format!("{n}<sup>{e}</sup>")
                    }
                })
                .collect();
            if si.is_empty() {
                si.push("1".into());
            }
            let mut base = si.join("&middot;");
            if b.effective_factor() != 1.0 {
                base = format!("{} &times; {base}", format_real(b.effective_factor()));
            }
            if b.offset != 0.0 {
                base = format!("{base} + {}", format_real(b.offset));
            }
            let disp: Vec<String> = u
                .display_units
                .iter()
                .map(|d| {
                    let mut s = format!(
                        "{}: value = {} &times; value in {}",
                        esc(&d.name),
                        format_real(d.factor),
                        esc(&u.name)
                    );
                    if d.offset != 0.0 {
                        let _ = write!(s, " + {}", format_real(d.offset));
                    }
                    s
                })
                .collect();
            row(&mut h, &[esc(&u.name), base, disp.join("<br>")]);
        }
        h.push_str("</table>\n");
    }

    if let Some(de) = &md.default_experiment {
        h.push_str("<h2>Default experiment</h2>\n<table>\n");
        for (k, v) in [
            ("Start time", de.start_time),
            ("Stop time", de.stop_time),
            ("Tolerance", de.tolerance),
            ("Step size", de.step_size),
        ] {
            if let Some(x) = v {
                let _ = writeln!(
                    h,
                    "<tr><th>{k}</th><td class=\"num\">{}</td></tr>",
                    format_real(x)
                );
            }
        }
        h.push_str("</table>\n");
    }

    if !md.log_categories.is_empty() {
        h.push_str(
            "<h2>Log categories</h2>\n<table>\n<tr><th>Category</th><th>Description</th></tr>\n",
        );
        for c in &md.log_categories {
            row(
                &mut h,
                &[
                    format!("<code>{}</code>", esc(&c.name)),
                    esc(&c.description),
                ],
            );
        }
        h.push_str("</table>\n");
    }

    let id = md.co_simulation.model_identifier.as_str();
    if crate::lsref::covers(id) {
        let stimulus = if crate::lsref::has_stimulus(id) {
            format!(
                ", with the measured inputs of <code>{id}_in.csv</code> (the plant's outputs in the closed \
                 loop of both FMUs) set in Initialization Mode and before every step, interpolated linearly"
            )
        } else {
            ", with the inputs at their start values".to_string()
        };
        let _ = write!(
            h,
            "<h2>Reference results</h2>\n<p><code>{folder}/</code> holds the results of the \
             DefaultExperiment, <code>{id}_out.csv</code> (parameters at their start values{stimulus}; \
             outputs every {every} communication steps), listed in <code>fmi-ls-manifest.xml</code> as the \
             layered standard fmi-ls-ref (draft {ver}) describes. A re-simulation from these files matches \
             when every value y satisfies |y - r| &lt;= {rtol:e} |r| + {atol:e} for the reference r; \
             fmpy reproduces them bit for bit.</p>\n",
            folder = crate::lsref::FOLDER,
            every = crate::lsref::RECORD_EVERY,
            ver = crate::lsref::LS_VERSION,
            rtol = crate::lsref::REL_TOL,
            atol = crate::lsref::ABS_TOL,
        );
    }
    if version == FmiVersion::V3 && crate::terminals::covers(id) {
        if let Ok(ts) = crate::terminals::terminals() {
            h.push_str(
                "<h2>Terminals</h2>\n<p><code>terminalsAndIcons/terminalsAndIcons.xml</code> declares two \
                 terminals that both FMUs carry with the same members (<code>matchingRule=\"plug\"</code>), \
                 so a tool connects the plant and the controller with one connection each:</p>\n<table>\n\
                 <tr><th>Terminal</th><th>terminalKind</th><th>Members</th></tr>\n",
            );
            for t in &ts {
                let members: Vec<String> = t
                    .members
                    .iter()
                    .map(|m| format!("<code>{}</code>", esc(m)))
                    .collect();
                row(
                    &mut h,
                    &[
                        format!("<code>{}</code>", t.name),
                        format!("<code>{}</code>", t.kind),
                        members.join(", "),
                    ],
                );
            }
            h.push_str("</table>\n");
        }
    }
    h.push_str(
        "<h2>Build and licenses</h2>\n<p><a href=\"build.txt\"><code>build.txt</code></a> beside this page \
         gives the crate version, git commit, target triple, compiler and cargo profile the binary was built \
         with (not the modelDescription: its GUID would change with every commit). \
         <a href=\"licenses/README.txt\"><code>licenses/</code></a> holds the project's license (MIT OR \
         Apache-2.0) and the license files of every crate compiled into the binary, listed in its \
         <code>README.txt</code>.</p>\n",
    );
    let _ = write!(
        h,
        "<h2>Reference</h2>\n<p>{}</p>\n</body>\n</html>\n",
        esc(PAPER)
    );
    h
}

/// `q[1]`, `q[6]`: the first and last FMI 2.0 scalar of an array as text.
fn element_range(md: &ModelDescription, elements: &[usize]) -> (String, String) {
    let first = &md.variables[elements[0]];
    let last = &md.variables[elements[elements.len() - 1]];
    (
        format!("{} ({})", first.name, first.value_reference),
        format!("{} ({})", last.name, last.value_reference),
    )
}

/// The FMI 3.0 page's section on its variables: the rules and the arrays.
fn fmi3_section(h: &mut String, md: &ModelDescription) {
    let Ok(v3) = view(md) else {
        return;
    };
    let arrays: Vec<_> = v3.variables.iter().filter(|v| v.is_array).collect();
    let _ = writeln!(
        h,
        "<h2 id=\"fmi3\">FMI 3.0 variables ({})</h2>\n\
         <p>The FMI 3.0 modelDescription.xml declares the independent variable \
         <code>{TIME_NAME}</code> (<code>Float64</code>, value reference {}), then the variables \
         above in the same order with FMI 3.0 types: Real as <code>Float64</code>, Integer as \
         <code>Int32</code>, Enumeration as <code>Enumeration</code> (read and set with \
         <code>fmi3GetInt64</code>/<code>fmi3SetInt64</code>), Boolean as <code>Boolean</code>. \
         Each run of scalars <code>x[1]</code> ... <code>x[n]</code> is one array \
         <code>x</code> of dimension n, whose value reference is that of <code>x[1]</code>; element k \
         is <code>x[k]</code>. The other variables keep their names and value references. \
         The <code>ModelStructure</code> dependencies are given per variable (value references) and, \
         per element, by <code>fmi3GetVariableDependencies</code>.</p>",
        v3.variables.len() + 1,
        v3.time_value_reference
    );
    if arrays.is_empty() {
        return;
    }
    h.push_str(
        "<table>\n<tr><th>FMI 3.0 array</th><th>Type</th><th>Dimension</th>\
         <th>Value reference</th><th>FMI 2.0 elements (value references)</th></tr>\n",
    );
    for a in arrays {
        let (first, last) = element_range(md, &a.elements);
        row(
            h,
            &[
                format!("<code>{}</code>", esc(&a.name)),
                a.var_type.name().into(),
                a.len().to_string(),
                a.value_reference.to_string(),
                if a.len() == 1 {
                    format!("<code>{}</code>", esc(&first))
                } else {
                    format!(
                        "<code>{}</code> ... <code>{}</code>",
                        esc(&first),
                        esc(&last)
                    )
                },
            ],
        );
    }
    h.push_str("</table>\n");
}

/// The FMI 3.0 arrays of `md` as a Markdown table (for `docs/variables.md`).
fn fmi3_markdown(h: &mut String, md: &ModelDescription, v3: &View3) {
    let arrays: Vec<_> = v3.variables.iter().filter(|v| v.is_array).collect();
    let _ = write!(
        h,
        "\n### FMI 3.0 ({} variables)\n\n\
         The FMI 3.0 archive declares `{TIME_NAME}` (value reference {}) first, then the variables \
         above in order; these runs of scalars are arrays (value reference of the first element), \
         every other variable keeps its name and value reference.\n\n",
        v3.variables.len() + 1,
        v3.time_value_reference
    );
    if arrays.is_empty() {
        return;
    }
    h.push_str(
        "| FMI 3.0 array | Type | Dimension | Value reference | FMI 2.0 elements (value references) |\n\
         | --- | --- | --- | --- | --- |\n",
    );
    for a in arrays {
        let (first, last) = element_range(md, &a.elements);
        let elements = if a.len() == 1 {
            format!("`{first}`")
        } else {
            format!("`{first}` ... `{last}`")
        };
        let _ = writeln!(
            h,
            "| `{}` | {} | {} | {} | {} |",
            a.name,
            a.var_type.name(),
            a.len(),
            a.value_reference,
            md_cell(&elements)
        );
    }
}

/// A Markdown table cell: `|` escaped, line breaks as spaces.
fn md_cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// `docs/variables.md`: every variable of every FMU in `mds` (name,
/// causality, variability, type, unit, start, range, description), generated
/// from the declarations like the modelDescriptions and checked in beside
/// them.
pub fn variables_markdown(mds: &[&ModelDescription]) -> String {
    let mut h = String::from(
        "# The FMUs' variables\n\n\
         Generated from the FMUs' declarations (`src/fmus/`) by \
         `cargo run -p fmu-build -- xml`, like `modelDescription/generated/`; do not edit. \
         `docs/interface.md` explains the conventions, `docs/coupling.md` the connections.\n",
    );
    for md in mds {
        let ranges = spacerobot::fmus::ranges(md);
        let _ = write!(
            h,
            "\n## {} ({} variables)\n\n{}\n\n\
             | Name | Causality | Variability | Type | Unit | Start | Range | Description |\n\
             | --- | --- | --- | --- | --- | --- | --- | --- |\n",
            md.model_name,
            md.variables.len(),
            md.description
        );
        for v in &md.variables {
            let unit = match &v.var_type {
                VarType::Real { unit: Some(u), .. } => u.as_str(),
                _ => "",
            };
            let range = ranges
                .and_then(|r| r.describe(v.value_reference))
                .unwrap_or("");
            let _ = writeln!(
                h,
                "| `{}` | {} | {} | {} | {} | {} | {} | {} |",
                v.name,
                causality_str(v.causality),
                variability_str(v.variability),
                type_name(v),
                md_cell(unit),
                md_cell(&start_text(md, v)),
                md_cell(range),
                md_cell(&v.description)
            );
        }
        if let Ok(v3) = view(md) {
            fmi3_markdown(&mut h, md, &v3);
        }
    }
    h
}
