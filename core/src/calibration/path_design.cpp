#include "rinscal/calibration/path_design.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <thread>
#include <utility>

namespace rinscal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double rate_of(const DesignConstraints& c) {
  return c.rate_deg_s > 0.0 ? c.rate_deg_s : c.gimbal.max_rate_deg_s;
}
double accel_of(const DesignConstraints& c) {
  return c.accel_deg_s2 > 0.0 ? c.accel_deg_s2 : c.gimbal.max_accel_deg_s2;
}

double rotation_s(const DesignConstraints& c, double angle_deg) {
  RotationStep s;
  s.angle_deg = angle_deg;
  s.rate_deg_s = rate_of(c);
  s.accel_deg_s2 = accel_of(c);
  return step_duration_s(s);
}

// A uniform index below n from the generator. std::mt19937_64's sequence is
// fixed by the standard but the <random> distributions are not, so the
// mapping is ours: designs stay the same across standard libraries.
int pick(std::mt19937_64& rng, std::size_t n) { return static_cast<int>(rng() % n); }

// A plan in dwell-grid units: dwell i lasts min_dwell + units[i] * grid; the
// time left below one grid unit goes to the last dwell.
struct Candidate {
  std::vector<PlannedRotation> rotations;
  std::vector<int> units;  // rotations.size() + 1
};

// The local search for one session length.
class Search {
 public:
  Search(const SigmaPredictor& predictor, const DesignSettings& st, double duration_s,
         const std::atomic<bool>* stop, long& evaluations)
      : predictor_(predictor),
        st_(st),
        c_(st.constraints),
        duration_s_(duration_s),
        stop_(stop),
        evaluations_(evaluations) {
    for (GimbalAxis axis : {GimbalAxis::Outer, GimbalAxis::Inner})
      for (double a : c_.angles_deg) choices_.push_back({axis, a});
    threads_ =
        st.threads > 0 ? st.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }

  bool stopped() const { return stop_ && stop_->load(std::memory_order_relaxed); }

  // Grid units of time left over the minimum dwells and the rotations; -1 when they do not fit.
  int free_units(const std::vector<PlannedRotation>& rotations) const {
    double t = duration_s_ - static_cast<double>(rotations.size() + 1) * c_.min_dwell_s;
    for (const PlannedRotation& r : rotations) t -= rotation_s(c_, r.angle_deg);
    return t < -1e-9 ? -1 : static_cast<int>(std::floor(t / c_.dwell_grid_s + 1e-9));
  }

  PathPlan plan_of(const Candidate& cand) const {
    PathPlan plan;
    plan.rotations = cand.rotations;
    double used = 0.0;
    for (int u : cand.units) {
      plan.dwells_s.push_back(c_.min_dwell_s + u * c_.dwell_grid_s);
      used += plan.dwells_s.back();
    }
    for (const PlannedRotation& r : cand.rotations) used += rotation_s(c_, r.angle_deg);
    plan.dwells_s.back() += std::max(0.0, duration_s_ - used);
    return plan;
  }

