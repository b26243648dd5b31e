// Reader for one ROS topic exported with `rostopic echo -p` (ALFA dataset layout): a header
// row, then one comma-separated row per message; column `%time` is the receive time in ns.
//
// It reads the requested numeric columns only. A row with the wrong number of fields or an
// unparsable number is an InputError naming file and line. A row with NaN in a requested
// column is skipped and counted. Rows whose time goes backwards are counted and the series
// is returned sorted by time (stable, so equal stamps keep file order). It does not resample.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace vtol::alfa {

struct TopicSeries {
  std::string file;
  std::vector<std::string> columns;          // as requested
  std::vector<std::int64_t> time_ns;         // sorted
  std::vector<std::vector<double>> values;   // values[column][row]
  long rows = 0;          // data rows in the file
  long nan_skipped = 0;   // rows dropped for NaN in a requested column
  long out_of_order = 0;  // rows whose time was earlier than a previous row's

  std::size_t size() const { return time_ns.size(); }
};

TopicSeries read_topic_csv(const std::string& path, const std::vector<std::string>& columns);
// The same from an open stream; `path` names it in errors.
TopicSeries read_topic_csv(std::istream& in, const std::string& path, const std::vector<std::string>& columns);

// Splits one CSV line at commas (the exports contain no quoted fields).
void split_csv_line(const std::string& line, std::vector<std::string>& fields);

}  // namespace vtol::alfa
