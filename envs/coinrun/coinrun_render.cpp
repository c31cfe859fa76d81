#include "envs/coinrun/coinrun_render.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

namespace ilpo::envs::coinrun {

namespace {

/// Tiles drawn around the grid (as wall), enough for any camera position inside the walls: the
/// agent's centre stays in [1.5, 62.5] and the camera sees 6.5 tiles either side.
constexpr int kMargin = 6;
/// Rows above the highest solid cell that a camera can see: a jump (6.4 tiles) from on top of it,
/// the agent's height, half a view, and one for rounding.
constexpr int kHeadroom = 16;
constexpr int kShift = 4;  ///< fixed-point bits for OpenCV's sub-pixel circles
constexpr float kOne = 1 << kShift;

cv::Scalar colour(Rgb c) {
  return cv::Scalar(c.r, c.g, c.b);
}

/// procgen's to_shade: a grey level from a fraction in [0, 1].
uint8_t to_shade(float f) {
  return static_cast<uint8_t>(std::clamp(int(f * 255), 0, 255));
}

/// A filled rectangle [x0, x1) x [y0, y1), clipped: one row written pixel by pixel, the others
/// copied from it (much cheaper than cv::rectangle for the many small rectangles drawn here).
void fill_rect(cv::Mat& m, int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, m.cols), y1 = std::min(y1, m.rows);
  if (x1 <= x0 || y1 <= y0) return;
  uint8_t* first = m.ptr<uint8_t>(y0) + 3 * x0;
  for (int x = 0; x < x1 - x0; ++x) {
    first[3 * x] = c.r;
    first[3 * x + 1] = c.g;
    first[3 * x + 2] = c.b;
  }
  const size_t bytes = static_cast<size_t>(x1 - x0) * 3;
  for (int y = y0 + 1; y < y1; ++y) std::memcpy(m.ptr<uint8_t>(y) + 3 * x0, first, bytes);
}

void disc(cv::Mat& m, float cx, float cy, float r, Rgb c) {
  cv::circle(m, cv::Point(int(cx * kOne), int(cy * kOne)), std::max(1, int(r * kOne)), colour(c),
             -1, cv::LINE_8, kShift);
}

constexpr Rgb kBackgrounds[kNumBackgrounds] = {{125, 190, 235}, {240, 205, 165}, {180, 225, 185},
                                               {200, 190, 235}, {245, 235, 185}, {165, 180, 200}};
constexpr Rgb kWalls[kNumWallThemes][2] = {
    {{140, 95, 60}, {180, 130, 85}},     // dirt
    {{140, 95, 60}, {90, 170, 60}},      // grass
    {{115, 105, 140}, {175, 155, 205}},  // planet
    {{210, 180, 115}, {240, 215, 155}},  // sand
    {{150, 170, 190}, {245, 250, 255}},  // snow
    {{115, 115, 115}, {165, 165, 165}},  // stone
};
constexpr Rgb kAgents[kNumAgentThemes] = {
    {235, 205, 165}, {60, 120, 230}, {60, 190, 90}, {240, 120, 180}, {250, 220, 60}};
constexpr Rgb kEnemies[kNumEnemyThemes] = {{100, 200, 80}, {150, 80, 200}, {60, 140, 230},
                                           {60, 200, 120}, {0, 160, 160},  {200, 150, 80},
                                           {220, 50, 50},  {80, 200, 80},  {240, 130, 170}};

}  // namespace

Palette palette_for(const LevelTheme& theme) {
  Palette p;
  p.background = kBackgrounds[theme.background];
  p.wall = kWalls[theme.wall][0];
  p.wall_top = kWalls[theme.wall][1];
  p.lava = {235, 80, 20};
  p.lava_top = {255, 170, 40};
  p.crate = {185, 125, 60};
  p.crate_edge = {110, 70, 30};
  p.saw = {150, 150, 165};
  p.saw_hub = {50, 50, 60};
  p.coin = {255, 210, 0};
  p.coin_edge = {190, 135, 0};
  p.agent = kAgents[theme.agent];
  p.agent_eye = {25, 25, 25};
  for (int i = 0; i < kNumEnemyThemes; ++i) p.enemies[i] = kEnemies[i];
  return p;
}

