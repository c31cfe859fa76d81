// The original 2018 CoinRun (rules coinrun2018): levels and trajectories against
// tests/data/coinrun2018/fixture.txt, and its physics on hand-made levels.
//
// The fixture was not produced by this project's code: tests/data/coinrun2018/derive_fixture.py
// re-derives the 2018 game (openai/coinrun, coinrun/coinrun.cpp) in Python, with its own
// MT19937 (checked against the C++ standard's 10000th output) and float32 arithmetic, and
// prints levels and scripted steps. Its first draws for level 0 were also traced by hand, from
// mt19937(0)'s outputs 2357136044, 2546248239, 3071714933, 3626093760, 2588848963, 3684848379,
// 2340255427, 3638918503, 1819583497, 2678185683, 2774094101, 1650906866, 1879422756,
// 1277901399:
//   difficulty = 2357136044 % 3 + 1 = 3 (digit sum 35); sections = 2546248239 % 3 + 3 = 3 (digit
//   sum 45); danger = 3071714933 % 3 = 2, walkers (digit sum 38);
//   section 0: dy = 3626093760 % 4 + 1 + 3 / 3 = 2 (height 3, no sign draw below 5);
//   dx = 2588848963 % 6 + 3 + 1 = 5 (odd, digit sum 61: 1 mod 6); no pit (dx <= 7, no draw);
//   saw: 3684848379 % 10 = 9, not < 6; walker: 2340255427 % 10 = 7, not < 3;
//   crate 1: x = 5 + 3638918503 % 4 + 1 = 9, 1819583497 % 2 = 1: a pile of 2678185683 % 3 + 1 = 1
//   (digit sum 54), its sprite 2774094101 % 4 = 1; crate 2: x = 5 + 1650906866 % 4 + 1 = 8,
//   1879422756 % 2 = 0: none;
//   section 1: dy = 1277901399 % 4 + 2 = 5 (height 8).
// So level 0 starts with ground x 5-9 at height 3 and one crate at (9, 3), and its next section
// is 8 high, as the fixture's grid has it.
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "envs/coinrun/coinrun2018_level.h"
#include "envs/coinrun/coinrun2018_sim.h"
#include "envs/coinrun/coinrun_describe.h"
#include "envs/coinrun/coinrun_env.h"
#include "envs/coinrun/coinrun_render.h"
#include "envs/coinrun/coinrun_sim.h"

using namespace ilpo::envs::coinrun;

namespace {

/// One level or trajectory block of the fixture: its header words and its lines.
struct Block {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> lines;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::vector<Block> read_fixture(const std::string& kind) {
  std::ifstream in(std::string(ILPO_TEST_DATA_DIR) + "/coinrun2018/fixture.txt");
  REQUIRE(in.good());
  std::vector<Block> blocks;
  Block* open = nullptr;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto w = words(line);
    if (w[0] == "end") {
      open = nullptr;
    } else if (w[0] == "level" || w[0] == "trajectory") {
      blocks.push_back({w, {}});
      open = w[0] == kind ? &blocks.back() : nullptr;
      if (!open) blocks.pop_back();
    } else if (open) {
      open->lines.push_back(w);
    }
  }
  return blocks;
}

char cell_char(const Level& level, int x, int y) {
  if (level.object(x, y) & kCrateBit) return 'C';
  switch (level.tile(x, y)) {
    case Tile::WallTop:
      return 'S';
    case Tile::WallMid:
      return 'A';
    case Tile::LavaTop:
      return '^';
    case Tile::LavaMid:
      return '|';
    case Tile::Coin:
      return '1';
    default:
      return '.';
  }
}

float as_float(const std::string& s) {
  return std::stof(s);
}

/// An empty 2018 level: the frame, the floor (row 0), the coin at (coin_x, 1).
Level empty_2018(int coin_x = kWorldWidth - 2) {
  Level level = empty_level();
  level.rules = Rules::CoinRun2018;
  level.set_tile(level.coin.x, level.coin.y, Tile::Space);
  level.coin = {coin_x, 1};
  level.set_tile(coin_x, 1, Tile::Coin);
  return level;
}

State at(const Level& level, float x, float y, float vx = 0, float vy = 0) {
  State s = initial_state(level);
  s.x = x, s.y = y, s.vx = vx, s.vy = vy;
  return s;
}

}  // namespace

