#include "core/mcl/localizer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/mcl/sensor_model.hpp"
#include "core/mcl/tempering.hpp"

namespace lineloc {

Localizer::Localizer(const LocalizerOptions& options, uint64_t seed, const Executor& executor)
    : options_(options),
      rng_(seed),
      executor_(executor),
      calibration_(options.odometry_calibration),
      scale_(options.odometry_scale),
      history_(options.recovery.stitch_scans) {}

Localizer::~Localizer() = default;

Result<std::unique_ptr<Localizer>> Localizer::create(const LineMap& map, const LocalizerOptions& options,
                                                     uint64_t seed, const Executor& executor) {
  if (Status s = validate(options); !s.ok()) return s.error();
  auto model = SensorModelImpl::create(map, options);
  if (!model.ok()) return model.error();
  std::unique_ptr<Localizer> loc(new Localizer(options, seed, executor));
  loc->model_ = std::move(model.value());
  if (options.likelihood.building_balance.enabled) {
    auto balance = BuildingBalance::build(map, options.likelihood.building_balance);
    if (!balance.ok()) return balance.error();
    loc->balance_ = std::move(*balance);
  }
  if (options.map_correction.enabled) {
    auto correction = MapCorrection::build(map, options.map_correction);
    if (!correction.ok()) return correction.error();
    loc->map_correction_ = std::move(*correction);
  }
  loc->reset(std::nullopt);
  return loc;
}

const DistanceField& Localizer::field() const { return model_->field(); }

void Localizer::learn_map(const ScanSamples& samples, const CorrectionReport& report, bool seeded) {
  // Only a scan the filter trusts teaches the map: one mode holds the posterior, tightly, and no search,
  // injection or pending challenger says the track may be wrong. Learning from a lost track would draw
  // the map after it.
  const Estimate& e = report.estimate;
  if (seeded || report.injected > 0 || !challengers_.poses.empty() || drop_pending_) return;
  if (!e.converged || e.hypotheses.empty() ||
      e.hypotheses.front().weight < options_.estimate.converged_weight)
    return;
  if (report.inject_share >= options_.recovery.min_inject) return;
  const Eigen::Matrix2d position_cov = e.covariance.topLeftCorner<2, 2>();
  const double largest =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(position_cov).eigenvalues().maxCoeff();
  const double limit = options_.map_correction.max_position_sigma;
  if (!(largest <= limit * limit)) return;
  const FieldLikelihood& model = model_->likelihood();
  const std::vector<Box2> moved = map_correction_->learn(
      samples, e.pose, position_cov, [&](const ScanSample& s) { return model.sigma_for_sample(s); });
  rebuild_field(moved);
}

void Localizer::rebuild_field(const std::vector<Box2>& moved) {
  // What a moved building changes reaches the saturation distance from it, and the interior reach beyond
  // (it may hide or uncover a neighbour's wall).
  const double reach = model_->field().saturation_distance() + options_.field.interior_wall_reach +
                       model_->field().resolution();
  for (const Box2& box : moved) model_->rebuild_field(map_correction_->corrected(), box.inflated(reach));
}

void Localizer::reset(const std::optional<InitialPose>& initial) {
  pending_init_ = initial;
  needs_init_ = true;
  ever_converged_ = false;
  last_converged_ = false;
  challengers_ = ParticleSet{};
  challenger_score_.clear();
  challenger_wins_ = 0;
  scans_since_search_ = 0;
  w_slow_ = w_fast_ = 0;
  particles_.clear();
  anchors_.clear();
  prior_.reset();
  history_.clear();
  calibration_.drop_interval();
  scale_.drop_interval();
  drop_pending_ = false;
  drop_share_ = 0;
  last_share_ = 0;
  global_audits_left_ = initial ? 0 : options_.recovery.global_audits;
}

void Localizer::predict(const Pose2& raw_delta) {
  const Pose2 delta = scale_.correct(calibration_.correct(raw_delta));
  history_.advance(delta);
  if (needs_init_) return;  // the start region is searched at the first scan; motion before it is moot
  apply_motion(particles_, delta, options_.motion, rng_);
  prior_.add(delta, options_.motion);
  for (Pose2& c : challengers_.poses) c = c.compose(delta);
}

void Localizer::score(const ScanSamples& samples, const ParticleSet& set, std::vector<double>& out) {
  (void)samples;
  out.resize(set.poses.size());
  model_->score_all(set.poses, out, executor_);
  charge_inside(set, out);
}

void Localizer::charge_inside(const ParticleSet& set, std::vector<double>& out) const {
  if (!(options_.inside_penalty > 0)) return;
  const double per_sample = options_.inside_penalty / options_.tempering.evidence;
  for (size_t i = 0; i < set.poses.size(); ++i) {
    if (model_->field().deep_inside(set.poses[i].x, set.poses[i].y)) out[i] -= per_sample;
  }
}

namespace {

std::vector<Pose2> spawn_around(const std::vector<Candidate>& candidates, int count, double step_xy,
                                double step_theta, std::mt19937_64& rng) {
  std::vector<Pose2> out;
  out.reserve(count);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < count; ++i) {
    const Candidate& c = candidates[static_cast<size_t>(i) % candidates.size()];
    out.push_back({c.pose.x + step_xy * u(rng), c.pose.y + step_xy * u(rng),
                   wrap_angle(c.pose.theta + step_theta * u(rng))});
  }
  return out;
}

double weighted_mean_range(const ScanSamples& samples) {
  double sum = 0, weight = 0;
  for (const ScanSample& s : samples.samples) {
    sum += s.weight * s.range;
    weight += s.weight;
  }
  return weight > 0 ? sum / weight : 0.0;
}

// Indices of the k largest values, largest first.
std::vector<size_t> best_first(const std::vector<double>& values, size_t k) {
  std::vector<size_t> order(values.size());
  std::iota(order.begin(), order.end(), size_t{0});
  k = std::min(k, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<long>(k), order.end(),
                    [&](size_t a, size_t b) { return values[a] > values[b]; });
  order.resize(k);
  return order;
}

SearchRegion whole_map(const DistanceField& field) {
  return SearchRegion{field.map_extent(), std::nullopt, 0};
}

SearchRegion disc_around(const Vec2& centre, double radius) {
  return SearchRegion{Box2{centre.array() - radius, centre.array() + radius}, centre, radius};
}

}  // namespace

