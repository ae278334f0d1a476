#include "tabletop/core/table_ops.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tabletop {

bool Where::matches(const Table& t, std::size_t row) const {
  if (ok_only && t.has_column("status") && t.text(row, "status") != "ok") return false;
  for (const auto& [col, value] : equal)
    if (t.text(row, col) != value) return false;
  for (const auto& col : present)
    if (std::holds_alternative<std::monostate>(t.rows()[row][t.column(col)])) return false;
  return !test || test(t, row);
}

std::vector<Cell> distinct_cells(const Table& t, const std::string& col) {
  std::vector<Cell> out;
  std::vector<std::string> seen;
  if (!t.has_column(col)) return out;
  const std::size_t c = t.column(col);
  for (const auto& row : t.rows()) {
    const std::string v = format_cell(row[c]);
    if (std::find(seen.begin(), seen.end(), v) != seen.end()) continue;
    seen.push_back(v);
    out.push_back(row[c]);
  }
  return out;
}

std::vector<std::string> distinct_values(const Table& t, const std::string& col) {
  std::vector<std::string> out;
  for (const auto& c : distinct_cells(t, col)) out.push_back(format_cell(c));
  return out;
}

std::vector<std::size_t> rows_where(const Table& t, const Where& where) {
  std::vector<std::size_t> out;
  for (std::size_t r = 0; r < t.size(); ++r)
    if (where.matches(t, r)) out.push_back(r);
  return out;
}

std::vector<double> values(const Table& t, const std::string& col,
                           const std::vector<std::size_t>& rows) {
  std::vector<double> v;
  for (auto r : rows)
    if (auto x = t.number(r, col)) v.push_back(*x);
  return v;
}

std::vector<double> values(const Table& t, const std::string& col, const Where& where) {
  return values(t, col, rows_where(t, where));
}

std::vector<Group> group_by(const Table& t, const std::vector<std::string>& by, const Where& where,
                            const GroupOptions& options) {
  const std::vector<std::size_t> rows = rows_where(t, where);
  std::vector<Group> groups;
  if (options.order == GroupOrder::kFirstAppearance) {
    std::map<std::vector<std::string>, std::size_t> index;
    for (auto r : rows) {
      std::vector<std::string> key;
      for (const auto& c : by) key.push_back(t.text(r, c));
      auto [it, inserted] = index.try_emplace(key, groups.size());
      if (inserted) {
        Group g;
        for (const auto& c : by) g.key.push_back(t.rows()[r][t.column(c)]);
        groups.push_back(std::move(g));
      }
      groups[it->second].rows.push_back(r);
    }
    return groups;
  }
  // Nested: the product of each column's levels, the last column varying fastest.
  std::vector<std::vector<Cell>> levels;
  std::vector<std::vector<std::string>> level_text;
  for (const auto& c : by) {
    std::vector<Cell> cells = distinct_cells(t, c);
    if (auto it = options.levels.find(c); it != options.levels.end()) {
      std::vector<Cell> ordered;
      for (const auto& want : it->second) {
        Cell cell = want;
        for (const auto& have : cells)
          if (format_cell(have) == want) cell = have;
        ordered.push_back(cell);
      }
      cells = std::move(ordered);
    }
    std::vector<std::string> text;
    for (const auto& cell : cells) text.push_back(format_cell(cell));
    levels.push_back(std::move(cells));
    level_text.push_back(std::move(text));
  }
  std::size_t n = 1;
  for (const auto& l : levels) n *= l.size();
  std::vector<std::vector<std::size_t>> members(n);
  for (auto r : rows) {
    std::size_t g = 0;
    bool listed = true;
    for (std::size_t k = 0; k < by.size() && listed; ++k) {
      const auto& lt = level_text[k];
      const auto it = std::find(lt.begin(), lt.end(), t.text(r, by[k]));
      listed = it != lt.end();
      g = g * lt.size() + static_cast<std::size_t>(it - lt.begin());
    }
    if (listed) members[g].push_back(r);
  }
  for (std::size_t g = 0; g < n; ++g) {
    if (members[g].empty() && !options.keep_empty) continue;
    Group group;
    std::size_t rest = g;
    group.key.resize(by.size());
    for (std::size_t k = by.size(); k-- > 0;) {
      group.key[k] = levels[k][rest % levels[k].size()];
      rest /= levels[k].size();
    }
    group.rows = std::move(members[g]);
    groups.push_back(std::move(group));
  }
  return groups;
}

Cell stat_cell(const Summary& s, Stat stat) {
  switch (stat) {
    case Stat::kN:
      return static_cast<std::int64_t>(s.n);
    case Stat::kMean:
      return number_cell(s.mean);
    case Stat::kStd:
      return number_cell(s.stddev);
    case Stat::kCi95Low:
      return number_cell(s.ci95_low);
    case Stat::kCi95High:
      return number_cell(s.ci95_high);
    case Stat::kMedian:
      return number_cell(s.median);
    case Stat::kMin:
      return number_cell(s.min);
    case Stat::kMax:
      return number_cell(s.max);
  }
  throw std::logic_error("stat_cell: unknown statistic");
}

std::vector<Cell> summary_cells(const Summary& s) {
  std::vector<Cell> out;
  for (Stat st :
       {Stat::kN, Stat::kMean, Stat::kStd, Stat::kCi95Low, Stat::kCi95High, Stat::kMedian})
    out.push_back(stat_cell(s, st));
  return out;
}

