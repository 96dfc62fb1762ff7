#include "signwright/kernel/sentence.hpp"

#include <algorithm>
#include <cmath>

#include "signwright/kernel/forward_kinematics.hpp"
#include "signwright/kernel/number_format.hpp"

namespace signwright {

namespace {

struct SignKeys {
  std::vector<SentenceKey> keys;  // times from 0
  std::string gloss;
};

glm::vec3 palm(Posture posture, Side side) {
  fillComputedFields(posture);
  return posture.computed.palmCenter[sideIndex(side)];
}

double handTravel(const Posture& from, const Posture& to) {
  double distance = 0.0;
  for (Side side : {Side::Right, Side::Left}) {
    distance =
        std::max(distance, static_cast<double>(glm::length(palm(from, side) - palm(to, side))));
  }
  return distance;
}

// Explanations round to what a person reads: milliseconds and millimetres.
std::string rounded(double value, double step) {
  return formatFloat(static_cast<float>(std::round(value / step) * step));
}

std::string seconds(double t) {
  return rounded(t, 0.001) + " s";
}

// DOF range an articulator covers.
std::pair<std::size_t, std::size_t> articulatorDofs(Articulator articulator) {
  switch (articulator) {
    case Articulator::RightHandShape:
      return {index(handFirstDof(Side::Right)), kHandDofCount};
    case Articulator::LeftHandShape:
      return {index(handFirstDof(Side::Left)), kHandDofCount};
    case Articulator::RightLocation:
      return {index(sideFirstDof(Side::Right)), kSideDofCount - kHandDofCount};
    case Articulator::LeftLocation:
      return {index(sideFirstDof(Side::Left)), kSideDofCount - kHandDofCount};
  }
  return {0, 0};
}

const char* articulatorName(Articulator articulator) {
  switch (articulator) {
    case Articulator::RightHandShape:
      return "right hand shape";
    case Articulator::LeftHandShape:
      return "left hand shape";
    case Articulator::RightLocation:
      return "right hand location";
    case Articulator::LeftLocation:
      return "left hand location";
  }
  return "?";
}

// The options and the signs must make a sentence: every error before anything is composed.
Status checkSentence(const std::vector<SignTimeline>& signs, const SentenceOptions& options) {
  if (signs.empty()) return Error{"sentence: no signs"};
  if (!(options.tempo > 0.0)) return Error{"sentence: tempo must be > 0"};
  for (std::size_t i = 0; i < signs.size(); ++i) {
    if (signs[i].keys.empty())
      return Error{"sentence: sign " + std::to_string(i) + " (" + signs[i].gloss +
                   ") has no postures"};
    if (i < options.signSpeed.size() && !(options.signSpeed[i] > 0.0)) {
      return Error{"sentence: speed of sign " + std::to_string(i) + " (" + signs[i].gloss +
                   ") must be > 0"};
    }
  }
  for (const BorderEdit& edit : options.borderEdits) {
    if (edit.border + 1 >= signs.size()) {
      return Error{"sentence: border " + std::to_string(edit.border) + " does not exist (" +
                   std::to_string(signs.size()) + " signs have " +
                   std::to_string(signs.size() - 1) + " borders)"};
    }
    if (edit.action == BorderEdit::Action::SetTransitionDuration && !(edit.value > 0.0)) {
      return Error{"sentence: border " + std::to_string(edit.border) +
                   ": a transition lasts more than 0 s"};
    }
  }
  return {};
}

// 1. Each sign at its own speed and the global tempo, times from 0.
std::vector<SignKeys> retimeSigns(const std::vector<SignTimeline>& signs,
                                  const SentenceOptions& options) {
  std::vector<SignKeys> parts(signs.size());
  for (std::size_t i = 0; i < signs.size(); ++i) {
    const double speed =
        (i < options.signSpeed.size() ? options.signSpeed[i] : 1.0) * options.tempo;
    const double start = signs[i].keys.front().time;
    parts[i].gloss = signs[i].gloss;
    for (const TimelineKey& key : signs[i].keys) {
      parts[i].keys.push_back(
          {(key.time - start) / speed, key.posture, static_cast<int>(i), key.source});
    }
  }
  return parts;
}

// 2. Metathesis: reverse a sign that allows it when that starts it nearer the previous end.
void applyMetathesis(const std::vector<SignTimeline>& signs, std::vector<SignKeys>& parts,
                     std::vector<ProcessStep>& steps) {
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (!signs[i].allowsMetathesis || parts[i].keys.size() < 2) continue;
    const Posture& previousEnd = parts[i - 1].keys.back().posture;
    const double forward = handTravel(previousEnd, parts[i].keys.front().posture);
    const double reversed = handTravel(previousEnd, parts[i].keys.back().posture);
    if (reversed + 1e-4 < forward) {
      const double length = parts[i].keys.back().time;
      std::reverse(parts[i].keys.begin(), parts[i].keys.end());
      for (SentenceKey& key : parts[i].keys) key.time = length - key.time;
      steps.push_back({"metathesis", i - 1,
                       parts[i].gloss + " plays its segments in reverse order: its start is " +
                           formatFloat(static_cast<float>(reversed)) + " m from where " +
                           parts[i - 1].gloss + " ended instead of " +
                           formatFloat(static_cast<float>(forward)) + " m"});
    }
  }
}

// 3. Hold deletion at the borders, where a transition movement meets a sign's own movement.
void deleteBorderHolds(std::vector<SignKeys>& parts, std::vector<ProcessStep>& steps) {
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    auto& left = parts[i].keys;
    auto& right = parts[i + 1].keys;
    // Final hold of the left sign preceded by a movement: keys n-3 != n-2 == n-1.
    if (left.size() >= 3 &&
        samePosture(left[left.size() - 1].posture, left[left.size() - 2].posture) &&
        !samePosture(left[left.size() - 2].posture, left[left.size() - 3].posture)) {
      const double held = left.back().time - left[left.size() - 2].time;
      left.pop_back();
      steps.push_back(
          {"hold deletion", i,
           "the final hold of " + parts[i].gloss + " (" + seconds(held) + ") is dropped"});
    }
    // Initial hold of the right sign followed by a movement.
    if (right.size() >= 3 && samePosture(right[0].posture, right[1].posture) &&
        !samePosture(right[1].posture, right[2].posture)) {
      const double held = right[1].time - right[0].time;
      right.erase(right.begin());
      for (SentenceKey& key : right) key.time -= held;
      steps.push_back(
          {"hold deletion", i,
           "the initial hold of " + parts[i + 1].gloss + " (" + seconds(held) + ") is dropped"});
    }
  }
}

