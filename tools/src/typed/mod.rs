//! The typed monolithic baseline: the four models of the nominal system as plain Rust structs
//! in one loop, the limit the FMI path is measured against. Same plan, time grid, step sizes
//! and Jacobi sample-and-hold coupling as `master::run` (at each base instant every due model
//! gets the outputs of that instant, then the due models step), but the connections are field
//! copies ([`wiring`]) and the models are called as Rust: no value references, no checked
//! set/get, no instance state machine, no non-finite or step-work checks. Value references
//! are used only outside the step: for the .ssv parameters before initialization and for
//! reading the recorded columns when a row is due.

mod wiring;

use std::path::PathBuf;

use anyhow::{anyhow, bail, Context as _, Result};
use fmi2_export::{Context, Model, Variables};
use fmu_airship::fmu::AirshipFmu;
use fmu_controller::fmu::{ControllerFrozen, ControllerVpa};
use fmu_sbs::SbsFmu;
use fmu_sensors::SensorsFmu;

use airship_cosim::master::{Kind, Plan, Recorder, RunSummary, Simulation};
use airship_cosim::ssp::{Assignment, ParameterValue};

use crate::direct::same_interface;
use wiring::{Due, Wiring};

/// The components of the nominal system, in .ssd order.
const COMPONENTS: [&str; 4] = ["airship", "sbs", "sensors", "controller"];

/// The nominal system's models, owned by one loop.
#[derive(Default)]
pub struct Nominal<C> {
    airship: AirshipFmu,
    sbs: SbsFmu,
    sensors: SensorsFmu,
    controller: C,
}

/// A binding or override of the plan, set by value reference before initialization.
fn assign<M: Variables>(model: &mut M, assignment: &Assignment) -> Result<()> {
    let vr = assignment.value_reference;
    let accepted = match &assignment.value {
        ParameterValue::Real(v) => model.set_real(vr, *v),
        ParameterValue::Integer(v) => model.set_integer(vr, *v),
        ParameterValue::Boolean(v) => model.set_boolean(vr, *v),
        ParameterValue::String(v) => model.set_string(vr, v),
    };
    if !accepted {
        bail!("{}: value reference {vr} takes no {}", M::MODEL_IDENTIFIER, assignment.value.type_name());
    }
    Ok(())
}

/// A recorded output: its component and its value reference by kind.
#[derive(Clone, Copy)]
struct Probe {
    component: usize,
    kind: Kind,
    vr: u32,
}

fn read<M: Variables>(model: &M, probe: Probe) -> f64 {
    match probe.kind {
        Kind::Real => model.get_real(probe.vr),
        Kind::Integer => model.get_integer(probe.vr).map(f64::from),
        Kind::Boolean => model.get_boolean(probe.vr).map(|b| f64::from(u8::from(b))),
    }
    .expect("the plan's outputs are the model's")
}

/// One model's Rust calls, with the error naming the component and the time.
fn initialized<M: Model>(model: &mut M, ctx: &Context, name: &str) -> Result<()> {
    model.initialize(ctx).map_err(|e| anyhow!("{name}: initialization: {e}"))
}

fn stepped<M: Model>(model: &mut M, ctx: &Context, name: &str, time: f64, step: f64) -> Result<()> {
    model.do_step(ctx, time, step).map_err(|e| anyhow!("{name} at t = {time} s: {e}"))
}

