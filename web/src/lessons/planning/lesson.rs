//! The planning lesson's page: the method and the problem, the values (a heat map on the
//! lake, numbers on the MDP's diagram) with the policy, the chosen state's backup, the
//! controls (Step for one sweep, Play at the chosen speed, Run to the end within each frame's
//! budget) and the chart. What it shows comes from the model's [`PlanningView`].

use std::rc::Rc;

use icepole_lessons::animation::{Pacer, Throttle};
use icepole_lessons::planning::view::PlanningView;
use icepole_lessons::planning::{Problem, Session, prediction};
use icepole_lessons::prediction::Outcome;
use icepole_lessons::python::planning as python;
use icepole_lessons::python::templates::PLANNING;
use icepole_lessons::settings::{PlanMethod, PlanProblem, Settings};
use web_sys::{HtmlInputElement, HtmlSelectElement};
use yew::prelude::*;

use super::backup_panel::backup_panel;
use super::value_canvas::value_canvas;
use crate::draw::charts::planning::draw_deltas;
use crate::lessons::mdp::MdpDiagram;
use crate::lessons::props::LessonProps;
use crate::platform::clock::now_ms;
use crate::platform::frame_loop::FrameLoop;
use crate::platform::media;
use crate::widgets::chart_canvas::{ChartCanvas, DrawChart};
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::draft::use_draft;
use crate::widgets::hyper_fields::HyperFields;
use crate::widgets::lake_fields::{LakeFields, use_map_notice};
use crate::widgets::lesson_text::LessonText;
use crate::widgets::play_controls::PlayControls;
use crate::widgets::prediction::prediction_view;
use crate::widgets::speed_field::SpeedField;

/// Milliseconds of sweeping per frame when running to the end: (a frame that draws, one that
/// does not). Drawing the values, the grid and a chart of thousands of sweeps takes some 9 ms.
const RUN_BUDGET_MS: (f64, f64) = (5.0, 12.0);
/// The least time between two drawings when running to the end (ms). Drawn every frame, with
/// 10 ms of sweeping, the frames came at 35 a second and the run took twice as long.
const RUN_REDRAW_MS: f64 = 100.0;
/// Most sweeps one frame plays at the chosen speed.
const MAX_SWEEPS_PER_FRAME: usize = 1000;

/// The learning fields this lesson shows: the discount alone.
const FIELD_KEYS: &[&str] = &["gamma"];

/// How the planner is being driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Drive {
    Still,
    Playing,
    ToTheEnd,
}

/// What a session is made from; a new one when any of it changes.
type SessionKey = (Problem, PlanMethod, u64);

