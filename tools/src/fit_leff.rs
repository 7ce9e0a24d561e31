//! `tools fit-leff`: run the moc FMU through the FMI C API for every refinement grid, fit
//! L_eff on each record and write the paper's Figure 11/12 outputs (SPEC section 8).

use std::path::{Path, PathBuf};

use anyhow::{Context as _, Result};

use airship_cosim::fmi::{BaseType, Fmu, Logging};
use crate::leff::{self, Interval, Record, RefinementRun, ValveSignal, REFINEMENT_CELLS};

/// The reference case of SPEC section 8 as the moc FMU's parameters.
pub struct ReferenceCase {
    pub pipe_length_m: f64,
    pub wave_speed_m_s: f64,
    pub density_kg_m3: f64,
    pub closure_duration_s: f64,
    pub record_s: f64,
    pub reference_cells: usize,
}

pub const PAPER_CASE: ReferenceCase = ReferenceCase {
    pipe_length_m: 50.0,
    wave_speed_m_s: 1200.0,
    density_kg_m3: 1025.0,
    closure_duration_s: 0.25,
    record_s: 2.0,
    reference_cells: 100,
};

/// Which valve channel of the moc FMU a record takes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum ValveChannel {
    /// `valve_flow`, differentiated by central differences as the paper does with a record.
    #[default]
    Flow,
    /// `valve_flow_rate`, the FMU's analytic dQ/dt of the built-in closure.
    Rate,
}

/// One MOC run through the FMU, sampled at every internal step: the communication step is
/// the CFL-one step dt = L/(N a), and each sample is stamped with the FMU's `grid_time`.
pub fn record_through_fmi(
    fmu: &Fmu,
    case: &ReferenceCase,
    cells: usize,
    channel: ValveChannel,
) -> Result<Record> {
    let md = fmu.model_description();
    let vr = |name: &str, base| md.value_reference(name, base);
    let (length, speed, density, duration) = (
        vr("pipe_length", BaseType::Real)?,
        vr("wave_speed", BaseType::Real)?,
        vr("density", BaseType::Real)?,
        vr("closure_duration", BaseType::Real)?,
    );
    let outputs = [
        vr("grid_time", BaseType::Real)?,
        vr("reaction_force", BaseType::Real)?,
        match channel {
            ValveChannel::Flow => vr("valve_flow", BaseType::Real)?,
            ValveChannel::Rate => vr("valve_flow_rate", BaseType::Real)?,
        },
    ];
    let cells_vr = vr("cells", BaseType::Integer)?;

    let mut slave = fmu.instantiate(&format!("moc{cells}"), Logging { logging_on: false, echo: true })?;
    slave.setup_experiment(None, 0.0, Some(case.record_s))?;
    slave.set_real(
        &[length, speed, density, duration],
        &[case.pipe_length_m, case.wave_speed_m_s, case.density_kg_m3, case.closure_duration_s],
    )?;
    slave.set_integer(&[cells_vr], &[i32::try_from(cells).context("cell count")?])?;
    slave.enter_initialization_mode()?;
    slave.exit_initialization_mode()?;

    let dt = case.pipe_length_m / cells as f64 / case.wave_speed_m_s;
    let steps = (case.record_s / dt).round() as usize;
    let mut time_s = Vec::with_capacity(steps + 1);
    let mut reaction_force_n = Vec::with_capacity(steps + 1);
    let mut valve = Vec::with_capacity(steps + 1);
    let mut sample = [0.0; 3];
    for k in 0..=steps {
        if k > 0 {
            slave.do_step((k - 1) as f64 * dt, dt)?;
        }
        slave.get_real(&outputs, &mut sample)?;
        time_s.push(sample[0]);
        reaction_force_n.push(sample[1]);
        valve.push(sample[2]);
    }
    slave.terminate()?;
    let valve = match channel {
        ValveChannel::Flow => ValveSignal::Flow(valve),
        ValveChannel::Rate => ValveSignal::Rate(valve),
    };
    Ok(Record {
        time_s,
        reaction_force_n,
        valve,
    })
}

/// Run the refinement through the FMU at `fmu_path` and write everything into `out`.
pub fn run(fmu_path: &Path, out: &Path) -> Result<(Vec<RefinementRun>, Vec<PathBuf>)> {
    run_on(fmu_path, out, ValveChannel::Flow)
}

