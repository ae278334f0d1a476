#include "tabletop/segment/dialog.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#include "tabletop/core/error.hpp"
#include "tabletop/segment/entropy_features.hpp"

namespace tabletop::segment {
namespace {

// On top of: the upper set's low heights clear the lower set's high heights by this margin.
constexpr double kStackToleranceM = 0.01;

std::string objects(std::size_t n) { return std::to_string(n) + (n == 1 ? " object" : " objects"); }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<int> parse_count(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      std::size_t j = i;
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
      return std::stoi(text.substr(i, j - i));
    }
  }
  return std::nullopt;
}

std::optional<bool> parse_yes_no(const std::string& text) {
  const std::string t = lower(text);
  if (t.rfind("yes", 0) == 0) return true;
  if (t.rfind("no", 0) == 0) return false;
  return std::nullopt;
}

std::optional<Placement> parse_placement(const std::string& text) {
  const std::string t = lower(text);
  if (t.find("next to") != std::string::npos) return Placement::kNextTo;
  if (t.find("in front of") != std::string::npos) return Placement::kInFrontOf;
  if (t.find("on top of") != std::string::npos) return Placement::kOnTopOf;
  return std::nullopt;
}

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3f>& pts) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : pts) c += p.cast<double>();
  return pts.empty() ? c : Eigen::Vector3d(c / static_cast<double>(pts.size()));
}

// The view's directions on the table at `target`: along (camera to target) and across (its left).
std::pair<Eigen::Vector2d, Eigen::Vector2d> view_axes(const Eigen::Vector3d& camera,
                                                      const Eigen::Vector3d& target) {
  Eigen::Vector2d along = (target - camera).head<2>();
  along = along.norm() > 0 ? Eigen::Vector2d(along.normalized()) : Eigen::Vector2d::UnitX();
  return {along, Eigen::Vector2d(-along.y(), along.x())};
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t k = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)));
  return v[k];
}

Rgb mean_colour(const std::vector<Rgb>& colours, const std::vector<int>& idx) {
  double r = 0, g = 0, b = 0;
  for (int i : idx) {
    r += colours[i].r;
    g += colours[i].g;
    b += colours[i].b;
  }
  const double n = std::max<double>(1, static_cast<double>(idx.size()));
  return {static_cast<std::uint8_t>(std::lround(r / n)),
          static_cast<std::uint8_t>(std::lround(g / n)),
          static_cast<std::uint8_t>(std::lround(b / n))};
}

}  // namespace

void validate(const OracleParams& p) {
  if (!(p.wrong_rate >= 0 && p.wrong_rate <= 1)) {
    throw DataError("oracle params: wrong_rate = " + std::to_string(p.wrong_rate) +
                    " must be in [0, 1]");
  }
  if (!(p.vague_rate >= 0 && p.vague_rate <= 1)) {
    throw DataError("oracle params: vague_rate = " + std::to_string(p.vague_rate) +
                    " must be in [0, 1]");
  }
}

void validate(const DialogParams& p) {
  if (p.max_questions < 1) {
    throw DataError("dialog params: max_questions = " + std::to_string(p.max_questions) +
                    " must be at least 1");
  }
  if (p.min_part_points < 1) {
    throw DataError("dialog params: min_part_points = " + std::to_string(p.min_part_points) +
                    " must be at least 1");
  }
  validate(p.resegment);
}

Placement placement_between(const std::vector<Eigen::Vector3f>& a,
                            const std::vector<Eigen::Vector3f>& b,
                            const Eigen::Vector3d& camera_position) {
  if (a.empty() || b.empty()) throw DataError("placement_between: an empty point set");
  std::vector<double> za, zb;
  for (const Eigen::Vector3f& p : a) za.push_back(p.z());
  for (const Eigen::Vector3f& p : b) zb.push_back(p.z());
  const Eigen::Vector3d ca = centroid(a), cb = centroid(b);
  const bool a_higher = ca.z() > cb.z();
  const std::vector<double>& upper = a_higher ? za : zb;
  const std::vector<double>& low = a_higher ? zb : za;
  if (quantile(upper, 0.1) > quantile(low, 0.9) - kStackToleranceM) return Placement::kOnTopOf;
  const auto [along, across] = view_axes(camera_position, 0.5 * (ca + cb));
  const Eigen::Vector2d d = (cb - ca).head<2>();
  return std::abs(d.dot(across)) > std::abs(d.dot(along)) ? Placement::kNextTo
                                                          : Placement::kInFrontOf;
}

