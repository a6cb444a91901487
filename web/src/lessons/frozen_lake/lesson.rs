//! The FrozenLake lesson: the lake on a canvas, played with the arrow keys (or the move
//! buttons), a random agent with Play, Pause, Step and Reset, slips shown as the intended and
//! the executed move, and the core's text render as a toggle.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::env::frozen_lake::Direction;
use icepole_lessons::animation::{DrawPace, Pacer};
use icepole_lessons::frozen_lake::LakePlay;
use icepole_lessons::frozen_lake::agent_view::{ShuffledActions, agent_readout};
use icepole_lessons::frozen_lake::play::key_direction;
use icepole_lessons::frozen_lake::prediction;
use icepole_lessons::python::frozen_lake::{python_bool, values as python_values};
use icepole_lessons::python::{Tag, templates::FROZEN_LAKE};
use icepole_lessons::settings::MapChoice;
use yew::prelude::*;

use super::gym_panel::gym_panel;
use crate::lessons::props::LessonProps;
use crate::platform::frame_loop::FrameLoop;
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::lake_canvas::LakeCanvas;
use crate::widgets::lake_fields::{LakeFields, use_map_notice};
use crate::widgets::lesson_text::LessonText;
use crate::widgets::play_controls::PlayControls;
use crate::widgets::prediction::Prediction;
use crate::widgets::speed_field::SpeedField;

/// Most random steps one frame takes, however fast the speed.
const MAX_STEPS_PER_FRAME: usize = 1000;

