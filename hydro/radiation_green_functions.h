#pragma once
// The axisymmetric radiation solver's Green functions (hydro/axisymmetric_radiation.h; docs/hydro.md
// section 13): the ring integrals of the Rankine source and of its images in the free surface and the
// sea bed, their adaptive quadrature over a meridian segment, the image series of the zero- and
// infinite-frequency limits in finite depth, the propagating wave number, and the lid's log kernels.
// Internal to the solver (namespace green): its tables are built from these sums.
#include <vector>

namespace icebond::hydro::green {

// kinds of Rankine term: the direct source, its image in z = 0, its image in the sea bed z = -h
enum class Image { Direct, Surface, Bed };

// A Rankine source at an image of the source point: at -zeta + offset if mirrored, else at zeta + offset,
// with a weight (its sign, and the Euler weight of the limits' image series below)
struct ImageSource {
  bool mirror;
  double offset;  // [m]
  double weight;
};

struct Segment {
  double r0, z0, r1, z1, nr, nz;
};

ImageSource imageSource(Image img, double depth);

// the log-singular self panel: the field point at parameter tc on the segment; each side mapped t = tc +- L
// u^3
void addSingular(double r, double z, const Segment& s, double tc, double S[2], double D[2]);

// S_m += weight int G_m rho ds and D_m += weight int dG_m/dn rho ds (modes m = 0, 1) of one image over the
// part [t0, t1] of the segment, bisected until each part is far enough from (r, z) for a 2-, 4- or
// 10-point Gauss rule; farImage: one of the limits' distant image series
void addAdaptive(double r, double z, const Segment& s, const ImageSource& img, bool farImage, double t0, double t1,
                 int level, double S[2], double D[2]);

// N for a body of largest radius rMax in depth h: at least 8 r_max / h, so that the images past the exact range are
// at least 16 r_max away (the Euler transform and the far-field tail need terms that are smooth in n)
int imageExactCount(double depth, double rMax);

// The image sources of the omega -> inf limit in depth h (signs alternating, Euler weights on the tail) and
// of the omega -> 0 limit (all of sign +1): |n| up to exact with weight 1, then the tapered tail
// (radiation_green_functions.cpp, "the sea-bed image series")
std::vector<ImageSource> infiniteFrequencyImages(double h, int exact);

std::vector<ImageSource> zeroFrequencyImages(double h, int exact);

// omega -> 0, m = 1: the images |n| > N of both kinds on both sides by the first two terms of the ring kernel's far
// field, G_1 = pi r rho / s^3 + (15 pi / 8) (r rho)^3 / s^7 + O(s^-11), s^2 = dz^2 + c^2, c^2 = r^2 + rho^2, with
// |dz| = 2 h |n| - b: b = z - zeta, z + zeta (n > 0: direct, mirror) and zeta - z, -(z + zeta) (n < 0). The sums over
// n by Euler-Maclaurin in its midpoint form, sum_{n > N} f(n) = int_{x0}^inf f dx + f'(x0) / 24 - 7 f'''(x0) / 5760
// + O(f^(5)), x0 = N + 1/2; with u0 = 2 h x0 - b, s0 = sqrt(u0^2 + c^2) (f''' to leading order in c / u0):
//   T3 = sum 1 / s^3 = 1 / (2 h s0 (s0 + u0)) - (h / 4) u0 / s0^5 + (7 / 12) h^3 / u0^6,
//   T7 = sum 1 / s^7 = 1 / (12 h u0^6) (leading order).
// On a sum of 1 / n^3 from N = 8 this is 4e-7 of the tail (2.8e-5 without the f''' term).
// Adds int G_1 rho ds to S1 and int dG_1/dn rho ds to D1 (4 Gauss points: the images are at least 2 h N away).
void addZeroFrequencyTail(double r, double z, const Segment& s, double h, int exact, double& S1, double& D1);

// wave number of the propagating mode: k tanh(k h) = nu
double propagatingWaveNumber(double nu, double h);

// S1 += int P1 rho ds, S2 += int P2 rho ds, D1 += int dP1/dn rho ds, D2 += int dP2/dn rho ds over the part
// [t0, t1] of a source segment, bisected near the field point's mirror image (where the kernels are
// log-singular)
struct LogSums {
  double s1[2] = {0, 0}, s2[2] = {0, 0}, d1[2] = {0, 0}, d2[2] = {0, 0};
};
void addLogAdaptive(double r, double z, const Segment& s, double b, double t0, double t1, int level,
                    bool withD, LogSums& out);

}  // namespace icebond::hydro::green
