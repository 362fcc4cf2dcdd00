// An input file read once (geometry/input_files.hpp): within a scope the first read's bytes stand for the file, and
// every refusal names the file and the rule.
#include "geometry/input_files.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "../test_support.hpp"
#include "geometry/errors.hpp"

namespace glab {
namespace {

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

TEST(InputFiles, WithinAScopeAFileChangedAfterItsFirstReadReadsAsItWas) {
  const auto dir = test::temp_dir();
  write(dir / "a.yaml", "first");
  auto files = std::make_shared<InputFiles>();
  {
    const InputFilesScope scope(files);
    EXPECT_EQ(*read_input_file(dir / "a.yaml", "task", kMaxYamlBytes), "first");
    write(dir / "a.yaml", "second");
    // The same file by another spelling of its path is the same file.
    EXPECT_EQ(*read_input_file(dir / "." / "a.yaml", "task", kMaxYamlBytes), "first");
    EXPECT_EQ(files->files(), 1u);
  }
  // Out of the scope, the file as it is now.
  EXPECT_EQ(*read_input_file(dir / "a.yaml", "task", kMaxYamlBytes), "second");
}

TEST(InputFiles, ScopesNestAndRestoreTheOuterSet) {
  const auto dir = test::temp_dir();
  write(dir / "a.yaml", "outer");
  const InputFilesScope outer(std::make_shared<InputFiles>());
  EXPECT_EQ(*read_input_file(dir / "a.yaml", "task", kMaxYamlBytes), "outer");
  write(dir / "a.yaml", "inner");
  {
    const InputFilesScope inner(std::make_shared<InputFiles>());
    EXPECT_EQ(*read_input_file(dir / "a.yaml", "task", kMaxYamlBytes), "inner");
  }
  EXPECT_EQ(*read_input_file(dir / "a.yaml", "task", kMaxYamlBytes), "outer");
}

TEST(InputFiles, RefusalsNameTheFileAndTheRule) {
  const auto dir = test::temp_dir();
  write(dir / "big.yaml", std::string(100, 'x'));
  const auto message = [](const std::filesystem::path& p, std::uintmax_t max) {
    try {
      read_input_file(p, "scene", max);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(dir / "missing.yaml", kMaxYamlBytes),
            (dir / "missing.yaml").string() + ": cannot open the scene file (no such file or not readable)");
  EXPECT_EQ(message(dir, kMaxYamlBytes),
            dir.string() + ": the scene file is not a regular file; rule: an input is a regular file");
  EXPECT_EQ(message(dir / "big.yaml", 99), (dir / "big.yaml").string() +
                                                ": the scene file has 100 bytes; rule: at most 99");
  // A file a scope has read is held to each reader's own bound.
  const InputFilesScope scope(std::make_shared<InputFiles>());
  EXPECT_EQ(*read_input_file(dir / "big.yaml", "scene", 100), std::string(100, 'x'));
  EXPECT_EQ(message(dir / "big.yaml", 99), (dir / "big.yaml").string() +
                                                ": the scene file has 100 bytes; rule: at most 99");
}

}  // namespace
}  // namespace glab
