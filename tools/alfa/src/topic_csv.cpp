// `rostopic echo -p` CSV reader: strict on structure, counting on NaN and time order.
#include "vtol/alfa/topic_csv.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <numeric>

#include "vtol/common/errors.hpp"

namespace vtol::alfa {

void split_csv_line(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::size_t start = 0;
  std::size_t end = line.size();
  if (end > 0 && line[end - 1] == '\r') --end;  // tolerate CRLF exports
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string::npos || comma >= end) {
      fields.emplace_back(line, start, end - start);
      return;
    }
    fields.emplace_back(line, start, comma - start);
    start = comma + 1;
  }
}

namespace {

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

bool parse_int64(const std::string& text, std::int64_t& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  out = v;
  return end == text.c_str() + text.size() && errno != ERANGE;
}

}  // namespace

TopicSeries read_topic_csv(const std::string& path, const std::vector<std::string>& columns) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open file");
  return read_topic_csv(in, path, columns);
}

TopicSeries read_topic_csv(std::istream& in, const std::string& path, const std::vector<std::string>& columns) {
  TopicSeries series;
  series.file = path;
  series.columns = columns;
  series.values.assign(columns.size(), {});

  std::string line;
  std::vector<std::string> fields;
  if (!std::getline(in, line)) throw InputError(path, 1, "empty file: expected a header row");
  split_csv_line(line, fields);
  const std::vector<std::string> header = fields;
  const auto index_of = [&](const std::string& name) -> std::size_t {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(path, 1, "no column '" + name + "' in the header");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t time_index = index_of("%time");
  std::vector<std::size_t> wanted;
  for (const std::string& c : columns) wanted.push_back(index_of(c));

  long line_number = 1;
  std::int64_t latest = 0;
  std::vector<double> row(columns.size());
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line == "\r") continue;
    split_csv_line(line, fields);
    if (fields.size() != header.size()) {
      throw InputError(path, line_number, "expected " + std::to_string(header.size()) + " fields, found " +
                                              std::to_string(fields.size()));
    }
    ++series.rows;
    std::int64_t stamp = 0;
    if (!parse_int64(fields[time_index], stamp)) {
      throw InputError(path, line_number, "column '%time': expected an integer time in ns, got '" +
                                              fields[time_index] + "'");
    }
    bool has_nan = false;
    for (std::size_t c = 0; c < wanted.size(); ++c) {
      if (!parse_double(fields[wanted[c]], row[c])) {
        throw InputError(path, line_number, "column '" + columns[c] + "': expected a number, got '" +
                                                fields[wanted[c]] + "'");
      }
      has_nan = has_nan || std::isnan(row[c]) || std::isinf(row[c]);
    }
    if (has_nan) {
      ++series.nan_skipped;
      continue;
    }
    if (!series.time_ns.empty() && stamp < latest) ++series.out_of_order;
    latest = std::max(latest, stamp);
    series.time_ns.push_back(stamp);
    for (std::size_t c = 0; c < wanted.size(); ++c) series.values[c].push_back(row[c]);
  }

  if (series.out_of_order > 0) {
    std::vector<std::size_t> order(series.time_ns.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return series.time_ns[a] < series.time_ns[b]; });
    std::vector<std::int64_t> t(order.size());
    for (std::size_t i = 0; i < order.size(); ++i) t[i] = series.time_ns[order[i]];
    series.time_ns.swap(t);
    for (auto& column : series.values) {
      std::vector<double> v(order.size());
      for (std::size_t i = 0; i < order.size(); ++i) v[i] = column[order[i]];
      column.swap(v);
    }
  }
  return series;
}

}  // namespace vtol::alfa