void Localizer::seed_from_search(const ScanSamples& samples, CorrectionReport& report) {
  const bool local = pending_init_.has_value();
  const GlobalSearchOptions& so = local ? options_.local_search : options_.global_search;
  SearchRegion region = whole_map(model_->field());
  if (local) {
    const double radius =
        std::max(options_.local_search_sigmas * pending_init_->sigma_xy, 2 * so.position_step);
    region = disc_around(Vec2(pending_init_->x, pending_init_->y), radius);
  }
  std::vector<Candidate> candidates =
      global_search(model_->search_likelihood(), samples, region, so, executor_);
  if (local && pending_init_->theta) {
    // A known heading narrows the candidates to those within 3 sigma of it.
    const double sigma =
        std::max(pending_init_->sigma_theta.value_or(deg2rad(10.0)), deg2rad(so.heading_step_deg));
    std::erase_if(candidates, [&](const Candidate& c) {
      return std::abs(wrap_angle(c.pose.theta - *pending_init_->theta)) > 3 * sigma;
    });
  }
  report.searched = static_cast<int>(candidates.size());
  particles_.clear();
  anchors_.clear();
  if (candidates.empty()) return;  // nothing to seed from (empty scan): try again at the next scan
  for (const Pose2& p : spawn_around(candidates, options_.initial_particles, so.position_step,
                                     deg2rad(so.heading_step_deg), rng_)) {
    double lw = 0;
    if (local && pending_init_->sigma_xy > 0) {
      const double dx = p.x - pending_init_->x, dy = p.y - pending_init_->y;
      lw = -0.5 * (dx * dx + dy * dy) / (pending_init_->sigma_xy * pending_init_->sigma_xy);
    }
    particles_.push_back(p, lw);
  }
  anchors_.assign(particles_.poses.size(), std::nullopt);  // the search's prior is not the motion model's
  needs_init_ = false;
}

