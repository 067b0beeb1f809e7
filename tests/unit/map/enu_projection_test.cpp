#include "core/map/enu_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lineloc {
namespace {

TEST(EnuProjectionTest, OriginMapsToZero) {
  const EnuProjection enu(GeoOrigin{-12.057, -77.085});
  const Vec2 p = enu.to_local({-12.057, -77.085});
  EXPECT_NEAR(p.x(), 0.0, 1e-9);
  EXPECT_NEAR(p.y(), 0.0, 1e-9);
}

TEST(EnuProjectionTest, AxesPointEastAndNorthWithEllipsoidScale) {
  const EnuProjection enu(GeoOrigin{0.0, 0.0});
  // On the equator one degree of longitude is a * pi / 180 = 111319.49 m, one of latitude 110574.4 m
  // (meridian radius of curvature there); at 1.1 km the tangent plane shortens distances by only ~6 um.
  const Vec2 east = enu.to_local({0.0, 0.01});
  EXPECT_NEAR(east.x(), 1113.1949, 1e-3);
  EXPECT_NEAR(east.y(), 0.0, 1e-3);
  const Vec2 north = enu.to_local({0.01, 0.0});
  EXPECT_NEAR(north.x(), 0.0, 1e-9);
  EXPECT_NEAR(north.y(), 1105.74, 0.01);
}

TEST(EnuProjectionTest, DistancesMatchTheGroundWithinTenCentimetresAtTenKilometres) {
  // Along a meridian the ground distance is the meridian arc; compare the plane's north coordinate.
  const double lat0 = -12.057;
  const EnuProjection enu(GeoOrigin{lat0, -77.085});
  const double dlat = 10000.0 / 110600.0;  // about 10 km north
  // Meridian arc by numeric integration of M(phi) = a(1-e^2) / (1 - e^2 sin^2 phi)^1.5.
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  double arc = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double phi = deg2rad(lat0 + (i + 0.5) * dlat / n);
    arc += a * (1 - e2) / std::pow(1 - e2 * std::sin(phi) * std::sin(phi), 1.5) * deg2rad(dlat / n);
  }
  const Vec2 p = enu.to_local({lat0 + dlat, -77.085});
  EXPECT_NEAR(p.y(), arc, 0.1);
  EXPECT_NEAR(p.x(), 0.0, 1e-6);
}

TEST(EnuProjectionTest, RoundTripIsSubMillimetreOverTenKilometres) {
  for (const GeoOrigin& origin :
       {GeoOrigin{-12.057, -77.085}, GeoOrigin{43.73, 7.42}, GeoOrigin{69.6, 179.99}}) {
    const EnuProjection enu(origin);
    for (const Vec2& en : {Vec2(0, 0), Vec2(123.4, -56.7), Vec2(-7000, 7000), Vec2(10000, 3000)}) {
      const LatLon geo = enu.to_geo(en);
      const Vec2 back = enu.to_local(geo);
      EXPECT_NEAR((back - en).norm(), 0.0, 1e-6) << origin.lat << "," << origin.lon << " " << en.transpose();
      EXPECT_LE(geo.lon, 180.0);
      EXPECT_GT(geo.lon, -180.0);
    }
  }
}

TEST(EnuProjectionTest, CheckLatLonRejectsOutOfRangeAndNonFinite) {
  EXPECT_TRUE(check_lat_lon({-12, -77}));
  EXPECT_FALSE(check_lat_lon({91, 0}));
  EXPECT_FALSE(check_lat_lon({0, -180.5}));
  const Status nan = check_lat_lon({std::nan(""), 0});
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("latitude"), std::string::npos);
}

}  // namespace
}  // namespace lineloc
