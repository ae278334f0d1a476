#pragma once
// main() of a benchmark program whose inputs a peer can read (scripts/bench): the argument
// --export-data=FILE calls export_data(FILE) (it writes the benchmark's input and exits 2 when
// it cannot); every other argument goes to Google Benchmark.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace tabletop::bench {

/// The export file, opened for writing at full precision; `who` names the program in the
/// message when it cannot be (then exit status 2).
inline std::ofstream open_export(const std::string& path, const char* who) {
  std::ofstream out(path);
  if (!out) {
    std::cerr << who << ": cannot write " << path << "\n";
    std::exit(2);
  }
  out.precision(17);
  return out;
}

inline int main_with_export(int argc, char** argv, void (*export_data)(const std::string&)) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--export-data=", 14) == 0)
      export_data(argv[i] + 14);
    else
      rest.push_back(argv[i]);
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace tabletop::bench