  // The scores of many candidates, on all threads. The maps they need and
  // the predictor does not keep yet are built first, on this thread and in
  // the candidates' order, so each score is a pure function of the
  // candidates scored so far and the result does not depend on the thread count.
  std::vector<double> score_all(const std::vector<Candidate>& cands) {
    std::vector<RotationPath> paths;
    for (const Candidate& c : cands) paths.push_back(plan_path(plan_of(c), c_, std::string()));
    predictor_.prepare(paths, threads_);
    std::vector<double> out(cands.size(), kInfinity);
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i; (i = next.fetch_add(1)) < cands.size();)
        if (!stopped()) out[i] = worst_sigma_ratio(st_.limits, predictor_.predict(paths[i]));
    };
    std::vector<std::thread> pool;
    const int extra = std::min(threads_, static_cast<int>(cands.size())) - 1;
    for (int t = 0; t < extra; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    evaluations_ += static_cast<long>(cands.size());
    return out;
  }

  // Brings the units to what the rotations leave (after a change of them):
  // added or taken one at a time at random dwells. False when the rotations do not fit.
  bool rebalance(Candidate& cand, std::mt19937_64& rng) const {
    const int target = free_units(cand.rotations);
    if (target < 0) return false;
    int sum = 0;
    for (int u : cand.units) sum += u;
    for (; sum < target; ++sum) ++cand.units[pick(rng, cand.units.size())];
    for (; sum > target; --sum) {
      // From a random dwell on, the first that has a unit to give.
      std::size_t i = pick(rng, cand.units.size());
      while (cand.units[i] == 0) i = (i + 1) % cand.units.size();
      --cand.units[i];
    }
    return true;
  }

  PlannedRotation random_rotation(std::mt19937_64& rng) const { return choices_[pick(rng, choices_.size())]; }

  Candidate random_candidate(std::mt19937_64& rng) const {
    int fit = 0;  // rotations of the shortest angle that fit
    while (fit < c_.max_rotations && free_units(std::vector<PlannedRotation>(fit + 1, shortest())) >= 0)
      ++fit;
    Candidate cand;
    const int n = 1 + pick(rng, std::max(1, fit));
    for (int k = 0; k < n; ++k) cand.rotations.push_back(random_rotation(rng));
    while (free_units(cand.rotations) < 0) cand.rotations.pop_back();  // long angles that did not fit
    cand.units.assign(cand.rotations.size() + 1, 0);
    rebalance(cand, rng);
    return cand;
  }

  // A warm start: the plan of another length, its last rotations dropped until it fits.
  Candidate fitted(const PathPlan& plan, std::mt19937_64& rng) const {
    Candidate cand;
    cand.rotations = plan.rotations;
    while (cand.rotations.size() > 1 && free_units(cand.rotations) < 0) cand.rotations.pop_back();
    for (std::size_t i = 0; i <= cand.rotations.size(); ++i)
      cand.units.push_back(
          static_cast<int>(std::floor((plan.dwells_s[i] - c_.min_dwell_s) / c_.dwell_grid_s + 1e-9)));
    // Units beyond what this length leaves are taken back by rebalance.
    for (int& u : cand.units) u = std::max(0, u);
    if (!rebalance(cand, rng)) return random_candidate(rng);
    return cand;
  }

  // One random move; false when it does not apply or the result does not fit.
  bool mutate(Candidate& cand, std::mt19937_64& rng) const {
    const std::size_t n = cand.rotations.size();
    switch (pick(rng, 5)) {
      case 0: {  // another rotation in one place
        const std::size_t k = pick(rng, n);
        const PlannedRotation r = random_rotation(rng);
        if (r == cand.rotations[k]) return false;
        cand.rotations[k] = r;
        break;
      }
      case 1: {  // dwell time from one dwell to another
        const std::size_t i = pick(rng, n + 1), j = pick(rng, n + 1);
        if (i == j || cand.units[i] == 0) return false;
        const int m = 1 + pick(rng, std::max(1, cand.units[i] / 2));
        cand.units[i] -= m;
        cand.units[j] += m;
        return true;
      }
      case 2: {  // a rotation more, with a minimum dwell after it
        if (static_cast<int>(n) >= c_.max_rotations) return false;
        const std::size_t k = pick(rng, n + 1);
        cand.rotations.insert(cand.rotations.begin() + static_cast<long>(k), random_rotation(rng));
        cand.units.insert(cand.units.begin() + static_cast<long>(k) + 1, 0);
        break;
      }
      case 3: {  // a rotation less, its two dwells joined
        if (n <= 1) return false;
        const std::size_t k = pick(rng, n);
        cand.rotations.erase(cand.rotations.begin() + static_cast<long>(k));
        cand.units[k] += cand.units[k + 1];
        cand.units.erase(cand.units.begin() + static_cast<long>(k) + 1);
        break;
      }
      default: {  // two neighbouring rotations swapped
        if (n < 2) return false;
        const std::size_t k = pick(rng, n - 1);
        if (cand.rotations[k] == cand.rotations[k + 1]) return false;
        std::swap(cand.rotations[k], cand.rotations[k + 1]);
        return true;
      }
    }
    return rebalance(cand, rng);
  }

  // Hill climbing: each iteration scores `candidates` mutations of the
  // current plan and moves to the best when it improves. The first of equal
  // scores wins, so ties break the same way on any number of threads.
  std::pair<Candidate, double> climb(Candidate current, std::mt19937_64& rng,
                                     const std::function<void(double, double)>& report) {
    double cost = score_all({current})[0];
    for (int it = 0; it < st_.iterations && !stopped(); ++it) {
      std::vector<Candidate> mutants;
      for (int k = 0; k < st_.candidates; ++k) {
        Candidate m = current;
        // A handful of tries for a move that applies (all fail only on degenerate plans).
        for (int tries = 0; tries < 20; ++tries) {
          m = current;
          if (mutate(m, rng)) break;
        }
        mutants.push_back(std::move(m));
      }
      const std::vector<double> scores = score_all(mutants);
      const auto best = std::min_element(scores.begin(), scores.end());
      if (*best < cost) {
        cost = *best;
        current = mutants[static_cast<std::size_t>(best - scores.begin())];
      }
      report(static_cast<double>(it + 1) / st_.iterations, cost);
    }
    return {current, cost};
  }

  // The best plan of the starts (the first a warm start when given).
  std::pair<Candidate, double> run(std::uint64_t seed, const std::optional<PathPlan>& warm,
                                   const std::function<void(double, double)>& report) {
    std::mt19937_64 rng(seed);
    std::pair<Candidate, double> best{{}, kInfinity};
    for (int s = 0; s < st_.starts && !stopped(); ++s) {
      const Candidate start = s == 0 && warm ? fitted(*warm, rng) : random_candidate(rng);
      const auto climbed = climb(start, rng, [&](double f, double cost) {
        report((s + f) / st_.starts, std::min(cost, best.second));
      });
      if (climbed.second < best.second) best = climbed;
    }
    return best;
  }

 private:
  PlannedRotation shortest() const {
    PlannedRotation r{GimbalAxis::Outer, c_.angles_deg.front()};
    for (double a : c_.angles_deg)
      if (std::abs(a) < std::abs(r.angle_deg)) r.angle_deg = a;
    return r;
  }

  const SigmaPredictor& predictor_;
  const DesignSettings& st_;
  const DesignConstraints& c_;
  double duration_s_;
  const std::atomic<bool>* stop_;
  long& evaluations_;
  std::vector<PlannedRotation> choices_;
  int threads_ = 1;
};

