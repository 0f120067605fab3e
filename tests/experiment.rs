//! The `experiment`, `merge` and `report` commands end to end on a tiny study: the files and
//! their columns, the intervals, resuming, sharding and merging, determinism under
//! parallelism, and clear errors for bad input.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use aspl_soccer::experiment::merge::merge;
use aspl_soccer::experiment::stats::t_975;
use aspl_soccer::experiment::{ExperimentOptions, Manifest, Shard, experiment};
use aspl_soccer::logic::config::{SimConfig, TeamKind};
use aspl_soccer::run::EvalOptions;

/// 1 v 1 and 5 v 5 (Table 2's size), 2 seeds, 3 games of 200 cycles, one game per block.
fn manifest() -> Manifest {
    let config = SimConfig {
        cycles_per_game: 200,
        ..SimConfig::default()
    };
    Manifest::new(
        &config,
        &[5, 1],
        2,
        3,
        1,
        [TeamKind::Aspl, TeamKind::Q],
        EvalOptions::off(),
        Vec::new(),
    )
    .unwrap()
}

fn options(out: &Path, jobs: usize, shard: Option<Shard>) -> ExperimentOptions {
    ExperimentOptions {
        manifest: manifest(),
        out: out.to_path_buf(),
        jobs,
        shard,
        progress: false,
    }
}

