//! What a study hands back (its claims beside the paper's, a Markdown section, its figures
//! and rerun commands, saved as `<study>/summary.json`) and the report assembled from every
//! saved summary, so that rerunning one study refreshes its part of `report.md` only.

use std::path::{Path, PathBuf};

use anyhow::{Context as _, Result};
use serde::{Deserialize, Serialize};

use super::cases::Outcome;

/// Does our number support the paper's claim?
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Yes,
    Partly,
    No,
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

    /// Yes when `ours` is within `tolerance` of `paper`; Partly when it has the same sign
    /// and is within a factor of two of it; else No.
    pub fn near(ours: f64, paper: f64, tolerance: f64) -> Verdict {
        if (ours - paper).abs() <= tolerance {
            Verdict::Yes
        } else if ours * paper > 0.0 && (ours / paper).abs() >= 0.5 && (ours / paper).abs() <= 2.0 {
            Verdict::Partly
        } else {
            Verdict::No
        }
    }

    fn text(self) -> &'static str {
        match self {
            Verdict::Yes => "**yes**",
            Verdict::Partly => "partly",
            Verdict::No => "**no**",
        }
    }
}

/// One claim of the paper, its number, ours, how support is judged, and the verdict.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Claim {
    pub claim: String,
    pub paper: String,
    pub ours: String,
    /// The test applied to our number.
    pub test: String,
    pub verdict: Verdict,
}

impl Claim {
    pub fn new(claim: &str, paper: &str, ours: String, test: &str, verdict: Verdict) -> Claim {
        Claim { claim: claim.to_owned(), paper: paper.to_owned(), ours, test: test.to_owned(), verdict }
    }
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

/// `report.md` in `root` from the `summary.json` of every study in `order` found there.
pub fn write_report(root: &Path, order: &[&str]) -> Result<PathBuf> {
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
         (definitions: `docs/studies.md`; metrics: `tools/src/metrics.rs`). Our aerodynamic table and \
         controller tuning differ from the paper's, so the numbers differ in detail; the verdict says \
         whether ours supports the paper's claim, by the test stated beside it.\n\n",
    );
    if !missing.is_empty() {
        md.push_str(&format!("Not run yet: {}.\n\n", missing.iter().map(|m| format!("`{m}`")).collect::<Vec<_>>().join(", ")));
    }
    md.push_str("## Claims\n\n| study | paper's claim | paper | ours | test | ours supports it? |\n|---|---|---|---|---|---|\n");
    for s in &summaries {
        for c in &s.claims {
            md.push_str(&format!(
                "| {} | {} | {} | {} | {} | {} |\n",
                s.study,
                cell(&c.claim),
                cell(&c.paper),
                cell(&c.ours),
                cell(&c.test),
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
        assert_eq!(Verdict::near(-0.59, -0.59, 0.05), Verdict::Yes);
        assert_eq!(Verdict::near(-0.9, -0.59, 0.05), Verdict::Partly);
        assert_eq!(Verdict::near(0.59, -0.59, 0.05), Verdict::No);
        assert_eq!(Verdict::near(5000.0, 2030.33, 100.0), Verdict::No);
    }
}
