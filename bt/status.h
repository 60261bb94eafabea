#pragma once
#include <string_view>

namespace swarmbt::bt {

/// The result of ticking a node (SPEC §2).
enum class Status { Success, Failure, Running };

/// "SUCCESS", "FAILURE" or "RUNNING", as BehaviorTree.CPP prints them.
constexpr std::string_view toString(Status status) {
  switch (status) {
    case Status::Success: return "SUCCESS";
    case Status::Failure: return "FAILURE";
    case Status::Running: return "RUNNING";
  }
  return "?";
}

}  // namespace swarmbt::bt
