//! `report.md`: the experiment in prose, tables and plots. Its sections, in order: the
//! paper's claims, the project's learning targets, the learning gain (with checkpoint
//! evaluation), the goals per block, Table 2, the arms (with variants), every seed's figures
//! and the time.

use std::fmt::Write as _;

use super::arms::focus_algorithm;
use super::curves::arm_curves_plot_stem;
use super::table2::{TABLE2_PLOT_STEM, TABLE2_TEAM_SIZE, Table2Source};
use super::{
    ClaimKind, LATE_CHECKPOINTS, Manifest, PEAK_HALF_WINDOW, Report, RunData, Timing,
    algorithm_name, arm_name, curves_plot_stem, eval_algorithms, gain_plot_stem, opponent_name, pm,
    pm_or_dash, reference_opponent, training_window,
};

/// Per team size: the runs' summed seconds (each run is single-threaded, every arm
/// counted) and, when one session played all of them, the span from the first start to
/// the last end.
pub fn size_timings(
    m: &Manifest,
    runs: &[RunData],
    timing: &Timing,
) -> Vec<(usize, f64, Option<f64>)> {
    m.team_sizes
        .iter()
        .map(|&n| {
            let rs: Vec<&RunData> = runs.iter().filter(|r| r.spec.team_size == n).collect();
            let cpu: f64 = rs.iter().map(|r| r.summary.wall_seconds).sum();
            let span = timing.sessions.iter().find_map(|s| {
                let t: Vec<_> = s.runs.iter().filter(|t| t.team_size == n).collect();
                (t.len() == rs.len()).then(|| {
                    let a = t.iter().map(|t| t.start_s).fold(f64::INFINITY, f64::min);
                    let b = t.iter().map(|t| t.end_s).fold(0.0, f64::max);
                    b - a
                })
            });
            (n, cpu, span)
        })
        .collect()
}

fn plural(n: u32) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The whole of `report.md`.
pub fn markdown(r: &Report, runs: &[RunData], timing: &Timing) -> String {
    let mut s = String::new();
    intro(&mut s, r);
    claims_sections(&mut s, r);
    gain_section(&mut s, r);
    curves_section(&mut s, r);
    table2_section(&mut s, r);
    arms_section(&mut s, r);
    super::per_seed::per_seed_section(&mut s, r);
    time_section(&mut s, r, runs, timing);
    s
}

