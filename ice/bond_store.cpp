#include "ice/bond_store.h"

#include <cstring>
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
  constantsIndex.push_back(constantsRow({t, radiusI, radiusJ, massI, massJ, inertiaI, inertiaJ}));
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

std::uint32_t BondStore::constantsRow(const ConstantsKey& key) {
  if (m_constantsCache.size() != kConstantsCacheSize) m_constantsCache.assign(kConstantsCacheSize, {});
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the key's bits
  auto mix = [&h](double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  };
  h = (h ^ key.type) * 1099511628211ull;
  for (double x : {key.radiusI, key.radiusJ, key.massI, key.massJ, key.inertiaI, key.inertiaJ}) mix(x);
  ConstantsCacheEntry& e = m_constantsCache[(h ^ (h >> 32)) % kConstantsCacheSize];
  if (e.row != ~0u && e.key == key) return e.row;
  if (constants.size() >= std::numeric_limits<std::uint32_t>::max())
    throw ParameterError("bonds: at most 2^32 - 1 distinct bond constants");
  const BondType& bt = types[key.type];
  BondConstants c;
  c.section = bondSection(key.radiusI, key.radiusJ, bt.radiusMultiplier);
  c.stiffness = bondStiffness(c.section, bt.youngsModulus, bt.poissonRatio, key.radiusI, key.radiusJ);
  c.damping = bondDamping(c.stiffness, bt.dampingRatio, key.massI * key.massJ / (key.massI + key.massJ),
                          key.inertiaI * key.inertiaJ / (key.inertiaI + key.inertiaJ));
  constants.push_back(c);
  e.key = key;
  e.row = std::uint32_t(constants.size() - 1);
  return e.row;
}

void BondStore::reserve(std::size_t n) {
  constantsIndex.reserve(n);
  first.reserve(n); second.reserve(n); type.reserve(n); restLength.reserve(n); normal.reserve(n);
  normalForce.reserve(n); shearForce.reserve(n); twistMoment.reserve(n); bendMoment.reserve(n); status.reserve(n);
}

void BondStore::clear() {
  constantsIndex.clear(); constants.clear(); m_constantsCache.clear();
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
  m_constantsCache.clear();  // rows for new bonds are found afresh (sharing rows is only a saving)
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
}

}  // namespace icebond::ice
