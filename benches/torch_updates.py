"""The same gradient updates as `mtlhrl bench learn`, in PyTorch on one thread: the reference
for the trainer's updates/s (DESIGN §7). Prints one JSON object: per algorithm and size, updates/s
over the total time and one over the median time of one update.

Each update mirrors src/learn/{sac,ddpg,ppo}.rs at equal sizes (obs 8, action 8 as hyperchaos8d,
batch 256): SAC = twin-critic step + actor step + temperature step + Polyak; DDPG = critic step +
actor step + Polyak (the actor every update here, policy_frequency 1, as the bench sets); PPO =
one clipped-surrogate minibatch step of 256 with the value loss and a global norm clip.

SAC and DDPG are written as CleanRL and Stable-Baselines3 write them: the actor loss's backward
pass also computes the critics' weight gradients, which the actor step then ignores. The keys
"sac-frozen/..." and "ddpg-frozen/..." time the same updates with the critics' parameters
frozen during the actor step (as mtlhrl does): the stricter reference.

    python benches/torch_updates.py --updates 300 [--algos sac,ddpg]
"""
import argparse
import copy
import json
import math
import statistics
import time

import torch
import torch.nn as nn

torch.set_num_threads(1)
OBS, ACT, BATCH = 8, 8, 256


def mlp(inputs, outputs, width, depth, act=nn.ReLU):
    layers, size = [], inputs
    for _ in range(depth):
        layers += [nn.Linear(size, width), act()]
        size = width
    layers.append(nn.Linear(size, outputs))
    return nn.Sequential(*layers)


def adam(params):
    return torch.optim.Adam(params, lr=1e-3, eps=1e-8)


def polyak(target, online, tau=0.005):
    with torch.no_grad():
        for t, o in zip(target.parameters(), online.parameters()):
            t.mul_(1 - tau).add_(o, alpha=tau)


def batch():
    return (torch.randn(BATCH, OBS), torch.rand(BATCH, ACT) * 2 - 1, torch.randn(BATCH, 1),
            torch.randn(BATCH, OBS), torch.zeros(BATCH, 1))


def frozen(net, flag):
    """Stops (or restarts) gradients to `net`'s parameters."""
    for p in net.parameters():
        p.requires_grad_(not flag)


def sac(width, depth, freeze=False):
    actor = mlp(OBS, 2 * ACT, width, depth)
    q1, q2 = mlp(OBS + ACT, 1, width, depth), mlp(OBS + ACT, 1, width, depth)
    t1, t2 = copy.deepcopy(q1), copy.deepcopy(q2)
    log_alpha = torch.zeros(1, requires_grad=True)
    opt_a, opt_q, opt_t = adam(actor.parameters()), adam(list(q1.parameters()) + list(q2.parameters())), adam([log_alpha])

    def sample(obs):
        out = actor(obs)
        mean, log_std = out[:, :ACT], out[:, ACT:]
        log_std = -5 + 0.5 * 7 * (torch.tanh(log_std) + 1)
        noise = torch.randn_like(mean)
        u = mean + log_std.exp() * noise
        y = torch.tanh(u)
        logp = (-0.5 * noise.pow(2) - log_std - 0.5 * math.log(2 * math.pi)
                - torch.log(1 - y.pow(2) + 1e-6)).sum(1, keepdim=True)
        return y, logp

    def update():
        obs, a, r, nobs, d = batch()
        alpha = log_alpha.exp().item()
        with torch.no_grad():
            ny, nlogp = sample(nobs)
            x = torch.cat([nobs, ny], 1)
            target = r + 0.99 * (1 - d) * (torch.min(t1(x), t2(x)) - alpha * nlogp)
        x = torch.cat([obs, a], 1)
        loss_q = ((q1(x) - target).pow(2) + (q2(x) - target).pow(2)).mean()
        opt_q.zero_grad(); loss_q.backward(); opt_q.step()
        if freeze:
            frozen(q1, True); frozen(q2, True)
        y, logp = sample(obs)
        x = torch.cat([obs, y], 1)
        loss_a = (alpha * logp - torch.min(q1(x), q2(x))).mean()
        opt_a.zero_grad(); loss_a.backward(); opt_a.step()
        if freeze:
            frozen(q1, False); frozen(q2, False)
        loss_t = -(log_alpha * (logp.detach().mean() - ACT)).sum()
        opt_t.zero_grad(); loss_t.backward(); opt_t.step()
        polyak(t1, q1); polyak(t2, q2)
    return update


