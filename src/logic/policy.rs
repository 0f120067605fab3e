//! A team's learned Q-tables in memory ([`TeamPolicy`]) and on disk (versioned JSON).
//!
//! An ASPL team has one table per robot, rows `state · 8 + level`, 25 actions each. The pure-Q
//! team has one shared table, one row per state, 200 actions. A policy file stores only the
//! visited rows and carries the dimensions and the state encoding it was trained with, so a
//! file that does not fit the config is refused with a message saying what differs.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::aspl::{ALL_ACTIONS, LEVELS, Level, SUBSPACE};
use super::config::TeamKind;
use super::discretize::StateEncoding;
use super::qlearning::{LearnConfig, QTable, RowBaseline};

/// The `format` field of every policy file.
pub const POLICY_FORMAT: &str = "aspl-soccer-policy";
/// The current policy file version.
pub const POLICY_VERSION: u32 = 1;

/// Where a level's 25 actions sit in a table: the row, and the first of their columns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RowAt {
    /// The row.
    pub row: usize,
    /// The column of the level's first action (d = 0, f = 0).
    pub offset: usize,
}

/// The Q-row layout, in one place: an ASPL table has a row per (state, level), `state · 8 +
/// level`, of the level's 25 actions; the pure-Q table a row per state of all 200 actions,
/// the level's 25 from column `level · 25`.
pub fn row_of(kind: TeamKind, state: u32, level: Level) -> RowAt {
    if kind == TeamKind::Aspl {
        RowAt {
            row: state as usize * LEVELS + level.index(),
            offset: 0,
        }
    } else {
        RowAt {
            row: state as usize,
            offset: level.index() * SUBSPACE,
        }
    }
}

/// The learned tables of one team.
#[derive(Clone, Debug, PartialEq)]
pub struct TeamPolicy {
    /// `Aspl` or `Q`.
    pub kind: TeamKind,
    /// ASPL: one per robot (index = shirt number − 1), or one for the team
    /// ([`super::qlearning::AsplTable`]). Q: exactly one, shared.
    pub tables: Vec<QTable>,
    /// Robots of the team (ASPL; 0 for pure Q, whose table fits any team size).
    pub team_size: usize,
    /// States of the encoding the tables were built for.
    pub states: usize,
    /// Games this policy has been trained for (carried across loads).
    pub games_trained: u64,
}

impl TeamPolicy {
    /// Fresh tables for a learning team of `team_size` robots, or `None` for a kind that
    /// does not learn. ASPL rows start with `learning.neutral_prior` on their level's neutral
    /// action (`learning.neutral_actions`); `learning.aspl_table` says whether each robot has
    /// its own table; with `learning.level_backoff` the tables keep their levels' means.
    pub fn new(
        kind: TeamKind,
        team_size: usize,
        states: usize,
        learning: &LearnConfig,
    ) -> Option<TeamPolicy> {
        let prior = learning.neutral_prior;
        let tables = match kind {
            TeamKind::Aspl => {
                let n = if learning.aspl_table.is_shared() {
                    1
                } else {
                    team_size
                };
                // Row `state · LEVELS + level` (`row_of`): its level's neutral action.
                let neutral = learning.neutral_by_level();
                (0..n)
                    .map(|_| {
                        let t = QTable::with_priors(
                            states * LEVELS,
                            SUBSPACE,
                            |r| neutral[r % LEVELS],
                            prior,
                        );
                        // `learning.level_backoff` reads each level's means over its rows.
                        if learning.level_backoff > 0.0 {
                            t.with_level_means(LEVELS, learning.level_backoff)
                        } else {
                            t
                        }
                    })
                    .collect()
            }
            TeamKind::Q => vec![QTable::new(states, ALL_ACTIONS)],
            _ => return None,
        };
        let tables = tables
            .into_iter()
            .map(|t| t.with_baselines(learning.row_baseline))
            .collect();
        Some(TeamPolicy {
            kind,
            tables,
            team_size: if kind == TeamKind::Aspl { team_size } else { 0 },
            states,
            games_trained: 0,
        })
    }

    /// How the team's row baselines move (`learning.row_baseline`; the same for every table of
    /// a team). `Off`: plain values; otherwise the entries are advantages over them.
    pub fn baseline_mode(&self) -> RowBaseline {
        self.tables
            .first()
            .map_or(RowBaseline::Off, QTable::baseline_mode)
    }

