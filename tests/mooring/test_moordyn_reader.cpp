// MoorDyn v2 input files: a three-line chain mooring read field by field, and malformed or
// unsupported files rejected with the file, line, entry and allowed values in the message.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "common/validation.h"
#include "mooring/moordyn_reader.h"

using namespace icebond::mooring;

namespace {
const std::string kData = std::string(ICEBOND_TEST_DATA_DIR) + "/mooring/";

std::string errorOf(const std::string& file) {
  try {
    readMoorDynFile(kData + file);
  } catch (const icebond::ParameterError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(MooringMoorDynReader, ReadsLineTypesPointsLinesFailureAndOptions) {
  const MoorDynInput in = readMoorDynFile(kData + "three_line_chain.dat");
  ASSERT_EQ(in.config.lines.size(), 3u);
  const auto& l1 = in.config.lines[0];
  EXPECT_EQ(l1.properties.name, "chain");
  EXPECT_DOUBLE_EQ(l1.properties.diameter, 0.05);
  EXPECT_DOUBLE_EQ(l1.properties.massPerLength, 50.0);
  EXPECT_DOUBLE_EQ(l1.properties.axialStiffness, 1e8);
  EXPECT_DOUBLE_EQ(l1.properties.internalDampingRatio, 0.8);  // BA/-zeta = -0.8
  EXPECT_DOUBLE_EQ(l1.properties.normalDragCoefficient, 1.2);
  EXPECT_DOUBLE_EQ(l1.properties.normalAddedMassCoefficient, 1.0);
  EXPECT_DOUBLE_EQ(l1.properties.tangentialDragCoefficient, 0.05);
  EXPECT_DOUBLE_EQ(l1.properties.tangentialAddedMassCoefficient, 0.5);
  EXPECT_DOUBLE_EQ(l1.unstretchedLength, 100.0);
  EXPECT_EQ(l1.segmentCount, 20);
  EXPECT_TRUE(l1.anchor.isApprox(Eigen::Vector3d(82, 0, -50)));
  EXPECT_TRUE(l1.fairlead.isApprox(Eigen::Vector3d(2, 0, -5)));
  // line 3 lists the vessel point first: anchor and fairlead are still told apart
  EXPECT_TRUE(in.config.lines[2].anchor.isApprox(Eigen::Vector3d(-41, -71.01408, -50)));
  EXPECT_TRUE(in.config.lines[2].fairlead.isApprox(Eigen::Vector3d(-1, -1.7320508, -5)));
  EXPECT_DOUBLE_EQ(l1.failure.time, 30.0);
  EXPECT_DOUBLE_EQ(l1.failure.tension, 2e5);
  EXPECT_EQ(in.config.environment.waterDepth, 50.0);
  EXPECT_EQ(in.config.environment.seabedStiffness, 3e6);
  EXPECT_EQ(in.config.environment.seabedDamping, 3e5);
  EXPECT_EQ(in.config.maximumLineTimeStep, 0.002);
  // dtIC, TmaxIC and threshIC are the initial-condition settings; CdScaleIC changes nothing here
  EXPECT_EQ(in.initialConditions.interval, 1.0);
  EXPECT_EQ(in.initialConditions.maximumTime, 60.0);
  EXPECT_EQ(in.initialConditions.threshold, 0.001);
  EXPECT_TRUE(in.initialConditions.given);
  ASSERT_EQ(in.ignoredOptions.size(), 1u);
  EXPECT_EQ(in.ignoredOptions[0].rfind("CdScaleIC", 0), 0u) << in.ignoredOptions[0];
  // and the result builds a mooring whose three lines carry equal pretension
  MooringSystem system(in.config);
  EXPECT_NEAR(system.values()[1], system.values()[0], 1e-6 * system.values()[0]);
  EXPECT_NEAR(system.values()[2], system.values()[0], 1e-6 * system.values()[0]);
}

TEST(MooringMoorDynReader, MalformedOrUnsupportedFilesGiveClearErrors) {
  std::string m = errorOf("malformed_number.dat");
  EXPECT_NE(m.find("line 6"), std::string::npos) << m;
  EXPECT_NE(m.find("'EA' = '1.0E8x'"), std::string::npos) << m;
  EXPECT_NE(m.find("allowed"), std::string::npos) << m;
  m = errorOf("unknown_option.dat");
  EXPECT_NE(m.find("unknown option 'WarpFactor'"), std::string::npos) << m;
  EXPECT_NE(m.find("allowed: dtM"), std::string::npos) << m;
  m = errorOf("free_point.dat");
  EXPECT_NE(m.find("attachment 'Free' is not supported"), std::string::npos) << m;
  m = errorOf("does_not_exist.dat");
  EXPECT_NE(m.find("cannot be opened"), std::string::npos) << m;
  // a truncated line-type row and an undefined line type, from memory
  std::istringstream truncated(
      "--- LINE TYPES ---\nName Diam\n(-) (m)\nchain 0.05 50 1e8\n");
  try {
    parseMoorDyn(truncated, "memory");
    FAIL() << "truncated row accepted";
  } catch (const icebond::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("needs 10 columns"), std::string::npos) << e.what();
  }
  std::istringstream rods("--- ROD TYPES ---\n");
  EXPECT_THROW(parseMoorDyn(rods, "memory"), icebond::ParameterError);
}

TEST(MooringMoorDynReader, WrittenFileReadsBackToTheSameMooring) {
  const MoorDynInput in = readMoorDynFile(kData + "three_line_chain.dat");
  std::stringstream file;
  writeMoorDyn(in.config, file, "round trip");
  const MoorDynInput back = parseMoorDyn(file, "round trip");
  ASSERT_EQ(back.config.lines.size(), in.config.lines.size());
  for (std::size_t i = 0; i < in.config.lines.size(); ++i) {
    const auto &a = in.config.lines[i], &b = back.config.lines[i];
    EXPECT_TRUE(a.anchor.isApprox(b.anchor, 1e-9));
    EXPECT_TRUE(a.fairlead.isApprox(b.fairlead, 1e-9));
    EXPECT_DOUBLE_EQ(a.unstretchedLength, b.unstretchedLength);
    EXPECT_EQ(a.segmentCount, b.segmentCount);
    EXPECT_DOUBLE_EQ(a.properties.axialStiffness, b.properties.axialStiffness);
    EXPECT_DOUBLE_EQ(a.properties.internalDampingRatio, b.properties.internalDampingRatio);
    EXPECT_DOUBLE_EQ(a.properties.tangentialDragCoefficient, b.properties.tangentialDragCoefficient);
    EXPECT_DOUBLE_EQ(a.failure.time, b.failure.time);
  }
  EXPECT_DOUBLE_EQ(back.config.environment.waterDepth, 50.0);
  EXPECT_DOUBLE_EQ(back.config.maximumLineTimeStep, 0.002);
}
