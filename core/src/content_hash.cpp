// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/content_hash.h"

#include <nettle/sha2.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <system_error>

#include "meshqa/error.h"

namespace meshqa {
namespace {

std::string hex_digest(sha256_ctx& context) {
  std::uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&context, sizeof digest, digest);
  static const char kHex[] = "0123456789abcdef";
  std::string text;
  text.reserve(2 * sizeof digest);
  for (const std::uint8_t byte : digest) text += kHex[byte >> 4], text += kHex[byte & 15];
  return text;
}

}  // namespace

std::string file_sha256(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw FileError(file, "not a regular file");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw FileError(file, "cannot open: " + std::generic_category().message(errno));
  sha256_ctx context;
  sha256_init(&context);
  std::uint8_t buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, in.get())) > 0) sha256_update(&context, got, buffer);
  if (std::ferror(in.get())) throw FileError(file, "cannot read: " + std::generic_category().message(errno));
  return hex_digest(context);
}

std::string text_sha256(std::string_view text) {
  sha256_ctx context;
  sha256_init(&context);
  sha256_update(&context, text.size(), reinterpret_cast<const std::uint8_t*>(text.data()));
  return hex_digest(context);
}

}  // namespace meshqa