    /// Whether the team's tables keep row baselines.
    pub fn has_baselines(&self) -> bool {
        self.baseline_mode().is_on()
    }

    /// Whether the team's robots share one table.
    pub fn shared(&self) -> bool {
        self.kind == TeamKind::Q || self.tables.len() == 1 && self.team_size > 1
    }

    /// Rows per state: 8 for ASPL (one per level), 1 for pure Q.
    pub fn rows_per_state(&self) -> usize {
        if self.kind == TeamKind::Aspl {
            LEVELS
        } else {
            1
        }
    }

    /// Distinct states visited, summed over the team's tables.
    pub fn states_visited(&self) -> usize {
        let rps = self.rows_per_state();
        self.tables.iter().map(|t| t.states_visited(rps)).sum()
    }

    /// Where the entries of `level` in state `state` sit in this policy's tables.
    pub fn row_of(&self, state: u32, level: Level) -> RowAt {
        row_of(self.kind, state, level)
    }

    /// The table robot `number` (1-based) reads and writes.
    pub fn table_for(&self, number: u8) -> usize {
        if self.tables.len() > 1 {
            number as usize - 1
        } else {
            0
        }
    }

    /// Serializes to the JSON policy format.
    pub fn to_json(&self, encoding: &StateEncoding) -> String {
        let file = PolicyFile {
            format: POLICY_FORMAT.to_string(),
            version: POLICY_VERSION,
            kind: self.kind,
            team_size: self.team_size,
            shared_table: self.kind == TeamKind::Aspl && self.shared(),
            states: self.states,
            rows_per_state: self.rows_per_state(),
            actions: self.tables.first().map_or(0, QTable::width),
            games_trained: self.games_trained,
            encoding: encoding.clone(),
            tables: self
                .tables
                .iter()
                .map(|t| {
                    t.visited_rows()
                        .map(|(r, v)| (r as u32, v.to_vec(), t.counts(r).to_vec()))
                        .collect()
                })
                .collect(),
            row_baseline: self.baseline_mode(),
            baselines: if self.baseline_mode().is_on() {
                self.tables
                    .iter()
                    .map(|t| {
                        (0..t.rows())
                            .map(|r| (r, t.baseline(r)))
                            .filter(|&(_, (_, n))| n > 0)
                            .map(|(r, (b, n))| (r as u32, b, n))
                            .collect()
                    })
                    .collect()
            } else {
                Vec::new()
            },
        };
        serde_json::to_string(&file).expect("a policy always serializes")
    }

