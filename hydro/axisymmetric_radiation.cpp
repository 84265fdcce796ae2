#include "hydro/axisymmetric_radiation.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "hydro/quadrature.h"
#include "common/validation.h"

namespace icebond::hydro {

namespace {

constexpr double kPi = 3.14159265358979323846;

// complete elliptic integrals K(p), E(p) of parameter p = k^2 in [0, 1) by the AGM (A&S 17.6); q = 1 - p
// given separately, computed without cancellation by the caller
void ellipticKE(double p, double q, double& K, double& E) {
  double a = 1.0, b = std::sqrt(q), c = std::sqrt(p);
  double sum = 0.5 * c * c, pow2 = 0.5;
  for (int n = 0; n < 40; ++n) {
    const double an = 0.5 * (a + b);
    c = 0.5 * (a - b);
    b = std::sqrt(a * b);
    a = an;
    pow2 *= 2.0;
    sum += pow2 * c * c;
    if (std::abs(c) < 1e-17 * a) break;
  }
  K = kPi / (2.0 * a);
  E = K * (1.0 - sum);
}

// ring integrals of 1/R for modes m = 0, 1: G_m = int_0^2pi cos(m t) / R dt, R^2 = r^2 + rho^2 - 2 r rho cos
// t + dz^2, dz = z - zeta, and their derivatives with respect to the source coordinates rho and zeta
struct Ring {
  double g[2], gRho[2], gZeta[2];
};

Ring ringKernel(double r, double rho, double dz) {
  Ring out{};
  const double a = (r + rho) * (r + rho) + dz * dz;
  const double p = 4.0 * r * rho / a;
  if (p < 0.1) {
    // far from the ring: periodic trapezoid rule in t converges geometrically, rate about (p/4)^n
    constexpr int n = 32;
    const double w = 2.0 * kPi / n;
    static const std::array<double, n> cosines = [] {
      std::array<double, n> c{};
      for (int k = 0; k < n; ++k) c[k] = std::cos(2.0 * kPi / n * k);
      return c;
    }();
    for (int k = 0; k < n; ++k) {
      const double c = cosines[k];
      const double r2 = r * r + rho * rho - 2.0 * r * rho * c + dz * dz;
      const double inv = 1.0 / std::sqrt(r2), inv3 = inv * inv * inv;
      const double dRho = -(rho - r * c) * inv3, dDz = -dz * inv3;
      out.g[0] += w * inv;
      out.g[1] += w * c * inv;
      out.gRho[0] += w * dRho;
      out.gRho[1] += w * c * dRho;
      out.gZeta[0] -= w * dDz;
      out.gZeta[1] -= w * c * dDz;
    }
    return out;
  }
  const double q = ((r - rho) * (r - rho) + dz * dz) / a, sa = std::sqrt(a);
  double K, E;
  ellipticKE(p, q, K, E);
  const double dK = (E - q * K) / (2.0 * p * q), dE = (E - K) / (2.0 * p);
  const double h = (2.0 / p - 1.0) * K - (2.0 / p) * E;
  const double dH = -(2.0 / (p * p)) * K + (2.0 / p - 1.0) * dK + (2.0 / (p * p)) * E - (2.0 / p) * dE;
  const double gA[2] = {-2.0 * K / (a * sa), -2.0 * h / (a * sa)};
  const double gP[2] = {4.0 * dK / sa, 4.0 * dH / sa};
  out.g[0] = 4.0 * K / sa;
  out.g[1] = 4.0 * h / sa;
  const double aRho = 2.0 * (r + rho), aDz = 2.0 * dz;
  const double pRho = 4.0 * r / a - p * aRho / a, pDz = -p * aDz / a;
  for (int m = 0; m < 2; ++m) {
    out.gRho[m] = gA[m] * aRho + gP[m] * pRho;
    out.gZeta[m] = -(gA[m] * aDz + gP[m] * pDz);
  }
  return out;
}

// kinds of Rankine term: the direct source, its image in z = 0, its image in the sea bed z = -h
enum class Image { Direct, Surface, Bed };

// A Rankine source at an image of the source point: at -zeta + offset if mirrored, else at zeta + offset,
// with a weight (its sign, and the Euler weight of the limits' image series below)
struct ImageSource {
  bool mirror;
  double offset;  // [m]
  double weight;
};
ImageSource imageSource(Image img, double depth) {
  switch (img) {
    case Image::Surface: return {true, 0.0, 1.0};
    case Image::Bed: return {true, -2.0 * depth, 1.0};
    case Image::Direct: break;
  }
  return {false, 0.0, 1.0};
}

struct Segment {
  double r0, z0, r1, z1, nr, nz;
};

Ring imageRingKernel(double r, double rho, double dz);

// S_m += weight int G_m rho ds, D_m += weight int dG_m/dn rho ds of one image over the part [t0, t1] of the
// segment, t along it in [0, 1]; farImage: the image is one of the limits' distant series (its ring kernel by
// the far-field series where that holds, imageRingKernel)
void addRule(double r, double z, const Segment& s, const ImageSource& img, bool farImage, double t0, double t1,
             int order, double S[2], double D[2]) {
  const GaussLegendre& gl = gaussLegendre(order);
  const double len = std::hypot(s.r1 - s.r0, s.z1 - s.z0) * (t1 - t0);
  const double sign = img.mirror ? -1.0 : 1.0;  // d zeta_image / d zeta
  for (int g = 0; g < order; ++g) {
    const double t = t0 + 0.5 * (t1 - t0) * (gl.nodes[g] + 1.0);
    const double w = 0.5 * len * gl.weights[g] * img.weight;
    const double rho = s.r0 + t * (s.r1 - s.r0), zeta = s.z0 + t * (s.z1 - s.z0);
    const double dz = z - (sign * zeta + img.offset);
    const Ring k = farImage ? imageRingKernel(r, rho, dz) : ringKernel(r, rho, dz);
    for (int m = 0; m < 2; ++m) {
      S[m] += w * rho * k.g[m];
      D[m] += w * rho * (s.nr * k.gRho[m] + s.nz * sign * k.gZeta[m]);
    }
  }
}

// the log-singular self panel: the field point at parameter tc on the segment; each side mapped t = tc +- L
// u^3
void addSingular(double r, double z, const Segment& s, double tc, double S[2], double D[2]) {
  constexpr int order = 20;
  const GaussLegendre& gl = gaussLegendre(order);
  const double fullLen = std::hypot(s.r1 - s.r0, s.z1 - s.z0);
  for (int side = 0; side < 2; ++side) {
    const double span = side == 0 ? tc : 1.0 - tc;  // parameter length of this side
    for (int g = 0; g < order; ++g) {
      const double u = 0.5 * (gl.nodes[g] + 1.0);
      const double t = side == 0 ? tc - span * u * u * u : tc + span * u * u * u;
      const double w = 0.5 * gl.weights[g] * 3.0 * u * u * span * fullLen;
      const double rho = s.r0 + t * (s.r1 - s.r0), zeta = s.z0 + t * (s.z1 - s.z0);
      const Ring k = ringKernel(r, rho, z - zeta);
      for (int m = 0; m < 2; ++m) {
        S[m] += w * rho * k.g[m];
        D[m] += w * rho * (s.nr * k.gRho[m] + s.nz * k.gZeta[m]);
      }
    }
  }
}

// distance from (r, z) to the segment part [t0, t1] as seen by the kernel (the image's)
double distanceTo(double r, double z, const Segment& s, const ImageSource& img, double t0, double t1) {
  const double sign = img.mirror ? -1.0 : 1.0;
  const double ar = s.r0 + t0 * (s.r1 - s.r0), az = sign * (s.z0 + t0 * (s.z1 - s.z0)) + img.offset;
  const double br = s.r0 + t1 * (s.r1 - s.r0), bz = sign * (s.z0 + t1 * (s.z1 - s.z0)) + img.offset;
  const double dr = br - ar, dz = bz - az, l2 = dr * dr + dz * dz;
  const double t = std::clamp(l2 > 0 ? ((r - ar) * dr + (z - az) * dz) / l2 : 0.0, 0.0, 1.0);
  return std::hypot(r - ar - t * dr, z - az - t * dz);
}

void addAdaptive(double r, double z, const Segment& s, const ImageSource& img, bool farImage, double t0, double t1,
                 int level, double S[2], double D[2]) {
  const double len = std::hypot(s.r1 - s.r0, s.z1 - s.z0) * (t1 - t0);
  const double d = distanceTo(r, z, s, img, t0, t1);
  // the distant images: 2 points suffice beyond 20 lengths (error ~ 6e-3 (len / d)^4 < 4e-8)
  if (farImage && d > 20.0 * len) return addRule(r, z, s, img, farImage, t0, t1, 2, S, D);
  if (d > 4.0 * len) return addRule(r, z, s, img, farImage, t0, t1, 4, S, D);
  if (d > 1.5 * len || level >= 14) return addRule(r, z, s, img, farImage, t0, t1, 10, S, D);
  const double tm = 0.5 * (t0 + t1);
  addAdaptive(r, z, s, img, farImage, t0, tm, level + 1, S, D);
  addAdaptive(r, z, s, img, farImage, tm, t1, level + 1, S, D);
}

// ---- the sea-bed image series of the two limits in finite depth (docs/hydro.md section 13, "Limits") ----
// omega -> inf: phi = 0 on z = 0 and phi_z = 0 on the sea bed z = -h. Reflection in z = 0 (sign -1) and in z = -h
// (sign +1) generate, from the source at zeta, the sources
//   zeta + 2 h n with sign (-1)^n   and   -zeta + 2 h n with sign -(-1)^n,   n in Z
// (the two reflections together shift by -2 h with sign -1: period 4 h). n = 0 is 1/R - 1/R' (the deep-water
// limit), the mirror source of n = -1 (at -2 h - zeta, sign +1) the sea-bed image 1/R2 of m_sBed. At large |n| the
// pair of index n is a dipole (the two sources 2 zeta apart, ~ 1/n^2) whose sign alternates with n. Each side (n > 0,
// n < 0) is summed exactly for |n| < N and the rest by the Euler transform of the alternating tail, truncated after
// K differences:
//   sum_{j >= 0} (-1)^j a_j = sum_{k >= 0} (-1)^k Delta^k a_0 / 2^{k+1} ~ sum_{j = 0}^{K} (-1)^j W_j a_j,
//   W_j = sum_{k = j}^{K} C(k, j) / 2^{k+1}  (W_j -> 1 as K -> inf),
// i.e. the images |n| = N ... N + K with tapered weights; the exact kernels throughout (no derivatives needed).
// omega -> 0 (phi_z = 0 on z = 0 and z = -h): every image has sign +1, period 2 h. For m = 1 (surge, pitch: no net
// flux) the terms fall as the ring kernel's far field G_1 = pi r rho / s^3 (s^2 = dz^2 + r^2 + rho^2): summed exactly
// for |n| <= N, the rest by Euler-Maclaurin on the far field's first two terms (addZeroFrequencyTail). For m = 0
// (heave) the series diverges like sum 1 / |n|: A33(0) is infinite in finite depth (not computed).
// Truncation error against direct sums to |n| = 2000: A_inf 1e-12, A(0) of m = 1 7e-9 or less (docs/hydro.md).
constexpr int kImageExact = 8;   // N: the fewest images summed with weight 1 on each side
constexpr int kImageTaper = 16;  // K: differences of the Euler transform (the images N ... N + K)

// N for a body of largest radius rMax in depth h: at least 8 r_max / h, so that the images past the exact range are
// at least 16 r_max away (the Euler transform and the far-field tail need terms that are smooth in n)
int imageExactCount(double depth, double rMax) {
  return std::min(4000, std::max(kImageExact, int(std::ceil(8.0 * rMax / depth))));
}

std::vector<ImageSource> infiniteFrequencyImages(double h, int exact) {
  double weights[kImageTaper + 1];
  for (int j = 0; j <= kImageTaper; ++j) {
    double w = 0.0, binom = 1.0;  // C(k, j) for k = j, j + 1, ...
    for (int k = j; k <= kImageTaper; ++k) {
      if (k > j) binom *= double(k) / double(k - j);
      w += binom * std::ldexp(1.0, -(k + 1));
    }
    weights[j] = w;
  }
  std::vector<ImageSource> out;
  for (int a = 1; a <= exact + kImageTaper; ++a) {
    const double w = a < exact ? 1.0 : weights[a - exact];
    const double alt = a % 2 ? -1.0 : 1.0;  // (-1)^n for n = +-a
    for (int side : {1, -1}) {
      const double offset = 2.0 * h * a * side;
      out.push_back({false, offset, alt * w});
      if (!(side == -1 && a == 1)) out.push_back({true, offset, -alt * w});  // n = -1: the bed image, in m_sBed
    }
  }
  return out;
}

std::vector<ImageSource> zeroFrequencyImages(double h, int exact) {
  std::vector<ImageSource> out;
  for (int a = 1; a <= exact; ++a)
    for (int side : {1, -1}) {
      const double offset = 2.0 * h * a * side;
      out.push_back({false, offset, 1.0});
      if (!(side == -1 && a == 1)) out.push_back({true, offset, 1.0});
    }
  return out;
}

// the ring kernel for the images: far from the ring (p < 0.02) its series in e = 2 r rho / s^2, s^2 = r^2 + rho^2 +
// dz^2 (1 / R = (1 / s) (1 - e cos t)^{-1/2} expanded and integrated term by term):
//   G_0 = (2 pi / s) (1 + 3 e^2 / 16 + 105 e^4 / 1024 + 1155 e^6 / 16384),
//   G_1 = (2 pi / s) (e / 4 + 15 e^3 / 128 + 315 e^5 / 4096),
// truncated below 3e-13 of the value (e < p / 2 < 0.01); else ringKernel
Ring imageRingKernel(double r, double rho, double dz) {
  const double a = (r + rho) * (r + rho) + dz * dz;
  if (!(4.0 * r * rho < 0.02 * a)) return ringKernel(r, rho, dz);
  const double s2 = r * r + rho * rho + dz * dz, s = std::sqrt(s2), e = 2.0 * r * rho / s2, e2 = e * e;
  const double p[2] = {1.0 + e2 * (3.0 / 16.0 + e2 * (105.0 / 1024.0 + e2 * (1155.0 / 16384.0))),
                       e * (0.25 + e2 * (15.0 / 128.0 + e2 * (315.0 / 4096.0)))};
  const double dp[2] = {e * (6.0 / 16.0 + e2 * (420.0 / 1024.0 + e2 * (6930.0 / 16384.0))),
                        0.25 + e2 * (45.0 / 128.0 + e2 * (1575.0 / 4096.0))};
  // d/drho and d/dzeta (dz = z - zeta) of s and e
  const double sRho = rho / s, sZeta = -dz / s;
  const double eRho = 2.0 * r / s2 * (1.0 - 2.0 * rho * rho / s2), eZeta = 4.0 * r * rho * dz / (s2 * s2);
  Ring out{};
  const double c = 2.0 * kPi / s;
  for (int m = 0; m < 2; ++m) {
    out.g[m] = c * p[m];
    out.gRho[m] = c * (dp[m] * eRho - p[m] * sRho / s);
    out.gZeta[m] = c * (dp[m] * eZeta - p[m] * sZeta / s);
  }
  return out;
}

// omega -> 0, m = 1: the images |n| > N of both kinds on both sides by the first two terms of the ring kernel's far
// field, G_1 = pi r rho / s^3 + (15 pi / 8) (r rho)^3 / s^7 + O(s^-11), s^2 = dz^2 + c^2, c^2 = r^2 + rho^2, with
// |dz| = 2 h |n| - b: b = z - zeta, z + zeta (n > 0: direct, mirror) and zeta - z, -(z + zeta) (n < 0). The sums over
// n by Euler-Maclaurin in its midpoint form, sum_{n > N} f(n) = int_{x0}^inf f dx + f'(x0) / 24 - 7 f'''(x0) / 5760
// + O(f^(5)), x0 = N + 1/2; with u0 = 2 h x0 - b, s0 = sqrt(u0^2 + c^2) (f''' to leading order in c / u0):
//   T3 = sum 1 / s^3 = 1 / (2 h s0 (s0 + u0)) - (h / 4) u0 / s0^5 + (7 / 12) h^3 / u0^6,
//   T7 = sum 1 / s^7 = 1 / (12 h u0^6) (leading order).
// On a sum of 1 / n^3 from N = 8 this is 4e-7 of the tail (2.8e-5 without the f''' term).
// Adds int G_1 rho ds to S1 and int dG_1/dn rho ds to D1 (4 Gauss points: the images are at least 2 h N away).
void addZeroFrequencyTail(double r, double z, const Segment& s, double h, int exact, double& S1, double& D1) {
  const GaussLegendre& gl = gaussLegendre(4);
  const double len = std::hypot(s.r1 - s.r0, s.z1 - s.z0), x0 = exact + 0.5;
  for (int g = 0; g < 4; ++g) {
    const double t = 0.5 * (gl.nodes[g] + 1.0), w = 0.5 * len * gl.weights[g];
    const double rho = s.r0 + t * (s.r1 - s.r0), zeta = s.z0 + t * (s.z1 - s.z0);
    const double c2 = r * r + rho * rho;
    const double b[4] = {z - zeta, z + zeta, zeta - z, -(z + zeta)}, dbdZeta[4] = {-1.0, 1.0, 1.0, -1.0};
    double t3 = 0.0, t3C2 = 0.0, t3Zeta = 0.0, t7 = 0.0, t7Zeta = 0.0;  // the sums and their derivatives
    for (int k = 0; k < 4; ++k) {
      const double u0 = 2.0 * h * x0 - b[k], s0 = std::sqrt(u0 * u0 + c2);
      const double s3 = s0 * s0 * s0, s5 = s3 * s0 * s0, s7 = s5 * s0 * s0;
      const double u6 = u0 * u0 * u0 * u0 * u0 * u0;
      const double h3 = h * h * h;
      t3 += 1.0 / (2.0 * h * s0 * (s0 + u0)) - 0.25 * h * u0 / s5 + (7.0 / 12.0) * h3 / u6;
      const double dU = -1.0 / (2.0 * h * s3) - 0.25 * h * (1.0 / s5 - 5.0 * u0 * u0 / s7) - 3.5 * h3 / (u6 * u0);  // d/du0
      t3C2 += -(2.0 * s0 + u0) / (4.0 * h * s3 * (s0 + u0) * (s0 + u0)) + 0.625 * h * u0 / s7;
      t3Zeta -= dU * dbdZeta[k];  // du0/dzeta = -db/dzeta
      t7 += 1.0 / (12.0 * h * u6);
      t7Zeta += dbdZeta[k] / (2.0 * h * u6 * u0);
    }
    const double rr = r * rho, c7 = 15.0 * kPi / 8.0;
    const double value = kPi * rr * t3 + c7 * rr * rr * rr * t7;
    const double dRho = kPi * r * t3 + kPi * rr * t3C2 * 2.0 * rho + 3.0 * c7 * rr * rr * r * t7;
    const double dZeta = kPi * rr * t3Zeta + c7 * rr * rr * rr * t7Zeta;
    S1 += w * rho * value;
    D1 += w * rho * (s.nr * dRho + s.nz * dZeta);
  }
}

// wave number of the propagating mode: k tanh(k h) = nu
double propagatingWaveNumber(double nu, double h) {
  if (!std::isfinite(h)) return nu;
  double k = std::max(nu, std::sqrt(nu / h));
  for (int it = 0; it < 100; ++it) {
    const double t = std::tanh(k * h);
    const double f = k * t - nu, df = t + k * h * (1.0 - t * t);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) < 1e-15 * k) break;
  }
  return k;
}

