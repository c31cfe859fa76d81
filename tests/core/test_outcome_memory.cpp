// Step 2's outcome memory: which action it takes from what it has seen where.
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "ilpo/methods/ilpo/outcome_memory.h"

using ilpo::methods::OutcomeMemory;

namespace {

// Three actions, 2-D embeddings, states within squared distance 0.5 are the same, a cost of 1
// or less is good enough.
OutcomeMemory small_memory() {
  return OutcomeMemory(3, 2, 0.5, 1.0);
}

const float kHere[2] = {0.0f, 0.0f};
const float kNearby[2] = {0.5f, 0.4f};  // squared distance 0.41 from kHere
const float kElsewhere[2] = {3.0f, 0.0f};

}  // namespace

TEST_CASE("with nothing remembered nearby the parametric policy decides", "[ilpo][memory]") {
  OutcomeMemory m = small_memory();
  const float scores[3] = {0.1f, 0.7f, 0.2f};
  CHECK(m.choose(kHere, scores) == 1);
  m.add(kElsewhere, 0, 0.0f);  // a perfect fit, but at another state
  CHECK(m.choose(kHere, scores) == 1);
  CHECK(m.choose(kElsewhere, scores) == 0);
}

TEST_CASE("a known action that fitted well enough is taken over the parametric choice",
          "[ilpo][memory]") {
  OutcomeMemory m = small_memory();
  const float scores[3] = {0.1f, 0.7f, 0.2f};
  m.add(kNearby, 2, 0.9f);
  CHECK(m.choose(kHere, scores) == 2);
  // The threshold is inclusive: a cost equal to good_cost fits.
  CHECK(m.fits(1.0));
  CHECK_FALSE(m.fits(1.01));
  m.add(kElsewhere, 0, 1.0f);
  m.add(kElsewhere, 1, 1.5f);
  CHECK(m.fitting_rows() == 2);
}

TEST_CASE("where every known action fitted badly the best-ranked untried one is tried",
          "[ilpo][memory]") {
  OutcomeMemory m = small_memory();
  const float scores[3] = {0.1f, 0.7f, 0.2f};
  m.add(kHere, 1, 3.0f);  // the parametric favourite fitted badly
  CHECK(m.choose(kHere, scores) == 2);
  m.add(kHere, 2, 2.0f);
  CHECK(m.choose(kHere, scores) == 0);
  // Every action tried and none good enough: the best of them.
  m.add(kHere, 0, 2.5f);
  CHECK(m.choose(kHere, scores) == 2);
}

TEST_CASE("an action's repeated outcomes are averaged", "[ilpo][memory]") {
  OutcomeMemory m = small_memory();
  const float scores[3] = {0.0f, 0.0f, 1.0f};
  m.add(kHere, 0, 0.5f);
  m.add(kHere, 1, 0.8f);
  CHECK(m.choose(kHere, scores) == 0);
  m.add(kNearby, 0, 1.5f);  // action 0 now averages 1.0, action 1 0.8
  CHECK(m.choose(kHere, scores) == 1);
  CHECK(m.size() == 3);
}

TEST_CASE("an action counts as tried only within the radius", "[ilpo][memory]") {
  OutcomeMemory m = small_memory();
  CHECK(m.has_untried(kHere));
  m.add(kHere, 0, 5.0f);
  m.add(kNearby, 1, 0.2f);
  m.add(kElsewhere, 2, 5.0f);  // too far from kHere to count there
  CHECK(m.has_untried(kHere));
  m.add(kNearby, 2, 5.0f);
  CHECK_FALSE(m.has_untried(kHere));
  CHECK(m.has_untried(kElsewhere));
}

TEST_CASE("the memory rejects actions it does not have and bad thresholds", "[ilpo][memory]") {
  OutcomeMemory m = small_memory();
  CHECK_THROWS_AS(m.add(kHere, 3, 0.0f), std::out_of_range);
  CHECK_THROWS_AS(m.add(kHere, -1, 0.0f), std::out_of_range);
  CHECK(m.size() == 0);
  CHECK_THROWS_AS(OutcomeMemory(3, 2, -1.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(OutcomeMemory(0, 2, 0.5, 1.0), std::invalid_argument);
}