    /// Parses a policy file and checks it against what the config expects: the team kind,
    /// its size (ASPL only: one table per robot, or one shared), and the state encoding.
    /// Rows the file does not hold start from `learning.neutral_prior`, as in
    /// [`TeamPolicy::new`].
    pub fn from_json(
        text: &str,
        kind: TeamKind,
        team_size: usize,
        encoding: &StateEncoding,
        learning: &LearnConfig,
    ) -> Result<TeamPolicy, PolicyError> {
        let probe: serde_json::Value =
            serde_json::from_str(text).map_err(|e| PolicyError::NotJson(e.to_string()))?;
        if probe.get("format").and_then(|f| f.as_str()) != Some(POLICY_FORMAT) {
            return Err(PolicyError::Foreign);
        }
        let version = probe.get("version").and_then(|v| v.as_u64()).unwrap_or(0);
        if version != u64::from(POLICY_VERSION) {
            return Err(PolicyError::Version(version));
        }
        let file: PolicyFile =
            serde_json::from_value(probe).map_err(|e| PolicyError::Malformed(e.to_string()))?;
        // A team of no robots would have no table to load into (`to_json` never writes one).
        if file.kind == TeamKind::Aspl && file.team_size == 0 {
            return Err(PolicyError::Malformed(
                "team_size is 0: an ASPL policy is for a team of at least 1 robot".into(),
            ));
        }
        let mismatch = |what: &str, file: String, config: String| PolicyError::Mismatch {
            what: what.to_string(),
            file,
            config,
        };
        if file.kind != kind {
            return Err(mismatch(
                "team kind",
                file.kind.to_string(),
                kind.to_string(),
            ));
        }
        if kind == TeamKind::Aspl && file.team_size != team_size {
            return Err(mismatch(
                "team size",
                file.team_size.to_string(),
                team_size.to_string(),
            ));
        }
        let shared = learning.aspl_table.is_shared() && team_size > 1;
        if kind == TeamKind::Aspl && file.shared_table != shared {
            let name = |s: bool| {
                if s {
                    "one shared table"
                } else {
                    "a table per robot"
                }
            };
            return Err(mismatch(
                "the ASPL team's tables",
                name(file.shared_table).into(),
                name(shared).into(),
            ));
        }
        if file.encoding != *encoding {
            return Err(mismatch(
                "state encoding",
                format!("{:?}", file.encoding),
                format!("{encoding:?}"),
            ));
        }
        // A file with row baselines holds advantages, which mean something only beside them:
        // its tables keep its baselines, moving as they did, whatever the config says. A file
        // without them holds plain averages, which would mix with advantages in one row as
        // soon as it learned: it is refused where the config asks for baselines. Either way
        // the tables take the file's mode.
        if !file.row_baseline.is_on() && learning.row_baseline.is_on() {
            return Err(mismatch(
                "learning.row_baseline",
                "Off (plain values, no baselines)".into(),
                format!("{:?}", learning.row_baseline),
            ));
        }
        let learning = &LearnConfig {
            row_baseline: file.row_baseline,
            ..learning.clone()
        };
        if !file.row_baseline.is_on() && !file.baselines.is_empty() {
            return Err(PolicyError::Malformed(
                "baselines are given but row_baseline is Off".into(),
            ));
        }
        if file.row_baseline.is_on() && file.baselines.len() != file.tables.len() {
            return Err(PolicyError::Malformed(format!(
                "{} tables but baselines for {}",
                file.tables.len(),
                file.baselines.len()
            )));
        }
        let mut policy = TeamPolicy::new(kind, team_size, encoding.states(), learning)
            .ok_or_else(|| PolicyError::Malformed(format!("team kind {kind} has no policy")))?;
        let expected = (
            policy.rows_per_state(),
            policy.tables.first().map_or(0, QTable::width),
            policy.tables.len(),
        );
        if file.states != policy.states {
            return Err(mismatch(
                "states",
                file.states.to_string(),
                policy.states.to_string(),
            ));
        }
        if (file.rows_per_state, file.actions, file.tables.len()) != expected {
            return Err(mismatch(
                "table dimensions (rows per state, actions, tables)",
                format!(
                    "({}, {}, {})",
                    file.rows_per_state,
                    file.actions,
                    file.tables.len()
                ),
                format!("{expected:?}"),
            ));
        }
        for (ti, (table, rows)) in policy.tables.iter_mut().zip(&file.tables).enumerate() {
            for (r, values, counts) in rows {
                let r = *r as usize;
                if r >= table.rows()
                    || values.len() != table.width()
                    || counts.len() != table.width()
                {
                    return Err(PolicyError::Malformed(format!(
                        "table {ti}: row {r} with {} values does not fit {} rows of {}",
                        values.len(),
                        table.rows(),
                        table.width()
                    )));
                }
                if values.iter().any(|v| !v.is_finite()) {
                    return Err(PolicyError::Malformed(format!(
                        "table {ti}: row {r} is not finite"
                    )));
                }
                table.set_row(r, values, counts);
            }
            for &(r, b, n) in file.baselines.get(ti).into_iter().flatten() {
                if r as usize >= table.rows() || !b.is_finite() {
                    return Err(PolicyError::Malformed(format!(
                        "table {ti}: the baseline of row {r} ({b}) does not fit {} rows",
                        table.rows()
                    )));
                }
                table.set_baseline(r as usize, b, n);
            }
            table.refresh_means();
        }
        policy.games_trained = file.games_trained;
        Ok(policy)
    }
}