// 4. Border edits that remove or change postures.
Status applyBorderEdits(const std::vector<BorderEdit>& edits, std::vector<SignKeys>& parts,
                        std::vector<ProcessStep>& steps) {
  for (const BorderEdit& edit : edits) {
    auto& left = parts[edit.border].keys;
    auto& right = parts[edit.border + 1].keys;
    switch (edit.action) {
      case BorderEdit::Action::DeleteLeftEnd:
        if (left.size() < 2)
          return Error{"sentence: border " + std::to_string(edit.border) + ": " +
                       parts[edit.border].gloss + " has no posture left to delete"};
        left.pop_back();
        steps.push_back({"border edit", edit.border,
                         "deleted the last posture of " + parts[edit.border].gloss});
        break;
      case BorderEdit::Action::DeleteRightStart: {
        if (right.size() < 2)
          return Error{"sentence: border " + std::to_string(edit.border) + ": " +
                       parts[edit.border + 1].gloss + " has no posture left to delete"};
        const double shift = right[1].time - right[0].time;
        right.erase(right.begin());
        for (SentenceKey& key : right) key.time -= shift;
        steps.push_back({"border edit", edit.border,
                         "deleted the first posture of " + parts[edit.border + 1].gloss});
        break;
      }
      case BorderEdit::Action::ModifyLeftEnd:
        edit.overrides.applyTo(left.back().posture);
        steps.push_back({"border edit", edit.border,
                         "changed the last posture of " + parts[edit.border].gloss});
        break;
      case BorderEdit::Action::ModifyRightStart:
        edit.overrides.applyTo(right.front().posture);
        steps.push_back({"border edit", edit.border,
                         "changed the first posture of " + parts[edit.border + 1].gloss});
        break;
      case BorderEdit::Action::SetTransitionDuration:
        break;  // applied below
    }
  }
  return {};
}

