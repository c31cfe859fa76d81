#include "ilpo/methods/bc/module_checkpoint.h"

#include <filesystem>

#include <unistd.h>

#include <torch/torch.h>

#include "envs/input_error.h"

namespace ilpo::methods {

void save_modules(const std::string& path, const NamedModules& modules) {
  namespace fs = std::filesystem;
  torch::serialize::OutputArchive archive;
  for (const auto& [name, module] : modules) {
    torch::serialize::OutputArchive part;
    module->save(part);
    archive.write(name, part);
  }
  const fs::path target(path);
  const fs::path temp = target.string() + ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  try {
    archive.save_to(temp.string());
  } catch (const c10::Error& e) {
    fs::remove(temp, ec);
    throw InputError(path + ": cannot write checkpoint: " + e.what_without_backtrace());
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw InputError(path + ": cannot move checkpoint into place: " + ec.message());
  }
}

}  // namespace ilpo::methods
