#include "app/version.h"

#include "git_commit.h"  // generated at build time (app/cmake/write_git_commit.cmake)

namespace b747::app {

std::string_view version() { return B747SIM_VERSION; }
std::string_view git_commit() { return B747SIM_GIT_COMMIT; }

}  // namespace b747::app