/// [`run`] with the valve `channel` chosen.
pub fn run_on(
    fmu_path: &Path,
    out: &Path,
    channel: ValveChannel,
) -> Result<(Vec<RefinementRun>, Vec<PathBuf>)> {
    let fmu = Fmu::open(fmu_path).with_context(|| format!("opening {}", fmu_path.display()))?;
    let case = PAPER_CASE;
    let closure = Interval { start_s: 0.0, end_s: case.closure_duration_s };
    let runs = leff::refine(&REFINEMENT_CELLS, |cells| record_through_fmi(&fmu, &case, cells, channel), closure, case.density_kg_m3)?;
    let paths = leff::write_outputs(out, &runs, case.reference_cells)?;
    Ok((runs, paths))
}

/// The refinement table as the terminal shows it.
pub fn summary(runs: &[RefinementRun]) -> String {
    let mut text = String::from(
        "cells  L_eff [m]   peak F_MOC [kN]  reduced peak [kN]  RMSE [N]  NRMSE [%]  peak vs 200 [%]\n",
    );
    for row in leff::refinement_rows(runs) {
        text.push_str(&format!(
            "{:>5}  {:>9.3}  {:>15.3}  {:>17.3}  {:>8.1}  {:>9.2}  {:>15.2e}\n",
            row.cells,
            row.fit.leff_m,
            row.fit.peak_moc_n / 1e3,
            row.fit.peak_reduced_n / 1e3,
            row.fit.rmse_full_n,
            row.fit.nrmse_closure_pct,
            row.peak_vs_finest_pct,
        ));
    }
    text.push_str("paper (100 cells): L_eff 55.240 m, peak 4.507 kN, reduced 3.558 kN, RMSE 244.4 N, NRMSE 15.3 %, 100 vs 200: 2.2e-4 %\n");
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's reference numbers, computed through the FMI C API from the built moc FMU.
    #[test]
    fn fit_through_the_fmu_reproduces_the_paper() {
        let fmu = crate::test_fmus::path("moc");
        let out = std::env::temp_dir().join(format!("fit-leff-test-{}", std::process::id()));
        let (runs, paths) = run(&fmu, &out).unwrap();
        let fit = &runs.iter().find(|r| r.cells == 100).unwrap().fit;
        assert!((fit.leff_m - 55.240).abs() <= 0.005, "L_eff {}", fit.leff_m);
        assert!((fit.peak_moc_n - 4507.0).abs() <= 5.0, "peak {}", fit.peak_moc_n);
        assert!((fit.peak_reduced_n - 3558.0).abs() <= 5.0, "reduced peak {}", fit.peak_reduced_n);
        assert!((fit.rmse_full_n - 244.4).abs() <= 0.5, "RMSE {}", fit.rmse_full_n);
        assert!((fit.nrmse_closure_pct - 15.3).abs() <= 0.1, "NRMSE {}", fit.nrmse_closure_pct);
        let rows = leff::refinement_rows(&runs);
        let diff = rows.iter().find(|r| r.cells == 100).unwrap().peak_vs_finest_pct.abs();
        assert!((1e-4..1e-3).contains(&diff), "100 vs 200 cells peak difference {diff} %");
        for p in paths {
            assert!(std::fs::metadata(&p).unwrap().len() > 0, "{}", p.display());
        }
        std::fs::remove_dir_all(out).unwrap();
    }

    /// The FMU's analytic dQ/dt and the differentiated flow record give the same fit.
    #[test]
    fn rate_and_flow_channels_agree() {
        let fmu = Fmu::open(&crate::test_fmus::path("moc")).unwrap();
        let closure = Interval { start_s: 0.0, end_s: PAPER_CASE.closure_duration_s };
        let [flow, rate] = [ValveChannel::Flow, ValveChannel::Rate].map(|channel| {
            let record = record_through_fmi(&fmu, &PAPER_CASE, 100, channel).unwrap();
            leff::fit(&record, closure, PAPER_CASE.density_kg_m3).unwrap()
        });
        assert!((rate.leff_m - flow.leff_m).abs() <= 0.005, "L_eff {} vs {}", rate.leff_m, flow.leff_m);
        assert!((rate.leff_m - 55.240).abs() <= 0.01, "L_eff from the rate {}", rate.leff_m);
        assert!((rate.peak_moc_n - flow.peak_moc_n).abs() < 1e-9, "same MOC run");
    }
}
