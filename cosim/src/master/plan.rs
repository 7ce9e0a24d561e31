//! Everything the run needs, resolved once before it starts: the time grid, each
//! component's step multiplier and value-reference lists, the connections as slot-to-slot
//! copies, the parameter values, and the recorded columns. The step loop then does no
//! lookup, string handling or allocation.

use std::collections::HashMap;
use std::ops::Range;

use crate::fmi::{BaseType, ModelDescription};
use crate::ssp::{
    assignment_from_text, binding_assignments, Assignment, ResolvedConnection, System,
};

use super::error::MasterError;
use super::record::Number;

/// What to run, besides the system itself.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// End of the run; default: the .ssd's DefaultExperiment stopTime.
    pub stop_time: Option<f64>,
    /// Seconds between recorded rows; an integer multiple of the base step.
    pub record_interval: f64,
    /// Recorded variables as `component.variable`; None: every output of every component.
    pub outputs: Option<Vec<String>>,
    /// `component.variable=value` overrides, applied after the .ssv bindings.
    pub parameters: Vec<String>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            stop_time: None,
            record_interval: 0.1,
            outputs: None,
            parameters: Vec::new(),
        }
    }
}

/// The longest run accepted [s]: 116 days, far past any mission, and a grid that stays
/// within i64 nanoseconds.
pub const MAX_DURATION_S: f64 = 1e7;

/// Seconds to integer nanoseconds as libcosim's `to_duration` does it (truncating), so that
/// both masters see the same grid.
fn nanoseconds(seconds: f64) -> i64 {
    (seconds * 1e9) as i64
}

/// The communication grid: base-step counter to time, `(start + k base)` in integer
/// nanoseconds, converted to seconds by one division (libcosim's `to_double_time_point`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    start_ns: i64,
    base_ns: i64,
}

impl Clock {
    pub fn time(&self, counter: u64) -> f64 {
        (self.start_ns + counter as i64 * self.base_ns) as f64 / 1e9
    }
}

/// The base types the master moves between slaves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

impl Kind {
    /// "Real", "Integer" or "Boolean" (an Enumeration moves as an Integer).
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
        }
    }

    fn of(base_type: BaseType) -> Option<Kind> {
        match base_type {
            BaseType::Real => Some(Kind::Real),
            BaseType::Integer | BaseType::Enumeration => Some(Kind::Integer),
            BaseType::Boolean => Some(Kind::Boolean),
            BaseType::String => None,
        }
    }
}

/// Value references of one component, by kind; a value's slot is its index in its list.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct References {
    pub real: Vec<u32>,
    pub integer: Vec<u32>,
    pub boolean: Vec<u32>,
}

impl References {
    /// Every slot.
    pub fn all_slots(&self) -> SlotRanges {
        SlotRanges {
            real: 0..self.real.len(),
            integer: 0..self.integer.len(),
            boolean: 0..self.boolean.len(),
        }
    }

    /// The slot of `vr`, added if new.
    fn slot(&mut self, kind: Kind, vr: u32) -> usize {
        let list = match kind {
            Kind::Real => &mut self.real,
            Kind::Integer => &mut self.integer,
            Kind::Boolean => &mut self.boolean,
        };
        list.iter().position(|&v| v == vr).unwrap_or_else(|| {
            list.push(vr);
            list.len() - 1
        })
    }
}

/// A range of slots of each kind.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SlotRanges {
    pub real: Range<usize>,
    pub integer: Range<usize>,
    pub boolean: Range<usize>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ComponentPlan {
    pub name: String,
    /// Steps every `multiplier` base steps, by `multiplier` base steps.
    pub multiplier: u64,
    /// The connected outputs (slots first), then those only recorded.
    pub outputs: References,
    /// The slots of `outputs` that feed connections: read after each of its steps (all of
    /// them when a row is due before its next step).
    pub connected_outputs: SlotRanges,
    /// Connected inputs, set before a step when a transfer changed them.
    pub inputs: References,
    /// .ssv bindings, then overrides, set in this order before initialization.
    pub assignments: Vec<Assignment>,
}

