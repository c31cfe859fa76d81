// CoinRun level generation: a pure function of the seed, with the structure coinrun.md
// describes (framed world, sections within the jump's reach, the coin at the end).
#include <catch2/catch.hpp>

#include <set>

#include "envs/coinrun/coinrun_level.h"

using namespace ilpo::envs::coinrun;

namespace {

bool same_level(const Level& a, const Level& b) {
  if (a.tiles != b.tiles || a.objects != b.objects || a.enemies.size() != b.enemies.size())
    return false;
  for (size_t i = 0; i < a.enemies.size(); ++i)
    if (a.enemies[i].x != b.enemies[i].x || a.enemies[i].y != b.enemies[i].y ||
        a.enemies[i].vx != b.enemies[i].vx)
      return false;
  return a.coin.x == b.coin.x && a.coin.y == b.coin.y;
}

uint64_t fingerprint(const Level& level) {
  uint64_t h = 1469598103934665603ULL;
  for (Tile t : level.tiles) h = (h ^ static_cast<uint64_t>(t)) * 1099511628211ULL;
  for (uint8_t o : level.objects) h = (h ^ o) * 1099511628211ULL;
  return h;
}

/// Height of the ground surface in column x (the first non-wall row from the bottom).
int surface(const Level& level, int x) {
  int y = 0;
  while (y < kWorldHeight && is_wall(level.tile(x, y))) ++y;
  return y;
}

}  // namespace

TEST_CASE("level generation is deterministic per seed and differs across seeds",
          "[envs][coinrun][level]") {
  for (const auto mode : {DistributionMode::Easy, DistributionMode::Hard}) {
    std::set<uint64_t> distinct;
    for (uint32_t seed = 0; seed < 200; ++seed) {
      const Level a = generate_level(seed, mode);
      const Level b = generate_level(seed, mode);
      REQUIRE(same_level(a, b));
      distinct.insert(fingerprint(a));
    }
    // A third of the levels have difficulty 1: a single short section, so some repeat (as in
    // procgen).
    INFO("distinct levels among 200 seeds: " << distinct.size());
    CHECK(distinct.size() >= 150);
  }
  CHECK(!same_level(generate_level(1, DistributionMode::Easy),
                    generate_level(2, DistributionMode::Easy)));
}

TEST_CASE("generated levels have coinrun's structure", "[envs][coinrun][level]") {
  const auto mode = GENERATE(DistributionMode::Easy, DistributionMode::Hard);
  int pits = 0, lava = 0, saws = 0, enemies = 0, crates = 0;
  for (uint32_t seed = 0; seed < 1000; ++seed) {
    const Level level = generate_level(seed, mode);
    INFO("seed " << seed);
    // Walls frame the world.
    for (int i = 0; i < kWorldWidth; ++i) {
      REQUIRE(is_wall(level.tile(i, 0)));
      REQUIRE(is_wall(level.tile(i, kWorldHeight - 1)));
      REQUIRE(is_wall(level.tile(0, i)));
      REQUIRE(is_wall(level.tile(kWorldWidth - 1, i)));
    }
    // The start is free; the coin stands on ground with wall everywhere to its right.
    REQUIRE(level.tile(1, 1) == Tile::Space);
    REQUIRE(level.tile(level.coin.x, level.coin.y) == Tile::Coin);
    REQUIRE(surface(level, level.coin.x) == level.coin.y);
    for (int x = level.coin.x + 1; x < kWorldWidth; ++x) REQUIRE(surface(level, x) == kWorldHeight);
    REQUIRE(level.difficulty >= 1);
    REQUIRE(level.difficulty <= 3);
    REQUIRE(level.num_sections <= 2 * level.difficulty - 1);
    // Every step up between ground columns is within the jump's reach (max_dy); pit floors
    // (surface 1) are jumped over, not climbed out of.
    int prev = 1;
    for (int x = 5; x <= level.coin.x; ++x) {
      const int h = surface(level, x);
      if (h <= 1) continue;
      REQUIRE(h - prev <= kMaxDy);
      prev = h;
    }
    for (const Cell& c : level.saws) pits += c.y == 1 ? 1 : 0;
    // Crates sit on ground or on crates; saws and walking enemies sit on ground.
    for (const Cell& c : level.crates)
      REQUIRE((is_wall(level.tile(c.x, c.y - 1)) || (level.object(c.x, c.y - 1) & kCrateBit)));
    for (const Cell& c : level.saws) REQUIRE(is_wall(level.tile(c.x, c.y - 1)));
    for (const EnemySpawn& e : level.enemies) {
      REQUIRE(is_wall(level.tile(static_cast<int>(e.x), static_cast<int>(e.y) - 1)));
      REQUIRE(std::fabs(e.vx) == Approx(0.15f));
      // Easy mode has no walking enemies on flat ground: only pit floors (y = 1) hold them.
      if (mode == DistributionMode::Easy) REQUIRE(e.y == 1.5f);
    }
    if (mode == DistributionMode::Easy) {
      REQUIRE(level.theme.wall == 0);
      REQUIRE(level.theme.agent == 0);
      REQUIRE(level.theme.background == 0);
    }
    for (Tile t : level.tiles) lava += is_lava(t) ? 1 : 0;
    saws += static_cast<int>(level.saws.size());
    enemies += static_cast<int>(level.enemies.size());
    crates += static_cast<int>(level.crates.size());
  }
  // Every feature turns up across 1000 levels.
  CHECK(pits > 20);  // saws on pit floors
  CHECK(lava > 0);
  CHECK(saws > 100);
  CHECK(enemies > 20);
  CHECK(crates > 500);
}

TEST_CASE("hard mode draws themes and flat-ground enemies", "[envs][coinrun][level]") {
  std::set<int> walls, agents;
  int flat_enemies = 0;
  for (uint32_t seed = 0; seed < 300; ++seed) {
    const Level level = generate_level(seed, DistributionMode::Hard);
    walls.insert(level.theme.wall);
    agents.insert(level.theme.agent);
    for (const EnemySpawn& e : level.enemies) flat_enemies += e.y > 1.5f ? 1 : 0;
  }
  CHECK(walls.size() == kNumWallThemes);
  CHECK(agents.size() == kNumAgentThemes);
  CHECK(flat_enemies > 20);
}
