#!/usr/bin/python3
"""PyTorch CPU baseline of our PPO trainer's two compute phases, for bench_vs_pytorch.sh.

The same networks as PpoLearner builds (common/rl/src/ppo.cpp, common/nn/network.cpp):
separate actor (8 logits) and critic (1 value), each
    image C x S x S -> Conv2d(3x3, conv_stride, pad 1) + act, per conv_channels
    (C = 1 radar plane, or the memory models' belief/route planes)
    -> flatten (channel-major, as nn::Flatten) -> concat the scalar features
    -> Linear + act per hidden width -> Linear head
initialised as CleanRL's layer_init (orthogonal, gain sqrt 2, head 0.01 / 1, zero bias),
and the same PPO settings, written as CleanRL's ppo.py writes them. There is no
environment here: observations are those our C++ envs produced (--observations, from
`bench_ppo_phases --dump`) or, without that file, seeded random ones of the same shape.
Rewards, dones, advantages and returns are seeded random numbers; they change no cost.
Two departures from ppo.py, both in PyTorch's favour: distribution argument checks off,
and Adam's multi-tensor (foreach) step.

Times, per PPO iteration (n_envs x n_steps env steps):
  rollout_forward  n_steps x (numpy -> tensor, actor forward, Categorical sample and
                   log-prob, critic forward, back to numpy) + the last critic forward,
                   under torch.no_grad(), as ppo.py's rollout
  update           epochs x minibatches of forward, losses, backward, the two
                   grad-norm clips and the two Adam steps, as ppo.py's update

With --check DIR (a `bench_ppo_phases --dump DIR`), it first loads our actor and critic
weights and checks that its networks give our outputs on the recorded observations.

Usage: /usr/bin/python3 pytorch_ppo_baseline.py [--settings settings.json]
           [--observations observations.f32] [--check DIR] [--iterations N] [--threads T]
"""
import argparse
import json
import math
import statistics
import time

import numpy as np
import torch
from torch import nn
from torch.distributions.categorical import Categorical

# Experiment 1 (config/train/cnn_ppo_zhoushan.yaml), for running without --settings.
DEFAULTS = {
    "image_side": 3, "scalar_dim": 3, "input_dim": 12, "conv_channels": [8, 8],
    "hidden": [64, 64], "activation": "tanh", "actions": 8, "threads": 2,
    "total_steps": 300000, "n_envs": 10, "n_steps": 150, "epochs": 10, "minibatches": 4,
    "gamma": 0.99, "gae_lambda": 0.95, "clip": 0.2, "entropy_coef": 0.01,
    "value_coef": 0.5, "max_grad_norm": 0.5, "actor_lr": 1e-4, "critic_lr": 3e-4,
    "adam_eps": 1e-5, "normalize_advantages": True,
}

ACTIVATIONS = {"tanh": nn.Tanh, "relu": nn.ReLU}


def layer_init(layer, gain):
    nn.init.orthogonal_(layer.weight, gain)
    nn.init.constant_(layer.bias, 0.0)
    return layer


class Net(nn.Module):
    """nn::Network of an Architecture: image -> convs -> flatten ++ scalars -> MLP -> head."""

    def __init__(self, s, output_dim, head_gain):
        super().__init__()
        act = ACTIVATIONS[s["activation"]]
        self.side = s["image_side"]
        self.channels = s.get("image_channels", 1)  # memory models: several planes
        self.image_size = self.channels * self.side * self.side
        stride = s.get("conv_stride", 1)  # 3x3, padding 1: stride 2 halves the image
        layers, channels = [], self.channels
        if self.side > 0:
            for out in s["conv_channels"]:
                layers += [layer_init(nn.Conv2d(channels, out, 3, stride, 1), math.sqrt(2)), act()]
                channels = out
        self.conv = nn.Sequential(*layers, nn.Flatten()) if layers else None
        width = s["scalar_dim"]
        if self.side > 0:
            with torch.no_grad():
                probe = torch.zeros(1, self.channels, self.side, self.side)
                width += (self.conv(probe) if self.conv is not None else probe.flatten(1)).shape[1]
        mlp = []
        for h in s["hidden"]:
            mlp += [layer_init(nn.Linear(width, h), math.sqrt(2)), act()]
            width = h
        self.mlp = nn.Sequential(*mlp)
        self.head = layer_init(nn.Linear(width, output_dim), head_gain)

    def forward(self, x):
        if self.side > 0:
            image = x[:, : self.image_size].reshape(-1, self.channels, self.side, self.side)
            features = self.conv(image) if self.conv is not None else image.flatten(1)
            x = torch.cat([features, x[:, self.image_size:]], dim=1)
        return self.head(self.mlp(x))


