//! The `experiment`, `merge` and `report` commands end to end on a tiny study: the files and
//! their columns, the intervals, resuming, sharding and merging, determinism under
//! parallelism, and clear errors for bad input.

use std::collections::HashMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use aspl_soccer::experiment::merge::merge;
use aspl_soccer::experiment::stats::t_975;
use aspl_soccer::experiment::{ExperimentOptions, Manifest, Shard, Variant, experiment};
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
        record: Default::default(),
        reuse: Vec::new(),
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
            "ci_high",
            "source"
        ]
    );
    let firsts: Vec<(&str, &str, &str, &str)> = rows
        .iter()
        .map(|r| (r[0].as_str(), r[1].as_str(), r[2].as_str(), r[7].as_str()))
        .collect();
    assert_eq!(
        firsts,
        [
            ("shooting_success", "aspl", "82", "training"),
            ("shooting_success", "q", "63", "training"),
            ("passing_success", "aspl", "53", "training"),
            ("passing_success", "q", "26", "training"),
            ("collisions", "aspl", "16", "training"),
            ("collisions", "q", "33", "training"),
            ("collisions_per_minute", "aspl", "", "training"),
            ("collisions_per_minute", "q", "", "training")
        ]
    );
    // Without checkpoint evaluation there is no learning gain and no arms table (one arm).
    for f in [
        "learning_gain.csv",
        "gain.csv",
        "arms.csv",
        "plots/gain-size-01.png",
    ] {
        assert!(!out.join(f).exists(), "{f} written without evaluation");
    }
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
        "**Fallback:** this experiment has no frozen checkpoint evaluation",
        "does not fall",
        "## Time",
    ] {
        assert!(md.contains(needle), "report.md lacks {needle}");
    }
    assert!(!md.contains("## Learning gain") && !md.contains("## Arms"));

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

/// 1 v 1 and 5 v 5, 2 seeds, 2 training games of 100 cycles, the frozen tables evaluated
/// after every game in 2 games of 100 cycles against scripted and untrained aspl, and a
/// variant arm `fast` (another learning rate).
fn eval_manifest() -> Manifest {
    let config = SimConfig {
        cycles_per_game: 100,
        ..SimConfig::default()
    };
    let mut fast = config.clone();
    fast.learning.alpha = 0.9;
    Manifest::new(
        &config,
        &[5, 1],
        2,
        2,
        1,
        [TeamKind::Aspl, TeamKind::Q],
        EvalOptions {
            every: 1,
            games: 2,
            cycles: 100,
            ..EvalOptions::default()
        },
        vec![Variant {
            name: "fast".into(),
            config: fast,
        }],
    )
    .unwrap()
}

/// A CSV file as maps from column name to cell.
fn csv_maps(p: impl AsRef<Path>) -> Vec<HashMap<String, String>> {
    let (header, rows) = csv_rows(p);
    rows.into_iter()
        .map(|r| header.iter().cloned().zip(r).collect())
        .collect()
}

