#include "haptic_exploration/agent.hpp"

#include <cstdlib>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/explore/roadmap.hpp"

namespace tabletop::studies::haptic_exploration {
namespace {

using Json = nlohmann::json;

std::vector<int> flags(const std::vector<std::uint8_t>& v) { return {v.begin(), v.end()}; }

bool plain_word(const std::string& s) {
  if (s.empty() || s.size() > 40) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

std::vector<std::uint8_t> read_flags(const Json& j, const char* key, std::size_t n) {
  const std::vector<int> v = j.at(key).get<std::vector<int>>();
  if (v.size() != n) throw DataError(std::string("tabletop agent: '") + key + "' is mis-sized");
  return {v.begin(), v.end()};
}

}  // namespace

std::string episode_message(const EpisodeInfo& e) {
  return Json{{"type", "episode"},  {"protocol", harness::kAgentProtocol},
              {"trial", e.trial},   {"model", e.model},
              {"kernel", e.kernel}, {"cols", e.cols},
              {"rows", e.rows},     {"budget", e.budget},
              {"start", e.start},   {"seed", e.seed}}
      .dump();
}

AgentPlan ask_plan(harness::AgentProcess& agent, const PlanState& st) {
  const explore::CoverageGrid& g = *st.grid;
  const Json request{{"type", "plan"},
                     {"plan", st.plan},
                     {"step", st.step},
                     {"arm", st.arm},
                     {"unknown", flags(g.unknown)},
                     {"traversable", flags(g.traversable)},
                     {"p_occupied", *st.p_occupied},
                     {"variance", *st.variance}};
  const std::string what =
      "plan " + std::to_string(st.plan) + " (step " + std::to_string(st.step) + ")";
  const std::string answer = agent.ask(request.dump(), what);
  const auto bad = [&](const std::string& why) { throw DataError("agent: " + what + ": " + why); };
  Json a;
  try {
    a = Json::parse(answer);
  } catch (const Json::exception&) {
    bad("its answer is not JSON: '" + answer.substr(0, 80) + "'");
  }
  if (!a.is_object() || !a.contains("path") || !a["path"].is_array())
    bad("its answer has no \"path\" list: '" + answer.substr(0, 80) + "'");
  AgentPlan plan;
  const std::size_t n = g.traversable.size();
  std::size_t prev = st.arm;
  for (std::size_t k = 0; k < a["path"].size(); ++k) {
    const Json& c = a["path"][k];
    const std::string at = "path[" + std::to_string(k) + "] = " + c.dump();
    if (!c.is_number_integer() || c.get<long long>() < 0 || c.get<unsigned long long>() >= n)
      bad(at + " is not a cell of the " + std::to_string(g.cols) + " x " + std::to_string(g.rows) +
          " grid (0 to " + std::to_string(n - 1) + ")");
    const auto cell = c.get<std::size_t>();
    const long dw = static_cast<long>(cell % g.cols) - static_cast<long>(prev % g.cols);
    const long dv = static_cast<long>(cell / g.cols) - static_cast<long>(prev / g.cols);
    if (std::labs(dw) + std::labs(dv) != 1)
      bad(at + " is not a 4-neighbour of " + std::to_string(prev) +
          " (the finger moves one cell per measurement)");
    if (!g.traversable[cell]) bad(at + " is known to be occupied (not traversable)");
    plan.path.push_back(cell);
    prev = cell;
  }
  if (plan.path.empty()) {
    plan.stop = "agent_stopped";
    if (a.contains("stop")) {
      if (!a["stop"].is_string() || !plain_word(a["stop"].get<std::string>()))
        bad("\"stop\" = " + a["stop"].dump() + " is not a plain word (a-z, 0-9, _)");
      plan.stop = a["stop"].get<std::string>();
    }
  }
  return plan;
}

void serve_builtin(const explore::RoadmapParams& roadmap, const Strategy& strategy,
                   std::istream& in, std::ostream& out) {
  Rng rng(0);  // deliberate-seed: a placeholder, replaced by each episode message's seed
  int cols = 0, rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const Json m = Json::parse(line);
    const std::string type = m.at("type");
    Json answer;
    if (type == "hello") {
      answer = {{"protocol", harness::kAgentProtocol}, {"ready", true}};
    } else if (type == "episode") {
      rng = Rng(m.at("seed").get<std::uint64_t>());  // as the trial draws its roadmaps
      cols = m.at("cols"), rows = m.at("rows");
      continue;
    } else if (type == "plan") {
      explore::CoverageGrid g;
      g.cols = cols, g.rows = rows;
      const auto n = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
      g.unknown = read_flags(m, "unknown", n);
      g.traversable = read_flags(m, "traversable", n);
      const auto arm = m.at("arm").get<std::size_t>();
      std::vector<std::size_t> path;
      if (strategy.coverage) {
        path = explore::plan_stc(g, arm).path;
      } else {
        explore::RoadmapParams rp = roadmap;
        rp.utility = strategy.utility;
        path = explore::plan_roadmap(g, m.at("variance").get<std::vector<double>>(), arm, rp, rng)
                   .path;
      }
      answer = {{"path", path}};
      if (path.empty()) answer["stop"] = strategy.coverage ? "unreachable" : "no_reachable_goal";
    } else if (type == "end") {
      continue;
    } else {
      throw DataError("tabletop agent: a request of unknown type '" + type + "'");
    }
    out << answer.dump() << "\n" << std::flush;
  }
}

}  // namespace tabletop::studies::haptic_exploration