/// The on-disk layout.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PolicyFile {
    format: String,
    version: u32,
    kind: TeamKind,
    team_size: usize,
    /// ASPL: one table shared by the team (absent in files made before the option: false).
    #[serde(default)]
    shared_table: bool,
    states: usize,
    rows_per_state: usize,
    actions: usize,
    games_trained: u64,
    encoding: StateEncoding,
    /// Per table, the visited rows as `[row, [q...], [updates...]]`, ascending.
    tables: Vec<Vec<(u32, Vec<f32>, Vec<u32>)>>,
    /// How the tables' row baselines move (`learning.row_baseline`; absent: `Off`). With
    /// them, the values of `tables` are advantages over them.
    #[serde(default, skip_serializing_if = "crate::logic::config::is_zero")]
    row_baseline: RowBaseline,
    /// With `row_baseline`, per table, the rows with updates as `[row, b, N]`, ascending.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    baselines: Vec<Vec<(u32, f32, u64)>>,
}

/// Why a policy file was refused.
#[derive(Debug, Error, PartialEq)]
pub enum PolicyError {
    /// Not parseable JSON: usually a truncated file.
    #[error("policy file is truncated or not JSON ({0})")]
    NotJson(String),
    /// JSON, but not written by aspl-soccer.
    #[error("not an aspl-soccer policy file (no \"format\": \"{POLICY_FORMAT}\")")]
    Foreign,
    /// A policy of another version.
    #[error("policy file version {0} is not supported (this build reads version {POLICY_VERSION})")]
    Version(u64),
    /// The right format, but broken inside.
    #[error("policy file is malformed: {0}")]
    Malformed(String),
    /// Trained with other dimensions than the config asks for.
    #[error(
        "policy does not match the config: {what} is {file} in the file but {config} in the config"
    )]
    Mismatch {
        /// What differs.
        what: String,
        /// The file's value.
        file: String,
        /// The config's value.
        config: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    fn learn() -> LearnConfig {
        LearnConfig {
            neutral_prior: 0.0,
            ..LearnConfig::default()
        }
    }

    fn trained(kind: TeamKind, size: usize) -> TeamPolicy {
        let enc = StateEncoding::default();
        let mut p = TeamPolicy::new(kind, size, enc.states(), &learn()).unwrap();
        p.tables[0].update(17, 3, 0.625, 1.0);
        p.tables.last_mut().unwrap().update(2, 1, -0.1, 1.0);
        p.games_trained = 40;
        p
    }

    #[test]
    fn round_trip_aspl_and_q() {
        let enc = StateEncoding::default();
        for (kind, size) in [(TeamKind::Aspl, 3), (TeamKind::Q, 5)] {
            let p = trained(kind, size);
            let back = TeamPolicy::from_json(&p.to_json(&enc), kind, size, &enc, &learn()).unwrap();
            assert_eq!(back, p);
        }
    }

    #[test]
    fn level_means_survive_a_round_trip() {
        let enc = StateEncoding::default();
        let learning = LearnConfig {
            level_backoff: 10.0,
            aspl_table: crate::logic::qlearning::AsplTable::PerRobot,
            ..learn()
        };
        let mut p = TeamPolicy::new(TeamKind::Aspl, 3, enc.states(), &learning).unwrap();
        assert!(p.tables.iter().all(|t| t.level_backoff() == Some(10.0)));
        p.tables[1].update(17, 3, 0.625, 1.0);
        p.tables[1].update(25, 3, -0.25, 1.0);
        p.tables[1].refresh_means();
        let (mean, n) = p.tables[1].level_mean(1, 3).unwrap();
        assert_eq!((mean, n), (0.1875, 2));
        let back =
            TeamPolicy::from_json(&p.to_json(&enc), TeamKind::Aspl, 3, &enc, &learning).unwrap();
        assert_eq!(back, p);
        // Without the backoff the same file loads with no means.
        let plain = LearnConfig {
            level_backoff: 0.0,
            ..learning.clone()
        };
        let plain = TeamPolicy::from_json(&p.to_json(&enc), TeamKind::Aspl, 3, &enc, &plain);
        assert_eq!(plain.unwrap().tables[1].level_backoff(), None);
    }

    #[test]
    fn row_baselines_survive_a_round_trip_and_go_with_the_file() {
        let enc = StateEncoding::default();
        let with = LearnConfig {
            row_baseline: RowBaseline::Trial,
            ..learn()
        };
        for (kind, size) in [(TeamKind::Aspl, 3), (TeamKind::Q, 5)] {
            let mut p = TeamPolicy::new(kind, size, enc.states(), &with).unwrap();
            assert!(p.has_baselines());
            p.tables[0].update(17, 3, 0.625, 0.1);
            p.tables[0].update(17, 4, 0.125, 0.1);
            p.tables[0].update(40, 1, -0.5, 0.1);
            p.tables[0].end_trial(0.1);
            assert_eq!(p.tables[0].baseline(17), (0.375, 2));
            let json = p.to_json(&enc);
            assert!(json.contains("\"row_baseline\":\"Trial\""), "{json}");
            let back = TeamPolicy::from_json(&json, kind, size, &enc, &with).unwrap();
            assert_eq!(back, p);
            // The file's values are advantages: they load with their baselines whatever
            // the config says.
            let back = TeamPolicy::from_json(&json, kind, size, &enc, &learn()).unwrap();
            assert_eq!(back, p);
            // A file without baselines holds plain values: refused where the config asks for
            // baselines, which would mix advantages into its rows.
            let plain = trained(kind, size);
            let json = plain.to_json(&enc);
            assert!(!json.contains("baseline"), "{json}");
            let e = TeamPolicy::from_json(&json, kind, size, &enc, &with).unwrap_err();
            assert!(
                e.to_string()
                    .contains("learning.row_baseline is Off (plain values, no baselines) in the file but Trial"),
                "{e}"
            );
        }
        // Baselines that do not fit are refused by name.
        let mut p = TeamPolicy::new(TeamKind::Aspl, 3, enc.states(), &with).unwrap();
        p.tables[0].update(17, 3, 0.625, 0.1);
        p.tables[0].end_trial(0.1);
        let json = p.to_json(&enc);
        let bad = json.replace("[[[17,0.625,1]]]", "[[[99999999,0.625,1]]]");
        assert_ne!(bad, json);
        let e = TeamPolicy::from_json(&bad, TeamKind::Aspl, 3, &enc, &with).unwrap_err();
        assert!(e.to_string().contains("baseline of row 99999999"), "{e}");
        let bad = json.replace("\"row_baseline\":\"Trial\",", "");
        assert_ne!(bad, json);
        let e = TeamPolicy::from_json(&bad, TeamKind::Aspl, 3, &enc, &with).unwrap_err();
        assert!(e.to_string().contains("row_baseline is Off"), "{e}");
        // The mode goes with the file.
        let update = json.replace("\"Trial\"", "\"Update\"");
        let back = TeamPolicy::from_json(&update, TeamKind::Aspl, 3, &enc, &with).unwrap();
        assert_eq!(back.tables[0].baseline_mode(), RowBaseline::Update);
    }

    #[test]
    fn refuses_truncated_foreign_and_mismatched() {
        let enc = StateEncoding::default();
        let json = trained(TeamKind::Aspl, 3).to_json(&enc);
        let cut = &json[..json.len() / 2];
        assert!(matches!(
            TeamPolicy::from_json(cut, TeamKind::Aspl, 3, &enc, &learn()),
            Err(PolicyError::NotJson(_))
        ));
        assert_eq!(
            TeamPolicy::from_json("{\"hello\": 1}", TeamKind::Aspl, 3, &enc, &learn()),
            Err(PolicyError::Foreign)
        );
        let e = TeamPolicy::from_json(&json, TeamKind::Aspl, 5, &enc, &learn()).unwrap_err();
        assert!(
            e.to_string().contains("team size is 3 in the file but 5"),
            "{e}"
        );
        let e = TeamPolicy::from_json(&json, TeamKind::Q, 3, &enc, &learn()).unwrap_err();
        assert!(e.to_string().contains("team kind"), "{e}");
        let other = StateEncoding {
            pitch_bands: 4,
            ..StateEncoding::default()
        };
        let e = TeamPolicy::from_json(&json, TeamKind::Aspl, 3, &other, &learn()).unwrap_err();
        assert!(e.to_string().contains("state encoding"), "{e}");
        let v2 = json.replace("\"version\":1", "\"version\":2");
        assert_eq!(
            TeamPolicy::from_json(&v2, TeamKind::Aspl, 3, &enc, &learn()),
            Err(PolicyError::Version(2))
        );
    }
}
