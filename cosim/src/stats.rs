//! Ensemble statistics of the studies: streaming mean and variance (Welford), per time
//! sample for the dispersion band; confidence intervals of a pass rate (Wilson) and of a
//! mean (normal approximation); the sensitivity spread of a sweep; the distribution of a
//! metric over an ensemble (percentiles, empirical distribution function).

use serde::Serialize;

use crate::metrics::percentile;

/// z of a two-sided 95 % normal interval.
pub const Z_95: f64 = 1.959963984540054;

/// Streaming mean and variance (Welford 1962), one value at a time, in O(1) memory and
/// without the cancellation of the sum-of-squares formula.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Welford {
    pub count: u64,
    pub mean: f64,
    /// Sum of squared deviations from the running mean.
    m2: f64,
}

impl Welford {
    pub fn push(&mut self, x: f64) {
        self.count += 1;
        let delta = x - self.mean;
        self.mean += delta / self.count as f64;
        self.m2 += delta * (x - self.mean);
    }

    /// Sample variance (divisor n - 1); NaN below two values.
    pub fn variance(&self) -> f64 {
        if self.count < 2 {
            f64::NAN
        } else {
            self.m2 / (self.count - 1) as f64
        }
    }

    pub fn std_dev(&self) -> f64 {
        self.variance().sqrt()
    }

    /// mean +- z s / sqrt(n): the normal-approximation confidence interval of the mean.
    pub fn mean_interval(&self, z: f64) -> (f64, f64) {
        let half = z * self.std_dev() / (self.count as f64).sqrt();
        (self.mean - half, self.mean + half)
    }
}

/// Per-sample statistics of an ensemble of time series on one time grid: each series is
/// pushed once and dropped, so memory is one accumulator per sample whatever the ensemble
/// size. A series that ended early contributes to its samples only.
#[derive(Clone, Debug, Default)]
pub struct SampleStatistics {
    pub moments: Vec<Welford>,
    pub min: Vec<f64>,
    pub max: Vec<f64>,
}

impl SampleStatistics {
    pub fn push_series(&mut self, values: &[f64]) {
        if values.len() > self.moments.len() {
            self.moments.resize(values.len(), Welford::default());
            self.min.resize(values.len(), f64::INFINITY);
            self.max.resize(values.len(), f64::NEG_INFINITY);
        }
        for (k, &v) in values.iter().enumerate() {
            self.moments[k].push(v);
            self.min[k] = self.min[k].min(v);
            self.max[k] = self.max[k].max(v);
        }
    }
}

/// Wilson score interval of a binomial proportion `successes / n` at normal quantile `z`
/// (Wilson 1927): unlike the Wald interval it stays inside [0, 1] and is not degenerate
/// when every run passes.
pub fn wilson_interval(successes: u64, n: u64, z: f64) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let n = n as f64;
    let p = successes as f64 / n;
    let z2 = z * z;
    let denominator = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denominator;
    let half = z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denominator;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// Sensitivity spread of a sweep: max - min of a metric over its points (NaN if empty or
/// if a point has no value).
pub fn spread(values: &[f64]) -> f64 {
    if values.is_empty() || values.iter().any(|v| !v.is_finite()) {
        return f64::NAN;
    }
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    max - min
}

/// [`spread`] of a metric that some points may lack (a run that never settles): None then.
pub fn spread_of(values: &[Option<f64>]) -> Option<f64> {
    let all: Option<Vec<f64>> = values.iter().copied().collect();
    all.filter(|v| !v.is_empty()).map(|v| spread(&v))
}

/// A metric over an ensemble: how many runs have it finite, and their mean, standard
/// deviation and percentiles (metrics.rs's interpolation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Distribution {
    pub runs: usize,
    pub finite: usize,
    pub mean: f64,
    pub std_dev: f64,
    pub min: f64,
    pub p5: f64,
    pub p25: f64,
    pub median: f64,
    pub p75: f64,
    pub p95: f64,
    pub max: f64,
}

impl Distribution {
    /// Over the finite `values` (the others count in `runs` only).
    pub fn of(values: &[f64]) -> Distribution {
        let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        let mut moments = Welford::default();
        finite.iter().for_each(|&v| moments.push(v));
        let at = |p: f64| percentile(&finite, p);
        Distribution {
            runs: values.len(),
            finite: finite.len(),
            mean: if finite.is_empty() { f64::NAN } else { moments.mean },
            std_dev: moments.std_dev(),
            min: at(0.0),
            p5: at(5.0),
            p25: at(25.0),
            median: at(50.0),
            p75: at(75.0),
            p95: at(95.0),
            max: at(100.0),
        }
    }
}

