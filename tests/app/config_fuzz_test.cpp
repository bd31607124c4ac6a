// Thousands of deterministically mutated scenarios through the decoder: each is accepted or
// rejected with positioned messages; nothing crashes, hangs or throws anything else.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <regex>

#include "app/config_reader.h"
#include "app/config_writer.h"
#include "config_test_types.h"

namespace b747::app::test {
namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + '\n';
  return text;
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string mutate(std::string text) {
    const int count = 1 + static_cast<int>(pick(3));
    for (int i = 0; i < count; ++i) text = mutate_once(std::move(text));
    return text;
  }

 private:
  std::size_t pick(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng_() % n); }

  std::string mutate_once(std::string text) {
    if (text.empty()) return "a: 1\n";
    static constexpr const char* kTokens[] = {
        "name",  "onset_s", "faults", "engine", ":",     "- ",   "[",      "]",      "{",
        "}",     ",",       "\"",     "'",      "&a ",   "*a",   "!!str ", "~",      "1e999",
        "-7",    "1.5",     "true",   "yes",    "steps", "\t",   "#",      "\n  ",   "severe",
        ".inf",  ".nan",    "0x10",   "? ",     "|",     ">",    "---",    "window", "max_s"};
    std::vector<std::string> lines = split_lines(text);
    switch (pick(8)) {
      case 0: {  // flip a byte
        text[pick(text.size())] = static_cast<char>(pick(256));
        return text;
      }
      case 1: {  // delete a span
        const std::size_t at = pick(text.size());
        return text.erase(at, 1 + pick(8));
      }
      case 2: {  // duplicate a span
        const std::size_t at = pick(text.size());
        return text.insert(at, text.substr(at, 1 + pick(16)));
      }
      case 3: {  // swap two lines
        if (lines.size() > 1) std::swap(lines[pick(lines.size())], lines[pick(lines.size())]);
        return join_lines(lines);
      }
      case 4: {  // duplicate a line
        const std::size_t at = pick(lines.size());
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), lines[at]);
        return join_lines(lines);
      }
      case 5: {  // a random key with a random value, at a random indentation
        const std::string line = std::string(2 * pick(3), ' ') + kTokens[pick(std::size(kTokens))] +
                                 ": " + kTokens[pick(std::size(kTokens))];
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(pick(lines.size() + 1)), line);
        return join_lines(lines);
      }
      case 6: {  // replace a value with a random token
        const std::size_t at = pick(lines.size());
        const std::size_t colon = lines[at].find(": ");
        if (colon != std::string::npos) {
          lines[at] = lines[at].substr(0, colon + 2) + kTokens[pick(std::size(kTokens))];
        }
        return join_lines(lines);
      }
      default: {  // insert a random token
        return text.insert(pick(text.size() + 1), kTokens[pick(std::size(kTokens))]);
      }
    }
  }

  std::mt19937_64 rng_;
};

TEST(ConfigFuzz, MutatedScenariosAreAcceptedOrRejectedWithPositions) {
  const std::regex positioned(R"(^fuzz\.yaml:([0-9]+):([0-9]+): .+$)");
  constexpr int kDocuments = 3000;
  Mutator mutator(20080101);
  int accepted = 0;
  int rejected = 0;
  for (int n = 0; n < kDocuments; ++n) {
    const std::string text = mutator.mutate(kValidScenario);
    const std::size_t line_count = split_lines(text).size() + 1;
    try {
      const Scenario s = decode<Scenario>(parse_document(text, "fuzz.yaml"), "fuzz.yaml");
      // Whatever was accepted writes out and reads back to the same value.
      EXPECT_EQ(decode<Scenario>(parse_document(to_yaml(s), "w"), "w"), s) << text;
      ++accepted;
    } catch (const ConfigError& error) {
      ASSERT_FALSE(error.errors().empty()) << text;
      for (const std::string& message : error.errors()) {
        std::smatch match;
        ASSERT_TRUE(std::regex_match(message, match, positioned)) << message << "\n" << text;
        EXPECT_LE(std::stoul(match[1]), line_count) << message << "\n" << text;
        EXPECT_GE(std::stoul(match[2]), 1u) << message;
      }
      ++rejected;
    }
  }
  // The mutations are meant to hit both outcomes; a run that only rejects tests nothing.
  EXPECT_GT(accepted, kDocuments / 50);
  EXPECT_GT(rejected, kDocuments / 2);
  RecordProperty("accepted", accepted);
  RecordProperty("rejected", rejected);
}

}  // namespace
}  // namespace b747::app::test
