//! The CartPole lesson: the cart and pole drawn to Gymnasium's geometry, pushed by the
//! learner with the arrow keys (or the two push buttons) or by a random agent, with the
//! observation read out and the random agent's episode lengths charted. The pushes' panel
//! replays the episode on screen in Gymnasium; the random agent's runs its first episodes.

use icepole::env::cart_pole::Push;
use icepole_lessons::cart_pole::sim::MAX_STEPS;
use icepole_lessons::cart_pole::stage::CartPoleStage;
use icepole_lessons::cart_pole::{prediction, table_size};
use icepole_lessons::prediction::Outcome;
use icepole_lessons::python::cart_pole::values as python_values;
use icepole_lessons::python::templates::{CART_POLE, CART_POLE_PUSHES, CART_POLE_TABLE};
use icepole_lessons::python::{cart_pole_pushes, cart_pole_table};
use yew::prelude::*;

use super::readout::Readout;
use crate::draw::cart_pole;
use crate::draw::chart_style::needs_fit;
use crate::draw::charts::cart_pole::draw_episode_lengths;
use crate::lessons::props::LessonProps;
use crate::platform::canvas::context_2d;
use crate::platform::frame_loop::FrameLoop;
use crate::platform::media;
use crate::widgets::caption::captioned;
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::lesson_text::LessonText;
use crate::widgets::play_controls::PlayControls;
use crate::widgets::prediction::prediction_view;

/// What the cart's canvas shows, for screen readers and for the caption under it.
const SCENE_LABEL: &str =
    "The cart on its track with the pole; dashed red lines mark ±2.4 m and a red wedge marks ±12°.";
/// What the episodes' chart shows.
const CHART_LABEL: &str =
    "Bar chart of the steps each random episode lasted, with their running mean.";

