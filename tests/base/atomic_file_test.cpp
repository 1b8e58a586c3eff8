#include "core/base/atomic_file.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"

namespace fs = std::filesystem;

TEST(AtomicFile, WritesWholeFileAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / "e2e_atomic_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "out.bin").string();
  e2e::write_file_atomic(path, "first");
  e2e::write_file_atomic(path, "second version");
  EXPECT_EQ(e2e::read_file(path), "second version");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  fs::remove_all(dir);
}

// A writer killed before its rename leaves PATH.tmp.PID; the next write of PATH removes it, but
// not a live process's temporary nor other files that look alike.
TEST(AtomicFile, NextWriteRemovesTemporariesOfKilledWritersOnly) {
  const fs::path dir = fs::temp_directory_path() / "e2e_atomic_stale_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "set.json").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);  // a pid that no longer runs
  const std::string dead = path + ".tmp." + std::to_string(child);
  const std::string live = path + ".tmp." + std::to_string(::getppid());
  const std::string other = path + ".tmp.notapid";
  for (const std::string& f : {dead, live, other}) std::ofstream(f) << "half";
  e2e::write_file_atomic(path, "whole");
  EXPECT_EQ(e2e::read_file(path), "whole");
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_EQ(e2e::remove_stale_temporaries(path), 0);
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingFolderIsIoErrorNamingThePath) {
  try {
    e2e::write_file_atomic("/nonexistent-dir-e2e/x.bin", "x");
    FAIL() << "expected an error";
  } catch (const e2e::Error& e) {
    EXPECT_EQ(e.code(), e2e::ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir-e2e/x.bin"), std::string::npos);
  }
}

TEST(FileRead, MissingFileIsIoErrorNamingThePath) {
  try {
    e2e::read_file("/nonexistent-e2e-file");
    FAIL() << "expected an error";
  } catch (const e2e::Error& e) {
    EXPECT_EQ(e.code(), e2e::ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("/nonexistent-e2e-file"), std::string::npos);
  }
}
