//! The CliffWalking lesson's page: the guesses, the controls, the chart and the three grids.
//! What it shows comes from the model's [`CliffView`]; the race's runs train in Web Workers,
//! or on the main thread a slice per animation frame ([`race_driver`]), so the page never
//! freezes, and the page says which. New settings, Reset and leaving the lesson stop the race
//! (every worker terminated).

use std::rc::Rc;

use icepole_lessons::animation::Throttle;
use icepole_lessons::cliff_walking::RaceConfig;
use icepole_lessons::cliff_walking::lab::CliffLab;
use icepole_lessons::cliff_walking::path_kind::PathKind;
use icepole_lessons::cliff_walking::view::{CliffView, SMOOTHING, recent_means};
use icepole_lessons::python::cliff_walking as python;
use icepole_lessons::python::{Tag, templates::CLIFF_WALKING};
use icepole_lessons::settings::{Settings, limits};
use web_sys::{HtmlCanvasElement, HtmlInputElement};
use yew::prelude::*;

use super::guesses::guesses;
use super::race_driver::{self, RaceDriver};
use crate::draw::charts::cliff_walking::draw_reward_sums;
use crate::draw::cliff_grid;
use crate::lessons::props::LessonProps;
use crate::platform::clock::now_ms;
use crate::platform::workers::backend;
use crate::platform::{canvas, media};
use crate::widgets::chart_canvas::{ChartCanvas, DrawChart};
use crate::widgets::code_panel::{CodePanelProps, code_panel};
use crate::widgets::hyper_fields::HyperFields;
use crate::widgets::lake_fields::LakeFields;
use crate::widgets::lesson_text::LessonText;
use crate::widgets::play_controls::PlayControls;

/// The least time between two redraws of the canvases while the race plays (ms).
const REDRAW_MS: f64 = 100.0;
/// The grid canvases' size: 60-pixel cells.
const GRID_SIZE: (u32, u32) = (720, 240);
/// The learning fields this lesson shows.
const FIELD_KEYS: &[&str] = &["alpha", "gamma", "episodes", "seeds"];
/// Canvas ids of the three grids, in the agents' order.
const GRID_IDS: [&str; 3] = ["cliff-grid-q", "cliff-grid-sarsa", "cliff-grid-expected"];

