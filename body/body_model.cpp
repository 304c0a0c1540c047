#include "body/body_model.h"

#include <stdexcept>
#include <string>

#include "body/units.h"

namespace occsim::body {

SegmentModel uniform_segment(Segment s, const Solid& solid, double mass_kg) {
  SegmentModel m;
  m.segment = s;
  m.solid = solid;
  m.mass_kg = mass_kg;
  m.principal_inertia_kg_m2 = principal_inertia_kg_m2(solid, mass_kg);
  m.specific_gravity = mass_kg / volume_m3(solid) / units::kWaterDensity_kg_per_m3;
  m.com_from_proximal_end_m = centroid_from_proximal_end_m(solid);
  return m;
}

void add_segment_load(BodyModel& model, Segment s, double load_kg) {
  SegmentModel m = model.segment(s);
  m.mass_kg += load_kg;
  model.set(m);
  model.mass_kg += load_kg;
}

const SegmentModel& BodyModel::segment(Segment s) const {
  const int slot = segment_slot[index_of(s)];
  if (slot < 0)
    throw std::out_of_range(std::string(name_of(kind)) + " has no segment " +
                            std::string(name_of(s)));
  return segments[static_cast<std::size_t>(slot)];
}

const JointModel& BodyModel::joint(Joint j) const {
  const int slot = joint_slot[index_of(j)];
  if (slot < 0)
    throw std::out_of_range(std::string(name_of(kind)) + " has no joint " +
                            std::string(name_of(j)));
  return joints[static_cast<std::size_t>(slot)];
}

bool BodyModel::is_terminal(Segment s) const {
  for (const JointModel& j : joints)
    if (j.parent == s) return false;
  return true;
}

namespace {

// Replaces items[slot], or appends the item and records its slot if slot < 0.
template <class T>
void put(std::vector<T>& items, int& slot, const T& item) {
  if (slot < 0) {
    slot = static_cast<int>(items.size());
    items.push_back(item);
  } else {
    items[static_cast<std::size_t>(slot)] = item;
  }
}

}  // namespace

void BodyModel::set(const SegmentModel& s) { put(segments, segment_slot[index_of(s.segment)], s); }

void BodyModel::set(const JointModel& j) { put(joints, joint_slot[index_of(j.joint)], j); }

}  // namespace occsim::body