int Renderer::px_x(float world_x) const {
  return static_cast<int>(std::lround((world_x + kMargin) * unit_));
}
int Renderer::px_y(float world_y) const {
  return static_cast<int>(std::lround((static_cast<float>(cache_top_) - world_y) * unit_));
}

Renderer::Renderer(const Level& level, int resolution)
    : resolution_(resolution),
      level_seed_(level.seed),
      rules_(level.rules),
      mode_(level.mode),
      unit_(static_cast<float>(resolution) /
            (level.rules == Rules::CoinRun2018 ? kVisibleTiles2018 : kVisibleTiles)),
      palette_(palette_for(level.theme)) {
  // The cache spans the grid plus the margin across, and from the margin below the floor up to
  // what a camera can see above the highest cell the agent can stand on (left of the coin; the
  // solid block right of it only needs drawing as high as a camera looks).
  int highest = 0;
  for (int j = 0; j < kWorldHeight - 1; ++j)
    for (int i = 1; i <= std::min(level.coin.x, kWorldWidth - 2); ++i)
      if (level.tile(i, j) != Tile::Space || level.object(i, j)) highest = std::max(highest, j);
  cache_top_ = std::min(kWorldHeight + kMargin, highest + 1 + kHeadroom);
  cache_w_ = px_x(kWorldWidth + kMargin);
  cache_h_ = px_y(-kMargin);
  cache_.resize(static_cast<size_t>(cache_w_) * cache_h_ * 3);
  cv::Mat m(cache_h_, cache_w_, CV_8UC3, cache_.data());
  fill_rect(m, 0, 0, cache_w_, cache_h_, palette_.background);
  const Palette& p = palette_;
  const int strip = std::max(1, static_cast<int>(std::lround(0.3f * unit_)));

  // Ground and lava in horizontal runs of one tile type. Outside the grid procgen reads wall;
  // the 2018 game draws nothing there (its background shows).
  const auto drawn = [&](int i, int j) {
    const bool outside = i < 0 || j < 0 || i >= kWorldWidth || j >= kWorldHeight;
    return outside && rules_ == Rules::CoinRun2018 ? Tile::Space : level.tile(i, j);
  };
  for (int j = -kMargin; j < cache_top_; ++j) {
    const int y0 = px_y(static_cast<float>(j + 1)), y1 = px_y(static_cast<float>(j));
    int i = -kMargin;
    while (i < kWorldWidth + kMargin) {
      const Tile t = drawn(i, j);
      int end = i + 1;
      while (end < kWorldWidth + kMargin && drawn(end, j) == t) ++end;
      const int x0 = px_x(static_cast<float>(i)), x1 = px_x(static_cast<float>(end));
      if (is_wall(t)) {
        fill_rect(m, x0, y0, x1, y1, p.wall);
        if (t == Tile::WallTop) fill_rect(m, x0, y0, x1, std::min(y1, y0 + strip), p.wall_top);
      } else if (is_lava(t)) {
        fill_rect(m, x0, y0, x1, y1, p.lava);
        if (t == Tile::LavaTop) fill_rect(m, x0, y0, x1, std::min(y1, y0 + strip), p.lava_top);
      }
      i = end;
    }
  }
  const int edge = std::max(1, static_cast<int>(std::lround(unit_ / 8)));
  for (const Cell& c : level.crates) {
    const int x0 = px_x(static_cast<float>(c.x)), x1 = px_x(static_cast<float>(c.x + 1));
    const int y0 = px_y(static_cast<float>(c.y + 1)), y1 = px_y(static_cast<float>(c.y));
    fill_rect(m, x0, y0, x1, y1, p.crate_edge);
    fill_rect(m, x0 + edge, y0 + edge, x1 - edge, y1 - edge, p.crate);
  }
  const auto centre_x = [&](int cx) { return (cx + 0.5f + kMargin) * unit_; };
  const auto centre_y = [&](int cy) {
    return (static_cast<float>(cache_top_) - cy - 0.5f) * unit_;
  };
  for (const Cell& c : level.saws) {
    disc(m, centre_x(c.x), centre_y(c.y), 0.47f * unit_, p.saw);
    disc(m, centre_x(c.x), centre_y(c.y), 0.17f * unit_, p.saw_hub);
  }
  if (rules_ == Rules::CoinRun2018) return;  // the coin can be taken: drawn with each frame
  disc(m, centre_x(level.coin.x), centre_y(level.coin.y), 0.4f * unit_, p.coin_edge);
  disc(m, centre_x(level.coin.x), centre_y(level.coin.y), 0.28f * unit_, p.coin);
}

