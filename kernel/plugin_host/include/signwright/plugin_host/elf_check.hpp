#pragma once
// A library's ELF structure checked against its file before it is loaded: the dynamic loader maps
// a library's segments as its headers describe them, and touching a page past the end of a cut
// file (a copy that stopped, a full disk) kills the process with SIGBUS. A library that does not
// fit its file is refused instead, with the reason.

#include <filesystem>
#include <optional>
#include <string>

namespace signwright::plugin {

// Why the ELF file at `path` cannot be complete ("truncated: segment 2 ends at byte 1843200, the
// file has 1048576 bytes"), or nothing. Checks a 64-bit ELF file of this machine's byte order: its
// header, the program and section header tables and every segment and section with bytes in the
// file. Anything else (not ELF, another class) is left to the loader, which refuses it before
// mapping it.
std::optional<std::string> elfStructureProblem(const std::filesystem::path& path);

}  // namespace signwright::plugin
