#pragma once
// A file that cannot be read or written (an output, scene.ini, a checkpoint). A runtime_error as
// before, so the CLI reports it as it did; the Python module maps it to OSError.
#include <stdexcept>

namespace icebond {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace icebond
