//! The command line: a smoke run, its files, and clear errors for bad input.

use std::path::Path;
use std::process::{Command, Output};

fn cli(args: &[&str]) -> Output {
    cli_env(args, &[])
}

/// Runs with these environment variables set (`Some`) or removed (`None`).
fn cli_env(args: &[&str], env: &[(&str, Option<&str>)]) -> Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_aspl-soccer"));
    command.args(args);
    for (key, value) in env {
        match value {
            Some(v) => command.env(key, v),
            None => command.env_remove(key),
        };
    }
    command.output().unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs and expects failure with every `needle` in stderr.
fn fails_with(args: &[&str], needles: &[&str]) {
    fails_with_env(args, &[], needles);
}

/// Runs in `env` (see [`cli_env`]) and expects failure with every `needle` in stderr.
fn fails_with_env(args: &[&str], env: &[(&str, Option<&str>)], needles: &[&str]) -> Output {
    let o = cli_env(args, env);
    let e = stderr(&o);
    assert!(!o.status.success(), "{args:?} should fail");
    assert!(!e.contains("panicked"), "{args:?} panicked: {e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: `{n}` not in: {e}");
    }
    // The reason is said once: an error whose message holds its cause must not also
    // report it as a source (`error: {e:#}` prints the chain).
    if let Some(line) = e.lines().find(|l| l.starts_with("error: ")) {
        for (at, _) in line.match_indices(": ") {
            let tail = &line[at + 2..];
            assert!(
                tail.len() < 24 || line.matches(tail).count() == 1,
                "{args:?}: said twice: {line}"
            );
        }
    }
    o
}

fn train(out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "train",
        "--team-size",
        "1",
        "--games",
        "3",
        "--cycles",
        "60",
        "--eval-every",
        "2",
        "--eval-games",
        "2",
        "--eval-cycles",
        "40",
        "--quiet",
        "--out",
    ];
    args.push(out.to_str().unwrap());
    args.extend_from_slice(extra);
    cli(&args)
}

