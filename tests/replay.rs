//! Replays: recording changes nothing, a recorded game is what a live run of the same seed
//! shows cycle by cycle, `--record` plans keep the games they say, the committed version-1
//! file keeps opening, broken files are refused with a message and nothing written, and
//! `render` draws the game into a GIF without a display.

mod common;

use std::path::Path;
use std::process::{Command, Output};

use aspl_soccer::logic::config::{SimConfig, TeamKind};
use aspl_soccer::logic::team::{PerTeam, Team};
use aspl_soccer::raster::{BALL_RGB, BLUE_RGB, PITCH_RGB, YELLOW_RGB};
use aspl_soccer::replay::{Event, Kept, Replay, VERSION};
use aspl_soccer::run::{RecordPlan, run};
use aspl_soccer::sim::{Learning, Session};

fn small(size: usize, cycles: u32, seed: u64) -> SimConfig {
    common::config(size, TeamKind::Aspl, TeamKind::Scripted, cycles, seed)
}

#[test]
fn a_recorded_game_is_the_live_game_cycle_by_cycle() {
    let c = small(3, 400, 11);
    let spc = u64::from(c.steps_per_cycle);
    let mut recorded = Session::new(c.clone(), PerTeam::new(None, None), Learning::run(4)).unwrap();
    recorded.start_recording();
    let report = recorded.play_game();
    let frames = recorded.stop_recording();
    assert_eq!(frames.len(), 400, "a frame per cycle");
    assert!(frames.iter().enumerate().all(|(i, f)| f.cycle == i as u32));
    assert_eq!(frames[0].events.first(), Some(&Event::KickOff));
    let goals: u32 = frames
        .iter()
        .flat_map(|f| &f.events)
        .filter(|e| matches!(e, Event::Goal(_)))
        .count() as u32;
    let scored = report.stats.teams[Team::Blue].goals + report.stats.teams[Team::Yellow].goals;
    assert_eq!(goals, scored, "every goal is an event");
    let kicks = frames
        .iter()
        .flat_map(|f| &f.events)
        .filter(|e| matches!(e, Event::Kick { .. }))
        .count() as u32;
    let kicked = report.stats.teams[Team::Blue].kicks + report.stats.teams[Team::Yellow].kicks;
    assert_eq!(kicks, kicked, "every kick is an event");
    // The end derived from the frames is the game's.
    let end = aspl_soccer::replay::End::of(&frames);
    assert_eq!(end.cycles, report.cycles);
    assert_eq!(
        end.score,
        [Team::Blue, Team::Yellow].map(|t| report.stats.teams[t].goals as u16)
    );
    assert_eq!(end.trials, recorded.clock().trials);

    // The same seed again, unrecorded and looked at after every physics step.
    let mut live = Session::new(c, PerTeam::new(None, None), Learning::run(4)).unwrap();
    let mut seen = 0;
    while seen < frames.len() {
        live.run_steps(1);
        let clock = live.clock();
        if clock.step % spc != 1 % spc {
            continue;
        }
        let f = &frames[seen];
        assert_eq!(clock.cycle as usize + usize::from(spc == 1), seen);
        for (r, p) in live.robots().iter().zip(&f.robots) {
            let dp = (r.pos - p.pos()).abs();
            assert!(
                dp.max_element() <= 0.0005 + 1e-6,
                "cycle {seen} {:?}: {dp}",
                r.id
            );
            assert!((r.heading - p.heading_rad()).abs() <= 0.0005 + 1e-6);
            assert_eq!(usize::from(p.level), r.level.index(), "cycle {seen}");
        }
        assert!((live.ball() - f.ball_pos()).abs().max_element() <= 0.0005 + 1e-6);
        assert_eq!(f.score, clock.score.0.map(|s| s as u16));
        seen += 1;
    }
    // Recording only read the world: the same game, bit for bit.
    live.run_steps(u32::try_from(400 * spc).unwrap());
    assert_eq!(live.log()[0], report);
}

