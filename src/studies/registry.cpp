#include "tabletop/studies/registry.hpp"

#include <boost/version.hpp>

#include "example/study.hpp"
#include "haptic_exploration/study.hpp"
#include "height_maps/study.hpp"
#include "icp_recognition/study.hpp"
#include "occupancy_kernels/study.hpp"
#include "segment_entropy/study.hpp"
#include "shape_completion/study.hpp"
#include "shape_context/study.hpp"
#include "tabletop/gp/classifier.hpp"
#include "tabletop/gp/linalg.hpp"
#include "tabletop/io/pcd.hpp"

namespace tabletop::studies {

const harness::Registry& registry() {
  static const harness::Registry kRegistry = [] {
    harness::Registry r;
    r.add(occupancy_kernels::make_study());
    r.add(haptic_exploration::make_study());
    r.add(height_maps::make_study());
    r.add(segment_entropy::make_study());
    r.add(shape_completion::make_study());
    r.add(icp_recognition::make_study());
    r.add(shape_context::make_study());
    r.add(example::make_study());  // the template, last
    // Trials run in parallel, each with one BLAS thread; the manifest records the libraries.
    r.on_run([](Manifest& m) {
      gp::use_single_threaded_blas();
      m.notes.emplace_back("blas", gp::blas_config());
      m.libraries = {{"ceres", gp::ceres_version()},
                     {"pcl", io::pcl_version()},
                     {"boost", BOOST_LIB_VERSION},
                     {"openblas", gp::blas_config()}};
    });
    return r;
  }();
  return kRegistry;
}

}  // namespace tabletop::studies
