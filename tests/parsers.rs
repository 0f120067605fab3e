//! Property tests of the parsers of outside input: the RON config with its validation and
//! the match built from it, the JSON policy file, and the gzip unpacking in front of both.
//! Arbitrary text, and mutations of the real default config and of real policy files, end
//! in an error or in a value that holds up (a match that steps, tables of the right shape),
//! never in a panic.
//!
//! Proptest's failure files are off (`failure_persistence: None`): a failing input found
//! here is turned into a plain `#[test]` at the end of this file, which reads as the input
//! itself and stays meaningful when a strategy changes, where a stored seed would not; and a
//! test run never writes into the source tree.

use std::io::Write;
use std::sync::LazyLock;

use aspl_soccer::files::text_of as file_text;
use aspl_soccer::front::EMBEDDED_POLICIES;
use aspl_soccer::logic::aspl::{
    ALL_ACTIONS, Condition, LEVELS, Level, PressMeasure, Rule, SUBSPACE,
};
use aspl_soccer::logic::config::{ConfigError, SimConfig, TeamKind};
use aspl_soccer::logic::discretize::StateEncoding;
use aspl_soccer::logic::pitch::PitchSize;
use aspl_soccer::logic::policy::TeamPolicy;
use aspl_soccer::logic::qlearning::{AsplTable, LearnConfig};
use aspl_soccer::sim::{headless_app, step};
use proptest::prelude::*;
use proptest::sample::Index;
use serde_json::{Value, json};

/// `cases` cases (or `PROPTEST_CASES`, for a longer hunt), no failure files (see the
/// module doc).
fn cases(cases: u32) -> ProptestConfig {
    let mut config = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = cases;
    }
    ProptestConfig {
        failure_persistence: None,
        ..config
    }
}

// ---------------------------------------------------------------------------------------
// Mutations of a text's bytes.

