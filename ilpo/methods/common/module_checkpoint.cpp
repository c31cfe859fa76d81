#include "ilpo/methods/common/module_checkpoint.h"

#include <torch/torch.h>

#include "ilpo/checkpoint/archive_file.h"

namespace ilpo::methods {

void save_modules(const std::string& path, const NamedModules& modules) {
  torch::serialize::OutputArchive archive;
  for (const auto& [name, module] : modules) {
    torch::serialize::OutputArchive part;
    module->save(part);
    archive.write(name, part);
  }
  checkpoint::save_archive_atomically(archive, path);
}

}  // namespace ilpo::methods
