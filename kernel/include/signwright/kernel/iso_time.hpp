#pragma once
// Times as files and the lexicon store them.

#include <string>

namespace signwright {

// The current time in UTC as ISO 8601 to the second: "2026-12-24T14:40:38Z".
std::string isoTimeNow();

}  // namespace signwright