PreparedScan Localizer::stitched_cloud(double min_sigma, int max_samples_per_scan) const {
  std::vector<PreparedScan> parts;
  std::vector<Pose2> frames;
  const MotionNoise& m = options_.motion;
  const FieldLikelihood& lik = model_->search_likelihood();
  for (const ScanHistory::Entry& e : history_.entries()) {
    // The odometry's error since the scan, as the motion model has it: a random walk in position and in
    // heading, the heading's part growing with the scan's (typical) range.
    const double root = std::sqrt(e.travelled);
    const double odometry_sigma = std::hypot(
        m.x_per_metre * root, weighted_mean_range(e.samples) * deg2rad(m.theta_deg_per_metre) * root);
    const double sigma = std::max(min_sigma, odometry_sigma);
    parts.push_back(max_samples_per_scan > 0
                        ? lik.prepare(search_samples(e.samples, max_samples_per_scan), sigma)
                        : lik.prepare(e.samples, sigma));
    frames.push_back(e.frame);
  }
  return merge_prepared(parts, frames);
}

void Localizer::score_cloud(const PreparedScan& cloud, const ParticleSet& set, std::vector<double>& out) {
  out.resize(set.poses.size());
  model_->search_likelihood().score_all(cloud, set.poses, out, executor_);
  model_->charge_unseen_wall(set.poses, out, executor_);
  charge_inside(set, out);
}

