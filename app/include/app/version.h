// Build identity, written into --version and every log.
#pragma once

#include <string_view>

namespace b747::app {

std::string_view version();
std::string_view git_commit();

}  // namespace b747::app
