//! The DQN lesson: a 4-24-48-2 network learns CartPole-v0 live, with the lesson's recipe or
//! the improved one. The network trains in a Web Worker (or, where there are none, on the
//! main thread between frames) and the page draws its reports, so the cart, the charts and
//! the network drawing stay smooth while it runs; below, many seeds of each recipe side by
//! side.

use std::rc::Rc;

use icepole_lessons::dqn::params::Recipe;
use icepole_lessons::dqn::recipe_text::{describe, sentence};
use icepole_lessons::dqn::stage::Panel;
use icepole_lessons::jobs::request::ToWorker;
use icepole_lessons::python::dqn::{live as python_live, values as python_values};
use icepole_lessons::python::templates::DQN;
use yew::prelude::*;

use super::files_panel::DqnFiles;
use super::form::DqnForm;
use super::paint::{Canvases, draw_panel, frame};
use super::seeds_panel::use_seeds;
use super::stage_handle::StageHandle;
use crate::draw::{cart_pole, network};
use crate::lessons::props::LessonProps;
use crate::platform::frame_loop::FrameLoop;
use crate::platform::media;
use crate::platform::resize::use_window_size;
use crate::platform::workers::backend;
use crate::widgets::caption::captioned;
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::lesson_text::LessonText;
use crate::widgets::play_controls::PlayControls;

fn canvas(node: &NodeRef, class: &str, width: u32, height: u32, label: &str) -> Html {
    let canvas = html! {
        <canvas ref={node.clone()} class={classes!("chart", class.to_string())} role="img"
            width={width.to_string()} height={height.to_string()} aria-label={label.to_string()} />
    };
    captioned(canvas, label)
}

/// What the cart's canvas shows, for screen readers and for the caption under it.
const SCENE_LABEL: &str =
    "The cart and pole: the last drawn training episode replayed, or the greedy policy acting.";

