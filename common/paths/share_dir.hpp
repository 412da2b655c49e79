// Where despin's data files are found at run time: the DDS profiles, scenarios, material
// library and meshes. Binaries never carry a source-tree path: the data directory is
// $DESPIN_SHARE_DIR when set, else <directory of the running binary>/../share/despin — the
// install layout (P/bin/despin, P/share/despin/...). The build tree mirrors it: the configure
// step makes build/share/despin/ with links to deploy/ and meshes/ (docs/architecture.md,
// "install layout").
#pragma once

#include <string>

namespace despin::paths {

// The data directory (no trailing slash); "" when neither source exists.
std::string share_dir();
// share_dir() + "/" + relative, or "" when that file does not exist.
std::string share_file(const std::string& relative);

}  // namespace despin::paths
