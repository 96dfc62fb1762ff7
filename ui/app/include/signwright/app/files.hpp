#pragma once
// Files the front ends write for people: checked before long work, written whole or not at all,
// and, when the place asked for fails, saved where the person can find them again.

#include <string>
#include <string_view>

#include "signwright/kernel/result.hpp"

namespace signwright::app {

// Why a file cannot be written at `path` ("" when it looks writable): its folder is missing or
// not writable, or the path is a folder. Checked before long work (a recording, a calibration, an
// export), so that the work is not done for nothing.
std::string outputFileProblem(const std::string& path);

// Writes `text` to `path` whole or not at all (a temporary file beside it, renamed into place).
Status writeFileAtomically(const std::string& path, std::string_view text);

// Saves work that could not be written where the person asked (`what` names it: "capture") to a
// new file in the user's data folder (signwright/recovered/, beside the user lexicon), else the
// temporary folder; answers its path, or "" when nothing could be written anywhere.
std::string saveRecoveryFile(std::string_view what, std::string_view text);

}  // namespace signwright::app
