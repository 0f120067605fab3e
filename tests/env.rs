//! The environments of the Python API in Rust (`aspl_soccer::env`): external robots see at
//! a cycle's start what the decision step itself computes, seeds reproduce bits, bad actions
//! are refused and change nothing, a batch on threads equals its envs stepped one by one,
//! and episodes end where they must.

mod common;

use aspl_soccer::env::{
    ActionSpace, Actions, Autoreset, Batch, BatchOut, EVENT_NAMES, Env, EnvSpec, Episode, ObsMode,
    StepOut,
};
use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::logic::team::{PerTeam, RobotId, Team};
use aspl_soccer::raster::{BALL_RGB, BLUE_RGB, Canvas, YELLOW_RGB};
use aspl_soccer::sim::ExternalAction;
use std::sync::Arc;

fn spec(
    size: usize,
    control: TeamKind,
    opponent: TeamKind,
    agents: usize,
    space: ActionSpace,
    episode: Episode,
    cycles: u32,
) -> EnvSpec {
    let c = common::config(size, control, opponent, cycles, 1);
    EnvSpec::new(
        c,
        Team::Blue,
        agents,
        space,
        ObsMode::Features,
        episode,
        PerTeam::new(None, None),
        false,
    )
    .unwrap()
}

/// A spec of `config` with `agents` robots of `control` external, `features`, game
/// episodes, no policy files, nothing learning.
fn spec_of(
    config: aspl_soccer::logic::config::SimConfig,
    control: Team,
    agents: usize,
    space: ActionSpace,
) -> Result<EnvSpec, String> {
    EnvSpec::new(
        config,
        control,
        agents,
        space,
        ObsMode::Features,
        Episode::Game,
        PerTeam::new(None, None),
        false,
    )
}

/// A deterministic stream of actions for `n` numbers below the bounds of `space`.
fn actions(space: ActionSpace, agents: usize, t: u64) -> (Vec<i64>, Vec<f32>) {
    let w = space.width();
    let mut ints = Vec::new();
    let mut floats = Vec::new();
    for a in 0..agents * w {
        let x = (t * 7919 + a as u64 * 104_729) % 1000;
        match space {
            ActionSpace::Raw => floats.push(if a % 3 == 2 {
                (x % 2) as f32
            } else {
                x as f32 / 500.0 - 1.0
            }),
            _ => ints.push((x as i64) % space.nvec()[a % w]),
        }
    }
    (ints, floats)
}

#[test]
fn an_external_robot_sees_at_a_cycle_start_what_the_decision_step_computes() {
    let spec = Arc::new(spec(
        5,
        TeamKind::External,
        TeamKind::Scripted,
        5,
        ActionSpace::Aspl,
        Episode::Game,
        500,
    ));
    let mut env = Env::new(spec.clone(), 3).unwrap();
    let ids = spec.agent_ids();
    let (mut goals, mut compared) = (0, 0);
    for t in 0..1500u64 {
        let seen: Vec<_> = env
            .observations()
            .map(|o| (o.id, o.level, o.level_state, o.potentials))
            .collect();
        let (ints, _) = actions(ActionSpace::Aspl, 5, t);
        let a = env.parse(&ints, &[]).unwrap();
        let out = env.step(&a);
        if out.events[0] + out.events[1] > 0 {
            // The kick-off after the goal reset every robot's action: nothing to compare.
            goals += 1;
            continue;
        }
        compared += 1;
        for ((id, level, state, pot), want) in seen.iter().zip(&a) {
            let got = env.session().inspect(*id).unwrap();
            assert_eq!(got.level, *level, "cycle {t}, {id:?}: ε's level");
            assert_eq!(got.state, *state, "cycle {t}, {id:?}: the state");
            assert_eq!(got.potentials.ar_b, pot.ar_b, "cycle {t}, {id:?}");
            assert_eq!(got.potentials.rp_q, pot.rp_q, "cycle {t}, {id:?}");
            let ExternalAction::Subspace(u) = want else {
                unreachable!()
            };
            assert_eq!(got.action, *u, "cycle {t}: the action played");
        }
        assert_eq!(ids.len(), seen.len());
    }
    // Three kick-offs of a game (cycles 0, 500, 1000) were predicted, not read.
    assert!(
        compared + goals == 1500 && compared > 1400,
        "{compared} compared"
    );
}

fn run(env: &mut Env, space: ActionSpace, cycles: u64) -> (Vec<f32>, Vec<StepOut>) {
    let mut trace = Vec::new();
    let mut outs = Vec::new();
    let w = env.spec().obs_width() * env.spec().agents;
    for t in 0..cycles {
        let mut f = vec![0.0; w];
        env.write_features(&mut f);
        trace.extend(f);
        let (ints, floats) = actions(space, env.spec().agents, t);
        let a = env.parse(&ints, &floats).unwrap();
        outs.push(env.step(&a));
    }
    (trace, outs)
}

