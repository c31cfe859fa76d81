// CoinRun rendering: frame shape at 64 and 128, content, the following camera, the velocity
// block.
#include <catch2/catch.hpp>

#include <ostream>
#include <set>

#include "envs/coinrun/coinrun_render.h"

using namespace ilpo::envs::coinrun;

namespace ilpo::envs::coinrun {
std::ostream& operator<<(std::ostream& out, Rgb c) {
  return out << "rgb(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ")";
}
}  // namespace ilpo::envs::coinrun

namespace {

std::vector<uint8_t> frame(const Level& level, const State& s, int res, bool velocity = true) {
  std::vector<uint8_t> rgb(static_cast<size_t>(res) * res * 3, 0);
  Renderer(level, res).render(level, s, velocity, rgb.data());
  return rgb;
}

Rgb pixel(const std::vector<uint8_t>& rgb, int res, int u, int v) {
  REQUIRE((u >= 0 && u < res && v >= 0 && v < res));
  const size_t i = (static_cast<size_t>(v) * res + u) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

size_t distinct_colours(const std::vector<uint8_t>& rgb) {
  std::set<uint32_t> colours;
  for (size_t i = 0; i < rgb.size(); i += 3)
    colours.insert(rgb[i] << 16 | rgb[i + 1] << 8 | rgb[i + 2]);
  return colours.size();
}

}  // namespace

TEST_CASE("frames have the stated shape, are not blank, and follow the agent",
          "[envs][coinrun][render]") {
  const int res = GENERATE(64, 128);
  INFO("resolution " << res);
  const Level level = generate_level(3, DistributionMode::Hard);
  State s = initial_state(level);
  const std::vector<uint8_t> first = frame(level, s, res);
  REQUIRE(first.size() == static_cast<size_t>(res * res * 3));
  CHECK(distinct_colours(first) >= 4);  // background, ground, agent, velocity block at least
  // The camera centres the agent: the centre pixel has the agent's colour.
  const Palette palette = palette_for(level.theme);
  CHECK(pixel(first, res, res / 2, res / 2 + res / 52) == palette.agent);

  // Moving changes the frame; the agent stays in the centre.
  for (int t = 0; t < 8; ++t) step(level, s, move::kRight);
  const std::vector<uint8_t> moved = frame(level, s, res);
  CHECK(moved != first);
  CHECK(pixel(moved, res, res / 2, res / 2 + res / 52) == palette.agent);
  // Rendering is a pure function of level and state.
  CHECK(frame(level, s, res) == moved);
}

TEST_CASE("the velocity block paints vx and vy as grey levels", "[envs][coinrun][render]") {
  const int res = GENERATE(64, 128);
  const Level level = empty_level();
  State s = initial_state(level);
  s.x = 30.5f;  // open sky above and to the left
  std::vector<uint8_t> rgb = frame(level, s, res);
  const int d = static_cast<int>(0.2 * res + 0.5);
  CHECK(pixel(rgb, res, 1, 1) == Rgb{127, 127, 127});
  CHECK(pixel(rgb, res, d + 1, 1) == Rgb{127, 127, 127});
  CHECK(pixel(rgb, res, 2 * d + 1, 1) == palette_for(level.theme).background);
  s.vx = kMaxSpeed;
  s.vy = -kMaxJump;
  rgb = frame(level, s, res);
  CHECK(pixel(rgb, res, d - 1, d - 1) == Rgb{255, 255, 255});
  CHECK(pixel(rgb, res, d + 1, d - 1) == Rgb{0, 0, 0});
  // Off: the corner shows the world instead.
  rgb = frame(level, s, res, /*velocity=*/false);
  CHECK(pixel(rgb, res, 1, 1) == palette_for(level.theme).background);
}

TEST_CASE("static level features and enemies are drawn", "[envs][coinrun][render]") {
  Level level = empty_level();
  level.add_crate(3, 1);
  level.add_saw(4, 1);
  level.set_tile(5, 1, Tile::LavaTop);
  const Palette p = palette_for(level.theme);
  State s = initial_state(level);
  const int res = 128;
  const std::vector<uint8_t> base = frame(level, s, res, false);
  const float unit = res / Renderer::kVisibleTiles;
  // Centre of world cell (cx, cy) on screen, with the camera on the agent at (1.5, 1.5787).
  const auto at = [&](float wx, float wy) {
    return pixel(base, res, static_cast<int>(res / 2 + (wx - s.x) * unit),
                 static_cast<int>(res / 2 - (wy - s.y) * unit));
  };
  CHECK(at(3.5f, 1.5f) == p.crate);
  CHECK(at(4.5f, 1.5f) == p.saw_hub);
  CHECK(at(5.5f, 1.2f) == p.lava);
  CHECK(at(6.5f, 0.3f) == p.wall);
  CHECK(at(-2.5f, 3.0f) == p.wall);  // outside the grid reads as wall
  CHECK(at(7.0f, 5.5f) == p.background);

  level.add_enemy(6.5f, 3.5f, kEnemySpeed);
  s = initial_state(level);
  const std::vector<uint8_t> with_enemy = frame(level, s, res, false);
  CHECK(with_enemy != base);
  CHECK(pixel(with_enemy, res, static_cast<int>(res / 2 + 5 * unit),
              static_cast<int>(res / 2 - (3.2f - s.y) * unit)) == p.enemies[0]);
}
