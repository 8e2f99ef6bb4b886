//! Twin Q critics with Polyak targets, shared by SAC and TD3.
//!
//! Each critic maps `[s ‖ a]` (`[n, obs_dim + act_dim]`) to `Q` (`[n, 1]`). The critic loss is
//! the paper's eq. 4, `J_Q(θ_i) = mean ½(Q_θi(s,a) − ŷ)²`, whose gradient w.r.t. the output
//! is `(Q − ŷ)/n`. When the learner runs on more than one thread the two critics are computed
//! concurrently (`rayon::join`), each of them also splitting its products.

use hexapod_nn::{polyak, Activation, Adam, AdamConfig, NetCache, NetError, NetSpec, Network};
use rand::Rng;

/// One Q network, its target, optimiser and buffers.
#[derive(Clone, Debug)]
pub struct QNet {
    /// Online parameters θ_i.
    pub net: Network,
    /// Target parameters θ'_i.
    pub target: Network,
    /// Adam state of `net`.
    pub opt: Adam,
    grads: Vec<f32>,
    cache: NetCache,
    dsa: Vec<f32>,
}

/// Which critic outputs feed the actor's gradient.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ActorQ {
    /// `min(Q1, Q2)` per sample (SAC, eq. 9).
    Min,
    /// `Q1` only (TD3).
    First,
}

/// Two critics and a shared `[s ‖ a]` input buffer. `s` is the observation's columns `cols`
/// (all of them by default): an asymmetric critic reads privileged columns the actor does not,
/// and need not read a history actor's window.
#[derive(Clone, Debug)]
pub struct TwinCritic {
    /// The two critics.
    pub q: [QNet; 2],
    /// Observation columns read, or `None` for all.
    cols: Option<Vec<std::ops::Range<usize>>>,
    /// Width of a full observation row.
    row_dim: usize,
    /// Width of the gathered observation `s`.
    obs_dim: usize,
    act_dim: usize,
    sa: Vec<f32>,
    q_out: [Vec<f32>; 2],
}

/// Critic losses of one update.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct CriticLosses {
    /// `J_Q(θ_1)`.
    pub qf1_loss: f32,
    /// `J_Q(θ_2)`.
    pub qf2_loss: f32,
    /// Batch mean of `Q_θ1(s, a)`.
    pub qf1_mean: f32,
}

fn par<A: Send, B: Send>(a: impl FnOnce() -> A + Send, b: impl FnOnce() -> B + Send) -> (A, B) {
    if rayon::current_thread_index().is_some() && rayon::current_num_threads() > 1 {
        // One critic per thread; their products are not split further.
        rayon::join(|| hexapod_nn::gemm::serial(a), || hexapod_nn::gemm::serial(b))
    } else {
        (a(), b())
    }
}

/// One-step TD target `r + γ(1 − d)·v'`, where `d` = 1 only for true termination (a
/// time-limit truncation still bootstraps) and `v'` is the next-state value estimate.
pub fn td_target(r: f32, terminated: f32, v_next: f32, gamma: f32) -> f32 {
    r + gamma * (1.0 - terminated) * v_next
}

/// `J_Q = mean ½(q − y)²` (eq. 4); writes `∂J/∂q = (q − y)/n` into `dq`.
pub fn critic_loss(q: &[f32], y: &[f32], dq: &mut [f32]) -> f32 {
    let n = q.len() as f32;
    let mut loss = 0.0;
    for ((d, &q), &y) in dq.iter_mut().zip(q).zip(y) {
        loss += 0.5 * (q - y) * (q - y);
        *d = (q - y) / n;
    }
    loss / n
}

impl QNet {
    fn new(
        inp: usize,
        hidden: &[usize],
        batch: usize,
        lr: f32,
        rng: &mut impl Rng,
    ) -> Result<Self, NetError> {
        let net = Network::new(
            &NetSpec::Plain { inp, hidden: hidden.to_vec(), out: 1 },
            Activation::Identity,
            rng,
        )?;
        Ok(Self {
            target: net.clone(),
            opt: Adam::new(net.num_params(), AdamConfig::with_lr(lr)),
            grads: vec![0.0; net.num_params()],
            cache: net.cache(batch),
            dsa: vec![0.0; batch * inp],
            net,
        })
    }