fn intro(s: &mut String, r: &Report) {
    let m = &r.manifest;
    let name = |alg: usize| algorithm_name(m.matchup[alg]);
    let _ = writeln!(s, "# Experiment report\n");
    let _ = writeln!(
        s,
        "{} against {}, team sizes {}, {} seed{} each (base seed {}; sides swapped on odd seeds), \
         {} games of {} decision cycles per run, goals summed every {} games. \
         Means over seeds; ± is the 95 % confidence interval (Student's t, n − 1 degrees of \
         freedom), undefined with one seed.\n",
        name(0),
        name(1),
        m.team_sizes
            .iter()
            .map(|n| n.to_string())
            .collect::<Vec<_>>()
            .join(", "),
        m.seeds,
        plural(m.seeds),
        m.base_seed,
        m.games,
        m.cycles,
        m.block
    );
    if eval_algorithms(m).is_empty() {
        let _ = writeln!(
            s,
            "The runs have no frozen checkpoint evaluation (`eval.every` is 0, or the manifest \
             predates it): the learning gain and the learning targets that need it are not \
             reported, and Table 2 comes from the training games.\n"
        );
    } else {
        let e = &m.eval;
        let _ = writeln!(
            s,
            "Frozen checkpoint evaluation: at game 0, every {} games and the end of training, \
             each learning team's tables were frozen and played {} greedy game{}{} of {} \
             cycles against each reference opponent ({}), on the evaluation seed {}, the same \
             at every checkpoint.\n",
            e.every,
            e.games,
            plural(e.games),
            if e.ends_games > 0 {
                format!(
                    " ({} at game 0 and at the end, the two the gain is read from)",
                    e.ends_games
                )
            } else {
                String::new()
            },
            e.cycles,
            e.opponents
                .iter()
                .map(|&k| opponent_name(k))
                .collect::<Vec<_>>()
                .join(", "),
            e.seed
        );
    }
    if !m.variants.is_empty() {
        let _ = writeln!(
            s,
            "Arms: the base config (`runs/size-NN-seed-K`) and {} (`runs/NAME/…`), each over \
             the same team sizes and seeds; the sections before \"Arms\" are the base arm's.\n",
            m.variants
                .iter()
                .map(|v| format!("`{}`", v.name))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
}

fn claims_sections(s: &mut String, r: &Report) {
    let m = &r.manifest;
    let table = |s: &mut String, kinds: &[ClaimKind], head: &str| {
        let _ = writeln!(
            s,
            "| claim | {head} | measured | verdict |\n| --- | --- | --- | --- |"
        );
        for c in r.claims.iter().filter(|c| kinds.contains(&c.kind)) {
            let _ = writeln!(
                s,
                "| {} | {} | {} | **{}** |",
                c.claim,
                c.paper,
                c.measured,
                c.verdict_label()
            );
        }
    };
    if r.claims.iter().any(|c| c.kind == ClaimKind::Paper) {
        let _ = writeln!(s, "## The paper's claims\n");
        table(s, &[ClaimKind::Paper], "paper");
        let _ = writeln!(
            s,
            "\n*Reproduced*: in the claimed direction with the 95 % interval of the per-seed \
             difference excluding zero; *direction only*: right on average but not \
             significant (always so with one seed).{}\n",
            if m.team_sizes.contains(&3) {
                " Team size 3 (the paper's figure 5) comes with no numeric claim; its curves \
                 are below."
            } else {
                ""
            }
        );
    }
    if r.claims.iter().any(|c| c.kind != ClaimKind::Paper) {
        let _ = writeln!(s, "## The project's learning targets\n");
        let _ = writeln!(
            s,
            "A head-to-head training curve alone cannot tell learning from the opponent's \
             decline or from the rules' own strength (SPEC section 7), so the targets are \
             measured on the frozen checkpoint evaluation where they can be.\n"
        );
        table(s, &[ClaimKind::Target, ClaimKind::Measurement], "target");
        let _ = writeln!(
            s,
            "\n*Met*: the per-seed quantity is positive with its 95 % interval above zero; \
             *direction only*: positive on average only. \"Does not fall\" is met when every \
             seed's goals over the last {} training games (the last window scaled to as many \
             games if its last block is shorter) are at least those over the first, and \
             direction only when just the mean difference is. Pure Q's gain is a measurement \
             with no target.\n",
            training_window(m).games
        );
    }
}

fn gain_section(s: &mut String, r: &Report) {
    let m = &r.manifest;
    if r.gains.is_empty() {
        return;
    }
    let _ = writeln!(s, "## Learning gain (frozen checkpoint evaluation)\n");
    let _ = writeln!(
        s,
        "A run's frozen goal difference per game (goals for − against, over the checkpoint's \
         games) at game 0 (untrained tables), after all {} games, and its gain, the per-seed \
         difference of the two (`gain.csv`, every arm; every checkpoint in \
         `learning_gain.csv`). Verdict: *reproduced* when the gain's interval lies above \
         zero. *Late gain*: the mean over the last {LATE_CHECKPOINTS} checkpoints minus game \
         0, per seed, a steadier reading of the end of training than one checkpoint (not \
         the verdict's).\n",
        m.games
    );
    for &n in &m.team_sizes {
        let _ = writeln!(s, "### {n} v {n}\n");
        let _ = writeln!(
            s,
            "| algorithm | opponent | at game 0 | after {} games | gain | verdict | late gain |\n| --- | --- | --- | --- | --- | --- | --- |",
            m.games
        );
        for g in r.gains.iter().filter(|g| g.arm == 0 && g.team_size == n) {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | **{}** | {} |",
                algorithm_name(m.matchup[g.alg]),
                opponent_name(g.opponent),
                pm(&g.initial, 2),
                pm(&g.last, 2),
                pm(&g.gain, 2),
                g.verdict.label(),
                pm_or_dash(g.late.as_ref(), 2)
            );
        }
        let _ = writeln!(
            s,
            "\n![{n} v {n}: frozen goal difference]({}.png)\n",
            gain_plot_stem(m, 0, n)
        );
    }
}

fn curves_section(s: &mut String, r: &Report) {
    let m = &r.manifest;
    let name = |alg: usize| algorithm_name(m.matchup[alg]);
    let _ = writeln!(s, "## Goals per block\n");
    let _ = writeln!(
        s,
        "| team size | total goals {} | total goals {} | peak game {} | peak game {} |\n| --- | --- | --- | --- | --- |",
        name(0),
        name(1),
        name(0),
        name(1)
    );
    for (n, t) in &r.totals {
        let p = |alg: usize| {
            r.peaks
                .iter()
                .find(|p| p.team_size == *n && p.alg == alg)
                .map(|p| pm(&p.game, 0))
                .unwrap_or_default()
        };
        let _ = writeln!(
            s,
            "| {n} v {n} | {} | {} | {} | {} |",
            pm(&t[0], 0),
            pm(&t[1], 0),
            p(0),
            p(1)
        );
    }
    let _ = writeln!(
        s,
        "\nThe peak game is where a run's curve, averaged over {} neighbouring blocks, is \
         highest (the end of that block), averaged over seeds (`games_to_max.csv`, which \
         also gives the peak of the mean curve). `curves.csv` holds every block.\n",
        2 * PEAK_HALF_WINDOW + 1
    );
    for &n in &m.team_sizes {
        let stem = curves_plot_stem(n);
        let _ = writeln!(s, "![{n} v {n}]({stem}.png)\n");
    }
}

fn table2_section(s: &mut String, r: &Report) {
    let m = &r.manifest;
    if r.table2.is_empty() {
        return;
    }
    let _ = writeln!(s, "## Table 2 ({TABLE2_TEAM_SIZE} v {TABLE2_TEAM_SIZE})\n");
    let definitions = "shots that scored per 100 shots, passes completed per 100 passes, \
         own-team collision episodes per 100 attempts (shots + passes; the paper does not say \
         what it counted collisions against) and per minute of play. Shots, passes and \
         collisions are counted by their geometry, the same way for both algorithms \
         (SPEC section 7)";
    match r.table2_source {
        Table2Source::Eval {
            opponent,
            from_games,
            games_trained,
        } => {
            let pooled: u32 = m
                .eval
                .checkpoints(m.games)
                .into_iter()
                .filter(|g| (from_games..=games_trained).contains(g))
                .map(|g| m.eval.games_at(g, m.games))
                .sum();
            let when = if from_games == games_trained {
                format!("the checkpoint after {games_trained} games")
            } else {
                format!("the checkpoints after {from_games} to {games_trained} games")
            };
            let _ = writeln!(
                s,
                "Measured on the frozen, greedy teams of the last quarter of training ({when}, \
                 {} game{} of {} cycles in all) against the common opponent {}, against which \
                 both algorithms make attempts (against scripted the frozen teams hardly shoot \
                 or pass); each run's counts pooled into one value: {definitions}.\n",
                pooled,
                plural(pooled),
                m.eval.cycles,
                opponent_name(opponent),
            );
        }
        Table2Source::Training { blocks, of } => {
            let _ = writeln!(
                s,
                "**Fallback:** this experiment has no frozen checkpoint evaluation, so Table 2 \
                 is counted in the training games themselves (the head-to-head match-up, \
                 while the teams still learn), over the last {blocks} of {of} blocks, not on \
                 frozen teams against a common opponent as SPEC section 7 asks. Figures: \
                 {definitions}.\n"
            );
        }
    }
    let _ = writeln!(
        s,
        "| metric | algorithm | paper | measured |\n| --- | --- | --- | --- |"
    );
    for t in &r.table2 {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            t.metric.replace('_', " "),
            algorithm_name(m.matchup[t.alg]),
            t.paper
                .map(|p| format!("{p:.0}"))
                .unwrap_or_else(|| "–".into()),
            t.measured
                .as_ref()
                .map(|x| pm(x, 1))
                .unwrap_or_else(|| "no attempts".into())
        );
    }
    let _ = writeln!(s, "\n![Table 2]({TABLE2_PLOT_STEM}.png)\n");
}

