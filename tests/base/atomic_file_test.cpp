#include "core/base/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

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
