//! The co-simulation master: deterministic multi-rate fixed-step with sample-and-hold, the
//! same algorithm and call order as libcosim 0.11's `fixed_step_algorithm` (what libcosimpy
//! 0.0.6 runs), so results can be compared with it and with the fmpy master
//! (`python/airship_cosim`), which repeats this order call for call.
//!
//! ```text
//! let simulation = Simulation::open(Path::new("out/ssp/airship_vpa.ssp"), &[])?;
//! let options = Options { parameters: vec!["airship.pitch_inertia_scale=1.15".into()], ..Options::default() };
//! simulation.run_to_csv(&options, Path::new("out/run.csv"))?;
//! ```
//!
//! # Time grid
//! Base step `h` from `osp:FixedStepAlgorithm baseStepSize`; component `i` steps every
//! `m_i = hint_i / h` base steps by `m_i h` (`osp:StepSizeHint`; `m_i = 1` without one).
//! Every ratio must be an integer (checked; libcosim would round it down with a warning).
//! Times are integer nanoseconds, `t_k = start + k h`, handed to the FMUs as
//! `t_k_ns / 1e9` and steps as `t_{k+m} - t_k` in f64, exactly as libcosim does. The run
//! takes base steps while `stop - t_k >= 0.01 h` (libcosim's end rule).
//!
//! # Initialization
//! 1. Every component (in .ssd order): instantiate (instance name = component name),
//!    `fmi2SetupExperiment(start, stop)`, then its .ssv binding values in binding and file
//!    order, then the `component.variable=value` overrides in the order given.
//! 2. `fmi2EnterInitializationMode` on every component.
//! 3. N passes (N = number of components, as libcosim): read every component's outputs,
//!    transfer every connection, set the changed inputs. This propagates initial values
//!    through chains of direct feed-through.
//! 4. `fmi2ExitInitializationMode` on every component; read every output again and
//!    transfer every connection (the inputs of the first step). The first row is
//!    recorded at the start time from these outputs.
//!
//! # Step k (Jacobi, sample-and-hold)
//! 1. Every component with `k mod m_i = 0`, in .ssd order: set its connected inputs if a
//!    transfer changed them since its last step; `fmi2DoStep(t_k, t_{k+m_i} - t_k)`.
//! 2. `k <- k + 1`. Every component with `k mod m_i = 0` (its step ends at `t_k`): read
//!    its connected outputs, and the recorded-only ones when a row falls before its next
//!    step (until then they cannot change).
//! 3. Every connection with `k mod lcm(m_from, m_to) = 0`: copy the output to the input
//!    (libcosim's transfer rule; when one multiplier divides the other this is "the
//!    latest completed output, held, at the consumer's next step").
//! 4. Every `record_interval / h` base steps: one row at `t_k` with the outputs as last
//!    read, so a slow component's value is held between its steps.
//!
//! Hence a consumer stepping from `t_k` sees the producer's output at `t_k` from the
//! producer's previous macro step: one macro step of delay for every connection, whatever
//! the .ssd order. After the last step every component is terminated.
//!
//! # Failures
//! The first failed call (any status but OK/Warning) stops the run: no further call is
//! made, the rows recorded so far are already written and flushed, and the error names the
//! component, the time (the step's start for `fmi2DoStep`) and the FMU's call, status and
//! logged messages. The instances are freed when the run returns. A connected Real output
//! that is not finite stops the run the same way, blamed on the component that produced it
//! (not the one it would be handed to). A signal (SIGINT, SIGTERM, SIGHUP; see
//! [`crate::interrupt`]) stops it before the next step, with every row up to then written.

mod error;
mod plan;
mod record;
mod run;
mod simulation;
mod slave;

pub use error::MasterError;
pub use plan::{Kind, Options, Plan};
pub use record::{CsvRecorder, Recorder};
pub use run::{run, RunSummary};
pub use simulation::Simulation;
pub use slave::CosimSlave;

#[cfg(test)]
mod tests;
