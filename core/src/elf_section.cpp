// SPDX-License-Identifier: GPL-3.0-or-later
#include "elf_section.h"

#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <system_error>
#include <vector>

namespace meshqa::detail {
namespace {

class File {
 public:
  explicit File(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}
  ~File() {
    if (fd_ >= 0) ::close(fd_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  bool open() const { return fd_ >= 0; }
  std::uint64_t size() const {
    struct stat st {};
    return ::fstat(fd_, &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
  }
  // Exactly `count` bytes at `offset`, or false.
  bool read(std::uint64_t offset, void* into, std::size_t count) const {
    auto* out = static_cast<char*>(into);
    while (count > 0) {
      const ssize_t got = ::pread(fd_, out, count, static_cast<off_t>(offset));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) return false;
      out += got, offset += static_cast<std::uint64_t>(got), count -= static_cast<std::size_t>(got);
    }
    return true;
  }

 private:
  int fd_;
};

ElfSection problem(std::string text) {
  ElfSection out;
  out.problem = std::move(text);
  return out;
}

// [offset, offset + size) lies inside a file of `file_size` bytes.
bool inside(std::uint64_t offset, std::uint64_t size, std::uint64_t file_size) {
  return offset <= file_size && size <= file_size - offset;
}

}  // namespace

ElfSection read_elf_section(const std::string& path, const std::string& name, std::size_t max_size) {
  const File file(path);
  if (!file.open()) return problem("cannot be read: " + std::generic_category().message(errno));
  const std::uint64_t file_size = file.size();
  Elf64_Ehdr header{};
  if (!file.read(0, &header, sizeof header) || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0)
    return problem("not a shared library (no ELF header)");
  if (header.e_ident[EI_CLASS] != ELFCLASS64 || header.e_ident[EI_DATA] != ELFDATA2LSB)
    return problem("not a 64-bit little-endian ELF file");
  if (header.e_shentsize != sizeof(Elf64_Shdr) || header.e_shnum == 0 || header.e_shstrndx == SHN_UNDEF ||
      header.e_shstrndx >= header.e_shnum)
    return problem("an ELF file without a usable section table");
  std::vector<Elf64_Shdr> sections(header.e_shnum);
  const std::uint64_t table_size = std::uint64_t{header.e_shnum} * sizeof(Elf64_Shdr);
  if (!inside(header.e_shoff, table_size, file_size) ||
      !file.read(header.e_shoff, sections.data(), static_cast<std::size_t>(table_size)))
    return problem("a truncated ELF file (its section table lies past its end)");
  const Elf64_Shdr& names = sections[header.e_shstrndx];
  constexpr std::uint64_t kMaxNames = std::uint64_t{1} << 24;
  if (names.sh_type == SHT_NOBITS || names.sh_size > kMaxNames || !inside(names.sh_offset, names.sh_size, file_size))
    return problem("an ELF file whose section names cannot be read");
  std::string table(static_cast<std::size_t>(names.sh_size), '\0');
  if (!file.read(names.sh_offset, table.data(), table.size()))
    return problem("an ELF file whose section names cannot be read");
  for (const Elf64_Shdr& section : sections) {
    if (section.sh_name >= table.size()) continue;
    const char* start = table.data() + section.sh_name;
    if (std::string_view(start, ::strnlen(start, table.size() - section.sh_name)) != name) continue;
    if (section.sh_type == SHT_NOBITS || !inside(section.sh_offset, section.sh_size, file_size))
      return problem("a truncated ELF file (section " + name + " lies past its end)");
    if (section.sh_size > max_size)
      return problem("section " + name + " is larger than " + std::to_string(max_size) + " bytes");
    ElfSection out;
    out.found = true;
    out.contents.resize(static_cast<std::size_t>(section.sh_size));
    if (!file.read(section.sh_offset, out.contents.data(), out.contents.size()))
      return problem("cannot read section " + name);
    return out;
  }
  return {};
}

}  // namespace meshqa::detail
