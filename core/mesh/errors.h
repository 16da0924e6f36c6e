// The few exception types core throws for broken preconditions (pmp-library style).
// Expected misses on the interactive path (no path, failed snap) are empty results instead.
#pragma once

#include <stdexcept>
#include <string>

namespace meshwire::core {

// A mesh file or geometry that cannot be used: the message names the file and the element.
class InvalidMesh : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that cannot be opened, read or written.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A parameter or id outside its valid range (CLI exit code 2).
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace meshwire::core
