// What every mesh reader does before it parses: refuse what is not a readable regular file, and
// map the file's bytes read-only (a scan is read once, front to back, so no copy is made).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace meshwire::core::io {

// Throws core::IoError for a missing file, a directory, a non-regular or unopenable file, and
// core::InvalidMesh for an empty (0-byte) one. Returns the file size.
uint64_t checkReadableFile(const std::string& path);

// The whole file, memory-mapped read-only (after checkReadableFile). The kernel reads ahead
// as the parser walks; pages already in the cache cost no copy.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
};

// The extension with its dot, lower-case ("" when there is none).
std::string lowerExtension(const std::string& path);

// Whitespace-separated words of one text line (views into `line`), reusing `words`.
void splitWords(std::string_view line, std::vector<std::string_view>& words);

}  // namespace meshwire::core::io
