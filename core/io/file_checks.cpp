// File-system checks shared by the readers, and the read-only mapping they parse from.
#include "core/io/file_checks.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/mesh/errors.h"

namespace meshwire::core::io {

uint64_t checkReadableFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  // ENOTDIR, ELOOP, EACCES on a parent...: say why rather than "no such file".
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw IoError(path + ": cannot be opened (" + ec.message() + ")");
  if (!fs::exists(status)) throw IoError(path + ": no such file");
  if (fs::is_directory(status)) throw IoError(path + ": is a directory, not a mesh file");
  if (!fs::is_regular_file(status)) throw IoError(path + ": is not a regular file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(path + ": cannot be opened for reading");
  ::close(fd);
  const uint64_t size = fs::file_size(path, ec);
  if (ec) throw IoError(path + ": cannot read the file size");
  if (size == 0) throw InvalidMesh(path + ": the file is empty (0 bytes)");
  return size;
}

MappedFile::MappedFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(path + ": cannot be opened for reading");
  const off_t end = ::lseek(fd, 0, SEEK_END);
  if (end < 0) {
    ::close(fd);
    throw IoError(path + ": cannot read the file size");
  }
  size_ = static_cast<size_t>(end);
  if (size_ > 0) {
    // MAP_POPULATE: the page tables are filled in one go instead of one fault per 4 KiB
    // page, which was a third of a warm binary read.
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) {
      const int error = errno;
      ::close(fd);
      throw IoError(path + ": cannot be mapped for reading (" + std::strerror(error) + ")");
    }
    ::madvise(p, size_, MADV_SEQUENTIAL);
    data_ = static_cast<const char*>(p);
  }
  ::close(fd);
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(const_cast<char*>(data_), size_);
}

std::string lowerExtension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void splitWords(std::string_view line, std::vector<std::string_view>& words) {
  words.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
}

}  // namespace meshwire::core::io
