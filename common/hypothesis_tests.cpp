#include "common/hypothesis_tests.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "common/portable_math.hpp"
#include "common/stats.hpp"

namespace forage {
namespace {

// log Gamma(x) for x > 0: Lanczos (g = 7, 9 terms), about 1e-15 relative.
double log_gamma(double x) {
  constexpr double kCoefficients[9] = {
      0.99999999999980993,  676.5203681218851,     -1259.1392167224028,
      771.32342877765313,   -176.61502916214059,   12.507343278686905,
      -0.13857109526572012, 9.9843695780195716e-6, 1.5056327351493116e-7};
  if (x < 0.5) {  // reflection: Gamma(x) Gamma(1 - x) = pi / sin(pi x)
    return pmath::log(std::numbers::pi / std::abs(pmath::sin(std::numbers::pi * x))) -
           log_gamma(1.0 - x);
  }
  x -= 1.0;
  double a = kCoefficients[0];
  for (int i = 1; i < 9; ++i) a += kCoefficients[i] / (x + i);
  const double t = x + 7.5;
  return 0.5 * pmath::log(2.0 * std::numbers::pi) + (x + 0.5) * pmath::log(t) - t + pmath::log(a);
}

// Modified Lentz evaluation of a continued fraction b0 + a1 / (b1 + a2 / (b2 + ...)) whose
// terms `term(k)` gives as {a_k, b_k}, k >= 1 (b0 = 0... callers fold it in).
template <typename Term>
double continued_fraction(Term term) {
  constexpr double kTiny = 1e-300, kEpsilon = 1e-16;
  double f = kTiny, c = f, d = 0.0;
  for (int k = 1; k < 100000; ++k) {
    const auto [a, b] = term(k);
    d = b + a * d;
    d = std::abs(d) < kTiny ? 1.0 / kTiny : 1.0 / d;
    c = b + a / c;
    if (std::abs(c) < kTiny) c = kTiny;
    const double delta = c * d;
    f *= delta;
    if (std::abs(delta - 1.0) < kEpsilon) return f;
  }
  throw std::runtime_error("continued fraction did not converge");
}

// The regularised incomplete beta function I_x(a, b).
double incomplete_beta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - incomplete_beta(1.0 - x, b, a);
  const double front = pmath::exp(log_gamma(a + b) - log_gamma(a) - log_gamma(b) +
                                  a * pmath::log(x) + b * pmath::log(1.0 - x)) /
                       a;
  // I_x(a, b) = front / (1 + d1 / (1 + d2 / (1 + ...))), d_2m and d_2m+1 as in Numerical
  // Recipes' betacf.
  const double fraction = continued_fraction([&](int k) {
    if (k == 1) return std::pair{1.0, 1.0};
    const int j = k - 1;
    const int m = j / 2;
    const double d = j % 2 == 0 ? m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m))
                                : -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
    return std::pair{d, 1.0};
  });
  return front * fraction;
}

// The regularised upper incomplete gamma function Q(a, x).
double upper_incomplete_gamma(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double front = pmath::exp(-x + a * pmath::log(x) - log_gamma(a));
  if (x < a + 1.0) {  // the series of P(a, x)
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000 && std::abs(term) > std::abs(sum) * 1e-17; ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return 1.0 - front * sum;
  }
  // Q(a, x) = front / (x + 1 - a - 1 (1 - a) / (x + 3 - a - 2 (2 - a) / (x + 5 - a - ...)))
  return front * continued_fraction([&](int k) {
           if (k == 1) return std::pair{1.0, x + 1.0 - a};
           const double n = k - 1;
           return std::pair{-n * (n - a), x + 2.0 * n + 1.0 - a};
         });
}

// P(U <= u) for samples of m and n values without ties: the number of m-subsets of ranks
// 1..m+n by rank sum, counted in doubles (C(99, 49) ~ 5e28 is well within range).
double exact_u_cdf(double u, int m, int n) {
  const int total = m + n;
  const int max_sum = m * (2 * total - m + 1) / 2;
  std::vector<std::vector<double>> ways(m + 1, std::vector<double>(max_sum + 1, 0.0));
  ways[0][0] = 1.0;
  for (int rank = 1; rank <= total; ++rank) {
    for (int k = std::min(rank, m); k >= 1; --k) {
      for (int s = max_sum; s >= rank; --s) ways[k][s] += ways[k - 1][s - rank];
    }
  }
  const double all = std::accumulate(ways[m].begin(), ways[m].end(), 0.0);
  const int min_sum = m * (m + 1) / 2;
  double below = 0.0;
  for (int s = min_sum; s <= max_sum && s - min_sum <= u; ++s) below += ways[m][s];
  return below / all;
}

}  // namespace

