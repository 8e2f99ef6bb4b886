//! DAgger (Ross, Gordon & Bagnell 2011, "A Reduction of Imitation Learning and Structured
//! Prediction to No-Regret Online Learning"), the way Lee et al. 2020 trained their blind ANYmal
//! controller: a teacher that reads what the simulator knows labels every state the student
//! visits, and the student — a network over what the robot senses — regresses the teacher's
//! actions on all the states gathered so far.
//!
//! - [`DaggerConfig`]: learning rate, minibatch, the aggregate's size, the teacher's share.
//! - [`loss`]: the imitation loss and the teacher's share, one pure function each.
//! - [`Dagger`]: the student, its optimiser, one gradient step per call.
//! - [`DaggerTrainer`]: the loop — act (teacher with probability β, else student), store the
//!   teacher's label of the state, step the envs, regress.

mod agent;
mod aggregate;
mod config;
pub mod loss;
mod trainer;

pub use agent::{Dagger, DaggerLosses};
pub use config::DaggerConfig;
pub use trainer::{DaggerTrainer, Labeller};

#[cfg(test)]
mod tests;