TEST_CASE("coinrun2018 levels match the 2018 game's", "[envs][coinrun][coinrun2018]") {
  const auto blocks = read_fixture("level");
  REQUIRE(blocks.size() >= 6);
  for (const Block& b : blocks) {
    const uint32_t seed = static_cast<uint32_t>(std::stoul(b.header[1]));
    const bool high = b.header[3] == "1";
    const Level level = generate_level_2018(seed, high);
    INFO("level " << seed << (high ? " (high difficulty)" : ""));
    CHECK(level.rules == Rules::CoinRun2018);
    std::vector<Cell> saws;
    std::vector<std::vector<std::string>> walkers;
    size_t section = 0;
    for (const auto& w : b.lines) {
      if (w[0] == "difficulty") {
        CHECK(level.difficulty == std::stoi(w[1]));
        CHECK(level.danger == std::stoi(w[3]));
        CHECK(level.sections.size() == std::stoul(w[5]));
      } else if (w[0] == "section") {
        REQUIRE(section < level.sections.size());
        const Section& s = level.sections[section++];
        CHECK(s.x == std::stoi(w[2]));
        CHECK(s.width == std::stoi(w[4]));
        CHECK(s.height == std::stoi(w[6]));
        CHECK(s.pit == (w[7] == "pit"));
        if (s.pit) {
          CHECK(s.pit_x == std::stoi(w[8]));
          CHECK(s.pit_width == std::stoi(w[9]));
        }
      } else if (w[0] == "coin") {
        CHECK(level.coin.x == std::stoi(w[1]));
        CHECK(level.coin.y == std::stoi(w[2]));
      } else if (w[0] == "saw") {
        saws.push_back({std::stoi(w[1]), std::stoi(w[2])});
      } else if (w[0] == "walker") {
        walkers.push_back(w);
      } else if (w[0] == "themes") {
        CHECK(level.theme.agent == std::stoi(w[2]));
        CHECK(level.theme.wall == std::stoi(w[4]));
        CHECK(level.theme.background == std::stoi(w[6]) % kNumBackgrounds);
      } else if (w[0] == "row") {
        const int y = std::stoi(w[1]);
        std::string ours;
        for (int x = 0; x < kWorldWidth; ++x) ours += cell_char(level, x, y);
        CHECK(ours == w[2]);
      }
    }
    REQUIRE(level.saws.size() == saws.size());
    for (size_t i = 0; i < saws.size(); ++i) {
      CHECK(level.saws[i].x == saws[i].x);
      CHECK(level.saws[i].y == saws[i].y);
    }
    REQUIRE(level.enemies.size() == walkers.size());
    for (size_t i = 0; i < walkers.size(); ++i) {
      CHECK(level.enemies[i].x == as_float(walkers[i][1]));
      CHECK(level.enemies[i].y == as_float(walkers[i][2]));
      CHECK(level.enemies[i].vx == rules2018::kMonsterStartVx);
      CHECK(level.enemies[i].theme == std::stoi(walkers[i][4]));
    }
    // Above row 31 the fixture's grids are open sky between the walls (its script checks it).
    for (int y = 32; y < kWorldHeight - 1; ++y)
      for (int x = 1; x < kWorldWidth - 1; ++x)
        REQUIRE(cell_char(level, x, y) == (x == level.coin.x + 1 ? 'A' : '.'));
  }
}

