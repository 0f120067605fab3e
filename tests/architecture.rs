//! The layering holds: outside `src/sim/`, nothing names the simulation's resources or
//! components, or builds and steps its app; a match is reached only through `sim::Session`
//! (and `sim::metrics` for what it counts).

use std::fs;
use std::path::{Path, PathBuf};

/// What `src/` outside `sim/` may name in `sim`: the handle, its views, and plain data.
const FRONT_END_API: &[&str] = &[
    "Session",
    "Between",
    "Learning",
    "BetaSchedule",
    "Clock",
    "StepView",
    "Observation",
    "Observations",
    "Body",
    "ExternalAction",
    "potentials_at",
    "RobotView",
    "Inspection",
    "GameReport",
    "GameStats",
    "TeamStats",
    "KickEvent",
    "TrialEnd",
    "DEFAULT_SCHEDULE_GAMES",
    "Fingerprint",
    "FingerprintPlan",
    "Checkpoint",
    "DEFAULT_FINGERPRINT_GAMES",
    "DEFAULT_FINGERPRINT_CYCLES",
    "SimPlugin",
    "SimSystems",
    "metrics",
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The names that `text` takes from a `sim::` path: `sim::A`, `sim::{A, B}`,
/// `sim::metrics::X` gives `metrics`. Comments are skipped.
fn sim_names(text: &str) -> Vec<String> {
    let mut names = Vec::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(i) = rest.find("sim::") {
            // `sim::` as a path segment, not the tail of another name (`asim::`).
            let before = rest[..i].chars().last();
            rest = &rest[i + 5..];
            if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                continue;
            }
            if let Some(group) = rest.strip_prefix('{') {
                let end = group.find('}').unwrap_or(group.len());
                names.extend(
                    group[..end]
                        .split(',')
                        .map(|n| n.trim().split("::").next().unwrap_or("").to_string())
                        .filter(|n| !n.is_empty()),
                );
            } else {
                let n: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                names.push(n);
            }
        }
    }
    names
}

#[test]
fn the_scanner_sees_what_it_must() {
    assert_eq!(
        sim_names("use crate::sim::{Session, MatchState, metrics::X};\nlet x = sim::Policies;"),
        ["Session", "MatchState", "metrics", "Policies"]
    );
    assert!(sim_names("// use crate::sim::MatchState;").is_empty());
}

#[test]
fn only_sim_touches_the_simulation() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut wrong = Vec::new();
    for f in files {
        if f.starts_with(src.join("sim")) {
            continue;
        }
        let text = fs::read_to_string(&f).unwrap();
        let code: String = text
            .lines()
            .map(|l| l.split("//").next().unwrap_or(""))
            .collect::<Vec<_>>()
            .join("\n");
        for n in sim_names(&text) {
            if !FRONT_END_API.contains(&n.as_str()) {
                wrong.push(format!("{}: sim::{n}", f.display()));
            }
        }
        // The sim's app and its resources are the sim's: a front-end that reaches for them
        // bypasses Session (the app's own Bevy resources are its business).
        for needle in [
            "headless_app",
            "MatchConfig",
            "MatchState",
            "Policies",
            "LearnControl",
            "SimControl",
            "HumanCommand",
        ] {
            if code.contains(needle) {
                wrong.push(format!("{}: {needle}", f.display()));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "outside src/sim/, go through sim::Session: {wrong:#?}"
    );
}