#[test]
fn the_same_seed_and_actions_give_the_same_bits_in_every_action_space() {
    for space in ActionSpace::ALL {
        let spec = Arc::new(spec(
            3,
            TeamKind::Aspl,
            TeamKind::Q,
            2,
            space,
            Episode::Trial,
            300,
        ));
        let mut a = Env::new(spec.clone(), 11).unwrap();
        let mut b = Env::new(spec.clone(), 99).unwrap();
        b.reset(Some(11)).unwrap();
        let (ta, oa) = run(&mut a, space, 300);
        let (tb, ob) = run(&mut b, space, 300);
        assert_eq!(oa, ob, "{}", space.name());
        assert!(
            ta.iter().zip(&tb).all(|(x, y)| x.to_bits() == y.to_bits()),
            "{}",
            space.name()
        );
        let mut c = Env::new(spec, 12).unwrap();
        let (tc, _) = run(&mut c, space, 300);
        assert_ne!(ta, tc, "{}: another seed, another match", space.name());
        assert!(
            oa[299].truncated || oa[299].terminated,
            "{}: the game's end ends the trial",
            space.name()
        );
        assert!(oa[..299].iter().all(|o| !o.truncated));
    }
}

#[test]
fn episodes_end_at_goals_or_at_the_games_end_with_the_papers_rewards() {
    let spec = Arc::new(spec(
        3,
        TeamKind::External,
        TeamKind::Scripted,
        3,
        ActionSpace::Levels,
        Episode::Trial,
        500,
    ));
    let mut env = Env::new(spec, 5).unwrap();
    let (_, outs) = run(&mut env, ActionSpace::Levels, 1000);
    let goals: Vec<&StepOut> = outs.iter().filter(|o| o.reward != 0.0).collect();
    assert!(!goals.is_empty(), "scripted scores in 1000 cycles");
    for o in &outs {
        assert_eq!(
            o.terminated,
            o.reward != 0.0,
            "a trial ends exactly at a goal"
        );
        assert_eq!(o.reward, o.events[0] as f32 - o.events[1] as f32);
    }
    assert_eq!(outs.iter().filter(|o| o.truncated).count(), 2, "two games");
    let conceded: u32 = outs.iter().map(|o| o.events[1]).sum();
    let reports = env.session().log().to_vec();
    let against: u32 = reports
        .iter()
        .map(|r| r.stats.teams[Team::Yellow].goals)
        .sum();
    assert_eq!(conceded, against, "every goal is reported once");
    assert_eq!(EVENT_NAMES[1], "goals_against");
}

fn only(steps: &mut [StepOut]) -> BatchOut<'_> {
    BatchOut {
        steps,
        ..BatchOut::default()
    }
}

#[test]
fn bad_actions_are_refused_by_name_and_change_nothing() {
    let spec = spec(
        2,
        TeamKind::Aspl,
        TeamKind::Random,
        1,
        ActionSpace::Aspl,
        Episode::Game,
        100,
    );
    let mut batch = Batch::new(spec, &[1, 2], 2, Autoreset::NextStep).unwrap();
    let mut steps = vec![StepOut::default(); 2];
    let err = batch
        .step(Actions::Discrete(&[0, 1, 0, 5]), only(&mut steps))
        .unwrap_err();
    assert!(err.contains("blue_0") && err.contains("force 5"), "{err}");
    let err = batch
        .step(Actions::Discrete(&[0, 1, 0]), only(&mut steps))
        .unwrap_err();
    assert!(err.contains("3 action numbers"), "{err}");
    let err = batch
        .step(Actions::Continuous(&[0.0; 4]), only(&mut steps))
        .unwrap_err();
    assert!(err.contains("integer"), "{err}");
    let clock = |b: &Batch| b.with_env(0, |e| e.session().clock());
    assert_eq!(clock(&batch).cycle, 0, "nothing stepped");
    batch
        .step(Actions::Discrete(&[0, 1, 4, 4]), only(&mut steps))
        .unwrap();
    assert_eq!(clock(&batch).cycle, 1);
    // A robot that is not external refuses actions.
    let id = RobotId {
        team: Team::Blue,
        number: 2,
    };
    let err = batch
        .with_env(0, |e| e.session().act(&[(id, ExternalAction::Subspace(0))]))
        .unwrap_err();
    assert!(err.contains("not external"), "{err}");

    let raw = spec_of(
        common::config(2, TeamKind::Aspl, TeamKind::Random, 100, 1),
        Team::Yellow,
        2,
        ActionSpace::Raw,
    )
    .unwrap();
    let env = Env::new(Arc::new(raw), 1).unwrap();
    for (bad, says) in [
        ([2.0, 0.0, 0.0], "drive"),
        ([0.0, 0.0, -0.5], "kick"),
        ([f32::NAN, 0.0, 0.0], "finite"),
    ] {
        let mut a = vec![0.0; 6];
        a[3..].copy_from_slice(&bad);
        let err = env.parse(&[], &a).unwrap_err();
        assert!(err.contains(says) && err.contains("yellow_1"), "{err}");
    }
    for (agents, says) in [(0, "agents = 0"), (3, "agents = 3")] {
        let err = spec_of(
            common::config(2, TeamKind::Aspl, TeamKind::Random, 100, 1),
            Team::Blue,
            agents,
            ActionSpace::Aspl,
        )
        .unwrap_err();
        assert!(err.contains(says), "{err}");
    }
    let err = spec_of(
        common::config(3, TeamKind::External, TeamKind::Random, 100, 1),
        Team::Blue,
        2,
        ActionSpace::Aspl,
    )
    .unwrap_err();
    assert!(err.contains("teammates of kind `external`"), "{err}");
}