/// Mean, and the interval when there are two or more values, by hand.
fn mean_and_ci(xs: &[f64]) -> (f64, Option<(f64, f64)>) {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    if xs.len() < 2 {
        return (mean, None);
    }
    let sd = (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let h = t_975(xs.len() - 1).unwrap() * sd / n.sqrt();
    (mean, Some((mean - h, mean + h)))
}

/// Checks the cells `mean`, `low`, `high` of `row` (3 decimals) against `xs`.
fn assert_cells(row: &HashMap<String, String>, cols: [&str; 3], xs: &[f64]) {
    let cell = |c: &str| row[c].clone();
    if xs.is_empty() {
        assert!(cols.iter().all(|c| cell(c).is_empty()), "{row:?}");
        return;
    }
    let (mean, ci) = mean_and_ci(xs);
    let num = |c: &str| -> f64 { cell(c).parse().unwrap_or_else(|_| panic!("{c} in {row:?}")) };
    assert!(
        (num(cols[0]) - mean).abs() < 1e-3,
        "{cols:?} {row:?} vs {xs:?}"
    );
    match ci {
        Some((lo, hi)) => {
            assert!((num(cols[1]) - lo).abs() < 1e-3, "{row:?} vs {xs:?}");
            assert!((num(cols[2]) - hi).abs() < 1e-3, "{row:?} vs {xs:?}");
        }
        None => assert!(cell(cols[1]).is_empty() && cell(cols[2]).is_empty()),
    }
}

/// The `eval.csv` row of the match-up's algorithm `alg` (0 aspl, 1 q) in run `run` (its
/// folder under `runs/`, seed index `seed`) against `opponent` after `at` games.
fn eval_row(
    out: &Path,
    run: &str,
    seed: u32,
    alg: usize,
    opponent: &str,
    at: u32,
) -> HashMap<String, String> {
    let side = if seed % 2 == 1 { 1 - alg } else { alg };
    let team = ["blue", "yellow"][side];
    let kind = ["aspl", "q"][alg];
    let rows: Vec<_> = csv_maps(out.join("runs").join(run).join("eval.csv"))
        .into_iter()
        .filter(|r| {
            r["team"] == team && r["opponent"] == opponent && r["games_trained"] == at.to_string()
        })
        .collect();
    assert_eq!(rows.len(), 1, "{run} {team} vs {opponent} at {at}");
    assert_eq!(rows[0]["kind"], kind);
    rows[0].clone()
}

fn num(row: &HashMap<String, String>, col: &str) -> f64 {
    row[col].parse().unwrap()
}

#[test]
fn evaluation_gives_the_learning_gain_table2_and_the_arms() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let opts = ExperimentOptions {
        manifest: eval_manifest(),
        out: out.clone(),
        jobs: 2,
        shard: None,
        progress: false,
        record: Default::default(),
        reuse: Vec::new(),
    };
    let o = experiment(&opts).unwrap();
    assert_eq!(o.ran, 8, "2 arms × 2 sizes × 2 seeds");
    for f in [
        "learning_gain.csv",
        "gain.csv",
        "arms.csv",
        "seeds.csv",
        "table2.csv",
        "curves.csv",
        "games_to_max.csv",
        "report.md",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    for stem in [
        "gain-size-01",
        "gain-size-05",
        "gain-fast-size-05",
        "goals-size-05",
        "goals-fast-size-01",
        "table2",
    ] {
        let png = fs::read(out.join(format!("plots/{stem}.png"))).unwrap();
        assert!(
            png.starts_with(b"\x89PNG") && png.len() > 2000,
            "{stem}.png"
        );
        let svg = read(out.join(format!("plots/{stem}.svg")));
        assert!(svg.starts_with("<svg") && svg.len() > 2000, "{stem}.svg");
    }
    let run = |arm: &str, n: usize, seed: u32| match arm {
        "base" => format!("size-{n:02}-seed-{seed}"),
        a => format!("{a}/size-{n:02}-seed-{seed}"),
    };
    let algs = ["aspl", "q"];

    // learning_gain.csv: every checkpoint's mean and interval over the runs' own rows.
    let lg = csv_maps(out.join("learning_gain.csv"));
    assert_eq!(
        lg.len(),
        2 * 2 * 2 * 2 * 3,
        "arms × sizes × algorithms × opponents × checkpoints"
    );
    for row in &lg {
        let alg = algs.iter().position(|a| *a == row["algorithm"]).unwrap();
        let n: usize = row["team_size"].parse().unwrap();
        let at: u32 = row["games_trained"].parse().unwrap();
        let xs: Vec<f64> = (0..2)
            .map(|k| {
                num(
                    &eval_row(&out, &run(&row["arm"], n, k), k, alg, &row["opponent"], at),
                    "goal_diff_per_game",
                )
            })
            .collect();
        assert_eq!(row["seeds"], "2");
        assert_cells(row, ["goal_diff_mean", "ci_low", "ci_high"], &xs);
    }

    // gain.csv: the per-seed difference between the last checkpoint and game 0.
    let gains = csv_maps(out.join("gain.csv"));
    assert_eq!(gains.len(), 16);
    for row in &gains {
        let alg = algs.iter().position(|a| *a == row["algorithm"]).unwrap();
        let n: usize = row["team_size"].parse().unwrap();
        let d = |k: u32, at: u32| {
            num(
                &eval_row(&out, &run(&row["arm"], n, k), k, alg, &row["opponent"], at),
                "goal_diff_per_game",
            )
        };
        assert_cells(
            row,
            ["initial_mean", "initial_ci_low", "initial_ci_high"],
            &[d(0, 0), d(1, 0)],
        );
        assert_cells(
            row,
            ["final_mean", "final_ci_low", "final_ci_high"],
            &[d(0, 2), d(1, 2)],
        );
        let g = [d(0, 2) - d(0, 0), d(1, 2) - d(1, 0)];
        assert_cells(row, ["gain_mean", "gain_ci_low", "gain_ci_high"], &g);
        let (mean, ci) = mean_and_ci(&g);
        let want = if ci.is_some_and(|(lo, _)| lo > 0.0) {
            "reproduced"
        } else if mean > 0.0 {
            "direction_only"
        } else {
            "not_reproduced"
        };
        assert_eq!(row["verdict"], want, "{row:?}");
    }

    // seeds.csv: every run's own figures, read from its eval.csv and curve.csv.
    let seeds = csv_maps(out.join("seeds.csv"));
    assert_eq!(seeds.len(), 8, "one row per run");
    for row in &seeds {
        let n: usize = row["team_size"].parse().unwrap();
        let k: u32 = row["seed_index"].parse().unwrap();
        let name = run(&row["arm"], n, k);
        let d = |alg: usize, opp: &str, at: u32| {
            num(
                &eval_row(&out, &name, k, alg, opp, at),
                "goal_diff_per_game",
            )
        };
        assert_eq!(row["aspl_side"], if k == 0 { "blue" } else { "yellow" });
        for (alg, a) in algs.iter().enumerate() {
            for opp in ["scripted", "aspl"] {
                let cell = |col: &str| row[&format!("{a}_{col}_vs_{opp}")].parse::<f64>().unwrap();
                assert!((cell("start") - d(alg, opp, 0)).abs() < 1e-3, "{row:?}");
                assert!((cell("final") - d(alg, opp, 2)).abs() < 1e-3, "{row:?}");
                let g = d(alg, opp, 2) - d(alg, opp, 0);
                assert!((cell("gain") - g).abs() < 1e-3, "{row:?}");
            }
        }
        let lead: f64 = row["aspl_minus_q_final_vs_scripted"].parse().unwrap();
        assert!((lead - (d(0, "scripted", 2) - d(1, "scripted", 2))).abs() < 1e-3);
    }
    assert!(read(out.join("report.md")).contains("| `fast` − base |"));

    // Table 2 from the frozen teams of the last quarter of training (here only the last
    // checkpoint, after 2 games) against the untrained ASPL team, by hand.
    let t2 = csv_maps(out.join("table2.csv"));
    assert_eq!(t2.len(), 8);
    for row in &t2 {
        assert_eq!(row["source"], "eval");
        let alg = algs.iter().position(|a| *a == row["algorithm"]).unwrap();
        let xs: Vec<f64> = (0..2)
            .filter_map(|k| {
                let e = eval_row(&out, &run("base", 5, k), k, alg, "aspl", 2);
                let c = |col: &str| num(&e, col);
                let per100 = |a: f64, b: f64| (b > 0.0).then(|| 100.0 * a / b);
                match row["metric"].as_str() {
                    "shooting_success" => per100(c("shots_scored"), c("shots")),
                    "passing_success" => per100(c("passes_completed"), c("passes")),
                    "collisions" => per100(c("collisions_own"), c("shots") + c("passes")),
                    "collisions_per_minute" => Some(c("collisions_own") / (c("cycles") / 600.0)),
                    m => panic!("unknown metric {m}"),
                }
            })
            .collect();
        assert_eq!(row["seeds"], xs.len().to_string(), "{row:?}");
        assert_cells(row, ["mean", "ci_low", "ci_high"], &xs);
    }

    // arms.csv: ASPL's final frozen difference vs scripted, the arm minus the base per seed.
    let arms = csv_maps(out.join("arms.csv"));
    let names: Vec<(&str, &str)> = arms
        .iter()
        .map(|r| (r["arm"].as_str(), r["team_size"].as_str()))
        .collect();
    assert_eq!(
        names,
        [("base", "1"), ("fast", "1"), ("base", "5"), ("fast", "5")]
    );
    for row in &arms {
        let n: usize = row["team_size"].parse().unwrap();
        let fin = |arm: &str, k: u32, alg: usize, opp: &str| {
            num(
                &eval_row(&out, &run(arm, n, k), k, alg, opp, 2),
                "goal_diff_per_game",
            )
        };
        let arm = row["arm"].as_str();
        let cols = |p: &str| ["mean", "ci_low", "ci_high"].map(|c| format!("{p}_{c}"));
        let check = |p: &str, xs: &[f64]| {
            let c = cols(p);
            assert_cells(row, [&c[0], &c[1], &c[2]], xs);
        };
        check(
            "aspl_final_vs_scripted",
            &[fin(arm, 0, 0, "scripted"), fin(arm, 1, 0, "scripted")],
        );
        check(
            "aspl_final_vs_aspl",
            &[fin(arm, 0, 0, "aspl"), fin(arm, 1, 0, "aspl")],
        );
        check(
            "q_final_vs_scripted",
            &[fin(arm, 0, 1, "scripted"), fin(arm, 1, 1, "scripted")],
        );
        if arm == "base" {
            assert_eq!(row["verdict"], "");
            assert_eq!(row["aspl_final_vs_scripted_minus_base_mean"], "");
            continue;
        }
        let d = [0, 1].map(|k| fin(arm, k, 0, "scripted") - fin("base", k, 0, "scripted"));
        check("aspl_final_vs_scripted_minus_base", &d);
        let (_, ci) = mean_and_ci(&d);
        let want = match ci {
            Some((lo, _)) if lo > 0.0 => "better",
            Some((_, hi)) if hi < 0.0 => "worse",
            _ => "no_clear_difference",
        };
        assert_eq!(row["verdict"], want);
    }

    let md = read(out.join("report.md"));
    for needle in [
        "## The paper's claims",
        "## The project's learning targets",
        "5 v 5: ASPL's learning gain vs scripted is positive",
        "1 v 1: pure Q's learning gain vs untrained Q + ASPL is positive",
        "5 v 5: after training, ASPL's frozen goal difference vs scripted beats pure Q's",
        "1 v 1: ASPL's training curve does not fall",
        "## Learning gain (frozen checkpoint evaluation)",
        "![5 v 5: frozen goal difference](plots/gain-size-05.png)",
        "(the checkpoint after 2 games, 2 games of 100 cycles in all) against the common opponent untrained Q + ASPL",
        "| collisions per minute |",
        "## Arms",
        "| `fast` |",
        "plots/goals-fast-size-05.png",
    ] {
        assert!(md.contains(needle), "report.md lacks {needle}:\n{md}");
    }
    assert!(!md.contains("Fallback"));

    // The same runs give the same files, and `report` rewrites them byte for byte.
    let files = [
        "learning_gain.csv",
        "gain.csv",
        "arms.csv",
        "table2.csv",
        "curves.csv",
    ];
    let before: Vec<Vec<u8>> = files
        .iter()
        .map(|f| fs::read(out.join(f)).unwrap())
        .collect();
    aspl_soccer::experiment::report::write_report(&out).unwrap();
    let after: Vec<Vec<u8>> = files
        .iter()
        .map(|f| fs::read(out.join(f)).unwrap())
        .collect();
    assert_eq!(before, after);

    // A damaged eval.csv is an error naming it.
    let bad = out.join("runs/fast/size-05-seed-1/eval.csv");
    let text = read(&bad);
    let kept: Vec<&str> = text.lines().filter(|l| !l.starts_with("2,")).collect();
    fs::write(&bad, kept.join("\n")).unwrap();
    let e = aspl_soccer::experiment::report::write_report(&out)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("fast/size-05-seed-1/eval.csv") && e.contains("after 2 games"),
        "{e}"
    );
}

