//! The app's model without a window: the panel's requests (sliders, team kinds, team sizes,
//! files) change the running match as the panel promises, bad files end in a message and
//! leave the match alone, and the match the app shows is the trainer's.

mod common;

use std::time::Duration;

use aspl_soccer::front::{Front, Speed, UiAction};
use aspl_soccer::logic::config::{SimConfig, TeamKind};
use aspl_soccer::logic::pitch::{RobotId, Team};
use aspl_soccer::logic::team::PerTeam;
use aspl_soccer::sim::{Learning, Session};
use bevy::prelude::Vec2;

fn small() -> SimConfig {
    common::config(2, TeamKind::Aspl, TeamKind::Q, 200, 3)
}

fn front() -> Front {
    Front::new(small(), PerTeam::new(None, None)).unwrap()
}

fn error_text(f: &Front) -> String {
    let m = f.message.as_ref().expect("a message");
    assert!(m.error, "expected an error, got {:?}", m.text);
    m.text.clone()
}

#[test]
fn a_weight_slider_reaches_the_running_match_at_the_next_cycle() {
    let mut a = front();
    let mut b = front();
    b.draft.potentials.ball = 2.0;
    b.sync_live();
    assert_eq!(b.session().config().potentials.ball, 2.0);
    assert_eq!(b.config().potentials.ball, 2.0);
    // One decision cycle later, every robot's ball attraction is twice as strong.
    a.apply(UiAction::StepCycle);
    b.apply(UiAction::StepCycle);
    a.advance(Duration::ZERO, Duration::from_secs(1));
    b.advance(Duration::ZERO, Duration::from_secs(1));
    for (ra, rb) in a.robots().iter().zip(b.robots()) {
        assert!(ra.potentials.ar_b > 0.0);
        assert!((rb.potentials.ar_b - 2.0 * ra.potentials.ar_b).abs() < 1e-4);
    }
    // The reset button puts the paper's value back.
    b.apply(UiAction::ResetWeights);
    b.sync_live();
    assert_eq!(b.config().potentials.ball, 1.0);
}

#[test]
fn an_invalid_draft_is_not_applied_and_says_why() {
    let mut f = front();
    f.draft.learning.alpha = 2.0;
    f.sync_live();
    assert_eq!(f.config().learning.alpha, small().learning.alpha);
    assert!(error_text(&f).contains("learning.alpha"), "{:?}", f.message);
    // A structural field waits for the rebuild and is reported as pending.
    let mut g = front();
    g.draft.cycles_per_game = 500;
    assert!(g.sync_live());
    assert_eq!(g.config().cycles_per_game, 200);
    g.apply(UiAction::Rebuild);
    assert_eq!(g.config().cycles_per_game, 500);
    // An invalid structural draft is refused at the rebuild; once mended, the rebuild
    // takes it and the refusal no longer shows.
    g.draft.cycles_per_game = 0;
    g.apply(UiAction::Rebuild);
    assert!(error_text(&g).contains("not applied"), "{:?}", g.message);
    assert_eq!(g.config().cycles_per_game, 500);
    g.draft.cycles_per_game = 300;
    g.apply(UiAction::Rebuild);
    assert_eq!(g.config().cycles_per_game, 300);
    assert!(
        g.message.as_ref().is_none_or(|m| !m.error),
        "{:?}",
        g.message
    );
}

#[test]
fn switching_a_team_kind_rebuilds_and_keeps_the_other_policy() {
    let mut f = front();
    // Past the first game's end, a trial end that backs up.
    f.run_steps(1300);
    let blue = f.policies()[Team::Blue].clone().unwrap();
    assert!(blue.states_visited() > 0);
    f.apply(UiAction::SetKind(Team::Yellow, TeamKind::Scripted));
    assert_eq!(f.config().yellow.kind, TeamKind::Scripted);
    assert!(f.policies()[Team::Yellow].is_none());
    assert_eq!(f.policies()[Team::Blue].as_ref(), Some(&blue));
    assert_eq!(f.clock().step, 0);
    // A new kind for blue starts from fresh tables of that kind.
    f.apply(UiAction::SetKind(Team::Blue, TeamKind::Q));
    let q = f.policies()[Team::Blue].as_ref().unwrap();
    assert_eq!(q.kind, TeamKind::Q);
    assert_eq!(q.states_visited(), 0);
}

