//! Errors of a co-simulation run. Each names its place: the .ssd/.ssv file and line, the
//! option at fault, or the component, the simulation time and the slave's own error (for an
//! FMU: the function, its status and the messages it logged).

use crate::ssp::SspError;

#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    #[error(transparent)]
    Ssp(#[from] SspError),

    /// The system or the options do not make a runnable plan.
    #[error("{0}")]
    Plan(String),

    /// A slave call failed; the run stopped there.
    /// (`cause` is printed in the message, not chained as a source, so it shows once.)
    #[error("component '{component}' failed at t = {time} s: {cause}")]
    Component {
        component: String,
        time: f64,
        cause: Box<dyn std::error::Error + Send + Sync>,
    },

    /// A signal asked the run to stop ([`crate::interrupt`]); no step from `time` on was made.
    #[error("interrupted by {} at t = {time} s", crate::interrupt::signal_name(*signal))]
    Interrupted { signal: i32, time: f64 },

    #[error("writing the results failed: {0}")]
    Record(#[from] std::io::Error),
}

/// A connected output that is not a number: the component that produced it is at fault, not
/// the one its connection would hand it to (the cause of a [`MasterError::Component`]).
#[derive(Debug, thiserror::Error)]
#[error("output '{output}' is {value}, which the connection to {input} would carry")]
pub struct NonFiniteOutput {
    pub output: String,
    pub value: f64,
    /// `component.variable` of the connected input.
    pub input: String,
}
