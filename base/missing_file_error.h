#pragma once
/// Bad input of one particular kind: a file or folder the user named does not exist. An
/// ilpo::InputError like any other for the command line (one line, exit 2); its own type so that
/// the Python bridge can raise FileNotFoundError for it rather than ValueError.

#include "base/input_error.h"

namespace ilpo {

class MissingFileError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace ilpo
