#pragma once
// A body posture: every parameter of the original body posture data structure. Continuous DOFs
// live in one flat float array (so interpolation and solving are loops), integer IDs in another;
// the named accessors sit on top. Computed fields are filled by forward kinematics
// (fillComputedFields) and are never read from input.

#include <array>
#include <cstdint>

#include <glm/vec3.hpp>

#include "signwright/kernel/dof.hpp"

namespace signwright {

// Positions and directions that forward kinematics derives from a posture, in the body frame
// (metres; unit vectors), so they do not change when the whole body moves or turns.
struct PostureComputed {
  std::array<glm::vec3, 2> palmCenter{};       // [sideIndex]
  std::array<glm::vec3, 2> palmOrientation{};  // palm normal: the direction the palm faces
  std::array<glm::vec3, 2> palmDirection{};    // direction the extended fingers point
  std::array<glm::vec3, 2> elbowCenter{};
  bool valid = false;  // false until fillComputedFields ran on the current values
};

// The contacts a hand shape declares between the thumb tip and the finger tips, one bit per finger:
// bit (finger - 1) is set when the thumb tip touches that finger's tip (index bit 0 .. pinky
// bit 3). The hand constraint solver keeps a declared contact (docs/constraints.md, "Contacts").
using ThumbContacts = std::uint8_t;
constexpr ThumbContacts thumbContactBit(Digit finger) {
  return static_cast<ThumbContacts>(1u << (static_cast<unsigned>(finger) - 1u));
}
inline constexpr ThumbContacts kAllThumbContacts = 0x0F;

struct Posture {
  std::array<float, kDofCount> dofs{};             // Dof-indexed, in the schema's units
  std::array<std::int64_t, kFieldCount> fields{};  // Field-indexed
  // Constraint groups the user switched off for this posture (bit i: constraint group i+1 of the
  // hand constraint solver); 0 means every constraint applies.
  std::uint32_t constraintsOff = 0;
  // The thumb contacts of each hand's shape ([sideIndex]), carried from the hand configuration
  // the posture was built from; the solver keeps them.
  std::array<ThumbContacts, 2> thumbContacts{};
  PostureComputed computed;

  // The neutral posture: every DOF and field at its schema default (the clinical zero position).
  static Posture neutral();

  float& operator[](Dof dof) { return dofs[index(dof)]; }
  float operator[](Dof dof) const { return dofs[index(dof)]; }
  std::int64_t& operator[](Field field) { return fields[index(field)]; }
  std::int64_t operator[](Field field) const { return fields[index(field)]; }

  float& thumb(Side side, ThumbDof joint) { return (*this)[thumbDof(side, joint)]; }
  float thumb(Side side, ThumbDof joint) const { return (*this)[thumbDof(side, joint)]; }
  float& finger(Side side, Digit digit, FingerDof joint) {
    return (*this)[fingerDof(side, digit, joint)];
  }
  float finger(Side side, Digit digit, FingerDof joint) const {
    return (*this)[fingerDof(side, digit, joint)];
  }

  glm::vec3 center() const {
    return {dofs[index(Dof::center_x)], dofs[index(Dof::center_y)], dofs[index(Dof::center_z)]};
  }
  glm::vec3 orientation() const {
    return {dofs[index(Dof::orientation_x)], dofs[index(Dof::orientation_y)],
            dofs[index(Dof::orientation_z)]};
  }
  void setCenter(glm::vec3 c);
  void setOrientation(glm::vec3 degrees);

  // Equal DOFs and fields (computed fields are ignored).
  bool sameValues(const Posture& other) const {
    return dofs == other.dofs && fields == other.fields && constraintsOff == other.constraintsOff &&
           thumbContacts == other.thumbContacts;
  }
};

// A hand configuration, stored once as a right hand: thumb then index..pinky joint angles in
// degrees (the kHandDofCount block of a side, wrist excluded).
using HandConfiguration = std::array<float, kHandDofCount>;

HandConfiguration handConfiguration(const Posture& posture, Side side);
// Applies a right-hand configuration to either hand. Every sided DOF is defined so that equal
// values on both sides are mirror images, so the left hand takes the same numbers: this is the one
// mirror function for hands.
void applyHandConfiguration(Posture& posture, Side side, const HandConfiguration& configuration);

// The posture seen in a mirror placed in the sagittal plane (x -> -x): right and left swap, turns
// and tilts of the head and body change sign, the body centre's x changes sign.
Posture mirrored(const Posture& posture);

}  // namespace signwright