TEST_CASE("coinrun2018 steps match the 2018 game's", "[envs][coinrun][coinrun2018][physics]") {
  const auto blocks = read_fixture("trajectory");
  REQUIRE(blocks.size() >= 3);
  for (const Block& b : blocks) {
    const uint32_t seed = static_cast<uint32_t>(std::stoul(b.header[1]));
    const Level level = generate_level_2018(seed, b.header[3] == "1");
    State s = initial_state(level);
    INFO("trajectory on level " << seed);
    for (const auto& w : b.lines) {
      std::map<std::string, std::string> v;
      for (size_t i = 0; i + 1 < w.size(); i += 2) v[w[i]] = w[i + 1];
      INFO("step " << v["step"]);
      const int action = std::stoi(v["action"]);
      const StepOutcome out = step(level, s, kOriginalMoves[action]);
      CHECK(s.x == as_float(v["x"]));
      CHECK(s.y == as_float(v["y"]));
      CHECK(s.vx == as_float(v["vx"]));
      CHECK(s.vy == as_float(v["vy"]));
      CHECK(s.spring == as_float(v["spring"]));
      CHECK(out.reward == as_float(v["reward"]));
      CHECK(out.done == (v["done"] == "1"));
      std::vector<std::string> walker_x;
      for (size_t i = 0; i < w.size(); ++i)
        if (w[i] == "walkers") walker_x.assign(w.begin() + static_cast<long>(i) + 1, w.end());
      if (walker_x == std::vector<std::string>{"-"}) walker_x.clear();
      REQUIRE(walker_x.size() == static_cast<size_t>(s.num_enemies));
      for (int i = 0; i < s.num_enemies; ++i) CHECK(s.enemies[i].x == as_float(walker_x[i]));
    }
  }
}

TEST_CASE("coinrun2018: a jump charges while held and fires on release",
          "[envs][coinrun][coinrun2018][physics]") {
  const Level level = empty_2018();
  State s = at(level, 10, 1);
  // Held: the spring charges by max_jump / 4 a step up to max_jump, and the agent stays put.
  for (int i = 1; i <= 6; ++i) {
    step(level, s, move::kJump);
    CHECK(s.y == 1.0f);
    CHECK(s.vy == 0.0f);
    CHECK(s.spring == static_cast<float>(std::min(4, i)) * kMaxJump / 4);
    CHECK(s.spring <= kMaxJump);
  }
  // Released (no vertical input): vy = max_jump without gravity that step, whatever the charge.
  step(level, s, move::kNone);
  CHECK(s.vy == kMaxJump);
  CHECK(s.y == 1 + kMaxJump);
  CHECK(s.spring == 0.0f);
  // Then gravity: 1.3, 1.1, ..., a peak 6.4 above the floor.
  float peak = s.y;
  for (int i = 0; i < 20 && s.vy != 0; ++i) {
    step(level, s, move::kNone);
    peak = std::max(peak, s.y);
  }
  CHECK(peak == Approx(1 + 6.4f).margin(1e-5));
  CHECK(s.y == 1.0f);

  // Jump-right charges with no horizontal push; its release with right fires and pushes.
  s = at(level, 10, 1);
  step(level, s, move::kJumpRight);
  step(level, s, move::kJumpRight);
  CHECK(s.vx == 0.0f);
  CHECK(s.x == 10.0f);
  step(level, s, move::kRight);
  CHECK(s.vy == kMaxJump);
  CHECK(s.vx == Approx(kMixRate * kMaxSpeed).epsilon(0));

  // Down on support cancels a charge: no jump follows.
  s = at(level, 10, 1);
  step(level, s, move::kJump);
  step(level, s, move::kDown);
  CHECK(s.spring == rules2018::kDownSpring);
  step(level, s, move::kNone);
  CHECK(s.y == 1.0f);
  CHECK(s.spring == 0.0f);

  // A charged spring also stops the horizontal push of running: vx only decays.
  s = at(level, 10, 1, 0.4f);
  step(level, s, move::kJump);
  CHECK(s.vx == Approx(0.4f * (1 - kMixRate)).epsilon(0));
}

