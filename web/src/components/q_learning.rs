//! The Q-learning lesson: train live on FrozenLake, watch the table fill in (four values per
//! cell, the greedy arrows, the cell just updated with the update's numbers), follow the
//! return curve and the goal counts, and keep, export or import the result.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::agents::{QTable, bucket_goal_counts};
use yew::prelude::*;

use crate::browser;
use crate::charts::qlearning::{draw_goal_counts, draw_returns};
use crate::components::chart_canvas::{ChartCanvas, DrawChart};
use crate::components::compare_runs::CompareRuns;
use crate::components::frozen_lake::{map_or_default, use_map_notice};
use crate::components::hyper_fields::HyperFields;
use crate::components::lake_canvas::{GridPicture, LakeCanvas};
use crate::components::lesson_view::LessonProps;
use crate::components::q_files::QFiles;
use crate::components::q_lab::{Lab, Mode, Snapshot, save, use_training_loop};
use crate::components::q_update::QUpdatePanel;
use crate::components::run_fields::RunFields;
use crate::components::speed_field::SpeedField;
use crate::saved_run::{self, SavedRun};
use crate::training::Training;

/// The lesson.
#[function_component(QLearningLesson)]
pub fn q_learning_lesson(props: &LessonProps) -> Html {
    let s = props.settings.clone();
    let (map, map_error) = map_or_default(&s);
    use_map_notice(&s, map_error, props.on_notice.clone());
    let map_text = map.to_string();
    let key = saved_run::run_key(&s, &map_text);
    let lab = {
        let (map, s, key) = (map.clone(), s.clone(), key.clone());
        use_memo(key.clone(), move |_| {
            let cells = map.len();
            let restored = browser::load(saved_run::KEY)
                .and_then(|text| SavedRun::from_json(&text, &key, cells))
                .map(|run| {
                    let mut q = QTable::zeros(cells, 4);
                    for (i, v) in run.q.iter().enumerate() {
                        q.set(i / 4, i % 4, *v);
                    }
                    Snapshot {
                        q,
                        returns: run.returns,
                        origin: "restored from your last visit".into(),
                    }
                });
            Rc::new(RefCell::new(Lab {
                training: Training::new(map, s.slippery, s.seed, &s),
                snapshot: restored,
                chart_version: 0,
            }))
        })
    };
    let lab: Rc<RefCell<Lab>> = (*lab).clone();
    let mode = use_state(|| Mode::Idle);
    let refresh = use_force_update();

    use_training_loop(
        lab.clone(),
        mode.clone(),
        s.speed,
        key.clone(),
        refresh.clone(),
    );

    let start = |next: Mode| {
        let (lab, mode) = (lab.clone(), mode.clone());
        Callback::from(move |_: MouseEvent| {
            let mut l = lab.borrow_mut();
            l.snapshot = None;
            let finished = l.training.as_ref().is_ok_and(Training::is_finished);
            drop(l);
            if !finished {
                mode.set(next);
            }
        })
    };
    let on_train = start(Mode::Animating);
    let on_fast = start(Mode::Fast);
    let on_pause = {
        let (mode, lab, key) = (mode.clone(), lab.clone(), key.clone());
        Callback::from(move |_: MouseEvent| {
            mode.set(Mode::Idle);
            save(&lab.borrow(), &key);
        })
    };
    let on_step = {
        let (mode, lab, refresh) = (mode.clone(), lab.clone(), refresh.clone());
        Callback::from(move |_: MouseEvent| {
            mode.set(Mode::Idle);
            let mut l = lab.borrow_mut();
            l.snapshot = None;
            if let Ok(t) = &mut l.training {
                t.advance(1);
            }
            l.chart_version += 1;
            drop(l);
            refresh.force_update();
        })
    };
    let on_reset = {
        let (mode, lab, refresh) = (mode.clone(), lab.clone(), refresh.clone());
        let (map, s) = (map.clone(), s.clone());
        Callback::from(move |_: MouseEvent| {
            mode.set(Mode::Idle);
            browser::forget(saved_run::KEY);
            let mut l = lab.borrow_mut();
            l.training = Training::new(map.clone(), s.slippery, s.seed, &s);
            l.snapshot = None;
            l.chart_version += 1;
            drop(l);
            refresh.force_update();
        })
    };
    let on_import = {
        let (lab, refresh) = (lab.clone(), refresh.clone());
        Callback::from(move |snapshot: Snapshot| {
            let mut l = lab.borrow_mut();
            l.snapshot = Some(snapshot);
            l.chart_version += 1;
            drop(l);
            refresh.force_update();
        })
    };

    let l = lab.borrow();
    let chart_version = l.chart_version;
    let (picture, returns, progress, episodes_done, update, error, optimum) = match &l.training {
        Ok(t) => {
            let (q, returns) = match &l.snapshot {
                Some(snap) => (snap.q.values().to_vec(), snap.returns.clone()),
                None => (t.run.q_table().values().to_vec(), t.run.returns().to_vec()),
            };
            let live = l.snapshot.is_none();
            let update = if live {
                t.run.last_update().copied()
            } else {
                None
            };
            let agent = if live {
                t.run.current_state().or(update.map(|u| u.next_state))
            } else {
                None
            };
            let picture = GridPicture {
                tiles: map.tiles().to_vec(),
                cols: map.cols(),
                agent,
                intended: None,
                executed: None,
                q: Some(q),
                updated: update.map(|u| (u.state, u.action)),
            };
            let done = returns.len();
            (
                picture,
                returns,
                t.progress(),
                done,
                update,
                None,
                t.optimum,
            )
        }
        Err(e) => {
            let picture = GridPicture {
                tiles: map.tiles().to_vec(),
                cols: map.cols(),
                agent: None,
                intended: None,
                executed: None,
                q: None,
                updated: None,
            };
            (picture, Vec::new(), 0.0, 0, None, Some(e.clone()), None)
        }
    };
    let current_q = l
        .snapshot
        .as_ref()
        .map(|snap| snap.q.clone())
        .or_else(|| l.training.as_ref().ok().map(|t| t.run.q_table().clone()));
    let origin = l.snapshot.as_ref().map(|snap| snap.origin.clone());
    drop(l);

    let episodes = s.episodes as usize;
    let bucket = (episodes / 10).max(1);
    let counts = bucket_goal_counts(&returns, 10);
    let partial_counts: Vec<usize> = (0..10)
        .map(|b| {
            returns
                .iter()
                .skip(b * bucket)
                .take(bucket)
                .filter(|r| **r > 0.0)
                .count()
        })
        .collect();
    let shown_counts = if counts.len() == 10 {
        counts.clone()
    } else {
        partial_counts
    };
    let dark = browser::prefers_dark();
    let returns_rc = Rc::new(returns);
    let draw_returns_fn = {
        let r = returns_rc.clone();
        let f: DrawChart = Rc::new(move |c: &web_sys::HtmlCanvasElement| {
            draw_returns(c, &r, episodes, optimum, dark)
        });
        f
    };
    let draw_counts_fn = {
        let counts = shown_counts.clone();
        let f: DrawChart = Rc::new(move |c: &web_sys::HtmlCanvasElement| {
            draw_goal_counts(c, &counts, bucket, dark)
        });
        f
    };
    let running = *mode != Mode::Idle;
    let avg_last = crate::stats::moving_average(&returns_rc, crate::stats::WINDOW)
        .last()
        .copied();
    let summary = format!(
        "{episodes_done} of {episodes} episodes. Goals per tenth: {}.{}{}",
        shown_counts
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join(", "),
        avg_last
            .map(|a| format!(" Moving average of the return: {a:.3}."))
            .unwrap_or_default(),
        optimum
            .map(|o| format!(" Optimum: {o:.3}."))
            .unwrap_or_default(),
    );
    let embed = s.embed;
    let label = format!(
        "Q-table on the {} by {} lake: four values per cell, arrows for the greedy action{}",
        map.rows(),
        map.cols(),
        update
            .map(|u| format!(", cell {} just updated", u.state))
            .unwrap_or_default()
    );
    html! {
        <article class="lesson-body q-learning">
            if !embed {
                <h2>{ "Q-learning" }</h2>
                <p>{ "Q(s, a) is what the agent expects to collect, discounted, if it takes action a in state s and plays well afterwards. Knowing Q, the best move in every square is simply the action with the largest value." }</p>
                <p>{ "The agent does not know Q; it learns it from its own steps. After each step from s with action a, landing in s' with reward r, it nudges one entry of the table:" }</p>
                <p class="formula">{ "Q(s, a) <- (1 - alpha) Q(s, a) + alpha (r + gamma max Q(s', .))" }</p>
                <p>{ "It learns about the greedy choice in s' whatever it does next, which makes Q-learning off-policy. To explore, it adds random noise to Q(s, .) before picking the largest, noise that shrinks as 1 / (episode / 10 + 1). The table starts at zero, 16 states by 4 actions on the small lake." }</p>
            }
            <div class="widget q-widget">
                <div class="q-grid-and-numbers">
                    <LakeCanvas picture={picture} label={label} size={if map.cols() > 4 { 560 } else { 420 }} id="q-canvas" />
                    <QUpdatePanel update={update} cols={map.cols()} alpha={s.alpha} gamma={s.gamma} />
                </div>
                <div class="button-row" role="group" aria-label="Training">
                    if running {
                        <button type="button" onclick={on_pause}>{ "Pause" }</button>
                    } else {
                        <button type="button" onclick={on_train}>{ "Train" }</button>
                    }
                    <button type="button" onclick={on_step} disabled={running}>{ "Step" }</button>
                    <button type="button" onclick={on_fast} disabled={*mode == Mode::Fast}
                        aria-label="Fast: run the remaining episodes without drawing each step">{ "Fast" }</button>
                    <button type="button" onclick={on_reset}>{ "Reset" }</button>
                </div>
                <label for="q-progress" class="progress-label">{ "Training progress" }</label>
                <progress id="q-progress" max="1" value={progress.to_string()}
                    data-episodes={episodes_done.to_string()}>{ format!("{:.0}%", progress * 100.0) }</progress>
                <p class="status" id="q-summary" role="status">{ summary.clone() }</p>
                if let Some(o) = origin { <p class="note" id="q-origin">{ format!("Showing a Q-table {o}. Train starts a fresh run from the seed.") }</p> }
                if let Some(e) = error { <p class="error" role="alert">{ format!("These settings cannot be trained: {e}.") }</p> }
                <SpeedField settings={s.clone()} on_change={props.on_change.clone()} />
                <div class="charts">
                    <ChartCanvas id="returns-chart" version={chart_version} draw={draw_returns_fn}
                        label={format!("Chart of the return per episode with its 50-episode moving average and the optimum line. {}", summary)} />
                    <ChartCanvas id="goals-chart" version={chart_version} draw={draw_counts_fn}
                        label={format!("Bar chart of goals reached per {bucket} episodes: {}", shown_counts.iter().map(ToString::to_string).collect::<Vec<_>>().join(", "))} />
                </div>
                <QFiles q={current_q} returns={returns_rc.clone()} map_text={map_text.clone()}
                    slippery={s.slippery} seed={s.seed} on_import={on_import} />
            </div>
            <HyperFields settings={s.clone()} on_change={props.on_change.clone()} disabled={running} />
            <RunFields settings={s.clone()} on_change={props.on_change.clone()} disabled={running} />
            if !embed {
                <p>{ "On firm ice the agent finds the six-step path within a few hundred episodes and then walks it nearly every time. On slippery ice even the best policy reaches the frisbee only about three times in four within 100 steps, and learning takes far longer: in the lesson's run the agent reached the goal 42 times in the last 200 episodes. One run says little, so compare several seeds below." }</p>
            }
            <CompareRuns settings={s.clone()} />
        </article>
    }
}
