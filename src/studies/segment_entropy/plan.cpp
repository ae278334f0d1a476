// A trial of study 4: one scene (synthetic, mOSD or YCB-Video). Its segments -- every object
// whole (correct), every pair of touching objects (incorrect), the bottom-up clusters (by the
// purity rule), and for a synthetic scene every object alone in each orientation (correct) --
// with their entropy features go to curves.csv for the detection experiment (aggregate.cpp);
// each repair of the clusters (none, clicks, dialog) is scored by the share of object points
// labelled right, one row per method.
#include "segment_entropy/plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>

#include "segment_entropy/methods.hpp"
#include "segment_entropy/scenes.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/harness/external_files.hpp"
#include "tabletop/harness/stage_clock.hpp"
#include "tabletop/harness/typed_study.hpp"
#include "tabletop/io/ycb_video.hpp"
#include "tabletop/segment/detection.hpp"
#include "tabletop/segment/hypotheses.hpp"

namespace tabletop::studies::segment_entropy {
namespace {

struct Segment {
  std::string kind;  // object, pair, alone, cluster
  std::vector<int> points;
  segment::HypothesisKind truth = segment::HypothesisKind::kCorrect;
  int orientation = -1;  // alone: the turn's index
};

using segment::gather;

// Every object's points above the table, by object id.
std::map<int, std::vector<int>> object_points(const SceneData& s) {
  std::map<int, std::vector<int>> out;
  for (int i : s.above) {
    if (s.object[i] >= 0) out[s.object[i]].push_back(i);
  }
  return out;
}

// The constructed segments: each object with enough points whole; each touching pair's union.
std::vector<Segment> constructed_segments(const SceneData& s, const Options& o) {
  const std::map<int, std::vector<int>> objects = object_points(s);
  std::vector<Segment> out;
  auto big = [&](int id) {
    const auto it = objects.find(id);
    return it != objects.end() && static_cast<int>(it->second.size()) >= o.purity.min_object_points;
  };
  for (const auto& [id, pts] : objects) {
    if (big(id)) out.push_back({"object", pts, segment::HypothesisKind::kCorrect, -1});
  }
  for (const auto& [a, b] : s.touching) {
    if (!big(a) || !big(b)) continue;
    std::vector<int> u = objects.at(a);
    u.insert(u.end(), objects.at(b).begin(), objects.at(b).end());
    std::sort(u.begin(), u.end());
    out.push_back({"pair", u, segment::HypothesisKind::kIncorrect, -1});
  }
  return out;
}

std::vector<std::vector<int>> clusters_of(const SceneData& s, const Options& o) {
  return segment::euclidean_clusters(s.points, s.above, o.segmentation.cluster);
}

// Greedy one-to-one matching of hypotheses to objects by shared points (largest first): the
// share of the object points (above the table) that lie in their object's hypothesis.
double labelled_right(const SceneData& s, const std::vector<std::vector<int>>& hypotheses) {
  std::map<std::pair<int, int>, int> shared;  // (hypothesis, object) -> points
  for (std::size_t h = 0; h < hypotheses.size(); ++h) {
    for (int i : hypotheses[h]) {
      if (s.object[i] >= 0) ++shared[{static_cast<int>(h), s.object[i]}];
    }
  }
  std::vector<std::pair<int, std::pair<int, int>>> by_size;
  for (const auto& [key, n] : shared) by_size.push_back({n, key});
  std::sort(by_size.begin(), by_size.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::map<int, bool> h_used, o_used;
  double right = 0;
  for (const auto& [n, key] : by_size) {
    if (h_used[key.first] || o_used[key.second]) continue;
    h_used[key.first] = o_used[key.second] = true;
    right += n;
  }
  double total = 0;
  for (int i : s.above) total += s.object[i] >= 0;
  return total > 0 ? right / total : NAN;
}

// How many of `hyps` the purity rule calls `kind`, judged against the seen objects.
int count_kind(const std::vector<int>& seen, const std::vector<std::vector<int>>& hyps,
               segment::HypothesisKind kind, const segment::PurityParams& purity) {
  int n = 0;
  for (const auto& h : hyps) n += segment::hypothesis_truth(h, seen, purity).kind == kind;
  return n;
}

// The training segments of the ranking classifier: constructed segments of its own scenes.
segment::TrainedDetector train_ranking_detector(const Options& o, std::uint64_t seed) {
  std::vector<Eigen::VectorXd> rows;
  std::vector<int> labels;
  for (int t = 0; t < o.repair.training_scenes; ++t) {
    const synth::ColouredScene cs =
        synthetic_scene(o, seed, "training", static_cast<std::size_t>(t));
    const SceneData s = render_scene(
        cs, o,
        Rng::derive(seed, "segment-entropy/training-render", static_cast<std::uint64_t>(t))
            .next_u64(),
        "training " + std::to_string(t));
    for (const Segment& g : constructed_segments(s, o)) {
      rows.push_back(combined_vector(s, g.points, o));
      labels.push_back(g.truth == segment::HypothesisKind::kIncorrect);
    }
  }
  const long incorrect = std::count(labels.begin(), labels.end(), 1);
  const long correct = static_cast<long>(labels.size()) - incorrect;
  if (incorrect < 2 || correct < 2) {
    throw ConfigError("repair.training_scenes: " + std::to_string(o.repair.training_scenes) +
                      " scenes gave " + std::to_string(correct) + " correct and " +
                      std::to_string(incorrect) +
                      " incorrect segments; the ranking classifier needs 2 of each");
  }
  Eigen::MatrixXd x(static_cast<Eigen::Index>(rows.size()), rows[0].size());
  for (std::size_t r = 0; r < rows.size(); ++r) x.row(static_cast<Eigen::Index>(r)) = rows[r];
  return segment::train_detector(x, labels, o.detection.svm, mix64(seed ^ 0x7a1e));
}

class SegmentEntropyPlan final : public harness::GridPlan {
 public:
  SegmentEntropyPlan(const Options& o, const Params& p, const harness::RunEnv& env,
                     std::vector<std::vector<Cell>> scenes)
      : GridPlan(
            TrialGrid().add_compound({"source", "scene"}, std::move(scenes)),
            {.inner_keys = {"method"},
             .results = {"object_points", "hypotheses_before", "incorrect_before", "labelled_right",
                         "hypotheses", "correct_hypotheses", "incorrect_hypotheses", "questions",
                         "splits", "satisfied", "wrong_answers", "vague_answers"},
             .curves = curve_columns_list(),
             .timings = {"method", "repair_s"}}),
        o_(o),
        seed_(env.seed),
        external_(env.external) {
    harness::refuse_builtin_name(external_, repairs().names(),
                                 "a repair method of segment-entropy");
    for (std::size_t t = 0; t < grid().size(); ++t) {
      const auto key = grid().key(t);
      first_name_.emplace(std::get<std::string>(key[0]), std::get<std::string>(key[1]));
    }
    mosd_files_ = mosd_list(o, p, env);
    if (std::find(o.sources.begin(), o.sources.end(), "ycb_video") != o.sources.end()) {
      ycb_dir_ = recorded::resolve_path(o.recorded.ycb_video_dir, "recorded.ycb_video_dir", env, p);
    }
    if (std::find(o.repair.methods.begin(), o.repair.methods.end(), "dialog") !=
        o.repair.methods.end()) {
      detector_ = train_ranking_detector(o, seed_);
    }
  }

  static std::vector<std::string> curve_columns_list() {
    std::vector<std::string> c = {"segment", "kind", "truth", "orientation", "n_points"};
    for (segment::Feature f : segment::all_features()) c.push_back(segment::feature_name(f));
    return c;
  }

  harness::TrialOutput run_trial(std::size_t i) const override {
    const SceneInput in = input_of(i);
    return trial_of(i, in.source, in.name, in.scene, in.geometry);
  }

  // ---- outside methods: a unit is a scene; the outside method segments it (like a repair)
  std::vector<harness::ExportUnit> export_units() const override { return trial_units(); }
  harness::UnitFiles export_files(std::size_t i) const override {
    const SceneData s = scene_of(i);
    const std::vector<std::vector<int>> clusters = clusters_of(s, o_);
    std::vector<double> cluster(s.points.size(), -1), above(s.points.size(), 0);
    for (std::size_t c = 0; c < clusters.size(); ++c)
      for (int k : clusters[c]) cluster[static_cast<std::size_t>(k)] = static_cast<double>(c);
    for (int k : s.above) above[static_cast<std::size_t>(k)] = 1;
    std::vector<std::vector<double>> cols(10);
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      const double at[10] = {static_cast<double>(s.pixel[k] % s.width),
                             static_cast<double>(s.pixel[k] / s.width),
                             s.points[k].x(),
                             s.points[k].y(),
                             s.points[k].z(),
                             static_cast<double>(s.colours[k].r),
                             static_cast<double>(s.colours[k].g),
                             static_cast<double>(s.colours[k].b),
                             above[k],
                             cluster[k]};
      for (int c = 0; c < 10; ++c) cols[static_cast<std::size_t>(c)].push_back(at[c]);
    }
    char camera[160];
    std::snprintf(camera, sizeof camera,
                  "{\"width\": %d, \"height\": %d, \"camera_m\": [%.17g, %.17g, %.17g]}\n", s.width,
                  s.height, s.camera.x(), s.camera.y(), s.camera.z());
    return {{"scene.json", camera},
            {"points.csv",
             harness::csv_columns(
                 {"u", "v", "x_m", "y_m", "z_m", "r", "g", "b", "above", "cluster"}, cols)}};
  }
  harness::UnitFiles method_predictions(std::size_t i, const std::string& method) const override {
    harness::require_method(method, o_.repair.methods, "a repair method of segment-entropy");
    const SceneData s = scene_of(i);
    const RepairInput in{s, clusters_of(s, o_), detector_, o_,
                         Rng::derive(seed_, "segment-entropy/person", i).next_u64()};
    const RepairOutput r = repairs().at(method)(in);
    std::vector<double> label(s.points.size(), -1);
    for (std::size_t h = 0; h < r.hypotheses.size(); ++h)
      for (int k : r.hypotheses[h]) {
        if (label[static_cast<std::size_t>(k)] >= 0)
          throw DataError("--predictions-of " + method + ": point " + std::to_string(k) + " of " +
                          trial_unit(i) + " is in two segments");
        label[static_cast<std::size_t>(k)] = static_cast<double>(h);
      }
    return {{"segments.csv", harness::csv_columns({"segment"}, {label})}};
  }
  std::vector<std::string> check_predictions(std::size_t i,
                                             const std::filesystem::path& dir) const override {
    (void)outside_segments(dir, scene_of(i).points.size());
    return {"segments.csv"};
  }

 private:
  // Trial i's scene: its source and name, a synthetic scene's geometry (drawn once: the robot's
  // view and its objects alone) and the scene as the robot sees it.
  struct SceneInput {
    std::string source, name;
    std::optional<synth::ColouredScene> geometry;
    SceneData scene;
  };
  SceneInput input_of(std::size_t i) const {
    const auto key = grid().key(i);
    SceneInput in{std::get<std::string>(key[0]), std::get<std::string>(key[1]), {}, {}};
    if (in.source == "synthetic")
      in.geometry = synthetic_scene(o_, seed_, "scene", synthetic_index(in.name));
    in.scene = load(in.source, in.name, in.geometry);
    return in;
  }
  SceneData scene_of(std::size_t i) const { return input_of(i).scene; }

  // An outside method's segments of a scene: per point its segment (an integer >= 0) or -1.
  static std::vector<std::vector<int>> outside_segments(const std::filesystem::path& dir,
                                                        std::size_t points) {
    const std::filesystem::path file = dir / "segments.csv";
    const std::vector<double> label =
        harness::read_prediction_column(file, "segment", points, -1, static_cast<double>(points));
    std::map<long, std::vector<int>> by;
    for (std::size_t k = 0; k < label.size(); ++k) {
      if (label[k] != std::floor(label[k]))
        throw DataError(file.string() + ": line " + std::to_string(k + 2) + ": segment " +
                        std::to_string(label[k]) + " is not an integer");
      if (label[k] >= 0) by[static_cast<long>(label[k])].push_back(static_cast<int>(k));
    }
    std::vector<std::vector<int>> out;
    for (auto& [id, pts] : by) out.push_back(std::move(pts));
    return out;
  }

  harness::TrialOutput trial_of(std::size_t i, const std::string& source, const std::string& name,
                                const SceneData& s,
                                const std::optional<synth::ColouredScene>& cs) const {
    harness::TrialOutput out;
    std::vector<Segment> segments = constructed_segments(s, o_);
    const std::vector<std::vector<int>> clusters = clusters_of(s, o_);
    const std::vector<int> seen = seen_objects(s);
    for (const std::vector<int>& c : clusters) {
      segments.push_back({"cluster", c, segment::hypothesis_truth(c, seen, o_.purity).kind, -1});
    }
    add_segment_rows(s, segments, out);
    if (cs) add_alone_rows(*cs, name, out);
    add_repair_rows(s, source, name, i, clusters, out);
    if (external_) {  // one more repair: the outside method's segmentation, from its file
      const std::vector<std::vector<int>> hyps =
          outside_segments(external_->predictions / trial_unit(i), s.points.size());
      Row row = repair_row(s, external_->name, clusters, hyps);
      out.rows.push_back(row.cells());
      add_labels_artifact(s, source, name, external_->name, hyps, out);
    }
    return out;
  }

  static std::vector<std::filesystem::path> mosd_list(const Options& o, const Params& p,
                                                      const harness::RunEnv& env) {
    if (std::find(o.sources.begin(), o.sources.end(), "mosd") == o.sources.end()) return {};
    return recorded::files(o.recorded.mosd, env, p);
  }

  SceneData load(const std::string& source, const std::string& name,
                 const std::optional<synth::ColouredScene>& cs) const {
    if (source == "mosd") {
      for (const auto& f : mosd_files_) {
        if (f.filename().string() == name) return mosd_scene(f, o_, seed_);
      }
    }
    if (source == "ycb_video") return ycb_video_scene(ycb_dir_, name, o_, seed_);
    const std::size_t index = synthetic_index(name);
    return render_scene(*cs, o_, Rng::derive(seed_, "segment-entropy/render", index).next_u64(),
                        name);
  }

  static std::size_t synthetic_index(const std::string& name) {
    return static_cast<std::size_t>(std::stoul(name.substr(name.find(' ') + 1)));
  }

  void add_segment_rows(const SceneData& s, const std::vector<Segment>& segments,
                        harness::TrialOutput& out) const {
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const Segment& g = segments[k];
      const segment::EntropyFeatures f = segment::entropy_features(
          gather(s.points, g.points), gather(s.colours, g.points), o_.features);
      Row r = curve_row();
      r["segment"] = static_cast<std::int64_t>(k);
      r["kind"] = g.kind;
      r["truth"] = std::string(segment::kind_name(g.truth));
      r["orientation"] = static_cast<std::int64_t>(g.orientation);
      r["n_points"] = static_cast<std::int64_t>(g.points.size());
      for (segment::Feature feat : segment::all_features()) {
        r[segment::feature_name(feat)] = f[feat];
      }
      out.curves.push_back(r.cells());
    }
  }

