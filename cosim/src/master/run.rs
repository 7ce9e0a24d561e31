//! The fixed-step algorithm over any [`CosimSlave`]s; the order of calls is documented in
//! the module documentation of [`super`] and in docs/master.md.

use super::error::{MasterError, NonFiniteOutput};
use super::plan::{Kind, Plan, References, SlotRanges};
use super::record::Recorder;
use super::slave::CosimSlave;
use crate::ssp::ParameterValue;

/// What a finished run did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSummary {
    pub steps: u64,
    pub end_time: f64,
    pub rows: u64,
}

/// Values of one component's references, slot by slot.
#[derive(Debug, Clone, Default)]
struct Values {
    real: Vec<f64>,
    integer: Vec<i32>,
    boolean: Vec<bool>,
}

impl Values {
    fn for_references(references: &References) -> Values {
        Values {
            real: vec![0.0; references.real.len()],
            integer: vec![0; references.integer.len()],
            boolean: vec![false; references.boolean.len()],
        }
    }
}

struct State<'p, S> {
    name: &'p str,
    slave: S,
    outputs: Values,
    inputs: Values,
    /// A transfer wrote an input since it was last set on the slave.
    inputs_changed: bool,
}

/// The divisibility tests of a base-step count, one per distinct step multiplier, transfer
/// period and the recording interval, instead of one integer division per component and
/// per connection at every step (61 of them on the mission system).
struct Cadences {
    count: u64,
    periods: Vec<u64>,
    /// `count` is a multiple of `periods[i]`.
    due: Vec<bool>,
    /// Index into `periods` of each component's multiplier and of the recording interval.
    component: Vec<usize>,
    record: usize,
}

impl Cadences {
    fn new(plan: &Plan) -> Cadences {
        let mut periods = Vec::new();
        let mut index = |period: u64| {
            periods.iter().position(|&p| p == period).unwrap_or_else(|| {
                periods.push(period);
                periods.len() - 1
            })
        };
        let component = plan.components.iter().map(|c| index(c.multiplier)).collect();
        for transfer in &plan.transfers {
            index(transfer.period);
        }
        let record = index(plan.record_every);
        Cadences {
            count: 0,
            due: vec![false; periods.len()],
            periods,
            component,
            record,
        }
    }

    /// Moves the tests to `count`.
    fn at(&mut self, count: u64) {
        self.count = count;
        for (due, &period) in self.due.iter_mut().zip(&self.periods) {
            *due = count.is_multiple_of(period);
        }
    }

    fn component(&self, index: usize) -> bool {
        self.due[self.component[index]]
    }

    /// The index of `period` (a component's multiplier, a transfer period or the recording
    /// interval of the plan).
    fn of_period(&self, period: u64) -> usize {
        self.periods.iter().position(|&p| p == period).expect("a period of the plan")
    }

    fn record(&self) -> bool {
        self.due[self.record]
    }

    /// A row is due at one of the `steps` counts from this one.
    fn records_within(&self, steps: u64) -> bool {
        self.count.next_multiple_of(self.periods[self.record]) < self.count + steps
    }
}

/// A copy of `len` consecutive output slots of one component to as many consecutive input
/// slots of another: the plan's transfers in a row whose slots follow on from each other on
/// both sides (most of them: slots are numbered in connection order) move as one slice.
#[derive(Debug, Clone, Copy)]
struct Route {
    /// Index into the plan's transfers of the first; the others follow it.
    transfer: usize,
    from: usize,
    from_slot: usize,
    to: usize,
    to_slot: usize,
    len: usize,
}

impl Route {
    /// Takes `next` in as its last slot if it continues this run.
    fn extend(&mut self, next: &Route) -> bool {
        let continues = next.transfer == self.transfer + self.len
            && (next.from, next.to) == (self.from, self.to)
            && next.from_slot == self.from_slot + self.len
            && next.to_slot == self.to_slot + self.len;
        self.len += usize::from(continues);
        continues
    }
}

/// Appends `route` to `routes`, into the last run if it continues it.
fn push_route(routes: &mut Vec<Route>, route: Route) {
    if !routes.last_mut().is_some_and(|last| last.extend(&route)) {
        routes.push(route);
    }
}

