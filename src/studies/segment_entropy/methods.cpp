#include "segment_entropy/methods.hpp"

#include <algorithm>
#include <map>

#include "tabletop/segment/dialog.hpp"
#include "tabletop/segment/entropy_features.hpp"
#include "tabletop/segment/resegment.hpp"

namespace tabletop::studies::segment_entropy {
namespace {

using segment::gather;

RepairOutput none(const RepairInput& in) {
  RepairOutput out;
  out.hypotheses = in.hypotheses;
  return out;
}

// The mouse clicks: for each true object a click on its visible point nearest its centroid, the
// points within click_radius_m of it as that object's seeds (fixed), every other point of the
// hypotheses unlabelled, and GrabCut over all of them with one label per object.
RepairOutput clicks(const RepairInput& in) {
  const SceneData& s = in.scene;
  std::vector<int> domain;
  for (const std::vector<int>& h : in.hypotheses) domain.insert(domain.end(), h.begin(), h.end());
  std::sort(domain.begin(), domain.end());
  std::map<int, std::vector<int>> members;  // object -> its points in the domain
  for (int i : domain) {
    if (s.object[i] >= 0) members[s.object[i]].push_back(i);
  }
  RepairOutput out;
  std::vector<int> labels(domain.size(), -1);
  std::vector<bool> fixed(domain.size(), false);
  int label = 0;
  for (const auto& [object, pts] : members) {
    if (static_cast<int>(pts.size()) < in.options.purity.min_object_points) continue;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int i : pts) c += s.points[i].cast<double>();
    c /= static_cast<double>(pts.size());
    const int click = *std::min_element(pts.begin(), pts.end(), [&](int a, int b) {
      return (s.points[a].cast<double>() - c).squaredNorm() <
             (s.points[b].cast<double>() - c).squaredNorm();
    });
    const double r2 = in.options.repair.click_radius_m * in.options.repair.click_radius_m;
    for (std::size_t k = 0; k < domain.size(); ++k) {
      if ((s.points[domain[k]] - s.points[click]).squaredNorm() <= r2 && labels[k] < 0) {
        labels[k] = label;
        fixed[k] = true;
      }
    }
    ++label;
  }
  if (label == 0) return none(in);
  const segment::ResegmentResult r =
      segment::resegment(gather(s.points, domain), gather(s.colours, domain), labels, label,
                         in.options.repair.dialog.resegment, fixed);
  out.hypotheses.assign(label, {});
  for (std::size_t k = 0; k < domain.size(); ++k) out.hypotheses[r.labels[k]].push_back(domain[k]);
  out.hypotheses.erase(std::remove_if(out.hypotheses.begin(), out.hypotheses.end(),
                                      [](const std::vector<int>& h) { return h.empty(); }),
                       out.hypotheses.end());
  return out;
}

RepairOutput dialog(const RepairInput& in) {
  const SceneData& s = in.scene;
  segment::OracleParams oracle = in.options.repair.oracle;
  oracle.seed = in.seed;
  segment::ScriptedPerson person(s.points, seen_objects(s), s.camera, in.options.purity, oracle);
  const segment::IncorrectProbability score = [&](const std::vector<int>& h) {
    return in.detector.model.probability(combined_vector(s, h, in.options));
  };
  const segment::DialogResult d = segment::run_dialog(s.points, s.colours, in.hypotheses, score,
                                                      s.camera, person, in.options.repair.dialog);
  RepairOutput out;
  out.hypotheses = d.hypotheses;
  out.questions = d.questions;
  out.splits = d.splits;
  out.satisfied = d.person_satisfied;
  out.wrong_answers = person.wrong_answers();
  out.vague_answers = person.vague_answers();
  out.transcript = d.transcript;
  return out;
}

}  // namespace

Eigen::VectorXd combined_vector(const SceneData& scene, const std::vector<int>& segment,
                                const Options& o) {
  const segment::EntropyFeatures f = segment::entropy_features(
      gather(scene.points, segment), gather(scene.colours, segment), o.features);
  const std::vector<segment::Feature> c = segment::combined_features();
  Eigen::VectorXd v(static_cast<Eigen::Index>(c.size()));
  for (std::size_t k = 0; k < c.size(); ++k) v(static_cast<Eigen::Index>(k)) = f[c[k]];
  return v;
}

const harness::MethodTable<Repair>& repairs() {
  static const harness::MethodTable<Repair> kTable{
      {"none", &none}, {"clicks", &clicks}, {"dialog", &dialog}};
  return kTable;
}

const std::vector<std::string>& repair_names() { return repairs().names(); }

}  // namespace tabletop::studies::segment_entropy
