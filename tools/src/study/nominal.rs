//! Nominal mission and the fair frozen-inertia ablation (paper Table 6, section 4.2.3).

use anyhow::Result;

use super::cases::{self, Case, Controller, Outcome};
use super::report::{self, yes_no, Claim, Summary, Verdict};
use super::Context;
use airship_cosim::Flight;
use crate::mission::{self, PAPER_FROZEN, PAPER_VPA};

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
    let claims = vec![
        Claim::new(
            "Both controllers pass the nominal 1201 s mission (Table 5 criteria)",
            "vpa yes, frozen yes",
            format!("vpa {}, frozen {}", yes_no(av.pass), yes_no(af.pass)),
            "both pass",
            report::EXACT,
            Verdict::of_all(&[av.pass, af.pass]),
        ),
        report::lower_in_both(
            "The frozen-inertia ablation is slightly better in both nominal terminal metrics, so no nominal superiority of the variable-property-aware controller",
            ("frozen", "vpa"),
            [af, av],
            [&PAPER_FROZEN, &PAPER_VPA],
        ),
        Claim::new(
            "No capacity saturation in the nominal runs",
            "saturation fraction 0.000 and 0.000",
            format!("{:.3} and {:.3}", av.saturation_fraction, af.saturation_fraction),
            "both fractions zero",
            "none: the paper's 0.000 is no saturated sample, and one sample is a difference",
            Verdict::of_all(&[av.saturation_fraction == 0.0, af.saturation_fraction == 0.0]),
        ),
    ];
    let body = format!(
        "Both packaged systems as built, no parameter changed. Table 6 columns with the paper's row \
         under each of ours (`mission::acceptance_table`: pitch RMS from climb initiation + 300 s to \
         the end, which Table 5 judges, beside the last 300 s and the whole of phase 4; settling = sustained \
         settling time after climb initiation):\n\n```text\n{table}```\n\nClimb start (phase 4): vpa {}, frozen {}; \
         sustained settling after the climb start: vpa {}, frozen {}. Full records (every output, 10 Hz): \
         `nominal/controller_vpa.csv`, `nominal/controller_frozen.csv`; metrics `nominal/cases.csv`, \
         `nominal/results.json`.\n",
        cases::seconds(vpa.acceptance.climb_start_s),
        cases::seconds(frozen.acceptance.climb_start_s),
        cases::seconds(vpa.acceptance.settling_after_climb_s),
        cases::seconds(frozen.acceptance.settling_after_climb_s),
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