std::vector<int> split_halves(const std::vector<Eigen::Vector3f>& points, Placement placement,
                              const Eigen::Vector3d& camera_position) {
  const OrientedBox box = table_aligned_box(points);
  int axis = 2;
  if (placement != Placement::kOnTopOf) {
    const auto [along, across] = view_axes(camera_position, box.center);
    const Eigen::Vector2d& want = placement == Placement::kNextTo ? across : along;
    const double dx = std::abs(box.axes.col(0).head<2>().dot(want));
    const double dy = std::abs(box.axes.col(1).head<2>().dot(want));
    axis = dx >= dy ? 0 : 1;
  }
  std::vector<int> out;
  out.reserve(points.size());
  for (const Eigen::Vector3f& p : points) out.push_back(box.to_box(p.cast<double>())[axis] > 0);
  return out;
}

std::string colour_name(const Rgb& c) {
  const double mx = std::max({c.r, c.g, c.b}) / 255.0;
  const double mn = std::min({c.r, c.g, c.b}) / 255.0;
  const double sat = mx > 0 ? (mx - mn) / mx : 0;
  if (mx < 0.2) return "black";
  if (sat < 0.2) return mx > 0.8 ? "white" : "grey";
  const double h = hue_degrees(c);
  if (h < 15 || h >= 345) return "red";
  if (h < 45) return "orange";
  if (h < 70) return "yellow";
  if (h < 160) return "green";
  if (h < 200) return "cyan";
  if (h < 260) return "blue";
  if (h < 300) return "purple";
  return "pink";
}

ScriptedPerson::ScriptedPerson(std::vector<Eigen::Vector3f> points,
                               std::vector<int> object_of_point, Eigen::Vector3d camera_position,
                               PurityParams purity, OracleParams params)
    : points_(std::move(points)),
      object_(std::move(object_of_point)),
      camera_(camera_position),
      purity_(purity),
      params_(params),
      rng_(params.seed) {
  validate(params_);
  validate(purity_);
  if (points_.size() != object_.size()) {
    throw DataError("scripted person: " + std::to_string(points_.size()) + " points but " +
                    std::to_string(object_.size()) + " object ids");
  }
  std::map<int, int> count;
  for (int o : object_) {
    if (o >= 0) ++count[o];
  }
  for (const auto& [o, n] : count) true_count_ += n >= purity_.min_object_points;
}

ScriptedPerson::Mode ScriptedPerson::draw_mode() {
  const double u = rng_.uniform();
  if (u < params_.wrong_rate) {
    ++wrong_;
    return Mode::kWrong;
  }
  if (u < params_.wrong_rate + (1 - params_.wrong_rate) * params_.vague_rate) {
    ++vague_;
    return Mode::kVague;
  }
  return Mode::kRight;
}

std::string ScriptedPerson::yes_no(bool truth) {
  switch (draw_mode()) {
    case Mode::kRight:
      return truth ? "Yes." : "No.";
    case Mode::kWrong:
      return truth ? "No." : "Yes.";
    case Mode::kVague:
      return "Maybe.";
  }
  return "Maybe.";
}

std::string ScriptedPerson::answer_count(const std::string&) {
  const Mode mode = draw_mode();
  if (mode == Mode::kVague) return "Several, I think.";
  int n = true_count_;
  if (mode == Mode::kWrong) n = (n <= 1 || rng_.uniform() < 0.5) ? n + 1 : n - 1;
  return (n == 1 ? "There is " : "There are ") + objects(static_cast<std::size_t>(n)) + ".";
}

std::string ScriptedPerson::answer_split(const std::string&, const HypothesisView& h) {
  return yes_no(hypothesis_truth(*h.points, object_, purity_).kind == HypothesisKind::kIncorrect);
}