/// The lesson.
#[function_component(CliffWalkingLesson)]
pub fn cliff_walking_lesson(props: &LessonProps) -> Html {
    let s = props.settings.clone();
    let config = RaceConfig::from_settings(&s);
    let lab = use_mut_ref(|| CliffLab::new(config));
    // Bumped on every new race, so the canvases redraw even when the numbers look alike.
    let generation = use_mut_ref(|| 0u64);
    let driver = use_mut_ref(|| None::<RaceDriver>);
    // The canvases' version, and the pace of its bumps.
    let drawn = use_mut_ref(|| (u64::MAX, Throttle::new(REDRAW_MS)));
    let refresh = use_force_update();
    {
        // Leaving the lesson stops the race: its frame loop, or its workers.
        let driver = driver.clone();
        use_effect_with((), move |_| move || drop(driver.borrow_mut().take()));
    }
    let backend = backend::choose(s.workers);
    if *lab.borrow().race().config() != config {
        *driver.borrow_mut() = None;
        lab.borrow_mut().reset(config);
        *generation.borrow_mut() += 1;
    }

    let on_toggle = {
        let (lab, driver, refresh, backend) = (
            lab.clone(),
            driver.clone(),
            refresh.clone(),
            backend.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            if lab.borrow().is_playing() {
                race_driver::pause(&lab, &driver);
            } else {
                let redraw = refresh.clone();
                race_driver::play(
                    &lab,
                    &driver,
                    &backend,
                    Rc::new(move || redraw.force_update()),
                );
            }
            refresh.force_update();
        })
    };
    let on_step = {
        let (lab, driver, refresh) = (lab.clone(), driver.clone(), refresh.clone());
        Callback::from(move |_: MouseEvent| {
            lab.borrow_mut().step();
            if lab.borrow().race().is_finished() {
                // Paused workers have nothing left to run.
                *driver.borrow_mut() = None;
            }
            refresh.force_update();
        })
    };
    let on_reset = {
        let (lab, driver, refresh, generation) = (
            lab.clone(),
            driver.clone(),
            refresh.clone(),
            generation.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            *driver.borrow_mut() = None;
            lab.borrow_mut().reset(config);
            *generation.borrow_mut() += 1;
            refresh.force_update();
        })
    };
    let on_guess = {
        let (lab, refresh) = (lab.clone(), refresh.clone());
        Callback::from(move |(index, kind): (usize, PathKind)| {
            lab.borrow_mut().guess(index, kind);
            refresh.force_update();
        })
    };
    let on_epsilon = {
        let (s, on_change) = (s.clone(), props.on_change.clone());
        Callback::from(move |e: InputEvent| {
            let v = e.target_unchecked_into::<HtmlInputElement>().value();
            if let Ok(x) = v.parse::<f64>() {
                // Two decimals, as the slider steps: keeps the link short.
                let (lo, hi) = limits::EPSILON;
                let epsilon = ((x * 100.0).round() / 100.0).clamp(lo, hi);
                on_change.emit(Settings {
                    epsilon,
                    ..s.clone()
                });
            }
        })
    };

    let l = lab.borrow();
    let view = CliffView::of(&l, RaceConfig::clamps_episodes(&s));
    let (playing, finished) = (l.is_playing(), l.race().is_finished());
    let in_workers = race_driver::in_workers(&driver);
    let prompt = *l.prompt();
    let known_episodes = l.race().tally().known_episodes();
    // Once every run is over, the script's last line prints each agent's mean: light it.
    let summary = recent_means(l.race().tally()).filter(|_| finished && l.race().error().is_none());
    drop(l);
    let live: Vec<(String, String)> = summary
        .iter()
        .flatten()
        .map(|(name, mean)| (name.to_string(), mean.clone()))
        .collect();
    let active = (!live.is_empty()).then_some(Tag::Summary);
    // The canvases redraw at most every REDRAW_MS while racing (drawing every frame would take
    // the race's time), and always once it stops.
    let version = {
        let mut d = drawn.borrow_mut();
        // Every reported episode counts: runs land whole from workers, before the means grow.
        let key = (*generation.borrow() << 32) | known_episodes as u64;
        if key != d.0 && d.1.take(now_ms(), !playing) {
            d.0 = key;
        }
        d.0
    };
    let dark = media::prefers_dark();
    let draw_chart: DrawChart = {
        let (curves, episodes) = (Rc::new(view.curves.clone()), config.episodes);
        Rc::new(move |c| draw_reward_sums(c, &curves, episodes, SMOOTHING, dark))
    };
    let grids = view.agents.iter().zip(GRID_IDS).map(|(agent, id)| {
        let picture = agent.picture.clone();
        let draw: DrawChart = Rc::new(move |c: &HtmlCanvasElement| {
            if let Some(ctx) = canvas::context_of(c) {
                let (w, h) = (f64::from(c.width()), f64::from(c.height()));
                cliff_grid::paint(&ctx, w, h, &picture, dark);
            }
            Ok(())
        });
        html! {
            <figure class="cliff-grid">
                <figcaption><strong>{ agent.name }</strong>{ format!(" — {}", agent.summary) }</figcaption>
                <ChartCanvas {id} version={version} draw={draw} label={agent.label.clone()}
                    width={GRID_SIZE.0} height={GRID_SIZE.1} />
            </figure>
        }
    });
    let embed = s.is_embedded();
    html! {
        <article class="lesson-body cliff-walking">
            if !embed {
                <h2>{ "On- and off-policy: CliffWalking" }</h2>
                <LessonText part="cliffwalking/intro" />
            }
            { guesses([0, 1, 2].map(|i| prompt.guess_for(i)), prompt.is_locked(), &on_guess, view.answers.as_deref()) }
            <div class="widget cliff-widget">
                <PlayControls label="Training" {playing} play_label="Train" {on_toggle}
                    toggle_disabled={finished} on_step={Some(on_step)} step_disabled={playing || finished || in_workers} {on_reset} />
                <label for="cliff-progress" class="progress-label">{ "Training progress" }</label>
                <progress id="cliff-progress" max="1" value={view.progress.to_string()}
                    data-episodes={view.episodes_done.to_string()} data-finished={finished.to_string()}>
                    { format!("{:.0}%", view.progress * 100.0) }</progress>
                <p class="status" id="cliff-status" role="status">{ view.status.clone() }</p>
                <p class="note" id="cliff-backend">{ backend.describe() }</p>
                { for view.notes.iter().map(|n| html! { <p class="note">{ n.clone() }</p> }) }
                <div class="field">
                    <label for="field-epsilon">{ format!("Exploration epsilon: {}", s.epsilon) }</label>
                    <input id="field-epsilon" type="range" min={limits::EPSILON.0.to_string()}
                        max={limits::EPSILON.1.to_string()} step="0.01" value={s.epsilon.to_string()}
                        oninput={on_epsilon} disabled={playing} />
                </div>
                <ChartCanvas id="cliff-chart" version={version} draw={draw_chart} label={view.chart_label.clone()} />
                <div class="cliff-grids">{ for grids }</div>
                { code_panel(CodePanelProps {
                    id: "cliff-code".into(),
                    template: CLIFF_WALKING.into(),
                    values: python::values(&config),
                    active,
                    live,
                    idle: Some("No line is lit while the runs train; when all are over, the last line lights with the means it prints.".into()),
                    file_name: python::file_name(&config).into(),
                }) }
            </div>
            <HyperFields settings={s.clone()} on_change={props.on_change.clone()} disabled={playing}
                keys={FIELD_KEYS} />
            <LakeFields settings={s.clone()} on_change={props.on_change.clone()} disabled={playing}
                show_map={false} legend="The ground"
                slippery_label="Slippery ground (a move goes sideways two times in three)" />
            if !embed {
                <LessonText part="cliffwalking/epsilon" />
            }
        </article>
    }
}
