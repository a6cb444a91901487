//! The Q-learning lesson: train live on FrozenLake, watch the table fill in (four values per
//! cell, the greedy arrows, the cell just updated with the update's numbers), follow the
//! return curve and the goal counts, and keep, export or import the result. What it shows
//! comes from the model's [`QLearningView`].

use std::cell::RefCell;
use std::rc::Rc;

use icepole_lessons::files::saved_run::{self, SavedRun};
use icepole_lessons::python::q_learning::values as python_values;
use icepole_lessons::python::{Tag, templates::Q_LEARNING};
use icepole_lessons::q_learning::agent_table::agent_table;
use icepole_lessons::q_learning::lab::{Lab, Mode, Snapshot};
use icepole_lessons::q_learning::view::QLearningView;
use icepole_lessons::q_learning::{predictions, row_only, shaped_reward};
use yew::prelude::*;

use super::agent_table_view::agent_table_view;
use super::compare_panel::CompareRuns;
use super::files_panel::QFiles;
use super::training_loop::{save, use_optimum_search, use_training_loop};
use super::update_panel::{QUpdatePanel, use_readable_update};
use crate::draw::charts::q_learning::{draw_goal_counts, draw_returns};
use crate::lessons::props::LessonProps;
use crate::platform::{media, storage};
use crate::widgets::chart_canvas::{ChartCanvas, DrawChart};
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::hyper_fields::HyperFields;
use crate::widgets::lake_canvas::LakeCanvas;
use crate::widgets::lake_fields::{LakeFields, use_map_notice};
use crate::widgets::lesson_text::LessonText;
use crate::widgets::play_controls::PlayControls;
use crate::widgets::prediction::Prediction;
use crate::widgets::speed_field::SpeedField;

