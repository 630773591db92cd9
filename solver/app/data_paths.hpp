// Where hydem finds the files it ships (default scenes, the YADE packing), so that a
// command works from any directory, in a build tree or installed:
//   1. $HYDEM_DATA_DIR (a directory laid out as the install: scenes/, data/),
//   2. <prefix>/share/hydem beside an installed binary (<prefix>/bin/hydem),
//   3. the source tree this binary was built from (compiled in),
//   4. the current directory, as a checkout (config/scenes/, data/).
#pragma once
#include <string>

namespace hydem::app {

// The first existing path for a shipped scene (e.g. "triaxial.yaml"); throws a
// bad-input error naming every place looked at when none exists.
std::string shipped_scene(const std::string& name);

// The same for a shipped data file (e.g. "sand1300_loose.txt").
std::string shipped_data(const std::string& name);

// "0.1.0 (commit 1a2b3c4)": the version and the commit this binary was built from.
std::string version_with_commit();

}  // namespace hydem::app
