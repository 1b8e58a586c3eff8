#pragma once
// Reads the PyTorch reference fixtures written by tests/nn/make_torch_reference.py and
// reproduces its integer-hash generator for images and initial weights (bit for bit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/file_read.hpp"

namespace e2e::nn::testing {

struct RefTensor {
  std::vector<int> shape;
  std::vector<float> data;
};

struct Fixture {
  std::string model;
  int batch = 0, steps = 0;
  std::map<std::string, RefTensor> tensors;

  const RefTensor& at(const std::string& name) const {
    auto it = tensors.find(name);
    if (it == tensors.end()) throw std::runtime_error("fixture has no tensor '" + name + "'");
    return it->second;
  }
};

inline constexpr std::uint32_t kFixtureVersion = 1;

// Throws std::runtime_error saying what is wrong: the test then fails loudly.
inline Fixture read_fixture(const std::string& path) {
  const std::string bytes = read_file(path);
  std::size_t at = 0;
  auto need = [&](std::size_t n, const char* what) {
    if (bytes.size() - at < n)
      throw std::runtime_error(path + ": truncated at byte " + std::to_string(at) + " in " + what);
  };
  auto u32 = [&](const char* what) {
    need(4, what);
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    at += 4;
    return v;
  };
  auto str = [&](const char* what) {
    const std::uint32_t n = u32(what);
    need(n, what);
    std::string s = bytes.substr(at, n);
    at += n;
    return s;
  };
  need(8, "magic");
  if (bytes.compare(0, 8, "E2ENNREF") != 0) throw std::runtime_error(path + ": not a fixture");
  at = 8;
  if (const std::uint32_t v = u32("version"); v != kFixtureVersion)
    throw std::runtime_error(path + ": fixture version " + std::to_string(v) + ", expected " +
                             std::to_string(kFixtureVersion));
  Fixture fx;
  fx.model = str("model name");
  fx.batch = static_cast<int>(u32("batch"));
  fx.steps = static_cast<int>(u32("steps"));
  const std::uint32_t count = u32("tensor count");
  for (std::uint32_t t = 0; t < count; ++t) {
    const std::string name = str("tensor name");
    RefTensor rt;
    const std::uint32_t rank = u32("rank");
    std::size_t n = 1;
    for (std::uint32_t r = 0; r < rank; ++r) {
      rt.shape.push_back(static_cast<int>(u32("dims")));
      n *= static_cast<std::size_t>(rt.shape.back());
    }
    need(n * 4, name.c_str());
    rt.data.resize(n);
    std::memcpy(rt.data.data(), bytes.data() + at, n * 4);
    at += n * 4;
    fx.tensors[name] = std::move(rt);
  }
  if (at != bytes.size()) throw std::runtime_error(path + ": trailing bytes after the tensors");
  return fx;
}

inline std::uint32_t fnv32(const std::string& name) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : name) h = (h ^ c) * 16777619u;
  return h;
}

// The script's pattern(): uint32 hashes of 0..count-1 under a name.
inline std::uint32_t pattern(std::uint32_t seed, std::uint64_t i) {
  std::uint32_t h = static_cast<std::uint32_t>(i) * 0x9E3779B1u + seed * 0x85EBCA77u;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return h;
}

inline std::vector<std::uint8_t> pattern_bytes(const std::string& name, std::size_t count) {
  std::vector<std::uint8_t> v(count);
  const std::uint32_t seed = fnv32(name);
  for (std::size_t i = 0; i < count; ++i) v[i] = static_cast<std::uint8_t>(pattern(seed, i) & 0xFF);
  return v;
}

// The script's uniform() with its bound(): Glorot's limit from the PyTorch shape, 0.1 for biases.
inline std::vector<float> reference_weights(const std::string& name,
                                            const std::vector<int>& shape) {
  std::size_t n = 1;
  for (int d : shape) n *= static_cast<std::size_t>(d);
  float bound = 0.1f;
  if (shape.size() >= 2) {
    int field = 1;
    for (std::size_t a = 2; a < shape.size(); ++a) field *= shape[a];
    bound = static_cast<float>(std::sqrt(6.0 / ((shape[0] + shape[1]) * field)));
  }
  std::vector<float> v(n);
  const std::uint32_t seed = fnv32(name);
  for (std::size_t i = 0; i < n; ++i) {
    const float u = static_cast<float>(pattern(seed, i) >> 8);
    v[i] = (u * 0x1p-23f - 1.0f) * bound;
  }
  return v;
}

// max |ours - ref| / max |ref|.
inline double normalised_error(const std::vector<float>& ours, const std::vector<float>& ref) {
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    worst = std::max(worst, std::abs(double(ours[i]) - double(ref[i])));
    scale = std::max(scale, std::abs(double(ref[i])));
  }
  return scale > 0 ? worst / scale : worst;
}

}  // namespace e2e::nn::testing
