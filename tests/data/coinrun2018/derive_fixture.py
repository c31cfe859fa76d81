#!/usr/bin/env python3
"""Derives tests/data/coinrun2018/fixture.txt: levels and trajectories of the 2018 CoinRun game
(openai/coinrun, coinrun/coinrun.cpp, game type "standard"), re-derived here in Python from that
file's description of the algorithm, independently of envs/coinrun (nothing here reads or runs
the project's code).

    /usr/bin/python3 tests/data/coinrun2018/derive_fixture.py > tests/data/coinrun2018/fixture.txt

What the 2018 game does, as this script re-derives it:
- randomness: one std::mt19937 per level seeded with the level seed (init_genrand); randn(n) is
  the next 32-bit output mod n. MT19937 is written out below and checked against the C++
  standard's value (the 10000th output of the default-seeded engine is 4123659995).
- the layout comes first in the stream: difficulty (randn(3) + 1, or 3 without a draw in
  high-difficulty mode), sections, pits, saws, walkers, crates; then the pass that turns saw and
  walker cells into monsters (one theme draw each: 1 saw sprite, 9 walker sprites), then the
  agent (5), ground (6) and background (34) themes.
- float32 arithmetic everywhere the C++ uses float, float64 where it mixes in a double literal
  (has_vertical_space's x + .1 and x + .9, the spring's sign() * max_jump / 4).
"""
import sys

import numpy as np

F = np.float32
W = H = 64


class MT19937:
    def __init__(self, seed):
        self.mt = [0] * 624
        self.mt[0] = seed & 0xFFFFFFFF
        for i in range(1, 624):
            prev = self.mt[i - 1]
            self.mt[i] = (1812433253 * (prev ^ (prev >> 30)) + i) & 0xFFFFFFFF
        self.index = 624

    def next(self):
        if self.index >= 624:
            for i in range(624):
                y = (self.mt[i] & 0x80000000) | (self.mt[(i + 1) % 624] & 0x7FFFFFFF)
                v = self.mt[(i + 397) % 624] ^ (y >> 1)
                if y & 1:
                    v ^= 0x9908B0DF
                self.mt[i] = v
            self.index = 0
        y = self.mt[self.index]
        self.index += 1
        y ^= y >> 11
        y ^= (y << 7) & 0x9D2C5680
        y ^= (y << 15) & 0xEFC60000
        y ^= y >> 18
        return y & 0xFFFFFFFF


def check_mt():
    g = MT19937(5489)
    for _ in range(9999):
        g.next()
    assert g.next() == 4123659995


WALLS = "SAab"
CRATES = "#$&%"