fn arms_section(s: &mut String, r: &Report) {
    let m = &r.manifest;
    if r.arms.is_empty() {
        return;
    }
    let f = focus_algorithm(m);
    let fname = algorithm_name(m.matchup[f]);
    let oname = algorithm_name(m.matchup[1 - f]);
    let evaluated = eval_algorithms(m);
    let reference = reference_opponent(m).filter(|_| evaluated.contains(&f));
    let k = training_window(m).games;
    let _ = writeln!(s, "## Arms\n");
    match reference {
        Some(opp) => {
            let _ = writeln!(
                s,
                "Per arm: {fname}'s learning gain vs {ref_} (at the end, and late: over the last \
                 {late} checkpoints), its frozen goal difference per game \
                 after training vs each reference opponent, {oname}'s vs {ref_}, {fname}'s \
                 training goals over the first and the last {k} games, and the paired \
                 difference arm − base of {fname}'s final frozen goal difference vs {ref_} \
                 (the runs of one seed index play the same seed on the same sides in every \
                 arm): *better* or *worse* when its 95 % interval excludes zero. All of it is \
                 in `arms.csv`.\n",
                ref_ = opponent_name(opp),
                late = super::gain::LATE_CHECKPOINTS
            );
        }
        None => {
            let _ = writeln!(
                s,
                "Without checkpoint evaluation the arms are compared on {fname}'s training \
                 goals only (the first and the last {k} games); `arms.csv` holds them.\n"
            );
        }
    }
    for &n in &m.team_sizes {
        let _ = writeln!(s, "### {n} v {n}\n");
        let mut head = vec!["arm".to_string()];
        if let Some(opp) = reference {
            head.push(format!("{fname} gain vs {}", opponent_name(opp)));
            head.push("late gain".into());
            for &o in &m.eval.opponents {
                head.push(format!("{fname} final vs {}", opponent_name(o)));
            }
            if evaluated.contains(&(1 - f)) {
                head.push(format!("{oname} final vs {}", opponent_name(opp)));
            }
        }
        head.push(format!("{fname} goals, first {k} games"));
        head.push(format!("{fname} goals, last {k} games"));
        if reference.is_some() {
            head.push("arm − base (final)".into());
            head.push("verdict".into());
        }
        let _ = writeln!(
            s,
            "| {} |\n|{}",
            head.join(" | "),
            " --- |".repeat(head.len())
        );
        for a in r.arms.iter().filter(|a| a.team_size == n) {
            let mut row = vec![format!("`{}`", arm_name(m, a.arm))];
            if reference.is_some() {
                row.push(pm_or_dash(a.gain.as_ref(), 2));
                row.push(pm_or_dash(a.late_gain.as_ref(), 2));
                for o in &m.eval.opponents {
                    let x = a.finals.iter().find(|(k, _)| k == o);
                    row.push(pm_or_dash(x.and_then(|(_, x)| x.as_ref()), 2));
                }
                if evaluated.contains(&(1 - f)) {
                    row.push(pm_or_dash(a.other_final.as_ref(), 2));
                }
            }
            row.push(pm(&a.train_first, 1));
            row.push(pm(&a.train_last, 1));
            if reference.is_some() {
                row.push(pm_or_dash(a.vs_base.as_ref(), 2));
                row.push(
                    a.verdict
                        .map_or_else(|| "–".into(), |v| format!("**{}**", v.label())),
                );
            }
            let _ = writeln!(s, "| {} |", row.join(" | "));
        }
        let _ = writeln!(s);
    }
    let with_gain = !evaluated.is_empty();
    let plots: Vec<String> = (1..=m.variants.len())
        .flat_map(|arm| {
            m.team_sizes.iter().flat_map(move |&n| {
                let mut v = vec![format!(
                    "[{} {n} v {n} goals]({}.png)",
                    arm_name(m, arm),
                    arm_curves_plot_stem(m, arm, n)
                )];
                if with_gain {
                    v.push(format!(
                        "[{} {n} v {n} gain]({}.png)",
                        arm_name(m, arm),
                        gain_plot_stem(m, arm, n)
                    ));
                }
                v
            })
        })
        .collect();
    let _ = writeln!(s, "The variant arms' plots: {}.\n", plots.join(", "));
}