TEST_CASE("coinrun2018: vx changes after the move, by 0.03 a step in the air",
          "[envs][coinrun][coinrun2018][physics]") {
  const Level level = empty_2018();
  // On the ground the first step right moves with the old vx (0) and then sets vx to 0.1.
  State s = at(level, 10, 1);
  step(level, s, move::kRight);
  CHECK(s.x == 10.0f);
  CHECK(s.vx == Approx(kMixRate * kMaxSpeed).epsilon(0));
  step(level, s, move::kRight);
  CHECK(s.x == Approx(10.1f).epsilon(0));
  // Below 0.1 it snaps to 0 on the ground.
  s = at(level, 10, 1, 0.11f);
  step(level, s, move::kNone);
  CHECK(s.vx == 0.0f);
  // In the air: vx = 0.97 vx + 0.03 dx, the push not scaled by max_speed; no snap to 0.
  s = at(level, 10, 30);
  step(level, s, move::kRight);
  const float push = kAirControl * kMixRate;  // 0.03
  CHECK(s.x == 10.0f);
  CHECK(s.vx == push);
  CHECK(push == Approx(0.03f));
  step(level, s, move::kLeft);
  CHECK(s.vx == (1 - push) * push - push);
}

TEST_CASE("coinrun2018: a step moves in 2 sub-steps, touching cells after each",
          "[envs][coinrun][coinrun2018][physics]") {
  Level level = empty_2018(12);
  // From x = 10.95 at 0.5 a step: the first half-step ends at 11.2 (cells 10-11 touched), the
  // second at 11.45 touching cells 11-12: the coin, in this step. One whole step would touch
  // cells 10-11 only.
  State s = at(level, 10.95f, 1, 0.5f);
  const StepOutcome out = step(level, s, move::kRight);
  CHECK(s.x == Approx(11.45f).epsilon(0));
  CHECK(out.reward == kCoinReward);
  CHECK(s.coin_taken);
  // A fall at max_jump moves 0.75 each half and snaps onto the floor in the second.
  s = at(level, 20, 2.3f, 0, -kMaxJump);
  step(level, s, move::kNone);
  CHECK(s.y == 1.0f);
  CHECK(s.vy == 0.0f);
  CHECK(s.supported);
  // A ceiling (row 3) stops a jump in its second half-step: the box's top at the ceiling, vy 0.
  Level roof = empty_2018();
  for (int x = 8; x < 14; ++x) roof.set_tile(x, 3, Tile::WallMid);
  s = at(roof, 10, 1);
  step(roof, s, move::kJump);
  step(roof, s, move::kNone);
  CHECK(s.y == 2.0f);
  CHECK(s.vy == 0.0f);
  // A wall stops the agent flush (x + 1 = the wall's column), zeroing vx.
  level.set_tile(15, 1, Tile::WallMid);
  s = at(level, 13.7f, 1, 0.5f);
  step(level, s, move::kRight);
  CHECK(s.x == 14.0f);
  CHECK(s.vx == Approx(kMixRate * kMaxSpeed).epsilon(0));  // then the push, after the move
}

