// The training-set reader of the C ABI used as a C program would, over a tiny campaign recorded
// and prepared through the ABI: a caller built against the header before skip_bad (smaller
// params and info structs) still works, and skip_bad leaves out an image that went missing after
// prepare and counts it, where without it the call fails naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "e2e/e2e.h"

namespace {

namespace fs = std::filesystem;

// A 40-observation town2 campaign and its training set, made once for the file's tests.
struct Prepared {
  std::string rec, set;
};

const Prepared& prepared() {
  static const Prepared p = [] {
    const fs::path root =
        fs::path(::testing::TempDir()) / ("e2e_data_api_" + std::to_string(getpid()));
    fs::remove_all(root);
    fs::create_directories(root);
    Prepared out{(root / "rec").string(), (root / "set").string()};
    e2e_collect_params_t c;
    EXPECT_EQ(e2e_collect_default_params(&c), E2E_OK);
    c.town = "town2";
    c.observations = 40;
    c.episode_frames = 10;
    c.jobs = 2;
    c.seed = 3;
    c.out = out.rec.c_str();
    e2e_collect_result_t r;
    r.struct_size = sizeof(r);
    EXPECT_EQ(e2e_collect_run(&c, &r), E2E_OK) << e2e_last_error();
    e2e_prepare_params_t pp;
    EXPECT_EQ(e2e_prepare_default_params(&pp), E2E_OK);
    pp.out = out.set.c_str();
    pp.stationary_keep = 1.0;  // keep what there is: a tiny set
    pp.small_steer_keep = 1.0;
    std::vector<char> json(1 << 16);
    size_t needed = 0;
    EXPECT_EQ(e2e_prepare_run(out.rec.c_str(), &pp, json.data(), json.size(), &needed), E2E_OK)
        << e2e_last_error();
    return out;
  }();
  return p;
}

struct Buffers {
  std::vector<uint8_t> images;
  std::vector<float> measurements, targets;
  std::vector<int32_t> hlc;
  explicit Buffers(const e2e_dataset_info_t& info) {
    const size_t items = static_cast<size_t>(info.batch_size);
    const size_t steps = static_cast<size_t>(info.steps);
    images.resize(items * steps * static_cast<size_t>(info.height * info.width * 3));
    measurements.resize(items * steps * 3);
    hlc.resize(items * steps);
    targets.resize(items * 3);
  }
  e2e_status_t next(e2e_dataset_t* ds, int32_t* count, int32_t* epoch) {
    return e2e_dataset_next(ds, images.data(), images.size(), measurements.data(),
                            measurements.size(), hlc.data(), hlc.size(), targets.data(),
                            targets.size(), count, epoch);
  }
};

TEST(DataApi, CallersOfTheOlderStructsStillOpenAndReadASet) {
  e2e_dataset_params_t p;
  ASSERT_EQ(e2e_dataset_default_params(&p), E2E_OK);
  EXPECT_EQ(p.skip_bad, 0);
  p.struct_size = offsetof(e2e_dataset_params_t, skip_bad);  // before skip_bad was added
  p.batch_size = 4;
  e2e_dataset_t* ds = nullptr;
  ASSERT_EQ(e2e_dataset_create(prepared().set.c_str(), &p, &ds), E2E_OK) << e2e_last_error();
  e2e_dataset_info_t info;
  info.struct_size = offsetof(e2e_dataset_info_t, skipped_items);
  info.skipped_items = -7;  // beyond the caller's struct: left alone
  ASSERT_EQ(e2e_dataset_get_info(ds, &info), E2E_OK);
  EXPECT_EQ(info.skipped_items, -7);
  // Its size stays its own, so that a second call (the struct reused) writes no further.
  EXPECT_EQ(info.struct_size, offsetof(e2e_dataset_info_t, skipped_items));
  ASSERT_EQ(e2e_dataset_get_info(ds, &info), E2E_OK);
  EXPECT_EQ(info.skipped_items, -7);
  EXPECT_EQ(info.batch_size, 4);
  EXPECT_GT(info.items, 4);
  Buffers b(info);
  int32_t count = 0, epoch = -1;
  EXPECT_EQ(b.next(ds, &count, &epoch), E2E_OK) << e2e_last_error();
  EXPECT_EQ(count, 4);
  EXPECT_EQ(epoch, 0);
  EXPECT_EQ(e2e_dataset_destroy(ds), E2E_OK);
}

TEST(DataApi, SkipBadCountsAnImageGoneAfterPrepareWhereWithoutItTheFileIsNamed) {
  // A copy of the recording and set, side by side, so the set finds its copy ("../rec").
  const fs::path root = fs::path(prepared().rec).parent_path();
  const fs::path copy = root / "copy";
  fs::remove_all(copy);
  fs::create_directories(copy);
  fs::copy(prepared().rec, copy / "rec", fs::copy_options::recursive);
  fs::copy(prepared().set, copy / "set", fs::copy_options::recursive);
  // The first train sample's image goes.
  std::ifstream samples(copy / "set" / "samples.csv");
  std::string line;
  std::getline(samples, line);  // header
  std::string gone;
  while (gone.empty() && std::getline(samples, line)) {
    if (line.rfind("train,", 0) != 0) continue;
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t at; (at = line.find(',', start)) != std::string::npos; start = at + 1)
      f.push_back(line.substr(start, at - start));
    char frame[16];
    std::snprintf(frame, sizeof(frame), "%06d", std::stoi(f[5]));
    gone = (copy / "rec" / f[1] / "images" / (std::string(frame) + "_" + f[2] + ".png")).string();
  }
  ASSERT_TRUE(fs::remove(gone)) << gone;
  const std::string set = (copy / "set").string();