void Localizer::recover(const ScanSamples& samples, double share, SearchScope scope,
                        CorrectionReport& report) {
  // A scan that sees mostly clutter fits some far place better than the truth; such places do not stay
  // consistent with the odometry. So a challenger must keep winning: a global search nominates the places
  // that beat the tracked fit by min_gain, they travel with the odometry, and only if one of them (or a
  // place near it) beats the tracked fit again at each of the next `confirmations` scans are particles
  // injected there. Challengers are the best of thousands of poses, so "the tracked fit" is the best
  // tracked particle's, not the tracked mean: like with like.
  const RecoveryOptions& rec = options_.recovery;
  // With stitching, every comparison (challengers against the track, nominees against the track) is made
  // on the kept scans at once, the tracked particles included: like with like.
  // A search likelihood of its own compares on the kept scans too, even one: the tracked fit of this scan
  // was taken with the other likelihood.
  const bool stitched = (rec.stitch_scans > 1 && history_.size() > 1) ||
                        (model_->separate_search_likelihood() && history_.size() > 0);
  PreparedScan cloud;
  double track_best = report.fit_best;
  if (stitched) {
    // As many samples in all as one scan has: the comparison costs what a single scan's does.
    cloud = stitched_cloud(0.0, std::max(10, options_.samples.max_samples / history_.size()));
    std::vector<double> tracked;
    score_cloud(cloud, particles_, tracked);
    if (!tracked.empty()) track_best = *std::max_element(tracked.begin(), tracked.end());
  }
  auto fit = [&](const ParticleSet& set, std::vector<double>& out) {
    if (stitched) {
      score_cloud(cloud, set, out);
    } else {
      score(samples, set, out);
    }
  };
  auto search = [&](const SearchRegion& region, const GlobalSearchOptions& so) {
    if (!stitched) return global_search(model_->search_likelihood(), samples, region, so, executor_);
    // Each scan gets half the single-scan budget: the stitched search scores more samples than one scan's
    // search, but not stitch_scans times as many.
    const int per_scan = history_.size() > 1 ? (so.max_samples + 1) / 2 : so.max_samples;
    return global_search(model_->search_likelihood(), stitched_cloud(so.sigma, per_scan), region, so,
                         executor_);
  };
  std::vector<double> ll;
  if (!challengers_.poses.empty()) {
    // Each challenger is followed on its own: the best of its jittered copies (the odometry's error since
    // the last scan) is its pose at this scan, and what it beat the tracked fit by is added to its score.
    // Challengers are ranked by that sum over all the scans since their nomination, not by this scan's fit
    // alone: among hundreds of places one far place fits any one scan best by chance far more often than
    // it fits them all best, and ranking scan by scan let such places push the true one out of the cut.
    const size_t n = challengers_.poses.size();
    const size_t copies = static_cast<size_t>(rec.challenger_jitter) + 1;
    ParticleSet probe;
    std::normal_distribution<double> g(0.0, 1.0);
    for (const Pose2& c : challengers_.poses) {
      probe.push_back(c);
      for (size_t k = 1; k < copies; ++k) {
        probe.push_back(
            {c.x + 0.5 * g(rng_), c.y + 0.5 * g(rng_), wrap_angle(c.theta + deg2rad(3.0) * g(rng_))});
      }
    }
    fit(probe, ll);
    std::vector<Pose2> survivors;
    std::vector<double> totals;  // the summed gain, penalties included, from the nomination to this scan
    double best_gain = -1e300;
    for (size_t j = 0; j < n; ++j) {
      const auto first = ll.begin() + static_cast<long>(j * copies);
      const size_t b = j * copies + static_cast<size_t>(std::max_element(first, first + copies) - first);
      const double gain = ll[b] - track_best;
      best_gain = std::max(best_gain, gain);
      if (gain < rec.min_gain) continue;  // a challenger must beat the track at every scan
      survivors.push_back(probe.poses[b]);
      totals.push_back(challenger_score_[j] + gain);
    }
    report.challenger_gain = best_gain;
    challengers_ = ParticleSet{};
    challenger_score_.clear();
    const int wins = challenger_wins_ + 1;
    challenger_wins_ = 0;
    if (!survivors.empty()) {
      // Negative evidence: the challenger's own visible walls must be confirmed by the scan at least as
      // well as the tracked estimate's are.
      std::vector<double> cov;
      const double cov_track = coverage_beside_track(survivors, cov);
      report.coverage_tracked = cov_track;
      const std::vector<double> unconfirmed = unconfirmed_wall_penalty(survivors, cov);
      for (size_t i = 0; i < survivors.size(); ++i) totals[i] -= unconfirmed[i];
      std::vector<double> ranked(totals.size(), -1e300);
      for (size_t i = 0; i < survivors.size(); ++i) {
        report.coverage_challenger = std::max(report.coverage_challenger, cov[i]);
        if (cov[i] >= cov_track + rec.min_coverage_gain) ranked[i] = totals[i];
      }
      const bool done = wins >= rec.confirmations;
      // Carried on: every confirmed survivor (up to `challengers`); injected around: the best few.
      const size_t keep =
          done ? static_cast<size_t>(rec.inject_centres) : static_cast<size_t>(rec.challengers);
      std::vector<Pose2> centres;
      std::vector<double> centre_totals;
      for (size_t i : best_first(ranked, keep)) {
        if (ranked[i] <= -1e300) break;
        centres.push_back(survivors[i]);
        centre_totals.push_back(totals[i]);
      }
      if (!centres.empty()) {
        if (done) {
          inject_around(centres, centre_totals, share, report);
          return;
        }
        // Not yet: the survivors go on to the next scan.
        for (const Pose2& c : centres) challengers_.push_back(c);
        challenger_score_ = std::move(centre_totals);
        challenger_wins_ = wins;
        report.challengers = challengers_.size();
        return;
      }
    }
  }
  if (scope == SearchScope::kNone) return;
  scans_since_search_ = 0;
  std::vector<Candidate> candidates;
  if (scope == SearchScope::kNearAndWholeMap)
    candidates = search(whole_map(model_->field()), options_.global_search);
  if (rec.near_radius > 0) {
    const std::vector<Candidate> nearby =
        search(disc_around(estimate().pose.translation(), rec.near_radius), rec.near_search);
    candidates.insert(candidates.end(), nearby.begin(), nearby.end());
  }
  report.searched = static_cast<int>(candidates.size());
  if (candidates.empty()) return;
  ParticleSet probe;
  for (const Candidate& c : candidates) probe.push_back(c.pose);
  fit(probe, ll);
  // Carry the best-fitting nominees; the coverage check waits for the confirming scans, where it filters
  // instead of ranking (ranked by coverage, the true place of a kidnap rarely made the cut).
  for (size_t i : best_first(ll, static_cast<size_t>(rec.challengers))) {
    if (ll[i] - track_best < rec.min_gain) break;
    challengers_.push_back(probe.poses[i]);
    challenger_score_.push_back(ll[i] - track_best);
  }
  // A nominee that fits the stitched scans has won them all already, as the odometry places them.
  challenger_wins_ = stitched ? std::min(history_.size() - 1, rec.confirmations - 1) : 0;
  if (!challengers_.poses.empty() && rec.unconfirmed_wall_cost > 0) {
    std::vector<double> cov;
    coverage_beside_track(challengers_.poses, cov);
    const std::vector<double> unconfirmed = unconfirmed_wall_penalty(challengers_.poses, cov);
    for (size_t i = 0; i < unconfirmed.size(); ++i) challenger_score_[i] -= unconfirmed[i];
  }
  report.challengers = challengers_.size();
}