TEST_CASE("coinrun2018: hazards are tested before the move, and the end comes a step late",
          "[envs][coinrun][coinrun2018][physics]") {
  Level level = empty_2018();
  level.add_saw(12, 1);
  // L1 distance 0.9 from the saw's corner before the move: killed in this step although the
  // move takes the agent away.
  State s = at(level, 11.1f, 1, -0.5f);
  StepOutcome out = step(level, s, move::kLeft);
  CHECK(out.done);
  CHECK(out.cause == EndCause::Saw);
  CHECK(s.x < 11.0f);
  // Moving in to 0.9 is not a kill in that step; the next step's test is.
  s = at(level, 10.6f, 1, 0.5f);
  out = step(level, s, move::kRight);
  CHECK_FALSE(out.done);
  CHECK(s.x == Approx(11.1f).epsilon(0));
  out = step(level, s, move::kLeft);
  CHECK(out.done);
  // L1 is a corner distance: one tile straight above the saw is exactly 1, not a kill.
  s = at(level, 12, 2);
  CHECK_FALSE(step(level, s, move::kNone).done);

  // Lava touched in a step ends the game, reported with the next step's done (reward 0).
  Level lava = empty_2018();
  lava.set_tile(20, 1, Tile::LavaTop);
  s = at(lava, 18.9f, 1, 0.5f);
  out = step(lava, s, move::kRight);
  CHECK_FALSE(out.done);
  CHECK(out.late_end);
  CHECK(out.cause == EndCause::Lava);
  out = step(lava, s, move::kLeft);
  CHECK(out.done);
  CHECK(out.cause == EndCause::Lava);
  CHECK(out.reward == 0.0f);
}

TEST_CASE("coinrun2018: walkers ease to 0.15 and turn at walls and ledges",
          "[envs][coinrun][coinrun2018][physics]") {
  Level level = empty_2018();
  for (int x = 20; x <= 25; ++x) level.set_tile(x, 5, Tile::WallTop);  // a floating platform
  level.add_enemy(22, 6, rules2018::kMonsterStartVx);
  level.set_tile(30, 1, Tile::WallMid);  // a wall on the floor
  level.add_enemy(28, 1, rules2018::kMonsterStartVx);
  State s = at(level, 2, 1);
  step(level, s, move::kNone);
  CHECK(s.enemies[0].vx == Approx(0.1f + 0.9f * 0.01f).epsilon(0));
  CHECK(s.enemies[0].x == Approx(22.109f).epsilon(0));
  step(level, s, move::kNone);
  CHECK(s.enemies[0].vx == kEnemySpeed);  // 0.1 + 0.9 * 0.109 is over 0.15: clipped
  float lo = 100, hi = 0, wall_hi = 0;
  bool turned_left = false, turned_right = false;
  for (int i = 0; i < 300; ++i) {
    step(level, s, move::kNone);
    lo = std::min(lo, s.enemies[0].x);
    hi = std::max(hi, s.enemies[0].x);
    wall_hi = std::max(wall_hi, s.enemies[1].x);
    turned_left = turned_left || s.enemies[0].vx < 0;
    turned_right = turned_right || (turned_left && s.enemies[0].vx > 0);
  }
  CHECK(turned_left);
  CHECK(turned_right);
  // The platform is columns 20-25; the walker's unit box turns once its right edge is past the
  // last column (it eases, so it overshoots by under a tile).
  CHECK(lo > 19.0f);
  CHECK(hi < 26.0f);
  CHECK(hi > 25.0f);
  // Against a wall the box stops short of it: look-right sees the wall's column from x > 28.
  CHECK(wall_hi < 29.2f);
}