/// One connection: output slot of `from` copied to input slot of `to` at every base-step
/// count that is a multiple of `period` = lcm of the two multipliers (libcosim 0.11).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transfer {
    pub kind: Kind,
    pub from: usize,
    pub from_slot: usize,
    pub to: usize,
    pub to_slot: usize,
    pub period: u64,
}

/// A recorded variable: an output slot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Column {
    pub kind: Kind,
    pub component: usize,
    pub slot: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub clock: Clock,
    pub start_time: f64,
    pub stop_time: f64,
    /// Base steps in the run (the last ends within 1 % of a base step of the stop time,
    /// or after it: libcosim's rule).
    pub steps: u64,
    /// A row every this many base steps, from the start.
    pub record_every: u64,
    pub components: Vec<ComponentPlan>,
    pub transfers: Vec<Transfer>,
    /// Of each transfer: the output's variable name, and the input as `component.variable`.
    pub transfer_ends: Vec<(String, String)>,
    pub columns: Vec<Column>,
    /// `component.variable` of each column.
    pub column_names: Vec<String>,
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// Splits `component.variable` at the first dot and finds the component.
fn component_variable<'a>(system: &System, text: &'a str) -> Result<(usize, &'a str), String> {
    let (component, variable) = text
        .split_once('.')
        .ok_or_else(|| "expected component.variable".to_owned())?;
    let index = system.component_index(component).ok_or_else(|| {
        let known: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
        format!(
            "no component '{component}' (components: {})",
            known.join(", ")
        )
    })?;
    Ok((index, variable))
}

