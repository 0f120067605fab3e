//! `sim::Session`, the one handle on a match: a game played through its commands only, and
//! what it reports.

mod common;

use aspl_soccer::logic::config::TeamKind;
use aspl_soccer::logic::pitch::{RobotId, Team};
use aspl_soccer::logic::qlearning::LearnConfig;
use aspl_soccer::logic::team::PerTeam;
use aspl_soccer::sim::{Learning, Session};
use bevy::math::Vec2;
use bevy::platform::time::Instant;

fn session(blue: TeamKind, yellow: TeamKind, cycles: u32) -> Session {
    let c = common::config(2, blue, yellow, cycles, 5);
    Session::new(c, PerTeam::default(), Learning::run(10)).unwrap()
}

#[test]
fn a_game_through_commands_only() {
    let mut s = session(TeamKind::Human, TeamKind::Aspl, 400);
    let per_cycle = s.config().steps_per_cycle;
    s.run_steps(per_cycle);
    assert_eq!(s.clock().cycle, 1);

    // Place the ball: it is there, stopped, after the next step.
    s.place_ball(Vec2::new(0.3, -0.2));
    s.run_steps(1);
    assert!(
        s.ball().distance(Vec2::new(0.3, -0.2)) < 0.01,
        "{}",
        s.ball()
    );
    // Far outside the pitch is clamped inside it.
    s.place_ball(Vec2::new(50.0, 0.0));
    s.run_steps(1);
    assert!(s.ball().x < s.pitch().half_length());

    // Drive a human robot: it moves that way; a robot of a non-human team takes nothing.
    let blue1 = RobotId {
        team: Team::Blue,
        number: 1,
    };
    let yellow1 = RobotId {
        team: Team::Yellow,
        number: 1,
    };
    assert!(!s.drive(Some(yellow1), Vec2::X, false));
    let start = s.robots()[0].pos;
    assert!(s.drive(Some(blue1), Vec2::Y, false));
    s.run_steps(10 * per_cycle);
    let moved = s.robots()[0].pos - start;
    assert!(moved.y > 0.05 && moved.y > moved.x.abs(), "{moved}");

    // Learning off and on, at once: the yellow robot whose turn it is.
    let learners = |s: &mut Session| {
        s.robots()
            .iter()
            .filter(|r| r.id.team == Team::Yellow && r.learning)
            .count()
    };
    assert_eq!(learners(&mut s), 1, "one ASPL robot learns per phase");
    s.set_learning(Team::Yellow, false);
    assert!(!s.learning(Team::Yellow));
    assert_eq!(learners(&mut s), 0);
    assert!(!s.inspect(yellow1).unwrap().learning);
    s.set_learning(Team::Yellow, true);
    assert_eq!(learners(&mut s), 1);

    // A new game: the clock starts again; the abandoned game is not logged.
    let game = s.clock().game;
    s.new_game();
    s.run_steps(1);
    assert_eq!(s.clock().game, game + 1);
    assert_eq!(s.clock().cycle, 0);
    assert!(s.log().is_empty());
    let r = s.play_game();
    assert_eq!((r.game, r.cycles), (game + 1, 400));
    assert_eq!(s.log().len(), 1);
}

#[test]
fn every_step_is_shown_with_its_events() {
    let mut s = session(TeamKind::Aspl, TeamKind::Scripted, 300);
    let steps = 300 * s.config().steps_per_cycle;
    let (mut seen, mut kicks, mut trials, mut last) = (0u32, 0u32, 0u32, 0u64);
    let done = s.step_until(Some(steps - 1), None, |v| {
        seen += 1;
        assert_eq!(v.step, last + 1, "consecutive steps");
        last = v.step;
        kicks += v.kicks.len() as u32;
        trials += u32::from(v.trial_end.is_some());
    });
    assert_eq!((done, seen), (steps - 1, steps - 1));
    assert_eq!(s.steps(), u64::from(steps - 1));
    let stats = s.game_stats().clone();
    assert_eq!(
        kicks,
        stats.teams[Team::Blue].kicks + stats.teams[Team::Yellow].kicks
    );
    assert!(kicks > 0, "a game of 30 s has kicks");
    assert_eq!(trials, s.clock().trials, "every trial end was shown");
    // The last step ends the game.
    s.run_steps(1);
    assert_eq!(s.log().len(), 1);
    assert_eq!(
        s.log()[0].stats.teams[Team::Blue].kicks,
        stats.teams[Team::Blue].kicks
    );
}

#[test]
fn a_passed_deadline_stops_at_the_next_cycle_boundary() {
    let mut s = session(TeamKind::Aspl, TeamKind::Q, 100);
    let per_cycle = s.config().steps_per_cycle;
    let past = Instant::now();
    assert_eq!(s.step_until(None, Some(past), |_| {}), 0);
    s.run_steps(2);
    // Mid-cycle, it finishes the cycle first.
    assert_eq!(s.step_until(None, Some(past), |_| {}), per_cycle - 2);
}

