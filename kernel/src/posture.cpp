#include "signwright/kernel/posture.hpp"

#include <algorithm>
#include <utility>

namespace signwright {

Posture Posture::neutral() {
  Posture posture;
  const auto dofs = dofTable();
  for (std::size_t i = 0; i < kDofCount; ++i) posture.dofs[i] = dofs[i].defaultValue;
  const auto fields = fieldTable();
  for (std::size_t i = 0; i < kFieldCount; ++i) posture.fields[i] = fields[i].defaultValue;
  return posture;
}

void Posture::setCenter(glm::vec3 c) {
  (*this)[Dof::center_x] = c.x;
  (*this)[Dof::center_y] = c.y;
  (*this)[Dof::center_z] = c.z;
  computed.valid = false;
}

void Posture::setOrientation(glm::vec3 degrees) {
  (*this)[Dof::orientation_x] = degrees.x;
  (*this)[Dof::orientation_y] = degrees.y;
  (*this)[Dof::orientation_z] = degrees.z;
  computed.valid = false;
}

HandConfiguration handConfiguration(const Posture& posture, Side side) {
  HandConfiguration configuration{};
  const std::size_t first = index(handFirstDof(side));
  std::copy_n(posture.dofs.begin() + static_cast<std::ptrdiff_t>(first), kHandDofCount,
              configuration.begin());
  return configuration;
}

void applyHandConfiguration(Posture& posture, Side side, const HandConfiguration& configuration) {
  const std::size_t first = index(handFirstDof(side));
  std::copy(configuration.begin(), configuration.end(),
            posture.dofs.begin() + static_cast<std::ptrdiff_t>(first));
  posture.computed.valid = false;
}

Posture mirrored(const Posture& posture) {
  Posture result = posture;
  // Whole sides swap: each sided DOF means the same anatomical motion on both sides.
  const std::size_t right = index(sideFirstDof(Side::Right));
  const std::size_t left = index(sideFirstDof(Side::Left));
  for (std::size_t i = 0; i < kSideDofCount; ++i) {
    std::swap(result.dofs[right + i], result.dofs[left + i]);
  }
  std::swap(result[Field::rHand_ID], result[Field::lHand_ID]);
  std::swap(result.thumbContacts[0], result.thumbContacts[1]);
  std::swap(result[Field::head_rEyeID], result[Field::head_lEyeID]);
  // Reflection x -> -x keeps rotations about X and reverses those about Y and Z.
  result[Dof::center_x] = -posture[Dof::center_x];
  result[Dof::orientation_y] = -posture[Dof::orientation_y];
  result[Dof::orientation_z] = -posture[Dof::orientation_z];
  result[Dof::head_tiltA] = -posture[Dof::head_tiltA];
  result[Dof::head_turnA] = -posture[Dof::head_turnA];
  result[Dof::head_gazeTurnA] = -posture[Dof::head_gazeTurnA];
  result.computed.valid = false;
  return result;
}

}  // namespace signwright
