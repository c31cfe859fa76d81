#!/usr/bin/env python3
"""BC's and BCO's networks in PyTorch from Python: the route a user would otherwise take, as the
reference `scripts/bench_compare.sh` times next to `ilpo bench train --only classifiers`.

    ref_classifiers.py DIMS ACTIONS [STEPS]

Builds, at the project's sizes, BC's policy (FC128 -> lrelu -> FC256 -> lrelu -> FC|A|), BCO's
policy (the same embedding -> lrelu -> FC64 -> lrelu -> FC32 -> FC|A|) and BCO's inverse model
(one embedding applied to s and s', concatenated -> lrelu -> FC|A|), all on standardised inputs,
and times what a BCO or BC run does with them: Adam updates on the mean cross-entropy of batches
of 32 rows taken in order from a fresh permutation per pass (BC and BCO's policy over 45,000
demonstration rows, the inverse model over 1,000 interactions), and the relabelling of 45,000
demonstration transitions by the inverse model without gradients. Prints one line per figure:
`name=bc_update us=123.4` (microseconds per update, or per relabelling), the median of 5 timed
repetitions after a warm-up.
"""
import sys
import time

import torch
from torch import nn

BATCH = 32
DEMONSTRATIONS = 45000
INTERACTIONS = 1000
LEAK = 0.2


class Standardize(nn.Module):
    def __init__(self, data):
        super().__init__()
        self.register_buffer("mean", data.mean(0))
        self.register_buffer("std", data.std(0, unbiased=False).clamp_min(1e-6))

    def forward(self, x):
        return (x - self.mean) / self.std


def embedding(dims):
    return nn.Sequential(nn.Linear(dims, 128), nn.LeakyReLU(LEAK), nn.Linear(128, 256),
                         nn.LeakyReLU(LEAK))


class Policy(nn.Module):
    def __init__(self, data, dims, actions, head):
        super().__init__()
        self.norm = Standardize(data)
        self.embed = embedding(dims)
        self.head = head

    def forward(self, s):
        return self.head(self.embed(self.norm(s)))


class InverseModel(nn.Module):
    def __init__(self, data, dims, actions):
        super().__init__()
        self.norm = Standardize(data)
        self.embed = embedding(dims)
        self.out = nn.Linear(512, actions)

    def forward(self, s, s2):
        both = self.embed(self.norm(torch.cat([s, s2], 0)))
        n = s.shape[0]
        return self.out(torch.cat([both[:n], both[n:]], 1))


def median_us(f, reps=5):
    times = []
    for r in range(reps + 1):
        start = time.perf_counter()
        f()
        if r > 0:
            times.append((time.perf_counter() - start) * 1e6)
    return sorted(times)[len(times) // 2]


def trainer(model, inputs, labels, updates):
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-3)
    loss_fn = nn.CrossEntropyLoss()
    n = labels.shape[0]
    per_pass = n // BATCH

    def train():
        for step in range(updates):
            slot = step % per_pass
            if slot == 0:
                perm = torch.randperm(n)
                shuffled = [t.index_select(0, perm) for t in inputs]
                shuffled_labels = labels.index_select(0, perm)
            begin = slot * BATCH
            loss = loss_fn(model(*[t[begin:begin + BATCH] for t in shuffled]),
                           shuffled_labels[begin:begin + BATCH])
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()

    return train


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    dims, actions = int(sys.argv[1]), int(sys.argv[2])
    steps = int(sys.argv[3]) if len(sys.argv) > 3 else 300
    torch.manual_seed(1)
    s = torch.randn(DEMONSTRATIONS, dims)
    s2 = s + 0.1 * torch.randn(DEMONSTRATIONS, dims)
    a = torch.randint(actions, (DEMONSTRATIONS,))
    bs, bs2, ba = s[:INTERACTIONS], s2[:INTERACTIONS], a[:INTERACTIONS]

    bc = Policy(s, dims, actions, nn.Linear(256, actions))
    bco = Policy(s, dims, actions, nn.Sequential(nn.Linear(256, 64), nn.LeakyReLU(LEAK),
                                                 nn.Linear(64, 32), nn.Linear(32, actions)))
    inverse = InverseModel(torch.cat([s, s2]), dims, actions)

    figures = [
        ("bc_update", median_us(trainer(bc, [s], a, steps)) / steps),
        ("bco_inverse_update", median_us(trainer(inverse, [bs, bs2], ba, steps)) / steps),
        ("bco_policy_update", median_us(trainer(bco, [s], a, steps)) / steps),
    ]

    def relabel():
        with torch.no_grad():
            for begin in range(0, DEMONSTRATIONS, 8192):
                inverse(s[begin:begin + 8192], s2[begin:begin + 8192]).argmax(1)

    figures.append(("bco_relabel", median_us(relabel)))
    for name, us in figures:
        print(f"name={name} us={us:.1f}")


if __name__ == "__main__":
    main()