std::vector<double> Localizer::unconfirmed_wall_penalty(const std::vector<Pose2>& poses,
                                                        const std::vector<double>& cov) {
  const double cost = options_.recovery.unconfirmed_wall_cost;
  std::vector<double> out(poses.size(), 0.0);
  if (cost <= 0) return out;
  for (size_t i = 0; i < poses.size(); ++i) {
    const double metres = model_->visible_wall_metres(poses[i].translation());
    out[i] = cost * (1.0 - std::clamp(cov[i], 0.0, 1.0)) * metres;
  }
  return out;
}

double Localizer::coverage_beside_track(const std::vector<Pose2>& poses, std::vector<double>& out) {
  std::vector<Pose2> asked = poses;
  asked.push_back(estimate().pose);
  out.resize(asked.size());
  model_->coverage_all(asked, out, executor_);
  const double track = out.back();
  out.pop_back();
  return track;
}

void Localizer::inject_around(const std::vector<Pose2>& centres, const std::vector<double>& totals,
                              double share, CorrectionReport& report) {
  if (centres.empty()) return;
  const int n = particles_.size();
  const int n_inject = static_cast<int>(std::round(share * n));
  // Keep a posterior-distributed remainder, then append particles around the confirmed challengers. The
  // injected share starts inject_log_penalty nats behind: the new hypotheses still have to earn their place.
  std::vector<double> w;
  normalized_weights(particles_.log_weights, w);
  const std::vector<int> keep = low_variance_indices(w, n - n_inject, rng_);
  ParticleSet next;
  std::vector<std::optional<Pose2>> anchors;
  for (int i : keep) {
    next.push_back(particles_.poses[i]);
    anchors.push_back(anchors_[i]);
  }
  // Each centre's particles also carry what its challenger earned over the confirming scans, relative to
  // the best: the confirmation was a small filter over the challengers, and dropping its result would let
  // this one scan pick among them again (a place lucky at this scan over the one that fitted them all).
  std::vector<Candidate> candidates;
  for (const Pose2& c : centres) candidates.push_back({c, 0.0});
  const double top = *std::max_element(totals.begin(), totals.end());
  const double penalty = options_.recovery.inject_log_penalty;
  const std::vector<Pose2> spawned = spawn_around(candidates, n_inject, 0.5, deg2rad(3.0), rng_);
  for (size_t i = 0; i < spawned.size(); ++i) {  // spawn_around takes the centres in turn
    const double earned = options_.tempering.evidence * (totals[i % centres.size()] - top);
    next.push_back(spawned[i], earned - penalty);
    anchors.push_back(std::nullopt);
  }
  particles_ = std::move(next);
  anchors_ = std::move(anchors);
  report.injected = n_inject;
}

void Localizer::resample(int count) {
  std::vector<double> w;
  normalized_weights(particles_.log_weights, w);
  const Resampled drawn = resample_keeping_modes(particles_, w, count, options_.mode_floor, rng_);
  ParticleSet next;
  std::vector<std::optional<Pose2>> anchors;
  next.poses.reserve(drawn.indices.size());
  for (size_t k = 0; k < drawn.indices.size(); ++k) {
    next.push_back(particles_.poses[drawn.indices[k]], drawn.log_weights[k]);
    anchors.push_back(anchors_[drawn.indices[k]]);
  }
  particles_ = std::move(next);
  anchors_ = std::move(anchors);
}