  // Every object of the synthetic scene alone at the table's centre, in each orientation.
  void add_alone_rows(const synth::ColouredScene& cs, const std::string& name,
                      harness::TrialOutput& out) const {
    const std::size_t index = synthetic_index(name);
    const int n = o_.alone_orientations;
    std::vector<Segment> segments;
    for (std::size_t obj = 0; obj < cs.scene.objects.size(); ++obj) {
      for (int j = 0; j < n; ++j) {
        const synth::ColouredScene one =
            synth::single_object_scene(cs, static_cast<int>(obj), 2 * std::numbers::pi * j / n);
        const SceneData s = render_scene(
            one, o_, Rng::derive(seed_, "segment-entropy/alone", index, obj * 1000 + j).next_u64(),
            name + " alone");
        std::vector<int> pts;
        for (int i : s.above) {
          if (s.object[i] == 0) pts.push_back(i);
        }
        if (static_cast<int>(pts.size()) < o_.purity.min_object_points) continue;
        harness::TrialOutput one_out;
        add_segment_rows(s, {{"alone", pts, segment::HypothesisKind::kCorrect, j}}, one_out);
        for (auto& row : one_out.curves) out.curves.push_back(std::move(row));
      }
    }
  }

  // A segmentation's row: the share of object points labelled right and the hypotheses by the
  // purity rule, beside the bottom-up clusters it started from.
  Row repair_row(const SceneData& s, const std::string& method,
                 const std::vector<std::vector<int>>& clusters,
                 const std::vector<std::vector<int>>& hypotheses) const {
    int object_points = 0;
    for (int i : s.above) object_points += s.object[i] >= 0;
    const std::vector<int> seen = seen_objects(s);
    Row row = this->row();
    row["method"] = method;
    row["object_points"] = static_cast<std::int64_t>(object_points);
    row["hypotheses_before"] = static_cast<std::int64_t>(clusters.size());
    row["incorrect_before"] = static_cast<std::int64_t>(
        count_kind(seen, clusters, segment::HypothesisKind::kIncorrect, o_.purity));
    row["labelled_right"] = number_cell(labelled_right(s, hypotheses));
    row["hypotheses"] = static_cast<std::int64_t>(hypotheses.size());
    row["correct_hypotheses"] = static_cast<std::int64_t>(
        count_kind(seen, hypotheses, segment::HypothesisKind::kCorrect, o_.purity));
    row["incorrect_hypotheses"] = static_cast<std::int64_t>(
        count_kind(seen, hypotheses, segment::HypothesisKind::kIncorrect, o_.purity));
    return row;
  }