std::vector<std::string> summary_columns(std::vector<std::string> keys) {
  for (const char* c : {"n", "mean", "std", "ci95_low", "ci95_high", "median"}) keys.push_back(c);
  return keys;
}

Cell mean_pm_std(const Summary& s, int decimals) {
  if (s.n == 0) return std::string();
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", decimals, s.mean, decimals,
                std::isnan(s.stddev) ? 0.0 : s.stddev);
  return std::string(buf);
}

Column stat(std::string name, std::string metric, Stat s, double scale, Where within) {
  return {std::move(name), [metric = std::move(metric), s, scale, within = std::move(within)](
                               const Table& t, const std::vector<std::size_t>& rows) {
            std::vector<std::size_t> kept;
            for (auto r : rows)
              if (within.matches(t, r)) kept.push_back(r);
            std::vector<double> v = values(t, metric, kept);
            if (scale != 1.0)
              for (auto& x : v) x *= scale;
            return stat_cell(summarize(v, s == Stat::kCi95Low || s == Stat::kCi95High), s);
          }};
}

Column count(std::string name, Where within) {
  return {std::move(name),
          [within = std::move(within)](const Table& t, const std::vector<std::size_t>& rows) {
            std::int64_t n = 0;
            for (auto r : rows) n += within.matches(t, r);
            return Cell{n};
          }};
}

Column first(std::string name, std::string metric) {
  return {std::move(name),
          [metric = std::move(metric)](const Table& t, const std::vector<std::size_t>& rows) {
            const auto v = values(t, metric, rows);
            return v.empty() ? Cell{} : number_cell(v.front());
          }};
}

std::vector<Column> summary_stats(const std::string& metric, double scale) {
  return {stat("n", metric, Stat::kN, scale),
          stat("mean", metric, Stat::kMean, scale),
          stat("std", metric, Stat::kStd, scale),
          stat("ci95_low", metric, Stat::kCi95Low, scale),
          stat("ci95_high", metric, Stat::kCi95High, scale),
          stat("median", metric, Stat::kMedian, scale)};
}

Table summarise(const Table& t, const std::vector<std::string>& by,
                const std::vector<Column>& columns, const Where& where,
                const GroupOptions& options) {
  std::vector<std::string> names = by;
  for (const auto& c : columns) names.push_back(c.name);
  Table out(names);
  for (const auto& g : group_by(t, by, where, options)) {
    std::vector<Cell> row = g.key;
    for (const auto& c : columns) row.push_back(c.value(t, g.rows));
    out.add_row(std::move(row));
  }
  return out;
}

Table summarise_long(const Table& t, const std::vector<std::string>& by,
                     const std::vector<std::string>& metrics, const Where& where,
                     const std::string& metric_column,
                     const std::vector<std::string>& proportions) {
  std::vector<std::string> keys = by;
  keys.push_back(metric_column);
  Table out(summary_columns(keys));
  for (const auto& g : group_by(t, by, where))
    for (const auto& m : metrics) {
      const bool proportion =
          std::find(proportions.begin(), proportions.end(), m) != proportions.end();
      const Summary s = summarize(values(t, m, g.rows), true, proportion);
      if (s.n == 0) continue;
      std::vector<Cell> row = g.key;
      row.emplace_back(m);
      for (auto& c : summary_cells(s)) row.push_back(std::move(c));
      out.add_row(std::move(row));
    }
  return out;
}

Table pivot(const Table& t, const std::vector<std::string>& by,
            const std::vector<std::string>& across, const std::vector<Column>& cells,
            const Where& where) {
  GroupOptions all;
  all.keep_empty = true;
  // The across combinations (from the whole table), in nested order.
  const std::vector<Group> combos = group_by(t, across, Where::all(), all);
  std::vector<std::string> names = by;
  for (const auto& combo : combos) {
    std::string suffix;
    for (const auto& k : combo.key) suffix += (suffix.empty() ? "" : "_") + format_cell(k);
    for (const auto& c : cells) names.push_back(c.name.empty() ? suffix : c.name + "_" + suffix);
  }
  Table out(names);
  std::vector<std::string> keys = by;
  keys.insert(keys.end(), across.begin(), across.end());
  const std::vector<Group> rows = group_by(t, by, Where::all(), all);
  const std::vector<Group> cells_by = group_by(t, keys, where, all);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<Cell> row = rows[r].key;
    for (std::size_t k = 0; k < combos.size(); ++k)
      for (const auto& c : cells) row.push_back(c.value(t, cells_by[r * combos.size() + k].rows));
    out.add_row(std::move(row));
  }
  return out;
}

void paired_values(const Table& t, const std::string& pair_col, const Where& where_a,
                   const std::string& metric_a, const Where& where_b, const std::string& metric_b,
                   std::vector<double>& a, std::vector<double>& b) {
  std::vector<std::string> keys;
  std::map<std::string, double> va, vb;
  for (auto r : rows_where(t, where_a))
    if (auto x = t.number(r, metric_a)) {
      const std::string k = t.text(r, pair_col);
      if (va.emplace(k, *x).second) keys.push_back(k);
    }
  for (auto r : rows_where(t, where_b))
    if (auto x = t.number(r, metric_b)) vb.emplace(t.text(r, pair_col), *x);
  for (const auto& k : keys)
    if (auto it = vb.find(k); it != vb.end()) a.push_back(va[k]), b.push_back(it->second);
}

}  // namespace tabletop
