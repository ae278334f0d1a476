// The YAML config parser and `--set`: a schema with every kind of key (bool, int, float, string,
// choice, the three lists, nested sections, a conditional key) resolved from the input; a first
// line starting with "--set " is an override instead.
#include "fuzz_util.hpp"
#include "tabletop/core/params.hpp"

namespace {

const tabletop::ParamSchema& schema() {
  static const tabletop::ParamSchema s = [] {
    tabletop::ParamSchema p;
    p.add_choice("study", "x", {"x", "y"}, "study");
    p.add_int("seed", 1, 0, 1e9, "seed");
    p.add_bool("flag", false, "a flag");
    p.add_double("gp.noise", 0.1, 0.0, 1.0, "noise");
    p.add_string("recorded.dir", "mosd", "folder");
    p.add_choice("source", "synthetic", {"synthetic", "recorded"}, "source");
    p.add_int("recorded.max_scenes", 0, 0, 1e5, "scenes").only_if("source", "recorded");
    p.add_int_list("gp.free_samples", {200, 400}, 1, 1e6, "samples");
    p.add_double_list("sweep.shift_m", {0.0, 0.02}, -1, 1, "shifts");
    p.add_choice_list("gp.kernels", {"SE"}, {"SE", "SEARD", "NN"}, "kernels");
    return p;
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  if (text.rfind("--set ", 0) == 0) {
    const auto eol = text.find('\n');
    overrides.push_back(text.substr(6, eol == std::string::npos ? std::string::npos : eol - 6));
    text = eol == std::string::npos ? "" : text.substr(eol + 1);
  }
  tabletop::fuzz::expect_only_bad_input_errors(
      [&] { tabletop::resolve_params_text(schema(), text, "fuzz.yaml", overrides); });
  return 0;
}