/// The transfers of one period, by kind, with the components they write to: the step loop
/// tests the period once and copies without looking at the kind.
struct Routes {
    cadence: usize,
    real: Vec<Route>,
    integer: Vec<Route>,
    boolean: Vec<Route>,
    targets: Vec<usize>,
}

impl Routes {
    fn of_plan(plan: &Plan, cadences: &Cadences) -> Vec<Routes> {
        let mut groups: Vec<Routes> = Vec::new();
        for (index, transfer) in plan.transfers.iter().enumerate() {
            let cadence = cadences.of_period(transfer.period);
            let group = match groups.iter().position(|g| g.cadence == cadence) {
                Some(i) => &mut groups[i],
                None => {
                    groups.push(Routes {
                        cadence,
                        real: Vec::new(),
                        integer: Vec::new(),
                        boolean: Vec::new(),
                        targets: Vec::new(),
                    });
                    groups.last_mut().expect("just pushed")
                }
            };
            let route = Route {
                transfer: index,
                from: transfer.from,
                from_slot: transfer.from_slot,
                to: transfer.to,
                to_slot: transfer.to_slot,
                len: 1,
            };
            match transfer.kind {
                Kind::Real => push_route(&mut group.real, route),
                Kind::Integer => push_route(&mut group.integer, route),
                Kind::Boolean => push_route(&mut group.boolean, route),
            }
            if !group.targets.contains(&transfer.to) {
                group.targets.push(transfer.to);
            }
        }
        groups
    }
}

/// The outputs of component `from` and the inputs of component `to` (which may be the same).
fn ends<'a, S>(states: &'a mut [State<S>], from: usize, to: usize) -> (&'a mut Values, &'a mut Values) {
    if from == to {
        let state = &mut states[from];
        return (&mut state.outputs, &mut state.inputs);
    }
    let (low, high) = states.split_at_mut(from.max(to));
    let (first, second) = (&mut low[from.min(to)], &mut high[0]);
    if from < to {
        (&mut first.outputs, &mut second.inputs)
    } else {
        (&mut second.outputs, &mut first.inputs)
    }
}

/// Copies along `routes` the values `slots` picks from the outputs to the inputs; stops at
/// the first value that is not `valid`, returning its route and its place in the run.
fn copy_along<S, T: Copy>(
    routes: &[Route],
    states: &mut [State<S>],
    slots: fn(&mut Values) -> &mut Vec<T>,
    valid: fn(T) -> bool,
) -> Option<(Route, usize)> {
    for route in routes {
        let (outputs, inputs) = ends(states, route.from, route.to);
        let values = &slots(outputs)[route.from_slot..route.from_slot + route.len];
        if let Some(offset) = values.iter().position(|&v| !valid(v)) {
            return Some((*route, offset));
        }
        slots(inputs)[route.to_slot..route.to_slot + route.len].copy_from_slice(values);
    }
    None
}

/// The error of a Real transfer whose output is not finite (at `offset` in the run of
/// `route`): it names the component that produced the value.
fn non_finite<S>(plan: &Plan, states: &[State<S>], (route, offset): (Route, usize), time: f64) -> MasterError {
    let (output, input) = &plan.transfer_ends[route.transfer + offset];
    MasterError::Component {
        component: plan.components[route.from].name.clone(),
        time,
        cause: Box::new(NonFiniteOutput {
            output: output.clone(),
            value: states[route.from].outputs.real[route.from_slot + offset],
            input: input.clone(),
        }),
    }
}

/// A failed slave call becomes an error naming the component and the time.
fn failed<E: std::error::Error + Send + Sync + 'static>(
    name: &str,
    time: f64,
) -> impl FnOnce(E) -> MasterError + '_ {
    move |source| MasterError::Component {
        component: name.to_owned(),
        time,
        cause: Box::new(source),
    }
}

