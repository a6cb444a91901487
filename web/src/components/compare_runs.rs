//! Several seeds at once, slippery and firm ice side by side: for each, the mean of the runs'
//! 50-episode moving averages inside a one-deviation band, with value iteration's optimum.
//! The runs are computed a slice per frame, with a progress bar.

use std::cell::RefCell;
use std::rc::Rc;

use icepole::agents::bucket_goal_counts;
use web_sys::{HtmlCanvasElement, HtmlInputElement};
use yew::prelude::*;

use crate::browser;
use crate::charts::qlearning::draw_band;
use crate::components::chart_canvas::{ChartCanvas, DrawChart};
use crate::components::frozen_lake::map_or_default;
use crate::frame_loop::FrameLoop;
use crate::stats::{WINDOW, mean_band, moving_average};
use crate::training::Training;
use crate::url_state::Settings;

/// Most seeds per comparison.
pub const MAX_SEEDS: u32 = 20;

/// Results of one side (slippery or firm).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Side {
    /// Each run's moving average.
    pub averages: Vec<Vec<f64>>,
    /// Each run's goal count in the last tenth.
    pub last_tenth: Vec<usize>,
    /// The optimum for this side.
    pub optimum: Option<f64>,
}

struct Job {
    queue: Vec<(bool, u64)>,
    current: Option<(bool, Training)>,
    sides: [Side; 2],
    total: usize,
}

/// Properties of [`CompareRuns`].
#[derive(Properties, PartialEq)]
pub struct CompareRunsProps {
    /// The settings (map, hyperparameters, first seed).
    pub settings: Settings,
}

fn side_text(name: &str, side: &Side) -> String {
    if side.last_tenth.is_empty() {
        return format!("{name}: not run yet.");
    }
    let n = side.last_tenth.len() as f64;
    let mean = side.last_tenth.iter().sum::<usize>() as f64 / n;
    format!(
        "{name}: {} runs, on average {mean:.1} goals in the last tenth of each run.",
        side.last_tenth.len()
    )
}

/// The comparison panel.
#[function_component(CompareRuns)]
pub fn compare_runs(props: &CompareRunsProps) -> Html {
    let seeds = use_state(|| 5u32);
    let job = use_mut_ref(|| None::<Job>);
    let result = use_state(|| [Side::default(), Side::default()]);
    let progress = use_state(|| 0.0f64);
    let running = use_state(|| false);
    let frames = use_mut_ref(|| None::<FrameLoop>);
    let version = use_state(|| 0u64);

    let on_seeds = {
        let seeds = seeds.clone();
        Callback::from(move |e: Event| {
            let v = e.target_unchecked_into::<HtmlInputElement>().value();
            if let Ok(n) = v.parse::<u32>() {
                seeds.set(n.clamp(1, MAX_SEEDS));
            }
        })
    };
    let on_run = {
        let (s, seeds, job, result, progress, running, frames, version) = (
            props.settings.clone(),
            *seeds,
            job.clone(),
            result.clone(),
            progress.clone(),
            running.clone(),
            frames.clone(),
            version.clone(),
        );
        Callback::from(move |_: MouseEvent| {
            let (map, _) = map_or_default(&s);
            let queue: Vec<(bool, u64)> = [true, false]
                .into_iter()
                .flat_map(|slip| (0..u64::from(seeds)).map(move |i| (slip, s.seed.wrapping_add(i))))
                .rev()
                .collect();
            let total = queue.len();
            *job.borrow_mut() = Some(Job {
                queue,
                current: None,
                sides: Default::default(),
                total,
            });
            running.set(true);
            progress.set(0.0);
            let (job, result, progress, running, version, s, map) = (
                job.clone(),
                result.clone(),
                progress.clone(),
                running.clone(),
                version.clone(),
                s.clone(),
                map.clone(),
            );
            let done_runs = Rc::new(RefCell::new(0usize));
            *frames.borrow_mut() = Some(FrameLoop::start(move |_| {
                let start = browser::now_ms();
                let mut guard = job.borrow_mut();
                let Some(j) = guard.as_mut() else {
                    return false;
                };
                while browser::now_ms() - start < 9.0 {
                    if j.current.is_none() {
                        let Some((slip, seed)) = j.queue.pop() else {
                            break;
                        };
                        match Training::new(map.clone(), slip, seed, &s) {
                            Ok(t) => j.current = Some((slip, t)),
                            Err(_) => continue,
                        }
                    }
                    let Some((slip, t)) = j.current.as_mut() else {
                        break;
                    };
                    t.advance_while(256, || browser::now_ms() - start < 9.0);
                    if t.is_finished() {
                        let side = &mut j.sides[usize::from(!*slip)];
                        side.averages.push(moving_average(t.run.returns(), WINDOW));
                        side.last_tenth
                            .push(*bucket_goal_counts(t.run.returns(), 10).last().unwrap_or(&0));
                        side.optimum = t.optimum;
                        j.current = None;
                        *done_runs.borrow_mut() += 1;
                    }
                }
                let finished = j.queue.is_empty() && j.current.is_none();
                progress.set(*done_runs.borrow() as f64 / j.total.max(1) as f64);
                if finished {
                    result.set(j.sides.clone());
                    version.set(*version + 1);
                    running.set(false);
                }
                !finished
            }));
        })
    };

    let dark = browser::prefers_dark();
    let episodes = props.settings.episodes as usize;
    let chart = |index: usize, title: &'static str| {
        let side = result[index].clone();
        let caption = format!("{title}: mean of {} seeds", side.averages.len());
        let label = side_text(title, &side);
        let draw: DrawChart = Rc::new(move |c: &HtmlCanvasElement| {
            // Nothing to draw before the first comparison: keeps the lesson quick to open.
            if side.averages.is_empty() {
                return Ok(());
            }
            let (m, lo, hi) = mean_band(&side.averages);
            draw_band(c, &caption, (&m, &lo, &hi), side.optimum, episodes, dark)
        });
        html! {
            <figure>
                <ChartCanvas id={if index == 0 { "band-slippery" } else { "band-firm" }} version={*version}
                    draw={draw} width={460} height={280} label={label.clone()} />
                <figcaption>{ label }</figcaption>
            </figure>
        }
    };
    html! {
        <section class="widget compare" aria-labelledby="compare-title">
            <h3 id="compare-title">{ "Several seeds, slippery and firm ice side by side" }</h3>
            <div class="copy-row">
                <label for="compare-seeds">{ "Seeds per side" }</label>
                <input id="compare-seeds" type="number" min="1" max={MAX_SEEDS.to_string()}
                    value={seeds.to_string()} onchange={on_seeds} disabled={*running} />
                <button type="button" onclick={on_run} disabled={*running}>{ "Compare" }</button>
            </div>
            <label for="compare-progress" class="progress-label">{ "Comparison progress" }</label>
            <progress id="compare-progress" max="1" value={progress.to_string()} />
            <div class="side-by-side">
                { chart(0, "Slippery ice") }
                { chart(1, "Firm ice") }
            </div>
        </section>
    }
}
