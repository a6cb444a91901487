//! The MDP lesson: the lesson's three-state MDP drawn as a diagram; the learner picks actions
//! or lets a random policy act; every sampled transition animates; the trajectory's
//! discounted return is worked out for the learner's gamma; value iteration's values and
//! greedy policy can be laid over the diagram.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::agents::discounted;
use icepole::mdp::Mdp;
use icepole_lessons::animation::Pacer;
use icepole_lessons::mdp::prediction;
use icepole_lessons::mdp::view::{SHOWN_TERMS, return_table, status, value_text};
use icepole_lessons::mdp::walk::MdpWalk;
use icepole_lessons::python::mdp::values as python_values;
use icepole_lessons::python::{Tag, templates::MDP};
use yew::prelude::*;

use super::diagram::MdpDiagram;
use super::labels_view::LabelsWidget;
use crate::lessons::props::LessonProps;
use crate::platform::frame_loop::FrameLoop;
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::hyper_fields::HyperFields;
use crate::widgets::lesson_text::LessonText;
use crate::widgets::play_controls::PlayControls;
use crate::widgets::prediction::Prediction;
use crate::widgets::speed_field::SpeedField;

/// The random policy acts at most this many times a second, so each move can be followed.
const MAX_MOVES_PER_SECOND: u32 = 4;

