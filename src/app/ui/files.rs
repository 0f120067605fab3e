//! The Files section: load and save the config and the policies (paths on the desktop, downloads and the file picker in the browser).

use super::*;

/// In the browser: downloads and the file picker instead of paths.
#[cfg(target_arch = "wasm32")]
pub(super) fn files_section(ui: &mut egui::Ui, front: &mut Front, _state: &mut PanelState) {
    use crate::app::web::{FileKind, Request, request};
    ui.label("Config (RON)");
    ui.horizontal(|ui| {
        if ui.button("Open…").clicked() {
            request(Request::Open(FileKind::Config));
        }
        if ui.button("Download").clicked() {
            request(Request::Save(FileKind::Config));
        }
    });
    ui.label("Replay (.replay.gz, from `--record` or Record)");
    ui.horizontal(|ui| {
        if ui.button("Open…").clicked() {
            request(Request::Open(FileKind::Replay));
        }
        record_button(ui, front);
    });
    for team in Team::BOTH {
        ui.colored_label(
            to_egui(team_color(team)),
            format!("{} policy (JSON, as `train` writes; .gz too)", team.name()),
        );
        ui.horizontal(|ui| {
            if ui.button("Open…").clicked() {
                request(Request::Open(FileKind::Policy(team)));
            }
            if ui.button("Download").clicked() {
                request(Request::Save(FileKind::Policy(team)));
            }
            if ui.button("Forget (untrained)").clicked() {
                front.apply(UiAction::ForgetPolicy(team));
            }
        });
    }
}

#[cfg(not(target_arch = "wasm32"))]
pub(super) fn files_section(ui: &mut egui::Ui, front: &mut Front, state: &mut PanelState) {
    ui.label("Replay (.replay.gz, from `--record` or Record; or drop one on the window)");
    ui.text_edit_singleline(&mut state.replay_path);
    ui.horizontal(|ui| {
        if ui.button("Open replay").clicked() {
            front.apply(UiAction::OpenReplay(state.replay_path.clone().into()));
        }
        record_button(ui, front);
    });
    ui.label("Config (RON)");
    ui.text_edit_singleline(&mut state.config_path);
    ui.horizontal(|ui| {
        if ui.button("Load config").clicked() {
            front.apply(UiAction::LoadConfig(state.config_path.clone().into()));
        }
        if ui.button("Save config").clicked() {
            front.apply(UiAction::SaveConfig(state.config_path.clone().into()));
        }
    });
    for team in Team::BOTH {
        ui.colored_label(
            to_egui(team_color(team)),
            format!("{} policy (JSON, as `train` writes)", team.name()),
        );
        ui.text_edit_singleline(&mut state.policy_paths[team.index()]);
        ui.horizontal(|ui| {
            let path = state.policy_paths[team.index()].clone();
            if ui.button("Load").clicked() {
                front.apply(UiAction::LoadPolicy(team, path.clone().into()));
            }
            if ui.button("Save").clicked() {
                front.apply(UiAction::SavePolicy(team, path.into()));
            }
            if ui.button("Forget (untrained)").clicked() {
                front.apply(UiAction::ForgetPolicy(team));
            }
        });
    }
}
