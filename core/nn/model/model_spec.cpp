#include "core/nn/model/model_spec.hpp"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include "core/base/error.hpp"

namespace e2e::nn {
namespace {

// Limits keep a malformed or hostile spec (from a checkpoint file) from asking for absurd sizes.
constexpr long kMaxSize = 1 << 16;

class LineParser {
 public:
  LineParser(int line, std::string_view text) : line_(line), text_(text) {}

  [[noreturn]] void error(const std::string& what) const {
    fail(ErrorCode::kFormat,
         "model spec line " + std::to_string(line_) + " (" + std::string(text_) + "): " + what);
  }

  int positive(std::string_view token, const std::string& what) const {
    long v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size() || v <= 0 || v > kMaxSize)
      error(what + " must be a whole number from 1 to " + std::to_string(kMaxSize) + ", got '" +
            std::string(token) + "'");
    return static_cast<int>(v);
  }

  int non_negative(std::string_view token, const std::string& what) const {
    if (token == "0") return 0;
    return positive(token, what);
  }

  // "AxB", or "A" meaning "AxA" when allow_square.
  std::pair<int, int> pair(std::string_view token, const std::string& what) const {
    const auto x = token.find('x');
    if (x == std::string_view::npos) {
      const int v = positive(token, what);
      return {v, v};
    }
    return {positive(token.substr(0, x), what), positive(token.substr(x + 1), what)};
  }

