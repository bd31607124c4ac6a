#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "app/campaign.h"
#include "app/config_error.h"
#include "app/exit_codes.h"

namespace b747::app {

int campaign_command(const std::string& campaign_path, const std::string& manifest_path) {
  Manifest manifest;
  try {
    manifest = expand_campaign(campaign_path);
    validate_runs(manifest);
  } catch (const ConfigError& e) {
    std::cerr << e.what() << '\n';
    return to_int(ExitCode::usage);
  }
  try {
    write_manifest(manifest_path, manifest);
  } catch (const std::runtime_error& e) {
    std::cerr << "b747sim: " << e.what() << '\n';
    return to_int(ExitCode::io);
  }
  std::printf("%s: %zu runs, each validated; manifest %s\n", manifest.campaign.c_str(), manifest.runs.size(),
              manifest_path.c_str());
  return to_int(ExitCode::completed);
}

}  // namespace b747::app
