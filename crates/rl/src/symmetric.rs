//! A policy made left–right symmetric at run time (not in the paper): the mean of a policy's
//! action and the reflection of its action on the reflected observation,
//! a = ½·(π(s) + M_a·π'(M_s·s)).
//!
//! Mirrored replay data (`crate::mirror`) leaves the learner no reason to prefer a side, but a
//! fitted actor still can: a small bias in its turn output integrates into a steady heading
//! error on bare ground. The average is equivariant by construction — the reflected observation
//! stream gives the reflected action stream — so such a bias cancels. `π'` is a second copy of
//! the same policy with its own memory, fed the reflected stream, so that a history actor's
//! window holds the reflected readings (a stateless policy needs no copy, but one does no harm).
//! It reads nothing the policy does not: the reflection of the actor's own inputs.

use crate::mirror::Mirror;
use crate::offpolicy::Policy;

/// `policy` and its reflected twin, acting as one symmetric policy.
pub struct Symmetrized<P> {
    policy: P,
    twin: P,
    mirror: Mirror,
    /// Scratch rows, grown to the widest batch seen: the reflected observations, the twin's
    /// actions, one reflected action.
    obs_m: Vec<f32>,
    twin_out: Vec<f32>,
    act_m: Vec<f32>,
}

impl<P: Policy> Symmetrized<P> {
    /// `policy` and `twin` must be the same policy (two copies, so that each keeps its own
    /// memory); `mirror` reflects its observations and actions.
    pub fn new(policy: P, twin: P, mirror: Mirror) -> Self {
        Self {
            policy,
            twin,
            obs_m: Vec::new(),
            twin_out: Vec::new(),
            act_m: vec![0.0; mirror.act.len()],
            mirror,
        }
    }
}

impl<P: Policy> Policy for Symmetrized<P> {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        let (od, ad) = (self.mirror.obs.len(), self.mirror.act.len());
        assert!(obs.len() == n * od && out.len() == n * ad, "Symmetrized: rows of {od} in, {ad} out");
        self.policy.act_deterministic(obs, n, out);
        self.obs_m.resize(n * od, 0.0);
        self.twin_out.resize(n * ad, 0.0);
        for (r, o) in self.obs_m.chunks_mut(od).zip(obs.chunks(od)) {
            self.mirror.obs.apply(o, r);
        }
        self.twin.act_deterministic(&self.obs_m, n, &mut self.twin_out);
        for (row, t) in out.chunks_mut(ad).zip(self.twin_out.chunks(ad)) {
            self.mirror.act.apply(t, &mut self.act_m);
            for (a, m) in row.iter_mut().zip(&self.act_m) {
                *a = 0.5 * (*a + m);
            }
        }
    }

    fn reset_memory(&mut self) {
        self.policy.reset_memory();
        self.twin.reset_memory();
    }
}
