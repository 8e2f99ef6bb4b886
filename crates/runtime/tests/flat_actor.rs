//! The allocation-free actor against the learner's engine (`ExportedPolicy::act_deterministic`,
//! the forward pass `hexapod eval` runs) and against an f64 evaluation of the same weights, on
//! random observations stepped one at a time, memory resets between episodes included. The
//! episode observations of the simulator are compared in `hexapod-train`'s `sim_robot` test.
//!
//! The history actor is checked against the f64 evaluation, not against the engine: the engine's
//! own f32 rounding depends on the weights and moves its actions by more than any fixed bound
//! on the gap between two f32 passes would allow (on the smooth frames below, 1e-5 held for the
//! 280k policy of `blind_s1` and not for the 400k policy of `b18`: 1.4e-5). The flat actor
//! accumulates in f64, so it is held to 5e-6 of the exact action, both on white noise (200
//! uniform frames in [−1, 1] drive the pre-tanh mean up to |μ| ≈ 50) and on smooth signals of
//! the size real frames have; the engine to 1e-4. The memoryless walk actor is checked against
//! the engine directly.

use hexapod_nn::{Activation, Arch, Mlp};
use hexapod_rl::{ExportedPolicy, HistoryConfig, PolicyHead};
use hexapod_runtime::{Actor, FlatActor};
use rand::{Rng, SeedableRng};
use std::path::PathBuf;

/// Steps between memory resets: longer than the blind actor's window (49 steps), so each
/// stretch covers the zero-padded start and the full window.
const EPISODE: usize = 200;

fn shipped(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../../policies/{name}/policy.safetensors"))
}

/// Random sensor signals: each observation column `c` is `A_c sin(ω_c k + φ_c)` at step `k`,
/// with `A_c` uniform in [0, 0.5], `ω_c` in [0, 0.5] rad per step and `φ_c` in [0, 2π), drawn
/// afresh for every episode. The size of real frames: along the blind policy's walk evaluation
/// episode every column the actor reads stays within ±0.62, apart from the previous action, the
/// gait clock and the quaternion's w (±1). With `A_c` up to 1 the engine's actions lie up to
/// 1.4e-5 from the flat actor's, which is the engine's rounding: the flat actor accumulates in
/// f64 and stays within the f64 bound below.
struct Signals {
    amp_freq_phase: Vec<(f32, f32, f32)>,
}

impl Signals {
    fn draw(d: usize, rng: &mut impl Rng) -> Self {
        let mut one =
            || (rng.gen_range(0.0..0.5), rng.gen_range(0.0..0.5), rng.gen_range(0.0..std::f32::consts::TAU));
        Self { amp_freq_phase: (0..d).map(|_| one()).collect() }
    }

    fn frame(&self, k: usize, out: &mut [f32]) {
        for (o, (a, w, ph)) in out.iter_mut().zip(&self.amp_freq_phase) {
            *o = a * (w * k as f32 + ph).sin();
        }
    }
}

/// Largest |Δaction| between the engine and the flat actor over `steps` steps of random
/// signals, both reset (and the signals redrawn) every [`EPISODE`] steps.
fn worst_difference(name: &str, steps: usize) -> f32 {
    let mut engine = ExportedPolicy::load(&shipped(name)).expect("policy");
    let mut flat = FlatActor::new(&engine);
    let (d, a) = (flat.obs_dim(), flat.act_dim());
    assert_eq!((d, a), (engine.obs_dim(), engine.act_dim()));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut signals = Signals::draw(d, &mut rng);
    let (mut obs, mut want, mut got, mut worst) = (vec![0.0; d], vec![0.0; a], vec![0.0; a], 0.0f32);
    for k in 0..steps {
        if k % EPISODE == 0 {
            engine.reset();
            flat.reset();
            signals = Signals::draw(d, &mut rng);
        }
        signals.frame(k % EPISODE, &mut obs);
        engine.act(&obs, &mut want);
        flat.act(&obs, &mut got);
        worst = want.iter().zip(&got).map(|(w, g)| (w - g).abs()).fold(worst, f32::max);
    }
    worst
}

#[test]
fn flat_actor_matches_the_engine_on_random_observations_of_a_memoryless_policy() {
    let worst = worst_difference("walk", 300);
    assert!(worst <= 1e-5, "walk: flat actor differs from the engine by {worst}");
}

