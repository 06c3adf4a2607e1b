//! Full-effort laws, one test binary: joint torque capacity, Hill-type muscles, and the
//! command lines' max-lift and simulate --law.

mod capacity;
mod cli_effort;
mod hill;
#[path = "../support/mod.rs"]
mod support;
