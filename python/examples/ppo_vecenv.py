"""PPO on the batched `VecEnv`, in the style of CleanRL's ppo.py (one file, PyTorch): one
controlled robot per match (robot 1 of blue; `teammates` play the rest), the `aspl` action
space (offset and force inside ε's level: two categorical heads), the `features`
observation. Not run by CI (it needs PyTorch): `pip install torch`, then

    python examples/ppo_vecenv.py --team-size 3 --num-envs 32 --total-steps 2000000
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch
from torch import nn
from torch.distributions import Categorical

import aspl_soccer


def layer(i, o, std=np.sqrt(2)):
    lin = nn.Linear(i, o)
    nn.init.orthogonal_(lin.weight, std)
    nn.init.constant_(lin.bias, 0.0)
    return lin


class Agent(nn.Module):
    def __init__(self, n_obs: int, nvec: list[int]):
        super().__init__()
        self.nvec = nvec
        self.critic = nn.Sequential(layer(n_obs, 128), nn.Tanh(), layer(128, 128), nn.Tanh(),
                                    layer(128, 1, 1.0))
        self.actor = nn.Sequential(layer(n_obs, 128), nn.Tanh(), layer(128, 128), nn.Tanh(),
                                   layer(128, sum(nvec), 0.01))

    def value(self, x):
        return self.critic(x).squeeze(-1)

    def act(self, x, action=None):
        heads = [Categorical(logits=z) for z in torch.split(self.actor(x), self.nvec, dim=-1)]
        if action is None:
            action = torch.stack([h.sample() for h in heads], dim=-1)
        logp = sum(h.log_prob(a) for h, a in zip(heads, action.unbind(-1)))
        entropy = sum(h.entropy() for h in heads)
        return action, logp, entropy, self.value(x)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--team-size", type=int, default=3)
    p.add_argument("--opponent", default="scripted")
    p.add_argument("--teammates", default="aspl")
    p.add_argument("--num-envs", type=int, default=32)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--num-steps", type=int, default=128, help="steps per env per update")
    p.add_argument("--total-steps", type=int, default=2_000_000)
    p.add_argument("--lr", type=float, default=2.5e-4)
    p.add_argument("--gamma", type=float, default=0.995)
    p.add_argument("--gae-lambda", type=float, default=0.95)
    p.add_argument("--epochs", type=int, default=4)
    p.add_argument("--minibatches", type=int, default=4)
    p.add_argument("--clip", type=float, default=0.2)
    p.add_argument("--ent-coef", type=float, default=0.01)
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args()
    torch.manual_seed(args.seed)

    envs = aspl_soccer.VecEnv(
        args.num_envs, threads=args.threads, team_size=args.team_size, agents=1,
        teammates=args.teammates, opponent=args.opponent, action_space="aspl",
        observation="features", episode="trial",
    )
    n_obs = len(envs.core.feature_names)
    agent = Agent(n_obs, list(envs.core.action_nvec))
    opt = torch.optim.Adam(agent.parameters(), lr=args.lr, eps=1e-5)
    N, T = args.num_envs, args.num_steps
    obs_buf = torch.zeros(T, N, n_obs)
    act_buf = torch.zeros(T, N, 2, dtype=torch.long)
    logp_buf, rew_buf, done_buf, val_buf = (torch.zeros(T, N) for _ in range(4))
    valid_buf = torch.zeros(T, N)

    obs, _ = envs.reset(seed=args.seed)
    obs = torch.as_tensor(obs[:, 0])
    done = torch.zeros(N)
    goals = np.zeros(2)
    start, step = time.time(), 0
    for update in range(args.total_steps // (N * T)):
        for t in range(T):
            obs_buf[t], done_buf[t] = obs, done
            with torch.no_grad():
                action, logp, _, value = agent.act(obs)
            act_buf[t], logp_buf[t], val_buf[t] = action, logp, value
            o, r, term, trunc, info = envs.step(action.numpy()[:, None, :])
            # A next-step autoreset plays no action: keep it out of the loss.
            valid_buf[t] = torch.as_tensor(~info["autoreset"], dtype=torch.float32)
            rew_buf[t] = torch.as_tensor(r)
            done = torch.as_tensor(term | trunc, dtype=torch.float32)
            obs = torch.as_tensor(o[:, 0])
            goals += [info["goals_for"].sum(), info["goals_against"].sum()]
            step += N
        with torch.no_grad():
            next_value = agent.value(obs)
            adv = torch.zeros(T, N)
            last = torch.zeros(N)
            for t in reversed(range(T)):
                nonterminal = 1.0 - (done if t == T - 1 else done_buf[t + 1])
                nv = next_value if t == T - 1 else val_buf[t + 1]
                delta = rew_buf[t] + args.gamma * nv * nonterminal - val_buf[t]
                last = delta + args.gamma * args.gae_lambda * nonterminal * last
                adv[t] = last
            ret = adv + val_buf
        b = dict(obs=obs_buf.reshape(-1, n_obs), act=act_buf.reshape(-1, 2),
                 logp=logp_buf.reshape(-1), adv=adv.reshape(-1), ret=ret.reshape(-1),
                 valid=valid_buf.reshape(-1))
        idx = np.arange(N * T)
        for _ in range(args.epochs):
            np.random.shuffle(idx)
            for mb in np.array_split(idx, args.minibatches):
                _, logp, ent, v = agent.act(b["obs"][mb], b["act"][mb])
                ratio = (logp - b["logp"][mb]).exp()
                a = b["adv"][mb]
                a = (a - a.mean()) / (a.std() + 1e-8)
                w = b["valid"][mb]
                pg = torch.max(-a * ratio, -a * ratio.clamp(1 - args.clip, 1 + args.clip))
                loss = ((pg + 0.5 * (v - b["ret"][mb]) ** 2 - args.ent_coef * ent) * w).sum()
                loss = loss / w.sum().clamp(min=1.0)
                opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(agent.parameters(), 0.5)
                opt.step()
        if update % 10 == 0:
            print(f"{step:>9} steps, {step / (time.time() - start):6.0f} steps/s, "
                  f"goals for : against so far {int(goals[0])} : {int(goals[1])}")


if __name__ == "__main__":
    main()