#[test]
fn replacing_a_policy_and_live_changes() {
    let mut s = session(TeamKind::Aspl, TeamKind::Q, 100);
    s.play_game();
    let trained = s.policies()[Team::Blue].clone().unwrap();
    assert_eq!(trained.games_trained, 1);
    s.replace_policy(Team::Blue, None);
    assert_eq!(s.policies()[Team::Blue].as_ref().unwrap().games_trained, 0);
    s.replace_policy(Team::Blue, Some(trained.clone()));
    assert_eq!(s.policies()[Team::Blue].as_ref(), Some(&trained));
    // Live fields change the running match; h_max does not; an invalid draft is refused.
    let mut draft = s.config().clone();
    assert!(!s.update_live(&draft).unwrap());
    draft.potentials.ball = 2.0;
    draft.learning.h_max += 1;
    assert!(s.update_live(&draft).unwrap());
    assert_eq!(s.config().potentials.ball, 2.0);
    assert_ne!(s.config().learning.h_max, draft.learning.h_max);
    draft.learning.gamma = 7.0;
    assert!(s.update_live(&draft).is_err());
    assert_ne!(s.config().learning.gamma, 7.0);
}

#[test]
fn a_match_continued_between_games_plays_the_same_bits() {
    let c = common::config(3, TeamKind::Aspl, TeamKind::Q, 300, 8);
    let mut whole = Session::new(c.clone(), PerTeam::default(), Learning::run(6)).unwrap();
    let all: Vec<_> = (0..6).map(|_| whole.play_game()).collect();

    let mut first = Session::new(c.clone(), PerTeam::default(), Learning::run(6)).unwrap();
    assert!(first.between().is_some_and(|b| b.games_played == 0));
    for _ in 0..3 {
        first.play_game();
    }
    first.run_steps(1);
    assert!(first.between().is_none(), "mid-game");
    let mut first = Session::new(c.clone(), PerTeam::default(), Learning::run(6)).unwrap();
    for _ in 0..3 {
        first.play_game();
    }
    let between = first.between().unwrap();
    assert_eq!(between.games_played, 3);
    let mut rest = Session::new(c, first.policies().clone(), Learning::run(6)).unwrap();
    rest.continue_from(&between).unwrap();
    let second: Vec<_> = (0..3).map(|_| rest.play_game()).collect();
    assert_eq!(second, all[3..]);
    assert_eq!(rest.policies(), whole.policies());
}

#[test]
fn the_keeper_starts_in_goal_from_the_size_the_config_says() {
    // Robot 1's kick-off spot: in its goal from `rule.keeper_from` robots on, in the field
    // below that.
    let blue_one = |size: usize, keeper_from: usize| {
        let mut c = common::config(size, TeamKind::Aspl, TeamKind::Aspl, 10, 5);
        c.rule.keeper_from = keeper_from;
        let mut s = Session::new(c, PerTeam::default(), Learning::frozen()).unwrap();
        let half = s.pitch().half_length();
        let x = s.robots()[0].pos.x;
        (x, half)
    };
    let (x, half) = blue_one(3, 4);
    assert!(
        x > 0.15 - half,
        "3 a side, keeper from 4: in the field ({x})"
    );
    let (x, half) = blue_one(3, 3);
    assert!(x < 0.15 - half, "3 a side, keeper from 3: in goal ({x})");
    let (x, half) = blue_one(5, 4);
    assert!(x < 0.15 - half, "the default at 5 a side: in goal ({x})");
    let mut c = common::config(3, TeamKind::Aspl, TeamKind::Aspl, 10, 5);
    c.rule.keeper_from = 1;
    let e = Session::new(c, PerTeam::default(), Learning::frozen())
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("rule.keeper_from") && e.contains("at least 2"),
        "{e}"
    );
}

#[test]
fn a_stand_in_plays_a_side_while_its_tables_sit_out() {
    let mut s = session(TeamKind::Aspl, TeamKind::Q, 200);
    let fresh = s.policies().clone();
    // Yellow's side is scripted for game 0: blue learns, yellow's table is untouched.
    s.stand_in(Team::Yellow, Some(TeamKind::Scripted)).unwrap();
    assert_eq!(s.config().yellow.kind, TeamKind::Scripted);
    // Fresh tables for the side are still of its own kind.
    s.replace_policy(Team::Yellow, None);
    assert_eq!(s.policies()[Team::Yellow], fresh[Team::Yellow]);
    s.play_game();
    let after0 = s.policies().clone();
    assert_eq!(after0[Team::Yellow], fresh[Team::Yellow]);
    assert_ne!(after0[Team::Blue], fresh[Team::Blue]);
    assert_eq!(after0[Team::Blue].as_ref().unwrap().games_trained, 1);
    // Game 1 the other way round.
    s.stand_in(Team::Yellow, None).unwrap();
    s.stand_in(Team::Blue, Some(TeamKind::Random)).unwrap();
    s.play_game();
    let after1 = s.policies().clone();
    assert_eq!(after1[Team::Blue], after0[Team::Blue]);
    assert_ne!(after1[Team::Yellow], fresh[Team::Yellow]);
    assert_eq!(after1[Team::Yellow].as_ref().unwrap().games_trained, 1);
    // Only between games, and only kinds without tables.
    s.stand_in(Team::Blue, None).unwrap();
    assert_eq!(s.config().blue.kind, TeamKind::Aspl);
    let e = s.stand_in(Team::Blue, Some(TeamKind::Q)).unwrap_err();
    assert!(e.contains("scripted or random"), "{e}");
    s.run_steps(1);
    let e = s
        .stand_in(Team::Blue, Some(TeamKind::Scripted))
        .unwrap_err();
    assert!(e.contains("between games"), "{e}");
    let mut human = session(TeamKind::Human, TeamKind::Aspl, 100);
    let e = human
        .stand_in(Team::Blue, Some(TeamKind::Scripted))
        .unwrap_err();
    assert!(e.contains("from outside"), "{e}");
}

