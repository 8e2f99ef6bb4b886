"""One SAC gradient step (CleanRL sac_continuous_action.py, actor every step) with the paper's
networks, timed on the CPU.  Usage: python bench/sac_torch.py --threads 1 --seconds 10"""
from common import *

args = parse_and_pin()
import torch
import torch.nn as nn
import torch.nn.functional as F

torch.set_num_threads(args.threads)
torch.set_num_interop_threads(1)


class Actor(nn.Module):
    def __init__(self):
        super().__init__()
        self.torso, self.legs = nn.Linear(TORSO, 128), nn.Linear(OBS - TORSO, 128)
        self.fc, self.head = nn.Linear(256, 256), nn.Linear(256, 2 * ACT)

    def forward(self, s):
        h = torch.cat([F.relu(self.torso(s[:, :TORSO])), F.relu(self.legs(s[:, TORSO:]))], 1)
        mu, ls = self.head(F.relu(self.fc(h))).chunk(2, 1)
        ls = LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (torch.tanh(ls) + 1)
        u = mu + ls.exp() * torch.randn_like(mu)
        a = torch.tanh(u)
        logp = (torch.distributions.Normal(mu, ls.exp()).log_prob(u) - torch.log(1 - a * a + 1e-6)).sum(1, keepdim=True)
        return a, logp


def critic():
    return nn.Sequential(nn.Linear(OBS + ACT, 64), nn.ReLU(), nn.Linear(64, 256), nn.ReLU(),
                         nn.Linear(256, 256), nn.ReLU(), nn.Linear(256, 1))


actor, q1, q2 = Actor(), critic(), critic()
q1t, q2t = critic(), critic()
q1t.load_state_dict(q1.state_dict()); q2t.load_state_dict(q2.state_dict())
log_alpha = torch.zeros(1, requires_grad=True)
q_opt = torch.optim.Adam(list(q1.parameters()) + list(q2.parameters()), lr=LR)
a_opt = torch.optim.Adam(actor.parameters(), lr=LR)
al_opt = torch.optim.Adam([log_alpha], lr=LR)
s, a, r = torch.randn(BATCH, OBS), torch.rand(BATCH, ACT) * 2 - 1, torch.randn(BATCH, 1)
s2, d = torch.randn(BATCH, OBS), torch.zeros(BATCH, 1)


def step():
    alpha = log_alpha.exp().detach()
    with torch.no_grad():
        a2, lp2 = actor(s2)
        sa2 = torch.cat([s2, a2], 1)
        y = r + GAMMA * (1 - d) * (torch.min(q1t(sa2), q2t(sa2)) - alpha * lp2)
    sa = torch.cat([s, a], 1)
    q_loss = 0.5 * ((q1(sa) - y) ** 2).mean() + 0.5 * ((q2(sa) - y) ** 2).mean()
    q_opt.zero_grad(); q_loss.backward(); q_opt.step()
    pi, lp = actor(s)
    sp = torch.cat([s, pi], 1)
    a_loss = (alpha * lp - torch.min(q1(sp), q2(sp))).mean()
    a_opt.zero_grad(); a_loss.backward(); a_opt.step()
    al_loss = (-log_alpha.exp() * (lp.detach() - ACT)).mean()
    al_opt.zero_grad(); al_loss.backward(); al_opt.step()
    with torch.no_grad():
        for net, tgt in ((q1, q1t), (q2, q2t)):
            for p, tp in zip(net.parameters(), tgt.parameters()):
                tp.lerp_(p, TAU)


report("pytorch-" + torch.__version__, args.threads, timed(step, args.seconds))
