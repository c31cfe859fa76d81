#pragma once
// What a test needs from the machine beyond the build: the Python it runs, and how it says that
// it could not run. A skipped test prints ILPO_TEST_SKIPPED, which CTest's
// SKIP_REGULAR_EXPRESSION (tests/CMakeLists.txt) turns into "Skipped": never a silent pass.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <string>

/// $ILPO_PYTHON when set (the scripts read the same variable), else CMake's ILPO_PYTHON: by
/// default Debian's /usr/bin/python3 when it has h5py.
inline std::string test_python() {
  const char* chosen = std::getenv("ILPO_PYTHON");
  return chosen && *chosen ? chosen : ILPO_DEFAULT_PYTHON;
}

/// Whether test_python() can import every module of `modules` ("h5py, numpy").
inline bool python_has(const std::string& modules) {
  return std::system((test_python() + " -c 'import " + modules + "' >/dev/null 2>&1").c_str()) == 0;
}

/// Ends the test case as skipped, saying why.
#define ILPO_SKIP(reason)                  \
  do {                                     \
    WARN("ILPO_TEST_SKIPPED: " << reason); \
    return;                                \
  } while (false)