#[test]
fn switching_the_team_size_respawns_the_robots() {
    let mut f = front();
    assert_eq!(f.robots().len(), 4);
    f.apply(UiAction::SetTeamSize(11));
    assert_eq!(f.robots().len(), 22);
    assert_eq!(f.config().yellow.size, 11);
    f.apply(UiAction::SetTeamSize(0));
    assert!(error_text(&f).contains("size"), "{:?}", f.message);
    assert_eq!(f.robots().len(), 22);
}

#[test]
fn bad_files_end_in_a_message_and_leave_the_match_alone() {
    let dir = tempfile::tempdir().unwrap();
    let mut f = front();
    f.run_steps(1300);
    let before = f.policies().clone();
    let config = f.config().clone();

    let missing = dir.path().join("missing.json");
    f.apply(UiAction::LoadPolicy(Team::Blue, missing));
    assert!(error_text(&f).contains("cannot read"));

    let good = dir.path().join("blue.json");
    f.apply(UiAction::SavePolicy(Team::Blue, good.clone()));
    assert!(!f.message.as_ref().unwrap().error);
    let text = std::fs::read_to_string(&good).unwrap();
    let truncated = dir.path().join("truncated.json");
    std::fs::write(&truncated, &text[..text.len() / 2]).unwrap();
    f.apply(UiAction::LoadPolicy(Team::Blue, truncated));
    assert!(error_text(&f).contains("truncated"), "{:?}", f.message);
    // Blue's ASPL policy does not fit yellow's pure-Q team.
    f.apply(UiAction::LoadPolicy(Team::Yellow, good.clone()));
    assert!(error_text(&f).contains("does not match"), "{:?}", f.message);

    let ron = dir.path().join("bad.ron");
    std::fs::write(&ron, "(seed: \"seven\")").unwrap();
    f.apply(UiAction::LoadConfig(ron));
    assert!(error_text(&f).contains("invalid config"), "{:?}", f.message);
    f.apply(UiAction::LoadConfigBytes(
        "big.ron".into(),
        b"(blue: (kind: aspl, size: 40))".to_vec(),
    ));
    assert!(error_text(&f).contains("blue.size"), "{:?}", f.message);

    assert_eq!(f.policies(), &before);
    assert_eq!(f.config(), &config);
    assert!(f.clock().step > 0, "the match was not rebuilt");

    // A good file loads.
    f.apply(UiAction::ForgetPolicy(Team::Blue));
    assert_ne!(f.policies()[Team::Blue], before[Team::Blue]);
    f.apply(UiAction::LoadPolicy(Team::Blue, good));
    assert!(!f.message.as_ref().unwrap().error, "{:?}", f.message);
    assert_eq!(f.policies()[Team::Blue], before[Team::Blue]);
}

#[test]
fn a_saved_config_loads_back() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.ron");
    let mut f = front();
    f.draft.rule.thresholds.shoot_ar_g = 2.5;
    f.sync_live();
    f.apply(UiAction::SaveConfig(path.clone()));
    let mut g = Front::new(SimConfig::default(), PerTeam::new(None, None)).unwrap();
    // An earlier failure does not outlive a good load.
    g.apply(UiAction::LoadConfigBytes(
        "bad.ron".into(),
        b"(seed: -1)".to_vec(),
    ));
    assert!(error_text(&g).contains("bad.ron"), "{:?}", g.message);
    g.apply(UiAction::LoadConfig(path));
    assert_eq!(g.config(), f.config());
    let m = g.message.as_ref().expect("a message");
    assert!(!m.error && m.text.starts_with("loaded"), "{m:?}");
}

#[test]
fn the_app_plays_the_trainers_game() {
    let config = small();
    let mut trainer =
        Session::new(config.clone(), PerTeam::default(), Learning::run(1000)).unwrap();
    let report = trainer.play_game();
    let mut f = Front::new(config.clone(), PerTeam::new(None, None)).unwrap();
    let steps = config.cycles_per_game * config.steps_per_cycle;
    // In uneven frames, as a window would run them.
    let mut done = 0;
    while f.log().is_empty() {
        f.apply(UiAction::StepCycle);
        done += f.advance(Duration::from_millis(16), Duration::from_secs(1));
        assert!(done <= steps + 6);
    }
    assert_eq!(format!("{:?}", f.log()[0]), format!("{report:?}"));
}

