// manifest.csv reader: header `sequence,failed,codes,onset_ns,onset_s_from_first_message`.
#include "vtol/alfa/manifest.hpp"

#include <fstream>

#include "vtol/alfa/topic_csv.hpp"
#include "vtol/common/errors.hpp"

namespace vtol::alfa {

std::vector<ManifestEntry> read_manifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open manifest");
  std::string line;
  std::vector<std::string> fields;
  if (!std::getline(in, line)) throw InputError(path, 1, "empty manifest");
  split_csv_line(line, fields);
  if (fields.size() < 4 || fields[0] != "sequence" || fields[1] != "failed" || fields[3] != "onset_ns") {
    throw InputError(path, 1, "expected header sequence,failed,codes,onset_ns,...");
  }
  const std::size_t width = fields.size();
  std::vector<ManifestEntry> entries;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    split_csv_line(line, fields);
    if (fields.size() != width) {
      throw InputError(path, number, "expected " + std::to_string(width) + " fields, found " + std::to_string(fields.size()));
    }
    ManifestEntry e;
    e.sequence = fields[0];
    e.failed = fields[1];
    e.codes = fields[2];
    if (e.sequence.empty()) throw InputError(path, number, "empty sequence name");
    if (e.failed.empty()) throw InputError(path, number, "empty failure type (use 'none')");
    const std::string& onset = fields[3];
    if (e.failed == "none") {
      if (!onset.empty()) throw InputError(path, number, "a no-failure sequence must have no onset_ns");
    } else {
      try {
        std::size_t used = 0;
        e.onset_ns = std::stoll(onset, &used);
        if (used != onset.size()) throw std::invalid_argument(onset);
      } catch (const std::exception&) {
        throw InputError(path, number, "onset_ns: expected an integer time in ns, got '" + onset + "'");
      }
    }
    entries.push_back(std::move(e));
  }
  if (entries.empty()) throw InputError(path, number, "manifest lists no sequence");
  return entries;
}

}  // namespace vtol::alfa
