//! The CartPole lesson: the cart and pole drawn to Gymnasium's geometry, pushed by the
//! learner with the arrow keys (or the two push buttons) or by a random agent, with the
//! observation read out and the random agent's episode lengths charted.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::env::cart_pole::Push;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};
use yew::prelude::*;

use crate::browser;
use crate::charts::cart_pole::draw_episode_lengths;
use crate::components::cart_pole_frames::{FrameLoop, StepClock};
use crate::components::cart_pole_readout::Readout;
use crate::components::cart_pole_sim::{CartPoleSim, Ending, MAX_STEPS};
use crate::components::lesson_view::LessonProps;
use crate::render::cart_pole;

/// What the animation loop and the controls share.
struct Stage {
    sim: CartPoleSim,
    playing: bool,
    clock: StepClock,
    charted: Option<usize>,
    last_ui_update: f64,
}

/// The 2d context of the canvas behind `node`.
pub fn context_2d(node: &NodeRef) -> Option<(HtmlCanvasElement, CanvasRenderingContext2d)> {
    let canvas = node.cast::<HtmlCanvasElement>()?;
    let ctx = canvas.get_context("2d").ok()??.dyn_into().ok()?;
    Some((canvas, ctx))
}

/// One animation frame: advance the random agent by the 50 Hz steps due, draw the scene
/// (between the last two states unless the learner asked for less motion) and, when an
/// episode has finished, the chart. Returns whether the read-out needs refreshing.
fn frame(stage: &mut Stage, timestamp: f64, scene: &NodeRef, chart: &NodeRef) -> bool {
    let (steps, alpha) = stage.clock.tick(timestamp);
    let mut changed = false;
    if stage.playing {
        for _ in 0..steps {
            stage.sim.random_step();
            changed = true;
        }
    }
    let sim = &stage.sim;
    let smooth = stage.playing && !browser::prefers_reduced_motion();
    let state = if smooth {
        cart_pole::interpolate(sim.previous(), sim.state(), alpha)
    } else {
        sim.state()
    };
    if let Some((_, ctx)) = context_2d(scene) {
        let _ = cart_pole::draw(&ctx, state);
    }
    if stage.charted != Some(sim.lengths().len())
        && let Some((canvas, _)) = context_2d(chart)
    {
        let _ = draw_episode_lengths(&canvas, sim.lengths(), MAX_STEPS);
        stage.charted = Some(sim.lengths().len());
    }
    // The read-out is DOM: refresh it at most ten times a second.
    if changed && timestamp - stage.last_ui_update > 100.0 {
        stage.last_ui_update = timestamp;
        return true;
    }
    false
}

