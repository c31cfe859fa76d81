#!/usr/bin/env python3
"""ILPO's image step 1 in PyTorch from Python: the reference `scripts/bench_compare.sh` times next
to `ilpo bench train --only conv`.

    ref_conv_step1.py SIZE LATENTS [STEPS] [--profile]

Builds the project's conv networks for 3 x SIZE x SIZE frames: E_p, a stack of 4x4 stride-2
convolutions (30, 60, 120, 120, ... channels, down to 2 x 2) with leaky ReLUs between; G, the
mirror stack of 4x4 stride-2 transposed convolutions reading [lrelu(E_p(s)), lrelu(FC120(z))]
with U-Net skips (each level's map through its own bias-free transposed convolution, added);
π, lrelu -> FC|Z|. Times one Adam step at batch 100 the way the project takes it
(Step1Options::winners_only_backward): G over all B x |Z| latents without a graph, each row's
winning latent by L2 distance to the target, G again over the B winners with a graph, then
L_min + L_exp backward. Prints `name=step1_gradient_step_conv env=SIZExSIZE us=...`, the median
of 3 timed steps after a warm-up, and with --profile the operators' self CPU times.
"""
import sys
import time

import torch
from torch import nn
import torch.nn.functional as F

BATCH = 100
LEAK = 0.2
LATENT_EMBEDDING = 120


def channels(side):
    out, width = [], 30
    while side > 2:
        out.append(width)
        width = min(width * 2, 120)
        side //= 2
    return out


class Model(nn.Module):
    def __init__(self, side, latents):
        super().__init__()
        ch = channels(side)
        self.latents = latents
        self.convs = nn.ModuleList()
        cin = 3
        for c in ch:
            self.convs.append(nn.Conv2d(cin, c, 4, 2, 1))
            cin = c
        widths = list(reversed(ch))[1:] + [3]
        self.fc_latent = nn.Linear(latents, LATENT_EMBEDDING)
        self.deconvs, self.skips = nn.ModuleList(), nn.ModuleList()
        cin = ch[-1] + LATENT_EMBEDDING
        for i, w in enumerate(widths):
            self.deconvs.append(nn.ConvTranspose2d(cin, w, 4, 2, 1))
            if i > 0:
                self.skips.append(nn.ConvTranspose2d(ch[len(ch) - 1 - i], w, 4, 2, 1, bias=False))
            cin = w
        embedding = ch[-1] * 4
        self.policy = nn.Linear(embedding, latents)

    def encode(self, s):
        levels, x = [], s
        for i, conv in enumerate(self.convs):
            x = conv(x)
            if i + 1 < len(self.convs):
                x = F.leaky_relu(x, LEAK)
                levels.append(x)
        return x, levels

    def decode(self, embedding, latents, levels):
        b, k = latents.shape
        c, h, w = embedding.shape[1:]
        table = F.leaky_relu(self.fc_latent.weight.t() + self.fc_latent.bias, LEAK)
        lat = table.index_select(0, latents.reshape(-1)).reshape(b, k, -1, 1, 1)
        state = F.leaky_relu(embedding, LEAK).unsqueeze(1)
        x = torch.cat([state.expand(b, k, c, h, w), lat.expand(b, k, lat.shape[2], h, w)], 2)
        x = x.reshape(b * k, -1, h, w)
        n = len(self.deconvs)
        for i, deconv in enumerate(self.deconvs):
            y = deconv(x)
            if i > 0:
                skip = self.skips[i - 1](levels[n - 1 - i])
                y = (y.view(b, k, *y.shape[1:]) + skip.unsqueeze(1)).view(b * k, *y.shape[1:])
            x = F.leaky_relu(y, LEAK) if i + 1 < n else y
        return x.reshape(b, k, -1)


def step(model, optimizer, states, target):
    embedding, levels = model.encode(states)
    b = states.shape[0]
    with torch.no_grad():
        every = torch.arange(model.latents).unsqueeze(0).expand(b, model.latents)
        all_g = model.decode(embedding, every, levels)
    winner = (all_g - target.unsqueeze(1)).square().sum(-1).argmin(1, keepdim=True)
    g = model.decode(embedding, winner, levels).squeeze(1)
    l_min = (g - target).square().sum() / b
    p = torch.softmax(model.policy(F.leaky_relu(embedding.flatten(1), LEAK)), 1)
    l_exp = (torch.bmm(p.unsqueeze(1), all_g).squeeze(1) - target).square().sum() / b
    optimizer.zero_grad()
    (l_min + l_exp).backward()
    optimizer.step()


def main():
    args = [a for a in sys.argv[1:] if a != "--profile"]
    if len(args) not in (2, 3):
        sys.exit(__doc__)
    side, latents = int(args[0]), int(args[1])
    steps = int(args[2]) if len(args) == 3 else 3
    torch.set_num_threads(1)
    torch.manual_seed(0)
    model = Model(side, latents)
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-3)
    states = torch.rand(BATCH, 3, side, side)
    target = (torch.rand(BATCH, 3, side, side) - states).flatten(1)
    step(model, optimizer, states, target)  # warm-up
    if "--profile" in sys.argv:
        from torch.profiler import profile, ProfilerActivity
        with profile(activities=[ProfilerActivity.CPU]) as prof:
            step(model, optimizer, states, target)
        print(prof.key_averages().table(sort_by="self_cpu_time_total", row_limit=25))
    times = []
    for _ in range(steps):
        start = time.perf_counter()
        step(model, optimizer, states, target)
        times.append(time.perf_counter() - start)
    times.sort()
    print(f"name=step1_gradient_step_conv env={side}x{side} us={times[len(times) // 2] * 1e6:.1f}")


if __name__ == "__main__":
    main()