#[test]
fn training_plays_the_configs_sparring_games_with_stand_ins() {
    let mut c = common::config(2, TeamKind::Aspl, TeamKind::Q, 150, 12);
    c.sparring = Some(aspl_soccer::logic::config::Sparring {
        kind: TeamKind::Scripted,
        every: 2,
    });
    let dir = tempfile::tempdir().unwrap();
    let trained =
        aspl_soccer::run::run(&common::options(c.clone(), 4, dir.path().join("run"))).unwrap();
    // The same games by hand: game 1 yellow's side is scripted, game 3 blue's.
    let mut s = Session::new(c, PerTeam::default(), Learning::run(4)).unwrap();
    let mut by_hand = Vec::new();
    for (game, side) in [
        (0, None),
        (1, Some(Team::Yellow)),
        (2, None),
        (3, Some(Team::Blue)),
    ] {
        for team in Team::BOTH {
            let stand_in = (side == Some(team)).then_some(TeamKind::Scripted);
            s.stand_in(team, stand_in).unwrap();
        }
        let r = s.play_game();
        assert_eq!(r.game, game);
        by_hand.push(r);
    }
    assert_eq!(trained.games, by_hand);
    assert_eq!(&trained.policies, s.policies());
    let games = trained
        .policies
        .each_ref()
        .map(|p| p.as_ref().unwrap().games_trained);
    assert_eq!(games, PerTeam::new(3, 3));
}

/// One frozen decision of a blue robot: its cycle, number, level and action.
struct Decision {
    cycle: u32,
    number: u8,
    level: aspl_soccer::logic::aspl::Level,
    action: usize,
}

/// Every blue robot's decision over `cycles` cycles, leaving out each cycle a trial ended in
/// (a goal's kick-off puts back a placeholder choice that is no one's: it is not held), and
/// the number of those kick-offs.
fn blue_decisions(s: &mut Session, cycles: u32) -> (Vec<Decision>, u32) {
    let robots = s.config().team(Team::Blue).size as u8;
    let (mut decisions, mut trials, mut kick_offs) = (Vec::new(), 0, 0);
    for cycle in 0..cycles {
        s.run_cycle();
        if s.clock().trials != trials {
            trials = s.clock().trials;
            kick_offs += 1;
            continue;
        }
        for number in 1..=robots {
            let i = s
                .inspect(RobotId {
                    team: Team::Blue,
                    number,
                })
                .unwrap();
            decisions.push(Decision {
                cycle,
                number,
                level: i.level,
                action: i.action,
            });
        }
    }
    (decisions, kick_offs)
}

#[test]
fn with_a_level_backoff_untried_states_play_what_their_level_found_best() {
    use aspl_soccer::logic::aspl::{Level, NEUTRAL_ACTION, action_index};
    use aspl_soccer::logic::policy::TeamPolicy;
    let best = |level: Level| action_index(level.index() % 5, 4);
    assert!(Level::ALL.iter().all(|&l| best(l) != NEUTRAL_ACTION));
    let run = |backoff: f32| {
        let mut c = common::config(3, TeamKind::Aspl, TeamKind::Scripted, 300, 5);
        c.learning.level_backoff = backoff;
        // Each level's experience sits in one state that play never reaches (the last: every
        // part at its top, the teammate bit set, which no level keeps): `best` returned 0.9
        // there in 400 trials.
        let states = c.state.states();
        let mut p = TeamPolicy::new(TeamKind::Aspl, 3, states, &c.learning).unwrap();
        for level in Level::ALL {
            let row = (states - 1) * 8 + level.index();
            for _ in 0..400 {
                p.tables[0].update(row, best(level), 0.9, 0.01);
            }
        }
        p.tables[0].refresh_means();
        let mut s = Session::new(c, PerTeam::new(Some(p), None), Learning::frozen()).unwrap();
        let mut played = std::collections::BTreeMap::new();
        for d in blue_decisions(&mut s, 300).0 {
            *played
                .entry((d.level, d.action == best(d.level)))
                .or_insert(0) += 1;
        }
        played
    };
    // Leaning on its level, every decision is the level's best; alone, none is (every row
    // it meets is untried: the neutral action).
    let leaning = run(10.0);
    assert!(leaning.len() >= 3, "levels played: {leaning:?}");
    assert!(leaning.keys().all(|&(_, b)| b), "{leaning:?}");
    let alone = run(0.0);
    assert!(alone.len() >= 3, "levels played: {alone:?}");
    assert!(alone.keys().all(|&(_, b)| !b), "{alone:?}");
}