std::string format_s(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

RotationPath plan_path(const PathPlan& plan, const DesignConstraints& c, const std::string& name) {
  RotationPath path;
  path.name = name;
  double t = plan.dwells_s.front();
  for (std::size_t k = 0; k < plan.rotations.size(); ++k) {
    RotationStep s;
    s.start_s = t;
    s.axis = plan.rotations[k].axis;
    s.angle_deg = plan.rotations[k].angle_deg;
    s.rate_deg_s = rate_of(c);
    s.accel_deg_s2 = accel_of(c);
    path.steps.push_back(s);
    t += step_duration_s(s) + plan.dwells_s[k + 1];
  }
  path.end_s = t;
  return path;
}

double shortest_plan_s(const DesignConstraints& c) {
  double rotation = kInfinity;
  for (double a : c.angles_deg) rotation = std::min(rotation, rotation_s(c, a));
  return 2.0 * c.min_dwell_s + rotation;
}

double worst_sigma_ratio(const AcceptanceLimits& limits, const ImuErrors& sigma) {
  const CalibVector s = sigma.to_vector();
  double worst = -kInfinity;
  for (int i = 0; i < kNumCalibParams; ++i)
    if (const auto max = limits.limit_for(i).max_sigma) worst = std::max(worst, s[i] / *max);
  return worst == -kInfinity ? kInfinity : worst;
}

PathDesign design_path(const Site& site, const DesignSettings& st,
                       const std::function<void(const DesignProgress&)>& progress,
                       const std::atomic<bool>* stop) {
  PathDesign out;
  const DesignConstraints& c = st.constraints;
  if (c.angles_deg.empty() || c.min_dwell_s <= 0.0 || c.dwell_grid_s <= 0.0 || c.max_rotations < 1) {
    out.error = "the design constraints need rotation angles, a positive minimum dwell and dwell grid";
    return out;
  }
  if (rate_of(c) > c.gimbal.max_rate_deg_s || accel_of(c) > c.gimbal.max_accel_deg_s2) {
    out.error = "the rotation rate or acceleration exceeds the gimbal's limits";
    return out;
  }
  if (!std::isfinite(worst_sigma_ratio(st.limits, ImuErrors{}))) {
    out.error = "the acceptance limits set no maximum 1-sigma: there is nothing to design for";
    return out;
  }
  const double shortest = shortest_plan_s(c);
  if (c.duration_s && *c.duration_s < shortest) {
    out.error = "a session of " + format_s(*c.duration_s) + " s is too short: a path needs at least " +
                format_s(std::ceil(shortest)) + " s (two dwells of " + format_s(c.min_dwell_s) +
                " s and a rotation)";
    return out;
  }
  // As short as possible: the multiples of duration_step_s from the
  // shortest plan up to longest_s, searched by doubling the length until
  // one meets the limits, then bisecting below it (short lengths score
  // fast, so the search starts there). Both assume that a longer session
  // does at least as well: true of the best path, nearly so of a search's.
  long first = 0, last = 0;
  if (!c.duration_s) {
    first = static_cast<long>(std::ceil(shortest / c.duration_step_s - 1e-9));
    last = static_cast<long>(std::floor(c.longest_s / c.duration_step_s + 1e-9));
    if (last < first) {
      out.error = "the longest session (" + format_s(c.longest_s) + " s) is shorter than any path (" +
                  format_s(std::ceil(shortest)) + " s)";
      return out;
    }
  }
  // For the progress: the doublings and the bisection, about log2 of the range each.
  const int searches =
      c.duration_s ? 1
                   : 1 + 2 * static_cast<int>(std::ceil(std::log2(last / static_cast<double>(first) + 1.0)));
  int search_index = 0;
  std::optional<PathPlan> warm;
  // The search's prediction, kept over all lengths: their paths share dwells and rotations.
  SigmaPredictionSettings search_prediction = st.prediction;
  search_prediction.dwell_step_s = st.search_dwell_step_s;
  const SigmaPredictor predictor(site, search_prediction);
  // One session length: the search, then its best plan scored at the prediction's own step.
  const auto design_for = [&](long units) {
    const double duration = c.duration_s ? *c.duration_s : static_cast<double>(units) * c.duration_step_s;
    Search search(predictor, st, duration, stop, out.evaluations);
    const std::uint64_t seed =
        st.seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(duration * 1000.0);
    const auto best = search.run(seed, warm, [&](double f, double cost) {
      if (progress) progress({std::min(1.0, (search_index + f) / searches), duration, cost});
    });
    ++search_index;
    PathDesign d;
    d.cancelled = search.stopped();
    if (d.cancelled) return d;
    d.ok = true;
    d.plan = search.plan_of(best.first);
    d.path = plan_path(d.plan, c, "Designed: " + format_s(duration) + " s");
    d.path.end_s = duration;  // what the plan fills; the sum of its parts may differ by rounding
    d.sigma = predict_calibration_sigma(d.path, site, st.prediction);
    d.worst_ratio = worst_sigma_ratio(st.limits, d.sigma);
    d.meets_limits = d.worst_ratio <= 1.0;
    warm = d.plan;  // the next length starts from this plan
    return d;
  };
  const auto finish = [&](PathDesign d) {
    d.evaluations = out.evaluations;
    if (progress && !d.cancelled) progress({1.0, d.path.end_s, d.worst_ratio});
    return d;
  };
  if (c.duration_s) return finish(design_for(0));

  PathDesign best;
  long below = first;  // every length below this one failed (or is shorter than any plan)
  for (long k = first;; k = std::min(last, 2 * k)) {
    PathDesign d = design_for(k);
    if (d.cancelled || d.meets_limits || k == last) {
      if (d.cancelled || !d.meets_limits) return finish(d);
      best = std::move(d);
      break;
    }
    below = k + 1;
  }
  // Bisection in [below, best): best is the shortest length known to meet the limits.
  for (long hi = static_cast<long>(std::llround(best.path.end_s / c.duration_step_s)); below < hi;) {
    const long mid = below + (hi - below) / 2;
    PathDesign d = design_for(mid);
    if (d.cancelled) return finish(d);
    if (d.meets_limits) {
      best = std::move(d);
      hi = mid;
    } else {
      below = mid + 1;
    }
  }
  return finish(best);
}

}  // namespace rinscal