impl<S: CosimSlave> State<'_, S> {
    /// Reads the output `slots` of `references`.
    fn read_outputs(
        &mut self,
        references: &References,
        slots: &SlotRanges,
        time: f64,
    ) -> Result<(), MasterError> {
        let on_error = || failed(self.name, time);
        if !slots.real.is_empty() {
            self.slave
                .get_real(
                    &references.real[slots.real.clone()],
                    &mut self.outputs.real[slots.real.clone()],
                )
                .map_err(on_error())?;
        }
        if !slots.integer.is_empty() {
            self.slave
                .get_integer(
                    &references.integer[slots.integer.clone()],
                    &mut self.outputs.integer[slots.integer.clone()],
                )
                .map_err(on_error())?;
        }
        if !slots.boolean.is_empty() {
            self.slave
                .get_boolean(
                    &references.boolean[slots.boolean.clone()],
                    &mut self.outputs.boolean[slots.boolean.clone()],
                )
                .map_err(on_error())?;
        }
        Ok(())
    }

    /// Sets the connected inputs if a transfer changed any of them.
    fn write_inputs(&mut self, references: &References, time: f64) -> Result<(), MasterError> {
        if !self.inputs_changed {
            return Ok(());
        }
        self.inputs_changed = false;
        let on_error = || failed(self.name, time);
        if !references.real.is_empty() {
            self.slave
                .set_real(&references.real, &self.inputs.real)
                .map_err(on_error())?;
        }
        if !references.integer.is_empty() {
            self.slave
                .set_integer(&references.integer, &self.inputs.integer)
                .map_err(on_error())?;
        }
        if !references.boolean.is_empty() {
            self.slave
                .set_boolean(&references.boolean, &self.inputs.boolean)
                .map_err(on_error())?;
        }
        Ok(())
    }
}

/// Runs `plan` on `slaves` (freshly instantiated, one per component, in order), sending rows
/// to `recorder`. On a failed call the run stops at once and returns the error; the rows
/// recorded until then have been handed to the recorder. The slaves are dropped (freed) at
/// the end either way.
pub fn run<S: CosimSlave>(
    plan: &Plan,
    slaves: Vec<S>,
    recorder: &mut dyn Recorder,
) -> Result<RunSummary, MasterError> {
    assert_eq!(
        slaves.len(),
        plan.components.len(),
        "one slave per component"
    );
    let mut states: Vec<State<S>> = plan
        .components
        .iter()
        .zip(slaves)
        .map(|(component, slave)| State {
            name: &component.name,
            slave,
            outputs: Values::for_references(&component.outputs),
            inputs: Values::for_references(&component.inputs),
            inputs_changed: false,
        })
        .collect();
    let start = plan.start_time;
    let mut cadences = Cadences::new(plan);
    cadences.at(0);
    let routes = Routes::of_plan(plan, &cadences);
    // The header first: a run that fails in initialization still leaves a readable file.
    recorder.header(&plan.column_names)?;

    // Initialization: setup and parameters, then initialization mode with N propagation
    // passes (N = number of components), exit, and the initial output transfer.
    for (component, state) in plan.components.iter().zip(&mut states) {
        let on_error = || failed(state.name, start);
        state
            .slave
            .setup_experiment(start, plan.stop_time)
            .map_err(on_error())?;
        for assignment in &component.assignments {
            let vr = [assignment.value_reference];
            match &assignment.value {
                ParameterValue::Real(v) => state.slave.set_real(&vr, &[*v]),
                ParameterValue::Integer(v) => state.slave.set_integer(&vr, &[*v]),
                ParameterValue::Boolean(v) => state.slave.set_boolean(&vr, &[*v]),
                ParameterValue::String(v) => state.slave.set_string(&vr, &[v.as_str()]),
            }
            .map_err(on_error())?;
        }
    }
    for state in &mut states {
        state
            .slave
            .enter_initialization_mode()
            .map_err(failed(state.name, start))?;
    }
    for _ in 0..plan.components.len() {
        exchange(plan, &routes, &mut states, &cadences, start)?;
        for (component, state) in plan.components.iter().zip(&mut states) {
            state.write_inputs(&component.inputs, start)?;
        }
    }
    for state in &mut states {
        state
            .slave
            .exit_initialization_mode()
            .map_err(failed(state.name, start))?;
    }
    exchange(plan, &routes, &mut states, &cadences, start)?;

    let mut row = vec![0.0; plan.columns.len()];
    record(plan, &states, &mut row);
    recorder.row(start, &row)?;
    let mut rows = 1;

    // The step loop (Jacobi): every component due at base step k steps from the same
    // inputs; outputs move only after the step, to be applied before the consumer's next.
    for k in 0..plan.steps {
        // The cadences are at k here (from the start, or the previous step's exchange).
        let time = plan.clock.time(k);
        if let Some(signal) = crate::interrupt::received() {
            return Err(MasterError::Interrupted { signal, time });
        }
        for (index, (component, state)) in plan.components.iter().zip(&mut states).enumerate() {
            if cadences.component(index) {
                state.write_inputs(&component.inputs, time)?;
                let step = plan.clock.time(k + component.multiplier) - time;
                state
                    .slave
                    .do_step(time, step)
                    .map_err(failed(state.name, time))?;
            }
        }
        let count = k + 1;
        let now = plan.clock.time(count);
        cadences.at(count);
        exchange(plan, &routes, &mut states, &cadences, now)?;
        if cadences.record() {
            record(plan, &states, &mut row);
            recorder.row(now, &row)?;
            rows += 1;
        }
    }

    let end_time = plan.clock.time(plan.steps);
    for state in &mut states {
        state
            .slave
            .terminate()
            .map_err(failed(state.name, end_time))?;
    }
    Ok(RunSummary {
        steps: plan.steps,
        end_time,
        rows,
    })
}