#[test]
fn a_batch_on_threads_equals_its_envs_stepped_one_at_a_time() {
    let make = || {
        spec(
            3,
            TeamKind::External,
            TeamKind::Aspl,
            3,
            ActionSpace::Flat,
            Episode::Trial,
            200,
        )
    };
    let seeds = [4, 5, 6, 7, 8];
    let mut batch = Batch::new(make(), &seeds, 2, Autoreset::NextStep).unwrap();
    let mut singles: Vec<Env> = seeds
        .iter()
        .map(|&s| Env::new(Arc::new(make()), s).unwrap())
        .collect();
    let agents = 3;
    let width = batch.spec().obs_width() * agents;
    let mut out = vec![StepOut::default(); seeds.len()];
    let mut features = vec![0.0; width * seeds.len()];
    let mut levels = vec![0; agents * seeds.len()];
    let mut resets = 0;
    for t in 0..450u64 {
        let mut all = Vec::new();
        for i in 0..seeds.len() {
            all.extend(actions(ActionSpace::Flat, agents, t * 10 + i as u64).0);
        }
        let o = BatchOut {
            steps: &mut out,
            features: Some(&mut features),
            levels: Some(&mut levels),
            ..BatchOut::default()
        };
        batch.step(Actions::Discrete(&all), o).unwrap();
        for (i, env) in singles.iter_mut().enumerate() {
            let want = if env.ended() {
                env.reset(None).unwrap();
                StepOut {
                    reset: true,
                    ..StepOut::default()
                }
            } else {
                let a = env.parse(&all[i * agents..(i + 1) * agents], &[]).unwrap();
                env.step(&a)
            };
            resets += usize::from(want.reset);
            assert_eq!(out[i], want, "env {i}, step {t}");
            let (mut x, mut y) = (vec![0.0; width], vec![0.0; width]);
            batch.with_env(i, |e| e.write_features(&mut x));
            env.write_features(&mut y);
            assert_eq!(x, y, "env {i}, step {t}");
            assert_eq!(
                &features[i * width..(i + 1) * width],
                &y[..],
                "env {i}, step {t}"
            );
            let want: Vec<i64> = env.levels().map(|l| l.index() as i64).collect();
            assert_eq!(&levels[i * agents..(i + 1) * agents], &want[..]);
        }
    }
    assert!(resets > 0, "some episodes ended and reset");
}

#[test]
fn raw_drives_in_the_teams_frame_and_features_are_mirrored_for_yellow() {
    for team in Team::BOTH {
        // The controlled side is external, the other plays at random.
        let mut c = common::config(1, TeamKind::Random, TeamKind::Random, 100, 1);
        c.team_mut(team).kind = TeamKind::External;
        let spec = spec_of(c, team, 1, ActionSpace::Raw).unwrap();
        let names = spec.feature_names();
        let x = names.iter().position(|n| n == "x").unwrap();
        let goal_dx = names.iter().position(|n| n == "goal_dx").unwrap();
        let mut env = Env::new(Arc::new(spec), 2).unwrap();
        let mut f = vec![0.0; names.len()];
        env.write_features(&mut f);
        let (x0, g0) = (f[x], f[goal_dx]);
        assert!(g0 > 0.0, "{team:?}: the goal it attacks lies ahead (+x)");
        for _ in 0..10 {
            env.step(&env.parse(&[], &[1.0, 0.0, 0.0]).unwrap());
        }
        env.write_features(&mut f);
        assert!(
            f[x] > x0 + 0.05,
            "{team:?}: drove forward: {x0} -> {}",
            f[x]
        );
        assert!(f[goal_dx] < g0, "{team:?}: nearer the goal");
    }
}