impl<C: Model> Nominal<C>
where
    Nominal<C>: Wiring,
{
    fn assign(&mut self, component: usize, assignment: &Assignment) -> Result<()> {
        match component {
            0 => assign(&mut self.airship, assignment),
            1 => assign(&mut self.sbs, assignment),
            2 => assign(&mut self.sensors, assignment),
            _ => assign(&mut self.controller, assignment),
        }
    }

    fn read(&self, probe: Probe) -> f64 {
        match probe.component {
            0 => read(&self.airship, probe),
            1 => read(&self.sbs, probe),
            2 => read(&self.sensors, probe),
            _ => read(&self.controller, probe),
        }
    }

    fn initialize(&mut self, contexts: &[Context; 4]) -> Result<()> {
        initialized(&mut self.airship, &contexts[0], COMPONENTS[0])?;
        initialized(&mut self.sbs, &contexts[1], COMPONENTS[1])?;
        initialized(&mut self.sensors, &contexts[2], COMPONENTS[2])?;
        initialized(&mut self.controller, &contexts[3], COMPONENTS[3])
    }

    fn step(&mut self, contexts: &[Context; 4], due: Due, time: f64, steps: &[f64; 4]) -> Result<()> {
        if due.airship {
            stepped(&mut self.airship, &contexts[0], COMPONENTS[0], time, steps[0])?;
        }
        if due.sbs {
            stepped(&mut self.sbs, &contexts[1], COMPONENTS[1], time, steps[1])?;
        }
        if due.sensors {
            stepped(&mut self.sensors, &contexts[2], COMPONENTS[2], time, steps[2])?;
        }
        if due.controller {
            stepped(&mut self.controller, &contexts[3], COMPONENTS[3], time, steps[3])?;
        }
        Ok(())
    }
}

/// Flies `plan` (the nominal system with controller `C`; `resources` of each component's FMU)
/// and sends its rows to `recorder`: the same rows as `master::run`, bit for bit.
pub fn fly<C: Model>(plan: &Plan, resources: [PathBuf; 4], recorder: &mut dyn Recorder) -> Result<RunSummary>
where
    Nominal<C>: Wiring,
{
    let names: Vec<&str> = plan.components.iter().map(|c| c.name.as_str()).collect();
    if names != COMPONENTS {
        bail!("the typed loop flies the components {COMPONENTS:?}, the system has {names:?}");
    }
    wiring::check(plan)?;
    let multipliers: [u64; 4] = std::array::from_fn(|i| plan.components[i].multiplier);
    // A row between a model's steps would show its held outputs, which its fields no longer hold.
    if let Some(m) = multipliers.iter().find(|&&m| !plan.record_every.is_multiple_of(m)) {
        bail!("the typed loop records every {} base steps, not a multiple of a model's {m}", plan.record_every);
    }
    let due = |k: u64| {
        let [airship, sbs, sensors, controller] = multipliers.map(|m| k.is_multiple_of(m));
        Due { airship, sbs, sensors, controller }
    };
    let probes: Vec<Probe> = plan
        .columns
        .iter()
        .map(|column| {
            let outputs = &plan.components[column.component].outputs;
            let vrs = match column.kind {
                Kind::Real => &outputs.real,
                Kind::Integer => &outputs.integer,
                Kind::Boolean => &outputs.boolean,
            };
            Probe { component: column.component, kind: column.kind, vr: vrs[column.slot] }
        })
        .collect();
    let contexts = resources.map(|dir| {
        let mut ctx = Context::detached(Some(dir));
        ctx.set_start_time(plan.start_time);
        ctx
    });

    // Boxed like an FMU's instance: the models are large and one loop owns them.
    let mut system = Box::<Nominal<C>>::default();
    for (index, component) in plan.components.iter().enumerate() {
        for assignment in &component.assignments {
            system.assign(index, assignment).with_context(|| format!("component {}", component.name))?;
        }
    }
    // As the master's initialization: N passes of initialize-and-transfer (N components; the
    // export layer re-initializes a model whose inputs were set), then a last initialize.
    let everyone = due(0);
    for _ in 0..COMPONENTS.len() {
        system.initialize(&contexts)?;
        system.wire(everyone);
    }
    system.initialize(&contexts)?;

    recorder.header(&plan.column_names)?;
    let mut row = vec![0.0; probes.len()];
    let mut record = |system: &Nominal<C>, time: f64, recorder: &mut dyn Recorder| {
        for (value, &probe) in row.iter_mut().zip(&probes) {
            *value = system.read(probe);
        }
        recorder.row(time, &row)
    };
    record(&system, plan.start_time, recorder)?;
    let mut rows = 1;
    for k in 0..plan.steps {
        let time = plan.clock.time(k);
        let now = due(k);
        let steps = multipliers.map(|m| plan.clock.time(k + m) - time);
        system.wire(now);
        system.step(&contexts, now, time, &steps)?;
        if (k + 1).is_multiple_of(plan.record_every) {
            record(&system, plan.clock.time(k + 1), recorder)?;
            rows += 1;
        }
    }
    Ok(RunSummary { steps: plan.steps, end_time: plan.clock.time(plan.steps), rows })
}

