//! The Learning section: the hyper-parameters, and the β of the running match.

use super::*;

pub(super) fn learning_section(ui: &mut egui::Ui, front: &mut Front, cache: &ViewCache) {
    let d = crate::logic::qlearning::LearnConfig::default();
    let l = &mut front.draft.learning;
    slider(ui, &mut l.alpha, 0.01..=1.0, "α", d.alpha);
    slider(ui, &mut l.gamma, 0.0..=1.0, "γ", d.gamma);
    slider(ui, &mut l.lambda, 0.01..=0.99, "λ", d.lambda);
    slider(ui, &mut l.beta_start, 0.0..=100.0, "β start", d.beta_start);
    slider(ui, &mut l.beta_end, 0.0..=200.0, "β end", d.beta_end);
    ui.horizontal(|ui| {
        ui.add(egui::Slider::new(&mut l.phase_games, 1..=100).text("phase (games)"));
        ui.label(format!("default {}", d.phase_games));
    });
    ui.horizontal(|ui| {
        ui.add(egui::Slider::new(&mut l.h_max, 1..=1000).text("H_max"));
        ui.label(format!("default {} (new match)", d.h_max));
    });
    if front.draft.q_learning.is_some() {
        ui.label("Pure Q learns by the config's own q_learning, not by these.");
    }
    if ui.button("Reset learning").clicked() {
        front.apply(UiAction::ResetLearning);
    }
    let robots = &cache.robots;
    for team in Team::BOTH {
        let learners: Vec<String> = robots
            .iter()
            .filter(|r| r.id.team == team && r.learning)
            .map(|r| r.id.number.to_string())
            .collect();
        ui.colored_label(
            to_egui(team_color(team)),
            format!(
                "{}: {}",
                team.name(),
                if !front.learning(team) {
                    "not learning (greedy)".to_string()
                } else if learners.is_empty() {
                    "learning from the next game".to_string()
                } else {
                    format!("learning now: robot {}", learners.join(", "))
                }
            ),
        );
    }
}