#[test]
fn a_picture_of_an_env_shows_the_pitch_both_teams_and_the_ball() {
    let spec = Arc::new(spec(
        5,
        TeamKind::Aspl,
        TeamKind::Q,
        1,
        ActionSpace::Aspl,
        Episode::Game,
        100,
    ));
    let mut env = Env::new(spec, 1).unwrap();
    let mut canvas = Canvas::new(320, 240).unwrap();
    env.draw(&mut canvas);
    let rgb = canvas.rgb();
    let count = |c: [u8; 3]| rgb.chunks(3).filter(|p| *p == c).count();
    assert!(count(BLUE_RGB) > 50, "blue: {}", count(BLUE_RGB));
    assert!(count(YELLOW_RGB) > 50, "yellow: {}", count(YELLOW_RGB));
    assert!(count(BALL_RGB) > 5, "ball: {}", count(BALL_RGB));
}

#[test]
fn options_in_names_are_checked_and_name_the_option_at_fault() {
    use aspl_soccer::env::EnvOptions;
    let dir = tempfile::tempdir().unwrap();
    let foreign = dir.path().join("x.json");
    std::fs::write(&foreign, "{\"kind\": \"aspl\"}").unwrap();
    let truncated = dir.path().join("t.policy.json");
    std::fs::write(&truncated, "{\"format\": \"aspl-soccer").unwrap();
    // A 3-robot ASPL policy for a team of 5.
    let small = dir.path().join("small.policy.json");
    let c = common::config(3, TeamKind::Aspl, TeamKind::Q, 10, 1);
    let p = aspl_soccer::logic::policy::TeamPolicy::new(
        TeamKind::Aspl,
        3,
        c.state.states(),
        &c.learning,
    )
    .unwrap();
    std::fs::write(&small, p.to_json(&c.state)).unwrap();
    // The default options but what `f` changes.
    let with = |f: &dyn Fn(&mut EnvOptions)| {
        let mut o = EnvOptions::default();
        f(&mut o);
        o
    };
    let cases: Vec<(EnvOptions, &str)> = vec![
        (with(&|o| o.team_size = 0), "team_size = 0"),
        (with(&|o| o.team_size = 12), "team_size = 12"),
        (with(&|o| o.control = "red".into()), "control = `red`"),
        (with(&|o| o.agents = Some(6)), "agents = 6"),
        (with(&|o| o.opponent = "chess".into()), "opponent = `chess`"),
        (with(&|o| o.opponent = "human".into()), "opponent = `human`"),
        (
            with(&|o| {
                o.agents = Some(1);
                o.teammates = "external".into();
            }),
            "teammates = `external`",
        ),
        (with(&|o| o.action_space = "box".into()), "action_space"),
        (with(&|o| o.observation = "pixels".into()), "observation"),
        (with(&|o| o.episode = "season".into()), "episode"),
        (
            with(&|o| o.opponent = dir.path().join("none.json").display().to_string()),
            "opponent",
        ),
        (
            with(&|o| o.opponent = foreign.display().to_string()),
            "opponent",
        ),
        (
            with(&|o| o.opponent = truncated.display().to_string()),
            "opponent",
        ),
        (
            with(&|o| o.opponent = small.display().to_string()),
            "opponent",
        ),
        (with(&|o| o.game_cycles = Some(0)), "cycles_per_game"),
        (
            with(&|o| o.config = Some(dir.path().join("missing.ron"))),
            "config",
        ),
    ];
    for (o, says) in cases {
        let err = o.build().unwrap_err();
        assert!(err.contains(says), "{o:?}: {err}");
    }
    // And the good ones: a policy file of the right size is an opponent of its own kind.
    let ok = EnvOptions {
        team_size: 3,
        opponent: small.display().to_string(),
        agents: Some(1),
        teammates: "scripted".into(),
        ..Default::default()
    }
    .build()
    .unwrap();
    assert_eq!(ok.config.yellow.kind, TeamKind::Aspl);
    assert!(ok.policies[Team::Yellow].is_some());
    assert_eq!(ok.config.blue.kind, TeamKind::Scripted);
    assert_eq!(ok.config.blue.external, 1);
    assert_eq!(ok.agent_names(), ["blue_0"]);
}

#[test]
fn the_feature_width_is_the_count_of_the_feature_names() {
    for own in 1..=11 {
        for other in [1, own, 11] {
            let mut c = common::config(own, TeamKind::External, TeamKind::Scripted, 10, 1);
            c.yellow.size = other;
            let spec = spec_of(c, Team::Blue, own, ActionSpace::Aspl).unwrap();
            assert_eq!(
                spec.obs_width(),
                spec.feature_names().len(),
                "{own} v {other}"
            );
        }
    }
}
