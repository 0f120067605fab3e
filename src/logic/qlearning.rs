//! Q-learning inside the subspace (SPEC section 5; paper section 2.2, equations 2 to 6).
//!
//! A [`QTable`] is a dense matrix of rows of Q-values. For an ASPL robot a row is a
//! (state, level) pair with the 25 actions of that level's subspace; for the pure-Q baseline a
//! row is a state with all 200 actions. A row is *visited* once an update has touched it:
//! unvisited rows are what "the table has no entry for this state" means.
//!
//! Each learning robot keeps a [`History`] of at most `H_max` entries
//! `(i(p,t), u(p,t), v(i(p,t)))` with `v(i) = max_k Q(i, u_k)` taken when the entry was made
//! (equation 3). At the end of a trial, with reward `R(t_e)` (+1 own goal scored, −1 conceded,
//! 0 time out), [`backup`] walks the list backwards:
//!
//! ```text
//! Q_new(t_e) = R(t_e)                                                  (4)
//! Q_new(t)   = γ (λ · Q_new(t+1) + (1 − λ) · v(i(t+1)))                (5)
//! Q(i(t), u(t)) ← Q(i(t), u(t)) + α (Q_new(t) − Q(i(t), u(t)))
//! ```
//!
//! (α = 1 is the paper's plain assignment.) Actions are drawn from the Boltzmann–Gibbs
//! distribution (equation 6) with inverse temperature β = 1/T:
//!
//! ```text
//! P(u) = exp(β Q(x,u)) / Σ_u' exp(β Q(x,u'))                             (6)
//! ```
//!
//! computed as `exp(β (Q − max Q))` so large Q never overflows. The paper's "T increases
//! linearly from 0 to 60" is read as β rising linearly from 0 (uniform) to 60 (nearly greedy)
//! over the training run ([`beta_at`]).

use std::collections::VecDeque;

use bevy::math::ops;
use serde::{Deserialize, Serialize};

use super::aspl::{DIRECTIONS, FORCES, LEVELS, Level, NEUTRAL_ACTION, action_index};

/// A level's neutral parameters in place of the default (offset 0, force ¾ F_max): what an
/// ASPL robot plays in a state its table has not tried, and where the neutral prior sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NeutralAction {
    /// The level whose neutral parameters change.
    pub level: Level,
    /// Index into DP, 0 to 4: offsets −π/2, −π/4, 0, π/4, π/2.
    pub offset: usize,
    /// Index into FP, 0 to 4: forces 0, ¼, ½, ¾ and 1 of F_max.
    pub force: usize,
}

/// Whose experience an ASPL team's tables hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum AsplTable {
    /// One table per robot, updated only from that robot's own history while it learns
    /// (SPEC section 5).
    PerRobot,
    /// One table for the team, read by every robot and updated from the learning robot's
    /// history only.
    Shared,
    /// One table for the team, updated from every robot's history: the learner explores
    /// (Boltzmann), its teammates play greedily, and all of their trials feed the table.
    SharedAllHistories,
}

impl AsplTable {
    /// Whether the team shares one table.
    pub fn is_shared(self) -> bool {
        self != AsplTable::PerRobot
    }
}

/// The learning hyper-parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LearnConfig {
    /// α, the learning rate in (0, 1]; 1 is the paper's plain assignment. An entry's first
    /// updates use `1/n` while that is larger (see [`QTable`]).
    pub alpha: f32,
    /// γ, the discount factor per decision cycle, in (0, 1).
    pub gamma: f32,
    /// λ, the weight of the learner's own future return against the stored v (paper: 0.9).
    pub lambda: f32,
    /// H_max, the longest history list (paper: 100).
    pub h_max: usize,
    /// β at the start of the run (0: uniform choice).
    pub beta_start: f32,
    /// β at the end of the run (paper: 60).
    pub beta_end: f32,
    /// N, the games each ASPL robot learns for before the next one takes over (SPEC 6).
    pub phase_games: u32,
    /// How much the greedy choice (teammates outside their phase, evaluation) distrusts
    /// rarely tried actions: an action tried n times is ranked by `Q − pessimism / √n` (n at
    /// most `greedy_count_cap` when that is set). 0 is the plain argmax over the tried actions.
    pub greedy_pessimism: f32,
    /// The most trials the greedy choice's doubt counts: an action tried n times is ranked
    /// by `Q − greedy_pessimism / √min(n, cap)`. 0: no cap (`√n`). With the step
    /// `max(α, 1/n)` an estimate is an average of about its last `(2 − α)/α` returns (399 at
    /// α = 0.005), so its noise stops shrinking there, and an uncapped doubt treats an entry
    /// updated 70,000 times as exact (ABLATIONS round 40).
    #[serde(skip_serializing_if = "crate::logic::config::is_zero")]
    pub greedy_count_cap: u32,
    /// Starting value of every ASPL row's neutral action (offset 0, force 3/4 F_max), 0 for
    /// the paper's all-zero start. A tried action must beat it to be played greedily, and
    /// the Boltzmann choice leans on it until the neutral action's own first update.
    pub neutral_prior: f32,
    /// Use each row's current max for v(i(t+1)) in the backup instead of the value stored in
    /// the history (false: the paper's equation 3 reading). See [`backup`].
    pub fresh_v: bool,
    /// A chosen action is held for up to this many decision cycles while the situation it
    /// was chosen in lasts: an ASPL robot's level, a pure-Q robot's state (1: a new choice
    /// every cycle, as in the paper). Each choice is one history entry.
    pub hold_cycles: u32,
    /// Whose experience an ASPL team's tables hold.
    pub aspl_table: AsplTable,
    /// Update each (row, action) at most once per backup, at its earliest entry in the
    /// history (first-visit Monte Carlo), instead of at every entry. A robot that holds one
    /// state and action for many cycles otherwise makes dozens of updates from one trial's
    /// single outcome, so with a constant α an entry's value is little more than the outcome
    /// of the last trial that touched it.
    pub first_visit: bool,
    /// Levels whose neutral parameters differ from offset 0, force ¾ F_max (SPEC 6); empty
    /// is the specification's reading. Used to measure what a level's subspace can move.
    pub neutral_actions: Vec<NeutralAction>,
    /// Levels an ASPL robot always plays at their neutral parameters, learner or not, and
    /// never learns: a level knocked out. Their decisions draw nothing and enter no history,
    /// so a trial's backup steps from the decision before one to the decision after it, and
    /// their rows keep what they hold (a loaded policy's rows of these levels are kept and
    /// saved, but not played). Empty is the method: every level learns. It exists to measure
    /// what each level's learning adds (ABLATIONS round 38).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub fixed_levels: Vec<Level>,
    /// How an ASPL row leans on its level's experience in other states: k pseudo-trials. An
    /// action tried n times in this row is valued `w·Q + (1 − w)·Q̄` with `w = n / (n + k)`,
    /// where Q̄ is the count-weighted mean of that action over every tried row of the level
    /// (and its greedy score blends `Q − p/√n` with `Q̄ − p/√N` the same way, N the level's
    /// trials of it). 0 is the paper's reading: each row stands alone. See [`LevelMeans`].
    pub level_backoff: f32,
    /// Whether each row learns a baseline beside its actions' values, and when it moves
    /// ([`RowBaseline`]). Off is the paper's table.
    #[serde(skip_serializing_if = "crate::logic::config::is_zero")]
    pub row_baseline: RowBaseline,
    /// Weight of a per-decision reward for the ball's progress: each entry of a history also
    /// earns `w · (p(t+1) − p(t))`, where p is the ball's [`ball_progress`] when an entry was
    /// made (0 at the own goal, 1 at the opponents'), so a decision is credited with how far
    /// the ball moved towards the opponents' goal until the next decision. 0 is the paper's
    /// rewards, ±1 at a trial's end only; not 0 changes equation 5 and is a diagnostic
    /// reading (ABLATIONS round 35), not the method.
    ///
    /// [`ball_progress`]: crate::logic::field::ball_progress
    #[serde(skip_serializing_if = "crate::logic::config::is_zero")]
    pub progress_reward: f32,
    /// The levels whose decisions earn `progress_reward` (a pure-Q decision's level is its
    /// action's). Empty: every level (round 35's reading). A diagnostic reading, like the
    /// reward itself (ABLATIONS round 39).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub progress_levels: Vec<Level>,
    /// How long the ball's progress is measured after a decision, in decision cycles. 0:
    /// until the robot's next decision (round 35's reading). W > 0: until the robot's first
    /// later decision made at least W cycles after it, or its last decision of the trial if
    /// none is, so a kick is credited with where the ball went over about W cycles, not with
    /// its first 100 ms.
    #[serde(skip_serializing_if = "crate::logic::config::is_zero")]
    pub progress_window: u32,
    /// A pure-Q team takes its level from ε, as an ASPL team does, and chooses only among
    /// that level's 25 actions of its row: its state stays the whole state, its table the
    /// team's one table of 200 actions, every robot still learns at once, and v (equation 3)
    /// is the max over the level's 25. Where the level's actions are all untried, greedy
    /// play draws one of them uniformly. false is the paper's baseline (all 200 actions). A
    /// diagnostic reading, not the method: it separates what pure Q's own choice of level is
    /// worth from what its way of learning is (ABLATIONS round 44). ASPL teams ignore it.
    #[serde(skip_serializing_if = "crate::logic::config::is_zero")]
    pub rule_levels: bool,
    /// With `rule_levels`: where the level's actions are all untried, greedy play takes the
    /// level's neutral parameters (`neutral_actions`, as an ASPL robot does) instead of a
    /// uniform draw, so the untrained team plays exactly an untrained ASPL team's game.
    /// Learning still draws by Boltzmann over the level's 25. ABLATIONS round 44.
    #[serde(skip_serializing_if = "crate::logic::config::is_zero")]
    pub rule_levels_neutral: bool,
}