/// Flies `simulation`'s nominal system with the linked models its FMUs were built from.
pub fn run(simulation: &Simulation, plan: &Plan, recorder: &mut dyn Recorder) -> Result<RunSummary> {
    let fmus = simulation.fmus();
    if fmus.len() != COMPONENTS.len() {
        bail!("the typed loop flies {} components, the system has {}", COMPONENTS.len(), fmus.len());
    }
    let linked = [
        same_interface::<AirshipFmu>(&fmus[0]),
        same_interface::<SbsFmu>(&fmus[1]),
        same_interface::<SensorsFmu>(&fmus[2]),
    ];
    for (same, name) in linked.into_iter().zip(COMPONENTS) {
        same.with_context(|| format!("component {name} is not the linked model"))??;
    }
    let resources = std::array::from_fn(|i| fmus[i].directory().join("resources"));
    let controller = &fmus[3];
    if let Some(same) = same_interface::<ControllerVpa>(controller) {
        same?;
        fly::<ControllerVpa>(plan, resources, recorder)
    } else if let Some(same) = same_interface::<ControllerFrozen>(controller) {
        same?;
        fly::<ControllerFrozen>(plan, resources, recorder)
    } else {
        bail!("the typed loop has no controller '{}' linked", controller.model_description().co_simulation.model_identifier)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::direct::{self, DirectSlave};
    use crate::nominal_sources;
    use airship_cosim::master::{self, Options};

    /// Every row, as bits.
    #[derive(Default)]
    struct Rows(Vec<(u64, Vec<u64>)>);

    impl Recorder for Rows {
        fn header(&mut self, _: &[String]) -> std::io::Result<()> {
            Ok(())
        }
        fn row(&mut self, time: f64, values: &[f64]) -> std::io::Result<()> {
            self.0.push((time.to_bits(), values.iter().map(|v| v.to_bits()).collect()));
            Ok(())
        }
    }

    /// The whole nominal mission, every output at 10 Hz, through the master and the export
    /// layer (the FMI path's code but the C boundary) and through the typed loop: every row
    /// bit for bit.
    fn assert_bit_identical<C: Model>(wrap: fn(Box<direct::Direct<C>>) -> DirectSlave)
    where
        Nominal<C>: Wiring,
    {
        let plan = nominal_sources::plan::<C>(&Options::default());
        let resources = nominal_sources::resources();
        let (mut through_master, mut typed) = (Rows::default(), Rows::default());
        master::run(&plan, direct::nominal::<C>(&resources, wrap), &mut through_master).unwrap();
        let summary = fly::<C>(&plan, std::array::from_fn(|_| resources.clone()), &mut typed).unwrap();
        assert_eq!(summary.rows, plan.rows());
        assert_eq!(through_master.0.len(), typed.0.len());
        for (a, b) in through_master.0.iter().zip(&typed.0) {
            let differ: Vec<&str> = (a.1.iter().zip(&b.1).zip(&plan.column_names))
                .filter(|((x, y), _)| x != y)
                .map(|(_, name)| name.as_str())
                .collect();
            assert!(a.0 == b.0 && differ.is_empty(), "the typed loop departs at t = {} s in {differ:?}", f64::from_bits(a.0));
        }
    }

    #[test]
    fn the_typed_loop_flies_the_nominal_mission_bit_for_bit_as_the_master_vpa() {
        assert_bit_identical::<ControllerVpa>(DirectSlave::ControllerVpa);
    }

    #[test]
    fn the_typed_loop_flies_the_nominal_mission_bit_for_bit_as_the_master_frozen() {
        assert_bit_identical::<ControllerFrozen>(DirectSlave::ControllerFrozen);
    }
}