// 5. Assimilation: anticipate the next sign's articulators at the end of the previous sign.
void assimilate(const SentenceOptions& options, std::vector<SignKeys>& parts,
                std::vector<ProcessStep>& steps) {
  const float w = static_cast<float>(std::clamp(options.assimilationDegree, 0.0, 1.0));
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    Posture& end = parts[i].keys.back().posture;
    const Posture& next = parts[i + 1].keys.front().posture;
    for (Articulator articulator : options.assimilated) {
      const auto [first, count] = articulatorDofs(articulator);
      float change = 0.0f;
      for (std::size_t d = first; d < first + count; ++d) {
        const float target = end.dofs[d] + (next.dofs[d] - end.dofs[d]) * w;
        change = std::max(change, std::abs(target - end.dofs[d]));
        end.dofs[d] = target;
      }
      if (change > 1e-3f) {
        end.computed.valid = false;
        steps.push_back({"assimilation", i,
                         std::string(articulatorName(articulator)) + " of " + parts[i + 1].gloss +
                             " anticipated at the end of " + parts[i].gloss + " (degree " +
                             formatFloat(w) + ", up to " + formatFloat(change) + " deg)"});
      }
    }
  }
}

// 6. Concatenate with transitions (movement epenthesis) between the signs.
void concatenate(const SentenceOptions& options, std::vector<SignKeys>& parts,
                 SentenceTimeline& result) {
  double time = 0.0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) {
      const Posture& from = result.keys.back().posture;
      const Posture& to = parts[i].keys.front().posture;
      double gap = options.abuttingGapSeconds;
      std::string how = "signs abut";
      if (options.movementEpenthesis) {
        const double distance = handTravel(from, to);
        const EpenthesisModel& m = options.epenthesis;
        gap = std::clamp(m.baseSeconds + distance / m.speedMetresPerSecond, m.minimumSeconds,
                         m.maximumSeconds) /
              options.tempo;
        how = "a transition of " + seconds(gap) + " for " + rounded(distance, 0.001) +
              " m of hand travel";
      }
      for (const BorderEdit& edit : options.borderEdits) {
        if (edit.border == i - 1 && edit.action == BorderEdit::Action::SetTransitionDuration) {
          gap = edit.value;
          how = "a transition of " + seconds(gap) + " (border edit)";
          result.steps.push_back({"border edit", i - 1, "transition set to " + seconds(gap)});
        }
      }
      if (options.movementEpenthesis) result.steps.push_back({"movement epenthesis", i - 1, how});
      result.spans.push_back({SentenceSpan::Kind::Transition, i - 1,
                              parts[i - 1].gloss + " -> " + parts[i].gloss, time, time + gap});
      time += gap;
    }
    const double start = time;
    const double offset = time - parts[i].keys.front().time;
    for (SentenceKey& key : parts[i].keys) {
      key.time += offset;
      result.keys.push_back(std::move(key));
    }
    time = result.keys.back().time;
    result.spans.push_back({SentenceSpan::Kind::Sign, i, parts[i].gloss, start, time});
  }
}

}  // namespace

Gesture SentenceTimeline::toGesture() const {
  Gesture gesture;
  for (const SentenceKey& key : keys) gesture.keyframes.push_back({key.time, key.posture});
  return gesture;
}

Result<SentenceTimeline> composeSentence(const std::vector<SignTimeline>& signs,
                                         const SentenceOptions& options) {
  if (Status valid = checkSentence(signs, options); !valid) return valid.error();
  SentenceTimeline result;
  std::vector<SignKeys> parts = retimeSigns(signs, options);
  if (options.metathesis) applyMetathesis(signs, parts, result.steps);
  if (options.holdDeletion && options.movementEpenthesis) deleteBorderHolds(parts, result.steps);
  if (Status edited = applyBorderEdits(options.borderEdits, parts, result.steps); !edited) {
    return edited.error();
  }
  if (options.assimilation && options.assimilationDegree > 0.0) {
    assimilate(options, parts, result.steps);
  }
  concatenate(options, parts, result);
  return result;
}

}  // namespace signwright