fn read(p: impl AsRef<Path>) -> String {
    let p = p.as_ref();
    fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn csv_rows(p: impl AsRef<Path>) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(p).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// The run folders' result files (the summaries without their wall-clock fields).
fn run_results(out: &Path) -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    let mut dirs: Vec<PathBuf> = fs::read_dir(out.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    dirs.sort();
    for d in dirs {
        for f in ["curve.csv", "blue.policy.json", "yellow.policy.json"] {
            files.push((d.join(f), read(d.join(f))));
        }
        let mut s: serde_json::Value = serde_json::from_str(&read(d.join("summary.json"))).unwrap();
        let o = s.as_object_mut().unwrap();
        o.remove("wall_seconds");
        o.remove("cycles_per_second");
        files.push((d.join("summary.json"), s.to_string()));
    }
    files
}

#[test]
fn tiny_experiment_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let o = experiment(&options(&out, 2, None)).unwrap();
    assert_eq!((o.ran, o.skipped, o.redone), (4, 0, 0));
    assert!(o.missing.is_empty());
    for f in [
        "experiment.json",
        "timing.json",
        "curves.csv",
        "table2.csv",
        "games_to_max.csv",
        "report.md",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    for stem in ["goals-size-01", "goals-size-05", "table2"] {
        let png = fs::read(out.join(format!("plots/{stem}.png"))).unwrap();
        assert!(
            png.len() > 2000 && png.starts_with(b"\x89PNG"),
            "{stem}.png"
        );
        let svg = read(out.join(format!("plots/{stem}.svg")));
        assert!(svg.starts_with("<svg") && svg.len() > 2000, "{stem}.svg");
    }
    for name in [
        "size-01-seed-0",
        "size-01-seed-1",
        "size-05-seed-0",
        "size-05-seed-1",
    ] {
        assert!(
            out.join("runs").join(name).join("summary.json").is_file(),
            "{name}"
        );
    }
    // Odd seeds swap the sides.
    let s: serde_json::Value =
        serde_json::from_str(&read(out.join("runs/size-01-seed-1/summary.json"))).unwrap();
    assert_eq!(
        (s["blue"]["kind"].as_str(), s["seed"].as_u64()),
        (Some("q"), Some(8))
    );

    let (header, rows) = csv_rows(out.join("curves.csv"));
    assert_eq!(
        header,
        [
            "team_size",
            "block",
            "games",
            "seeds",
            "aspl_goals_mean",
            "aspl_goals_ci_low",
            "aspl_goals_ci_high",
            "q_goals_mean",
            "q_goals_ci_low",
            "q_goals_ci_high"
        ]
    );
    assert_eq!(rows.len(), 6, "2 team sizes × 3 blocks");
    // Check every cell against the runs' own curves: mean ± t(1) · sd / √2.
    for row in &rows {
        let (n, block): (usize, usize) = (row[0].parse().unwrap(), row[1].parse().unwrap());
        for (alg, col) in [(0usize, 4usize), (1, 7)] {
            let xs: Vec<f64> = (0..2u32)
                .map(|seed| {
                    let (h, rs) =
                        csv_rows(out.join(format!("runs/size-{n:02}-seed-{seed}/curve.csv")));
                    // Seed 1 plays the match-up's first algorithm as yellow.
                    let side = if seed % 2 == 1 { 1 - alg } else { alg };
                    let c = h
                        .iter()
                        .position(|x| x == ["blue_goals", "yellow_goals"][side])
                        .unwrap();
                    rs[block - 1][c].parse().unwrap()
                })
                .collect();
            let mean = (xs[0] + xs[1]) / 2.0;
            let sd = ((xs[0] - mean).powi(2) + (xs[1] - mean).powi(2)).sqrt();
            let h = t_975(1).unwrap() * sd / 2f64.sqrt();
            let cell = |i: usize| row[col + i].parse::<f64>().unwrap();
            assert!((cell(0) - mean).abs() < 1e-3, "{row:?}");
            assert!((cell(1) - (mean - h)).abs() < 1e-3, "{row:?}");
            assert!((cell(2) - (mean + h)).abs() < 1e-3, "{row:?}");
        }
    }
    let (header, rows) = csv_rows(out.join("table2.csv"));
    assert_eq!(
        header,
        [
            "metric",
            "algorithm",
            "paper",
            "seeds",
            "mean",
            "ci_low",
            "ci_high"
        ]
    );
    let firsts: Vec<(&str, &str, &str)> = rows
        .iter()
        .map(|r| (r[0].as_str(), r[1].as_str(), r[2].as_str()))
        .collect();
    assert_eq!(
        firsts,
        [
            ("shooting_success", "aspl", "82"),
            ("shooting_success", "q", "63"),
            ("passing_success", "aspl", "53"),
            ("passing_success", "q", "26"),
            ("collisions", "aspl", "16"),
            ("collisions", "q", "33")
        ]
    );
    let (header, rows) = csv_rows(out.join("games_to_max.csv"));
    assert_eq!(
        header[..4],
        ["team_size", "algorithm", "seeds", "game_mean"]
    );
    assert_eq!(rows.len(), 4);
    let md = read(out.join("report.md"));
    for needle in [
        "The paper's claims",
        "![1 v 1](plots/goals-size-01.png)",
        "Table 2",
        "## Time",
    ] {
        assert!(md.contains(needle), "report.md lacks {needle}");
    }

    // Started again: everything is finished, nothing is played or rewritten.
    let before = run_results(&out);
    let o = experiment(&options(&out, 2, None)).unwrap();
    assert_eq!((o.ran, o.skipped), (0, 4));
    assert_eq!(run_results(&out), before);

    // --jobs 1 gives the same files as --jobs 2.
    let one = dir.path().join("one");
    experiment(&options(&one, 1, None)).unwrap();
    let strip = |v: Vec<(PathBuf, String)>, root: &Path| -> Vec<(PathBuf, String)> {
        v.into_iter()
            .map(|(p, s)| (p.strip_prefix(root).unwrap().to_path_buf(), s))
            .collect()
    };
    assert_eq!(
        strip(run_results(&one), &one),
        strip(run_results(&out), &out)
    );
    for f in ["curves.csv", "table2.csv", "games_to_max.csv"] {
        assert_eq!(read(one.join(f)), read(out.join(f)), "{f}");
    }

    // Two shards merged give the same curves as the unsharded run.
    let mut shards = Vec::new();
    for k in 1..=2 {
        let s = dir.path().join(format!("shard-{k}"));
        let o = experiment(&options(&s, 1, Some(Shard { index: k, count: 2 }))).unwrap();
        assert_eq!(o.ran, 2);
        assert_eq!(o.missing.len(), 2, "the other shard's runs");
        assert!(o.report.is_none() && !s.join("curves.csv").exists());
        shards.push(s);
    }
    let merged = dir.path().join("merged");
    let partial = merge(&shards[..1], &merged).unwrap();
    assert_eq!((partial.copied, partial.missing.len()), (2, 2));
    let m = merge(&shards, &merged).unwrap();
    assert_eq!((m.copied, m.present, m.missing.len()), (2, 2, 0));
    for f in ["curves.csv", "table2.csv", "games_to_max.csv"] {
        assert_eq!(read(merged.join(f)), read(out.join(f)), "{f}");
    }
    assert_eq!(
        strip(run_results(&merged), &merged),
        strip(run_results(&out), &out)
    );
}

#[test]
fn an_interrupted_experiment_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let mut opts = options(&out, 2, None);
    opts.manifest = Manifest::new(
        &opts.manifest.config,
        &[1],
        2,
        3,
        1,
        [TeamKind::Aspl, TeamKind::Q],
        EvalOptions::off(),
        Vec::new(),
    )
    .unwrap();
    experiment(&opts).unwrap();
    let reference = read(out.join("curves.csv"));
    let done = out.join("runs/size-01-seed-0");
    let half = out.join("runs/size-01-seed-1");
    let kept = fs::read(done.join("summary.json")).unwrap();
    // Seed 1 was cut off while writing: a truncated summary, a stale temporary file.
    let s = fs::read(half.join("summary.json")).unwrap();
    fs::write(half.join("summary.json"), &s[..s.len() / 2]).unwrap();
    fs::write(half.join(".curve.csv.tmp-99"), "block,ga").unwrap();
    fs::write(half.join("notes.txt"), "mine").unwrap();
    // A report cannot be made from it, and says which run is unfinished.
    let e = aspl_soccer::experiment::report::write_report(&out)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("size-01-seed-1") && e.contains("summary.json does not parse"),
        "{e}"
    );
    let o = experiment(&opts).unwrap();
    assert_eq!((o.ran, o.redone, o.skipped), (1, 1, 1));
    assert_eq!(
        fs::read(done.join("summary.json")).unwrap(),
        kept,
        "the finished run is untouched"
    );
    assert!(!half.join(".curve.csv.tmp-99").exists());
    assert_eq!(
        read(half.join("notes.txt")),
        "mine",
        "only the run's own files are cleared"
    );
    assert_eq!(read(out.join("curves.csv")), reference);
    // A run folder with only some files and no summary is redone too.
    fs::remove_file(half.join("summary.json")).unwrap();
    let o = experiment(&opts).unwrap();
    assert_eq!((o.ran, o.redone), (1, 1));
    assert_eq!(read(out.join("curves.csv")), reference);
}

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aspl-soccer"))
        .args(args)
        .output()
        .unwrap()
}

