#pragma once
// The hand constraint solver: every hand Signwright shows, interpolates or captures is made natural
// unless the user switched a constraint group off (Posture::constraintsOff). See
// docs/constraints.md.
//
// Constraint groups (constraint_groups.hpp), in the order the solver applies them:
//   staticLimits      each joint within its range of motion (kernel/data/dof_schema.json)
//   intraFinger       dipFE = 2/3 pipFE, both ways: editing the DIP moves the PIP
//   mcpPipCoupling    mcpFE = k pipFE, 0 <= k <= 1/2 (optional, off unless enabled)
//   interFinger       MCP flexion limits that depend on the neighbouring fingers
//   influenceFactors  passive fingers stay within a factor of an active finger's MCP flexion
//   abduction         middle finger straight, ring follows the pinky, fingers converge in a fist
//   thumb             cmcFE = 2 (mcpFE - 30), cmcAA = 7/5 mcpAA, optional ipFE = a mcpAA
// The dynamic tables (kernel/data/hand_constraints.json) are parsed once into HandConstraintTables;
// the jobs read flat arrays and never allocate.
//
// What the solver guarantees for a hand (and tests):
//  - The result satisfies every enabled constraint.
//  - The active DOF (the joint a user or device moves) keeps its value as far as the enabled
//    constraints allow; the passive ones move as little as possible, in the weighted least-squares
//    sense, to satisfy them. Without an active DOF the hand is projected to the nearest feasible
//    configuration. Flexion is solved first; abduction limits then follow the solved flexion.
//  - solve(solve(x)) == solve(x), bit for bit; a small change of x gives a small change of the
//    result; the same input always gives the same output.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "signwright/kernel/constraint_groups.hpp"
#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright {

inline constexpr std::uint32_t kAllConstraintGroups = (1u << kConstraintGroupCount) - 1u;
// The groups that apply unless switched off: all but the optional MCP = k PIP coupling.
inline constexpr std::uint32_t kDefaultConstraintGroups =
    kAllConstraintGroups & ~constraintBit(ConstraintGroup::McpPipCoupling);

struct HandConstraintOptions {
  // Applies ConstraintGroup::McpPipCoupling (mcpFE = k pipFE) unless the posture switched it off.
  bool mcpPipCoupling = false;
  // k of the MCP-PIP coupling, in [kMin, kMax] of the tables ([0, 1/2]); 1/2 suits dynamic cases.
  // The partial-observation solve also uses it to share a total flexion between MCP and PIP.
  float mcpPipK = 0.5f;
  // a >= 0 of the weak thumb constraint ipFE = a mcpAA (part of the thumb group); unset: not
  // applied.
  std::optional<float> thumbWeakA;
};

// The groups a solve applies to `posture`: the default groups, plus the MCP-PIP coupling when the
// options enable it, minus the groups the posture switched off.
std::uint32_t enabledConstraintGroups(const Posture& posture, const HandConstraintOptions& options);

// One change the solver made, and the constraint that decided it.
struct ConstraintAdjustment {
  Dof dof = Dof::center_x;
  float before = 0.0f;  // schema units (degrees)
  float after = 0.0f;
  ConstraintGroup group = ConstraintGroup::StaticLimits;
  std::string_view
      rule;  // e.g. "dmin(ring) = max(middle - 20, pinky - 44, smin)"; owned by the tables
  std::string_view
      source;  // source key, e.g. "diss-2.2.4-item4" (HandConstraintTables::sourceText)
};

// Caller-owned record of a solve (optional). Fixed capacity: recording never allocates.
class HandConstraintContext {
 public:
  static constexpr std::size_t kCapacity = 160;

  void clear() {
    count_ = 0;
    dropped_ = 0;
    relaxedGroups_ = 0;
  }
  std::span<const ConstraintAdjustment> adjustments() const { return {records_.data(), count_}; }
  std::size_t dropped() const { return dropped_; }  // adjustments beyond kCapacity
  // Groups whose rules contradicted each other and had to give way (possible only when other
  // groups are switched off or a custom table is inconsistent): bit constraintBit(group).
  std::uint32_t relaxedGroups() const { return relaxedGroups_; }

  void record(const ConstraintAdjustment& adjustment) {
    if (count_ < kCapacity) {
      records_[count_++] = adjustment;
    } else {
      ++dropped_;
    }
  }
  void markRelaxed(ConstraintGroup group) { relaxedGroups_ |= constraintBit(group); }

 private:
  std::array<ConstraintAdjustment, kCapacity> records_{};
  std::size_t count_ = 0;
  std::size_t dropped_ = 0;
  std::uint32_t relaxedGroups_ = 0;
};

// ---- Runtime tables --------------------------------------------------------------------------