def ddpg(width, depth, freeze=False):
    actor, critic = mlp(OBS, ACT, width, depth), mlp(OBS + ACT, 1, width, depth)
    ta, tc = copy.deepcopy(actor), copy.deepcopy(critic)
    opt_a, opt_c = adam(actor.parameters()), adam(critic.parameters())

    def update():
        obs, a, r, nobs, d = batch()
        with torch.no_grad():
            target = r + 0.99 * (1 - d) * tc(torch.cat([nobs, torch.tanh(ta(nobs))], 1))
        loss_c = (critic(torch.cat([obs, a], 1)) - target).pow(2).mean()
        opt_c.zero_grad(); loss_c.backward(); opt_c.step()
        if freeze:
            frozen(critic, True)
        loss_a = -critic(torch.cat([obs, torch.tanh(actor(obs))], 1)).mean()
        opt_a.zero_grad(); loss_a.backward(); opt_a.step()
        if freeze:
            frozen(critic, False)
        polyak(ta, actor); polyak(tc, critic)
    return update


def ppo(width, depth):
    actor, critic = mlp(OBS, ACT, width, depth, nn.Tanh), mlp(OBS, 1, width, depth, nn.Tanh)
    log_std = torch.zeros(1, ACT, requires_grad=True)
    params = list(actor.parameters()) + [log_std] + list(critic.parameters())
    opt = adam(params)

    def update():
        obs, y, adv, ret, old_v = batch()[0], torch.randn(BATCH, ACT), torch.randn(BATCH, 1), torch.randn(BATCH, 1), torch.randn(BATCH, 1)
        old_logp = torch.randn(BATCH, 1) - 10
        adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        mean = actor(obs)
        logp = (-0.5 * ((y - mean) / log_std.exp()).pow(2) - log_std - 0.5 * math.log(2 * math.pi)).sum(1, keepdim=True)
        log_ratio = logp - old_logp
        ratio = log_ratio.exp()
        pg = torch.max(-adv * ratio, -adv * ratio.clamp(0.8, 1.2)).mean()
        v = critic(obs)
        clipped = old_v + (v - old_v).clamp(-0.2, 0.2)
        vl = 0.5 * torch.max((v - ret).pow(2), (clipped - ret).pow(2)).mean()
        loss = pg + 0.5 * vl - 0.0 * log_std.sum()
        opt.zero_grad(); loss.backward()
        nn.utils.clip_grad_norm_(params, 0.5)
        opt.step()
    return update


def rate(make, width, depth, updates):
    """(updates over their total time, one over the median time of one update), per second."""
    torch.manual_seed(0)
    update = make(width, depth)
    for _ in range(max(updates // 10, 3)):
        update()
    times = []
    for _ in range(updates):
        start = time.perf_counter()
        update()
        times.append(time.perf_counter() - start)
    return updates / sum(times), 1 / statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--updates", type=int, default=300)
    parser.add_argument("--algos", default="sac,ddpg,ppo", help="comma-separated subset of sac,ddpg,ppo")
    args = parser.parse_args()
    makers = {"sac": [("sac", sac), ("sac-frozen", lambda w, d: sac(w, d, freeze=True))],
              "ddpg": [("ddpg", ddpg), ("ddpg-frozen", lambda w, d: ddpg(w, d, freeze=True))],
              "ppo": [("ppo", ppo)]}
    wanted = args.algos.split(",")
    unknown = [a for a in wanted if a not in makers]
    if unknown:
        parser.error(f"unknown --algos {unknown}: choose from {sorted(makers)}")
    out = {"torch": torch.__version__, "threads": torch.get_num_threads(),
           "updates_per_second": {}, "median_updates_per_second": {}}
    for name, make in [m for a in wanted for m in makers[a]]:
        for label, (width, depth) in [("2x64", (64, 2)), ("3x256", (256, 3))]:
            key = f"{name}/{label}"
            out["updates_per_second"][key], out["median_updates_per_second"][key] = rate(
                make, width, depth, args.updates)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
