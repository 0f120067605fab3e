//! The Match section: team sizes and kinds, seed, learning switches, speed, new game; the overlays.

use super::*;

pub(super) fn kind_combo(ui: &mut egui::Ui, front: &mut Front, team: Team) {
    let mut kind = front.config().team(team).kind;
    egui::ComboBox::from_id_salt(("kind", team.index()))
        .selected_text(kind.name())
        .show_ui(ui, |ui| {
            // `external` robots wait for actions from the Python API: nothing to pick here.
            for k in TeamKind::ALL
                .into_iter()
                .filter(|&k| k != TeamKind::External)
            {
                ui.selectable_value(&mut kind, k, k.name());
            }
        });
    if kind != front.config().team(team).kind {
        front.apply(UiAction::SetKind(team, kind));
    }
}

pub(super) fn match_section(ui: &mut egui::Ui, front: &mut Front, state: &mut PanelState) {
    ui.horizontal(|ui| {
        ui.label("Team size");
        let size = front.config().blue.size;
        for n in TEAM_SIZES {
            if ui.selectable_label(size == n, n.to_string()).clicked() && size != n {
                front.apply(UiAction::SetTeamSize(n));
            }
        }
    });
    egui::Grid::new("kinds").show(ui, |ui| {
        for team in Team::BOTH {
            ui.colored_label(to_egui(team_color(team)), team.name());
            kind_combo(ui, front, team);
            let mut on = front.learning(team);
            let learns = front.config().team(team).kind.learns();
            if ui
                .add_enabled(learns, egui::Checkbox::new(&mut on, "train live"))
                .changed()
            {
                front.apply(UiAction::SetLearning(team, on));
            }
            ui.end_row();
        }
    });
    ui.horizontal(|ui| {
        if ui.button("New game").clicked() {
            front.apply(UiAction::NewGame);
        }
        let label = if front.paused { "Run" } else { "Pause" };
        if ui.button(label).clicked() {
            let p = !front.paused;
            front.apply(UiAction::SetPaused(p));
        }
        if ui.button("Step cycle").clicked() {
            front.apply(UiAction::StepCycle);
        }
    });
    ui.horizontal(|ui| {
        ui.label("Speed");
        for s in Speed::ALL {
            if ui.selectable_label(front.speed == s, s.label()).clicked() {
                front.apply(UiAction::SetSpeed(s));
            }
        }
    });
    ui.horizontal(|ui| {
        ui.label("Seed");
        if state.seed_text.is_empty() {
            state.seed_text = front.config().seed.to_string();
        }
        let r = ui.add(egui::TextEdit::singleline(&mut state.seed_text).desired_width(120.0));
        if ui.button("Apply").clicked()
            || (r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)))
        {
            match state.seed_text.trim().parse::<u64>() {
                Ok(seed) => front.apply(UiAction::SetSeed(seed)),
                Err(_) => {
                    front.message = Some(crate::front::Message {
                        text: format!("seed `{}` is not a whole number", state.seed_text),
                        error: true,
                    });
                }
            }
        }
    });
    if front.draft != *front.config() && ui.button("Apply the draft config (new match)").clicked() {
        front.apply(UiAction::Rebuild);
    }
}

pub(super) fn overlay_section(ui: &mut egui::Ui, o: &mut Overlays) {
    ui.checkbox(&mut o.levels, "Level rings (L)");
    ui.checkbox(&mut o.labels, "Numbers and levels");
    ui.checkbox(&mut o.field, "Potential field of the selected robot (F)");
    ui.checkbox(&mut o.view_range, "View ranges (V)");
    ui.checkbox(&mut o.trail, "Ball trail (T)");
    ui.checkbox(&mut o.kicks, "Kicks and passes (K)");
    ui.checkbox(&mut o.collisions, "Collisions (C)");
    ui.label("Levels:");
    for level in Level::ALL {
        ui.colored_label(
            to_egui(level_color(level)),
            format!("{} {}", level.number(), level.name()),
        );
    }
}