#[test]
fn train_writes_the_run_folder() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run");
    let o = train(&out, &["--block", "2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let curve = std::fs::read_to_string(out.join("curve.csv")).unwrap();
    let mut lines = curve.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with(
        "block,games,blue_goals,yellow_goals,blue_shot_success,yellow_shot_success,\
         blue_pass_success,yellow_pass_success,blue_collisions,yellow_collisions"
    ));
    assert_eq!(lines.count(), 2, "blocks of 2 games: 2 + 1");
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for team in ["blue", "yellow"] {
        for key in [
            "kind",
            "goals",
            "shots",
            "shots_scored",
            "passes",
            "passes_completed",
            "collisions_own",
            "kicks",
            "states_visited",
            "levels",
        ] {
            assert!(s[team].get(key).is_some(), "{team}.{key} missing");
        }
    }
    for key in [
        "collisions_all",
        "games",
        "cycles",
        "wall_seconds",
        "eval_seconds",
        "eval",
        "seed",
        "config",
    ] {
        assert!(s.get(key).is_some(), "{key} missing");
    }
    assert_eq!(s["games"], 3);
    assert_eq!(
        s["cycles"], 180,
        "training cycles only, not the evaluation's"
    );
    assert_eq!(s["eval"]["every"], 2);
    // Checkpoints at games 0, 2 and 3 (the end), for both learning teams against both
    // reference opponents, each over 2 games of 40 cycles.
    let eval = std::fs::read_to_string(out.join("eval.csv")).unwrap();
    let rows: Vec<Vec<&str>> = eval
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 3 * 2 * 2, "{eval}");
    let at: Vec<&str> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(
        at,
        ["0", "0", "0", "0", "2", "2", "2", "2", "3", "3", "3", "3"]
    );
    for r in &rows {
        assert_eq!((r[4], r[5]), ("2", "80"), "2 games of 40 cycles: {r:?}");
    }
    assert!(eval.starts_with("games_trained,team,kind,opponent,games,cycles,goals_for"));
    assert_eq!(s["blue"]["kind"], "aspl");
    assert!(out.join("blue.policy.json").exists() && out.join("yellow.policy.json").exists());
    // A second run into the same folder is refused, and nothing is destroyed.
    let before = std::fs::read(out.join("summary.json")).unwrap();
    let o = train(&out, &[]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("already holds results"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read(out.join("summary.json")).unwrap(), before);
    assert!(train(&out, &["--force"]).status.success());
    // The saved policies load back, for training on or for evaluation.
    let blue = out.join("blue.policy.json");
    let yellow = out.join("yellow.policy.json");
    let o = cli(&[
        "eval",
        "--team-size",
        "1",
        "--games",
        "2",
        "--cycles",
        "60",
        "--quiet",
        "--out",
        dir.path().join("eval").to_str().unwrap(),
        "--load-blue",
        blue.to_str().unwrap(),
        "--load-yellow",
        yellow.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // A policy trained at 1 a side does not fit a team of 3.
    fails_with(
        &[
            "train",
            "--team-size",
            "3",
            "--games",
            "1",
            "--cycles",
            "10",
            "--quiet",
            "--out",
            dir.path().join("x").to_str().unwrap(),
            "--load-blue",
            blue.to_str().unwrap(),
        ],
        &["team size is 1 in the file but 3 in the config"],
    );
    // Truncated and foreign policy files.
    let text = std::fs::read_to_string(&blue).unwrap();
    let cut = dir.path().join("cut.json");
    std::fs::write(&cut, &text[..text.len() / 2]).unwrap();
    fails_with(
        &[
            "train",
            "--team-size",
            "1",
            "--out",
            dir.path().join("y").to_str().unwrap(),
            "--load-blue",
            cut.to_str().unwrap(),
        ],
        &["cut.json", "truncated"],
    );
    let foreign = dir.path().join("foreign.json");
    std::fs::write(&foreign, "{\"weights\": [1, 2, 3]}").unwrap();
    fails_with(
        &[
            "train",
            "--team-size",
            "1",
            "--out",
            dir.path().join("z").to_str().unwrap(),
            "--load-blue",
            foreign.to_str().unwrap(),
        ],
        &["not an aspl-soccer policy"],
    );
    assert!(
        !dir.path().join("y").exists() && !dir.path().join("z").exists(),
        "nothing written"
    );
}

#[test]
fn bad_flags_are_named() {
    // The app's own flags are checked before any window opens.
    fails_with(&["--team-size", "40"], &["--team-size", "40"]);
    fails_with(&["--window", "big"], &["big", "WIDTHxHEIGHT"]);
    fails_with(&["--window", "10x10"], &["10", "200 to 8192"]);
    fails_with(&["--speed", "2x"], &["2x", "max"]);
    fails_with(&["train", "--team-size", "0"], &["--team-size", "0"]);
    fails_with(&["train", "--team-size", "40"], &["--team-size", "40"]);
    fails_with(
        &["train", "--blue", "goalie"],
        &["goalie", "aspl, q, scripted, random"],
    );
    fails_with(
        &["train", "--blue", "human", "--out", "/nonexistent/never"],
        &["human", "desktop"],
    );
    fails_with(
        &[
            "train",
            "--load-blue",
            "/nonexistent/p.json",
            "--out",
            "/nonexistent/never",
        ],
        &["/nonexistent/p.json"],
    );
}

/// Without a display the app says what to do instead of panicking inside winit.
#[cfg(all(feature = "gui", target_os = "linux"))]
#[test]
fn the_app_without_a_display_says_so() {
    let args = ["--frames", "1"];
    for empty in [None, Some("")] {
        let o = fails_with_env(
            &args,
            &[("DISPLAY", empty), ("WAYLAND_DISPLAY", empty)],
            &[
                "error: no display: DISPLAY and WAYLAND_DISPLAY are unset",
                "xvfb-run",
                "aspl-soccer train",
            ],
        );
        assert_eq!(o.status.code(), Some(1), "as the other commands' errors");
    }
    // The window speaks X11 only: a Wayland session needs XWayland's DISPLAY.
    let o = fails_with_env(
        &args,
        &[("DISPLAY", None), ("WAYLAND_DISPLAY", Some("wayland-0"))],
        &["no X11 display", "XWayland", "xvfb-run"],
    );
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn bad_configs_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let cases: &[(&str, &[&str])] = &[
        ("(sede: 1)", &["sede"]),
        ("(blue: (size: 0))", &["blue.size", "1 to 11"]),
        ("(yellow: (size: 12))", &["yellow.size", "1 to 11"]),
        (
            "(potentials: (opponent: -2.0))",
            &["potentials.opponent", "[0, inf)"],
        ),
        ("(learning: (gamma: 1.5))", &["learning.gamma", "(0, 1)"]),
        ("(blue: (kind: wizard))", &["wizard"]),
        ("(learning: (alpha: 0.5)", &["invalid config"]),
        (
            "(learning: (row_baseline: Sometimes))",
            &["Sometimes", "`Off`, `Trial`, or `Update`"],
        ),
        (
            "(learning: (progress_reward: -0.5))",
            &["learning.progress_reward", "[0, 10]"],
        ),
        (
            "(learning: (progress_levels: [Dribble, Pass, Dribble]))",
            &["learning.progress_levels", "Dribble", "more than once"],
        ),
        (
            "(learning: (progress_window: 200000))",
            &["learning.progress_window", "200000"],
        ),
        (
            "(q_learning: Some((gamma: 1.5)))",
            &["q_learning.gamma", "(0, 1)"],
        ),
        (
            "(q_learning: Some((fixed_levels: [Pass, Pass])))",
            &["q_learning.fixed_levels", "Pass", "more than once"],
        ),
        ("(learning: (h_max: -3))", &["`learning.h_max`: 1:21"]),
        ("(blue: (size: \"five\"))", &["`blue.size`: 1:14"]),
    ];
    for (i, (text, needles)) in cases.iter().enumerate() {
        let path = dir.path().join(format!("bad{i}.ron"));
        std::fs::write(&path, text).unwrap();
        let out = dir.path().join(format!("out{i}"));
        fails_with(
            &[
                "train",
                "--config",
                path.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ],
            needles,
        );
        fails_with(&["config", "--check", path.to_str().unwrap()], needles);
        assert!(!out.exists(), "a bad config writes nothing");
    }
}

#[test]
fn fingerprint_prints_the_run_and_names_a_bad_size() {
    let args = [
        "fingerprint",
        "--team-size",
        "1",
        "--games",
        "1",
        "--cycles",
        "60",
        "--every",
        "20",
    ];
    let o = cli(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let f: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(f["cycles"], 60);
    assert_eq!(f["checkpoints"].as_array().unwrap().len(), 3);
    assert_eq!(f["hash"].as_str().unwrap().len(), 16);
    assert_eq!(cli(&args).stdout, o.stdout, "the same run, the same print");
    fails_with(&["fingerprint", "--team-size", "0"], &["size"]);
    fails_with(&["fingerprint", "--team-size", "40"], &["40"]);
}

#[test]
fn config_prints_a_default_that_checks() {
    let o = cli(&["config"]);
    assert!(o.status.success());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("default.ron");
    std::fs::write(&path, &o.stdout).unwrap();
    let o = cli(&["config", "--check", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn gzipped_policies_load_as_they_are() {
    // The shipped policies (gzipped, as the README says) start a run of the default config.
    let dir = tempfile::tempdir().unwrap();
    let shipped = |team: &str| {
        Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("assets/policies/{team}.policy.json.gz"))
    };
    let eval_args = |out: &str, loads: &[(&str, &Path)]| {
        let mut a: Vec<String> = ["eval", "--games", "1", "--cycles", "20", "--quiet", "--out"]
            .map(String::from)
            .to_vec();
        a.push(dir.path().join(out).display().to_string());
        for (flag, p) in loads {
            a.push(flag.to_string());
            a.push(p.display().to_string());
        }
        a
    };
    let (blue, yellow) = (shipped("blue"), shipped("yellow"));
    let args = eval_args(
        "shipped",
        &[("--load-blue", &blue), ("--load-yellow", &yellow)],
    );
    let o = cli(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{}", stderr(&o));
    // A gzipped file cut short is refused by name, not a panic.
    let bytes = std::fs::read(&blue).unwrap();
    let cut = dir.path().join("cut.policy.json.gz");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let args = eval_args("cut", &[("--load-blue", &cut)]);
    fails_with(
        &args.iter().map(String::as_str).collect::<Vec<_>>(),
        &["cut.policy.json.gz"],
    );
}