/// `learning.row_baseline`: each row learns a baseline b, the running average of every
/// return its entries were moved towards (step `max(α, 1/N)`, N the row's updates), and each
/// entry its action's return *minus the baseline*: an advantage A, so the row's value of an
/// action is `b + A`. Every choice ranks the actions of one row, so it reads the A alone; v
/// (equation 3) is `b + max A`.
///
/// Why: with a constant α an entry follows its last few hundred returns. While the team's
/// form (and the co-learning opponent's) changes, an action played every trial is measured
/// on today's games and one played rarely keeps the returns of older ones, so the two
/// estimates differ by when they were measured as much as by what the actions do (ABLATIONS
/// round 33). A return minus the row's contemporaneous baseline compares each action with
/// what the row was getting at the same time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum RowBaseline {
    /// No baseline: each entry is the average of its own returns (the paper's table).
    #[default]
    Off,
    /// The baseline as the robot's backup of the trial began: every update of a backup
    /// compares its return with b as it stood then, and b takes the backup's returns when it
    /// ends. Robots that share a table back up one after another at a trial's end, so a later
    /// robot's b already holds the earlier robots' returns of the same trial. A row b has
    /// never taken a return for has nothing to compare with, and its entries learn 0 (an
    /// update that counts, so it pulls an entry's early average towards 0).
    Trial,
    /// The baseline moves with every update, inside a backup too: an update compares its
    /// return with b as the walk back through the history has left it (round 34's arm 2).
    /// The walk starts at the trial's end, so b has already taken the large returns of the
    /// last decisions when it reaches the earlier ones of the same trial.
    Update,
}

impl RowBaseline {
    /// Whether rows keep a baseline at all.
    pub fn is_on(self) -> bool {
        self != RowBaseline::Off
    }
}

impl Default for LearnConfig {
    fn default() -> Self {
        LearnConfig {
            alpha: 0.005,
            gamma: 0.95,
            lambda: 0.9,
            h_max: 100,
            beta_start: 0.0,
            beta_end: 60.0,
            phase_games: 20,
            greedy_pessimism: 2.0,
            greedy_count_cap: 0,
            neutral_prior: 0.1,
            fresh_v: false,
            hold_cycles: 30,
            aspl_table: AsplTable::SharedAllHistories,
            first_visit: false,
            neutral_actions: Vec::new(),
            fixed_levels: Vec::new(),
            level_backoff: 0.0,
            row_baseline: RowBaseline::Off,
            progress_reward: 0.0,
            progress_levels: Vec::new(),
            progress_window: 0,
            rule_levels: false,
            rule_levels_neutral: false,
        }
    }
}

impl LearnConfig {
    /// How greedy play doubts an estimate (`greedy_pessimism`, `greedy_count_cap`).
    pub fn pessimism(&self) -> Pessimism {
        Pessimism {
            weight: self.greedy_pessimism,
            count_cap: self.greedy_count_cap,
        }
    }

    /// The neutral action of each level, by [`Level::index`]. The indices are taken as they
    /// are: a match validates its config first ([`Self::neutral_actions_problem`]).
    pub fn neutral_by_level(&self) -> [usize; LEVELS] {
        let mut n = [NEUTRAL_ACTION; LEVELS];
        for o in &self.neutral_actions {
            n[o.level.index()] = action_index(o.offset, o.force);
        }
        n
    }

    /// Whether each level, by [`Level::index`], is knocked out (`fixed_levels`).
    pub fn fixed_by_level(&self) -> [bool; LEVELS] {
        level_mask(&self.fixed_levels)
    }

    /// Which levels' decisions earn the progress reward, by [`Level::index`]: every level
    /// when `progress_levels` is empty.
    pub fn progress_by_level(&self) -> [bool; LEVELS] {
        if self.progress_levels.is_empty() {
            return [true; LEVELS];
        }
        level_mask(&self.progress_levels)
    }

    /// A level `progress_levels` names more than once, if any.
    pub fn progress_levels_twice(&self) -> Option<Level> {
        level_named_twice(self.progress_levels.iter().copied())
    }

    /// A level `fixed_levels` names more than once, if any.
    pub fn fixed_levels_twice(&self) -> Option<Level> {
        level_named_twice(self.fixed_levels.iter().copied())
    }

    /// What is wrong with `neutral_actions`, if anything: an index out of range or a level
    /// named twice.
    pub fn neutral_actions_problem(&self) -> Option<NeutralProblem> {
        if let Some(o) = self
            .neutral_actions
            .iter()
            .find(|o| o.offset >= DIRECTIONS || o.force >= FORCES)
        {
            return Some(NeutralProblem::OutOfRange(format!(
                "(level: {:?}, offset: {}, force: {})",
                o.level, o.offset, o.force
            )));
        }
        level_named_twice(self.neutral_actions.iter().map(|o| o.level)).map(NeutralProblem::Twice)
    }
}

/// Whether each level, by [`Level::index`], is in `levels` (a per-level list of the config).
fn level_mask(levels: &[Level]) -> [bool; LEVELS] {
    let mut f = [false; LEVELS];
    for l in levels {
        f[l.index()] = true;
    }
    f
}

/// The first level that `levels` names a second time, if any (a per-level list of the
/// config names each level once).
fn level_named_twice(levels: impl IntoIterator<Item = Level>) -> Option<Level> {
    let mut seen = [false; LEVELS];
    levels
        .into_iter()
        .find(|l| std::mem::replace(&mut seen[l.index()], true))
}

/// Why a config's `learning.neutral_actions` cannot be used.
#[derive(Clone, Debug, PartialEq)]
pub enum NeutralProblem {
    /// This entry's offset or force is not an index 0 to 4.
    OutOfRange(String),
    /// This level has more than one entry.
    Twice(Level),
}

