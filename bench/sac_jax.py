"""The same SAC gradient step as sac_torch.py in JAX (whole update under one jax.jit, Adam
written out so no optax is needed).  Usage: python bench/sac_jax.py --threads 1 --seconds 10"""
from common import *

args = parse_and_pin()
os.environ["XLA_FLAGS"] = (
    f"--xla_cpu_multi_thread_eigen={'true' if args.threads > 1 else 'false'} "
    f"intra_op_parallelism_threads={args.threads}")
import jax
import jax.numpy as jnp


def linear(key, i, o):
    k1, k2 = jax.random.split(key)
    b = 1 / i ** 0.5
    return {"w": jax.random.uniform(k1, (i, o), minval=-b, maxval=b), "b": jax.random.uniform(k2, (o,), minval=-b, maxval=b)}


def mlp(key, sizes):
    return [linear(k, i, o) for k, i, o in zip(jax.random.split(key, len(sizes) - 1), sizes[:-1], sizes[1:])]


def run_mlp(layers, x):
    for l in layers[:-1]:
        x = jax.nn.relu(x @ l["w"] + l["b"])
    return x @ layers[-1]["w"] + layers[-1]["b"]


def actor_apply(p, s, key):
    h = jnp.concatenate([jax.nn.relu(s[:, :TORSO] @ p["torso"]["w"] + p["torso"]["b"]),
                         jax.nn.relu(s[:, TORSO:] @ p["legs"]["w"] + p["legs"]["b"])], 1)
    mu, ls = jnp.split(run_mlp(p["trunk"], h), 2, axis=1)
    ls = LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (jnp.tanh(ls) + 1)
    eps = jax.random.normal(key, mu.shape)
    u = mu + jnp.exp(ls) * eps
    a = jnp.tanh(u)
    logp = (-0.5 * eps ** 2 - ls - 0.5 * jnp.log(2 * jnp.pi) - jnp.log(1 - a * a + 1e-6)).sum(1)
    return a, logp


def adam(p, g, st, t):
    m = jax.tree.map(lambda m, g: 0.9 * m + 0.1 * g, st[0], g)
    v = jax.tree.map(lambda v, g: 0.999 * v + 0.001 * g * g, st[1], g)
    p = jax.tree.map(lambda p, m, v: p - LR * (m / (1 - 0.9 ** t)) / (jnp.sqrt(v / (1 - 0.999 ** t)) + 1e-8), p, m, v)
    return p, (m, v)


def zeros(p):
    z = jax.tree.map(jnp.zeros_like, p)
    return (z, z)


@jax.jit
def update(state, batch, key):
    ap, qp, qt, la, opt, t = state
    s, a, r, s2, d = batch
    k1, k2 = jax.random.split(key)
    alpha = jnp.exp(la)
    a2, lp2 = actor_apply(ap, s2, k1)
    sa2 = jnp.concatenate([s2, a2], 1)
    qn = jnp.minimum(run_mlp(qt[0], sa2), run_mlp(qt[1], sa2))[:, 0]
    y = jax.lax.stop_gradient(r + GAMMA * (1 - d) * (qn - alpha * lp2))
    sa = jnp.concatenate([s, a], 1)
    q_loss = lambda qp: sum(0.5 * ((run_mlp(q, sa)[:, 0] - y) ** 2).mean() for q in qp)
    qg = jax.grad(q_loss)(qp)
    qp, opt_q = adam(qp, qg, opt[0], t)

    def a_loss(ap):
        pi, lp = actor_apply(ap, s, k2)
        sp = jnp.concatenate([s, pi], 1)
        return (alpha * lp - jnp.minimum(run_mlp(qp[0], sp), run_mlp(qp[1], sp))[:, 0]).mean(), lp
    (_, lp), agr = jax.value_and_grad(a_loss, has_aux=True)(ap)
    ap, opt_a = adam(ap, agr, opt[1], t)
    lg = jax.grad(lambda la: (-jnp.exp(la) * (jax.lax.stop_gradient(lp) - ACT)).mean())(la)
    la, opt_l = adam(la, lg, opt[2], t)
    qt = jax.tree.map(lambda t_, p: t_ + TAU * (p - t_), qt, qp)
    return (ap, qp, qt, la, (opt_q, opt_a, opt_l), t + 1)


key = jax.random.PRNGKey(0)
ks = jax.random.split(key, 8)
ap = {"torso": linear(ks[0], TORSO, 128), "legs": linear(ks[1], OBS - TORSO, 128), "trunk": mlp(ks[2], [256, 256, 2 * ACT])}
qp = [mlp(ks[3], [OBS + ACT, 64, 256, 256, 1]), mlp(ks[4], [OBS + ACT, 64, 256, 256, 1])]
la = jnp.zeros(())
state = [(ap, qp, jax.tree.map(lambda x: x, qp), la, (zeros(qp), zeros(ap), zeros(la)), 1)]
batch = (jax.random.normal(ks[5], (BATCH, OBS)), jax.random.uniform(ks[6], (BATCH, ACT), minval=-1, maxval=1),
         jax.random.normal(ks[7], (BATCH,)), jax.random.normal(ks[5], (BATCH, OBS)), jnp.zeros(BATCH))


def step():
    state[0] = update(state[0], batch, key)
    jax.block_until_ready(state[0][3])


report("jax-" + jax.__version__, args.threads, timed(step, args.seconds))