    /// Forward of `sa` through the online (or target) network into `out`.
    fn forward(&mut self, sa: &[f32], n: usize, target: bool, out: &mut [f32]) {
        let net = if target { &self.target } else { &self.net };
        out[..n].copy_from_slice(net.forward(sa, n, &mut self.cache));
    }

    /// One Adam step on `J_Q` for targets `y`; returns the loss and mean Q.
    /// `J_Q` on `sa` for targets `y` and its parameter gradient into `self.grads`.
    pub(crate) fn loss_grad(&mut self, sa: &[f32], y: &[f32], q: &mut [f32]) -> f32 {
        let n = y.len();
        self.forward(sa, n, false, q);
        let loss = critic_loss(&q[..n], y, &mut self.net.output_grad_mut(&mut self.cache)[..n]);
        self.net.backward(sa, n, &mut self.cache, Some(&mut self.grads), None);
        loss
    }

    /// Gradient of the last loss evaluation ([`TwinCritic::loss_grad`]).
    pub fn grads(&self) -> &[f32] {
        &self.grads
    }

    fn fit(&mut self, sa: &[f32], y: &[f32], q: &mut [f32]) -> (f32, f32) {
        let n = y.len();
        let loss = self.loss_grad(sa, y, q);
        self.opt.step(&mut self.net.params, &self.grads);
        (loss, q[..n].iter().sum::<f32>() / n as f32)
    }
}

impl TwinCritic {
    /// Two critics `[obs_dim + act_dim] → hidden… → 1`, targets initialised to the online nets.
    pub fn new(
        obs_dim: usize,
        act_dim: usize,
        hidden: &[usize],
        batch: usize,
        lr: f32,
        rng: &mut impl Rng,
    ) -> Result<Self, NetError> {
        Self::with_cols(obs_dim, None, act_dim, hidden, batch, lr, rng)
    }

    /// [`TwinCritic::new`] reading only the observation columns `cols` of `row_dim`-wide rows.
    pub fn with_cols(
        row_dim: usize,
        cols: Option<Vec<std::ops::Range<usize>>>,
        act_dim: usize,
        hidden: &[usize],
        batch: usize,
        lr: f32,
        rng: &mut impl Rng,
    ) -> Result<Self, NetError> {
        if let Some(r) = cols.iter().flatten().find(|r| r.start > r.end || r.end > row_dim) {
            return Err(NetError::ColumnOutOfRange { branch: 0, start: r.start, end: r.end, inp: row_dim });
        }
        let obs_dim = cols.as_ref().map_or(row_dim, |c| c.iter().map(|r| r.len()).sum());
        let inp = obs_dim + act_dim;
        Ok(Self {
            q: [QNet::new(inp, hidden, batch, lr, rng)?, QNet::new(inp, hidden, batch, lr, rng)?],
            cols,
            row_dim,
            obs_dim,
            act_dim,
            sa: vec![0.0; batch * inp],
            q_out: [vec![0.0; batch], vec![0.0; batch]],
        })
    }

    /// Grows the buffers if a batch of `n` rows does not fit (allocates only then).
    pub fn ensure_batch(&mut self, n: usize) {
        if self.q_out[0].len() >= n {
            return;
        }
        let inp = self.obs_dim + self.act_dim;
        for q in &mut self.q {
            q.cache = q.net.cache(n);
            q.dsa = vec![0.0; n * inp];
        }
        self.sa = vec![0.0; n * inp];
        self.q_out = [vec![0.0; n], vec![0.0; n]];
    }

    /// Writes `[s ‖ a]` rows into the input buffer.
    pub fn set_inputs(&mut self, obs: &[f32], act: &[f32], n: usize) {
        let (o, a, d) = (self.obs_dim, self.act_dim, self.row_dim);
        for i in 0..n {
            let (row, sa) = (&obs[i * d..(i + 1) * d], &mut self.sa[i * (o + a)..(i + 1) * (o + a)]);
            match &self.cols {
                None => sa[..o].copy_from_slice(row),
                Some(cols) => {
                    let mut at = 0;
                    for r in cols {
                        sa[at..at + r.len()].copy_from_slice(&row[r.clone()]);
                        at += r.len();
                    }
                }
            }
            sa[o..].copy_from_slice(&act[i * a..(i + 1) * a]);
        }
    }

