//! Colored exploration noise (`[sac.exploration]`): the inverse DFT against numpy, the
//! sequences' statistics against the `colorednoise` scaling, determinism, and SAC acting with it.

use std::ops::ControlFlow;

use hexapod_rl::colored_noise::{inverse_real_dft, powerlaw_sequence, ColoredNoise, ExplorationNoise};
use hexapod_rl::{
    ActorArch, OffPolicyAgent, OffPolicyTrainer, Pendulum, ReplayConfig, Sac, SacConfig, Warmup,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

#[test]
fn inverse_real_dft_matches_numpy() {
    // numpy 2.4: np.fft.irfft(re + 1j*im, n=t) with re = [0.3, -1.2, 0.7, 2.0, -0.4][:t//2+1],
    // im = [9.0, 0.5, -0.8, 1.1, 7.0][:t//2+1] (bin 0's and bin t/2's imaginary parts ignored).
    let re = [0.3, -1.2, 0.7, 2.0, -0.4];
    let im = [9.0, 0.5, -0.8, 1.1, 7.0];
    let even =
        [0.3625, -0.561028137424, -0.0375, 0.170342712475, -0.0375, 1.136028137424, -0.3375, -0.395342712475];
    let odd = [
        0.471428571429,
        -0.755467336092,
        0.302505771504,
        -0.197789749732,
        0.896397541087,
        0.287966523887,
        -0.705041322082,
    ];
    for expected in [&even[..], &odd[..]] {
        let t = expected.len();
        let mut out = vec![0.0; t];
        inverse_real_dft(&re[..t / 2 + 1], &im[..t / 2 + 1], t, &mut out);
        for (n, (y, e)) in out.iter().zip(expected).enumerate() {
            assert!((y - e).abs() < 1e-11, "t {t}, n {n}: {y} vs numpy {e}");
        }
    }
}

/// Mean within-sequence variance and lag-1 / lag-10 autocorrelation over `count` sequences.
fn statistics(beta: f64, count: usize) -> (f64, f64, f64) {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (t, mut var, mut r1, mut r10, mut power) = (500, 0.0, 0.0, 0.0, 0.0);
    for _ in 0..count {
        let y = powerlaw_sequence(beta, t, &mut rng);
        let mean = y.iter().sum::<f64>() / t as f64;
        var += y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / t as f64;
        power += y.iter().map(|v| v * v).sum::<f64>() / t as f64;
        r1 += y.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / (t - 1) as f64;
        r10 += y.iter().zip(&y[10..]).map(|(a, b)| a * b).sum::<f64>() / (t - 10) as f64;
    }
    (var / count as f64, r1 / power, r10 / power)
}

#[test]
fn sequences_have_the_reference_variance_and_correlation() {
    // colorednoise.powerlaw_psd_gaussian's method in numpy (2 000 sequences of 500, seed 0):
    // beta 0 → within-sequence variance 1.002, lag-1 autocorrelation −0.000, lag-10 −0.000;
    // beta 1 → 0.994, 0.749, 0.387; beta 2 → 1.002, 0.993, 0.913.
    for (beta, want) in [(0.0, (1.002, 0.0, 0.0)), (1.0, (0.994, 0.749, 0.387)), (2.0, (1.002, 0.993, 0.913))]
    {
        let (var, r1, r10) = statistics(beta, 400);
        assert!((var - want.0).abs() < 0.06, "beta {beta}: variance {var} vs {}", want.0);
        assert!((r1 - want.1).abs() < 0.04, "beta {beta}: lag-1 {r1} vs {}", want.1);
        assert!((r10 - want.2).abs() < 0.06, "beta {beta}: lag-10 {r10} vs {}", want.2);
    }
}

fn draws(noise: &mut ColoredNoise, env: usize, steps: usize) -> Vec<f32> {
    let mut out = vec![0.0; 2 * steps];
    for k in 0..steps {
        noise.next(env, &mut out[2 * k..2 * k + 2]);
    }
    out
}

#[test]
fn noise_is_keyed_by_seed_row_and_episode_start() {
    let cfg = ExplorationNoise { beta: 1.0, sequence_steps: 50 };
    let fresh = |seed, env, start| {
        let mut noise = ColoredNoise::new(cfg.clone(), 2, seed);
        noise.episode_start(env, start);
        draws(&mut noise, env, 120)
    };
    let a = fresh(1, 0, 0);
    assert_eq!(a, fresh(1, 0, 0), "same keys, same sequence");
    for other in [fresh(2, 0, 0), fresh(1, 1, 0), fresh(1, 0, 500)] {
        assert_ne!(a, other);
    }
    // An episode longer than one sequence draws the next one rather than repeating it.
    assert_ne!(a[..100], a[100..200]);
    // A new episode start on the same row begins afresh, keyed by its start.
    let mut noise = ColoredNoise::new(cfg.clone(), 2, 1);
    noise.episode_start(0, 0);
    let _ = draws(&mut noise, 0, 30);
    noise.episode_start(0, 500);
    assert_eq!(draws(&mut noise, 0, 120), fresh(1, 0, 500));
}

fn small_sac(beta: f32, replay: ReplayConfig) -> Sac {
    let cfg = SacConfig {
        replay,
        actor: ActorArch::Mlp { hidden: vec![8] },
        critic_hidden: vec![8],
        exploration: ExplorationNoise { beta, sequence_steps: 200 },
        ..SacConfig::default()
    };
    Sac::new(cfg, 3, 1, 1).expect("sac")
}

/// Lag-1 autocorrelation of SAC's exploration actions on one fixed observation (so the mean
/// action stays put and only ε moves).
fn lag1_on_fixed_obs(beta: f32) -> f64 {
    let mut sac = small_sac(beta, ReplayConfig::default());
    sac.episode_start(0, 0);
    let mut a = vec![0.0f32; 300];
    for k in 0..300 {
        sac.act_explore(&[0.3, -0.2, 0.5], 1, &mut a[k..k + 1]);
    }
    let mean = a.iter().map(|&v| v as f64).sum::<f64>() / a.len() as f64;
    let c =
        |k: usize| a.iter().zip(&a[k..]).map(|(x, y)| (*x as f64 - mean) * (*y as f64 - mean)).sum::<f64>();
    c(1) / c(0)
}

#[test]
fn sac_explores_with_noise_of_the_configured_colour() {
    let (white, red) = (lag1_on_fixed_obs(0.0), lag1_on_fixed_obs(2.0));
    assert!(white.abs() < 0.15 && red > 0.9, "lag-1 autocorrelation: white {white}, red {red}");
}

/// Records the episode starts the training loop reports, acting as `sac`.
struct Recorder(Sac, Vec<(usize, u64)>);

impl OffPolicyAgent for Recorder {
    type Losses = <Sac as OffPolicyAgent>::Losses;
    fn act_explore(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        self.0.act_explore(obs, n, out);
    }
    fn episode_start(&mut self, env: usize, env_steps: u64) {
        self.1.push((env, env_steps));
        self.0.episode_start(env, env_steps);
    }
    fn update(&mut self, batch: &hexapod_rl::replay::Batch) -> Self::Losses {
        self.0.update(batch)
    }
    fn rng(&mut self) -> &mut ChaCha8Rng {
        self.0.rng()
    }
}

/// Two pendulums, 225 vector steps of an untrained SAC acting before learning starts: the
/// episode starts seen and the actions stored.
fn run_two_pendulums(beta: f32) -> (Vec<(usize, u64)>, Vec<f32>) {
    let replay = ReplayConfig {
        buffer_size: 1_000,
        learning_starts: 10_000,
        warmup: Warmup::Policy,
        ..ReplayConfig::default()
    };
    let mut agent = Recorder(small_sac(beta, replay.clone()), Vec::new());
    let mut env = Pendulum::new(2);
    let mut trainer = OffPolicyTrainer::new(replay, &mut env, 3).expect("reset");
    let flow = trainer.run(&mut agent, &mut env, 225, &mut |_| ControlFlow::Continue(())).expect("run");
    assert!(flow.is_continue());
    (agent.1, trainer.replay.act[..450].to_vec())
}

#[test]
fn training_loop_reports_episode_starts_and_repeats_itself() {
    let (starts, red) = run_two_pendulums(2.0);
    // Both envs start at 0 transitions and again after their 200-step truncation (400 in all).
    assert_eq!(starts, [(0, 0), (1, 0), (0, 400), (1, 400)]);
    assert_eq!(red, run_two_pendulums(2.0).1, "same seed, same actions");
    assert_ne!(red, run_two_pendulums(0.0).1);
}

#[test]
fn out_of_range_colour_is_refused_by_name() {
    let cfg = SacConfig {
        exploration: ExplorationNoise { beta: 4.0, sequence_steps: 500 },
        ..SacConfig::default()
    };
    let err = Sac::new(cfg, 3, 1, 1).expect_err("beta 4 is out of range").to_string();
    assert!(err.contains("exploration.beta"), "{err}");
}