/// β after `done` of `total` games: linear from `beta_start` to `beta_end`.
pub fn beta_at(cfg: &LearnConfig, done: u32, total: u32) -> f32 {
    let t = if total <= 1 {
        1.0
    } else {
        (done as f32 / (total - 1) as f32).min(1.0)
    };
    cfg.beta_start + (cfg.beta_end - cfg.beta_start) * t
}

/// A dense table of Q-values, `rows × width`, all starting at 0, with the number of updates
/// each entry has had.
///
/// The step size of an update is `max(α, 1/n)` for the entry's n-th update: the first
/// updates average the returns seen so far, later ones move by α. Without this warm-up a
/// zero-initialised table with a small α ranks actions by how *often* they were tried (an
/// entry updated n times towards the same return G holds `(1 − (1 − α)^n)·G`), which the
/// Boltzmann choice then reinforces; with it, an entry tried once already holds its return.
/// α = 1 is unaffected (the paper's plain assignment).
#[derive(Clone, Debug, PartialEq)]
pub struct QTable {
    width: usize,
    values: Vec<f32>,
    counts: Vec<u32>,
    visited: Vec<bool>,
    means: Option<LevelMeans>,
    baselines: Option<RowBaselines>,
}

/// Each row's baseline, kept beside a [`QTable`] for `learning.row_baseline` ([`RowBaseline`]):
/// the table's entries then hold advantages over it.
#[derive(Clone, Debug, PartialEq)]
pub struct RowBaselines {
    /// When b moves: `Trial` or `Update`.
    mode: RowBaseline,
    /// b, per row (0 until the row's first update).
    value: Vec<f32>,
    /// N, the row's updates.
    n: Vec<u64>,
    /// `Trial`: the (row, target) pairs of the backup in progress, in the order they came,
    /// for b when it ends ([`QTable::end_trial`]).
    pending: Vec<(u32, f32)>,
}

impl RowBaselines {
    /// Moves row `r`'s b towards `target` by `max(α, 1/N)` (its N-th return; the first sets
    /// it) and returns b as it was before, or `target` for a row's first return.
    fn take(&mut self, r: usize, target: f32, alpha: f32) -> f32 {
        let before = if self.n[r] == 0 {
            target
        } else {
            self.value[r]
        };
        self.n[r] = self.n[r].saturating_add(1);
        self.value[r] = before + alpha.max(1.0 / self.n[r] as f32) * (target - before);
        before
    }
}

/// The count-weighted mean of each action over the tried entries of a group of rows (row `r`
/// is in group `r % groups`: an ASPL table's level), kept beside a [`QTable`] for
/// `learning.level_backoff`.
///
/// The means are a function of the table alone, recomputed from scratch (rows in ascending
/// order, sums in f64) for each (group, action) an update touched, when [`backup`] ends or a
/// policy is loaded ([`QTable::refresh_means`]): a table trained in memory and the same
/// table read back from its file hold the same bits.
#[derive(Clone, Debug, PartialEq)]
pub struct LevelMeans {
    groups: usize,
    /// k, the pseudo-trials of `learning.level_backoff` (> 0).
    k: f32,
    /// Σ n over the group's rows, by `group · width + action`.
    n: Vec<u64>,
    /// Σ n·Q / Σ n, or 0 where Σ n = 0.
    mean: Vec<f32>,
    /// Entries changed since the last refresh.
    dirty: Vec<bool>,
}

impl QTable {
    /// A zero table with `rows` rows of `width` actions.
    pub fn new(rows: usize, width: usize) -> QTable {
        QTable {
            width,
            values: vec![0.0; rows * width],
            counts: vec![0; rows * width],
            visited: vec![false; rows],
            means: None,
            baselines: None,
        }
    }

    /// This table, keeping a baseline per row that moves as `mode` says ([`RowBaselines`],
    /// `learning.row_baseline`), every row's at 0 with no updates; `Off` keeps none.
    pub fn with_baselines(mut self, mode: RowBaseline) -> QTable {
        let rows = self.rows();
        self.baselines = mode.is_on().then(|| RowBaselines {
            mode,
            value: vec![0.0; rows],
            n: vec![0; rows],
            pending: Vec::new(),
        });
        self
    }

    /// How the table's row baselines move; `Off` for a table without them.
    pub fn baseline_mode(&self) -> RowBaseline {
        self.baselines.as_ref().map_or(RowBaseline::Off, |b| b.mode)
    }

    /// Row `r`'s baseline b and its updates N; `(0, 0)` for a table without baselines.
    pub fn baseline(&self, r: usize) -> (f32, u64) {
        self.baselines
            .as_ref()
            .map_or((0.0, 0), |b| (b.value[r], b.n[r]))
    }

    /// Sets row `r`'s baseline (loading a policy); ignored by a table without baselines.
    pub fn set_baseline(&mut self, r: usize, value: f32, n: u64) {
        if let Some(b) = self.baselines.as_mut() {
            b.value[r] = value;
            b.n[r] = n;
        }
    }

    /// This table, keeping the per-group means of [`LevelMeans`] over `groups` groups of rows
    /// (`row % groups`), read with `k` pseudo-trials ([`greedy_backed_off`]).
    pub fn with_level_means(mut self, groups: usize, k: f32) -> QTable {
        let cells = groups.max(1) * self.width;
        self.means = Some(LevelMeans {
            groups: groups.max(1),
            k,
            n: vec![0; cells],
            mean: vec![0.0; cells],
            dirty: vec![true; cells],
        });
        self.refresh_means();
        self
    }

    /// The k of a table that keeps per-group means (`learning.level_backoff` when the
    /// table was made); `None` for a table whose rows stand alone.
    pub fn level_backoff(&self) -> Option<f32> {
        self.means.as_ref().map(|m| m.k)
    }

    /// The mean of action `a` over the tried entries of row `r`'s group and how many trials
    /// it averages, as of the last refresh; `None` without means or with no trial.
    pub fn level_mean(&self, r: usize, a: usize) -> Option<(f32, u64)> {
        let m = self.means.as_ref()?;
        let i = (r % m.groups) * self.width + a;
        (m.n[i] > 0).then(|| (m.mean[i], m.n[i]))
    }

    /// Recomputes the means that updates have touched since the last refresh.
    pub fn refresh_means(&mut self) {
        let Some(m) = self.means.as_mut() else { return };
        let (w, rows) = (self.width, self.visited.len());
        for cell in 0..m.dirty.len() {
            if !m.dirty[cell] {
                continue;
            }
            let (g, a) = (cell / w, cell % w);
            let (mut n, mut sum) = (0u64, 0f64);
            for r in (g..rows).step_by(m.groups) {
                let c = self.counts[r * w + a];
                if c > 0 {
                    n += u64::from(c);
                    sum += f64::from(c) * f64::from(self.values[r * w + a]);
                }
            }
            m.n[cell] = n;
            m.mean[cell] = if n > 0 { (sum / n as f64) as f32 } else { 0.0 };
            m.dirty[cell] = false;
        }
    }

    fn touch(&mut self, r: usize, a: usize) {
        if let Some(m) = self.means.as_mut() {
            m.dirty[(r % m.groups) * self.width + a] = true;
        }
    }

    /// A table whose every row starts with `value` for `action` and 0 elsewhere: a prior
    /// that the first real update of that entry replaces (its step is 1/1).
    pub fn with_prior(rows: usize, width: usize, action: usize, value: f32) -> QTable {
        QTable::with_priors(rows, width, |_| action, value)
    }

    /// As [`QTable::with_prior`], with row `r`'s prior on action `action(r)`.
    pub fn with_priors(
        rows: usize,
        width: usize,
        action: impl Fn(usize) -> usize,
        value: f32,
    ) -> QTable {
        let mut t = QTable::new(rows, width);
        if value != 0.0 {
            for r in 0..rows {
                t.values[r * width + action(r)] = value;
            }
        }
        t
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.visited.len()
    }

