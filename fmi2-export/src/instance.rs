//! One FMU instance: the FMI 2.0 Co-Simulation state machine around a [`Model`], checked on
//! every call. Everything here is safe Rust on Rust types; [`crate::ffi`] translates C pointers.
//!
//! Two kinds of failure (both `fmi2Error` with the reason logged):
//! - a *rejected* call (wrong state, unknown value reference, non-finite or out-of-range value,
//!   fixed parameter after initialization, bad step size...) has no effect: the instance stays
//!   in its state and remains usable;
//! - a *failed* step (the model cannot continue, e.g. a non-finite state) puts the instance in
//!   the Error state: outputs can still be read, and `fmi2SetFMUstate`, `fmi2Reset` and
//!   `fmi2FreeInstance` recover or end it.

use std::ffi::CString;

use serde::{Deserialize, Serialize};

use crate::abi::{self, fmi2Status};
use crate::variables::{BaseType, Causality, VariableInfo};
use crate::{Context, Model};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
}

impl State {
    fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepComplete => "StepComplete",
            State::Terminated => "Terminated",
            State::Error => "Error",
        }
    }
}

/// Why a call did not return fmi2OK.
#[derive(Debug, Clone, PartialEq)]
pub enum CallError {
    /// The call had no effect; the instance is still usable.
    Rejected(String),
    /// The model failed; the instance is now in the Error state.
    Failed(String),
    /// `fmi2Discard`: the request is not supported, nothing happened.
    Discard(String),
}

pub type CallResult<T = ()> = Result<T, CallError>;

fn reject<T>(message: impl Into<String>) -> CallResult<T> {
    Err(CallError::Rejected(message.into()))
}

const GETTABLE: &[State] = &[
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
    State::Error,
];
const SETTABLE: &[State] = &[State::Instantiated, State::InitializationMode, State::StepComplete];

/// How far `currentCommunicationPoint` may differ from the instance's own time: a millionth
/// of the step (a master that computes t = n h instead of summing steps differs by rounding
/// alone), plus a few units in the last place of t, below which no master can be exact.
/// Absolute and tied to the step, so a clock far from zero cannot go back by a whole step.
fn time_tolerance(time: f64, step: f64) -> f64 {
    let magnitude = time.abs();
    let ulp = f64::from_bits(magnitude.to_bits() + 1) - magnitude;
    1e-6 * step + 4.0 * ulp
}

/// Version of the serialized FMU state layout: bump when the envelope or `SavedState` changes.
pub const STATE_FORMAT_VERSION: u32 = 1;
/// Envelope of a serialized state: version (u32), payload length (u64), CRC-32 of the payload
/// (u32), all little-endian, then the postcard payload.
const STATE_HEADER_BYTES: usize = 4 + 8 + 4;

/// What `fmi2GetFMUstate` saves: the whole model plus the state machine.
#[derive(Clone, Serialize, Deserialize)]
pub struct SavedState<M> {
    guid: String,
    model: M,
    state: State,
    time: f64,
    start_time: f64,
    initialized: bool,
}

/// What a set call may do with one value reference in one state, resolved once per instance
/// from the declarations so that a set call checks each value with one table lookup.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum SetRule {
    Refused,
    /// An input: the value only has to be valid for its type.
    Input,
    /// A parameter: also within its [min, max].
    Parameter,
    /// Another variable with an exact or approximate start value.
    Other,
}

/// Set rules by value reference, for one state.
type SetRules = Box<[(BaseType, SetRule)]>;

/// The set rules in Instantiated, InitializationMode and StepComplete (the settable states).
fn set_rules(variables: &[VariableInfo]) -> [SetRules; 3] {
    let allowed: [fn(&VariableInfo) -> bool; 3] = [
        VariableInfo::settable_when_instantiated,
        VariableInfo::settable_in_initialization,
        VariableInfo::settable_after_initialization,
    ];
    allowed.map(|allowed| {
        variables
            .iter()
            .map(|var| {
                let rule = if !allowed(var) {
                    SetRule::Refused
                } else {
                    match var.causality {
                        Causality::Input => SetRule::Input,
                        Causality::Parameter => SetRule::Parameter,
                        _ => SetRule::Other,
                    }
                };
                (var.base_type, rule)
            })
            .collect()
    })
}

