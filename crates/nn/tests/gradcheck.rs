//! Finite-difference checks of every backward pass in the engine.
#![allow(clippy::needless_range_loop, clippy::single_range_in_vec_init)]

use hexapod_nn::tanh_gaussian::{backward_row, sample_row};
use hexapod_nn::{Activation, NetSpec, Network};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Loss `L = Σ c ⊙ net(x)` with fixed random `c`; compares analytic and central-difference
/// gradients (f64 accumulation of an f32 network, relative tolerance).
fn check_network(spec: NetSpec, out_act: Activation, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut net = Network::new(&spec, out_act, &mut rng).expect("spec");
    let n = 5;
    let (din, dout) = (net.in_dim(), net.out_dim());
    let x: Vec<f32> = (0..n * din).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let c: Vec<f32> = (0..n * dout).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let mut cache = net.cache(n);
    let loss = |net: &Network, x: &[f32], cache: &mut hexapod_nn::NetCache| -> f64 {
        net.forward(x, n, cache).iter().zip(&c).map(|(y, c)| (*y as f64) * (*c as f64)).sum()
    };
    loss(&net, &x, &mut cache);
    net.output_grad_mut(&mut cache)[..n * dout].copy_from_slice(&c);
    let mut grads = vec![0.0; net.num_params()];
    let mut dx = vec![0.0; n * din];
    net.backward(&x, n, &mut cache, Some(&mut grads), Some(&mut dx));
    let h = 1e-3f32;
    let mut worst = 0.0f64;
    for i in 0..net.num_params() {
        let p0 = net.params[i];
        net.params[i] = p0 + h;
        let lp = loss(&net, &x, &mut cache);
        net.params[i] = p0 - h;
        let lm = loss(&net, &x, &mut cache);
        net.params[i] = p0;
        let fd = (lp - lm) / (2.0 * h as f64);
        let err = (fd - grads[i] as f64).abs() / (1e-2 + fd.abs());
        if err > 2e-2 {
            eprintln!("param {i}: finite difference {fd}, analytic {}", grads[i]);
        }
        worst = worst.max(err);
    }
    let mut xs = x.clone();
    for i in 0..xs.len() {
        let x0 = xs[i];
        xs[i] = x0 + h;
        let lp = loss(&net, &xs, &mut cache);
        xs[i] = x0 - h;
        let lm = loss(&net, &xs, &mut cache);
        xs[i] = x0;
        let fd = (lp - lm) / (2.0 * h as f64);
        worst = worst.max((fd - dx[i] as f64).abs() / (1e-2 + fd.abs()));
    }
    // h = 1e-3: a larger step crosses ReLU kinks (z within h of 0) for many entries.
    assert!(worst < 2e-2, "worst relative error {worst}");
}

#[test]
fn dense_layer_identity_relu_tanh() {
    for (k, act) in [Activation::Identity, Activation::Relu, Activation::Tanh].into_iter().enumerate() {
        check_network(NetSpec::Plain { inp: 4, hidden: vec![], out: 3 }, act, 10 + k as u64);
    }
}

#[test]
fn plain_mlp_relu_hidden_tanh_output() {
    check_network(NetSpec::Plain { inp: 6, hidden: vec![7, 5], out: 3 }, Activation::Tanh, 3);
}

#[test]
fn branched_network_with_ignored_and_split_columns() {
    let spec = NetSpec::Branched {
        inp: 9,
        branches: vec![(vec![0..2, 6..7], vec![4]), (vec![2..5, 8..9], vec![5, 3])],
        convs: vec![],
        hidden: vec![6],
        out: 4,
    };
    check_network(spec, Activation::Identity, 4);
}

#[test]
fn branched_network_with_a_temporal_convolution_branch() {
    use hexapod_nn::ConvSpec;
    // Columns 3..27: 6 frames × 4 channels, convolved (kernel 3, stride 2 → 2 windows × 5
    // filters) before the branch MLP; a plain branch beside it and an ignored column 0.
    let conv = ConvSpec { frames: 6, channels: 4, kernel: 3, stride: 2, filters: 5 };
    let spec = NetSpec::Branched {
        inp: 27,
        branches: vec![(vec![1..3], vec![4]), (vec![3..27], vec![6])],
        convs: vec![None, Some(conv)],
        hidden: vec![5],
        out: 3,
    };
    check_network(spec, Activation::Identity, 6);
}

#[test]
fn convolution_that_does_not_fit_its_columns_is_refused() {
    use hexapod_nn::{ConvSpec, NetError};
    let conv = ConvSpec { frames: 5, channels: 4, kernel: 3, stride: 1, filters: 2 };
    let spec = NetSpec::Branched {
        inp: 24,
        branches: vec![(vec![0..24], vec![4])],
        convs: vec![Some(conv)],
        hidden: vec![],
        out: 2,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let e = Network::new(&spec, Activation::Identity, &mut rng).expect_err("20 ≠ 24 columns");
    assert!(matches!(e, NetError::ConvShape { branch: 0, width: 24, .. }), "{e}");
}

#[test]
fn tanh_gaussian_backward_matches_finite_differences() {
    let d = 3;
    let head = [0.3f32, -1.2, 0.8, -0.5, 0.1, 1.5];
    let eps = [0.7f32, -1.1, 0.2];
    let (ga, gp) = ([0.4f32, -0.9, 1.3], 0.6f32);
    let f = |hd: &[f32]| -> f64 {
        let mut a = [0.0; 3];
        let lp = sample_row(hd, &eps, &mut a);
        a.iter().zip(&ga).map(|(a, g)| (*a * g) as f64).sum::<f64>() + (gp * lp) as f64
    };
    let mut a = [0.0; 3];
    sample_row(&head, &eps, &mut a);
    let mut dh = [0.0; 6];
    backward_row(&head, &eps, &a, &ga, gp, &mut dh);
    for i in 0..2 * d {
        let (mut p, mut m) = (head, head);
        p[i] += 1e-3;
        m[i] -= 1e-3;
        let fd = (f(&p) - f(&m)) / 2e-3;
        assert!((fd - dh[i] as f64).abs() < 1e-2 * (1.0 + fd.abs()), "entry {i}: fd {fd} vs {}", dh[i]);
    }
}

#[test]
fn forward_backward_split_across_threads_matches_serial() {
    let spec = NetSpec::Branched {
        inp: 40,
        branches: vec![(vec![0..10], vec![128]), (vec![10..40], vec![128])],
        convs: vec![],
        hidden: vec![256],
        out: 36,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let net = Network::new(&spec, Activation::Tanh, &mut rng).expect("spec");
    let n = 96;
    let x: Vec<f32> = (0..n * 40).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let dy: Vec<f32> = (0..n * 36).map(|_| rng.gen_range(-1.0..1.0)).collect();
    let run = || {
        let mut cache = net.cache(n);
        let y = net.forward(&x, n, &mut cache).to_vec();
        net.output_grad_mut(&mut cache)[..n * 36].copy_from_slice(&dy);
        let (mut g, mut dx) = (vec![0.0; net.num_params()], vec![0.0; n * 40]);
        net.backward(&x, n, &mut cache, Some(&mut g), Some(&mut dx));
        (y, g, dx)
    };
    let serial = run();
    let pool = hexapod_nn::Threads::new(2).expect("pool");
    let split = pool.install(run);
    for (a, b) in [(&serial.0, &split.0), (&serial.1, &split.1), (&serial.2, &split.2)] {
        let diff = a.iter().zip(b.iter()).map(|(p, q)| (p - q).abs()).fold(0.0, f32::max);
        assert!(diff < 1e-4, "serial vs split differ by {diff}");
    }
}
