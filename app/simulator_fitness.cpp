#include "app/simulator_fitness.h"

#include "sim/evaluation.h"
#include "xml/controller.h"

namespace swarmbt::app {

std::optional<gp::FitnessFunction> simulatorFitness(const sim::Scenario& scenario,
                                                    std::shared_ptr<const xml::BehaviourLibrary> library,
                                                    const std::string& objective, bt::Diagnostics& out) {
  const auto exploration = xml::Controller::exploration(out, library);
  if (!exploration) return std::nullopt;
  const sim::ControllerFactory explore = exploration->factory();
  const auto sharedScenario = std::make_shared<const sim::Scenario>(scenario);
  const bool task = objective == "task";
  return [sharedScenario, explore, library, task](const tinyxml2::XMLElement& controller, std::uint64_t seed) {
    // Every genome the GP makes builds (tests/gp check this).
    const sim::Evaluation e = sim::evaluate(*sharedScenario, explore, xml::elementFactory(controller, library), seed);
    const double delivered = static_cast<double>(e.delivered);
    // The task objective lies in [0, 1] already: it is its own normalised form.
    return task ? gp::FitnessResult{e.task, e.task, delivered} : gp::FitnessResult{e.fitness, e.normalised, delivered};
  };
}

}  // namespace swarmbt::app
