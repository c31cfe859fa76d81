// Mutation tests: seeded random corruptions of a valid config text and of a valid small dataset.
// Whatever the damage, loading must either succeed or fail with ilpo::InputError (in process),
// and `ilpo run` must end by itself with exit status 0, 1 or 2: never a signal (abort, segfault),
// never a hang. The fast tests check every mutant in process and a sample through the command
// line; "[.slow]" runs every mutant through the command line.
#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "child_process.h"
#include "cli_support.h"
#include "base/input_error.h"
#include "experiments/config/config_tree.h"
#include "experiments/config/experiment_config.h"
#include "ilpo/data/demo_dataset.h"

namespace fs = std::filesystem;

namespace {

constexpr int kMutants = 300;

/// Seeded, and the same on every platform (std::mt19937_64's sequence is fixed by the standard;
/// the distributions are not, so none is used).
class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}
  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(rng_() % n); }
  template <class T>
  const T& pick(const std::vector<T>& items) {
    return items[below(items.size())];
  }

 private:
  std::mt19937_64 rng_;
};

const std::vector<std::string> kOddValues = {"-1",
                                             "0",
                                             "1e308",
                                             ".nan",
                                             ".inf",
                                             "-.inf",
                                             "99999999999999999999",
                                             "[]",
                                             "{}",
                                             "~",
                                             "null",
                                             "true",
                                             "\"\"",
                                             "[1, -2]",
                                             "abc",
                                             "0x10",
                                             "1.5",
                                             "-0",
                                             "[[1]]",
                                             "{a: 1}",
                                             "*alias",
                                             "&anchor x",
                                             "!!binary aGVsbG8=",
                                             "'",
                                             "\"unterminated",
                                             "[1, 2",
                                             "2147483648",
                                             "-9223372036854775809",
                                             "1e-320",
                                             std::string(300, '9'),
                                             "\"\\u0000\""};
const std::string kOddChars = ":{}[]-\t\"'#&*!|>%@`,?\\ 0123456789aZ\n";

const char* kBaseConfig = R"(# a valid config: every part of the schema gets damaged somewhere
name: mutant
method: ilpo
seeds: [0]
device: cpu
threads: 1
env:
  name: CartPole-v1
  params: {max_episode_steps: 200}
demos:
  generate: {expert: scripted, steps: 300, noise: 0.25, seed: 0}
  validation_fraction: 0.1
schedule: {interactions: 20, eval_every: 10, eval_episodes: 1}
ilpo:
  epochs: 1
  batch_size: 16
  lr: 0.0002
  normalize: false
  latent_actions: 0
  epsilon: 0.2
  label_distance: state
)";

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string mutate_config(const std::string& base, Mutator& m) {
  std::vector<std::string> lines = split_lines(base);
  const size_t edits = 1 + m.below(3);
  for (size_t e = 0; e < edits && !lines.empty(); ++e) {
    const size_t i = m.below(lines.size());
    switch (m.below(7)) {
      case 0:
        lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i));
        break;
      case 1:
        lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
        break;
      case 2:
        std::swap(lines[i], lines[m.below(lines.size())]);
        break;
      case 3:
        if (!lines[i].empty())
          lines[i][m.below(lines[i].size())] = kOddChars[m.below(kOddChars.size())];
        break;
      case 4:
        lines[i].insert(m.below(lines[i].size() + 1), 1, kOddChars[m.below(kOddChars.size())]);
        break;
      case 5: {  // a random value for the line's key (the rest of the line replaced)
        const auto colon = lines[i].find(':');
        if (colon != std::string::npos)
          lines[i] = lines[i].substr(0, colon + 1) + " " + m.pick(kOddValues);
        break;
      }
      default: {  // truncate the whole text
        std::string text;
        for (const auto& l : lines) text += l + "\n";
        return text.substr(0, m.below(text.size() + 1));
      }
    }
  }
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

/// What every command-line run of a mutant gets: small, bounded and inside the test's directory.
std::vector<std::string> bounding_overrides(const TempDir& tmp) {
  return {"--set", "demos.cache_dir=" + tmp.str() + "/demos", "--set", "schedule.interactions=10",
          "--set", "schedule.eval_episodes=1", "--set", "seeds=[0]", "--set",
          "demos.generate.steps=300", "--set", "ilpo.epochs=1",
          // A mutant may ask for episodes of 2^31 steps: legal, but no test can wait for it.
          "--set", "env.params.max_episode_steps=200"};
}

enum class Outcome { Loaded, InputError };