  void add_repair_rows(const SceneData& s, const std::string& source, const std::string& name,
                       std::size_t trial, const std::vector<std::vector<int>>& clusters,
                       harness::TrialOutput& out) const {
    for (const std::string& method : o_.repair.methods) {
      const auto t0 = harness::Clock::now();
      const RepairInput in{s, clusters, detector_, o_,
                           Rng::derive(seed_, "segment-entropy/person", trial).next_u64()};
      const RepairOutput r = repairs().at(method)(in);
      Row row = repair_row(s, method, clusters, r.hypotheses);
      row["questions"] = static_cast<std::int64_t>(r.questions);
      row["splits"] = static_cast<std::int64_t>(r.splits);
      row["satisfied"] = static_cast<std::int64_t>(r.satisfied);
      row["wrong_answers"] = static_cast<std::int64_t>(r.wrong_answers);
      row["vague_answers"] = static_cast<std::int64_t>(r.vague_answers);
      out.rows.push_back(row.cells());
      Row t = timing_row();
      t["method"] = method;
      t["repair_s"] = harness::seconds_since(t0);
      out.timing_rows.push_back(t.cells());
      if (!r.transcript.empty()) {
        std::ostringstream text;
        for (const std::string& line : r.transcript) text << line << "\n";
        out.artifacts["transcripts/" + source + "/" + name + ".txt"] = text.str();
      }
      add_labels_artifact(s, source, name, method, r.hypotheses, out);
    }
  }

