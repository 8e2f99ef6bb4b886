//! Forward/backward of a fixed small network and the tanh-Gaussian log-prob against PyTorch.
//!
//! Expected numbers produced by `bench/reference_values.py` (torch 2.7.1, float64):
//!
//! ```python
//! def lin(o, n):
//!     W = torch.tensor([[0.1 * ((i * 3 + j * 5) % 7) - 0.3 for j in range(n)] for i in range(o)], requires_grad=True)
//!     b = torch.tensor([0.05 * i - 0.1 for i in range(o)], requires_grad=True)
//!     return W, b
//! W1, b1 = lin(4, 3); W2, b2 = lin(2, 4)
//! x = torch.tensor([[0.5, -1.0, 2.0], [1.5, 0.25, -0.75]], requires_grad=True)
//! y = torch.relu(x @ W1.T + b1) @ W2.T + b2
//! c = torch.tensor([[1.0, -2.0], [0.5, 3.0]])
//! (y * c).sum().backward()
//! mu = torch.tensor([0.3, -1.2, 2.0]); h = torch.tensor([-0.5, 0.1, 1.5]); eps = torch.tensor([0.7, -1.1, 0.2])
//! ls = -5.0 + 0.5 * 7.0 * (torch.tanh(h) + 1.0); u = mu + ls.exp() * eps; a = torch.tanh(u)
//! logp = torch.distributions.Normal(mu, ls.exp()).log_prob(u) - torch.log(1 - a * a)
//! ```

use hexapod_nn::tanh_gaussian::{raw_log_std, sample_row, squash_log_std};
use hexapod_nn::{Activation, NetSpec, Network};
use rand::SeedableRng;

fn close(got: &[f32], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what} length");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!((*g as f64 - w).abs() < 1e-5 * (1.0 + w.abs()), "{what}[{i}]: {g} vs {w}");
    }
}

#[test]
fn fixed_network_forward_backward_matches_pytorch() {
    let spec = NetSpec::Plain { inp: 3, hidden: vec![4], out: 2 };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let mut net = Network::new(&spec, Activation::Identity, &mut rng).expect("spec");
    // Layout: W1 [4,3], b1 [4], W2 [2,4], b2 [2].
    let lin = |o: usize, n: usize| {
        let w = (0..o * n).map(|k| 0.1 * (((k / n) * 3 + (k % n) * 5) % 7) as f32 - 0.3);
        w.chain((0..o).map(|i| 0.05 * i as f32 - 0.1)).collect::<Vec<f32>>()
    };
    net.params = [lin(4, 3), lin(2, 4)].concat();
    let x = [0.5f32, -1.0, 2.0, 1.5, 0.25, -0.75];
    let mut cache = net.cache(2);
    let y = net.forward(&x, 2, &mut cache).to_vec();
    close(&y, &[-0.09, -0.13, -0.1, 0.115], "y");
    net.output_grad_mut(&mut cache)[..4].copy_from_slice(&[1.0, -2.0, 0.5, 3.0]);
    let mut g = vec![0.0; net.num_params()];
    let mut dx = vec![0.0; 6];
    net.backward(&x, 2, &mut cache, Some(&mut g), Some(&mut dx));
    close(&g[..12], &[0.0, 0.0, 0.0, 0.3, -0.6, 1.2, 1.35, 0.225, -0.675, -0.2, 0.4, -0.8], "dW1");
    close(&g[12..16], &[0.0, 0.6, 0.9, -0.4], "db1");
    close(&g[16..24], &[0.0, 0.75, 0.275, 0.7, 0.0, -1.5, 1.65, -1.4], "dW2");
    close(&g[24..26], &[1.5, 1.0], "db2");
    close(&dx, &[0.04, 0.0, 0.1, 0.27, 0.09, -0.09], "dx");
}

#[test]
fn tanh_gaussian_log_prob_matches_pytorch() {
    let head = [0.3f32, -1.2, 2.0, -0.5, 0.1, 1.5];
    let eps = [0.7f32, -1.1, 0.2];
    let mut a = [0.0f32; 3];
    let logp = sample_row(&head, &eps, &mut a);
    close(&a, &[0.319410214, -0.913437662, 0.995615629], "a");
    assert!((logp as f64 - 5.61809379).abs() < 1e-3, "logp {logp}");
}

#[test]
fn raw_log_std_inverts_the_squash() {
    // Python: t = 2 * (l + 5) / 7 - 1; h = math.atanh(t)  →  l = 0: 0.5 * math.log(2.5)
    assert_eq!(raw_log_std(-1.5), Some(0.0), "the range's midpoint is h = 0");
    assert!((raw_log_std(0.0).expect("in range") - 0.458_145_37).abs() < 1e-6);
    for l in [-4.9f32, -2.0, 0.5, 1.9] {
        let back = squash_log_std(raw_log_std(l).expect("in range"));
        assert!((back - l).abs() < 1e-4, "{l} → {back}");
    }
    assert_eq!(raw_log_std(-5.0), None, "the bounds are never reached");
    assert_eq!(raw_log_std(2.5), None);
}