impl Plan {
    /// Resolves `system` against `models` (one per component, in order) and `connections`
    /// (from [`crate::ssp::resolve_connections`]).
    pub fn new(
        system: &System,
        models: &[&ModelDescription],
        connections: &[ResolvedConnection],
        options: &Options,
    ) -> Result<Plan, MasterError> {
        let plan_error = MasterError::Plan;
        let file = system.file.display();
        let base = system.base_step.as_ref().ok_or_else(|| {
            plan_error(format!(
                "{file}: no base step: osp:FixedStepAlgorithm baseStepSize is missing in ssd:DefaultExperiment"
            ))
        })?;
        let base_ns = nanoseconds(base.seconds);
        if base_ns < 1 {
            return Err(plan_error(format!(
                "{}: base step {} s is below 1 ns",
                base.location, base.seconds
            )));
        }
        let clock = Clock {
            start_ns: nanoseconds(system.start_time),
            base_ns,
        };
        let stop_time = options.stop_time.or(system.stop_time).ok_or_else(|| {
            plan_error(format!(
                "{file}: no stop time: give one or set ssd:DefaultExperiment stopTime"
            ))
        })?;
        let stop_named = match options.stop_time {
            Some(_) => format!("--stop-time {}", Number(stop_time)),
            None => format!("{file}: ssd:DefaultExperiment stopTime {}", Number(stop_time)),
        };
        if !stop_time.is_finite() {
            return Err(plan_error(format!("{stop_named}: not a finite time")));
        }
        if stop_time <= system.start_time {
            return Err(plan_error(format!(
                "{stop_named}: not after the start time {} s",
                system.start_time
            )));
        }
        if stop_time - system.start_time > MAX_DURATION_S {
            return Err(plan_error(format!(
                "{stop_named}: the run would last more than {MAX_DURATION_S:e} s"
            )));
        }
        // libcosim steps while stop - t >= 1 % of the base step.
        let span = (nanoseconds(stop_time) - clock.start_ns) as f64 / base_ns as f64;
        let steps = ((span - 0.01).floor() as u64 + 1).max(1);

        let record_ns = nanoseconds(options.record_interval);
        if record_ns < base_ns || record_ns % base_ns != 0 {
            return Err(plan_error(format!(
                "record interval {} s is not an integer multiple of the base step {} s",
                options.record_interval, base.seconds
            )));
        }

        let mut components = Vec::with_capacity(system.components.len());
        for (component, model) in system.components.iter().zip(models) {
            let multiplier = match &component.step_size_hint {
                None => 1,
                Some(hint) => {
                    let hint_ns = nanoseconds(hint.seconds);
                    if hint_ns < base_ns || hint_ns % base_ns != 0 {
                        return Err(plan_error(format!(
                            "{}: component '{}': step size hint {} s is not an integer multiple of the base step {} s",
                            hint.location, component.name, hint.seconds, base.seconds
                        )));
                    }
                    (hint_ns / base_ns) as u64
                }
            };
            components.push(ComponentPlan {
                name: component.name.clone(),
                multiplier,
                outputs: References::default(),
                connected_outputs: SlotRanges::default(),
                inputs: References::default(),
                assignments: binding_assignments(component, model)?,
            });
        }

        for text in &options.parameters {
            let error =
                |message: String| plan_error(format!("parameter override '{text}': {message}"));
            let (name, value) = text
                .split_once('=')
                .ok_or_else(|| error("expected component.variable=value".to_owned()))?;
            let (index, variable) = component_variable(system, name).map_err(error)?;
            let assignment = assignment_from_text(models[index], variable, value).map_err(error)?;
            components[index].assignments.push(assignment);
        }

        let mut transfers = Vec::with_capacity(connections.len());
        let mut transfer_ends = Vec::with_capacity(connections.len());
        for (connection, declared) in connections.iter().zip(&system.connections) {
            let kind = Kind::of(connection.base_type).ok_or_else(|| {
                plan_error(format!(
                    "{}: connection {}.{} -> {}.{}: String connections are not supported",
                    declared.location,
                    declared.start_element,
                    declared.start_connector,
                    declared.end_element,
                    declared.end_connector
                ))
            })?;
            let (m_from, m_to) = (
                components[connection.start].multiplier,
                components[connection.end].multiplier,
            );
            transfers.push(Transfer {
                kind,
                from: connection.start,
                from_slot: components[connection.start]
                    .outputs
                    .slot(kind, connection.start_vr),
                to: connection.end,
                to_slot: components[connection.end]
                    .inputs
                    .slot(kind, connection.end_vr),
                period: m_from / gcd(m_from, m_to) * m_to,
            });
            transfer_ends.push((
                declared.start_connector.clone(),
                format!("{}.{}", declared.end_element, declared.end_connector),
            ));
        }

        for component in &mut components {
            component.connected_outputs = component.outputs.all_slots();
        }

        let recorded: Vec<(usize, String)> = match &options.outputs {
            Some(names) => names
                .iter()
                .map(|name| {
                    let (index, variable) = component_variable(system, name)
                        .map_err(|m| plan_error(format!("recorded variable '{name}': {m}")))?;
                    Ok((index, variable.to_owned()))
                })
                .collect::<Result<_, MasterError>>()?,
            None => models
                .iter()
                .enumerate()
                .flat_map(|(index, model)| {
                    model
                        .variables
                        .iter()
                        .filter(|v| {
                            v.causality == crate::fmi::Causality::Output
                                && v.base_type != BaseType::String
                        })
                        .map(move |v| (index, v.name.clone()))
                })
                .collect(),
        };
        let mut columns = Vec::with_capacity(recorded.len());
        let mut column_names = Vec::with_capacity(recorded.len());
        let mut seen = HashMap::new();
        for (index, variable) in recorded {
            let name = format!("{}.{variable}", system.components[index].name);
            if seen.insert(name.clone(), ()).is_some() {
                return Err(plan_error(format!(
                    "recorded variable '{name}' is listed twice"
                )));
            }
            let model = models[index];
            let found = model.variable(&variable).map_err(|_| {
                plan_error(format!(
                    "recorded variable '{name}': no variable of that name in FMU '{}'",
                    model.model_name
                ))
            })?;
            let kind = Kind::of(found.base_type).ok_or_else(|| {
                plan_error(format!(
                    "recorded variable '{name}': String variables cannot be recorded"
                ))
            })?;
            columns.push(Column {
                kind,
                component: index,
                slot: components[index].outputs.slot(kind, found.value_reference),
            });
            column_names.push(name);
        }

        Ok(Plan {
            clock,
            start_time: system.start_time,
            stop_time,
            steps,
            record_every: (record_ns / base_ns) as u64,
            components,
            transfers,
            transfer_ends,
            columns,
            column_names,
        })
    }

    /// Rows a run records: the start, then one every `record_every` base steps.
    pub fn rows(&self) -> u64 {
        self.steps / self.record_every + 1
    }
}