std::string ScriptedPerson::answer_placement(const std::string&, const HypothesisView& h) {
  const Mode mode = draw_mode();
  if (mode == Mode::kVague) return "I am not sure.";
  const HypothesisTruth t = hypothesis_truth(*h.points, object_, purity_);
  Placement truth = Placement::kNextTo;
  if (t.objects.size() >= 2) {
    std::vector<Eigen::Vector3f> a, b;
    for (int i : *h.points) {
      if (object_[i] == t.objects[0]) a.push_back(points_[i]);
      if (object_[i] == t.objects[1]) b.push_back(points_[i]);
    }
    truth = placement_between(a, b, camera_);
  }
  Placement said = truth;
  if (mode == Mode::kWrong) {
    const int shift = 1 + static_cast<int>(rng_.uniform_index(2));
    said = static_cast<Placement>((static_cast<int>(truth) + shift) % 3);
  }
  switch (said) {
    case Placement::kNextTo:
      return "They are next to each other.";
    case Placement::kInFrontOf:
      return "One is in front of the other.";
    case Placement::kOnTopOf:
      return "One is on top of the other.";
  }
  return "I am not sure.";
}

std::string ScriptedPerson::answer_scene(const std::string&,
                                         const std::vector<std::vector<int>>& hypotheses) {
  int objects_whole = 0;
  bool all_correct = true;
  for (const std::vector<int>& h : hypotheses) {
    const HypothesisKind k = hypothesis_truth(h, object_, purity_).kind;
    all_correct = all_correct && k == HypothesisKind::kCorrect;
    objects_whole += k == HypothesisKind::kCorrect;
  }
  return yes_no(all_correct && objects_whole == true_count_);
}

namespace {

// The robot's side of the dialog: its hypotheses, their scores and what it has asked about.
class Robot {
 public:
  Robot(const std::vector<Eigen::Vector3f>& points, const std::vector<Rgb>& colours,
        std::vector<std::vector<int>> hypotheses, const IncorrectProbability& score,
        const Eigen::Vector3d& camera, Person& person, const DialogParams& params)
      : points_(points),
        colours_(colours),
        score_(score),
        camera_(camera),
        person_(person),
        params_(params) {
    result_.hypotheses = std::move(hypotheses);
    for (const std::vector<int>& h : result_.hypotheses) {
      p_.push_back(score_(h));
      asked_.push_back(false);
    }
  }

  DialogResult run() {
    const std::string count_line = "I see " + objects(result_.hypotheses.size()) + ".";
    std::optional<int> told = parse_count(ask_count(count_line));
    if (told && *told < static_cast<int>(result_.hypotheses.size())) {
      say("I cannot join hypotheses; I will keep the ones I have.");
    }
    bool keep_going = true;
    while (keep_going) {
      const bool asked_any = ask_about_hypotheses(told);
      const std::string scene = ask("Is the scene right now?", [&](const std::string& l) {
        return person_.answer_scene(l, result_.hypotheses);
      });
      result_.person_satisfied = parse_yes_no(scene).value_or(false);
      // A "no" (or a vague answer) sends the robot back to any hypothesis it has not asked about.
      keep_going = !result_.person_satisfied && asked_any && has_candidate(std::nullopt) &&
                   result_.questions < params_.max_questions;
      if (keep_going) told.reset();
    }
    return std::move(result_);
  }

 private:
  std::string ask(const std::string& line,
                  const std::function<std::string(const std::string&)>& f) {
    result_.transcript.push_back("robot: " + line);
    ++result_.questions;
    std::string answer = f(line);
    result_.transcript.push_back("person: " + answer);
    return answer;
  }
  std::string ask_count(const std::string& line) {
    return ask(line, [&](const std::string& l) { return person_.answer_count(l); });
  }
  void say(const std::string& line) { result_.transcript.push_back("robot: " + line); }

  // Unasked hypotheses worth asking about: any, after a count; after a vague count or a "no" to
  // the scene, those more likely wrong than right.
  bool has_candidate(const std::optional<int>& told) const { return best_candidate(told) >= 0; }
  int best_candidate(const std::optional<int>& told) const {
    int best = -1;
    for (std::size_t k = 0; k < p_.size(); ++k) {
      if (asked_[k] || (!told && p_[k] <= 0.5)) continue;
      if (best < 0 || p_[k] > p_[best]) best = static_cast<int>(k);
    }
    return best;
  }

