#pragma once
// Repairing merged hypotheses through a dialog with a person (thesis ch. 5.3, figure 5.2). Text
// in, text out: the robot says a line, the person answers a line, the robot parses the answer.
//   1. robot: the number of objects it sees; person: the true number (or a vague answer);
//   2. while it sees fewer objects than the person said (or, after a vague count, while a
//      hypothesis is more likely wrong than right), the robot asks about the hypothesis most
//      likely to be wrong that it has not asked about: should it split it? if yes, how are the
//      objects placed (next to / in front of / on top of)? It splits the hypothesis's box in half
//      across the matching axis, re-segments the hypothesis's points from the two halves
//      (resegment.hpp) and scores the two new hypotheses;
//   3. it asks whether the scene is right; a "no" sends it back to 2 while questions remain.
// The person is an interface; ScriptedPerson answers from the ground truth, wrongly or vaguely at
// given rates, so the loop can be measured.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/image.hpp"
#include "tabletop/core/placement.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/segment/hypotheses.hpp"
#include "tabletop/segment/resegment.hpp"

namespace tabletop::segment {

/// What the robot shows the person about a hypothesis when asking about it.
struct HypothesisView {
  const std::vector<int>* points = nullptr;  // indices into the scene's points
  std::string description;                   // e.g. "the red object on the left"
};

/// A person answering the robot. Each call gets the robot's line and returns one line of text.
class Person {
 public:
  virtual ~Person() = default;
  virtual std::string answer_count(const std::string& robot_line) = 0;
  virtual std::string answer_split(const std::string& robot_line, const HypothesisView& h) = 0;
  virtual std::string answer_placement(const std::string& robot_line, const HypothesisView& h) = 0;
  virtual std::string answer_scene(const std::string& robot_line,
                                   const std::vector<std::vector<int>>& hypotheses) = 0;
};

/// How the scripted person errs: each answer is wrong with probability wrong_rate, else vague
/// with probability vague_rate (of the rest), else right.
struct OracleParams {
  double wrong_rate = 0.0;
  double vague_rate = 0.0;
  std::uint64_t seed = 1;
};
void validate(const OracleParams& params);

/// A person who knows every point's object (ground truth; negative = no object) and answers from
/// it: the count of objects with at least purity.min_object_points points; whether a hypothesis
/// holds two or more objects (the purity rule); the placement of the two objects with the most
/// points in it (placement_between); whether every hypothesis is correct. A wrong count is one
/// more or one fewer (never below 1); a wrong yes / no is the other; a wrong placement one of the
/// two others. Every answer draws from its own Rng(seed) stream in the order asked.
class ScriptedPerson : public Person {
 public:
  ScriptedPerson(std::vector<Eigen::Vector3f> points, std::vector<int> object_of_point,
                 Eigen::Vector3d camera_position, PurityParams purity, OracleParams params);
  std::string answer_count(const std::string& robot_line) override;
  std::string answer_split(const std::string& robot_line, const HypothesisView& h) override;
  std::string answer_placement(const std::string& robot_line, const HypothesisView& h) override;
  std::string answer_scene(const std::string& robot_line,
                           const std::vector<std::vector<int>>& hypotheses) override;
  int true_count() const { return true_count_; }
  int wrong_answers() const { return wrong_; }
  int vague_answers() const { return vague_; }

 private:
  enum class Mode { kRight, kWrong, kVague };
  Mode draw_mode();
  std::string yes_no(bool truth);
  std::vector<Eigen::Vector3f> points_;
  std::vector<int> object_;
  Eigen::Vector3d camera_;
  PurityParams purity_;
  OracleParams params_;
  Rng rng_;
  int true_count_ = 0;
  int wrong_ = 0, vague_ = 0;
};

/// The placement of two point sets (table frame, z up) as seen from the camera: on top of when
/// the higher set's lowest decile of heights is above the lower set's highest decile minus
/// 1 cm; else next to when their centroids differ more across the view (perpendicular to the
/// camera-to-midpoint direction on the table) than along it, in front of otherwise.
Placement placement_between(const std::vector<Eigen::Vector3f>& a,
                            const std::vector<Eigen::Vector3f>& b,
                            const Eigen::Vector3d& camera_position);

struct DialogParams {
  int max_questions = 12;     // questions about hypotheses (split + placement count one each)
  ResegmentParams resegment;  // of a split hypothesis
  int min_part_points = 30;   // a split leaving a part smaller than this is undone
};
void validate(const DialogParams& params);

struct DialogResult {
  std::vector<std::vector<int>> hypotheses;  // after the dialog
  std::vector<std::string> transcript;       // "robot: ..." and "person: ..." lines
  int questions = 0;                         // robot lines other than statements
  int splits = 0;                            // hypotheses split
  int failed_splits = 0;                     // splits undone (a part too small)
  bool person_satisfied = false;             // the last scene answer was a yes
};

/// Scores a hypothesis (indices into the scene's points): its probability of being incorrect.
using IncorrectProbability = std::function<double(const std::vector<int>& hypothesis)>;

/// Runs the dialog on a scene of points (table frame) with colours and its hypotheses (disjoint
/// index lists), scored by `p_incorrect`. The robot describes a hypothesis by its mean colour's
/// name and its place across the view (left / middle / right of the scene's hypotheses).
DialogResult run_dialog(const std::vector<Eigen::Vector3f>& points, const std::vector<Rgb>& colours,
                        std::vector<std::vector<int>> hypotheses,
                        const IncorrectProbability& p_incorrect,
                        const Eigen::Vector3d& camera_position, Person& person,
                        const DialogParams& params);

/// The split the robot makes for a placement: the hypothesis's points labelled 0 / 1 by the half
/// of its table-aligned box they fall in, across the box's z axis (on top of), or across the
/// horizontal box axis nearer the view's across direction (next to) or along-view direction (in
/// front of).
std::vector<int> split_halves(const std::vector<Eigen::Vector3f>& points, Placement placement,
                              const Eigen::Vector3d& camera_position);

/// A colour's name for the robot's lines: grey, black, white by value and saturation, else the
/// hue's name (red, orange, yellow, green, cyan, blue, purple, pink).
std::string colour_name(const Rgb& mean_colour);

}  // namespace tabletop::segment
