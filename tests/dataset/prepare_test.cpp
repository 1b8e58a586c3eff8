// The paper's preparation (section 4.2) on a synthetic recording whose steering is mostly straight.
#include "core/data/prepare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/data/json_text.hpp"
#include "core/data/recording_stats.hpp"
#include "core/data/training_set.hpp"
#include "tests/dataset/synthetic_recording.hpp"

namespace e2e::data {
namespace {

using testing::fresh_dir;
using testing::write_synthetic_recording;

const double kShift = PrepareOptions{}.side_steer_shift;
const double kSmall = PrepareOptions{}.small_steer;
const double kLarge = PrepareOptions{}.large_steer;

struct Prepared {
  std::string recording, set;
  PrepareResult result;
  std::shared_ptr<const TrainingSet> loaded;
};

Prepared prepare(PrepareOptions o = {}, const std::string& recording = {}) {
  Prepared p;
  p.recording = recording.empty() ? write_synthetic_recording(fresh_dir("rec")) : recording;
  p.set = o.out.empty() ? fresh_dir("set") : o.out;
  o.out = p.set;
  p.result = prepare_training_set(p.recording, o);
  p.loaded = load_training_set(p.set);
  return p;
}

// Every observation once, as recorded: no augmentation, downsampling, copies or HLC balance, and
// noisy frames in, so that a test sees exactly what its own option adds.
PrepareOptions keep_everything() {
  PrepareOptions o;
  o.augment = false;
  o.small_steer_keep = o.stationary_keep = 1;
  o.large_steer_copies = 0;
  o.balance_hlc = false;
  o.include_noisy = true;
  return o;
}

const LogRow& row_of(const TrainingSet& s, const IndexItem& it, std::size_t k) {
  return s.episodes[static_cast<std::size_t>(it.episode)].rows[it.rows[k]];
}
const std::string& camera_of(const TrainingSet& s, const IndexItem& it) {
  return s.episodes[static_cast<std::size_t>(it.episode)]
      .meta.cameras[static_cast<std::size_t>(it.camera)]
      .name;
}

TEST(Prepare, SummaryIsPrintedAndStoredInTheSet) {
  const Prepared p = prepare();
  const std::string set_json = read_file(p.set + "/set.json");
  const JsonValue v = parse_json(set_json, "set.json");
  const JsonValue& s = v.at("summary", "set.json");
  EXPECT_EQ(s.at("train_samples", "").as_int(""), p.result.train_samples);
  EXPECT_EQ(s.at("val_samples", "").as_int(""), p.result.val_samples);
  EXPECT_EQ(s.at("train_sequences", "").as_int(""), p.result.train_sequences);
  EXPECT_EQ(s.at("val_sequences", "").as_int(""), p.result.val_sequences);
  EXPECT_GT(p.result.train_samples, 0);
  EXPECT_GT(p.result.val_samples, 0);
  EXPECT_GT(p.result.train_sequences, 0);
  EXPECT_EQ(static_cast<std::int64_t>(p.loaded->samples.size()),
            p.result.train_samples + p.result.val_samples);
}

TEST(Prepare, SideCamerasCarryShiftedSteering) {
  PrepareOptions o;
  o.augment = false;
  o.small_steer_keep = 1;
  o.large_steer_copies = 0;
  o.balance_hlc = false;
  o.stationary_keep = 1;
  const Prepared p = prepare(o);
  std::map<std::string, int> per_camera;
  for (const IndexItem& it : p.loaded->samples) {
    const std::string& cam = camera_of(*p.loaded, it);
    const double recorded = row_of(*p.loaded, it, 0).steer;
    const double shift = cam == "left" ? kShift : cam == "right" ? -kShift : 0.0;
    EXPECT_NEAR(it.steer, std::clamp(recorded + shift, -1.0, 1.0), 1e-6) << cam;
    ++per_camera[cam];
  }
  EXPECT_EQ(per_camera["left"], per_camera["center"]);
  EXPECT_EQ(per_camera["right"], per_camera["center"]);
}

TEST(Prepare, SideShiftIsConfigurable) {
  PrepareOptions o;
  o.side_steer_shift = 0.25;
  o.augment = false;
  const Prepared p = prepare(o);
  for (const IndexItem& it : p.loaded->samples) {
    if (camera_of(*p.loaded, it) == "left") {
      EXPECT_NEAR(it.steer, std::clamp(row_of(*p.loaded, it, 0).steer + 0.25, -1.0, 1.0), 1e-6);
    }
  }
}

TEST(Prepare, SteeringBalanceLowersTheShareOfSmallAngles) {
  const Prepared p = prepare();
  EXPECT_GT(p.result.small_steer_share_before, 0.15);
  EXPECT_LT(p.result.small_steer_share_after, 0.6 * p.result.small_steer_share_before);
  std::size_t small = 0;
  for (const IndexItem& it : p.loaded->samples)
    small += std::abs(row_of(*p.loaded, it, 0).steer) < kSmall ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(small) / static_cast<double>(p.loaded->samples.size()),
              p.result.small_steer_share_after, 1e-9);
}

TEST(Prepare, LargeAnglesAreDuplicated) {
  PrepareOptions o;
  o.augment = false;
  o.balance_hlc = false;
  o.large_steer_copies = 2;
  const Prepared p = prepare(o);
  std::map<std::tuple<int, std::size_t, int>, int> copies;
  for (const IndexItem& it : p.loaded->samples)
    if (std::abs(row_of(*p.loaded, it, 0).steer) > kLarge)
      ++copies[{it.episode, it.rows[0], it.camera}];
  ASSERT_FALSE(copies.empty());
  for (const auto& [key, n] : copies) EXPECT_EQ(n, 3);
}

TEST(Prepare, JunctionCommandsAreBalanced) {
  PrepareOptions o;
  o.augment = false;
  const Prepared p = prepare(o);
  std::array<int, 4> per_hlc{};
  for (const IndexItem& it : p.loaded->samples) ++per_hlc[row_of(*p.loaded, it, 0).hlc];
  EXPECT_GT(per_hlc[2], 0);
  EXPECT_EQ(per_hlc[1], per_hlc[2]);
  EXPECT_EQ(per_hlc[3], per_hlc[2]);
}

TEST(Prepare, NoisyFramesAreLeftOutUnlessAsked) {
  PrepareOptions o;
  const Prepared p = prepare(o);
  for (const IndexItem& it : p.loaded->samples) EXPECT_FALSE(row_of(*p.loaded, it, 0).noise_active);
  o.include_noisy = true;
  o.out.clear();
  const Prepared q = prepare(o, p.recording);
  bool any = false;
  for (const IndexItem& it : q.loaded->samples) any = any || row_of(*q.loaded, it, 0).noise_active;
  EXPECT_TRUE(any);
}

TEST(Prepare, StationaryFramesAreDownsampled) {
  PrepareOptions o;
  o.stationary_keep = 0;
  const Prepared p = prepare(o);
  for (const IndexItem& it : p.loaded->samples)
    EXPECT_GE(std::abs(row_of(*p.loaded, it, 0).speed_kmh), 0.5);
}

TEST(Prepare, EveryItemHasOneAugmentedCopyReproducibleFromTheSeed) {
  const Prepared p = prepare();
  std::size_t plain = 0, augmented = 0;
  std::set<int> kinds;
  for (const IndexItem& it : p.loaded->samples) {
    (it.augment == 0 ? plain : augmented) += 1;
    if (it.augment) kinds.insert(it.augment);
  }
  EXPECT_EQ(plain, augmented);
  EXPECT_EQ(kinds.size(), 5u);
  PrepareOptions again;
  again.out = fresh_dir("again");
  prepare_training_set(p.recording, again);
  EXPECT_EQ(read_file(again.out + "/samples.csv"), read_file(p.set + "/samples.csv"));
  EXPECT_EQ(read_file(again.out + "/sequences.csv"), read_file(p.set + "/sequences.csv"));
  PrepareOptions other;
  other.out = fresh_dir("other");
  other.seed = 99;
  prepare_training_set(p.recording, other);
  EXPECT_NE(read_file(other.out + "/samples.csv"), read_file(p.set + "/samples.csv"));
}

TEST(Prepare, SplitIsByEpisodeSeventyThirty) {
  const Prepared p = prepare();
  std::map<int, std::set<bool>> splits;
  for (const IndexItem& it : p.loaded->samples) splits[it.episode].insert(it.train);
  for (const IndexItem& it : p.loaded->sequences) splits[it.episode].insert(it.train);
  int train = 0;
  for (const auto& [episode, s] : splits) {
    EXPECT_EQ(s.size(), 1u) << "episode " << episode << " is in both splits";
    train += *s.begin() ? 1 : 0;
  }
  EXPECT_EQ(p.result.train_episodes, 4);  // 6 episodes: round(0.7 * 6)
  EXPECT_EQ(p.result.val_episodes, 2);
  EXPECT_EQ(train, 4);
}

TEST(Prepare, SequencesAreFiveFramesThreeApartInOneEpisode) {
  const Prepared p = prepare();
  ASSERT_FALSE(p.loaded->sequences.empty());
  for (const IndexItem& it : p.loaded->sequences) {
    ASSERT_EQ(it.rows.size(), 5u);
    // Three frames apart, or the episode's first frame repeated before it (as the driver does).
    for (std::size_t k = 1; k < 5; ++k) {
      const std::int64_t step = row_of(*p.loaded, it, k).frame - row_of(*p.loaded, it, k - 1).frame;
      if (it.rows[k - 1] == 0) {
        EXPECT_LE(step, 3);  // from the repeated first frame to the first real step
      } else {
        EXPECT_EQ(step, 3);
      }
    }
    // The target is the last frame's (camera-corrected) label.
    const std::string& cam = camera_of(*p.loaded, it);
    const double shift = cam == "left" ? kShift : cam == "right" ? -kShift : 0.0;
    EXPECT_NEAR(it.steer, std::clamp(row_of(*p.loaded, it, 4).steer + shift, -1.0, 1.0), 1e-6);
  }
}

// The model driver's first steps after a reset repeat the first frame; the set has such windows.
TEST(Prepare, SequencesStartAtTheFirstFrameAsTheDriverSeesThem) {
  PrepareOptions o = keep_everything();
  const Prepared p = prepare(o);
  std::set<std::size_t> targets;  // of episode 0, centre camera
  for (const IndexItem& it : p.loaded->sequences) {
    if (it.episode != 0 || camera_of(*p.loaded, it) != "center") continue;
    targets.insert(it.rows.back());
    if (it.rows.back() == 4) {
      EXPECT_EQ(it.rows, (std::vector<std::size_t>{0, 0, 0, 1, 4}));
    }
  }
  for (std::size_t t = 0; t < 13; ++t) EXPECT_TRUE(targets.count(t)) << t;

  o.start_windows = false;
  o.out.clear();
  const Prepared whole = prepare(o, p.recording);
  for (const IndexItem& it : whole.loaded->sequences) EXPECT_GE(it.rows.back(), 12u);
}

// Balancing decides per observation, on the expert's label: the three cameras stay together.
TEST(Prepare, AnObservationsCamerasAreKeptTogether) {
  const Prepared p = prepare();
  for (const auto* items : {&p.loaded->samples, &p.loaded->sequences}) {
    std::map<std::pair<int, std::size_t>, std::map<std::string, int>> per_obs;
    for (const IndexItem& it : *items)
      ++per_obs[{it.episode, it.rows.back()}][camera_of(*p.loaded, it)];
    ASSERT_FALSE(per_obs.empty());
    for (const auto& [obs, cams] : per_obs) {
      ASSERT_EQ(cams.size(), 3u);
      EXPECT_EQ(cams.at("left"), cams.at("center"));
      EXPECT_EQ(cams.at("right"), cams.at("center"));
    }
  }
  // Per camera on the shifted labels (sets made before): a straight frame's side samples are not
  // small, so they are kept where the centre sample is dropped.
  PrepareOptions old;
  old.per_camera_balance = true;
  const Prepared q = prepare(old, p.recording);
  std::map<std::pair<int, std::size_t>, std::set<std::string>> cams;
  for (const IndexItem& it : q.loaded->samples)
    cams[{it.episode, it.rows.back()}].insert(camera_of(*q.loaded, it));
  std::size_t sides_without_centre = 0;
  for (const auto& [obs, c] : cams) sides_without_centre += c.count("center") ? 0 : 1;
  EXPECT_GT(sides_without_centre, 0u);
}

TEST(Prepare, TheRedLightHorizonIsStoredInTheSet) {
  const Prepared p = prepare();
  EXPECT_EQ(p.loaded->red_light_horizon_m, 12.0);
  const JsonValue v = parse_json(read_file(p.set + "/set.json"), "set.json");
  EXPECT_EQ(v.at("options", "").at("red_light_horizon_m", "").as_double(""), 12.0);
  PrepareOptions o;
  o.red_light_horizon_m = 0;
  const Prepared old = prepare(o, p.recording);
  EXPECT_EQ(old.loaded->red_light_horizon_m, 0.0);
}

TEST(Prepare, TheLightInputIsStoredInTheSet) {
  const Prepared red = prepare();
  EXPECT_EQ(red.loaded->light_input, nn::LightInput::kRed);
  EXPECT_EQ(
      parse_json(read_file(red.set + "/set.json"), "set.json").at("light_input", "").as_string(""),
      "red");
  PrepareOptions o;
  o.light_input = nn::LightInput::kNotGreen;
  const Prepared ng = prepare(o, red.recording);
  EXPECT_EQ(ng.loaded->light_input, nn::LightInput::kNotGreen);
  const JsonValue v = parse_json(read_file(ng.set + "/set.json"), "set.json");
  EXPECT_EQ(v.at("options", "").at("light_input", "").as_string(""), "not_green");
  // The input is read from the log at training time: the samples are the same.
  EXPECT_EQ(read_file(ng.set + "/samples.csv"), read_file(red.set + "/samples.csv"));
  // A set.json with another value is refused, naming the field.
  std::string text = read_file(ng.set + "/set.json");
  text.replace(text.find("\"not_green\""), 11, "\"amber\"");
  write_file_atomic(ng.set + "/set.json", text);
  try {
    load_training_set(ng.set);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_NE(std::string(e.what()).find("light_input"), std::string::npos) << e.what();
  }
}

TEST(Prepare, AHorizonNeedsTheLoggedLightDistance) {
  const std::string rec = write_synthetic_recording(fresh_dir("rec"));
  // Rewrite one episode's log as a recording made before light_distance_m.
  const std::string log_path = rec + "/ep00000/log.csv";
  std::string text = read_file(log_path), old;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string line = text.substr(pos, nl - pos);
    old += line.substr(0, line.rfind(',')) + "\n";
    pos = nl + 1;
  }
  write_file_atomic(log_path, old);
  PrepareOptions o;
  o.out = fresh_dir("set");
  try {
    prepare_training_set(rec, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kFormat);
    EXPECT_NE(std::string(e.what()).find("ep00000/log.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("light_distance_m"), std::string::npos) << e.what();
  }
  o.red_light_horizon_m = 0;
  EXPECT_NO_THROW(prepare_training_set(rec, o));
}

// Keyframes: a window whose label moves from its previous step's by more than keyframe_change
// gets keyframe_copies extra copies and escapes the downsampling; the CNN's samples are unchanged.
bool window_changes(const TrainingSet& s, const IndexItem& it, double change) {
  const LogRow& now = row_of(s, it, it.rows.size() - 1);
  const LogRow& before = row_of(s, it, it.rows.size() - 2);
  return std::abs(now.steer - before.steer) > change ||
         std::abs(now.throttle - before.throttle) > change ||
         std::abs(now.brake - before.brake) > change;
}

TEST(Prepare, KeyframeWindowsAreCopiedAndKept) {
  PrepareOptions o = keep_everything();
  const Prepared plain = prepare(o);
  EXPECT_EQ(plain.result.keyframe_windows, 0);
  o.keyframe_copies = 2;
  o.keyframe_change = 0.5;
  o.out.clear();
  const Prepared boosted = prepare(o, plain.recording);
  EXPECT_EQ(boosted.result.train_samples, plain.result.train_samples);
  EXPECT_EQ(boosted.result.val_samples, plain.result.val_samples);

  using Key = std::tuple<int, int, std::size_t>;  // episode, camera, target row
  std::map<Key, int> before, after;
  for (const IndexItem& it : plain.loaded->sequences)
    ++before[{it.episode, it.camera, it.rows.back()}];
  std::int64_t keyframes = 0, others = 0;
  for (const IndexItem& it : boosted.loaded->sequences)
    ++after[{it.episode, it.camera, it.rows.back()}];
  ASSERT_EQ(after.size(), before.size());
  for (const IndexItem& it : plain.loaded->sequences) {
    const bool key = window_changes(*plain.loaded, it, o.keyframe_change);
    EXPECT_EQ(after.at({it.episode, it.camera, it.rows.back()}), key ? 3 : 1);
    if (camera_of(*plain.loaded, it) == "center") (key ? keyframes : others) += 1;
  }
  EXPECT_GT(keyframes, 0);
  EXPECT_GT(others, 0);
  EXPECT_EQ(boosted.result.keyframe_windows, keyframes);
  const JsonValue v = parse_json(read_file(boosted.set + "/set.json"), "set.json");
  EXPECT_EQ(v.at("options", "").at("keyframe_copies", "").as_int(""), 2);

  // With every small-steer and standing observation dropped, the keyframes among them stay.
  o.small_steer_keep = o.stationary_keep = 0;
  o.keyframe_copies = 1;
  o.out.clear();
  const Prepared strict = prepare(o, plain.recording);
  std::set<Key> kept;
  for (const IndexItem& it : strict.loaded->sequences)
    kept.insert({it.episode, it.camera, it.rows.back()});
  for (const IndexItem& it : plain.loaded->sequences)
    if (window_changes(*plain.loaded, it, o.keyframe_change)) {
      EXPECT_TRUE(kept.count({it.episode, it.camera, it.rows.back()}));
    }
  EXPECT_LT(kept.size(), before.size());
}

// Braking at speed: an observation whose expert brakes past the driver's 0.4 while moving gets
// brake_copies extra copies (CNN samples and CNN-LSTM windows alike) and escapes the small-steer
// downsampling; braking at a standstill and every other observation are unchanged.
TEST(Prepare, BrakingAtSpeedIsCopiedAndKept) {
  testing::SyntheticOptions so;
  so.braking_share = 0.2;
  const std::string rec = write_synthetic_recording(fresh_dir("rec"), so);
  PrepareOptions o = keep_everything();
  const Prepared plain = prepare(o, rec);
  EXPECT_EQ(plain.result.braking_observations, 0);
  o.brake_copies = 2;
  o.out.clear();
  const Prepared boosted = prepare(o, rec);

  auto brakes_moving = [&](const IndexItem& it) {
    const LogRow& row = row_of(*plain.loaded, it, it.rows.size() - 1);
    return row.brake > nn::kPaperBrakeThreshold && std::abs(row.speed_kmh) >= kStationaryKmh;
  };
  using Key = std::tuple<int, int, std::size_t>;  // episode, camera, target row
  for (const bool sequences : {false, true}) {
    const auto& before = sequences ? plain.loaded->sequences : plain.loaded->samples;
    const auto& after = sequences ? boosted.loaded->sequences : boosted.loaded->samples;
    std::map<Key, int> count;
    for (const IndexItem& it : after) ++count[{it.episode, it.camera, it.rows.back()}];
    std::int64_t braking = 0, others = 0;
    for (const IndexItem& it : before) {
      const bool b = brakes_moving(it);
      EXPECT_EQ(count.at({it.episode, it.camera, it.rows.back()}), b ? 3 : 1);
      if (camera_of(*plain.loaded, it) == "center") (b ? braking : others) += 1;
    }
    EXPECT_GT(braking, 0);
    EXPECT_GT(others, 0);
    if (!sequences) {
      EXPECT_EQ(boosted.result.braking_observations, braking);
    }
  }
  const JsonValue v = parse_json(read_file(boosted.set + "/set.json"), "set.json");
  EXPECT_EQ(v.at("options", "").at("brake_copies", "").as_int(""), 2);
  EXPECT_EQ(v.at("summary", "").at("braking_observations", "").as_int(""),
            boosted.result.braking_observations);

  // With every small-steer observation dropped, the braking ones among them stay.
  o.small_steer_keep = 0;
  o.brake_copies = 1;
  o.out.clear();
  const Prepared strict = prepare(o, rec);
  std::set<Key> kept;
  for (const IndexItem& it : strict.loaded->samples)
    kept.insert({it.episode, it.camera, it.rows.back()});
  std::size_t small_braking = 0;
  for (const IndexItem& it : plain.loaded->samples) {
    if (!brakes_moving(it)) continue;
    EXPECT_TRUE(kept.count({it.episode, it.camera, it.rows.back()}));
    small_braking += std::abs(row_of(*plain.loaded, it, it.rows.size() - 1).steer) < kSmall;
  }
  EXPECT_GT(small_braking, 0u);
}

TEST(Prepare, BadOptionsNameTheSetting) {
  PrepareOptions o;
  o.out = fresh_dir("bad");
  o.small_steer_keep = 2;
  try {
    prepare_training_set(write_synthetic_recording(fresh_dir("rec")), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kInvalidArg);
    EXPECT_NE(std::string(e.what()).find("small steer keep"), std::string::npos);
  }
  o.small_steer_keep = 0.3;
  o.keyframe_copies = 11;
  try {
    prepare_training_set(write_synthetic_recording(fresh_dir("rec")), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("keyframe copies"), std::string::npos);
  }
  o.keyframe_copies = 0;
  o.brake_copies = -1;
  try {
    prepare_training_set(write_synthetic_recording(fresh_dir("rec")), o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("brake copies"), std::string::npos);
  }
}

}  // namespace
}  // namespace e2e::data
