//! What a study hands back (its claims beside the paper's, a Markdown section, its figures
//! and rerun commands, saved as `<study>/summary.json`) and the report assembled from every
//! saved summary, so that rerunning one study refreshes its part of `report.md` only.

use std::path::{Path, PathBuf};

use anyhow::{Context as _, Result};
use serde::{Deserialize, Serialize};

use super::cases::Outcome;
use airship_cosim::metrics::Acceptance;
use crate::bundle::Sensors;
use crate::mission::PaperRow;

/// Does our number support the paper's claim?
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Yes,
    Partly,
    No,
}

/// How far our number may lie from the paper's and still reproduce it, and why (SPEC 12:
/// a claim counts as reproduced only within a stated numeric tolerance).
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// In the claim's unit, or as a fraction of the paper's number.
    pub width: Width,
    pub reason: &'static str,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Width {
    Absolute(f64),
    Relative(f64),
}

/// The tolerance of an effect size (a relative change or a difference between the two
/// controllers) that our plant cannot be expected to reproduce to the paper's digits.
pub const EFFECT_SIZE: Tolerance = Tolerance {
    width: Width::Relative(0.25),
    reason: "an effect counts as reproduced within a quarter of the paper's size: our aerodynamic table and \
             tuning differ from the paper's (SPEC 5), so its printed digits are out of reach, but an effect below \
             3/4 or above 5/4 of the paper's is a different effect",
};

impl Tolerance {
    pub const fn absolute(value: f64, reason: &'static str) -> Tolerance {
        Tolerance { width: Width::Absolute(value), reason }
    }

    /// The largest |ours - paper| admitted.
    pub fn half_width(&self, paper: f64) -> f64 {
        match self.width {
            Width::Absolute(w) => w,
            Width::Relative(f) => f * paper.abs(),
        }
    }

    pub fn admits(&self, ours: f64, paper: f64) -> bool {
        (ours - paper).abs() <= self.half_width(paper)
    }

    /// "+-x unit" (or "+-p % of the paper's"), then the reason.
    fn text(&self, unit: &str) -> String {
        let width = match self.width {
            Width::Absolute(w) => format!("+-{w} {unit}"),
            Width::Relative(f) => format!("+-{} % of the paper's", 100.0 * f),
        };
        format!("{}: {}", width.trim_end(), self.reason)
    }
}

/// What kind of number a numeric claim gives, which sets what "partly" means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A signed effect (a change, a difference, a reduction): its sign is the claimed
    /// direction, so the right sign alone earns "partly".
    Effect,
    /// A magnitude, whose sign says nothing: "partly" needs the same sign and at most a
    /// factor of two from the paper's.
    Magnitude,
}

impl Verdict {
    pub fn of(yes: bool) -> Verdict {
        if yes { Verdict::Yes } else { Verdict::No }
    }

    /// Yes when every condition holds, Partly when some do, No when none does.
    pub fn of_all(conditions: &[bool]) -> Verdict {
        match conditions.iter().filter(|c| **c).count() {
            n if n == conditions.len() => Verdict::Yes,
            0 => Verdict::No,
            _ => Verdict::Partly,
        }
    }

    /// A claim of several numbers: Yes when every one is within its tolerance (and the
    /// claimed direction holds), Partly when only the direction holds, else No.
    pub fn graded(within: bool, direction: bool) -> Verdict {
        match (within && direction, direction) {
            (true, _) => Verdict::Yes,
            (false, true) => Verdict::Partly,
            _ => Verdict::No,
        }
    }

    /// One number: Yes within `tolerance` of the paper's; Partly as `kind` says; else No.
    /// A number that is not finite supports nothing.
    pub fn numeric(ours: f64, paper: f64, kind: Kind, tolerance: &Tolerance) -> Verdict {
        let same_sign = ours * paper > 0.0;
        let direction = match kind {
            Kind::Effect => same_sign,
            Kind::Magnitude => same_sign && (0.5..=2.0).contains(&(ours / paper)),
        };
        Verdict::graded(tolerance.admits(ours, paper), direction && ours.is_finite())
    }

    fn text(self) -> &'static str {
        match self {
            Verdict::Yes => "**yes**",
            Verdict::Partly => "partly",
            Verdict::No => "**no**",
        }
    }
}

/// One claim of the paper, its number, ours, how support is judged (the test, and the
/// tolerance with its reason), and the verdict.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Claim {
    pub claim: String,
    pub paper: String,
    pub ours: String,
    /// The test applied to our number.
    pub test: String,
    /// How far ours may be from the paper's, and why; for a count or a yes/no, why it is exact.
    pub tolerance: String,
    pub verdict: Verdict,
}

