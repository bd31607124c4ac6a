// The errors of a call a test expects the strict reader (or the campaign tools) to reject.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "app/config_error.h"

namespace b747::app::test {

// Runs `call` and returns the messages of the ConfigError it throws. A call that returns is a
// test failure reported as `accepted` (what was wrongly accepted), and gives no errors.
template <class Call>
std::vector<std::string> config_errors(Call&& call, std::string_view accepted = "no error") {
  try {
    call();
  } catch (const ConfigError& error) {
    return error.errors();
  }
  ADD_FAILURE() << accepted;
  return {};
}

}  // namespace b747::app::test