#[test]
fn a_levels_neutral_action_is_what_untried_states_play() {
    use aspl_soccer::logic::aspl::{Level, NEUTRAL_ACTION, action_index};
    use aspl_soccer::logic::qlearning::NeutralAction;
    // Every level gets its own neutral parameters, none of them the default (offset 2,
    // force 3): (0, 4), (1, 3), (2, 2), (3, 1), (4, 0), (0, 4), ...
    let moved: Vec<NeutralAction> = Level::ALL
        .iter()
        .enumerate()
        .map(|(i, &level)| NeutralAction {
            level,
            offset: i % 5,
            force: 4 - i % 5,
        })
        .collect();
    let expected = |level: Level| {
        let o = moved.iter().find(|o| o.level == level).unwrap();
        action_index(o.offset, o.force)
    };
    assert!(Level::ALL.iter().all(|&l| expected(l) != NEUTRAL_ACTION));
    let mut c = common::config(3, TeamKind::Aspl, TeamKind::Scripted, 300, 5);
    c.learning.neutral_actions = moved.clone();
    let mut s = Session::new(c, PerTeam::default(), Learning::frozen()).unwrap();
    // The fresh tables hold the prior on each row's own level's neutral action.
    let prior = s.config().learning.neutral_prior;
    let table = &s.policies()[Team::Blue].as_ref().unwrap().tables[0];
    for (r, level) in Level::ALL
        .iter()
        .enumerate()
        .chain([(8 * 7 + 3, &Level::DashToBall)])
    {
        let row = table.row(r);
        assert_eq!(row[expected(*level)], prior, "{level:?}");
        assert_eq!(row.iter().filter(|&&v| v != 0.0).count(), 1, "{level:?}");
    }
    // Frozen and untrained, every decision is its level's neutral action, from the first
    // cycle after the kick-off on (whose placeholder choice is no one's: it is not held).
    let mut seen = std::collections::BTreeSet::new();
    let (decisions, kick_offs) = blue_decisions(&mut s, 300);
    for d in decisions {
        assert_eq!(
            d.action,
            expected(d.level),
            "{:?}, cycle {}, robot {}",
            d.level,
            d.cycle,
            d.number
        );
        seen.insert(d.level);
    }
    assert!(
        seen.contains(&Level::Search) && seen.len() >= 3,
        "levels played: {seen:?}"
    );
    assert!(
        kick_offs >= 1,
        "no goal in 300 cycles: the kick-off went untested"
    );
}

/// `learning.greedy_count_cap` caps the trials greedy play's doubt counts: a well-tried
/// Dash-to-Ball action 0.09 above the neutral prior is played with no cap (its doubt over
/// 10,000 trials is 0.02) and loses to the neutral with a cap of 400 (doubt 0.1).
#[test]
fn a_count_cap_keeps_the_doubt_of_a_well_tried_estimate() {
    use aspl_soccer::logic::aspl::{Level, NEUTRAL_ACTION, SUBSPACE, action_index};
    use aspl_soccer::logic::policy::TeamPolicy;
    let trusted = action_index(2, 4);
    let play = |cap: u32| {
        let mut c = common::config(3, TeamKind::Aspl, TeamKind::Scripted, 400, 5);
        c.learning.greedy_count_cap = cap;
        let mut p = TeamPolicy::new(TeamKind::Aspl, 3, c.state.states(), &c.learning).unwrap();
        let prior = c.learning.neutral_prior;
        let mut values = [0.0; SUBSPACE];
        let mut counts = [0; SUBSPACE];
        values[NEUTRAL_ACTION] = prior;
        values[trusted] = prior + 0.09;
        counts[trusted] = 10_000;
        for t in &mut p.tables {
            for r in (Level::DashToBall.index()..t.rows()).step_by(8) {
                t.set_row(r, &values, &counts);
            }
        }
        let mut s = Session::new(c, PerTeam::new(Some(p), None), Learning::frozen()).unwrap();
        blue_decisions(&mut s, 400)
            .0
            .into_iter()
            .filter(|d| d.level == Level::DashToBall)
            .map(|d| d.action)
            .collect::<Vec<_>>()
    };
    for cap in [0, 10_000, 1_000_000] {
        let played = play(cap);
        assert!(played.len() > 20, "cap {cap}: {} decisions", played.len());
        assert!(
            played.iter().all(|&a| a == trusted),
            "cap {cap}: {played:?}"
        );
    }
    let capped = play(400);
    assert!(capped.len() > 20, "{} decisions", capped.len());
    assert!(capped.iter().all(|&a| a == NEUTRAL_ACTION), "{capped:?}");
    // Written only when set, and read back.
    let mut c = common::config(3, TeamKind::Aspl, TeamKind::Q, 300, 9);
    assert!(!c.to_ron().contains("greedy_count_cap"));
    c.learning.greedy_count_cap = 400;
    let back = aspl_soccer::logic::config::SimConfig::from_ron(&c.to_ron()).unwrap();
    assert_eq!(back.learning.greedy_count_cap, 400);
}

/// A 3 v 3 match of ASPL against pure Q (seed 9, 300 cycles a game), both learning, with
/// `learning` changed by `set`, after two games: its config and its teams' policies.
fn train_two_games(
    set: impl Fn(&mut LearnConfig),
) -> (
    aspl_soccer::logic::config::SimConfig,
    PerTeam<Option<aspl_soccer::logic::policy::TeamPolicy>>,
) {
    let mut c = common::config(3, TeamKind::Aspl, TeamKind::Q, 300, 9);
    set(&mut c.learning);
    let mut s = Session::new(c, PerTeam::default(), Learning::run(2)).unwrap();
    s.play_game();
    s.play_game();
    (s.config().clone(), s.policies().clone())
}

