#pragma once
/// The one exception type for bad user input (unknown names, malformed files, wrong values).
/// The command line turns it into a one-line message and exit status 2; everything else that
/// escapes is a bug and exits 1.

#include <stdexcept>
#include <string>

namespace ilpo {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ilpo