fn record(plan: RecordPlan, games: u32, dir: &Path) -> Vec<String> {
    let c = small(1, 300, 3);
    let opts = aspl_soccer::run::RunOptions {
        record: plan,
        ..common::options(c, games, dir.to_path_buf())
    };
    run(&opts).unwrap();
    let mut names: Vec<String> = std::fs::read_dir(dir.join("replays"))
        .map(|d| {
            d.map(|e| e.unwrap().file_name().into_string().unwrap())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

#[test]
fn record_plans_keep_the_games_they_say() {
    let d = tempfile::tempdir().unwrap();
    assert_eq!(
        record(RecordPlan::Every(2), 5, &d.path().join("every")),
        [
            "game-000000.replay.gz",
            "game-000002.replay.gz",
            "game-000004.replay.gz"
        ]
    );
    assert_eq!(
        record(RecordPlan::Last(2), 4, &d.path().join("last")),
        ["game-000002.replay.gz", "game-000003.replay.gz"]
    );
    assert!(record(RecordPlan::Nothing, 2, &d.path().join("none")).is_empty());
    let all = d.path().join("all");
    assert_eq!(record(RecordPlan::All, 2, &all).len(), 2);
    let r = Replay::load(&all.join("replays/game-000001.replay.gz")).unwrap();
    assert_eq!(r.header.version, VERSION);
    assert_eq!(r.header.game, 1);
    assert_eq!(r.header.config, small(1, 300, 3));
    assert_eq!(r.frames.len(), 300);
    assert_eq!(r.end.cycles, 300);
    let blue = r.header.teams[Team::Blue].policy.clone().unwrap();
    assert_eq!((blue.source.as_str(), blue.games_trained), ("fresh", 1));
    assert!(r.header.teams[Team::Yellow].policy.is_none(), "scripted");
    // Goals: the 10 s up to each goal and 1 s past it, one file per game with a goal.
    let goals = d.path().join("goals");
    let names = record(RecordPlan::Goals, 3, &goals);
    assert!(!names.is_empty(), "a 1 v 1 game of 30 s has a goal");
    for n in names {
        assert!(n.ends_with("-goals.replay.gz"), "{n}");
        let r = Replay::load(&goals.join("replays").join(&n)).unwrap();
        assert_eq!(
            r.header.kept,
            Kept::Goals {
                before: 100,
                after: 10
            }
        );
        let scored = u32::from(r.end.score[0] + r.end.score[1]);
        let kept = r.frames.iter().filter(|f| f.has_goal()).count() as u32;
        assert_eq!(kept, scored, "{n}: every goal kept");
        assert!(r.frames.len() as u32 <= scored * 110);
        assert!(r.frames.len() < 300 || scored >= 3);
    }
}

#[test]
fn a_rerun_is_the_game_eval_records() {
    use aspl_soccer::files::policy_file_name;
    use aspl_soccer::rerun::{Rerun, read_policy};
    let d = tempfile::tempdir().unwrap();
    // Tables that are not fresh: a short training run of ASPL against pure Q.
    let c = common::config(3, TeamKind::Aspl, TeamKind::Q, 300, 5);
    run(&common::options(c.clone(), 3, d.path().join("train"))).unwrap();
    let policy = |t: Team| d.path().join("train").join(policy_file_name(t));
    let mut e = c;
    e.seed = 9;
    let eval = d.path().join("eval");
    run(&aspl_soccer::run::RunOptions {
        learn: false,
        record: RecordPlan::All,
        load: PerTeam::new(Some(policy(Team::Blue)), Some(policy(Team::Yellow))),
        ..common::options(e.clone(), 3, eval.clone())
    })
    .unwrap();
    let file = eval.join("replays/game-000002.replay.gz");
    let recorded = Replay::load(&file).unwrap();
    let tables = || {
        PerTeam::from_fn(|t| {
            let bytes = std::fs::read(policy(t)).unwrap();
            let name = format!("https://example.org/{}", policy_file_name(t));
            let p = read_policy(&e, t, &name, &bytes).unwrap();
            Some((name, p))
        })
    };
    let rerun = Rerun::new(e.clone(), tables(), 2).unwrap();
    assert_eq!((rerun.game(), rerun.played()), (2, 0));
    let r = rerun.finish();
    assert_eq!(r.frames.len(), 300);
    assert!(
        r.frames == recorded.frames,
        "every frame as eval recorded it"
    );
    assert_eq!(r.end, recorded.end);
    assert_eq!(r.header.config, recorded.header.config);
    assert_eq!(r.header.game, 2);
    let blue = r.header.teams[Team::Blue].policy.clone().unwrap();
    assert_eq!(blue.source, "https://example.org/blue.policy.json");
    assert_eq!(blue.games_trained, 3);
    assert_ne!(r.header.teams, recorded.header.teams, "the sources differ");
    assert_eq!(
        r.digest(),
        recorded.digest(),
        "the digest leaves the header out"
    );
    // Played a little at a time (a page's frames: here one cycle a call, the deadline
    // always past), it is the same game.
    let mut stepped = Rerun::new(e.clone(), tables(), 2).unwrap();
    let mut calls = 0;
    let again = loop {
        calls += 1;
        if let Some(r) = stepped.step(Some(bevy::platform::time::Instant::now())) {
            break r;
        }
    };
    assert!(
        (850..=900).contains(&calls),
        "about a cycle a call over 900 cycles: {calls}"
    );
    assert!(again.frames == r.frames && again.header == r.header);
    // The digest tells plays apart: game 1 is another.
    let game1 = Rerun::new(e.clone(), tables(), 1).unwrap().finish();
    assert_ne!(game1.digest(), r.digest());
    assert!(
        game1.frames
            == Replay::load(&eval.join("replays/game-000001.replay.gz"))
                .unwrap()
                .frames
    );
    // `replay --info` prints it, without a window.
    let o = cli(&["replay", file.to_str().unwrap(), "--info"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let info: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(info["digest"], r.digest());
    assert_eq!(info["frames"], 300);
    assert_eq!(info["game"], 2);
    // What cannot be re-simulated says why.
    let err = |c: SimConfig, p, g| Rerun::new(c, p, g).err().unwrap().to_string();
    assert!(err(e.clone(), tables(), 1000).contains("games 0 to 999"));
    let mut scripted = e.clone();
    scripted.yellow.kind = TeamKind::Scripted;
    assert!(err(scripted.clone(), tables(), 0).contains("yellow, which plays `scripted`"));
    let mut zero = e.clone();
    zero.blue.size = 0;
    assert!(err(zero, PerTeam::new(None, None), 0).contains("blue.size"));
    let bytes = std::fs::read(policy(Team::Yellow)).unwrap();
    let cut = read_policy(&e, Team::Yellow, "y.json", &bytes[..bytes.len() / 2]);
    assert!(cut.err().unwrap().to_string().starts_with("y.json: "));
    let none = read_policy(&scripted, Team::Yellow, "y.json", &bytes);
    assert!(none.err().unwrap().to_string().contains("has no policy"));
}

#[test]
fn the_committed_version_1_replay_still_opens() {
    let r = Replay::load(Path::new("tests/data/replay-v1.replay.gz")).unwrap();
    assert_eq!(r.header.version, 1);
    assert_eq!(r.header.seed, 5);
    assert_eq!(r.header.robots.len(), 2);
    assert_eq!(r.header.teams[Team::Yellow].kind, TeamKind::Scripted);
    assert_eq!(r.frames.len(), 120);
    assert_eq!(r.end.score, [0, 2]);
    assert_eq!(r.frames[0].events[0], Event::KickOff);
    let goals: Vec<u32> = r
        .frames
        .iter()
        .filter(|f| f.has_goal())
        .map(|f| f.cycle)
        .collect();
    assert_eq!(goals.len(), 2);
}

fn cli(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_aspl-soccer"))
        .args(args)
        .output()
        .unwrap()
}

fn fails(args: &[&str], needle: &str) {
    let o = cli(args);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "{args:?} should fail");
    assert!(!e.contains("panicked"), "{args:?}: {e}");
    assert!(e.contains(needle), "{args:?}: `{needle}` not in {e}");
}

#[test]
fn broken_replays_are_refused_and_nothing_is_written() {
    let d = tempfile::tempdir().unwrap();
    let bytes = std::fs::read("tests/data/replay-v1.replay.gz").unwrap();
    let cut = d.path().join("cut.replay.gz");
    std::fs::write(&cut, &bytes[..bytes.len() * 2 / 3]).unwrap();
    let foreign = d.path().join("policy.json.gz");
    std::fs::copy("assets/policies/blue.policy.json.gz", &foreign).unwrap();
    let out = d.path().join("out.gif");
    let out_s = out.to_str().unwrap();
    for (file, needle) in [
        (cut.to_str().unwrap(), "truncated"),
        (foreign.to_str().unwrap(), "not an aspl-soccer replay"),
        ("no/such.replay.gz", "cannot read"),
    ] {
        fails(&["render", file, "--out", out_s], needle);
        fails(&["replay", file], needle);
    }
    assert!(!out.exists());
    let fixture = "tests/data/replay-v1.replay.gz";
    fails(&["render", fixture, "--out", "x.avi"], ".gif or .mp4");
    fails(
        &["train", "--record", "bogus"],
        "`bogus` is not a recording plan",
    );
    fails(
        &["eval", "--record", "every:0"],
        "not a whole number of at least 1",
    );
    fails(
        &["render", fixture, "--out", out_s, "--from", "500"],
        "no frame in cycles 500",
    );
    fails(
        &["render", fixture, "--out", out_s, "--size", "9x9"],
        "not a size",
    );
    let mp4 = d.path().join("g.mp4");
    let o = Command::new(env!("CARGO_BIN_EXE_aspl-soccer"))
        .args(["render", fixture, "--out", mp4.to_str().unwrap()])
        .env("PATH", "")
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("needs `ffmpeg` on PATH"));
    assert!(!mp4.exists());
    assert_eq!(
        std::fs::read_dir(d.path()).unwrap().count(),
        2,
        "no temporary left"
    );
}

/// Decodes a GIF into full RGB frames.
fn gif_frames(path: &Path) -> Vec<Vec<[u8; 3]>> {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut d = options
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap();
    let (w, h) = (d.width() as usize, d.height() as usize);
    let mut screen = vec![[0u8; 3]; w * h];
    let mut out = Vec::new();
    while let Some(f) = d.read_next_frame().unwrap() {
        for y in 0..f.height as usize {
            for x in 0..f.width as usize {
                let p = &f.buffer[(y * f.width as usize + x) * 4..][..3];
                screen[(f.top as usize + y) * w + f.left as usize + x] = [p[0], p[1], p[2]];
            }
        }
        out.push(screen.clone());
    }
    out
}

#[test]
fn render_draws_the_pitch_both_teams_and_the_ball_into_a_gif() {
    let d = tempfile::tempdir().unwrap();
    let gif = d.path().join("game.gif");
    let o = cli(&[
        "render",
        "tests/data/replay-v1.replay.gz",
        "--out",
        gif.to_str().unwrap(),
        "--size",
        "240x180",
        "--from",
        "10",
        "--to",
        "49",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let frames = gif_frames(&gif);
    assert_eq!(frames.len(), 40, "cycles 10 to 49");
    for f in [&frames[0], &frames[39]] {
        let count = |c: [u8; 3]| f.iter().filter(|p| **p == c).count();
        assert!(
            count(PITCH_RGB) > 240 * 180 / 2,
            "the pitch fills the frame"
        );
        assert!(count(BLUE_RGB) >= 6, "a blue robot");
        assert!(count(YELLOW_RGB) >= 6, "a yellow robot");
        assert!(count(BALL_RGB) >= 4, "the ball");
    }
    assert_ne!(frames[0], frames[39], "the game moves");
    // Goals only: each goal's 10 s up to it and 1 s after, inside the game.
    let goals = d.path().join("goals.gif");
    let o = cli(&[
        "render",
        "tests/data/replay-v1.replay.gz",
        "--out",
        goals.to_str().unwrap(),
        "--goals-only",
        "--size",
        "64x48",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r = Replay::load(Path::new("tests/data/replay-v1.replay.gz")).unwrap();
    let expected: usize = r.goal_windows(100, 10).iter().map(|w| w.len()).sum();
    assert_eq!(gif_frames(&goals).len(), expected);
}

mod app_model {
    //! The app's replay player and recorder, without a window ([`Front`]).

    use super::*;
    use aspl_soccer::front::{Front, Speed, UiAction};
    use std::time::Duration;

    const FIXTURE: &str = "tests/data/replay-v1.replay.gz";

    fn front() -> Front {
        Front::new(small(2, 200, 3), PerTeam::new(None, None)).unwrap()
    }

    #[test]
    fn the_player_shows_the_recorded_cycle_and_moves_as_asked() {
        let r = Replay::load(Path::new(FIXTURE)).unwrap();
        let mut f = front();
        f.apply(UiAction::OpenReplay(FIXTURE.into()));
        assert!(f.replay.is_some(), "{:?}", f.message);
        assert_eq!(f.config(), &r.header.config, "the replay's own match");
        assert_eq!(f.robots().len(), 2, "1 v 1, not the live 2 v 2");
        // The scrubber lands on the recorded cycle, with its poses, ball and score.
        for i in [0, 37, 119, 500] {
            f.apply(UiAction::SeekReplay(i));
            let want = &r.frames[i.min(119)];
            assert_eq!(f.clock().cycle, want.cycle);
            assert_eq!(f.clock().score.0, want.score.map(u32::from));
            for (v, p) in f.robots().iter().zip(&want.robots) {
                assert_eq!((v.pos, v.heading), (p.pos(), p.heading_rad()));
                assert_eq!(v.level.index(), usize::from(p.level));
                assert!(
                    v.potentials.ar_b > 0.0,
                    "potentials of the recorded positions"
                );
            }
            assert_eq!(f.ball(), want.ball_pos());
        }
        // Frame back and on, the next goal, the previous goal.
        f.apply(UiAction::SeekReplay(10));
        f.apply(UiAction::StepBack);
        f.apply(UiAction::StepBack);
        f.apply(UiAction::StepCycle);
        assert_eq!(f.clock().cycle, 9);
        let goals: Vec<u32> = r
            .frames
            .iter()
            .filter(|x| x.has_goal())
            .map(|x| x.cycle)
            .collect();
        f.apply(UiAction::NextGoal);
        assert_eq!(f.clock().cycle, goals[0]);
        f.apply(UiAction::NextGoal);
        assert_eq!(f.clock().cycle, goals[1]);
        f.apply(UiAction::NextGoal);
        assert_eq!(
            f.clock().cycle,
            goals[1],
            "no goal after the last: it stays"
        );
        assert!(f.message.as_ref().unwrap().text.contains("no goal after"));
        f.apply(UiAction::PreviousGoal);
        assert_eq!(f.clock().cycle, goals[0]);
        // Playing at 4x: 40 cycles a second of wall time; the live match does not move.
        f.apply(UiAction::SeekReplay(0));
        f.apply(UiAction::SetPaused(false));
        f.apply(UiAction::SetSpeed(Speed::X4));
        let live = f.session().clock();
        f.advance(Duration::from_millis(100), Duration::from_millis(100));
        assert_eq!(f.clock().cycle, 4);
        assert_eq!(f.session().clock(), live);
        f.apply(UiAction::SetPaused(true));
        f.advance(Duration::from_millis(100), Duration::from_millis(100));
        assert_eq!(f.clock().cycle, 4, "paused");
        // Close: back to the live 2 v 2.
        f.apply(UiAction::CloseReplay);
        assert!(f.replay.is_none());
        assert_eq!(f.robots().len(), 4);
    }

    #[test]
    fn a_broken_replay_is_a_message_and_changes_nothing() {
        let d = tempfile::tempdir().unwrap();
        let bytes = std::fs::read(FIXTURE).unwrap();
        let mut f = front();
        f.run_steps(30);
        let before = f.session().clock();
        for cut in [0, 20, bytes.len() / 2, bytes.len() - 3] {
            f.apply(UiAction::OpenReplayBytes(
                "cut.replay.gz".into(),
                bytes[..cut].to_vec(),
            ));
            let m = f.message.clone().unwrap();
            assert!(m.error && m.text.contains("cut.replay.gz"), "{m:?}");
            assert!(f.replay.is_none());
        }
        f.apply(UiAction::OpenReplay(d.path().join("none.replay.gz")));
        assert!(f.message.clone().unwrap().text.contains("cannot read"));
        assert!(f.replay.is_none());
        assert_eq!(f.session().clock(), before);
        assert_eq!(f.robots().len(), 4);
    }

    #[test]
    fn the_app_records_the_game_on_screen() {
        let d = tempfile::tempdir().unwrap();
        let mut f = front();
        f.run_steps(6 * 20);
        f.apply(UiAction::StartRecording);
        f.run_steps(6 * 50);
        let path = d.path().join("mine.replay.gz");
        f.apply(UiAction::StopRecording(Some(path.clone())));
        assert!(!f.message.clone().unwrap().error, "{:?}", f.message);
        let r = Replay::load(&path).unwrap();
        assert_eq!(r.frames.len(), 50);
        assert_eq!(r.frames[0].cycle, 20, "from the cycle it started in");
        assert_eq!(r.header.config, small(2, 200, 3));
        // Recording stops with the game (200 cycles), kept for the panel to save.
        f.apply(UiAction::StartRecording);
        f.run_steps(6 * 400);
        assert!(f.recording.is_none());
        let r = f.recorded.take().expect("a finished recording");
        assert_eq!(r.frames.len(), 200 - 70);
        assert_eq!(r.end.cycles, 200);
        // And it opens in the player.
        f.watch("recorded".into(), r);
        assert!(f.replay.is_some());
    }
}

#[test]
fn render_writes_an_mp4_through_ffmpeg_when_it_is_there() {
    let have = Command::new("ffmpeg")
        .arg("-version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !have {
        eprintln!("skipped: no ffmpeg on PATH (the message without it is tested above)");
        return;
    }
    let d = tempfile::tempdir().unwrap();
    let mp4 = d.path().join("game.mp4");
    let o = cli(&[
        "render",
        "tests/data/replay-v1.replay.gz",
        "--out",
        mp4.to_str().unwrap(),
        "--size",
        "160x120",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(&mp4).unwrap();
    assert_eq!(&bytes[4..8], b"ftyp", "an MP4 file");
    assert!(String::from_utf8_lossy(&o.stdout).contains("120 frames"));
    assert_eq!(
        std::fs::read_dir(d.path()).unwrap().count(),
        1,
        "no temporary left"
    );
}

#[test]
fn the_replay_trail_stops_at_a_trial_end() {
    use aspl_soccer::front::Player;
    let r = Replay::load(Path::new("tests/data/replay-v1.replay.gz")).unwrap();
    let goal = r.frames.iter().position(|f| f.has_goal()).unwrap();
    let mut p = Player::new("fixture".into(), r);
    p.seek(goal);
    assert!(p.trail().len() > 1, "up to the goal, the trial's trail");
    p.seek(goal + 1);
    assert_eq!(
        p.trail().len(),
        1,
        "after the goal, only the kick-off's ball"
    );
    p.seek(goal + 5);
    assert_eq!(p.trail().len(), 5);
    p.seek(goal + 40);
    assert_eq!(p.trail().len(), 20, "2 s at most");
}