#[test]
fn the_ends_of_training_are_evaluated_with_their_own_game_count() {
    use aspl_soccer::logic::team::{PerTeam, Team};
    use aspl_soccer::run::{Resume, RunOptions, RunResult, simulate};
    let dir = tempfile::tempdir().unwrap();
    let config = SimConfig::matchup(1, TeamKind::Aspl, TeamKind::Q, 150, 5);
    let run = |games, ends_games| -> RunResult {
        simulate(&RunOptions {
            config: config.clone(),
            games: 3,
            block: 1,
            out: dir.path().join("run"),
            force: false,
            load: PerTeam::new(None, None),
            learn: true,
            progress: false,
            eval: EvalOptions {
                every: 1,
                games,
                ends_games,
                cycles: 80,
                ..EvalOptions::default()
            },
            checkpoint_every: 0,
            resume: Resume::No,
            record: Default::default(),
        })
        .unwrap()
    };
    let plain = run(2, 0);
    let ends = run(2, 6);
    let six = run(6, 0);
    // Evaluation never touches training: the same games, the same tables.
    assert_eq!(ends.curve, plain.curve);
    assert_eq!(ends.policies, plain.policies);
    let at = |r: &RunResult, g: u32| -> Vec<aspl_soccer::run::EvalRow> {
        r.eval
            .iter()
            .filter(|e| e.games_trained == g)
            .cloned()
            .collect()
    };
    // Checkpoints 0, 1, 2 and 3: both teams against scripted and untrained ASPL at each.
    assert_eq!(ends.eval.len(), 4 * 2 * 2);
    for g in [1, 2] {
        assert_eq!(at(&ends, g), at(&plain, g), "checkpoint {g}");
        assert!(at(&ends, g).iter().all(|e| e.games == 2));
    }
    // Game 0 and the end play six games, the same six as a run evaluating six everywhere.
    for g in [0, 3] {
        assert_eq!(at(&ends, g), at(&six, g), "checkpoint {g}");
        assert!(
            at(&ends, g)
                .iter()
                .all(|e| e.games == 6 && e.cycles == 6 * 80)
        );
        assert_ne!(at(&ends, g), at(&plain, g), "checkpoint {g}");
    }
    assert!(ends.eval.iter().any(|e| e.team == Team::Yellow));
    // The summary names the count; a run without it serializes as before (no new field).
    let json = serde_json::to_string(&ends.summary.eval).unwrap();
    assert!(json.contains("\"ends_games\":6"), "{json}");
    let json = serde_json::to_string(&plain.summary.eval).unwrap();
    assert!(!json.contains("ends_games"), "{json}");
}

