#include "checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <system_error>

#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"
#include "tabletop/core/run_dir.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace tabletop::harness::detail {
namespace {

// Cells as tagged values: {"i": int}, {"d": "%a"} (exact, and NaN/inf survive), {"s": text},
// null for an empty cell.
Json cell_json(const Cell& c) {
  if (const auto* i = std::get_if<std::int64_t>(&c)) return Json{{"i", *i}};
  if (const auto* d = std::get_if<double>(&c)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", *d);
    return Json{{"d", buf}};
  }
  if (const auto* s = std::get_if<std::string>(&c)) return Json{{"s", *s}};
  return nullptr;
}

Cell json_cell(const Json& j) {
  if (j.is_null()) return Cell{};
  if (!j.is_object() || j.size() != 1) throw std::runtime_error("a cell is not a tagged value");
  if (j.contains("i")) return Cell{j.at("i").get<std::int64_t>()};
  if (j.contains("s")) return Cell{j.at("s").get<std::string>()};
  if (j.contains("d")) {
    const std::string text = j.at("d").get<std::string>();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0') throw std::runtime_error("bad number '" + text + "'");
    return Cell{v};
  }
  throw std::runtime_error("a cell has an unknown tag");
}

Json row_json(const std::vector<Cell>& row) {
  Json a = Json::array();
  for (const auto& c : row) a.push_back(cell_json(c));
  return a;
}

std::vector<Cell> json_row(const Json& j) {
  std::vector<Cell> row;
  for (const auto& c : j.at("_")) row.push_back(json_cell(c));
  return row;
}

Json rows_json(const std::vector<std::vector<Cell>>& rows) {
  Json a = Json::array();
  for (const auto& r : rows) a.push_back(Json{{"_", row_json(r)}});
  return a;
}

std::vector<std::vector<Cell>> json_rows(const Json& j) {
  std::vector<std::vector<Cell>> rows;
  for (const auto& r : j) rows.push_back(json_row(r));
  return rows;
}

// Artifacts may be binary (PLY meshes), which JSON strings cannot hold: stored as hex.
std::string to_hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  out.reserve(2 * bytes.size());
  for (const unsigned char c : bytes) out += digits[c >> 4], out += digits[c & 15];
  return out;
}

std::string from_hex(const std::string& hex) {
  auto value = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    throw std::runtime_error("an artifact is not hex");
  };
  if (hex.size() % 2) throw std::runtime_error("an artifact has odd length");
  std::string out(hex.size() / 2, '\0');
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<char>(value(hex[2 * i]) * 16 + value(hex[2 * i + 1]));
  return out;
}

}  // namespace

