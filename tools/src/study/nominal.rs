//! Nominal mission and the fair frozen-inertia ablation (paper Table 6, section 4.2.3).

use anyhow::Result;

use super::cases::{self, Case, Controller, Outcome};
use super::report::{yes_no, Claim, Summary, Verdict};
use super::Context;
use crate::mission::{self, Flight, PAPER_FROZEN, PAPER_VPA};

pub fn run(ctx: &Context) -> Result<Summary> {
    let systems = ctx.systems();
    let cases: Vec<Case> = Controller::BOTH.iter().map(|&c| Case::new(c.fmu(), c, Vec::new())).collect();
    let bar = cases::progress("nominal", cases.len());
    // every output to <dir>/<controller>.csv, as `tools mission` writes it
    let flights: Vec<(Outcome, Flight)> = cases::fly(systems, &cases, &mission::FIGURE_COLUMNS, Some(&ctx.dir), &bar, |case, f| {
        Ok((Outcome::of(systems, &ctx.dir, case, &f), f))
    })?;
    let (vpa, frozen) = (&flights[0].0, &flights[1].0);

    let rows: Vec<_> = flights
        .iter()
        .map(|(o, _)| {
            let paper = if o.case.controller == Controller::Vpa { &PAPER_VPA } else { &PAPER_FROZEN };
            (o.case.controller.fmu(), &o.acceptance, Some(paper))
        })
        .collect();
    let table = mission::acceptance_table(&rows);
    let outcomes: Vec<Outcome> = flights.iter().map(|(o, _)| o.clone()).collect();
    cases::write_outcomes_csv(&ctx.dir.join("cases.csv"), &outcomes, &[])?;
    ctx.json("results.json", &outcomes)?;
    let labelled: Vec<(&str, &Flight)> = flights.iter().map(|(o, f)| (o.case.controller.fmu(), f)).collect();
    mission::write_mission_figure(&labelled, &ctx.dir)?;

    let (av, af) = (&vpa.acceptance, &frozen.acceptance);
    let rms_excess_pct = 100.0 * (av.pitch_rms_deg - af.pitch_rms_deg) / af.pitch_rms_deg;
    let claims = vec![
        Claim::new(
            "Both controllers pass the nominal 1201 s mission (Table 5 criteria)",
            "vpa yes, frozen yes",
            format!("vpa {}, frozen {}", yes_no(av.pass), yes_no(af.pass)),
            "both pass",
            Verdict::of_all(&[av.pass, af.pass]),
        ),
        Claim::new(
            "The frozen-inertia ablation is slightly better in both nominal terminal metrics, so no nominal superiority of the variable-property-aware controller",
            "altitude error 2.806 vs 2.985 m; pitch RMS 0.157 vs 0.165 deg (vpa +5.1 %)",
            format!(
                "altitude error {:.3} vs {:.3} m; pitch RMS {:.3} vs {:.3} deg (vpa {:+.1} %)",
                af.altitude_error_m, av.altitude_error_m, af.pitch_rms_deg, av.pitch_rms_deg, rms_excess_pct
            ),
            "frozen lower in altitude error and in pitch RMS",
            Verdict::of_all(&[af.altitude_error_m < av.altitude_error_m, af.pitch_rms_deg < av.pitch_rms_deg]),
        ),
        Claim::new(
            "No capacity saturation in the nominal runs",
            "saturation fraction 0.000 and 0.000",
            format!("{:.3} and {:.3}", av.saturation_fraction, af.saturation_fraction),
            "both fractions zero",
            Verdict::of_all(&[av.saturation_fraction == 0.0, af.saturation_fraction == 0.0]),
        ),
    ];
    let body = format!(
        "Both packaged systems as built, no parameter changed. Table 6 columns with the paper's row \
         under each of ours (`mission::acceptance_table`; settling = sustained settling time, \
         absolute mission time):\n\n```text\n{table}```\n\nClimb start (phase 4): vpa {}, frozen {}; \
         sustained settling after the climb start: vpa {}, frozen {}. Full records (every output, 10 Hz): \
         `nominal/controller_vpa.csv`, `nominal/controller_frozen.csv`; metrics `nominal/cases.csv`, \
         `nominal/results.json`.\n",
        cases::seconds(vpa.climb_start_s),
        cases::seconds(frozen.climb_start_s),
        cases::seconds(vpa.settling_after_climb_s),
        cases::seconds(frozen.settling_after_climb_s),
    );
    Ok(Summary::of_outcomes(
        "nominal",
        "Nominal mission and fair ablation (Table 6)",
        ctx.threads,
        &outcomes,
        claims,
        body,
        vec![ctx.existing_figure(
            "mission",
            "Nominal mission, both controllers: altitude, vertical speed, pitch, pitch rate, total mass, tank volumes, pump, drain valves; targets dashed, phase changes marked.",
        )],
    ))
}