/// `x` to four significant digits, without trailing zeros.
fn significant(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return x.to_string();
    }
    let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    let text = format!("{x:.decimals$}");
    if text.contains('.') { text.trim_end_matches('0').trim_end_matches('.').to_owned() } else { text }
}

/// The tolerance text of a claim that is a count or a yes/no.
pub const EXACT: &str = "none: a count or a yes/no is reproduced exactly or not at all";
/// The tolerance text of a claim the paper gives no number for.
pub const NO_NUMBER: &str = "none: the paper gives no number to reproduce; the test is the stated condition";

impl Claim {
    pub fn new(claim: &str, paper: &str, ours: String, test: &str, tolerance: &str, verdict: Verdict) -> Claim {
        Claim { claim: claim.to_owned(), paper: paper.to_owned(), ours, test: test.to_owned(), tolerance: tolerance.to_owned(), verdict }
    }

    /// A claim of one number, `paper_value` (printed as `paper`), against ours (printed as
    /// `ours`), graded by [`Verdict::numeric`]; `unit` is the unit of an absolute tolerance.
    #[allow(clippy::too_many_arguments)]
    pub fn numeric(
        claim: &str,
        paper: &str,
        ours: String,
        (ours_value, paper_value): (f64, f64),
        unit: &str,
        kind: Kind,
        tolerance: &Tolerance,
    ) -> Claim {
        let partly = match kind {
            Kind::Effect => "the same sign",
            Kind::Magnitude => "the same sign and within a factor of two",
        };
        let test = format!(
            "yes: within {} of the paper's {}{}; partly: {partly}",
            significant(tolerance.half_width(paper_value)),
            significant(paper_value),
            if unit.is_empty() { String::new() } else { format!(" {unit}") }
        );
        Claim::new(claim, paper, ours, &test, &tolerance.text(unit), Verdict::numeric(ours_value, paper_value, kind, tolerance))
    }
}

