//! The Q-learning lesson: the run the page drives ([`training`]), the lesson's state around it
//! ([`lab`]), what the page shows of it ([`view`]) and of it as the agent holds it
//! ([`agent_table`]), and several seeds compared ([`compare`]).
//! Runs a worker trains for the page: what to run and what comes back ([`remote`]), the fast
//! mode's run ([`fast_job`]) and one comparison run ([`compare_job`]).

pub mod agent_table;
pub mod compare;
pub mod compare_job;
pub mod fast_job;
pub mod lab;
pub mod optimum;
pub mod predictions;
pub mod remote;
pub mod remote_run;
pub mod row_only;
pub mod shaped_reward;
pub mod training;
pub mod view;
