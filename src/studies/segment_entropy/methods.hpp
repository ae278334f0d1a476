#pragma once
// The repairs study 4 compares, one call each: the bottom-up hypotheses as they are, the
// mouse-click baseline (seed balls at the true objects' centres, then GrabCut on the points), and
// the dialog with the scripted person (figure 5.2). Both the synthetic and recorded scenes go
// through this table.
#include <cstdint>
#include <string>
#include <vector>

#include "segment_entropy/options.hpp"
#include "segment_entropy/scenes.hpp"
#include "tabletop/harness/method_table.hpp"
#include "tabletop/segment/detection.hpp"

namespace tabletop::studies::segment_entropy {

struct RepairInput {
  const SceneData& scene;
  const std::vector<std::vector<int>>& hypotheses;  // the clusters, indices into scene.points
  const segment::TrainedDetector& detector;         // ranks hypotheses for the dialog
  const Options& options;
  std::uint64_t seed;  // of the person's answers
};

struct RepairOutput {
  std::vector<std::vector<int>> hypotheses;
  int questions = 0, splits = 0;
  bool satisfied = false;  // the person's last answer to "is the scene right?"
  int wrong_answers = 0, vague_answers = 0;
  std::vector<std::string> transcript;  // the dialog's lines (empty for the others)
};

using Repair = RepairOutput (*)(const RepairInput&);
const harness::MethodTable<Repair>& repairs();

/// The combined feature vector (eq. 5.2) of a segment, as the detector takes it.
Eigen::VectorXd combined_vector(const SceneData& scene, const std::vector<int>& segment,
                                const Options& o);

}  // namespace tabletop::studies::segment_entropy
