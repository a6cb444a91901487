//! Turning the browser's frame timestamps into simulation steps and time budgets, so every
//! lesson animates at the speed it promises whatever the display's refresh rate, and training
//! shares a frame with drawing without dropping it.
//!
//! - [`Pacer`]: so many steps per second, at any frame rate (the random agents, Q-learning).
//! - [`StepClock`]: CartPole's fixed 50 Hz clock, with the fraction of the next step for
//!   drawing between two states.
//! - [`FrameBudget`] and [`run_for`]: how much of a frame training may take.
//! - [`DrawPace`]: when a fast animation draws (every step, or every other frame).
//! - [`Throttle`]: at most one drawing per interval, for runs that move on faster than a
//!   learner can follow.

mod budget;
mod draw_pace;
mod pacer;
mod step_clock;
mod throttle;

pub use budget::{FrameBudget, run_for};
pub use draw_pace::{DRAW_EACH_STEP_UP_TO, DrawPace, MANY_STEPS_REDRAW_MS};
pub use pacer::Pacer;
pub use step_clock::StepClock;
pub use throttle::Throttle;