    /// Actions per row.
    pub fn width(&self) -> usize {
        self.width
    }

    /// The Q-values of row `r`.
    pub fn row(&self, r: usize) -> &[f32] {
        &self.values[r * self.width..(r + 1) * self.width]
    }

    /// Whether row `r` has ever been updated.
    pub fn is_visited(&self, r: usize) -> bool {
        self.visited[r]
    }

    /// How many updates each action of row `r` has had.
    pub fn counts(&self, r: usize) -> &[u32] {
        &self.counts[r * self.width..(r + 1) * self.width]
    }

    /// Sets a whole row with its update counts and marks it visited (loading a policy).
    pub fn set_row(&mut self, r: usize, values: &[f32], counts: &[u32]) {
        self.values[r * self.width..(r + 1) * self.width].copy_from_slice(values);
        self.counts[r * self.width..(r + 1) * self.width].copy_from_slice(counts);
        self.visited[r] = true;
        for a in 0..self.width {
            self.touch(r, a);
        }
    }

    /// `v(i) = max_k Q(i, u_k)` over row `r` (with row baselines, `b + max_k A`).
    pub fn max(&self, r: usize) -> f32 {
        let max = self
            .row(r)
            .iter()
            .copied()
            .fold(f32::NEG_INFINITY, f32::max);
        match &self.baselines {
            Some(b) => b.value[r] + max,
            None => max,
        }
    }

    /// Moves `Q(r, a)` towards `target` by `max(α, 1/n)` and marks the row visited. With row
    /// baselines the entry moves towards `target − b(r)` instead, and b towards `target` by
    /// `max(α, 1/N)`: at once (`Update`), or when the trial's backup ends (`Trial`,
    /// [`QTable::end_trial`]).
    pub fn update(&mut self, r: usize, a: usize, target: f32, alpha: f32) {
        let i = r * self.width + a;
        self.counts[i] = self.counts[i].saturating_add(1);
        let step = alpha.max(1.0 / self.counts[i] as f32);
        let relative = match self.baselines.as_mut() {
            Some(b) if b.mode == RowBaseline::Trial => {
                b.pending.push((r as u32, target));
                // A row no earlier trial reached has nothing to compare with.
                if b.n[r] == 0 {
                    0.0
                } else {
                    target - b.value[r]
                }
            }
            // A row's first return is its baseline: the entry it updates learns 0, not that
            // return against a baseline that has seen nothing.
            Some(b) => target - b.take(r, target, alpha),
            None => target,
        };
        let q = &mut self.values[i];
        *q += step * (relative - *q);
        self.visited[r] = true;
        self.touch(r, a);
    }

    /// Ends a trial's backup: `Trial` baselines take its returns, in the order they came
    /// (each with the step `max(α, 1/N)`). A no-op for other tables.
    pub fn end_trial(&mut self, alpha: f32) {
        let Some(b) = self.baselines.as_mut() else {
            return;
        };
        for (r, target) in std::mem::take(&mut b.pending) {
            b.take(r as usize, target, alpha);
        }
    }

    /// Visited rows in ascending order, with their values.
    pub fn visited_rows(&self) -> impl Iterator<Item = (usize, &[f32])> {
        (0..self.rows())
            .filter(|&r| self.visited[r])
            .map(|r| (r, self.row(r)))
    }

    /// Number of distinct states with at least one visited row, when each state owns
    /// `rows_per_state` consecutive rows.
    pub fn states_visited(&self, rows_per_state: usize) -> usize {
        self.visited
            .chunks(rows_per_state.max(1))
            .filter(|c| c.iter().any(|&v| v))
            .count()
    }
}

/// One entry of the history list: `(i(p,t), u(p,t), v(i(p,t)))`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HistoryEntry {
    /// The table row of the input (state, or state and level).
    pub row: u32,
    /// The action taken, within the row.
    pub action: u16,
    /// `max_k Q(row, u_k)` when the entry was made.
    pub v: f32,
    /// The ball's progress towards the opponents' goal when the entry was made
    /// ([`crate::logic::field::ball_progress`]); read only with `learning.progress_reward`.
    pub progress: f32,
    /// The level of the decision ([`Level::index`]; a pure-Q decision's is its action's);
    /// read only with `learning.progress_levels`.
    pub level: u8,
    /// The decision cycle of the game it was made in; read only with
    /// `learning.progress_window`.
    pub cycle: u32,
}

/// The history list H(p) of one robot, keeping the newest `h_max` entries (equation 3:
/// `t_s = t_e − H_max + 1`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct History {
    entries: VecDeque<HistoryEntry>,
    h_max: usize,
}

impl History {
    /// An empty list holding at most `h_max` entries.
    pub fn new(h_max: usize) -> History {
        History {
            entries: VecDeque::with_capacity(h_max),
            h_max,
        }
    }

    /// Appends an entry, dropping the oldest when full.
    pub fn push(&mut self, e: HistoryEntry) {
        if self.h_max == 0 {
            return;
        }
        if self.entries.len() == self.h_max {
            self.entries.pop_front();
        }
        self.entries.push_back(e);
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether the list is empty.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The entries, oldest first.
    pub fn entries(&self) -> impl DoubleEndedIterator<Item = &HistoryEntry> {
        self.entries.iter()
    }

    /// Empties the list (at every trial end).
    pub fn clear(&mut self) {
        self.entries.clear();
    }
}

/// The trial-end backup of equations 4 and 5 over `history`, applied to `table`.
///
/// With `fresh_v`, `v(i(t+1))` is the row's max *now*, after the entry for t+1 has been
/// updated in this same backward walk, instead of the max stored when the entry was made
/// (the paper's reading): the reward then reaches back through the whole list in one trial,
/// and a small λ estimates the value of acting greedily rather than of the exploration that
/// produced the list.
///
/// With `first_visit`, the targets are the same, but each (row, action) is updated only at
/// its earliest entry in the list: one sample per entry per trial.
///
/// With `progress_reward` w > 0, every entry but the last also earns `w · (p(t+1) − p(t))`,
/// the ball's progress until the next entry: `Q_new(t) = w (p(t+1) − p(t)) + γ (λ Q_new(t+1)
/// + (1 − λ) v(i(t+1)))`. The last entry's target stays `R(t_e)`.
///
/// With `progress_levels` only the entries of those levels earn it; with `progress_window`
/// W > 0 the progress is measured until the first later entry made at least W cycles after
/// the entry (the last entry if none is) instead of until the next one.
pub fn backup(table: &mut QTable, history: &History, reward: f32, cfg: &LearnConfig) {
    let (alpha, gamma, lambda) = (cfg.alpha, cfg.gamma, cfg.lambda);
    let w = cfg.progress_reward;
    let earns = cfg.progress_by_level();
    let window = cfg.progress_window;
    let mut target = reward;
    let mut next_v = 0.0;
    let mut next_progress = 0.0;
    let n = history.len();
    // With a window: the index (from the oldest) of the entry the progress is read at. Cycles
    // rise along the list, so it only moves back as the walk does.
    let mut until = n.saturating_sub(1);
    for (k, e) in history.entries().rev().enumerate() {
        if k > 0 {
            target = gamma * (lambda * target + (1.0 - lambda) * next_v);
            // Only when on: adding 0.0 could turn a -0.0 into 0.0 and change a file's bits.
            if w != 0.0 && earns[usize::from(e.level)] {
                let later = if window == 0 {
                    next_progress
                } else {
                    let i = n - 1 - k;
                    let due = e.cycle.saturating_add(window);
                    while until > i + 1 && history.entries[until - 1].cycle >= due {
                        until -= 1;
                    }
                    history.entries[until].progress
                };
                target += w * (later - e.progress);
            }
        }
        // Entry index from the oldest: an earlier entry with the same row and action takes
        // this trial's one update instead.
        let first = !cfg.first_visit
            || !history
                .entries()
                .take(n - 1 - k)
                .any(|o| o.row == e.row && o.action == e.action);
        if first {
            table.update(e.row as usize, e.action as usize, target, alpha);
        }
        next_v = if cfg.fresh_v {
            table.max(e.row as usize)
        } else {
            e.v
        };
        next_progress = e.progress;
    }
    table.end_trial(alpha);
    table.refresh_means();
}

/// Fills `out` with the Boltzmann probabilities of `q` at inverse temperature `beta`.
pub fn boltzmann_probs(q: &[f32], beta: f32, out: &mut Vec<f32>) {
    out.clear();
    let max = q.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    out.extend(q.iter().map(|&x| ops::exp(beta * (x - max))));
    let sum: f32 = out.iter().sum();
    for p in out.iter_mut() {
        *p /= sum;
    }
}

/// Samples an action from the Boltzmann distribution of `q`, given a uniform draw `u` in
/// [0, 1). Deterministic in `u`; never overflows (the max is subtracted first). `weights` is
/// scratch space, reused between calls so the hot path does not allocate.
pub fn boltzmann_sample(q: &[f32], beta: f32, u: f32, weights: &mut Vec<f32>) -> usize {
    if beta == 0.0 {
        // Uniform: the cumulative walk below would land on the same index.
        return ((u * q.len() as f32) as usize).min(q.len().saturating_sub(1));
    }
    let max = q.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    weights.clear();
    // Untried actions all sit at exactly 0: their weight is computed once.
    let zero = ops::exp(beta * (0.0 - max));
    weights.extend(q.iter().map(|&x| {
        if x == 0.0 {
            zero
        } else {
            ops::exp(beta * (x - max))
        }
    }));
    let sum: f32 = weights.iter().sum();
    let goal = u * sum;
    let mut acc = 0.0;
    for (i, &w) in weights.iter().enumerate() {
        acc += w;
        if goal < acc {
            return i;
        }
    }
    // Rounding can leave `goal` at the very top: take the last action with weight.
    weights.iter().rposition(|&w| w > 0.0).unwrap_or(0)
}

/// How greedy play doubts an estimate: an action tried n times is ranked by
/// `Q − weight / √min(n, count_cap)` (`count_cap` 0: no cap). From an `f32`, the weight alone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pessimism {
    /// `learning.greedy_pessimism`.
    pub weight: f32,
    /// `learning.greedy_count_cap`.
    pub count_cap: u32,
}