// ---- the lid's closed-form kernels (docs/hydro.md section 13, "Irregular frequencies") ----
// With d = -(z + zeta) >= 0, R^2 = r^2 + rho^2 - 2 r rho cos t and s_R = sqrt(s^2 + R^2):
//   Phi(s) = -ln(s + s_R) = int_0^inf e^{-ks} J0(kR) dk / k + const,
//   Psi(s) = s ln(s + s_R) - s_R  (Psi'' = 1 / s_R = int_0^inf e^{-ks} J0(kR) dk),
// and the ring integrals over t of cos(m t) times
//   P1 = Phi(d) - Phi(d + b)                      (= int (1 - e^{-kb}) e^{-kd} J0 / k dk),
//   P2 = Psi(d) - 2 Psi(d + b) + Psi(d + 2b)       (= int (1 - e^{-kb})^2 e^{-kd} J0 / k^2 dk),
// and of their derivatives with respect to the source coordinates rho and zeta.
struct LogRing {
  double p1[2] = {0, 0}, p2[2] = {0, 0};
  double p1Rho[2] = {0, 0}, p1Zeta[2] = {0, 0}, p2Rho[2] = {0, 0}, p2Zeta[2] = {0, 0};
};

// Phi, Psi and their partial derivatives (in s, and in R^2) at one s >= 0 and R^2
struct LogTerms {
  double phi, psi, phiS, phiR2, psiS, psiR2;
};
inline LogTerms logTerms(double s, double r2, bool withDerivatives) {
  const double sr = std::sqrt(s * s + r2), sum = s + sr;
  LogTerms t{};
  const double l = std::log(sum);
  t.phi = -l;
  t.psi = s * l - sr;
  if (withDerivatives) {
    t.phiS = -1.0 / sr;
    t.phiR2 = -0.5 / (sr * sum);
    t.psiS = l;
    t.psiR2 = -0.5 / sum;
  }
  return t;
}