/// The lesson.
#[function_component(FrozenLakeLesson)]
pub fn frozen_lake_lesson(props: &LessonProps) -> Html {
    let s = &props.settings;
    let (map, map_error) = s.map.build_or_default(s.seed);
    use_map_notice(s, map_error.clone(), props.on_notice.clone());
    let key = (map.to_string(), s.slippery, s.seed);
    let play = {
        let (map, slippery, seed) = (map.clone(), s.slippery, s.seed);
        use_memo(key.clone(), move |_| {
            Rc::new(RefCell::new(LakePlay::new(map, slippery, seed)))
        })
    };
    let play: Rc<RefCell<LakePlay>> = (*play).clone();
    let refresh = use_force_update();
    let playing = use_state(|| false);
    let show_text = use_state(|| false);
    let old_gym = use_state(|| false);
    let agent_view = use_state(|| false);
    let on_old_gym = {
        let old_gym = old_gym.clone();
        Callback::from(move |old: bool| old_gym.set(old))
    };
    let frames = use_mut_ref(|| None::<FrameLoop>);

    // The random agent: as many steps per frame as the speed asks for, drawn as `DrawPace` says.
    {
        let (play, refresh, frames) = (play.clone(), refresh.clone(), frames.clone());
        use_effect_with((*playing, s.speed, key), move |(on, speed, _)| {
            *frames.borrow_mut() = None;
            if *on {
                let (mut pacer, mut pace) = (Pacer::new(f64::from(*speed)), DrawPace::default());
                let mut taken = 0_u64;
                *frames.borrow_mut() = Some(FrameLoop::start(move |t| {
                    let mut p = play.borrow_mut();
                    let steps = pacer.due(t, MAX_STEPS_PER_FRAME);
                    for _ in 0..steps {
                        p.step_random();
                    }
                    drop(p);
                    taken += steps as u64;
                    if pace.due(t, pacer.per_second(), taken, false) {
                        refresh.force_update();
                    }
                    true
                }));
            }
            move || drop(frames.borrow_mut().take())
        });
    }

    let act = |f: Rc<dyn Fn(&mut LakePlay)>| {
        let (play, refresh) = (play.clone(), refresh.clone());
        move || {
            f(&mut play.borrow_mut());
            refresh.force_update();
        }
    };
    let onkeydown = {
        let (play, refresh) = (play.clone(), refresh.clone());
        Callback::from(move |e: KeyboardEvent| {
            if let Some(d) = key_direction(&e.key()) {
                e.prevent_default();
                play.borrow_mut().step(d);
                refresh.force_update();
            }
        })
    };
    let move_button = |d: Direction, name: &'static str, glyph: &'static str| {
        let go = act(Rc::new(move |p| p.step(d)));
        html! {
            <button type="button" class={classes!("move", name)}
                aria-label={format!("Move {name}")}
                onclick={Callback::from(move |_| go())}>{ glyph }</button>
        }
    };
    let on_play = {
        let playing = playing.clone();
        Callback::from(move |_| playing.set(!*playing))
    };
    let on_step = {
        let go = act(Rc::new(|p| p.step_random()));
        let playing = playing.clone();
        Callback::from(move |_| {
            playing.set(false);
            go()
        })
    };
    let on_reset = {
        let (play, refresh, playing) = (play.clone(), refresh.clone(), playing.clone());
        let (map, slippery, seed) = (map.clone(), s.slippery, s.seed);
        Callback::from(move |_| {
            playing.set(false);
            *play.borrow_mut() = LakePlay::new(map.clone(), slippery, seed);
            refresh.force_update();
        })
    };
    let on_agent_view = {
        let agent_view = agent_view.clone();
        Callback::from(move |_| agent_view.set(!*agent_view))
    };
    let shuffle = ShuffledActions::from_seed(s.seed);
    let agent_button = |k: usize| {
        let go = act(Rc::new(move |p| p.step(shuffle.meaning(k))));
        html! {
            <button type="button" onclick={Callback::from(move |_| go())}>{ format!("Action {k}") }</button>
        }
    };
    let on_text = {
        let show_text = show_text.clone();
        Callback::from(move |_| show_text.set(!*show_text))
    };

    let p = play.borrow();
    let (active, values) = match (p.intended, p.last_step) {
        (Some(action), Some((obs, reward, terminated, truncated))) => (
            Some(Tag::Step),
            vec![
                ("action".to_string(), (action as usize).to_string()),
                ("obs".to_string(), obs.to_string()),
                ("reward".to_string(), reward.to_string()),
                (
                    "terminated".to_string(),
                    python_bool(terminated).to_string(),
                ),
                ("truncated".to_string(), python_bool(truncated).to_string()),
            ],
        ),
        _ => (
            Some(Tag::Reset),
            vec![("obs".to_string(), p.lake().state().to_string())],
        ),
    };
    let (before, agent, after) = p.text_render();
    let picture = p.picture();
    let size = if map.cols() > 4 { 560 } else { 400 };
    let label = format!(
        "FrozenLake, {} by {}: the agent is on row {}, column {}. Focus here and use the arrow keys to move.",
        map.rows(),
        map.cols(),
        p.lake().state() / map.cols() + 1,
        p.lake().state() % map.cols() + 1
    );
    let embed = s.is_embedded();
    html! {
        <article class="lesson-body frozen-lake">
            if !embed {
                <h2>{ "FrozenLake" }</h2>
                <LessonText part="frozenlake/intro" />
            }
            <div class="widget lake-widget">
                <div class="field inline">
                    <input id="field-agent-view" type="checkbox" checked={*agent_view} onchange={on_agent_view} />
                    <label for="field-agent-view">{ "See it as the agent does: numbers only" }</label>
                </div>
                if *agent_view {
                    <div class="agent-view" id="agent-view" role="group" aria-label="The lake as the agent sees it">
                        <div class="agent-readout" role="status" aria-live="polite">
                            { for agent_readout(&p).into_iter().map(|line| html! { <p>{ line }</p> }) }
                        </div>
                        <div class="button-row" role="group" aria-label="Actions">
                            { for (0..4).map(agent_button) }
                        </div>
                        <p class="note">{ "This is all the agent ever gets: a number for where it is and a number for what the step paid. It is not told which action moves which way (here the four are shuffled by the seed), where the holes are, or that a goal exists. Try to reach the reward, then compare with the lake." }</p>
                        <details class="agent-key">
                            <summary>{ "Show which action is which" }</summary>
                            <p id="agent-key">{ shuffle.key() }</p>
                        </details>
                    </div>
                } else {
                    <LakeCanvas picture={picture} label={label} size={size} id="lake-canvas"
                        onkeydown={Some(onkeydown)} />
                    <div class="move-pad" role="group" aria-label="Moves">
                        { move_button(Direction::Up, "up", "↑") }
                        { move_button(Direction::Left, "left", "←") }
                        { move_button(Direction::Down, "down", "↓") }
                        { move_button(Direction::Right, "right", "→") }
                    </div>
                }
                if !*agent_view {
                    <p class="status" role="status" aria-live="polite" id="lake-status">{ p.describe() }</p>
                }
                <p class="tally">{ format!("Episodes finished: {}. Reached the goal: {}.", p.episodes, p.goals) }</p>
                <PlayControls label="Random agent" playing={*playing} on_toggle={on_play}
                    on_step={Some(on_step)} on_reset={on_reset} />
                <SpeedField settings={s.clone()} on_change={props.on_change.clone()} />
                <div class="field inline">
                    <input id="field-text-render" type="checkbox" checked={*show_text} onchange={on_text} />
                    <label for="field-text-render">{ "Show the text render" }</label>
                </div>
                if *show_text {
                    <pre class="text-render" aria-label="Text render of the lake">
                        { before }<mark>{ agent }</mark>{ after }
                    </pre>
                }
                if let Some(reason) = map_error.filter(|_| matches!(s.map, MapChoice::Rows(_))) {
                    <p class="error" id="map-link-error">{ format!("The map in the link cannot be used ({reason}), so this is the 4 x 4 map.") }</p>
                }
            </div>
            if !*agent_view {
                { gym_panel(&p.calls, &map, s.slippery, *old_gym, &on_old_gym) }
            }
            if !embed {
                <LessonText part="frozenlake/interface" />
            }
            { code_panel(CodePanelProps {
                id: "lake-code".into(),
                template: FROZEN_LAKE.into(),
                values: python_values(&map, s.slippery, s.seed, 10),
                active,
                live: values,
                idle: None,
                file_name: format!("icepole-frozenlake-seed-{}.py", s.seed).into(),
            }) }
            <LakeFields settings={s.clone()} on_change={props.on_change.clone()} />
            if !embed {
                <LessonText part="frozenlake/random-agent" />
                <Prediction key={format!("{}-{}-{}", map, s.slippery, s.seed)}
                    question={prediction::question(&map, s.slippery, s.seed)}
                    run={{
                        let (map, slippery, seed) = (map.clone(), s.slippery, s.seed);
                        Callback::from(move |()| Ok(prediction::outcome(&map, slippery, seed)))
                    }} />
            }
        </article>
    }
}