  std::string describe(int k) const {
    const std::vector<int>& h = result_.hypotheses[k];
    std::string where;
    if (result_.hypotheses.size() > 1) {
      Eigen::Vector3d scene_c = Eigen::Vector3d::Zero();
      std::vector<double> across_of;
      for (const std::vector<int>& g : result_.hypotheses) scene_c += centroid(gather(points_, g));
      scene_c /= static_cast<double>(result_.hypotheses.size());
      const auto [along, across] = view_axes(camera_, scene_c);
      for (const std::vector<int>& g : result_.hypotheses) {
        across_of.push_back(centroid(gather(points_, g)).head<2>().dot(across));
      }
      const auto [lo, hi] = std::minmax_element(across_of.begin(), across_of.end());
      const double t = *hi > *lo ? (across_of[k] - *lo) / (*hi - *lo) : 0.5;
      where = t > 2.0 / 3 ? " on the left" : (t < 1.0 / 3 ? " on the right" : " in the middle");
    }
    return "the " + colour_name(mean_colour(colours_, h)) + " object" + where;
  }

  // Asks about hypotheses while more objects are expected; whether it asked about any.
  bool ask_about_hypotheses(const std::optional<int>& told) {
    bool asked_any = false;
    while (result_.questions < params_.max_questions) {
      if (told && static_cast<int>(result_.hypotheses.size()) >= *told) break;
      const int k = best_candidate(told);
      if (k < 0) break;
      asked_[k] = true;
      asked_any = true;
      const HypothesisView view{&result_.hypotheses[k], describe(k)};
      const std::string split =
          ask("Should I split " + view.description + "?",
              [&](const std::string& l) { return person_.answer_split(l, view); });
      if (!parse_yes_no(split).value_or(false)) continue;
      const std::string how = ask(
          "How are the objects in " + view.description +
              " placed: next to each other, one in front of the other, or one on top of the other?",
          [&](const std::string& l) { return person_.answer_placement(l, view); });
      split_hypothesis(k, parse_placement(how));
    }
    return asked_any;
  }

  void split_hypothesis(int k, std::optional<Placement> placement) {
    const std::vector<int> h = result_.hypotheses[k];
    const std::vector<Eigen::Vector3f> pts = gather(points_, h);
    if (!placement) {
      // A vague answer: the box's longest side.
      const OrientedBox box = table_aligned_box(pts);
      Eigen::Index axis = 0;
      box.extent_m.maxCoeff(&axis);
      placement = axis == 2 ? Placement::kOnTopOf : Placement::kNextTo;
      say("I will split it across its longest side.");
    }
    const std::vector<Rgb> cols = gather(colours_, h);
    const ResegmentResult r =
        resegment(pts, cols, split_halves(pts, *placement, camera_), 2, params_.resegment);
    std::vector<int> part[2];
    for (std::size_t i = 0; i < h.size(); ++i) part[r.labels[i]].push_back(h[i]);
    if (static_cast<int>(part[0].size()) < params_.min_part_points ||
        static_cast<int>(part[1].size()) < params_.min_part_points) {
      ++result_.failed_splits;
      say("I could not split it.");
      return;
    }
    ++result_.splits;
    result_.hypotheses[k] = part[0];
    result_.hypotheses.push_back(part[1]);
    p_[k] = score_(part[0]);
    p_.push_back(score_(part[1]));
    asked_[k] = false;
    asked_.push_back(false);
    say("I split it in two; now I see " + objects(result_.hypotheses.size()) + ".");
  }

  const std::vector<Eigen::Vector3f>& points_;
  const std::vector<Rgb>& colours_;
  const IncorrectProbability& score_;
  Eigen::Vector3d camera_;
  Person& person_;
  const DialogParams& params_;
  DialogResult result_;
  std::vector<double> p_;
  std::vector<bool> asked_;
};

}  // namespace

DialogResult run_dialog(const std::vector<Eigen::Vector3f>& points, const std::vector<Rgb>& colours,
                        std::vector<std::vector<int>> hypotheses,
                        const IncorrectProbability& p_incorrect,
                        const Eigen::Vector3d& camera_position, Person& person,
                        const DialogParams& params) {
  validate(params);
  if (points.size() != colours.size()) {
    throw DataError("dialog: " + std::to_string(points.size()) + " points but " +
                    std::to_string(colours.size()) + " colours");
  }
  for (const std::vector<int>& h : hypotheses) {
    for (int i : h) {
      if (i < 0 || i >= static_cast<int>(points.size())) {
        throw DataError("dialog: hypothesis point " + std::to_string(i) + " is out of range");
      }
    }
  }
  return Robot(points, colours, std::move(hypotheses), p_incorrect, camera_position, person, params)
      .run();
}

}  // namespace tabletop::segment