/// The lesson.
#[function_component(PlanningLesson)]
pub fn planning_lesson(props: &LessonProps) -> Html {
    let s = props.settings.clone();
    let (map, map_error) = s.map.build_or_default(s.seed);
    use_map_notice(&s, map_error, props.on_notice.clone());
    let problem = match s.problem {
        PlanProblem::Lake => Problem::Lake {
            map,
            slippery: s.slippery,
        },
        PlanProblem::Mdp => Problem::ThreeState,
    };
    let key: SessionKey = (problem.clone(), s.method, s.gamma.to_bits());
    let session = use_mut_ref(|| {
        (
            key.clone(),
            Session::new(problem.clone(), s.method, s.gamma),
        )
    });
    let version = use_mut_ref(|| 0u64);
    let frames = use_mut_ref(|| None::<FrameLoop>);
    let drive = use_state(|| Drive::Still);
    let selected = use_state(|| problem.start());
    // Whether the learner has picked a state since the last step: the code panel then shows
    // the backup the next sweep makes there instead of the step just made.
    let picked = use_mut_ref(|| false);
    let guess = use_state(|| None::<usize>);
    let outcome = use_state(|| None::<Result<Outcome, String>>);
    let refresh = use_force_update();
    if session.borrow().0 != key {
        *frames.borrow_mut() = None;
        *session.borrow_mut() = (
            key.clone(),
            Session::new(problem.clone(), s.method, s.gamma),
        );
        *version.borrow_mut() += 1;
        if *drive != Drive::Still {
            drive.set(Drive::Still);
        }
    }

    // Play and Run to the end: sweeps a frame at a time until the planning ends.
    {
        let (session, version, frames, drive_handle, refresh, picked) = (
            session.clone(),
            version.clone(),
            frames.clone(),
            drive.clone(),
            refresh.clone(),
            picked.clone(),
        );
        use_effect_with((*drive, s.speed, key.clone()), move |(d, speed, _)| {
            *frames.borrow_mut() = None;
            if *d != Drive::Still {
                let d = *d;
                let mut pacer = Pacer::new(f64::from(*speed));
                let mut drawings = Throttle::new(RUN_REDRAW_MS);
                *frames.borrow_mut() = Some(FrameLoop::start(move |t| {
                    let drawing = d != Drive::ToTheEnd || drawings.ready(t);
                    let mut guard = session.borrow_mut();
                    let planner = &mut guard.1;
                    match d {
                        Drive::ToTheEnd => {
                            let (start, budget) = (now_ms(), RUN_BUDGET_MS);
                            let budget = if drawing { budget.0 } else { budget.1 };
                            planner.run(|| now_ms() - start < budget);
                        }
                        _ => {
                            for _ in 0..pacer.due(t, MAX_SWEEPS_PER_FRAME) {
                                planner.step();
                            }
                        }
                    }
                    let ended =
                        *planner.outcome() != icepole_lessons::planning::session::Outcome::Running;
                    drop(guard);
                    if ended {
                        drive_handle.set(Drive::Still);
                    }
                    if drawing || ended {
                        drawings.note(t);
                        *picked.borrow_mut() = false;
                        *version.borrow_mut() += 1;
                        refresh.force_update();
                    }
                    !ended
                }));
            }
            move || drop(frames.borrow_mut().take())
        });
    }

    let act = |f: fn(&mut Session)| {
        let (session, version, drive, refresh, picked) = (
            session.clone(),
            version.clone(),
            drive.clone(),
            refresh.clone(),
            picked.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            drive.set(Drive::Still);
            *picked.borrow_mut() = false;
            f(&mut session.borrow_mut().1);
            *version.borrow_mut() += 1;
            refresh.force_update();
        })
    };
    let on_step = act(|p| {
        p.step();
    });
    let on_reset = {
        let (problem, method, gamma) = (problem.clone(), s.method, s.gamma);
        let (session, version, drive, refresh, picked) = (
            session.clone(),
            version.clone(),
            drive.clone(),
            refresh.clone(),
            picked.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            drive.set(Drive::Still);
            *picked.borrow_mut() = false;
            session.borrow_mut().1 = Session::new(problem.clone(), method, gamma);
            *version.borrow_mut() += 1;
            refresh.force_update();
        })
    };
    let drive_to = |target: Drive| {
        let drive = drive.clone();
        Callback::from(move |_: MouseEvent| {
            drive.set(if *drive == target {
                Drive::Still
            } else {
                target
            })
        })
    };
    let on_toggle = drive_to(Drive::Playing);
    let on_run = drive_to(Drive::ToTheEnd);
    // The state field's typed text; picking a state, there or on the picture, commits it.
    let cell_typed = use_draft();
    let on_pick = {
        let (selected, version, picked) = (selected.clone(), version.clone(), picked.clone());
        let typed = cell_typed.clone();
        Callback::from(move |state: usize| {
            typed.clear();
            *version.borrow_mut() += 1;
            *picked.borrow_mut() = true;
            selected.set(state);
        })
    };
    let on_pick_field = {
        let on_pick = on_pick.clone();
        Callback::from(move |e: Event| {
            let v = e.target_unchecked_into::<HtmlInputElement>().value();
            if let Ok(state) = v.trim().parse::<usize>() {
                on_pick.emit(state);
            }
        })
    };
    let setting = |f: fn(&mut Settings, &str)| {
        let (s, on_change) = (s.clone(), props.on_change.clone());
        Callback::from(move |e: Event| {
            let mut next = s.clone();
            f(
                &mut next,
                &e.target_unchecked_into::<HtmlSelectElement>().value(),
            );
            on_change.emit(next);
        })
    };
    let on_method = setting(|n, v| n.method = PlanMethod::from_id(v).unwrap_or_default());
    let on_problem = setting(|n, v| n.problem = PlanProblem::from_id(v).unwrap_or_default());

    let n_states = problem.n_states();
    let chosen = (*selected).min(n_states.saturating_sub(1));
    let guard = session.borrow();
    let view = PlanningView::of(&guard.1, chosen);
    let sweeps = guard.1.sweeps();
    let (active, live) = python::live(&guard.1, chosen, *picked.borrow());
    drop(guard);
    let on_guess = {
        let guess = guess.clone();
        Callback::from(move |i: usize| guess.set(Some(i)))
    };
    let on_predict = {
        let outcome = outcome.clone();
        Callback::from(move |()| outcome.set(Some(prediction::outcome())))
    };
    let version = *version.borrow();
    let dark = media::prefers_dark();
    let draw_chart: DrawChart = {
        let chart = Rc::new(view.chart.clone());
        Rc::new(move |c| draw_deltas(c, &chart, dark))
    };
    let picture = match (&view.picture, &view.diagram) {
        (Some(p), _) => value_canvas(p, version, &view.picture_label, &on_pick),
        (None, Some(solution)) => html! {
            <figure class="plan-diagram">
                <MdpDiagram mdp={problem.mdp()} state={chosen} last={None} solution={Some(solution.clone())} />
                <figcaption>{ view.picture_label.clone() }</figcaption>
            </figure>
        },
        _ => html! {},
    };
    let option = |value: &'static str, label: &'static str, on: bool| {
        html! { <option {value} selected={on}>{ label }</option> }
    };
    let running = *drive != Drive::Still;
    let embed = s.is_embedded();
    html! {
        <article class="lesson-body planning">
            if !embed {
                <h2>{ "Planning with a model: value and policy iteration" }</h2>
                <LessonText part="planning/intro" />
            }
            <div class="widget plan-widget">
                <div class="plan-choices">
                    <div class="field">
                        <label for="plan-method">{ "Method" }</label>
                        <select id="plan-method" onchange={on_method}>
                            { for PlanMethod::ALL.map(|m| option(m.id(), m.title(), m == s.method)) }
                        </select>
                    </div>
                    <div class="field">
                        <label for="plan-problem">{ "Plan on" }</label>
                        <select id="plan-problem" onchange={on_problem}>
                            { for PlanProblem::ALL.map(|p| option(p.id(), p.title(), p == s.problem)) }
                        </select>
                    </div>
                    <div class="field">
                        <label for="plan-cell">{ format!("Backup of state (0 to {}): {}", n_states - 1, problem.state_name(chosen)) }</label>
                        <input id="plan-cell" type="number" min="0" max={(n_states - 1).to_string()} step="1"
                            value={cell_typed.shown(chosen as u64)} oninput={cell_typed.oninput()}
                            onchange={on_pick_field} />
                    </div>
                </div>
                <div class="plan-picture-and-backup">
                    { picture }
                    { backup_panel(view.backup.as_ref(), s.gamma) }
                </div>
                <PlayControls label="Planning" playing={*drive == Drive::Playing} {on_toggle}
                    toggle_disabled={view.finished} on_step={Some(on_step)} step_disabled={running || view.finished} {on_reset}>
                    <button type="button" onclick={on_run} disabled={view.finished}
                        aria-pressed={(*drive == Drive::ToTheEnd).to_string()}>{ "Run to the end" }</button>
                </PlayControls>
                <p class="status" id="plan-status" role="status" data-sweeps={sweeps.to_string()}
                    data-finished={view.finished.to_string()}>{ view.status.clone() }</p>
                if let Some(c) = view.callout.clone() { <p class="callout" id="plan-callout">{ c }</p> }
                <SpeedField settings={s.clone()} on_change={props.on_change.clone()} unit="sweeps" />
                <ChartCanvas id="plan-chart" version={version} draw={draw_chart} label={view.chart_label.clone()} />
                if let Some(rows) = view.value_rows.clone() {
                    <details class="plan-values">
                        <summary>{ "V as a table" }</summary>
                        <table id="plan-values">
                            <caption>{ "V(s) by row and column of the lake" }</caption>
                            <tbody>{ for rows.into_iter().map(|row| html! {
                                <tr>{ for row.into_iter().map(|v| html! { <td>{ v }</td> }) }</tr>
                            }) }</tbody>
                        </table>
                    </details>
                }
                { code_panel(CodePanelProps {
                    id: "plan-code".into(),
                    template: PLANNING.into(),
                    values: python::values(&problem, s.method, s.gamma),
                    active: Some(active),
                    live,
                    idle: None,
                    file_name: python::file_name(&s).into(),
                }) }
            </div>
            <HyperFields settings={s.clone()} on_change={props.on_change.clone()} disabled={running} keys={FIELD_KEYS} />
            if s.problem == PlanProblem::Lake {
                <LakeFields settings={s.clone()} on_change={props.on_change.clone()} disabled={running} />
            }
            if !embed {
                <LessonText part="planning/policy-iteration" />
                { prediction_view(&prediction::question(), *guess, outcome.as_ref(), &on_guess, &on_predict, false) }
            }
        </article>
    }
}