// ring integral int_0^2pi f(t) cos(m t) dt (m = 0, 1) of an even f by a composite Gauss rule on [0, pi]
// graded toward t = 0 on the scale eps (the kernel's nearest approach over sqrt(r rho)); f(t, cos t, add)
// adds weight x its values
template <class F>
void ringRule(double eps, F&& f) {
  const GaussLegendre& gl = gaussLegendre(10);
  auto interval = [&](double a, double b) {
    for (int g = 0; g < 10; ++g) {
      const double t = a + 0.5 * (b - a) * (gl.nodes[g] + 1.0);
      f(std::cos(t), 2.0 * 0.5 * (b - a) * gl.weights[g]);  // 2: the half [pi, 2 pi]
    }
  };
  if (!(eps < 0.25)) {  // far: 4 x 10 points on [0, pi], the cosines tabulated once
    static const std::array<std::pair<double, double>, 40> uniform = [&] {
      std::array<std::pair<double, double>, 40> u{};
      for (int k = 0; k < 4; ++k)
        for (int g = 0; g < 10; ++g) {
          const double a = kPi * k / 4.0, b = kPi * (k + 1) / 4.0;
          u[10 * k + g] = {std::cos(a + 0.5 * (b - a) * (gl.nodes[g] + 1.0)), (b - a) * gl.weights[g]};
        }
      return u;
    }();
    for (const auto& [c, w] : uniform) f(c, w);
    return;
  }
  eps = std::max(eps, 1e-9);
  double a = 0.0, b = eps;
  while (b < 0.5 * kPi) {
    interval(a, b);
    a = b;
    b *= 2.0;
  }
  interval(a, 0.5 * (a + kPi));
  interval(0.5 * (a + kPi), kPi);
}

// P1, P2 (and with withD their source derivatives) of a field point (r, z) and a source point (rho, zeta), z,
// zeta <= 0. Both on z = 0 (d = 0): the ring integral of -ln R is closed-form, 2 pi ln max(r, rho) (m = 0)
// and -pi min / max (m = 1) (ln|r e^{it} - rho| = ln max - sum_n (min/max)^n cos(n t) / n).
LogRing logRingKernel(double r, double z, double rho, double zeta, double b, bool withD) {
  LogRing out;
  const double d = -(z + zeta);
  const bool surface = d == 0.0;
  const double scale = std::sqrt(r * rho);
  const double eps = scale > 0.0 ? std::hypot(d, r - rho) / scale : std::numeric_limits<double>::infinity();
  ringRule(eps, [&](double c, double w) {
    const double r2 = std::max(0.0, r * r + rho * rho - 2.0 * r * rho * c);
    const LogTerms t1 = logTerms(d + b, r2, withD), t2 = logTerms(d + 2.0 * b, r2, withD);
    double p1 = -t1.phi, p2 = -2.0 * t1.psi + t2.psi;
    if (!surface || r2 > 0.0) {
      const LogTerms t0 = logTerms(d, r2, withD);
      p2 += t0.psi;
      if (!surface) p1 += t0.phi;
      if (withD) {
        const double dR2 = 2.0 * (rho - r * c);
        const double p1Z = -(t0.phiS - t1.phiS), p1R = (t0.phiR2 - t1.phiR2) * dR2;
        const double p2Z = -(t0.psiS - 2.0 * t1.psiS + t2.psiS);
        const double p2R = (t0.psiR2 - 2.0 * t1.psiR2 + t2.psiR2) * dR2;
        const double cm[2] = {1.0, c};
        for (int m = 0; m < 2; ++m) {
          out.p1Zeta[m] += w * cm[m] * p1Z;
          out.p1Rho[m] += w * cm[m] * p1R;
          out.p2Zeta[m] += w * cm[m] * p2Z;
          out.p2Rho[m] += w * cm[m] * p2R;
        }
      }
    }
    out.p1[0] += w * p1;
    out.p1[1] += w * c * p1;
    out.p2[0] += w * p2;
    out.p2[1] += w * c * p2;
  });
  if (surface) {
    const double hi = std::max(r, rho), lo = std::min(r, rho);
    out.p1[0] -= 2.0 * kPi * std::log(hi);  // P1 = -ln R + ...: minus the ring integral of ln R
    out.p1[1] += kPi * lo / hi;
  }
  return out;
}

// S1 += int P1 rho ds, S2 += int P2 rho ds, D1 += int dP1/dn rho ds, D2 += int dP2/dn rho ds over the part
// [t0, t1] of a source segment, bisected near the field point's mirror image (where the kernels are
// log-singular)
struct LogSums {
  double s1[2] = {0, 0}, s2[2] = {0, 0}, d1[2] = {0, 0}, d2[2] = {0, 0};
};
void addLogRule(double r, double z, const Segment& s, double b, double t0, double t1, int order, bool withD,
                LogSums& out) {
  const GaussLegendre& gl = gaussLegendre(order);
  const double len = std::hypot(s.r1 - s.r0, s.z1 - s.z0) * (t1 - t0);
  for (int g = 0; g < order; ++g) {
    const double t = t0 + 0.5 * (t1 - t0) * (gl.nodes[g] + 1.0);
    const double w = 0.5 * len * gl.weights[g];
    const double rho = s.r0 + t * (s.r1 - s.r0), zeta = std::min(0.0, s.z0 + t * (s.z1 - s.z0));
    const LogRing k = logRingKernel(r, z, rho, zeta, b, withD);
    for (int m = 0; m < 2; ++m) {
      out.s1[m] += w * rho * k.p1[m];
      out.s2[m] += w * rho * k.p2[m];
      if (withD) {
        out.d1[m] += w * rho * (s.nr * k.p1Rho[m] + s.nz * k.p1Zeta[m]);
        out.d2[m] += w * rho * (s.nr * k.p2Rho[m] + s.nz * k.p2Zeta[m]);
      }
    }
  }
}
void addLogAdaptive(double r, double z, const Segment& s, double b, double t0, double t1, int level,
                    bool withD, LogSums& out) {
  const double len = std::hypot(s.r1 - s.r0, s.z1 - s.z0) * (t1 - t0);
  const double d = distanceTo(r, z, s, imageSource(Image::Surface, 0.0), t0, t1);
  if (d > 4.0 * len) return addLogRule(r, z, s, b, t0, t1, 4, withD, out);
  if (d > 1.5 * len || level >= 16) return addLogRule(r, z, s, b, t0, t1, 10, withD, out);
  const double tm = 0.5 * (t0 + t1);
  addLogAdaptive(r, z, s, b, t0, tm, level + 1, withD, out);
  addLogAdaptive(r, z, s, b, tm, t1, level + 1, withD, out);
}

// Gauss points (parameter t in [0, 1], weight along the panel [m]) of a panel for factors that oscillate or
// decay with a wave number up to kEnd: pieces of at most 8 / kEnd, 10 points each
void panelRule(double length, double kEnd, std::vector<std::pair<double, double>>& pts) {
  const GaussLegendre& gl = gaussLegendre(10);
  const int pieces = std::max(1, int(std::ceil(kEnd * length / 8.0)));
  pts.clear();
  for (int p = 0; p < pieces; ++p)
    for (int g = 0; g < 10; ++g) {
      const double t = (p + 0.5 * (gl.nodes[g] + 1.0)) / pieces;
      pts.emplace_back(t, 0.5 * gl.weights[g] * length / pieces);
    }
}

