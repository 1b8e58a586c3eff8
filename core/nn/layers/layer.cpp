#include "core/nn/layers/layer.hpp"

#include <sstream>

namespace e2e::nn {

std::string Dims::str() const {
  std::ostringstream o;
  if (image)
    o << "[" << h << " x " << w << " x " << c << "]";
  else
    o << "[" << c << "]";
  return o.str();
}

}  // namespace e2e::nn
