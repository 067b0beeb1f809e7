#include "core/map/enu_projection.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>

namespace lineloc {
namespace {

// WGS84 ellipsoid.
constexpr double kSemiMajor = 6378137.0;
constexpr double kFlattening = 1.0 / 298.257223563;
constexpr double kSemiMinor = kSemiMajor * (1.0 - kFlattening);
constexpr double kEccSq = kFlattening * (2.0 - kFlattening);                           // e^2
constexpr double kSecondEccSq = kEccSq / ((1.0 - kFlattening) * (1.0 - kFlattening));  // e'^2

Eigen::Vector3d geodetic_to_ecef(double lat_rad, double lon_rad) {
  const double s = std::sin(lat_rad), c = std::cos(lat_rad);
  const double n = kSemiMajor / std::sqrt(1.0 - kEccSq * s * s);
  return {n * c * std::cos(lon_rad), n * c * std::sin(lon_rad), n * (1.0 - kEccSq) * s};
}

struct Geodetic {
  double lat_rad;
  double lon_rad;
  double height;
};

// Bowring's formula: micrometre-accurate for points near the ellipsoid surface, which is all we need.
Geodetic ecef_to_geodetic(const Eigen::Vector3d& x) {
  const double p = std::hypot(x.x(), x.y());
  const double theta = std::atan2(x.z() * kSemiMajor, p * kSemiMinor);
  const double st = std::sin(theta), ct = std::cos(theta);
  const double lat =
      std::atan2(x.z() + kSecondEccSq * kSemiMinor * st * st * st, p - kEccSq * kSemiMajor * ct * ct * ct);
  const double sl = std::sin(lat), cl = std::cos(lat);
  const double n = kSemiMajor / std::sqrt(1.0 - kEccSq * sl * sl);
  // Near the poles p / cos(lat) loses precision; use the z form there.
  const double h = std::abs(cl) > 1e-3 ? p / cl - n : x.z() / sl - n * (1.0 - kEccSq);
  return {lat, std::atan2(x.y(), x.x()), h};
}

}  // namespace

Status check_lat_lon(const LatLon& p) {
  if (!std::isfinite(p.lat) || p.lat < -90.0 || p.lat > 90.0)
    return Error{"latitude " + std::to_string(p.lat) + " is outside [-90, 90]"};
  if (!std::isfinite(p.lon) || p.lon < -180.0 || p.lon > 180.0)
    return Error{"longitude " + std::to_string(p.lon) + " is outside [-180, 180]"};
  return ok_status();
}

EnuProjection::EnuProjection(const GeoOrigin& origin) : origin_(origin) {
  const double lat = deg2rad(origin.lat), lon = deg2rad(origin.lon);
  origin_ecef_ = geodetic_to_ecef(lat, lon);
  const double sla = std::sin(lat), cla = std::cos(lat), slo = std::sin(lon), clo = std::cos(lon);
  ecef_to_enu_ << -slo, clo, 0.0,   //
      -sla * clo, -sla * slo, cla,  //
      cla * clo, cla * slo, sla;
}

Vec2 EnuProjection::to_local(const LatLon& p) const {
  const Eigen::Vector3d enu =
      ecef_to_enu_ * (geodetic_to_ecef(deg2rad(p.lat), deg2rad(p.lon)) - origin_ecef_);
  return {enu.x(), enu.y()};
}

LatLon EnuProjection::to_geo(const Vec2& east_north) const {
  // The dropped Up component is whatever puts the point back on the ellipsoid (height 0). Start from the
  // sphere's drop below the tangent plane and correct by the residual height; the local vertical differs
  // from the origin's by only d/R, so each step gains about three orders of magnitude.
  double up = -east_north.squaredNorm() / (2.0 * kSemiMajor);
  Geodetic g{};
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d enu(east_north.x(), east_north.y(), up);
    g = ecef_to_geodetic(origin_ecef_ + ecef_to_enu_.transpose() * enu);
    if (std::abs(g.height) < 1e-9) break;
    up -= g.height;
  }
  return {rad2deg(g.lat_rad), rad2deg(g.lon_rad)};
}

}  // namespace lineloc