#[test]
fn a_reset_forgets_the_window() {
    let engine = ExportedPolicy::load(&shipped("blind")).expect("blind policy");
    let (mut used, mut fresh) = (FlatActor::new(&engine), FlatActor::new(&engine));
    let d = used.obs_dim();
    let frame = |k: usize| -> Vec<f32> { (0..d).map(|i| ((i * 7 + k * 13) as f32 * 0.01).sin()).collect() };
    let (mut a, mut b) = (vec![0.0; 21], vec![0.0; 21]);
    for k in 0..60 {
        used.act(&frame(k), &mut a);
    }
    // Remembered frames change the action: the window is read.
    fresh.act(&frame(60), &mut b);
    used.act(&frame(60), &mut a);
    assert_ne!(a, b, "the window of 60 past frames made no difference");
    // After a reset the actor acts as one that never saw a frame, bit for bit.
    let mut never = FlatActor::new(&engine);
    used.reset();
    used.act(&frame(60), &mut a);
    never.act(&frame(60), &mut b);
    assert_eq!(a, b);
}

/// `mlp` in f64: `y = f(W·x + b)` layer by layer (`hexapod_nn::mlp`).
fn mlp64(mlp: &Mlp, params: &[f32], x: &[f64]) -> Vec<f64> {
    let mut h = x.to_vec();
    for l in mlp.layers() {
        let w = |i: usize, k: usize| f64::from(params[l.w + i * l.inp + k]);
        let z =
            (0..l.out).map(|i| f64::from(params[l.b + i]) + (0..l.inp).map(|k| w(i, k) * h[k]).sum::<f64>());
        h = z
            .map(|z| match l.act {
                Activation::Identity => z,
                Activation::Relu => z.max(0.0),
                Activation::Tanh => z.tanh(),
            })
            .collect();
    }
    h
}

/// The actor row `[frame ‖ window]` after `frames` (oldest first): window frame `i` lies
/// `(T − 1 − i)·stride` steps back, zeros before the first (`hexapod_rl::history`).
fn row64(h: &HistoryConfig, frames: &[Vec<f32>]) -> Vec<f64> {
    let now = frames.len() - 1;
    let mut row: Vec<f64> = frames[now].iter().map(|&v| f64::from(v)).collect();
    for i in 0..h.frames {
        let back = (h.frames - 1 - i) * h.stride;
        for r in &h.cols {
            match now.checked_sub(back) {
                Some(t) => row.extend(frames[t][r.clone()].iter().map(|&v| f64::from(v))),
                None => row.extend(std::iter::repeat_n(0.0, r.len())),
            }
        }
    }
    row
}

/// The deterministic action of a branched SAC history actor without observation normalisation,
/// in f64 from the formulas of `hexapod_nn::network` and `hexapod_nn::conv`.
fn action64(p: &ExportedPolicy, frames: &[Vec<f32>]) -> Vec<f64> {
    assert!(
        p.norm.is_none() && p.meta.head == PolicyHead::TanhGaussian,
        "the reference covers the blind actor"
    );
    let (Arch::Branched { branches, trunk }, Some(h)) = (p.actor.arch(), &p.meta.history) else {
        panic!("the reference covers the blind actor");
    };
    let (params, x) = (&p.actor.params, row64(h, frames));
    let mut concat = Vec::new();
    for b in branches {
        let g: Vec<f64> = b.cols.iter().flat_map(|r| r.clone()).map(|c| x[c]).collect();
        let input = match &b.conv {
            // y[w, f] = relu(b_f + Σ_j W_f[j] · x[w·s·C + j]), window-major.
            Some(c) => (0..c.spec.windows().expect("valid conv"))
                .flat_map(|w| {
                    let at = w * c.spec.stride * c.spec.channels;
                    mlp64(&c.mlp, params, &g[at..at + c.spec.kernel * c.spec.channels])
                })
                .collect(),
            None => g,
        };
        concat.extend(mlp64(&b.mlp, params, &input));
    }
    mlp64(trunk, params, &concat)[..p.meta.act_dim].iter().map(|m| m.tanh()).collect()
}

