#pragma once
// A linked GLSL program from vertex and fragment sources, with its uniform blocks bound to fixed
// binding points so that programs share the frame's uniform buffer.
#include <string>
#include <utility>
#include <vector>

#include "core/render/gl_objects.hpp"

namespace e2e::render {

class GlProgram {
 public:
  GlProgram() = default;
  // `name` prefixes compile and link errors (Error(kRender) with the driver's log).
  // `blocks`: uniform block names and the binding point each gets; `samplers`: sampler uniform
  // names and the texture unit each reads.
  GlProgram(const std::string& name, const std::string& vertex_source,
            const std::string& fragment_source,
            const std::vector<std::pair<std::string, GLuint>>& blocks,
            const std::vector<std::pair<std::string, GLint>>& samplers);

  GLuint get() const { return program_.get(); }
  // -1 when the program has no active uniform of that name.
  GLint uniform(const char* name) const;

 private:
  GlProgramName program_;
};

}  // namespace e2e::render
