//! The two sides, a robot's identity, and [`PerTeam`]: the one shape of per-team data.

use std::ops::{Index, IndexMut};

use serde::{Deserialize, Serialize};

/// One of the two sides. MiroSot marks teams by their colour patches.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Team {
    /// Defends the goal at negative x, attacks +x.
    Blue,
    /// Defends the goal at positive x, attacks -x.
    Yellow,
}

impl Team {
    /// Both teams, Blue first: the canonical iteration order everywhere.
    pub const BOTH: [Team; 2] = [Team::Blue, Team::Yellow];

    /// +1 if this team attacks +x, -1 otherwise.
    pub fn attack_sign(self) -> f32 {
        match self {
            Team::Blue => 1.0,
            Team::Yellow => -1.0,
        }
    }

    /// The other team.
    pub fn opponent(self) -> Team {
        match self {
            Team::Blue => Team::Yellow,
            Team::Yellow => Team::Blue,
        }
    }

    /// 0 for Blue, 1 for Yellow: index into per-team arrays.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Lower-case name, as used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Team::Blue => "blue",
            Team::Yellow => "yellow",
        }
    }
}

/// Stable identity of a robot: its team and its shirt number (1-based).
/// Learned tables are keyed by this, never by an ECS entity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RobotId {
    /// The robot's team.
    pub team: Team,
    /// Shirt number, 1 to team size.
    pub number: u8,
}

/// One value per team, indexed by [`Team`] (Blue first). Serialized as a two-element list.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(transparent)]
pub struct PerTeam<T>(pub [T; 2]);

impl<T> PerTeam<T> {
    /// Blue's value, then Yellow's.
    pub fn new(blue: T, yellow: T) -> PerTeam<T> {
        PerTeam([blue, yellow])
    }

    /// The value of every team, from `f(team)`.
    pub fn from_fn(mut f: impl FnMut(Team) -> T) -> PerTeam<T> {
        PerTeam(Team::BOTH.map(&mut f))
    }

    /// Maps each team's value.
    pub fn map<U>(self, f: impl FnMut(T) -> U) -> PerTeam<U> {
        PerTeam(self.0.map(f))
    }

    /// References to both values.
    pub fn each_ref(&self) -> PerTeam<&T> {
        PerTeam(self.0.each_ref())
    }

    /// Each team with its value, Blue first.
    pub fn pairs(&self) -> impl Iterator<Item = (Team, &T)> {
        Team::BOTH.into_iter().zip(self.0.iter())
    }

    /// Each team with a mutable reference to its value, Blue first.
    pub fn pairs_mut(&mut self) -> impl Iterator<Item = (Team, &mut T)> {
        Team::BOTH.into_iter().zip(self.0.iter_mut())
    }

    /// The values, Blue first.
    pub fn iter(&self) -> std::slice::Iter<'_, T> {
        self.0.iter()
    }
}

impl<T> Index<Team> for PerTeam<T> {
    type Output = T;
    fn index(&self, team: Team) -> &T {
        &self.0[team.index()]
    }
}

impl<T> IndexMut<Team> for PerTeam<T> {
    fn index_mut(&mut self, team: Team) -> &mut T {
        &mut self.0[team.index()]
    }
}

impl<T> From<[T; 2]> for PerTeam<T> {
    fn from(a: [T; 2]) -> PerTeam<T> {
        PerTeam(a)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_team_indexes_by_team_and_serializes_as_a_list() {
        let mut p = PerTeam::new(1, 2);
        p[Team::Yellow] += 10;
        assert_eq!(p[Team::Blue], 1);
        assert_eq!(p[Team::Yellow], 12);
        assert_eq!(PerTeam::from_fn(Team::index), PerTeam::new(0, 1));
        assert_eq!(serde_json::to_string(&p).unwrap(), "[1,12]");
        let back: PerTeam<u32> = serde_json::from_str("[3,4]").unwrap();
        assert_eq!(back[Team::Yellow], 4);
    }
}