/// The DQN lesson.
#[function_component(DqnLesson)]
pub fn dqn_lesson(props: &LessonProps) -> Html {
    let s = &props.settings;
    let stage = use_state(StageHandle::default);
    let canvases = use_state(Canvases::default);
    let build_error = use_state(|| None::<String>);
    let refresh = use_force_update();
    let seeds = use_seeds(s);
    let (window_width, _, _) = use_window_size();

    // A new run whenever the seed, the recipe or a hyperparameter changes; the old one's
    // runner is terminated, and so is this one's when the lesson closes.
    {
        let (stage, canvases, build_error, refresh) = (
            (*stage).clone(),
            (*canvases).clone(),
            build_error.clone(),
            refresh.clone(),
        );
        let key = (s.seed, s.recipe, s.dqn.clone());
        let settings = s.clone();
        use_effect_with(key, move |_| {
            build_error.set(stage.reset(&settings).err());
            let drawn = stage.clone();
            let frames = FrameLoop::start(move |t| {
                let changed = drawn
                    .stage
                    .borrow_mut()
                    .as_mut()
                    .is_some_and(|st| frame(st, t, &canvases));
                if changed {
                    refresh.force_update();
                }
                true
            });
            move || {
                drop(frames);
                stage.stop();
            }
        });
    }
    {
        let stage = (*stage).clone();
        use_effect_with(s.draw_every, move |&n| stage.send(&ToWorker::DrawEvery(n)));
    }

    let backend = backend::choose(s.workers);
    let on_train = {
        let (stage, refresh, settings, backend) = (
            (*stage).clone(),
            refresh.clone(),
            s.clone(),
            backend.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            let redraw = refresh.clone();
            stage.toggle(&settings, &backend, Rc::new(move || redraw.force_update()));
            refresh.force_update();
        })
    };
    // The greedy policy's episodes start from a stream of their own, two after the seed's.
    let on_watch = {
        let (stage, refresh, seed) = ((*stage).clone(), refresh.clone(), s.seed);
        Callback::from(move |_: MouseEvent| {
            stage.watch_greedy(seed.wrapping_add(2));
            refresh.force_update();
        })
    };
    let on_reset = {
        let (stage, refresh, settings) = ((*stage).clone(), refresh.clone(), s.clone());
        Callback::from(move |_: MouseEvent| {
            let _ = stage.reset(&settings);
            refresh.force_update();
        })
    };
    let on_loaded = {
        let (stage, canvases, refresh) = ((*stage).clone(), (*canvases).clone(), refresh.clone());
        Callback::from(move |()| {
            if let Some(st) = stage.stage.borrow_mut().as_mut() {
                let dark = media::prefers_dark();
                for panel in Panel::ALL {
                    draw_panel(st, &canvases, panel, dark);
                }
            }
            refresh.force_update();
        })
    };

    let guard = stage.stage.borrow();
    let st = guard.as_ref();
    let training = st.is_some_and(|st| st.training);
    let finished = st.is_some_and(|st| st.run.finished());
    let done = st.map_or(0, |st| st.run.episodes_done());
    let max = st.map_or(1, |st| st.run.max_episodes());
    let train_label = match (finished, done) {
        (true, _) => "Training finished",
        (false, 0) => "Train",
        _ => "Resume training",
    };
    let status = st.map(|st| st.status()).unwrap_or_default();
    let (code_line, code_values) =
        st.map_or((None, Vec::new()), |st| python_live(&st.run, training));
    let log = st.map(|st| st.run.log().join("\n")).unwrap_or_default();
    let c = &*canvases;
    html! {
        <article class="lesson-body dqn-lesson">
            <h2>{ "A deep Q-network balances the pole" }</h2>
            if !props.settings.is_embedded() {
                <section class="lesson-text">
                    <LessonText part="dqn/intro" />
                    // Written from the recipes' own configurations, so the text cannot drift.
                    <p id="recipe-lesson">{ format!("The lesson's recipe is its code to the letter: {}.",
                        sentence(&describe(&Recipe::Lesson.config()))) }</p>
                    <p id="recipe-improved">{ format!("The improved recipe keeps the same network and fixes what holds it back: {}.",
                        sentence(&describe(&Recipe::Improved.config()))) }</p>
                    <p>{ "Pick one, change any setting, and train; the same seed and settings always \
                          give the same run." }</p>
                </section>
            }
            <DqnForm settings={s.clone()} on_change={props.on_change.clone()} />
            if let Some(message) = (*build_error).clone() {
                <p class="error" role="alert">{ message }</p>
            }
            <PlayControls label="Training" playing={training} play_label={train_label}
                pause_label="Pause training" on_toggle={on_train}
                toggle_disabled={finished || st.is_none()} on_reset={on_reset}>
                <button type="button" onclick={on_watch} disabled={training || st.is_none()}>{ "Watch the greedy policy" }</button>
            </PlayControls>
            <label class="progress-label">{ format!("Episodes: {done} of {max}") }
                <progress max={max.to_string()} value={done.to_string()} />
            </label>
            <p class="dqn-status" aria-live="polite">{ status }</p>
            <p class="note dqn-backend" id="dqn-backend">{ backend.describe() }</p>
            <div class="dqn-stage">
                { captioned(html! {
                    <canvas ref={c.scene.clone()} class="cart-pole-canvas" role="img"
                        width={cart_pole::CANVAS_WIDTH.to_string()} height={cart_pole::CANVAS_HEIGHT.to_string()}
                        aria-label={SCENE_LABEL} />
                }, SCENE_LABEL) }
                { canvas(&c.q_bars, "q-bars", 320, 220, "Bars of the network's Q-values for the state shown.") }
            </div>
            { canvas(&c.network, "network", 640, 320,
                "The network drawn as lines between layers of 4, 24, 48 and 2 nodes: blue weights are positive, red negative, stronger lines larger.") }
            <p class="legend">{ format!("Weights: blue positive, red negative; {} levels of strength. Nodes shaded by their activation for the state shown.", network::LEVELS) }</p>
            { canvas(&c.survival, "survival", 640, 280, "Line chart of survival time per episode, its trailing-100 mean, and the 195-step solved line.") }
            <div class="dqn-small-charts">
                { canvas(&c.loss, "loss", 320, 200, "Line chart of the mean training loss per episode.") }
                { canvas(&c.epsilon, "epsilon", 320, 200, "Line chart of epsilon per episode.") }
                { canvas(&c.replay, "replay", 320, 200, "Line chart of the replay memory's fill per episode.") }
            </div>
            <h3>{ "Progress log" }</h3>
            <pre class="dqn-log" role="log" aria-label="Training log" tabindex="0">{ log }</pre>
            { code_panel(CodePanelProps {
                id: "dqn-code".into(),
                template: DQN.into(),
                values: python_values(&s.dqn.apply_to(s.recipe), s.recipe.id(), s.seed),
                active: code_line,
                live: code_values,
                idle: None,
                file_name: format!("icepole-dqn-{}-seed-{}.py", s.recipe.id(), s.seed).into(),
            }) }
            <DqnFiles stage={(*stage).clone()} on_loaded={on_loaded} />
            { seeds.view(s, window_width) }
        </article>
    }
}