pub struct Instance<M: Model> {
    model: M,
    set_rules: [SetRules; 3],
    pub(crate) ctx: Context,
    pub(crate) state: State,
    time: f64,
    start_time: f64,
    /// `initialize()` has run for the current parameters and inputs.
    initialized: bool,
    /// Inputs were set since the outputs were last computed.
    outputs_stale: bool,
    /// The longest step whose work passed the model's limit since the parameters last
    /// changed (0: none): a step no longer than it needs no new check (see
    /// [`Model::step_work`]), so a fixed-step master pays for the check once.
    checked_step: f64,
    last_step_status: fmi2Status,
    strings: Vec<CString>,
}

/// The first Real output that is not finite, as an error naming it.
fn non_finite_output<M: Model>(model: &M) -> Result<(), String> {
    match model.non_finite_output() {
        Some(vr) => {
            let var = M::variable(vr).expect("the derive names a declared output");
            Err(format!("output '{}' is {}", var.name, model.get_real(vr).unwrap_or(f64::NAN)))
        }
        None => Ok(()),
    }
}

impl<M: Model> Instance<M> {
    pub fn new(ctx: Context) -> Self {
        Instance {
            model: M::default(),
            set_rules: set_rules(M::variables()),
            ctx,
            state: State::Instantiated,
            time: 0.0,
            start_time: 0.0,
            initialized: false,
            outputs_stale: false,
            checked_step: 0.0,
            last_step_status: abi::fmi2OK,
            strings: Vec::new(),
        }
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn state(&self) -> State {
        self.state
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn last_step_status(&self) -> fmi2Status {
        self.last_step_status
    }

    /// Checked on every call, so inlined; the refusal is built only when it happens.
    #[inline]
    fn expect_state(&self, function: &str, allowed: &[State]) -> CallResult {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            Err(self.not_allowed(function, allowed))
        }
    }

    #[cold]
    fn not_allowed(&self, function: &str, allowed: &[State]) -> CallError {
        let names: Vec<&str> = allowed.iter().map(|s| s.name()).collect();
        CallError::Rejected(format!(
            "{function} is not allowed in state {}; allowed in: {}",
            self.state.name(),
            names.join(", ")
        ))
    }

    pub fn set_debug_logging(&mut self, on: bool) -> CallResult {
        self.ctx.set_logging(on);
        Ok(())
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult {
        self.expect_state("fmi2SetupExperiment", &[State::Instantiated])?;
        if !start_time.is_finite() {
            return reject(format!("fmi2SetupExperiment: startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if stop.is_nan() || stop < start_time {
                return reject(format!(
                    "fmi2SetupExperiment: stopTime = {stop} is before startTime = {start_time}"
                ));
            }
        }
        self.start_time = start_time;
        self.time = start_time;
        self.ctx.set_start_time(start_time);
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.expect_state("fmi2EnterInitializationMode", &[State::Instantiated])?;
        self.state = State::InitializationMode;
        self.initialized = false;
        Ok(())
    }

    fn ensure_initialized(&mut self) -> CallResult {
        if !self.initialized {
            self.model.initialize(&self.ctx).map_err(|e| CallError::Rejected(e.0))?;
            non_finite_output(&self.model)
                .map_err(|e| CallError::Rejected(format!("the parameters give a non-finite start: {e}")))?;
            self.initialized = true;
            self.outputs_stale = false;
        }
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.expect_state("fmi2ExitInitializationMode", &[State::InitializationMode])?;
        self.ensure_initialized()
            .map_err(|e| match e {
                CallError::Rejected(m) => CallError::Rejected(format!("fmi2ExitInitializationMode: {m}")),
                other => other,
            })?;
        self.time = self.start_time;
        self.state = State::StepComplete;
        Ok(())
    }

    pub fn do_step(&mut self, current_time: f64, step: f64) -> CallResult {
        self.expect_state("fmi2DoStep", &[State::StepComplete])?;
        if !(step.is_finite() && step > 0.0) {
            return reject(format!("fmi2DoStep: communicationStepSize = {step} must be finite and > 0"));
        }
        if !current_time.is_finite() || (current_time - self.time).abs() > time_tolerance(self.time, step) {
            return reject(format!(
                "fmi2DoStep: currentCommunicationPoint = {current_time} but the instance is at t = {}",
                self.time
            ));
        }
        if step > self.checked_step {
            if let Some(work) = self.model.step_work(step) {
                if !(work.amount <= work.limit) {
                    return reject(format!(
                        "fmi2DoStep: communicationStepSize = {step:e} s needs {:.3e} {}, more than the {:.0e} one DoStep may take \
                         (each call returns in bounded time); split it into smaller communication steps",
                        work.amount, work.unit, work.limit
                    ));
                }
            }
            self.checked_step = step;
        }
        let result = self.model.do_step(&self.ctx, current_time, step).map_err(|e| e.0).and_then(|()| non_finite_output(&self.model));
        match result {
            Ok(()) => {
                self.time = current_time + step;
                self.outputs_stale = false;
                self.last_step_status = abi::fmi2OK;
                Ok(())
            }
            Err(e) => {
                self.time = current_time;
                self.state = State::Error;
                self.last_step_status = abi::fmi2Error;
                Err(CallError::Failed(format!("fmi2DoStep at t = {current_time}: {e}")))
            }
        }
    }

    pub fn terminate(&mut self) -> CallResult {
        self.expect_state("fmi2Terminate", &[State::StepComplete])?;
        self.state = State::Terminated;
        Ok(())
    }

    pub fn reset(&mut self) -> CallResult {
        self.model = M::default();
        self.state = State::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.ctx.set_start_time(0.0);
        self.initialized = false;
        self.outputs_stale = false;
        self.checked_step = 0.0;
        self.last_step_status = abi::fmi2OK;
        Ok(())
    }

    /// The set rule of `vr` as a `base` variable in the present (settable) state.
    fn set_rule(&self, base: BaseType, vr: u32) -> SetRule {
        let rules = match self.state {
            State::Instantiated => &self.set_rules[0],
            State::InitializationMode => &self.set_rules[1],
            _ => &self.set_rules[2],
        };
        match rules.get(vr as usize) {
            Some(&(declared, rule)) if declared == base => rule,
            _ => SetRule::Refused,
        }
    }

    /// Why `vr` cannot be set now: the message is only formatted when a call fails.
    #[cold]
    fn not_settable(&self, function: &str, base: BaseType, vr: u32) -> CallError {
        CallError::Rejected(match M::variable(vr).filter(|v| v.base_type == base) {
            None => format!("{function}: {vr} is not the value reference of a {base:?} variable"),
            Some(var) => format!(
                "{function}: {} '{}' ({}) cannot be set in state {}",
                var.causality_name(),
                var.name,
                var.variability_name(),
                self.state.name()
            ),
        })
    }

    /// Validate a whole set call before applying any of it, so a rejected call changes nothing.
    /// `valid` is the check of the value for its type alone; `check` (given the declaration)
    /// explains a value `valid` refuses and applies the parameters' further checks.
    #[allow(clippy::too_many_arguments)]
    fn set_values<T: Copy>(
        &mut self,
        function: &str,
        base: BaseType,
        vrs: &[u32],
        values: &[T],
        valid: impl Fn(T) -> bool,
        check: impl Fn(&VariableInfo, T) -> Option<String>,
        apply: impl Fn(&mut M, u32, T) -> bool,
    ) -> CallResult {
        self.expect_state(function, SETTABLE)?;
        let (mut any_input, mut all_inputs) = (false, true);
        for (&vr, &value) in vrs.iter().zip(values) {
            let rule = self.set_rule(base, vr);
            if rule == SetRule::Refused {
                return Err(self.not_settable(function, base, vr));
            }
            if rule == SetRule::Parameter || !valid(value) {
                let var = M::variable(vr).expect("a settable value reference is declared");
                if let Some(message) = check(var, value) {
                    return reject(format!("{function}: {message}"));
                }
            }
            any_input |= rule == SetRule::Input;
            all_inputs &= rule == SetRule::Input;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            apply(&mut self.model, vr, value);
        }
        if self.state != State::StepComplete {
            self.initialized = false;
        }
        self.outputs_stale |= any_input;
        if !all_inputs {
            // a parameter (or another variable) may change the work of a step
            self.checked_step = 0.0;
        }
        Ok(())
    }

    fn prepare_get(&mut self, function: &str) -> CallResult {
        self.expect_state(function, GETTABLE)?;
        if self.state == State::InitializationMode {
            self.ensure_initialized()?;
        }
        if self.outputs_stale {
            self.model.update_outputs();
            // Stays stale if refused, so the next get after a corrected input recomputes.
            non_finite_output(&self.model)
                .map_err(|e| CallError::Rejected(format!("{function}: the inputs give a non-finite output: {e}")))?;
            self.outputs_stale = false;
        }
        Ok(())
    }

    /// `fmi2Get*Status` is answered after initialization only (FMI 2.0 state table:
    /// StepComplete and Terminated here, since steps are synchronous).
    pub fn expect_status_query(&self, function: &str) -> CallResult {
        self.expect_state(function, &[State::StepComplete, State::Terminated])
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> CallResult {
        self.prepare_get("fmi2GetReal")?;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = self
                .model
                .get_real(vr)
                .ok_or_else(|| CallError::Rejected(format!("fmi2GetReal: {vr} is not the value reference of a Real variable")))?;
        }
        Ok(())
    }

    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> CallResult {
        self.prepare_get("fmi2GetInteger")?;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = self.model.get_integer(vr).ok_or_else(|| {
                CallError::Rejected(format!("fmi2GetInteger: {vr} is not the value reference of an Integer variable"))
            })?;
        }
        Ok(())
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> CallResult {
        self.prepare_get("fmi2GetBoolean")?;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            *value = self.model.get_boolean(vr).ok_or_else(|| {
                CallError::Rejected(format!("fmi2GetBoolean: {vr} is not the value reference of a Boolean variable"))
            })?;
        }
        Ok(())
    }

    /// The strings stay valid until the next `get_string` call on this instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> CallResult<&[CString]> {
        self.prepare_get("fmi2GetString")?;
        self.strings.clear();
        for &vr in vrs {
            let text = self.model.get_string(vr).ok_or_else(|| {
                CallError::Rejected(format!("fmi2GetString: {vr} is not the value reference of a String variable"))
            })?;
            self.strings.push(CString::new(text.replace('\0', " ")).unwrap_or_default());
        }
        Ok(&self.strings)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        let check = |var: &VariableInfo, value: f64| {
            if !value.is_finite() {
                Some(format!("{} '{}' = {value} is not finite", var.causality_name(), var.name))
            } else if var.causality == Causality::Parameter {
                var.range_violation(value)
            } else {
                None
            }
        };
        self.set_values("fmi2SetReal", BaseType::Real, vrs, values, f64::is_finite, check, M::set_real)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        let check = |var: &VariableInfo, value: i32| {
            (var.causality == Causality::Parameter).then(|| var.range_violation(f64::from(value)))?
        };
        self.set_values("fmi2SetInteger", BaseType::Integer, vrs, values, |_| true, check, M::set_integer)
    }

    /// Booleans as C passes them: `fmi2True` (1) or `fmi2False` (0), anything else is rejected.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[abi::fmi2Boolean]) -> CallResult {
        let check = |var: &VariableInfo, value: abi::fmi2Boolean| {
            (value != abi::fmi2True && value != abi::fmi2False)
                .then(|| format!("'{}' = {value} is neither fmi2True nor fmi2False", var.name))
        };
        let valid = |value| value == abi::fmi2True || value == abi::fmi2False;
        let apply = |m: &mut M, vr, value| m.set_boolean(vr, value == abi::fmi2True);
        self.set_values("fmi2SetBoolean", BaseType::Boolean, vrs, values, valid, check, apply)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> CallResult {
        self.set_values("fmi2SetString", BaseType::String, vrs, values, |_| true, |_, _| None, |m, vr, v| m.set_string(vr, v))
    }

    pub fn save_state(&self) -> SavedState<M> {
        SavedState {
            guid: M::GUID.to_owned(),
            model: self.model.clone(),
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            initialized: self.initialized,
        }
    }

    pub fn restore_state(&mut self, saved: &SavedState<M>) -> CallResult {
        self.model = saved.model.clone();
        self.state = saved.state;
        self.time = saved.time;
        self.start_time = saved.start_time;
        self.ctx.set_start_time(saved.start_time);
        self.initialized = saved.initialized;
        self.outputs_stale = true;
        self.checked_step = 0.0;
        Ok(())
    }

    /// Log the outcome of a call and turn it into an FMI status.
    pub fn report(&self, result: CallResult) -> fmi2Status {
        match result {
            Ok(()) => abi::fmi2OK,
            Err(CallError::Rejected(message)) | Err(CallError::Failed(message)) => {
                self.ctx.log_error(&message);
                abi::fmi2Error
            }
            Err(CallError::Discard(message)) => {
                self.ctx.log_warning(&message);
                abi::fmi2Discard
            }
        }
    }
}

pub fn serialize_state<M: Model>(saved: &SavedState<M>) -> CallResult<Vec<u8>> {
    let payload =
        postcard::to_stdvec(saved).map_err(|e| CallError::Rejected(format!("cannot serialize the FMU state: {e}")))?;
    let mut bytes = Vec::with_capacity(STATE_HEADER_BYTES + payload.len());
    bytes.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    bytes.extend_from_slice(&payload);
    Ok(bytes)
}

/// The payload of a serialized state, once its version, length and checksum are right.
fn state_payload(bytes: &[u8]) -> Result<&[u8], String> {
    let Some((header, payload)) = bytes.split_at_checked(STATE_HEADER_BYTES) else {
        return Err(format!("{} bytes is shorter than the {STATE_HEADER_BYTES}-byte header", bytes.len()));
    };
    let version = u32::from_le_bytes(header[0..4].try_into().expect("4 bytes"));
    let length = u64::from_le_bytes(header[4..12].try_into().expect("8 bytes"));
    let checksum = u32::from_le_bytes(header[12..16].try_into().expect("4 bytes"));
    if version != STATE_FORMAT_VERSION {
        return Err(format!("format version {version}, this FMU reads version {STATE_FORMAT_VERSION}"));
    }
    if length != payload.len() as u64 {
        return Err(format!("the header says {length} bytes of state, {} follow", payload.len()));
    }
    if crc32fast::hash(payload) != checksum {
        return Err("the checksum does not match (the bytes were changed)".to_owned());
    }
    Ok(payload)
}

pub fn deserialize_state<M: Model>(bytes: &[u8]) -> CallResult<SavedState<M>> {
    let refused = |why: String| CallError::Rejected(format!("fmi2DeSerializeFMUstate: not a state of this FMU: {why}"));
    let payload = state_payload(bytes).map_err(refused)?;
    let (saved, rest): (SavedState<M>, _) = postcard::take_from_bytes(payload).map_err(|e| refused(e.to_string()))?;
    if !rest.is_empty() {
        return Err(refused(format!("{} bytes left over after the state", rest.len())));
    }
    if saved.guid != M::GUID {
        return reject(format!(
            "fmi2DeSerializeFMUstate: state was saved by an FMU with GUID {}, this one is {}",
            saved.guid,
            M::GUID
        ));
    }
    Ok(saved)
}
