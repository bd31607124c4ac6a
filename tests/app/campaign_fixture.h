// A fresh directory per test for campaign files: <build>/campaign_test/<suite>.<test>/.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/campaign.h"
#include "app/config_error.h"

namespace b747::app::test {

class CampaignFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = std::filesystem::path(B747SIM_BINARY_DIR) / "campaign_test" /
            (std::string(info->test_suite_name()) + '.' + info->name());
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    write("base.yaml", "name: base\n");  // read_campaign only needs the file to exist
  }
  void write(const std::string& name, std::string_view text) const { std::ofstream(root_ / name) << text; }
  std::string path(const std::string& name) const { return (root_ / name).string(); }
  static std::string nominal_scenario() { return std::string(B747SIM_SOURCE_DIR) + "/scenarios/nominal.yaml"; }

  // The errors of reading campaign `name`, or a test failure when it reads.
  std::vector<std::string> campaign_errors(const std::string& name) const {
    try {
      read_campaign(path(name));
    } catch (const ConfigError& e) {
      return e.errors();
    }
    ADD_FAILURE() << name << " was accepted";
    return {};
  }

  std::filesystem::path root_;
};

// The `key=value` assignments of a run, without their origins.
inline std::vector<std::string> assignments(const RunSpec& run) {
  std::vector<std::string> out;
  for (const Override& o : run.overrides) out.push_back(o.assignment);
  return out;
}

}  // namespace b747::app::test
