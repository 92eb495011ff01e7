#include "core/sha256.h"

#include <openssl/evp.h>

#include <sys/types.h>
#include <array>
#include <cerrno>

#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/input_error.h"

namespace tailsim {
namespace {

struct ContextDeleter {
  void operator()(EVP_MD_CTX* c) const noexcept { EVP_MD_CTX_free(c); }
};

/// One running digest; a failure of OpenSSL itself (out of memory) is not bad input.
class Digest {
 public:
  Digest() : ctx_(EVP_MD_CTX_new()) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("OpenSSL: cannot start a SHA-256 digest");
  }
  void update(const void* data, std::size_t size) {
    if (size > 0 && EVP_DigestUpdate(ctx_.get(), data, size) != 1)
      throw std::runtime_error("OpenSSL: SHA-256 update failed");
  }
  std::string hex() {
    std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
    unsigned int size = 0;
    if (EVP_DigestFinal_ex(ctx_.get(), md.data(), &size) != 1 || size != 32)
      throw std::runtime_error("OpenSSL: SHA-256 final failed");
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out;
    out.reserve(64);
    for (unsigned int i = 0; i < size; ++i) {
      out.push_back(kDigits[md[i] >> 4]);
      out.push_back(kDigits[md[i] & 0x0f]);
    }
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, ContextDeleter> ctx_;
};

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

[[noreturn]] void unreadable(const std::filesystem::path& path, int err) {
  InputLocation where;
  where.file = path.string();
  throw InputError(std::move(where),
                   std::string("cannot read the file: ").append(std::strerror(err)),
                   "check that the file exists and is readable");
}

}  // namespace

std::string sha256_hex(std::span<const unsigned char> bytes) {
  Digest d;
  d.update(bytes.data(), bytes.size());
  return d.hex();
}

std::string sha256_hex(std::string_view text) {
  Digest d;
  d.update(text.data(), text.size());
  return d.hex();
}

std::string sha256_file(const std::filesystem::path& path, std::uint64_t skip) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
  if (!f) unreadable(path, errno);
  if (skip > 0 && ::fseeko(f.get(), static_cast<off_t>(skip), SEEK_SET) != 0)
    unreadable(path, errno);
  Digest d;
  std::vector<unsigned char> block(1 << 20);
  for (;;) {
    const std::size_t n = std::fread(block.data(), 1, block.size(), f.get());
    d.update(block.data(), n);
    if (n < block.size()) {
      if (std::ferror(f.get())) unreadable(path, errno != 0 ? errno : EIO);
      break;
    }
  }
  return d.hex();
}

BoundedDigest sha256_regular_file(const RegularFile& file, std::uintmax_t max_bytes) {
  Digest d;
  const RegularFile::Prefix p = file.read_prefix(
      max_bytes, [&d](const unsigned char* data, std::size_t n) { d.update(data, n); });
  return BoundedDigest{d.hex(), p.bytes, p.longer};
}

bool is_sha256_hex(std::string_view text) {
  if (text.size() != 64) return false;
  for (char c : text)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

}  // namespace tailsim
