//! An interrupted training run resumes from its checkpoint to the same bits as a run that
//! never stopped: in process (a stop requested after a chosen game) and through the command
//! line (a real SIGINT at whatever game it lands, then `train --resume`).

mod common;

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::run::{
    CHECKPOINT_FILE, EvalOptions, Resume, RunError, RunOptions, clear_interrupt, interrupt,
    run_with_progress,
};
use indicatif::ProgressBar;

const FILES: [&str; 4] = [
    "curve.csv",
    "eval.csv",
    "blue.policy.json",
    "yellow.policy.json",
];

fn options(out: &Path) -> RunOptions {
    let c = common::config(2, TeamKind::Aspl, TeamKind::Q, 150, 31);
    RunOptions {
        block: 3,
        eval: EvalOptions {
            every: 4,
            games: 2,
            cycles: 60,
            ..EvalOptions::default()
        },
        checkpoint_every: 5,
        ..common::options(c, 12, out.to_path_buf())
    }
}

/// Every result file of `a` and `b` is the same, and `summary.json` but its clocks.
fn same_results(a: &Path, b: &Path) {
    for f in FILES {
        assert_eq!(
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
            "{f} differs"
        );
    }
    let summary = |d: &Path| {
        let mut v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.join("summary.json")).unwrap()).unwrap();
        for k in ["wall_seconds", "cycles_per_second", "eval_seconds"] {
            v.as_object_mut().unwrap().remove(k);
        }
        v
    };
    assert_eq!(summary(a), summary(b));
    assert!(
        !b.join(CHECKPOINT_FILE).exists(),
        "a finished run keeps no checkpoint"
    );
}

/// An experiment continues an unfinished run from its checkpoint, not from scratch.
fn an_experiment_resumes_inside_a_run(dir: &Path) {
    use aspl_soccer::experiment::{ExperimentOptions, Manifest, experiment};
    use aspl_soccer::logic::config::SimConfig;
    let config = SimConfig {
        cycles_per_game: 120,
        ..SimConfig::default()
    };
    let m = Manifest::new(
        &config,
        &[1],
        1,
        6,
        1,
        [TeamKind::Aspl, TeamKind::Q],
        EvalOptions::off(),
        Vec::new(),
    )
    .unwrap();
    let out = dir.join("experiment");
    let opts = ExperimentOptions {
        manifest: m.clone(),
        out: out.clone(),
        jobs: 1,
        shard: None,
        progress: false,
        record: Default::default(),
        reuse: Vec::new(),
    };
    experiment(&opts).unwrap();
    let r = m.runs()[0];
    let run = m.run_options(&out, r);
    let curve = std::fs::read_to_string(run.out.join("curve.csv")).unwrap();
    // The run again, interrupted after 4 games.
    std::fs::remove_dir_all(&run.out).unwrap();
    let mut games = 0;
    let e = run_with_progress(&run, ProgressBar::hidden(), &mut || {
        games += 1;
        if games == 4 {
            interrupt();
        }
    })
    .unwrap_err();
    clear_interrupt();
    assert!(matches!(e, RunError::Interrupted { done: 4, .. }), "{e}");
    // Mark the checkpoint: a run redone from scratch would not carry the mark.
    let k = run.out.join(CHECKPOINT_FILE);
    let mut v: serde_json::Value = serde_json::from_slice(&std::fs::read(&k).unwrap()).unwrap();
    v["curve"][0]["blue_goals"] = serde_json::json!(999);
    std::fs::write(&k, serde_json::to_vec(&v).unwrap()).unwrap();
    let o = experiment(&opts).unwrap();
    assert_eq!(o.redone, 1);
    let resumed = std::fs::read_to_string(run.out.join("curve.csv")).unwrap();
    let first = |c: &str| {
        c.lines()
            .nth(1)
            .unwrap()
            .split(',')
            .nth(2)
            .unwrap()
            .to_string()
    };
    assert_eq!(first(&resumed), "999", "resumed from the checkpoint");
    // Everything after the checkpoint is the uninterrupted run's.
    assert_eq!(
        resumed.lines().skip(2).collect::<Vec<_>>(),
        curve.lines().skip(2).collect::<Vec<_>>()
    );
    assert!(!k.exists());
}