std::string trial_to_json(const TrialOutput& out) {
  Json j;
  j["status"] = out.status;
  j["error"] = out.error;
  j["results"] = Json{{"_", row_json(out.results)}};
  j["rows"] = rows_json(out.rows);
  j["curves"] = rows_json(out.curves);
  j["timings"] = Json{{"_", row_json(out.timings)}};
  j["timing_rows"] = rows_json(out.timing_rows);
  j["row_status"] = Json::array();
  for (const auto& [status, error] : out.row_status) j["row_status"].push_back({status, error});
  Json artifacts = Json::object();
  for (const auto& [path, content] : out.artifacts) artifacts[path] = to_hex(content);
  j["artifacts"] = artifacts;
  return j.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

TrialOutput trial_from_json(const std::string& text, const std::string& where) {
  try {
    const Json j = Json::parse(text);
    TrialOutput out;
    out.status = j.at("status").get<std::string>();
    out.error = j.at("error").get<std::string>();
    out.results = json_row(j.at("results"));
    out.rows = json_rows(j.at("rows"));
    out.curves = json_rows(j.at("curves"));
    out.timings = json_row(j.at("timings"));
    out.timing_rows = json_rows(j.at("timing_rows"));
    if (j.contains("row_status"))  // absent in trials saved before per-row statuses
      for (const auto& pair : j.at("row_status"))
        out.row_status.emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
    for (const auto& [path, hex] : j.at("artifacts").items())
      out.artifacts[path] = from_hex(hex.get<std::string>());
    return out;
  } catch (const std::exception& e) {
    throw DataError(where + ": not a saved trial (" + std::string(e.what()) +
                    "); delete the file to rerun that trial");
  }
}

CheckpointStore::CheckpointStore(fs::path dir, std::string identity, bool resume, bool discard)
    : dir_(std::move(dir)) {
  const fs::path id_file = dir_ / "identity.txt";
  if (fs::exists(dir_)) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_))
      n += e.path().extension() == ".json" && e.path().filename().string().rfind("trial-", 0) == 0;
    if (!resume) {
      if (!discard && n > 0)
        throw IoError(dir_.string() + ": an interrupted run left " + std::to_string(n) +
                      " finished trial(s) here; pass --resume to continue it or --force to start "
                      "over");
      fs::remove_all(dir_);
    } else {
      const std::string old = fs::exists(id_file) ? read_file(id_file) : std::string();
      if (old != identity)
        throw ConfigError(id_file.string() +
                          ": the interrupted run had another study or config than this one; "
                          "rerun without --resume (and with --force) to start over");
      found_ = n;
      return;
    }
  }
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw IoError(dir_.string() + ": cannot create the trial store: " + ec.message());
  write_file_atomic(id_file, identity);
}

std::string trial_file_name(std::size_t trial) {
  char name[40];
  std::snprintf(name, sizeof name, "trial-%06zu.json", trial);
  return name;
}

fs::path CheckpointStore::file(std::size_t trial) const { return dir_ / trial_file_name(trial); }

std::string trial_file_text(const TrialOutput& out) {
  const std::string json = trial_to_json(out);
  return "sha256 " + sha256_hex(json) + "\n" + json;
}

TrialOutput load_trial_file(const fs::path& f) {
  const std::string text = read_file(f);
  const std::string tag = "sha256 ";
  const auto eol = text.find('\n');
  if (text.rfind(tag, 0) != 0 || eol == std::string::npos)
    throw DataError(f.string() +
                    ": no checksum line (not written by this version, or damaged); delete the "
                    "file to rerun that trial");
  const std::string json = text.substr(eol + 1);
  if (text.substr(tag.size(), eol - tag.size()) != sha256_hex(json))
    throw DataError(f.string() +
                    ": checksum mismatch (the saved trial was edited or damaged); delete the file "
                    "to rerun that trial");
  return trial_from_json(json, f.string());
}

std::optional<TrialOutput> CheckpointStore::load(std::size_t trial) const {
  const fs::path f = file(trial);
  if (!fs::exists(f)) return std::nullopt;
  return load_trial_file(f);
}

void CheckpointStore::save(std::size_t trial, const TrialOutput& out) const {
  // Errors and the limits' stops are not results of the trial: a resumed run retries them.
  if (out.status == "error" || out.status == "timeout" || out.status == "memory_limit") return;
  write_file_atomic(file(trial), trial_file_text(out));
}

std::size_t CheckpointStore::count() const {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec))
    n += e.path().extension() == ".json" && e.path().filename().string().rfind("trial-", 0) == 0;
  return n;
}

std::string CheckpointStore::code() const {
  const fs::path f = dir_ / "code.txt";
  std::string text = fs::exists(f) ? read_file(f) : std::string();
  while (!text.empty() && text.back() == '\n') text.pop_back();
  for (auto& c : text)
    if (c == '\n') c = ',';
  return text.empty() ? std::string("unknown") : text;
}

void CheckpointStore::set_code(const std::string& code) const {
  const fs::path f = dir_ / "code.txt";
  std::string text = fs::exists(f) ? read_file(f) : std::string();
  if (text.find(code + "\n") == std::string::npos) text += code + "\n";
  write_file_atomic(f, text);
}

void CheckpointStore::remove() const {
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

}  // namespace tabletop::harness::detail