// Fingers of the four-finger chain, 0 index .. 3 pinky (Digit value - 1).
inline constexpr std::size_t kFingerCount = 4;
enum class InfluenceSubrange : std::uint8_t { Low = 0, Middle = 1, High = 2 };
inline constexpr std::size_t kInfluenceSubrangeCount = 3;

// The dynamic constraint tables, built once from JSON (authoring form) into flat numbers and
// prebuilt rule texts (runtime form). Angles in degrees. Read-only after construction; the texts
// that ConstraintAdjustment refers to live here, so the tables must outlive those records.
struct HandConstraintTables {
  // Static limits of every posture DOF (the DOF schema), and their rule texts.
  std::array<float, kDofCount> staticMin{};
  std::array<float, kDofCount> staticMax{};
  std::array<std::string, kDofCount> staticRule;  // "index.mcpFE within [-22, 83]"
  std::array<std::string_view, kDofCount>
      staticSource;  // the DOF schema's source keys (static storage)

  // intraFinger: dipFE = dipPerPip * pipFE.
  float dipPerPip = 0.0f;
  std::string intraRule, intraSource;

  // mcpPipCoupling: mcpFE = k pipFE.
  float mcpPipKMin = 0.0f, mcpPipKMax = 0.0f, mcpPipKDefault = 0.0f;
  std::string mcpPipRule, mcpPipSource;

  // interFinger: for each adjacent pair p (index-middle, middle-ring, ring-pinky) the window
  //   pairLower[p] <= mcpFE(finger p + 1) - mcpFE(finger p) <= pairUpper[p]
  // that the dmax/dmin lines imply. lineRule[f][0] is finger f's dmax line, [1] its dmin line.
  std::array<float, kFingerCount - 1> pairLower{};
  std::array<float, kFingerCount - 1> pairUpper{};
  std::array<std::array<std::string, 2>, kFingerCount> lineRule;
  std::array<std::array<std::string, 2>, kFingerCount> lineSource;

  // influenceFactors[active][subrange][passive] (diagonal unused), degrees.
  std::array<std::array<std::array<float, kFingerCount>, kInfluenceSubrangeCount>, kFingerCount>
      influence{};
  std::array<float, 2> subrangeBoundary{};  // low | middle | high
  float subrangeBlendWidth = 0.0f;
  std::array<std::array<std::array<std::string, kFingerCount>, kInfluenceSubrangeCount>,
             kFingerCount>
      influenceRule;
  std::array<std::array<std::string, kInfluenceSubrangeCount>, kFingerCount> influenceSource;
  bool influenceValuesAreEstimates = false;

  // abduction
  float middleAbductionTolerance = 0.0f;
  float ringPinkyMaxGap = 0.0f;
  float convergenceMinimumScale = 0.0f;
  std::string middleRule, middleSource, ringPinkyRule, ringPinkySource, convergenceRule,
      convergenceSource;

  // thumb: cmcFE >= cmcFlexionRatio (mcpFE - cmcFlexionMcpOffset) (= when cmcFlexionEquality);
  // cmcAA = cmcAbductionRatio mcpAA; ipFE = a mcpAA with a >= thumbWeakAMin.
  float cmcFlexionRatio = 0.0f, cmcFlexionMcpOffset = 0.0f, cmcAbductionRatio = 0.0f,
        thumbWeakAMin = 0.0f;
  bool cmcFlexionEquality = false;
  std::string cmcFlexionRule, cmcFlexionSource, cmcAbductionRule, cmcAbductionSource, ipWeakRule,
      ipWeakSource;

  // partialObservation
  // Degrees per degree of PIP flexion when a total flexion is shared out.
  float fingerShareMcp = 0.0f;  // < 0: use HandConstraintOptions::mcpPipK
  float fingerShareDip = 0.0f;
  float thumbShareMcp = 0.0f, thumbShareIp = 0.0f;
  float observedWeight = 0.0f;

  // Source keys and their texts: the "sources" of the JSON, then the DOF schema's sources.
  std::vector<std::pair<std::string, std::string>> sources;
  std::string_view sourceTextOf(std::string_view key) const;  // empty when unknown

  // The influence factor of `active` on `passive` (finger indices) at the active MCP flexion
  // `activeMcp` (degrees): the subrange's value, blended linearly across subrange boundaries.
  float influenceFactor(std::size_t active, std::size_t passive, float activeMcp) const;
  // The subrange whose value dominates at `activeMcp` (for explanations).
  InfluenceSubrange subrangeOf(float activeMcp) const;
};

// Parses a "signwright.handconstraints/1" document. Every problem is reported, one line each,
// naming its JSON path ("interFinger.lines[3].limit: ...").
Result<HandConstraintTables> parseHandConstraintTables(std::string_view json);
// The tables bundled with the kernel (kernel/data/hand_constraints.json), parsed on first use.
const HandConstraintTables& handConstraintTables();
// The bundled JSON text.
std::string_view bundledHandConstraintsJson();

