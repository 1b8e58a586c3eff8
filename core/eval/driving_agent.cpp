#include "core/eval/driving_agent.hpp"

#include "core/base/error.hpp"
#include "core/eval/autopilot_agent.hpp"

namespace e2e::eval {

std::unique_ptr<DrivingAgent> make_agent(const std::string& name) {
  if (name == "autopilot") return std::make_unique<AutopilotAgent>();
  fail(ErrorCode::kInvalidArg,
       "agent '" + name +
           "': the available agent is 'autopilot'; driving a trained model checkpoint is not "
           "supported yet");
}

}  // namespace e2e::eval
