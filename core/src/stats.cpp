#include "stats.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <numeric>

namespace hebbsim {

namespace {

double t_quantile(int df, double p) {
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Sample standard deviation and the 95 % t interval around `centre`.
OverSeeds interval(double centre, const std::vector<double>& deviations) {
  OverSeeds o;
  o.mean = centre;
  o.seeds = static_cast<int>(deviations.size());
  if (o.seeds < 2) return o;
  double ss = 0;
  for (double d : deviations) ss += d * d;
  o.sd = std::sqrt(ss / (o.seeds - 1));
  const double half = t_quantile(o.seeds - 1, 0.975) * o.sd / std::sqrt(double(o.seeds));
  o.lo = centre - half, o.hi = centre + half;
  return o;
}

}  // namespace

OverSeeds over_seeds(const std::vector<double>& per_seed) {
  if (per_seed.empty()) return {};
  const double m = mean(per_seed);
  std::vector<double> dev;
  for (double v : per_seed) dev.push_back(v - m);
  return interval(m, dev);
}

OverSeeds ratio_over_seeds(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || x.size() != y.size()) return {};
  const double mx = mean(x), my = mean(y);
  if (mx <= 0) return {};
  const double r = my / mx;
  std::vector<double> z;  // each seed's contribution to the ratio's error
  for (size_t s = 0; s < x.size(); ++s) z.push_back((y[s] - r * x[s]) / mx);
  OverSeeds o = interval(r, z);
  return o;
}

double mcnemar_exact(int b, int c) {
  if (b + c == 0) return 1.0;
  const boost::math::binomial_distribution<double> split(b + c, 0.5);
  return std::min(1.0, 2 * boost::math::cdf(split, std::min(b, c)));
}

int seeds_to_detect(double delta, double sd) {
  if (!(sd >= 0) || !(delta > 0)) return -1;
  for (int s = 2; s <= 100000; ++s) {
    const double need = (t_quantile(s - 1, 0.975) + t_quantile(s - 1, 0.80)) * sd / std::sqrt(s);
    if (need <= delta) return s;
  }
  return -1;
}

}  // namespace hebbsim