#[test]
fn speeds_pause_and_single_steps() {
    let mut f = front();
    f.apply(UiAction::SetPaused(true));
    assert_eq!(f.advance(Duration::from_secs(1), Duration::from_secs(1)), 0);
    f.apply(UiAction::StepCycle);
    assert_eq!(f.advance(Duration::from_secs(1), Duration::from_secs(1)), 6);
    f.apply(UiAction::SetPaused(false));
    // 1x: 60 physics steps per second of wall time; 16x: 16 times that.
    assert_eq!(
        f.advance(Duration::from_millis(250), Duration::from_secs(1)),
        15
    );
    f.apply(UiAction::SetSpeed(Speed::X16));
    assert_eq!(
        f.advance(Duration::from_millis(250), Duration::from_secs(1)),
        240
    );
    // A long stall is not paid back: at most a quarter second of simulated time per frame.
    assert_eq!(
        f.advance(Duration::from_secs(5), Duration::from_secs(1)),
        240
    );
    f.apply(UiAction::SetSpeed(Speed::Max));
    // As many as fit, ending on a decision cycle's boundary (the 15 steps above left one
    // half done).
    let n = f.advance(Duration::ZERO, Duration::from_millis(20));
    assert!(n > 0 && f.steps_total().is_multiple_of(6), "{n}");
}

#[test]
fn a_human_drives_the_selected_robot_and_the_mouse_places_the_ball() {
    let mut f = front();
    f.apply(UiAction::SetKind(Team::Blue, TeamKind::Human));
    let id = RobotId {
        team: Team::Blue,
        number: 1,
    };
    f.apply(UiAction::Select(Some(id)));
    let start = f.robots()[0].pos;
    f.apply(UiAction::Drive {
        drive: Vec2::new(0.0, 1.0),
        kick: false,
    });
    f.run_steps(60);
    let end = f.robots()[0].pos;
    assert!(end.y - start.y > 0.05, "{start} -> {end}");

    f.apply(UiAction::PlaceBall(Vec2::new(0.3, -0.2)));
    f.run_steps(1);
    assert!(f.ball().distance(Vec2::new(0.3, -0.2)) < 0.01);
}

#[test]
fn the_app_starts_on_the_embedded_trained_policies_learning_on() {
    let mut f = Front::with_embedded_policies();
    let [blue, yellow] = f.policies().clone().0;
    let (blue, yellow) = (blue.unwrap(), yellow.unwrap());
    assert_eq!((blue.kind, yellow.kind), (TeamKind::Aspl, TeamKind::Q));
    assert!(blue.games_trained >= 100 && blue.states_visited() > 100);
    assert!(yellow.states_visited() > 100);
    assert!(f.learning(Team::Blue) && f.learning(Team::Yellow));
    // From the first step, the robot whose turn it is learns, at the β where training
    // stopped.
    f.run_steps(1);
    let learners: Vec<_> = f
        .robots()
        .iter()
        .filter(|r| r.learning)
        .map(|r| r.id)
        .collect();
    let blue1 = RobotId {
        team: Team::Blue,
        number: 1,
    };
    assert!(learners.contains(&blue1));
    let ins = f.inspect(blue1).unwrap();
    assert_eq!(ins.beta, f.config().learning.beta_end);
    let probs = ins.probs.unwrap();
    assert!((probs.iter().sum::<f32>() - 1.0).abs() < 1e-3);
    // "train live" off: greedy play, nobody learns.
    f.apply(UiAction::SetLearning(Team::Blue, false));
    assert!(!f.inspect(blue1).unwrap().learning);
    f.apply(UiAction::SetLearning(Team::Blue, true));
    assert!(f.inspect(blue1).unwrap().learning);
}

#[test]
fn a_trained_policy_that_cannot_be_had_leaves_its_team_untrained_and_says_why() {
    // The browser fetches the trained policies: one that did not arrive, or arrived cut
    // short, leaves that team on fresh tables (and out of the eval plot); the other loads.
    use aspl_soccer::front::EMBEDDED_POLICIES;
    let blue = EMBEDDED_POLICIES[0].to_vec();
    let f = Front::with_trained_policies(PerTeam::new(
        Ok(blue.clone()),
        Err("cannot fetch policies/yellow.policy.json.gz: HTTP 404".into()),
    ));
    assert_eq!(
        error_text(&f),
        "the trained policies did not load, starting untrained (yellow: cannot fetch \
         policies/yellow.policy.json.gz: HTTP 404)"
    );
    assert!(f.policies()[Team::Blue].as_ref().unwrap().games_trained >= 100);
    assert_eq!(
        f.policies()[Team::Yellow].as_ref().unwrap().games_trained,
        0
    );
    assert!(f.eval_curve.iter().all(|r| r.team == Team::Blue) && !f.eval_curve.is_empty());

    let f = Front::with_trained_policies(PerTeam::new(
        Ok(blue[..blue.len() / 2].to_vec()),
        Ok(EMBEDDED_POLICIES[1].to_vec()),
    ));
    assert!(error_text(&f).contains("(blue: "), "{:?}", f.message);
    assert_eq!(f.policies()[Team::Blue].as_ref().unwrap().games_trained, 0);
    assert!(f.policies()[Team::Yellow].as_ref().unwrap().games_trained >= 100);
    // Both files whole: both teams trained, nothing to say.
    let a = Front::with_trained_policies(PerTeam::from_fn(|t| {
        Ok(EMBEDDED_POLICIES[t.index()].to_vec())
    }));
    assert!(a.message.is_none(), "{:?}", a.message);
    assert!(
        Team::BOTH
            .iter()
            .all(|&t| a.policies()[t].as_ref().unwrap().games_trained >= 100)
    );
}