/// `q_learning` gives pure-Q teams their own learning options: a pure-Q team learns by it
/// exactly as it would by `learning` set to the same values, and an ASPL team ignores it.
#[test]
fn q_learning_gives_pure_q_its_own_learning_options() {
    // Each read at its own place: γ by the backup, the hold and β by the decision (the
    // second game plays β_end), H_max at spawn (a trial's history of choices every 5 cycles
    // outgrows 20 entries).
    let own = LearnConfig {
        gamma: 0.8,
        hold_cycles: 5,
        beta_end: 5.0,
        h_max: 20,
        ..LearnConfig::default()
    };
    let trained = |blue: TeamKind, set: &dyn Fn(&mut aspl_soccer::logic::config::SimConfig)| {
        // 600 cycles: enough goals in the second game for β to move pure Q's draws.
        let mut c = common::config(3, blue, TeamKind::Scripted, 600, 9);
        set(&mut c);
        let mut s = Session::new(c, PerTeam::default(), Learning::run(2)).unwrap();
        s.play_game();
        s.play_game();
        (
            format!("{:?}", s.log()),
            s.policies()[Team::Blue].clone().unwrap(),
        )
    };
    let by_learning = trained(TeamKind::Q, &|c| c.learning = own.clone());
    let by_q_learning = trained(TeamKind::Q, &|c| c.q_learning = Some(own.clone()));
    let plain = trained(TeamKind::Q, &|_| {});
    assert_eq!(by_q_learning, by_learning);
    assert_ne!(
        by_q_learning.1, plain.1,
        "the options change pure Q's table"
    );
    let aspl_plain = trained(TeamKind::Aspl, &|_| {});
    let aspl_q = trained(TeamKind::Aspl, &|c| c.q_learning = Some(own.clone()));
    assert_eq!(aspl_q, aspl_plain, "ASPL learns by `learning`");
    assert_ne!(
        trained(TeamKind::Aspl, &|c| c.learning = own.clone()).1,
        aspl_plain.1
    );
    // Written only when set, and read back; checked with its own name.
    let mut c = common::config(3, TeamKind::Aspl, TeamKind::Q, 300, 9);
    assert!(!c.to_ron().contains("q_learning"));
    c.q_learning = Some(own.clone());
    let back = aspl_soccer::logic::config::SimConfig::from_ron(&c.to_ron()).unwrap();
    assert_eq!(back.q_learning, Some(own));
    let e = aspl_soccer::logic::config::SimConfig::from_ron("(q_learning: Some((alpha: 2.0)))")
        .unwrap_err()
        .to_string();
    assert!(e.contains("q_learning.alpha"), "{e}");
}

#[test]
fn row_baselines_are_learned_beside_the_tables_and_kept_by_their_files() {
    use aspl_soccer::logic::policy::TeamPolicy;
    use aspl_soccer::logic::qlearning::RowBaseline;
    let (c, trained) = train_two_games(|l| l.row_baseline = RowBaseline::Trial);
    let (_, plain) = train_two_games(|_| {});
    for team in Team::BOTH {
        let p = trained[team].as_ref().unwrap();
        assert!(p.has_baselines());
        assert!(!plain[team].as_ref().unwrap().has_baselines());
        // Every update moves one entry and its row's baseline: a row's N is its entries'
        // updates, and some rows have them.
        let t = &p.tables[0];
        let mut rows = 0;
        for r in 0..t.rows() {
            let (_, n) = t.baseline(r);
            let counts: u64 = t.counts(r).iter().map(|&c| u64::from(c)).sum();
            assert_eq!(n, counts, "{team:?} row {r}");
            rows += usize::from(n > 0);
        }
        assert!(rows > 5, "{team:?}: {rows} rows with updates");
        // The file keeps them: the policy reads back the same, with a config that does not
        // ask for them too.
        let kind = c.team(team).kind;
        let json = p.to_json(&c.state);
        let mut without = c.learning.clone();
        without.row_baseline = RowBaseline::Off;
        for learning in [&c.learning, &without] {
            let back = TeamPolicy::from_json(&json, kind, 3, &c.state, learning).unwrap();
            assert_eq!(&back, p);
        }
    }
    // Learning on advantages is another learner: the same games train other tables.
    let differs = Team::BOTH.iter().any(|&team| {
        let (a, b) = (
            &trained[team].as_ref().unwrap().tables[0],
            &plain[team].as_ref().unwrap().tables[0],
        );
        (0..a.rows()).any(|r| a.row(r) != b.row(r))
    });
    assert!(differs);
}

#[test]
fn a_progress_reward_trains_other_tables_and_is_written_only_when_on() {
    let shaped_run = |l: &mut LearnConfig| l.progress_reward = 1.0;
    let (shaped_config, shaped) = train_two_games(shaped_run);
    let (plain_config, plain) = train_two_games(|_| {});
    // The paper's reading stays out of configs and manifests, so they read as before.
    assert!(!plain_config.to_ron().contains("progress_reward"));
    let text = shaped_config.to_ron();
    assert!(text.contains("progress_reward: 1.0"), "{text}");
    assert_eq!(
        aspl_soccer::logic::config::SimConfig::from_ron(&text)
            .unwrap()
            .learning
            .progress_reward,
        1.0
    );
    // The same games credit other returns, at both teams (each learns with the option).
    for team in Team::BOTH {
        let (a, b) = (
            &shaped[team].as_ref().unwrap().tables[0],
            &plain[team].as_ref().unwrap().tables[0],
        );
        assert!((0..a.rows()).any(|r| a.row(r) != b.row(r)), "{team:?}");
    }
    // Still one seed, one result.
    let (_, again) = train_two_games(shaped_run);
    assert_eq!(again, shaped);
}