/// In process: the config loads or fails with InputError; anything else fails the test.
Outcome load_config(const std::string& text, const std::vector<std::string>& overrides) {
  try {
    auto tree = ilpo::config::ConfigTree::load_string(text, "mutant.yaml");
    for (size_t i = 1; i < overrides.size(); i += 2) tree.apply_override(overrides[i]);
    (void)ilpo::config::to_experiment_config(tree, "mutant");
    return Outcome::Loaded;
  } catch (const ilpo::InputError&) {
    return Outcome::InputError;
  }
}

void check_cli_outcome(const ChildResult& r, const std::string& what) {
  INFO(what << "\n" << r.describe() << "\nstdout:\n" << r.out << "\nstderr:\n" << r.err);
  CHECK(r.exited);
  CHECK((r.exit_status == 0 || r.exit_status == 1 || r.exit_status == 2));
  CHECK_THAT(r.err, !Catch::Contains("internal error"));  // not an exit 1 that hides a crash
}

struct ConfigMutants {
  std::vector<std::string> texts;
  std::vector<Outcome> outcomes;
};

ConfigMutants config_mutants(const TempDir& tmp) {
  ConfigMutants mutants;
  Mutator m(20261214);
  for (int i = 0; i < kMutants; ++i) {
    mutants.texts.push_back(mutate_config(kBaseConfig, m));
    INFO("mutant " << i << ":\n" << mutants.texts.back());
    Outcome outcome = Outcome::InputError;
    CHECK_NOTHROW(outcome = load_config(mutants.texts.back(), bounding_overrides(tmp)));
    mutants.outcomes.push_back(outcome);
  }
  return mutants;
}

void run_config_mutants(const TempDir& tmp, const ConfigMutants& mutants,
                        const std::vector<size_t>& which) {
  std::vector<std::vector<std::string>> commands;
  for (size_t i : which) {
    const std::string path = tmp.str() + "/mutant_" + std::to_string(i) + ".yaml";
    std::ofstream(path, std::ios::binary) << mutants.texts[i];
    std::vector<std::string> args{"run", path};
    const auto bounds = bounding_overrides(tmp);
    args.insert(args.end(), bounds.begin(), bounds.end());
    args.insert(args.end(), {"--out", tmp.str() + "/out_" + std::to_string(i)});
    commands.push_back(args);
  }
  const auto results = run_ilpo_children(commands, tmp.path, 2, 120);
  for (size_t k = 0; k < which.size(); ++k)
    check_cli_outcome(
        results[k], "config mutant " + std::to_string(which[k]) + ":\n" + mutants.texts[which[k]]);
}

// --- datasets

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct DatasetMutant {
  std::string hdf5, metadata, how;
};

DatasetMutant mutate_dataset(const std::string& hdf5, const std::string& metadata, Mutator& m) {
  DatasetMutant d{hdf5, metadata, ""};
  const size_t edits = 1 + m.below(3);
  for (size_t e = 0; e < edits; ++e) {
    switch (m.below(6)) {
      case 0: {
        const size_t at = m.below(d.hdf5.size());
        d.hdf5.resize(at);
        d.how += "truncate hdf5 at " + std::to_string(at) + "; ";
        break;
      }
      case 1:
      case 2: {  // flips cluster near the start, where HDF5 keeps its superblock and headers
        const size_t limit = m.below(2) ? std::min<size_t>(d.hdf5.size(), 4096) : d.hdf5.size();
        const size_t at = m.below(limit);
        if (at < d.hdf5.size()) d.hdf5[at] = static_cast<char>(d.hdf5[at] ^ (1 + m.below(255)));
        d.how += "flip hdf5 byte " + std::to_string(at) + "; ";
        break;
      }
      case 3: {  // an 8-byte field (a size, an offset) set to all ones or zeros
        const size_t at = m.below(std::min<size_t>(d.hdf5.size(), 4096));
        const char fill = m.below(2) ? '\xff' : '\0';
        for (size_t b = at; b < at + 8 && b < d.hdf5.size(); ++b) d.hdf5[b] = fill;
        d.how += "fill hdf5 bytes " + std::to_string(at) + "..+8; ";
        break;
      }
      case 4: {
        const size_t at = m.below(d.metadata.size());
        if (at < d.metadata.size()) d.metadata[at] = kOddChars[m.below(kOddChars.size())];
        d.how += "change metadata char " + std::to_string(at) + "; ";
        break;
      }
      default: {  // a number in metadata.json replaced by an odd value
        size_t at = m.below(d.metadata.size());
        while (at < d.metadata.size() && !std::isdigit(static_cast<unsigned char>(d.metadata[at])))
          ++at;
        size_t end = at;
        while (
            end < d.metadata.size() &&
            (std::isdigit(static_cast<unsigned char>(d.metadata[end])) || d.metadata[end] == '.'))
          ++end;
        d.metadata.replace(at, end - at, m.pick(kOddValues));
        d.how += "replace metadata number at " + std::to_string(at) + "; ";
      }
    }
  }
  return d;
}