TEST_CASE("coinrun2018 in the env: parameters, actions, the late end, state vectors",
          "[envs][coinrun][coinrun2018]") {
  using ilpo::envs::make_env;
  auto env = make_env("CoinRun",
                      {{"rules", "coinrun2018"}, {"resolution", "64"}, {"action_set", "original"}});
  auto& cr = dynamic_cast<CoinRunEnv&>(*env);
  CHECK(env->spec().num_actions == 7);
  CHECK(cr.level().rules == Rules::CoinRun2018);
  CHECK(cr.options().late_done);
  CHECK(cr.move_for_action(0) == move::kNone);
  CHECK(cr.move_for_action(4) == move::kJumpRight);
  CHECK(cr.action_for_move(move::kDown) == 6);
  CHECK_THROWS_WITH(make_env("CoinRun", {{"rules", "coinrun2018"}, {"action_set", "procgen"}}),
                    Catch::Contains("7 actions"));
  CHECK_THROWS_WITH(make_env("CoinRun", {{"rules", "coinrun2018"}, {"distribution_mode", "hard"}}),
                    Catch::Contains("high_difficulty"));
  CHECK_THROWS_WITH(make_env("CoinRun", {{"high_difficulty", "true"}}),
                    Catch::Contains("coinrun2018"));
  CHECK_THROWS_WITH(make_env("CoinRun", {{"done_timing", "late"}}), Catch::Contains("coinrun2018"));
  auto high = make_env("CoinRun", {{"rules", "coinrun2018"}, {"high_difficulty", "true"}});
  for (uint32_t seed = 0; seed < 20; ++seed) {
    ilpo::envs::Observation obs;
    dynamic_cast<CoinRunEnv&>(*high).reset_to_level(seed, obs);
    CHECK(dynamic_cast<CoinRunEnv&>(*high).level().difficulty == 3);
  }

  // Level 2 is one 3-wide section at height 2 with the coin at (8, 2): run to its wall, charge a
  // jump, release it with right, run on. The late end: reward in one step, done (reward 0) in
  // the next.
  std::vector<int> actions = {1, 1, 1, 1, 1, 1, 1, 1, 3};
  actions.resize(60, 1);
  for (const char* timing : {"late", "prompt"}) {
    auto e = make_env("CoinRun", {{"rules", "coinrun2018"},
                                  {"resolution", "64"},
                                  {"action_set", "original"},
                                  {"done_timing", timing}});
    auto& c = dynamic_cast<CoinRunEnv&>(*e);
    ilpo::envs::Observation obs;
    c.reset_to_level(2, obs);
    ilpo::envs::StepResult r;
    int reward_step = -1, done_step = -1;
    for (size_t t = 0; t < actions.size() && done_step < 0; ++t) {
      e->step(actions[t], r);
      if (r.reward > 0) reward_step = static_cast<int>(t);
      if (r.terminated) done_step = static_cast<int>(t);
      if (t == 2) {  // mid-episode: the state vector round trip is exact
        auto copy = e->clone();
        copy->set_state_vector(e->state_vector(), e->elapsed_steps());
        CHECK(dynamic_cast<CoinRunEnv&>(*copy).state() == c.state());
      }
    }
    INFO("done_timing " << timing);
    REQUIRE(reward_step >= 0);
    CHECK(done_step == reward_step + (std::string(timing) == "late" ? 1 : 0));
    CHECK(c.last_end_cause() == EndCause::Coin);
  }
}

TEST_CASE("coinrun2018 frames have the 2018 game's geometry",
          "[envs][coinrun][coinrun2018][render]") {
  Level level = empty_2018(13);
  const Renderer renderer(level, 64);
  const Palette p = palette_for(level.theme);
  std::vector<uint8_t> px(64 * 64 * 3);
  const auto colour = [&](int u, int v) {
    const uint8_t* c = &px[(static_cast<size_t>(v) * 64 + u) * 3];
    return Rgb{c[0], c[1], c[2]};
  };
  const auto is_agent = [&](int u, int v) {
    return colour(u, v) == p.agent || colour(u, v) == p.agent_eye;
  };
  State s = at(level, 10.1f, 1);
  renderer.render(level, s, false, px.data());
  // 5 pixels a tile: the box is 5 wide, centred at (31, 33) (to the pixel the camera rounds to).
  int left = 64, right = -1, bottom = -1;
  for (int u = 0; u < 64; ++u)
    if (is_agent(u, 33)) left = std::min(left, u), right = std::max(right, u);
  for (int v = 0; v < 64; ++v)
    if (is_agent(31, v)) bottom = std::max(bottom, v);
  CHECK(right - left + 1 == 5);
  CHECK(std::abs((left + right) / 2 - 31) <= 1);
  CHECK(std::abs(bottom - 35) <= 1);
  CHECK(colour(31, bottom + 1) != p.background);  // the floor, right under the box
  // The coin, 2 tiles to the right, is drawn until it is taken.
  const auto coin_pixels = [&] {
    int n = 0;
    for (int v = 0; v < 64; ++v)
      for (int u = 0; u < 64; ++u) n += colour(u, v) == p.coin ? 1 : 0;
    return n;
  };
  CHECK(coin_pixels() > 0);
  s.coin_taken = true;
  renderer.render(level, s, false, px.data());
  CHECK(coin_pixels() == 0);
}