/// `learning.progress_levels` and `learning.progress_window` (ABLATIONS round 39) reach the
/// backup through each history entry's level and cycle, at both kinds of learning team.
#[test]
fn a_progress_reward_confined_to_levels_and_a_window_trains_other_tables() {
    use aspl_soccer::logic::aspl::Level;
    let ball = [
        Level::KickToGoal,
        Level::KickAway,
        Level::Dribble,
        Level::Pass,
    ];
    let run = |levels: &[Level], window: u32| {
        train_two_games(|l| {
            l.progress_reward = 1.0;
            l.progress_levels = levels.to_vec();
            l.progress_window = window;
        })
    };
    let (every_config, every) = run(&[], 0);
    // Naming all eight levels is the empty list.
    assert_eq!(run(&Level::ALL, 0).1, every);
    // The ball levels alone, and a window, each credit other returns at both teams: a pure-Q
    // decision's level is its action's, an ASPL robot's its level from the rule.
    let (config, confined) = run(&ball, 0);
    let (_, windowed) = run(&[], 20);
    let (_, plain) = train_two_games(|_| {});
    for team in Team::BOTH {
        let table = |p: &PerTeam<Option<aspl_soccer::logic::policy::TeamPolicy>>| {
            p[team].as_ref().unwrap().tables[0].clone()
        };
        let differs = |a: &aspl_soccer::logic::qlearning::QTable,
                       b: &aspl_soccer::logic::qlearning::QTable| {
            (0..a.rows()).any(|r| a.row(r) != b.row(r))
        };
        let (e, c, w, p) = (
            table(&every),
            table(&confined),
            table(&windowed),
            table(&plain),
        );
        assert!(
            differs(&c, &e),
            "{team:?}: the ball levels alone = every level"
        );
        assert!(
            differs(&c, &p),
            "{team:?}: the ball levels alone = no reward"
        );
        assert!(differs(&w, &e), "{team:?}: a window of 20 cycles = none");
    }
    // The options are written only when set, and read back.
    let text = every_config.to_ron();
    assert!(!text.contains("progress_levels") && !text.contains("progress_window"));
    let text = config.to_ron();
    let back = aspl_soccer::logic::config::SimConfig::from_ron(&text).unwrap();
    assert_eq!(back.learning.progress_levels, ball.to_vec(), "{text}");
    // Still one seed, one result.
    assert_eq!(run(&ball, 0).1, confined);
}

/// Search takes a robot to the home it perceives: a field player's formation spot moved along
/// the pitch with the ball (`rule.home_follows_ball`), and the keeper's guard spot between the
/// ball and its goal, or its kick-off spot with `rule.keeper_in_goal`. (Before
/// `docs/ABLATIONS.md` round 36 the drive read the kick-off spot, so neither ever moved.)
/// Both teams are human with no robot driven: every robot plays Search.
#[test]
fn search_goes_to_the_home_the_robot_perceives() {
    // Every robot's (id, kick-off spot, position 6 s after the ball was placed at `ball`).
    let play = |ball: Vec2, set: &dyn Fn(&mut aspl_soccer::logic::aspl::RuleConfig)| {
        let mut c = common::config(5, TeamKind::Human, TeamKind::Human, 400, 5);
        set(&mut c.rule);
        let mut s = Session::new(c, PerTeam::default(), Learning::frozen()).unwrap();
        s.run_steps(1);
        let start = s.robots();
        s.place_ball(ball);
        let per_cycle = s.config().steps_per_cycle;
        s.run_steps(60 * per_cycle);
        assert!(s.ball().distance(ball) < 0.01, "no robot touched the ball");
        let end = s.robots();
        start
            .into_iter()
            .zip(end)
            .map(|(a, b)| (a.id, a.pos, b.pos))
            .collect::<Vec<_>>()
    };
    // Field players (no keeper at 5 a side here, so no defender walks into one): they shift
    // by the fraction of the ball's x (the deepest up to the limit 0.1 m off the goal line),
    // or stay put with 0.
    let ball = Vec2::new(0.4, 0.85);
    let limit = common::config(5, TeamKind::Human, TeamKind::Human, 400, 5)
        .pitch()
        .half_length()
        - 0.1;
    for follows in [0.5, 0.0] {
        for (id, from, to) in play(ball, &|r| {
            r.keeper_from = 6;
            r.home_follows_ball = follows;
        }) {
            let moved = to - from;
            let want = (from.x + follows * ball.x).clamp(-limit, limit) - from.x;
            assert!(
                (moved.x - want).abs() < 0.04 && moved.y.abs() < 0.04,
                "{id:?} moved {moved}, wanted ({want}, 0), follows {follows}"
            );
        }
    }
    // With `rule.lane_homes` every field player stands on its lane spot: the formation turned
    // about its own goal centre towards the ball and, for Blue, whose half the ball is in,
    // drawn in towards the goal (`docs/ABLATIONS.md` round 45). Off, none moved (above).
    let ball = Vec2::new(-0.45, 0.55);
    let pitch = common::config(5, TeamKind::Human, TeamKind::Human, 400, 5).pitch();
    for (id, from, to) in play(ball, &|r| {
        r.keeper_from = 6;
        r.lane_homes = true;
    }) {
        let own_goal = pitch.own_goal(id.team);
        let least = aspl_soccer::logic::aspl::DEFAULT_LANE_LEAST_SCALE;
        let want = aspl_soccer::sim::lane_spot(&pitch, own_goal, from, ball, least);
        assert!(
            to.distance(want) < 0.04,
            "{id:?} at {to}, its lane spot {want} (from {from})"
        );
        if id.team == Team::Blue {
            assert!(want.distance(from) > 0.1, "{id:?}: {from} -> {want}");
            assert!(want.distance(own_goal) < ball.distance(own_goal));
        }
    }
    // Written only when set, and read back.
    let mut c = common::config(5, TeamKind::Aspl, TeamKind::Q, 400, 5);
    assert!(!c.to_ron().contains("lane_homes") && !c.to_ron().contains("lane_least"));
    c.rule.lane_homes = true;
    c.rule.lane_least_scale = 0.7;
    let back = aspl_soccer::logic::config::SimConfig::from_ron(&c.to_ron()).unwrap();
    assert!(back.rule.lane_homes && back.rule.lane_least_scale == 0.7);
    c.rule.lane_least_scale = 0.0;
    let err = c.validate().unwrap_err().to_string();
    assert!(err.contains("rule.lane_least_scale"), "{err}");
    // The keeper leaves its kick-off spot in the goal mouth for the ball's side (the guard
    // spot is 0.073 m out of line with a ball at (0, 0.85)), or stays on it.
    for in_goal in [false, true] {
        let keepers = play(Vec2::new(0.0, 0.85), &|r| r.keeper_in_goal = in_goal)
            .into_iter()
            .filter(|(id, ..)| id.number == 1);
        for (id, from, to) in keepers {
            let stayed = (to - from).length() < 0.03;
            assert!(
                if in_goal { stayed } else { to.y > 0.05 },
                "{id:?} at {to} (from {from}), in goal {in_goal}"
            );
        }
    }
}