    /// `min(Q'_1, Q'_2)` of the current inputs through the target networks (eq. 5).
    pub fn target_min(&mut self, n: usize, out: &mut [f32]) {
        self.forward_both(n, true);
        for i in 0..n {
            out[i] = self.q_out[0][i].min(self.q_out[1][i]);
        }
    }

    fn forward_both(&mut self, n: usize, target: bool) {
        let sa = &self.sa;
        let [q1, q2] = &mut self.q;
        let [o1, o2] = &mut self.q_out;
        par(|| q1.forward(sa, n, target, o1), || q2.forward(sa, n, target, o2));
    }

    /// `J_Q(θ_i)` on the current inputs and its gradient (see [`QNet::grads`]), no step.
    pub fn loss_grad(&mut self, i: usize, y: &[f32]) -> f32 {
        let n = y.len();
        self.q[i].loss_grad(&self.sa, y, &mut self.q_out[i][..n])
    }

    /// One Adam step of both critics towards `y` on the current inputs (eq. 4).
    pub fn fit(&mut self, y: &[f32]) -> CriticLosses {
        let sa = &self.sa;
        let [q1, q2] = &mut self.q;
        let [o1, o2] = &mut self.q_out;
        let ((l1, m1), (l2, _)) = par(|| q1.fit(sa, y, o1), || q2.fit(sa, y, o2));
        CriticLosses { qf1_loss: l1, qf2_loss: l2, qf1_mean: m1 }
    }

    /// Online `Q(s,a)` of the current inputs and `∂(scale·Q_sel)/∂a` into `da` (`[n, act_dim]`),
    /// where `Q_sel` is [`ActorQ`]; returns the batch mean of `Q_sel`. Parameter gradients are
    /// not computed.
    pub fn action_grad(&mut self, n: usize, which: ActorQ, scale: f32, da: &mut [f32]) -> f32 {
        self.forward_both(n, false);
        let mut mean = 0.0;
        for i in 0..n {
            let (a, b) = (self.q_out[0][i], self.q_out[1][i]);
            let first = which == ActorQ::First || a <= b;
            mean += if first { a } else { b };
            let [q1, q2] = &mut self.q;
            q1.net.output_grad_mut(&mut q1.cache)[i] = if first { scale } else { 0.0 };
            q2.net.output_grad_mut(&mut q2.cache)[i] = if first { 0.0 } else { scale };
        }
        let sa = &self.sa;
        let [q1, q2] = &mut self.q;
        let skip2 = which == ActorQ::First;
        par(
            || q1.net.backward(sa, n, &mut q1.cache, None, Some(&mut q1.dsa)),
            || (!skip2).then(|| q2.net.backward(sa, n, &mut q2.cache, None, Some(&mut q2.dsa))),
        );
        let (o, a) = (self.obs_dim, self.act_dim);
        for i in 0..n {
            for j in 0..a {
                let g2 = if skip2 { 0.0 } else { self.q[1].dsa[i * (o + a) + o + j] };
                da[i * a + j] = self.q[0].dsa[i * (o + a) + o + j] + g2;
            }
        }
        mean / n as f32
    }

    /// Soft target update of both critics, `θ' ← τθ + (1−τ)θ'`.
    pub fn update_targets(&mut self, tau: f32) {
        for q in &mut self.q {
            polyak(&mut q.target.params, &q.net.params, tau);
        }
    }
}

impl crate::checkpoint::Checkpoint for TwinCritic {
    fn save(&self, w: &mut crate::checkpoint::TensorWriter) {
        for (i, q) in self.q.iter().enumerate() {
            w.network(&format!("qf{}", i + 1), &q.net);
            w.network(&format!("qf{}_target", i + 1), &q.target);
            w.adam(&format!("qf{}_adam", i + 1), &q.opt);
        }
    }

    fn load(
        &mut self,
        r: &crate::checkpoint::TensorReader<'_>,
    ) -> Result<(), crate::checkpoint::CheckpointError> {
        for (i, q) in self.q.iter_mut().enumerate() {
            r.network(&format!("qf{}", i + 1), &mut q.net)?;
            r.network(&format!("qf{}_target", i + 1), &mut q.target)?;
            r.adam(&format!("qf{}_adam", i + 1), &mut q.opt)?;
        }
        Ok(())
    }
}
