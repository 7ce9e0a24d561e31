//! The dispersion study's figures: Figure 16's ensembles, the convergence in n, and the two
//! variants side by side.

use plotters::style::RGBColor;

use super::ensemble::{Band, Drawn, Ensemble, Interval, Running};
use super::{Variant, HALF_WIDTH};
use airship_cosim::metrics::{TARGET_ALTITUDE_M, TARGET_PITCH_DEG};
use crate::plot::{Chart, Points, Shape, Sheet, Stroke, BLUE, GREEN, GREY, ORANGE, PURPLE, SKY};
use airship_cosim::stats::{wilson_interval, SampleStatistics, Welford, Z_95};
use crate::study::tracking::TrackingCharts;

/// Altitude and pitch of one variant's ensemble: mean, +-1 standard deviation band and, for
/// the small ensemble, every trajectory; for the large one the min-max envelope.
pub(super) fn ensemble_figure(time_s: &[f64], band: &Band, drawn: Option<&[Drawn]>, n: usize, variant: Variant) -> Sheet {
    let panel = |title: &str, y: &str, stats: &SampleStatistics, pick: fn(&Drawn) -> &Points, target: (&str, f64)| {
        let at = |f: &dyn Fn(usize) -> f64| -> Points { (0..stats.moments.len()).map(|k| (time_s[k], f(k))).collect() };
        let mean = at(&|k| stats.moments[k].mean);
        let sd = |k: usize| if stats.moments[k].count > 1 { stats.moments[k].std_dev() } else { 0.0 };
        let mut chart = Chart::new(format!("{title}, N = {n}, {}", variant.label()), "time [s]", y);
        if drawn.is_none() {
            chart = chart.band("min-max envelope", at(&|k| stats.min[k]), at(&|k| stats.max[k]), SKY, 0.25);
        }
        chart = chart.band("mean +- 1 standard deviation", at(&|k| stats.moments[k].mean - sd(k)), at(&|k| stats.moments[k].mean + sd(k)), BLUE, 0.3);
        for (k, t) in drawn.unwrap_or_default().iter().enumerate() {
            let label = if k == 0 { format!("{} runs", drawn.map_or(0, |d| d.len())) } else { String::new() };
            chart = chart.thin_line(label, pick(t).clone(), GREY);
        }
        chart.bold_line("ensemble mean", mean, BLUE).target(target.0, target.1, GREY)
    };
    Sheet::new(
        vec![
            panel("(a) altitude", "altitude h [m]", &band.altitude_m, |t| &t.altitude_m, ("target 167 m", TARGET_ALTITUDE_M)),
            panel("(b) pitch", "pitch theta [deg]", &band.pitch_deg, |t| &t.pitch_deg, ("target 12 deg", TARGET_PITCH_DEG)),
        ],
        2,
    )
}

