#include "drivers/common/health.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace lineloc::drivers {
namespace {

TEST(DriverHealth, JsonCarriesStateCountersAndAge) {
  DriverCounters c;
  c.note_data(1'000'000'000);
  c.note_data(2'000'000'000);
  c.retries += 3;
  const auto j =
      nlohmann::json::parse(health_json("biclops", Lifecycle::kRunning, Health::kDegraded, c, 2'500'000'000));
  EXPECT_EQ(j["driver"], "biclops");
  EXPECT_EQ(j["state"], "running");
  EXPECT_EQ(j["health"], "degraded");
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["retries"], 3);
  EXPECT_DOUBLE_EQ(j["last_data_age_s"].get<double>(), 0.5);
}

TEST(DriverHealth, AgeIsNegativeBeforeAnyData) {
  DriverCounters c;
  EXPECT_LT(c.snapshot().last_data_age_s(monotonic_ns()), 0);
  EXPECT_GT(monotonic_ns(), 0);
}

}  // namespace
}  // namespace lineloc::drivers
