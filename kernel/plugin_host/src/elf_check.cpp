#include "signwright/plugin_host/elf_check.hpp"

#include <elf.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <utility>
#include <vector>

namespace signwright::plugin {
namespace {

constexpr unsigned char kNativeData =
    std::endian::native == std::endian::little ? ELFDATA2LSB : ELFDATA2MSB;

// Whether [offset, offset + size) lies inside a file of `fileSize` bytes (without overflow).
bool inside(std::uint64_t offset, std::uint64_t size, std::uint64_t fileSize) {
  return offset <= fileSize && size <= fileSize - offset;
}

std::string endsPast(const std::string& what, std::uint64_t offset, std::uint64_t size,
                     std::uint64_t fileSize) {
  const std::uint64_t end = offset + size < offset ? UINT64_MAX : offset + size;
  return "truncated: " + what + " ends at byte " + std::to_string(end) + ", the file has " +
         std::to_string(fileSize) + " bytes";
}

// A header table of `count` records at `offset` (the program or the section headers, `what`), and
// the bytes each record says it has in the file (`extent`: offset and size, size 0 for none):
// why they do not fit the file, or nothing.
template <typename Record, typename Extent>
std::optional<std::string> checkTable(std::ifstream& file, std::uint64_t fileSize,
                                      std::uint64_t offset, std::size_t count,
                                      std::size_t entrySize, const std::string& what,
                                      const std::string& item, Extent extent) {
  if (count == 0) return std::nullopt;
  if (entrySize != sizeof(Record))
    return "not a valid ELF file: " + what + " entries of " + std::to_string(entrySize) +
           " bytes (expected " + std::to_string(sizeof(Record)) + ")";
  const std::uint64_t bytes = std::uint64_t{count} * sizeof(Record);
  if (!inside(offset, bytes, fileSize)) return endsPast("the " + what, offset, bytes, fileSize);
  std::vector<Record> records(count);
  file.seekg(static_cast<std::streamoff>(offset));
  file.read(reinterpret_cast<char*>(records.data()), static_cast<std::streamsize>(bytes));
  if (!file) return endsPast("the " + what, offset, bytes, fileSize);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto [start, size] = extent(records[i]);
    if (size > 0 && !inside(start, size, fileSize))
      return endsPast(item + " " + std::to_string(i), start, size, fileSize);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> elfStructureProblem(const std::filesystem::path& path) {
  std::error_code error;
  const std::uint64_t fileSize = std::filesystem::file_size(path, error);
  if (error) return std::nullopt;  // the loader says why it cannot open it
  std::ifstream file(path, std::ios::binary);
  if (!file) return std::nullopt;
  unsigned char ident[EI_NIDENT] = {};
  file.read(reinterpret_cast<char*>(ident), EI_NIDENT);
  if (!file || std::memcmp(ident, ELFMAG, SELFMAG) != 0 || ident[EI_CLASS] != ELFCLASS64 ||
      ident[EI_DATA] != kNativeData) {
    return std::nullopt;
  }
  if (fileSize < sizeof(Elf64_Ehdr))
    return endsPast("the ELF header", 0, sizeof(Elf64_Ehdr), fileSize);
  Elf64_Ehdr header;
  file.seekg(0);
  file.read(reinterpret_cast<char*>(&header), sizeof header);
  if (!file) return endsPast("the ELF header", 0, sizeof(Elf64_Ehdr), fileSize);

  using Extent = std::pair<std::uint64_t, std::uint64_t>;
  if (auto problem =
          checkTable<Elf64_Phdr>(file, fileSize, header.e_phoff, header.e_phnum, header.e_phentsize,
                                 "program header table", "segment", [](const Elf64_Phdr& segment) {
                                   return Extent{segment.p_offset, segment.p_filesz};
                                 }))
    return problem;
  return checkTable<Elf64_Shdr>(
      file, fileSize, header.e_shoff, header.e_shnum, header.e_shentsize, "section header table",
      "section", [](const Elf64_Shdr& section) {
        return Extent{section.sh_offset, section.sh_type == SHT_NOBITS ? 0 : section.sh_size};
      });
}

}  // namespace signwright::plugin