pub(super) fn convergence_figure(variants: &[&Ensemble], n_small: usize) -> Sheet {
    let n = |r: &Running| r.n as f64;
    let small_marker = |chart: Chart| chart.reference(format!("paper's N = {n_small}"), n_small as f64, false, GREY, Stroke::Dotted);
    let mut pass = Chart::new("(a) pass rate", "runs n [-]", "pass rate [-]").log_x();
    for e in variants {
        let (c, label) = (e.variant.colour(), e.variant.label());
        pass = pass
            .band(
                format!("{label}: Wilson 95 % interval"),
                e.convergence.iter().map(|r| (n(r), r.wilson().0)).collect(),
                e.convergence.iter().map(|r| (n(r), r.wilson().1)).collect(),
                c,
                0.25,
            )
            .line(format!("{label}: running estimate"), e.convergence.iter().map(|r| (n(r), r.pass_rate())).collect(), c, e.variant.stroke());
    }
    let mean_panel = |title: &str, y: &str, pick: fn(&Running) -> &Welford, target: (&str, f64)| {
        let mut chart = Chart::new(title, "runs n [-]", y).log_x();
        for e in variants {
            // the variance needs two values: start the mean intervals at n = 2
            let from2: Vec<&Running> = e.convergence.iter().filter(|r| pick(r).count >= 2).collect();
            let lo = from2.iter().map(|r| (n(r), pick(r).mean_interval(Z_95).0)).collect();
            let hi = from2.iter().map(|r| (n(r), pick(r).mean_interval(Z_95).1)).collect();
            let mean = from2.iter().map(|r| (n(r), pick(r).mean)).collect();
            let (c, label) = (e.variant.colour(), e.variant.label());
            chart = chart.band(format!("{label}: mean +- 1.96 s/sqrt(n)"), lo, hi, c, 0.25).line(
                format!("{label}: running mean"),
                mean,
                c,
                e.variant.stroke(),
            );
        }
        small_marker(chart.target(target.0, target.1, GREY))
    };
    // the 95 % half-widths relative to their value at the paper's N
    let mut widths = Chart::new(format!("(d) 95 % interval width relative to n = {n_small}"), "runs n [-]", format!("width / width at n = {n_small} [-]"))
        .log_x()
        .log_y();
    // each measure's 95 % interval: its width is what shrinks like 1/sqrt(n)
    let measures: [(&str, Interval, RGBColor); 3] = [
        ("pass rate (Wilson)", Running::wilson, GREEN),
        ("terminal altitude", |r| r.terminal_altitude_m.mean_interval(Z_95), ORANGE),
        ("terminal pitch", |r| r.terminal_pitch_deg.mean_interval(Z_95), PURPLE),
    ];
    for e in variants {
        let base = e.convergence.get(n_small.max(2) - 1).copied().unwrap_or_default();
        for (what, interval, colour) in &measures {
            let width = |r: &Running| interval(r).1 - interval(r).0;
            let w0 = width(&base);
            let relative: Points =
                e.convergence.iter().filter(|r| r.n >= 2).map(|r| (n(r), width(r) / w0)).filter(|p| p.1.is_finite() && p.1 > 0.0).collect();
            widths = widths.line(format!("{what}, {}", e.variant.label()), relative, *colour, e.variant.stroke());
        }
    }
    let law: Points = variants[0].convergence.iter().filter(|r| r.n >= 2).map(|r| (n(r), (n_small as f64 / n(r)).sqrt())).collect();
    widths = widths.line(format!("({n_small}/n)^(1/2)"), law, GREY, Stroke::Dotted);
    Sheet::new(
        vec![
            small_marker(pass),
            mean_panel("(b) terminal altitude", "h(t_end) [m]", |r| &r.terminal_altitude_m, ("target 167 m", TARGET_ALTITUDE_M)),
            mean_panel("(c) terminal pitch", "theta(t_end) [deg]", |r| &r.terminal_pitch_deg, ("target 12 deg", TARGET_PITCH_DEG)),
            small_marker(widths),
        ],
        2,
    )
}

/// The two variants side by side: pass rate against the structural-mass factor, terminal
/// altitude against it, and the distributions of the two Table 5 tracking metrics.
pub(super) fn variants_figure(variants: &[&Ensemble]) -> Sheet {
    let mut by_mass = Chart::new("(a) pass rate by structural-mass factor", "structural-mass factor [-]", "pass rate [-]")
        .x_range(1.0 - HALF_WIDTH, 1.0 + HALF_WIDTH)
        .y_range(-0.02, 1.02);
    let mut terminal = Chart::new("(b) terminal altitude", "structural-mass factor [-]", "h(t_end) [m]");
    let mut tracking = TrackingCharts::new("(c) final-altitude error", "(d) steady-climb pitch RMS");
    for e in variants {
        let (c, label) = (e.variant.colour(), e.variant.label());
        let bins: Vec<(f64, (f64, f64), f64)> = e
            .pass_by_mass()
            .into_iter()
            .filter(|b| b.2 > 0)
            .map(|(lo, hi, n, passes)| (0.5 * (lo + hi), wilson_interval(passes, n, Z_95), passes as f64 / n as f64))
            .collect();
        let shape = if e.variant == Variant::AsDrawn { Shape::Circle } else { Shape::OpenCircle };
        by_mass = by_mass
            .band(format!("{label}: Wilson 95 %"), bins.iter().map(|b| (b.0, b.1 .0)).collect(), bins.iter().map(|b| (b.0, b.1 .1)).collect(), c, 0.2)
            .line(label, bins.iter().map(|b| (b.0, b.2)).collect(), c, e.variant.stroke())
            .markers("", bins.iter().map(|b| (b.0, b.2)).collect(), c, shape);
        let points: Points = e.metrics.iter().filter(|m| m.terminal_altitude_m.is_finite()).map(|m| (m.mass_factor, m.terminal_altitude_m)).collect();
        terminal = terminal.sized_markers(label, points, c, shape, 3);
        let metric = |pick: fn(&super::ensemble::CaseMetrics) -> f64| e.metrics.iter().map(pick).collect::<Vec<_>>();
        tracking = tracking.add(label, &metric(|m| m.altitude_error_m), &metric(|m| m.pitch_rms_deg), c, e.variant.stroke());
    }
    let (altitude, pitch) = tracking.finish();
    Sheet::new(vec![by_mass, terminal.target("target 167 m", TARGET_ALTITUDE_M, GREY), altitude, pitch], 2)
}
