//! The FMI 3.0 methods of [`Instance`] (FMI 3.0 standard, sections 2.3 and
//! 4.2), where FMI 3.0 differs from FMI 2.0: instantiation by token, the
//! experiment passed to `fmi3EnterInitializationMode`, array variables and
//! their types at the getters and setters, variable dependencies, the
//! outputs of `fmi3DoStep`, and the functions of features this FMU does not
//! have. Every other FMI 3.0 function is its FMI 2.0 method, named and
//! checked through [`Func::in_api`].

use std::fmt;

use model_description::fmi3::{Type3, Variable3};

use super::*;
use crate::index::{index3, Target3};
use crate::logging::ListItem;
use crate::types::Fmi3DependencyKind;

/// `Display` of an FMI 3.0 variable for messages: `'q' (vr 12, 6 elements)`.
struct Var3Name<'a>(&'a Variable3);

impl fmt::Display for Var3Name<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v.is_array {
            write!(
                f,
                "'{}' (vr {}, {} elements)",
                v.name,
                v.value_reference,
                v.len()
            )
        } else {
            write!(f, "'{}' (vr {})", v.name, v.value_reference)
        }
    }
}

/// The outputs of `fmi3DoStep`, each `None` for a NULL pointer.
pub struct StepOutputs<'a> {
    pub event_handling_needed: Option<&'a mut bool>,
    pub terminate_simulation: Option<&'a mut bool>,
    pub early_return: Option<&'a mut bool>,
    pub last_successful_time: Option<&'a mut f64>,
}

/// The value arrays of `fmi3GetVariableDependencies`, each `None` for NULL.
pub struct DependencyArrays<'a> {
    pub element_indices_of_dependent: Option<&'a mut [usize]>,
    pub independents: Option<&'a mut [u32]>,
    pub element_indices_of_independents: Option<&'a mut [usize]>,
    pub dependency_kinds: Option<&'a mut [Fmi3DependencyKind]>,
}

impl Instance {
    /// `fmi3InstantiateCoSimulation` (section 4.2.1 of FMI 3.0): finds the
    /// entry whose FMI 3.0 instantiation token is `token`. Refused: event
    /// mode (`eventModeUsed`, this FMU has `hasEventMode="false"`), an
    /// unknown token, a description without an FMI 3.0 view.
    pub fn instantiate3(
        entries: &[FmuEntry],
        instance_name: &str,
        token: &str,
        event_mode_used: bool,
        sink: Option<Box<dyn LogSink>>,
        logging_on: bool,
    ) -> Option<Instance> {
        let mut logger = Logger::for_api(sink, logging_on, Api::Fmi3);
        logger.begin(Func::Instantiate);
        if logger.enabled(LogCategory::Calls) {
            logger.call(format_args!(
                "instanceName=\"{instance_name}\", instantiationToken=\"{token}\", loggingOn={logging_on}, eventModeUsed={event_mode_used}"
            ));
        }
        if event_mode_used {
            instantiate_failed(
                &mut logger,
                format_args!(
                    "eventModeUsed = true, but this FMU has no event mode (hasEventMode=\"false\"): instantiate it with eventModeUsed = false"
                ),
            );
            return None;
        }
        let mut found = None;
        for entry in entries {
            match index3((entry.description)()) {
                Ok(ix) if ix.token == token => {
                    found = Some((entry, ix));
                    break;
                }
                Ok(_) => {}
                Err(e) => {
                    let name = &(entry.description)().model_name;
                    instantiate_failed(
                        &mut logger,
                        format_args!("the FMU '{name}' has no FMI 3.0 interface: {e}"),
                    );
                    return None;
                }
            }
        }
        let Some((entry, ix)) = found else {
            instantiate_failed(
                &mut logger,
                format_args!(
                    "instantiationToken \"{token}\" does not match the token of any FMU in this binary (use the instantiationToken of its FMI 3.0 modelDescription.xml)"
                ),
            );
            return None;
        };
        Self::build(entry, instance_name, logger, Some(ix))
    }

