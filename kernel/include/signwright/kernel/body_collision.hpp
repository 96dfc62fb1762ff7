#pragma once
// Keeping the hands out of each other and out of the body. The hands (palm, thumb and finger
// segments), the forearms, the head and the torso are capsules on the canonical body; where a
// hand's capsule passes into the other hand, the other forearm, the head or the torso, the hand is
// moved out along the way the two capsules separate fastest, just to the surface (so a contact
// stays a contact), and its arm re-solved with the arm IK keeping the palm's orientation and the
// elbow's swivel. Both hands move half the way when they meet each other; a hand moves alone out
// of a forearm, the head or the torso. Every move is recorded: which hand, how far, which of its
// parts went into what.
//
// The capsules' radii (kernel/src/body_collision.cpp) make touching fingers keep their centres
// 1.5 cm apart; the head and torso capsules lie about a centimetre inside the body's surface, so
// they stop a hand passing through and move a hand the lexicon places on the face or the chest
// at most about that centimetre.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "signwright/kernel/posture.hpp"

namespace signwright {

struct CollisionMove {
  Side side = Side::Right;  // the hand that was moved
  std::string part;         // the hand's part that went in ("right index tip")
  std::string obstacle;     // what it went into ("left thumb", "left forearm", "head", "torso")
  float depth = 0.0f;       // metres it was inside before the move
  glm::vec3 offset{0.0f};   // how the palm centre moved, body frame, metres
};

struct KeepApartOptions {
  int maxMoves = 8;  // moves in all before it stops (each re-solves an arm)
  // Overlap below this is contact, not a collision (metres).
  float tolerance = 0.0005f;
};

// Moves the hands of `posture` out of each other and out of the forearms, head and torso, as
// above; returns the moves made (none when nothing passed into anything). DOFs of the arms and
// wrists change, nothing else.
std::vector<CollisionMove> keepApart(Posture& posture, const KeepApartOptions& options = {});

// The deepest overlap of a hand with the other hand, the other forearm, the head or the torso in
// `posture` (metres; 0 when nothing overlaps), for checks and tests.
float deepestOverlap(const Posture& posture);

}  // namespace signwright
