#pragma once
/// The step of the original CoinRun (OpenAI, 2018; openai/coinrun, coinrun/coinrun.cpp, checked
/// at commits 0bae6ed and 0e22a7f), the game the ILPO paper ran: `rules: coinrun2018`.
///
/// Kept apart from procgen's step (coinrun_sim.cpp), whose rules descend from it but differ in
/// every part of the update, so that neither reads as a special case of the other; the State and
/// StepOutcome types, the level and the move codes are shared (coinrun_sim.h). Under these rules
/// positions are lower-left corners of unit boxes (the agent's and the walkers' alike), as in the
/// 2018 game, so that its float arithmetic is reproduced operation for operation.
///
/// One step, in the 2018 game's order:
///  1. walkers move (easing towards +-0.15 by a mix of 0.1, turning at walls and at ledges);
///     every monster, walkers and saws, kills when the L1 distance between its corner and the
///     agent's is under 1, tested against the agent's position from before its move;
///  2. `done` is what the game had decided by then (a kill in 1, or the coin or lava touched in the
///     previous step);
///  3. the agent moves: a jump charged on support while jump is held (the "spring", max_jump / 4
///     a step, no horizontal push meanwhile) fires as vy = max_jump on the first step with vy 0
///     and no vertical input, without gravity that step; otherwise gravity. Then 2 sub-steps of
///     half the velocity, each snapping to the grid (crates are one-way platforms unless down is
///     held), touching lava or the coin in the 2x2 cells at the box's corner; then vx is updated
///     (on support: *0.8, plus 0.1 * dx when no spring is charged, and 0 under 0.1; in the air:
///     *0.97 plus 0.03 * dx).
/// So the coin's reward comes in the step that takes it and its `done` one step later
/// (StepOutcome::late_end marks the step that ended the game).

#include "envs/coinrun/coinrun_level.h"
#include "envs/coinrun/coinrun_sim.h"

namespace ilpo::envs::coinrun::rules2018 {

constexpr int kSubSteps = 2;
constexpr float kMonsterMixRate = 0.1f;
constexpr float kMonsterStartVx = 0.01f;  ///< a walker's first velocity: it starts to the right
constexpr float kDownSpring = -0.01f;     ///< the spring while down is held on support

/// The agent at the spawn, (1, 1), at rest; walkers at their cells.
State initial_state(const Level& level);

/// One step of the 2018 game under procgen move code `move_code` (its 7 actions are moves 1, 3,
/// 4, 5, 2, 7 and 8; the down-left and down-right moves, 0 and 6, are not in its action table).
StepOutcome step(const Level& level, State& state, int move_code);

}  // namespace ilpo::envs::coinrun::rules2018