impl Pessimism {
    /// The doubt of an action tried `n` (≥ 1) times.
    pub fn doubt(self, n: u64) -> f32 {
        let n = match self.count_cap {
            0 => n,
            cap => n.min(u64::from(cap)),
        };
        self.weight / (n.max(1) as f32).sqrt()
    }
}

impl From<f32> for Pessimism {
    fn from(weight: f32) -> Self {
        Pessimism {
            weight,
            count_cap: 0,
        }
    }
}

/// The greedy action among the actions that have been tried (`counts > 0`), ranked by the
/// pessimistic value `Q − pessimism / √n` ([`Pessimism`]), ties to the lowest index; `default` (if given)
/// competes with its plain value, tried or not, and wins ties. `None` when nothing was
/// tried and there is no default.
///
/// A plain argmax over a partly-explored row is not a policy: untried actions sit at 0, so a
/// row whose tried actions all returned ≤ 0 (a conceded goal, or time running out) would pick
/// action 0 (offset −π/2, force 0), and the robot would stand still. And with noisy returns
/// the argmax of a few samples favours the luckiest action; the `pessimism` term asks an
/// action tried n times to beat the others by more than its uncertainty.
pub fn greedy_tried(
    q: &[f32],
    counts: &[u32],
    default: Option<usize>,
    pessimism: impl Into<Pessimism>,
) -> Option<usize> {
    let pessimism = pessimism.into();
    // The default is the baseline: it is not discounted, the others must beat it by more
    // than their own uncertainty.
    let score = |i: usize| {
        if Some(i) == default {
            Some(q[i])
        } else if counts[i] > 0 {
            Some(q[i] - pessimism.doubt(u64::from(counts[i])))
        } else {
            None
        }
    };
    argmax_after_default(q.len(), default, score)
}

/// The action with the highest `score` (`None`: it does not compete), ties to the lowest
/// index, with `default` (whose score must be `Some`) ranked first so that it wins ties.
fn argmax_after_default(
    width: usize,
    default: Option<usize>,
    score: impl Fn(usize) -> Option<f32>,
) -> Option<usize> {
    let mut best = default.and_then(|d| score(d).map(|s| (d, s)));
    for i in (0..width).filter(|&i| Some(i) != default) {
        let Some(s) = score(i) else { continue };
        if best.is_none_or(|(_, b)| s.total_cmp(&b).is_gt()) {
            best = Some((i, s));
        }
    }
    best.map(|(i, _)| i)
}

/// Row `r`'s values leaning on its level's experience with the table's k pseudo-trials
/// (`learning.level_backoff`), into `out`: an action tried n times in the row and at all at
/// its level becomes `w·Q + (1 − w)·Q̄` with `w = n / (n + k)`; an action never tried at its
/// level keeps the row's own value (the neutral prior, or 0). Without [`LevelMeans`], the
/// row as it is.
pub fn backed_off_values(table: &QTable, r: usize, out: &mut Vec<f32>) {
    out.clear();
    let (q, c) = (table.row(r), table.counts(r));
    let k = table.level_backoff().unwrap_or(0.0);
    out.extend((0..q.len()).map(|a| match table.level_mean(r, a) {
        Some((mean, _)) => {
            let w = c[a] as f32 / (c[a] as f32 + k);
            w * q[a] + (1.0 - w) * mean
        }
        None => q[a],
    }));
}