void Localizer::anchor_particles() {
  anchors_.assign(particles_.poses.begin(), particles_.poses.end());
  prior_.reset();
}

void Localizer::move_step(const ScanSamples& samples, std::vector<double>& ll, double beta) {
  // Metropolis random walk on the tempered likelihood; proposal width follows the cloud's spread.
  const TemperingOptions& t = options_.tempering;
  double mx = 0, my = 0, cs = 0, sn = 0;
  const int n = particles_.size();
  for (const Pose2& p : particles_.poses) {
    mx += p.x;
    my += p.y;
    cs += std::cos(p.theta);
    sn += std::sin(p.theta);
  }
  mx /= n;
  my /= n;
  double vxy = 0;
  for (const Pose2& p : particles_.poses) vxy += (p.x - mx) * (p.x - mx) + (p.y - my) * (p.y - my);
  const double std_xy = std::sqrt(vxy / (2.0 * n));
  const double r = std::hypot(cs, sn) / n;  // mean resultant length
  const double std_theta = std::sqrt(std::max(0.0, -2.0 * std::log(std::max(r, 1e-9))));
  const double sxy = std::clamp(0.5 * std_xy, t.move_min_xy, t.move_max_xy);
  const double st = std::clamp(0.5 * std_theta, deg2rad(t.move_min_theta_deg), deg2rad(t.move_max_theta_deg));
  // A particle under the motion prior proposes no wider than the prior: wider steps would all be refused.
  const double sxy_prior = std::min(sxy, prior_.position_sigma());
  const double st_prior = std::min(st, prior_.heading_sigma());
  auto anchored = [&](int i) { return t.move_prior && anchors_[i].has_value(); };
  ParticleSet proposal;
  proposal.poses.resize(n);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const Pose2& p = particles_.poses[i];
    const double a = anchored(i) ? sxy_prior : sxy, b = anchored(i) ? st_prior : st;
    proposal.poses[i] = {p.x + a * g(rng_), p.y + a * g(rng_), wrap_angle(p.theta + b * g(rng_))};
  }
  std::vector<double> ll_new;
  score(samples, proposal, ll_new);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double k = beta * t.evidence;
  for (int i = 0; i < n; ++i) {
    double log_ratio = k * (ll_new[i] - ll[i]);
    if (anchored(i)) {
      log_ratio += prior_.log_density(*anchors_[i], proposal.poses[i]) -
                   prior_.log_density(*anchors_[i], particles_.poses[i]);
    }
    if (std::log(u(rng_)) < log_ratio) {
      particles_.poses[i] = proposal.poses[i];
      ll[i] = ll_new[i];
    }
  }
}

int Localizer::tempered_update(const ScanSamples& samples, std::vector<double>& ll) {
  const TemperingOptions& t = options_.tempering;
  // The anneal runs from uniform weights to the particles' own weights times the scan's likelihood: the
  // weights they bring (an unresampled posterior, the start search's prior, the penalty of injected
  // particles) are tempered along with the scan. Starting from those weights instead, an injection of
  // particles 12 nats behind is already degenerate before any step: the first resampling between stages
  // discarded the newcomers before the scan could speak for them (a kidnapped robot's true place, found
  // and injected, then lost).
  std::vector<double> prior = std::move(particles_.log_weights);
  particles_.log_weights.assign(prior.size(), 0.0);
  std::vector<double> increment(ll.size());
  auto update_increment = [&] {
    for (size_t i = 0; i < ll.size(); ++i) increment[i] = t.evidence * ll[i] + prior[i];
  };
  update_increment();
  double remaining = 1.0;
  int stages = 0;
  std::vector<double> w;
  while (remaining > 1e-9) {
    ++stages;
    const int n = particles_.size();
    normalized_weights(particles_.log_weights, w);
    // Steps keep the conditional ESS at the target (tempering.hpp).
    const double dbeta =
        stages < t.max_stages ? tempering_step(w, increment, remaining, t.stage_ess) : remaining;
    for (int i = 0; i < n; ++i) particles_.log_weights[i] += dbeta * increment[i];
    remaining -= dbeta;
    if (remaining <= 1e-9) break;
    // Resample, then move: the survivors explore their neighbourhood under the tempered likelihood.
    std::vector<double> wn;
    normalized_weights(particles_.log_weights, wn);
    const Resampled drawn = resample_keeping_modes(particles_, wn, n, options_.mode_floor, rng_);
    ParticleSet next;
    std::vector<std::optional<Pose2>> anchors;
    std::vector<double> ll_next, prior_next;
    for (size_t k = 0; k < drawn.indices.size(); ++k) {
      const int i = drawn.indices[k];
      next.push_back(particles_.poses[i], drawn.log_weights[k]);
      anchors.push_back(anchors_[i]);
      ll_next.push_back(ll[i]);
      prior_next.push_back(prior[i]);
    }
    particles_ = std::move(next);
    anchors_ = std::move(anchors);
    ll = std::move(ll_next);
    prior = std::move(prior_next);
    move_step(samples, ll, 1.0 - remaining);
    update_increment();
  }
  return stages;
}