/// At the base-step count of `cadences`: reads the outputs of every component whose step
/// ends here (only the connected ones unless a row is due before its next step, since the
/// recorded-only ones are read for rows alone), then performs the transfers due here
/// (libcosim's `calculate_and_transfer`).
fn exchange<S: CosimSlave>(
    plan: &Plan,
    routes: &[Routes],
    states: &mut [State<S>],
    cadences: &Cadences,
    time: f64,
) -> Result<(), MasterError> {
    for (index, (component, state)) in plan.components.iter().zip(states.iter_mut()).enumerate() {
        if cadences.component(index) {
            if cadences.records_within(component.multiplier) {
                state.read_outputs(&component.outputs, &component.outputs.all_slots(), time)?;
            } else {
                state.read_outputs(&component.outputs, &component.connected_outputs, time)?;
            }
        }
    }
    for group in routes {
        if !cadences.due[group.cadence] {
            continue;
        }
        if let Some(failed) = copy_along(&group.real, states, |v| &mut v.real, f64::is_finite) {
            return Err(non_finite(plan, states, failed, time));
        }
        copy_along(&group.integer, states, |v| &mut v.integer, |_| true);
        copy_along(&group.boolean, states, |v| &mut v.boolean, |_| true);
        for &target in &group.targets {
            states[target].inputs_changed = true;
        }
    }
    Ok(())
}

/// The recorded columns as f64.
fn record<S>(plan: &Plan, states: &[State<S>], row: &mut [f64]) {
    for (value, column) in row.iter_mut().zip(&plan.columns) {
        let outputs = &states[column.component].outputs;
        *value = match column.kind {
            Kind::Real => outputs.real[column.slot],
            Kind::Integer => f64::from(outputs.integer[column.slot]),
            Kind::Boolean => f64::from(u8::from(outputs.boolean[column.slot])),
        };
    }
}

#[cfg(test)]
mod tests {
    use super::{push_route, Route};

    fn route(transfer: usize, from_slot: usize, to: usize, to_slot: usize) -> Route {
        Route { transfer, from: 0, from_slot, to, to_slot, len: 1 }
    }

    #[test]
    fn transfers_whose_slots_follow_on_move_as_one_run() {
        let mut routes = Vec::new();
        for r in [route(0, 0, 1, 0), route(1, 1, 1, 1), route(2, 2, 1, 2), route(3, 3, 2, 0), route(4, 1, 2, 1), route(6, 2, 2, 2)] {
            push_route(&mut routes, r);
        }
        // a run ends at another consumer, a slot out of turn, and a transfer of another group between
        let runs: Vec<(usize, usize, usize)> = routes.iter().map(|r| (r.transfer, r.from_slot, r.len)).collect();
        assert_eq!(runs, [(0, 0, 3), (3, 3, 1), (4, 1, 1), (6, 2, 1)]);
    }
}