def load_safetensors(path):
    """{name: float32 array} of a safetensors file (8-byte header size, JSON header, data)."""
    with open(path, "rb") as f:
        raw = f.read()
    size = int.from_bytes(raw[:8], "little")
    header = json.loads(raw[8:8 + size])
    data = raw[8 + size:]
    tensors = {}
    for name, t in header.items():
        if name == "__metadata__":
            continue
        if t["dtype"] != "F32":
            raise ValueError(f"{path}: {name} is {t['dtype']}, expected F32")
        begin, end = t["data_offsets"]
        tensors[name] = np.frombuffer(data[begin:end], dtype=np.float32).reshape(t["shape"])
    return tensors


def load_into(net, tensors, prefix):
    """Our parameter names (common/nn/network.hpp) onto the torch modules, in layer order."""
    convs = [m for m in net.conv if isinstance(m, nn.Conv2d)] if net.conv is not None else []
    linears = [m for m in net.mlp if isinstance(m, nn.Linear)]
    modules = {f"conv.{i}": m for i, m in enumerate(convs)}
    modules.update({f"mlp.{j}": m for j, m in enumerate(linears)})
    modules["head"] = net.head
    names = {n[len(prefix):] for n in tensors if n.startswith(prefix)}
    expected = {f"{k}.{p}" for k in modules for p in ("weight", "bias")}
    if names != expected:
        raise ValueError(f"{prefix}: parameters {sorted(names)}, expected {sorted(expected)}")
    with torch.no_grad():
        for key, module in modules.items():
            for p in ("weight", "bias"):
                getattr(module, p).copy_(torch.from_numpy(tensors[f"{prefix}{key}.{p}"].copy()))


