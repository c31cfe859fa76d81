// `ilpo --version`: what a bug report or a results table needs to name the build.
#include <string>

#include "experiments/cli/commands.h"
#include "experiments/runner/run_record.h"
#include "ilpo/common/build_info.h"
#include "ilpo/version.h"

namespace ilpo::cli {

void add_version_flag(CLI::App& app) {
  app.set_version_flag(
      "--version",
      [] {
        return "ilpo " + project_version() + "\ngit commit: " + runner::source_git_commit() +
               "\nLibTorch: " + torch_version() + "\nBLAS: " + common::blas_description() +
               "\nCUDA: " + common::cuda_description();
      },
      "print the version, git commit, LibTorch, BLAS and CUDA devices, and exit");
}

}  // namespace ilpo::cli