/// The CartPole lesson.
#[function_component(CartPoleLesson)]
pub fn cart_pole_lesson(props: &LessonProps) -> Html {
    let seed = props.settings.seed;
    let stage = use_mut_ref(|| CartPoleStage::new(seed));
    let (scene_ref, chart_ref) = (use_node_ref(), use_node_ref());
    let refresh = use_force_update();
    let bins = use_state(|| 10u32);
    // The prediction's state, afresh for each seed.
    let guess = use_state(|| None::<usize>);
    let outcome = use_state(|| None::<Result<Outcome, String>>);
    {
        let (guess, outcome) = (guess.clone(), outcome.clone());
        use_effect_with(seed, move |_| {
            guess.set(None);
            outcome.set(None);
        });
    }
    let on_guess = {
        let guess = guess.clone();
        Callback::from(move |i: usize| guess.set(Some(i)))
    };
    let on_predict = {
        let outcome = outcome.clone();
        Callback::from(move |()| outcome.set(Some(Ok(prediction::outcome(seed)))))
    };
    let on_bins = {
        let bins = bins.clone();
        Callback::from(move |e: InputEvent| {
            let input: web_sys::HtmlInputElement = e.target_unchecked_into();
            if let Ok(n) = input.value().parse::<u32>() {
                bins.set(n.clamp(*table_size::BINS.start(), *table_size::BINS.end()));
            }
        })
    };

    {
        let (stage, scene_ref, chart_ref, refresh) = (
            stage.clone(),
            scene_ref.clone(),
            chart_ref.clone(),
            refresh.clone(),
        );
        use_effect_with(seed, move |&seed| {
            *stage.borrow_mut() = CartPoleStage::new(seed);
            let frames = FrameLoop::start(move |t| {
                let mut st = stage.borrow_mut();
                let plan = st.plan_frame(t, !media::prefers_reduced_motion());
                let dark = media::prefers_dark();
                if let Some((_, ctx)) = context_2d(&scene_ref) {
                    let _ = cart_pole::draw(&ctx, plan.scene, dark);
                }
                if let Some((canvas, _)) = context_2d(&chart_ref)
                    && (plan.chart || needs_fit(&canvas))
                {
                    let _ = draw_episode_lengths(&canvas, st.sim.lengths(), MAX_STEPS, dark);
                }
                drop(st);
                if plan.refresh {
                    refresh.force_update();
                }
                true
            });
            move || drop(frames)
        });
    }

    let act = |f: fn(&mut CartPoleStage)| {
        let (stage, refresh) = (stage.clone(), refresh.clone());
        Callback::from(move |_: MouseEvent| {
            f(&mut stage.borrow_mut());
            refresh.force_update();
        })
    };
    let on_key = {
        let (stage, refresh) = (stage.clone(), refresh.clone());
        Callback::from(move |e: KeyboardEvent| {
            let p = match e.key().as_str() {
                "ArrowLeft" => Push::Left,
                "ArrowRight" => Push::Right,
                _ => return,
            };
            e.prevent_default();
            stage.borrow_mut().push(p);
            refresh.force_update();
        })
    };
    let on_left = act(|s| s.push(Push::Left));
    let on_right = act(|s| s.push(Push::Right));
    let on_play = act(CartPoleStage::toggle_playing);
    let on_step = act(CartPoleStage::step_random);
    let on_hundred = act(CartPoleStage::run_hundred);
    let on_reset = act(CartPoleStage::reset);

    let s = stage.borrow();
    let status = s.status();
    let (active, values) = cart_pole_pushes::live(&s.sim);
    let (table_line, table_values) = cart_pole_table::live(*bins);
    html! {
        <article class="lesson-body cart-pole-lesson">
            if !props.settings.is_embedded() {
                <h2>{ "CartPole" }</h2>
                <LessonText part="cartpole/intro" />
            }
            <div class="cart-pole-stage" tabindex="0" role="group" onkeydown={on_key}
                aria-label="CartPole. Press the left or right arrow key to push the cart.">
                { captioned(html! {
                    <canvas ref={scene_ref} class="cart-pole-canvas" role="img"
                        width={cart_pole::CANVAS_WIDTH.to_string()} height={cart_pole::CANVAS_HEIGHT.to_string()}
                        aria-label={SCENE_LABEL} />
                }, SCENE_LABEL) }
            </div>
            <p class="cart-pole-status" aria-live="polite">{ status }</p>
            <div class="controls button-row" role="group" aria-label="Push the cart">
                <button type="button" onclick={on_left}>{ "← Push left" }</button>
                <button type="button" onclick={on_right}>{ "Push right →" }</button>
            </div>
            <Readout state={s.sim.state()} last_push={s.sim.last_push()} />
            { code_panel(CodePanelProps {
                id: "pushes-code".into(),
                template: CART_POLE_PUSHES.into(),
                values: cart_pole_pushes::values(&s.sim, seed),
                active,
                live: values.clone(),
                idle: None,
                file_name: format!("icepole-cartpole-seed-{seed}-episode-{}.py", s.sim.episode()).into(),
            }) }
            <h3>{ "A random agent" }</h3>
            if !props.settings.is_embedded() {
                { prediction_view(&prediction::question(seed), *guess, outcome.as_ref(), &on_guess, &on_predict, false) }
            }
            <PlayControls label="Random agent" playing={s.playing} play_label="Play random agent"
                on_toggle={on_play} on_step={Some(on_step)} on_reset={on_reset}>
                <button type="button" onclick={on_hundred}>{ "Run 100 episodes" }</button>
            </PlayControls>
            <p class="cart-pole-summary">{ s.summary() }</p>
            { code_panel(CodePanelProps {
                id: "cartpole-code".into(),
                template: CART_POLE.into(),
                values: python_values(seed, 100),
                active,
                live: values,
                idle: None,
                file_name: format!("icepole-cartpole-seed-{seed}.py").into(),
            }) }
            { captioned(html! {
                <canvas ref={chart_ref} class="chart" width="640" height="260" role="img" aria-label={CHART_LABEL} />
            }, CHART_LABEL) }
            <section class="widget table-size" aria-labelledby="table-size-title">
                <h3 id="table-size-title">{ "Why not a Q-table?" }</h3>
                <div class="field">
                    <label for="field-bins">{ format!("Bins for each number: {}", *bins) }</label>
                    <input id="field-bins" type="range" min={table_size::BINS.start().to_string()}
                        max={table_size::BINS.end().to_string()} value={bins.to_string()} oninput={on_bins} />
                </div>
                <output for="field-bins" id="table-size" aria-live="polite">{ table_size::describe(*bins) }</output>
                { code_panel(CodePanelProps {
                    id: "table-code".into(),
                    template: CART_POLE_TABLE.into(),
                    values: cart_pole_table::values(*bins),
                    active: table_line,
                    live: table_values,
                    idle: None,
                    file_name: format!("icepole-cartpole-table-{}-bins.py", *bins).into(),
                }) }
            </section>
        </article>
    }
}