/// `learning.fixed_levels` knocks a level out: a loaded table's rows of it are not played (its
/// decisions are its neutral action, as an untrained team's), the other levels play their
/// tables as before, and in training it learns nothing while the others learn.
#[test]
fn a_knocked_out_level_plays_its_neutral_action_and_learns_nothing() {
    use aspl_soccer::logic::aspl::{Level, NEUTRAL_ACTION, SUBSPACE, action_index};
    use aspl_soccer::logic::policy::TeamPolicy;
    let dash = Level::DashToBall.index();
    // Every Dash-to-Ball row of this table says "straight at full force", well tried.
    let trusted = action_index(2, 4);
    let table_for = |c: &aspl_soccer::logic::config::SimConfig| {
        let mut p = TeamPolicy::new(TeamKind::Aspl, 3, c.state.states(), &c.learning).unwrap();
        let mut values = [0.0; SUBSPACE];
        let mut counts = [0; SUBSPACE];
        values[trusted] = 0.9;
        counts[trusted] = 1000;
        for t in &mut p.tables {
            for r in (dash..t.rows()).step_by(8) {
                t.set_row(r, &values, &counts);
            }
        }
        p
    };
    // The actions the three blue robots play at Dash-to-Ball and at every other level over
    // 400 frozen cycles, leaving out the cycles of a kick-off (whose placeholder is no one's).
    let play = |fixed: Vec<Level>| {
        let mut c = common::config(3, TeamKind::Aspl, TeamKind::Scripted, 400, 5);
        c.learning.fixed_levels = fixed;
        let p = table_for(&c);
        let mut s = Session::new(c, PerTeam::new(Some(p), None), Learning::frozen()).unwrap();
        let (at_dash, elsewhere): (Vec<_>, Vec<_>) = blue_decisions(&mut s, 400)
            .0
            .into_iter()
            .partition(|d| d.level == Level::DashToBall);
        let actions = |ds: Vec<Decision>| ds.into_iter().map(|d| d.action).collect::<Vec<_>>();
        (actions(at_dash), actions(elsewhere))
    };
    let (played, others) = play(Vec::new());
    assert!(played.len() > 20, "{} Dash-to-Ball decisions", played.len());
    assert!(played.iter().all(|&a| a == trusted), "{played:?}");
    assert!(others.iter().all(|&a| a == NEUTRAL_ACTION));
    let (knocked, others) = play(vec![Level::DashToBall]);
    assert!(
        knocked.len() > 20,
        "{} Dash-to-Ball decisions",
        knocked.len()
    );
    assert!(knocked.iter().all(|&a| a == NEUTRAL_ACTION), "{knocked:?}");
    assert!(others.iter().all(|&a| a == NEUTRAL_ACTION));
    // Knocking out another level leaves Dash-to-Ball's table in play.
    let (played, _) = play(vec![Level::Search, Level::KickToGoal]);
    assert!(!played.is_empty() && played.iter().all(|&a| a == trusted));

    // Training: the knocked-out levels' rows take no update; the others' do. The option is
    // written only when set, and reads back.
    let fixed = [Level::DashToBall, Level::Search];
    let (c, trained) = train_two_games(|l| l.fixed_levels = fixed.to_vec());
    let (plain_config, plain) = train_two_games(|_| {});
    assert!(!plain_config.to_ron().contains("fixed_levels"));
    let back = aspl_soccer::logic::config::SimConfig::from_ron(&c.to_ron()).unwrap();
    assert_eq!(back.learning.fixed_levels, fixed);
    let updates = |p: &TeamPolicy, level: Level| -> u64 {
        let t = &p.tables[0];
        (level.index()..t.rows())
            .step_by(8)
            .flat_map(|r| t.counts(r).iter().map(|&n| u64::from(n)))
            .sum()
    };
    let (k, p) = (
        trained[Team::Blue].as_ref().unwrap(),
        plain[Team::Blue].as_ref().unwrap(),
    );
    for level in fixed {
        assert_eq!(updates(k, level), 0, "{level:?}");
        assert!(
            updates(p, level) > 0,
            "{level:?} learns nothing in the plain run"
        );
    }
    let learned: u64 = Level::ALL
        .iter()
        .filter(|l| !fixed.contains(l))
        .map(|&l| updates(k, l))
        .sum();
    assert!(learned > 0);
    // A level named twice is an error that names it.
    let mut c = common::config(3, TeamKind::Aspl, TeamKind::Q, 300, 9);
    c.learning.fixed_levels = vec![Level::Pass, Level::Search, Level::Pass];
    let e = c.validate().unwrap_err().to_string();
    assert!(e.contains("fixed_levels") && e.contains("Pass"), "{e}");
}

