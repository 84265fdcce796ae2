// Material checks (ice/material.h): the restitution bound every way of building a material meets
// (keys, Python, C++), named in the error.
#include <gtest/gtest.h>

#include <string>

#include "common/validation.h"
#include "ice/material.h"

using namespace icebond;

TEST(Material, RestitutionBelowTheSmallestThatEndsAContactIsRefusedByName) {
  ice::Material m = ice::defaultIce();
  EXPECT_NO_THROW(m.validate());
  m.restitution = ice::kMinRestitution;
  EXPECT_NO_THROW(m.validate());
  m.restitution = 0.5 * ice::kMinRestitution;
  try {
    m.validate();
    FAIL() << "restitution " << m.restitution << " was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("restitution"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("0.002"), std::string::npos) << "the bound: " << e.what();
  }
}