TEST_CASE("level contents name pits, hazards and traps", "[envs][coinrun][coinrun2018]") {
  // The hard level of configs/paper/coinrun_original_cpu.yaml (its grid is in the fixture).
  const Level hard = generate_level_2018(2973, false);
  const LevelContents c = level_contents(hard);
  CHECK(c.difficulty == 3);
  CHECK(c.length == 22);
  CHECK(c.pit_widths == std::vector<int>{4});
  CHECK(c.lava_pits == 1);
  CHECK(c.trapped_pits == 1);  // the saw at (20, 6), past the pit
  CHECK(c.saws == 1);
  CHECK(c.walkers == 0);
  CHECK_THAT(describe_level(hard), Catch::Contains("section x 9-16: ground height 9 (+3), pit x "
                                                   "11-14 (width 4) holding lava 1 high"));
  // The easy one: one low step, nothing else.
  const LevelContents e = level_contents(generate_level_2018(2, false));
  CHECK(e.difficulty == 1);
  CHECK(e.pit_widths.empty());
  CHECK(e.saws + e.walkers + e.crates == 0);
  CHECK(e.highest_step == 1);
  // procgen's level 0, the configs' level before: difficulty 1, a 4-high step, one crate stack,
  // no hazard, in either mode.
  for (const auto mode : {DistributionMode::Easy, DistributionMode::Hard}) {
    const LevelContents p = level_contents(generate_level(0, mode));
    CHECK(p.difficulty == 1);
    CHECK(p.highest_step == 4);
    CHECK(p.saws + p.walkers == 0);
    CHECK(p.pit_widths.empty());
  }
}

TEST_CASE("coinrun2018 episodes are deterministic, clone and restore exactly",
          "[envs][coinrun][coinrun2018]") {
  using ilpo::envs::make_env;
  using ilpo::envs::Rng;
  using ilpo::envs::StepResult;
  auto env = make_env("CoinRun", {{"rules", "coinrun2018"}, {"resolution", "64"}});
  Rng actions(11);
  int ends = 0;
  for (uint64_t episode = 0; episode < 8; ++episode) {
    env->reset(episode);
    StepResult a, b;
    std::unique_ptr<ilpo::envs::Env> copy;
    int steps = 0;
    do {
      const int action = actions.uniform_int(env->spec().num_actions);
      env->step(action, a);
      if (copy) {
        copy->step(action, b);
        CHECK(a.observation.pixels == b.observation.pixels);
        CHECK(a.reward == b.reward);
        CHECK(a.terminated == b.terminated);
      }
      if (++steps == 30 && !a.terminated && !a.truncated) {
        copy = env->clone();
        auto restored = env->clone();
        restored->set_state_vector(env->state_vector(), env->elapsed_steps());
        CHECK(dynamic_cast<CoinRunEnv&>(*restored).state() ==
              dynamic_cast<CoinRunEnv&>(*env).state());
      }
    } while (!a.terminated && !a.truncated);
    ends += a.terminated ? 1 : 0;
  }
  CHECK(ends > 0);  // random actions meet hazards (or the coin) on some of these levels
}

