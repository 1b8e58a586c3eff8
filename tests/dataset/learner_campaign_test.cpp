// DAgger collection: a trained model drives, the expert takes over with probability
// expert_share, and the expert labels every frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/campaign.hpp"
#include "core/data/episode_meta.hpp"
#include "core/nn/io/checkpoint.hpp"
#include "core/nn/model/model.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;

// An untrained paper CNN: it drives badly, which is what DAgger's first rounds record.
std::string untrained_learner(const std::string& dir) {
  nn::ModelOptions o;
  o.seed = 5;
  o.threads = 1;
  nn::Model m(nn::resolve_model_spec("cnn"), o);
  fs::create_directories(dir);
  const std::string path = dir + "/learner.e2e";
  nn::save_checkpoint(m, path);
  return path;
}

CampaignConfig campaign(const std::string& out) {
  CampaignConfig c;
  c.town = "town2";
  c.observations = 24;
  c.episode_frames = 12;
  c.vehicles = {0};
  c.weathers = {"ClearNoon"};
  c.noise_share = 0.5;
  c.recovery_share = 0;
  c.seed = 3;
  c.jobs = 1;
  c.frame_stride = 2;
  c.shadow_map_size = 0;
  c.out = out;
  c.software_version = "test";
  return c;
}

std::string episode_file(const CampaignConfig& c, const char* episode, const char* file) {
  return read_file(c.out + "/" + episode + "/" + file);
}

TEST(LearnerCampaign, AnExpertShareOfOneRecordsWhatTheExpertAloneRecords) {
  const std::string learner = untrained_learner(fresh_dir("learner_model"));
  const CampaignConfig expert = campaign(fresh_dir("expert_alone"));
  CampaignConfig mixed = campaign(fresh_dir("expert_share_one"));
  mixed.learner = learner;
  mixed.expert_share = 1.0;
  run_campaign(expert, {});
  run_campaign(mixed, {});
  for (const char* ep : {"ep00000", "ep00001"}) {
    EXPECT_EQ(episode_file(expert, ep, "log.csv"), episode_file(mixed, ep, "log.csv")) << ep;
    EXPECT_EQ(episode_file(expert, ep, "images/000004_center.png"),
              episode_file(mixed, ep, "images/000004_center.png"))
        << ep;
    EXPECT_EQ(read_meta(mixed.out + "/" + ep + "/meta.json").learner_share, 0.0);
    EXPECT_LT(read_meta(expert.out + "/" + ep + "/meta.json").learner_share, 0.0);  // absent
  }
}

TEST(LearnerCampaign, TheLearnerDrivesAndTheExpertLabels) {
  const std::string learner = untrained_learner(fresh_dir("learner_model2"));
  const CampaignConfig expert = campaign(fresh_dir("expert_alone2"));
  CampaignConfig driven = campaign(fresh_dir("learner_drives"));
  driven.learner = learner;
  driven.expert_share = 0.0;
  run_campaign(expert, {});
  run_campaign(driven, {});
  const EpisodeMeta meta = read_meta(driven.out + "/ep00000/meta.json");
  EXPECT_EQ(meta.learner_share, 1.0);
  // The first frame is the same state, so the same label; then the untrained model drives the
  // car elsewhere than the expert did.
  const std::string a = episode_file(expert, "ep00000", "log.csv");
  const std::string b = episode_file(driven, "ep00000", "log.csv");
  const auto line = [](const std::string& text, int n) {
    std::size_t at = 0;
    for (int i = 0; i < n; ++i) at = text.find('\n', at) + 1;
    return text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_EQ(line(a, 1), line(b, 1));
  EXPECT_NE(a, b);
}

TEST(LearnerCampaign, BadLearnerSettingsSayWhatIsWrong) {
  CampaignConfig c = campaign(fresh_dir("bad_learner"));
  c.learner = c.out + "/no_such.e2e";
  try {
    run_campaign(c, {});
    FAIL() << "a missing learner was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_NE(std::string(e.what()).find("no_such.e2e"), std::string::npos) << e.what();
  }
  c.learner.clear();
  c.expert_share = 0.5;
  EXPECT_THROW(validate_campaign(c), Error);
  c.learner = "x.e2e";
  c.expert_share = 1.5;
  EXPECT_THROW(validate_campaign(c), Error);
}

}  // namespace
}  // namespace e2e::data
