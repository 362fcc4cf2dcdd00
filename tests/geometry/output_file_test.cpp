// Outputs written all or nothing (geometry/output_file.hpp): the old file stays until the new one is whole, nothing
// but a regular file is replaced, and no temporary is left behind.
#include "geometry/output_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <iterator>

#include "../test_support.hpp"

namespace glab {
namespace {

std::size_t files_in(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

TEST(OutputFile, TheOldFileStaysUntilCommitThenTheNewOneReplacesItWhole) {
  const auto dir = test::temp_dir();
  std::ofstream(dir / "out.txt") << "old";
  {
    OutputFile f(dir / "out.txt");
    f << "new " << 42;
    EXPECT_EQ(test::text_of(dir / "out.txt"), "old");  // nothing visible before commit
    f.commit();
  }
  EXPECT_EQ(test::text_of(dir / "out.txt"), "new 42");
  EXPECT_EQ(files_in(dir), 1u);  // the temporary is gone
}

TEST(OutputFile, AnOutputNeverCommittedLeavesTheOldFileAndNoTemporary) {
  const auto dir = test::temp_dir();
  std::ofstream(dir / "out.txt") << "old";
  try {
    OutputFile f(dir / "out.txt");
    f << "half";
    throw std::runtime_error("the writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(test::text_of(dir / "out.txt"), "old");
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(OutputFile, ItsFolderIsMadeWhenMissing) {
  const auto dir = test::temp_dir();
  OutputFile f(dir / "a" / "b" / "out.txt");
  f << "x";
  f.commit();
  EXPECT_EQ(test::text_of(dir / "a" / "b" / "out.txt"), "x");
}

// A FIFO, a link, a folder or a device at the path is refused, and left as it was.
TEST(OutputFile, OnlyARegularFileOrNothingIsReplaced) {
  const auto dir = test::temp_dir();
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  std::ofstream(dir / "target") << "kept";
  std::filesystem::create_symlink(dir / "target", dir / "link");
  std::filesystem::create_directory(dir / "folder");
  for (const auto& [path, kind] : {std::pair{dir / "fifo", "a FIFO"}, std::pair{dir / "link", "a symbolic link"},
                                   std::pair{dir / "folder", "a folder"},
                                   std::pair{std::filesystem::path("/dev/null"), "a device"}}) {
    const std::string err = test::error_of([&p = path] { OutputFile f(p); });  // clang 14: no binding captures
    EXPECT_NE(err.find(path.string() + ": the output path is " + kind), std::string::npos) << err;
    EXPECT_NE(err.find("rule: an output is a regular file or absent"), std::string::npos) << err;
  }
  EXPECT_TRUE(std::filesystem::is_fifo(dir / "fifo"));
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link"));
  EXPECT_EQ(test::text_of(dir / "target"), "kept");
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

}  // namespace
}  // namespace glab