fs::path write_dataset(const fs::path& dir, const DatasetMutant& d) {
  fs::create_directories(dir / "data");
  std::ofstream(dir / "data" / "main_data.hdf5", std::ios::binary) << d.hdf5;
  std::ofstream(dir / "data" / "metadata.json", std::ios::binary) << d.metadata;
  return dir;
}

std::vector<DatasetMutant> dataset_mutants() {
  const fs::path valid = data_file("bad/datasets/valid");
  const std::string hdf5 = read_bytes(valid / "data" / "main_data.hdf5");
  const std::string metadata = read_bytes(valid / "data" / "metadata.json");
  REQUIRE(hdf5.size() > 1000);
  Mutator m(7);
  std::vector<DatasetMutant> mutants;
  for (int i = 0; i < kMutants; ++i) mutants.push_back(mutate_dataset(hdf5, metadata, m));
  return mutants;
}

}  // namespace

TEST_CASE("randomly damaged configs load or fail with an input error, in process and in ilpo run",
          "[run][cli][mutation]") {
  TempDir tmp("mutate-config");
  const ConfigMutants mutants = config_mutants(tmp);
  // A sample through the command line: the first mutants that load (they run a tiny
  // experiment) and the first that do not.
  std::vector<size_t> loaded, refused;
  for (size_t i = 0; i < mutants.outcomes.size(); ++i)
    (mutants.outcomes[i] == Outcome::Loaded ? loaded : refused).push_back(i);
  WARN(loaded.size() << " of " << kMutants << " config mutants load");
  CHECK(refused.size() > loaded.size() / 4);  // the mutations do damage
  std::vector<size_t> sample(loaded.begin(), loaded.begin() + std::min<size_t>(8, loaded.size()));
  sample.insert(sample.end(), refused.begin(),
                refused.begin() + std::min<size_t>(12, refused.size()));
  run_config_mutants(tmp, mutants, sample);
}

TEST_CASE("every damaged config through ilpo run", "[run][cli][mutation][.slow]") {
  TempDir tmp("mutate-config-all");
  const ConfigMutants mutants = config_mutants(tmp);
  std::vector<size_t> all(mutants.texts.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  run_config_mutants(tmp, mutants, all);
}

TEST_CASE("randomly damaged datasets load or fail with an input error naming the file",
          "[run][mutation]") {
  TempDir tmp("mutate-dataset");
  const auto mutants = dataset_mutants();
  int loaded = 0;
  for (size_t i = 0; i < mutants.size(); ++i) {
    const fs::path dir = write_dataset(tmp.path / ("d" + std::to_string(i)), mutants[i]);
    INFO("dataset mutant " << i << ": " << mutants[i].how);
    try {
      (void)ilpo::data::DemoDataset::load(dir.string());
      ++loaded;
    } catch (const ilpo::InputError& e) {
      CHECK_THAT(e.what(), Catch::Contains(dir.string()));
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
    } catch (const std::exception& e) {
      FAIL("not an input error: " << e.what());
    }
    fs::remove_all(dir);
  }
  WARN(loaded << " of " << mutants.size() << " dataset mutants load");
  CHECK(loaded < static_cast<int>(mutants.size()));
}

TEST_CASE("a sample of damaged datasets through ilpo run", "[run][cli][mutation]") {
  TempDir tmp("mutate-dataset-cli");
  const auto mutants = dataset_mutants();
  std::vector<std::vector<std::string>> commands;
  const size_t sample = 12;
  for (size_t i = 0; i < sample; ++i) {
    const fs::path dir = write_dataset(tmp.path / ("d" + std::to_string(i)), mutants[i]);
    commands.push_back({"run", "--set", "demos.path=" + dir.string(), "--set", "ilpo.epochs=1",
                        "--set", "ilpo.batch_size=8", "--set", "schedule.interactions=10", "--set",
                        "schedule.eval_episodes=1", "--out",
                        (tmp.path / ("out" + std::to_string(i))).string()});
  }
  const auto results = run_ilpo_children(commands, tmp.path, 2, 120);
  for (size_t i = 0; i < sample; ++i)
    check_cli_outcome(results[i], "dataset mutant " + std::to_string(i) + ": " + mutants[i].how);
}
