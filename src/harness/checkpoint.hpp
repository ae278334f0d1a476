#pragma once
// Finished trials kept on disk while a run is in progress, so an interrupted run (a killed job, a
// session time limit) can be continued with `tabletop run --resume`. Internal to the harness.
//
// Layout: <out>/<study>/.<name>.trials/ holds `identity.txt` (study and resolved config),
// `code.txt` (the git commit that wrote the trials) and one `trial-<i>.json` per finished trial,
// each written atomically: a first line `sha256 <hex>` of the JSON that follows, checked when
// the trial is loaded (an edited or damaged trial is a DataError naming the file, not reused). The
// directory is removed when the run directory is committed. A trial that threw (status "error") is
// not kept: an exception may come from the machine (memory) rather than the trial, so a resumed run
// retries it.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "tabletop/harness/runner.hpp"

namespace tabletop::harness::detail {

/// Exact, lossless JSON of a trial output (doubles as hexadecimal floats, NaN and infinities kept).
std::string trial_to_json(const TrialOutput& out);
/// Inverse of trial_to_json; DataError naming `where` when the text is not one.
TrialOutput trial_from_json(const std::string& text, const std::string& where);

/// "trial-000042.json": the file name of trial 42 in a store or a shard.
std::string trial_file_name(std::size_t trial);
/// A trial file: the line `sha256 <hex>` of the JSON, then trial_to_json.
std::string trial_file_text(const TrialOutput& out);
/// Reads a trial file, checking its checksum; DataError naming the file when it is not one.
TrialOutput load_trial_file(const std::filesystem::path& file);

class CheckpointStore final : public TrialStore {
 public:
  /// Opens (resume) or starts (fresh) the store at `dir` for a run of identity `identity`.
  /// Fresh: an existing store is an IoError unless `discard`, which removes it. Resume: a store
  /// of another identity is a ConfigError naming both; a missing store starts empty.
  CheckpointStore(std::filesystem::path dir, std::string identity, bool resume, bool discard);

  std::optional<TrialOutput> load(std::size_t trial) const override;
  void save(std::size_t trial, const TrialOutput& out) const override;
  /// Number of finished trials found when the store was opened.
  std::size_t found() const { return found_; }
  /// Number of finished trials in the store now.
  std::size_t count() const;
  /// The build (git commit) that wrote the trials found, or "unknown"; set_code records this one.
  std::string code() const;
  void set_code(const std::string& code) const;
  /// Deletes the store (after the run directory is committed).
  void remove() const;

 private:
  std::filesystem::path file(std::size_t trial) const;
  std::filesystem::path dir_;
  std::size_t found_ = 0;
};

}  // namespace tabletop::harness::detail