/// The lesson.
#[function_component(QLearningLesson)]
pub fn q_learning_lesson(props: &LessonProps) -> Html {
    let s = props.settings.clone();
    let (map, map_error) = s.map.build_or_default(s.seed);
    use_map_notice(&s, map_error, props.on_notice.clone());
    let map_text = map.to_string();
    let key = saved_run::run_key(&s, &map_text);
    let restore = {
        let (map, s, key) = (map.clone(), s.clone(), key.clone());
        use_memo(key, move |key| {
            let cells = map.len();
            // A stored run that cannot be read is reported and left as it is.
            let (restored, unreadable) = match storage::keeping()
                .then(|| storage::load(saved_run::KEY))
                .flatten()
                .map(|text| SavedRun::read(&text, key, cells))
            {
                Some(Ok(run)) => (run.and_then(|run| Snapshot::restored(run, cells)), None),
                Some(Err(why)) => (None, Some(why)),
                None => (None, None),
            };
            (
                Rc::new(RefCell::new(Lab::new(map, &s, restored))),
                unreadable,
            )
        })
    };
    let lab: Rc<RefCell<Lab>> = restore.0.clone();
    let unreadable = restore.1.clone();
    let mode = use_state(|| Mode::Idle);
    let refresh = use_force_update();
    use_training_loop(
        lab.clone(),
        mode.clone(),
        s.speed,
        key.clone(),
        s.workers,
        refresh.clone(),
    );
    use_optimum_search(lab.clone(), key.clone(), refresh.clone());

    let start = |next: Mode| {
        let (lab, mode) = (lab.clone(), mode.clone());
        Callback::from(move |_: MouseEvent| {
            if lab.borrow_mut().start() {
                mode.set(next);
            }
        })
    };
    let running = *mode != Mode::Idle;
    let on_toggle = if running {
        let (mode, lab, key) = (mode.clone(), lab.clone(), key.clone());
        Callback::from(move |_: MouseEvent| {
            mode.set(Mode::Idle);
            save(&lab.borrow(), &key);
        })
    } else {
        start(Mode::Animating)
    };
    let on_fast = start(Mode::Fast);
    let act = |f: Rc<dyn Fn(&mut Lab)>| {
        let (mode, lab, refresh) = (mode.clone(), lab.clone(), refresh.clone());
        Callback::from(move |_: MouseEvent| {
            mode.set(Mode::Idle);
            f(&mut lab.borrow_mut());
            refresh.force_update();
        })
    };
    let on_step = act(Rc::new(Lab::step));
    let on_reset = {
        let (map, s) = (map.clone(), s.clone());
        act(Rc::new(move |l: &mut Lab| {
            storage::forget(saved_run::KEY);
            l.reset(map.clone(), &s);
        }))
    };
    let on_import = {
        let (lab, refresh) = (lab.clone(), refresh.clone());
        Callback::from(move |snapshot: Snapshot| {
            lab.borrow_mut().show(snapshot);
            refresh.force_update();
        })
    };

    let preset = |slippery: bool| {
        let (on_change, s) = (props.on_change.clone(), s.clone());
        Callback::from(move |_: MouseEvent| on_change.emit(predictions::lesson_run(&s, slippery)))
    };
    let episodes = s.episodes as usize;
    let l = lab.borrow();
    let chart_version = l.chart_version;
    let view = QLearningView::of(&l, &map, episodes);
    let table = l.table().cloned();
    drop(l);

    let shown_update =
        use_readable_update(view.update, (*mode == Mode::Animating).then_some(s.speed));
    let summary = view.summary(episodes);
    let agent_view = use_state(|| false);
    let on_agent_view = {
        let agent_view = agent_view.clone();
        Callback::from(move |_: Event| agent_view.set(!*agent_view))
    };
    let (active, values) = match view.update {
        Some(u) => (
            Some(Tag::Update),
            vec![
                ("s".to_string(), u.state.to_string()),
                ("a".to_string(), u.action.to_string()),
                ("r".to_string(), u.reward.to_string()),
                ("s1".to_string(), u.next_state.to_string()),
                (
                    "Q[s, a]".to_string(),
                    format!("{:.4} -> {:.4}", u.old_q, u.new_q),
                ),
            ],
        ),
        None => (None, Vec::new()),
    };
    let dark = media::prefers_dark();
    let returns = Rc::new(view.returns.clone());
    let draw_returns_fn: DrawChart = {
        let (r, optimum) = (
            returns.clone(),
            view.optimum.zip(view.optimum_legend.clone()),
        );
        Rc::new(move |c| {
            let optimum = optimum.as_ref().map(|(v, text)| (*v, text.as_str()));
            draw_returns(c, &r, episodes, optimum, dark)
        })
    };
    let draw_counts_fn: DrawChart = {
        let (counts, bucket) = (view.counts.clone(), view.bucket);
        Rc::new(move |c| draw_goal_counts(c, &counts, bucket, dark))
    };
    let embed = s.is_embedded();
    html! {
        <article class="lesson-body q-learning">
            if !embed {
                <h2>{ "Q-learning" }</h2>
                <LessonText part="qlearning/intro" />
                <div class="prompts">
                    <Prediction key={format!("firm-{}", s.seed)} question={predictions::firm_question(s.seed)}
                        run={{ let seed = s.seed; Callback::from(move |()| Ok(predictions::firm_outcome(seed))) }} />
                    <Prediction key={format!("slippery-{}", s.seed)} question={predictions::slippery_question(s.seed)}
                        run={{ let seed = s.seed; Callback::from(move |()| Ok(predictions::slippery_outcome(seed))) }} />
                </div>
            }
            if s.shows("training") {
            <div class="widget q-widget" data-widget="training">
                <div class="field inline">
                    <input id="q-field-agent-view" type="checkbox" checked={*agent_view} onchange={on_agent_view} />
                    <label for="q-field-agent-view">{ "See it as the agent does: numbers only" }</label>
                </div>
                if *agent_view {
                    { agent_table_view(&agent_table(&view, map.len())) }
                } else {
                    <div class="q-grid-and-numbers">
                        <LakeCanvas picture={view.picture.clone()} label={view.grid_label(&map)}
                            size={if map.cols() > 4 { 560 } else { 420 }} id="q-canvas" />
                        <QUpdatePanel update={shown_update} map={map.clone()} alpha={s.alpha} gamma={s.gamma} />
                    </div>
                }
                <PlayControls label="Training" playing={running} play_label="Train"
                    {on_toggle} on_step={Some(on_step)} step_disabled={running} {on_reset}>
                    <button type="button" onclick={on_fast} disabled={*mode == Mode::Fast}
                        aria-label="Fast: run the remaining episodes without drawing each step">{ "Fast" }</button>
                </PlayControls>
                <div class="button-row" role="group" aria-label="The lesson's two runs">
                    <button type="button" onclick={preset(false)} disabled={running}>{ "Lesson run 1: firm ice" }</button>
                    <button type="button" onclick={preset(true)} disabled={running}>{ "Lesson run 2: slippery ice" }</button>
                </div>
                <label for="q-progress" class="progress-label">{ "Training progress" }</label>
                <progress id="q-progress" max="1" value={view.progress.to_string()}
                    data-episodes={view.returns.len().to_string()}>{ format!("{:.0}%", view.progress * 100.0) }</progress>
                <p class="status" id="q-summary" role="status">{ summary.clone() }</p>
                if let Some(note) = view.table_note() { <p class="note" id="q-table-note">{ note }</p> }
                if let Some(line) = view.rewards_line() {
                    <p class="rewards-line"><span>{ "The lesson's summary line: " }</span><code id="q-rewards-line">{ line }</code></p>
                }
                if let Some(o) = view.origin.clone() { <p class="note" id="q-origin">{ format!("Showing a Q-table {o}. Train starts a fresh run from the seed.") }</p> }
                if let Some(why) = unreadable { <p class="note" id="q-unreadable">{ format!("The run stored in this browser could not be read ({why}); it was left as it is, and a new run replaces it when you train.") }</p> }
                if let Some(why) = view.no_optimum.clone() { <p class="note" id="q-no-optimum">{ format!("No optimum line: {why}.") }</p> }
                if let Some(e) = view.error.clone() { <p class="error" role="alert">{ format!("These settings cannot be trained: {e}.") }</p> }
                <SpeedField settings={s.clone()} on_change={props.on_change.clone()} />
                <div class="charts">
                    <ChartCanvas id="returns-chart" version={chart_version} draw={draw_returns_fn}
                        label={format!("Chart of the return per episode with its 50-episode moving average and the optimum line. {summary}")} />
                    <ChartCanvas id="goals-chart" version={chart_version} draw={draw_counts_fn}
                        label={view.counts_label()} />
                </div>
                { code_panel(CodePanelProps {
                    id: "q-code".into(),
                    template: Q_LEARNING.into(),
                    values: python_values(&map, &s),
                    active,
                    live: values,
                    idle: None,
                    file_name: format!("icepole-qlearning-seed-{}.py", s.seed).into(),
                }) }
                <QFiles q={table} returns={returns} map_text={map_text.clone()}
                    slippery={s.slippery} seed={s.seed} on_import={on_import} />
            </div>
            <HyperFields settings={s.clone()} on_change={props.on_change.clone()} disabled={running} />
            <LakeFields settings={s.clone()} on_change={props.on_change.clone()} disabled={running} />
            }
            if !embed {
                <LessonText part="qlearning/seeds" />
            }
            if s.shows("compare") {
                <CompareRuns settings={s.clone()} />
            }
            if !embed {
                <LessonText part="qlearning/reward-design" />
                <Prediction key={format!("bonus-{}", s.seed)} question={shaped_reward::question(s.seed)}
                    run={{ let seed = s.seed; Callback::from(move |()| shaped_reward::outcome(seed)) }} />
                <LessonText part="qlearning/pomdp" />
                <Prediction key={format!("row-{}", s.seed)} question={row_only::question(s.seed)}
                    run={{ let seed = s.seed; Callback::from(move |()| row_only::outcome(seed)) }} />
            }
        </article>
    }
}