Pose2018 pose_2018(const State& s) {
  if (s.vy != 0) return Pose2018::Jump;
  if (s.spring != 0) return Pose2018::Duck;
  if (s.vx == 0) return Pose2018::Stand;
  return s.time / 5 % 2 == 0 ? Pose2018::Walk1 : Pose2018::Walk2;
}

void Renderer::render(const Level& level, const State& s, bool paint_velocity, uint8_t* rgb) const {
  const int res = resolution_;
  const bool rules2018 = rules_ == Rules::CoinRun2018;
  const float half = (rules2018 ? kVisibleTiles2018 : kVisibleTiles) / 2;
  int ox = px_x(s.x - half), oy = px_y(s.y + half);
  if (rules2018) {  // the agent box's centre at pixel (res / 2 - 1, res / 2 + 1)
    ox = static_cast<int>(std::lround((s.x + 0.5f + kMargin) * unit_)) - (res / 2 - 1);
    oy = static_cast<int>(std::lround((static_cast<float>(cache_top_) - s.y - 0.5f) * unit_)) -
         (res / 2 + 1);
  }

  // The camera's window of the cached static level. Rows above the cache can only be open sky;
  // columns outside it (never reached while the walls hold the agent) read as wall.
  const int row_bytes = res * 3;
  const int cx0 = std::max(0, ox), cx1 = std::min(cache_w_, ox + res);
  for (int v = 0; v < res; ++v) {
    uint8_t* dst = rgb + static_cast<size_t>(v) * row_bytes;
    const int row = oy + v;
    const bool inside = row >= 0 && row < cache_h_;
    if (!inside || cx0 != ox || cx1 != ox + res) {
      const Rgb fill =
          row < 0 || rules_ == Rules::CoinRun2018 ? palette_.background : palette_.wall;
      for (int u = 0; u < res; ++u) {
        dst[3 * u] = fill.r;
        dst[3 * u + 1] = fill.g;
        dst[3 * u + 2] = fill.b;
      }
      if (!inside || cx1 <= cx0) continue;
    }
    std::memcpy(dst + 3 * (cx0 - ox),
                cache_.data() + (static_cast<size_t>(row) * cache_w_ + cx0) * 3,
                static_cast<size_t>(cx1 - cx0) * 3);
  }

  cv::Mat out(res, res, CV_8UC3, rgb);
  const auto sx = [&](float wx) { return (wx + kMargin) * unit_ - static_cast<float>(ox); };
  const auto sy = [&](float wy) {
    return (static_cast<float>(cache_top_) - wy) * unit_ - static_cast<float>(oy);
  };
  const auto ix = [&](float wx) { return static_cast<int>(std::lround(sx(wx))); };
  const auto iy = [&](float wy) { return static_cast<int>(std::lround(sy(wy))); };

  // Under coinrun2018 rules positions are unit boxes' corners: their centres are half a tile on.
  const float to_centre = rules2018 ? 0.5f : 0.0f;
  if (rules2018 && !s.coin_taken) {
    const float cx = static_cast<float>(level.coin.x) + 0.5f;
    const float cy = static_cast<float>(level.coin.y) + 0.5f;
    disc(out, sx(cx), sy(cy), 0.4f * unit_, palette_.coin_edge);
    disc(out, sx(cx), sy(cy), 0.28f * unit_, palette_.coin);
  }
  for (int i = 0; i < s.num_enemies; ++i) {
    const float ex = s.enemies[i].x + to_centre, ey = level.enemies[i].y + to_centre;
    if (std::fabs(ex - s.x) > half + 1 || std::fabs(ey - s.y) > half + 1) continue;
    const Rgb body = palette_.enemies[level.enemies[i].theme];
    disc(out, sx(ex), sy(ey - 0.05f), 0.45f * unit_, body);
    const float eye_x = ex + (s.enemies[i].vx > 0 ? 0.2f : -0.2f);
    disc(out, sx(eye_x), sy(ey + 0.1f), 0.1f * unit_, palette_.agent_eye);
  }

  if (rules2018) {
    // The body is the collision box [x, x + 1] x [y, y + 1]; the head sits on it, inside the
    // tile above, where the upper half of the 2018 game's 1 x 2 sprite is. Each pose changes
    // the outline by at least a pixel at 64 x 64 (5 pixels a tile).
    const int line = std::max(1, static_cast<int>(std::lround(unit_ / 10)));
    const auto outlined = [&](float x0, float y0, float x1, float y1) {
      fill_rect(out, ix(x0), iy(y1), ix(x1), iy(y0), palette_.agent_eye);
      fill_rect(out, ix(x0) + line, iy(y1) + line, ix(x1) - line, iy(y0) - line, palette_.agent);
    };
    // A dark mark at least one pixel wide and tall: legs, or the gap between them.
    const auto mark = [&](float x0, float y0, float x1, float y1) {
      fill_rect(out, ix(x0), iy(y1), std::max(ix(x0) + 1, ix(x1)), std::max(iy(y1) + 1, iy(y0)),
                palette_.agent_eye);
    };
    const Pose2018 pose = pose_2018(s);
    const float body_top = pose == Pose2018::Duck ? 0.6f : 1.0f;  // crouched: the head sinks
    outlined(s.x, s.y, s.x + 1, s.y + body_top);
    outlined(s.x + 0.2f, s.y + body_top, s.x + 0.8f, s.y + body_top + 0.6f);
    const float eye_x0 = s.facing_right ? s.x + 0.5f : s.x + 0.3f;
    const float eye_y = s.y + body_top + 0.45f;
    fill_rect(out, ix(eye_x0), iy(eye_y), std::max(ix(eye_x0) + 1, ix(eye_x0 + 0.2f)),
              std::max(iy(eye_y) + 1, iy(eye_y - 0.2f)), palette_.agent_eye);
    switch (pose) {
      case Pose2018::Walk1:  // a stride: the gap between the legs on one side, then the other
        mark(s.x + 0.2f, s.y, s.x + 0.4f, s.y + 0.4f);
        break;
      case Pose2018::Walk2:
        mark(s.x + 0.6f, s.y, s.x + 0.8f, s.y + 0.4f);
        break;
      case Pose2018::Jump:  // arms up, beside the head
        outlined(s.x - 0.2f, s.y + 0.8f, s.x + 0.2f, s.y + 1.4f);
        outlined(s.x + 0.8f, s.y + 0.8f, s.x + 1.2f, s.y + 1.4f);
        break;
      case Pose2018::Stand:
      case Pose2018::Duck:
        break;
    }
  } else {
    // The agent: its collision box, outlined, with an eye on the side it faces.
    const int ax0 = ix(s.x - kAgentRx), ay0 = iy(s.y + kAgentRy);
    const int ax1 = ix(s.x + kAgentRx), ay1 = iy(s.y - kAgentRy);
    const int line = std::max(1, static_cast<int>(std::lround(unit_ / 10)));
    fill_rect(out, ax0, ay0, ax1, ay1, palette_.agent_eye);
    fill_rect(out, ax0 + line, ay0 + line, ax1 - line, ay1 - line, palette_.agent);
    const float eye_x0 = s.facing_right ? s.x + 0.05f : s.x - 0.4f;
    fill_rect(out, ix(eye_x0), iy(s.y + 0.35f), std::max(ix(eye_x0) + 1, ix(eye_x0 + 0.35f)),
              std::max(iy(s.y + 0.35f) + 1, iy(s.y + 0.15f)), palette_.agent_eye);
  }

  if (paint_velocity) {
    const int d = static_cast<int>(std::lround(0.2f * static_cast<float>(res)));
    const uint8_t g1 = to_shade(0.5f * s.vx / kMaxSpeed + 0.5f);
    const uint8_t g2 = to_shade(0.5f * s.vy / kMaxJump + 0.5f);
    fill_rect(out, 0, 0, d, d, {g1, g1, g1});
    fill_rect(out, d, 0, 2 * d, d, {g2, g2, g2});
  }
}

}  // namespace ilpo::envs::coinrun