  // The example scene's labelling per method (and the truth), for the before / after figures:
  // per point its pixel, table-frame x and y, true object and hypothesis (-1: none).
  void add_labels_artifact(const SceneData& s, const std::string& source, const std::string& name,
                           const std::string& method, const std::vector<std::vector<int>>& hyps,
                           harness::TrialOutput& out) const {
    const bool example = source == "synthetic"
                             ? synthetic_index(name) == static_cast<std::size_t>(o_.example_scene)
                             : name == first_name_.at(source);
    if (!example) return;
    std::vector<int> label(s.points.size(), -1);
    for (std::size_t h = 0; h < hyps.size(); ++h) {
      for (int i : hyps[h]) label[i] = static_cast<int>(h);
    }
    std::ostringstream csv;
    csv << "u,v,x,y,object,hypothesis\n";
    for (int i : s.above) {
      csv << s.pixel[i] % s.width << "," << s.pixel[i] / s.width << "," << s.points[i].x() << ","
          << s.points[i].y() << "," << s.object[i] << "," << label[i] << "\n";
    }
    out.artifacts["example/" + source + "/" + method + ".csv"] = csv.str();
  }

  Options o_;
  std::uint64_t seed_;
  std::vector<std::filesystem::path> mosd_files_;
  std::filesystem::path ycb_dir_;
  std::map<std::string, std::string> first_name_;  // each recorded source's first scene
  segment::TrainedDetector detector_;
  std::optional<harness::ExternalMethod> external_;
};

std::vector<std::vector<Cell>> scene_keys(const Options& o, const Params& p,
                                          const harness::RunEnv& env) {
  std::vector<std::vector<Cell>> keys;
  for (const std::string& source : o.sources) {
    if (source == "synthetic") {
      for (int k = 0; k < o.scenes; ++k) keys.push_back({source, "scene " + std::to_string(k)});
    } else if (source == "mosd") {
      for (const auto& f : recorded::files(o.recorded.mosd, env, p))
        keys.push_back({source, f.filename().string()});
    } else {
      const std::filesystem::path dir =
          recorded::resolve_path(o.recorded.ycb_video_dir, "recorded.ycb_video_dir", env, p);
      if (!std::filesystem::is_directory(dir / "frames") ||
          !std::filesystem::is_directory(dir / "models")) {
        p.fail("recorded.ycb_video_dir",
               "'" + dir.string() + "' has no frames/ and models/ folders of YCB-Video");
      }
      for (const std::string& id : io::ycb_video_frame_ids(dir / "frames"))
        keys.push_back({source, id});
    }
  }
  return keys;
}

}  // namespace

std::unique_ptr<harness::StudyPlan> make_plan(const Options& o, const Params& p,
                                              const harness::RunEnv& env) {
  return std::make_unique<SegmentEntropyPlan>(o, p, env, scene_keys(o, p, env));
}

}  // namespace tabletop::studies::segment_entropy