/// [`greedy_tried`] for a row leaning on its level (`learning.level_backoff` = `k` > 0): an
/// action tried n times in the row and N times at its level is ranked by
/// `w·(Q − p/√n) + (1 − w)·(Q̄ − p/√N)`, `w = n / (n + k)`, so a state the level has tried
/// little plays what the level as a whole found best, trusted as far as the level's own
/// trials allow, and the row's own estimate takes over as its trials pass k. The default
/// (neutral) action is not discounted and wins ties; actions tried neither in the row nor at
/// the level do not compete. A table without [`LevelMeans`] gets [`greedy_tried`].
pub fn greedy_backed_off(
    table: &QTable,
    r: usize,
    default: Option<usize>,
    pessimism: impl Into<Pessimism>,
) -> Option<usize> {
    let pessimism = pessimism.into();
    let (q, c) = (table.row(r), table.counts(r));
    let Some(k) = table.level_backoff() else {
        return greedy_tried(q, c, default, pessimism);
    };
    let own = |a: usize, value: f32, n: u64| {
        if Some(a) == default {
            value
        } else {
            value - pessimism.doubt(n)
        }
    };
    let score = |a: usize| match table.level_mean(r, a) {
        Some((mean, n_level)) => {
            let w = c[a] as f32 / (c[a] as f32 + k);
            Some(w * own(a, q[a], u64::from(c[a])) + (1.0 - w) * own(a, mean, n_level))
        }
        None if c[a] > 0 || Some(a) == default => Some(own(a, q[a], u64::from(c[a]))),
        None => None,
    };
    argmax_after_default(q.len(), default, score)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f32, b: f32) -> bool {
        (a - b).abs() < 1e-6
    }

    /// The learning config of a backup.
    fn cfg(alpha: f32, gamma: f32, lambda: f32, fresh_v: bool) -> LearnConfig {
        LearnConfig {
            alpha,
            gamma,
            lambda,
            fresh_v,
            ..LearnConfig::default()
        }
    }

    /// A history of `(row, action, v)` entries, oldest first.
    fn history(entries: &[(u32, u16, f32)]) -> History {
        let mut h = History::new(100);
        for &(row, action, v) in entries {
            h.push(HistoryEntry {
                row,
                action,
                v,
                progress: 0.0,
                level: 0,
                cycle: 0,
            });
        }
        h
    }

    #[test]
    fn backup_of_a_hand_worked_history() {
        // Four entries in four different rows, stored v = 0.5, 0.2, -0.4, 0.1 (oldest first).
        let mut t = QTable::new(4, 3);
        let h = history(&[(0, 0, 0.5), (1, 2, 0.2), (2, 1, -0.4), (3, 0, 0.1)]);
        let (gamma, lambda) = (0.9, 0.8);
        backup(&mut t, &h, 1.0, &cfg(1.0, gamma, lambda, false));
        // t3: Q_new = R = 1.
        // t2: 0.9 (0.8·1 + 0.2·v(t3)=0.1)        = 0.9 · 0.82  = 0.738
        // t1: 0.9 (0.8·0.738 + 0.2·v(t2)=-0.4)   = 0.9 · 0.5104 = 0.45936
        // t0: 0.9 (0.8·0.45936 + 0.2·v(t1)=0.2)  = 0.9 · 0.407488 = 0.3667392
        assert!(close(t.row(3)[0], 1.0));
        assert!(close(t.row(2)[1], 0.738));
        assert!(close(t.row(1)[2], 0.45936));
        assert!(close(t.row(0)[0], 0.3667392));
        assert!(t.is_visited(0) && t.is_visited(3));
        // With alpha 0.25: the first update takes the return (step 1/1), the second averages
        // (step 1/2), from the fifth on the step is alpha.
        let mut t2 = QTable::new(4, 3);
        backup(&mut t2, &h, 1.0, &cfg(0.25, gamma, lambda, false));
        assert!(close(t2.row(3)[0], 1.0));
        backup(&mut t2, &h, -1.0, &cfg(0.25, gamma, lambda, false));
        assert!(close(t2.row(3)[0], 0.0));
        for _ in 0..2 {
            backup(&mut t2, &h, 1.0, &cfg(0.25, gamma, lambda, false));
        }
        assert!(close(t2.row(3)[0], 0.5), "mean of +1, -1, +1, +1");
        backup(&mut t2, &h, -1.0, &cfg(0.25, gamma, lambda, false));
        assert!(
            close(t2.row(3)[0], 0.125),
            "fifth update: 0.5 + 0.25 (-1 - 0.5)"
        );
        assert_eq!(t2.counts(3)[0], 5);
        // Untouched entries stay zero.
        assert_eq!(t.row(0)[1], 0.0);
    }

    #[test]
    fn progress_reward_credits_each_entry_with_the_ball_s_progress_until_the_next() {
        // Three entries in three rows; the ball at 0.5, 0.8, 0.6 of the way to the opponents'
        // goal when each was made (oldest first); stored v = 0; a conceded goal.
        let mut h = History::new(10);
        for (row, progress) in [(0, 0.5), (1, 0.8), (2, 0.6)] {
            h.push(HistoryEntry {
                row,
                action: 0,
                v: 0.0,
                progress,
                level: 0,
                cycle: 0,
            });
        }
        let plain = cfg(1.0, 0.5, 1.0, false);
        let shaped = LearnConfig {
            progress_reward: 2.0,
            ..plain.clone()
        };
        let mut t = QTable::new(3, 1);
        backup(&mut t, &h, -1.0, &shaped);
        // t2: R = -1. t1: 2 (0.6 - 0.8) + 0.5 · -1 = -0.9. t0: 2 (0.8 - 0.5) + 0.5 · -0.9 = 0.15.
        assert!(close(t.row(2)[0], -1.0));
        assert!(close(t.row(1)[0], -0.9), "{}", t.row(1)[0]);
        assert!(close(t.row(0)[0], 0.15), "{}", t.row(0)[0]);
        // Off, the progress is not read: the paper's backup.
        let mut p = QTable::new(3, 1);
        backup(&mut p, &h, -1.0, &plain);
        assert!(close(p.row(1)[0], -0.5) && close(p.row(0)[0], -0.25));
    }

    #[test]
    fn progress_levels_and_window_choose_which_entries_earn_the_progress_and_until_when() {
        // Four entries in four rows (oldest first): (level, cycle, progress); a scored goal.
        let mut h = History::new(10);
        let entries = [
            (Level::KickAway, 0, 0.2),
            (Level::DashToBall, 1, 0.5),
            (Level::DashToBall, 5, 0.6),
            (Level::Search, 12, 0.9),
        ];
        for (row, (level, cycle, progress)) in entries.into_iter().enumerate() {
            h.push(HistoryEntry {
                row: row as u32,
                action: 0,
                v: 0.0,
                progress,
                level: level.index() as u8,
                cycle,
            });
        }
        let targets = |levels: &[Level], window: u32| {
            let c = LearnConfig {
                progress_reward: 2.0,
                progress_levels: levels.to_vec(),
                progress_window: window,
                ..cfg(1.0, 0.5, 1.0, false)
            };
            let mut t = QTable::new(4, 1);
            backup(&mut t, &h, 1.0, &c);
            (0..4).map(|r| t.row(r)[0]).collect::<Vec<_>>()
        };
        let near = |a: &[f32], b: &[f32]| a.iter().zip(b).all(|(x, y)| close(*x, *y));
        // Kick-Away alone earns, until the next entry: t0 = 2 (0.5 − 0.2) + 0.5 · 0.25.
        let t = targets(&[Level::KickAway], 0);
        assert!(near(&t, &[0.725, 0.25, 0.5, 1.0]), "{t:?}");
        // ... or until the first entry 10 cycles on (cycle 12): 2 (0.9 − 0.2) + 0.125.
        let t = targets(&[Level::KickAway], 10);
        assert!(near(&t, &[1.525, 0.25, 0.5, 1.0]), "{t:?}");
        // Every level, 4 cycles: t2 reads t3 (12 ≥ 9), t1 and t0 read t2 (5 ≥ 5, 5 ≥ 4).
        let t = targets(&[], 4);
        assert!(near(&t, &[1.175, 0.75, 1.1, 1.0]), "{t:?}");
        // A window no later entry reaches reads the last one.
        let t = targets(&[], 100);
        assert!(near(&t, &[2.075, 1.35, 1.1, 1.0]), "{t:?}");
        // Every level and no window is round 35's reward: each entry until the next.
        let t = targets(&[], 0);
        assert!(near(&t, &[0.975, 0.75, 1.1, 1.0]), "{t:?}");
    }

    #[test]
    fn fresh_v_uses_the_updated_row() {
        // Two entries in one row; the newer gets R = 1 first, then the older's bootstrap sees
        // that update (fresh) or the stale stored v = 0.
        let h = history(&[(0, 0, 0.0), (0, 1, 0.0)]);
        let mut stale = QTable::new(1, 2);
        backup(&mut stale, &h, 1.0, &cfg(1.0, 0.5, 0.0, false));
        assert!(close(stale.row(0)[0], 0.0));
        let mut fresh = QTable::new(1, 2);
        backup(&mut fresh, &h, 1.0, &cfg(1.0, 0.5, 0.0, true));
        assert!(close(fresh.row(0)[0], 0.5), "0.5 · max(row) = 0.5 · 1");
    }

    #[test]
    fn first_visit_updates_each_entry_once_at_its_earliest_visit() {
        // Row 0 action 0 three times (oldest first), then row 1.
        let h = history(&[(0, 0, 0.0), (0, 0, 0.0), (0, 0, 0.0), (1, 0, 0.0)]);
        let every = cfg(0.5, 0.5, 1.0, false);
        let first = LearnConfig {
            first_visit: true,
            ..every.clone()
        };
        let mut a = QTable::new(2, 1);
        backup(&mut a, &h, 1.0, &every);
        assert_eq!(a.counts(0)[0], 3);
        let mut b = QTable::new(2, 1);
        backup(&mut b, &h, 1.0, &first);
        assert_eq!(b.counts(0)[0], 1);
        // Its one update takes the oldest entry's target: 1 · 0.5³.
        assert!(close(b.row(0)[0], 0.125));
        assert!(close(b.row(1)[0], 1.0));
    }

    #[test]
    fn negative_reward_propagates_back() {
        let mut t = QTable::new(2, 1);
        let h = history(&[(0, 0, 0.0), (1, 0, 0.0)]);
        backup(&mut t, &h, -1.0, &cfg(1.0, 0.5, 1.0, false));
        assert!(close(t.row(1)[0], -1.0));
        assert!(close(t.row(0)[0], -0.5));
    }

    #[test]
    fn history_keeps_the_newest_h_max() {
        let mut h = History::new(3);
        for i in 0..5 {
            h.push(HistoryEntry {
                row: i,
                action: 0,
                v: 0.0,
                progress: 0.0,
                level: 0,
                cycle: 0,
            });
        }
        let rows: Vec<u32> = h.entries().map(|e| e.row).collect();
        assert_eq!(rows, vec![2, 3, 4]);
        h.clear();
        assert!(h.is_empty());
    }

    #[test]
    fn boltzmann_beta_zero_is_uniform() {
        let mut p = Vec::new();
        boltzmann_probs(&[1.0, -3.0, 0.5, 10.0], 0.0, &mut p);
        assert!(p.iter().all(|&x| close(x, 0.25)));
        // Uniform draws land in each quarter.
        assert_eq!(
            boltzmann_sample(&[1.0, -3.0, 0.5, 10.0], 0.0, 0.1, &mut p),
            0
        );
        assert_eq!(
            boltzmann_sample(&[1.0, -3.0, 0.5, 10.0], 0.0, 0.6, &mut p),
            2
        );
        assert_eq!(
            boltzmann_sample(&[1.0, -3.0, 0.5, 10.0], 0.0, 0.99, &mut p),
            3
        );
    }

    #[test]
    fn boltzmann_large_beta_picks_the_argmax() {
        let q = [0.1, 0.3, 0.29, -1.0];
        let mut w = Vec::new();
        for u in [0.0, 0.3, 0.7, 0.999_999] {
            assert_eq!(boltzmann_sample(&q, 1.0e4, u, &mut w), 1);
        }
        assert_eq!(greedy_tried(&q, &[1; 4], None, 0.0), Some(1));
    }

    #[test]
    fn boltzmann_sums_to_one_without_overflow() {
        let mut p = Vec::new();
        boltzmann_probs(&[1.0e30, 1.0e30 - 1.0, -1.0e30, 5.0], 60.0, &mut p);
        assert!(p.iter().all(|x| x.is_finite()));
        assert!(close(p.iter().sum::<f32>(), 1.0));
        boltzmann_probs(&[0.2, 0.5, 0.1], 7.0, &mut p);
        assert!(close(p.iter().sum::<f32>(), 1.0));
        assert!(p[1] > p[0] && p[0] > p[2]);
    }

    #[test]
    fn greedy_ignores_untried_actions_and_prefers_the_default() {
        let q = [0.0, -0.5, -0.2, 0.0];
        let n = [0, 3, 1, 0];
        assert_eq!(greedy_tried(&q, &n, None, 0.0), Some(2));
        // The untried default (value 0) beats tried actions that lost.
        assert_eq!(greedy_tried(&q, &n, Some(3), 0.0), Some(3));
        let q = [0.0, 0.4, 0.4, 0.4];
        assert_eq!(
            greedy_tried(&q, &[0, 1, 1, 1], Some(2), 0.0),
            Some(2),
            "default wins ties"
        );
        let q = [0.0, 0.4, 0.3, 0.1];
        assert_eq!(
            greedy_tried(&q, &[0, 1, 1, 0], Some(3), 0.0),
            Some(1),
            "a better tried action wins"
        );
        assert_eq!(greedy_tried(&q, &[0; 4], None, 0.0), None);
        // Pessimism: a lucky single try loses to a well-tried action.
        let q = [0.5, 0.3];
        assert_eq!(greedy_tried(&q, &[1, 100], None, 0.0), Some(0));
        assert_eq!(greedy_tried(&q, &[1, 100], None, 0.3), Some(1));
        // The default is the baseline, not discounted even once tried: a well-tried action
        // must beat it by more than its own uncertainty.
        let q = [0.10, 0.15];
        assert_eq!(greedy_tried(&q, &[1, 9], Some(0), 0.3), Some(0));
        assert_eq!(greedy_tried(&q, &[1, 900], Some(0), 0.3), Some(1));
    }

    #[test]
    fn a_count_cap_keeps_the_doubt_of_a_well_tried_estimate() {
        let capped = |cap| Pessimism {
            weight: 2.0,
            count_cap: cap,
        };
        assert!(close(capped(0).doubt(10_000), 0.02));
        assert!(close(capped(400).doubt(10_000), 0.1));
        assert!(
            close(capped(400).doubt(100), 0.2),
            "below the cap, n itself"
        );
        assert!(close(capped(400).doubt(0), 2.0));
        assert_eq!(Pessimism::from(2.0), capped(0));
        // Round 39's collapsed 1 v 1 row at game 1000: the neutral (index 0 here, +0.022),
        // the straight dash (+0.012 over 73,696 updates), +pi/4 at 3/4 (+0.052 over 13,202).
        let q = [0.022, 0.012, 0.052];
        let n = [26_895, 73_696, 13_202];
        assert_eq!(greedy_tried(&q, &n, Some(0), 2.0), Some(2));
        assert_eq!(greedy_tried(&q, &n, Some(0), capped(400)), Some(0));
        // At game 900 the straight dash led by 0.16 and keeps its place under the cap.
        let q = [0.283, 0.442, 0.219];
        assert_eq!(greedy_tried(&q, &n, Some(0), capped(400)), Some(1));
    }

    #[test]
    fn greedy_ties_go_to_the_lowest_index() {
        assert_eq!(greedy_tried(&[0.0, 0.0, 0.0], &[1; 3], None, 0.0), Some(0));
        assert_eq!(greedy_tried(&[-1.0, 2.0, 2.0], &[1; 3], None, 0.0), Some(1));
    }

    #[test]
    fn update_baselines_move_with_every_update() {
        let mut t = QTable::new(2, 5).with_baselines(RowBaseline::Update);
        assert_eq!(t.baseline(0), (0.0, 0));
        // The row's first return is its baseline, and its entry learns 0.
        t.update(0, 1, 0.5, 0.1);
        assert_eq!(t.baseline(0), (0.5, 1));
        assert_eq!(t.row(0)[1], 0.0);
        // The second: b moves by 1/2 towards 0.3, the entry holds 0.3 − 0.5.
        t.update(0, 2, 0.3, 0.1);
        assert!(close(t.baseline(0).0, 0.4), "{:?}", t.baseline(0));
        assert!(close(t.row(0)[2], -0.2), "{}", t.row(0)[2]);
        // v = b + max A (untried entries sit at 0: the row's baseline).
        assert!(close(t.max(0), 0.4));
        assert_eq!(t.baseline(1), (0.0, 0));
        assert_eq!(t.max(1), 0.0);
        t.end_trial(0.1);
        assert!(close(t.baseline(0).0, 0.4));
    }

    #[test]
    fn trial_baselines_compare_a_trial_with_the_trials_before() {
        let mut t = QTable::new(1, 5).with_baselines(RowBaseline::Trial);
        // The row's first trial has nothing to compare with: its entries learn 0, and b
        // takes its returns when it ends (1/1, then 1/2: the mean).
        t.update(0, 1, 0.5, 0.1);
        t.update(0, 2, 0.3, 0.1);
        assert_eq!(t.baseline(0), (0.0, 0));
        assert_eq!((t.row(0)[1], t.row(0)[2]), (0.0, 0.0));
        t.end_trial(0.1);
        assert!(close(t.baseline(0).0, 0.4), "{:?}", t.baseline(0));
        assert_eq!(t.baseline(0).1, 2);
        // Every update of the next trial compares with that 0.4, whatever came before it in
        // the same trial.
        t.update(0, 3, 0.9, 0.1);
        t.update(0, 4, 0.1, 0.1);
        assert!(
            close(t.row(0)[3], 0.5) && close(t.row(0)[4], -0.3),
            "{:?}",
            t.row(0)
        );
        assert!(close(t.max(0), 0.9));
        t.end_trial(0.1);
        // b: 0.4 → (1/3) towards 0.9 → 0.5667, then (1/4) towards 0.1 → 0.45.
        assert!(close(t.baseline(0).0, 0.45), "{:?}", t.baseline(0));
        // A backup ends its trial.
        let mut h = History::new(10);
        h.push(HistoryEntry {
            row: 0,
            action: 1,
            v: 0.0,
            progress: 0.0,
            level: 0,
            cycle: 0,
        });
        backup(&mut t, &h, 1.0, &cfg(0.1, 0.9, 0.9, false));
        assert_eq!(t.baseline(0).1, 5);
        // Its second update (step 1/2) towards 1.0 − 0.45.
        assert!(close(t.row(0)[1], 0.275), "{:?}", t.row(0));
    }

    #[test]
    fn with_row_baselines_a_rarely_played_action_is_not_ranked_by_when_it_was_measured() {
        // Two actions worth the same in a row whose returns rise over time (the team's form):
        // action 0 is played every trial, action 1 every tenth. A plain entry follows its own
        // last returns, so the rare one lags behind; an advantage over the row's running
        // return does not.
        let run = |mode: RowBaseline| {
            let mut t = QTable::new(1, 2).with_baselines(mode);
            for trial in 0..5000 {
                let form = trial as f32 * 1e-4;
                t.update(0, 0, form, 0.02);
                if trial % 10 == 0 {
                    t.update(0, 1, form, 0.02);
                }
                t.end_trial(0.02);
            }
            t.row(0)[0] - t.row(0)[1]
        };
        let plain = run(RowBaseline::Off);
        assert!(plain > 0.03, "{plain}");
        for mode in [RowBaseline::Trial, RowBaseline::Update] {
            let relative = run(mode);
            assert!(relative.abs() < 0.005, "{mode:?}: {relative}");
        }
    }

    #[test]
    fn beta_rises_linearly() {
        let c = LearnConfig::default();
        assert_eq!(beta_at(&c, 0, 101), 0.0);
        assert!(close(beta_at(&c, 50, 101), 30.0));
        assert_eq!(beta_at(&c, 100, 101), 60.0);
        assert_eq!(beta_at(&c, 500, 101), 60.0);
    }

    #[test]
    fn states_visited_counts_state_groups() {
        let mut t = QTable::new(16, 2);
        t.update(0, 1, 1.0, 1.0);
        t.update(1, 0, 1.0, 1.0);
        t.update(9, 0, 1.0, 1.0);
        assert_eq!(t.states_visited(8), 2);
        assert_eq!(t.states_visited(1), 3);
    }

    /// A table of 4 levels (`row % 4`) and 3 actions with level means.
    fn level_table() -> QTable {
        QTable::new(4 * 6, 3).with_level_means(4, 10.0)
    }

    #[test]
    fn level_means_are_count_weighted_and_the_same_after_a_reload() {
        let mut t = level_table();
        let h = history(&[(1, 2, 0.0), (5, 2, 0.0), (5, 2, 0.0), (9, 0, 0.0)]);
        // Rows 1, 5 and 9 are all level 1; action 2 is tried at rows 1 and 5 (twice).
        backup(&mut t, &h, 1.0, &cfg(1.0, 0.5, 1.0, false));
        let (q1, q5) = (t.row(1)[2], t.row(5)[2]);
        assert_eq!(t.counts(5)[2], 2);
        let (mean, n) = t.level_mean(13, 2).unwrap();
        assert_eq!(n, 3);
        assert!(close(mean, (q1 + 2.0 * q5) / 3.0), "{mean} {q1} {q5}");
        assert_eq!(t.level_mean(13, 0).unwrap().1, 1);
        // Nothing at level 0, and no mean of an action never tried at level 1.
        assert_eq!(t.level_mean(0, 2), None);
        assert_eq!(t.level_mean(1, 1), None);
        // The same rows set from a file give the same bits.
        let mut u = level_table();
        for (r, v) in t.visited_rows() {
            u.set_row(r, v, t.counts(r));
        }
        u.refresh_means();
        assert_eq!(t, u);
        // A table without means has none.
        assert_eq!(QTable::new(8, 3).level_mean(1, 2), None);
    }

    #[test]
    fn a_little_tried_row_plays_what_its_level_found_best() {
        let mut t = level_table();
        // At level 1 (rows 1, 5, 9, ...), action 2 returned 0.5 in 400 trials elsewhere;
        // the neutral action 0 returned 0.1.
        for _ in 0..400 {
            t.update(5, 2, 0.5, 0.01);
            t.update(9, 0, 0.1, 0.01);
        }
        t.refresh_means();
        // Row 13 has never been tried: alone it keeps the default; leaning on its level it
        // plays action 2.
        assert_eq!(greedy_tried(t.row(13), t.counts(13), Some(0), 2.0), Some(0));
        assert_eq!(greedy_backed_off(&t, 13, Some(0), 2.0), Some(2));
        let alone = QTable {
            means: None,
            ..t.clone()
        };
        assert_eq!(greedy_backed_off(&alone, 13, Some(0), 2.0), Some(0));
        // Row 13's own evidence, once it outweighs k, takes over: 200 trials of action 2 at
        // -0.5 there.
        for _ in 0..200 {
            t.update(13, 2, -0.5, 0.01);
        }
        t.refresh_means();
        assert_eq!(greedy_backed_off(&t, 13, Some(0), 2.0), Some(0));
        // Another level (row 14, level 2) has nothing to lean on: the default.
        assert_eq!(greedy_backed_off(&t, 14, Some(0), 2.0), Some(0));
        assert_eq!(greedy_backed_off(&t, 14, None, 2.0), None);
    }

    #[test]
    fn backed_off_values_blend_the_row_with_its_level() {
        let mut t = QTable::new(4 * 6, 3).with_level_means(4, 1.0);
        t.update(1, 1, 1.0, 1.0);
        t.update(5, 1, 0.0, 1.0);
        t.update(5, 1, 0.0, 1.0);
        t.update(5, 1, 0.0, 1.0);
        t.refresh_means();
        // Level mean of action 1: (1·1 + 3·0) / 4 = 0.25.
        let mut out = Vec::new();
        backed_off_values(&t, 1, &mut out);
        // Row 1: n = 1, w = 1/2: 0.5·1 + 0.5·0.25.
        assert!(close(out[1], 0.625), "{out:?}");
        // Untried at the level: the row's own value.
        assert_eq!((out[0], out[2]), (0.0, 0.0));
        // An untried row of the level: the level's mean.
        backed_off_values(&t, 9, &mut out);
        assert!(close(out[1], 0.25), "{out:?}");
    }
}