    /// The FMI 3.0 variables; `None` logs the error (an instance of FMI 2.0
    /// called through an FMI 3.0 function).
    fn index3_or_fail(&mut self) -> Result<&'static Index3, Fmi2Status> {
        match self.fmi3 {
            Some(ix) => Ok(ix),
            None => Err(self.fail(format_args!(
                "this instance was created by fmi2Instantiate; FMI 3.0 functions need an instance of fmi3InstantiateCoSimulation"
            ))),
        }
    }

    /// `fmi3EnterInitializationMode`: the experiment (as FMI 2.0's
    /// `fmi2SetupExperiment` takes it), then initialization mode.
    pub fn enter_initialization_mode3(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::EnterInitializationMode,
            "tolerance={}, startTime={}, stopTime={}",
            OptNum(tolerance),
            Num(start_time),
            OptNum(stop_time)
        );
        if let Err(status) = self.apply_setup(tolerance, start_time, stop_time) {
            return status;
        }
        self.layer.machine = MachineState::InitializationMode;
        self.done()
    }

    // ----- getters and setters (FMI 3.0 section 2.2.6.2) ----------------

    #[cold]
    fn wrong_type3(&mut self, var: &Variable3, ty: Type3) -> Fmi2Status {
        self.fail(format_args!(
            "variable {} is of type {}, not {}",
            Var3Name(var),
            var.var_type.name(),
            ty.name()
        ))
    }

    #[cold]
    fn unknown_vr3(&mut self, vr: u32, ty: &str) -> Fmi2Status {
        self.fail(format_args!(
            "unknown value reference {vr} for a variable of type {ty}"
        ))
    }

    #[cold]
    fn wrong_count3(&mut self, n_values: usize, needed: usize) -> Fmi2Status {
        self.fail(format_args!(
            "nValues = {n_values}, but the value references address {needed} values (an array counts all its elements)"
        ))
    }

    /// A getter of FMI 3.0 type `ty`: every value reference a variable of
    /// that type (or `time`, for Float64), its elements written in order;
    /// the number of values must be `nValues`.
    fn get3<O: Copy>(
        &mut self,
        ty: Type3,
        vr: Option<&[u32]>,
        values: Option<&mut [O]>,
        get: fn(&mut dyn FmuModel, u32) -> O,
        time: fn(f64) -> Option<O>,
    ) -> Fmi2Status {
        let ix = match self.index3_or_fail() {
            Ok(ix) => ix,
            Err(s) => return s,
        };
        let Some(vr) = vr else {
            return self.null_arg("valueReferences");
        };
        let Some(values) = values else {
            return self.null_arg("values");
        };
        let mut k = 0;
        for &r in vr {
            match ix.target(r) {
                Some(Target3::Time) => match time(self.layer.time) {
                    Some(t) if k < values.len() => {
                        values[k] = t;
                        k += 1;
                    }
                    Some(_) => k += 1,
                    None => {
                        return self.fail(format_args!(
                            "variable 'time' (vr {r}) is of type Float64, not {}",
                            ty.name()
                        ))
                    }
                },
                Some(Target3::Variable(var)) => {
                    if var.var_type != ty {
                        return self.wrong_type3(var, ty);
                    }
                    if k + var.len() <= values.len() {
                        for (out, &pos) in values[k..].iter_mut().zip(&var.elements) {
                            let r2 = self.description.variables[pos].value_reference;
                            *out = get(&mut *self.model, r2);
                        }
                    }
                    k += var.len();
                }
                None => return self.unknown_vr3(r, ty.name()),
            }
        }
        if k != values.len() {
            return self.wrong_count3(values.len(), k);
        }
        self.done()
    }

    /// A setter of FMI 3.0 type `ty`: the value references expanded into
    /// their FMI 2.0 elements, then FMI 2.0's checked, all-or-nothing
    /// [`Instance::set_values`].
    #[allow(clippy::too_many_arguments)]
    fn set3<I: Copy + ListItem, T: Copy>(
        &mut self,
        ty: Type3,
        vr: Option<&[u32]>,
        values: Option<&[I]>,
        invalid: fn(I) -> Option<&'static str>,
        conv: fn(I) -> T,
        get: fn(&mut dyn FmuModel, u32) -> T,
        set: fn(&mut dyn FmuModel, u32, T) -> ModelResult,
        scratch: fn(&mut Self) -> &mut Vec<T>,
    ) -> Fmi2Status {
        let ix = match self.index3_or_fail() {
            Ok(ix) => ix,
            Err(s) => return s,
        };
        let Some(vr) = vr else {
            return self.null_arg("valueReferences");
        };
        let Some(values) = values else {
            return self.null_arg("values");
        };
        let mut elements = std::mem::take(&mut self.scratch_vr);
        elements.clear();
        for &r in vr {
            match ix.target(r) {
                Some(Target3::Time) => {
                    self.scratch_vr = elements;
                    return self.fail(format_args!(
                        "variable 'time' (vr {r}) is the independent variable and cannot be set; nothing was set"
                    ));
                }
                Some(Target3::Variable(var)) if var.var_type != ty => {
                    self.scratch_vr = elements;
                    return self.wrong_type3(var, ty);
                }
                Some(Target3::Variable(var)) => elements.extend(
                    var.elements
                        .iter()
                        .map(|&pos| self.description.variables[pos].value_reference),
                ),
                None => {
                    self.scratch_vr = elements;
                    return self.unknown_vr3(r, ty.name());
                }
            }
        }
        let status = if elements.len() != values.len() {
            self.wrong_count3(values.len(), elements.len())
        } else {
            let kind = match ty {
                Type3::Float64 => Kind::Real,
                Type3::Int32 | Type3::Enumeration => Kind::Integer,
                Type3::Boolean => Kind::Boolean,
            };
            self.set_values(
                kind,
                Some(&elements),
                Some(values),
                invalid,
                conv,
                get,
                set,
                scratch,
            )
        };
        self.scratch_vr = elements;
        status
    }

    /// `fmi3GetFloat64` (Float64 variables and `time`).
    pub fn get_float64(&mut self, vr: Option<&[u32]>, values: Option<&mut [f64]>) -> Fmi2Status {
        enter!(self, Func::GetReal, "valueReferences={}", OptList(vr));
        if let Err(status) = self.refresh_outputs(vr) {
            return status;
        }
        self.get3(Type3::Float64, vr, values, |m, r| m.get_real(r), Some)
    }

    /// `fmi3GetInt32` (Int32 variables).
    pub fn get_int32(&mut self, vr: Option<&[u32]>, values: Option<&mut [i32]>) -> Fmi2Status {
        enter!(self, Func::GetInteger, "valueReferences={}", OptList(vr));
        self.get3(Type3::Int32, vr, values, |m, r| m.get_integer(r), |_| None)
    }

    /// `fmi3GetInt64` (Enumeration variables, whose values are `fmi3Int64`).
    pub fn get_int64(&mut self, vr: Option<&[u32]>, values: Option<&mut [i64]>) -> Fmi2Status {
        enter!(self, Func::Fmi3GetInt64, "valueReferences={}", OptList(vr));
        self.get3(
            Type3::Enumeration,
            vr,
            values,
            |m, r| i64::from(m.get_integer(r)),
            |_| None,
        )
    }

    /// `fmi3GetBoolean` (C `bool`, written as 0 or 1).
    pub fn get_boolean3(&mut self, vr: Option<&[u32]>, values: Option<&mut [bool]>) -> Fmi2Status {
        enter!(self, Func::GetBoolean, "valueReferences={}", OptList(vr));
        self.get3(
            Type3::Boolean,
            vr,
            values,
            |m, r| m.get_boolean(r),
            |_| None,
        )
    }

    /// `fmi3SetFloat64`: NaN and ±Inf are rejected.
    pub fn set_float64(&mut self, vr: Option<&[u32]>, values: Option<&[f64]>) -> Fmi2Status {
        enter!(
            self,
            Func::SetReal,
            "valueReferences={}, values={}",
            OptList(vr),
            OptList(values)
        );
        self.set3(
            Type3::Float64,
            vr,
            values,
            |v| (!v.is_finite()).then_some("is not finite"),
            |v| v,
            |m, r| m.get_real(r),
            |m, r, v| m.set_real(r, v),
            |s| &mut s.scratch_real,
        )
    }

    /// `fmi3SetInt32`.
    pub fn set_int32(&mut self, vr: Option<&[u32]>, values: Option<&[i32]>) -> Fmi2Status {
        enter!(
            self,
            Func::SetInteger,
            "valueReferences={}, values={}",
            OptList(vr),
            OptList(values)
        );
        self.set3(
            Type3::Int32,
            vr,
            values,
            |_| None,
            |v| v,
            |m, r| m.get_integer(r),
            |m, r, v| m.set_integer(r, v),
            |s| &mut s.scratch_int,
        )
    }

    /// `fmi3SetInt64` (Enumerations; a value outside the 32-bit range no
    /// item can have is rejected before the model sees it).
    pub fn set_int64(&mut self, vr: Option<&[u32]>, values: Option<&[i64]>) -> Fmi2Status {
        enter!(
            self,
            Func::Fmi3SetInt64,
            "valueReferences={}, values={}",
            OptList(vr),
            OptList(values)
        );
        self.set3(
            Type3::Enumeration,
            vr,
            values,
            |v| {
                i32::try_from(v).is_err().then_some(
                    "is no item of the Enumeration (out of the 32-bit range of its items)",
                )
            },
            |v| v as i32,
            |m, r| m.get_integer(r),
            |m, r, v| m.set_integer(r, v),
            |s| &mut s.scratch_int,
        )
    }

    /// `fmi3SetBoolean`: each value a C `bool` byte; one other than 0 or 1 is
    /// rejected.
    pub fn set_boolean3(&mut self, vr: Option<&[u32]>, values: Option<&[u8]>) -> Fmi2Status {
        enter!(
            self,
            Func::SetBoolean,
            "valueReferences={}, values={}",
            OptList(vr),
            OptList(values)
        );
        self.set3(
            Type3::Boolean,
            vr,
            values,
            |v| (v > 1).then_some("is not a C bool (0 or 1)"),
            |v| v != 0,
            |m, r| m.get_boolean(r),
            |m, r, v| m.set_boolean(r, v),
            |s| &mut s.scratch_bool,
        )
    }

    /// A getter or setter of a type this FMU has no variable of (`func`
    /// names it, e.g. `fmi3GetInt8`): no value reference (and no value) is
    /// OK, any value reference is an error naming its variable's type.
    pub fn no_variables_of_type(
        &mut self,
        func: Func,
        type_name: &str,
        vr: Option<&[u32]>,
        n_values: usize,
        values_present: bool,
    ) -> Fmi2Status {
        enter!(self, func, "valueReferences={}", OptList(vr));
        let ix = match self.index3_or_fail() {
            Ok(ix) => ix,
            Err(s) => return s,
        };
        let Some(vr) = vr else {
            return self.null_arg("valueReferences");
        };
        let Some(&r) = vr.first() else {
            if n_values != 0 {
                return self.wrong_count3(n_values, 0);
            }
            return self.done();
        };
        if !values_present {
            return self.null_arg("values");
        }
        match ix.target(r) {
            Some(Target3::Time) => self.fail(format_args!(
                "variable 'time' (vr {r}) is of type Float64, not {type_name} (this FMU has no {type_name} variables)"
            )),
            Some(Target3::Variable(var)) => self.fail(format_args!(
                "variable {} is of type {}, not {type_name} (this FMU has no {type_name} variables)",
                Var3Name(var),
                var.var_type.name()
            )),
            None => self.unknown_vr3(r, type_name),
        }
    }

    // ----- variable dependencies (FMI 3.0 section 2.2.10) -----------------

    /// `fmi3GetNumberOfVariableDependencies`: of an output (at communication
    /// points) or a calculated parameter (at initialization), per element.
    pub fn number_of_variable_dependencies(
        &mut self,
        vr: u32,
        n: Option<&mut usize>,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::Fmi3GetNumberOfVariableDependencies,
            "valueReference={vr}"
        );
        let ix = match self.index3_or_fail() {
            Ok(ix) => ix,
            Err(s) => return s,
        };
        let Some(n) = n else {
            return self.null_arg("nDependencies");
        };
        match ix.dependencies(vr) {
            Ok(deps) => {
                *n = deps.len();
                self.done()
            }
            Err(var) => self.no_dependencies(vr, var),
        }
    }

    #[cold]
    fn no_dependencies(&mut self, vr: u32, var: Option<&Variable3>) -> Fmi2Status {
        match var {
            None => self.fail(format_args!("unknown value reference {vr}")),
            Some(var) => self.fail(format_args!(
                "variable {} is neither an output nor an initial unknown, so it has no dependencies to report",
                Var3Name(var)
            )),
        }
    }

    /// `fmi3GetVariableDependencies`: the arrays must hold exactly
    /// `fmi3GetNumberOfVariableDependencies` entries.
    pub fn variable_dependencies(
        &mut self,
        dependent: u32,
        out: DependencyArrays<'_>,
        n: usize,
    ) -> Fmi2Status {
        enter!(
            self,
            Func::Fmi3GetVariableDependencies,
            "dependent={dependent}, nDependencies={n}"
        );
        let ix = match self.index3_or_fail() {
            Ok(ix) => ix,
            Err(s) => return s,
        };
        let deps = match ix.dependencies(dependent) {
            Ok(d) => d,
            Err(var) => return self.no_dependencies(dependent, var),
        };
        if n != deps.len() {
            return self.fail(format_args!(
                "nDependencies = {n}, but the variable with vr {dependent} has {} (fmi3GetNumberOfVariableDependencies)",
                deps.len()
            ));
        }
        let (Some(ed), Some(ind), Some(ei), Some(kinds)) = (
            out.element_indices_of_dependent,
            out.independents,
            out.element_indices_of_independents,
            out.dependency_kinds,
        ) else {
            return self.null_arg("one of the dependency arrays");
        };
        for (i, d) in deps.iter().enumerate() {
            ed[i] = d.element;
            ind[i] = d.independent;
            ei[i] = d.independent_element;
            kinds[i] = d.kind;
        }
        self.done()
    }

    // ----- stepping (FMI 3.0 section 4.2.1) ----------------------------------

    /// `fmi3DoStep`: FMI 2.0's checks and step; then no event, no request to
    /// terminate, no early return, and the end of the last successful step.
    pub fn do_step3(
        &mut self,
        t: f64,
        h: f64,
        no_set_fmu_state_prior: bool,
        out: StepOutputs<'_>,
    ) -> Fmi2Status {
        let StepOutputs {
            event_handling_needed: Some(event),
            terminate_simulation: Some(terminate),
            early_return: Some(early),
            last_successful_time: Some(last),
        } = out
        else {
            return self.reject(
                Func::DoStep,
                format_args!(
                    "an output argument (eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime) is NULL"
                ),
            );
        };
        let status = self.do_step(t, h, no_set_fmu_state_prior);
        *event = false;
        *terminate = false;
        *early = false;
        *last = self.layer.last_successful_time;
        status
    }

    /// A function of a feature this FMU does not have: `fmi3Error` with
    /// `why` (the table allows every such function in every state, so the
    /// message is this reason, not a state-machine one).
    pub fn unsupported(&mut self, func: Func, why: &str) -> Fmi2Status {
        enter!(self, func);
        self.fail(format_args!("not supported: {why}"))
    }
}
