//! The Replay section, shown instead of the match while a replay is open: what it is, play
//! and pause, speed, the timeline scrubber, a frame back and on, the next goal or shot; and
//! the recording buttons of the Files section.

use super::*;
use crate::front::REPLAY_SPEEDS;
use crate::replay::Kept;

pub(super) fn replay_section(ui: &mut egui::Ui, front: &mut Front) {
    let Some(p) = &front.replay else { return };
    let h = &p.replay.header;
    let kind = |t: Team| h.teams[t].kind.name();
    ui.label(format!(
        "{} · game {} · seed {} · {} v {} · {} {}",
        p.name,
        h.game + 1,
        h.seed,
        h.config.blue.size,
        h.config.yellow.size,
        p.len(),
        match h.kept {
            Kept::Game => "cycles".to_string(),
            Kept::Goals { before, .. } => format!("cycles around the goals ({before} before each)"),
        },
    ));
    ui.label(format!(
        "blue {} vs yellow {} · final score {} : {} · written by aspl-soccer {}",
        kind(Team::Blue),
        kind(Team::Yellow),
        p.replay.end.score[0],
        p.replay.end.score[1],
        h.crate_version
    ));
    let (playing, cursor, len, speed) = (p.playing, p.cursor(), p.len(), p.speed);
    let cycle = p.frame().cycle;
    ui.horizontal(|ui| {
        if ui.button(if playing { "Pause" } else { "Play" }).clicked() {
            front.apply(UiAction::SetPaused(playing));
        }
        if ui.button("< frame").clicked() {
            front.apply(UiAction::StepBack);
        }
        if ui.button("frame >").clicked() {
            front.apply(UiAction::StepCycle);
        }
        egui::ComboBox::from_id_salt("replay speed")
            .selected_text(format!("{speed}x"))
            .show_ui(ui, |ui| {
                for s in REPLAY_SPEEDS {
                    if ui.selectable_label(s == speed, format!("{s}x")).clicked() {
                        front.apply(UiAction::SetReplaySpeed(s));
                    }
                }
            });
    });
    let mut at = cursor;
    let slider = egui::Slider::new(&mut at, 0..=len.saturating_sub(1))
        .text(format!("cycle {cycle}"))
        .show_value(false);
    if ui.add(slider).changed() && at != cursor {
        front.apply(UiAction::SeekReplay(at));
    }
    ui.horizontal(|ui| {
        if ui.button("< goal").clicked() {
            front.apply(UiAction::PreviousGoal);
        }
        if ui.button("goal >").clicked() {
            front.apply(UiAction::NextGoal);
        }
        if ui.button("goal or shot >").clicked() {
            front.apply(UiAction::NextShot);
        }
        if ui.button("Close replay").clicked() {
            front.apply(UiAction::CloseReplay);
        }
    });
}

/// Start or stop recording the game on screen.
pub(super) fn record_button(ui: &mut egui::Ui, front: &mut Front) {
    let live = front.replay.is_none();
    match front.recording {
        Some(game) => {
            if ui
                .button(format!("Stop recording game {} and save", game + 1))
                .clicked()
            {
                front.apply(UiAction::StopRecording(None));
            }
        }
        None => {
            if ui
                .add_enabled(live, egui::Button::new("Record this game (R)"))
                .clicked()
            {
                front.apply(UiAction::StartRecording);
            }
        }
    }
}