#[test]
fn policy_files_may_be_gzipped_and_bad_bytes_are_named() {
    use aspl_soccer::front::EMBEDDED_POLICIES;
    let mut f = Front::new(SimConfig::default(), PerTeam::new(None, None)).unwrap();
    let gz = EMBEDDED_POLICIES[0].to_vec();
    f.apply(UiAction::LoadPolicyBytes(
        Team::Blue,
        "blue.policy.json.gz".into(),
        gz.clone(),
    ));
    assert!(!f.message.as_ref().unwrap().error, "{:?}", f.message);
    let trained = f.policies()[Team::Blue].as_ref().unwrap().games_trained;
    assert!(trained >= 100, "{trained}");

    let before = f.policies().clone();
    f.apply(UiAction::LoadPolicyBytes(
        Team::Yellow,
        "cut.json.gz".into(),
        gz[..gz.len() / 2].to_vec(),
    ));
    assert!(
        error_text(&f).contains("cannot read cut.json.gz"),
        "{:?}",
        f.message
    );
    f.apply(UiAction::LoadConfigBytes(
        "photo.ron".into(),
        vec![b'(', 0xff, 0xfe, b')'],
    ));
    assert!(error_text(&f).contains("not UTF-8"), "{:?}", f.message);
    assert_eq!(f.policies(), &before);
}

#[test]
fn the_eval_plot_follows_the_policies_on_the_pitch() {
    // The shipped policies bring their training run's checkpoint record, both teams, from
    // game 0 to the end of their training.
    let f = Front::with_embedded_policies();
    for team in Team::BOTH {
        let rows: Vec<_> = f.eval_curve.iter().filter(|r| r.team == team).collect();
        assert!(rows.iter().any(|r| r.games_trained == 0), "{team:?}");
        let trained = f.policies()[team].as_ref().unwrap().games_trained;
        assert!(
            rows.iter().any(|r| u64::from(r.games_trained) == trained),
            "{team:?}: a checkpoint at the end of its {trained} games"
        );
    }
    // A fresh match has none; a policy loaded from a run folder brings that folder's rows
    // for its side, and loading another file without a record drops them again.
    let dir = tempfile::tempdir().unwrap();
    let c = small();
    let opts = aspl_soccer::run::RunOptions {
        eval: aspl_soccer::run::EvalOptions {
            every: 2,
            games: 1,
            cycles: 30,
            ..Default::default()
        },
        ..common::options(c.clone(), 3, dir.path().to_path_buf())
    };
    aspl_soccer::run::run(&opts).unwrap();
    let mut f = front();
    assert!(f.eval_curve.is_empty());
    f.apply(UiAction::LoadPolicy(
        Team::Blue,
        dir.path().join("blue.policy.json"),
    ));
    assert!(!f.message.as_ref().unwrap().error, "{:?}", f.message);
    let at: Vec<u32> = f.eval_curve.iter().map(|r| r.games_trained).collect();
    // Checkpoints 0, 2 and 3, against scripted and untrained ASPL.
    assert_eq!(at, [0, 0, 2, 2, 3, 3]);
    assert!(f.eval_curve.iter().all(|r| r.team == Team::Blue));
    let copy = dir.path().join("elsewhere");
    std::fs::create_dir(&copy).unwrap();
    std::fs::copy(
        dir.path().join("blue.policy.json"),
        copy.join("blue.policy.json"),
    )
    .unwrap();
    f.apply(UiAction::LoadPolicy(
        Team::Blue,
        copy.join("blue.policy.json"),
    ));
    assert!(f.eval_curve.is_empty(), "no eval.csv beside it");
}