class Generator:
    """The 2018 generator's layout (game type 'standard', coin to the right)."""

    def __init__(self, seed, high):
        self.gen = MT19937(seed)
        self.draws = []  # (n, raw output) of every randn, for the hand-traced header
        self.g = [["."] * W for _ in range(H)]  # g[y][x]
        self.high = high

    def randn(self, n):
        raw = self.gen.next()
        self.draws.append((n, raw))
        return raw % n

    def put(self, x, y, c):
        self.g[y][x] = c

    def block(self, x, y, dx, dy, c):
        for i in range(x, x + dx):
            for j in range(y, y + dy):
                self.put(i, j, c)

    def ground(self, x, y, dx, dy):  # dy - 1 rows of 'A' under one row of 'S'
        self.block(x, y, dx, dy - 1, "A")
        self.block(x, y + dy - 1, dx, 1, "S")

    def lava(self, x, y, dx, dy):
        self.block(x, y, dx, dy - 1, "|")
        self.block(x, y + dy - 1, dx, 1, "^")

    def generate(self):
        # the world's frame
        self.block(0, 0, W, 1, "S")
        self.block(0, 0, 1, H, "A")
        self.block(W - 1, 0, 1, H, "A")
        self.block(0, H - 1, W, 1, "A")
        dif = 3 if self.high else self.randn(3) + 1
        sections = self.randn(dif) + dif
        x, y = 5, 1
        danger = self.randn(3)
        # max_dy = int(1.5^2 / (2 * 0.2) - .5) = 5, max_dx = int(0.5 * 2 * 1.5 / 0.2 - .5) = 7
        max_dy, max_dx = 5, 7
        built = []
        for _ in range(sections):
            if x + 15 >= W:
                break
            dy = min(self.randn(4) + 1 + dif // 3, max_dy)
            if y >= 20:
                dy = -dy
            elif y >= 5 and self.randn(2) == 1:
                dy = -dy
            dx = self.randn(2 * dif) + 3 + dif // 3
            y = max(1, y + dy)
            pit = dx > 7 and y > 3 and self.randn(20) >= dif
            info = {"x": x, "dx": dx, "y": y, "pit": pit}
            if pit:
                x1 = self.randn(3) + 1
                x2 = self.randn(3) + 1
                width = dx - x1 - x2
                if width > max_dx:
                    width = max_dx
                    x2 = dx - x1 - width
                self.ground(x, 0, x1, y)
                self.ground(x + dx - x2, 0, x2, y)
                lava_h = self.randn(y - 3) + 1
                if danger == 0:
                    self.lava(x + x1, 1, width, lava_h)
                else:
                    self.block(x + x1, 1, width, 1, "G" if danger == 1 else "M")
                info.update(pit_x=x + x1, pit_w=width)
                if width > 4:
                    if width == 5:
                        x3 = 1 + self.randn(2)
                        w1 = 1 + self.randn(2)
                    elif width == 6:
                        x3 = 2 + self.randn(2)
                        w1 = 1 + self.randn(2)
                    else:
                        x3 = 2 + self.randn(2)
                        x4 = 2 + self.randn(2)
                        w1 = width - x3 - x4
                    self.ground(x + x1 + x3, y - 1, w1, 1)
            else:
                self.ground(x, 0, dx, y)
                saw_x = walker_x = -1
                if self.randn(10) < 2 * dif and dx > 3:
                    saw_x = x + self.randn(dx - 2) + 1
                    self.put(saw_x, y, "G")
                if self.randn(10) < dif and dx > 3 and max_dx >= 4:
                    walker_x = x + self.randn(dx - 2) + 1
                    self.put(walker_x, y, "M")
                for _ in range(2):
                    crate_x = x + self.randn(dx - 1) + 1
                    if self.randn(2) == 1 and saw_x != crate_x and walker_x != crate_x:
                        for j in range(self.randn(3) + 1):
                            self.put(crate_x, y + j, CRATES[self.randn(4)])
            built.append(info)
            x += dx
        self.put(x, y, "1")
        self.ground(x, 0, 1, y)
        self.block(x + 1, 0, 1, H, "A")
        self.layout_draws = len(self.draws)
        # The pass over the grid: walls under walls become 'A'; saw and walker cells become
        # monsters (a theme draw each; a walker with a wall beside it is dropped).
        monsters = []
        for yy in range(1, H):
            for xx in range(1, W - 1):
                c = self.g[yy][xx]
                below = self.g[yy - 1][xx]
                left, right = self.g[yy][xx - 1], self.g[yy][xx + 1]
                if c in WALLS and below in WALLS:
                    self.g[yy - 1][xx] = "A"
                if c in "GM":
                    theme = self.randn(1 if c == "G" else 9)
                    self.g[yy][xx] = "."
                    if c == "G" or (left not in WALLS and right not in WALLS):
                        monsters.append((c, xx, yy, theme))
        agent_theme = self.randn(5)
        ground_theme = self.randn(6)
        background = self.randn(34)
        return {
            "difficulty": dif, "sections": built, "danger": danger, "coin": (x, y),
            "monsters": monsters, "themes": (agent_theme, ground_theme, background),
        }


# --- the step (State::step, then Agent::step) --------------------------------------------------

GRAVITY, MAX_JUMP, AIR_CONTROL, MAX_SPEED, MIX = F(0.2), F(1.5), F(0.15), F(0.5), F(0.2)
MONSTER_SPEED, MONSTER_MIX = F(0.15), F(0.1)
# The original's action table: index -> (dx, dy).
ACTIONS = [(0, 0), (1, 0), (-1, 0), (0, 1), (1, 1), (-1, 1), (0, -1)]


def clip(v, m):
    return m if v > m else (-m if v < -m else v)


def sgn(v):
    return F(1) if v > 0 else (F(0) if v == 0 else F(-1))


class Game:
    def __init__(self, grid, monsters):
        self.g = [row[:] for row in grid]
        self.walkers = [[F(x), F(y), F(0.01)] for (c, x, y, _) in monsters if c == "M"]
        self.saws = [(F(x), F(y)) for (c, x, y, _) in monsters if c == "G"]
        self.x, self.y, self.vx, self.vy, self.spring = F(1), F(1), F(0), F(0), F(0)
        self.terminated = False
        self.reward = 0.0

    def cell(self, x, y):
        return self.g[int(y)][int(x)]

    def wall(self, x, y):
        return self.cell(x, y) in WALLS

    def free(self, x, y, crates):
        """has_vertical_space: the row under y at x + .1 and x + .9 (doubles)."""
        for px in (float(x) + 0.1, float(x) + 0.9):
            c = self.g[int(y)][int(px)]
            if c in WALLS or (crates and c in CRATES):
                return False
        return True

    def touch(self, x, y):
        c = self.g[y][x]
        if c in "^|":
            self.terminated = True
        if c == "1":
            self.g[y][x] = "."
            self.reward += 10.0
            self.terminated = True

    def sub_step(self, svx, svy, ady):
        ny = F(self.y + svy)
        nx = F(self.x + svx)
        if svy < 0 and not self.free(self.x, ny, False):
            self.y = F(int(ny) + 1)
            self.support = True
            self.vy = F(0)
        elif svy < 0 and not self.free(self.x, ny, True):
            if ady >= 0 and int(ny) != int(self.y):
                self.y = F(int(ny) + 1)
                self.vy = F(0)
                self.support = True
            else:
                self.support = False
                self.y = ny
        elif svy > 0 and not self.free(self.x, F(ny + F(1)), False):
            self.y = F(int(ny))
            while not self.free(self.x, self.y, False):
                self.y = F(self.y - F(1))
            self.vy = F(0)
        else:
            self.y = ny
        ix, iy, inx = int(self.x), int(self.y), int(nx)
        if svx < 0 and self.g[iy][inx] in WALLS:
            self.vx = F(0)
            self.x = F(inx + 1)
        elif svx > 0 and self.g[iy][inx + 1] in WALLS:
            self.vx = F(0)
            self.x = F(inx)
        else:
            self.x = nx
        for cx, cy in ((ix, iy), (ix, iy + 1), (ix + 1, iy), (ix + 1, iy + 1)):
            self.touch(cx, cy)

    def agent_step(self, adx, ady):
        self.support = False
        if self.spring > 0 and self.vy == 0 and ady == 0:
            self.vy = MAX_JUMP
            self.spring = F(0)
            self.support = True
        else:
            self.vy = F(self.vy - GRAVITY)
        self.vy = clip(self.vy, MAX_JUMP)
        self.vx = clip(self.vx, MAX_SPEED)
        half = F(0.5)
        for _ in range(2):
            self.sub_step(F(self.vx * half), F(self.vy * half), ady)
            if self.vx == 0 and self.vy == 0:
                break
        if self.support:
            if ady > 0:
                self.spring = F(float(self.spring) + float(np.sign(ady)) * float(MAX_JUMP) / 4)
            if ady < 0:
                self.spring = F(-0.01)
            if ady == 0 and self.spring < 0:
                self.spring = F(0)
            self.spring = clip(self.spring, MAX_JUMP)
            self.vx = F(F(F(1) - MIX) * self.vx)
            if self.spring == 0:
                self.vx = F(self.vx + F(F(MIX * MAX_SPEED) * F(adx)))
            if abs(self.vx) < F(MIX * MAX_SPEED):
                self.vx = F(0)
        else:
            self.spring = F(0)
            ac = F(AIR_CONTROL * MIX)
            self.vx = F(F(F(F(1) - ac) * self.vx) + F(ac * F(adx)))

    def walker_step(self, w):
        x, y, vx = w
        control = sgn(vx)
        ix, iy = int(x), int(y)
        if self.g[iy][ix] in WALLS:
            control = F(1)
        if self.g[iy][ix + 1] in WALLS:
            control = F(-1)
        if self.g[iy - 1][ix] not in WALLS:
            control = F(1)
        if self.g[iy - 1][ix + 1] not in WALLS:
            control = F(-1)
        vx = clip(F(F(MONSTER_MIX * control) + F(F(F(1) - MONSTER_MIX) * vx)), MONSTER_SPEED)
        w[0], w[2] = F(x + vx), vx

    def step(self, action):
        """One step: monsters first (a kill tested against the agent's position before its
        move), then the agent; done is what the game had decided before the agent moved."""
        self.reward = 0.0
        for w in self.walkers:
            self.walker_step(w)
            if F(F(abs(F(w[0] - self.x))) + F(abs(F(w[1] - self.y)))) < 1.0:
                self.terminated = True
        for sx, sy in self.saws:
            if F(F(abs(F(sx - self.x))) + F(abs(F(sy - self.y)))) < 1.0:
                self.terminated = True
        done = self.terminated
        adx, ady = ACTIONS[action]
        self.agent_step(adx, ady)
        return self.reward, done


def g9(v):
    return "%.9g" % float(v)


def print_level(seed, high):
    gen = Generator(seed, high)
    info = gen.generate()
    print("level %d high_difficulty %d" % (seed, int(high)))
    print("difficulty %d danger %d sections %d" % (info["difficulty"], info["danger"],
                                                  len(info["sections"])))
    for s in info["sections"]:
        if s["pit"]:
            print("section x %d width %d height %d pit %d %d" % (s["x"], s["dx"], s["y"],
                                                                s["pit_x"], s["pit_w"]))
        else:
            print("section x %d width %d height %d flat" % (s["x"], s["dx"], s["y"]))
    print("coin %d %d" % info["coin"])
    for c, x, y, theme in info["monsters"]:
        print("%s %d %d theme %d" % ("saw" if c == "G" else "walker", x, y, theme))
    print("themes agent %d ground %d background %d" % info["themes"])
    print("draws %d layout %d" % (len(gen.draws), gen.layout_draws))
    # Rows 31 down to 0; above row 31 only the side walls and the top row are solid (checked).
    for y in range(32, H - 1):
        assert "".join(gen.g[y][1:W - 1]).strip(".A") == "" and all(
            c == "." for c in gen.g[y][1:info["coin"][0] + 1]), (seed, y)
    for y in range(31, -1, -1):
        print("row %2d %s" % (y, "".join("C" if c in CRATES else c for c in gen.g[y])))
    print("end")
    return gen, info


def print_trajectory(seed, high, actions):
    gen = Generator(seed, high)
    info = gen.generate()
    game = Game(gen.g, info["monsters"])
    print("trajectory %d high_difficulty %d actions %s" % (seed, int(high),
                                                         "".join(str(a) for a in actions)))
    for t, a in enumerate(actions):
        reward, done = game.step(a)
        walkers = " ".join(g9(w[0]) for w in game.walkers)
        print("step %d action %d x %s y %s vx %s vy %s spring %s reward %g done %d walkers %s" % (
            t + 1, a, g9(game.x), g9(game.y), g9(game.vx), g9(game.vy), g9(game.spring), reward,
            int(done), walkers or "-"))
        if done:
            break
    print("end")


def main():
    check_mt()
    print("# The 2018 CoinRun game's levels and steps, derived by tests/data/coinrun2018/"
          "derive_fixture.py,")
    print("# an independent Python re-derivation of openai/coinrun's coinrun/coinrun.cpp (see its"
          " docstring);")
    print("# the header of tests/envs/coinrun2018_test.cpp has the first draws of level 0 traced"
          " by hand.")
    print("# Grid rows are y = 31 down to 0, x = 0..63: . space, S wall top, A wall, ^ lava top,"
          " | lava,")
    print("# 1 coin, C crate (saws and walkers are listed, their cells are space).")
    for seed, high in ((0, False), (1, False), (2, False), (7, False), (2973, False), (3, True),
                       (12, True)):
        print_level(seed, high)
    # Actions are the original's indices: 0 none, 1 right, 2 left, 3 jump, 4 right-jump,
    # 5 left-jump, 6 down.
    print_trajectory(1, False, [1] * 6 + [3, 1, 1, 1, 1, 1, 1, 1] + [1] * 10 + [4, 4, 0, 1, 1] +
                     [1] * 20)
    print_trajectory(0, False, [1] * 12 + [3, 3, 1] + [1] * 25)
    # Onto a crate stack, down through it, up onto the platform and into its lava pit.
    print_trajectory(2973, False, [1] * 8 + [3] + [1] * 8 + [0] * 6 + [3, 0] + [6] * 4 + [1] * 9 +
                     [6] * 12 + [1] * 10 + [3] + [1] * 40)
    return 0


if __name__ == "__main__":
    sys.exit(main())