  double rate(std::string_view token) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size() || !(v >= 0.0 && v < 1.0))
      error("dropout rate must be a number in [0, 1), got '" + std::string(token) + "'");
    return v;
  }

  // A distance in metres, above 0 and at most 1000.
  double metres(std::string_view token, const std::string& what) const {
    double v = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || end != token.data() + token.size() || !(v > 0.0 && v <= 1000.0))
      error(what + " must be a number of metres above 0 and at most 1000, got '" +
            std::string(token) + "'");
    return v;
  }

  int line() const { return line_; }

 private:
  int line_;
  std::string_view text_;
};

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool valid_name(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

LayerSpec parse_layer(const LineParser& p, const std::vector<std::string_view>& w) {
  LayerSpec l;
  l.line = p.line();
  const std::string_view op = w[0];
  auto expect_count = [&](std::size_t lo, std::size_t hi) {
    if (w.size() < lo || w.size() > hi)
      p.error(std::string(op) + " takes " +
              (lo == hi ? std::to_string(lo - 1)
                        : std::to_string(lo - 1) + " to " + std::to_string(hi - 1)) +
              " arguments");
  };
  if (op == "crop") {
    l.kind = LayerKind::kCrop;
    for (std::size_t i = 1; i < w.size(); ++i) {
      const auto eq = w[i].find('=');
      if (eq == std::string_view::npos) p.error("crop takes top=, bottom=, left=, right=");
      const std::string_view key = w[i].substr(0, eq), value = w[i].substr(eq + 1);
      int* slot = key == "top"      ? &l.top
                  : key == "bottom" ? &l.bottom
                  : key == "left"   ? &l.left
                  : key == "right"  ? &l.right
                                    : nullptr;
      if (slot == nullptr) p.error("unknown crop option '" + std::string(key) + "'");
      *slot = p.non_negative(value, std::string(key));
    }
  } else if (op == "normalise" || op == "normalize") {
    expect_count(1, 1);
    l.kind = LayerKind::kNormalise;
  } else if (op == "conv") {
    l.kind = LayerKind::kConv;
    if (w.size() < 3) p.error("conv needs FILTERS and KERNEL, e.g. conv 24 5x5 stride=2 relu");
    l.units = p.positive(w[1], "conv filters");
    std::tie(l.kernel_h, l.kernel_w) = p.pair(w[2], "conv kernel");
    for (std::size_t i = 3; i < w.size(); ++i) {
      if (w[i] == "relu") {
        l.relu = true;
      } else if (w[i].substr(0, 7) == "stride=") {
        std::tie(l.stride_h, l.stride_w) = p.pair(w[i].substr(7), "conv stride");
      } else {
        p.error("unknown conv option '" + std::string(w[i]) + "' (stride=S, relu)");
      }
    }
  } else if (op == "relu" || op == "flatten") {
    expect_count(1, 1);
    l.kind = op == "relu" ? LayerKind::kRelu : LayerKind::kFlatten;
  } else if (op == "dropout") {
    expect_count(2, 2);
    l.kind = LayerKind::kDropout;
    l.rate = p.rate(w[1]);
  } else if (op == "concat") {
    l.kind = LayerKind::kConcat;
    if (w.size() < 2) p.error("concat needs the names of one or more inputs");
    for (std::size_t i = 1; i < w.size(); ++i) l.inputs.emplace_back(w[i]);
  } else if (op == "dense") {
    expect_count(2, 3);
    l.kind = LayerKind::kDense;
    l.units = p.positive(w[1], "dense units");
    if (w.size() == 3) {
      if (w[2] != "relu") p.error("unknown dense option '" + std::string(w[2]) + "' (relu)");
      l.relu = true;
    }
  } else if (op == "lstm") {
    expect_count(2, 2);
    l.kind = LayerKind::kLstm;
    l.units = p.positive(w[1], "lstm units");
  } else {
    p.error("unknown statement '" + std::string(op) +
            "' (model, image, input, sequence, red_light_horizon, light_input, crop, normalise, "
            "conv, relu, "
            "flatten, dropout, "
            "concat, dense, lstm, output)");
  }
  return l;
}

std::string format_number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

bool LayerSpec::operator==(const LayerSpec& o) const {
  return kind == o.kind && units == o.units && kernel_h == o.kernel_h && kernel_w == o.kernel_w &&
         stride_h == o.stride_h && stride_w == o.stride_w && relu == o.relu && top == o.top &&
         bottom == o.bottom && left == o.left && right == o.right && rate == o.rate &&
         inputs == o.inputs;
}

int ModelSpec::features_per_step() const {
  int n = 0;
  for (const VectorInput& v : vectors) n += v.size;
  return n;
}

ModelSpec parse_model_spec(std::string_view text) {
  ModelSpec s;
  bool have_name = false, have_image = false, have_sequence = false, have_output = false,
       have_horizon = false, have_light_input = false;
  std::set<std::string, std::less<>> names;
  std::int64_t input_values = 0;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const std::string_view raw = line;
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const std::vector<std::string_view> w = split_words(line);
    if (w.empty()) continue;
    const LineParser p(line_no, split_words(raw).empty() ? raw : line);
    if (have_output) p.error("nothing may follow the output statement");
    const std::string_view op = w[0];
    const bool header = op == "model" || op == "image" || op == "input" || op == "sequence" ||
                        op == "red_light_horizon" || op == "light_input";
    if (header && !s.layers.empty()) p.error(std::string(op) + " must come before the layers");
    if (op == "model") {
      if (have_name) p.error("model is given twice");
      if (w.size() != 2 || !valid_name(w[1]))
        p.error("model takes one name (letters, digits, _ -)");
      s.name = std::string(w[1]);
      have_name = true;
    } else if (op == "image") {
      if (have_image) p.error("image is given twice");
      if (w.size() != 2) p.error("image takes HxWxC, e.g. image 180x300x3");
      const auto x1 = w[1].find('x');
      const auto x2 = x1 == std::string_view::npos ? x1 : w[1].find('x', x1 + 1);
      if (x2 == std::string_view::npos) p.error("image takes HxWxC, e.g. image 180x300x3");
      s.image_h = p.positive(w[1].substr(0, x1), "image height");
      s.image_w = p.positive(w[1].substr(x1 + 1, x2 - x1 - 1), "image width");
      s.image_c = p.positive(w[1].substr(x2 + 1), "image channels");
      have_image = true;
    } else if (op == "input") {
      if (w.size() != 3) p.error("input takes NAME SIZE, e.g. input measurements 3");
      if (!valid_name(w[1])) p.error("input name '" + std::string(w[1]) + "' is not a name");
      if (!names.insert(std::string(w[1])).second)
        p.error("input '" + std::string(w[1]) + "' is declared twice");
      s.vectors.push_back({std::string(w[1]), p.positive(w[2], "input size")});
      // features_per_step() is an int.
      input_values += s.vectors.back().size;
      if (input_values > std::numeric_limits<int>::max())
        p.error("the inputs have more than " + std::to_string(std::numeric_limits<int>::max()) +
                " values per step");
    } else if (op == "sequence") {
      if (have_sequence) p.error("sequence is given twice");
      if (w.size() != 2) p.error("sequence takes the number of time steps");
      s.sequence = p.positive(w[1], "sequence length");
      have_sequence = true;
    } else if (op == "red_light_horizon") {
      if (have_horizon) p.error("red_light_horizon is given twice");
      if (w.size() != 2) p.error("red_light_horizon takes metres, e.g. red_light_horizon 12");
      s.red_light_horizon_m = p.metres(w[1], "red light horizon");
      have_horizon = true;
    } else if (op == "light_input") {
      if (have_light_input) p.error("light_input is given twice");
      if (w.size() != 2 || !parse_light_input(w[1], s.light_input))
        p.error("light_input takes red or not_green");
      have_light_input = true;
    } else if (op == "output") {
      if (w.size() < 2) p.error("output needs one or more names");
      for (std::size_t i = 1; i < w.size(); ++i) {
        if (!valid_name(w[i])) p.error("output name '" + std::string(w[i]) + "' is not a name");
        s.outputs.emplace_back(w[i]);
      }
      have_output = true;
    } else {
      if (!have_image) p.error("the image statement must come before the layers");
      s.layers.push_back(parse_layer(p, w));
    }
  }
  if (!have_image)
    fail(ErrorCode::kFormat, "model spec: no image statement (e.g. image 180x300x3)");
  if (s.layers.empty()) fail(ErrorCode::kFormat, "model spec: no layers");
  return s;
}