/// `learning.rule_levels` has pure Q choose inside ε's level. A pure-Q table that holds
/// every level's neutral action, well tried, in every row plays, frozen, exactly the game of
/// an untrained ASPL team (which plays ε's level at its neutral parameters), decision for
/// decision; without the option the same table plays its lowest level everywhere. Learning,
/// under a rule that gives Search alone, every update lands in Search's 25 actions.
#[test]
fn rule_levels_keep_pure_q_inside_the_level_the_rule_gives() {
    use aspl_soccer::logic::aspl::{
        Condition, Level, NEUTRAL_ACTION, Rule, SUBSPACE, action_index,
    };
    use aspl_soccer::logic::policy::TeamPolicy;
    let neutral_table = |c: &aspl_soccer::logic::config::SimConfig| {
        let mut p = TeamPolicy::new(TeamKind::Q, 3, c.state.states(), &c.learning).unwrap();
        let t = &mut p.tables[0];
        let (mut values, mut counts) = (vec![0.0; t.width()], vec![0; t.width()]);
        for level in Level::ALL {
            values[level.index() * SUBSPACE + NEUTRAL_ACTION] = 0.5;
            counts[level.index() * SUBSPACE + NEUTRAL_ACTION] = 1_000;
        }
        for r in 0..t.rows() {
            t.set_row(r, &values, &counts);
        }
        p
    };
    let frozen = |blue: TeamKind, rule_levels: bool| {
        let mut c = common::config(3, blue, TeamKind::Scripted, 400, 5);
        c.learning.rule_levels = rule_levels;
        let p = (blue == TeamKind::Q).then(|| neutral_table(&c));
        let mut s = Session::new(c, PerTeam::new(p, None), Learning::frozen()).unwrap();
        let (decisions, kick_offs) = blue_decisions(&mut s, 400);
        let d: Vec<_> = decisions.iter().map(|d| (d.level, d.action)).collect();
        (d, kick_offs, s.clock().trials)
    };
    let aspl = frozen(TeamKind::Aspl, false);
    // Untrained, with the neutral fallback: the same game as the untrained ASPL team; with
    // the uniform one, another.
    let untrained = |neutral: bool| {
        let mut c = common::config(3, TeamKind::Q, TeamKind::Scripted, 400, 5);
        c.learning.rule_levels = true;
        c.learning.rule_levels_neutral = neutral;
        let mut s = Session::new(c, PerTeam::default(), Learning::frozen()).unwrap();
        let (decisions, kick_offs) = blue_decisions(&mut s, 400);
        let d: Vec<_> = decisions.iter().map(|d| (d.level, d.action)).collect();
        (d, kick_offs, s.clock().trials)
    };
    assert_eq!(untrained(true), aspl);
    assert_ne!(untrained(false).0, aspl.0);
    let levels: std::collections::BTreeSet<_> = aspl.0.iter().map(|d| d.0).collect();
    assert!(levels.len() >= 3, "levels played: {levels:?}");
    assert!(aspl.1 >= 1, "no goal in 400 cycles");
    assert_eq!(frozen(TeamKind::Q, true), aspl);
    let free = frozen(TeamKind::Q, false);
    assert!(
        free.0
            .iter()
            .all(|&d| d == (Level::KickToGoal, action_index(2, 3))),
        "{:?}",
        &free.0[..10]
    );
    // Learning: both games, every robot, Search's 25 actions only.
    let trained = |rule_levels: bool| {
        let mut c = common::config(3, TeamKind::Q, TeamKind::Scripted, 300, 9);
        c.learning.rule_levels = rule_levels;
        c.rule.rules = vec![Rule {
            when: Vec::<Condition>::new(),
            level: Level::Search,
        }];
        let mut s = Session::new(c, PerTeam::default(), Learning::run(2)).unwrap();
        s.play_game();
        s.play_game();
        let t = &s.policies()[Team::Blue].as_ref().unwrap().tables[0];
        let search = Level::Search.index() * SUBSPACE..(Level::Search.index() + 1) * SUBSPACE;
        let (mut inside, mut outside) = (0u64, 0u64);
        for r in 0..t.rows() {
            for (a, &n) in t.counts(r).iter().enumerate() {
                if search.contains(&a) {
                    inside += u64::from(n);
                } else {
                    outside += u64::from(n);
                }
            }
        }
        (inside, outside)
    };
    let (inside, outside) = trained(true);
    assert!(
        inside > 100 && outside == 0,
        "{inside} in Search, {outside} outside"
    );
    let (inside, outside) = trained(false);
    assert!(
        outside > 5 * inside,
        "{inside} in Search, {outside} outside"
    );
    // Written only when set, and read back.
    let mut c = common::config(3, TeamKind::Aspl, TeamKind::Q, 300, 9);
    assert!(!c.to_ron().contains("rule_levels"));
    c.q_learning = Some(LearnConfig {
        rule_levels: true,
        ..LearnConfig::default()
    });
    let back = aspl_soccer::logic::config::SimConfig::from_ron(&c.to_ron()).unwrap();
    assert!(back.q_learning.unwrap().rule_levels);
}
