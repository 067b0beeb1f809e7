#include "core/mcl/estimate.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace lineloc {

Hypothesis summarize(const ParticleSet& particles, const std::vector<double>& weights,
                     const std::vector<int>& members) {
  Hypothesis h;
  double wsum = 0, mx = 0, my = 0, cs = 0, sn = 0;
  for (int i : members) {
    const double w = weights[i];
    const Pose2& p = particles.poses[i];
    wsum += w;
    mx += w * p.x;
    my += w * p.y;
    cs += w * std::cos(p.theta);
    sn += w * std::sin(p.theta);
  }
  h.particles = static_cast<int>(members.size());
  h.weight = wsum;
  if (wsum <= 0) return h;
  h.pose = {mx / wsum, my / wsum, std::atan2(sn, cs)};
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (int i : members) {
    const Pose2& p = particles.poses[i];
    const Eigen::Vector3d d(p.x - h.pose.x, p.y - h.pose.y, wrap_angle(p.theta - h.pose.theta));
    c += weights[i] * d * d.transpose();
  }
  h.covariance = c / wsum;
  return h;
}

std::vector<std::vector<int>> cluster_by_cells(const ParticleSet& particles, double cell) {
  std::unordered_map<uint64_t, int> cell_id;
  std::vector<int> particle_cell(particles.size());
  std::vector<std::pair<int64_t, int64_t>> cell_coord;
  auto key = [](int64_t x, int64_t y) {
    return (static_cast<uint64_t>(x & 0xFFFFFFFF) << 32) | (y & 0xFFFFFFFF);
  };
  for (int i = 0; i < particles.size(); ++i) {
    const int64_t cx = static_cast<int64_t>(std::floor(particles.poses[i].x / cell));
    const int64_t cy = static_cast<int64_t>(std::floor(particles.poses[i].y / cell));
    auto [it, inserted] = cell_id.try_emplace(key(cx, cy), static_cast<int>(cell_coord.size()));
    if (inserted) cell_coord.emplace_back(cx, cy);
    particle_cell[i] = it->second;
  }
  std::vector<int> parent(cell_coord.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (size_t c = 0; c < cell_coord.size(); ++c) {
    const auto [cx, cy] = cell_coord[c];
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        auto it = cell_id.find(key(cx + dx, cy + dy));
        if (it != cell_id.end()) parent[find(static_cast<int>(c))] = find(it->second);
      }
    }
  }
  std::unordered_map<int, int> root_cluster;
  std::vector<std::vector<int>> clusters;
  for (int i = 0; i < particles.size(); ++i) {
    const int root = find(particle_cell[i]);
    auto [it, inserted] = root_cluster.try_emplace(root, static_cast<int>(clusters.size()));
    if (inserted) clusters.emplace_back();
    clusters[it->second].push_back(i);
  }
  return clusters;
}

Estimate estimate_posterior(const ParticleSet& particles, const EstimateOptions& o) {
  Estimate e;
  e.particles = particles.size();
  if (particles.size() == 0) return e;
  std::vector<double> w;
  normalized_weights(particles.log_weights, w);
  e.neff = effective_sample_size(w);
  std::vector<Hypothesis> hyps;
  for (const std::vector<int>& members : cluster_by_cells(particles, o.cluster_cell)) {
    hyps.push_back(summarize(particles, w, members));
  }
  std::sort(hyps.begin(), hyps.end(),
            [](const Hypothesis& a, const Hypothesis& b) { return a.weight > b.weight; });
  if (static_cast<int>(hyps.size()) > o.max_hypotheses) hyps.resize(o.max_hypotheses);
  e.pose = hyps.front().pose;
  e.covariance = hyps.front().covariance;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(e.covariance.topLeftCorner<2, 2>());
  const double sigma_xy = std::sqrt(std::max(0.0, xy.eigenvalues().maxCoeff()));
  const double sigma_theta = std::sqrt(std::max(0.0, e.covariance(2, 2)));
  e.converged = hyps.front().weight >= o.converged_weight && sigma_xy <= o.converged_sigma_xy &&
                sigma_theta <= deg2rad(o.converged_sigma_theta_deg);
  e.hypotheses = std::move(hyps);
  return e;
}

bool trusted_for_calibration(const Estimate& e, const CalibrationTrustOptions& o) {
  if (e.hypotheses.empty() || !e.covariance.allFinite()) return false;
  const double sigma_theta = std::sqrt(std::max(0.0, e.covariance(2, 2)));
  return sigma_theta <= deg2rad(o.max_sigma_theta_deg) && e.hypotheses.front().weight >= o.min_mode_weight;
}

}  // namespace lineloc