#[test]
fn a_link_sets_up_the_match_or_re_simulates_a_game_of_it() {
    use aspl_soccer::front::{EMBEDDED_POLICIES, Setup};
    use aspl_soccer::rerun::{Rerun, read_policy};
    // A config file (RON, as `aspl-soccer config` writes it) and a policy file, as a link
    // names them.
    let c = SimConfig {
        cycles_per_game: 150,
        ..SimConfig::default()
    };
    let config = Some(("run/aspl-soccer.ron".to_string(), c.to_ron().into_bytes()));
    let blue = ("embedded".to_string(), EMBEDDED_POLICIES[0].to_vec());
    // Live: the config and the policy replace the match's.
    let mut f = front();
    f.set_up(Setup {
        config: config.clone(),
        policies: PerTeam::new(Some(blue.clone()), None),
        seed: Some(4),
        ..Setup::default()
    });
    let m = f.message.clone().unwrap();
    assert!(
        !m.error && m.text == "loaded run/aspl-soccer.ron, embedded",
        "{m:?}"
    );
    assert_eq!((f.config().blue.size, f.config().seed), (5, 4));
    assert_eq!(f.config().cycles_per_game, 150);
    assert!(f.policies()[Team::Blue].as_ref().unwrap().games_trained > 0);
    // A game to re-simulate: it runs within each frame's budget, then it is watched; it is
    // the game a re-simulation plays on its own (which tests/replay.rs checks against
    // `eval`).
    let link = Setup {
        config: config.clone(),
        policies: PerTeam::new(Some(blue.clone()), None),
        seed: Some(8),
        team_size: Some(5),
        game: Some(2),
    };
    let mut f = front();
    f.set_up(link.clone());
    assert_eq!(f.rerun_progress(), Some((0, 2)));
    assert!(
        f.message
            .as_ref()
            .unwrap()
            .text
            .starts_with("re-simulating game 3 of seed 8")
    );
    let frame = Duration::from_millis(16);
    let mut frames = 0;
    let mut seen = Vec::new();
    while let Some((played, _)) = f.rerun_progress() {
        assert_eq!(
            f.advance(frame, Duration::from_millis(1)),
            0,
            "the live match waits"
        );
        seen.push(played);
        frames += 1;
        assert!(frames < 10_000, "the re-simulation ends");
    }
    assert!(
        frames > 3,
        "a frame's budget runs part of it ({frames} frames)"
    );
    assert!(
        seen.windows(2).all(|w| w[0] <= w[1]) && seen.contains(&2),
        "{seen:?}"
    );
    let p = f.replay.as_ref().expect("the game is watched");
    assert_eq!((p.replay.frames.len(), p.replay.header.game), (150, 2));
    let mut e = c.clone();
    e.seed = 8;
    let policy = read_policy(&e, Team::Blue, "b", EMBEDDED_POLICIES[0]).unwrap();
    let alone = Rerun::new(e, PerTeam::new(Some(("b".into(), policy)), None), 2)
        .unwrap()
        .finish();
    assert_eq!(p.digest, alone.digest());
    assert!(
        f.message
            .as_ref()
            .unwrap()
            .text
            .starts_with("opened the re-simulation: game 3 of seed 8, 5 v 5, 150 frames"),
        "{:?}",
        f.message
    );
    // Closing the replay view (or opening a replay) ends a re-simulation under way.
    let mut g = front();
    g.set_up(link.clone());
    g.advance(frame, Duration::from_millis(1));
    assert!(g.rerun_progress().is_some());
    g.apply(UiAction::CloseReplay);
    assert!(g.rerun_progress().is_none() && g.replay.is_none());
    g.advance(frame, frame);
    assert!(g.replay.is_none(), "nothing opens later");
    // A broken link is a message and changes nothing.
    for (setup, needle) in [
        (
            Setup {
                config: Some(("c.ron".into(), b"(blue: (size: 0))".to_vec())),
                ..Setup::default()
            },
            "blue.size",
        ),
        (
            Setup {
                config: Some(("c.ron".into(), b"not ron".to_vec())),
                ..Setup::default()
            },
            "c.ron: ",
        ),
        (
            Setup {
                policies: PerTeam::new(None, Some(blue.clone())),
                game: Some(0),
                ..Setup::default()
            },
            "embedded: ",
        ),
        (
            Setup {
                game: Some(1000),
                ..link.clone()
            },
            "games 0 to 999",
        ),
        (
            Setup {
                team_size: Some(40),
                ..link.clone()
            },
            "size",
        ),
    ] {
        let mut f = front();
        let before = f.config().clone();
        f.set_up(setup);
        let text = error_text(&f);
        assert!(text.contains(needle), "`{needle}` not in {text}");
        assert_eq!(f.config(), &before);
        assert!(f.rerun_progress().is_none() && f.replay.is_none());
    }
}
