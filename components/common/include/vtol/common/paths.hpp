// Where a process finds the repository's config/ directory: $VTOL_CONFIG_DIR, else the
// config/ next to the build tree the executable runs from (build/bin/../../config), else
// ./config. Lets binaries run from any working directory on this host or another.
#pragma once

#include <string>

namespace vtol {

std::string config_dir();
// config_dir() + "/" + relative, unless `relative` is absolute or exists as given.
std::string config_path(const std::string& relative);

}  // namespace vtol
