#include "reference/de_hoog_inversion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace riley::reference {

using LongComplex = std::complex<long double>;

double de_hoog_inverse(const LaplaceTransform& transform, double t, const DeHoogOptions& options) {
  if (!(t > 0.0)) throw std::invalid_argument("de_hoog_inverse: t must be > 0");
  if (options.terms < 1) throw std::invalid_argument("de_hoog_inverse: at least one term");
  const int M = options.terms;
  const int samples = 2 * M + 1;
  const long double time = t;
  const long double T = options.period_factor * time;
  const long double gamma =
      options.abscissa - std::log(static_cast<long double>(options.tolerance)) / (2.0L * T);
  const long double pi = std::numbers::pi_v<long double>;

  // Power-series coefficients a_k = F(γ + ikπ/T), a_0 halved.
  std::vector<LongComplex> a(samples);
  for (int k = 0; k < samples; ++k) a[k] = transform(LongComplex(gamma, k * pi / T));
  a[0] /= 2.0L;

  // Quotient–difference table: q[r][i], e[r][i].
  std::vector<std::vector<LongComplex>> q(M + 1, std::vector<LongComplex>(samples));
  std::vector<std::vector<LongComplex>> e(M + 1, std::vector<LongComplex>(samples));
  for (int i = 0; i < 2 * M; ++i) q[1][i] = a[i + 1] / a[i];
  for (int r = 1; r <= M; ++r) {
    for (int i = 0; i <= 2 * (M - r); ++i) e[r][i] = q[r][i + 1] - q[r][i] + e[r - 1][i + 1];
    if (r < M) {
      for (int i = 0; i < 2 * (M - r); ++i) q[r + 1][i] = q[r][i + 1] * e[r][i + 1] / e[r][i];
    }
  }
  // Continued-fraction coefficients d_0 = a_0, d_{2r−1} = −q_r, d_{2r} = −e_r.
  std::vector<LongComplex> d(samples);
  d[0] = a[0];
  for (int r = 1; r <= M; ++r) {
    d[2 * r - 1] = -q[r][0];
    d[2 * r] = -e[r][0];
  }
  // Evaluate the continued fraction by the forward recurrence A_n, B_n.
  const LongComplex z = std::exp(LongComplex(0.0L, pi * time / T));
  std::vector<LongComplex> A(samples + 1), B(samples + 1);
  A[0] = 0.0L;
  A[1] = d[0];
  B[0] = 1.0L;
  B[1] = 1.0L;
  for (int n = 2; n < samples; ++n) {
    A[n] = A[n - 1] + d[n - 1] * z * A[n - 2];
    B[n] = B[n - 1] + d[n - 1] * z * B[n - 2];
  }
  // Improved remainder for the last step.
  const LongComplex h = 0.5L * (1.0L + (d[2 * M - 1] - d[2 * M]) * z);
  const LongComplex remainder = -h * (1.0L - std::sqrt(1.0L + d[2 * M] * z / (h * h)));
  A[samples] = A[samples - 1] + remainder * A[samples - 2];
  B[samples] = B[samples - 1] + remainder * B[samples - 2];
  const long double value = std::exp(gamma * time) / T * (A[samples] / B[samples]).real();
  return static_cast<double>(value);
}

std::complex<double> de_hoog_inverse_complex(const LaplaceTransform& transform, double t,
                                             const DeHoogOptions& options) {
  return {de_hoog_inverse(real_part_transform(transform), t, options),
          de_hoog_inverse(imaginary_part_transform(transform), t, options)};
}

}  // namespace riley::reference
