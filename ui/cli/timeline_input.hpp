#pragma once
// What render and export take: FILE (a posture, gesture, sign or text document, or - for stdin;
// the neutral posture when there is none), --sign GLOSS [--language CODE] from the lexicon,
// --sentence "GLOSSES" or --text FILE.swtext. A sign, sentence or text becomes one timeline.

#include <optional>
#include <string>

#include "command.hpp"
#include "signwright/kernel/gesture_sampler.hpp"
#include "signwright/kernel/posture.hpp"

namespace signwright::cli {

struct TimelineInput {
  std::optional<Posture> posture;     // a posture document, or nothing given
  std::optional<GestureTrack> track;  // a gesture, sign, sentence or text
  std::string name;                   // for messages and titles
};

// Reads the input the arguments name. On failure reports every problem and sets `exitCode`
// (1 for I/O or a missing lexicon, 2 for bad input).
std::optional<TimelineInput> loadTimelineInput(CommandContext& ctx, const Arguments& args,
                                               int& exitCode);

}  // namespace signwright::cli