CorrectionReport Localizer::correct(const OmniScan& scan) {
  CorrectionReport report;
  ScanSamples samples = make_scan_samples(scan, options_.samples);
  // Which building each sample belongs to is read at the predicted estimate, and only when one mode holds
  // the posterior: a spread or multi-modal cloud has no one pose to read it at.
  if (balance_ && !needs_init_ && particles_.size() > 0) {
    const Estimate predicted = estimate();
    if (!predicted.hypotheses.empty() &&
        predicted.hypotheses.front().weight >= options_.estimate.converged_weight) {
      const FieldLikelihood field_model(model_->field(), options_.likelihood);
      balance_->apply(samples, predicted.pose,
                      [&](const ScanSample& s) { return field_model.sigma_for_sample(s); });
    }
  }
  report.samples = static_cast<int>(samples.samples.size());
  if (samples.samples.empty()) {
    report.estimate = estimate();
    return report;
  }
  model_->prepare(scan, samples);
  history_.add(samples);
  const bool seeded = needs_init_;
  if (needs_init_) {
    seed_from_search(samples, report);
    if (needs_init_) {
      report.estimate = estimate();
      return report;
    }
  }
  std::vector<double> ll;
  score(samples, particles_, ll);
  {
    std::vector<double> w;
    normalized_weights(particles_.log_weights, w);
    double fit = 0;
    for (size_t i = 0; i < w.size(); ++i) fit += w[i] * ll[i];
    report.fit = fit;
    report.fit_best = ll.empty() ? fit : *std::max_element(ll.begin(), ll.end());
  }
  const RecoveryOptions& rec = options_.recovery;
  ++scans_since_search_;
  const bool audit = rec.audit_every > 0 && scans_since_search_ >= rec.audit_every;
  if (rec.enabled && (ever_converged_ || audit || drop_pending_)) {
    if (ever_converged_) {
      const double w_avg = std::exp(report.fit);
      w_slow_ = w_slow_ == 0 ? w_avg : w_slow_ + rec.alpha_slow * (w_avg - w_slow_);
      w_fast_ = w_fast_ == 0 ? w_avg : w_fast_ + rec.alpha_fast * (w_avg - w_fast_);
      report.inject_share = std::max(0.0, 1.0 - w_fast_ / w_slow_);
    }
    bool pending = !challengers_.poses.empty();
    const bool drop = report.inject_share >= rec.min_inject;
    // The track is in doubt: what it taught the map may be the wrong place's, and would make that place
    // fit better for the search that is about to judge it.
    if (drop && map_correction_) rebuild_field(map_correction_->revert());
    // A start without an initial pose audits the whole map (its first search saw one scan only).
    const bool global_audit = audit && global_audits_left_ > 0;
    const bool wanted = drop || pending || audit || drop_pending_;
    if (wanted) report.visible_wall = model_->visible_wall_metres(estimate().pose.translation());
    // Where the estimate sees little wall, its poor fit says nothing, so no new search starts there. Pending
    // challengers are still confirmed: they were nominated where the map spoke, and dropping them whenever
    // the lost track wanders into open ground threw away the true place one scan before its injection.
    // An audit without a drop searches near the estimate only: the whole-map search costs seconds, and a
    // filter that locked onto a wrong place at the start is still near the start region.
    SearchScope scope = SearchScope::kNone;
    if (report.visible_wall >= rec.min_visible_wall) {
      scope = drop ? SearchScope::kNearAndWholeMap : SearchScope::kNearEstimate;
    }
    if (global_audit) scope = SearchScope::kNearAndWholeMap;  // the estimate may be anywhere, open ground too
    double share = report.inject_share;
    const double last_share = last_share_;
    last_share_ = report.inject_share;
    if (rec.stitch_scans > 1) {
      // The scans before a drop may be from before a kidnap: start the stitched window at the drop and
      // search once it holds stitch_scans scans. Meanwhile the filter tracks as before. A much larger drop
      // while the window fills or challengers are being confirmed starts it again: the first was a false
      // alarm, or the kidnap came after it, and what was nominated before it is forgotten.
      const bool busy = drop_pending_ || pending;
      const bool larger = report.inject_share >= last_share + rec.restart_share_rise;
      if (drop && scope != SearchScope::kNone && (!busy || larger)) {
        history_.keep_newest(1);
        drop_pending_ = true;
        drop_share_ = report.inject_share;
        challengers_ = ParticleSet{};
        challenger_score_.clear();
        challenger_wins_ = 0;
        pending = false;
      }
      if (drop_pending_ && !pending) {
        if (history_.size() < rec.stitch_scans) {
          scope = SearchScope::kNone;
        } else {
          scope = SearchScope::kNearAndWholeMap;
          share = std::max(share, drop_share_);
          drop_pending_ = false;
        }
      }
    }
    if (wanted && (pending || scope != SearchScope::kNone)) {
      if (global_audit && scope == SearchScope::kNearAndWholeMap) --global_audits_left_;
      recover(samples, std::clamp(share, rec.min_inject, rec.max_inject), scope, report);
      if (report.injected > 0) {
        score(samples, particles_, ll);
        w_fast_ = w_slow_;  // one injection per drop; the averages restart from the new particle set
      }
    }
  }
  report.stages = tempered_update(samples, ll);
  std::vector<double> w;
  normalized_weights(particles_.log_weights, w);
  // Resample when the weights have degenerated, and also when the posterior has become so focused that
  // the KLD bound asks for far fewer particles than there are: a converged filter tracks on a few
  // thousand particles instead of carrying the start's twenty thousand along.
  const std::vector<int> probe = low_variance_indices(w, particles_.size(), rng_);
  const int wanted = kld_particle_count(occupied_bins(particles_, probe, options_.kld), options_.kld);
  // Shrinking waits for convergence: a multi-modal posterior right after the start search keeps its
  // particles until the wrong modes have died out.
  const bool shrink = last_converged_ && wanted < options_.tempering.shrink_below * particles_.size();
  if (effective_sample_size(w) < options_.tempering.resample_ess * particles_.size() || shrink) {
    resample(wanted);
  }
  report.estimate = estimate();
  {
    const Estimate& e = report.estimate;
    const bool trusted = trusted_for_calibration(e, options_.calibration_trust);
    const bool jumped = seeded || report.injected > 0;
    calibration_.observe(e.pose, std::sqrt(std::max(0.0, e.covariance(2, 2))), trusted, jumped);
    scale_.observe(e.pose, e.covariance.topLeftCorner<2, 2>(), trusted, jumped);
    report.odometry_drift = calibration_.drift_per_metre();
    report.odometry_turn_scale = calibration_.turn_scale();
    report.odometry_scale = scale_.scale();
  }
  if (map_correction_) {
    if (seeded || report.injected > 0) map_correction_->mark();  // a new track starts
    learn_map(samples, report, seeded);
    report.buildings_moved = map_correction_->buildings_moved();
  }
  last_converged_ = report.estimate.converged;
  if (report.estimate.converged) ever_converged_ = true;
  anchor_particles();
  return report;
}

Estimate Localizer::estimate() const {
  if (particles_.size() == 0) return Estimate{};
  return estimate_posterior(particles_, options_.estimate);
}

}  // namespace lineloc