constexpr double kLidRule = 10.0;  // the lid pairs' k rule ends at kLidRule / waterline-panel-size

constexpr int kWaveGauss = 4;    // Gauss points per panel for the wave part
constexpr int kKGauss = 10;      // Gauss points per interval of the k rule
constexpr double kDecay = 42.0;  // e^{-kDecay}: where a wave-part factor e^{k (z + zeta)} is dropped

// How the wave part's k rule is cut into chunks (shared by the body's tables and the lid's): two chunks
// (kind 1 and 2) over the sea-bed channel's nodes [0, bed) with every row, then chunks of kind 0 of at
// most a doubling of k (and at least one interval), each with the rows (panels, top first) whose factor
// e^{k z_top} at the chunk's first node is above e^{-kDecay}. Chunks without rows are dropped unless
// keepEmpty.
struct ChunkSpan {
  std::size_t c0, c1, rows;
  int kind;
};
std::vector<ChunkSpan> chunkSpans(const std::vector<double>& k, std::size_t q, std::size_t bed,
                                  const std::vector<double>& zTop, bool keepEmpty) {
  const std::size_t n = zTop.size();
  auto activeRows = [&](double kk) {
    std::size_t rows = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (kk * zTop[i] > -kDecay) rows = i + 1;
    return rows;
  };
  std::vector<ChunkSpan> spans;
  if (bed > 0)
    for (int kind : {1, 2}) spans.push_back({0, bed, n, kind});
  for (std::size_t c = bed; c < q;) {
    const double kStart = k[c];
    std::size_t c1 = c;
    while (c1 < q && (k[c1] <= 2.0 * kStart || c1 - c < std::size_t(kKGauss))) ++c1;
    const std::size_t rows = activeRows(kStart);
    if (rows > 0 || keepEmpty) spans.push_back({c, c1, rows, 0});
    c = c1;
  }
  return spans;
}
// A chunk (WaveChunk, LidChunk) laid out as `span`, its tables still empty.
template <class Chunk>
Chunk chunkOf(const ChunkSpan& span) {
  Chunk ch;
  ch.c0 = span.c0;
  ch.c1 = span.c1;
  ch.rows = span.rows;
  ch.kind = span.kind;
  return ch;
}

}  // namespace

void AxisymmetricRadiationOptions::validate() const {
  requireRange("water-density", waterDensity, 1.0, true, 2000.0, true);
  requireRange("gravity", gravity, 0.0, false, 100.0, true);
  if (!(waterDepth > 0.0))
    throw ParameterError("parameter 'water-depth' = " + std::to_string(waterDepth) +
                         " is out of range: allowed (0, inf] (inf: deep water)");
  requirePositive("panel-size", panelSize);
  requireRange("waterline-panel-size", waterlinePanelSize, 0.0, true, panelSize, true);
}

std::vector<MeridianPoint> wettedMeridian(const HullProfile& profile) {
  const auto& st = profile.stations();
  if (!(profile.bottom() < 0.0 && profile.top() > 0.0))
    throw ParameterError("hull profile: spans z = [" + std::to_string(profile.bottom()) + ", " +
                         std::to_string(profile.top()) +
                         "] m; the radiation solver needs a keel below and a top "
                         "above the waterline z = 0");
  std::vector<MeridianPoint> m;
  m.push_back({profile.radiusAt(0.0), 0.0});
  for (std::size_t i = st.size(); i-- > 0;)
    if (st[i].z < 0.0) m.push_back({st[i].radius, st[i].z});
  m.push_back({0.0, profile.bottom()});
  return m;
}

AxisymmetricRadiationSolver::AxisymmetricRadiationSolver(std::vector<MeridianPoint> meridian,
                                                         const AxisymmetricRadiationOptions& options)
    : m_options(options) {
  m_options.validate();
  if (meridian.size() < 2)
    throw ParameterError("radiation meridian: needs at least 2 points, got " +
                         std::to_string(meridian.size()));
  for (std::size_t i = 0; i < meridian.size(); ++i) {
    const auto& p = meridian[i];
    if (!std::isfinite(p.r) || !std::isfinite(p.z) || p.r < 0.0 || p.z > 0.0)
      throw ParameterError("radiation meridian point " + std::to_string(i) + " (r = " + std::to_string(p.r) +
                           ", z = " + std::to_string(p.z) + ") m: needs r >= 0 and z <= 0");
    if (std::isfinite(options.waterDepth) && p.z <= -options.waterDepth)
      throw ParameterError("radiation meridian point " + std::to_string(i) + ": z = " + std::to_string(p.z) +
                           " m is at or below the sea bed (water-depth " +
                           std::to_string(options.waterDepth) + " m)");
    if (i > 0 && std::hypot(p.r - meridian[i - 1].r, p.z - meridian[i - 1].z) <= 0.0)
      throw ParameterError("radiation meridian: points " + std::to_string(i - 1) + " and " +
                           std::to_string(i) + " coincide");
  }
  if (meridian.front().z != 0.0 || !(meridian.front().r > 0.0))
    throw ParameterError(
        "radiation meridian: the first point must be on the waterline (z = 0, r > 0), got (r = " +
        std::to_string(meridian.front().r) + ", z = " + std::to_string(meridian.front().z) + ")");
  if (meridian.back().r != 0.0)
    throw ParameterError("radiation meridian: the last point must be on the axis (r = 0), got r = " +
                         std::to_string(meridian.back().r));
  m_waterlineRadius = meridian.front().r;
  for (const auto& p : meridian) m_draft = std::max(m_draft, -p.z);
  buildPanels(meridian);
  buildRankine();
  buildWaveTables();
  if (m_options.removeIrregularFrequencies) buildLid();
}

void AxisymmetricRadiationSolver::buildPanels(const std::vector<MeridianPoint>& mer) {
  const double big = m_options.panelSize;
  const double small = m_options.waterlinePanelSize > 0.0 ? m_options.waterlinePanelSize : 0.25 * big;
  constexpr double growth = 0.25;  // panel length grows by at most this fraction of the distance
  // refinement points: the waterline and the sharp corners (turning angle > 15 degrees)
  std::vector<MeridianPoint> refine{mer.front()};
  for (std::size_t i = 1; i + 1 < mer.size(); ++i) {
    const double ax = mer[i].r - mer[i - 1].r, az = mer[i].z - mer[i - 1].z;
    const double bx = mer[i + 1].r - mer[i].r, bz = mer[i + 1].z - mer[i].z;
    const double c = (ax * bx + az * bz) / (std::hypot(ax, az) * std::hypot(bx, bz));
    if (c < std::cos(15.0 * kPi / 180.0)) refine.push_back(mer[i]);
  }
  auto sizeAt = [&](double r, double z) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& p : refine) d = std::min(d, std::hypot(r - p.r, z - p.z));
    return std::min(big, small + growth * d);
  };
  auto panelsAlong = [&](const std::vector<MeridianPoint>& line, std::vector<Panel>& panels) {
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const MeridianPoint a = line[i], b = line[i + 1];
      const double len = std::hypot(b.r - a.r, b.z - a.z);
      std::vector<double> s{0.0};
      while (s.back() < len) {
        const double t = s.back() / len;
        s.push_back(s.back() + sizeAt(a.r + t * (b.r - a.r), a.z + t * (b.z - a.z)));
      }
      if (s.size() > 2 && s.back() - len > 0.5 * (s.back() - s[s.size() - 2]))
        s.pop_back();  // merge a sliver
      const double scale = len / s.back();
      // outward normal (into the fluid): the meridian runs from the waterline down to the axis, fluid on its
      // right
      const double tr = (b.r - a.r) / len, tz = (b.z - a.z) / len;
      const double nr = -tz, nz = tr;
      for (std::size_t k = 0; k + 1 < s.size(); ++k) {
        const double t0 = s[k] * scale / len, t1 = s[k + 1] * scale / len;
        Panel p;
        p.r0 = a.r + t0 * (b.r - a.r);
        p.z0 = a.z + t0 * (b.z - a.z);
        p.r1 = a.r + t1 * (b.r - a.r);
        p.z1 = a.z + t1 * (b.z - a.z);
        p.rc = 0.5 * (p.r0 + p.r1);
        p.zc = 0.5 * (p.z0 + p.z1);
        p.length = std::hypot(p.r1 - p.r0, p.z1 - p.z0);
        p.nr = nr;
        p.nz = nz;
        panels.push_back(p);
      }
    }
  };
  panelsAlong(mer, m_panels);
  // the lid: z = 0 from the waterline to the axis, graded the same way (its normal, -z, is not used)
  if (m_options.removeIrregularFrequencies) panelsAlong({mer.front(), {0.0, 0.0}}, m_lid);
  const std::size_t n = m_panels.size();
  m_nHeave.resize(n);
  m_nSurge.resize(n);
  m_nPitch.resize(n);
  m_weight.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Panel& p = m_panels[i];
    m_nHeave(i) = p.nz;
    m_nSurge(i) = p.nr;
    m_nPitch(i) = p.zc * p.nr - p.rc * p.nz;
    m_weight(i) = p.rc * p.length;  // int rho ds over a straight panel
  }
}

