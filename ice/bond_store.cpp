#include "ice/bond_store.h"

#include <cstring>
#include <limits>
#include <string>

#include "common/validation.h"

namespace icebond::ice {

void BondType::validate() const {
  requireRange("bond youngs-modulus", youngsModulus, 0.0, false, 1e15, true);
  requireRange("bond poisson-ratio", poissonRatio, -1.0, false, 0.5, false);
  requireRange("bond radius-multiplier", radiusMultiplier, 0.0, false, 10.0, true);
  requireRange("bond-strength", tensileStrength, 0.0, false, 1e12, true);
  requireRange("bond-shear-strength", shearStrength, 0.0, false, 1e12, true);
  requireRange("bond-damping", dampingRatio, 0.0, true, 10.0, true);
}

std::uint16_t BondStore::addType(const BondType& t) {
  t.validate();
  if (types.size() >= std::numeric_limits<std::uint16_t>::max())
    throw ParameterError("bond types: at most 65535 types");
  types.push_back(t);
  return std::uint16_t(types.size() - 1);
}

std::size_t BondStore::add(std::uint32_t i, std::uint32_t j, double length, const Eigen::Vector3d& n,
                           std::uint16_t t, double radiusI, double radiusJ, double massI, double massJ,
                           double inertiaI, double inertiaJ) {
  if (i == j) throw ParameterError("bond: particle " + std::to_string(i) + " cannot be bonded to itself");
  if (t >= types.size()) throw ParameterError("bond: type " + std::to_string(t) + " does not exist");
  requirePositive("bond rest length", length);
  requirePositive("bond particle radius", radiusI);
  requirePositive("bond particle radius", radiusJ);
  if (i > j) std::swap(i, j);
  const BondType& bt = types[t];
  BondConstants c;
  c.section = bondSection(radiusI, radiusJ, bt.radiusMultiplier);
  c.stiffness = bondStiffness(c.section, bt.youngsModulus, bt.poissonRatio, radiusI, radiusJ);
  c.damping = bondDamping(c.stiffness, bt.dampingRatio, massI * massJ / (massI + massJ),
                          inertiaI * inertiaJ / (inertiaI + inertiaJ));
  constantsIndex.push_back(constantsRow(t, c));
  first.push_back(i);
  second.push_back(j);
  type.push_back(t);
  restLength.push_back(length);
  normal.push_back(n.normalized());
  normalForce.push_back(0.0);
  shearForce.push_back(Eigen::Vector3d::Zero());
  twistMoment.push_back(0.0);
  bendMoment.push_back(Eigen::Vector3d::Zero());
  status.push_back(BondStatus::Intact);
  return first.size() - 1;
}

namespace {
std::uint64_t rowHash(std::uint16_t type, const BondConstants& c) {
  static_assert(sizeof(BondConstants) == 12 * sizeof(double), "BondConstants is 12 doubles without padding");
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the type and the constants' bits
  h = (h ^ type) * 1099511628211ull;
  std::uint64_t bits[12];
  std::memcpy(bits, &c, sizeof bits);
  for (std::uint64_t x : bits) h = (h ^ x) * 1099511628211ull;
  return h;
}
}  // namespace

void BondStore::indexRows() {
  m_rowsByValue.clear();
  m_rowType.assign(constants.size(), 0);
  std::vector<char> seen(constants.size(), 0);
  for (std::size_t b = 0; b < size(); ++b) {
    const std::uint32_t r = constantsIndex[b];
    if (seen[r]) continue;
    seen[r] = 1;
    m_rowType[r] = type[b];
    m_rowsByValue.emplace(rowHash(type[b], constants[r]), r);
  }
  m_rowsIndexed = true;
}

std::uint32_t BondStore::constantsRow(std::uint16_t t, const BondConstants& c) {
  if (!m_rowsIndexed) indexRows();
  const std::uint64_t h = rowHash(t, c);
  for (auto [it, end] = m_rowsByValue.equal_range(h); it != end; ++it)
    if (m_rowType[it->second] == t && std::memcmp(&constants[it->second], &c, sizeof c) == 0) return it->second;
  if (constants.size() >= std::numeric_limits<std::uint32_t>::max())
    throw ParameterError("bonds: at most 2^32 - 1 distinct bond constants");
  constants.push_back(c);
  m_rowType.push_back(t);
  const auto r = std::uint32_t(constants.size() - 1);
  m_rowsByValue.emplace(h, r);
  ++m_constantsVersion;
  return r;
}

void BondStore::reserve(std::size_t n) {
  constantsIndex.reserve(n);
  first.reserve(n); second.reserve(n); type.reserve(n); restLength.reserve(n); normal.reserve(n);
  normalForce.reserve(n); shearForce.reserve(n); twistMoment.reserve(n); bendMoment.reserve(n); status.reserve(n);
}

void BondStore::clear() {
  constantsIndex.clear(); constants.clear();
  m_rowsByValue.clear(); m_rowType.clear(); m_rowsIndexed = false; ++m_constantsVersion;
  first.clear(); second.clear(); type.clear(); restLength.clear(); normal.clear(); normalForce.clear();
  shearForce.clear(); twistMoment.clear(); bendMoment.clear(); status.clear();
}

namespace {
template <class T>
void compactRows(std::vector<T>& v, const std::vector<std::uint32_t>& keep, std::size_t newCount) {
  for (std::size_t b = 0; b < keep.size(); ++b)
    if (keep[b] != kIndexRemoved && keep[b] != b) v[keep[b]] = v[b];
  v.resize(newCount);
}
void compactRows(Vector3Column& v, const std::vector<std::uint32_t>& keep, std::size_t newCount) {
  compactRows(v.x, keep, newCount);
  compactRows(v.y, keep, newCount);
  compactRows(v.z, keep, newCount);
}
void writeColumn(StateWriter& out, const Vector3Column& v) {
  out.writeVector(v.x);
  out.writeVector(v.y);
  out.writeVector(v.z);
}
void readColumn(StateReader& in, Vector3Column& v) {
  in.readVector(v.x);
  in.readVector(v.y);
  in.readVector(v.z);
  if (v.y.size() != v.x.size() || v.z.size() != v.x.size())
    throw CheckpointError("checkpoint is corrupt: bond vector components differ in length");
}
}  // namespace

void BondStore::compact(const std::vector<std::uint32_t>& keep, std::size_t n) {
  compactRows(first, keep, n); compactRows(second, keep, n); compactRows(type, keep, n);
  compactRows(restLength, keep, n); compactRows(constantsIndex, keep, n); compactRows(normal, keep, n); compactRows(normalForce, keep, n);
  compactRows(shearForce, keep, n); compactRows(twistMoment, keep, n); compactRows(bendMoment, keep, n);
  compactRows(status, keep, n);
  // rows no bond uses any more are dropped (the order kept), so the index rebuilt from the bonds
  // is the whole table, here as after a load
  std::vector<std::uint32_t> row(constants.size(), kIndexRemoved);
  for (std::uint32_t r : constantsIndex) row[r] = 0;
  std::uint32_t kept = 0;
  for (std::size_t r = 0; r < row.size(); ++r)
    if (row[r] == 0) row[r] = kept++;
  if (kept == constants.size()) return;
  for (std::size_t r = 0; r < row.size(); ++r)
    if (row[r] != kIndexRemoved) constants[row[r]] = constants[r];
  constants.resize(kept);
  for (std::uint32_t& r : constantsIndex) r = row[r];
  m_rowsIndexed = false;
  ++m_constantsVersion;
}

void BondStore::saveState(StateWriter& out) const {
  out.tag("bonds");
  out.write(std::uint64_t(types.size()));
  for (const BondType& t : types) out.write(t);
  out.writeVector(first); out.writeVector(second); out.writeVector(type); out.writeVector(restLength);
  out.writeVector(constantsIndex); out.writeVector(constants); writeColumn(out, normal);
  out.writeVector(normalForce); writeColumn(out, shearForce); out.writeVector(twistMoment);
  writeColumn(out, bendMoment); out.writeVector(status);
}

void BondStore::loadState(StateReader& in) {
  in.expectTag("bonds");
  in.expectCount("bond types", types.size());
  for (const BondType& t : types) {
    const BondType saved = in.read<BondType>();
    if (std::memcmp(&saved, &t, sizeof(BondType)) != 0)
      throw CheckpointError("checkpoint does not match the scene: a bond type (modulus, strength, damping) differs "
                            "from the one the scene's parameters give");
  }
  in.readVector(first); in.readVector(second); in.readVector(type); in.readVector(restLength);
  in.readVector(constantsIndex); in.readVector(constants); readColumn(in, normal);
  in.readVector(normalForce); readColumn(in, shearForce); in.readVector(twistMoment);
  readColumn(in, bendMoment); in.readVector(status);
  const std::size_t n = first.size();
  for (std::size_t size : {second.size(), type.size(), restLength.size(), constantsIndex.size(), normal.size(), normalForce.size(), shearForce.size(), twistMoment.size(),
                           bendMoment.size(), status.size()})
    if (size != n) throw CheckpointError("checkpoint is corrupt: bond arrays differ in length");
  for (std::uint16_t t : type)
    if (t >= types.size()) throw CheckpointError("checkpoint is corrupt: a bond refers to a missing type");
  for (std::uint32_t c : constantsIndex)
    if (c >= constants.size()) throw CheckpointError("checkpoint is corrupt: a bond refers to missing constants");
  m_rowsIndexed = false;
  ++m_constantsVersion;
}

}  // namespace icebond::ice