/// One edit of a byte string; positions are fractions of its current length.
#[derive(Clone, Debug)]
enum Mutation {
    /// Delete up to `len` bytes from `at`.
    Delete(Index, usize),
    /// Insert a copy of up to `len` bytes from `at` right after them.
    Duplicate(Index, usize),
    /// Replace up to `len` bytes from `at` with these.
    Replace(Index, usize, Vec<u8>),
    /// Insert these bytes at `at`.
    Insert(Index, Vec<u8>),
    /// Keep only the bytes before `at`.
    Truncate(Index),
    /// Flip one bit.
    FlipBit(Index, u8),
    /// Replace the `n`-th number of the text with this token.
    Number(Index, &'static str),
}

/// Bytes that matter to RON and JSON, and a few that do not.
fn fragment() -> impl Strategy<Value = Vec<u8>> {
    prop_oneof![
        prop::collection::vec(any::<u8>(), 0..8),
        prop::sample::select(words(
            r#"( ) [ ] { } : , " ' - . e 0 9 \ /* */ // # Some( None true null"#
        ))
        .prop_map(|s| s.as_bytes().to_vec()),
        prop::sample::select(&[" ", "\n", "\u{feff}", "\u{1F600}", "\0"][..])
            .prop_map(|s| s.as_bytes().to_vec()),
    ]
}

/// The words of `list`, split at spaces.
fn words(list: &'static str) -> Vec<&'static str> {
    list.split_whitespace().collect()
}

/// Edits of the bytes, blind to what they mean.
fn byte_mutation() -> impl Strategy<Value = Mutation> {
    let len = 0..64usize;
    prop_oneof![
        (any::<Index>(), len.clone()).prop_map(|(a, n)| Mutation::Delete(a, n)),
        (any::<Index>(), len.clone()).prop_map(|(a, n)| Mutation::Duplicate(a, n)),
        (any::<Index>(), len, fragment()).prop_map(|(a, n, b)| Mutation::Replace(a, n, b)),
        (any::<Index>(), fragment()).prop_map(|(a, b)| Mutation::Insert(a, b)),
        any::<Index>().prop_map(Mutation::Truncate),
        (any::<Index>(), 0..8u8).prop_map(|(a, b)| Mutation::FlipBit(a, b)),
    ]
}

/// Byte edits, and numbers of the text replaced with one of `numbers`.
fn mutation(numbers: Vec<&'static str>) -> impl Strategy<Value = Mutation> {
    prop_oneof![
        2 => byte_mutation(),
        1 => (any::<Index>(), prop::sample::select(numbers))
            .prop_map(|(a, t)| Mutation::Number(a, t)),
    ]
}

/// Byte ranges of the numbers in `text`: a digit or a minus sign not inside a word, and
/// what follows of digits, `.`, `e`, `E`, `+`, `-` and `_`.
fn numbers(text: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let c = text[i];
        let starts =
            c.is_ascii_digit() || c == b'-' && text.get(i + 1).is_some_and(u8::is_ascii_digit);
        let in_word = i > 0 && (text[i - 1].is_ascii_alphanumeric() || text[i - 1] == b'_');
        if starts && !in_word {
            let mut j = i + 1;
            while j < text.len() && (text[j].is_ascii_digit() || b"._eE+-".contains(&text[j])) {
                j += 1;
            }
            out.push((i, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

fn apply(bytes: &mut Vec<u8>, m: &Mutation) {
    let n = bytes.len();
    let at = |i: &Index| if n == 0 { 0 } else { i.index(n + 1) };
    match m {
        Mutation::Delete(a, len) => {
            let s = at(a);
            bytes.drain(s..(s + len).min(n));
        }
        Mutation::Duplicate(a, len) => {
            let s = at(a);
            let e = (s + len).min(n);
            let copy = bytes[s..e].to_vec();
            bytes.splice(e..e, copy);
        }
        Mutation::Replace(a, len, with) => {
            let s = at(a);
            bytes.splice(s..(s + len).min(n), with.iter().copied());
        }
        Mutation::Insert(a, with) => {
            let s = at(a);
            bytes.splice(s..s, with.iter().copied());
        }
        Mutation::Truncate(a) => bytes.truncate(at(a)),
        Mutation::FlipBit(a, bit) => {
            if n > 0 {
                bytes[a.index(n)] ^= 1 << bit;
            }
        }
        Mutation::Number(a, token) => {
            let found = numbers(bytes);
            if !found.is_empty() {
                let (s, e) = *a.get(&found);
                bytes.splice(s..e, token.bytes());
            }
        }
    }
}

fn mutated(base: &str, edits: &[Mutation]) -> String {
    let mut bytes = base.as_bytes().to_vec();
    for m in edits {
        apply(&mut bytes, m);
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

// ---------------------------------------------------------------------------------------
// The config.

/// Numbers RON may meet in a config field: edges of the ranges, out of every type's range,
/// the float specials, and RON's other spellings.
static RON_NUMBERS: LazyLock<Vec<&str>> = LazyLock::new(|| {
    words(
        "0 -0 0.0 -0.0 1 -1 -1.0 0.5 2 11 12 40 64 65 120 121 32 33 1000000 1000001 \
         1e30 -1e30 1e39 -1e39 1e-30 1e-46 3.4028235e38 340282350000000000000000000000000000001.0 \
         4294967295 4294967296 18446744073709551615 18446744073709551616 -9223372036854775809 \
         NaN inf -inf +inf nan 1e 0x10 0b101 0o7 1_000 .5 5. 99999999999999999999999999",
    )
});

static DEFAULT_RON: LazyLock<String> = LazyLock::new(|| SimConfig::default().to_ron());

/// Everything a parsed config must hold up to: it validates, it round-trips through its
/// RON, and the match it describes builds and plays a few physics steps (at most `steps`,
/// a game end and the next kick-off where the game is that short).
fn check_valid_config(cfg: &SimConfig, steps: u32) -> Result<(), TestCaseError> {
    prop_assert_eq!(cfg.validate(), Ok(()));
    let back = SimConfig::from_ron(&cfg.to_ron());
    prop_assert_eq!(back.as_ref(), Ok(cfg));
    let app = headless_app(cfg.clone());
    prop_assert!(
        app.is_ok(),
        "a validated config was refused: {:?}",
        app.err()
    );
    let mut app = app.unwrap();
    let game = cfg
        .steps_per_cycle
        .saturating_mul(cfg.cycles_per_game.saturating_add(1));
    for _ in 0..game.saturating_add(1).min(steps) {
        step(&mut app);
    }
    Ok(())
}

/// A refusal names what is wrong.
fn check_refusal(e: &ConfigError) -> Result<(), TestCaseError> {
    let text = e.to_string();
    prop_assert!(
        text.starts_with("invalid config: ") && text.len() > "invalid config: ".len()
            || text.starts_with("config field `"),
        "unhelpful error: {text}"
    );
    Ok(())
}

fn check_ron(text: &str) -> Result<(), TestCaseError> {
    match SimConfig::from_ron(text) {
        Ok(cfg) => check_valid_config(&cfg, 13),
        Err(e) => check_refusal(&e),
    }
}

/// RON-looking token soup.
fn ron_soup() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        prop::sample::select(words(
            r#"( ) [ ] { } : , seed blue yellow size kind pitch Custom length_m width_m
               goal_width_m Auto aspl q human Some None state ball_distance_edges_m learning
               gamma rules when level Search HasBall physics_hz view_range_m true " r#" 'a'
               b"x" /* */ // #![enable(implicit_some)] #![enable(unwrap_newtypes)]
               #![enable(explicit_struct_names)] SimConfig"#
        ))
        .prop_map(str::to_string),
        prop::sample::select(RON_NUMBERS.clone()).prop_map(str::to_string),
        prop::sample::select(&[" ", "\n"][..]).prop_map(str::to_string),
    ];
    prop::collection::vec(token, 0..40).prop_map(|t| t.concat())
}

proptest! {
    #![proptest_config(cases(256))]

    #[test]
    fn config_from_arbitrary_text_is_refused_or_valid(
        text in prop_oneof![
            any::<String>(),
            "[ -~\n]{0,80}",
            ron_soup(),
            (prop::sample::select(&["(", "[", "{", "Some(", "(blue:"][..]), 0..3000usize)
                .prop_map(|(open, n)| open.repeat(n)),
        ]
    ) {
        check_ron(&text)?;
    }

    #[test]
    fn config_from_mutated_default_is_refused_or_valid(
        edits in prop::collection::vec(mutation(RON_NUMBERS.clone()), 1..5)
    ) {
        check_ron(&mutated(&DEFAULT_RON, &edits))?;
    }

    #[test]
    fn config_with_wild_numbers_is_refused_or_valid(
        edits in prop::collection::vec(
            (any::<Index>(), prop::sample::select(RON_NUMBERS.clone()))
                .prop_map(|(a, t)| Mutation::Number(a, t)),
            1..4,
        )
    ) {
        check_ron(&mutated(&DEFAULT_RON, &edits))?;
    }
}

/// A value for a numeric field: the specials, the edges of the validator's ranges, and
/// ordinary and huge numbers. Integer fields get it saturated into their type.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        prop::sample::select(
            &[
                0.0, -0.0, -1.0, 1.0, 0.5, 2.0, 6.0, 10.0, 11.0, 12.0, 20.0, 32.0, 33.0, 45.0,
                64.0, 65.0, 100.0, 120.0, 121.0, 180.0, 1000.0, 1.0e4, 1.0e5, 1.0e6, 1000001.0,
                4.0e6, 1.0e-30, 1.0e30, -1.0e30,
            ][..]
        ),
        prop::sample::select(
            &[
                f32::MAX as f64,
                f32::MIN_POSITIVE as f64,
                f64::MAX,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ][..]
        ),
        -10.0..100.0f64,
        any::<f32>().prop_map(f64::from),
    ]
}

/// Sets one numeric field of a config.
type Setter = fn(&mut SimConfig, f64);

/// `(name, setter)` of the config fields `path` of type `ty`, the value saturated into it.
macro_rules! fields {
    ($($($name:ident).+ : $ty:ty),* $(,)?) => {
        &[$((
            stringify!($($name).+),
            |c: &mut SimConfig, v: f64| {
                c.$($name).+ = v as $ty;
            },
        )),*]
    };
}

/// Every numeric field of a config outside the pitch, by name.
const FIELDS: &[(&str, Setter)] = fields![
    blue.size: usize, yellow.size: usize, cycles_per_game: u32, steps_per_cycle: u32,
    physics_hz: f32, solver_iterations: usize,
    robot.force_max_n: f32, robot.linear_damping: f32, robot.kick_speed_max_mps: f32,
    robot.kick_margin_m: f32, robot.kick_cone_deg: f32, robot.kick_max_off_heading_deg: f32,
    robot.turn_rate_max: f32, robot.ball_damping: f32,
    noise.kick_direction_sd_deg: f32, noise.kick_speed_sd: f32, noise.motor_force_sd: f32,
    noise.motor_direction_sd_deg: f32,
    potentials.opponent: f32, potentials.teammate: f32, potentials.ball: f32,
    potentials.goal: f32, potentials.min_distance_m: f32,
    rule.thresholds.possession_ar_b: f32, rule.thresholds.shoot_ar_g: f32,
    rule.thresholds.shoot_zone: f32,
    rule.thresholds.press_rp_q: f32, rule.thresholds.avoid_rp_q: f32,
    rule.thresholds.defensive_zone: f32, rule.thresholds.pass_margin: f32,
    rule.home_follows_ball: f32, rule.lane_least_scale: f32, rule.keeper_from: usize,
    state.ball_bearing_sectors: u32, state.opponent_bearing_sectors: u32,
    state.pitch_bands: u32,
    learning.alpha: f32, learning.gamma: f32, learning.lambda: f32, learning.h_max: usize,
    learning.beta_start: f32, learning.beta_end: f32, learning.phase_games: u32,
    learning.greedy_pessimism: f32, learning.neutral_prior: f32, learning.hold_cycles: u32,
    referee.stuck_ball_s: f32,
    metrics.shot_zone: f32, metrics.shot_window_s: f32, metrics.pass_window_s: f32,
    metrics.pass_min_m: f32, metrics.pass_max_m: f32, metrics.pass_lane_m: f32,
    metrics.collision_gap_s: f32,
];

/// The fields that are not plain numbers: the range of view, and a custom pitch's sizes.
const OTHER_FIELDS: &[(&str, Setter)] = &[
    ("view_range_m", |c, v| c.view_range_m = Some(v as f32)),
    ("pitch.length_m", |c, v| {
        if let PitchSize::Custom { length_m, .. } = &mut c.pitch {
            *length_m = v as f32;
        }
    }),
    ("pitch.width_m", |c, v| {
        if let PitchSize::Custom { width_m, .. } = &mut c.pitch {
            *width_m = v as f32;
        }
    }),
    ("pitch.goal_width_m", |c, v| {
        if let PitchSize::Custom { goal_width_m, .. } = &mut c.pitch {
            *goal_width_m = v as f32;
        }
    }),
];

fn kind() -> impl Strategy<Value = TeamKind> {
    prop::sample::select(&TeamKind::ALL[..])
}

fn aspl_table() -> impl Strategy<Value = AsplTable> {
    prop::sample::select(
        &[
            AsplTable::PerRobot,
            AsplTable::Shared,
            AsplTable::SharedAllHistories,
        ][..],
    )
}

/// State-encoding distance edges: ascending positive ones (valid up to 16 of them), or
/// anything.
fn edges() -> impl Strategy<Value = Vec<f32>> {
    prop_oneof![
        prop::collection::vec(1.0e-6..10.0f32, 0..20).prop_map(|mut e| {
            e.sort_by(f32::total_cmp);
            e.dedup();
            e
        }),
        prop::collection::vec(wild().prop_map(|v| v as f32), 0..20),
    ]
}

fn rules() -> impl Strategy<Value = Vec<Rule>> {
    let condition = prop::sample::select(
        &[
            Condition::HasBall,
            Condition::NoBall,
            Condition::NearGoal,
            Condition::Pressed,
            Condition::NotPressed,
            Condition::BallInDefensiveZone,
            Condition::BallInAttackingHalf,
            Condition::TeammateLessPressed,
            Condition::NearestToBall,
            Condition::OpponentVeryClose,
            Condition::IsKeeper,
            Condition::NotKeeper,
            Condition::BestSupport,
        ][..],
    );
    let rule = (
        prop::collection::vec(condition, 0..4),
        prop::sample::select(&Level::ALL[..]),
    )
        .prop_map(|(when, level)| Rule { when, level });
    prop::collection::vec(rule, 0..8)
}

/// Configs of small matches (team sizes mostly 1 to 3, games of 1 to 3 cycles) with any
/// kinds, pitch, switches and rule list, a few numeric fields set to wild values, and at
/// times wild state-encoding edges.
fn wild_config() -> impl Strategy<Value = SimConfig> {
    let size = prop_oneof![6 => 1..=3usize, 1 => 0..=40usize];
    let pitch = prop_oneof![
        Just(PitchSize::Auto),
        Just(PitchSize::Small),
        Just(PitchSize::Middle),
        Just(PitchSize::Large),
        (
            prop_oneof![3 => 0.5..20.0f64, 1 => wild()],
            prop_oneof![3 => 0.5..20.0f64, 1 => wild()],
            prop_oneof![3 => 0.1..0.3f64, 1 => wild()],
        )
            .prop_map(|(l, w, g)| PitchSize::Custom {
                length_m: l as f32,
                width_m: w as f32,
                goal_width_m: g as f32,
            }),
    ];
    let teams = (
        any::<u64>(),
        kind(),
        size.clone(),
        kind(),
        size,
        pitch,
        1..=3u32,
    );
    let switches = (
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
        any::<bool>(),
        prop::sample::select(&[PressMeasure::Sum, PressMeasure::Nearest][..]),
        aspl_table(),
        any::<bool>(),
    );
    let structure = (
        prop::option::weighted(0.2, rules()),
        prop::option::weighted(0.2, edges()),
        prop::option::weighted(0.2, edges()),
        prop::option::weighted(0.2, any::<[[bool; 6]; 8]>()),
    );
    let all_fields: Vec<(&str, Setter)> = [FIELDS, OTHER_FIELDS].concat();
    let perturb = prop::collection::vec((prop::sample::select(all_fields), wild()), 0..4);
    (teams, switches, structure, perturb).prop_map(
        |(
            (seed, blue, blue_size, yellow, yellow_size, pitch, cycles),
            (keeper, per_level, mate_bit, fresh_v, first_visit, press, table, view_all),
            (rules, ball_edges, opp_edges, parts),
            perturb,
        )| {
            let mut c = SimConfig {
                seed,
                pitch,
                cycles_per_game: cycles,
                ..SimConfig::default()
            };
            c.blue.kind = blue;
            c.blue.size = blue_size;
            c.yellow.kind = yellow;
            c.yellow.size = yellow_size;
            c.rule.keeper = keeper;
            c.rule.press = press;
            c.state.per_level = per_level;
            c.state.teammate_nearer_bit = mate_bit;
            c.learning.fresh_v = fresh_v;
            c.learning.first_visit = first_visit;
            c.learning.aspl_table = table;
            c.learning.phase_games = 1;
            c.learning.hold_cycles = 2;
            if view_all {
                c.view_range_m = None;
            }
            if let Some(r) = rules {
                c.rule.rules = r;
            }
            if let Some(e) = ball_edges {
                c.state.ball_distance_edges_m = e;
            }
            if let Some(e) = opp_edges {
                c.state.opponent_distance_edges_m = e;
            }
            if let Some(p) = parts {
                c.state.level_parts = p;
            }
            for ((_, set), v) in perturb {
                set(&mut c, v);
            }
            c
        },
    )
}

proptest! {
    #![proptest_config(cases(256))]

    #[test]
    fn wild_configs_are_refused_or_play(cfg in wild_config()) {
        match cfg.validate() {
            Ok(()) => check_valid_config(&cfg, 40)?,
            Err(e) => {
                check_refusal(&e)?;
                prop_assert_eq!(headless_app(cfg).err(), Some(e));
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// The policy file.

/// A learning team's policy with a few rows learned in every table.
fn learned(kind: TeamKind, size: usize, table: AsplTable) -> (TeamPolicy, LearnConfig) {
    let learning = LearnConfig {
        aspl_table: table,
        ..LearnConfig::default()
    };
    let enc = StateEncoding::default();
    let mut p = TeamPolicy::new(kind, size, enc.states(), &learning).expect("a learning kind");
    for (i, t) in p.tables.iter_mut().enumerate() {
        for k in 0..4 {
            let r = (i * 977 + k * 131) % t.rows();
            t.update(r, (i + k) % t.width(), 0.25 * k as f32 - 0.3, 0.5);
        }
        t.update(t.rows() - 1, t.width() - 1, 1.0, 1.0);
    }
    p.games_trained = 12;
    (p, learning)
}

/// Real policy files: the team config they were made for and their JSON.
struct Fixture {
    kind: TeamKind,
    size: usize,
    learning: LearnConfig,
    json: String,
}

static FIXTURES: LazyLock<Vec<Fixture>> = LazyLock::new(|| {
    [
        (TeamKind::Aspl, 3, AsplTable::PerRobot),
        (TeamKind::Aspl, 2, AsplTable::SharedAllHistories),
        (TeamKind::Q, 5, AsplTable::SharedAllHistories),
    ]
    .into_iter()
    .map(|(kind, size, table)| {
        let (p, learning) = learned(kind, size, table);
        Fixture {
            kind,
            size,
            json: p.to_json(&StateEncoding::default()),
            learning,
        }
    })
    .collect()
});

/// The team a policy is loaded for: any kind and size, the default encoding or one of a
/// few others, any table sharing.
#[derive(Clone, Debug)]
struct Team {
    kind: TeamKind,
    size: usize,
    encoding: StateEncoding,
    learning: LearnConfig,
}

fn team() -> impl Strategy<Value = Team> {
    let encodings = vec![
        StateEncoding::default(),
        StateEncoding {
            pitch_bands: 4,
            ..StateEncoding::default()
        },
        StateEncoding {
            per_level: false,
            ..StateEncoding::default()
        },
        StateEncoding {
            ball_distance_edges_m: vec![0.5],
            opponent_distance_edges_m: vec![],
            teammate_nearer_bit: false,
            ..StateEncoding::default()
        },
    ];
    (
        kind(),
        0..=12usize,
        prop::sample::select(encodings),
        aspl_table(),
        prop::sample::select(&[0.0f32, 0.1, -1.0, 1.0][..]),
    )
        .prop_map(|(kind, size, encoding, table, prior)| Team {
            kind,
            size,
            encoding,
            learning: LearnConfig {
                aspl_table: table,
                neutral_prior: prior,
                ..LearnConfig::default()
            },
        })
}

impl Fixture {
    /// The team the file was made for.
    fn team(&self) -> Team {
        Team {
            kind: self.kind,
            size: self.size,
            encoding: StateEncoding::default(),
            learning: self.learning.clone(),
        }
    }
}

/// The team of a fixture, or at times any other team.
fn team_for(f: &Fixture) -> impl Strategy<Value = Team> + use<> {
    prop_oneof![2 => Just(f.team()), 1 => team()]
}

/// Loads `text` for `team`: an error, or tables of the shape the team needs.
fn check_policy(text: &str, team: &Team) -> Result<(), TestCaseError> {
    let Ok(p) = TeamPolicy::from_json(text, team.kind, team.size, &team.encoding, &team.learning)
    else {
        return Ok(());
    };
    let states = team.encoding.states();
    prop_assert_eq!(p.kind, team.kind);
    prop_assert_eq!(p.states, states);
    let (tables, rows, width) = match team.kind {
        TeamKind::Aspl => {
            prop_assert_eq!(p.team_size, team.size);
            let shared = team.learning.aspl_table.is_shared();
            (
                if shared { 1 } else { team.size },
                states * LEVELS,
                SUBSPACE,
            )
        }
        TeamKind::Q => (1, states, ALL_ACTIONS),
        other => return Err(TestCaseError::fail(format!("a {other} team got a policy"))),
    };
    prop_assert_eq!(p.tables.len(), tables);
    for t in &p.tables {
        prop_assert_eq!((t.rows(), t.width()), (rows, width));
        for (r, values) in t.visited_rows() {
            prop_assert!(values.iter().all(|v| v.is_finite()), "row {} not finite", r);
        }
    }
    Ok(())
}

/// JSON numbers a policy file may meet: out of range for every field, the sizes of the
/// tables, the specials JSON has no spelling for, and non-numbers.
static JSON_NUMBERS: LazyLock<Vec<&str>> = LazyLock::new(|| {
    words(
        r#"0 -0 -1 1 2 3 5 8 25 200 2879 2880 23039 23040 1.5 1e999 -1e999 1e-999 3.5e38
           4294967295 4294967296 18446744073709551615 18446744073709551616 NaN Infinity null
           true "7" [] {} [0]"#,
    )
});

fn fixture() -> impl Strategy<Value = usize> {
    0..FIXTURES.len()
}

proptest! {
    #![proptest_config(cases(256))]

    #[test]
    fn policy_from_arbitrary_text_is_refused(
        text in prop_oneof![
            any::<String>(),
            prop::collection::vec(any::<u8>(), 0..200)
                .prop_map(|b| String::from_utf8_lossy(&b).into_owned()),
            (prop::sample::select(&["[", "{\"a\":", "{\"format\":["][..]), 0..3000usize)
                .prop_map(|(open, n)| open.repeat(n)),
        ],
        team in team(),
    ) {
        check_policy(&text, &team)?;
    }

    #[test]
    fn policy_from_mutated_file_is_refused_or_fits(
        (f, team) in fixture().prop_flat_map(|i| (Just(i), team_for(&FIXTURES[i]))),
        edits in prop::collection::vec(mutation(JSON_NUMBERS.clone()), 1..5),
    ) {
        check_policy(&mutated(&FIXTURES[f].json, &edits), &team)?;
    }
}

/// One step down a JSON tree.
#[derive(Clone, Debug)]
enum Key {
    Field(String),
    Item(usize),
}

/// The paths of every node of `v` below the root, parents first.
fn paths(v: &Value, prefix: &mut Vec<Key>, out: &mut Vec<Vec<Key>>) {
    let children: Vec<(Key, &Value)> = match v {
        Value::Object(m) => m.iter().map(|(k, c)| (Key::Field(k.clone()), c)).collect(),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .map(|(i, c)| (Key::Item(i), c))
            .collect(),
        _ => return,
    };
    for (k, c) in children {
        prefix.push(k);
        out.push(prefix.clone());
        paths(c, prefix, out);
        prefix.pop();
    }
}

fn node<'a>(v: &'a mut Value, path: &[Key]) -> Option<&'a mut Value> {
    path.iter().try_fold(v, |v, k| match k {
        Key::Field(f) => v.get_mut(f),
        Key::Item(i) => v.get_mut(*i),
    })
}

/// An edit of one node of a policy file's JSON tree.
#[derive(Clone, Debug)]
enum FieldEdit {
    /// Replace the node with this value.
    Set(Index, Value),
    /// Remove the node from its object or array.
    Remove(Index),
    /// Replace one of the top-level fields or the encoding's fields.
    SetHeader(Index, Value),
    /// Add a field no policy has.
    Unknown,
}

/// JSON values for a field: numbers in and out of every range, the kinds, and values of
/// the wrong type or shape.
fn json_value() -> impl Strategy<Value = Value> {
    prop_oneof![
        4 => (0..=12u32).prop_map(Value::from),
        4 => prop::sample::select(
            JSON_NUMBERS
                .iter()
                .filter_map(|t| serde_json::from_str(t).ok())
                .collect::<Vec<Value>>()
        ),
        1 => prop::sample::select(words("aspl q scripted random human Aspl aspl-soccer-policy"))
        .prop_map(Value::from),
        1 => Just(Value::from("")),
        1 => any::<i64>().prop_map(Value::from),
        1 => any::<bool>().prop_map(Value::from),
        1 => Just(json!([[]])),
        1 => Just(json!([[[0, [], []]]])),
        1 => Just(json!([[[0, vec![0.5; SUBSPACE], vec![1; SUBSPACE]]]])),
        1 => Just(json!([
            [[23039, vec![0.5; SUBSPACE], vec![1; SUBSPACE]]],
            []
        ])),
        1 => Just(json!([[[
            2879,
            vec![0.5; ALL_ACTIONS],
            vec![1; ALL_ACTIONS]
        ]]])),
        1 => Just(json!([0.1, 0.2])),
        1 => Just(json!(vec![vec![true; 6]; 8])),
    ]
}

fn field_edit() -> impl Strategy<Value = FieldEdit> {
    prop_oneof![
        2 => (any::<Index>(), json_value()).prop_map(|(i, v)| FieldEdit::Set(i, v)),
        1 => any::<Index>().prop_map(FieldEdit::Remove),
        4 => (any::<Index>(), json_value()).prop_map(|(i, v)| FieldEdit::SetHeader(i, v)),
        1 => Just(FieldEdit::Unknown),
    ]
}

fn edit_fields(v: &mut Value, edits: &[FieldEdit]) {
    for e in edits {
        let mut all = Vec::new();
        paths(v, &mut Vec::new(), &mut all);
        let headers: Vec<Vec<Key>> = all
            .iter()
            .filter(|p| p.len() == 1 || matches!(&p[..], [Key::Field(f), _] if f == "encoding"))
            .cloned()
            .collect();
        match e {
            FieldEdit::Set(i, new) | FieldEdit::SetHeader(i, new) => {
                let pool: &[Vec<Key>] = if matches!(e, FieldEdit::Set(..)) {
                    &all
                } else {
                    &headers
                };
                if let Some(n) = (!pool.is_empty())
                    .then(|| node(v, i.get(pool).as_slice()))
                    .flatten()
                {
                    *n = new.clone();
                }
            }
            FieldEdit::Remove(i) if !all.is_empty() => {
                let path = i.get(&all);
                let (last, parent) = path.split_last().expect("paths are not empty");
                match (node(v, parent), last) {
                    (Some(Value::Object(m)), Key::Field(f)) => {
                        m.remove(f);
                    }
                    (Some(Value::Array(a)), Key::Item(i)) => {
                        a.remove(*i);
                    }
                    _ => {}
                }
            }
            FieldEdit::Remove(_) => {}
            FieldEdit::Unknown => {
                if let Value::Object(m) = v {
                    m.insert("extra".into(), json!(1));
                }
            }
        }
    }
}

/// The team a file says it was made for: its kind and size (where they are valid and not
/// above 12, else the fixture's) and, unless `table` is given, the table sharing its
/// `shared_table` says. A mutated file so gets past the checks against the config to
/// what lies behind them.
fn claimed_team(v: &Value, f: &Fixture, table: Option<AsplTable>) -> Team {
    let mut team = f.team();
    if let Some(kind) = v
        .get("kind")
        .and_then(|k| serde_json::from_value(k.clone()).ok())
    {
        team.kind = kind;
    }
    if let Some(size) = v
        .get("team_size")
        .and_then(Value::as_u64)
        .filter(|&s| s <= 12)
    {
        team.size = size as usize;
    }
    team.learning.aspl_table = table.unwrap_or(if v["shared_table"] == Value::Bool(true) {
        AsplTable::SharedAllHistories
    } else {
        AsplTable::PerRobot
    });
    team
}

proptest! {
    #![proptest_config(cases(256))]

    #[test]
    fn policy_with_mutated_fields_is_refused_or_fits(
        f in fixture(),
        edits in prop::collection::vec(field_edit(), 1..4),
        table in prop::option::weighted(0.25, aspl_table()),
        other in prop::option::weighted(0.25, team()),
    ) {
        let f = &FIXTURES[f];
        let mut v: Value = serde_json::from_str(&f.json).expect("a fixture is JSON");
        edit_fields(&mut v, &edits);
        let team = other.unwrap_or_else(|| claimed_team(&v, f, table));
        check_policy(&v.to_string(), &team)?;
    }
}

/// The scalar fields of a policy file's header.
static HEADER: LazyLock<Vec<&str>> = LazyLock::new(|| {
    words("format version kind team_size shared_table states rows_per_state actions games_trained")
});

/// Values for a header field: mostly small counts, and the edges of JSON_NUMBERS.
fn header_value() -> impl Strategy<Value = Value> {
    prop_oneof![
        2 => (0..=3u32).prop_map(Value::from),
        1 => (0..=12u32).prop_map(Value::from),
        1 => json_value(),
    ]
}

proptest! {
    #![proptest_config(cases(256))]

    /// A file whose header claims another team, loaded for the team it claims (its kind,
    /// size and table sharing): what the checks against the config let through must load.
    #[test]
    fn policy_with_edited_header_is_refused_or_fits(
        f in fixture(),
        edits in prop::collection::vec(
            (prop::sample::select(HEADER.clone()), header_value()),
            1..3,
        ),
    ) {
        let f = &FIXTURES[f];
        let mut v: Value = serde_json::from_str(&f.json).expect("a fixture is JSON");
        for (key, value) in edits {
            v[key] = value;
        }
        let team = claimed_team(&v, f, None);
        check_policy(&v.to_string(), &team)?;
    }
}

fn gzip(text: &str) -> Vec<u8> {
    let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
    e.write_all(text.as_bytes()).expect("in memory");
    e.finish().expect("in memory")
}

/// Gzipped policy files: the fixtures and the embedded trained blue policy (the small one
/// of the two), each with the team it fits.
static GZIPPED: LazyLock<Vec<(Vec<u8>, Team)>> = LazyLock::new(|| {
    let mut out: Vec<_> = FIXTURES.iter().map(|f| (gzip(&f.json), f.team())).collect();
    let c = SimConfig::default();
    out.push((
        EMBEDDED_POLICIES[0].to_vec(),
        Team {
            kind: c.blue.kind,
            size: c.blue.size,
            encoding: c.state.clone(),
            learning: c.learning.clone(),
        },
    ));
    out
});

proptest! {
    #![proptest_config(cases(256))]

    #[test]
    fn gzip_from_mutated_bytes_is_refused_or_text(
        g in 0..GZIPPED.len(),
        edits in prop::collection::vec(byte_mutation(), 1..4),
        tail in prop::option::weighted(0.1, prop::collection::vec(any::<u8>(), 0..64)),
    ) {
        let (bytes, team) = &GZIPPED[g];
        let mut bytes = bytes.clone();
        if let Some(t) = tail {
            // A random body behind a gzip magic number.
            bytes.truncate(2);
            bytes.extend(t);
        }
        for m in &edits {
            apply(&mut bytes, m);
        }
        if let Ok(text) = file_text(&bytes) {
            check_policy(&text, team)?;
        }
    }
}

// ---------------------------------------------------------------------------------------
// The unmutated inputs, which the properties above rely on being accepted.

#[test]
fn the_unmutated_inputs_are_accepted() {
    let cfg = SimConfig::from_ron(&DEFAULT_RON).expect("the default config parses");
    assert_eq!(cfg, SimConfig::default());
    for (bytes, team) in GZIPPED.iter() {
        let text = file_text(bytes).expect("a gzipped policy unpacks");
        TeamPolicy::from_json(&text, team.kind, team.size, &team.encoding, &team.learning)
            .expect("a policy loads for its own team");
    }
    assert_eq!(numbers(b"(a: 1, b_2: -3.5e-2, c: [0x1f])").len(), 3);
}

// ---------------------------------------------------------------------------------------
// What the properties found, as plain regression tests.

/// `policy_with_edited_header_is_refused_or_fits`: an ASPL file claiming `"team_size": 0`,
/// loaded for a team of 0 robots with a table per robot, indexed the first of no tables
/// (`index out of bounds` in `TeamPolicy::from_json`).
#[test]
fn an_aspl_policy_for_no_robots_is_refused() {
    let enc = StateEncoding::default();
    let learning = LearnConfig {
        aspl_table: AsplTable::PerRobot,
        ..LearnConfig::default()
    };
    let json = TeamPolicy::new(TeamKind::Aspl, 3, enc.states(), &learning)
        .expect("ASPL learns")
        .to_json(&enc)
        .replace("\"team_size\":3", "\"team_size\":0");
    assert!(json.contains("\"team_size\":0"));
    let e = TeamPolicy::from_json(&json, TeamKind::Aspl, 0, &enc, &learning).unwrap_err();
    assert!(e.to_string().contains("team_size is 0"), "{e}");
}