/// Runs and expects failure without a panic, with every `needle` in stderr.
fn fails_with(args: &[&str], needles: &[&str]) {
    let o = cli(args);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{args:?} should fail");
    assert!(!e.contains("panicked"), "{args:?} panicked: {e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: `{n}` not in: {e}");
    }
}

#[test]
fn bad_input_is_refused_clearly() {
    let dir = tempfile::tempdir().unwrap();
    let p = |s: &str| dir.path().join(s).to_str().unwrap().to_string();
    // A tiny experiment into `out`; a flag in `extra` replaces its default.
    let tiny = |out: &str, extra: &[&str]| -> Vec<String> {
        let defaults = [
            ("--team-sizes", "1"),
            ("--seeds", "1"),
            ("--games", "2"),
            ("--cycles", "50"),
        ];
        let mut a = vec![
            "experiment".to_string(),
            "--quiet".into(),
            "--out".into(),
            p(out),
        ];
        for (flag, value) in defaults {
            if !extra.contains(&flag) {
                a.extend([flag.to_string(), value.to_string()]);
            }
        }
        a.extend(extra.iter().map(|s| s.to_string()));
        a
    };
    let run = |args: Vec<String>| cli(&args.iter().map(String::as_str).collect::<Vec<_>>());
    let fails = |args: Vec<String>, needles: &[&str]| {
        fails_with(
            &args.iter().map(String::as_str).collect::<Vec<_>>(),
            needles,
        );
    };
    fails(tiny("a", &["--shard", "0/2"]), &["--shard", "0/2"]);
    fails(tiny("a", &["--shard", "3/2"]), &["--shard", "3/2"]);
    fails(tiny("a", &["--team-sizes", "12"]), &["team size 12"]);
    fails(tiny("a", &["--team-sizes", "3,3"]), &["twice"]);
    fails(tiny("a", &["--team-sizes", ""]), &["--team-sizes"]);
    fails(
        tiny("a", &["--blue", "q", "--yellow", "q"]),
        &["two different kinds"],
    );
    fs::write(p("bad.ron"), "(learning: (gamma: 2.0))").unwrap();
    fails(
        tiny("a", &["--config", &p("bad.ron")]),
        &["bad.ron", "learning.gamma"],
    );
    assert!(
        !dir.path().join("a").exists(),
        "nothing written for bad input"
    );

    // A folder of other files is not taken over.
    fs::create_dir(p("other")).unwrap();
    fs::write(dir.path().join("other/keep.txt"), "x").unwrap();
    fails(tiny("other", &[]), &["other", "not empty"]);

    // The same folder with another experiment is refused, naming the difference.
    let o = run(tiny("exp", &[]));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    fails(
        tiny("exp", &["--games", "3"]),
        &["different experiment", "games: 2 vs 3"],
    );
    let o = run(tiny("exp2", &["--seed", "9"]));
    assert!(o.status.success());
    fails_with(
        &["merge", &p("exp"), &p("exp2"), "--out", &p("m")],
        &["exp2", "different experiment", "base_seed"],
    );
    fails_with(
        &["merge", &p("nothing"), "--out", &p("m")],
        &["experiment.json"],
    );

    // A report over a run whose summary.json is corrupt names the file.
    fs::write(
        dir.path().join("exp/runs/size-01-seed-0/summary.json"),
        "{ \"mode\": ",
    )
    .unwrap();
    fails_with(
        &["report", &p("exp")],
        &["size-01-seed-0", "summary.json does not parse"],
    );
    // A summary of another run in the folder is an error, not a run to redo.
    fs::copy(
        dir.path().join("exp2/runs/size-01-seed-0/summary.json"),
        dir.path().join("exp/runs/size-01-seed-0/summary.json"),
    )
    .unwrap();
    fails(
        tiny("exp", &[]),
        &["size-01-seed-0", "different run", "config.seed"],
    );
    assert!(
        dir.path()
            .join("exp/runs/size-01-seed-0/curve.csv")
            .exists(),
        "no data destroyed"
    );
}
