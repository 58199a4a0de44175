// Where bathassist's read-only data lives: the body mesh of the simulated camera sim:back and the
// example routines. Found from the running program, never from a path of the build machine compiled
// in, so that an installed package works on a machine without the source tree.
#pragma once

#include <filesystem>

namespace bath {

// $BATH_DATA_DIR when it is set and not empty (and then only there); otherwise share/bathassist
// beside the folder of the running executable: /usr/share/bathassist for /usr/bin/bathassist-cli,
// and <build>/share/bathassist (staged by data/CMakeLists.txt) for the programs in <build>/app and
// the tests in <build>/tests. The folder may not exist; callers report the path they tried.
std::filesystem::path dataDir();

// The folder of the running executable (from /proc/self/exe); empty when it cannot be read.
std::filesystem::path executableDir();

}  // namespace bath
