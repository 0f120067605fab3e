//! A session's recorder: after every physics step it looks at the world and keeps a
//! [`replay::Frame`] per decision cycle (see [`crate::replay`] for what a frame holds and
//! when its poses are sampled). It only reads the world, so a recorded game plays the same
//! bits as an unrecorded one (a test compares them).

use bevy::prelude::*;

use super::{AsplLevel, Ball, ChosenAction, MatchState, Robot, StepEvents, pose};
use crate::logic::aspl::SUBSPACE;
use crate::logic::attempts::KickClass;
use crate::logic::team::RobotId;
use crate::replay::{self, Event, KickKind, Pose, to_mm};

/// The frames recorded so far.
#[derive(Default)]
pub(super) struct Recorder {
    frames: Vec<replay::Frame>,
    /// The cycle being recorded: its events still come.
    open: Option<replay::Frame>,
    /// A kick-off comes at the next step (a game's start or a trial's end).
    kick_off_next: bool,
    robots: Vec<(RobotId, Pose)>,
}

type RobotQuery<'w> = QueryState<(&'w Robot, &'w Transform, &'w AsplLevel, &'w ChosenAction)>;
type BallQuery<'w> = QueryState<&'w Transform, With<Ball>>;

impl Recorder {
    /// A recorder whose first step kicks off when `kick_off_next`.
    pub(super) fn new(kick_off_next: bool) -> Recorder {
        Recorder {
            kick_off_next,
            ..Recorder::default()
        }
    }

    /// Looks at the step that just ran (with the stepping loop's own query states).
    pub(super) fn after_step(
        &mut self,
        world: &mut World,
        robots: &mut RobotQuery,
        ball: &mut BallQuery,
    ) {
        let state = world.resource::<MatchState>();
        if state.decision_step {
            let spc = u64::from(world.resource::<super::MatchConfig>().steps_per_cycle);
            let cycle = ((state.step.max(1) - 1) / spc) as u32;
            let score = state.score.map(|s| s.min(u32::from(u16::MAX)) as u16);
            self.frames.extend(self.open.take());
            self.robots.clear();
            self.robots
                .extend(robots.iter(world).map(|(r, t, level, chosen)| {
                    let (pos, heading) = pose(t);
                    let action = chosen.level.index() * SUBSPACE + chosen.action;
                    (
                        r.id,
                        Pose::new(pos, heading, level.0.index() as u8, action as u8),
                    )
                }));
            self.robots.sort_by_key(|(id, _)| *id);
            let at = ball
                .single(world)
                .map_or(Vec2::ZERO, |t| t.translation.truncate());
            self.open = Some(replay::Frame {
                cycle,
                score,
                ball: [to_mm(at.x), to_mm(at.y)],
                robots: self.robots.iter().map(|(_, p)| *p).collect(),
                events: Vec::new(),
            });
        }
        let Some(frame) = self.open.as_mut() else {
            // Recording began mid-cycle: the first frame is the next cycle's.
            self.kick_off_next = world.resource::<StepEvents>().trial_end.is_some();
            return;
        };
        if std::mem::take(&mut self.kick_off_next) {
            frame.events.push(Event::KickOff);
        }
        let events = world.resource::<StepEvents>();
        for k in &events.kicks {
            let Ok(robot) = self.robots.binary_search_by_key(&k.by, |(id, _)| *id) else {
                continue;
            };
            let kind = match k.class {
                KickClass::Shot => KickKind::Shot,
                KickClass::Pass { to } => KickKind::Pass(to),
                KickClass::Other => KickKind::Other,
            };
            frame.events.push(Event::Kick {
                robot: robot as u8,
                kind,
            });
        }
        for c in &events.collisions {
            frame.events.push(Event::Collision {
                x: to_mm(c.x),
                y: to_mm(c.y),
            });
        }
        if let Some(end) = events.trial_end {
            frame.events.push(match end.scorer {
                Some(team) => Event::Goal(team),
                None => Event::TimeOut,
            });
            self.kick_off_next = true;
        }
    }

    /// Every frame recorded, the open one included.
    pub(super) fn finish(mut self) -> Vec<replay::Frame> {
        self.frames.extend(self.open.take());
        self.frames
    }
}
