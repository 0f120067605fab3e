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

/// The crates `Cargo.toml` leaves unoptimised in the dev profile (`{ opt-level = 0 }` under
/// `[profile.dev.package]`).
fn unoptimised_in_dev(manifest: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut inside = false;
    for line in manifest.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            inside = line == "[profile.dev.package]";
        } else if inside
            && let Some((name, value)) = line.split_once(" = ")
            && value
                .trim_matches(|c| c == '{' || c == '}' || c == ' ')
                .split(',')
                .any(|kv| kv.split_whitespace().collect::<Vec<_>>() == ["opt-level", "=", "0"])
        {
            names.push(name.trim_matches('"').to_string());
        }
    }
    names
}

/// The packages `cargo tree` lists (their names), from the project's manifest: offline first
/// (everything the tests' build needed is in cargo's cache by now), then, on a fresh machine
/// whose cache lacks a package only the tree reads, online.
fn packages(args: &[&str]) -> Vec<String> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| env!("CARGO").to_string());
    let tree = |offline: bool| {
        let mut cmd = std::process::Command::new(&cargo);
        cmd.args(["tree", "--locked", "--prefix", "none", "--format", "{p}"])
            .args(["--package", "aspl-soccer", "--edges", "normal,build,dev"])
            .args(args)
            .arg("--manifest-path")
            .arg(root.join("Cargo.toml"));
        if offline {
            cmd.arg("--offline");
        }
        cmd.output().expect("cargo tree runs")
    };
    let mut out = tree(true);
    if !out.status.success() {
        out = tree(false);
    }
    assert!(
        out.status.success(),
        "cargo tree failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut names: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect();
    names.sort();
    names.dedup();
    names
}

#[test]
fn the_scanner_finds_the_unoptimised_crates() {
    let manifest = "[profile.dev]\nopt-level = 1\n\n[profile.dev.package]\n\
                    \"*\" = { opt-level = 3 }\nnaga = { opt-level = 0 }\nsyn = { opt-level = 1 }\n\
                    egui = { debug = false, opt-level = 0 }\nimage = { opt-level = 0.5 }\n\
                    [profile.web]\nwgpu = { opt-level = 0 }\n";
    assert_eq!(unoptimised_in_dev(manifest), ["naga", "egui"]);
}

/// The dev profile leaves rendering unoptimised to build the tests quicker: that must never
/// reach a crate the simulation runs, or every test's games would slow down.
#[test]
fn no_crate_the_headless_build_runs_is_left_unoptimised() {
    let manifest =
        fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml")).unwrap();
    let unoptimised = unoptimised_in_dev(&manifest);
    assert!(
        unoptimised.len() > 10,
        "the scanner found only {unoptimised:?}"
    );
    // What the headless library and its tests build on this machine (cargo tree's edges are
    // the activated ones; `cargo metadata` also lists weak optional dependencies), and what
    // the app's build does.
    let headless = packages(&["--no-default-features"]);
    let all = packages(&[]);
    assert!(headless.iter().any(|n| n == "bevy_ecs") && headless.iter().any(|n| n == "rapier2d"));
    assert!(
        !headless.iter().any(|n| n == "wgpu"),
        "the headless tree has wgpu"
    );
    let in_headless: Vec<_> = unoptimised
        .iter()
        .filter(|n| headless.contains(n))
        .collect();
    assert!(
        in_headless.is_empty(),
        "left unoptimised in the dev profile, but the headless build runs them: {in_headless:?}"
    );
    let unknown: Vec<_> = unoptimised.iter().filter(|n| !all.contains(n)).collect();
    assert!(
        unknown.is_empty(),
        "left unoptimised in the dev profile, but no dependency has that name: {unknown:?}"
    );
}
