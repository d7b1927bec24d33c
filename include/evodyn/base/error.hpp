#pragma once
// A user-facing error: the CLI prints what() on one line and exits non-zero.
// Messages name the file or key at fault, e.g. "configs/x.toml: ga.mutation_rate: must be in [0, 1]".
#include <stdexcept>
#include <string>

namespace evodyn {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace evodyn