#[test]
fn an_arm_takes_the_base_runs_of_an_earlier_experiment() {
    use aspl_soccer::experiment::reusable_run;
    let dir = tempfile::tempdir().unwrap();
    // An ablation round as `--variant fast=… --reuse A` runs it: A played the base alone.
    let full = eval_manifest();
    let base_only = |sizes: &[usize]| {
        Manifest::new(
            &full.config,
            sizes,
            full.seeds,
            full.games,
            full.block,
            full.matchup,
            full.eval.clone(),
            Vec::new(),
        )
        .unwrap()
    };
    let opts = |m: Manifest, out: PathBuf, reuse: Vec<PathBuf>| ExperimentOptions {
        manifest: m,
        reuse,
        ..options(&out, 2, None)
    };
    let a = dir.path().join("a");
    // A has only size 1: B's size-5 base runs are played, its size-1 ones taken.
    let o = experiment(&opts(base_only(&[1]), a.clone(), vec![])).unwrap();
    assert_eq!(o.ran, 2);
    let b = dir.path().join("b");
    let o = experiment(&opts(full.clone(), b.clone(), vec![a.clone()])).unwrap();
    let mut taken: Vec<_> = o
        .reused
        .iter()
        .map(|(r, d)| (r.as_str(), d.clone()))
        .collect();
    taken.sort();
    assert_eq!(
        taken,
        [("size-01-seed-0", a.clone()), ("size-01-seed-1", a.clone())]
    );
    assert_eq!(
        (o.ran, o.skipped),
        (6, 0),
        "2 arms × 2 sizes × 2 seeds, 2 taken"
    );
    for f in ["curve.csv", "eval.csv", "summary.json"] {
        for seed in 0..2 {
            let run = format!("runs/size-01-seed-{seed}/{f}");
            assert_eq!(read(b.join(&run)), read(a.join(&run)), "{run}");
        }
    }
    // The report is the one of the whole experiment played in one go.
    let c = dir.path().join("c");
    let o = experiment(&opts(full.clone(), c.clone(), vec![])).unwrap();
    assert!(o.reused.is_empty() && o.ran == 8);
    for f in ["curves.csv", "gain.csv", "arms.csv", "learning_gain.csv"] {
        assert_eq!(read(b.join(f)), read(c.join(f)), "{f}");
    }
    assert_eq!(csv_maps(b.join("arms.csv")).len(), 4, "2 arms × 2 sizes");
    // A run is taken only where it is the same run: another evaluation seed, other games,
    // another config or a run that is not finished is played instead.
    let a_m = Manifest::load(&a).unwrap();
    let size_1_of_arm = |arm: usize| {
        full.runs()
            .into_iter()
            .find(|r| r.arm == arm && r.team_size == 1)
            .unwrap()
    };
    let r = size_1_of_arm(0);
    assert!(reusable_run(&full, r, &a, &a_m).unwrap().is_some());
    let mut other_eval = full.clone();
    other_eval.eval.seed += 1;
    assert!(reusable_run(&other_eval, r, &a, &a_m).unwrap().is_none());
    let mut other_games = full.clone();
    other_games.games += 1;
    assert!(reusable_run(&other_games, r, &a, &a_m).unwrap().is_none());
    assert!(
        reusable_run(&full, size_1_of_arm(1), &a, &a_m)
            .unwrap()
            .is_none()
    );
    fs::remove_file(a.join("runs/size-01-seed-0/summary.json")).unwrap();
    assert!(reusable_run(&full, r, &a, &a_m).unwrap().is_none());
    // A folder that is not an experiment is named, and nothing is written.
    let d = dir.path().join("d");
    let e = experiment(&opts(
        full.clone(),
        d.clone(),
        vec![dir.path().join("nowhere")],
    ))
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("nowhere") && e.contains("experiment.json"),
        "{e}"
    );
    assert!(!d.exists());
    // Nor with --record: a taken run would have none of this experiment's replays.
    let o = ExperimentOptions {
        record: aspl_soccer::run::RecordPlan::All,
        ..opts(full, d.clone(), vec![a.clone()])
    };
    let e = experiment(&o).unwrap_err().to_string();
    assert!(e.contains("--reuse and --record"), "{e}");
    assert!(!d.exists());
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
    fails(
        tiny("a", &["--eval-ends-games", "0"]),
        &["--eval-ends-games"],
    );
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
    fails(
        tiny("a", &["--reuse", &p("no-such-run")]),
        &["no-such-run", "experiment.json"],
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
    // --reuse takes the finished run that is the same run, and says where it came from.
    let o = run(tiny("exp3", &["--reuse", &p("exp2"), "--reuse", &p("exp")]));
    let said = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        said.starts_with(&format!(
            "0 runs played (0 of them redone), 1 taken from {}, ",
            p("exp")
        )),
        "{said}"
    );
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