std::string format_model_spec(const ModelSpec& s) {
  std::ostringstream o;
  o << "model " << s.name << "\n";
  o << "image " << s.image_h << "x" << s.image_w << "x" << s.image_c << "\n";
  for (const VectorInput& v : s.vectors) o << "input " << v.name << " " << v.size << "\n";
  if (s.sequence != 1) o << "sequence " << s.sequence << "\n";
  if (s.red_light_horizon_m > 0)
    o << "red_light_horizon " << format_number(s.red_light_horizon_m) << "\n";
  // Written only when not the paper's, so that the text (and the checkpoint) of a red-only
  // model is what it was before the choice existed.
  if (s.light_input != LightInput::kRed)
    o << "light_input " << light_input_name(s.light_input) << "\n";
  for (const LayerSpec& l : s.layers) {
    switch (l.kind) {
      case LayerKind::kCrop:
        o << "crop";
        if (l.top) o << " top=" << l.top;
        if (l.bottom) o << " bottom=" << l.bottom;
        if (l.left) o << " left=" << l.left;
        if (l.right) o << " right=" << l.right;
        break;
      case LayerKind::kNormalise:
        o << "normalise";
        break;
      case LayerKind::kConv:
        o << "conv " << l.units << " " << l.kernel_h << "x" << l.kernel_w;
        if (l.stride_h != 1 || l.stride_w != 1) {
          o << " stride=" << l.stride_h;
          if (l.stride_h != l.stride_w) o << "x" << l.stride_w;
        }
        if (l.relu) o << " relu";
        break;
      case LayerKind::kRelu:
        o << "relu";
        break;
      case LayerKind::kFlatten:
        o << "flatten";
        break;
      case LayerKind::kConcat:
        o << "concat";
        for (const std::string& n : l.inputs) o << " " << n;
        break;
      case LayerKind::kDense:
        o << "dense " << l.units << (l.relu ? " relu" : "");
        break;
      case LayerKind::kLstm:
        o << "lstm " << l.units;
        break;
      case LayerKind::kDropout:
        o << "dropout " << format_number(l.rate);
        break;
    }
    o << "\n";
  }
  if (!s.outputs.empty()) {
    o << "output";
    for (const std::string& n : s.outputs) o << " " << n;
    o << "\n";
  }
  return o.str();
}

}  // namespace e2e::nn
