#include "app/references.h"

#include <gtest/gtest.h>

#include <numbers>

#include "app/config_reader.h"
#include "app/config_writer.h"

namespace b747::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ReferenceSchedule, PaperTrajectory) {
  const Setpoints start{980.0, 180.0 * kDeg, 92.6};
  ReferenceSchedule refs(start, {{.t_s = 200.0, .h_m = 100.0}, {.t_s = 100.0, .psi_deg = 300.0}});
  EXPECT_DOUBLE_EQ(refs.at(0.0).h_m, 980.0);
  EXPECT_DOUBLE_EQ(refs.at(99.99).psi_rad, 180.0 * kDeg);
  EXPECT_DOUBLE_EQ(refs.at(100.0).psi_rad, 300.0 * kDeg);  // in force at its own time
  EXPECT_DOUBLE_EQ(refs.at(150.0).h_m, 980.0);
  EXPECT_DOUBLE_EQ(refs.at(250.0).h_m, 100.0);
  EXPECT_DOUBLE_EQ(refs.at(250.0).psi_rad, 300.0 * kDeg);
  EXPECT_DOUBLE_EQ(refs.at(250.0).V_tas_mps, 92.6);
}

TEST(ReferenceSchedule, HeadingTakesTheShortWayRound) {
  ReferenceSchedule refs({0.0, 350.0 * kDeg, 90.0},
                         {{.t_s = 1.0, .psi_deg = 10.0}, {.t_s = 2.0, .psi_deg = -160.0},
                          {.t_s = 3.0, .psi_deg = 170.0}});
  EXPECT_NEAR(refs.at(1.0).psi_rad, 370.0 * kDeg, 1e-12);   // 20 deg right, not 340 left
  EXPECT_NEAR(refs.at(2.0).psi_rad, 200.0 * kDeg, 1e-12);   // -160 nearest to 370 is 200
  EXPECT_NEAR(refs.at(3.0).psi_rad, 170.0 * kDeg, 1e-12);
}

TEST(ReferenceSchedule, EqualTimesApplyInFileOrder) {
  ReferenceSchedule refs({0.0, 0.0, 90.0}, {{.t_s = 5.0, .V_tas_mps = 100.0}, {.t_s = 5.0, .V_tas_mps = 110.0}});
  EXPECT_DOUBLE_EQ(refs.at(5.0).V_tas_mps, 110.0);
  EXPECT_DOUBLE_EQ(refs.at(4.999).V_tas_mps, 90.0);
}

struct Events {
  std::vector<ReferenceEvent> references;
  template <class V> void visit(V& v) { v.field("references", references); }
};

TEST(ReferenceEvent, OptionalKeysDecodeAndWriteBack) {
  const auto doc = parse_document("references:\n  - {t_s: 100, psi_deg: 300}\n  - {t_s: 200, h_m: 100}\n", "refs.yaml");
  const Events events = decode<Events>(doc, "refs.yaml");
  ASSERT_EQ(events.references.size(), 2u);
  EXPECT_EQ(events.references[0].psi_deg, 300.0);
  EXPECT_FALSE(events.references[0].h_m.has_value());
  EXPECT_EQ(events.references[1].h_m, 100.0);
  const std::string yaml = to_yaml(events);
  EXPECT_EQ(yaml.find("V_tas_mps"), std::string::npos) << yaml;  // absent stays absent
  const Events again = decode<Events>(parse_document(yaml, "again.yaml"), "again.yaml");
  EXPECT_EQ(again.references[1].h_m, 100.0);
  EXPECT_FALSE(again.references[1].psi_deg.has_value());
}

TEST(ReferenceEvent, RangeAndEmptinessAreChecked) {
  try {
    decode<Events>(parse_document("references:\n  - {t_s: 100, h_m: 99999}\n  - {t_s: 5}\n", "refs.yaml"), "refs.yaml");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.errors().size(), 2u) << e.what();
    EXPECT_NE(e.errors()[0].find("refs.yaml:2:21: references[0].h_m: must be in"), std::string::npos) << e.what();
    EXPECT_NE(e.errors()[1].find("refs.yaml:3:6: references[1].t_s: a reference event must set"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace b747::app