/// The lesson.
#[function_component(MdpLesson)]
pub fn mdp_lesson(props: &LessonProps) -> Html {
    let s = props.settings.clone();
    let walk = {
        let seed = s.seed;
        use_memo(seed, move |_| Rc::new(RefCell::new(MdpWalk::new(seed))))
    };
    let walk: Rc<RefCell<MdpWalk>> = (*walk).clone();
    let refresh = use_force_update();
    let playing = use_state(|| false);
    let show_values = use_state(|| false);
    let frames = use_mut_ref(|| None::<FrameLoop>);

    // The random policy acts at most a few times a second so each move can be followed.
    {
        let (walk, refresh, frames) = (walk.clone(), refresh.clone(), frames.clone());
        let per_second = f64::from(s.speed.min(MAX_MOVES_PER_SECOND));
        use_effect_with((*playing, s.speed, s.seed), move |(on, _, _)| {
            *frames.borrow_mut() = None;
            if *on {
                let mut pacer = Pacer::new(per_second);
                *frames.borrow_mut() = Some(FrameLoop::start(move |t| {
                    let due = pacer.due(t, 1);
                    if due > 0 {
                        walk.borrow_mut().take_random();
                        refresh.force_update();
                    }
                    true
                }));
            }
            move || drop(frames.borrow_mut().take())
        });
    }
    let take = |action: usize| {
        let (walk, refresh, playing) = (walk.clone(), refresh.clone(), playing.clone());
        Callback::from(move |_: MouseEvent| {
            playing.set(false);
            walk.borrow_mut().take(action);
            refresh.force_update();
        })
    };
    let on_play = {
        let playing = playing.clone();
        Callback::from(move |_: MouseEvent| playing.set(!*playing))
    };
    let on_step = {
        let (walk, refresh, playing) = (walk.clone(), refresh.clone(), playing.clone());
        Callback::from(move |_: MouseEvent| {
            playing.set(false);
            walk.borrow_mut().take_random();
            refresh.force_update();
        })
    };
    let on_reset = {
        let (walk, refresh, playing, seed) =
            (walk.clone(), refresh.clone(), playing.clone(), s.seed);
        Callback::from(move |_: MouseEvent| {
            playing.set(false);
            *walk.borrow_mut() = MdpWalk::new(seed);
            refresh.force_update();
        })
    };
    let on_values = {
        let show_values = show_values.clone();
        Callback::from(move |_: Event| show_values.set(!*show_values))
    };

    // Value iteration once per discount, not once per render.
    let solution = use_memo(s.gamma.to_bits(), |bits| {
        discounted(&Mdp::lesson(), f64::from_bits(*bits))
    });
    let w = walk.borrow();
    let mdp = w.mdp().clone();
    let overlay = match (&*solution, *show_values) {
        (Ok(sol), true) => Some((sol.values.clone(), sol.policy.clone())),
        _ => None,
    };
    let last = w.moves.last().map(|m| (m.state, m.action, m.next_state));
    let (total, rows, hidden) = return_table(&w, s.gamma);
    let shown = rows.len() + hidden;
    let rows = rows.into_iter().map(|r| {
        html! {
            <tr>
                <td>{ r.t }</td><td>{ r.mv }</td>
                <td>{ format!("{}", r.reward) }</td><td>{ format!("{:.4}", r.weight) }</td><td>{ format!("{:.4}", r.term) }</td>
            </tr>
        }
    });
    let status = status(&w);
    let (active, values) = match w.moves.last() {
        Some(m) => (
            Some(Tag::Step),
            vec![
                ("s".to_string(), m.state.to_string()),
                ("a".to_string(), m.action.to_string()),
                ("s1".to_string(), m.next_state.to_string()),
                ("r".to_string(), m.reward.to_string()),
            ],
        ),
        None => (
            Some(Tag::Reset),
            vec![("s".to_string(), w.state().to_string())],
        ),
    };
    let value_text = value_text(s.gamma, &solution);
    let state = w.state();
    let embed = s.is_embedded();
    html! {
        <article class="lesson-body mdp">
            if !embed {
                <h2>{ "Agent and environment: an MDP" }</h2>
                <LessonText part="mdp/supervised" />
                <LabelsWidget seed={s.seed} />
                <LessonText part="mdp/intro" />
            }
            if s.shows("diagram") {
            <div class="widget mdp-widget" data-widget="diagram">
                <MdpDiagram mdp={mdp.clone()} state={state} last={last} solution={overlay} />
                <p class="status" role="status" aria-live="polite" id="mdp-status">{ status }</p>
                <div class="button-row" role="group" aria-label="Act">
                    <button type="button" onclick={take(0)} aria-label={format!("Take a0 in s{state}")}>{ "Take a0" }</button>
                    <button type="button" onclick={take(1)} aria-label={format!("Take a1 in s{state}")}>{ "Take a1" }</button>
                </div>
                <PlayControls label="Random policy" playing={*playing} on_toggle={on_play}
                    on_step={Some(on_step)} on_reset={on_reset} />
                <SpeedField settings={s.clone()} on_change={props.on_change.clone()}
                    max={Some(MAX_MOVES_PER_SECOND)} unit="moves" />
                <p class="note">{ "Here the random policy moves at most four times a second, so each transition can be followed." }</p>
                <div class="field inline">
                    <input id="field-values" type="checkbox" checked={*show_values} onchange={on_values} />
                    <label for="field-values">{ "Show value iteration's values and greedy policy" }</label>
                </div>
                <p id="mdp-values">{ value_text }</p>
                { code_panel(CodePanelProps {
                    id: "mdp-code".into(),
                    template: MDP.into(),
                    values: python_values(s.seed, 20, s.gamma),
                    active,
                    live: values,
                    idle: None,
                    file_name: format!("icepole-mdp-seed-{}.py", s.seed).into(),
                }) }
            </div>
            }
            if !embed {
                <Prediction question={prediction::question()}
                    run={Callback::from(|()| prediction::outcome())} />
                <LessonText part="mdp/return" />
            }
            if s.shows("return") {
            <div class="widget" data-widget="return">
                <p class="formula" id="mdp-return">
                    { format!("G = sum of gamma^t r_t over {} steps = {total:.4} (gamma = {})", w.moves.len(), s.gamma) }
                </p>
                if hidden > 0 { <p class="note">{ format!("Showing the last {SHOWN_TERMS} of {shown} steps.") }</p> }
                <div class="trajectory">
                    <table>
                        <caption>{ "The trajectory and each step's share of the return" }</caption>
                        <thead><tr><th>{ "t" }</th><th>{ "move" }</th><th>{ "r" }</th><th>{ "gamma^t" }</th><th>{ "gamma^t r" }</th></tr></thead>
                        <tbody>{ for rows }</tbody>
                    </table>
                </div>
            </div>
            <HyperFields settings={s.clone()} on_change={props.on_change.clone()}
                keys={&["gamma"][..]} legend="Discount" />
            }
            if !embed {
                <LessonText part="mdp/beyond" />
            }
        </article>
    }
}