// ---- Jobs ------------------------------------------------------------------------------------

// Solves one hand in place (ozz-style job). Run() validates first, never throws, never allocates.
struct HandConstraintSolver {
  // A posture's DOFs (at least kDofCount values, schema units); the hand block of `side` is read
  // and written in place. Not owned; required.
  std::span<float> dofs;
  // Which hand; required (the zero value is not a side).
  Side side{};
  // Groups to apply, bits constraintBit(group); see enabledConstraintGroups(). Default: every group
  // but the optional MCP-PIP coupling.
  std::uint32_t enabledGroups = kDefaultConstraintGroups;
  // The joint being moved, which keeps its value as far as the constraints allow; a DOF of this
  // hand. Unset: the whole hand is projected to the nearest feasible configuration.
  std::optional<Dof> active;
  // Optional per-joint weights of the least-squares distance, kHandDofCount values > 0 in hand
  // block order (empty: all 1). A heavier joint moves less. Not owned.
  std::span<const float> weights;
  // Numbers of the constraints; required (default: the bundled tables). Not owned.
  const HandConstraintTables* tables = &handConstraintTables();
  // Required; not owned.
  const HandConstraintOptions* options = &kDefaultOptions;
  // Optional; receives every adjustment. Not owned; not cleared by Run.
  HandConstraintContext* context = nullptr;
  // The thumb contacts the hand's shape declares (Posture::thumbContacts of this side): after the
  // constraints, the thumb moves along its natural configurations until its tip is on those finger
  // tips again (docs/constraints.md, "Contacts"). Ignored while a thumb joint is the active one.
  ThumbContacts thumbContacts = 0;

  // False when: dofs has fewer than kDofCount values; side is not Right or Left; enabledGroups
  // has bits beyond the known groups; active is not a DOF of this hand; weights is neither empty
  // nor kHandDofCount positive finite values; tables or options is null; options.mcpPipK is
  // outside the table's [kMin, kMax]; options.thumbWeakA is below the table's minimum; a DOF of the
  // hand is not finite.
  bool Validate() const;
  bool Run() const;

  static const HandConstraintOptions kDefaultOptions;
};

// One observed joint angle, e.g. a glove sensor mapped to a DOF.
struct DofObservation {
  Dof dof = Dof::center_x;  // a DOF of the solved hand
  float value = 0.0f;       // schema units
  float confidence = 1.0f;  // [0, 1]: 0 ignores the observation, 1 trusts it fully
};

// One total flexion of a digit (a single bend sensor along it): for a finger mcpFE + pipFE + dipFE,
// for the thumb mcpFE + ipFE.
struct FlexionObservation {
  Digit digit = Digit::Thumb;
  float totalFlexion = 0.0f;  // degrees
  float confidence = 1.0f;    // [0, 1]
};

// Partial observation (data gloves): from some observed DOFs and/or total flexions, infers the
// whole hand through the couplings and returns it natural. The DOFs passed in are the prior (the
// previous frame, or the neutral posture): an unobserved joint that no coupling links to an
// observation keeps its prior value. An observation with confidence c replaces its prior value by
// prior + c (observed - prior) and then outweighs the prior in the final constraint solve.
struct PartialObservationSolver {
  std::span<float> dofs;  // in: prior posture; out: inferred natural posture. Required, not owned.
  Side side{};            // required
  std::span<const DofObservation> observations;  // DOFs of this hand; not owned
  std::span<const FlexionObservation> flexions;  // at most one per digit; not owned
  std::uint32_t enabledGroups = kDefaultConstraintGroups;
  const HandConstraintTables* tables = &handConstraintTables();
  const HandConstraintOptions* options = &HandConstraintSolver::kDefaultOptions;
  HandConstraintContext* context = nullptr;  // receives the adjustments of the final solve

  // False when any HandConstraintSolver condition fails, when there are more than
  // kMaxObservations observations, when an observation names a DOF outside this hand, when a
  // value or confidence is not finite or a confidence is outside [0, 1], or when a digit has two
  // flexion observations.
  bool Validate() const;
  bool Run() const;

  static constexpr std::size_t kMaxObservations = kHandDofCount;
};

// Solves both hands of a posture with the groups enabledConstraintGroups(posture, options) and,
// when static limits apply, keeps every other DOF of the posture (arms, wrists, head) within its
// range. `active` may be any DOF (a hand DOF keeps its value as far as the hand's constraints
// allow). Invalidates posture.computed when a value changed. Returns false only for invalid
// options.
bool solvePosture(Posture& posture, const HandConstraintOptions& options = {},
                  std::optional<Dof> active = {}, HandConstraintContext* context = nullptr);

}  // namespace signwright