  e2e_dataset_params_t p;
  ASSERT_EQ(e2e_dataset_default_params(&p), E2E_OK);
  e2e_dataset_t* ds = nullptr;
  e2e_dataset_info_t info;
  info.struct_size = sizeof(info);
  ASSERT_EQ(e2e_dataset_create(set.c_str(), &p, &ds), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_dataset_get_info(ds, &info), E2E_OK);
  EXPECT_EQ(e2e_dataset_destroy(ds), E2E_OK);
  // The whole split in one batch: the bad image is met in the first.
  p.batch_size = static_cast<int32_t>(info.items);
  ASSERT_EQ(e2e_dataset_create(set.c_str(), &p, &ds), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_dataset_get_info(ds, &info), E2E_OK);
  {
    Buffers b(info);
    int32_t count = 0, epoch = 0;
    EXPECT_EQ(b.next(ds, &count, &epoch), E2E_ERR_IO);
    EXPECT_NE(std::string(e2e_last_error()).find(gone + ": missing image"), std::string::npos)
        << e2e_last_error();
  }
  EXPECT_EQ(e2e_dataset_destroy(ds), E2E_OK);

  p.skip_bad = 1;
  p.batch_size = 8;
  ASSERT_EQ(e2e_dataset_create(set.c_str(), &p, &ds), E2E_OK) << e2e_last_error();
  ASSERT_EQ(e2e_dataset_get_info(ds, &info), E2E_OK);
  EXPECT_EQ(info.skipped_items, 0);
  EXPECT_EQ(info.skipped_at_open, 0);
  Buffers b(info);
  int64_t served = 0;
  while (true) {
    int32_t count = 0, epoch = 0;
    ASSERT_EQ(b.next(ds, &count, &epoch), E2E_OK) << e2e_last_error();
    if (epoch > 0) break;
    EXPECT_GT(count, 0);
    served += count;
  }
  ASSERT_EQ(e2e_dataset_get_info(ds, &info), E2E_OK);
  EXPECT_GE(info.skipped_items, 1);  // the sample and its augmented copy, at least
  EXPECT_EQ(served + info.skipped_items, info.items);
  EXPECT_EQ(e2e_dataset_destroy(ds), E2E_OK);
}

}  // namespace

// A job's text into a short buffer: BUFFER_TOO_SMALL with the size, nothing written, and the text
// kept as the thread's last result, so the caller reads it without running the job again.
TEST(DataApi, AShortBufferLeavesTheJobsTextInTheLastResult) {
  const Prepared& p = prepared();
  std::vector<char> full(1 << 16);
  size_t needed = 0;
  ASSERT_EQ(e2e_data_stats(p.rec.c_str(), nullptr, full.data(), full.size(), &needed), E2E_OK)
      << e2e_last_error();
  const std::string whole(full.data());
  ASSERT_EQ(needed, whole.size() + 1);
  char small[8] = "keep";
  ASSERT_EQ(e2e_data_stats(p.rec.c_str(), nullptr, small, sizeof small, &needed),
            E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_EQ(needed, whole.size() + 1);
  EXPECT_STREQ(small, "keep");
  std::vector<char> later(needed);
  size_t again = 0;
  ASSERT_EQ(e2e_last_result(later.data(), later.size(), &again), E2E_OK) << e2e_last_error();
  EXPECT_EQ(std::string(later.data()), whole);
  EXPECT_EQ(again, needed);
  // A pure query of the last result, and a short buffer for it.
  EXPECT_EQ(e2e_last_result(nullptr, 0, &again), E2E_OK);
  EXPECT_EQ(again, needed);
  EXPECT_EQ(e2e_last_result(small, sizeof small, &again), E2E_ERR_BUFFER_TOO_SMALL);
  // prepare: a short buffer still makes the set once; its summary is the last result.
  e2e_prepare_params_t pp;
  ASSERT_EQ(e2e_prepare_default_params(&pp), E2E_OK);
  const std::string set = p.set + "_short";
  pp.out = set.c_str();
  ASSERT_EQ(e2e_prepare_run(p.rec.c_str(), &pp, small, sizeof small, &needed),
            E2E_ERR_BUFFER_TOO_SMALL);
  EXPECT_TRUE(fs::exists(set + "/set.json"));
  std::vector<char> summary(needed);
  ASSERT_EQ(e2e_last_result(summary.data(), summary.size(), &again), E2E_OK);
  EXPECT_NE(std::string(summary.data()).find("\"train_samples\""), std::string::npos);
}
