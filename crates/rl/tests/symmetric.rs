//! The symmetrized policy is left–right equivariant whatever the policy inside: the reflected
//! observation stream gives the reflected action stream, memory included.

use hexapod_rl::symmetric::Symmetrized;
use hexapod_rl::{Mirror, MirrorMap, Policy};

/// A lopsided policy with memory: a fixed linear map of this observation and the last one.
#[derive(Clone)]
struct Lopsided {
    last: Vec<f32>,
}

impl Policy for Lopsided {
    fn act_deterministic(&mut self, obs: &[f32], n: usize, out: &mut [f32]) {
        const W: [[f32; 4]; 3] = [[0.9, -0.2, 0.4, 0.1], [0.3, 0.7, -0.5, 0.2], [-0.1, 0.05, 0.6, 1.0]];
        for (o, a) in obs.chunks(4).zip(out.chunks_mut(3)).take(n) {
            for (k, w) in W.iter().enumerate() {
                let now: f32 = w.iter().zip(o).map(|(w, x)| w * x).sum();
                let before: f32 = w.iter().zip(&self.last).map(|(w, x)| 0.5 * w * x).sum();
                a[k] = (now + before + 0.3 * k as f32).tanh();
            }
            self.last = o.to_vec();
        }
    }

    fn reset_memory(&mut self) {
        self.last = vec![0.0; 4];
    }
}

fn mirror() -> Mirror {
    // Observations: entries 0 and 1 swap (a left and a right reading), 2 flips (a yaw rate),
    // 3 stays. Actions: 0 and 1 swap, 2 flips (a turn).
    let map = MirrorMap {
        obs: vec![(1, 1.0), (0, 1.0), (2, -1.0), (3, 1.0)],
        act: vec![(1, 1.0), (0, 1.0), (2, -1.0)],
    };
    Mirror::new(&map).expect("a valid reflection")
}

fn symmetrized() -> Symmetrized<Lopsided> {
    let p = Lopsided { last: vec![0.0; 4] };
    Symmetrized::new(p.clone(), p, mirror())
}

fn stream() -> Vec<[f32; 4]> {
    (0..12).map(|t| t as f32).map(|t| [(0.7 * t).sin(), (0.3 * t).cos(), 0.2 * t - 1.0, 0.5]).collect()
}

/// `a`'s action on `s`, and the reflection of `b`'s action on the reflected `s`.
fn act_and_reflected(a: &mut impl Policy, b: &mut impl Policy, s: &[f32; 4]) -> ([f32; 3], [f32; 3]) {
    let m = mirror();
    let mut ms = [0.0; 4];
    m.obs.apply(s, &mut ms);
    let (mut out, mut out_m, mut back) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    a.act_deterministic(s, 1, &mut out);
    b.act_deterministic(&ms, 1, &mut out_m);
    m.act.apply(&out_m, &mut back);
    (out, back)
}

#[test]
fn reflected_readings_give_reflected_actions_step_by_step() {
    let (mut a, mut b) = (symmetrized(), symmetrized());
    for s in stream() {
        let (out, back) = act_and_reflected(&mut a, &mut b, &s);
        for (x, y) in out.iter().zip(&back) {
            assert!((x - y).abs() < 1e-6, "{out:?} against the reflection {back:?}");
        }
    }
}

#[test]
fn the_policy_inside_is_not_symmetric_so_the_check_can_fail() {
    let (mut a, mut b) = (Lopsided { last: vec![0.0; 4] }, Lopsided { last: vec![0.0; 4] });
    let (out, back) = act_and_reflected(&mut a, &mut b, &stream()[3]);
    assert!(out.iter().zip(&back).any(|(x, y)| (x - y).abs() > 1e-2), "{out:?} {back:?}");
}

#[test]
fn a_reset_forgets_both_memories() {
    let mut a = symmetrized();
    let s = stream();
    let mut first = [0.0; 3];
    a.act_deterministic(&s[0], 1, &mut first);
    a.act_deterministic(&s[1], 1, &mut [0.0; 3]);
    a.reset_memory();
    let mut again = [0.0; 3];
    a.act_deterministic(&s[0], 1, &mut again);
    assert_eq!(first, again);
}
