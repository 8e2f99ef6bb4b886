//! Learner benchmark (`hexapod bench learner`): SAC gradient steps per second with the paper's
//! networks at batch 256, against the machine's SGEMM floor measured in the same run.

mod clock;
mod floor;
mod learner;

pub use clock::{process_cpu_seconds, thread_cpu_seconds, Clock};
pub use floor::{cpu_model, machine_floor, Floor, FloorCandidate};
pub use learner::{
    bench_learner, compare_elementwise, compare_kernels, sac_update_shapes, time_shapes, update_rate,
    ElementwiseRate, KernelRate, LearnerBench, UpdateRate, BENCH_ACT_DIM, BENCH_OBS_DIM,
};