/// The claim that run `a` ends with a lower final-altitude error and steady-climb pitch RMS
/// than run `b`, graded on the relative changes (% of `b`'s) against the paper's by
/// [`EFFECT_SIZE`]: partly when `a` is lower in both.
pub fn lower_in_both(claim: &str, (a_name, b_name): (&str, &str), ours: [&Acceptance; 2], paper: [&PaperRow; 2]) -> Claim {
    let change = |a: f64, b: f64| 100.0 * (a - b) / b;
    let ours_change = (change(ours[0].altitude_error_m, ours[1].altitude_error_m), change(ours[0].pitch_rms_deg, ours[1].pitch_rms_deg));
    let paper_change = (change(paper[0].altitude_error_m, paper[1].altitude_error_m), change(paper[0].pitch_rms_deg, paper[1].pitch_rms_deg));
    let text = |(a_alt, b_alt, a_rms, b_rms): (f64, f64, f64, f64), (alt, rms): (f64, f64)| {
        format!("altitude error {a_alt:.3} vs {b_alt:.3} m; pitch RMS {a_rms:.3} vs {b_rms:.3} deg ({a_name} {alt:+.1} % and {rms:+.1} % against {b_name})")
    };
    Claim::new(
        claim,
        &text((paper[0].altitude_error_m, paper[1].altitude_error_m, paper[0].pitch_rms_deg, paper[1].pitch_rms_deg), paper_change),
        text((ours[0].altitude_error_m, ours[1].altitude_error_m, ours[0].pitch_rms_deg, ours[1].pitch_rms_deg), ours_change),
        &format!("yes: both changes within the tolerance of the paper's; partly: {a_name} lower in both"),
        &format!("+-25 % of each of the paper's changes: {}", EFFECT_SIZE.reason),
        Verdict::graded(
            EFFECT_SIZE.admits(ours_change.0, paper_change.0) && EFFECT_SIZE.admits(ours_change.1, paper_change.1),
            ours[0].altitude_error_m < ours[1].altitude_error_m && ours[0].pitch_rms_deg < ours[1].pitch_rms_deg,
        ),
    )
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct FigureRef {
    /// PNG path relative to the report.
    pub png: String,
    pub caption: String,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Rerun {
    pub case: String,
    pub command: String,
}

/// A finished study.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Summary {
    pub study: String,
    pub title: String,
    pub runs: usize,
    pub threads: usize,
    pub wall_time_s: f64,
    pub claims: Vec<Claim>,
    /// Markdown: setup, tables, our numbers.
    pub body: String,
    pub figures: Vec<FigureRef>,
    pub reruns: Vec<Rerun>,
    /// Where further rerun commands are listed (a CSV), if not all are in `reruns`.
    pub more_reruns: Option<String>,
}

impl Summary {
    /// The summary of a study that flew `outcomes`, each rerunnable by its command.
    pub fn of_outcomes(
        study: &str,
        title: &str,
        threads: usize,
        outcomes: &[Outcome],
        claims: Vec<Claim>,
        body: String,
        figures: Vec<FigureRef>,
    ) -> Summary {
        Summary {
            study: study.into(),
            title: title.into(),
            runs: outcomes.len(),
            threads,
            wall_time_s: 0.0,
            claims,
            body,
            figures,
            reruns: outcomes.iter().map(|o| Rerun { case: o.case.id.clone(), command: o.command.clone() }).collect(),
            more_reruns: None,
        }
    }

    pub fn save(&self, dir: &Path) -> Result<PathBuf> {
        let path = dir.join("summary.json");
        std::fs::write(&path, serde_json::to_string_pretty(self)? + "\n").with_context(|| format!("writing {}", path.display()))?;
        Ok(path)
    }
}

pub fn yes_no(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

fn cell(text: &str) -> String {
    text.replace('|', "\\|").replace('\n', " ")
}

/// `report.md` in `root` from the `summary.json` of every study in `order` found there, all
/// flown with `sensors`.
pub fn write_report(root: &Path, order: &[&str], sensors: Sensors) -> Result<PathBuf> {
    let mut summaries = Vec::new();
    let mut missing = Vec::new();
    for name in order {
        let path = root.join(name).join("summary.json");
        match std::fs::read_to_string(&path) {
            Ok(text) => summaries.push(serde_json::from_str::<Summary>(&text).with_context(|| format!("reading {}", path.display()))?),
            Err(_) => missing.push(*name),
        }
    }
    let mut md = String::from(
        "# Studies: our numbers beside the paper's\n\n\
         Cheng et al., *Drones* 2026, 10, 704, section 4, rerun on our FMUs with `tools study <name>` \
         (definitions: `docs/studies.md`; metrics: `cosim/src/metrics.rs`). Our aerodynamic table and \
         controller tuning differ from the paper's, so the numbers differ in detail; the verdict says \
         whether ours supports the paper's claim, by the test stated beside it.\n\n",
    );
    md.push_str(&format!("Sensors: **{}**, {}.\n\n", sensors.label(), sensors.description()));
    if !missing.is_empty() {
        md.push_str(&format!("Not run yet: {}.\n\n", missing.iter().map(|m| format!("`{m}`")).collect::<Vec<_>>().join(", ")));
    }
    md.push_str("## Claims\n\n| study | paper's claim | paper | ours | test | tolerance and why | ours supports it? |\n|---|---|---|---|---|---|---|\n");
    for s in &summaries {
        for c in &s.claims {
            md.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} | {} |\n",
                s.study,
                cell(&c.claim),
                cell(&c.paper),
                cell(&c.ours),
                cell(&c.test),
                cell(&c.tolerance),
                c.verdict.text()
            ));
        }
    }
    md.push_str("\n## Run times\n\n| study | runs | threads | wall time |\n|---|---|---|---|\n");
    for s in &summaries {
        md.push_str(&format!("| {} | {} | {} | {:.1} s |\n", s.study, s.runs, s.threads, s.wall_time_s));
    }
    let total: f64 = summaries.iter().map(|s| s.wall_time_s).sum();
    md.push_str(&format!("| all listed | {} | | {:.1} s |\n", summaries.iter().map(|s| s.runs).sum::<usize>(), total));
    for s in &summaries {
        md.push_str(&format!("\n## {} (`tools study {}`)\n\n{}\n", s.title, s.study, s.body.trim_end()));
        for f in &s.figures {
            md.push_str(&format!("\n![{}]({})\n\n*{}*\n", cell(&f.caption), f.png, f.caption));
        }
        if !s.reruns.is_empty() {
            md.push_str(&format!(
                "\n<details><summary>Rerun a case alone ({} commands)</summary>\n\n```sh\n",
                s.reruns.len()
            ));
            for r in &s.reruns {
                md.push_str(&format!("# {}\n{}\n", r.case, r.command));
            }
            md.push_str("```\n\n</details>\n");
        }
        if let Some(more) = &s.more_reruns {
            md.push_str(&format!("\n{more}\n"));
        }
    }
    let path = root.join("report.md");
    std::fs::write(&path, md).with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdicts() {
        assert_eq!(Verdict::of_all(&[true, true]), Verdict::Yes);
        assert_eq!(Verdict::of_all(&[true, false]), Verdict::Partly);
        assert_eq!(Verdict::of_all(&[false, false]), Verdict::No);
        assert_eq!(Verdict::graded(true, true), Verdict::Yes);
        assert_eq!(Verdict::graded(false, true), Verdict::Partly);
        assert_eq!(Verdict::graded(true, false), Verdict::No, "within the numbers but against the claimed direction");
        assert_eq!(Verdict::graded(false, false), Verdict::No);
    }

    #[test]
    fn a_numeric_claim_is_supported_only_within_its_tolerance() {
        let tol = Tolerance::absolute(0.05, "test");
        // the edges of an absolute tolerance (exact binary fractions, so the edge is exact)
        let quarter = Tolerance::absolute(0.25, "test");
        assert_eq!(Verdict::numeric(1.25, 1.0, Kind::Magnitude, &quarter), Verdict::Yes);
        assert_eq!(Verdict::numeric(0.75, 1.0, Kind::Magnitude, &quarter), Verdict::Yes);
        assert_eq!(Verdict::numeric(1.2500001, 1.0, Kind::Magnitude, &quarter), Verdict::Partly);
        assert_eq!(Verdict::numeric(-0.59, -0.59, Kind::Magnitude, &tol), Verdict::Yes);
        // a magnitude: partly needs the same sign and a factor of two
        assert_eq!(Verdict::numeric(-0.9, -0.59, Kind::Magnitude, &tol), Verdict::Partly);
        assert_eq!(Verdict::numeric(-1.3, -0.59, Kind::Magnitude, &tol), Verdict::No);
        assert_eq!(Verdict::numeric(0.59, -0.59, Kind::Magnitude, &tol), Verdict::No);
        assert_eq!(Verdict::numeric(5000.0, 2030.33, Kind::Magnitude, &Tolerance::absolute(100.0, "test")), Verdict::No);
        // the paper's 1.30 x inertia effect, -31.8 % lower RMS and 12.9 s earlier settling,
        // against ours of -1.0 % and 2.4 s: the right sign, not the size
        assert_eq!(Verdict::numeric(-1.0, -31.8, Kind::Effect, &EFFECT_SIZE), Verdict::Partly);
        assert_eq!(Verdict::numeric(2.4, 12.9, Kind::Effect, &EFFECT_SIZE), Verdict::Partly);
        assert_eq!(Verdict::numeric(1.0, -31.8, Kind::Effect, &EFFECT_SIZE), Verdict::No);
        // a relative tolerance: 25 % of 31.8 is 7.95
        assert_eq!(Verdict::numeric(-23.9, -31.8, Kind::Effect, &EFFECT_SIZE), Verdict::Yes);
        assert_eq!(Verdict::numeric(-39.7, -31.8, Kind::Effect, &EFFECT_SIZE), Verdict::Yes);
        assert_eq!(Verdict::numeric(-23.8, -31.8, Kind::Effect, &EFFECT_SIZE), Verdict::Partly);
        assert_eq!(Verdict::numeric(-39.8, -31.8, Kind::Effect, &EFFECT_SIZE), Verdict::Partly);
        // nothing measured supports nothing
        assert_eq!(Verdict::numeric(f64::NAN, -31.8, Kind::Effect, &EFFECT_SIZE), Verdict::No);
        assert_eq!(Verdict::numeric(0.0, -31.8, Kind::Effect, &EFFECT_SIZE), Verdict::No);
    }

    #[test]
    fn a_numeric_claim_states_its_test_and_tolerance() {
        let c = Claim::numeric("x", "12.9 s", "2.4 s".into(), (2.4, 12.9), "s", Kind::Effect, &EFFECT_SIZE);
        assert_eq!(c.verdict, Verdict::Partly);
        assert!(c.test.starts_with("yes: within 3.225 of the paper's 12.9 s; partly: the same sign"), "{}", c.test);
        assert!(c.tolerance.starts_with("+-25 % of the paper's: an effect counts"), "{}", c.tolerance);
        assert_eq!(
            [15.909090909, -63.636363636, 3.225, 12.9, 0.0005, 5e-7, 2030.33, 0.0].map(significant),
            ["15.91", "-63.64", "3.225", "12.9", "0.0005", "0.0000005", "2030", "0"]
        );
        let c = Claim::numeric("x", "965.97 kg", "966.2 kg".into(), (966.2, 965.97), "kg", Kind::Magnitude, &Tolerance::absolute(1.0, "why"));
        assert_eq!((c.verdict, c.tolerance.as_str()), (Verdict::Yes, "+-1 kg: why"));
    }
}
