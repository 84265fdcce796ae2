#include "hydro/radiation_green_functions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "hydro/quadrature.h"

namespace icebond::hydro::green {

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


ImageSource imageSource(Image img, double depth) {
  switch (img) {
    case Image::Surface: return {true, 0.0, 1.0};
    case Image::Bed: return {true, -2.0 * depth, 1.0};
    case Image::Direct: break;
  }
  return {false, 0.0, 1.0};
}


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

}  // namespace icebond::hydro::green
