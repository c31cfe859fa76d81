// The learning curves of a few shipped configs, shortened (tests/data/curves/cases.txt), equal
// the expected ones in every column but wall_seconds: a refactoring that should change no
// result (the method registry, a moved file) changes none. The expected curves were written by
// scripts/make_curve_goldens.sh with this project's build on Debian 12 (OpenBLAS, one thread);
// another BLAS may round differently and fail this test without a bug.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "cli_support.h"

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

/// `csv` without its wall_seconds column, as scripts/make_curve_goldens.sh writes it.
std::string without_wall_seconds(const std::string& csv) {
  std::stringstream in(csv);
  std::string out, line;
  size_t skip = static_cast<size_t>(-1);
  for (bool header = true; std::getline(in, line); header = false) {
    const auto cells = split(line);
    if (header)
      for (size_t i = 0; i < cells.size(); ++i)
        if (cells[i] == "wall_seconds") skip = i;
    std::string kept;
    for (size_t i = 0; i < cells.size(); ++i)
      if (i != skip) kept += (kept.empty() ? "" : ",") + cells[i];
    out += kept + "\n";
  }
  return out;
}

struct Case {
  std::string name, args;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  std::stringstream in(read_file(data_file("curves/cases.txt")));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(": ");
    out.push_back({line.substr(0, colon), line.substr(colon + 2)});
  }
  return out;
}

}  // namespace

TEST_CASE("the shipped configs' curves are the expected ones", "[run][curves]") {
  const auto all = cases();
  REQUIRE(all.size() >= 5);
  TempDir dir("curves");
  const std::string root = std::filesystem::path(ILPO_TEST_DATA_DIR).parent_path().parent_path();
  for (const auto& c : all) {
    SECTION(c.name) {
      const std::string out = dir.str() + "/" + c.name;
      const auto r = run_shell("cd " + root + " && " + ILPO_BINARY + " run " + c.args +
                               " --set demos.cache_dir=" + dir.str() + "/demos --out " + out);
      INFO(r.output);
      REQUIRE(r.status == 0);
      const std::string expected = read_file(data_file("curves/" + c.name + ".csv"));
      REQUIRE_FALSE(expected.empty());
      CHECK(without_wall_seconds(read_file(out + "/curves.csv")) == expected);
    }
  }
}