fn time_section(s: &mut String, r: &Report, runs: &[RunData], timing: &Timing) {
    let m = &r.manifest;
    let _ = writeln!(s, "## Time\n");
    let _ = writeln!(
        s,
        "| team size | runs | run seconds (sum) | wall span | cycles per second |\n| --- | --- | --- | --- | --- |"
    );
    for (n, cpu, span) in size_timings(m, runs, timing) {
        let rs: Vec<&RunData> = runs.iter().filter(|r| r.spec.team_size == n).collect();
        let cycles: u64 = rs.iter().map(|r| r.summary.cycles).sum();
        let _ = writeln!(
            s,
            "| {n} v {n} | {} | {cpu:.0} | {} | {:.0} |",
            rs.len(),
            span.map(|x| format!("{x:.0} s"))
                .unwrap_or_else(|| "–".into()),
            cycles as f64 / cpu.max(1e-9)
        );
    }
    for (i, sess) in timing.sessions.iter().enumerate() {
        let _ = writeln!(
            s,
            "\nSession {}: {} runs on {} worker thread{}{}, {:.0} s wall clock.",
            i + 1,
            sess.runs.len(),
            sess.jobs,
            if sess.jobs == 1 { "" } else { "s" },
            sess.shard
                .as_ref()
                .map(|k| format!(" (shard {k})"))
                .unwrap_or_default(),
            sess.wall_seconds
        );
    }
    let _ = writeln!(
        s,
        "\nA run's seconds are its own wall-clock time on one thread (training cycles per \
         second, the checkpoint evaluation's time included); runs in parallel share the \
         machine, so the wall span of a team size overlaps the others'."
    );
}
