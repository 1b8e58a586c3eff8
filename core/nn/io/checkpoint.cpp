#include "core/nn/io/checkpoint.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/base/atomic_file.hpp"
#include "core/base/checksum.hpp"
#include "core/base/error.hpp"
#include "core/base/file_read.hpp"
#include "core/nn/io/byte_io.hpp"

namespace e2e::nn {
namespace {

constexpr std::size_t kMaxSpecBytes = 1 << 20;
constexpr std::size_t kMaxNameBytes = 256;
constexpr std::uint32_t kMaxTensors = 4096;
constexpr std::uint32_t kMaxRank = 8;
// The weights a file's spec may need beyond those the file holds: a small mismatch is still
// built and reported tensor by tensor; a few bytes cannot ask for gigabytes (16 MB at most here).
constexpr std::size_t kWeightSlack = std::size_t{1} << 20;

struct Header {
  std::string spec;
  std::uint64_t seed = 0, steps = 0;
  std::uint32_t tensors = 0;
  std::size_t weights = 0;  // the floats of every tensor, counted by verify()
};

[[noreturn]] void mismatch(const std::string& source, const std::string& what) {
  fail(ErrorCode::kFormat, source + ": mismatched: " + what);
}

Header read_header(ByteReader& r) {
  const std::string_view magic = r.bytes(8, "the magic number");
  if (magic != std::string_view(kCheckpointMagic, 8))
    fail(ErrorCode::kFormat, r.source() + ": not an e2edrive model checkpoint (bad magic number)");
  const std::uint32_t version = r.u32("the format version");
  if (version != kCheckpointVersion)
    fail(ErrorCode::kFormat, r.source() + ": checkpoint format version " + std::to_string(version) +
                                 " is not supported (this build reads " +
                                 std::to_string(kCheckpointVersion) + ")");
  Header h;
  h.spec = r.str("the model spec", kMaxSpecBytes);
  h.seed = r.u64("the seed");
  h.steps = r.u64("the optimiser step count");
  h.tensors = r.u32("the tensor count");
  if (h.tensors > kMaxTensors)
    fail(ErrorCode::kFormat, r.source() + ": " + std::to_string(h.tensors) +
                                 " tensors is implausible: the file is corrupt");
  return h;
}

// Walks the tensors; with a model, checks each against its parameters and copies it in.
// Returns the weights the file holds.
std::size_t read_tensors(ByteReader& r, const Header& h, Model* model) {
  ParameterSet* p = model != nullptr ? &model->parameters() : nullptr;
  std::size_t weights = 0;
  if (p != nullptr && h.tensors != p->infos().size())
    mismatch(r.source(), "the file has " + std::to_string(h.tensors) + " tensors, its spec needs " +
                             std::to_string(p->infos().size()));
  for (std::uint32_t t = 0; t < h.tensors; ++t) {
    const std::string name = r.str("a tensor name", kMaxNameBytes);
    const std::uint32_t rank = r.u32("a tensor rank");
    if (rank > kMaxRank)
      fail(ErrorCode::kFormat, r.source() + ": tensor '" + name + "' has rank " +
                                   std::to_string(rank) + ": the file is corrupt");
    std::vector<int> shape;
    std::size_t count = 1;
    for (std::uint32_t a = 0; a < rank; ++a) {
      const std::uint32_t d = r.u32("a tensor dimension");
      if (d > (1u << 28))
        fail(ErrorCode::kFormat, r.source() + ": tensor '" + name + "' dimension " +
                                     std::to_string(d) + " is implausible: the file is corrupt");
      shape.push_back(static_cast<int>(d));
      // 12 bytes a float (the value and Adam's two moments): a count whose bytes would wrap
      // around 64 bits (eight dimensions of 2^28) must not read as a small tensor.
      if (d != 0 && count > SIZE_MAX / 12 / d)
        fail(ErrorCode::kFormat, r.source() + ": tensor '" + name + "' of shape " +
                                     shape_string(shape) +
                                     "... has too many elements: the file is corrupt");
      count *= d;
    }
    weights += count;
    if (p == nullptr) {
      r.bytes(count * 12, "tensor '" + name + "'");
      continue;
    }
    const ParameterInfo& info = p->infos()[t];
    if (name != info.name)
      mismatch(r.source(), "tensor " + std::to_string(t) + " is '" + name + "', its spec has '" +
                               info.name + "' there");
    if (shape != info.shape)
      mismatch(r.source(), "tensor '" + name + "' has shape " + shape_string(shape) +
                               ", its spec needs " + shape_string(info.shape));
    const int id = static_cast<int>(t);
    r.floats(p->value(id), count, "tensor '" + name + "'");
    r.floats(model->optimizer().first_moment() + info.offset, count, "tensor '" + name + "' (m)");
    r.floats(model->optimizer().second_moment() + info.offset, count, "tensor '" + name + "' (v)");
  }
  if (r.remaining() < 4)
    fail(ErrorCode::kFormat, r.source() + ": the file ends inside the checksum: it is truncated");
  if (r.remaining() > 4)
    fail(ErrorCode::kFormat, r.source() + ": " + std::to_string(r.remaining() - 4) +
                                 " unexpected bytes after the tensors: the file is corrupt");
  return weights;
}

// Structure first (so a short file is reported as truncated), then the checksum (corrupt),
// then the contents against the spec (mismatched).
Header verify(ByteReader& r, std::string_view bytes) {
  if (bytes.size() < 8 + 4 + 4)
    fail(ErrorCode::kFormat, r.source() + ": " + std::to_string(bytes.size()) +
                                 " bytes is too short for a checkpoint (truncated?)");
  if (bytes.substr(0, 8) != std::string_view(kCheckpointMagic, 8))
    fail(ErrorCode::kFormat, r.source() + ": not an e2edrive model checkpoint (bad magic number)");
  Header h = read_header(r);
  const std::size_t tensors_at = r.offset();
  h.weights = read_tensors(r, h, nullptr);
  const std::uint32_t stored = r.u32("the checksum");
  const std::uint32_t computed = crc32(bytes.substr(0, bytes.size() - 4));
  if (stored != computed)
    fail(ErrorCode::kFormat, r.source() + ": checksum mismatch (stored " + std::to_string(stored) +
                                 ", computed " + std::to_string(computed) +
                                 "): the file is corrupt");
  r.seek(tensors_at);
  return h;
}

}  // namespace

std::string encode_checkpoint(const Model& model) {
  ByteWriter w;
  w.bytes(std::string_view(kCheckpointMagic, 8));
  w.u32(kCheckpointVersion);
  w.str(format_model_spec(model.spec()));
  w.u64(model.options().seed);
  w.u64(model.optimizer().steps());
  const ParameterSet& p = model.parameters();
  w.u32(static_cast<std::uint32_t>(p.infos().size()));
  for (std::size_t id = 0; id < p.infos().size(); ++id) {
    const ParameterInfo& info = p.infos()[id];
    w.str(info.name);
    w.u32(static_cast<std::uint32_t>(info.shape.size()));
    for (int d : info.shape) w.u32(static_cast<std::uint32_t>(d));
    w.floats(p.value(static_cast<int>(id)), info.size);
    w.floats(model.optimizer().first_moment() + info.offset, info.size);
    w.floats(model.optimizer().second_moment() + info.offset, info.size);
  }
  w.u32(crc32(w.data()));
  return std::move(w.data());
}

void save_checkpoint(const Model& model, const std::string& path) {
  write_file_atomic(path, encode_checkpoint(model));
}

std::unique_ptr<Model> decode_checkpoint(std::string_view bytes, const std::string& source,
                                         const ModelOptions& options) {
  ByteReader r(bytes, source);
  const Header h = verify(r, bytes);
  ModelSpec spec;
  try {
    spec = parse_model_spec(h.spec);
  } catch (const Error& e) {
    fail(ErrorCode::kFormat, source + ": " + e.what());
  }
  ModelOptions o = options;
  o.seed = h.seed;
  // A spec that needs far more weights than the file holds is refused before they are allocated.
  o.max_parameters = h.weights + kWeightSlack;
  std::unique_ptr<Model> model;
  try {
    model = std::make_unique<Model>(std::move(spec), o);
  } catch (const Error& e) {
    if (e.code() == ErrorCode::kOutOfMemory)
      mismatch(source, "the file holds " + std::to_string(h.weights) + " weights, " + e.what());
    fail(ErrorCode::kFormat, source + ": " + e.what());
  }
  read_tensors(r, h, model.get());
  model->optimizer().set_steps(h.steps);
  model->parameters().mark_changed();
  return model;
}

std::unique_ptr<Model> load_checkpoint(const std::string& path, const ModelOptions& options) {
  return decode_checkpoint(read_file(path), path, options);
}

void load_checkpoint_into(Model& model, const std::string& path) {
  const std::string bytes = read_file(path);
  ByteReader r(bytes, path);
  const Header h = verify(r, bytes);
  const std::string ours = format_model_spec(model.spec());
  if (h.spec != ours) mismatch(path, "its model spec differs from this model's:\n" + h.spec);
  // Decode into a scratch model first, so a failure leaves `model` untouched.
  ModelOptions o = model.options();
  o.seed = h.seed;
  Model scratch(model.spec(), o);
  read_tensors(r, h, &scratch);
  const std::size_t n = model.parameters().count();
  std::copy(scratch.parameters().values(), scratch.parameters().values() + n,
            model.parameters().values());
  std::copy(scratch.optimizer().first_moment(), scratch.optimizer().first_moment() + n,
            model.optimizer().first_moment());
  std::copy(scratch.optimizer().second_moment(), scratch.optimizer().second_moment() + n,
            model.optimizer().second_moment());
  model.optimizer().set_steps(h.steps);
  model.parameters().mark_changed();
}

}  // namespace e2e::nn
