//! The bound on the work of one `fmi2DoStep`: a model whose work grows with the step size
//! says how much a step would take ([`crate::Model::step_work`]) and the layer refuses a step
//! over the model's limit before it starts, so that every call returns in bounded time.

/// The work one `fmi2DoStep` would take, against the most the model allows in one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepWork {
    /// How many units (internal steps, cell updates...) this step would take.
    pub amount: f64,
    /// The most the model takes in one DoStep.
    pub limit: f64,
    /// What a unit is, for the message: "internal steps".
    pub unit: &'static str,
}

/// The internal steps one DoStep may take in a model whose internal step costs about a
/// microsecond or a few (airship, sbs, controller samples): 1e4 of them take at most 0.15 s
/// on a loaded 2-core machine (airship, measured), and with the models' default internal
/// steps they span a communication step of 100 s (200 s of 50 Hz control samples).
pub const MAX_INTERNAL_STEPS_PER_DO_STEP: f64 = 1e4;

/// The relative scatter of the communication steps an importer hands over: it passes
/// t_{k+1} - t_k, whose rounding is up to ulp(t) / step, 1.1e-11 of a 0.01 s step at t ~ 1000 s
/// and 1e-9 at t ~ 4.5e4 s.
pub const STEP_ROUNDING: f64 = 1e-9;

/// The equal internal steps of at most `max_internal_step_s` that make up `step_s` (at least
/// one). A step that is a whole number of internal steps up to [`STEP_ROUNDING`] takes no more:
/// with a relative slack of 1e-12 on the count, 13 k of the mission's 120 k steps of 0.01 s
/// (from t = 128 s on) took two internal steps of 0.005 s, on a grid set by rounding.
pub fn internal_steps(step_s: f64, max_internal_step_s: f64) -> f64 {
    let ratio = step_s / max_internal_step_s;
    let whole = ratio.round();
    let steps = if (ratio - whole).abs() <= STEP_ROUNDING * ratio { whole } else { ratio.ceil() };
    steps.max(1.0)
}

impl StepWork {
    /// `internal_steps(step_s, max_internal_step_s)` against [`MAX_INTERNAL_STEPS_PER_DO_STEP`].
    pub fn internal_steps(step_s: f64, max_internal_step_s: f64) -> StepWork {
        StepWork {
            amount: internal_steps(step_s, max_internal_step_s),
            limit: MAX_INTERNAL_STEPS_PER_DO_STEP,
            unit: "internal steps",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::internal_steps;

    #[test]
    fn whole_numbers_of_internal_steps_survive_rounding() {
        assert_eq!(internal_steps(0.010000000000000009, 0.01), 1.0);
        // t_{k+1} - t_k of a 0.01 s grid late in a long run: 1 + 1.05e-11 and 1 + 2.0e-10 steps
        assert_eq!(internal_steps(1000.0400000000001 - 1000.03, 0.01), 1.0);
        assert_eq!(internal_steps(40000.01 - 40000.0, 0.01), 1.0);
        assert_eq!(internal_steps(0.01 * (1.0 + 2e-9), 0.01), 2.0);
        assert_eq!(internal_steps(0.02, 0.01), 2.0);
        assert_eq!(internal_steps(0.0201, 0.01), 3.0);
        assert_eq!(internal_steps(1e-9, 0.01), 1.0);
        assert_eq!(internal_steps(1e6, 1e-4), 1e10);
        // a tenth of an internal step in 1e10 is rounding too
        assert_eq!(internal_steps(1e6 + 1e-5, 1e-4), 1e10);
    }
}
