// SPDX-License-Identifier: GPL-3.0-or-later
// The ELF section reader, which the registry runs on every file it finds on the
// plugin path before trusting it: any bytes at all, as a file.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "elf_section.h"
#include "fuzz_common.h"

namespace {

constexpr std::size_t kMaxSection = std::size_t{1} << 16;

// Where each input is written, and removed once read.
const std::string& input_file() {
  static const std::string file =
      (std::filesystem::temp_directory_path() / ("meshqa_fuzz_elf_" + std::to_string(getpid()) + ".so")).string();
  return file;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& file = input_file();
  std::FILE* out = std::fopen(file.c_str(), "wb");
  meshqa::fuzz::require(out != nullptr, "cannot write the input file");
  const bool written = std::fwrite(data, 1, size, out) == size;
  meshqa::fuzz::require(std::fclose(out) == 0 && written, "cannot write the input file");
  const meshqa::detail::ElfSection section = meshqa::detail::read_elf_section(file, ".meshqa_plugin", kMaxSection);
  std::remove(file.c_str());
  meshqa::fuzz::require(!section.found || section.problem.empty(), "a section both found and refused");
  meshqa::fuzz::require(section.contents.size() <= size && section.contents.size() <= kMaxSection,
                        "a section larger than the file or the limit");
  meshqa::fuzz::require(section.found || section.contents.empty(), "contents of a section not found");
  return 0;
}