TEST_CASE("coinrun2018 on one level plays the same episode from every reset seed",
          "[envs][coinrun][coinrun2018]") {
  // Why configs/paper/coinrun_original_cpu.yaml's greedy protocol runs one episode: with
  // num_levels 1 nothing but the actions changes an episode, so ten greedy episodes of a
  // deterministic policy would be ten copies of one.
  using ilpo::envs::make_env;
  for (const char* level : {"2", "2973"}) {
    INFO("level " << level);
    const ilpo::envs::EnvParams params = {{"rules", "coinrun2018"},
                                          {"action_set", "original"},
                                          {"resolution", "64"},
                                          {"num_levels", "1"},
                                          {"start_level", level}};
    auto first = make_env("CoinRun", params);
    ilpo::envs::Rng draws(5);
    std::vector<int> actions(300);
    for (int& a : actions) a = draws.uniform_int(first->spec().num_actions);
    const auto play = [&](ilpo::envs::Env& env, uint64_t seed) {
      std::vector<std::vector<uint8_t>> frames{env.reset(seed).pixels};
      ilpo::envs::StepResult r;
      for (int a : actions) {
        env.step(a, r);
        frames.push_back(r.observation.pixels);
        frames.back().push_back(static_cast<uint8_t>(r.reward + 1));
        if (r.terminated || r.truncated) break;
      }
      return frames;
    };
    const auto reference = play(*first, 0);
    for (uint64_t seed = 1; seed < 10; ++seed) {
      auto env = make_env("CoinRun", params);
      CHECK(play(*env, seed * 7919) == reference);
    }
  }
}

TEST_CASE("coinrun2018 frames show the 2018 game's five agent poses",
          "[envs][coinrun][coinrun2018][render]") {
  Level level = empty_2018(13);
  State s = at(level, 10.1f, 1);
  CHECK(pose_2018(s) == Pose2018::Stand);
  s.vx = 0.2f;
  s.time = 4;
  CHECK(pose_2018(s) == Pose2018::Walk1);
  s.time = 5;
  CHECK(pose_2018(s) == Pose2018::Walk2);
  s.time = 10;
  CHECK(pose_2018(s) == Pose2018::Walk1);
  s.spring = -0.01f;  // down held on support
  CHECK(pose_2018(s) == Pose2018::Duck);
  s.vy = 0.3f;  // in the air the jump pose wins
  CHECK(pose_2018(s) == Pose2018::Jump);

  // At one position every pose is its own frame at 64 x 64.
  const Renderer renderer(level, 64);
  std::vector<std::vector<uint8_t>> frames;
  for (const auto& [vx, vy, spring, time] : std::vector<std::array<float, 4>>{
           {0, 0, 0, 0}, {0.2f, 0, 0, 0}, {0.2f, 0, 0, 5}, {0, 0.3f, 0, 0}, {0, 0, 0.375f, 0}}) {
    State p = at(level, 10.1f, 1);
    p.vx = vx, p.vy = vy, p.spring = spring, p.time = static_cast<int32_t>(time);
    frames.emplace_back(64 * 64 * 3);
    renderer.render(level, p, false, frames.back().data());
  }
  for (size_t i = 0; i < frames.size(); ++i)
    for (size_t j = i + 1; j < frames.size(); ++j) {
      INFO("poses " << i << " and " << j);
      CHECK(frames[i] != frames[j]);
    }

  // In the env: holding jump crouches the agent, so its next frame is not doing nothing's.
  using ilpo::envs::make_env;
  auto env = make_env("CoinRun", {{"rules", "coinrun2018"},
                                  {"action_set", "original"},
                                  {"resolution", "64"},
                                  {"num_levels", "1"},
                                  {"start_level", "2"}});
  const auto next_frame = [&](int action) {
    env->reset(0);
    ilpo::envs::StepResult r;
    env->step(action, r);
    return r.observation.pixels;
  };
  CHECK(next_frame(3) != next_frame(0));  // jump charges: crouched
  CHECK(next_frame(3) == next_frame(6));  // down on the ground: crouched too
  CHECK(next_frame(1) != next_frame(0));
}
