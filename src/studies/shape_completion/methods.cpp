#include "shape_completion/methods.hpp"

#include "tabletop/shape/surface.hpp"

namespace tabletop::studies::shape_completion {

std::string poisson_name(int depth, bool plausibility) {
  return "poisson" + std::to_string(depth) + (plausibility ? "_plaus" : "");
}

std::vector<Mesher> meshers(const Options& o) {
  std::vector<Mesher> out;
  const shape::DelaunayParams dp = o.delaunay;
  out.push_back({"delaunay", false, 0, [dp](const MeshInput& in) {
                   return shape::delaunay_mesh(in.original, dp, in.rng);
                 }});
  for (auto d : o.mesh.poisson_depths)
    for (const auto& pl : o.mesh.plausibility) {
      const bool with = pl == "with";
      shape::PoissonParams pp;
      pp.depth = static_cast<int>(d);
      pp.samples_per_node = static_cast<float>(o.mesh.poisson_samples_per_node);
      out.push_back({poisson_name(pp.depth, with), true, pp.depth, [pp, with](const MeshInput& in) {
                       const shape::Completion& c = *in.completion;
                       return shape::poisson_mesh(
                           c.points, c.normals, with ? c.plausibility : std::vector<double>{}, pp);
                     }});
    }
  return out;
}

}  // namespace tabletop::studies::shape_completion
