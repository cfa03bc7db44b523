// SPDX-License-Identifier: GPL-3.0-or-later
// The contents of one named section of a 64-bit ELF file, read with a few small
// reads (no mapping): how the registry reads a plugin module's metadata without
// loading the module.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace meshqa::detail {

struct ElfSection {
  bool found = false;    // the file is an ELF file with that section
  std::string contents;  // its bytes, when found
  std::string problem;   // why the file could not be read as ELF, else empty
};

// Sections larger than max_size are a problem, not read.
ElfSection read_elf_section(const std::string& file, const std::string& name, std::size_t max_size);

}  // namespace meshqa::detail
