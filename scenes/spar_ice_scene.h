#pragma once
// The spar-ice scene's domain sizes (scenes/spar_ice_scene.cpp, docs/ice_feed.md), shared with the
// spar-ice benchmark and the tests.
#include "runtime/parameters.h"

namespace icebond::scenes {

// Characteristic length of a floating elastic plate, l = (E h^3 / (12 (1 - nu^2) rho_w g))^(1/4) [m]
// (Hetenyi's beam on an elastic foundation; about 23 m for h = 2 m, E = 4 GPa).
double characteristicLength(double youngsModulus, double poissonRatio, double thickness, double waterDensity,
                            double gravity);

struct SparIceDomain {
  double characteristicLength = 0.0;  // l [m]
  double diameter = 0.0;              // particle diameter D [m]
  int rows = 0;                       // lattice rows across the width (even) [-]
  double width = 0.0;                 // rows x D sqrt(3)/2 [m]
  double upstreamLength = 0.0;        // initial sheet length, hull waterline to the feed boundary [m]
  double downstreamLength = 0.0;      // removal line, from the hull axis [m]
};

// Domain of a spar-ice parameter set (the scene's keys); zero sizes take the derived defaults.
SparIceDomain sparIceDomain(const Parameters& p, double waterlineRadius, double waterDensity, double gravity);

}  // namespace icebond::scenes