double normal_cdf(double z) {
  // Phi(z) = erfc(-z / sqrt 2) / 2, erfc(x) = Q(1/2, x^2) for x >= 0.
  const double x = -z / std::numbers::sqrt2;
  const double erfc =
      x >= 0 ? upper_incomplete_gamma(0.5, x * x) : 2.0 - upper_incomplete_gamma(0.5, x * x);
  return 0.5 * erfc;
}

double student_t_cdf(double t, double df) {
  const double tail = 0.5 * incomplete_beta(df / (df + t * t), 0.5 * df, 0.5);
  return t >= 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double probability, double df) {
  if (!(probability > 0.0 && probability < 1.0) || !(df > 0.0)) {
    throw std::invalid_argument("student_t_quantile: probability in (0, 1), df > 0");
  }
  if (probability < 0.5) return -student_t_quantile(1.0 - probability, df);
  double lo = 0.0, hi = 1.0;
  while (student_t_cdf(hi, df) < probability) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < probability ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Interval mean_ci95(std::span<const double> xs) {
  return mean_ci95(summarize(xs));
}

Interval mean_ci95(const Summary& s) {
  if (s.n < 2) return {s.mean, s.mean};
  const double half = student_t_quantile(0.975, static_cast<double>(s.n - 1)) * s.stddev /
                      std::sqrt(static_cast<double>(s.n));
  return {s.mean - half, s.mean + half};
}

Interval difference_ci95(std::span<const double> a, std::span<const double> b) {
  if (a.size() < 2 || b.size() < 2) {
    throw std::invalid_argument("difference_ci95: needs two values in each sample");
  }
  const Summary sa = summarize(a), sb = summarize(b);
  const double d = sa.mean - sb.mean;
  const double va = sa.stddev * sa.stddev / a.size(), vb = sb.stddev * sb.stddev / b.size();
  const double se2 = va + vb;
  if (se2 == 0.0) return {d, d};
  const double df = se2 * se2 / (va * va / (a.size() - 1.0) + vb * vb / (b.size() - 1.0));
  const double half = student_t_quantile(0.975, df) * std::sqrt(se2);
  return {d - half, d + half};
}

RankTest mann_whitney_u(std::span<const double> a, std::span<const double> b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("mann_whitney_u: an empty sample");
  const int m = static_cast<int>(a.size()), n = static_cast<int>(b.size());
  RankTest r;
  for (const double x : a) {
    for (const double y : b) r.u += x > y ? 1.0 : (x == y ? 0.5 : 0.0);
  }
  // Tie groups over both samples, for the variance correction.
  std::vector<double> all(a.begin(), a.end());
  all.insert(all.end(), b.begin(), b.end());
  std::sort(all.begin(), all.end());
  double tie_term = 0.0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j] == all[i]) ++j;
    const double t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  const double mn = static_cast<double>(m) * n;
  if (m < 50 && n < 50 && tie_term == 0.0) {
    r.exact = true;
    // The distribution is symmetric about mn / 2: the far tail is the near one mirrored.
    r.p = std::min(1.0, 2.0 * exact_u_cdf(std::min(r.u, mn - r.u), m, n));
    return r;
  }
  const double total = m + n;
  const double sigma = std::sqrt(mn / 12.0 * ((total + 1.0) - tie_term / (total * (total - 1.0))));
  if (sigma == 0.0) return r;  // every value tied: no evidence either way
  double z = r.u - mn / 2.0;
  z = (z - (z > 0 ? 0.5 : (z < 0 ? -0.5 : 0.0))) / sigma;
  r.p = std::min(1.0, 2.0 * std::min(normal_cdf(z), 1.0 - normal_cdf(z)));
  return r;
}

std::vector<double> holm_adjust(std::span<const double> p) {
  const std::size_t k = p.size();
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return p[i] < p[j]; });
  std::vector<double> adjusted(k);
  double running = 0.0;
  for (std::size_t r = 0; r < k; ++r) {
    running = std::max(running, std::min(1.0, static_cast<double>(k - r) * p[order[r]]));
    adjusted[order[r]] = running;
  }
  return adjusted;
}

}  // namespace forage