/// Largest |Δaction| of the flat actor and of the engine from the f64 evaluation, over `steps`
/// frames of `frame(k)`, every actor (and the f64 history) reset every `episode` steps.
fn gaps_from_f64(steps: usize, episode: usize, mut frame: impl FnMut(usize) -> Vec<f32>) -> (f64, f64) {
    let mut engine = ExportedPolicy::load(&shipped("blind")).expect("blind policy");
    let mut flat = FlatActor::new(&engine);
    let (mut frames, mut a, mut e) = (Vec::new(), vec![0.0; 21], vec![0.0; 21]);
    let (mut worst, mut engine_worst) = (0.0f64, 0.0f64);
    for k in 0..steps {
        if k % episode == 0 {
            frames.clear();
            flat.reset();
            engine.reset();
        }
        frames.push(frame(k));
        flat.act(&frames[frames.len() - 1], &mut a);
        engine.act(&frames[frames.len() - 1], &mut e);
        let want = action64(&engine, &frames);
        let gap = |v: &[f32]| want.iter().zip(v).map(|(w, g)| (w - f64::from(*g)).abs()).fold(0.0, f64::max);
        worst = worst.max(gap(&a));
        engine_worst = engine_worst.max(gap(&e));
    }
    (worst, engine_worst)
}

/// White noise, 300 frames uniform in [−1, 1], the window forgotten after 150.
#[test]
fn flat_actor_matches_an_f64_evaluation_on_white_noise_frames() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let d = ExportedPolicy::load(&shipped("blind")).expect("blind policy").obs_dim();
    let (worst, engine_worst) =
        gaps_from_f64(300, 150, |_| (0..d).map(|_| rng.gen_range(-1.0..1.0)).collect::<Vec<f32>>());
    // Measured: flat actor 1.8e-6 (f32 activations between layers), engine 1.6e-5.
    assert!(worst <= 5e-6, "flat actor differs from the f64 evaluation by {worst}");
    assert!(engine_worst <= 1e-4, "the engine differs from the f64 evaluation by {engine_worst}");
}

/// Smooth signals of the size real frames have, 1000 steps, redrawn and forgotten every
/// [`EPISODE`] steps.
#[test]
fn flat_actor_matches_an_f64_evaluation_on_random_frames_of_the_history_policy() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let d = ExportedPolicy::load(&shipped("blind")).expect("blind policy").obs_dim();
    let mut signals = Signals::draw(d, &mut rng);
    let (worst, engine_worst) = gaps_from_f64(1000, EPISODE, |k| {
        if k % EPISODE == 0 {
            signals = Signals::draw(d, &mut rng);
        }
        let mut obs = vec![0.0; d];
        signals.frame(k % EPISODE, &mut obs);
        obs
    });
    eprintln!("smooth frames: flat {worst:.3e}, engine {engine_worst:.3e} from the f64 evaluation");
    assert!(worst <= 5e-6, "flat actor differs from the f64 evaluation by {worst}");
    assert!(engine_worst <= 1e-4, "the engine differs from the f64 evaluation by {engine_worst}");
}

/// The columns of the slices `extra.actor_inputs` does not list, from `extra.obs_layout`.
fn unread_columns(p: &ExportedPolicy) -> Vec<usize> {
    let extra = &p.meta.extra;
    let read: Vec<&str> =
        extra["actor_inputs"].as_array().expect("list").iter().filter_map(|v| v.as_str()).collect();
    let slices = extra["obs_layout"]["slices"].as_array().expect("layout");
    let unread = slices.iter().filter(|s| !read.contains(&s["name"].as_str().unwrap_or("")));
    let range = |s: &serde_json::Value| {
        let r = &s["range"];
        (r["start"].as_u64().expect("start") as usize)..(r["end"].as_u64().expect("end") as usize)
    };
    unread.flat_map(range).collect()
}

/// What a driver may leave at zero: the blind frame's slices outside `actor_inputs` (linear
/// velocity, contacts, terrain scan, obstacle) change no action, now or through the window.
#[test]
fn the_blind_actor_ignores_the_slices_it_does_not_list() {
    let engine = ExportedPolicy::load(&shipped("blind")).expect("blind policy");
    let cols = unread_columns(&engine);
    assert_eq!(cols.len(), 3 + 6 + 15 + 4, "lin_vel, contacts, terrain_scan, obstacle");
    let (mut zeros, mut noise) = (FlatActor::new(&engine), FlatActor::new(&engine));
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let (mut a, mut b) = (vec![0.0; 21], vec![0.0; 21]);
    for _ in 0..80 {
        let mut frame: Vec<f32> = (0..zeros.obs_dim()).map(|_| rng.gen_range(-0.5..0.5)).collect();
        cols.iter().for_each(|&c| frame[c] = 0.0);
        zeros.act(&frame, &mut a);
        cols.iter().for_each(|&c| frame[c] = rng.gen_range(-5.0..5.0));
        noise.act(&frame, &mut b);
        assert_eq!(a, b);
    }
}
