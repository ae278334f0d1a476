#pragma once
// The agent protocol of haptic exploration (`tabletop score CONFIG --agent CMD`,
// docs/external-methods.md#haptic-exploration): each trial starts the agent, tells it the
// episode, and asks it for a plan, the cells to measure in order, whenever the built-in
// strategies would plan: at the start and after each contact or finished plan. A plan is
// checked here (every cell in the grid, a 4-neighbour of the one before, traversable); the
// finger follows it as it follows a built-in plan.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "haptic_exploration/methods.hpp"
#include "tabletop/explore/coverage.hpp"
#include "tabletop/harness/agent_process.hpp"

namespace tabletop::studies::haptic_exploration {

/// What the episode message says: the trial's key, the grid, the budget, the arm's start cell
/// and the seed an agent may draw its random numbers from (the built-in roadmap's).
struct EpisodeInfo {
  std::string trial;  // the trial's key without the strategy: "scene=0+model=gp+kernel=SE"
  std::string model, kernel;
  int cols = 0, rows = 0, budget = 0;
  std::size_t start = 0;
  std::uint64_t seed = 0;
};

/// The state a plan is asked from.
struct PlanState {
  int plan = 0, step = 0;  // plans asked so far, measurements made so far
  std::size_t arm = 0;
  const explore::CoverageGrid* grid = nullptr;
  const std::vector<double>* p_occupied = nullptr;
  const std::vector<double>* variance = nullptr;  // the planning variance
};

/// An agent's plan: the cells, and when it has none, the word it stops with.
struct AgentPlan {
  std::vector<std::size_t> path;
  std::string stop;
};

std::string episode_message(const EpisodeInfo& e);
/// Asks `agent` for a plan from `state` and checks its answer (DataError "agent: plan K (step
/// S): ..." saying what is wrong).
AgentPlan ask_plan(harness::AgentProcess& agent, const PlanState& state);

/// `tabletop agent`: answers every request on `in` with the built-in `strategy` (its roadmap
/// drawn from the episode's seed, as a trial draws it), until `in` ends.
void serve_builtin(const explore::RoadmapParams& roadmap, const Strategy& strategy,
                   std::istream& in, std::ostream& out);

}  // namespace tabletop::studies::haptic_exploration