/// The CartPole lesson.
#[function_component(CartPoleLesson)]
pub fn cart_pole_lesson(props: &LessonProps) -> Html {
    let seed = props.settings.seed;
    let stage = use_mut_ref(|| Stage {
        sim: CartPoleSim::new(seed),
        playing: false,
        clock: StepClock::default(),
        charted: None,
        last_ui_update: 0.0,
    });
    let (scene_ref, chart_ref) = (use_node_ref(), use_node_ref());
    let refresh = use_force_update();

    {
        let (stage, scene_ref, chart_ref, refresh) = (
            stage.clone(),
            scene_ref.clone(),
            chart_ref.clone(),
            refresh.clone(),
        );
        use_effect_with(seed, move |&seed| {
            {
                let mut s = stage.borrow_mut();
                s.sim = CartPoleSim::new(seed);
                s.playing = false;
                s.charted = None;
            }
            let frames = FrameLoop::start(move |t| {
                if frame(&mut stage.borrow_mut(), t, &scene_ref, &chart_ref) {
                    refresh.force_update();
                }
                true
            });
            move || drop(frames)
        });
    }

    let act = |stage: &Rc<RefCell<Stage>>, refresh: &UseForceUpdateHandle, f: fn(&mut Stage)| {
        let (stage, refresh) = (stage.clone(), refresh.clone());
        Callback::from(move |_: MouseEvent| {
            f(&mut stage.borrow_mut());
            refresh.force_update();
        })
    };
    fn push(s: &mut Stage, p: Push) {
        s.playing = false;
        s.sim.push(p);
    }
    let on_key = {
        let (stage, refresh) = (stage.clone(), refresh.clone());
        Callback::from(move |e: KeyboardEvent| {
            let p = match e.key().as_str() {
                "ArrowLeft" => Push::Left,
                "ArrowRight" => Push::Right,
                _ => return,
            };
            e.prevent_default();
            push(&mut stage.borrow_mut(), p);
            refresh.force_update();
        })
    };
    let on_left = act(&stage, &refresh, |s| push(s, Push::Left));
    let on_right = act(&stage, &refresh, |s| push(s, Push::Right));
    let on_play = act(&stage, &refresh, |s| {
        s.playing = !s.playing;
        s.clock.pause();
    });
    let on_step = act(&stage, &refresh, |s| {
        s.playing = false;
        s.sim.random_step();
    });
    let on_hundred = act(&stage, &refresh, |s| {
        s.playing = false;
        s.sim.run_random_episodes(100);
    });
    let on_reset = {
        let (stage, refresh) = (stage.clone(), refresh.clone());
        Callback::from(move |_: MouseEvent| {
            let mut s = stage.borrow_mut();
            s.sim = CartPoleSim::new(seed);
            s.playing = false;
            s.charted = None;
            drop(s);
            refresh.force_update();
        })
    };

    let s = stage.borrow();
    let lengths = s.sim.lengths();
    let mean = if lengths.is_empty() {
        String::from("none yet")
    } else {
        format!(
            "{:.1} steps",
            lengths.iter().map(|&l| f64::from(l)).sum::<f64>() / lengths.len() as f64
        )
    };
    let status = match s.sim.ending() {
        Ending::Running => format!("Step {} of at most {MAX_STEPS}.", s.sim.steps()),
        Ending::Terminated => format!(
            "The episode ended after {} steps: the pole passed 12° or the cart left the track. \
             Push again to start a new one.",
            s.sim.steps()
        ),
        Ending::Truncated => {
            format!("The pole stayed up for all {MAX_STEPS} steps. A perfect episode.")
        }
    };
    html! {
        <article class="lesson-body cart-pole-lesson">
            <h2>{ "CartPole" }</h2>
            if !props.settings.embed {
                <section class="lesson-text">
                    <p>{ "A pole stands on a hinge on top of a cart that rolls along a frictionless track. \
                          Fifty times a second you must push the cart, left or right, with a force of \
                          10 newtons; there is no \"do nothing\". Every step the pole stays up earns one \
                          point. The episode ends when the pole leans more than 12° from upright, when \
                          the cart's centre leaves the track at ±2.4 m, or after 200 steps, which in \
                          CartPole-v0 (the version the lesson uses) counts as a perfect run." }</p>
                    <p class="note">{ "A note on the numbers: the lesson's text says the pole may lean 15°. \
                          The environment's code, Gymnasium's and this one, ends the episode at 12° \
                          (0.2094 rad); the 15° comes from old gym documentation. The red wedge on the \
                          canvas marks the real limit." }</p>
                    <p>{ "Click the picture (or tab to it) and use the ← and → keys: each press is one \
                          20 ms step with that push. Then let a random agent try, and see how soon it \
                          fails." }</p>
                </section>
            }
            <div class="cart-pole-stage" tabindex="0" role="group" onkeydown={on_key}
                aria-label="CartPole. Press the left or right arrow key to push the cart.">
                <canvas ref={scene_ref} class="cart-pole-canvas" role="img"
                    width={cart_pole::CANVAS_WIDTH.to_string()} height={cart_pole::CANVAS_HEIGHT.to_string()}
                    aria-label="The cart on its track with the pole; dashed red lines mark ±2.4 m and a red wedge marks ±12°." />
            </div>
            <p class="cart-pole-status" aria-live="polite">{ status }</p>
            <div class="controls button-row" role="group" aria-label="Push the cart">
                <button type="button" onclick={on_left}>{ "← Push left" }</button>
                <button type="button" onclick={on_right}>{ "Push right →" }</button>
            </div>
            <Readout state={s.sim.state()} last_push={s.sim.last_push()} />
            <h3>{ "A random agent" }</h3>
            <div class="controls button-row" role="group" aria-label="Random agent">
                <button type="button" onclick={on_play} aria-pressed={s.playing.to_string()}>
                    { if s.playing { "Pause" } else { "Play random agent" } }
                </button>
                <button type="button" onclick={on_step}>{ "Step" }</button>
                <button type="button" onclick={on_hundred}>{ "Run 100 episodes" }</button>
                <button type="button" onclick={on_reset}>{ "Reset" }</button>
            </div>
            <p class="cart-pole-summary">
                { format!("Episodes finished: {}. Mean length: {mean}.", lengths.len()) }
            </p>
            <canvas ref={chart_ref} class="chart" width="640" height="260" role="img"
                aria-label="Bar chart of the steps each random episode lasted, with their running mean." />
        </article>
    }
}
