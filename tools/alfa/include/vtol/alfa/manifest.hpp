// The ALFA subset's manifest.csv: one row per sequence with its failure type and the
// ground-truth onset (see ../shared/alfa/README.md). Malformed rows are InputErrors naming
// file and line.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vtol::alfa {

struct ManifestEntry {
  std::string sequence;                 // folder name
  std::string failed;                   // failure type: none, engines, rudder, elevator, aileron, aileron+rudder
  std::string codes;                    // ground-truth codes, e.g. "aileron:2;rudder:1"
  std::optional<std::int64_t> onset_ns; // empty for no-failure flights
};

std::vector<ManifestEntry> read_manifest(const std::string& path);

}  // namespace vtol::alfa
