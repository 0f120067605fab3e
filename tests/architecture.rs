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

/// The calls to std's float maths in `code` (outside comments and `#[cfg(test)]` modules)
/// whose results differ between glibc and the libm crate (wasm's): `.exp()`, `.cos()`, ...
fn std_maths(code: &str) -> Vec<String> {
    const CALLS: &[&str] = &[
        ".exp()",
        ".exp2()",
        ".exp_m1()",
        ".ln()",
        ".ln_1p()",
        ".log2()",
        ".log10()",
        ".powf(",
        ".sin()",
        ".cos()",
        ".tan()",
        ".sin_cos()",
        ".asin()",
        ".acos()",
        ".atan()",
        ".atan2(",
        ".sinh()",
        ".cosh()",
        ".tanh()",
        ".hypot(",
        ".cbrt()",
    ];
    let mut found = Vec::new();
    for line in code.lines() {
        if line.trim_start().starts_with("#[cfg(test)]") {
            break;
        }
        let code = line.split("//").next().unwrap_or("");
        for call in CALLS {
            if code.contains(call) {
                found.push(format!("{call} in `{}`", line.trim()));
            }
        }
    }
    found
}

#[test]
fn the_math_scanner_sees_what_it_must() {
    assert_eq!(std_maths("let y = (beta * x).exp();").len(), 1);
    assert_eq!(std_maths("let a = q.z.atan2(q.w); // .cos()").len(), 1);
    assert!(std_maths("let y = ops::exp(beta * x); // not .exp()").is_empty());
    assert!(std_maths("#[cfg(test)]\nmod tests { fn f(a: f32) -> f32 { a.sin() } }").is_empty());
}

/// The simulation's own maths goes through `bevy::math::ops` (the libm crate, with bevy's
/// `libm` feature), never std's methods, which call the C library natively and the libm
/// crate in wasm: a seeded game plays the same bits in both (README, "Determinism").
#[test]
fn the_simulation_maths_is_libm() {
    let mut files = Vec::new();
    rust_files(Path::new("src/logic"), &mut files);
    rust_files(Path::new("src/sim"), &mut files);
    files.push(PathBuf::from("src/env.rs"));
    let mut wrong = Vec::new();
    for f in &files {
        for hit in std_maths(&fs::read_to_string(f).unwrap()) {
            wrong.push(format!("{}: {hit}", f.display()));
        }
    }
    assert!(
        wrong.is_empty(),
        "std maths in the simulation (use bevy::math::ops):\n{}",
        wrong.join("\n")
    );
}
