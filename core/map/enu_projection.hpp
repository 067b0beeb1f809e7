// WGS84 latitude/longitude <-> the local metric map frame (x east, y north, metres) around a GeoOrigin.
//
// Which approximation: the exact East-North-Up frame of the origin (WGS84 ellipsoid, both points at
// height 0, via ECEF), with the Up component dropped, i.e. an orthographic projection of the ellipsoid onto
// the origin's tangent plane. East/North are exact ENU coordinates; distances measured in the plane are
// shorter than along the ground by about d^3 / (6 R^2): 4 mm at 10 km, 0.5 m at 50 km. Map extents are
// a few km, so the plane is as good as the data. to_geo() inverts to_local() to < 1e-6 m.
#pragma once

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "core/map/line_map.hpp"

namespace lineloc {

struct LatLon {
  double lat = 0;  // WGS84 degrees, north positive
  double lon = 0;  // WGS84 degrees, east positive
};

// Ok when lat/lon are finite and inside [-90, 90] x [-180, 180]; the error names which and why.
Status check_lat_lon(const LatLon& p);

class EnuProjection {
 public:
  // `origin` must pass check_lat_lon (not checked here: validate user input first).
  explicit EnuProjection(const GeoOrigin& origin);

  const GeoOrigin& origin() const { return origin_; }
  // Metres east (x) and north (y) of the origin.
  Vec2 to_local(const LatLon& p) const;
  // The inverse of to_local(); longitude in (-180, 180].
  LatLon to_geo(const Vec2& east_north) const;

 private:
  GeoOrigin origin_;
  Eigen::Vector3d origin_ecef_;
  Eigen::Matrix3d ecef_to_enu_;  // rows: east, north, up unit vectors in ECEF
};

}  // namespace lineloc