#[test]
fn interrupted_runs_resume_to_the_same_bits() {
    let dir = tempfile::tempdir().unwrap();
    an_experiment_resumes_inside_a_run(dir.path());
    let whole = dir.path().join("whole");
    run_with_progress(&options(&whole), ProgressBar::hidden(), &mut || {}).unwrap();

    // In process: stop after game 7 (past the checkpoint of game 5), resume.
    let cut = dir.path().join("cut");
    let mut games = 0;
    let err = run_with_progress(&options(&cut), ProgressBar::hidden(), &mut || {
        games += 1;
        if games == 7 {
            interrupt();
        }
    })
    .unwrap_err();
    clear_interrupt();
    assert!(
        matches!(err, RunError::Interrupted { done: 7, .. }),
        "{err}"
    );
    assert!(cut.join(CHECKPOINT_FILE).exists());
    assert!(!cut.join("summary.json").exists());
    let resume = RunOptions {
        resume: Resume::Adopt,
        // The checkpoint's own request applies: a different one here changes nothing.
        games: 99,
        ..options(&cut)
    };
    // A checkpoint written before `rule.keeper_in_goal` existed names a
    // `home_follows_ball` its build never played (its Search drove to the kick-off spots):
    // it resumes with the homes it played, to the uninterrupted run's bits.
    let old = dir.path().join("old");
    std::fs::create_dir_all(&old).unwrap();
    for e in std::fs::read_dir(&cut).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), old.join(e.file_name())).unwrap();
    }
    let mut k: serde_json::Value =
        serde_json::from_slice(&std::fs::read(old.join(CHECKPOINT_FILE)).unwrap()).unwrap();
    let rule = k
        .pointer_mut("/config/rule")
        .unwrap()
        .as_object_mut()
        .unwrap();
    assert!(rule.remove("keeper_in_goal").is_some());
    rule.insert("home_follows_ball".into(), serde_json::json!(0.5));
    std::fs::write(old.join(CHECKPOINT_FILE), serde_json::to_vec(&k).unwrap()).unwrap();
    let old_resume = RunOptions {
        resume: Resume::Adopt,
        ..options(&old)
    };
    run_with_progress(&old_resume, ProgressBar::hidden(), &mut || {}).unwrap();
    same_results(&whole, &old);

    run_with_progress(&resume, ProgressBar::hidden(), &mut || {}).unwrap();
    same_results(&whole, &cut);
    // A finished run has nothing to resume; a damaged checkpoint is refused by name.
    let again = run_with_progress(&resume, ProgressBar::hidden(), &mut || {}).unwrap_err();
    assert!(again.to_string().contains("finished run"), "{again}");
    let broken = dir.path().join("broken");
    std::fs::create_dir_all(&broken).unwrap();
    std::fs::write(
        broken.join(CHECKPOINT_FILE),
        "{\"format\": \"aspl-soccer-chec",
    )
    .unwrap();
    let e = run_with_progress(
        &RunOptions {
            resume: Resume::Adopt,
            ..options(&broken)
        },
        ProgressBar::hidden(),
        &mut || {},
    )
    .unwrap_err();
    assert!(e.to_string().contains("checkpoint.json"), "{e}");

    // The command line, with a real SIGINT wherever it lands.
    let bin = env!("CARGO_BIN_EXE_aspl-soccer");
    let args = |out: &Path| {
        vec![
            "train".to_string(),
            "--team-size=2".into(),
            "--games=120".into(),
            "--cycles=150".into(),
            "--seed=32".into(),
            "--eval-every=0".into(),
            "--checkpoint-every=2".into(),
            "--quiet".into(),
            format!("--out={}", out.display()),
        ]
    };
    let whole = dir.path().join("cli-whole");
    assert!(
        Command::new(bin)
            .args(args(&whole))
            .status()
            .unwrap()
            .success()
    );
    let cut = dir.path().join("cli-cut");
    let mut child = Command::new(bin).args(args(&cut)).spawn().unwrap();
    let start = Instant::now();
    while !cut.join(CHECKPOINT_FILE).exists() && start.elapsed() < Duration::from_secs(60) {
        std::thread::sleep(Duration::from_millis(5));
    }
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let status = child.wait().unwrap();
    // 120 games take seconds; the signal follows the first checkpoint (game 2) by
    // milliseconds, so a run that finished means the signal was lost.
    assert_eq!(status.code(), Some(130), "interrupted runs exit 130");
    assert!(cut.join(CHECKPOINT_FILE).exists());
    let o = Command::new(bin)
        .args(["train", "--quiet", "--resume", cut.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in ["curve.csv", "blue.policy.json", "yellow.policy.json"] {
        assert_eq!(
            std::fs::read(whole.join(f)).unwrap(),
            std::fs::read(cut.join(f)).unwrap(),
            "{f} differs after a SIGINT and --resume"
        );
    }
}