/// The empirical distribution function F(x) = #{runs with value <= x} / runs as a step
/// path: the runs without a finite value (or outside `keep`) never count, so F ends below 1
/// by their share.
pub fn ecdf(values: &[f64], keep: impl Fn(f64) -> bool) -> Vec<(f64, f64)> {
    let mut sorted: Vec<f64> = values.iter().copied().filter(|v| v.is_finite() && keep(*v)).collect();
    sorted.sort_by(f64::total_cmp);
    let n = values.len() as f64;
    let mut steps = Vec::with_capacity(2 * sorted.len());
    for (k, &v) in sorted.iter().enumerate() {
        steps.push((v, k as f64 / n));
        steps.push((v, (k + 1) as f64 / n));
    }
    steps
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_pass(values: &[f64]) -> (f64, f64) {
        let n = values.len() as f64;
        let mean = values.iter().sum::<f64>() / n;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
        (mean, var)
    }

    #[test]
    fn welford_matches_the_two_pass_formulas() {
        // a large offset, where the one-pass sum-of-squares formula loses every digit
        let values: Vec<f64> = (0..1000).map(|k| 1e8 + ((k * 37) % 101) as f64 * 0.01).collect();
        let mut w = Welford::default();
        values.iter().for_each(|&v| w.push(v));
        let (mean, var) = two_pass(&values);
        assert_eq!(w.count, 1000);
        assert!((w.mean - mean).abs() <= 1e-7, "{} vs {mean}", w.mean);
        assert!((w.variance() / var - 1.0).abs() <= 1e-9, "{} vs {var}", w.variance());
        // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sample variance 32/7
        let mut w = Welford::default();
        [2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0].iter().for_each(|&v| w.push(v));
        assert_eq!(w.mean, 5.0);
        assert!((w.variance() - 32.0 / 7.0).abs() < 1e-12);
        let (lo, hi) = w.mean_interval(Z_95);
        let half = Z_95 * (32.0f64 / 7.0).sqrt() / 8f64.sqrt();
        assert!((lo - (5.0 - half)).abs() < 1e-12 && (hi - (5.0 + half)).abs() < 1e-12);
        assert!(Welford::default().variance().is_nan());
    }

    #[test]
    fn sample_statistics_are_welford_per_sample_and_take_short_series() {
        let series = [vec![1.0, 2.0, 3.0], vec![3.0, 6.0, 9.0], vec![5.0, 10.0]];
        let mut s = SampleStatistics::default();
        series.iter().for_each(|v| s.push_series(v));
        assert_eq!(s.moments.len(), 3);
        assert_eq!((s.moments[0].mean, s.moments[0].variance()), (3.0, 4.0));
        assert_eq!((s.moments[1].mean, s.moments[1].variance()), (6.0, 16.0));
        // the last sample has only the two long series
        assert_eq!(s.moments[2].count, 2);
        assert_eq!((s.moments[2].mean, s.moments[2].variance()), (6.0, 18.0));
        assert_eq!((s.min[1], s.max[1]), (2.0, 10.0));
    }

    #[test]
    fn wilson_interval_against_hand_computed_values() {
        // 18 of 20: p = 0.9, centre (p + z^2/2n)/(1 + z^2/n), half-width
        // z sqrt(p(1-p)/n + z^2/4n^2)/(1 + z^2/n), by hand: 0.69897 .. 0.97213
        let (lo, hi) = wilson_interval(18, 20, Z_95);
        assert!((lo - 0.698966).abs() < 1e-6 && (hi - 0.972134).abs() < 1e-6, "{lo} {hi}");
        // all pass: the upper end is 1, the lower end n/(n + z^2)
        let (lo, hi) = wilson_interval(20, 20, Z_95);
        assert!((lo - 20.0 / (20.0 + Z_95 * Z_95)).abs() < 1e-12 && hi == 1.0, "{lo} {hi}");
        let (lo, hi) = wilson_interval(0, 20, Z_95);
        assert!(lo == 0.0 && (hi - Z_95 * Z_95 / (20.0 + Z_95 * Z_95)).abs() < 1e-12);
        // it narrows like 1/sqrt(n)
        let (lo, hi) = wilson_interval(1990, 2000, Z_95);
        assert!((lo - 0.990820).abs() < 1e-6 && (hi - 0.997282).abs() < 1e-6, "{lo} {hi}");
    }

    #[test]
    fn sensitivity_spread_is_max_minus_min() {
        assert!((spread(&[0.165, 0.137, 0.150, 0.156, 0.156]) - 0.028).abs() < 1e-12);
        assert!((spread(&[0.230, 0.153, 0.160, 0.197, 0.229]) - 0.077).abs() < 1e-12);
        assert_eq!(spread(&[2.0]), 0.0);
        assert!(spread(&[]).is_nan() && spread(&[1.0, f64::NAN]).is_nan());
        assert_eq!(spread_of(&[Some(418.6), Some(409.6), Some(411.0)]), Some(418.6 - 409.6));
        assert_eq!(spread_of(&[Some(1.0), None]), None);
    }

    #[test]
    fn distributions_count_finite_values_and_interpolate_percentiles() {
        // 0, 1, ..., 100 and two runs without a value: P5 = 5, median 50, mean 50
        let mut values: Vec<f64> = (0..=100).map(f64::from).collect();
        values.extend([f64::NAN, f64::INFINITY]);
        let d = Distribution::of(&values);
        assert_eq!((d.runs, d.finite), (103, 101));
        assert_eq!((d.min, d.p5, d.p25, d.median, d.p75, d.p95, d.max), (0.0, 5.0, 25.0, 50.0, 75.0, 95.0, 100.0));
        assert!((d.mean - 50.0).abs() < 1e-12);
        // sample standard deviation of 0..=100: sqrt(101 * 102 / 12)
        assert!((d.std_dev - (101.0f64 * 102.0 / 12.0).sqrt()).abs() < 1e-9, "{}", d.std_dev);
        let none = Distribution::of(&[f64::NAN]);
        assert!(none.finite == 0 && none.mean.is_nan() && none.median.is_nan());
    }

    #[test]
    fn the_empirical_distribution_steps_by_one_run_and_leaves_out_missing_values() {
        let steps = ecdf(&[3.0, 1.0, f64::NAN, 2.0], |_| true);
        assert_eq!(steps, [(1.0, 0.0), (1.0, 0.25), (2.0, 0.25), (2.0, 0.5), (3.0, 0.5), (3.0, 0.75)]);
        // a log axis keeps only positive values; F still counts every run
        assert_eq!(ecdf(&[0.0, 10.0], |v| v > 0.0), [(10.0, 0.0), (10.0, 0.5)]);
    }
}
