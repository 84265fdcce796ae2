#pragma once
// Scene and benchmark `granular-bed`: N monodisperse ice spheres (D = 0.76 m) in 3 hexagonal
// close-packed layers (ABA, layer spacing D sqrt(2/3), bottom centres at z = R) resting on the plane
// z = 0 under gravity, periodic in x and y, dt = 5e-5 s, no water, no bonds. This is the case IceBond
// is compared with LIGGGHTS on (bench/liggghts/in.granular_bed): keep it exactly this.
#include <memory>

#include "bullet_ext/ice_world.h"

namespace icebond::scenes {

struct GranularBedSetup {
  long particles = 30000;   // rounded to 3 x perRow x rows (rows even, for the periodic hcp)
  double diameter = 0.76;   // [m]
  double timeStep = 5e-5;   // [s]
  ice::Material material = ice::defaultIce();  // also the plane's
  ice::RestitutionModel restitutionModel = ice::RestitutionModel::ExactHertz;
  int layers = 3;
  double gravity = 9.80665;  // [m/s^2]
};

struct GranularBed {
  std::unique_ptr<btx::IceWorld> world;
  int perRow = 0, rows = 0, layers = 0;
  double boxX = 0, boxY = 0;  // periodic lengths [m]
};

GranularBed buildGranularBed(const GranularBedSetup& setup);

}  // namespace icebond::scenes