def median_and_min(values):
    return statistics.median(values), min(values)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--settings", help="settings.json from bench_ppo_phases --dump")
    parser.add_argument("--observations", help="observations.f32 from bench_ppo_phases --dump")
    parser.add_argument("--check", metavar="DIR",
                        help="a bench_ppo_phases --dump directory: load its networks.safetensors "
                             "and compare outputs with its actor_logits.f32 and critic_values.f32")
    parser.add_argument("--iterations", type=int, default=20)
    parser.add_argument("--threads", type=int, default=0, help="0: the settings' (2)")
    args = parser.parse_args()

    s = dict(DEFAULTS)
    if args.settings:
        with open(args.settings) as f:
            s.update(json.load(f))
    threads = args.threads or s["threads"]
    torch.set_num_threads(threads)
    Categorical.set_default_validate_args(False)
    torch.manual_seed(1)
    rng = np.random.default_rng(1)

    n_envs, n_steps = s["n_envs"], s["n_steps"]
    batch = n_envs * n_steps
    mb_size = batch // s["minibatches"]
    if args.observations:
        recorded = np.fromfile(args.observations, dtype=np.float32).reshape(batch, s["input_dim"])
    else:
        recorded = rng.random((batch, s["input_dim"]), dtype=np.float32)
    recorded = recorded.reshape(n_steps, n_envs, s["input_dim"])

    actor = Net(s, s["actions"], 0.01)
    critic = Net(s, 1, 1.0)
    if args.check:
        tensors = load_safetensors(f"{args.check}/networks.safetensors")
        load_into(actor, tensors, "actor.")
        load_into(critic, tensors, "critic.")
        flat = torch.from_numpy(recorded.reshape(batch, s["input_dim"]))
        with torch.no_grad():
            for name, net, rows in (("actor_logits", actor, s["actions"]), ("critic_values", critic, 1)):
                ours = np.fromfile(f"{args.check}/{name}.f32", dtype=np.float32).reshape(batch, rows)
                diff = float(np.abs(net(flat).numpy() - ours).max())
                scale = float(np.abs(ours).max())
                print(f"check {name} max_abs_diff={diff:.2e} (max |value| {scale:.2e})")
                if not diff <= 1e-5 + 1e-4 * scale:
                    raise SystemExit(f"{name}: PyTorch and C++ networks disagree by {diff}")
    actor_opt = torch.optim.Adam(actor.parameters(), lr=s["actor_lr"], eps=s["adam_eps"],
                                 foreach=True)
    critic_opt = torch.optim.Adam(critic.parameters(), lr=s["critic_lr"], eps=s["adam_eps"],
                                  foreach=True)
    count = lambda m: sum(p.numel() for p in m.parameters())
    print(f"torch {torch.__version__} threads={torch.get_num_threads()}")
    print(f"shapes input_dim={s['input_dim']} n_envs={n_envs} n_steps={n_steps} batch={batch} "
          f"minibatch={mb_size} epochs={s['epochs']} threads={threads}")
    print(f"params actor={count(actor)} critic={count(critic)}")

    obs = torch.zeros((n_steps, n_envs, s["input_dim"]))
    actions = torch.zeros((n_steps, n_envs), dtype=torch.long)
    logprobs = torch.zeros((n_steps, n_envs))
    values = torch.zeros((n_steps, n_envs))

    def rollout_forward():
        with torch.no_grad():
            for t in range(n_steps):
                next_obs = torch.from_numpy(recorded[t])
                obs[t] = next_obs
                dist = Categorical(logits=actor(next_obs))
                action = dist.sample()
                logprobs[t] = dist.log_prob(action)
                values[t] = critic(next_obs).flatten()
                actions[t] = action
                action.numpy()  # what env.step would be given
            return critic(torch.from_numpy(recorded[-1])).flatten()

    b_inds = np.arange(batch)

    def update(b_obs, b_actions, b_logprobs, b_advantages, b_returns):
        clipfracs = []
        for _ in range(s["epochs"]):
            rng.shuffle(b_inds)
            for start in range(0, batch - mb_size + 1, mb_size):
                mb = torch.from_numpy(b_inds[start:start + mb_size])
                mb_obs = b_obs[mb]
                dist = Categorical(logits=actor(mb_obs))
                newlogprob = dist.log_prob(b_actions[mb])
                entropy = dist.entropy()
                logratio = newlogprob - b_logprobs[mb]
                ratio = logratio.exp()
                with torch.no_grad():
                    approx_kl = ((ratio - 1) - logratio).mean()
                    clipfracs.append(((ratio - 1.0).abs() > s["clip"]).float().mean().item())
                mb_adv = b_advantages[mb]
                if s["normalize_advantages"]:
                    mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8)
                pg_loss = torch.max(-mb_adv * ratio,
                                    -mb_adv * torch.clamp(ratio, 1 - s["clip"], 1 + s["clip"])).mean()
                newvalue = critic(mb_obs).view(-1)
                v_loss = 0.5 * ((newvalue - b_returns[mb]) ** 2).mean()
                loss = pg_loss - s["entropy_coef"] * entropy.mean() + s["value_coef"] * v_loss
                actor_opt.zero_grad()
                critic_opt.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(actor.parameters(), s["max_grad_norm"])
                nn.utils.clip_grad_norm_(critic.parameters(), s["max_grad_norm"])
                actor_opt.step()
                critic_opt.step()
        return approx_kl.item(), statistics.mean(clipfracs)

    forward_ms, update_ms = [], []
    for it in range(args.iterations + 1):  # the first is a warm-up
        t0 = time.perf_counter()
        rollout_forward()
        t1 = time.perf_counter()
        # Not timed: GAE and the flat batch (ppo.py does them between the two phases).
        b_obs = obs.reshape(batch, s["input_dim"])
        b_actions = actions.reshape(batch)
        b_logprobs = logprobs.reshape(batch)
        b_advantages = torch.from_numpy(rng.standard_normal(batch, dtype=np.float32))
        b_returns = values.reshape(batch) + b_advantages
        t2 = time.perf_counter()
        update(b_obs, b_actions, b_logprobs, b_advantages, b_returns)
        t3 = time.perf_counter()
        if it > 0:
            forward_ms.append(1e3 * (t1 - t0))
            update_ms.append(1e3 * (t3 - t2))

    print(f"{'phase':<16} {'median_ms':>10} {'min_ms':>10}  "
          f"(ms per PPO iteration of {batch} env steps, {args.iterations} iterations)")
    for name, ms, what in (("rollout_forward", forward_ms, "network work of the rollout alone"),
                           ("update", update_ms, "epochs x minibatches, Adam")):
        med, low = median_and_min(ms)
        print(f"{name:<16} {med:10.3f} {low:10.3f}  {what}")


if __name__ == "__main__":
    main()
