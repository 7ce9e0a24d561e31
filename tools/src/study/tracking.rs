//! The distributions of the two Table 5 tracking metrics over an ensemble, as charts: the
//! empirical distribution functions of the final-altitude error and of the steady-climb
//! pitch RMS, one curve per ensemble, on log x with the Table 5 limit.

use plotters::style::RGBColor;

use airship_cosim::stats::ecdf;
use airship_cosim::metrics::{MAX_ALTITUDE_ERROR_M, MAX_PITCH_RMS_DEG};
use crate::plot::{Chart, Stroke, RED};

pub struct TrackingCharts {
    altitude: Chart,
    pitch: Chart,
}

impl TrackingCharts {
    pub fn new(altitude_title: &str, pitch_title: &str) -> TrackingCharts {
        let chart = |title: &str, x: &str| Chart::new(title, x, "fraction of runs <= x [-]").log_x().y_range(-0.02, 1.02);
        TrackingCharts {
            altitude: chart(altitude_title, "|h(t_end) - 167 m| [m]"),
            pitch: chart(pitch_title, "pitch RMS error [deg]"),
        }
    }

    /// One ensemble's curves. A run without a value (or with zero, which a log axis cannot
    /// show) never counts, so a curve ends below 1 by the share of such runs.
    pub fn add(self, label: &str, altitude_error_m: &[f64], pitch_rms_deg: &[f64], colour: RGBColor, stroke: Stroke) -> TrackingCharts {
        TrackingCharts {
            altitude: self.altitude.line(label, ecdf(altitude_error_m, |v| v > 0.0), colour, stroke),
            pitch: self.pitch.line(label, ecdf(pitch_rms_deg, |v| v > 0.0), colour, stroke),
        }
    }

    /// The two charts with their limits: (altitude, pitch).
    pub fn finish(self) -> (Chart, Chart) {
        (
            self.altitude.reference("limit 5 m", MAX_ALTITUDE_ERROR_M, false, RED, Stroke::Dashed),
            self.pitch.reference("limit 1 deg", MAX_PITCH_RMS_DEG, false, RED, Stroke::Dashed),
        )
    }
}