void AxisymmetricRadiationSolver::buildRankine() {
  const std::size_t n = m_panels.size();
  const bool finite = std::isfinite(m_options.waterDepth);
  for (int m = 0; m < 2; ++m) {
    for (Eigen::MatrixXd* x :
         {&m_sDirect[m], &m_dDirect[m], &m_sSurface[m], &m_dSurface[m], &m_sBed[m], &m_dBed[m]})
      x->setZero(n, n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double r = m_panels[i].rc, z = m_panels[i].zc;
    for (std::size_t j = 0; j < n; ++j) {
      const Panel& p = m_panels[j];
      const Segment s{p.r0, p.z0, p.r1, p.z1, p.nr, p.nz};
      for (Image img : {Image::Direct, Image::Surface, Image::Bed}) {
        if (img == Image::Bed && !finite) continue;
        double S[2] = {0, 0}, D[2] = {0, 0};
        if (img == Image::Direct && i == j) {
          addSingular(r, z, s, 0.5, S, D);
        } else {
          addAdaptive(r, z, s, imageSource(img, m_options.waterDepth), false, 0.0, 1.0, 0, S, D);
        }
        for (int m = 0; m < 2; ++m) {
          Eigen::MatrixXd& sm = img == Image::Direct    ? m_sDirect[m]
                                : img == Image::Surface ? m_sSurface[m]
                                                        : m_sBed[m];
          Eigen::MatrixXd& dm = img == Image::Direct    ? m_dDirect[m]
                                : img == Image::Surface ? m_dSurface[m]
                                                        : m_dBed[m];
          sm(i, j) = S[m];
          dm(i, j) = D[m];
        }
      }
    }
  }
  if (!finite) return;
  // the limits' image series beyond the bed image (the header of infiniteFrequencyImages)
  const double h = m_options.waterDepth;
  double rMax = 0.0;
  for (const Panel& p : m_panels) rMax = std::max({rMax, p.r0, p.r1});
  m_imageCount = imageExactCount(h, rMax);
  const std::vector<ImageSource> inf = infiniteFrequencyImages(h, m_imageCount);
  const std::vector<ImageSource> zero = zeroFrequencyImages(h, m_imageCount);
  for (int m = 0; m < 2; ++m) {
    m_sImagesInfinite[m].setZero(n, n);
    m_dImagesInfinite[m].setZero(n, n);
  }
  m_sImagesZero.setZero(n, n);
  m_dImagesZero.setZero(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = m_panels[i].rc, z = m_panels[i].zc;
    for (std::size_t j = 0; j < n; ++j) {
      const Panel& p = m_panels[j];
      const Segment s{p.r0, p.z0, p.r1, p.z1, p.nr, p.nz};
      double S[2] = {0, 0}, D[2] = {0, 0};
      for (const ImageSource& img : inf) addAdaptive(r, z, s, img, true, 0.0, 1.0, 0, S, D);
      for (int m = 0; m < 2; ++m) {
        m_sImagesInfinite[m](i, j) = S[m];
        m_dImagesInfinite[m](i, j) = D[m];
      }
      double S0[2] = {0, 0}, D0[2] = {0, 0};
      for (const ImageSource& img : zero) addAdaptive(r, z, s, img, true, 0.0, 1.0, 0, S0, D0);
      addZeroFrequencyTail(r, z, s, h, m_imageCount, S0[1], D0[1]);
      m_sImagesZero(i, j) = S0[1];
      m_dImagesZero(i, j) = D0[1];
    }
  }
}

void AxisymmetricRadiationSolver::fillFieldTables(std::size_t c0, std::size_t rows, bool withBed,
                                                  Eigen::MatrixXd (&field)[2]) const {
  const double h = m_options.waterDepth;
  for (std::size_t i = 0; i < rows; ++i) {
    const double r = m_panels[i].rc, z = m_panels[i].zc;
    for (Eigen::Index c = 0; c < field[0].cols(); ++c) {
      const double k = m_k[c0 + std::size_t(c)];
      double e = k * z > -2.0 * kDecay ? std::exp(k * z) : 0.0;
      if (withBed) e += std::exp(-k * (z + 2.0 * h));
      if (e == 0.0) continue;
      field[0](Eigen::Index(i), c) = e * ::j0(k * r);
      field[1](Eigen::Index(i), c) = e * ::j1(k * r);
    }
  }
}

void AxisymmetricRadiationSolver::buildWaveTables() {
  const std::size_t n = m_panels.size();
  const double h = m_options.waterDepth;
  const bool finite = std::isfinite(h);
  // source Gauss points
  const GaussLegendre& gl = gaussLegendre(kWaveGauss);
  m_sourcePoints.clear();
  double rMax = 0.0, zSrcTop = -std::numeric_limits<double>::infinity(), zColTop = zSrcTop;
  for (std::size_t j = 0; j < n; ++j) {
    const Panel& p = m_panels[j];
    for (int g = 0; g < kWaveGauss; ++g) {
      const double t = 0.5 * (gl.nodes[g] + 1.0);
      const double r = p.r0 + t * (p.r1 - p.r0), z = p.z0 + t * (p.z1 - p.z0);
      m_sourcePoints.push_back({r, z, 0.5 * gl.weights[g] * p.length * r, int(j)});
      rMax = std::max(rMax, r);
      zSrcTop = std::max(zSrcTop, z);
    }
    rMax = std::max(rMax, p.rc);
    zColTop = std::max(zColTop, p.zc);
  }
  const double dMin = -(zSrcTop + zColTop);
  m_kMax = kDecay / dMin;
  // k rule: intervals of one period of cos(k (r + rho)) at most; graded from k = 0 on the scale 1/h in finite
  // depth
  const double lOsc = kPi / rMax;
  double l0 = lOsc;
  if (finite) l0 = std::min(lOsc, 0.1 / h);
  std::vector<double> edges{0.0};
  double len = l0;
  while (edges.back() < m_kMax) {
    edges.push_back(edges.back() + len);
    len = std::min(lOsc, len * 1.5);
  }
  m_kMax = edges.back();
  m_kEdges = edges;
  const GaussLegendre& kg = gaussLegendre(kKGauss);
  m_k.clear();
  m_kWeight.clear();
  for (std::size_t e = 0; e + 1 < edges.size(); ++e)
    for (int g = 0; g < kKGauss; ++g) {
      m_k.push_back(edges[e] + 0.5 * (edges[e + 1] - edges[e]) * (kg.nodes[g] + 1.0));
      m_kWeight.push_back(0.5 * (edges[e + 1] - edges[e]) * kg.weights[g]);
    }
  const std::size_t q = m_k.size();
  // sea-bed channels needed while e^{-k (2h - 2 draft)} is not negligible
  m_kBedNodes = 0;
  if (finite) {
    const double gap = 2.0 * (h - m_draft);
    while (m_kBedNodes < q && m_k[m_kBedNodes] * gap < kDecay) ++m_kBedNodes;
  }
  // deepest level a node still sees: panel i is active for node k when its top is above -kDecay / k
  std::vector<double> zTop(n);
  for (std::size_t i = 0; i < n; ++i) zTop[i] = std::max(m_panels[i].z0, m_panels[i].z1);
  m_chunks.clear();
  for (const ChunkSpan& span : chunkSpans(m_k, q, m_kBedNodes, zTop, false))
    m_chunks.push_back(chunkOf<WaveChunk>(span));
  m_tableEntries = 0;
  for (WaveChunk& ch : m_chunks) {
    const std::size_t nq = ch.c1 - ch.c0, rows = ch.rows;
    const bool withBed = ch.kind == 2;
    for (int m = 0; m < 2; ++m) {
      ch.field[m].setZero(rows, nq);
      ch.srcS[m].setZero(rows, nq);
      ch.srcD[m].setZero(rows, nq);
    }
    m_tableEntries += 6 * rows * nq;
    fillFieldTables(ch.c0, rows, withBed, ch.field);
    for (const SourcePoint& sp : m_sourcePoints) {
      if (std::size_t(sp.panel) >= rows) continue;
      const Panel& p = m_panels[sp.panel];
      for (std::size_t c = 0; c < nq; ++c) {
        const double k = m_k[ch.c0 + c];
        const double x = k * sp.r;
        const double e = k * sp.z > -2.0 * kDecay ? std::exp(k * sp.z) : 0.0;
        const double eb = withBed ? std::exp(-k * (sp.z + 2.0 * h)) : 0.0;
        if (e == 0.0 && eb == 0.0) continue;
        const double j0 = ::j0(x), j1 = ::j1(x);
        const double djm[2] = {-k * j1, x > 0 ? k * (j0 - j1 / x) : 0.5 * k};  // d/drho of J_m(k rho)
        const double jm[2] = {j0, j1};
        for (int m = 0; m < 2; ++m) {
          ch.srcS[m](sp.panel, c) += sp.w * (e + eb) * jm[m];
          ch.srcD[m](sp.panel, c) += sp.w * (p.nr * djm[m] * (e + eb) + p.nz * jm[m] * k * (e - eb));
        }
      }
    }
  }
}

void AxisymmetricRadiationSolver::buildLid() {
  const std::size_t n = m_panels.size(), nl = m_lid.size();
  const double h = m_options.waterDepth;
  const bool finite = std::isfinite(h);
  // b: where the subtracted kernel q(k) turns on (k ~ 1/b). Small, the waterline panel: at k << 1/b the remainder
  // F - 1 - q keeps the size of F - 1 (q2 -> 2 nu^2 b^2); with b = r_wl it was 2 nu^2 r_wl^2 there, which the k rule
  // of deep water (no grading near k = 0) could not cancel against the closed form for deep panels (the Arctic
  // Spar in deep water: B55 off by a factor 2 at 3 rad/s)
  m_lidScale = m_options.waterlinePanelSize > 0.0 ? m_options.waterlinePanelSize : 0.25 * m_options.panelSize;
  const double b = m_lidScale;
  auto segment = [](const Panel& p) { return Segment{p.r0, p.z0, p.r1, p.z1, p.nr, p.nz}; };
  // Rankine parts (direct, free-surface and sea-bed images; on the lid the first two coincide) and the ring
  // integrals of the closed-form kernels
  for (int m = 0; m < 2; ++m) {
    LidTables& t = m_lidTables[m];
    for (Eigen::MatrixXd* x : {&t.rankSBL, &t.q1SBL, &t.q2SBL}) x->setZero(n, nl);
    for (Eigen::MatrixXd* x : {&t.rankSLB, &t.rankDLB, &t.q1SLB, &t.q2SLB, &t.q1DLB, &t.q2DLB})
      x->setZero(nl, n);
    for (Eigen::MatrixXd* x : {&t.rankSLL, &t.q1SLL, &t.q2SLL}) x->setZero(nl, nl);
  }
  auto rankine = [&](double r, double z, const Panel& p, bool self, double S[2], double D[2]) {
    const Segment sg = segment(p);
    for (Image img : {Image::Direct, Image::Surface, Image::Bed}) {
      if (img == Image::Bed && !finite) continue;
      if (self && img != Image::Bed) {
        addSingular(r, z, sg, 0.5, S, D);
      } else {
        addAdaptive(r, z, sg, imageSource(img, h), false, 0.0, 1.0, 0, S, D);
      }
    }
  };
  for (std::size_t i = 0; i < n; ++i) {  // field on the body, source on the lid
    const double r = m_panels[i].rc, z = m_panels[i].zc;
    for (std::size_t j = 0; j < nl; ++j) {
      double S[2] = {0, 0}, D[2] = {0, 0};
      rankine(r, z, m_lid[j], false, S, D);
      LogSums q;
      addLogAdaptive(r, z, segment(m_lid[j]), b, 0.0, 1.0, 0, false, q);
      for (int m = 0; m < 2; ++m) {
        m_lidTables[m].rankSBL(i, j) = S[m];
        m_lidTables[m].q1SBL(i, j) = q.s1[m];
        m_lidTables[m].q2SBL(i, j) = q.s2[m];
      }
    }
  }
  for (std::size_t i = 0; i < nl; ++i) {  // field on the lid
    const double r = m_lid[i].rc;
    for (std::size_t j = 0; j < n; ++j) {
      double S[2] = {0, 0}, D[2] = {0, 0};
      rankine(r, 0.0, m_panels[j], false, S, D);
      LogSums q;
      addLogAdaptive(r, 0.0, segment(m_panels[j]), b, 0.0, 1.0, 0, true, q);
      for (int m = 0; m < 2; ++m) {
        LidTables& t = m_lidTables[m];
        t.rankSLB(i, j) = S[m];
        t.rankDLB(i, j) = D[m];
        t.q1SLB(i, j) = q.s1[m];
        t.q2SLB(i, j) = q.s2[m];
        t.q1DLB(i, j) = q.d1[m];
        t.q2DLB(i, j) = q.d2[m];
      }
    }
    for (std::size_t j = 0; j < nl; ++j) {
      double S[2] = {0, 0}, D[2] = {0, 0};
      rankine(r, 0.0, m_lid[j], i == j, S, D);
      LogSums q;
      if (i == j) {  // split at the collocation point: the kernels' ring integrals have a kink there
        addLogAdaptive(r, 0.0, segment(m_lid[j]), b, 0.0, 0.5, 0, false, q);
        addLogAdaptive(r, 0.0, segment(m_lid[j]), b, 0.5, 1.0, 0, false, q);
      } else {
        addLogAdaptive(r, 0.0, segment(m_lid[j]), b, 0.0, 1.0, 0, false, q);
      }
      for (int m = 0; m < 2; ++m) {
        m_lidTables[m].rankSLL(i, j) = S[m];
        m_lidTables[m].q1SLL(i, j) = q.s1[m];
        m_lidTables[m].q2SLL(i, j) = q.s2[m];
      }
    }
  }

  // the k rule of the lid pairs: the body's nodes up to the first interval end at or above kLidRule / the
  // waterline panel size (the remainder, F - 1 - q, decays as nu^3 / k^3)
  const double small =
      m_options.waterlinePanelSize > 0.0 ? m_options.waterlinePanelSize : 0.25 * m_options.panelSize;
  const std::size_t intervals = m_kEdges.size() - 1;
  std::size_t e1 = 1;
  while (e1 < intervals && m_kEdges[e1] < kLidRule / small) ++e1;
  m_kLidNodes = e1 * kKGauss;
  m_kLid = m_kEdges[e1];
  std::vector<double> zTop(n);
  for (std::size_t i = 0; i < n; ++i) zTop[i] = std::max(m_panels[i].z0, m_panels[i].z1);
  const std::size_t q = m_kLidNodes, bed = std::min(m_kBedNodes, q);
  m_lidChunks.clear();
  // chunks without body rows are kept: the lid-lid pairs
  for (const ChunkSpan& span : chunkSpans(m_k, q, bed, zTop, true)) m_lidChunks.push_back(chunkOf<LidChunk>(span));
  std::vector<std::pair<double, double>> pts;
  for (LidChunk& ch : m_lidChunks) {
    const std::size_t nq = ch.c1 - ch.c0, rows = ch.rows;
    const bool withBed = ch.kind == 2;
    const double kEnd = m_k[ch.c1 - 1];
    for (int m = 0; m < 2; ++m) {
      ch.bodyField[m].setZero(rows, nq);
      ch.bodySrcS[m].setZero(rows, nq);
      ch.bodySrcD[m].setZero(rows, nq);
      ch.lidField[m].setZero(nl, nq);
      ch.lidSrcS[m].setZero(nl, nq);
    }
    m_tableEntries += 6 * rows * nq + 4 * nl * nq;
    fillFieldTables(ch.c0, rows, withBed, ch.bodyField);
    for (std::size_t i = 0; i < rows; ++i) {
      // source factors of the body panel on a rule fine enough for this chunk's k
      const Panel& p = m_panels[i];
      panelRule(p.length, kEnd, pts);
      for (const auto& [t, wl] : pts) {
        const double sr = p.r0 + t * (p.r1 - p.r0), sz = p.z0 + t * (p.z1 - p.z0), w = wl * sr;
        for (std::size_t c = 0; c < nq; ++c) {
          const double k = m_k[ch.c0 + c], x = k * sr;
          const double ee = k * sz > -2.0 * kDecay ? std::exp(k * sz) : 0.0;
          const double eb = withBed ? std::exp(-k * (sz + 2.0 * h)) : 0.0;
          if (ee == 0.0 && eb == 0.0) continue;
          const double j0 = ::j0(x), j1 = ::j1(x);
          const double djm[2] = {-k * j1, x > 0 ? k * (j0 - j1 / x) : 0.5 * k};
          const double jm[2] = {j0, j1};
          for (int m = 0; m < 2; ++m) {
            ch.bodySrcS[m](i, c) += w * (ee + eb) * jm[m];
            ch.bodySrcD[m](i, c) += w * (p.nr * djm[m] * (ee + eb) + p.nz * jm[m] * k * (ee - eb));
          }
        }
      }
    }
    for (std::size_t i = 0; i < nl; ++i) {
      const Panel& p = m_lid[i];
      for (std::size_t c = 0; c < nq; ++c) {
        const double k = m_k[ch.c0 + c];
        const double u = 1.0 + (withBed ? std::exp(-2.0 * k * h) : 0.0);
        ch.lidField[0](i, c) = u * ::j0(k * p.rc);
        ch.lidField[1](i, c) = u * ::j1(k * p.rc);
      }
      panelRule(p.length, kEnd, pts);
      for (const auto& [t, wl] : pts) {
        const double sr = p.r0 + t * (p.r1 - p.r0), w = wl * sr;
        for (std::size_t c = 0; c < nq; ++c) {
          const double k = m_k[ch.c0 + c];
          const double u = 1.0 + (withBed ? std::exp(-2.0 * k * h) : 0.0);
          ch.lidSrcS[0](i, c) += w * u * ::j0(k * sr);
          ch.lidSrcS[1](i, c) += w * u * ::j1(k * sr);
        }
      }
    }
  }
  // Gauss points of the lid panels for the pole terms
  m_lidSourcePoints.clear();
  for (std::size_t j = 0; j < nl; ++j) {
    const Panel& p = m_lid[j];
    panelRule(p.length, m_kLid, pts);
    for (const auto& [t, wl] : pts) {
      const double sr = p.r0 + t * (p.r1 - p.r0);
      m_lidSourcePoints.push_back({sr, 0.0, wl * sr, int(j)});
    }
  }
}

double AxisymmetricRadiationSolver::irregularFrequencyEstimate() const {
  // the interior of a vertical cylinder of the waterline radius a and the draft T, phi = 0 on its wall and
  // bottom, phi_z = nu phi on its lid z = 0: phi = J_m(k r) sinh(k (z + T)) cos(m t) with J_m(k a) = 0, so
  // nu = k coth(k T); the lowest is m = 0, k a = j_{0,1} = 2.404826 (m = 1: j_{1,1} = 3.831706). Exact for a
  // truncated cylinder, an estimate for other hulls (John 1950).
  const double a = m_waterlineRadius, T = m_draft;
  const double kr = 2.404825557695773 / a;
  return std::sqrt(m_options.gravity * kr / std::tanh(kr * T));
}

void AxisymmetricRadiationSolver::solveMode(int mode, const Eigen::MatrixXcd& s, const Eigen::MatrixXcd& d,
                                            const LidSystem* lid, Eigen::Matrix2cd& forces,
                                            double& lidRatio) const {
  const std::size_t n = m_panels.size(), nl = lid ? m_lid.size() : 0, nt = n + nl;
  // body rows: 2 pi phi - D phi (+ nu S_bL phi'); lid rows: 4 pi phi' - D_Lb phi + nu S_LL phi'
  Eigen::MatrixXcd a(nt, nt);
  a.topLeftCorner(n, n) = -d;
  a.diagonal().head(n).array() += 2.0 * kPi;
  if (lid) {
    a.topRightCorner(n, nl) = lid->nu * lid->sBL;
    a.bottomLeftCorner(nl, n) = -lid->dLB;
    a.bottomRightCorner(nl, nl) = lid->nu * lid->sLL;
    a.diagonal().tail(nl).array() += 4.0 * kPi;
  }
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
  const double c = mode == 0 ? 2.0 * kPi : kPi;  // int_0^2pi cos^2(m t) dt
  const int cols = mode == 0 ? 1 : 2;
  Eigen::MatrixXcd rhs(nt, cols);
  const Eigen::VectorXcd nj[2] = {(mode == 0 ? m_nHeave : m_nSurge).cast<std::complex<double>>(),
                                  m_nPitch.cast<std::complex<double>>()};
  for (int j = 0; j < cols; ++j) {
    rhs.col(j).head(n) = -(s * nj[j]);
    if (lid) rhs.col(j).tail(nl) = -(lid->sLB * nj[j]);
  }
  const Eigen::MatrixXcd phi = lu.solve(rhs);
  if (lid)
    for (int j = 0; j < cols; ++j)
      lidRatio = std::max(
          lidRatio, phi.col(j).tail(nl).cwiseAbs().maxCoeff() / phi.col(j).head(n).cwiseAbs().maxCoeff());
  if (mode == 0) {
    forces(0, 0) =
        c *
        phi.col(0).head(n).cwiseProduct(m_nHeave.cwiseProduct(m_weight).cast<std::complex<double>>()).sum();
    forces(0, 1) = forces(1, 0) = forces(1, 1) = 0.0;
    return;
  }
  // forces(i, j): generalized force i (0 surge, 1 pitch) of the motion j
  const Eigen::VectorXcd ws = m_nSurge.cwiseProduct(m_weight).cast<std::complex<double>>();
  const Eigen::VectorXcd wp = m_nPitch.cwiseProduct(m_weight).cast<std::complex<double>>();
  for (int j = 0; j < 2; ++j) {
    forces(0, j) = c * phi.col(j).head(n).cwiseProduct(ws).sum();
    forces(1, j) = c * phi.col(j).head(n).cwiseProduct(wp).sum();
  }
}

RadiationCoefficients AxisymmetricRadiationSolver::solve(const std::vector<double>& frequencies) const {
  for (std::size_t i = 0; i < frequencies.size(); ++i)
    requireRange("frequency[" + std::to_string(i) + "]", frequencies[i], 0.0, false, 1e3, true);
  RadiationCoefficients out;
  out.frequencies = frequencies;
  std::sort(out.frequencies.begin(), out.frequencies.end());
  const std::size_t n = m_panels.size(), q = m_k.size();
  const double rho = m_options.waterDensity, h = m_options.waterDepth;
  const bool finite = std::isfinite(h);

  auto toMatrix = [&](const Eigen::Matrix2cd f[2], double omega, bool damping) {
    Matrix6d a = Matrix6d::Zero();
    auto val = [&](std::complex<double> x) { return damping ? -rho * omega * x.imag() : -rho * x.real(); };
    const double a11 = val(f[1](0, 0)), a15 = val(f[1](0, 1)), a51 = val(f[1](1, 0)), a55 = val(f[1](1, 1));
    a(0, 0) = a(1, 1) = a11;
    a(2, 2) = val(f[0](0, 0));
    a(3, 3) = a(4, 4) = a55;
    a(0, 4) = a15;
    a(4, 0) = a51;
    a(1, 3) = -a15;
    a(3, 1) = -a51;
    return a;
  };

  // limits: Rankine images only (in finite depth the sea bed's series; heave at omega = 0 diverges there, and its
  // entry keeps the deep-water rigid-lid value)
  out.heaveAddedMassZeroDiverges = finite;
  for (int lim = 0; lim < 2; ++lim) {
    const double sign = lim == 0 ? 1.0 : -1.0;  // omega = 0: rigid lid (+), omega = inf: phi = 0 (-)
    Eigen::Matrix2cd f[2];
    for (int m = 0; m < 2; ++m) {
      Eigen::MatrixXcd s = (m_sDirect[m] + sign * m_sSurface[m]).cast<std::complex<double>>();
      Eigen::MatrixXcd d = (m_dDirect[m] + sign * m_dSurface[m]).cast<std::complex<double>>();
      if (finite && (lim == 1 || m == 1)) {
        const Eigen::MatrixXd& si = lim == 1 ? m_sImagesInfinite[m] : m_sImagesZero;
        const Eigen::MatrixXd& di = lim == 1 ? m_dImagesInfinite[m] : m_dImagesZero;
        s = (m_sDirect[m] + sign * m_sSurface[m] + m_sBed[m] + si).cast<std::complex<double>>();
        d = (m_dDirect[m] + sign * m_dSurface[m] + m_dBed[m] + di).cast<std::complex<double>>();
      }
      double unused = 0.0;
      solveMode(m, s, d, nullptr, f[m], unused);  // the limits have no irregular frequencies: no lid
    }
    (lim == 0 ? out.addedMassZero : out.addedMassInfinite) = toMatrix(f, 0.0, false);
  }

  std::size_t widest = 0;
  for (const WaveChunk& ch : m_chunks) widest = std::max(widest, ch.c1 - ch.c0);
  for (const LidChunk& ch : m_lidChunks) widest = std::max(widest, ch.c1 - ch.c0);
  Eigen::MatrixXd sw(n, n), dw(n, n), scaled(n, widest);
  Eigen::VectorXd weightKind[3] = {Eigen::VectorXd(q), Eigen::VectorXd(q), Eigen::VectorXd(q)};
  Eigen::MatrixXcd s(n, n), d(n, n);
  Eigen::VectorXd a0(n), bS(n), bD(n);
  // the lid's blocks (removeIrregularFrequencies)
  const bool withLid = !m_lid.empty();
  const std::size_t nl = m_lid.size(), ql = m_kLidNodes;
  Eigen::VectorXd lidWeight[3] = {Eigen::VectorXd(ql), Eigen::VectorXd(ql), Eigen::VectorXd(ql)};
  Eigen::MatrixXd tSBL(n, nl), tSLB(nl, n), tDLB(nl, n), tSLL(nl, nl), lidScaled(nl, widest),
      bodyScaled(n, widest);
  Eigen::VectorXd a0L(nl), bSL(nl);
  LidSystem lid;
  for (double omega : out.frequencies) {
    const double nu = omega * omega / m_options.gravity;
    const double k0 = propagatingWaveNumber(nu, h);
    if (!(k0 < m_kMax))
      throw ParameterError("frequency " + std::to_string(omega) + " rad/s: wave number " +
                           std::to_string(k0) + " 1/m is beyond the panel resolution (k max " +
                           std::to_string(m_kMax) + " 1/m); use smaller panels or a lower frequency");
    // F(k) = (k + nu) / D(k), residue at k0
    auto dFun = [&](double k) {
      if (!finite) return k - nu;
      const double x = std::exp(-2.0 * k * h);
      return k * (1.0 - x) - nu * (1.0 + x);
    };
    double dPrime = 1.0;
    if (finite) {
      const double x = std::exp(-2.0 * k0 * h);
      dPrime = (1.0 - x) + 2.0 * k0 * h * x + 2.0 * nu * h * x;
    }
    const double res = (k0 + nu) / dPrime;
    double poleSum = 0.0;
    for (std::size_t c = 0; c < q; ++c) {
      const double k = m_k[c], w = m_kWeight[c];
      poleSum += w / (k - k0);
      const double F = (k + nu) / dFun(k);
      weightKind[0](c) = w * (F - 1.0);
      weightKind[1](c) = -w;
      weightKind[2](c) = w * F;
    }
    const double gammaRe = res * (std::log((m_kMax - k0) / k0) - poleSum);
    const std::complex<double> pole(gammaRe, kPi * res);
    // lid pairs: F u u - e e less q e e (q = 2 nu (1 - e^{-kb}) / k + 2 nu^2 (1 - e^{-kb})^2 / k^2, in closed
    // form below), on the nodes up to m_kLid
    std::complex<double> poleLid;
    if (withLid) {
      if (!(k0 < m_kLid))
        throw ParameterError("frequency " + std::to_string(omega) + " rad/s: wave number " +
                             std::to_string(k0) + " 1/m is beyond the lid's k rule (" +
                             std::to_string(m_kLid) +
                             " 1/m); use smaller waterline panels or a lower frequency");
      double poleSumLid = 0.0;
      for (std::size_t c = 0; c < ql; ++c) {
        const double k = m_k[c], w = m_kWeight[c], x = -std::expm1(-k * m_lidScale) / k;
        const double qk = 2.0 * nu * x + 2.0 * nu * nu * x * x;
        poleSumLid += w / (k - k0);
        lidWeight[0](c) = weightKind[0](c) - w * qk;
        lidWeight[1](c) = weightKind[1](c) - w * qk;
        lidWeight[2](c) = weightKind[2](c);
      }
      poleLid = {res * (std::log((m_kLid - k0) / k0) - poleSumLid), kPi * res};
      lid.nu = nu;
    }
    Eigen::Matrix2cd f[2];
    for (int m = 0; m < 2; ++m) {
      // principal-value part on the k rule, chunk by chunk on the panels each chunk reaches
      sw.setZero();
      dw.setZero();
      for (const WaveChunk& ch : m_chunks) {
        const std::size_t nq = ch.c1 - ch.c0, rows = ch.rows;
        scaled.topLeftCorner(rows, nq).noalias() =
            ch.field[m] * weightKind[ch.kind].segment(ch.c0, nq).asDiagonal();
        sw.topLeftCorner(rows, rows).noalias() += scaled.topLeftCorner(rows, nq) * ch.srcS[m].transpose();
        dw.topLeftCorner(rows, rows).noalias() += scaled.topLeftCorner(rows, nq) * ch.srcD[m].transpose();
      }
      // pole: field and source factors at k0
      for (std::size_t i = 0; i < n; ++i) {
        const double e =
            std::exp(k0 * m_panels[i].zc) + (finite ? std::exp(-k0 * (m_panels[i].zc + 2.0 * h)) : 0.0);
        a0(i) = e * (m == 0 ? ::j0(k0 * m_panels[i].rc) : ::j1(k0 * m_panels[i].rc));
      }
      bS.setZero();
      bD.setZero();
      for (const SourcePoint& sp : m_sourcePoints) {
        const Panel& p = m_panels[sp.panel];
        const double x = k0 * sp.r, j0 = ::j0(x), j1 = ::j1(x);
        const double e = std::exp(k0 * sp.z), eb = finite ? std::exp(-k0 * (sp.z + 2.0 * h)) : 0.0;
        const double jm = m == 0 ? j0 : j1, djm = m == 0 ? -k0 * j1 : k0 * (j0 - j1 / x);
        bS(sp.panel) += sp.w * (e + eb) * jm;
        bD(sp.panel) += sp.w * (p.nr * djm * (e + eb) + p.nz * jm * k0 * (e - eb));
      }
      sw = m_sDirect[m] + m_sSurface[m] + 2.0 * kPi * sw;
      dw = m_dDirect[m] + m_dSurface[m] + 2.0 * kPi * dw;
      if (finite) {
        sw += m_sBed[m];
        dw += m_dBed[m];
      }
      s = sw.cast<std::complex<double>>();
      d = dw.cast<std::complex<double>>();
      s.noalias() += (2.0 * kPi * pole) * (a0 * bS.transpose()).cast<std::complex<double>>();
      d.noalias() += (2.0 * kPi * pole) * (a0 * bD.transpose()).cast<std::complex<double>>();
      if (withLid) {
        tSBL.setZero();
        tSLB.setZero();
        tDLB.setZero();
        tSLL.setZero();
        for (const LidChunk& ch : m_lidChunks) {
          const std::size_t nq = ch.c1 - ch.c0, rows = ch.rows;
          const auto wk = lidWeight[ch.kind].segment(ch.c0, nq).asDiagonal();
          lidScaled.leftCols(nq).noalias() = ch.lidField[m] * wk;
          tSLL.noalias() += lidScaled.leftCols(nq) * ch.lidSrcS[m].transpose();
          if (rows == 0) continue;
          tSLB.leftCols(rows).noalias() += lidScaled.leftCols(nq) * ch.bodySrcS[m].transpose();
          tDLB.leftCols(rows).noalias() += lidScaled.leftCols(nq) * ch.bodySrcD[m].transpose();
          bodyScaled.topLeftCorner(rows, nq).noalias() = ch.bodyField[m] * wk;
          tSBL.topRows(rows).noalias() += bodyScaled.topLeftCorner(rows, nq) * ch.lidSrcS[m].transpose();
        }
        const double u0 = 1.0 + (finite ? std::exp(-2.0 * k0 * h) : 0.0);
        for (std::size_t i = 0; i < nl; ++i)
          a0L(i) = u0 * (m == 0 ? ::j0(k0 * m_lid[i].rc) : ::j1(k0 * m_lid[i].rc));
        bSL.setZero();
        for (const SourcePoint& sp : m_lidSourcePoints)
          bSL(sp.panel) += sp.w * u0 * (m == 0 ? ::j0(k0 * sp.r) : ::j1(k0 * sp.r));
        const LidTables& t = m_lidTables[m];
        const double c1 = 2.0 * nu, c2 = 2.0 * nu * nu;
        const std::complex<double> p = 2.0 * kPi * poleLid;
        lid.sBL = (t.rankSBL + 2.0 * kPi * tSBL + c1 * t.q1SBL + c2 * t.q2SBL).cast<std::complex<double>>();
        lid.sBL.noalias() += p * (a0 * bSL.transpose()).cast<std::complex<double>>();
        lid.sLB = (t.rankSLB + 2.0 * kPi * tSLB + c1 * t.q1SLB + c2 * t.q2SLB).cast<std::complex<double>>();
        lid.sLB.noalias() += p * (a0L * bS.transpose()).cast<std::complex<double>>();
        lid.dLB = (t.rankDLB + 2.0 * kPi * tDLB + c1 * t.q1DLB + c2 * t.q2DLB).cast<std::complex<double>>();
        lid.dLB.noalias() += p * (a0L * bD.transpose()).cast<std::complex<double>>();
        lid.sLL = (t.rankSLL + 2.0 * kPi * tSLL + c1 * t.q1SLL + c2 * t.q2SLL).cast<std::complex<double>>();
        lid.sLL.noalias() += p * (a0L * bSL.transpose()).cast<std::complex<double>>();
      }
      solveMode(m, s, d, withLid ? &lid : nullptr, f[m], out.lidPotentialRatio);
    }
    out.addedMass.push_back(toMatrix(f, omega, false));
    out.damping.push_back(toMatrix(f, omega, true));
    const Matrix6d& A = out.addedMass.back();
    const Matrix6d& B = out.damping.back();
    if (A(0, 4) != 0.0)
      out.reciprocityErrorAddedMass =
          std::max(out.reciprocityErrorAddedMass, std::abs(A(0, 4) - A(4, 0)) / std::abs(A(0, 4)));
    if (B(0, 4) != 0.0)
      out.reciprocityErrorDamping =
          std::max(out.reciprocityErrorDamping, std::abs(B(0, 4) - B(4, 0)) / std::abs(B(0, 4)));
  }
  return out;
}

namespace {
constexpr int kPairs[9][2] = {{0, 0}, {0, 4}, {1, 1}, {1, 3}, {2, 2}, {3, 1}, {3, 3}, {4, 0}, {4, 4}};
}

void writeWamitRadiation(const std::filesystem::path& file, const RadiationCoefficients& c,
                         const WamitScaling& sc) {
  sc.validate();
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
  out << std::scientific << std::setprecision(9);
  auto scale = [&](int i, int j) { return sc.density * std::pow(sc.length, 3 + (i >= 3) + (j >= 3)); };
  auto row = [&](double per, int i, int j, double abar, const double* bbar) {
    out << std::setw(17) << per << ' ' << std::setw(5) << i + 1 << ' ' << std::setw(5) << j + 1 << ' '
        << std::setw(17) << abar;
    if (bbar) out << ' ' << std::setw(17) << *bbar;
    out << '\n';
  };
  for (const auto& pr : kPairs)
    row(-1.0, pr[0], pr[1], c.addedMassZero(pr[0], pr[1]) / scale(pr[0], pr[1]), nullptr);
  for (const auto& pr : kPairs)
    row(0.0, pr[0], pr[1], c.addedMassInfinite(pr[0], pr[1]) / scale(pr[0], pr[1]), nullptr);
  for (std::size_t f = c.frequencies.size(); f-- > 0;) {
    const double omega = c.frequencies[f], per = 2.0 * kPi / omega;
    for (const auto& pr : kPairs) {
      const double b = c.damping[f](pr[0], pr[1]) / (scale(pr[0], pr[1]) * omega);
      row(per, pr[0], pr[1], c.addedMass[f](pr[0], pr[1]) / scale(pr[0], pr[1]), &b);
    }
  }
  if (!out) throw std::runtime_error("error writing '" + file.string() + "'");
}

void writeRadiationCsv(const std::filesystem::path& file, const RadiationCoefficients& c) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write '" + file.string() + "'");
  out << "omega_rad_s,period_s,A11_kg,A15_kgm,A51_kgm,A33_kg,A55_kgm2,B11_kg_s,B15_kgm_s,B51_kgm_s,B33_kg_s,"
         "B55_kgm2_s\n";
  out << std::setprecision(10);
  auto line = [&](double omega, double per, const Matrix6d& a, const Matrix6d* b) {
    out << omega << ',' << per << ',' << a(0, 0) << ',' << a(0, 4) << ',' << a(4, 0) << ',' << a(2, 2) << ','
        << a(4, 4);
    for (int k = 0; k < 5; ++k) {
      const int i[5] = {0, 0, 4, 2, 4}, j[5] = {0, 4, 0, 2, 4};
      out << ',' << (b ? (*b)(i[k], j[k]) : 0.0);
    }
    out << '\n';
  };
  Matrix6d zero = c.addedMassZero;
  if (c.heaveAddedMassZeroDiverges) zero(2, 2) = std::numeric_limits<double>::infinity();
  line(0.0, std::numeric_limits<double>::infinity(), zero, nullptr);
  for (std::size_t f = 0; f < c.frequencies.size(); ++f)
    line(c.frequencies[f], 2.0 * kPi / c.frequencies[f], c.addedMass[f], &c.damping[f]);
  line(std::numeric_limits<double>::infinity(), 0.0, c.addedMassInfinite, nullptr);
  if (!out) throw std::runtime_error("error writing '" + file.string() + "'");
}

}  // namespace icebond::hydro
