#include "core/eval/driving_agent.hpp"

#include <filesystem>
#include <system_error>

#include "core/base/error.hpp"
#include "core/eval/autopilot_agent.hpp"
#include "core/eval/model_agent.hpp"

namespace e2e::eval {

bool is_checkpoint_agent(const std::string& name) {
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".e2e") == 0) return true;
  std::error_code ec;
  return std::filesystem::is_regular_file(name, ec);
}

std::unique_ptr<DrivingAgent> make_agent(const std::string& name,
                                         const agents::ModelDriverOptions& driver) {
  if (name == "autopilot") return std::make_unique<AutopilotAgent>();
  if (is_checkpoint_agent(name)) return ModelAgent::from_checkpoint(name, driver);
  fail(ErrorCode::kInvalidArg, "agent '" + name +
                                   "': unknown; use 'autopilot' or the path of a model "
                                   "checkpoint (.e2e, e.g. RUN/best.e2e)");
}

}  // namespace e2e::eval
